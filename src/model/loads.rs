//! Loads: the wrench every joint of the assembled model transmits, the tyre contact forces, the
//! rear shock's force at its mounts, and the steering head's load split into its two bearings
//! (docs/loads.md).
//!
//! A joint's load is the wrench its parent exerts on the child side (the body the joint moves
//! and everything beyond it), about the joint's origin: in the child body's axes (the joint
//! frame) and in ground axes (ISO 8855, x along the heading, y left, z up; the reduced state
//! has yaw 0). It is what the recursive Newton–Euler pass gives at the accelerations of the
//! state ([`crate::multibody::joint_wrenches`]): gravity, the tyre, aero and chain forces,
//! and the inertia of the child side. The component along a joint's own axis is the joint's
//! force element (the rider's steer torque plus a steering damper at the steering head, the
//! fork spring–damper at the sliders, an effect's spring at its joint), the rest the
//! constraint's (the bearings', bushings'). The swingarm pivot is the exception the model's
//! shock needs: the shock acts on the swingarm as a generalized force about the pivot, so the
//! joint's transmitted wrench includes the shock's; the pivot's load is that minus the
//! shock's force at its lower mount, and the shock is reported on its own.

use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

use super::{Inputs, ModelError, ModelWorkspace, MotorcycleModel};
use crate::multibody::{joint_wrenches, Joint};

/// The load of one joint.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointLoad {
    /// The joint's coordinate name (`steer`, `fork`, `front_spin`, `swingarm`, `rear_spin`,
    /// an effect's `frame_twist` …).
    pub joint: &'static str,
    /// What it is (`steering head`, `fork sliders`, `front axle`, `swingarm pivot`, …).
    pub label: String,
    /// The parent body's name.
    pub parent: String,
    /// The body the joint moves.
    pub child: String,
    /// The joint's origin in ground coordinates (m).
    pub origin: [f64; 3],
    /// The joint's axis in ground axes (unit).
    pub axis: [f64; 3],
    /// Force on the child side (N), ground axes.
    pub force: [f64; 3],
    /// Moment on the child side about the origin (N m), ground axes.
    pub moment: [f64; 3],
    /// Force on the child side (N), in the child body's axes (the joint frame).
    pub force_local: [f64; 3],
    /// Moment about the origin (N m), in the child body's axes.
    pub moment_local: [f64; 3],
    /// The component along the joint's axis (N m for a revolute joint, N for a prismatic one):
    /// the joint's force element's; the rest is the constraint's.
    pub axial: f64,
}

/// One tyre's contact load.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TyreLoad {
    /// `front` or `rear`.
    pub tyre: &'static str,
    /// The contact point, ground coordinates (m).
    pub contact: [f64; 3],
    /// Force of the road on the tyre (N), ground axes.
    pub force: [f64; 3],
    /// Moment of the road on the tyre about the contact point (N m), ground axes.
    pub moment: [f64; 3],
    /// The Magic Formula's forces and moments, ISO-W at the contact point: Fx, Fy, Fz (N), Mx,
    /// My, Mz (N m).
    pub iso_w: [f64; 6],
}

/// The rear shock's load.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShockLoad {
    /// Spring plus damper force along the shock (N, + pushing its mounts apart).
    pub force: f64,
    /// Upper mount (on the rear frame), ground coordinates (m).
    pub upper_mount: [f64; 3],
    /// Lower mount (on the swingarm), ground coordinates (m).
    pub lower_mount: [f64; 3],
    /// Force of the shock on the swingarm at the lower mount (N), ground axes; the rear frame
    /// gets its opposite at the upper mount.
    pub on_swingarm: [f64; 3],
}

/// The steering-head load split into its two bearings (`geometry.head_bearing_spacing`): the
/// bearings sit on the steer axis at ± spacing/2 from the steering-head reference point, both
/// take radial force, the lower one the axial force as well; forces on the steering head from
/// the frame, ground axes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HeadBearings {
    /// Distance between them along the steer axis (m).
    pub spacing: f64,
    /// The upper bearing's position, ground coordinates (m).
    pub upper_at: [f64; 3],
    /// The lower bearing's position, ground coordinates (m).
    pub lower_at: [f64; 3],
    /// Upper bearing: radial force (N).
    pub upper: [f64; 3],
    /// Lower bearing: radial and axial force (N).
    pub lower: [f64; 3],
    /// The axial force (N, + pushing the steering head up the axis), carried by the lower one.
    pub axial: f64,
}

