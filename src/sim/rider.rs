//! The PID + preview rider (seed 003 §3.1–3.2, ADAMS-Motorcycle's way of riding a path): speed
//! by PI on the drive torque and the brakes, the path by a preview point ahead, the roll by PID
//! on the steer torque. `docs/rider.md` gives the law, its defaults and how they were chosen.
//!
//! # The law
//!
//! With V the forward speed, φ the roll (+ right), p the roll rate, ψ the yaw and (x, y) the
//! rear frame's origin in ground axes:
//!
//! - preview error e = e_y + L·sin(ψ_p − β_ff − ψ) (m, + when the path lies to the left),
//!   L = V·T_p: the lateral error e_y and path heading ψ_p at the path's point nearest to
//!   (x, y), β_ff the steady sideslip there (so that on the path in a steady turn e = 0) — the
//!   lateral error the point L ahead would have if the machine went on straight relative to
//!   the path;
//! - κ: the planned curvature, the path's averaged over the window from here to
//!   2·V·T_plan ahead along it (1/m; [`Path::mean_curvature_ahead`], T_plan ≥
//!   `feed_forward_time`): a step in curvature, a circle's entry, becomes a ramp centred
//!   V·T_plan ahead;
//! - target roll φ_t = φ_ff(V_t, κ) − K_e·e (rad), limited to ±`max_roll_deg`, then lagged
//!   by a first-order filter of time constant `target_roll_lag` (the rider's state z_t);
//! - steer torque τ = τ_ff(V_t, κ) + K_φ·(z_t − φ) + (K_φ/T_i)·∫(z_t − φ) dt − K_p·z_p − C_δ·δ̇
//!   with z_p the roll rate low-passed at `roll_rate_cutoff` and δ̇ the steer rate, limited
//!   to ±`max_steer_torque` (the integral holds while the torque is at the limit; T_i = 0, the
//!   default, is no integral);
//! - drive torque T = T_ff(V_t, κ) + K_v·(V_t − V) + (K_v/T_v)·∫(V_t − V) dt + m·r·A_t with
//!   K_v = m·r/`speed_time` (m the total mass, r the rear wheel radius, A_t the target's
//!   acceleration); a negative T brakes, split by the vehicle's `brakes.front_share`.
//!
//! φ_ff, τ_ff and T_ff are the steady turn's roll, steer torque and drive torque at the target
//! speed V_t and the planned curvature, β_ff its sideslip at the nearest point's curvature
//! ([`super::steady`]). A steer-torque pulse, when asked for, is added to τ. Without
//! them (`feed_forward = false`) the loop alone must find the torque; its path loop is
//! proportional only, so it then rides a circle outside it (docs/rider.md). K_φ, K_p, C_δ, T_p
//! and K_e are designed from the linear model at each speed ([`super::rider_design`]) unless
//! the settings fix them.

use serde::Serialize;

use super::history::Probe;
use super::maneuver::Pulse;
use super::path::{angle_difference, Path};
use super::steady::{Mix, Steady, Table};
use super::vehicles::Rider;
use crate::model::{Inputs, MotorcycleModel};

/// The rider's settings: the `[rider]` table of a motorcycle file (every key optional,
/// `--set rider.KEY=VALUE`). Gains left out are designed from the linear model per speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RiderSettings {
    /// Preview time T_p (s): the preview error looks V·T_p ahead; designed when `None`.
    pub preview_time: Option<f64>,
    /// Roll gain K_φ (N m/rad); designed when `None`.
    pub roll_gain: Option<f64>,
    /// Roll-rate gain K_p (N m s/rad); designed when `None`.
    pub roll_rate_gain: Option<f64>,
    /// Steer damping C_δ of the rider's arms (N m s/rad); designed when `None`.
    pub steer_damping: Option<f64>,
    /// Path gain K_e (rad of target roll per m of preview error); designed when `None`.
    pub path_gain: Option<f64>,
    /// Integral time T_i of the roll loop (s; 0: no integral).
    pub roll_integral_time: f64,
    /// Time constant of the target roll's first-order lag (s).
    pub target_roll_lag: f64,
    /// Cut-off of the roll rate's low-pass before its gain (Hz).
    pub roll_rate_cutoff: f64,
    /// The decay rate the gain design aims at for the roll loop, path loop open (1/s).
    pub roll_decay: f64,
    /// The decay rate the gain design aims at for the whole loop (1/s).
    pub target_decay: f64,
    /// Largest target roll (deg).
    pub max_roll_deg: f64,
    /// Largest steer torque (N m).
    pub max_steer_torque: f64,
    /// Time constant of the speed loop, m·r/K_v (s).
    pub speed_time: f64,
    /// Integral time of the speed loop (s; 0: no integral).
    pub speed_integral_time: f64,
    /// Whether the steady-turn feed-forward is used.
    pub feed_forward: bool,
    /// Half the window the planned curvature averages over (s at the current speed).
    pub feed_forward_time: f64,
}

