//! Geometry and stiffness: effective rolling radius Re and wheel speed Ω, loaded radius and
//! vertical deflection, contact patch size, and the carcass stiffnesses and relaxation lengths.
//!
//! Sources: Besselink, Schmeitz & Pacejka (2010) ("paper", eqs (1)–(19)), Pacejka (2012)
//! appendix 3 ((A3.2)–(A3.3)), the MF-Tyre 5.2 and MF-Tyre/MF-Swift 6.2 equation manuals.

use super::basic::{pressure_increment, ratio_or_zero};
use crate::tyre::params::MfParams;

/// Free-spinning radius, effective rolling radius and wheel speed.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Rolling {
    /// Effective rolling radius Re (m), paper (7).
    pub re: f64,
    /// Free-spinning (centrifugally grown) radius RΩ (m), paper (1).
    pub romega: f64,
    /// Wheel spin speed Ω (rad/s).
    pub omega: f64,
}

/// Effective rolling radius Re = RΩ − (Fz0/Cz)·(DREFF·atan(BREFF·Fz/Fz0) + FREFF·Fz/Fz0)
/// (paper (7)) with RΩ = R0·(Q_RE0 + Q_V1·(Ω·R0/V0)²) (paper (1)) and Cz = Cz0·(1 + PFZ1·dpi)
/// (paper (5)), at the unlimited load `fz` (N).
///
/// With `omega` given (rad/s, nonzero) it is used as is (plus MATLAB's `eps`, as MFeval).
/// Otherwise Ω = Vx·(1 + κ)/Re (book (2.5)) with the unlimited κ is iterated with Re from
/// Re = 0.965·R0 until Re changes by less than 1e-9 m, as MFeval does; the returned Ω is the
/// one the last Re was computed from.
#[inline]
pub(crate) fn rolling(
    p: &MfParams,
    fz: f64,
    vx: f64,
    kappa: f64,
    pressure: f64,
    omega: Option<f64>,
) -> Rolling {
    let r0 = p.unloaded_radius;
    let fz0 = p.fnomin;
    let cz = p.vertical_stiffness * (1.0 + p.pfz1 * pressure_increment(p, pressure));
    let deflection_part =
        ratio_or_zero(fz0, cz) * (p.dreff * (p.breff * fz / fz0).atan() + p.freff * fz / fz0);
    let free_radius = |omega: f64| {
        let v = ratio_or_zero(omega * r0, p.longvl);
        r0 * (p.q_re0 + p.q_v1 * v * v)
    };
    if let Some(w) = omega.filter(|w| *w != 0.0) {
        let omega = w + f64::EPSILON;
        let romega = free_radius(omega);
        return Rolling {
            re: romega - deflection_part,
            romega,
            omega,
        };
    }
    let mut re = 0.965 * r0;
    let mut re_old = r0;
    let mut omega = 0.0;
    let mut romega = r0 * p.q_re0;
    let mut iterations = 0;
    while (re_old - re).abs() > 1e-9 && iterations < 100 {
        re_old = re;
        omega = if re != 0.0 {
            (kappa * vx + vx) / re
        } else {
            0.0
        };
        romega = free_radius(omega);
        re = romega - deflection_part;
        iterations += 1;
    }
    Rolling { re, romega, omega }
}

/// Vertical deflection and loaded radius.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Radius {
    /// Vertical deflection ρz (m).
    pub deflection: f64,
    /// Loaded radius Rl (m).
    pub rl: f64,
    /// Vertical stiffness Fz/ρz (N/m).
    pub cz: f64,
}

impl Radius {
    /// The radius result at deflection `deflection` (m), loaded radius `rl` (m) and load `fz`
    /// (N); as MFeval, a free tyre (Fz = 0) reports a deflection of 1 µm so that Cz stays finite.
    #[inline]
    fn new(deflection: f64, rl: f64, fz: f64) -> Self {
        let deflection = if fz == 0.0 { 1e-6 } else { deflection };
        Radius {
            deflection,
            rl,
            cz: fz / deflection,
        }
    }
}

