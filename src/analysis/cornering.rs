//! Steady turns: the motorcycle going round a circle at constant speed, solved directly from the
//! reduced equations (no time simulation).
//!
//! # The steady turn
//!
//! Speed V and yaw rate r are those of the rear-frame origin (the ground point under the rear
//! contact in the design position, which moves with the rear frame); the path radius is
//! R = V / r, positive for a left turn (yaw rate positive about the upward z axis, ISO 8855),
//! negative for a right turn. The reduced state is evaluated with yaw ψ = 0, so ground axes are
//! the heading frame of the instant. In a steady turn every reduced state is constant:
//!
//! - the rear frame's angular velocity is the yaw rate about the ground vertical, so in body
//!   axes ω = (Rx(φ)·Ry(θ))ᵀ·(0, 0, r), and roll and pitch rates are zero;
//! - the origin's velocity is horizontal, at the sideslip angle β from the heading:
//!   u = (Rx(φ)·Ry(θ))ᵀ·(V cos β, V sin β, 0);
//! - steer, fork and swingarm rates are zero; the wheels spin at constant rates.
//!
//! Unknowns, chosen by class from the model's layout (15 for the 11-DOF base): every position
//! of the reduced state (z, roll φ, pitch θ, steer δ, fork and swingarm travels, and whatever an
//! effect adds), sideslip β, the wheel spin rates, every lag, the steer torque and the drive
//! torque — or, when the roll angle is given instead of the radius, the path curvature 1/R in
//! place of φ. Equations: every generalized acceleration zero, and the lag equations in the
//! form "lagged slip = slip" (decision 13: the steady state of the relaxation whatever its
//! length).
//!
//! # Continuation
//!
//! From the straight-running trim at V, the turn is reached in steps of the curvature (or of
//! the roll angle), each started from a secant prediction of the last two solutions, the step
//! doubled after easy solves and halved after failures down to [`MIN_STEP`] of the way. If it
//! cannot go on, there is no steady turn there (beyond the grip limit, a wheel off the road):
//! the error says how far it got. [`steady_turn_near`] starts from a neighbouring solution (the
//! previous speed of a sweep) and falls back to the full continuation.

use nalgebra::{Rotation3, Vector3};
use serde::{Deserialize, Serialize};

use super::newton::{solve, NewtonOptions, Stuck};
use super::trim::{spin_body, straight_trim, wheel_radius, StraightTrim, TrimError, BASE_SPEEDS};
use crate::model::{Inputs, ModelError, ModelWorkspace, MotorcycleModel, Slot};