impl Default for RiderSettings {
    fn default() -> Self {
        RiderSettings {
            preview_time: None,
            roll_gain: None,
            roll_rate_gain: None,
            steer_damping: None,
            path_gain: None,
            roll_integral_time: 0.0,
            target_roll_lag: 0.1,
            roll_rate_cutoff: 4.0,
            roll_decay: 2.0,
            target_decay: 0.5,
            max_roll_deg: 55.0,
            max_steer_torque: 150.0,
            speed_time: 0.5,
            speed_integral_time: 2.0,
            feed_forward: true,
            feed_forward_time: 0.5,
        }
    }
}

/// The designed gains at one steady state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Gains {
    /// T_p (s).
    pub preview_time: f64,
    /// Half the window the planned curvature averages over (s): `feed_forward_time`, or the
    /// roll loop's time constant when that is longer.
    pub plan_time: f64,
    /// K_φ (N m/rad).
    pub roll: f64,
    /// K_p (N m s/rad).
    pub roll_rate: f64,
    /// C_δ (N m s/rad).
    pub steer_damping: f64,
    /// K_e (rad/m).
    pub path: f64,
}

impl Mix for Gains {
    fn mix(a: Self, b: Self, w: f64) -> Self {
        let m = |x: f64, y: f64| x + w * (y - x);
        Gains {
            preview_time: m(a.preview_time, b.preview_time),
            plan_time: m(a.plan_time, b.plan_time),
            roll: m(a.roll, b.roll),
            roll_rate: m(a.roll_rate, b.roll_rate),
            steer_damping: m(a.steer_damping, b.steer_damping),
            path: m(a.path, b.path),
        }
    }
}

/// The target speed over time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpeedTarget {
    /// A constant speed (m/s).
    Constant(f64),
    /// `from` (m/s) until `start` (s), then rising at `accel` (m/s²) until `to` (m/s).
    Ramp {
        /// Speed before the ramp (m/s).
        from: f64,
        /// Time the ramp starts (s).
        start: f64,
        /// Acceleration (m/s²).
        accel: f64,
        /// Speed at the ramp's end (m/s).
        to: f64,
    },
}

impl SpeedTarget {
    /// The target speed (m/s) and acceleration (m/s²) at `t` (s).
    pub fn at(&self, t: f64) -> (f64, f64) {
        match *self {
            SpeedTarget::Constant(v) => (v, 0.0),
            SpeedTarget::Ramp {
                from,
                start,
                accel,
                to,
            } => {
                let v = from + accel * (t - start).max(0.0);
                if t < start {
                    (from, 0.0)
                } else if (accel > 0.0 && v >= to) || (accel < 0.0 && v <= to) {
                    (to, 0.0)
                } else {
                    (v, accel)
                }
            }
        }
    }

    /// The lowest and highest target speeds (m/s).
    pub fn range(&self) -> (f64, f64) {
        match *self {
            SpeedTarget::Constant(v) => (v, v),
            SpeedTarget::Ramp { from, to, .. } => (from.min(to), from.max(to)),
        }
    }
}

/// Number of the rider's states: ∫ speed error, ∫ roll error, lagged target roll, filtered
/// roll rate, distance travelled (m; where on the path it is, [`Path::error_after`]).
pub const STATES: usize = 5;

/// The PID + preview rider on a path at a target speed (see the module docs).
#[derive(Debug, Clone)]
pub struct PreviewRider {
    /// The path.
    pub path: Path,
    /// The target speed.
    pub target: SpeedTarget,
    /// The settings.
    pub settings: RiderSettings,
    /// The roll and path gains over speed (one curvature: a speed's gains hold on all the
    /// path's curvatures).
    pub gains: Table<Gains>,
    /// The steady-turn feed-forward (`None` when switched off).
    pub feed_forward: Option<Table<Steady>>,
    /// A steer-torque pulse added to the torque the law gives.
    pub pulse: Option<Pulse>,
    /// Total mass times rear wheel radius (kg m): K_v = this / `speed_time`.
    mass_radius: f64,
    /// Fraction of a brake torque at the front.
    front_brake_share: f64,
    view: Probe,
}

/// What the rider does at one instant, beside the inputs: for the record.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Intent {
    /// Target speed (m/s).
    pub speed: f64,
    /// Target roll after its lag (rad).
    pub roll: f64,
    /// Distance from the path (m, + left of it).
    pub path_error: f64,
}