/// The inputs of the vertical load–deflection relation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RadiusInputs {
    /// Vertical load to carry (N).
    pub fz: f64,
    /// Longitudinal force (N).
    pub fx: f64,
    /// Lateral force (N).
    pub fy: f64,
    /// Camber (rad).
    pub gamma: f64,
    /// Wheel speed Ω (rad/s).
    pub omega: f64,
    /// Free-spinning radius RΩ (m).
    pub romega: f64,
    /// Pressure increment dpi.
    pub dpi: f64,
}

/// Q_FZ1 from VERTICAL_STIFFNESS: Cz0 = Fz0·Q_FZ1/R0 at zero deflection with the quadratic term
/// (paper (4)) rearranged, Q_FZ1 = √((Cz0·R0/Fz0)² − 4·Q_FZ2).
#[inline]
fn q_fz1(p: &MfParams) -> f64 {
    let c = p.vertical_stiffness * p.unloaded_radius / p.fnomin;
    (c * c - 4.0 * p.q_fz2).max(0.0).sqrt()
}

/// MF 5.2 / 6.1 deflection: solves Fz = (Q_FZ2·(ρ/R0)² + Q_FZ1·ρ/R0)·(1 + Q_V2·(R0/V0)·|Ω|
/// − (Q_FCX·Fx/Fz0)² − (Q_FCY·Fy/Fz0)²)·(1 + PFZ1·dpi)·Fz0 (book (A3.3)) for ρ, then
/// Rl = RΩ − ρ (A3.2). The root is taken in the form 2c/(b + √(b² + 4ac)), which also holds for
/// Q_FZ2 = 0 (a linear spring, as in most MF 5.2 files; MFeval's (−b + √…)/(2a) is 0/0 there).
#[inline]
pub(crate) fn radius_61(p: &MfParams, x: &RadiusInputs) -> Radius {
    let r0 = p.unloaded_radius;
    let fz0 = p.fnomin;
    let speed = p.q_v2 * ratio_or_zero(r0, p.longvl) * x.omega.abs();
    let external = (1.0 + speed - (p.q_fcx * x.fx / fz0).powi(2) - (p.q_fcy * x.fy / fz0).powi(2))
        * (1.0 + p.pfz1 * x.dpi)
        * fz0;
    let (a, b) = (p.q_fz2, q_fz1(p));
    let c = if external > 0.0 {
        x.fz / external
    } else {
        f64::INFINITY
    };
    let root = if c.is_infinite() {
        1.0
    } else {
        let den = b + (b * b + 4.0 * a * c).max(0.0).sqrt();
        if den > 0.0 {
            2.0 * c / den
        } else {
            0.0
        }
    };
    let deflection = (root * r0).max(0.0);
    Radius::new(deflection, (x.romega - deflection).max(0.0), x.fz)
}

/// MF 6.2 vertical force at loaded radius `rl` (MF-Tyre/MF-Swift 6.2 equation manual, rev.
/// 20130706): the deflection ρz = RΩ − Rl plus the camber deflection ρzγ, and the force
/// with the speed, Fx, Fy (less the camber–side force asymmetry Sfyγ) and pressure corrections.
/// Returns (Fz (N), ρz (m)).
#[inline]
fn fz_62(p: &MfParams, x: &RadiusInputs, rl: f64) -> (f64, f64) {
    let r0 = p.unloaded_radius;
    let fz0 = p.fnomin;
    let gamma = x.gamma;
    let rr = rl / x.romega;
    let sfyg = (p.q_fys1 + p.q_fys2 * rr + p.q_fys3 * rr * rr) * gamma;
    let rho_zfr = (x.romega - rl).max(0.0);
    let rtw = (1.075 - 0.5 * p.aspect_ratio) * p.width;
    let num = (p.q_cam1 * rl + p.q_cam2 * rl * rl) * gamma;
    let den = (p.q_cam1 * x.romega + p.q_cam2 * x.romega * x.romega) * gamma;
    let rho_zg = if den == 0.0 {
        0.0 // MFeval's NaN → 0
    } else {
        (num / den).powi(2) * (rtw / 8.0) * gamma.tan().abs() - p.q_cam3 * rho_zfr * gamma.abs()
    };
    let rho_z = (rho_zfr + rho_zg).max(0.0);
    let fcorr = (1.0 + p.q_v2 * ratio_or_zero(r0, p.longvl) * x.omega.abs()
        - (p.q_fcx * x.fx / fz0).powi(2)
        - ((rho_z / r0).powf(p.q_fcy2) * p.q_fcy * (x.fy - sfyg) / fz0).powi(2))
        * (1.0 + p.pfz1 * x.dpi);
    let d = rho_z / r0;
    (fcorr * (q_fz1(p) * d + p.q_fz2 * d * d) * fz0, rho_z)
}

