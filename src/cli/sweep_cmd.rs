//! `wobble sweep`: eigenvalues of straight running over a range of speeds, tracked and named,
//! with critical speeds, a long-format CSV, JSON and plots.

use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::time::Instant;

use anyhow::anyhow;
use clap::Args;
use serde::Serialize;
use wobble::analysis::cornering::Turn;
use wobble::analysis::summary::{summarize, ModeSummary, SpeedRange};
use wobble::analysis::sweep::{sweep, SpeedModel, Sweep, CSV_HEADER};
use wobble::plot::{write_tracked_sweep, write_turn_comparison};

use super::files::check_outputs;
use super::output::{fixed, say};
use super::speeds::{parse_speed, parse_speeds, Speeds};
use super::turn_args::{describe, round6, TurnArgs};
use super::vehicle_analysis::{warn_about_speed, Loaded, SpeedModelTask, VehicleArgs};
use super::Failure;

/// Arguments of `wobble sweep`.
///
/// Runs the eigen analysis of `wobble modes` at every speed (in parallel), about straight
/// running or, with `--radius` / `--lean-deg`, about steady turns (one sweep per value),
/// tracks each mode over speed by the similarity of its shape so it keeps its name through
/// crossings, and prints a summary per mode — every root that is unstable anywhere has a row,
/// a named mode's or its own — and the critical speeds where any tracked root's real part
/// crosses zero (found by root bracketing between the sweep's speeds). Speeds that cannot be
/// analysed (no trim, beyond the grip limit) are listed on stderr and in the JSON `failures`;
/// the others are kept. Exit 0 when at least one speed was analysed (1 with `--strict` if any
/// failed), 1 when none was.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct SweepArgs {
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Speeds (m/s): `START:STOP:STEP` (STOP included) or a list `5,10,20`.
    #[arg(long, value_parser = parse_speeds, allow_hyphen_values = true)]
    speeds: Speeds,
    /// Write the eigenvalues as CSV (`-`: standard output), one row per eigenvalue (one per
    /// conjugate pair, imag ≥ 0): `speed,mode,real,imag,frequency_hz,damping_ratio,branch`
    /// (m/s, -, 1/s, rad/s, Hz, -, tracked-root index), with a leading `turn` column in turns.
    #[arg(long, value_name = "OUT.csv")]
    csv: Option<PathBuf>,
    /// Write the figures (PNG and SVG) into this directory: frequency, real parts (out-of-plane
    /// and in-plane), damping ratio and root locus over speed, and a phasor diagram per named
    /// mode at `--shape-speed`.
    #[arg(long, value_name = "DIR")]
    plot: Option<PathBuf>,
    /// Speed (m/s) of the mode-shape phasor diagrams: the swept speed nearest to it
    /// [default: the middle of the range].
    #[arg(long, value_parser = parse_speed)]
    shape_speed: Option<f64>,
    /// Worker threads, at most 256 (default or 0: one per core). Results do not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// Exit 1 if any speed could not be analysed (the outputs still hold the others).
    #[arg(long)]
    strict: bool,
    #[command(flatten)]
    turn: TurnArgs,
}

/// One sweep of the run: the turn it is about and its result.
struct Run {
    turn: Option<Turn>,
    sweep: Sweep,
    seconds: f64,
}

/// The sweep as a [`SpeedModelTask`].
pub(super) struct SweepTask<'a> {
    /// The speeds (m/s).
    pub speeds: &'a [f64],
}

impl SpeedModelTask for SweepTask<'_> {
    type Output = Sweep;
    fn run<M: SpeedModel>(self, model: &M) -> Sweep {
        let bar = if std::io::stderr().is_terminal() && self.speeds.len() >= 200 {
            indicatif::ProgressBar::new(self.speeds.len() as u64)
        } else {
            indicatif::ProgressBar::hidden()
        };
        let result = sweep(model, self.speeds, &|| bar.inc(1));
        bar.finish_and_clear();
        result
    }
}

