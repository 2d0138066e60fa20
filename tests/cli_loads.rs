//! `--loads` of `wobble trim`, `wobble corner` and `wobble modes --json` as a user runs them:
//! the JSON and CSV forms say the same numbers, the table has every joint, usage errors exit 2.

#[path = "support/cli.rs"]
mod cli;
use cli::{scratch, text, wobble};

const LIGHT: &str = "vehicles/light-motorcycle.toml";

fn json(args: &[&str]) -> serde_json::Value {
    let out = wobble(args);
    assert!(out.status.success(), "{}", text(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("JSON output")
}

#[test]
fn trim_loads_in_json_csv_and_table_agree() {
    let dir = scratch("cli_loads", "trim");
    let csv = dir.join("loads.csv");
    let csv_arg = csv.to_str().unwrap();
    let v = json(&[
        "trim",
        LIGHT,
        "--speed",
        "15",
        "--json",
        "--loads",
        "--loads-csv",
        csv_arg,
    ]);
    let joints = v["loads"]["joints"].as_array().expect("loads.joints");
    let labels: Vec<&str> = joints
        .iter()
        .map(|j| j["label"].as_str().unwrap())
        .collect();
    assert_eq!(
        labels,
        [
            "steering head",
            "fork sliders",
            "front axle",
            "swingarm pivot",
            "rear axle"
        ]
    );
    // the tyres carry the machine: the JSON's front_fz is the loads' front contact Fz
    let fz = v["loads"]["tyres"][0]["force"][2].as_f64().unwrap();
    assert!(
        (fz - v["front_fz"].as_f64().unwrap()).abs() < 1e-6 * fz,
        "{fz} vs {}",
        v["front_fz"]
    );
    let body = std::fs::read_to_string(&csv).unwrap();
    let mut lines = body.lines();
    assert_eq!(lines.next(), Some("load,on,axes,x,y,z,fx,fy,fz,mx,my,mz"));
    let head = lines.next().unwrap();
    assert!(head.starts_with("steer,steering_head,ground,"), "{head}");
    let fz_csv: f64 = head.split(',').nth(8).unwrap().parse().unwrap();
    assert_eq!(
        fz_csv,
        joints[0]["force"][2].as_f64().unwrap(),
        "CSV and JSON are the same number"
    );
    // 5 joints in two axes, 2 tyres, the shock, 2 bearings
    assert_eq!(body.lines().count(), 1 + 5 * 2 + 2 + 1 + 2);
    let table = wobble(&["trim", LIGHT, "--speed", "15", "--loads"]);
    assert!(table.status.success());
    let out = text(&table.stdout);
    for label in labels.iter().chain(&[
        "upper head bearing",
        "lower head bearing",
        "shock on swingarm",
    ]) {
        assert!(out.contains(label), "{label} in\n{out}");
    }
}

#[test]
fn corner_loads_per_speed_and_modes_at_the_operating_point() {
    let dir = scratch("cli_loads", "corner");
    let csv = dir.join("loads.csv");
    let v = json(&[
        "corner",
        LIGHT,
        "--speeds",
        "8,12",
        "--radius",
        "50,-50",
        "--json",
        "--loads",
        "--loads-csv",
        csv.to_str().unwrap(),
    ]);
    let rows = v["loads"].as_array().expect("loads");
    assert_eq!(rows.len(), 4);
    let body = std::fs::read_to_string(&csv).unwrap();
    assert!(body.starts_with("turn,speed,load,"));
    assert_eq!(body.lines().count(), 1 + 4 * 15);
    // left and right: the steering head's lateral force flips (the front is symmetric)
    let fy = |k: usize| rows[k]["loads"]["joints"][0]["force"][1].as_f64().unwrap();
    assert!(
        fy(0) < -10.0 && (fy(0) + fy(2)).abs() < 1e-6 * fy(0).abs(),
        "{} {}",
        fy(0),
        fy(2)
    );
    // modes --json has the loads of the same steady turn
    let m = json(&["modes", LIGHT, "--speed", "8", "--radius", "50", "--json"]);
    let head = m["loads"]["joints"][0]["force"][1].as_f64().unwrap();
    assert!(
        (head - fy(0)).abs() < 1e-6 * fy(0).abs(),
        "{head} vs {}",
        fy(0)
    );
    // and the benchmark bicycle, which has no such joints, none
    let b = json(&[
        "modes",
        "vehicles/whipple-benchmark.toml",
        "--speed",
        "5",
        "--json",
    ]);
    assert!(b.get("loads").is_none());
}

#[test]
fn loads_csv_without_loads_is_a_usage_error() {
    let out = wobble(&["trim", LIGHT, "--speed", "15", "--loads-csv", "x.csv"]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    assert!(text(&out.stderr).contains("--loads"));
}

#[test]
fn a_run_records_its_loads_and_their_peaks() {
    let dir = scratch("cli_loads", "simulate");
    let csv = dir.join("loads.csv");
    let csv_arg = csv.to_str().unwrap();
    // the free response starts at the trim: its first sample's loads are the trim's, exactly
    let run = json(&[
        "simulate",
        LIGHT,
        "--maneuver",
        "straight",
        "--no-rider",
        "--speed",
        "15",
        "--duration",
        "0.5",
        "--loads",
        "--loads-csv",
        csv_arg,
        "--json",
    ]);
    let trim = json(&["trim", LIGHT, "--speed", "15", "--json", "--loads"]);
    let body = std::fs::read_to_string(&csv).unwrap();
    let first_head = body.lines().nth(1).unwrap();
    assert!(
        first_head.starts_with("0,steer,steering_head,ground,"),
        "{first_head}"
    );
    let fz: f64 = first_head.split(',').nth(9).unwrap().parse().unwrap();
    assert_eq!(fz, trim["loads"]["joints"][0]["force"][2].as_f64().unwrap());
    // 101 samples of 15 rows under the header
    assert_eq!(body.lines().count(), 1 + 101 * 15);
    // the peaks are the largest |force| of the CSV's rows, at their times
    let peaks = run["loads_peak"].as_array().expect("loads_peak");
    let head = peaks.iter().find(|p| p["load"] == "steer").unwrap();
    let largest = body
        .lines()
        .skip(1)
        .filter(|l| l.contains(",steer,steering_head,ground,"))
        .map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .skip(7)
                .take(3)
                .map(|x| x.parse().unwrap())
                .collect();
            (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
        })
        .fold(0.0, f64::max);
    assert!((head["force"].as_f64().unwrap() - largest).abs() < 1e-9 * largest);
    assert_eq!(peaks.len(), 5 + 2, "five joints and the two bearings");
}

#[test]
fn loads_of_a_run_refuse_too_many_samples_and_the_acceleration_sweep() {
    let out = wobble(&[
        "simulate",
        LIGHT,
        "--maneuver",
        "straight",
        "--speed",
        "15",
        "--duration",
        "2000",
        "--loads",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    assert!(
        text(&out.stderr).contains("at most 2e5"),
        "{}",
        text(&out.stderr)
    );
    let out = wobble(&[
        "simulate",
        LIGHT,
        "--maneuver",
        "circle",
        "--radius",
        "50",
        "--speed",
        "10",
        "--accel",
        "0.5",
        "--until-speed",
        "12",
        "--loads",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
}

#[test]
fn trim_draws_the_loads_as_bars() {
    let dir = scratch("cli_loads", "bars");
    let out = wobble(&[
        "trim",
        LIGHT,
        "--speed",
        "12",
        "--radius",
        "50",
        "--loads",
        "--plot",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    for ext in ["png", "svg"] {
        let size = std::fs::metadata(dir.join(format!("loads.{ext}")))
            .expect("written")
            .len();
        assert!(size > 10_000, "loads.{ext}: {size} bytes");
    }
    let svg = std::fs::read_to_string(dir.join("loads.svg")).unwrap();
    assert!(svg.contains("steering head") && svg.contains("lower bearing"));
    let bad = wobble(&[
        "trim",
        LIGHT,
        "--speed",
        "12",
        "--plot",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(bad.status.code(), Some(2), "--plot needs --loads");
}
