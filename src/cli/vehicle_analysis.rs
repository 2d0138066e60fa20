//! The vehicle of a command: the argument group every vehicle command shares (file, `--set`,
//! `--json`), loaded through the library facade ([`wobble::Vehicle`]), its warnings printed.

use std::path::{Path, PathBuf};

use clap::Args;
pub use wobble::api::SpeedModelTask;
use wobble::model::MotorcycleModel;
pub use wobble::Model as Vehicle;

use super::Failure;

/// The vehicle file, its overrides and the output form: flattened into every vehicle command.
#[derive(Debug, Args)]
pub struct VehicleArgs {
    /// Vehicle description file (.toml, motorcycle or benchmark form).
    pub vehicle: PathBuf,
    /// Override a number of the vehicle file: `path.to.key=value` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Print the results as JSON instead of tables.
    #[arg(long)]
    pub json: bool,
}

impl VehicleArgs {
    /// Loads the vehicle with the overrides; bad files are input failures.
    pub fn load(&self) -> Result<Loaded, Failure> {
        self.load_with(&|w| eprintln!("warning: {w}"))
    }

    /// As [`VehicleArgs::load`], handing each warning to `warn` instead of printing it.
    pub fn load_with(&self, warn: &dyn Fn(&str)) -> Result<Loaded, Failure> {
        load_vehicle(&self.vehicle, &self.set, warn)
    }

    /// Loads the vehicle, which must be a motorcycle (`command` names the command for the
    /// message).
    pub fn load_motorcycle(&self, command: &str) -> Result<Box<MotorcycleModel>, Failure> {
        Ok(self.load()?.into_motorcycle(command)?)
    }
}

/// A loaded vehicle: the library facade's.
pub type Loaded = wobble::Vehicle;

/// Loads `path` with the `--set` overrides, handing each warning to `warn`; bad files are
/// input failures.
fn load_vehicle(path: &Path, set: &[String], warn: &dyn Fn(&str)) -> Result<Loaded, Failure> {
    let loaded = wobble::Vehicle::load_with(path, set)?;
    loaded.warnings().iter().for_each(|w| warn(w));
    Ok(loaded)
}

/// Prints speed warnings (see [`Loaded::speed_warnings`]) to stderr.
pub fn warn_about_speed(warnings: &[String]) {
    for w in warnings {
        eprintln!("warning: {w}");
    }
}
