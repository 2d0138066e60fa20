//! `wobble trim`: the straight-running equilibrium of a motorcycle at one speed.

use clap::Args;
use wobble::analysis::cornering::Turn;
use wobble::analysis::trim::{trim_report, StraightTrim};
use wobble::model::MotorcycleModel;

use super::corner_cmd::turn_table;
use super::files::{check_directory, Output};
use super::loads_out::{self, loads_at, LoadsArgs};
use super::output::{fixed, say};
use super::speeds::parse_speed;
use super::turn_args::{describe, TurnArgs};
use super::vehicle_analysis::{warn_about_speed, Loaded, VehicleArgs};
use super::Failure;
use std::path::PathBuf;
use wobble::analysis::turn_table::turn_report;
use wobble::model::{Inputs, Loads};
use wobble::plot::write_load_bars;

/// Arguments of `wobble trim`.
///
/// Solves the steady straight run at the given speed: suspension sag, pitch, wheel loads, wheel
/// spin rates, tyre slips and the drive torque that holds the speed.
#[derive(Debug, Args)]
pub struct TrimArgs {
    /// The vehicle (a motorcycle file); `--json` keys are in SI units: total_mass kg,
    /// front_fz/rear_fz N, front_sag/rear_sag m, pitch_deg, drive_torque N m, ….
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Forward speed over the ground (m/s), > 0.
    #[arg(long, value_parser = parse_speed, allow_hyphen_values = true)]
    speed: f64,
    #[command(flatten)]
    turn: TurnArgs,
    #[command(flatten)]
    loads: LoadsArgs,
    /// With `--loads`: write the `loads` figure (PNG and SVG) into this directory, the force
    /// and moment components of every joint, tyre and bearing as bars.
    #[arg(long, value_name = "DIR", requires = "loads")]
    plot: Option<PathBuf>,
}

/// `wobble trim --radius R | --lean-deg D`: the steady turn at the speed.
fn steady(
    args: &TrimArgs,
    vehicle: &Loaded,
    turn: Turn,
    csv: Option<&Output>,
) -> Result<(), Failure> {
    let model = vehicle.motorcycle("trim")?;
    let t = vehicle.steady_turn(args.speed, turn)?;
    let loads = loads_of(args, model, (&t.state, &t.inputs()), Some(turn), csv)?;
    if args.vehicle.json {
        say_json(&turn_report(model, &t), loads.as_ref())?;
    } else {
        turn_table(&model.spec.name, &t);
        if let Some(l) = &loads {
            loads_out::table(l);
        }
    }
    Ok(())
}

/// With `--loads`: the loads at the state `(x, inputs)` of straight running or `turn` (written
/// to `--loads-csv` and drawn into `--plot` if given).
fn loads_of(
    args: &TrimArgs,
    model: &MotorcycleModel,
    (x, inputs): (&[f64], &Inputs),
    turn: Option<Turn>,
    csv: Option<&Output>,
) -> Result<Option<Loads>, Failure> {
    if !args.loads.loads {
        return Ok(None);
    }
    let loads = loads_at(model, x, inputs)?;
    if let Some(out) = csv {
        loads_out::write_csv(out, "", &[(String::new(), &loads)])?;
    }
    if let Some(dir) = &args.plot {
        let title = format!(
            "{}, {} at {} m/s",
            model.spec.name,
            describe(turn),
            args.speed
        );
        for path in write_load_bars(&title, &loads, dir).map_err(Failure::analysis)? {
            eprintln!("wrote {}", path.display());
        }
    }
    Ok(Some(loads))
}

/// The JSON `report`, with `loads` when given.
fn say_json(report: &impl serde::Serialize, loads: Option<&Loads>) -> Result<(), Failure> {
    let mut value = serde_json::to_value(report).map_err(Failure::analysis)?;
    if let (Some(l), Some(object)) = (loads, value.as_object_mut()) {
        object.insert(
            "loads".into(),
            serde_json::to_value(l).map_err(Failure::analysis)?,
        );
    }
    let text = serde_json::to_string_pretty(&value).map_err(Failure::analysis)?;
    say!("{text}");
    Ok(())
}

/// Runs `wobble trim`.
pub fn run(args: TrimArgs) -> Result<(), Failure> {
    let csv = args.loads.output()?;
    if let Some(dir) = &args.plot {
        check_directory(dir).map_err(Failure::input)?;
    }
    let vehicle = args.vehicle.load()?;
    let model = vehicle.motorcycle("trim")?;
    warn_about_speed(&vehicle.speed_warnings(args.speed));
    if let Some(turn) = args.turn.turns(true)?[0] {
        return steady(&args, &vehicle, turn, csv.as_ref());
    }
    let trim = vehicle.trim(args.speed)?;
    let loads = loads_of(
        &args,
        model,
        (&trim.state, &trim.inputs()),
        None,
        csv.as_ref(),
    )?;
    if args.vehicle.json {
        say_json(&trim_report(model, &trim), loads.as_ref())?;
    } else {
        table(model, &trim);
        if let Some(l) = &loads {
            loads_out::table(l);
        }
    }
    Ok(())
}

fn table(model: &MotorcycleModel, t: &StraightTrim) {
    let weight = t.total_mass * model.spec.gravity;
    say!(
        "{}  straight running at {:.3} m/s ({:.1} km/h)",
        model.spec.name,
        t.speed,
        t.speed * 3.6
    );
    say!(
        "total mass     {:>10.2} kg   weight {:.1} N   CG x {:.4} m  z {:.4} m",
        t.total_mass,
        weight,
        t.cg[0],
        t.cg[2]
    );
    say!("");
    say!("                     front        rear");
    say!(
        "load Fz (N)     {:>10.1}  {:>10.1}   front share {:.2} %",
        t.front_fz,
        t.rear_fz,
        100.0 * t.front_fz / (t.front_fz + t.rear_fz)
    );
    say!(
        "sag (mm)        {:>10.1}  {:>10.1}   fork / shock travel from full extension (of {:.0} / {:.0})",
        1e3 * t.front_sag,
        1e3 * t.rear_sag,
        1e3 * model.fork.travel,
        1e3 * model.shock.travel
    );
    say!(
        "kappa (-)       {:>10}  {:>10}",
        fixed(t.front_slips.kappa, 5),
        fixed(t.rear_slips.kappa, 5)
    );
    say!(
        "alpha (deg)     {:>10}  {:>10}",
        fixed(t.front_slips.alpha.to_degrees(), 4),
        fixed(t.rear_slips.alpha.to_degrees(), 4)
    );
    say!(
        "Fx (N)          {:>10}  {:>10}",
        fixed(t.front_fx_my.0, 2),
        fixed(t.rear_fx_my.0, 2)
    );
    say!(
        "My (N m)        {:>10}  {:>10}",
        fixed(t.front_fx_my.1, 3),
        fixed(t.rear_fx_my.1, 3)
    );
    say!("");
    say!(
        "pitch          {:>10.4} deg (+ nose down)",
        t.pitch.to_degrees()
    );
    say!("drive torque   {:>10.3} N m", t.drive_torque);
    say!(
        "residual       {:>10.2e}   ({} Newton iterations, {} continuation steps)",
        t.residual_norm,
        t.iterations,
        t.steps
    );
}
