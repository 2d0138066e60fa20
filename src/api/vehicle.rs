//! [`Vehicle`]: a vehicle file loaded with its overrides, and every analysis of it.

use std::path::{Path, PathBuf};

use anyhow::anyhow;

use super::Error;
use crate::analysis::compare::{compare_vehicle, CompareError, Comparison};
use crate::analysis::cornering::{
    describe, steady_turn, turn_families, SteadyTurn, Turn, TurnFamily,
};
use crate::analysis::diagnose::{diagnose, DiagnoseError, Diagnosis, Tolerance};
use crate::analysis::operating::speed_warnings;
use crate::analysis::running::{BicycleStraight, MotorcycleStraight, MotorcycleTurning};
use crate::analysis::sweep::{analyse_point, sweep, SpeedModel, SpeedPoint, Sweep};
use crate::analysis::trim::{straight_trim, StraightTrim, TrimError};
use crate::measurement::Measurements;
use crate::model::{Loads, MotorcycleModel};
use crate::sim::maneuver::SimError;
use crate::sim::plan::{simulate, Asked, Simulation, Spelling};
use crate::vehicle::{load_with_warnings, VehicleSpec};

/// The model behind a vehicle file.
pub enum Model {
    /// A motorcycle (`[geometry]`, tyres, suspension …): 11 DOF and up with effects.
    Motorcycle(Box<MotorcycleModel>),
    /// A benchmark bicycle (`[benchmark]` form): knife-edge wheels without slip, analysed
    /// running straight.
    Bicycle(Box<BicycleStraight>),
}

/// An analysis to run on whichever [`SpeedModel`] a vehicle and operating point call for
/// (see [`Vehicle::with_speed_model`]).
pub trait SpeedModelTask {
    /// What the analysis gives.
    type Output;
    /// Runs the analysis on `model`.
    fn run<M: SpeedModel>(self, model: &M) -> Self::Output;
}

/// The eigen analysis at one operating point ([`Vehicle::modes`]).
#[derive(Debug, Clone)]
pub struct Modes {
    /// The roots at the speed, named (as a sweep through the speed names them), with their
    /// shapes.
    pub point: SpeedPoint,
    /// The steady turn the analysis is about (`None`: straight running).
    pub steady_turn: Option<SteadyTurn>,
}

/// How a diagnosis is run ([`Vehicle::diagnose`]); the default tries every catalog effect of
/// the vehicle's form once, without steps or tolerances.
#[derive(Debug, Clone, Default)]
pub struct DiagnoseOptions {
    /// The candidate effects (names of the catalog, `wobble effects`); empty: all.
    pub effects: Vec<String>,
    /// Add up to this many effects one at a time, each while the best remaining one is
    /// significant (0: rank the candidates only).
    pub steps: usize,
    /// Tolerances of the vehicle as built, `KEY=DELTA` in the key's unit or `KEY=P%` of its
    /// value (as `--tolerance` takes them).
    pub tolerances: Vec<String>,
}

/// A vehicle file loaded with its overrides: the model, its name, degrees of freedom, states
/// and effects, and what the loader warned about.
///
/// Every analysis of the command line is a method: [`trim`](Vehicle::trim),
/// [`steady_turn`](Vehicle::steady_turn), [`modes`](Vehicle::modes),
/// [`sweep`](Vehicle::sweep), [`corner`](Vehicle::corner), [`loads`](Vehicle::loads),
/// [`simulate`](Vehicle::simulate), [`compare`](Vehicle::compare) and
/// [`diagnose`](Vehicle::diagnose). Units are SI (m, kg, s, rad, N); signs follow ISO 8855
/// (roll > 0 leans right, steer > 0 turns the front left, a radius > 0 is a left turn).
///
/// ```
/// // the Whipple bicycle benchmark at 5 m/s: the weave of Table 2 of Meijaard et al. (2007)
/// let bike = wobble::Vehicle::load("vehicles/whipple-benchmark.toml")?;
/// let modes = bike.modes(5.0, None)?;
/// let weave = modes.point.roots.iter().find(|r| r.name.to_string() == "weave").unwrap();
/// assert!((weave.value.re - -0.775_341_882_195_85).abs() < 1e-12);
/// assert!((weave.value.im - 4.464_867_713_788_23).abs() < 1e-12);
/// # Ok::<(), wobble::Error>(())
/// ```
pub struct Vehicle {
    path: PathBuf,
    overrides: Vec<String>,
    name: String,
    dof: usize,
    states: Vec<String>,
    effects: Vec<&'static str>,
    warnings: Vec<String>,
    model: Model,
}