/// MF 6.2 deflection and loaded radius: the Rl in [0, RΩ] at which [`fz_62`] carries the load,
/// by bracketed secant (Illinois) iteration. MFeval 4.3 finds the same root with a secant method
/// from Rl = 0.95·R0.
#[inline]
pub(crate) fn radius_62(p: &MfParams, x: &RadiusInputs) -> Radius {
    let f = |rl: f64| fz_62(p, x, rl).0 - x.fz;
    let (mut lo, mut hi) = (0.0, x.romega.max(0.0));
    let (mut f_lo, mut f_hi) = (f(lo), f(hi));
    let rl = if f_hi >= 0.0 {
        hi // no deflection needed (or a load too small to resolve)
    } else if f_lo <= 0.0 {
        lo // the load exceeds what the full deflection carries
    } else {
        let tolerance = 1e-9 * p.fnomin;
        let mut side = 0;
        let mut r = hi;
        for _ in 0..100 {
            r = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
            let fr = f(r);
            if fr.abs() <= tolerance || (hi - lo) < 1e-13 {
                break;
            }
            if fr > 0.0 {
                lo = r;
                f_lo = fr;
                if side == 1 {
                    f_hi *= 0.5;
                }
                side = 1;
            } else {
                hi = r;
                f_hi = fr;
                if side == -1 {
                    f_lo *= 0.5;
                }
                side = -1;
            }
        }
        r
    };
    let (_, deflection) = fz_62(p, x, rl);
    Radius::new(deflection, rl, x.fz)
}

/// Contact patch half length a and half width b (m) at the unlimited load `fz` (N).
///
/// MF 6.1/6.2: paper (9)–(10), a = R0·(Q_RA2·Fz/(Cz·R0) + Q_RA1·√(Fz/(Cz·R0))),
/// b = w·(Q_RB2·Fz/(Cz·R0) + Q_RB1·(Fz/(Cz·R0))^(1/3)). MF 5.2: a = R0·(Q_A2·Fz/Fz0 +
/// Q_A1·√(Fz/Fz0)), b = w/2 (MF-Tyre 5.2 manual), with MFeval's defaults for Q_A1 and Q_A2 when
/// both are 0. Past bottoming (R0 − Fz/Cz below rim radius + BOTTOM_OFFST) the load is held at
/// the bottoming load, as MFeval does.
#[inline]
pub(crate) fn contact_patch(p: &MfParams, mf52: bool, fz: f64, dpi: f64) -> (f64, f64) {
    let r0 = p.unloaded_radius;
    let w = p.width;
    let ncz = p.vertical_stiffness * (1.0 + p.pfz1 * dpi);
    let fz0 = p.fnomin;
    let mut fz = fz;
    if ncz > 0.0 && r0 - fz / ncz - (p.rim_radius + p.bottom_offst) < 0.0 {
        fz = ((r0 - p.rim_radius - p.bottom_offst) * ncz).max(0.0);
    }
    if mf52 {
        let (mut qa1, mut qa2) = (p.q_a1, p.q_a2);
        if qa1 == 0.0 && qa2 == 0.0 {
            let y = (r0 * p.vertical_stiffness / fz0).log10();
            qa1 = -0.0388 * y.powi(3) + 0.2509 * y * y - 0.6283 * y + 0.6279;
            qa2 = 1.693 * qa1 * qa1;
        }
        let n = fz / fz0;
        (r0 * (qa2 * n + qa1 * n.sqrt()), w / 2.0)
    } else {
        let n = ratio_or_zero(fz, ncz * r0);
        (
            r0 * (p.q_ra2 * n + p.q_ra1 * n.sqrt()),
            w * (p.q_rb2 * n + p.q_rb1 * n.cbrt()),
        )
    }
}

