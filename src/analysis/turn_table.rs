//! A steady turn as a row of a table: the columns of `wobble corner --csv`, their units, and
//! the CSV writer.

use std::io::Write;

use std::collections::BTreeMap;

use super::cornering::SteadyTurn;
use crate::model::MotorcycleModel;

/// The CSV columns (units in [`UNITS`]).
pub const COLUMNS: [&str; 23] = [
    "speed",
    "radius",
    "roll_deg",
    "steer_deg",
    "steer_torque",
    "drive_torque",
    "sideslip_deg",
    "front_fz",
    "rear_fz",
    "front_fy",
    "rear_fy",
    "yaw_rate",
    "lateral_acceleration",
    "pitch_deg",
    "front_camber_deg",
    "rear_camber_deg",
    "front_alpha_deg",
    "rear_alpha_deg",
    "front_kappa",
    "rear_kappa",
    "front_fx",
    "rear_fx",
    "front_mz",
];

/// Units of [`COLUMNS`].
pub const UNITS: [&str; 23] = [
    "m/s", "m", "deg", "deg", "N m", "N m", "deg", "N", "N", "N", "N", "rad/s", "m/s^2", "deg",
    "deg", "deg", "deg", "deg", "-", "-", "N", "N", "N m",
];

/// The values of `t` in the order of [`COLUMNS`] (angles in degrees).
pub fn row(t: &SteadyTurn) -> [f64; 23] {
    [
        t.speed,
        t.radius,
        t.roll.to_degrees(),
        t.steer.to_degrees(),
        t.steer_torque,
        t.drive_torque,
        t.sideslip.to_degrees(),
        t.front.fz,
        t.rear.fz,
        t.front.fy,
        t.rear.fy,
        t.yaw_rate,
        t.lateral_acceleration(),
        t.pitch.to_degrees(),
        t.front.camber.to_degrees(),
        t.rear.camber.to_degrees(),
        t.front.alpha.to_degrees(),
        t.rear.alpha.to_degrees(),
        t.front.kappa,
        t.rear.kappa,
        t.front.fx,
        t.rear.fx,
        t.front.mz,
    ]
}

/// The CSV of the steady turns of `families`, one family after the other (the columns of
/// [`COLUMNS`]), numbers in the shortest form that reads back to the same `f64`: what
/// `wobble corner --csv` writes.
pub fn write_csv(families: &[&[SteadyTurn]], w: &mut dyn Write) -> std::io::Result<()> {
    writeln!(w, "{}", COLUMNS.join(","))?;
    let mut buffer = ryu::Buffer::new();
    for turns in families {
        for t in turns.iter() {
            let mut line = String::with_capacity(400);
            for (k, x) in row(t).iter().enumerate() {
                if k > 0 {
                    line.push(',');
                }
                line.push_str(buffer.format(*x));
            }
            writeln!(w, "{line}")?;
        }
    }
    Ok(())
}

/// Sign conventions, printed in `--help` and in the plots (docs/conventions.md).
pub const CONVENTIONS: &str = "ISO 8855 axes (x forward, y left, z up). Radius R > 0 is a left \
turn (yaw rate > 0), R < 0 a right turn. Roll > 0 leans right, so a left turn has roll < 0. \
Steer angle > 0 turns the front wheel left. Steer torque > 0 is the rider turning the \
handlebar to the left (about the steer axis); a negative torque in a left turn is \
counter-steering. Sideslip > 0: the rear-frame origin moves to the left of the heading.";

/// One steady turn as JSON: keyed by [`COLUMNS`] (the CSV's columns and units), with the
/// vehicle, the residual and the conventions when it stands alone.
#[derive(Debug, Clone, serde::Serialize)]
pub struct TurnReport<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    vehicle: Option<&'a str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    dof: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    states: Option<Vec<String>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    effects: Option<Vec<&'static str>>,
    #[serde(flatten)]
    columns: BTreeMap<&'static str, f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    residual_norm: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    conventions: Option<&'static str>,
}

/// One steady turn of `model` as JSON, standing alone (`wobble trim --radius`).
pub fn turn_report<'a>(model: &'a MotorcycleModel, t: &SteadyTurn) -> TurnReport<'a> {
    TurnReport {
        vehicle: Some(&model.spec.name),
        dof: Some(model.dof()),
        states: Some(model.state_names()),
        effects: Some(model.effect_names()),
        residual_norm: Some(t.residual_norm),
        conventions: Some(CONVENTIONS),
        ..row_report(t)
    }
}

/// One steady turn as JSON without the vehicle (a row of `wobble corner --json`).
pub fn row_report(t: &SteadyTurn) -> TurnReport<'static> {
    TurnReport {
        vehicle: None,
        dof: None,
        states: None,
        effects: None,
        columns: COLUMNS.iter().copied().zip(row(t)).collect(),
        residual_norm: None,
        conventions: None,
    }
}