impl Vehicle {
    /// Loads the vehicle file at `path` (motorcycle or benchmark form). A file that cannot be
    /// read or is not a valid vehicle is an [`Error::Input`] naming the file, line and problem.
    pub fn load(path: impl AsRef<Path>) -> Result<Vehicle, Error> {
        Vehicle::load_with(path, &[])
    }

    /// Loads `path` with `overrides`: `path.to.key=value`, as `--set` takes them
    /// (`bodies.rider.mass=90`, `effects.frame-twist.stiffness=34100`).
    pub fn load_with(path: impl AsRef<Path>, overrides: &[String]) -> Result<Vehicle, Error> {
        let path = path.as_ref();
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let loaded = load_with_warnings(path, overrides).map_err(Error::input)?;
        let (name, dof, states, effects, model) = match loaded.spec {
            VehicleSpec::Motorcycle(spec) => {
                let model = MotorcycleModel::new(&spec).map_err(Error::input)?;
                let name = if spec.name.is_empty() {
                    stem
                } else {
                    spec.name.clone()
                };
                let (states, effects) = (model.state_names(), model.effect_names());
                (
                    name,
                    model.dof(),
                    states,
                    effects,
                    Model::Motorcycle(Box::new(model)),
                )
            }
            VehicleSpec::Benchmark(spec) => {
                let bike = BicycleStraight::new(&spec)
                    .map_err(|e| Error::input(anyhow!("{}: {e}", path.display())))?;
                let states = ["roll", "steer", "roll_rate", "steer_rate"]
                    .iter()
                    .map(|s| s.to_string())
                    .collect();
                let effects = spec.effects.iter().map(|e| e.name).collect();
                // rear wheel rotation, roll, steer (the benchmark paper's count)
                (stem, 3, states, effects, Model::Bicycle(Box::new(bike)))
            }
        };
        Ok(Vehicle {
            path: path.to_path_buf(),
            overrides: overrides.to_vec(),
            name,
            dof,
            states,
            effects,
            warnings: loaded.warnings,
            model,
        })
    }

    /// The same file loaded again with `overrides` added after this vehicle's own (a later
    /// override of a key wins).
    pub fn with<S: AsRef<str>>(&self, overrides: &[S]) -> Result<Vehicle, Error> {
        let mut all = self.overrides.clone();
        all.extend(overrides.iter().map(|s| s.as_ref().to_string()));
        Vehicle::load_with(&self.path, &all)
    }

    /// The vehicle file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The overrides it was loaded with (`KEY=VALUE`).
    pub fn overrides(&self) -> &[String] {
        &self.overrides
    }

    /// Name for titles (the file's `name`, else its stem).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Degrees of freedom of the model.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Names of the states of the linearization, in order.
    pub fn states(&self) -> &[String] {
        &self.states
    }

    /// Names of the effects the file switches on.
    pub fn effects(&self) -> &[&'static str] {
        &self.effects
    }

    /// What the loader warned about (absent tyre coefficient groups, inertias that break the
    /// triangle inequality …), in file order; the library does not print them.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The motorcycle model; a benchmark bicycle is an [`Error::Input`] saying that `what`
    /// (`trim`, `corner` …) needs a motorcycle file.
    pub fn motorcycle(&self, what: &str) -> Result<&MotorcycleModel, Error> {
        match &self.model {
            Model::Motorcycle(model) => Ok(model),
            Model::Bicycle(_) => Err(Error::input(anyhow!(
                "{}: a benchmark bicycle; `wobble {what}` needs a motorcycle file (tyres, \
                 suspension, drive)",
                self.path.display()
            ))),
        }
    }

    /// The motorcycle model, consumed; a benchmark bicycle is an [`Error::Input`] as for
    /// [`Vehicle::motorcycle`].
    pub fn into_motorcycle(self, what: &str) -> Result<Box<MotorcycleModel>, Error> {
        self.motorcycle(what)?;
        match self.model {
            Model::Motorcycle(model) => Ok(model),
            Model::Bicycle(_) => Err(Error::input(anyhow!(
                "{}: not a motorcycle",
                self.path.display()
            ))),
        }
    }

    /// Why a result at `speed` (m/s) may be dubious (below the tyre model's low-speed
    /// threshold, far above its measurement speed …); none for the benchmark bicycle.
    pub fn speed_warnings(&self, speed: f64) -> Vec<String> {
        match &self.model {
            Model::Motorcycle(model) => speed_warnings(model, speed),
            Model::Bicycle(_) => Vec::new(),
        }
    }

