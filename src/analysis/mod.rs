//! Analyses of a motorcycle model: straight-running trim, linearization, eigenvalues, mode
//! names and speed sweeps.

pub mod eigen;
pub mod linearize;
pub mod modes;
pub mod straight;
pub mod sweep;
pub mod trim;