/// Every load of the model at one state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Loads {
    /// One per joint of the tree (the floating base left out), in tree order.
    pub joints: Vec<JointLoad>,
    /// The front and rear tyre contacts.
    pub tyres: [TyreLoad; 2],
    /// The rear shock.
    pub shock: ShockLoad,
    /// The steering-head bearings, when the file gives their spacing.
    pub head_bearings: Option<HeadBearings>,
    /// The largest component of the wrench through the floating base (N or N m): zero for a
    /// consistent evaluation (nothing holds the rear frame but the forces the model applies),
    /// the accuracy of the other numbers.
    pub base_residual: f64,
}

/// The header of the loads CSV ([`Loads::write_csv_rows`]).
pub const CSV_HEADER: &str = "load,on,axes,x,y,z,fx,fy,fz,mx,my,mz";

impl Loads {
    /// The load of the joint `name` (`steer`, `swingarm` …).
    pub fn joint(&self, name: &str) -> Option<&JointLoad> {
        self.joints.iter().find(|j| j.joint == name)
    }

    /// The loads as CSV rows under [`CSV_HEADER`], each after `lead` (a leading column with its
    /// comma, or empty): `load` names it (a joint's coordinate name, `front_tyre`, `rear_tyre`,
    /// `shock`, `upper_head_bearing`, `lower_head_bearing`), `on` the body it acts on, `axes`
    /// `ground` or `joint` (a joint's load is given in both), x, y, z where it acts (m, ground
    /// coordinates), the force (N) and the moment about that point (N m) in those axes.
    pub fn write_csv_rows(&self, lead: &str, w: &mut dyn std::io::Write) -> std::io::Result<()> {
        let mut row =
            |load: &str, on: &str, axes: &str, at: &[f64; 3], f: &[f64; 3], m: &[f64; 3]| {
                writeln!(
                    w,
                    "{lead}{load},{on},{axes},{},{},{},{},{},{},{},{},{}",
                    at[0], at[1], at[2], f[0], f[1], f[2], m[0], m[1], m[2]
                )
            };
        for j in &self.joints {
            row(j.joint, &j.child, "ground", &j.origin, &j.force, &j.moment)?;
            row(
                j.joint,
                &j.child,
                "joint",
                &j.origin,
                &j.force_local,
                &j.moment_local,
            )?;
        }
        for t in &self.tyres {
            let name = format!("{}_tyre", t.tyre);
            let wheel = format!("{}_wheel", t.tyre);
            row(&name, &wheel, "ground", &t.contact, &t.force, &t.moment)?;
        }
        let s = &self.shock;
        row(
            "shock",
            "swingarm",
            "ground",
            &s.lower_mount,
            &s.on_swingarm,
            &[0.0; 3],
        )?;
        if let Some(b) = &self.head_bearings {
            row(
                "upper_head_bearing",
                "steering_head",
                "ground",
                &b.upper_at,
                &b.upper,
                &[0.0; 3],
            )?;
            row(
                "lower_head_bearing",
                "steering_head",
                "ground",
                &b.lower_at,
                &b.lower,
                &[0.0; 3],
            )?;
        }
        Ok(())
    }
}

/// What a joint of the base tree is, in words; an effect's joint is its description.
fn label(joint: &str, description: &str) -> String {
    match joint {
        "steer" => "steering head".into(),
        "fork" => "fork sliders".into(),
        "front_spin" => "front axle".into(),
        "swingarm" => "swingarm pivot".into(),
        "rear_spin" => "rear axle".into(),
        _ => description.to_string(),
    }
}

