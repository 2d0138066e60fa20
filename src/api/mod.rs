//! The library facade: a vehicle file in, every analysis of the command line out, as values.
//!
//! [`Vehicle::load`] reads a vehicle file (motorcycle or benchmark bicycle form) with
//! [`Vehicle::with`] or [`Vehicle::load_with`] for `--set`-style overrides; its methods trim,
//! analyse modes at a speed, sweep over speed, solve steady turns, simulate a manoeuvre with
//! the rider, and compare with or diagnose against a measurement file
//! ([`read_measurements`]). Every failure is an [`Error`], bad input or a failed analysis,
//! with the message the command line prints. The Python package (`python/`) is a thin layer
//! over this module.
//!
//! ```
//! use wobble::Vehicle;
//!
//! let bike = Vehicle::load("vehicles/light-motorcycle.toml")?;
//! let sweep = bike.sweep(&[10.0, 20.0, 30.0], None)?;
//! let weave = sweep.points[1].roots.iter().find(|r| r.name.to_string() == "weave").unwrap();
//! assert!(weave.frequency_hz > 1.0 && weave.frequency_hz < 4.0);
//! // the same machine with a heavier rider
//! let heavier = bike.with(&["bodies.rider.mass=100"])?;
//! assert!(heavier.trim(20.0)?.total_mass > bike.trim(20.0)?.total_mass);
//! # Ok::<(), wobble::Error>(())
//! ```

mod error;
mod vehicle;

pub use error::Error;
pub use vehicle::{
    compare_error, diagnose_error, read_measurements, simulate_error, DiagnoseOptions, Model,
    Modes, SpeedModelTask, Vehicle,
};
