//! wobble: motorcycle stability and eigenvalue analysis with Magic-Formula tyres.
//!
//! Data flow (docs in `../shared/DESIGN.md`): files → [`vehicle`] specs → models → analyses →
//! reports. [`tyre`] reads `.tir` files and evaluates the Magic Formula; [`multibody`] is the
//! vehicle-agnostic rigid-body tree; [`plot`] draws result structs; [`identify`] gets modes
//! from measured time histories (free decays).
//!
//! Start at [`Vehicle`] (the facade, [`api`]): load a vehicle file, then trim, sweep, corner,
//! simulate, compare and diagnose it.

#![warn(missing_docs)]

pub mod analysis;
pub mod api;
pub mod identify;
pub mod input_file;
pub mod measurement;
pub mod model;
pub mod multibody;
pub mod plot;
pub mod sim;
pub mod speeds;
pub mod study_file;
pub mod tyre;
pub mod vehicle;

pub use analysis::cornering::Turn;
pub use api::{read_measurements, DiagnoseOptions, Error, Model, Modes, Vehicle};
pub use sim::plan::{Asked, Maneuver};
