//! `wobble identify`: damped modes from a recorded free decay, as a modal measurement file.

use std::path::PathBuf;

use anyhow::anyhow;
use clap::Args;
use serde::Serialize;
use wobble::analysis::modes::ModeName;
use wobble::analysis::sweep::{analyse_point, SpeedModel, SpeedPoint};
use wobble::identify::history::{self, Window};
use wobble::identify::naming::{generic_names, name_modes, Naming, MAX_NAME_DISTANCE};
use wobble::identify::{identify, Identification, IdentifyError, Pole, NYQUIST_SHARE};
use wobble::measurement::{write_modal, ModalPoint};

use super::files::Output;
use super::output::{fixed, say};
use super::speeds::parse_speed;
use super::vehicle_analysis::{warn_about_speed, SpeedModelTask, VehicleArgs};
use super::Failure;

/// Smallest standard deviation written to the modal file (1/s, Hz): a record without noise
/// gives sigmas of 1e-12 or 0, and a measurement file's sigmas are > 0.
pub const SIGMA_FLOOR: f64 = 1e-9;

/// Arguments of `wobble identify`.
///
/// Reads a time history (CSV: a header with a `time` column in s and any numeric columns, one
/// row per sample, uniform sampling; `#` comments), takes the `--signal` columns over
/// [`--from`, `--to`] and identifies the damped modes they share by the matrix pencil (Hua &
/// Sarkar 1990; model order from the singular values, a constant offset allowed): each with
/// frequency (Hz), real part (1/s), damping ratio, standard deviations (Cramér–Rao at the
/// residual noise) and its share of each signal. With `--vehicle` and `--speed` each mode
/// takes the name of the nearest root of the model running straight at that speed (within 25 %
/// of the root's modulus; a name once); the others are `mode1`, `mode2`, … by frequency.
/// `--out` writes them as a modal measurement file (`speed,mode,real,frequency,real_sigma,
/// frequency_sigma`) for `wobble compare`. docs/identify.md.
#[derive(Debug, Args)]
pub struct IdentifyArgs {
    /// The time history (CSV with a `time` column, s).
    pub history: PathBuf,
    /// The columns to identify from, comma-separated (`roll_rate,steer_rate`): the modes are
    /// common to all of them.
    #[arg(long, value_delimiter = ',', required = true, value_name = "COLUMN,…")]
    pub signal: Vec<String>,
    /// Start of the window (s; default the first sample): after the input has stopped.
    #[arg(long, value_name = "T0", allow_hyphen_values = true)]
    pub from: Option<f64>,
    /// End of the window (s; default the last sample).
    #[arg(long, value_name = "T1", allow_hyphen_values = true)]
    pub to: Option<f64>,
    /// Name the modes after the nearest roots of this vehicle's model (needs `--speed`).
    #[arg(long, value_name = "VEHICLE.toml", requires = "speed")]
    pub vehicle: Option<PathBuf>,
    /// Override a number of the vehicle file: `path.to.key=value` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE", requires = "vehicle")]
    pub set: Vec<String>,
    /// The forward speed of the run (m/s), > 0: for the model's roots and the modal file.
    #[arg(long, value_parser = parse_speed, allow_hyphen_values = true)]
    pub speed: Option<f64>,
    /// Write the modes as a modal measurement file (`-`: standard output; needs `--speed`).
    #[arg(long, value_name = "MODES.csv", requires = "speed")]
    pub out: Option<PathBuf>,
    /// Print the result as JSON: `file`, `signals`, `from`, `to`, `samples`, `step`, `order`,
    /// `threshold`, `pencil`, `singular_values`, `offsets`, `noise`, `dropped`, `vehicle`,
    /// `speed`, `modes: [{mode, named, real, imag, frequency_hz, damping_ratio, real_sigma,
    /// frequency_sigma, amplitudes, phases_deg, shares, model}]`.
    #[arg(long)]
    pub json: bool,
}

/// The named roots of the model at one speed, as a [`SpeedModelTask`].
struct RootsTask(f64);

impl SpeedModelTask for RootsTask {
    type Output = Result<SpeedPoint, String>;
    fn run<M: SpeedModel>(self, model: &M) -> Self::Output {
        analyse_point(model, self.0)
            .map(|(point, _)| point)
            .map_err(|e| e.to_string())
    }
}

/// The vehicle named on the command line and its roots at the speed.
struct Model {
    name: String,
    roots: Vec<(ModeName, wobble::analysis::eigen::Complex64)>,
}

/// Loads the vehicle and analyses it at `speed` (straight running).
fn model(args: &IdentifyArgs, path: &std::path::Path, speed: f64) -> Result<Model, Failure> {
    let vehicle = VehicleArgs {
        vehicle: path.to_path_buf(),
        set: args.set.clone(),
        json: args.json,
    };
    let loaded = vehicle.load()?;
    warn_about_speed(&loaded.speed_warnings(speed));
    let point = loaded
        .with_speed_model(None, RootsTask(speed))?
        .map_err(|e| {
            Failure::analysis(anyhow!(
                "{} at {speed} m/s (straight running): {e}",
                path.display()
            ))
        })?;
    Ok(Model {
        name: loaded.name().to_string(),
        roots: point.roots.iter().map(|r| (r.name, r.value)).collect(),
    })
}

