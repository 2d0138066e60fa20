//! The motorcycle model: the multibody tree of [`crate::vehicle::build_tree`] with its force
//! elements (suspension, tyres, drive, brakes, aerodynamics, steer torque), the state layout and
//! the right-hand side ẋ = f(x, u).
//!
//! # Assembly
//!
//! The model is built from the spec and the effects it enables: the tree
//! ([`crate::vehicle::build_tree`], with the joints effects add), the state layout derived from
//! it ([`StateLayout::of_tree`]: names, units, planes, which entries are reduced — nothing
//! hand-listed), and a list of [`ForceElement`]s evaluated in a loop. Every index a force
//! element uses is looked up by coordinate name when the model is built.
//!
//! # State
//!
//! Full state ([`StateLayout::full_len`]): q, v and two relaxation states per tyre (front κ′,
//! front tan α′, rear κ′, rear tan α′); see [`state`](StateLayout) for the order. The 11-DOF
//! base has 26 entries.
//!
//! Reduced state ([`StateLayout::len`]; 21 for the base): the full state without ground x, y,
//! yaw and the wheel spin angles. Nothing in the forces depends on them on a flat road in still
//! air: the tyre contact uses the wheel-centre position's height, the axle direction and
//! velocities (not the spin angle of a round wheel, not x, y or the heading), aerodynamics uses
//! the air-relative velocity only, gravity is along z. So f_reduced evaluates the full model
//! with those coordinates at zero.
//!
//! # Inputs
//!
//! [`Inputs`]: steer torque (N m, about the steer axis on the steering head, reaction on the
//! rear frame), drive torque (N m, on the rear wheel about its axle, through the chain),
//! front and rear brake torques (N m, ≥ 0, against the spin of the wheel relative to its
//! carrier: fork sliders and swingarm).
//!
//! # Force elements
//!
//! - Fork: [`SuspensionElement`] along the slider coordinate, travel = design travel + q_fork.
//! - Rear shock: between its hard points on the rear frame and the swingarm; its length depends
//!   on the swingarm angle alone, so its force enters as the generalized force F·dL/dq on the
//!   swingarm joint (virtual work of equal and opposite forces at the two mounts; exact).
//! - Tyres: [`contact::evaluate`] per wheel, the wrench applied at the wheel centre. Both tyres
//!   are evaluated as written in their files (a single-track vehicle has no side;
//!   `MountedSide::Left` is "as written" for SYMMETRIC and LEFT files). With a crown radius
//!   above zero the torus already produces the camber overturning moment, so QSX1 and QSX2 are zeroed
//!   in the model's copy of the tyre (see the contact module docs); with rc = 0 they are kept.
//! - Drive: the chain. The drive torque T is the torque the chain puts on the rear wheel; the
//!   tension P = T / r_rear acts along the upper run, tangent to both sprockets (its line
//!   recomputed from the swingarm angle, at the file's chain line y), on the rear wheel at the
//!   rear sprocket's tangent point and, equal and opposite, on the rear frame at the engine
//!   sprocket's tangent point (engine and sprocket are on the frame, so the crankcase reaction
//!   is included). The wheel bearing passes the net force on to the swingarm: that is the
//!   chain's squat/anti-squat effect. A negative T (engine braking) uses the same line (really
//!   the lower run: a small error in the pull direction only).
//! - Brakes: joint torques on the wheel spin coordinates (the pair acts between the wheel and
//!   its carrier: fork sliders, swingarm). The brake torque is smoothed through zero relative
//!   spin with tanh(ω/0.5 rad/s) so that f stays continuous. `[brakes] front_share` is not used
//!   here: the inputs give each torque (a rider model splits a demand with it).
//! - Aerodynamics: drag against the air-relative velocity of the centre of pressure, lift up,
//!   at the centre of pressure on the rear frame.
//! - Joint spring–dampers of effects: −k·q − c·q̇ on the joint's coordinate (a steering damper
//!   has k = 0; a compliance both).
//! - Aerodynamics also puts a pitching moment on the rear frame ([`AeroElement::wrench`]).

pub mod benchmark;
pub mod curve;
pub mod elements;
mod error;
pub mod knife_edge;
mod loads;
mod state;
pub mod steer_feedback;
mod tyres;