/// Runs `wobble sweep`.
pub fn run(args: SweepArgs) -> Result<(), Failure> {
    let speeds = &args.speeds.0;
    let turns = args.turn.turns(false)?;
    let csv = check_outputs(args.csv.as_deref(), args.plot.as_deref(), args.vehicle.json)?;
    let loaded = args.vehicle.load()?;
    for v in args.speeds.bounds() {
        warn_about_speed(&loaded.speed_warnings(v));
    }
    let pool = super::threads::pool(args.threads)?;
    let mut runs = Vec::with_capacity(turns.len());
    for turn in &turns {
        let start = Instant::now();
        let sweep = pool.install(|| loaded.with_speed_model(*turn, SweepTask { speeds }))?;
        runs.push(Run {
            turn: *turn,
            sweep,
            seconds: start.elapsed().as_secs_f64(),
        });
    }
    let path = args.vehicle.vehicle.display();
    let failed: Vec<String> = runs
        .iter()
        .flat_map(|r| {
            r.sweep
                .failures
                .iter()
                .map(move |f| format!("{} at {} m/s: {}", describe(r.turn), f.speed, f.reason))
        })
        .collect();
    if runs.iter().all(|r| r.sweep.points.is_empty()) {
        return Err(Failure::analysis(anyhow!(
            "{path}: no speed could be analysed:\n  {}",
            failed.join("\n  ")
        )));
    }
    let turning = turns.iter().any(|t| t.is_some());
    if let Some(out) = &csv {
        out.write(|w| write_csv(&runs, turning, w))
            .map_err(Failure::input)?;
    }
    let mut figures = 0;
    if let Some(dir) = &args.plot {
        let at = args.shape_speed.unwrap_or_else(|| {
            let [lo, hi] = args.speeds.bounds();
            0.5 * (lo + hi)
        });
        for r in &runs {
            let sub = if runs.len() > 1 {
                dir.join(slug(r.turn))
            } else {
                dir.clone()
            };
            let title = match r.turn {
                None => loaded.name().to_string(),
                Some(_) => format!("{} ({})", loaded.name(), describe(r.turn)),
            };
            figures += write_tracked_sweep(&sub, &title, &r.sweep, at)
                .map_err(Failure::analysis)?
                .len();
        }
        if runs.len() > 1 {
            figures += write_turn_comparison(dir, loaded.name(), &runs_for_plot(&runs))
                .map_err(Failure::analysis)?
                .len();
        }
    }
    if args.vehicle.json {
        let text = if runs.len() == 1 && !turning {
            serde_json::to_string_pretty(&report(&loaded, &runs[0]))
        } else {
            serde_json::to_string_pretty(&TurnsReport {
                vehicle: loaded.name(),
                turns: runs.iter().map(|r| report(&loaded, r)).collect(),
            })
        }
        .map_err(Failure::analysis)?;
        say!("{text}");
    } else {
        for r in &runs {
            if turning {
                say!("== {}", describe(r.turn));
            }
            summary(&loaded, &r.sweep, r.seconds, pool.current_num_threads());
            say!("");
        }
        if let Some(out) = &csv {
            let rows: usize = runs
                .iter()
                .flat_map(|r| &r.sweep.points)
                .map(|p| p.roots.len())
                .sum();
            say!("wrote {out} ({rows} eigenvalue rows)");
        }
        if let Some(dir) = &args.plot {
            say!("wrote {figures} figure files into {}", dir.display());
        }
    }
    for line in &failed {
        eprintln!("warning: {path}: left out {line}");
    }
    if args.strict && !failed.is_empty() {
        return Err(Failure::analysis(anyhow!(
            "{path}: {} speed(s) could not be analysed (--strict)",
            failed.len()
        )));
    }
    Ok(())
}

/// The JSON of one sweep: the vehicle, the sweep (points, branches, critical speeds,
/// failures) and its summary rows.
#[derive(Serialize)]
struct Report<'a> {
    vehicle: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    turn: Option<String>,
    dof: usize,
    states: &'a [String],
    effects: &'a [&'static str],
    frozen_states: &'a [String],
    #[serde(flatten)]
    sweep: &'a Sweep,
    summary: Vec<ModeSummary>,
}

/// The JSON of sweeps about several turns.
#[derive(Serialize)]
struct TurnsReport<'a> {
    vehicle: &'a str,
    turns: Vec<Report<'a>>,
}

fn report<'a>(loaded: &'a Loaded, run: &'a Run) -> Report<'a> {
    Report {
        vehicle: loaded.name(),
        turn: run.turn.map(|t| describe(Some(t))),
        dof: loaded.dof(),
        states: loaded.states(),
        effects: loaded.effects(),
        frozen_states: run
            .sweep
            .points
            .first()
            .map_or(&[][..], |p| p.frozen.as_slice()),
        sweep: &run.sweep,
        summary: summarize(&run.sweep),
    }
}

/// A directory name for a turn (`lean-30`, `radius-50`, `straight`).
fn slug(turn: Option<Turn>) -> String {
    match turn {
        None => "straight".into(),
        Some(Turn::Radius(r)) => format!("radius-{r}"),
        Some(Turn::Roll(phi)) => format!("lean-{}", round6(-phi.to_degrees())),
    }
}

fn runs_for_plot(runs: &[Run]) -> Vec<(String, &Sweep)> {
    runs.iter().map(|r| (describe(r.turn), &r.sweep)).collect()
}