    /// Runs `task` on the model of this vehicle about `turn` (straight running for `None`):
    /// the one place that maps vehicle kind × operating point to an analysis model. A steady
    /// turn of a benchmark bicycle is an [`Error::Input`].
    pub fn with_speed_model<T: SpeedModelTask>(
        &self,
        turn: Option<Turn>,
        task: T,
    ) -> Result<T::Output, Error> {
        match (&self.model, turn) {
            (Model::Motorcycle(model), None) => Ok(task.run(&MotorcycleStraight::new(model))),
            (Model::Motorcycle(model), Some(t)) => Ok(task.run(&MotorcycleTurning::new(model, t))),
            (Model::Bicycle(bike), None) => Ok(task.run(bike.as_ref())),
            (Model::Bicycle(_), Some(_)) => Err(Error::input(anyhow!(
                "{}: steady turns need a motorcycle file (the benchmark bicycle is analysed \
                 running straight)",
                self.path.display()
            ))),
        }
    }

    /// The straight-running trim at `speed` (m/s, > 0): loads, sag, pitch, slips and the drive
    /// torque that holds the speed. A speed that is not finite and > 0 is an
    /// [`Error::Input`]; a speed with no trim an [`Error::Analysis`].
    pub fn trim(&self, speed: f64) -> Result<StraightTrim, Error> {
        let model = self.motorcycle("trim")?;
        straight_trim(model, speed).map_err(|e| match e {
            TrimError::InvalidSpeed(_) => Error::input(e),
            e => Error::analysis(anyhow!("{}: {e}", self.path.display())),
        })
    }

    /// The steady turn `turn` at `speed` (m/s): roll, steer, steer torque, tyre forces.
    pub fn steady_turn(&self, speed: f64, turn: Turn) -> Result<SteadyTurn, Error> {
        let model = self.motorcycle("trim")?;
        check_speeds(&[speed])?;
        steady_turn(model, speed, turn)
            .map_err(|e| Error::analysis(anyhow!("{}: {e}", self.path.display())))
    }

    /// The loads at the straight-running trim at `speed` (m/s; `turn: None`) or the steady turn
    /// `turn`: every joint's wrench, the tyre contacts, the shock, the steering-head bearings
    /// (docs/loads.md).
    pub fn loads(&self, speed: f64, turn: Option<Turn>) -> Result<Loads, Error> {
        let model = self.motorcycle("trim")?;
        let (state, inputs) = match turn {
            None => {
                let trim = self.trim(speed)?;
                (trim.state.clone(), trim.inputs())
            }
            Some(t) => {
                let turn = self.steady_turn(speed, t)?;
                (turn.state.clone(), turn.inputs())
            }
        };
        model.loads(&state, &inputs).map_err(Error::analysis)
    }

    /// The eigenvalues and mode shapes at `speed` (m/s) about straight running (`turn: None`)
    /// or a steady turn, named as a sweep through that speed names them.
    pub fn modes(&self, speed: f64, turn: Option<Turn>) -> Result<Modes, Error> {
        struct Task(f64);
        impl SpeedModelTask for Task {
            type Output = Result<Modes, String>;
            fn run<M: SpeedModel>(self, model: &M) -> Self::Output {
                let (point, warm) = analyse_point(model, self.0).map_err(|e| e.to_string())?;
                let steady_turn = model.steady_turn(&warm).cloned();
                Ok(Modes { point, steady_turn })
            }
        }
        check_speeds(&[speed])?;
        self.with_speed_model(turn, Task(speed))?.map_err(|e| {
            Error::analysis(anyhow!("{} ({}): {e}", self.path.display(), describe(turn)))
        })
    }

