//! `wobble modes`: the eigenvalues of straight running at one speed, named, with mode shapes.

use clap::Args;
use serde::Serialize;
use wobble::analysis::cornering::SteadyTurn;
use wobble::analysis::modes::ModeName;
use wobble::analysis::sweep::{Root, SpeedPoint};
use wobble::model::Loads;
use wobble::{Model, Modes};

use super::output::say;
use super::sensitivities;
use super::speeds::parse_speed;
use super::turn_args::{describe, TurnArgs};
use super::vehicle_analysis::{warn_about_speed, Loaded, VehicleArgs};
use super::Failure;

/// Arguments of `wobble modes`.
///
/// Trims the vehicle at the speed (straight running, or with `--radius` / `--lean-deg` a
/// steady turn), linearizes it and prints every eigenvalue with its mode
/// name (weave, wobble, rear-wobble, capsize, castor, bounce, pitch, front-hop, rear-hop,
/// tyre-lag, other), frequency, damping ratio, stability and the dominant coordinates of the
/// mode shape (magnitude and phase relative to steer, roll or pitch; lengths divided by the
/// wheelbase). Names at a single speed come from the shape alone; `wobble sweep` also tracks
/// them over speed.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// The vehicle; `--json` prints `dof`, `states`, `frozen_states`, `eigenvalues` (every
    /// eigenvalue, conjugates included: `real` 1/s, `imag` rad/s, `mode`, `uncertain`,
    /// `confidence`, `frequency_hz`, `damping_ratio`, `stable`, `shape`).
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Forward speed (m/s), > 0.
    #[arg(long, value_parser = parse_speed, allow_hyphen_values = true)]
    speed: f64,
    /// Also give, per named mode, ∂Re λ/∂p, ∂f/∂p and ∂ζ/∂p for these numbers of the vehicle
    /// file (dotted keys as for `--set`, comma-separated: `geometry.caster_deg,bodies.rider.mass`),
    /// analytic from the left and right eigenvectors with ∂A/∂p by central differences of the
    /// vehicle re-trimmed with the number moved by ±0.1 %. Motorcycle files.
    #[arg(long, value_name = "KEY,…", value_delimiter = ',')]
    sensitivity_params: Vec<String>,
    /// Also give, per named mode, the derivatives with respect to the primary parameter of
    /// every effect of the catalog (`wobble effects`), at its value in the file — its null
    /// where the file does not switch it on. A compliance at its null (stiffness inf, a rigid
    /// joint) gives ∂/∂(1/k), the derivative with respect to the compliance.
    #[arg(long)]
    sensitivity: bool,
    #[command(flatten)]
    turn: TurnArgs,
}

/// The operating point in words.
fn operating_words(turn: Option<&SteadyTurn>) -> String {
    match turn {
        None => describe(None),
        Some(turn) => format!(
            "steady turn R = {:.2} m, roll {:.2}°, steer {:.3}°, steer torque {:.3} N m",
            turn.radius,
            turn.roll.to_degrees(),
            turn.steer.to_degrees(),
            turn.steer_torque
        ),
    }
}

/// The loads at the operating point of a motorcycle (`None` for the benchmark bicycle): of
/// the steady turn, or of the straight-running trim at `speed`.
fn operating_loads(
    loaded: &Loaded,
    speed: f64,
    turn: Option<&SteadyTurn>,
) -> Result<Option<Loads>, Failure> {
    let Model::Motorcycle(model) = loaded.model() else {
        return Ok(None);
    };
    match turn {
        // the steady turn the modes were found about, not solved again
        Some(t) => model
            .loads(&t.state, &t.inputs())
            .map_err(Failure::analysis),
        None => Ok(loaded.loads(speed, None)?),
    }
    .map(Some)
}

/// Runs `wobble modes`.
pub fn run(args: ModesArgs) -> Result<(), Failure> {
    let loaded = args.vehicle.load()?;
    warn_about_speed(&loaded.speed_warnings(args.speed));
    let turn = args.turn.turns(true)?[0];
    let Modes { point, steady_turn } = loaded.modes(args.speed, turn)?;
    let operating = operating_words(steady_turn.as_ref());
    let mut sensitivities = sensitivities::compute(
        &args.vehicle.vehicle,
        &args.vehicle.set,
        &args.sensitivity_params,
        args.speed,
        turn,
    )?;
    if args.sensitivity {
        sensitivities.extend(sensitivities::of_effects(
            &args.vehicle.vehicle,
            &args.vehicle.set,
            args.speed,
            turn,
        )?);
    }
    if args.vehicle.json {
        let mut report = report(&loaded, &point, &operating);
        report.sensitivities = sensitivities::report(&point, &sensitivities);
        report.loads = operating_loads(&loaded, args.speed, steady_turn.as_ref())?;
        let text = serde_json::to_string_pretty(&report).map_err(Failure::input)?;
        say!("{text}");
    } else {
        table(&loaded, &point, &operating);
        sensitivities::table(&point, &sensitivities);
    }
    Ok(())
}

