//! The vehicle of a command: the argument group every vehicle command shares (file, `--set`,
//! `--json`), the loaded motorcycle model or benchmark bicycle with what the reports need to
//! say about it, and the one place that picks the analysis model for a vehicle kind and an
//! operating point (straight running or a steady turn).

use std::path::{Path, PathBuf};

use anyhow::anyhow;
use clap::Args;
use wobble::analysis::cornering::Turn;
use wobble::analysis::operating::speed_warnings;
use wobble::analysis::running::{BicycleStraight, MotorcycleStraight, MotorcycleTurning};
use wobble::analysis::sweep::SpeedModel;
use wobble::model::MotorcycleModel;
use wobble::vehicle::{load_with_warnings, VehicleSpec};

use super::Failure;

/// The names of the motorcycle model's reduced states, in the linearization's order.
pub fn state_names(model: &MotorcycleModel) -> Vec<String> {
    model
        .layout()
        .names()
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// The names of the effects the motorcycle model was built with.
pub fn effect_names(model: &MotorcycleModel) -> Vec<&'static str> {
    model.spec.effects.iter().map(|e| e.name).collect()
}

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
        match self.load()?.vehicle {
            Vehicle::Motorcycle(model) => Ok(model),
            Vehicle::Bicycle(_) => Err(Failure::input(anyhow!(
                "{}: a benchmark bicycle; `wobble {command}` needs a motorcycle file (tyres, \
                 suspension, drive)",
                self.vehicle.display()
            ))),
        }
    }
}

/// An analysis to run on whichever [`SpeedModel`] a vehicle and operating point call for
/// (see [`Loaded::with_speed_model`]).
pub trait SpeedModelTask {
    /// What the analysis gives.
    type Output;
    /// Runs the analysis on `model`.
    fn run<M: SpeedModel>(self, model: &M) -> Self::Output;
}

/// The model behind a vehicle file.
pub enum Vehicle {
    /// A motorcycle (`[geometry]`, tyres, suspension …): 11 DOF, 21 reduced states.
    Motorcycle(Box<MotorcycleModel>),
    /// A benchmark bicycle (`[benchmark]` form): knife-edge wheels without slip.
    Bicycle(Box<BicycleStraight>),
}

/// A loaded vehicle and its description.
pub struct Loaded {
    /// The file it came from.
    pub path: PathBuf,
    /// Name for titles (the file's `name`, else its stem).
    pub name: String,
    /// Degrees of freedom of the model.
    pub dof: usize,
    /// Names of the states of the linearization, in order.
    pub states: Vec<String>,
    /// Names of the effects the file switches on.
    pub effects: Vec<&'static str>,
    /// The model.
    pub vehicle: Vehicle,
}

/// Loads `path` with the `--set` overrides; bad files are input failures.
fn load_vehicle(path: &Path, set: &[String], warn: &dyn Fn(&str)) -> Result<Loaded, Failure> {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let loaded = load_with_warnings(path, set).map_err(Failure::input)?;
    loaded.warnings.iter().for_each(|w| warn(w));
    match loaded.spec {
        VehicleSpec::Motorcycle(spec) => {
            let model = MotorcycleModel::new(&spec).map_err(Failure::input)?;
            Ok(Loaded {
                path: path.to_path_buf(),
                name: if spec.name.is_empty() {
                    stem
                } else {
                    spec.name.clone()
                },
                dof: model.dof(),
                states: state_names(&model),
                effects: effect_names(&model),
                vehicle: Vehicle::Motorcycle(Box::new(model)),
            })
        }
        VehicleSpec::Benchmark(spec) => {
            let bike = BicycleStraight::new(&spec)
                .map_err(|e| Failure::input(anyhow::anyhow!("{}: {e}", path.display())))?;
            Ok(Loaded {
                path: path.to_path_buf(),
                name: stem,
                // rear wheel rotation, roll, steer (the paper's count)
                dof: 3,
                states: ["roll", "steer", "roll_rate", "steer_rate"]
                    .iter()
                    .map(|s| s.to_string())
                    .collect(),
                effects: spec.effects.iter().map(|e| e.name).collect(),
                vehicle: Vehicle::Bicycle(Box::new(bike)),
            })
        }
    }
}

/// Prints speed warnings (see [`Loaded::speed_warnings`]) to stderr.
pub fn warn_about_speed(warnings: &[String]) {
    for w in warnings {
        eprintln!("warning: {w}");
    }
}

impl Loaded {
    /// Why a result at `speed` (m/s) may be dubious (below the tyre model's low-speed
    /// threshold, far above its measurement speed …); none for the benchmark bicycle.
    pub fn speed_warnings(&self, speed: f64) -> Vec<String> {
        match &self.vehicle {
            Vehicle::Motorcycle(model) => speed_warnings(model, speed),
            Vehicle::Bicycle(_) => Vec::new(),
        }
    }

    /// Runs `task` on the model of this vehicle about `turn` (straight running for `None`):
    /// the one place that maps vehicle kind × operating point to an analysis model. A steady
    /// turn of a benchmark bicycle is an input failure.
    pub fn with_speed_model<T: SpeedModelTask>(
        &self,
        turn: Option<Turn>,
        task: T,
    ) -> Result<T::Output, Failure> {
        match (&self.vehicle, turn) {
            (Vehicle::Motorcycle(model), None) => Ok(task.run(&MotorcycleStraight::new(model))),
            (Vehicle::Motorcycle(model), Some(t)) => {
                Ok(task.run(&MotorcycleTurning::new(model, t)))
            }
            (Vehicle::Bicycle(bike), None) => Ok(task.run(bike.as_ref())),
            (Vehicle::Bicycle(_), Some(_)) => Err(Failure::input(anyhow!(
                "{}: steady turns need a motorcycle file (the benchmark bicycle is analysed \
                 running straight)",
                self.path.display()
            ))),
        }
    }
}