use nalgebra::{Matrix3, Vector3};

pub use curve::Curve;
pub use elements::{AeroElement, SuspensionElement};
pub use error::ModelError;
pub use loads::{
    HeadBearings, JointLoad, Loads, ShockLoad, TyreLoad, CSV_HEADER as LOADS_CSV_HEADER,
};
pub use state::{Inputs, Slot, StateEntry, StateLayout};
pub use tyres::{scale_key, scaled_properties, ModelTyre};

use crate::multibody::{
    angular_velocity_ground, configuration_rate, forward_dynamics_after_kinematics,
    forward_kinematics, point_position, point_velocity, BodyId, Workspace,
};
use crate::tyre::contact::{self, RelaxationState, TyreContact, WheelState};
use crate::vehicle::effects::{Addition, Axle, JointRef};
use crate::vehicle::{build_tree, MotorcycleSpec, MotorcycleTree};

/// The motorcycle model: tree, tyres and force elements. Immutable; evaluate with a
/// [`ModelWorkspace`].
#[derive(Debug, Clone)]
pub struct MotorcycleModel {
    /// The spec it was built from.
    pub spec: MotorcycleSpec,
    /// Multibody tree and body ids.
    pub tree: MotorcycleTree,
    /// Front tyre.
    pub front_tyre: ModelTyre,
    /// Rear tyre.
    pub rear_tyre: ModelTyre,
    /// Fork spring–damper.
    pub fork: SuspensionElement,
    /// Rear shock spring–damper (all units).
    pub shock: SuspensionElement,
    /// Aerodynamics, if the file has any.
    pub aero: Option<AeroElement>,
    /// The state layout derived from the tree.
    pub layout: StateLayout,
    /// The force elements, in the order they are evaluated.
    pub elements: Vec<ForceElement>,
    /// Reduced-state index and q index of every position in the reduced state.
    reduced_positions: Vec<(usize, usize)>,
    /// q (= v − 0) index of the swingarm joint, for the shock and chain geometry.
    swingarm: usize,
    /// Lower shock mount relative to the pivot, rear-frame axes at swingarm angle 0 (m).
    shock_lower_from_pivot: Vector3<f64>,
    /// Swingarm pivot in rear-frame coordinates (m).
    pivot: Vector3<f64>,
    /// Upper shock mount in rear-frame coordinates (m).
    shock_upper: Vector3<f64>,
    /// Shock length at the design position (m).
    shock_design_length: f64,
    /// Chain geometry.
    chain: Chain,
}

/// A force element of the model: what it acts on, found by name when the model is built.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ForceElement {
    /// The front (0) or rear (1) tyre: its contact wrench at the wheel centre and its lags.
    Tyre(usize),
    /// Drag and lift at the centre of pressure on the rear frame.
    Aero,
    /// The chain pull of the drive torque between the rear wheel and the rear frame.
    Chain,
    /// The rider's steer torque on the joint with this q/v index.
    SteerTorque(usize),
    /// The fork spring–damper along the joint with this index.
    Fork(usize),
    /// The rear shock's generalized force on the swingarm joint with this index.
    Shock(usize),
    /// The brake torque of input `input` (2 front, 3 rear) on the spin joint `index`.
    Brake {
        /// Joint index.
        index: usize,
        /// Position in [`Inputs::to_array`].
        input: usize,
    },
    /// A linear spring–damper −k·q − c·q̇ on the joint `index` (an effect's).
    SpringDamper {
        /// Joint index.
        index: usize,
        /// k (N m/rad or N/m).
        stiffness: f64,
        /// c (N m s/rad or N s/m).
        damping: f64,
    },
}