/// What fixes the turn besides the speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Turn {
    /// Path radius R of the rear-frame origin (m); positive turns left, negative right.
    Radius(#[serde(with = "super::stored::float")] f64),
    /// Roll angle φ (rad; positive leans right, so a left turn has φ < 0).
    Roll(#[serde(with = "super::stored::float")] f64),
}

impl Turn {
    /// The turn of a lean (roll) angle in degrees, as `--lean-deg` takes it: > 0 leans into a
    /// left turn (roll < 0), 0 is straight running (`None`), |lean| < 85°.
    pub fn from_lean_deg(lean: f64) -> Result<Option<Turn>, String> {
        if lean == 0.0 {
            Ok(None)
        } else if lean.is_finite() && lean.abs() < 85.0 {
            Ok(Some(Turn::Roll(-lean.to_radians())))
        } else {
            Err(format!("{lean} deg: expected |lean| < 85 deg"))
        }
    }

    /// The turn of a path radius (m), as `--radius` takes it: > 0 left, < 0 right, finite
    /// and not 0.
    pub fn from_radius(radius: f64) -> Result<Turn, String> {
        if radius == 0.0 {
            Err("a radius of 0 m (+ left, − right)".into())
        } else if !radius.is_finite() {
            Err(format!("a radius of {radius} m: expected a finite radius"))
        } else {
            Ok(Turn::Radius(radius))
        }
    }
}

/// Words for a turn (`straight running`, `R = 50 m`, `lean 30°`).
pub fn describe(turn: Option<Turn>) -> String {
    match turn {
        None => "straight running".into(),
        Some(Turn::Radius(r)) => format!("R = {r} m"),
        Some(Turn::Roll(phi)) => format!("lean {}°", round6(-phi.to_degrees())),
    }
}

/// `x` rounded to 6 decimals (a lean given as 30 deg comes back from radians as 29.999…).
pub fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

/// Smallest continuation step, as a fraction of the way from straight running to the turn.
pub const MIN_STEP: f64 = 1.0 / 4096.0;

/// Why no steady turn was found.
#[derive(Debug, thiserror::Error)]
pub enum CorneringError {
    /// Speed, radius or roll not usable.
    #[error("{0}")]
    Invalid(String),
    /// No straight run to start from.
    #[error(transparent)]
    Trim(#[from] TrimError),
    /// The continuation stopped short of the turn.
    #[error(
        "no steady turn at {speed} m/s {target}: the continuation from straight running \
         reached {reached_percent:.1} % of the way ({reached}), where the {equation} stayed at \
         {residual:.3e}{loads}"
    )]
    NoSteadyTurn {
        /// Speed (m/s).
        speed: f64,
        /// The turn asked for, in words.
        target: String,
        /// How far the continuation got (0–100 %).
        reached_percent: f64,
        /// The last turn solved, in words.
        reached: String,
        /// The equation left unsolved.
        equation: String,
        /// Its residual.
        residual: f64,
        /// The tyre loads at the last turn solved, in words.
        loads: String,
    },
    /// The turn needs more steer than the steering lock allows (`geometry.steer_lock_deg`).
    #[error(
        "no steady turn at {speed} m/s {target}: it needs {needed_deg:.1}° of steer, beyond the \
         steering lock of {lock_deg:.1}° (geometry.steer_lock_deg); the machine cannot steer \
         that far (a wider turn needs less)"
    )]
    SteerLock {
        /// Speed (m/s).
        speed: f64,
        /// The turn asked for, in words.
        target: String,
        /// Steer angle the turn needs, about the steer axis (deg, magnitude).
        needed_deg: f64,
        /// The steering lock (deg).
        lock_deg: f64,
    },
    /// The model could not be evaluated.
    #[error("model: {0}")]
    Model(#[from] ModelError),
}

/// One tyre in a steady turn (ISO-W forces at its contact point).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TurnTyre {
    /// Radial load (N).
    pub fz: f64,
    /// Longitudinal force (N).
    pub fx: f64,
    /// Lateral force (N).
    pub fy: f64,
    /// Aligning moment (N m).
    pub mz: f64,
    /// Overturning moment (N m).
    pub mx: f64,
    /// Slip ratio κ (-).
    pub kappa: f64,
    /// Slip angle α (rad).
    pub alpha: f64,
    /// Camber (inclination) angle γ (rad).
    pub camber: f64,
}

/// A steady turn (serialized losslessly, the infinite radius of straight running included:
/// [`super::stored`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SteadyTurn {
    /// Speed of the rear-frame origin (m/s).
    pub speed: f64,
    /// Path radius V / r (m; + left turn). Infinite for straight running.
    #[serde(with = "super::stored::float")]
    pub radius: f64,
    /// Yaw rate r (rad/s).
    pub yaw_rate: f64,
    /// Roll angle φ (rad; + leans right).
    pub roll: f64,
    /// Steer angle δ (rad; + turns left).
    pub steer: f64,
    /// Pitch θ (rad; + nose down).
    pub pitch: f64,
    /// Sideslip β of the rear-frame origin's velocity from the heading (rad; + to the left).
    pub sideslip: f64,
    /// Steer torque the rider holds (N m, about the steer axis; + turns the front left).
    pub steer_torque: f64,
    /// Drive torque on the rear wheel (N m).
    pub drive_torque: f64,
    /// Reduced state.
    pub state: Vec<f64>,
    /// Front tyre.
    pub front: TurnTyre,
    /// Rear tyre.
    pub rear: TurnTyre,
    /// Largest |entry| of the reduced right-hand side at the solution.
    pub residual_norm: f64,
    /// Newton iterations over the whole continuation.
    pub iterations: usize,
}

