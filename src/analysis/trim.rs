//! Straight-running trim: the steady upright run at constant speed on a flat road.
//!
//! At forward speed V (m/s, of the rear-frame origin over the ground) with steer torque and
//! brakes zero, the reduced state x_r and the drive torque T solve f_r(x_r, u) = 0. By symmetry
//! roll, steer, lateral speed, yaw and roll rates and the lateral relaxation states are zero, so
//! the in-plane subset is solved and the full reduced residual checked afterwards:
//!
//! - unknowns, chosen by class from the model's layout: every in-plane position of the reduced
//!   state (z, pitch θ, fork compression, swingarm angle, and any in-plane coordinate an effect
//!   adds), the wheel spin rates (in-plane rates of ignorable joint coordinates), the in-plane
//!   lags (front and rear κ′), and the drive torque T — 9 for the 11-DOF base;
//! - the body-frame velocity follows from θ and the conditions "ground forward speed V, vertical
//!   speed 0": u = Ry(θ)ᵀ·(V, 0, 0) = (V cos θ, 0, V sin θ); all other rates are zero;
//! - equations: every in-plane acceleration (pitch, forward and vertical of the rear frame,
//!   fork, front spin, swingarm, rear spin, …), and the longitudinal relaxation equations in
//!   the form κ′ − κ = 0 (the root of a zero relaxation rate, defined also without lag).
//!
//! Newton's method in scaled unknowns with a central-difference Jacobian, equilibrated residuals
//! (each row divided by its largest scaled Jacobian entry, at every iterate) and a
//! backtracking line search on the scaled residual norm ([`crate::analysis::newton`]). Continuation: the first solve is at
//! min(V, 1 m/s) from the design position; then the speed goes up in steps (halved on failure)
//! from the previous solution. A failure names the equation with the largest remaining residual
//! and the highest speed that was trimmed.
//!
//! Sag: front = fork travel from full extension (m along the steer axis, what the fork spring
//! sees); rear = shock travel from full extension (m of shock shortening). Both are therefore
//! in [0, travel] when the suspension is within its stroke.

use super::newton::{solve, NewtonOptions, Stuck};
use crate::model::{Inputs, ModelError, ModelWorkspace, MotorcycleModel, Slot, StateEntry};
use crate::multibody::{center_of_mass, BodyId};
use crate::vehicle::effects::Plane;
use crate::vehicle::MotorcycleTree;

/// Options of [`straight_trim`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimOptions {
    /// Convergence: every equation's residual below this (m/s², rad/s², 1/s).
    pub tolerance: f64,
    /// Newton iterations per continuation step.
    pub max_iterations: usize,
    /// First continuation speed (m/s).
    pub start_speed: f64,
    /// Initial continuation step (m/s).
    pub speed_step: f64,
    /// Smallest continuation step before giving up (m/s).
    pub min_speed_step: f64,
}

impl Default for TrimOptions {
    fn default() -> Self {
        TrimOptions {
            tolerance: 1e-9,
            max_iterations: 40,
            start_speed: 1.0,
            speed_step: 2.0,
            min_speed_step: 0.05,
        }
    }
}