/// The chain drive in rear-frame coordinates.
#[derive(Debug, Clone, PartialEq)]
struct Chain {
    /// Engine sprocket centre (m), its y the chain line.
    front_centre: Vector3<f64>,
    /// Rear wheel centre relative to the pivot at swingarm angle 0 (m).
    rear_from_pivot: Vector3<f64>,
    /// Pitch radii (m).
    front_radius: f64,
    rear_radius: f64,
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

/// Buffers of one evaluation of the model; make one per thread with [`ModelWorkspace::new`].
#[derive(Debug, Clone)]
pub struct ModelWorkspace {
    /// The multibody workspace (poses, twists, M, … of the last evaluation).
    pub mb: Workspace,
    q: Vec<f64>,
    v: Vec<f64>,
    tau: Vec<f64>,
    qdot: Vec<f64>,
    relax: [RelaxationState; 2],
    contacts: [Option<TyreContact>; 2],
    shock_travel: f64,
}

impl ModelWorkspace {
    /// Buffers for `model`.
    pub fn new(model: &MotorcycleModel) -> Self {
        let m = &model.tree.model;
        ModelWorkspace {
            mb: Workspace::new(m),
            q: vec![0.0; m.nq()],
            v: vec![0.0; m.nv()],
            tau: vec![0.0; m.nv()],
            qdot: vec![0.0; m.nq()],
            relax: [RelaxationState::ZERO; 2],
            contacts: [None, None],
            shock_travel: 0.0,
        }
    }

    /// The front tyre contact of the last evaluation.
    pub fn front_contact(&self) -> Option<&TyreContact> {
        self.contacts[0].as_ref()
    }

    /// The rear tyre contact of the last evaluation.
    pub fn rear_contact(&self) -> Option<&TyreContact> {
        self.contacts[1].as_ref()
    }

    /// Rear shock travel (m, compression from full extension) of the last evaluation.
    pub fn shock_travel(&self) -> f64 {
        self.shock_travel
    }
}

impl MotorcycleModel {
    /// Builds the model of `spec` with its effects: the tree, both tyres (from the properties
    /// the spec read), the layout and the force elements.
    pub fn new(spec: &MotorcycleSpec) -> Result<Self, ModelError> {
        let tree = build_tree(spec)?;
        let front_tyre =
            ModelTyre::with_effects(&spec.front_wheel.tyre, Axle::Front, &spec.effects)?;
        let rear_tyre = ModelTyre::with_effects(&spec.rear_wheel.tyre, Axle::Rear, &spec.effects)?;
        let rs = &spec.rear_suspension;
        let pivot = v3(spec.points.swingarm_pivot);
        let layout = StateLayout::of_tree(&tree);
        let reduced_positions = layout
            .entries
            .iter()
            .enumerate()
            .filter_map(|(k, e)| match e.slot {
                Slot::Position(i) => Some((k, i)),
                _ => None,
            })
            .collect();
        let aero = AeroElement::of_spec(spec);
        Ok(MotorcycleModel {
            elements: force_elements(spec, &tree, aero.is_some())?,
            swingarm: joint_index(&tree, "swingarm"),
            spec: spec.clone(),
            front_tyre,
            rear_tyre,
            fork: SuspensionElement::new(&spec.front_suspension.element),
            shock: SuspensionElement::new(&rs.element),
            aero,
            layout,
            reduced_positions,
            shock_lower_from_pivot: v3(rs.lower_mount) - pivot,
            pivot,
            shock_upper: v3(rs.upper_mount),
            shock_design_length: rs.design_length(),
            chain: Chain {
                front_centre: v3(spec.drive.front_sprocket_centre),
                rear_from_pivot: v3(spec.points.rear_wheel_centre) - pivot,
                front_radius: spec.drive.front_sprocket_radius,
                rear_radius: spec.drive.rear_sprocket_radius,
            },
            tree,
        })
    }

    /// Layout of the reduced state.
    pub fn layout(&self) -> &StateLayout {
        &self.layout
    }

    /// Degrees of freedom: the number of generalized speeds (11 for the base model).
    pub fn dof(&self) -> usize {
        self.layout.nv
    }

    /// The names of the reduced states, in the linearization's order.
    pub fn state_names(&self) -> Vec<String> {
        self.layout.names().iter().map(|s| s.to_string()).collect()
    }

    /// The names of the effects the model was built with, in the vehicle file's order.
    pub fn effect_names(&self) -> Vec<&'static str> {
        self.spec.effects.iter().map(|e| e.name).collect()
    }

