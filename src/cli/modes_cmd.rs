//! `wobble modes`: the eigenvalues of straight running at one speed, named, with mode shapes.

use std::path::PathBuf;

use anyhow::anyhow;
use clap::Args;
use wobble::analysis::straight::MotorcycleStraight;
use wobble::analysis::sweep::{track, Root, SpeedModel, SpeedPoint};

use super::output::say;
use super::vehicle_analysis::{check_speed, load_vehicle, Loaded, Vehicle};
use super::Failure;

/// Arguments of `wobble modes`.
///
/// Trims the vehicle at the speed, linearizes it and prints every eigenvalue with its mode
/// name (weave, wobble, rear-wobble, capsize, castor, bounce, pitch, front-hop, rear-hop,
/// tyre-lag, other), frequency, damping ratio, stability and the dominant coordinates of the
/// mode shape (magnitude and phase relative to steer, roll or pitch; lengths divided by the
/// wheelbase). Names at a single speed come from the shape alone; `wobble sweep` also tracks
/// them over speed.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct ModesArgs {
    /// Vehicle description file (.toml, motorcycle or benchmark form).
    vehicle: PathBuf,
    /// Forward speed (m/s), > 0.
    #[arg(long)]
    speed: f64,
    /// Print JSON: `dof`, `states`, `frozen_states`, `eigenvalues` (every eigenvalue, conjugates
    /// included: `real` 1/s, `imag` rad/s, `mode`, `frequency_hz`, `damping_ratio`, `stable`,
    /// `shape`).
    #[arg(long)]
    json: bool,
    /// Override a number of the vehicle file: `path.to.key=value` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
}

/// Runs `wobble modes`.
pub fn run(args: ModesArgs) -> Result<(), Failure> {
    let loaded = load_vehicle(&args.vehicle, &args.set)?;
    check_speed("--speed", args.speed)?;
    let point = match &loaded.vehicle {
        Vehicle::Motorcycle(model) => analyse(&MotorcycleStraight::new(model), args.speed),
        Vehicle::Bicycle(bike) => analyse(bike.as_ref(), args.speed),
    }
    .map_err(|e| Failure::analysis(anyhow!("{}: {e}", args.vehicle.display())))?;
    if args.json {
        let text = serde_json::to_string_pretty(&json(&loaded, &point)).map_err(Failure::input)?;
        say!("{text}");
    } else {
        table(&loaded, &point);
    }
    Ok(())
}

/// The point at `speed` with names settled among its roots.
fn analyse<M: SpeedModel>(model: &M, speed: f64) -> Result<SpeedPoint, M::Error> {
    let (point, _) = model.analyse(speed, None)?;
    let mut points = [point];
    track(&mut points);
    let [point] = points;
    Ok(point)
}

/// Dominant shape coordinates of `root`: (name, magnitude, phase in degrees).
pub fn shape_terms(root: &Root) -> Vec<(&'static str, f64, f64)> {
    root.shape
        .dominant(root.name.reference(), 0.1)
        .into_iter()
        .map(|(c, m, p)| (c.as_str(), m, p))
        .collect()
}

fn stability(root: &Root) -> &'static str {
    if root.is_unstable() {
        "UNSTABLE"
    } else if root.is_neutral() {
        "neutral"
    } else {
        "stable"
    }
}

fn table(loaded: &Loaded, point: &SpeedPoint) {
    say!(
        "{}  straight running at {:.3} m/s ({:.1} km/h): {} degrees of freedom, {} states",
        loaded.name,
        point.speed,
        point.speed * 3.6,
        loaded.dof,
        loaded.states.len()
    );
    if !point.frozen.is_empty() {
        say!(
            "frozen states (rate identically zero, left out; e.g. a tyre file without \
             relaxation lengths): {}",
            point.frozen.join(", ")
        );
    }
    say!(
        "linearization error estimate {:.1e} (relative, h vs h/2)",
        point.linearization_error
    );
    say!("");
    say!(
        "{:<12} {:>11} {:>11} {:>9} {:>8}  {:<9} shape (magnitude, phase relative to the first)",
        "mode",
        "real (1/s)",
        "imag (1/s)",
        "freq (Hz)",
        "damping",
        "stability"
    );
    for r in &point.roots {
        let shape: Vec<String> = shape_terms(r)
            .iter()
            .take(4)
            .map(|(c, m, p)| format!("{c} {m:.2}∠{p:.0}°"))
            .collect();
        say!(
            "{:<12} {:>11.4} {:>11.4} {:>9.4} {:>8.4}  {:<9} {}",
            r.name.as_str(),
            r.value.re,
            r.value.im,
            r.frequency_hz,
            r.damping_ratio,
            stability(r),
            shape.join(", ")
        );
    }
}

fn json(loaded: &Loaded, point: &SpeedPoint) -> serde_json::Value {
    let mut eigenvalues = Vec::new();
    for r in &point.roots {
        let shape: Vec<serde_json::Value> = shape_terms(r)
            .iter()
            .map(|(c, m, p)| serde_json::json!({"coordinate": c, "magnitude": m, "phase_deg": p}))
            .collect();
        let signs: &[f64] = if r.value.im > 0.0 {
            &[1.0, -1.0]
        } else {
            &[1.0]
        };
        for sign in signs {
            eigenvalues.push(serde_json::json!({
                "real": r.value.re,
                "imag": sign * r.value.im,
                "mode": r.name.as_str(),
                "frequency_hz": r.frequency_hz,
                "damping_ratio": r.damping_ratio,
                "stable": !r.is_unstable(),
                "shape": shape,
            }));
        }
    }
    serde_json::json!({
        "vehicle": loaded.name,
        "speed": point.speed,
        "dof": loaded.dof,
        "states": loaded.states,
        "frozen_states": point.frozen,
        "linearization_error": point.linearization_error,
        "eigenvalues": eigenvalues,
    })
}
