//! Seed 003 Fig 12b: slow accelerations along a circle. The rider starts in the steady turn
//! at the first speed, holds it for [`SETTLE`] s, then accelerates at each given rate to the
//! last speed; the filtered steer torque as the speed passes each point of a grid gives one
//! curve per acceleration, and the seed's linear extrapolation of those curves to zero
//! acceleration, speed by speed, is the quasi-steady torque to set beside the direct
//! steady-turn solution.

use rayon::prelude::*;

use super::integrate::Method;
use super::maneuver::{Record, SimError};
use super::path::Path;
use super::ride::{ride, Ridden, Ride};
use super::rider::{RiderSettings, SpeedTarget};
use crate::model::MotorcycleModel;

/// Time in the steady turn before the acceleration starts (s).
pub const SETTLE: f64 = 3.0;

/// Time after the last speed is reached that is still recorded (s).
pub const HOLD: f64 = 3.0;

/// How close the speed must come to a grid speed to have reached it (m/s).
pub const REACHED: f64 = 0.005;

/// Spacing of the speed grid the torques are read at (m/s).
pub const SPEED_STEP: f64 = 0.5;

/// The accelerations asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct AccelerateOnCircle {
    /// Path radius (m; + left).
    pub radius: f64,
    /// First speed (m/s).
    pub from: f64,
    /// Last speed (m/s), above `from`.
    pub to: f64,
    /// Accelerations (m/s², > 0).
    pub accels: Vec<f64>,
    /// The rider.
    pub settings: RiderSettings,
}

/// One acceleration's run and its torque curve.
#[derive(Debug, Clone, PartialEq)]
pub struct AccelRun {
    /// Acceleration (m/s²).
    pub accel: f64,
    /// The ridden run.
    pub ridden: Ridden,
    /// Filtered steer torque (N m) as the speed passes each speed of the grid; `None` where
    /// the run never got there (it stopped early).
    pub torque: Vec<Option<f64>>,
}

/// The curves of all accelerations over one speed grid.
#[derive(Debug, Clone, PartialEq)]
pub struct AccelSweep {
    /// The speed grid (m/s).
    pub speeds: Vec<f64>,
    /// One run per acceleration, in the order asked.
    pub runs: Vec<AccelRun>,
}

impl AccelSweep {
    /// The seed's extrapolation to zero acceleration: at each speed, the least-squares line of
    /// torque against acceleration over the runs that reached it, at 0 (N m); `None` where
    /// fewer than two did.
    pub fn extrapolated(&self) -> Vec<Option<f64>> {
        (0..self.speeds.len())
            .map(|k| {
                let points: Vec<(f64, f64)> = self
                    .runs
                    .iter()
                    .filter_map(|r| r.torque[k].map(|t| (r.accel, t)))
                    .collect();
                intercept(&points)
            })
            .collect()
    }
}

/// The intercept at x = 0 of the least-squares line through `points` (at least two distinct x).
fn intercept(points: &[(f64, f64)]) -> Option<f64> {
    let n = points.len() as f64;
    if points.len() < 2 {
        return None;
    }
    let mx = points.iter().map(|p| p.0).sum::<f64>() / n;
    let my = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    if sxx == 0.0 {
        return None;
    }
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    Some(my - sxy / sxx * mx)
}

/// Rides every acceleration of `asked` (in parallel), sampled at `rate` Hz with the torque
/// filtered at `cutoff` Hz.
pub fn accelerate_on_circle(
    model: &MotorcycleModel,
    asked: &AccelerateOnCircle,
    rate: f64,
    cutoff: f64,
    method: Method,
) -> Result<AccelSweep, SimError> {
    let (from, to) = (asked.from, asked.to);
    if !(from > 0.0 && to > from && to.is_finite()) {
        return Err(SimError::Settings(format!(
            "speeds {from} to {to} m/s: the last speed must be above the first, both > 0"
        )));
    }
    if asked.accels.is_empty() || asked.accels.iter().any(|a| !(a.is_finite() && *a > 0.0)) {
        return Err(SimError::Settings(format!(
            "accelerations {:?}: one or more, each > 0 (m/s²)",
            asked.accels
        )));
    }
    let steps = ((to - from) / SPEED_STEP).round().max(1.0) as usize;
    let speeds: Vec<f64> = (0..=steps)
        .map(|k| from + (to - from) * k as f64 / steps as f64)
        .collect();
    let runs = asked
        .accels
        .par_iter()
        .map(|&accel| {
            let one = Ride {
                path: Path::Circle {
                    lead_in: 0.0,
                    radius: asked.radius,
                },
                target: SpeedTarget::Ramp {
                    from,
                    start: SETTLE,
                    accel,
                    to,
                },
                pulse: None,
                settings: asked.settings.clone(),
            };
            let record = Record {
                duration: SETTLE + (to - from) / accel + HOLD,
                rate,
                cutoff,
                loads: false,
            };
            let ridden = ride(model, &one, record, method)?;
            let torque = torque_at_speeds(&ridden, &speeds);
            Ok(AccelRun {
                accel,
                ridden,
                torque,
            })
        })
        .collect::<Result<Vec<_>, SimError>>()?;
    Ok(AccelSweep { speeds, runs })
}

/// The filtered steer torque at the first time after [`SETTLE`] the speed reaches each of
/// `speeds` (within [`REACHED`]) (linear between samples; the first speed at the ramp's start).
fn torque_at_speeds(r: &Ridden, speeds: &[f64]) -> Vec<Option<f64>> {
    let channel = |name: &str| r.history.channel(name).expect("a channel");
    let (time, speed, torque) = (
        channel("time"),
        channel("speed"),
        channel("steer_torque_filtered"),
    );
    let start = time.partition_point(|t| *t < SETTLE).min(time.len() - 1);
    speeds
        .iter()
        .map(|&v| {
            if v <= speeds[0] {
                return Some(torque[start]);
            }
            // the last speed is approached from below: within REACHED counts
            let v = v - REACHED;
            let k = (start.max(1)..speed.len()).find(|&k| speed[k] >= v)?;
            if speed[k - 1] >= v {
                return Some(torque[k]);
            }
            let w = (v - speed[k - 1]) / (speed[k] - speed[k - 1]);
            Some(torque[k - 1] + w * (torque[k] - torque[k - 1]))
        })
        .collect()
}