impl SteadyTurn {
    /// The inputs that hold it: steer and drive torque.
    pub fn inputs(&self) -> Inputs {
        Inputs {
            steer_torque: self.steer_torque,
            drive_torque: self.drive_torque,
            ..Inputs::default()
        }
    }

    /// Lateral acceleration V² / R = V·r (m/s²).
    pub fn lateral_acceleration(&self) -> f64 {
        self.speed * self.yaw_rate
    }
}

/// The unknowns of a steady turn, chosen by class from the model's layout (module docs):
/// reduced-state indices.
#[derive(Debug, Clone)]
struct Unknowns {
    /// Every position of the reduced state (the roll's slot holds the curvature when the roll
    /// is given).
    positions: Vec<usize>,
    /// Position of the roll among `positions`.
    roll: usize,
    /// Position of the pitch among `positions`.
    pitch: usize,
    /// Spin rates of the wheels with their radii (m).
    spins: Vec<(usize, f64)>,
    /// Every lag, with its tyre (0 front, 1 rear) and kind (κ′ or tan α′).
    lags: Vec<(usize, usize, bool)>,
    /// Every generalized speed (the accelerations that must vanish).
    speeds: Vec<usize>,
    /// Reduced indices of the rear frame's body twist: ω (x, y, z) then u (x, y, z).
    twist: [usize; 6],
}

impl Unknowns {
    fn of(model: &MotorcycleModel) -> Self {
        let layout = model.layout();
        let mut positions = Vec::new();
        let mut spins = Vec::new();
        let mut lags = Vec::new();
        let mut speeds = Vec::new();
        for (k, e) in layout.entries.iter().enumerate() {
            match e.slot {
                Slot::Position(_) => positions.push(k),
                Slot::Speed(i) => {
                    speeds.push(k);
                    if e.of_ignorable && i >= BASE_SPEEDS {
                        spins.push((k, wheel_radius(model, spin_body(&model.tree, i))));
                    }
                }
                Slot::Lag(i) => lags.push((k, i / 2, i % 2 == 0)),
            }
        }
        let among = |name| {
            let k = layout.at(name);
            positions.iter().position(|&p| p == k).expect("a position")
        };
        Unknowns {
            roll: among("roll"),
            pitch: among("pitch"),
            twist: [
                "roll_rate",
                "pitch_rate",
                "yaw_rate",
                "forward_speed",
                "lateral_speed",
                "vertical_speed",
            ]
            .map(|n| layout.at(n)),
            positions,
            spins,
            lags,
            speeds,
        }
    }

    fn len(&self) -> usize {
        self.positions.len() + 1 + self.spins.len() + self.lags.len() + 2
    }

    fn sideslip(&self) -> usize {
        self.positions.len()
    }

    fn first_spin(&self) -> usize {
        self.sideslip() + 1
    }

    fn first_lag(&self) -> usize {
        self.first_spin() + self.spins.len()
    }

    fn steer_torque(&self) -> usize {
        self.len() - 2
    }

    fn drive_torque(&self) -> usize {
        self.len() - 1
    }
}

/// Which of roll and curvature is given, and its value.
#[derive(Debug, Clone, Copy)]
enum Given {
    Curvature(f64),
    Roll(f64),
}

struct Problem<'a> {
    model: &'a MotorcycleModel,
    unknowns: Unknowns,
    ws: ModelWorkspace,
    speed: f64,
    x: Vec<f64>,
    xdot: Vec<f64>,
}

impl<'a> Problem<'a> {
    fn new(model: &'a MotorcycleModel, speed: f64) -> Self {
        let n = model.layout().len();
        Problem {
            model,
            unknowns: Unknowns::of(model),
            ws: ModelWorkspace::new(model),
            speed,
            x: vec![0.0; n],
            xdot: vec![0.0; n],
        }
    }

