//! `cargo bench --bench simulate`: the rider's real-time factor — simulated seconds per wall
//! second, one thread — on seed 003's Fig 11 circle (R = 30 m at 12 m/s, 20 s at 200 Hz) for
//! the 11- and 14-DOF light motorcycle, with the gain design and steady turns before the run
//! timed apart; and the free response (nobody steering) for comparison.

#[path = "support/timing.rs"]
mod timing;
use timing::time;

use std::path::Path as FilePath;

use wobble::model::MotorcycleModel;
use wobble::sim::integrate::Method;
use wobble::sim::maneuver::{free_response, Record};
use wobble::sim::path::Path;
use wobble::sim::ride::{ride, Ride};
use wobble::sim::rider::{RiderSettings, SpeedTarget};
use wobble::vehicle::{load, VehicleSpec};

fn model(file: &str) -> MotorcycleModel {
    let path = FilePath::new(env!("CARGO_MANIFEST_DIR")).join(file);
    let VehicleSpec::Motorcycle(spec) = load(&path, &[]).expect("loads") else {
        panic!("a motorcycle")
    };
    MotorcycleModel::new(&spec).expect("builds")
}

fn main() {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build_global()
        .expect("one thread");
    let duration = 20.0;
    let record = Record {
        duration,
        rate: 200.0,
        cutoff: 10.0,
        loads: false,
    };
    println!(
        "{:<28} {:>12} {:>12} {:>14}",
        "run (20 s simulated)", "wall (ms)", "design (ms)", "real-time ×"
    );
    for (name, file) in [
        ("11 DOF", "vehicles/light-motorcycle.toml"),
        ("14 DOF", "vehicles/light-motorcycle-14dof.toml"),
    ] {
        let m = model(file);
        let asked = Ride {
            path: Path::Circle {
                lead_in: 48.0,
                radius: 30.0,
            },
            target: SpeedTarget::Constant(12.0),
            pulse: None,
            settings: RiderSettings::default(),
        };
        let (total, _) = time(3, || {
            ride(&m, &asked, record, Method::default()).expect("rides")
        });
        // the design and steady turns alone: a run of one sample interval
        let short = Record {
            duration: 1.0 / record.rate,
            ..record
        };
        let (design, _) = time(3, || {
            ride(&m, &asked, short, Method::default()).expect("rides")
        });
        let integration = (total - design) * 1e-6;
        println!(
            "{:<28} {:>12.1} {:>12.1} {:>14.1}",
            format!("rider, R 30 m, {name}"),
            total * 1e-3,
            design * 1e-3,
            duration / integration
        );
        let (free, _) = time(3, || {
            free_response(&m, 12.0, None, record, Method::default()).expect("runs")
        });
        println!(
            "{:<28} {:>12.1} {:>12} {:>14.1}",
            format!("free response, {name}"),
            free * 1e-3,
            "-",
            duration / (free * 1e-6)
        );
    }
}
