//! Forward dynamics: v̇ = M(q)⁻¹·(τ − C(q, v)).

use super::cholesky::{factor_in_place, solve_in_place};
use super::crba::crba_pass;
use super::error::DynamicsError;
use super::kinematics::{update_poses, update_velocities};
use super::model::Model;
use super::rnea::rnea_pass;
use super::workspace::{check_len, Workspace};

/// The accelerations v̇ (rad/s², m/s²; the floating base's is the derivative of its body-axis
/// twist) at state (`q`, `v`) under joint forces `tau` (layout of v), gravity and the
/// workspace's [external forces](super::ExternalForces). Runs the kinematics, [`crba`](super::crba)
/// and the bias forces once each, then an in-place Cholesky solve; afterwards the workspace also
/// holds M ([`Workspace::mass_matrix`]) and C ([`Workspace::bias`]). No allocation. Fails only
/// if M is numerically not positive definite. Panics on wrong lengths.
pub fn forward_dynamics<'w>(
    model: &Model,
    ws: &'w mut Workspace,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<&'w [f64], DynamicsError> {
    ws.check(model);
    check_len("q", q.len(), model.nq);
    check_len("v", v.len(), model.nv);
    check_len("tau", tau.len(), model.nv);
    update_poses(model, ws, q);
    update_velocities(model, ws, v);
    accelerations(model, ws, tau)
}

/// As [`forward_dynamics`], at the state of the last
/// [`forward_kinematics`](super::forward_kinematics) on `ws`: its poses and twists are used as
/// they are, not recomputed. For a caller that runs the kinematics first anyway (to place its
/// force elements) and has not changed q and v since; otherwise the result belongs to whatever
/// state the workspace last saw. Same results, outputs and failures as [`forward_dynamics`] at
/// that state. Panics if `tau` has the wrong length or the workspace is another model's.
pub fn forward_dynamics_after_kinematics<'w>(
    model: &Model,
    ws: &'w mut Workspace,
    tau: &[f64],
) -> Result<&'w [f64], DynamicsError> {
    ws.check(model);
    check_len("tau", tau.len(), model.nv);
    accelerations(model, ws, tau)
}

/// M, C and v̇ from the poses and twists in the workspace; lengths already checked.
fn accelerations<'w>(
    model: &Model,
    ws: &'w mut Workspace,
    tau: &[f64],
) -> Result<&'w [f64], DynamicsError> {
    crba_pass(model, ws);
    rnea_pass(model, ws, None);
    ws.bias.copy_from(&ws.tau);
    for ((a, t), c) in ws.vdot.iter_mut().zip(tau).zip(ws.bias.iter()) {
        *a = t - c;
    }
    ws.factor.copy_from(&ws.mass_matrix);
    factor_in_place(&mut ws.factor, ws.inv_diag.as_mut_slice())
        .map_err(|(index, pivot)| DynamicsError::MassMatrixNotPositiveDefinite { index, pivot })?;
    solve_in_place(&ws.factor, ws.inv_diag.as_slice(), ws.vdot.as_mut_slice());
    Ok(ws.vdot.as_slice())
}
