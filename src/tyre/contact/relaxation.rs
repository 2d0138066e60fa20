//! First-order relaxation of κ and tan α (item 4 of the module docs).

use super::Slips;
use crate::tyre::slip::{RollingRelaxation, TyreOutput};

/// Relaxation lengths at or below this (m) mean no lag.
const SIGMA_MIN: f64 = 1e-6;

/// Relaxation lengths σκ, σα (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelaxationLengths {
    /// Longitudinal relaxation length σκ (m).
    pub sigma_kappa: f64,
    /// Lateral relaxation length σα (m).
    pub sigma_alpha: f64,
}

impl RelaxationLengths {
    /// No lag in either direction.
    pub const NONE: RelaxationLengths = RelaxationLengths {
        sigma_kappa: 0.0,
        sigma_alpha: 0.0,
    };

    /// The lengths of a Magic Formula output (`sigma_kappa`, `sigma_alpha`).
    pub fn from_output(out: &TyreOutput) -> Self {
        RelaxationLengths {
            sigma_kappa: out.sigma_kappa,
            sigma_alpha: out.sigma_alpha,
        }
    }

    /// The lengths of a [`RollingRelaxation`] (`sigma_kappa`, `sigma_alpha`).
    pub fn from_rolling(r: &RollingRelaxation) -> Self {
        RelaxationLengths {
            sigma_kappa: r.sigma_kappa,
            sigma_alpha: r.sigma_alpha,
        }
    }

    /// Whether κ lags (σκ > 1e-6 m and finite).
    pub fn lags_kappa(&self) -> bool {
        self.sigma_kappa.is_finite() && self.sigma_kappa > SIGMA_MIN
    }

    /// Whether α lags (σα > 1e-6 m and finite).
    pub fn lags_alpha(&self) -> bool {
        self.sigma_alpha.is_finite() && self.sigma_alpha > SIGMA_MIN
    }
}

/// The relaxation state of one tyre: the lagged slips. Used as rates (1/s) too, by
/// [`RelaxationState::rates`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelaxationState {
    /// Lagged longitudinal slip κ′ (-).
    pub kappa: f64,
    /// Lagged lateral slip a′ = tan α′ (-).
    pub tan_alpha: f64,
}

impl RelaxationState {
    /// All zero (also the rates of a state at rest).
    pub const ZERO: RelaxationState = RelaxationState {
        kappa: 0.0,
        tan_alpha: 0.0,
    };

    /// The steady state at `slips`: κ′ = κ, a′ = tan α.
    pub fn steady(slips: &Slips) -> Self {
        RelaxationState {
            kappa: slips.kappa,
            tan_alpha: slips.alpha.tan(),
        }
    }

    /// Time derivatives (1/s): σκ·dκ′/dt = −Vsx − |Vx|·κ′ and σα·da′/dt = Vsy − |Vx|·a′, so the
    /// state tends to (κ, tan α) with time constant σ/|Vx| and integrates the slip velocities
    /// at standstill. A length ≤ 1e-6 m gives a zero rate (no lag: see [`Slips::lagged`]).
    pub fn rates(&self, slips: &Slips, lengths: &RelaxationLengths) -> RelaxationState {
        let speed = slips.vx.abs();
        RelaxationState {
            kappa: if lengths.lags_kappa() {
                (-slips.vsx - speed * self.kappa) / lengths.sigma_kappa
            } else {
                0.0
            },
            tan_alpha: if lengths.lags_alpha() {
                (slips.vsy - speed * self.tan_alpha) / lengths.sigma_alpha
            } else {
                0.0
            },
        }
    }
}