    /// The names of the equations, in the order of the residual.
    fn equations(&self) -> Vec<String> {
        let layout = self.model.layout();
        let u = &self.unknowns;
        u.speeds
            .iter()
            .chain(u.lags.iter().map(|(k, _, _)| k))
            .map(|&k| layout.entries[k].equation.clone())
            .collect()
    }

    /// (roll, curvature) of the unknowns `p` for `given`.
    fn roll_and_curvature(&self, p: &[f64], given: Given) -> (f64, f64) {
        let slot = p[self.unknowns.roll];
        match given {
            Given::Curvature(c) => (slot, c),
            Given::Roll(phi) => (phi, slot),
        }
    }

    /// Fills the reduced state and the inputs for the unknowns `p`.
    fn state(&mut self, p: &[f64], given: Given) -> Inputs {
        let (roll, curvature) = self.roll_and_curvature(p, given);
        let u = &self.unknowns;
        let v = self.speed;
        let pitch = p[u.pitch];
        let body_from_ground = (Rotation3::from_axis_angle(&Vector3::x_axis(), roll)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), pitch))
        .inverse();
        let omega = body_from_ground * Vector3::new(0.0, 0.0, v * curvature);
        let beta = p[u.sideslip()];
        let vel = body_from_ground * Vector3::new(v * beta.cos(), v * beta.sin(), 0.0);
        let x = &mut self.x;
        x.fill(0.0);
        for (j, &k) in u.positions.iter().enumerate() {
            x[k] = p[j];
        }
        x[u.positions[u.roll]] = roll;
        for (k, value) in u.twist.iter().zip(omega.iter().chain(vel.iter())) {
            x[*k] = *value;
        }
        for (j, &(k, _)) in u.spins.iter().enumerate() {
            x[k] = p[u.first_spin() + j];
        }
        for (j, &(k, _, _)) in u.lags.iter().enumerate() {
            x[k] = p[u.first_lag() + j];
        }
        Inputs {
            steer_torque: p[u.steer_torque()],
            drive_torque: p[u.drive_torque()],
            ..Inputs::default()
        }
    }

    fn residual(&mut self, p: &[f64], given: Given) -> Result<Vec<f64>, ModelError> {
        let inputs = self.state(p, given);
        self.model
            .f_reduced(&mut self.ws, &self.x, &inputs, &mut self.xdot)?;
        let u = &self.unknowns;
        let mut r: Vec<f64> = u.speeds.iter().map(|&k| self.xdot[k]).collect();
        for &(k, tyre, longitudinal) in &u.lags {
            let contact = match tyre {
                0 => self.ws.front_contact(),
                _ => self.ws.rear_contact(),
            };
            let slip = contact.map_or(0.0, |c| {
                if longitudinal {
                    c.slips.kappa
                } else {
                    c.slips.alpha.tan()
                }
            });
            r.push(self.x[k] - slip);
        }
        Ok(r)
    }

    /// Typical sizes of the unknowns (0.01 for positions, sideslip and lags, the roll's 0.1
    /// rad or a curvature of 0.02 1/m, the rolling spin of the smaller wheel, 10 N m).
    fn scales(&self, given: Given) -> Vec<f64> {
        let u = &self.unknowns;
        let r_min = u.spins.iter().map(|s| s.1).fold(f64::INFINITY, f64::min);
        let spin = (self.speed / r_min).max(1.0);
        let mut s = vec![0.01; u.len()];
        s[u.roll] = match given {
            Given::Curvature(_) => 0.1,
            Given::Roll(_) => 0.02,
        };
        for v in &mut s[u.first_spin()..u.first_lag()] {
            *v = spin;
        }
        s[u.steer_torque()] = 10.0;
        s[u.drive_torque()] = 10.0;
        s
    }

    /// The unknowns of a reduced state `x` with `sideslip`, `steer_torque`, `drive_torque`,
    /// the roll's slot holding `roll_slot`, spins scaled by `ratio`.
    fn unknowns_of(
        &self,
        x: &[f64],
        roll_slot: f64,
        sideslip: f64,
        torques: (f64, f64),
        ratio: f64,
    ) -> Vec<f64> {
        let u = &self.unknowns;
        let mut p: Vec<f64> = u.positions.iter().map(|&k| x[k]).collect();
        p[u.roll] = roll_slot;
        p.push(sideslip);
        p.extend(u.spins.iter().map(|&(k, _)| x[k] * ratio));
        p.extend(u.lags.iter().map(|&(k, _, _)| x[k]));
        p.push(torques.0);
        p.push(torques.1);
        p
    }

    /// The unknowns of a straight-running trim (roll or curvature 0).
    fn unknowns_of_straight(&self, t: &StraightTrim) -> Vec<f64> {
        self.unknowns_of(&t.state, 0.0, 0.0, (t.steer_torque, t.drive_torque), 1.0)
    }

    /// The unknowns of a solved turn for `turn`'s kind (roll, or curvature).
    fn unknowns_of_turn(&self, t: &SteadyTurn, kind: Turn) -> Vec<f64> {
        let roll_slot = match kind {
            Turn::Radius(_) => t.roll,
            Turn::Roll(_) => 1.0 / t.radius,
        };
        self.unknowns_of(
            &t.state,
            roll_slot,
            t.sideslip,
            (t.steer_torque, t.drive_torque),
            self.speed / t.speed,
        )
    }
}

