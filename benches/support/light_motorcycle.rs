//! The light motorcycle of `vehicles/light-motorcycle.toml` for the benches.

use std::path::Path;

use wobble::model::MotorcycleModel;
use wobble::vehicle::{load, VehicleSpec};

/// The model of the vehicle file with the `--set` style `overrides`.
pub fn light_motorcycle(overrides: &[&str]) -> MotorcycleModel {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("vehicles/light-motorcycle.toml");
    let sets: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let spec = match load(&path, &sets) {
        Ok(VehicleSpec::Motorcycle(m)) => m,
        other => panic!("light motorcycle: {other:?}"),
    };
    MotorcycleModel::new(&spec).expect("model builds")
}
