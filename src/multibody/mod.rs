//! Vehicle-agnostic rigid-body tree dynamics in joint coordinates, Pinocchio style: an immutable
//! [`Model`] built by a [`ModelBuilder`], a [`Workspace`] holding every buffer, and algorithms
//! `algorithm(&model, &mut workspace, q, v, …)` that never allocate.
//!
//! Conventions:
//! - SI units; ground frame ISO 8855 (x forward, y left, z up); gravity a model parameter
//!   ([`ModelBuilder::standard`]: 9.81 m/s² along −z).
//! - Spatial vectors ([`Motion`], [`Force`]) are **angular part first** and expressed in a named
//!   frame: angular part in its axes, linear part belonging to its origin.
//! - Every body has a frame; its joint connects a joint frame fixed in the parent (at the joint's
//!   placement) to the body frame. Revolute and prismatic axes are fixed in the joint frame.
//! - A floating joint has q = (x, y, z, ψ yaw, φ roll, θ pitch) with R = Rz(ψ)·Rx(φ)·Ry(θ) and
//!   v = the body twist in body axes, so q̇ = N(q)·v ([`configuration_rate`]); its block of M
//!   and C is in body axes and its generalized force is the body-axis wrench about the body
//!   origin.
//! - Fixed attachments ([`ModelBuilder::add_fixed`]) are merged into their parent body; their
//!   frames remain as [`FrameId`]s.
//!
//! Algorithms: [`forward_kinematics`] (poses, twists; [`point_position`], [`point_velocity`],
//! [`frame_pose`]), [`crba`] (M), [`rnea`] (τ = M v̇ + C), [`bias_forces`] (C),
//! [`forward_dynamics`] (v̇; [`forward_dynamics_after_kinematics`] reuses the kinematics
//! already in the workspace), [`kinetic_energy`], [`potential_energy`]. External forces are
//! collected in [`Workspace::external_forces_mut`].

mod builder;
mod cholesky;
mod crba;
mod dynamics;
mod energy;
mod error;
mod external;
mod inertia;
mod joint;
mod kinematics;
mod model;
mod rnea;
mod spatial;
mod transform;
mod workspace;

pub use builder::ModelBuilder;
pub use crba::crba;
pub use dynamics::{forward_dynamics, forward_dynamics_after_kinematics};
pub use energy::{center_of_mass, kinetic_energy, potential_energy};
pub use error::{BuildError, DynamicsError};
pub use external::ExternalForces;
pub use inertia::{BodyInertia, SpatialInertia};
pub use joint::{
    euler_rates_from_omega_body, euler_rotation, floating, omega_body_from_euler_rates, Joint,
};
pub use kinematics::{
    angular_velocity_ground, configuration_rate, forward_kinematics, forward_position_kinematics,
    frame_pose, point_position, point_velocity,
};
pub use model::{BodyId, FrameId, Model, STANDARD_GRAVITY};
pub use rnea::{bias_forces, joint_wrenches, rnea};
pub use spatial::{Force, Motion};
pub use transform::Transform;
pub use workspace::Workspace;
