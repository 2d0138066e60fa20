//! Contact-point velocities and the Magic Formula's slips (item 2 of the module docs).

use nalgebra::Vector3;

use super::{RelaxationLengths, RelaxationState};
use crate::tyre::params::TyreProperties;
use crate::tyre::slip::SlipInput;

/// Velocities at the contact point and rates of the contact geometry. Speeds in m/s along the
/// ISO-W contact frame's axes unless the name says ground; rates in rad/s or m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactKinematics {
    /// Velocity of the contact centre C (ground axes): the wheel-body point at the contact point
    /// P moving with the wheel but without its spin about the axle,
    /// v_wc + (ω − Ω·ŷw) × (P − p_wc).
    pub v_contact_ground: Vector3<f64>,
    /// Vx: longitudinal velocity of C (contact x).
    pub vx: f64,
    /// Vy: lateral velocity of C (contact y), the lateral slip velocity Vsy; it includes the
    /// h·γ̇ of the roll rate.
    pub vy: f64,
    /// Wheel-centre velocity along contact x (equal to `vx` for a disc or without yaw rate).
    pub vx_wc: f64,
    /// Wheel-centre velocity along contact y.
    pub vy_wc: f64,
    /// Ω = ω · ŷw: the absolute angular velocity's component along the axle (rad/s); positive
    /// rolling forwards. Vsx = Vx − Ω·Re uses it.
    pub omega_axle: f64,
    /// ω_s = Ω − ψ̇ sin γ: the spin relative to the contact frame (rad/s), the wheel speed the
    /// Magic Formula takes (its (1 − εγ)·Ω·sin γ is the camber part of the spin).
    pub spin_rate: f64,
    /// ψ̇: yaw rate of the contact frame about the upward road normal (rad/s), positive turning
    /// left.
    pub yaw_rate: f64,
    /// γ̇ = ω · x (rad/s).
    pub camber_rate: f64,
    /// ρ̇ (m/s): −(v_wc,z + (R0 − rc)·sin γ·γ̇).
    pub penetration_rate: f64,
    /// Camber γ (rad), copied from the geometry.
    pub gamma: f64,
}

/// Low-speed floors of the slip definitions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlipOptions {
    /// κ = −Vsx / max(|Vx|, v_floor) and tan α = Vsy / max(|Vx|, v_floor) (m/s, held ≥ 1e-9):
    /// only keeps the ratios finite at standstill; the Magic Formula's own low-speed model
    /// (below VXLOW, with limit checks on) does the physical fading.
    pub v_floor: f64,
    /// The Magic Formula's VXLOW (m/s): below it the MF divides the turn slip by VXLOW instead of
    /// |Vc| (MFeval `parseInputs`), so φt is formed with the same speed.
    pub vxlow: f64,
}

impl Default for SlipOptions {
    /// v_floor = 0.01 m/s, VXLOW = 1 m/s (the MF's default).
    fn default() -> Self {
        SlipOptions {
            v_floor: 0.01,
            vxlow: 1.0,
        }
    }
}

impl SlipOptions {
    /// The default floor with the file's VXLOW.
    pub fn for_tyre(props: &TyreProperties) -> Self {
        SlipOptions {
            vxlow: props.params.vxlow,
            ..SlipOptions::default()
        }
    }
}

/// The Magic Formula's inputs from the contact kinematics, ISO-W of the actual wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slips {
    /// Vx (m/s): longitudinal velocity of the contact centre.
    pub vx: f64,
    /// Vsx = Vx − Ω·Re (m/s).
    pub vsx: f64,
    /// Vsy = Vy (m/s).
    pub vsy: f64,
    /// The effective rolling radius Re used (m).
    pub re: f64,
    /// κ = −Vsx/|Vx| (-): > 0 driving, < 0 braking.
    pub kappa: f64,
    /// α = atan(Vsy/|Vx|) (rad): > 0 when the contact point slides left (then Fy < 0).
    pub alpha: f64,
    /// γ (rad), ISO-W.
    pub gamma: f64,
    /// Turn slip φt = ψ̇/V′c (1/m), positive turning left; 1/R in a steady turn.
    pub phit: f64,
    /// Wheel speed for the MF, ω_s (rad/s): the spin relative to the contact frame.
    pub omega: f64,
}

impl ContactKinematics {
    /// The slips with effective rolling radius `re` (m), e.g. `TyreOutput::re` of the MF at
    /// this load and spin (module docs, "Slips").
    pub fn slips(&self, re: f64, opts: &SlipOptions) -> Slips {
        let (vsx, kappa) = self.longitudinal_slip(re, opts);
        let vsy = self.vy;
        let vc_prime = if opts.vxlow > 0.0 && self.vx.abs() < opts.vxlow {
            opts.vxlow
        } else {
            self.vx.hypot(self.vy)
        }
        .max(opts.v_floor.max(1e-9));
        Slips {
            vx: self.vx,
            vsx,
            vsy,
            re,
            kappa,
            alpha: (vsy / self.slip_speed(opts)).atan(),
            gamma: self.gamma,
            phit: self.yaw_rate / vc_prime,
            omega: self.spin_rate,
        }
    }

    /// `slips` of these kinematics (from [`ContactKinematics::slips`]) at another effective
    /// rolling radius `re` (m): only Vsx and κ depend on it, so nothing else is recomputed.
    pub fn with_rolling_radius(&self, slips: &Slips, re: f64, opts: &SlipOptions) -> Slips {
        let (vsx, kappa) = self.longitudinal_slip(re, opts);
        Slips {
            vsx,
            re,
            kappa,
            ..*slips
        }
    }

    /// Vsx = Vx − Ω·Re (m/s) and κ = −Vsx/max(|Vx|, v_floor) at effective rolling radius `re`
    /// (m).
    fn longitudinal_slip(&self, re: f64, opts: &SlipOptions) -> (f64, f64) {
        let vsx = self.vx - self.omega_axle * re;
        (vsx, -vsx / self.slip_speed(opts))
    }

    /// The speed κ and tan α divide by: max(|Vx|, v_floor, 1e-9) (m/s).
    fn slip_speed(&self, opts: &SlipOptions) -> f64 {
        self.vx.abs().max(opts.v_floor.max(1e-9))
    }
}

impl Slips {
    /// The Magic Formula's input at load `fz` (N) and inflation `pressure` (Pa, `None` for the
    /// file's), with the wheel speed given (so the MF need not iterate it).
    pub fn input(&self, fz: f64, pressure: Option<f64>) -> SlipInput {
        SlipInput {
            fz,
            kappa: self.kappa,
            alpha: self.alpha,
            gamma: self.gamma,
            vx: self.vx,
            pressure,
            phit: self.phit,
            omega: Some(self.omega),
        }
    }

    /// These slips with κ and α replaced by the lagged κ′, α′ = atan(a′) of `state` where the
    /// relaxation length in `lengths` is positive; camber and turn slip are not lagged.
    pub fn lagged(&self, state: &RelaxationState, lengths: &RelaxationLengths) -> Slips {
        Slips {
            kappa: if lengths.lags_kappa() {
                state.kappa
            } else {
                self.kappa
            },
            alpha: if lengths.lags_alpha() {
                state.tan_alpha.atan()
            } else {
                self.alpha
            },
            ..*self
        }
    }
}