    /// Shock length (m), its derivative with respect to the swingarm angle (m/rad) at swingarm
    /// angle `angle` (rad from design).
    pub fn shock_length(&self, angle: f64) -> (f64, f64) {
        let (s, c) = angle.sin_cos();
        let r = self.shock_lower_from_pivot;
        let rot = Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c);
        let r_now = rot * r;
        let lower = self.pivot + r_now;
        let d = self.shock_upper - lower;
        let len = d.norm();
        let dlower = Vector3::y().cross(&r_now);
        (len, -d.dot(&dlower) / len)
    }

    /// The upper chain run at swingarm angle `angle` (rad from design), rear-frame coordinates:
    /// unit direction from the rear sprocket towards the engine sprocket, the tangent point on
    /// the rear sprocket and the one on the engine sprocket (m).
    pub fn chain_run(&self, angle: f64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let c = &self.chain;
        let (s, co) = angle.sin_cos();
        let r = c.rear_from_pivot;
        let rear = self.pivot + Vector3::new(co * r.x + s * r.z, r.y, -s * r.x + co * r.z);
        let (dx, dz) = (c.front_centre.x - rear.x, c.front_centre.z - rear.z);
        let beta = dz.atan2(dx)
            - ((c.rear_radius - c.front_radius) / dx.hypot(dz))
                .clamp(-1.0, 1.0)
                .asin();
        let (sb, cb) = beta.sin_cos();
        let along = Vector3::new(cb, 0.0, sb);
        let normal = Vector3::new(-sb, 0.0, cb);
        let y = Vector3::new(0.0, c.front_centre.y - rear.y, 0.0);
        (
            along,
            rear + y + c.rear_radius * normal,
            c.front_centre + c.front_radius * normal,
        )
    }

    /// Rear shock travel (m from full extension) at swingarm angle `angle` (rad from design).
    pub fn shock_travel(&self, angle: f64) -> f64 {
        self.shock.design_travel + self.shock_design_length - self.shock_length(angle).0
    }

    /// The full-state right-hand side: `xdot = f(x, u)` (lengths [`StateLayout::full_len`]).
    pub fn f_full(
        &self,
        ws: &mut ModelWorkspace,
        x: &[f64],
        u: &Inputs,
        xdot: &mut [f64],
    ) -> Result<(), ModelError> {
        let (nq, nv) = (self.layout.nq, self.layout.nv);
        let n = self.layout.full_len();
        assert!(x.len() == n && xdot.len() == n, "full state length");
        ws.q.copy_from_slice(&x[..nq]);
        ws.v.copy_from_slice(&x[nq..nq + nv]);
        set_relax(&mut ws.relax, &x[nq + nv..]);
        self.evaluate(ws, u)?;
        xdot[..nq].copy_from_slice(&ws.qdot);
        xdot[nq..nq + nv].copy_from_slice(ws.mb.vdot());
        write_relax_rates(ws, &mut xdot[nq + nv..]);
        Ok(())
    }

    /// The reduced-state right-hand side: `xdot_r = f_r(x_r, u)` (lengths
    /// [`StateLayout::len`]), evaluated with the ignorable positions at zero (see the module
    /// docs).
    pub fn f_reduced(
        &self,
        ws: &mut ModelWorkspace,
        x: &[f64],
        u: &Inputs,
        xdot: &mut [f64],
    ) -> Result<(), ModelError> {
        let n = self.layout.len();
        assert!(x.len() == n && xdot.len() == n, "reduced state length");
        let (v0, nv) = (self.reduced_positions.len(), self.layout.nv);
        ws.q.fill(0.0);
        for &(k, i) in &self.reduced_positions {
            ws.q[i] = x[k];
        }
        ws.v.copy_from_slice(&x[v0..v0 + nv]);
        set_relax(&mut ws.relax, &x[v0 + nv..]);
        self.evaluate(ws, u)?;
        for &(k, i) in &self.reduced_positions {
            xdot[k] = ws.qdot[i];
        }
        xdot[v0..v0 + nv].copy_from_slice(ws.mb.vdot());
        write_relax_rates(ws, &mut xdot[v0 + nv..]);
        Ok(())
    }

    /// The reduced state of a full state (the ignorable positions left out).
    pub fn reduced_from_full(&self, x: &[f64]) -> Vec<f64> {
        (0..self.layout.len())
            .map(|k| x[self.layout.full_index(k)])
            .collect()
    }

    /// The full state of a reduced state (the ignorable positions zero).
    pub fn full_from_reduced(&self, xr: &[f64]) -> Vec<f64> {
        let mut x = vec![0.0; self.layout.full_len()];
        for (k, value) in xr.iter().enumerate() {
            x[self.layout.full_index(k)] = *value;
        }
        x
    }

    fn wheel_contact(
        &self,
        ws: &ModelWorkspace,
        body: BodyId,
        tyre: &ModelTyre,
        relax: &RelaxationState,
        which: &'static str,
    ) -> Result<TyreContact, ModelError> {
        let pose = ws.mb.body_pose(body);
        let wheel = WheelState {
            p_wc_ground: *pose.translation(),
            axle_ground: pose.rotation().column(1).into_owned(),
            v_wc_ground: point_velocity(&ws.mb, body, &Vector3::zeros()),
            omega_ground: angular_velocity_ground(&ws.mb, body),
        };
        contact::evaluate(&tyre.tyre, &tyre.torus, &wheel, Some(relax), &tyre.options).map_err(
            |source| ModelError::Contact {
                which,
                cause: source,
            },
        )
    }

    /// Forces, dynamics and rates for the q, v and lags already in `ws`.
    fn evaluate(&self, ws: &mut ModelWorkspace, u: &Inputs) -> Result<(), ModelError> {
        if let Some(index) = ws.q.iter().chain(&ws.v).position(|x| !x.is_finite()) {
            return Err(ModelError::NonFiniteState { index });
        }
        forward_kinematics(&self.tree.model, &mut ws.mb, &ws.q, &ws.v);
        ws.mb.external_forces_mut().clear();
        ws.tau.fill(0.0);
        for element in &self.elements {
            self.apply(*element, ws, u)?;
        }
        // q and v are unchanged since the kinematics above
        let m = &self.tree.model;
        forward_dynamics_after_kinematics(m, &mut ws.mb, &ws.tau)?;
        configuration_rate(m, &ws.q, &ws.v, &mut ws.qdot)?;
        Ok(())
    }

    /// Adds the forces of `element` to the external forces or joint forces of `ws`.
    fn apply(
        &self,
        element: ForceElement,
        ws: &mut ModelWorkspace,
        u: &Inputs,
    ) -> Result<(), ModelError> {
        let t = &self.tree;
        match element {
            ForceElement::Tyre(k) => {
                let (body, tyre, which) = match k {
                    0 => (t.front_wheel, &self.front_tyre, "front"),
                    _ => (t.rear_wheel, &self.rear_tyre, "rear"),
                };
                let c = self.wheel_contact(ws, body, tyre, &ws.relax[k], which)?;
                let w = &c.wrench;
                ws.mb.external_forces_mut().add_wrench_at_ground_point(
                    body,
                    &w.p_wc_ground,
                    &w.force_ground,
                    &w.moment_wc_ground,
                );
                ws.contacts[k] = Some(c);
            }
            ForceElement::Aero => {
                if let Some(a) = &self.aero {
                    let p = Vector3::from(a.centre_of_pressure);
                    let at = point_position(&ws.mb, t.rear_frame, &p);
                    let (force, moment) = a.wrench(&point_velocity(&ws.mb, t.rear_frame, &p));
                    ws.mb.external_forces_mut().add_wrench_at_ground_point(
                        t.rear_frame,
                        &at,
                        &force,
                        &moment,
                    );
                }
            }
            ForceElement::Chain => {
                if u.drive_torque != 0.0 {
                    let (along, rear_point, front_point) = self.chain_run(ws.q[self.swingarm]);
                    let frame = ws.mb.body_pose(t.rear_frame);
                    let pull =
                        frame.transform_vector(&along) * (u.drive_torque / self.chain.rear_radius);
                    let at_wheel = frame.transform_point(&rear_point);
                    let at_frame = frame.transform_point(&front_point);
                    let ext = ws.mb.external_forces_mut();
                    ext.add_force_at_ground_point(t.rear_wheel, &at_wheel, &pull);
                    ext.add_force_at_ground_point(t.rear_frame, &at_frame, &(-pull));
                }
            }
            ForceElement::SteerTorque(i) => ws.tau[i] += u.steer_torque,
            ForceElement::Fork(i) => {
                let travel = self.fork.design_travel + ws.q[i];
                ws.tau[i] -= self.fork.force(travel, ws.v[i]);
            }
            ForceElement::Shock(i) => {
                let (len, dlen) = self.shock_length(ws.q[i]);
                let travel = self.shock.design_travel + self.shock_design_length - len;
                let rate = -dlen * ws.v[i];
                ws.shock_travel = travel;
                ws.tau[i] += self.shock.force(travel, rate) * dlen;
            }
            ForceElement::Brake { index, input } => {
                let torque = u.to_array()[input];
                ws.tau[index] -= torque * brake_direction(ws.v[index]);
            }
            ForceElement::SpringDamper {
                index,
                stiffness,
                damping,
            } => ws.tau[index] -= stiffness * ws.q[index] + damping * ws.v[index],
        }
        Ok(())
    }
}

