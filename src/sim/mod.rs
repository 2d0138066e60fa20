//! The time domain: the full nonlinear state integrated in time.
//!
//! - [`integrate`]: Dormand–Prince 5(4) with error control and fixed-step RK4, output at step
//!   points on a fixed sample grid, generic over an [`integrate::Ode`];
//! - [`vehicles`]: the motorcycle with a [`vehicles::Rider`] and the coasting knife-edge
//!   bicycle as `Ode`s;
//! - [`filter`]: zero-phase low-pass filtering of sampled signals (the filtered steer torque);
//! - [`history`]: the recorded channels and their CSV; [`maneuver`]: what is simulated;
//! - [`path`]: paths in the ground plane (straight, circle after a lead-in, lane change) and
//!   where a point is relative to them, for the rider to follow;
//! - [`rider`]: the PID + preview rider, its gains from the linear model ([`rider_design`]) and
//!   the steady states its feed-forward and gains come from ([`steady`]); [`ride`]: the ridden manoeuvres; [`accelerate`]: slow accelerations on
//!   a circle and their extrapolation to zero (seed 003 Fig 12b); [`watch`]: progress and
//!   the stop request of a running simulation.

pub mod accelerate;
pub mod filter;
pub mod history;
pub mod integrate;
pub mod maneuver;
pub mod path;
pub mod plan;
pub mod ride;
pub mod rider;
pub mod rider_design;
pub mod steady;
pub mod vehicles;
pub mod watch;