/// Why a trim failed.
#[derive(Debug, thiserror::Error)]
pub enum TrimError {
    /// The speed is not a finite number > 0.
    #[error("speed {0} m/s: expected a finite speed > 0")]
    InvalidSpeed(f64),
    /// Newton's method did not close the equations.
    #[error(
        "no straight-running equilibrium found at {speed} m/s: the {equation} stayed at \
         {residual:.3e} after {iterations} iterations{reached}{hint}",
        reached = match (.reached, .last_loads) {
            (Some(v), Some((f, r))) => format!(
                " (trimmed up to {v} m/s, where the tyre loads were front {f:.1} N, rear {r:.1} N)"
            ),
            (Some(v), None) => format!(" (trimmed up to {v} m/s)"),
            _ => String::new(),
        },
        hint = .hint.as_ref().map(|h| format!("; likely cause: {h}")).unwrap_or_default()
    )]
    NoConvergence {
        /// The equation with the largest scaled residual.
        equation: String,
        /// Its residual (in its units).
        residual: f64,
        /// The speed being solved for when it failed (m/s).
        speed: f64,
        /// The highest speed trimmed on the way (m/s), if any.
        reached: Option<f64>,
        /// Newton iterations of the failing step.
        iterations: usize,
        /// Front and rear tyre loads (N) at the highest speed trimmed, if any: a load near zero
        /// says a wheel is about to leave the road.
        last_loads: Option<(f64, f64)>,
        /// The input that most likely makes the trim impossible, in a rider's words, where the
        /// statics of the file identify one ([`likely_cause`]).
        hint: Option<String>,
    },
    /// A trimmed state is not an equilibrium of the full reduced system (an asymmetric force).
    #[error("the trim at {speed} m/s leaves the out-of-plane equation `{name}` at {residual:.3e}")]
    Asymmetric {
        /// Speed (m/s).
        speed: f64,
        /// Reduced-state entry whose rate is not zero.
        name: String,
        /// Its rate.
        residual: f64,
    },
    /// The model could not be evaluated.
    #[error("model: {0}")]
    Model(#[from] ModelError),
}

/// Tyre slips at the trim.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimSlips {
    /// Longitudinal slip κ (-).
    pub kappa: f64,
    /// Slip angle α (rad).
    pub alpha: f64,
}

/// A straight-running equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct StraightTrim {
    /// Forward speed over the ground (m/s).
    pub speed: f64,
    /// Reduced state (layout [`MotorcycleModel::layout`]).
    pub state: Vec<f64>,
    /// Drive torque on the rear wheel (N m).
    pub drive_torque: f64,
    /// Steer torque that holds it (N m): 0 for a machine symmetric about its x–z plane;
    /// an asymmetric one (a compliance the chain's offset pull twists) needs a little.
    pub steer_torque: f64,
    /// Total mass (kg).
    pub total_mass: f64,
    /// Centre of mass, ground frame (m).
    pub cg: [f64; 3],
    /// Front tyre radial load (N).
    pub front_fz: f64,
    /// Rear tyre radial load (N).
    pub rear_fz: f64,
    /// Front contact point, ground frame (m).
    pub front_contact: [f64; 3],
    /// Rear contact point, ground frame (m).
    pub rear_contact: [f64; 3],
    /// Fork travel from full extension (m).
    pub front_sag: f64,
    /// Shock travel from full extension (m).
    pub rear_sag: f64,
    /// Pitch of the rear frame (rad, + nose down).
    pub pitch: f64,
    /// Front tyre slips.
    pub front_slips: TrimSlips,
    /// Rear tyre slips.
    pub rear_slips: TrimSlips,
    /// Front tyre longitudinal force (N, ISO-W) and rolling-resistance moment My (N m).
    pub front_fx_my: (f64, f64),
    /// Rear tyre longitudinal force (N) and My (N m).
    pub rear_fx_my: (f64, f64),
    /// Largest |entry| of the full reduced right-hand side at the trim.
    pub residual_norm: f64,
    /// Newton iterations, all continuation steps together.
    pub iterations: usize,
    /// Continuation steps taken.
    pub steps: usize,
}

impl StraightTrim {
    /// The inputs that hold it: the drive torque (and the steer torque of an asymmetric
    /// machine).
    pub fn inputs(&self) -> Inputs {
        Inputs {
            drive_torque: self.drive_torque,
            steer_torque: self.steer_torque,
            ..Inputs::default()
        }
    }
}

