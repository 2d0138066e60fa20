//! Ridden manoeuvres: the PID + preview rider ([`super::rider`]) takes the motorcycle along a
//! path at a target speed — a circle after a straight lead-in (seed 003 Fig 11), a slow
//! acceleration on a circle (Fig 12b), a lane change, straight running with a pulse.

use super::history::TimeHistory;
use super::integrate::Method;
use super::maneuver::{check_record, finish, record_run, Pulse, Record, SimError, PULSE_START};
use super::path::Path;
use super::rider::{PreviewRider, RiderSettings, SpeedTarget, STATES};
use super::rider_design::{design_speeds, schedule, DesignPoint};
use super::steady::solve;
use crate::model::MotorcycleModel;

/// What the rider is asked to do.
#[derive(Debug, Clone, PartialEq)]
pub struct Ride {
    /// The path, from the origin heading along +x.
    pub path: Path,
    /// The target speed over time.
    pub target: SpeedTarget,
    /// A steer-torque pulse added to the rider's torque.
    pub pulse: Option<Pulse>,
    /// The rider.
    pub settings: RiderSettings,
}

/// A ridden run.
#[derive(Debug, Clone, PartialEq)]
pub struct Ridden {
    /// The time history.
    pub history: TimeHistory,
    /// The gain design at each scheduled speed.
    pub design: Vec<DesignPoint>,
    /// Time the steer torque was at the rider's limit (s).
    pub torque_limited: f64,
}

/// Rides `model` as `ride` says, recorded as `record` says. It starts in the steady state of
/// the path's start at the target's first speed: straight running, or the steady turn for a
/// circle without lead-in.
pub fn ride(
    model: &MotorcycleModel,
    ride: &Ride,
    record: Record,
    method: Method,
) -> Result<Ridden, SimError> {
    check_record(&record)?;
    let settings = &ride.settings;
    let (lo, hi) = ride.target.range();
    let grid = solve(model, &design_speeds(lo, hi), &ride.path.curvatures())?;
    let (gains, design) = schedule(model, &grid, settings)?;
    let feed_forward = settings.feed_forward.then(|| grid.map(|op| op.steady));
    let start_speed = ride.target.at(0.0).0;
    let start_on = |curvature: f64| {
        let (i, j) = (
            grid.speeds.iter().position(|v| *v == start_speed),
            grid.curvatures.iter().position(|k| *k == curvature),
        );
        let op = &grid.values[i.expect("the first speed is on the grid")]
            [j.expect("the path's curvatures are on the grid")];
        (op.state.clone(), op.steady.roll, op.mass_height.0)
    };
    let (start_state, start_roll, mass) = match ride.path {
        Path::Circle {
            lead_in: 0.0,
            radius,
        } => start_on(1.0 / radius),
        _ => start_on(0.0),
    };
    let rider = PreviewRider::new(
        model,
        ride.path,
        ride.target,
        settings.clone(),
        gains,
        feed_forward,
        mass,
    )
    .with_pulse(ride.pulse);
    let mut x0 = model.full_from_reduced(&start_state);
    x0.extend(rider.initial_states(start_roll));
    let observe = |t: f64, x: &[f64], z: &[f64]| {
        let mut dz = [0.0; STATES];
        let (inputs, intent) = rider.decide(t, x, z, &mut dz);
        (inputs, intent.speed, intent.roll, intent.path_error)
    };
    let (samples, stopped) = record_run(model, &rider, x0, record, method, observe)?;
    let history = finish(
        describe(ride, &design, record.rate),
        samples,
        stopped,
        record,
    )?;
    let limit = settings.max_steer_torque;
    let torque_limited = history
        .channel("steer_torque")
        .expect("a channel")
        .iter()
        .filter(|t| t.abs() >= limit)
        .count() as f64
        / record.rate;
    Ok(Ridden {
        history,
        design,
        torque_limited,
    })
}

/// The run in words: the CSV's first comment.
fn describe(ride: &Ride, design: &[DesignPoint], rate: f64) -> String {
    let target = match ride.target {
        SpeedTarget::Constant(v) => format!("{v} m/s"),
        SpeedTarget::Ramp {
            from,
            start,
            accel,
            to,
        } => format!("{from} m/s, from {start} s at {accel} m/s² to {to} m/s"),
    };
    let pulse = ride.pulse.map_or(String::new(), |p| {
        format!(
            ", steer-torque pulse {} N m for {} s from {PULSE_START} s",
            p.torque, p.duration
        )
    });
    let gains: Vec<String> = design
        .iter()
        .map(|d| {
            format!(
                "{} m/s: preview {:.3} s, K_roll {:.4} N m/rad, K_rate {:.4} N m s/rad, C_steer \
                 {:.4} N m s/rad, K_path {:.5} rad/m",
                d.speed,
                d.gains.preview_time,
                d.gains.roll,
                d.gains.roll_rate,
                d.gains.steer_damping,
                d.gains.path
            )
        })
        .collect();
    format!(
        "wobble simulate: PID + preview rider on {}, target speed {target}{pulse}; \
         feed-forward {}; gains {}; {rate} Hz",
        ride.path.describe(),
        if ride.settings.feed_forward {
            "from the steady turns"
        } else {
            "off"
        },
        gains.join("; ")
    )
}
