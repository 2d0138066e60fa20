//! `wobble compare`: a vehicle against measured eigenvalues or steady turns.

use std::path::{Path, PathBuf};

use anyhow::anyhow;
use clap::Args;
use wobble::analysis::compare::{
    compare_vehicle, model_curves, CompareError, Comparison, CriticalSpeedError, ModelCurves,
};
use wobble::measurement::{self, Measurements};
use wobble::plot::compare::CURVE_STEP;
use wobble::plot::{write_comparison, ModelVariant};

use super::files::check_directory;
use super::output::say;
use super::vehicle_analysis::VehicleArgs;
use super::Failure;

/// Arguments of `wobble compare`.
///
/// Predicts every measured quantity with the vehicle's model and pairs measured modes with
/// model modes (by name, then by the tracked branch; a measured mode with no partner is
/// reported, never paired by force). Residuals are measured − model, whitened by the stated
/// standard deviations (defaults: real part 0.2 1/s, frequency 0.05 Hz, steer torque 0.5 N m,
/// angles 0.5°). The measurement file's columns and units: docs/measurements.md.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The vehicle; `--json` prints `{chi2, n, dof, rms, per_mode: {MODE: {n, rms_real,
    /// rms_frequency, chi2}}, unpaired: [{line, speed, mode, reason}], critical_speeds:
    /// [{mode, measured, unstable_above, model, error, within_noise}], points: [{line, speed, mode, radius,
    /// quantity, measured, model, sigma, residual}], verdicts: [...]}`.
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Measurement file (CSV: modal `speed,mode,real,frequency` or cornering
    /// `speed,radius,steer_torque`; docs/measurements.md).
    pub measured: PathBuf,
    /// Write the figures (PNG and SVG) into this directory: per measured mode (and turn), or
    /// per radius of steady turns, `compare-MODE[-TURN]`: the measured points with ±1σ error
    /// bars over the model's curves, the whitened residuals beneath.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

/// Reads the measurement file; bad files are input failures.
pub fn read_measurements(path: &std::path::Path) -> Result<Measurements, Failure> {
    measurement::read::read(path).map_err(Failure::input)
}

/// The failure of a comparison: the vehicle or the measurements are bad input, else analysis.
pub fn compare_failure(e: CompareError) -> Failure {
    match e {
        CompareError::Vehicle(_) | CompareError::Unsupported(_) => Failure::input(e),
        e => Failure::analysis(e),
    }
}

/// The vehicle file `vehicle` with the `--set` overrides `set` against `measurements` (read
/// from `measured`, for the message): the comparison. A file none of whose quantities the
/// model pairs is an analysis failure.
pub fn compare_with(
    vehicle: &Path,
    set: &[String],
    measurements: &Measurements,
    measured: &Path,
) -> Result<Comparison, Failure> {
    let comparison = compare_vehicle(vehicle, set, measurements).map_err(compare_failure)?;
    if comparison.n == 0 {
        return Err(Failure::analysis(anyhow!(
            "{}: no measured quantity could be paired with the model of {}",
            measured.display(),
            vehicle.display()
        )));
    }
    Ok(comparison)
}

/// The model curves the figures draw (every [`CURVE_STEP`] m/s over the measured speeds) of
/// `vehicle` with the overrides `set` at every operating point of `measurements`.
pub fn figure_curves(
    vehicle: &Path,
    set: &[String],
    measurements: &Measurements,
) -> Result<Vec<ModelCurves>, Failure> {
    model_curves(vehicle, set, measurements, CURVE_STEP).map_err(compare_failure)
}

/// Runs `wobble compare`.
pub fn run(args: CompareArgs) -> Result<(), Failure> {
    if let Some(dir) = &args.plot {
        check_directory(dir).map_err(Failure::input)?;
    }
    let measurements = read_measurements(&args.measured)?;
    // warnings (tyre files, inertias) once, as every vehicle command prints them
    let loaded = args.vehicle.load()?;
    let comparison = compare_with(
        &args.vehicle.vehicle,
        &args.vehicle.set,
        &measurements,
        &args.measured,
    )?;
    let written = match &args.plot {
        Some(dir) => {
            let curves = figure_curves(&args.vehicle.vehicle, &args.vehicle.set, &measurements)?;
            let variant = ModelVariant {
                label: "model",
                comparison: &comparison,
                curves: &curves,
            };
            write_comparison(dir, "compare", loaded.name(), &measurements, &[variant])
                .map_err(Failure::analysis)?
        }
        None => Vec::new(),
    };
    if args.vehicle.json {
        #[derive(serde::Serialize)]
        struct Report<'a> {
            vehicle: String,
            measured: String,
            #[serde(flatten)]
            comparison: &'a Comparison,
            verdicts: Vec<String>,
        }
        let report = Report {
            vehicle: args.vehicle.vehicle.display().to_string(),
            measured: args.measured.display().to_string(),
            comparison: &comparison,
            verdicts: comparison.verdicts(),
        };
        let text = serde_json::to_string_pretty(&report).map_err(Failure::analysis)?;
        say!("{text}");
    } else {
        table(&args, &comparison);
    }
    say_written(&written);
    Ok(())
}