/// The unknowns and equations of the straight trim, chosen by class from the model's layout
/// (see the module docs): reduced-state indices.
#[derive(Debug, Clone)]
struct Unknowns {
    /// In-plane positions (z, pitch, fork, swingarm, in-plane effect coordinates).
    positions: Vec<usize>,
    /// Spin rates of the wheels (in-plane rates of ignorable joint coordinates), each with
    /// its wheel's unloaded radius (m).
    spins: Vec<(usize, f64)>,
    /// In-plane lags (κ′ per tyre) with their tyre (0 front, 1 rear).
    lags: Vec<(usize, usize)>,
    /// In-plane rates whose derivative must vanish (the accelerations).
    accelerations: Vec<usize>,
    /// Reduced indices of pitch, forward and vertical speed.
    pitch: usize,
    forward: usize,
    vertical: usize,
}

impl Unknowns {
    fn of(model: &MotorcycleModel) -> Self {
        let layout = model.layout();
        let t = &model.tree;
        let in_plane = |e: &StateEntry| e.plane == Plane::In;
        let mut u = Unknowns {
            positions: Vec::new(),
            spins: Vec::new(),
            lags: Vec::new(),
            accelerations: Vec::new(),
            pitch: layout.at("pitch"),
            forward: layout.at("forward_speed"),
            vertical: layout.at("vertical_speed"),
        };
        for (k, e) in layout
            .entries
            .iter()
            .enumerate()
            .filter(|(_, e)| in_plane(e))
        {
            match e.slot {
                Slot::Position(_) => u.positions.push(k),
                Slot::Speed(i) => {
                    u.accelerations.push(k);
                    if e.of_ignorable && i >= BASE_SPEEDS {
                        u.spins.push((k, wheel_radius(model, spin_body(t, i))));
                    }
                }
                Slot::Lag(i) => u.lags.push((k, i / 2)),
            }
        }
        u
    }

    /// Number of unknowns (= equations): positions, spins, lags and the drive torque.
    fn len(&self) -> usize {
        self.positions.len() + self.spins.len() + self.lags.len() + 1
    }

    /// Index of the drive torque among the unknowns.
    fn drive(&self) -> usize {
        self.len() - 1
    }

    /// The unknowns of a reduced state and drive torque, spins scaled by `ratio`.
    fn of_state(&self, x: &[f64], drive_torque: f64, ratio: f64) -> Vec<f64> {
        let mut p: Vec<f64> = self.positions.iter().map(|&k| x[k]).collect();
        p.extend(self.spins.iter().map(|&(k, _)| x[k] * ratio));
        p.extend(self.lags.iter().map(|&(k, _)| x[k]));
        p.push(drive_torque);
        p
    }

    /// Writes the unknowns `p` at forward speed `speed` into the reduced state `x`.
    fn to_state(&self, p: &[f64], speed: f64, x: &mut [f64]) {
        x.fill(0.0);
        let mut values = p.iter();
        for &k in &self.positions {
            x[k] = *values.next().expect("one value per unknown");
        }
        for &(k, _) in &self.spins {
            x[k] = *values.next().expect("one value per unknown");
        }
        for &(k, _) in &self.lags {
            x[k] = *values.next().expect("one value per unknown");
        }
        let pitch = x[self.pitch];
        x[self.forward] = speed * pitch.cos();
        x[self.vertical] = speed * pitch.sin();
    }

    /// Scales of the unknowns at `speed`: 0.01 for positions and lags, the rolling spin
    /// V / r of the smaller wheel (at least 1 rad/s) for the spins, 10 N m for the drive
    /// torque.
    fn scales(&self, speed: f64) -> Vec<f64> {
        let mut s = vec![0.01; self.positions.len()];
        let r_min = self.spins.iter().map(|s| s.1).fold(f64::INFINITY, f64::min);
        s.extend(self.spins.iter().map(|_| (speed / r_min).max(1.0)));
        s.extend(self.lags.iter().map(|_| 0.01));
        s.push(10.0);
        s
    }

    /// The range of the spin unknowns.
    fn spin_range(&self) -> std::ops::Range<usize> {
        self.positions.len()..self.positions.len() + self.spins.len()
    }
}

/// Number of generalized speeds of the floating base.
pub(crate) const BASE_SPEEDS: usize = 6;