/// Straight running of a machine that is not symmetric about its x–z plane: the steady turn of
/// curvature zero with every coordinate free (roll, steer, sideslip, steer torque …), Newton
/// started from the in-plane solution `state` with `drive_torque`. The reduced state and the
/// inputs that hold it.
pub(crate) fn straight_with_every_coordinate(
    model: &MotorcycleModel,
    speed: f64,
    state: &[f64],
    drive_torque: f64,
) -> Result<(Vec<f64>, Inputs), Stuck<ModelError>> {
    let mut problem = Problem::new(model, speed);
    let given = Given::Curvature(0.0);
    let p0 = problem.unknowns_of(state, 0.0, 0.0, (0.0, drive_torque), 1.0);
    let scale = problem.scales(given);
    let (p, _) = solve(
        |p| problem.residual(p, given),
        &p0,
        &scale,
        &NewtonOptions::default(),
    )?;
    let inputs = problem.state(&p, given);
    Ok((problem.x.clone(), inputs))
}

fn check(speed: f64, turn: Turn) -> Result<(), CorneringError> {
    if !(speed.is_finite() && speed > 0.0) {
        return Err(CorneringError::Invalid(format!(
            "speed {speed} m/s: expected a finite speed > 0"
        )));
    }
    match turn {
        Turn::Radius(r) if !(r.is_finite() && r != 0.0) => Err(CorneringError::Invalid(format!(
            "radius {r} m: expected a finite radius, not 0 (+ left, − right)"
        ))),
        Turn::Roll(phi) if !(phi.is_finite() && phi.abs() < 1.5) => {
            Err(CorneringError::Invalid(format!(
                "roll {:.1} deg: expected a finite roll angle below 86 deg",
                phi.to_degrees()
            )))
        }
        _ => Ok(()),
    }
}

/// The turn as the solver's messages say it (`on a 50.00 m left turn`, `at -30.00 deg roll`).
fn target_words(turn: Turn) -> String {
    match turn {
        Turn::Radius(r) => format!("on a {:.2} m {} turn", r.abs(), side(r)),
        Turn::Roll(phi) => format!("at {:.2} deg roll", phi.to_degrees()),
    }
}

fn side(radius: f64) -> &'static str {
    if radius > 0.0 {
        "left"
    } else {
        "right"
    }
}

/// The steady turn of `model` at `speed` (m/s) fixed by `turn`, by continuation from straight
/// running (see the module docs).
pub fn steady_turn(
    model: &MotorcycleModel,
    speed: f64,
    turn: Turn,
) -> Result<SteadyTurn, CorneringError> {
    check(speed, turn)?;
    let straight = straight_trim(model, speed)?;
    let start = Problem::new(model, speed).unknowns_of_straight(&straight);
    continuation(model, speed, turn, start)
}