/// The q (and v) index of the joint `name` of the base tree.
fn joint_index(tree: &MotorcycleTree, name: &str) -> usize {
    tree.joint(name)
        .unwrap_or_else(|| panic!("the base tree has the joint `{name}`"))
        .index
}

/// The force elements of `spec` on `tree`, in the order they are evaluated: the external
/// forces (tyres, aero, chain), then the joint forces (steer torque, fork, shock, brakes and the
/// effects' spring–dampers).
fn force_elements(
    spec: &MotorcycleSpec,
    tree: &MotorcycleTree,
    aero: bool,
) -> Result<Vec<ForceElement>, ModelError> {
    let joint = |name| joint_index(tree, name);
    let mut out = vec![ForceElement::Tyre(0), ForceElement::Tyre(1)];
    if aero {
        out.push(ForceElement::Aero);
    }
    out.extend([
        ForceElement::Chain,
        ForceElement::SteerTorque(joint("steer")),
        ForceElement::Fork(joint("fork")),
        ForceElement::Shock(joint("swingarm")),
        ForceElement::Brake {
            index: joint("front_spin"),
            input: 2,
        },
        ForceElement::Brake {
            index: joint("rear_spin"),
            input: 3,
        },
    ]);
    for (e, a) in spec
        .effects
        .iter()
        .flat_map(|e| e.additions.iter().map(move |a| (e, a)))
    {
        match *a {
            Addition::JointDamper { joint: j, damping } if damping != 0.0 => {
                let name = match j {
                    JointRef::Steer => "steer",
                };
                out.push(ForceElement::SpringDamper {
                    index: joint(name),
                    stiffness: 0.0,
                    damping,
                });
            }
            Addition::Joint(j) => {
                let index = tree
                    .joint(j.coordinate)
                    .expect("build_tree adds every joint addition")
                    .index;
                out.push(ForceElement::SpringDamper {
                    index,
                    stiffness: j.stiffness,
                    damping: j.damping,
                });
            }
            // interpreted where the tyres and the aero element are built
            Addition::JointDamper { .. } | Addition::TyreScale { .. } | Addition::Aero { .. } => {}
            Addition::RollRateSteerFeedback { .. } => {
                return Err(ModelError::Unsupported {
                    effect: e.name,
                    what: "a roll-rate steer feedback (the benchmark form's `control`)",
                })
            }
        }
    }
    Ok(out)
}

/// Smoothed sign of the relative spin for the brake torque.
#[inline]
fn brake_direction(spin: f64) -> f64 {
    (spin / 0.5).tanh()
}

fn set_relax(relax: &mut [RelaxationState; 2], r: &[f64]) {
    for (k, state) in relax.iter_mut().enumerate() {
        *state = RelaxationState {
            kappa: r[2 * k],
            tan_alpha: r[2 * k + 1],
        };
    }
}

fn write_relax_rates(ws: &ModelWorkspace, out: &mut [f64]) {
    for (k, c) in ws.contacts.iter().enumerate() {
        let r = c
            .as_ref()
            .map_or(RelaxationState::ZERO, |c| c.relaxation_rates);
        out[2 * k] = r.kappa;
        out[2 * k + 1] = r.tan_alpha;
    }
}
