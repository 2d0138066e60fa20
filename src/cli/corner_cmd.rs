//! `wobble corner`: steady turns over speed at one or more path radii (or roll angles).

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::anyhow;
use clap::Args;
use serde::Serialize;
use wobble::analysis::cornering::{SteadyTurn, Turn, TurnFamily, TurnStop};
use wobble::analysis::turn_table::{
    self, row, row_report, TurnReport, COLUMNS, CONVENTIONS, UNITS,
};
use wobble::model::MotorcycleModel;
use wobble::plot::{cornering_figures, render, CorneringCurve, CorneringPoint};

use super::files::check_outputs;
use super::loads_out::{self, loads_at, LoadsArgs};
use super::output::{fixed, say};
use super::speeds::{parse_speeds, Speeds};
use super::turn_args::{describe, TurnArgs};
use super::vehicle_analysis::{warn_about_speed, VehicleArgs};
use super::Failure;
use wobble::model::Loads;

/// Arguments of `wobble corner`.
///
/// Solves the steady turn at every speed and radius (or roll angle) directly: roll, steer,
/// sideslip, pitch, suspension, wheel spins, tyre slips and loads, and the steer and drive
/// torques that hold it. Speed V and radius R are those of the rear-frame origin (the ground
/// point under the rear contact in the design position): yaw rate = V / R. Each radius is
/// continued along speed; where no steady turn exists (beyond the grip limit) that radius
/// stops and the reason is printed. Sign conventions: ISO 8855 axes (x forward, y left, z up);
/// R > 0 turns left, R < 0 right; roll > 0 leans right (a left turn has roll < 0); steer angle
/// and steer torque > 0 turn the front wheel left, so a negative torque in a left turn is
/// counter-steering (docs/conventions.md).
#[derive(Debug, Args)]
pub struct CornerArgs {
    /// The vehicle (a motorcycle file).
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Speeds (m/s): `START:STOP:STEP` (STOP included) or a list `6,12,18`.
    #[arg(long, value_parser = parse_speeds, allow_hyphen_values = true)]
    speeds: Speeds,
    /// Write every steady turn as CSV (`-`: standard output; the columns are in
    /// docs/conventions.md).
    #[arg(long, value_name = "OUT.csv")]
    csv: Option<PathBuf>,
    /// Write the figures (PNG and SVG) into this directory: steer torque, roll and steer angle
    /// vs speed, one curve per radius.
    #[arg(long, value_name = "DIR")]
    plot: Option<PathBuf>,
    /// Exit 1 if any curve stopped before the last speed (the outputs still hold what was
    /// solved).
    #[arg(long)]
    strict: bool,
    /// The turns: `--radius 30,50,100` or `--lean-deg 15,30`.
    #[command(flatten)]
    turn: TurnArgs,
    #[command(flatten)]
    loads: LoadsArgs,
}

/// The loads of every steady turn solved: (turn in words, speed, loads).
fn turn_loads(
    model: &MotorcycleModel,
    families: &[TurnFamily],
) -> Result<Vec<(String, f64, Loads)>, Failure> {
    let mut out = Vec::new();
    for f in families {
        for t in &f.turns {
            out.push((label(f), t.speed, loads_at(model, &t.state, &t.inputs())?));
        }
    }
    Ok(out)
}

fn label(f: &TurnFamily) -> String {
    describe(Some(f.turn))
}

/// Runs `wobble corner`.
pub fn run(args: CornerArgs) -> Result<(), Failure> {
    let turns: Vec<Turn> = args
        .turn
        .turns(false)?
        .into_iter()
        .collect::<Option<_>>()
        .ok_or_else(|| {
            Failure::input(anyhow!(
                "a steady turn needs --radius R or --lean-deg D (not 0: straight running is \
                 `wobble trim` / `wobble sweep`)"
            ))
        })?;
    let csv = check_outputs(args.csv.as_deref(), args.plot.as_deref(), args.vehicle.json)?;
    let loads_csv = args.loads.output()?;
    let vehicle = args.vehicle.load()?;
    let model = vehicle.motorcycle("corner")?;
    for v in args.speeds.bounds() {
        warn_about_speed(&vehicle.speed_warnings(v));
    }
    let name = model.spec.name.clone();
    let families = vehicle.corner(&turns, &args.speeds.0)?;
    let path = args.vehicle.vehicle.display();
    let loads = if args.loads.loads {
        turn_loads(model, &families)?
    } else {
        Vec::new()
    };
    if let Some(out) = &loads_csv {
        let rows: Vec<(String, &Loads)> = loads
            .iter()
            .map(|(turn, speed, l)| (format!("{turn},{speed},"), l))
            .collect();
        loads_out::write_csv(out, "turn,speed,", &rows)?;
    }
    if let Some(out) = &csv {
        let turns: Vec<&[SteadyTurn]> = families.iter().map(|f| &f.turns[..]).collect();
        out.write(|w| write_csv(&turns, w))
            .map_err(Failure::input)?;
    }
    let mut written = 0;
    if let Some(dir) = &args.plot {
        written = plot(dir, &name, &families).map_err(Failure::analysis)?;
    }
    if args.vehicle.json {
        let mut value =
            serde_json::to_value(report(model, &families)).map_err(Failure::analysis)?;
        if let (true, Some(object)) = (args.loads.loads, value.as_object_mut()) {
            let rows: Vec<serde_json::Value> = loads
                .iter()
                .map(|(turn, speed, l)| serde_json::json!({"turn": turn, "speed": speed, "loads": l}))
                .collect();
            object.insert("loads".into(), rows.into());
        }
        let text = serde_json::to_string_pretty(&value).map_err(Failure::analysis)?;
        say!("{text}");
    } else {
        table(&name, &families);
        if args.loads.loads {
            loads_out::magnitudes(&loads);
        }
        if let Some(out) = &csv {
            say!("wrote {out}");
        }
        if let Some(dir) = &args.plot {
            say!("wrote {written} figure files into {}", dir.display());
        }
    }
    let stopped: Vec<&TurnFamily> = families.iter().filter(|f| f.stopped.is_some()).collect();
    for f in &stopped {
        if let Some(TurnStop { error: e, .. }) = &f.stopped {
            eprintln!(
                "warning: {path}: {}: stopped at {}: {e}",
                label(f),
                reached(f)
            );
        }
    }
    if args.strict && !stopped.is_empty() {
        return Err(Failure::analysis(anyhow!(
            "{path}: {} curve(s) stopped before the last speed (--strict)",
            stopped.len()
        )));
    }
    Ok(())
}

