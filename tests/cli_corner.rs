//! `wobble corner`, `wobble trim --radius`, `wobble modes|sweep --lean-deg` as a user runs them.

use std::path::Path;

#[path = "support/cli.rs"]
mod cli;
use cli::{scratch, text, wobble};

/// Header and rows (by column name) of a CSV.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let body = std::fs::read_to_string(path).unwrap();
    let mut lines = body.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

fn column(header: &[String], rows: &[Vec<String>], name: &str) -> Vec<f64> {
    let k = header.iter().position(|h| h == name).expect(name);
    rows.iter().map(|r| r[k].parse().unwrap()).collect()
}

#[test]
fn corner_at_50_m_gives_the_torque_curve_up_to_the_grip_limit() {
    let dir = scratch("cli-corner", "r50");
    let csv = dir.join("r50.csv");
    let plots = dir.join("plots");
    let out = wobble(&[
        "corner",
        "vehicles/light-motorcycle.toml",
        "--radius",
        "50",
        "--speeds",
        "6:22:1",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        plots.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let (header, rows) = read_csv(&csv);
    let required = [
        "speed",
        "radius",
        "roll_deg",
        "steer_deg",
        "steer_torque",
        "drive_torque",
        "sideslip_deg",
        "front_fz",
        "rear_fz",
        "front_fy",
        "rear_fy",
    ];
    assert_eq!(&header[..11], &required);
    let speed = column(&header, &rows, "speed");
    let torque = column(&header, &rows, "steer_torque");
    let roll = column(&header, &rows, "roll_deg");
    assert_eq!(speed[0], 6.0);
    assert!(speed.len() >= 10 && speed.len() < 17, "{speed:?}");
    // the torque grows in magnitude with speed (counter-steer in a left turn: negative)
    assert!(torque.iter().all(|t| *t < 0.0), "{torque:?}");
    assert!(torque[10].abs() > 2.0 * torque[0].abs(), "{torque:?}");
    // roll grows with speed, leaning left
    assert!(roll.windows(2).all(|w| w[1] < w[0]));
    // the grip limit is reported, not hidden
    let err = text(&out.stderr);
    assert!(
        err.contains("no steady turn") && err.contains("m/s"),
        "{err}"
    );
    for stem in ["steer-torque", "roll", "steer-angle"] {
        assert!(plots.join(format!("{stem}.png")).exists(), "{stem}");
    }
}

#[test]
fn corner_at_30_m_includes_12_m_s_and_mirrors_right_turns() {
    let out = wobble(&[
        "corner",
        "vehicles/light-motorcycle.toml",
        "--radius",
        "30,-30",
        "--speeds",
        "10:12:1",
        "--json",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let fams = v["families"].as_array().unwrap();
    assert_eq!(fams.len(), 2);
    let left = fams[0]["turns"].as_array().unwrap();
    let right = fams[1]["turns"].as_array().unwrap();
    assert_eq!(left.len(), 3);
    assert_eq!(left[2]["speed"], 12.0);
    let l = left[2]["roll_deg"].as_f64().unwrap();
    let r = right[2]["roll_deg"].as_f64().unwrap();
    assert!(
        l < -20.0 && (l + r).abs() < 0.05,
        "{l} vs {r} (the file's small asymmetries)"
    );
}

#[test]
fn corner_errors_exit_with_the_right_codes() {
    let bad_radius = wobble(&[
        "corner",
        "vehicles/light-motorcycle.toml",
        "--radius",
        "0",
        "--speeds",
        "10",
    ]);
    assert_eq!(bad_radius.status.code(), Some(2));
    assert!(text(&bad_radius.stderr).contains("--radius"));
    let bicycle = wobble(&[
        "corner",
        "vehicles/whipple-benchmark.toml",
        "--radius",
        "10",
        "--speeds",
        "5",
    ]);
    assert_eq!(bicycle.status.code(), Some(2));
    let impossible = wobble(&[
        "corner",
        "vehicles/light-motorcycle.toml",
        "--radius",
        "5",
        "--speeds",
        "30",
    ]);
    assert_eq!(
        impossible.status.code(),
        Some(1),
        "{}",
        text(&impossible.stderr)
    );
    assert!(text(&impossible.stderr).contains("no steady turn"));
}

#[test]
fn trim_and_modes_about_a_steady_turn() {
    let out = wobble(&[
        "trim",
        "vehicles/light-motorcycle.toml",
        "--speed",
        "12",
        "--radius",
        "30",
        "--json",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let t: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((t["radius"].as_f64().unwrap() - 30.0).abs() < 1e-9);
    assert!(t["roll_deg"].as_f64().unwrap() < -25.0);
    assert!(t["steer_torque"].as_f64().unwrap().is_finite());

    let out = wobble(&[
        "modes",
        "vehicles/light-motorcycle.toml",
        "--speed",
        "15",
        "--lean-deg",
        "30",
        "--json",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["operating_point"]
        .as_str()
        .unwrap()
        .contains("steady turn"));
    let eigen = v["eigenvalues"].as_array().unwrap();
    for mode in ["weave", "wobble", "capsize", "bounce", "pitch"] {
        assert_eq!(
            eigen.iter().filter(|e| e["mode"] == mode).count(),
            if mode == "capsize" { 1 } else { 2 },
            "{mode} once (a pair counts twice)"
        );
    }
}

#[test]
fn weave_is_less_damped_in_a_turn_and_the_comparison_is_plotted() {
    let dir = scratch("cli-corner", "lean");
    let csv = dir.join("lean.csv");
    let plots = dir.join("plots");
    let out = wobble(&[
        "sweep",
        "vehicles/light-motorcycle.toml",
        "--speeds",
        "12:20:4",
        "--lean-deg",
        "0,30",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        plots.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let (header, rows) = read_csv(&csv);
    assert_eq!(header[0], "turn");
    let zeta = |turn: &str, speed: &str| -> f64 {
        let r = rows
            .iter()
            .find(|r| r[0] == turn && r[1] == speed && r[2] == "weave")
            .unwrap_or_else(|| panic!("{turn} {speed}"));
        r[6].parse().unwrap()
    };
    for speed in ["12", "16", "20"] {
        let straight = zeta("straight running", speed);
        let leaned = zeta("lean 30°", speed);
        assert!(leaned < 0.5 * straight, "{speed}: {leaned} vs {straight}");
    }
    for f in [
        "turns-frequency.png",
        "turns-damping.png",
        "lean-30/frequency.png",
    ] {
        assert!(plots.join(f).exists(), "{f}");
    }
}
