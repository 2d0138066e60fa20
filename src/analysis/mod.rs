//! Analyses of a motorcycle model: straight-running trim, steady turns, linearization,
//! eigenvalues, mode names, speed sweeps, and where an operating point is meaningful.

pub mod compare;
pub mod cornering;
pub mod diagnose;
pub mod eigen;
pub mod linearize;
pub mod modes;
pub mod newton;
pub mod operating;
pub mod running;
pub mod sensitivity;
pub mod shimmy;
pub mod stored;
pub mod summary;
pub mod sweep;
pub mod trim;
pub mod turn_table;