    /// The eigenvalues at every one of `speeds` (m/s) about straight running or the steady
    /// turn `turn`, tracked over speed and named, with the critical speeds. Runs on the
    /// current rayon pool. Speeds that cannot be analysed are in [`Sweep::failures`]; when
    /// none could be, the sweep is an [`Error::Analysis`] listing why.
    pub fn sweep(&self, speeds: &[f64], turn: Option<Turn>) -> Result<Sweep, Error> {
        struct Task<'a>(&'a [f64]);
        impl SpeedModelTask for Task<'_> {
            type Output = Sweep;
            fn run<M: SpeedModel>(self, model: &M) -> Sweep {
                sweep(model, self.0, &|| {})
            }
        }
        check_speeds(speeds)?;
        let swept = self.with_speed_model(turn, Task(speeds))?;
        if swept.points.is_empty() {
            return Err(Error::analysis(anyhow!(
                "{}: no speed could be analysed ({}):\n  {}",
                self.path.display(),
                describe(turn),
                swept
                    .failures
                    .iter()
                    .map(|f| format!("at {} m/s: {}", f.speed, f.reason))
                    .collect::<Vec<_>>()
                    .join("\n  ")
            )));
        }
        Ok(swept)
    }

    /// The steady turns of each of `turns` at every one of `speeds` (m/s): one curve per turn,
    /// each stopping at its first speed with no steady turn ([`TurnFamily::stopped`]). When no
    /// curve has a single turn, an [`Error::Analysis`].
    pub fn corner(&self, turns: &[Turn], speeds: &[f64]) -> Result<Vec<TurnFamily>, Error> {
        let model = self.motorcycle("corner")?;
        check_speeds(speeds)?;
        if turns.is_empty() {
            return Err(Error::input(anyhow!(
                "a steady-turn curve needs at least one turn (a radius or a lean)"
            )));
        }
        let families = turn_families(model, turns, speeds);
        if families.iter().all(|f| f.turns.is_empty()) {
            let why = families
                .iter()
                .filter_map(|f| f.stopped.as_ref().map(|s| s.error.to_string()))
                .collect::<Vec<_>>()
                .join("; ");
            return Err(Error::analysis(anyhow!(
                "{}: no steady turn at any speed asked for: {why}",
                self.path.display()
            )));
        }
        Ok(families)
    }

    /// The simulation `asked` for (a manoeuvre ridden by the PID + preview rider, or the free
    /// response), its settings checked first (bad ones are [`Error::Input`]).
    pub fn simulate(&self, asked: &Asked) -> Result<Simulation, Error> {
        let plan = asked.check(Spelling::Key).map_err(simulate_error)?;
        let model = self.motorcycle("simulate")?;
        simulate(model, &plan).map_err(simulate_error)
    }

    /// The model against `measurements` (modal points or steady turns; [`read_measurements`]):
    /// residuals, χ², per-mode statistics, critical-speed errors and verdicts. A file none of
    /// whose quantities the model pairs is an [`Error::Analysis`].
    pub fn compare(&self, measurements: &Measurements) -> Result<Comparison, Error> {
        let comparison =
            compare_vehicle(&self.path, &self.overrides, measurements).map_err(compare_error)?;
        if comparison.n == 0 {
            return Err(Error::analysis(anyhow!(
                "{}: no measured quantity could be paired with the model of {}",
                measurements.file.display(),
                self.path.display()
            )));
        }
        Ok(comparison)
    }

    /// Which missing physical effect explains `measurements` best: every candidate effect
    /// added and fitted, ranked by the χ² it leaves, then (with `options.steps`) effects added
    /// one at a time while significant.
    pub fn diagnose(
        &self,
        measurements: &Measurements,
        options: &DiagnoseOptions,
    ) -> Result<Diagnosis, Error> {
        let tolerances = options
            .tolerances
            .iter()
            .map(|t| Tolerance::parse(t, &self.path, &self.overrides))
            .collect::<Result<Vec<_>, _>>()
            .map_err(diagnose_error)?;
        diagnose(
            &self.path,
            &self.overrides,
            measurements,
            &options.effects,
            options.steps,
            &tolerances,
        )
        .map_err(diagnose_error)
    }
}

/// Reads a measurement file (modal points or steady turns, CSV; docs/measurements.md); a bad
/// file is an [`Error::Input`] naming the file, line and column.
pub fn read_measurements(path: impl AsRef<Path>) -> Result<Measurements, Error> {
    crate::measurement::read::read(path.as_ref()).map_err(Error::input)
}

/// The error of a comparison: the vehicle or the measurements are bad input, else analysis.
pub fn compare_error(e: CompareError) -> Error {
    match e {
        CompareError::Vehicle(_) | CompareError::Unsupported(_) => Error::input(e),
        e => Error::analysis(e),
    }
}

/// The error of a diagnosis: a bad vehicle, effect name or tolerance is bad input, else
/// analysis.
pub fn diagnose_error(e: DiagnoseError) -> Error {
    match e {
        DiagnoseError::Compare(e) => compare_error(e),
        DiagnoseError::Effect(_) => Error::input(e),
        DiagnoseError::NothingPaired => Error::analysis(e),
    }
}

/// The error of a simulation: bad settings are input, the rest analysis.
pub fn simulate_error(e: SimError) -> Error {
    match e {
        SimError::Settings(_) => Error::input(e),
        e => Error::analysis(e),
    }
}

/// Speeds must be given, finite and > 0 (m/s), as `--speeds` takes them.
fn check_speeds(speeds: &[f64]) -> Result<(), Error> {
    crate::speeds::check_speeds(speeds).map_err(|e| Error::input(anyhow!(e)))
}