fn reached(f: &TurnFamily) -> String {
    f.turns.last().map_or("the first speed".into(), |t| {
        format!("{} m/s (the last speed solved)", t.speed)
    })
}

/// The CSV of the steady turns of `families`, one family after the other (the columns of
/// [`COLUMNS`]).
pub(super) fn write_csv(families: &[&[SteadyTurn]], w: &mut dyn Write) -> anyhow::Result<()> {
    Ok(turn_table::write_csv(families, w)?)
}

/// The figure curve of one family's steady `turns` under `label`.
pub(super) fn curve(label: String, turns: &[SteadyTurn]) -> CorneringCurve {
    CorneringCurve {
        label,
        points: turns
            .iter()
            .map(|t| CorneringPoint {
                speed: t.speed,
                steer_torque: t.steer_torque,
                roll_deg: t.roll.to_degrees(),
                steer_deg: t.steer.to_degrees(),
            })
            .collect(),
    }
}

fn plot(dir: &Path, vehicle: &str, families: &[TurnFamily]) -> anyhow::Result<usize> {
    let curves: Vec<CorneringCurve> = families
        .iter()
        .filter(|f| !f.turns.is_empty())
        .map(|f| curve(label(f), &f.turns))
        .collect();
    let conditions = "steady turns; R > 0 left; roll > 0 right; steer and steer torque > 0 left";
    let mut n = 0;
    for (stem, fig) in cornering_figures(vehicle, conditions, &curves) {
        n += render(&fig, dir, &stem)?.len();
    }
    Ok(n)
}

/// One steady turn as a table.
pub fn turn_table(vehicle: &str, t: &SteadyTurn) {
    say!(
        "{vehicle}  steady turn at {:.3} m/s, radius {:.3} m ({} turn)",
        t.speed,
        t.radius,
        if t.radius > 0.0 { "left" } else { "right" }
    );
    for ((name, unit), value) in COLUMNS.iter().zip(UNITS).zip(row(t)).skip(2) {
        say!("  {name:<22} {:>12} {unit}", fixed(value, 5));
    }
    say!("  {:<22} {:>12.2e}", "residual", t.residual_norm);
    say!("{CONVENTIONS}");
}

/// Where a curve stopped, as in `wobble sweep`'s `failures`.
#[derive(Serialize)]
struct StopReport {
    speed: f64,
    reason: String,
}

/// One curve of the JSON.
#[derive(Serialize)]
struct FamilyReport {
    turn: String,
    turns: Vec<TurnReport<'static>>,
    failures: Vec<StopReport>,
}

/// The JSON of `wobble corner`.
#[derive(Serialize)]
struct CornerReport<'a> {
    vehicle: &'a str,
    dof: usize,
    states: Vec<String>,
    effects: Vec<&'static str>,
    conventions: &'static str,
    families: Vec<FamilyReport>,
}

fn report<'a>(model: &'a MotorcycleModel, families: &[TurnFamily]) -> CornerReport<'a> {
    CornerReport {
        vehicle: &model.spec.name,
        dof: model.dof(),
        states: model.state_names(),
        effects: model.effect_names(),
        conventions: CONVENTIONS,
        families: families
            .iter()
            .map(|f| FamilyReport {
                turn: label(f),
                turns: f.turns.iter().map(row_report).collect(),
                failures: f
                    .stopped
                    .iter()
                    .map(|s| StopReport {
                        speed: s.speed,
                        reason: s.error.to_string(),
                    })
                    .collect(),
            })
            .collect(),
    }
}

fn table(vehicle: &str, families: &[TurnFamily]) {
    for f in families {
        say!("{vehicle}: steady turns, {}", label(f));
        say!(
            "{:>8} {:>9} {:>9} {:>9} {:>11} {:>10} {:>9} {:>9} {:>9} {:>9} {:>9}",
            "V (m/s)",
            "R (m)",
            "roll (°)",
            "steer (°)",
            "T_steer N m",
            "T_drive",
            "slip (°)",
            "Fz f (N)",
            "Fz r (N)",
            "Fy f (N)",
            "Fy r (N)"
        );
        for t in &f.turns {
            // the first 11 columns: the table's
            let v = row(t);
            say!(
                "{:>8.2} {:>9.2} {:>9.3} {:>9.3} {:>11.3} {:>10.3} {:>9.3} {:>9.1} {:>9.1} {:>9.1} {:>9.1}",
                v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10]
            );
        }
        if let Some(TurnStop { error: e, .. }) = &f.stopped {
            say!("no steady turn beyond {}: {e}", reached(f));
        }
        say!("");
    }
    say!("{CONVENTIONS}");
}