/// The CSV: `speed,mode,real,imag,frequency_hz,damping_ratio,branch`, with a leading `turn` column
/// (`R = 50 m`, `lean 30°`, `straight running`) when the run is about steady turns.
fn write_csv(runs: &[Run], turning: bool, w: &mut dyn Write) -> anyhow::Result<()> {
    let lead = if turning { "turn," } else { "" };
    writeln!(w, "{lead}{CSV_HEADER}")?;
    for run in runs {
        let lead = if turning {
            format!("{},", describe(run.turn))
        } else {
            String::new()
        };
        write_rows(&run.sweep, &lead, w)?;
    }
    Ok(())
}

/// The sweep's CSV without a turn column (header and rows), as `wobble sweep --csv` writes it.
pub(super) fn write_points(sweep: &Sweep, lead: &str, w: &mut dyn Write) -> anyhow::Result<()> {
    writeln!(w, "{CSV_HEADER}")?;
    write_rows(sweep, lead, w)
}

/// One CSV row per root of `sweep`, each after `lead`.
fn write_rows(sweep: &Sweep, lead: &str, w: &mut dyn Write) -> anyhow::Result<()> {
    Ok(sweep.write_csv_rows(lead, w)?)
}

fn summary(loaded: &Loaded, sweep: &Sweep, seconds: f64, threads: usize) {
    let (first, last) = match (sweep.points.first(), sweep.points.last()) {
        (Some(a), Some(b)) => (a.speed, b.speed),
        _ => {
            say!("{}: no speed analysed", loaded.name());
            return;
        }
    };
    say!(
        "{}: {} speeds from {first} to {last} m/s in {:.3} s ({threads} {})",
        loaded.name(),
        sweep.points.len(),
        seconds,
        if threads == 1 { "thread" } else { "threads" }
    );
    if !sweep.failures.is_empty() {
        say!(
            "{} speed(s) could not be analysed and are left out: {}",
            sweep.failures.len(),
            sweep
                .failures
                .iter()
                .map(|f| f.speed.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let estimated: Vec<f64> = sweep
        .points
        .iter()
        .map(|p| p.linearization_error)
        .filter(|e| !e.is_nan())
        .collect();
    let worst = estimated.iter().copied().fold(0.0, f64::max);
    say!(
        "largest linearization error estimate {worst:.1e} (relative, h vs h/2; estimated at {} \
         of {} speeds)",
        estimated.len(),
        sweep.points.len()
    );
    say!("");
    say!(
        "{:<22} {:>13} {:>13} {:>17} {:>29} {:>8}  {}",
        "mode",
        "speeds (m/s)",
        "oscillating",
        "frequency (Hz)",
        "real part (1/s) first/max/last",
        "min ζ",
        "unstable (m/s)"
    );
    let rows = summarize(sweep);
    for row in &rows {
        let frequency = row
            .frequency_hz
            .map_or("-".to_string(), |(a, b)| format!("{a:.3} → {b:.3}"));
        say!(
            "{:<22} {:>13} {:>13} {:>17} {:>29} {:>8}  {}",
            row.mode,
            ranges(&[row.speeds]),
            ranges(&row.oscillating),
            frequency,
            format!(
                "{} / {} / {}",
                fixed(row.real_first, 3),
                fixed(row.real_max, 3),
                fixed(row.real_last, 3)
            ),
            fixed(row.min_damping_ratio, 3),
            if row.unstable.is_empty() {
                "-".to_string()
            } else {
                ranges(&row.unstable)
            }
        );
    }
    say!("");
    if sweep.critical.is_empty() {
        say!("critical speeds: none in {first}–{last} m/s (no tracked root changes stability)");
    } else {
        say!("critical speeds (Re λ = 0):");
        for c in &sweep.critical {
            say!(
                "  {:<22} {:>12.6} m/s  {:>8.3} Hz   {}{}",
                format!("{} [branch {}]", c.mode, c.branch),
                c.speed,
                c.frequency_hz,
                if c.unstable_above {
                    "unstable above"
                } else {
                    "stable above"
                },
                if c.refined {
                    ""
                } else {
                    " (interpolated: the model failed between the bracketing speeds)"
                }
            );
        }
    }
    let throughout: Vec<&str> = rows
        .iter()
        .filter(|r| r.unstable.len() == 1 && r.unstable[0] == r.speeds)
        .map(|r| r.mode.as_str())
        .collect();
    if !throughout.is_empty() {
        say!(
            "UNSTABLE at every speed where it exists: {}",
            throughout.join(", ")
        );
    }
}

/// Speed ranges as `5–18.5, 20–21` (`no` for none).
fn ranges(list: &[SpeedRange]) -> String {
    if list.is_empty() {
        return "no".into();
    }
    list.iter()
        .map(|r| format!("{}–{}", r.from, r.to))
        .collect::<Vec<_>>()
        .join(", ")
}