impl PreviewRider {
    /// A rider for `model` on `path` at `target` with `settings`, `gains` and
    /// `feed_forward` (tables over speed and path curvature).
    pub fn new(
        model: &MotorcycleModel,
        path: Path,
        target: SpeedTarget,
        settings: RiderSettings,
        gains: Table<Gains>,
        feed_forward: Option<Table<Steady>>,
        total_mass: f64,
    ) -> Self {
        PreviewRider {
            path,
            target,
            settings,
            gains,
            feed_forward,
            pulse: None,
            mass_radius: total_mass * model.spec.rear_wheel.radius,
            front_brake_share: model.spec.brakes.front_share,
            view: Probe::of(model),
        }
    }

    /// The same rider with `pulse` added to its steer torque.
    pub fn with_pulse(self, pulse: Option<Pulse>) -> Self {
        PreviewRider { pulse, ..self }
    }

    /// The rider's initial states for a start in steady running at the target's first speed
    /// with roll `roll` (rad): integrals zero, the target roll at `roll`, the roll rate zero,
    /// nothing travelled.
    pub fn initial_states(&self, roll: f64) -> [f64; STATES] {
        [0.0, 0.0, roll, 0.0, 0.0]
    }

    /// The inputs and the intent at `t` for the model's full state `x` and the rider's states
    /// `z`, with the rates of `z` in `dz`.
    pub fn decide(&self, t: f64, x: &[f64], z: &[f64], dz: &mut [f64]) -> (Inputs, Intent) {
        let s = &self.settings;
        let v = &self.view;
        let (speed, roll, roll_rate) = (x[v.speed], x[v.roll], x[v.roll_rate]);
        let (target_speed, target_accel) = self.target.at(t);
        let (px, py) = (x[v.x], x[v.y]);
        let travelled = z[4];
        let near = self.path.error_after(px, py, travelled);
        // the curvature the rider plans for: the path's, averaged over the window from here to
        // 2·V·plan_time ahead — a step in curvature (a circle's entry) becomes a ramp the lean
        // can follow
        let gains = self.gains.at(speed, 0.0);
        let window = 2.0 * speed.max(1.0) * gains.plan_time;
        let planned = self.path.mean_curvature_ahead(px, py, travelled, window);
        let (ff, sideslip) = self
            .feed_forward
            .as_ref()
            .map_or((Steady::default(), 0.0), |f| {
                (
                    f.at(target_speed, planned),
                    f.at(target_speed, near.curvature).sideslip,
                )
            });
        // the heading the machine has on the path: the path's, less the steady sideslip
        let heading_error = angle_difference(near.heading - sideslip, x[v.yaw]);
        let preview_error =
            near.lateral + speed.max(1.0) * gains.preview_time * heading_error.sin();

        let max_roll = s.max_roll_deg.to_radians();
        let raw_target = (ff.roll - gains.path * preview_error).clamp(-max_roll, max_roll);
        dz[2] = (raw_target - z[2]) / s.target_roll_lag;
        dz[3] = (roll_rate - z[3]) * 2.0 * std::f64::consts::PI * s.roll_rate_cutoff;
        dz[4] = speed;
        let roll_error = z[2] - roll;
        let integral = if s.roll_integral_time > 0.0 {
            gains.roll / s.roll_integral_time * z[1]
        } else {
            0.0
        };
        let wanted = ff.steer_torque + gains.roll * roll_error + integral
            - gains.roll_rate * z[3]
            - gains.steer_damping * x[v.steer_rate];
        let limit = s.max_steer_torque;
        let torque_limited = wanted.abs() > limit;
        let steer_torque = wanted.clamp(-limit, limit) + self.pulse.map_or(0.0, |p| p.at(t));
        // conditional integration: no wind-up while the torque is at its limit
        dz[1] = if torque_limited && wanted.signum() == roll_error.signum() {
            0.0
        } else {
            roll_error
        };

        let speed_error = target_speed - speed;
        dz[0] = speed_error;
        let speed_gain = self.mass_radius / s.speed_time;
        let speed_integral = if s.speed_integral_time > 0.0 {
            speed_gain / s.speed_integral_time * z[0]
        } else {
            0.0
        };
        let torque = ff.drive_torque
            + speed_gain * speed_error
            + speed_integral
            + self.mass_radius * target_accel;
        let brake = (-torque).max(0.0);
        let inputs = Inputs {
            steer_torque,
            drive_torque: torque.max(0.0),
            front_brake: self.front_brake_share * brake,
            rear_brake: (1.0 - self.front_brake_share) * brake,
        };
        let intent = Intent {
            speed: target_speed,
            roll: z[2],
            path_error: -near.lateral,
        };
        (inputs, intent)
    }
}

impl Rider for PreviewRider {
    fn len(&self) -> usize {
        STATES
    }

    fn act(&self, _: &MotorcycleModel, t: f64, x: &[f64], z: &[f64], dz: &mut [f64]) -> Inputs {
        self.decide(t, x, z, dz).0
    }
}