/// Unloaded radius (m) of the wheel `body` (the tyre's, for the rolling spin V / r).
pub(crate) fn wheel_radius(model: &MotorcycleModel, body: BodyId) -> f64 {
    if body == model.tree.front_wheel {
        model.front_tyre.torus.unloaded_radius
    } else {
        model.rear_tyre.torus.unloaded_radius
    }
}

struct Solver<'a> {
    model: &'a MotorcycleModel,
    unknowns: Unknowns,
    ws: ModelWorkspace,
    x: Vec<f64>,
    xdot: Vec<f64>,
}

impl<'a> Solver<'a> {
    fn new(model: &'a MotorcycleModel) -> Self {
        let n = model.layout().len();
        Solver {
            model,
            unknowns: Unknowns::of(model),
            ws: ModelWorkspace::new(model),
            x: vec![0.0; n],
            xdot: vec![0.0; n],
        }
    }

    /// The names of the equations, in the order of the residual.
    fn equations(&self) -> Vec<String> {
        let layout = self.model.layout();
        let u = &self.unknowns;
        u.accelerations
            .iter()
            .chain(u.lags.iter().map(|(k, _)| k))
            .map(|&k| layout.entries[k].equation.clone())
            .collect()
    }

    fn residual(&mut self, p: &[f64], speed: f64) -> Result<Vec<f64>, ModelError> {
        let u = &self.unknowns;
        u.to_state(p, speed, &mut self.x);
        let inputs = Inputs {
            drive_torque: p[u.drive()],
            ..Inputs::default()
        };
        self.model
            .f_reduced(&mut self.ws, &self.x, &inputs, &mut self.xdot)?;
        let mut r: Vec<f64> = u.accelerations.iter().map(|&k| self.xdot[k]).collect();
        // The relaxation equations as "lagged slip = instantaneous slip": the same root as a
        // zero rate |Vx|·(κ − κ′)/σκ, but also defined when a file has no relaxation length
        // (then the rate is identically zero and the state is unused).
        for &(k, tyre) in &u.lags {
            let contact = match tyre {
                0 => self.ws.front_contact(),
                _ => self.ws.rear_contact(),
            };
            r.push(self.x[k] - contact.map_or(0.0, |c| c.slips.kappa));
        }
        Ok(r)
    }

    /// Newton from `p0` at `speed` ([`crate::analysis::newton`]): the solution and the
    /// iterations, or why it stopped.
    fn solve(
        &mut self,
        p0: &[f64],
        speed: f64,
        opts: &TrimOptions,
    ) -> Result<(Vec<f64>, usize), Stuck<ModelError>> {
        let newton = NewtonOptions {
            tolerance: opts.tolerance,
            max_iterations: opts.max_iterations,
            ..NewtonOptions::default()
        };
        let scale = self.unknowns.scales(speed);
        solve(|p| self.residual(p, speed), p0, &scale, &newton)
    }
}

/// The body of the joint with q/v index `index`.
pub(crate) fn spin_body(tree: &MotorcycleTree, index: usize) -> BodyId {
    tree.joints
        .iter()
        .find(|j| j.index == index)
        .map(|j| j.body)
        .expect("a joint rate belongs to a joint")
}

