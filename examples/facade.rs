//! The library facade in a few lines: load the light motorcycle, sweep it, solve a steady
//! turn, compare it with a measurement file and diagnose what it lacks.
//!
//! ```sh
//! cargo run --release --example facade
//! ```

use wobble::{read_measurements, DiagnoseOptions, Turn, Vehicle};

fn main() -> Result<(), wobble::Error> {
    let bike = Vehicle::load("vehicles/light-motorcycle.toml")?;
    println!(
        "{}: {} DOF, states {:?}",
        bike.name(),
        bike.dof(),
        bike.states()
    );

    // eigenvalues over speed, tracked and named, with the critical speeds
    let speeds: Vec<f64> = (10..=60).map(f64::from).collect();
    let sweep = bike.sweep(&speeds, None)?;
    for c in &sweep.critical {
        println!(
            "{} turns {} at {:.3} m/s ({:.2} Hz)",
            c.mode,
            if c.unstable_above {
                "unstable"
            } else {
                "stable"
            },
            c.speed,
            c.frequency_hz
        );
    }

    // the steer torque of a steady 50 m left turn at 12 m/s, with a heavier rider
    let heavier = bike.with(&["bodies.rider.mass=90"])?;
    for (label, vehicle) in [("as shipped", &bike), ("rider 90 kg", &heavier)] {
        let turn = vehicle.steady_turn(12.0, Turn::Radius(50.0))?;
        println!(
            "{label}: roll {:.2}°, steer torque {:.3} N m",
            turn.roll.to_degrees(),
            turn.steer_torque
        );
    }

    // the model against measurements with a frame twist it does not have
    let measured = read_measurements("studies/hidden-frame-twist/measured.csv")?;
    let comparison = bike.compare(&measured)?;
    println!(
        "as shipped: χ² = {:.1} over {} quantities",
        comparison.chi2, comparison.n
    );
    let diagnosis = bike.diagnose(
        &measured,
        &DiagnoseOptions {
            effects: vec!["frame-twist".into(), "fork-bend".into()],
            ..DiagnoseOptions::default()
        },
    )?;
    for c in &diagnosis.candidates {
        println!("{:<12} χ² {:10.1}  {:?}", c.effect, c.chi2, c.parameters);
    }
    Ok(())
}