/// Carcass stiffnesses and relaxation lengths.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Relaxation {
    /// Longitudinal carcass stiffness Cx (N/m), paper (17).
    pub cx: f64,
    /// Lateral carcass stiffness Cy (N/m), paper (18).
    pub cy: f64,
    /// Longitudinal relaxation length σκ (m).
    pub sigma_kappa: f64,
    /// Lateral relaxation length σα (m).
    pub sigma_alpha: f64,
}

/// Longitudinal and lateral carcass stiffnesses Cx, Cy (N/m) at load `fz` (N, after limits) and
/// pressure increment `dpi` (paper (17)–(18)); 0 when the file gives none.
#[inline]
pub(crate) fn carcass_stiffnesses(p: &MfParams, fz: f64, dpi: f64) -> (f64, f64) {
    let dfz = relaxation_load_increment(p, fz);
    let cx = p.longitudinal_stiffness
        * (1.0 + p.pcfx1 * dfz + p.pcfx2 * dfz * dfz)
        * (1.0 + p.pcfx3 * dpi);
    let cy =
        p.lateral_stiffness * (1.0 + p.pcfy1 * dfz + p.pcfy2 * dfz * dfz) * (1.0 + p.pcfy3 * dpi);
    (cx, cy)
}

/// MF 6.1/6.2 relaxation lengths σκ, σα (m): |K/C| (paper (19)) from the slip stiffnesses
/// `kxk` (N), `kya` (N/rad) and the carcass stiffnesses `cx`, `cy` (N/m); 0 without a carcass
/// stiffness.
#[inline]
pub(crate) fn relaxation_from_stiffness(kxk: f64, kya: f64, cx: f64, cy: f64) -> (f64, f64) {
    (ratio_or_zero(kxk, cx).abs(), ratio_or_zero(kya, cy).abs())
}

/// MF 5.2 longitudinal relaxation length (m) at load `fz` (N, after limits):
/// σκ = (PTX1 + PTX2·dfz)·exp(−PTX3·dfz)·λσκ·R0·Fz/Fz0 (MF-Tyre 5.2 manual).
#[inline]
pub(crate) fn longitudinal_relaxation_52(p: &MfParams, fz: f64) -> f64 {
    let dfz = relaxation_load_increment(p, fz);
    (p.ptx1 + p.ptx2 * dfz) * (-p.ptx3 * dfz).exp() * p.lsgkp * p.unloaded_radius * fz / p.fnomin
}

/// MF 5.2 lateral relaxation length (m) at load `fz` (N, after limits) and camber `gamma` (rad):
/// σα = PTY1·sin(2·atan(Fz/(PTY2·Fz0′)))·(1 − PKY3·|γ|)·R0·λFz0·λσα (MF-Tyre 5.2 manual).
#[inline]
pub(crate) fn lateral_relaxation_52(p: &MfParams, fz: f64, gamma: f64) -> f64 {
    let fz0p = p.lfzo * p.fnomin;
    p.pty1
        * (2.0 * super::basic::atan_ratio(fz, p.pty2 * fz0p)).sin()
        * (1.0 - p.pky3 * gamma.abs())
        * p.unloaded_radius
        * p.lfzo
        * p.lsgal
}

/// dfz = (Fz − Fz0′)/Fz0′ of the stiffness and relaxation equations (as (4.E2a)).
#[inline]
fn relaxation_load_increment(p: &MfParams, fz: f64) -> f64 {
    let fz0p = p.lfzo * p.fnomin;
    (fz - fz0p) / fz0p
}