/// The failure of an identification: a window that cannot be used is bad input, no modes an
/// analysis failure.
fn identify_failure(e: IdentifyError, file: &std::path::Path, window: &Window) -> Failure {
    let at = format!(
        "{}: {} from {} s to {} s (lines {}–{})",
        file.display(),
        window.names.join(", "),
        window.start,
        window.end,
        window.lines.0,
        window.lines.1
    );
    match e {
        IdentifyError::Constant { index } => Failure::input(anyhow!(
            "{at}: {} is constant: no motion to identify",
            window.names[index - 1]
        )),
        IdentifyError::TooFewSamples { .. } | IdentifyError::Input(_) => {
            Failure::input(anyhow!("{at}: {e}"))
        }
        IdentifyError::NoMotion | IdentifyError::NoConvergence => {
            Failure::analysis(anyhow!("{at}: {e}"))
        }
    }
}

/// Runs `wobble identify`.
pub fn run(args: IdentifyArgs) -> Result<(), Failure> {
    if args.json && args.out.as_ref().is_some_and(|o| o.as_os_str() == "-") {
        return Err(Failure::input(anyhow!(
            "--out - and --json both write to standard output: give the file a name"
        )));
    }
    let out = args
        .out
        .as_ref()
        .map(|p| Output::check(p).map_err(Failure::input))
        .transpose()?;
    let history = history::read(&args.history).map_err(Failure::input)?;
    let window = history
        .window(&args.signal, args.from, args.to)
        .map_err(Failure::input)?;
    let model = match (&args.vehicle, args.speed) {
        (Some(path), Some(speed)) => Some(model(&args, path, speed)?),
        _ => None,
    };
    let id = identify(&window.signals, window.step)
        .map_err(|e| identify_failure(e, &args.history, &window))?;
    let poles: Vec<_> = id.poles.iter().map(|p| p.s).collect();
    let names = match &model {
        Some(m) => name_modes(&poles, &m.roots),
        None => generic_names(poles.len()),
    };
    if let (Some(out), Some(speed)) = (&out, args.speed) {
        let points: Vec<ModalPoint> = id
            .poles
            .iter()
            .zip(&names)
            .map(|(p, n)| ModalPoint {
                line: 0,
                speed,
                mode: n.name,
                real: p.s.re,
                frequency: p.frequency_hz(),
                real_sigma: p.real_sigma.max(SIGMA_FLOOR),
                frequency_sigma: p.frequency_sigma_hz().max(SIGMA_FLOOR),
                turn: None,
            })
            .collect();
        let comment = format!(
            "# identified by wobble identify from {} ({} over {} s to {} s, {} samples)",
            args.history.display(),
            window.names.join(", "),
            window.start,
            window.end,
            window.signals[0].len()
        );
        out.write(|w| {
            writeln!(w, "{comment}")?;
            Ok(write_modal(&points, w)?)
        })
        .map_err(Failure::input)?;
    }
    let report = Report {
        window: &window,
        id: &id,
        names: &names,
        model: model.as_ref(),
        speed: args.speed,
        out: out.as_ref().map(|o| o.to_string()),
        file: args.history.display().to_string(),
    };
    if args.json {
        let text = serde_json::to_string_pretty(&report.json()).map_err(Failure::analysis)?;
        say!("{text}");
    } else {
        report.table();
    }
    Ok(())
}

/// What the report needs.
struct Report<'a> {
    file: String,
    window: &'a Window,
    id: &'a Identification,
    names: &'a [Naming],
    model: Option<&'a Model>,
    speed: Option<f64>,
    out: Option<String>,
}

/// One mode of the JSON report.
#[derive(Serialize)]
struct ModeJson {
    mode: ModeName,
    named: bool,
    real: f64,
    imag: f64,
    frequency_hz: f64,
    damping_ratio: f64,
    real_sigma: f64,
    frequency_sigma: f64,
    amplitudes: serde_json::Map<String, serde_json::Value>,
    phases_deg: serde_json::Map<String, serde_json::Value>,
    shares: serde_json::Map<String, serde_json::Value>,
    model: Option<serde_json::Value>,
}

/// A standard deviation for the table: 4 decimals, or 1e-5 style when smaller.
fn sigma_text(v: f64) -> String {
    if v >= 1e-4 || v == 0.0 {
        format!("{v:.4}")
    } else {
        format!("{v:.0e}")
    }
}

