//! Recursive Newton–Euler inverse dynamics: τ = ID(q, v, v̇, f_ext), and the bias forces
//! C(q, v) = ID(q, v, 0, f_ext).

use super::kinematics::{update_poses, update_velocities};
use super::model::Model;
use super::spatial::Motion;
use super::workspace::{check_len, Workspace};

/// Inverse dynamics: the joint forces τ (N m, N; body-axis wrench for a floating joint) that give
/// the accelerations `vdot` at state (`q`, `v`) with gravity and the workspace's
/// [external forces](super::ExternalForces), i.e. `τ = M(q)·v̇ + C(q, v)`. The result is also in
/// [`Workspace::tau`]; poses and twists are updated as by
/// [`forward_kinematics`](super::forward_kinematics). Panics on wrong lengths.
pub fn rnea<'w>(
    model: &Model,
    ws: &'w mut Workspace,
    q: &[f64],
    v: &[f64],
    vdot: &[f64],
) -> &'w [f64] {
    ws.check(model);
    check_len("q", q.len(), model.nq);
    check_len("v", v.len(), model.nv);
    check_len("vdot", vdot.len(), model.nv);
    update_poses(model, ws, q);
    update_velocities(model, ws, v);
    rnea_pass(model, ws, Some(vdot));
    ws.tau.as_slice()
}

/// Bias forces C(q, v) = ID(q, v, 0, f_ext): gravity, Coriolis/centrifugal/gyroscopic terms and
/// the workspace's external forces, in τ's units, so that `M·v̇ = τ − C`. Also in
/// [`Workspace::tau`]. Panics on wrong lengths.
pub fn bias_forces<'w>(model: &Model, ws: &'w mut Workspace, q: &[f64], v: &[f64]) -> &'w [f64] {
    ws.check(model);
    check_len("q", q.len(), model.nq);
    check_len("v", v.len(), model.nv);
    update_poses(model, ws, q);
    update_velocities(model, ws, v);
    rnea_pass(model, ws, None);
    ws.tau.as_slice()
}

/// The two RNEA sweeps on the poses and twists already in the workspace, into `ws.tau`;
/// `vdot = None` means zero accelerations.
pub(crate) fn rnea_pass(model: &Model, ws: &mut Workspace, vdot: Option<&[f64]>) {
    // Gravity as an upward acceleration of the ground (Featherstone): every body then feels it
    // through the kinematic recursion, and gravity enters τ without a separate term.
    let a_ground = Motion::new(nalgebra::Vector3::zeros(), -model.gravity);
    for (i, b) in model.bodies.iter().enumerate() {
        let a_parent = match b.parent {
            Some(p) => &ws.acceleration[p],
            None => &a_ground,
        };
        let mut a = ws.t_parent[i].motion_to_child(a_parent);
        if let Some(vd) = vdot {
            let dofs = b.v_start..b.v_start + b.joint.nv();
            for (axis, ak) in model.dof_axis[dofs.clone()].iter().zip(&vd[dofs]) {
                a += *axis * *ak;
            }
        }
        let vel = ws.velocity[i];
        a += vel.cross_motion(&ws.joint_velocity[i]);
        ws.acceleration[i] = a;
        let momentum = b.inertia.mul_motion(&vel);
        ws.force[i] = b.inertia.mul_motion(&a) + vel.cross_force(&momentum)
            - ws.external.in_body(i, &ws.t_ground[i]);
    }
    for (i, b) in model.bodies.iter().enumerate().rev() {
        let f = ws.force[i];
        for k in b.v_start..b.v_start + b.joint.nv() {
            ws.tau[k] = model.dof_axis[k].dot(&f);
        }
        if let Some(p) = b.parent {
            let fp = ws.t_parent[i].force_to_parent(&f);
            ws.force[p] += fp;
        }
    }
}

/// The wrench each joint transmits, after a forward dynamics on this workspace: for every body
/// (index = [`BodyId::index`](super::BodyId::index)), the spatial force its parent (the ground
/// for a root) exerts on it through its joint, in the body's frame, about the body's origin —
/// everything the subtree beyond the joint needs to move as it does (gravity, the
/// workspace's external forces, inertia), so the joint's own forces (τ, the joint-space
/// springs and torques) are its components along the joint's axes and the rest is the
/// constraint's. Runs the RNEA pass with the accelerations of the last forward dynamics on the
/// poses, twists and external forces already in the workspace; [`Workspace::tau`] then holds
/// M·v̇ + C again, the τ that forward dynamics was given.
pub fn joint_wrenches<'w>(model: &Model, ws: &'w mut Workspace) -> &'w [super::Force] {
    ws.check(model);
    let vdot = ws.vdot.as_slice().to_vec();
    rnea_pass(model, ws, Some(&vdot));
    &ws.force
}