/// The steady turn at `speed` fixed by `turn`, Newton started from the solved turn `near`
/// (e.g. the previous speed of a sweep, or a slightly different radius); the full continuation
/// of [`steady_turn`] when that does not converge.
pub fn steady_turn_near(
    model: &MotorcycleModel,
    speed: f64,
    turn: Turn,
    near: &SteadyTurn,
) -> Result<SteadyTurn, CorneringError> {
    check(speed, turn)?;
    let mut problem = Problem::new(model, speed);
    let given = given_at(turn, 1.0);
    let p0 = problem.unknowns_of_turn(near, turn);
    let scale = problem.scales(given);
    match solve(
        |p| problem.residual(p, given),
        &p0,
        &scale,
        &NewtonOptions::default(),
    ) {
        Ok((p, its)) => within_lock(turn, finish(&mut problem, &p, given, its)?, model),
        Err(_) => steady_turn(model, speed, turn),
    }
}

/// The given value a fraction `s` of the way from straight running to `turn`.
fn given_at(turn: Turn, s: f64) -> Given {
    match turn {
        Turn::Radius(r) => Given::Curvature(s / r),
        Turn::Roll(phi) => Given::Roll(s * phi),
    }
}

fn continuation(
    model: &MotorcycleModel,
    speed: f64,
    turn: Turn,
    start: Vec<f64>,
) -> Result<SteadyTurn, CorneringError> {
    let mut problem = Problem::new(model, speed);
    let scale = problem.scales(given_at(turn, 1.0));
    let opts = NewtonOptions::default();
    // (s, p) of the last two solutions
    let mut last: (f64, Vec<f64>) = (0.0, start);
    let mut before: Option<(f64, Vec<f64>)> = None;
    let mut step: f64 = 0.125;
    let mut iterations = 0;
    loop {
        let s = (last.0 + step).min(1.0);
        let guess: Vec<f64> = match &before {
            Some((s0, p0)) => {
                let t = (s - last.0) / (last.0 - s0);
                last.1
                    .iter()
                    .zip(p0)
                    .map(|(a, b)| a + t * (a - b))
                    .collect()
            }
            None => last.1.clone(),
        };
        let given = given_at(turn, s);
        match solve(|p| problem.residual(p, given), &guess, &scale, &opts) {
            Ok((p, its)) => {
                iterations += its;
                if s >= 1.0 {
                    return within_lock(turn, finish(&mut problem, &p, given, iterations)?, model);
                }
                if its <= 4 {
                    step = (2.0 * step).min(0.25);
                }
                before = Some(std::mem::replace(&mut last, (s, p)));
            }
            Err(stuck) => {
                step *= 0.5;
                if step >= MIN_STEP {
                    continue;
                }
                let (equation, residual) = match stuck {
                    Stuck::Equation {
                        equation, residual, ..
                    } => (problem.equations()[equation].clone(), residual),
                    Stuck::Model(e) => return Err(CorneringError::Model(e)),
                };
                let reached_given = given_at(turn, last.0);
                let solved = finish(&mut problem, &last.1, reached_given, 0).ok();
                let reached = match &solved {
                    Some(t) if last.0 > 0.0 => format!(
                        "radius {:.2} m, roll {:.1} deg",
                        t.radius,
                        t.roll.to_degrees()
                    ),
                    _ => "straight running".to_string(),
                };
                let loads = solved.map_or(String::new(), |t| {
                    format!(
                        "; tyre loads there front {:.1} N, rear {:.1} N, lateral forces front \
                         {:.1} N, rear {:.1} N",
                        t.front.fz, t.rear.fz, t.front.fy, t.rear.fy
                    )
                });
                return Err(CorneringError::NoSteadyTurn {
                    speed,
                    target: target_words(turn),
                    reached_percent: 100.0 * last.0,
                    reached,
                    equation,
                    residual,
                    loads,
                });
            }
        }
    }
}

