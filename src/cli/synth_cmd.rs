//! `wobble synth`: a modal measurement file made from a model with noise.

use std::path::PathBuf;

use anyhow::anyhow;
use clap::Args;
use wobble::analysis::modes::ModeName;
use wobble::analysis::sweep::{sweep, SpeedModel, Sweep};
use wobble::measurement::synth::{synthesize, write_synthesized, Noise};

use super::files::Output;
use super::output::say;
use super::speeds::{parse_speeds, Speeds};
use super::turn_args::{describe, TurnArgs};
use super::vehicle_analysis::{warn_about_speed, SpeedModelTask, VehicleArgs};
use super::Failure;

/// Arguments of `wobble synth`.
///
/// Sweeps the model over `--speeds` (straight, or in the steady turn of `--radius` /
/// `--lean-deg`) and writes, for every speed and every mode of `--modes`, the root carrying that
/// name as a row of a modal measurement file (`speed,mode,real,frequency,real_sigma,
/// frequency_sigma`, m/s, -, 1/s, Hz; `radius` or `lean_deg` in a turn; docs/measurements.md),
/// with Gaussian noise of the given standard deviations from a seeded generator: the same seed
/// gives the same file. The sigma columns are the noise levels (a zero level: the default
/// sigma, 0.2 1/s and 0.05 Hz). A real root keeps frequency 0; a noisy frequency below 0 is
/// written as its magnitude. A mode missing at some speeds is left out there (stderr says
/// where); a mode missing at every speed is an error (exit 2) naming the modes present.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct SynthArgs {
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Speeds (m/s): `START:STOP:STEP` (STOP included) or a list `5,10,20`.
    #[arg(long, value_parser = parse_speeds, allow_hyphen_values = true)]
    speeds: Speeds,
    /// The modes to measure, comma-separated (`weave,wobble`; names as `wobble sweep` prints
    /// them, with a unique name: not castor, tyre-lag or other).
    #[arg(long, value_delimiter = ',', required = true, value_parser = parse_mode)]
    modes: Vec<ModeName>,
    /// Standard deviation of the noise on Re λ (1/s).
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "S",
        allow_hyphen_values = true
    )]
    noise_real: f64,
    /// Standard deviation of the noise on the frequency (Hz).
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "S",
        allow_hyphen_values = true
    )]
    noise_frequency: f64,
    /// Seed of the noise generator.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The measurement file to write (`-`: standard output).
    #[arg(long, value_name = "FILE.csv")]
    out: PathBuf,
    #[command(flatten)]
    turn: TurnArgs,
}

/// `--modes`: a mode name.
fn parse_mode(text: &str) -> Result<ModeName, String> {
    ModeName::parse(text.trim()).ok_or_else(|| {
        format!(
            "unknown mode `{}`; the modes are: {}",
            text.trim(),
            ModeName::all_names().join(", ")
        )
    })
}

/// The sweep as a [`SpeedModelTask`].
struct SweepTask<'a>(&'a [f64]);

impl SpeedModelTask for SweepTask<'_> {
    type Output = Sweep;
    fn run<M: SpeedModel>(self, model: &M) -> Sweep {
        sweep(model, self.0, &|| ())
    }
}

/// Runs `wobble synth`.
pub fn run(args: SynthArgs) -> Result<(), Failure> {
    let turn = args.turn.turns(true)?[0];
    let noise = Noise {
        real: args.noise_real,
        frequency: args.noise_frequency,
    };
    if args.vehicle.json && args.out.as_os_str() == "-" {
        return Err(Failure::input(anyhow!(
            "--out - and --json both write to standard output: give the file a name"
        )));
    }
    wobble::measurement::synth::check(&args.modes, noise)
        .map_err(|e| Failure::input(anyhow!("{}: {e}", args.vehicle.vehicle.display())))?;
    let out = Output::check(&args.out).map_err(Failure::input)?;
    let loaded = args.vehicle.load()?;
    for v in args.speeds.bounds() {
        warn_about_speed(&loaded.speed_warnings(v));
    }
    let path = args.vehicle.vehicle.display();
    let sweep = loaded.with_speed_model(turn, SweepTask(&args.speeds.0))?;
    for f in &sweep.failures {
        eprintln!("warning: {path}: left out {} m/s: {}", f.speed, f.reason);
    }
    if sweep.points.is_empty() {
        return Err(Failure::analysis(anyhow!(
            "{path}: no speed could be analysed"
        )));
    }
    let synthesized = synthesize(&sweep, &args.modes, noise, args.seed, turn)
        .map_err(|e| Failure::input(anyhow!("{path}: {e}")))?;
    for (mode, speeds) in &synthesized.missing {
        let list: Vec<String> = speeds.iter().map(|v| v.to_string()).collect();
        eprintln!(
            "warning: {path}: no root named {mode} at {} m/s ({}): left out there",
            list.join(", "),
            describe(turn)
        );
    }
    if synthesized.folded > 0 {
        eprintln!(
            "warning: {} noisy frequencies came out below 0 and were written as their \
             magnitude (the noise is large for these modes' frequencies)",
            synthesized.folded
        );
    }
    let comment = comment(&args, turn, noise);
    out.write(|w| Ok(write_synthesized(&synthesized, &comment, w)?))
        .map_err(Failure::input)?;
    let rows = synthesized.points.len();
    if args.vehicle.json {
        let report = serde_json::json!({
            "vehicle": loaded.name(),
            "out": out.to_string(),
            "rows": rows,
            "seed": args.seed,
            "missing": synthesized.missing.iter().map(|(m, v)| {
                serde_json::json!({"mode": m.as_str(), "speeds": v})
            }).collect::<Vec<_>>(),
        });
        let text = serde_json::to_string_pretty(&report).map_err(Failure::analysis)?;
        say!("{text}");
    } else {
        say!("wrote {out} ({rows} modal points, seed {})", args.seed);
    }
    Ok(())
}

/// The comment line at the top of the file: where it came from, so that it can be made again.
fn comment(
    args: &SynthArgs,
    turn: Option<wobble::analysis::cornering::Turn>,
    noise: Noise,
) -> String {
    let sets: String = args
        .vehicle
        .set
        .iter()
        .map(|s| format!(" --set {s}"))
        .collect();
    let with = if sets.is_empty() {
        String::new()
    } else {
        format!(" with{sets}")
    };
    format!(
        "synthesized by wobble synth from {}{with}, {}, noise {} 1/s on the real part and {} Hz \
         on the frequency, seed {}",
        args.vehicle.vehicle.display(),
        describe(turn),
        noise.real,
        noise.frequency,
        args.seed
    )
}
