//! `wobble tyre A B C`: the shipped tyre files side by side. The characteristics are checked
//! against another route through the program — the Magic Formula's own cornering stiffness
//! and relaxation length of a single evaluation (`wobble tyre FILE --fz … --json`) — and the
//! figures and bad input.

#[path = "support/cli.rs"]
mod cli;
use cli::{scratch, text, wobble};

const FILES: [&str; 3] = [
    "tyres/evangelou2003-front-120-70ZR17.tir",
    "tyres/evangelou2003-rear-180-55ZR17.tir",
    "tyres/seed003-180-55R17.tir",
];

#[test]
fn the_comparison_agrees_with_single_evaluations_and_draws_its_figures() {
    let dir = scratch("cli_tyre_compare", "three");
    let plot = dir.join("figures");
    let mut args = vec!["tyre"];
    args.extend(FILES);
    let plot_arg = plot.display().to_string();
    args.extend(["--loads", "700,1400", "--json", "--plot", &plot_arg]);
    let run = wobble(&args);
    assert_eq!(run.status.code(), Some(0), "{}", text(&run.stderr));
    let json: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    let tyres = json["tyres"].as_array().unwrap();
    assert_eq!(tyres.len(), 3);
    for (file, t) in FILES.iter().zip(tyres) {
        for c in t["loads"].as_array().unwrap() {
            let fz = c["fz"].as_f64().unwrap();
            let single = wobble(&["tyre", file, "--fz", &fz.to_string(), "--json"]);
            assert_eq!(single.status.code(), Some(0), "{}", text(&single.stderr));
            let one: serde_json::Value = serde_json::from_slice(&single.stdout).unwrap();
            let (fd, mf) = (
                c["cornering_stiffness"].as_f64().unwrap(),
                one["Kya"].as_f64().unwrap(),
            );
            assert!(
                (fd - mf).abs() < 1e-5 * mf.abs(),
                "{file} {fz} N: {fd} vs {mf}"
            );
            assert_eq!(c["sigma_alpha"], one["sigmay"], "{file} {fz} N");
            let peak = c["peak_mu_y"].as_f64().unwrap();
            assert!(peak > 0.5 && peak < 2.0, "{file}: peak μ {peak}");
        }
    }
    for f in [
        "fy_alpha",
        "fy_camber",
        "fx_kappa",
        "mz_alpha",
        "relaxation",
    ] {
        assert!(plot.join(format!("compare_{f}.png")).is_file(), "{f}");
    }
}

#[test]
fn loads_go_with_a_comparison_and_must_be_positive() {
    let run = wobble(&["tyre", FILES[2], "--loads", "1000"]);
    assert_eq!(run.status.code(), Some(2), "{}", text(&run.stderr));
    assert!(text(&run.stderr).contains("--loads"));
    let run = wobble(&["tyre", FILES[0], FILES[2], "--loads", "-5"]);
    assert_eq!(run.status.code(), Some(2), "{}", text(&run.stderr));
    let run = wobble(&["tyre", FILES[0], FILES[2], "--info"]);
    assert_eq!(run.status.code(), Some(2), "{}", text(&run.stderr));
}