/// The input of `model` that most likely makes a straight run impossible, in a rider's words,
/// when the statics of the file point at one: a suspension whose spring cannot carry its share of
/// the static weight within its travel (it would sit on its bump stop), or a tyre loaded far
/// beyond its nominal load (FNOMIN). `None` when nothing stands out.
pub fn likely_cause(model: &MotorcycleModel) -> Option<String> {
    let spec = &model.spec;
    let g = spec.gravity;
    let loads = spec.static_loads();
    let b = &spec.bodies;
    // Sprung share of each wheel load: minus what hangs below the spring.
    let front_unsprung = (b.front_wheel.mass + b.fork_sliders.mass) * g;
    let fork_needed = (loads.front - front_unsprung) * spec.geometry.caster.cos();
    let rear_unsprung = (b.rear_wheel.mass + 0.5 * b.swingarm.mass) * g;
    let ratio = spec
        .rear_suspension
        .motion_ratio(spec.points.swingarm_pivot, spec.points.rear_wheel_centre);
    let shock_needed = (loads.rear - rear_unsprung) / ratio;
    for (what, key, element, needed) in [
        ("fork", "front_suspension.spring", &model.fork, fork_needed),
        (
            "rear shock",
            "rear_suspension.spring",
            &model.shock,
            shock_needed,
        ),
    ] {
        let most = element.spring_force(element.travel);
        if needed > most {
            return Some(format!(
                "the {what} spring gives at most {most:.0} N at full travel ({:.0} mm) but \
                 carrying the static weight takes about {needed:.0} N: the {what} would sit on \
                 its bump stop; check {key} (stiffer or with preload) and the masses",
                element.travel * 1000.0
            ));
        }
    }
    for (what, key, load, tyre) in [
        ("front", "front_tyre", loads.front, &model.front_tyre),
        ("rear", "rear_tyre", loads.rear, &model.rear_tyre),
    ] {
        let nominal = tyre.tyre.props.params.fnomin;
        if load > 5.0 * nominal {
            return Some(format!(
                "the {what} tyre carries {load:.0} N standing, {:.1} times its nominal load \
                 FNOMIN {nominal:.0} N: outside what its Magic Formula fit describes; check \
                 {key}.file and the masses",
                load / nominal
            ));
        }
    }
    None
}

/// The straight-running trim of `model` at `speed` (m/s), with default options.
pub fn straight_trim(model: &MotorcycleModel, speed: f64) -> Result<StraightTrim, TrimError> {
    straight_trim_with(model, speed, &TrimOptions::default())
}

/// The straight-running trim of `model` at `speed` (m/s), Newton started from the trim `near`
/// at a nearby speed (its wheel spins scaled to the new speed): the step of a speed sweep. When
/// that does not converge, the full continuation of [`straight_trim_with`] is run instead, so
/// the result does not depend on the start beyond the tolerance.
pub fn straight_trim_near(
    model: &MotorcycleModel,
    speed: f64,
    near: &StraightTrim,
    opts: &TrimOptions,
) -> Result<StraightTrim, TrimError> {
    if !(speed.is_finite() && speed > 0.0) {
        return Err(TrimError::InvalidSpeed(speed));
    }
    let mut solver = Solver::new(model);
    let p = solver
        .unknowns
        .of_state(&near.state, near.drive_torque, speed / near.speed);
    match solver.solve(&p, speed, opts) {
        Ok((sol, its)) => finish(&mut solver, &sol, speed, its, 1),
        Err(_) => straight_trim_with(model, speed, opts),
    }
}