/// `wrote PATH` on standard error for every figure file written.
pub fn say_written(paths: &[PathBuf]) {
    for path in paths {
        eprintln!("wrote {}", path.display());
    }
}

/// The comparison as text.
pub fn table(args: &CompareArgs, c: &Comparison) {
    say!(
        "{} against {}: {} quantities paired, {} points unpaired",
        args.vehicle.vehicle.display(),
        args.measured.display(),
        c.n,
        c.unpaired.len()
    );
    say!(
        "chi2 {:.2} for {} quantities (chi2/n {:.3}, whitened RMS {:.3}; 1 is within the stated \
         noise)",
        c.chi2,
        c.n,
        c.chi2 / c.n as f64,
        c.rms
    );
    say!("");
    say!(
        "{:<16} {:>4} {:>15} {:>15} {:>10}",
        "mode",
        "n",
        "RMS real (1/s)",
        "RMS freq (Hz)",
        "chi2"
    );
    for (mode, s) in &c.per_mode {
        say!(
            "{:<16} {:>4} {:>15.4} {:>15.4} {:>10.2}",
            mode,
            s.n,
            s.rms_real,
            s.rms_frequency,
            s.chi2
        );
    }
    say!("");
    say!("where the model is outside the noise (residual = measured − model):");
    for v in c.verdicts() {
        say!("  {v}");
    }
    if !c.critical_speeds.is_empty() {
        say!("");
        say!("critical speeds (Re λ = 0):");
        for k in &c.critical_speeds {
            say!("  {:<14} {}", k.mode.as_str(), critical_words(k));
        }
    }
    if !c.unpaired.is_empty() {
        say!("");
        say!("unpaired (no model partner):");
        for u in &c.unpaired {
            say!(
                "  line {}: {} m/s {}: {}",
                u.line,
                u.speed,
                u.mode.map_or("steady turn".to_string(), |m| m.to_string()),
                u.reason
            );
        }
    }
}

/// A measured critical speed against the model's, in words: `measured 43.700 m/s (unstable
/// above), model 44.012 m/s (+0.312 m/s)` or `…, none in the model`.
pub fn critical_words(k: &CriticalSpeedError) -> String {
    let side = match (k.unstable_above, k.within_noise) {
        (true, false) => "unstable above",
        (false, false) => "stable above",
        (true, true) => "unstable above; within the noise of 0",
        (false, true) => "stable above; within the noise of 0",
    };
    match (k.model, k.error) {
        (Some(m), Some(e)) => format!(
            "measured {:.3} m/s ({side}), model {m:.3} m/s ({e:+.3} m/s)",
            k.measured
        ),
        _ => format!("measured {:.3} m/s ({side}), none in the model", k.measured),
    }
}
