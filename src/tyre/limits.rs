//! Which inputs of one evaluation the file's ranges changed, and which outputs that affects.
//!
//! With limit checks on ([`EvalOptions::limits`]), MFeval 4.3.1 — and so wobble — clamps α, γ,
//! κ and the pressure to the file's ranges, caps the load at FZMAX for the force equations and
//! holds a second load at FZMIN or above for the trail, residual torque and loaded radius, and
//! switches to a low-speed model at |Vx| ≤ VXLOW. It does this silently; [`input_limits`] says
//! what happened at a point so that a user is told. Which output uses which load is MFeval's
//! choice, kept as is (docs/tyre-models.md, "Limits: which output uses which input"):
//!
//! | output | load used |
//! | --- | --- |
//! | Fx, Fy, Mx, Kxk, Kya, μx, μy, σκ, σα, Cx, Cy | min(Fz, FZMAX) (Mx reduced below FZMIN) |
//! | t, Mzr (so Mz), Rl, deflection (MF 5.2/6.1) | min(Fz, FZMAX) held at ≥ FZMIN |
//! | My, Re, Ω, 2a, 2b, the reported Fz | Fz as given (My reduced below FZMIN) |

use serde::Serialize;

use super::mf::limit_inputs;
use super::params::{show, TyreProperties};
use super::slip::{EvalOptions, SlipInput};

/// One input the file's limits changed at an operating point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InputLimit {
    /// The input: `Fz`, `kappa`, `alpha`, `gamma`, `pressure` or `Vx`.
    pub input: &'static str,
    /// The file's limit that acted: `FZMAX`, `FZMIN`, `KPUMIN`, …, `VXLOW`.
    pub limit: &'static str,
    /// Value of that limit (SI).
    pub limit_value: f64,
    /// The input as given (SI).
    pub given: f64,
    /// The value the equations used (SI); for `FZMIN` the load of the trail and radius, for
    /// `VXLOW` the speed itself (the low-speed model scales κ and α instead).
    pub used: f64,
}

impl InputLimit {
    /// The unit of the input, with a leading space (empty for κ).
    fn unit(&self) -> &'static str {
        match self.input {
            "Fz" => " N",
            "Vx" => " m/s",
            "alpha" | "gamma" => " rad",
            "pressure" => " Pa",
            _ => "",
        }
    }

    /// Which side of the limit the input was on: `above`, `below` or `at or below` (VXLOW).
    fn side(&self) -> &'static str {
        if self.limit == "VXLOW" {
            "at or below"
        } else if self.limit.ends_with("MAX") {
            "above"
        } else {
            "below"
        }
    }

    /// The kind of limit without the values, for counting over many points:
    /// `Fz above the file's FZMAX = 3319.5 N`.
    pub fn kind(&self) -> String {
        format!(
            "{} {} the file's {} = {}{}",
            self.input,
            self.side(),
            self.limit,
            show(self.limit_value),
            self.unit()
        )
    }

    /// One sentence for the user: what was given, what was used, where.
    pub fn describe(&self) -> String {
        let (given, used, limit) = (show(self.given), show(self.used), show(self.limit_value));
        match self.limit {
            "FZMAX" => format!(
                "Fz {given} N is above the file's FZMAX = {limit} N: Fx, Fy, Mx, Mz, Kxk, Kya, \
                 mu and the relaxation lengths are computed at {used} N; My, Re, omega and the \
                 contact patch at {given} N (as MFeval 4.3.1)"
            ),
            "FZMIN" => format!(
                "Fz {given} N is below the file's FZMIN = {limit} N: the trail, residual torque \
                 and loaded radius use {used} N, Mx and My are reduced towards 0; Fx and Fy use \
                 {given} N (as MFeval 4.3.1)"
            ),
            "VXLOW" => format!(
                "Vx {given} m/s is at or below the file's VXLOW = {limit} m/s: the low-speed \
                 model scales kappa and alpha towards 0 and fades the shifts, trail and residual \
                 torque"
            ),
            _ => {
                let unit = self.unit();
                format!(
                    "{} {given}{unit} is {} the file's {} = {limit}{unit}: {used}{unit} used",
                    self.input,
                    self.side(),
                    self.limit
                )
            }
        }
    }
}