fn arr(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

impl MotorcycleModel {
    /// The loads at the reduced state `x` with inputs `u` (module docs): the state of a trim,
    /// a steady turn or a sample of a simulation.
    pub fn loads(&self, x: &[f64], u: &Inputs) -> Result<Loads, ModelError> {
        self.loads_in(&mut ModelWorkspace::new(self), x, u)
    }

    /// As [`MotorcycleModel::loads`], evaluating in `ws` (one per thread, reused over the
    /// samples of a run).
    pub fn loads_in(
        &self,
        ws: &mut ModelWorkspace,
        x: &[f64],
        u: &Inputs,
    ) -> Result<Loads, ModelError> {
        let mut xdot = vec![0.0; self.layout.len()];
        self.f_reduced(ws, x, u, &mut xdot)?;
        let m = &self.tree.model;
        let wrenches = joint_wrenches(m, &mut ws.mb).to_vec();
        let base = &wrenches[self.tree.rear_frame.index()];
        let base_residual = base.linear.amax().max(base.angular.amax());

        let frame = *ws.mb.body_pose(self.tree.rear_frame);
        let shock = self.shock_load(ws, &frame);
        let mut joints = Vec::with_capacity(self.tree.joints.len());
        for j in &self.tree.joints {
            let pose = ws.mb.body_pose(j.body);
            let rot: &Matrix3<f64> = pose.rotation();
            let origin = *pose.translation();
            let w = &wrenches[j.body.index()];
            let mut force = rot * w.linear;
            let mut moment = rot * w.angular;
            let (axis_local, prismatic) = match m.joint(j.body) {
                Joint::Revolute { axis } => (*axis, false),
                Joint::Prismatic { axis } => (*axis, true),
                Joint::Floating => unreachable!("the tree's 1-DOF joints are listed, not the base"),
            };
            if j.name == "swingarm" {
                let f = Vector3::from(shock.on_swingarm);
                force -= f;
                moment -= (Vector3::from(shock.lower_mount) - origin).cross(&f);
            }
            let axis = rot * axis_local;
            let force_local = rot.transpose() * force;
            let moment_local = rot.transpose() * moment;
            let axial = if prismatic {
                axis.dot(&force)
            } else {
                axis.dot(&moment)
            };
            joints.push(JointLoad {
                joint: j.name,
                label: label(j.name, j.description),
                parent: m
                    .parent(j.body)
                    .map_or("ground".into(), |p| m.body_name(p).to_string()),
                child: m.body_name(j.body).to_string(),
                origin: arr(&origin),
                axis: arr(&axis),
                force: arr(&force),
                moment: arr(&moment),
                force_local: arr(&force_local),
                moment_local: arr(&moment_local),
                axial,
            });
        }
        let tyre = |k: usize, name: &'static str| -> TyreLoad {
            let c = ws.contacts[k]
                .as_ref()
                .expect("the model evaluates both tyres");
            let o = &c.output;
            TyreLoad {
                tyre: name,
                contact: arr(&c.wrench.p_contact_ground),
                force: arr(&c.wrench.force_ground),
                moment: arr(&c.wrench.moment_contact_ground),
                iso_w: [o.fx, o.fy, c.fz, o.mx, o.my, o.mz],
            }
        };
        let tyres = [tyre(0, "front"), tyre(1, "rear")];
        let head_bearings = self.spec.geometry.head_bearing_spacing.and_then(|d| {
            joints
                .iter()
                .find(|j| j.joint == "steer")
                .map(|j| bearings(j, d))
        });
        Ok(Loads {
            joints,
            tyres,
            shock,
            head_bearings,
            base_residual,
        })
    }

    /// The shock's force and mounts in ground coordinates, `frame` the rear frame's pose.
    fn shock_load(&self, ws: &ModelWorkspace, frame: &crate::multibody::Transform) -> ShockLoad {
        let angle = ws.q[self.swingarm];
        let (s, c) = angle.sin_cos();
        let rot = Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c);
        let lower_local = self.pivot + rot * self.shock_lower_from_pivot;
        let (len, dlen) = self.shock_length(angle);
        let travel = self.shock.design_travel + self.shock_design_length - len;
        let force = self.shock.force(travel, -dlen * ws.v[self.swingarm]);
        let upper = frame.transform_point(&self.shock_upper);
        let lower = frame.transform_point(&lower_local);
        // pushing apart: the lower mount is pushed away from the upper one
        let on_swingarm = -force * (upper - lower) / (upper - lower).norm();
        ShockLoad {
            force,
            upper_mount: arr(&upper),
            lower_mount: arr(&lower),
            on_swingarm: arr(&on_swingarm),
        }
    }
}

/// The steering-head joint's load split into two bearings `spacing` apart on the axis, centred
/// on the joint's origin (the steering-head reference point): radial forces F_u + F_l = F⊥ and
/// moments (d/2)·ê × (F_u − F_l) = M⊥ about the origin; the axial force on the lower bearing.
fn bearings(j: &JointLoad, spacing: f64) -> HeadBearings {
    let e = Vector3::from(j.axis);
    let f = Vector3::from(j.force);
    let m = Vector3::from(j.moment);
    let axial = e.dot(&f);
    let radial = f - axial * e;
    let m_perp = m - e.dot(&m) * e;
    // (d/2) ê × D = M⊥ with D = F_u − F_l ⊥ ê  →  D = (2/d) M⊥ × ê
    let difference = (2.0 / spacing) * m_perp.cross(&e);
    let upper = 0.5 * (radial + difference);
    let lower = 0.5 * (radial - difference) + axial * e;
    let origin = Vector3::from(j.origin);
    HeadBearings {
        spacing,
        upper_at: arr(&(origin + 0.5 * spacing * e)),
        lower_at: arr(&(origin - 0.5 * spacing * e)),
        upper: arr(&upper),
        lower: arr(&lower),
        axial,
    }
}