/// The straight-running trim of `model` at `speed` (m/s).
pub fn straight_trim_with(
    model: &MotorcycleModel,
    speed: f64,
    opts: &TrimOptions,
) -> Result<StraightTrim, TrimError> {
    if !(speed.is_finite() && speed > 0.0) {
        return Err(TrimError::InvalidSpeed(speed));
    }
    let mut solver = Solver::new(model);
    let mut v_now = opts.start_speed.min(speed);
    // Start: the design position lowered onto the static tyre deflections.
    let loads = model.spec.static_loads();
    let cz_f = model.front_tyre.tyre.props.params.vertical_stiffness;
    let cz_r = model.rear_tyre.tyre.props.params.vertical_stiffness;
    let (d_f, d_r) = (loads.front / cz_f, loads.rear / cz_r);
    let pitch0 = (d_f - d_r) / model.spec.geometry.wheelbase;
    let layout = model.layout();
    let mut start = vec![0.0; layout.len()];
    start[layout.at("z")] = -d_r;
    start[layout.at("pitch")] = pitch0;
    for &(k, r) in &solver.unknowns.spins {
        start[k] = v_now / r;
    }
    let mut p = solver.unknowns.of_state(&start, 0.0, 1.0);
    let spins = solver.unknowns.spin_range();
    let mut reached: Option<f64> = None;
    let mut step = opts.speed_step;
    let mut steps = 0;
    let mut iterations = 0;
    let mut last_good = p.clone();
    loop {
        match solver.solve(&p, v_now, opts) {
            Ok((sol, its)) => {
                last_good.clone_from(&sol);
                p = sol;
                iterations += its;
                steps += 1;
                reached = Some(v_now);
                if v_now >= speed {
                    break;
                }
                if its <= 3 {
                    // easy step: take longer ones (up to 4× the initial step)
                    step = (2.0 * step).min(4.0 * opts.speed_step);
                }
                let next = (v_now + step).min(speed);
                for s in &mut p[spins.clone()] {
                    *s *= next / v_now;
                }
                v_now = next;
            }
            Err(Stuck::Model(e)) if reached.is_none() => return Err(TrimError::Model(e)),
            Err(stuck) => {
                let (eq, residual, its) = match stuck {
                    Stuck::Equation {
                        equation,
                        residual,
                        iterations,
                    } => (equation, residual, iterations),
                    Stuck::Model(_) => (usize::MAX, f64::NAN, 0),
                };
                let fail = |solver: &mut Solver<'_>| {
                    let last_loads = reached.and_then(|v| {
                        solver.residual(&last_good, v).ok()?;
                        Some((solver.ws.front_contact()?.fz, solver.ws.rear_contact()?.fz))
                    });
                    TrimError::NoConvergence {
                        equation: solver.equations().get(eq).cloned().unwrap_or_else(|| {
                            "model evaluation (the state left the model's domain)".into()
                        }),
                        residual,
                        speed: v_now,
                        reached,
                        iterations: its,
                        last_loads,
                        hint: likely_cause(model),
                    }
                };
                let Some(prev) = reached else {
                    return Err(fail(&mut solver));
                };
                step *= 0.5;
                if step < opts.min_speed_step {
                    return Err(fail(&mut solver));
                }
                // back to the last solution and a smaller step
                let next = prev + step;
                p.clone_from(&last_good);
                for s in &mut p[spins.clone()] {
                    *s *= next / prev;
                }
                v_now = next;
            }
        }
    }
    finish(&mut solver, &last_good, speed, iterations, steps)
}

fn finish(
    solver: &mut Solver<'_>,
    p: &[f64],
    speed: f64,
    iterations: usize,
    steps: usize,
) -> Result<StraightTrim, TrimError> {
    let model = solver.model;
    solver.residual(p, speed)?;
    let layout = model.layout();
    let mut inputs = Inputs {
        drive_torque: p[solver.unknowns.drive()],
        ..Inputs::default()
    };
    let worst_out_of_plane = solver
        .xdot
        .iter()
        .enumerate()
        .filter(|(k, r)| layout.entries[*k].plane == Plane::Out && r.abs() > 1e-6)
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .map(|(k, r)| (k, *r));
    if let Some((k, residual)) = worst_out_of_plane {
        // an asymmetric machine (an effect's compliance twisted by the chain's offset pull):
        // solved again with every coordinate free, as a turn of curvature zero
        let (state, with) = super::cornering::straight_with_every_coordinate(
            model,
            speed,
            &solver.x,
            inputs.drive_torque,
        )
        .map_err(|_| TrimError::Asymmetric {
            speed,
            name: layout.entries[k].name.clone(),
            residual,
        })?;
        solver.x = state;
        inputs = with;
        model.f_reduced(&mut solver.ws, &solver.x, &inputs, &mut solver.xdot)?;
    }
    let residual_norm = solver.xdot.iter().fold(0.0_f64, |m, r| m.max(r.abs()));
    let (front, rear) = match (solver.ws.front_contact(), solver.ws.rear_contact()) {
        (Some(f), Some(r)) => (*f, *r),
        _ => unreachable!("evaluate always stores both contacts"),
    };
    let q = model.full_from_reduced(&solver.x);
    let cg = center_of_mass(&model.tree.model, &mut solver.ws.mb, &q[..layout.nq]);
    let p3 = |v: &nalgebra::Vector3<f64>| [v.x, v.y, v.z];
    Ok(StraightTrim {
        speed,
        state: solver.x.clone(),
        drive_torque: inputs.drive_torque,
        steer_torque: inputs.steer_torque,
        total_mass: model.tree.model.total_mass(),
        cg: p3(&cg),
        front_fz: front.fz,
        rear_fz: rear.fz,
        front_contact: p3(&front.geometry.p_contact_ground),
        rear_contact: p3(&rear.geometry.p_contact_ground),
        front_sag: model.fork.design_travel + solver.x[layout.at("fork")],
        rear_sag: model.shock_travel(solver.x[layout.at("swingarm")]),
        pitch: solver.x[layout.at("pitch")],
        front_slips: TrimSlips {
            kappa: front.slips.kappa,
            alpha: front.slips.alpha,
        },
        rear_slips: TrimSlips {
            kappa: rear.slips.kappa,
            alpha: rear.slips.alpha,
        },
        front_fx_my: (front.output.fx, front.output.my),
        rear_fx_my: (rear.output.fx, rear.output.my),
        residual_norm,
        iterations,
        steps,
    })
}

