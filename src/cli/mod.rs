//! Subcommands of the `wobble` binary.

mod accelerate_cmd;
mod batch;
mod compare_cmd;
mod corner_cmd;
mod diagnose_cmd;
mod effects_cmd;
mod files;
mod identify_cmd;
mod loads_out;
mod modes_cmd;
mod output;
mod sensitivities;
mod simulate_cmd;
use wobble::speeds;
mod study;
mod sweep_cmd;
mod synth_cmd;
mod threads;
mod trim_cmd;
mod turn_args;
mod tyre_cmd;
mod tyre_compare;
mod tyre_convert_cmd;
mod vehicle_analysis;

use clap::{Parser, Subcommand};

/// Exit code 1: the analysis itself failed (no trim found, …).
pub const EXIT_ANALYSIS: u8 = 1;
/// Exit code 2: bad input files or usage.
pub const EXIT_INPUT: u8 = 2;

/// An error with the exit code it should end the process with.
#[derive(Debug)]
pub struct Failure {
    /// What went wrong, with context.
    pub error: anyhow::Error,
    /// `EXIT_ANALYSIS` or `EXIT_INPUT`.
    pub code: u8,
}

impl Failure {
    /// Bad input (files, values, usage): exit code 2.
    pub fn input(error: impl Into<anyhow::Error>) -> Self {
        Failure {
            error: error.into(),
            code: EXIT_INPUT,
        }
    }

    /// The analysis did not succeed: exit code 1.
    pub fn analysis(error: impl Into<anyhow::Error>) -> Self {
        Failure {
            error: error.into(),
            code: EXIT_ANALYSIS,
        }
    }

    /// The same failure (same exit code) with `context` said before its message.
    pub fn context(self, context: String) -> Self {
        Failure {
            error: self.error.context(context),
            code: self.code,
        }
    }
}

/// wobble — motorcycle stability and eigenvalue analysis with Magic-Formula tyres.
///
/// Units are SI throughout (N, m, rad, m/s, Pa); tyre quantities are in the ISO-W (TYDEX W)
/// contact frame: x forward, y left, z up. Signs (ISO 8855): roll > 0 leans right, steer and
/// steer torque > 0 turn the front left, radius > 0 is a left turn (docs/conventions.md).
/// Exit codes: 0 ok, 1 analysis failed, 2 bad input.
#[derive(Debug, Parser)]
#[command(name = "wobble", version, about, long_about)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Evaluate, batch-evaluate, plot or describe a Magic-Formula tyre property file (.tir).
    Tyre(tyre_cmd::TyreArgs),
    /// Convert a tyre coefficient set in the Sharp–Evangelou–Limebeer 2004 / Evangelou-thesis
    /// notation (TOML) to a PAC-MC .tir file.
    TyreConvert(tyre_convert_cmd::TyreConvertArgs),
    /// Trim of a motorcycle at one speed, straight or in a steady turn: loads, sag, torques.
    Trim(trim_cmd::TrimArgs),
    /// Steady turns over speed at given path radii or roll angles: steer torque, roll, steer.
    Corner(corner_cmd::CornerArgs),
    /// Eigenvalues at one speed (straight or in a steady turn), with mode names and shapes.
    Modes(modes_cmd::ModesArgs),
    /// Eigenvalues over speed (straight or in turns): named, tracked modes, critical speeds.
    Sweep(sweep_cmd::SweepArgs),
    /// The catalog of effects (steering damper, …) a vehicle file can switch on.
    Effects(effects_cmd::EffectsArgs),
    /// A modal measurement file from the model with noise (to plant an effect and look for it).
    Synth(synth_cmd::SynthArgs),
    /// The vehicle against measured eigenvalues or steady turns: residuals, χ², where it fails.
    Compare(compare_cmd::CompareArgs),
    /// Which effect of the catalog explains the measurements: fitted, ranked, judged.
    Diagnose(diagnose_cmd::DiagnoseArgs),
    /// Fit one effect to the measurements and write the vehicle file with it.
    Fit(diagnose_cmd::FitArgs),
    /// The motorcycle in time: the PID + preview rider on circles and lane changes, slow
    /// accelerations on a circle, the free response to a steer-torque pulse (CSV, figures).
    Simulate(simulate_cmd::SimulateArgs),
    /// Damped modes from a recorded free decay (time-history CSV) as a modal measurement file.
    Identify(identify_cmd::IdentifyArgs),
    /// A study: one analysis over variants of a vehicle, with figures, summary.md and a
    /// self-contained report.html (docs/studies.md).
    Study(study::StudyArgs),
    /// Join the parts of a study run with `--shard I/N` into the unsplit study's outputs
    /// (docs/scaling.md).
    Merge(study::MergeArgs),
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Tyre(args) => tyre_cmd::run(args),
        Command::TyreConvert(args) => tyre_convert_cmd::run(args),
        Command::Trim(args) => trim_cmd::run(args),
        Command::Corner(args) => corner_cmd::run(args),
        Command::Modes(args) => modes_cmd::run(args),
        Command::Sweep(args) => sweep_cmd::run(args),
        Command::Effects(args) => effects_cmd::run(args),
        Command::Synth(args) => synth_cmd::run(args),
        Command::Compare(args) => compare_cmd::run(args),
        Command::Diagnose(args) => diagnose_cmd::run(args),
        Command::Fit(args) => diagnose_cmd::run_fit(args),
        Command::Simulate(args) => simulate_cmd::run(args),
        Command::Identify(args) => identify_cmd::run(args),
        Command::Study(args) => study::run(args),
        Command::Merge(args) => study::merge(args),
    }
}

impl From<wobble::Error> for Failure {
    fn from(e: wobble::Error) -> Self {
        let code = if e.is_input() {
            EXIT_INPUT
        } else {
            EXIT_ANALYSIS
        };
        Failure {
            error: e.into_inner(),
            code,
        }
    }
}
