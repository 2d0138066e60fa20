//! Longitudinal force: pure slip Fx0 (4.E9)–(4.E18) and the combined-slip weight Gxα
//! (4.E50)–(4.E57). The same equations serve MF 5.2 and 6.1/6.2 (the 5.2 files have no
//! pressure or RBX3 coefficients, whose neutral value 0 gives the PAC2002 form).

use super::basic::{cos_atan, curvature, mf_angle, sign0, sign1, EPSILON};
use super::State;
use crate::tyre::params::MfParams;

/// Result of the pure longitudinal slip equations.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PureLongitudinal {
    /// Pure-slip longitudinal force Fx0 (N), ISO-W.
    pub fx0: f64,
    /// Peak longitudinal friction coefficient μx (4.E13), -.
    pub mux: f64,
    /// Longitudinal slip stiffness Kxκ = ∂Fx0/∂κ at κx = 0 (4.E15), N.
    pub kxk: f64,
}

/// Pure longitudinal force (4.E9) and its factors, at the operating point of `s`.
///
/// Inputs used: Fz, κ and γ after limits, Vx (sign), dfz, dpi, λ*μx, λ'μx, the low-speed
/// reduction of the shifts, and the turn-slip factor ζ1.
#[inline]
pub(crate) fn pure_longitudinal(p: &MfParams, s: &State) -> PureLongitudinal {
    let fz = s.op.fz;
    let (dfz, dpi) = (s.basic.dfz, s.basic.dpi);
    let gamma = s.op.gamma;
    let zeta1 = s.spin.zeta1;

    let cx = p.pcx1 * p.lcx; // (4.E11), > 0
    let mut mux = (p.pdx1 + p.pdx2 * dfz)
        * (1.0 + p.ppx3 * dpi + p.ppx4 * dpi * dpi)
        * (1.0 - p.pdx3 * gamma * gamma)
        * s.basic.lmux_star; // (4.E13)
    if fz == 0.0 {
        mux = 0.0;
    }
    let dx = mux * fz * zeta1; // (4.E12), > 0
    let kxk = slip_stiffness(p, s);
    let bx = kxk / (cx * dx + EPSILON * sign1(dx)); // (4.E16)
    let mut shx = (p.phx1 + p.phx2 * dfz) * p.lhx; // (4.E17)
    let mut svx = fz * (p.pvx1 + p.pvx2 * dfz) * p.lvx * s.basic.lmux_prime * zeta1; // (4.E18)
    shx *= s.op.smooth;
    svx *= s.op.smooth;
    let kappax = s.op.kappa + shx; // (4.E10)
    let ex = curvature(
        (p.pex1 + p.pex2 * dfz + p.pex3 * dfz * dfz) * (1.0 - p.pex4 * sign0(kappax)) * p.lex,
        s.switches.limit_curvature,
    ); // (4.E14), <= 1
    let mut fx0 = dx * mf_angle(bx, cx, ex, kappax).sin() + svx; // (4.E9)
    if s.op.vx < 0.0 {
        fx0 = -fx0; // backward running: the force opposes the slip velocity
    }
    PureLongitudinal { fx0, mux, kxk }
}

/// Longitudinal slip stiffness Kxκ (N) at the operating point of `s` (4.E15): it depends on
/// Fz, dfz and dpi only, not on the slips.
#[inline]
pub(crate) fn slip_stiffness(p: &MfParams, s: &State) -> f64 {
    let (dfz, dpi) = (s.basic.dfz, s.basic.dpi);
    s.op.fz
        * (p.pkx1 + p.pkx2 * dfz)
        * (p.pkx3 * dfz).exp()
        * (1.0 + p.ppx1 * dpi + p.ppx2 * dpi * dpi)
        * p.lkx // (4.E15)
}

/// Combined-slip weight Gxα (4.E51): Fx = Gxα·Fx0 (4.E50).
///
/// Inputs used: κ, α*, γ*, dfz.
#[inline]
pub(crate) fn combined_longitudinal_weight(p: &MfParams, s: &State) -> f64 {
    let dfz = s.basic.dfz;
    let gamma_x = s.basic.gamma_x;
    let cxa = p.rcx1; // (4.E55)
    let exa = curvature(p.rex1 + p.rex2 * dfz, s.switches.limit_curvature); // (4.E56), <= 1
    let shxa = p.rhx1; // (4.E57)
    let bxa = (p.rbx1 + p.rbx3 * gamma_x * gamma_x) * cos_atan(p.rbx2 * s.op.kappa) * p.lxal; // (4.E54), > 0
    let alphas = s.basic.alpha_star + shxa; // (4.E53)
    let gxa0 = mf_angle(bxa, cxa, exa, shxa).cos(); // (4.E52)
    mf_angle(bxa, cxa, exa, alphas).cos() / gxa0 // (4.E51)
}