/// Dominant shape coordinates of `root` relative to its reference coordinate (returned first):
/// (name, magnitude, phase in degrees).
fn shape_terms(root: &Root) -> (&'static str, Vec<(&'static str, f64, f64)>) {
    root.shape.dominant(root.name, 0.1)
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

fn table(loaded: &Loaded, point: &SpeedPoint, operating: &str) {
    say!(
        "{}  {operating} at {:.3} m/s ({:.1} km/h): {} degrees of freedom, {} states",
        loaded.name(),
        point.speed,
        point.speed * 3.6,
        loaded.dof(),
        loaded.states().len()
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
        "{:<15} {:>11} {:>11} {:>9} {:>8}  {:<9} shape: magnitude∠phase relative to the coordinate in [ ]",
        "mode",
        "real (1/s)",
        "imag (1/s)",
        "freq (Hz)",
        "damping",
        "stability"
    );
    for r in &point.roots {
        let (reference, terms) = shape_terms(r);
        let shape: Vec<String> = terms
            .iter()
            .take(4)
            .map(|(c, m, p)| format!("{c} {m:.2}∠{p:.0}°"))
            .collect();
        say!(
            "{:<15} {:>11.4} {:>11.4} {:>9.4} {:>8.4}  {:<9} [{reference}] {}",
            r.label(),
            r.value.re,
            r.value.im,
            r.frequency_hz,
            r.damping_ratio,
            stability(r),
            shape.join(", ")
        );
    }
}

/// One coordinate of a mode shape relative to the reference coordinate.
#[derive(Serialize)]
struct ShapeTerm {
    coordinate: &'static str,
    magnitude: f64,
    phase_deg: f64,
}

/// One eigenvalue of the JSON (each of a conjugate pair).
#[derive(Serialize)]
struct Eigenvalue {
    real: f64,
    imag: f64,
    mode: ModeName,
    uncertain: bool,
    confidence: f64,
    frequency_hz: f64,
    damping_ratio: f64,
    stable: bool,
    shape_reference: &'static str,
    shape: Vec<ShapeTerm>,
}

/// The JSON of `wobble modes`.
#[derive(Serialize)]
struct Report<'a> {
    vehicle: &'a str,
    speed: f64,
    operating_point: &'a str,
    dof: usize,
    states: &'a [String],
    effects: &'a [&'static str],
    frozen_states: &'a [String],
    linearization_error: f64,
    eigenvalues: Vec<Eigenvalue>,
    /// The loads at the operating point (docs/loads.md); a motorcycle's only.
    #[serde(skip_serializing_if = "Option::is_none")]
    loads: Option<Loads>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    sensitivities: Vec<sensitivities::SensitivityReport<'a>>,
}

fn report<'a>(loaded: &'a Loaded, point: &'a SpeedPoint, operating: &'a str) -> Report<'a> {
    let mut eigenvalues = Vec::new();
    for r in &point.roots {
        let signs: &[f64] = if r.value.im > 0.0 {
            &[1.0, -1.0]
        } else {
            &[1.0]
        };
        for sign in signs {
            let (reference, terms) = shape_terms(r);
            eigenvalues.push(Eigenvalue {
                real: r.value.re,
                imag: sign * r.value.im,
                mode: r.name,
                uncertain: r.uncertain,
                confidence: r.confidence(),
                frequency_hz: r.frequency_hz,
                damping_ratio: r.damping_ratio,
                stable: !r.is_unstable(),
                shape_reference: reference,
                shape: terms
                    .into_iter()
                    .map(|(coordinate, magnitude, phase_deg)| ShapeTerm {
                        coordinate,
                        magnitude,
                        phase_deg,
                    })
                    .collect(),
            });
        }
    }
    Report {
        vehicle: loaded.name(),
        speed: point.speed,
        operating_point: operating,
        dof: loaded.dof(),
        states: loaded.states(),
        effects: loaded.effects(),
        frozen_states: &point.frozen,
        linearization_error: point.linearization_error,
        eigenvalues,
        sensitivities: Vec::new(),
        loads: None,
    }
}