/// The inputs that the file's limits change at `input` (empty with limit checks off).
///
/// Computed by the same function the evaluation uses (`limit_inputs`), so the report and the
/// numbers cannot disagree.
pub fn input_limits(
    props: &TyreProperties,
    input: &SlipInput,
    opts: &EvalOptions,
) -> Vec<InputLimit> {
    if !opts.limits {
        return Vec::new();
    }
    let p = &props.params;
    let raw = limit_inputs(p, input, false);
    let used = limit_inputs(p, input, true);
    let mut out = Vec::new();
    let mut push = |input, limit, limit_value, given, used| {
        out.push(InputLimit {
            input,
            limit,
            limit_value,
            given,
            used,
        })
    };
    if raw.fz > p.fzmax {
        push("Fz", "FZMAX", p.fzmax, raw.fz, used.fz);
    } else if raw.fz > 0.0 && raw.fz < p.fzmin {
        push("Fz", "FZMIN", p.fzmin, raw.fz, used.fz_low);
    }
    if p.vxlow > 0.0 && input.vx.abs() <= p.vxlow {
        push("Vx", "VXLOW", p.vxlow, input.vx, input.vx);
    }
    let ranges = [
        (
            "kappa",
            raw.kappa,
            used.kappa,
            ("KPUMIN", p.kpumin),
            ("KPUMAX", p.kpumax),
        ),
        (
            "alpha",
            raw.alpha,
            used.alpha,
            ("ALPMIN", p.alpmin),
            ("ALPMAX", p.alpmax),
        ),
        (
            "gamma",
            raw.gamma,
            used.gamma,
            ("CAMMIN", p.cammin),
            ("CAMMAX", p.cammax),
        ),
        (
            "pressure",
            raw.pressure,
            used.pressure,
            ("PRESMIN", p.presmin),
            ("PRESMAX", p.presmax),
        ),
    ];
    for (name, given, used, (lo_name, lo), (hi_name, hi)) in ranges {
        // Clamped exactly when the value used is the limit and the given value lies beyond it
        // (the low-speed model alone only moves κ and α towards 0).
        if used == hi && given > hi {
            push(name, hi_name, hi, given, used);
        } else if used == lo && given < lo {
            push(name, lo_name, lo, given, used);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tyre::params::MfParams;

    fn props() -> TyreProperties {
        let mut params = MfParams::default();
        for (k, v) in [
            ("FNOMIN", 1500.0),
            ("UNLOADED_RADIUS", 0.3),
            ("VERTICAL_STIFFNESS", 1.5e5),
            ("FZMIN", 100.0),
            ("FZMAX", 3000.0),
            ("ALPMIN", -0.5),
            ("ALPMAX", 0.5),
            ("KPUMIN", -1.0),
            ("KPUMAX", 1.0),
            ("VXLOW", 1.0),
        ] {
            params.set(k, v);
        }
        TyreProperties {
            params,
            family: crate::tyre::Family::Mf52,
            side: crate::tyre::TyreSide::Left,
            given: Default::default(),
            warnings: Vec::new(),
            fittyp: Some(6),
            property_file_format: None,
            file_version: None,
            section_profile: Vec::new(),
        }
    }

    fn kinds(input: SlipInput, opts: &EvalOptions) -> Vec<(&'static str, f64, f64)> {
        input_limits(&props(), &input, opts)
            .iter()
            .map(|l| (l.limit, l.given, l.used))
            .collect()
    }

    #[test]
    fn each_limit_is_reported_with_given_and_used_values() {
        let on = EvalOptions::default();
        let base = SlipInput::new(1500.0, 20.0);
        assert!(kinds(base, &on).is_empty());
        assert_eq!(
            kinds(SlipInput { fz: 5000.0, ..base }, &on),
            [("FZMAX", 5000.0, 3000.0)]
        );
        assert_eq!(
            kinds(SlipInput { fz: 50.0, ..base }, &on),
            [("FZMIN", 50.0, 100.0)]
        );
        assert_eq!(
            kinds(
                SlipInput {
                    alpha: -0.8,
                    ..base
                },
                &on
            ),
            [("ALPMIN", -0.8, -0.5)]
        );
        assert_eq!(
            kinds(SlipInput { kappa: 1.5, ..base }, &on),
            [("KPUMAX", 1.5, 1.0)]
        );
        // At 0.5 m/s the low-speed model halves κ = 1.5 to 0.75: inside KPUMAX, no clamp.
        assert_eq!(
            kinds(
                SlipInput {
                    kappa: 1.5,
                    vx: 0.5,
                    ..base
                },
                &on
            ),
            [("VXLOW", 0.5, 0.5)]
        );
        let off = EvalOptions {
            limits: false,
            ..on
        };
        assert!(kinds(SlipInput { fz: 5000.0, ..base }, &off).is_empty());
    }
}