fn tyre(c: &crate::tyre::contact::TyreContact) -> TurnTyre {
    TurnTyre {
        fz: c.fz,
        fx: c.output.fx,
        fy: c.output.fy,
        mz: c.output.mz,
        mx: c.output.mx,
        kappa: c.slips.kappa,
        alpha: c.slips.alpha,
        camber: c.slips.gamma,
    }
}

/// `solved` if its steer angle is within the steering lock of `model`, else the reason.
fn within_lock(
    turn: Turn,
    solved: SteadyTurn,
    model: &MotorcycleModel,
) -> Result<SteadyTurn, CorneringError> {
    let lock = model.spec.geometry.steer_lock;
    if solved.steer.abs() <= lock {
        return Ok(solved);
    }
    Err(CorneringError::SteerLock {
        speed: solved.speed,
        target: target_words(turn),
        needed_deg: solved.steer.abs().to_degrees(),
        lock_deg: lock.to_degrees(),
    })
}

fn finish(
    problem: &mut Problem<'_>,
    p: &[f64],
    given: Given,
    iterations: usize,
) -> Result<SteadyTurn, CorneringError> {
    problem.residual(p, given)?;
    let (roll, curvature) = problem.roll_and_curvature(p, given);
    let u = &problem.unknowns;
    let layout = problem.model.layout();
    let (front, rear) = match (problem.ws.front_contact(), problem.ws.rear_contact()) {
        (Some(f), Some(r)) => (tyre(f), tyre(r)),
        _ => unreachable!("evaluate always stores both contacts"),
    };
    let residual_norm = problem.xdot.iter().fold(0.0_f64, |m, r| m.max(r.abs()));
    Ok(SteadyTurn {
        speed: problem.speed,
        radius: 1.0 / curvature,
        yaw_rate: problem.speed * curvature,
        roll,
        steer: problem.x[layout.at("steer")],
        pitch: p[u.pitch],
        sideslip: p[u.sideslip()],
        steer_torque: p[u.steer_torque()],
        drive_torque: p[u.drive_torque()],
        state: problem.x.clone(),
        front,
        rear,
        residual_norm,
        iterations,
    })
}

/// Steady turns of one kind (one radius or one roll angle) over speed, continued along speed,
/// and why the curve stopped early if it did.
#[derive(Debug)]
pub struct TurnFamily {
    /// The turn held at every speed.
    pub turn: Turn,
    /// The steady turns solved, by increasing speed.
    pub turns: Vec<SteadyTurn>,
    /// Why the curve ends before the last speed asked for (beyond the grip limit, …).
    pub stopped: Option<TurnStop>,
}

/// Where and why a [`TurnFamily`] stopped.
#[derive(Debug)]
pub struct TurnStop {
    /// The first speed (m/s) with no steady turn; the curve has none at or above it.
    pub speed: f64,
    /// Why.
    pub error: CorneringError,
}

/// The steady turns `turn` at `speeds` (m/s; sorted ascending, duplicates removed), each
/// continued from the previous speed's; the curve stops at the first speed with no steady
/// turn, the reason kept in [`TurnFamily::stopped`].
pub fn turns_over_speed(model: &MotorcycleModel, turn: Turn, speeds: &[f64]) -> TurnFamily {
    let mut sorted = speeds.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    let mut turns: Vec<SteadyTurn> = Vec::new();
    let mut stopped = None;
    for v in sorted {
        let result = match turns.last() {
            Some(prev) => steady_turn_near(model, v, turn, prev),
            None => steady_turn(model, v, turn),
        };
        match result {
            Ok(t) => turns.push(t),
            Err(error) => {
                stopped = Some(TurnStop { speed: v, error });
                break;
            }
        }
    }
    TurnFamily {
        turn,
        turns,
        stopped,
    }
}

/// [`turns_over_speed`] for every turn of `turns`, in parallel on the current rayon pool, in
/// the order given.
pub fn turn_families(model: &MotorcycleModel, turns: &[Turn], speeds: &[f64]) -> Vec<TurnFamily> {
    use rayon::prelude::*;
    turns
        .par_iter()
        .map(|t| turns_over_speed(model, *t, speeds))
        .collect()
}