impl Report<'_> {
    /// `values` per signal as a JSON object keyed by the signals' names.
    fn by_signal(
        &self,
        values: impl Iterator<Item = f64>,
    ) -> serde_json::Map<String, serde_json::Value> {
        self.window
            .names
            .iter()
            .cloned()
            .zip(values.map(serde_json::Value::from))
            .collect()
    }

    fn mode_json(&self, p: &Pole, n: &Naming) -> ModeJson {
        ModeJson {
            mode: n.name,
            named: n.partner.is_some(),
            real: p.s.re,
            imag: p.s.im,
            frequency_hz: p.frequency_hz(),
            damping_ratio: p.damping_ratio(),
            real_sigma: p.real_sigma,
            frequency_sigma: p.frequency_sigma_hz(),
            amplitudes: self.by_signal(p.amplitudes.iter().copied()),
            phases_deg: self.by_signal(p.phases.iter().map(|v| v.to_degrees())),
            shares: self.by_signal(p.shares.iter().copied()),
            model: n.partner.map(|(lambda, d)| {
                serde_json::json!({"real": lambda.re, "imag": lambda.im, "distance": d})
            }),
        }
    }

    fn json(&self) -> serde_json::Value {
        let id = self.id;
        serde_json::json!({
            "file": self.file,
            "signals": self.window.names,
            "from": self.window.start,
            "to": self.window.end,
            "samples": self.window.signals[0].len(),
            "step": self.window.step,
            "order": id.order,
            "threshold": id.threshold,
            "pencil": id.pencil,
            "singular_values": id.singular_values,
            "offsets": self.by_signal(id.offsets.iter().copied()),
            "noise": self.by_signal(id.noise.iter().copied()),
            "dropped": id.dropped,
            "vehicle": self.model.map(|m| m.name.clone()),
            "speed": self.speed,
            "out": self.out,
            "modes": id.poles.iter().zip(self.names).map(|(p, n)| self.mode_json(p, n)).collect::<Vec<_>>(),
        })
    }

    fn table(&self) {
        let (w, id) = (self.window, self.id);
        let samples = w.signals[0].len();
        say!(
            "{}: {} from {} s to {} s ({samples} samples at {} Hz)",
            self.file,
            w.names.join(", "),
            w.start,
            w.end,
            fixed(1.0 / w.step, 3)
        );
        say!(
            "model order {} (singular values above {:.1e} of the largest; pencil L = {})",
            id.order,
            id.threshold,
            id.pencil
        );
        match (self.model, self.speed) {
            (Some(m), Some(v)) => say!(
                "names from {} at {v} m/s: the nearest model root within {:.0} % of its modulus",
                m.name,
                100.0 * MAX_NAME_DISTANCE
            ),
            _ => say!("no vehicle: modes numbered by frequency"),
        }
        say!("");
        let shares: Vec<String> = w
            .names
            .iter()
            .map(|n| format!("{:>9}", truncate(n)))
            .collect();
        say!(
            "{:<12} {:>9} {:>8} {:>10} {:>8} {:>8}  {}  model root (distance)",
            "mode",
            "freq (Hz)",
            "±",
            "real (1/s)",
            "±",
            "damping",
            shares.join(" ")
        );
        for (p, n) in id.poles.iter().zip(self.names) {
            let shares: Vec<String> = p
                .shares
                .iter()
                .map(|s| format!("{:>8.1}%", 100.0 * s))
                .collect();
            let model = match (n.partner, n.taken, self.model) {
                (Some((lambda, d)), _, _) => format!(
                    "{}{:+.4}i ({:.1} %)",
                    fixed(lambda.re, 4),
                    lambda.im,
                    100.0 * d
                ),
                (None, Some(name), _) => format!("{name} nearer to another mode"),
                (None, None, Some(_)) => "none within range".into(),
                (None, None, None) => String::new(),
            };
            say!(
                "{:<12} {:>9.4} {:>8} {:>10.4} {:>8} {:>8.4}  {}  {model}",
                n.name.as_str(),
                p.frequency_hz(),
                sigma_text(p.frequency_sigma_hz()),
                p.s.re,
                sigma_text(p.real_sigma),
                p.damping_ratio(),
                shares.join(" ")
            );
        }
        say!("");
        let noise: Vec<String> = w
            .names
            .iter()
            .zip(&id.noise)
            .map(|(n, v)| format!("{n} {v:.3e}"))
            .collect();
        say!("residual RMS: {}", noise.join(", "));
        let d = id.dropped;
        if d.nyquist + d.negligible + d.insignificant > 0 {
            say!(
                "left out: {} above {:.0} % of the Nyquist frequency, {} negligible, {} not \
                 significant (noise)",
                d.nyquist,
                100.0 * NYQUIST_SHARE,
                d.negligible,
                d.insignificant
            );
        }
        if let Some(out) = &self.out {
            say!("wrote {out} ({} modal points)", id.poles.len());
        }
    }
}

/// A column name cut to 9 characters for a table header.
fn truncate(name: &str) -> String {
    name.chars().take(9).collect()
}