/// The JSON of a straight-running trim (SI units; angles in rad except `pitch_deg`).
#[derive(Debug, Clone, serde::Serialize)]
#[allow(missing_docs)] // the keys are documented on `wobble trim --json` and in docs/
pub struct TrimReport<'a> {
    pub vehicle: &'a str,
    pub dof: usize,
    pub states: Vec<String>,
    pub effects: Vec<&'static str>,
    pub speed: f64,
    pub total_mass: f64,
    pub weight: f64,
    pub cg: [f64; 3],
    pub front_fz: f64,
    pub rear_fz: f64,
    pub front_share: f64,
    pub front_sag: f64,
    pub rear_sag: f64,
    pub front_travel: f64,
    pub rear_travel: f64,
    pub pitch_deg: f64,
    pub drive_torque: f64,
    pub front_kappa: f64,
    pub front_alpha: f64,
    pub rear_kappa: f64,
    pub rear_alpha: f64,
    pub front_fx: f64,
    pub rear_fx: f64,
    pub front_my: f64,
    pub rear_my: f64,
    pub residual_norm: f64,
    pub iterations: usize,
    pub continuation_steps: usize,
}

/// The trim `t` of `model` as `wobble trim --json` prints it.
pub fn trim_report<'a>(model: &'a MotorcycleModel, t: &StraightTrim) -> TrimReport<'a> {
    TrimReport {
        vehicle: &model.spec.name,
        dof: model.dof(),
        states: model.state_names(),
        effects: model.effect_names(),
        speed: t.speed,
        total_mass: t.total_mass,
        weight: t.total_mass * model.spec.gravity,
        cg: t.cg,
        front_fz: t.front_fz,
        rear_fz: t.rear_fz,
        front_share: t.front_fz / (t.front_fz + t.rear_fz),
        front_sag: t.front_sag,
        rear_sag: t.rear_sag,
        front_travel: model.fork.travel,
        rear_travel: model.shock.travel,
        pitch_deg: t.pitch.to_degrees(),
        drive_torque: t.drive_torque,
        front_kappa: t.front_slips.kappa,
        front_alpha: t.front_slips.alpha,
        rear_kappa: t.rear_slips.kappa,
        rear_alpha: t.rear_slips.alpha,
        front_fx: t.front_fx_my.0,
        rear_fx: t.rear_fx_my.0,
        front_my: t.front_fx_my.1,
        rear_my: t.rear_fx_my.1,
        residual_norm: t.residual_norm,
        iterations: t.iterations,
        continuation_steps: t.steps,
    }
}
