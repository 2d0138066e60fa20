//! Which effect is missing (DESIGN.md §6.2): every candidate effect of the catalog fitted to the
//! measurements by its primary parameter, judged by information criteria, a likelihood-ratio
//! test corrected for the number of candidates and held-out speeds, with a profile-likelihood
//! interval; a generic discrepancy decoy so that "none of them explains this" is an answer;
//! "ambiguous" when two effects fit alike.
//!
//! # Fitting one parameter
//!
//! χ²(p) is the [`Comparison`] of the vehicle with `effects.NAME.PRIMARY = p` (every other
//! parameter of the effect at its default, or at the file's value). The search runs in a
//! transformed variable t ∈ [0, 1]: for a compliance (a stiffness whose null is ∞) t is the
//! logarithm of the compliance 1/k between 1/(1000·k₀) and 1/k_min — the rigid null is the
//! baseline, compared separately; for a positive range the logarithm of p; for a range from 0
//! (a damper, an aero area) an exponential map with the effect's typical value at t = ½.
//! A grid of [`GRID`] points, then Brent's method (parabolic interpolation, golden section
//! where it fails) on the bracket around the best. A value at which a quantity the baseline
//! pairs loses its partner (a damper so strong that the measured weave stops oscillating, a
//! mode renamed) is no fit: its χ² is ∞, never the smaller sum over the points left.
//!
//! # Judging
//!
//! With Gaussian measurement errors of the stated σ, −2 ln L = χ² + const, so for one added
//! parameter ΔAICc = −Δχ² + 2 + 4/(n − 2) and ΔBIC = −Δχ² + ln n; the likelihood-ratio
//! statistic Δχ² is χ²₁ under "no effect", its p-value Bonferroni-corrected by the number of
//! candidates fitted; a candidate is significant when the corrected p-value is below
//! [`ALPHA`] (all with the errors of the baseline, under which "no effect" is the
//! hypothesis). The 95 % interval is where χ²(p) ≤ χ²_min + 3.84 (profile likelihood, found
//! by regula falsi either side on √Δχ², which is linear where χ² is quadratic; it reaches the
//! range's end when χ² never rises that far). The value and its interval are taken with the
//! tolerances' errors linearized again at the fit (the χ² reported, its reduction and the
//! criteria stay with the baseline's errors, at that value, so a report's columns agree) —
//! where the data are: a large
//! effect changes how the predictions move with the tolerances (a frame twist of 34 kN m/rad
//! makes the wobble more sensitive to the masses than the rigid frame does), and with the
//! errors of the baseline the interval of a hidden frame twist held its true value in 85 % of
//! a Monte Carlo's seeds, not 95 %. Held out: the parameter fitted to every other measured
//! speed, χ² on the rest against the baseline's.
//!
//! A value at which the model leaves a quantity unpaired that the baseline pairs (a strong
//! steering damper overdamps the wobble at some speeds: no root is named so there) has χ² = ∞:
//! the model no longer explains that measurement, and χ² over fewer quantities is smaller
//! without being better — summed over what is left, the search was drawn to exactly such
//! values (a damper of 73 N m s/rad "fitted" data made with 15).
//!
//! # Decoy and ambiguity
//!
//! The decoy fits a straight line in speed to the raw residuals of each mode and quantity
//! (2 parameters each). When it beats the best candidate's ΔAICc by more than 2, or when the
//! baseline is outside the noise and no candidate is significant, the discrepancy flag is
//! raised: no candidate explains this. Two significant candidates within 2 of each other's
//! ΔAICc are ambiguous; the measured point where their fits differ most (in σ) is named as the
//! one that would tell them apart.
//!
//! # Forward selection
//!
//! With `steps`, effects are added one at a time while significant. Plain greedy selection
//! fails when two effects act: the best single effect can be a third one that mimics their
//! sum (a steering damper with a frame twist looks more like a fork bend than like either),
//! and once taken it is never let go. So the selection follows [`BEAM`] paths side by side,
//! begun with the best significant candidates of the first round. At each step every
//! remaining effect is fitted with each path's effects held; a path grows by its best one when
//! its Δχ² is significant (Bonferroni-corrected by the number of path–effect pairs tried), and
//! then all its effects' values are refitted jointly (coordinate descent, at most
//! [`JOINT_PASSES`] passes); the [`BEAM`] paths of lowest AICc go on. The path of lowest AICc
//! is the selection, each step with its effect's final value and the χ² after that step. The
//! errors (the tolerances' shifts) stay those linearized at the vehicle as given, so that all
//! paths are judged alike. A round's discrepancy flag does not stop the selection — with two
//! effects acting, the decoy's two parameters per mode and quantity may well beat any one
//! effect; the verdict is the decoy's against the vehicle with the selected effects.

use std::path::Path;

use serde::Serialize;

use super::compare::{compare_vehicle, CompareError, Comparison, Quantity};
use crate::measurement::Measurements;
use crate::vehicle::effects::{self, Effect, VehicleForm};

/// Grid points of the first search.
pub const GRID: usize = 9;
/// At most this many steps of Brent's method after the grid (golden-section steps alone would
/// shrink the bracket to 0.618¹² ≈ 0.3 % of two grid steps).
pub const REFINE: usize = 12;
/// Tolerance of Brent's method in the search variable t ∈ [0, 1].
pub const T_TOL: f64 = 1e-4;
/// Each end of the interval to 2⁻⁹ of the way to the range's end (or to Δχ² within ±0.04 of
/// its level, which comes first).
pub const INTERVAL_STEPS: usize = 9;
/// Family-wise significance level.
pub const ALPHA: f64 = 0.05;
/// Δχ² of the 95 % profile-likelihood interval (χ²₁ quantile).
pub const CHI2_95: f64 = 3.841_458_820_694_124;

/// What can go wrong.
#[derive(Debug, thiserror::Error)]
pub enum DiagnoseError {
    /// The vehicle and the measurements cannot be compared.
    #[error(transparent)]
    Compare(#[from] CompareError),
    /// An effect named is not in the catalog or not for this vehicle's form.
    #[error("{0}")]
    Effect(String),
    /// Nothing to fit to.
    #[error("no measured quantity could be paired with the model: nothing to fit")]
    NothingPaired,
}

/// χ² and n of a comparison.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Fitness {
    /// χ².
    pub chi2: f64,
    /// Paired quantities.
    pub n: usize,
}

/// One candidate effect fitted.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Candidate {
    /// The effect.
    pub effect: &'static str,
    /// Its fitted primary parameter: `{"stiffness": 34100}`.
    pub parameters: std::collections::BTreeMap<&'static str, f64>,
    /// 95 % profile-likelihood interval of each fitted parameter, `[lo, hi]`.
    pub ci95: std::collections::BTreeMap<&'static str, [f64; 2]>,
    /// χ² at the fit, with the errors linearized there.
    pub chi2: f64,
    /// Paired quantities at the fit.
    pub n: usize,
    /// 1 − χ²_fit / χ²_baseline (both with the baseline's errors).
    pub error_reduction: f64,
    /// AICc(fit) − AICc(baseline).
    pub delta_aicc: f64,
    /// BIC(fit) − BIC(baseline).
    pub delta_bic: f64,
    /// Likelihood-ratio p-value, Bonferroni-corrected (× candidates fitted, at most 1).
    pub p_value: f64,
    /// Corrected p-value below [`ALPHA`].
    pub significant: bool,
    /// χ² on the held-out speeds: baseline, and with the parameter fitted to the others.
    pub held_out: [f64; 2],
    /// The comparison at the fit.
    #[serde(skip)]
    pub comparison: Comparison,
}

/// The discrepancy decoy's verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Discrepancy {
    /// True: no candidate explains the residuals.
    pub flag: bool,
    /// Why, in words.
    pub detail: String,
    /// The decoy's χ² and ΔAICc.
    pub chi2: f64,
    /// ΔAICc of the decoy.
    pub delta_aicc: f64,
}

/// One step of a forward selection.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Step {
    /// The effect added.
    pub effect: &'static str,
    /// Its fitted parameters.
    pub parameters: std::collections::BTreeMap<&'static str, f64>,
    /// χ² after the step.
    pub chi2: f64,
    /// The `--set` override the step adds.
    pub set: String,
    /// The comparison after the step (the vehicle with this and every earlier step's effect).
    #[serde(skip)]
    pub comparison: Comparison,
}

/// The diagnosis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Diagnosis {
    /// The vehicle as given.
    pub baseline: Fitness,
    /// Every candidate fitted, best (lowest ΔAICc) first.
    pub candidates: Vec<Candidate>,
    /// Effects that could not be fitted here, with why (a trim lost, …).
    pub skipped: Vec<(String, String)>,
    /// Effects added one at a time while each was significant (`--steps`).
    pub selected: Vec<Step>,
    /// The decoy: against the best candidate, or, when effects were selected, against the
    /// vehicle with them (and the next round's best).
    pub discrepancy: Discrepancy,
    /// Pairs of candidates the data cannot tell apart, with what would.
    pub ambiguous: Vec<String>,
}

/// The primary parameter of `effect` and how it is searched.
#[derive(Debug, Clone, Copy)]
struct Search {
    effect: &'static Effect,
    key: &'static str,
    kind: Scale,
}

#[derive(Debug, Clone, Copy)]
enum Scale {
    /// log(1/k) between `lo` and `hi` (compliances); t = 0 is the stiffest.
    Compliance { lo: f64, hi: f64 },
    /// log(p) between `lo` and `hi`.
    Log { lo: f64, hi: f64 },
    /// p = lo + (hi − lo)·(e^{k t} − 1)/(e^k − 1): fine steps near `lo` (a damper at 0),
    /// coarse near `hi`, `k` putting the effect's typical value at t = ½.
    Exponential { lo: f64, hi: f64, k: f64 },
}

impl Search {
    fn of(effect: &'static Effect) -> Self {
        let p = effect.primary_parameter();
        let kind = if p.null.is_infinite() {
            Scale::Compliance {
                lo: 1.0 / (1000.0 * p.default),
                hi: 1.0 / p.min,
            }
        } else if p.min > 0.0 {
            Scale::Log {
                lo: p.min,
                hi: p.max,
            }
        } else {
            // the typical value (the default, or a tenth of the range) at t = ½:
            // (e^{k/2} − 1)/(e^k − 1) = 1/(e^{k/2} + 1) = share
            let typical = if p.default > p.min {
                p.default
            } else {
                p.min + 0.1 * (p.max - p.min)
            };
            let share = ((typical - p.min) / (p.max - p.min)).clamp(1e-6, 0.49);
            Scale::Exponential {
                lo: p.min,
                hi: p.max,
                k: 2.0 * (1.0 / share - 1.0).ln(),
            }
        };
        Search {
            effect,
            key: p.name,
            kind,
        }
    }

    /// The parameter value at t ∈ [0, 1].
    fn value(&self, t: f64) -> f64 {
        let log = |lo: f64, hi: f64| (lo.ln() + t * (hi.ln() - lo.ln())).exp();
        match self.kind {
            Scale::Compliance { lo, hi } => 1.0 / log(lo, hi),
            Scale::Log { lo, hi } => log(lo, hi),
            Scale::Exponential { lo, hi, k } => lo + (hi - lo) * (k * t).exp_m1() / k.exp_m1(),
        }
    }

    /// The `--set` override for value `p`.
    fn set(&self, p: f64) -> String {
        format!("effects.{}.{}={p:e}", self.effect.name, self.key)
    }
}

/// Evaluates comparisons of the vehicle with one extra override, each value once.
struct Evaluator<'a> {
    path: &'a Path,
    overrides: Vec<String>,
    measurements: &'a Measurements,
    /// The comparisons made, by the full list of overrides.
    cache: std::collections::HashMap<Vec<String>, Result<Comparison, String>>,
    /// The tolerances of the vehicle as built.
    tolerances: &'a [Tolerance],
    /// The errors at the current baseline ([`Evaluator::baseline`]).
    noise: Option<Noise>,
}

impl<'a> Evaluator<'a> {
    fn new(
        path: &'a Path,
        overrides: &[String],
        measurements: &'a Measurements,
        tolerances: &'a [Tolerance],
    ) -> Self {
        Evaluator {
            path,
            overrides: overrides.to_vec(),
            measurements,
            cache: Default::default(),
            tolerances,
            noise: None,
        }
    }

    /// The comparison of the vehicle as it is, and the errors (measurement noise and
    /// tolerances) every χ² of this round is taken with.
    fn baseline(&mut self) -> Result<Comparison, CompareError> {
        let (baseline, noise) = self.noise_at(None)?;
        self.noise = Some(noise);
        Ok(baseline)
    }

    /// The comparison of the vehicle with `extra`, and the errors linearized there.
    fn noise_at(&mut self, extra: Option<&str>) -> Result<(Comparison, Noise), CompareError> {
        let at = self.with(extra)?;
        let mut shifted = Vec::new();
        for t in self.tolerances {
            let mut set = self.overrides.clone();
            set.extend(extra.map(str::to_string));
            let value = current_value(self.path, &set, &t.key)?;
            set.push(format!("{}={:e}", t.key, value + t.delta));
            shifted.push(compare_vehicle(self.path, &set, self.measurements)?);
        }
        let noise = Noise::new(&at, &shifted);
        Ok((at, noise))
    }

    /// χ² of `c` over the points `keep` selects, with the round's errors.
    fn chi2_where(&self, c: &Comparison, keep: &dyn Fn(f64) -> bool) -> f64 {
        self.noise
            .as_ref()
            .expect("baseline() comes first")
            .chi2_where(c, keep)
    }

    /// χ² of `c` with the round's errors.
    fn chi2(&self, c: &Comparison) -> f64 {
        self.chi2_where(c, &|_| true)
    }

    /// The vehicle for every later evaluation: the file with `overrides` (the errors stay
    /// those of the last [`Evaluator::baseline`]).
    fn set_overrides(&mut self, overrides: Vec<String>) {
        self.overrides = overrides;
    }

    fn with(&mut self, extra: Option<&str>) -> Result<Comparison, CompareError> {
        let mut set = self.overrides.clone();
        set.extend(extra.map(str::to_string));
        if let Some(hit) = self.cache.get(&set) {
            return hit.clone().map_err(CompareError::Unsupported);
        }
        let result = compare_vehicle(self.path, &set, self.measurements);
        let stored = match &result {
            Ok(c) => Ok(c.clone()),
            Err(e) => Err(e.to_string()),
        };
        self.cache.insert(set, stored);
        result
    }
}

/// A tolerance of the vehicle as built: a number of the file (a `--set` key) known to within
/// ± `delta` (in the key's unit). Its effect on every prediction joins the measurement noise as
/// a correlated error (the noise model of the module docs).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tolerance {
    /// The dotted key (`bodies.rider.mass`).
    pub key: String,
    /// One standard deviation of it, in the key's unit.
    pub delta: f64,
}

impl Tolerance {
    /// `KEY=DELTA` (in the key's unit) or `KEY=P%` (a share of the key's value in the file).
    pub fn parse(text: &str, path: &Path, overrides: &[String]) -> Result<Self, DiagnoseError> {
        let bad = |why: &str| {
            DiagnoseError::Effect(format!(
                "--tolerance `{text}`: {why} (expected KEY=DELTA or KEY=P%, e.g. \
                 bodies.rider.mass=3%)"
            ))
        };
        let (key, value) = text.split_once('=').ok_or_else(|| bad("no `=`"))?;
        let (number, share) = match value.trim().strip_suffix('%') {
            Some(p) => (p, true),
            None => (value.trim(), false),
        };
        let x: f64 = number.trim().parse().map_err(|_| bad("not a number"))?;
        let delta = if share {
            let v = current_value(path, overrides, key.trim())?;
            (x / 100.0 * v).abs()
        } else {
            x.abs()
        };
        if !(delta.is_finite() && delta > 0.0) {
            return Err(bad("the tolerance must be a finite number > 0"));
        }
        Ok(Tolerance {
            key: key.trim().to_string(),
            delta,
        })
    }
}

/// The value of `key` in the file with `overrides`; for an effect's parameter the file does
/// not set, the parameter's default.
fn current_value(path: &Path, overrides: &[String], key: &str) -> Result<f64, CompareError> {
    match crate::vehicle::number_at(path, overrides, key) {
        Ok(v) => Ok(v),
        Err(e) => {
            let parts: Vec<&str> = key.split('.').collect();
            match parts[..] {
                ["effects", name, parameter] => effects::find(name)
                    .and_then(|e| e.parameters.iter().find(|p| p.name == parameter))
                    .map(|p| p.default)
                    .ok_or(CompareError::from(e)),
                _ => Err(e.into()),
            }
        }
    }
}

/// The errors of the measured quantities: each measurement's σ², and the tolerances' effects on
/// the predictions, s_j = (prediction with key j moved by its δ) − (prediction): the
/// covariance C = diag(σ²) + Σ_j s_j s_jᵀ (the tolerances as Gaussian errors, linearly, at the
/// baseline). χ² = rᵀ C⁻¹ r with r = measured − model over the quantities paired in both the
/// comparison and the baseline.
#[derive(Debug, Clone)]
struct Noise {
    /// Index of each (line, quantity) of the baseline.
    index: std::collections::HashMap<(usize, Quantity), usize>,
    /// The speed of each point of the baseline (m/s).
    speeds: Vec<f64>,
    /// C.
    cov: nalgebra::DMatrix<f64>,
}

impl Noise {
    /// C for `baseline` with the tolerance shifts `shifted` (comparisons with one tolerance
    /// applied each).
    fn new(baseline: &Comparison, shifted: &[Comparison]) -> Self {
        let index: std::collections::HashMap<(usize, Quantity), usize> = baseline
            .points
            .iter()
            .enumerate()
            .map(|(k, r)| ((r.line, r.quantity), k))
            .collect();
        let n = baseline.points.len();
        let mut cov = nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
            n,
            baseline.points.iter().map(|r| r.sigma * r.sigma),
        ));
        for c in shifted {
            let mut s = nalgebra::DVector::zeros(n);
            for r in &c.points {
                if let Some(&k) = index.get(&(r.line, r.quantity)) {
                    s[k] = r.model - baseline.points[k].model;
                }
            }
            cov += &s * s.transpose();
        }
        Noise {
            index,
            speeds: baseline.points.iter().map(|r| r.speed).collect(),
            cov,
        }
    }

    /// The indices and raw residuals of the points of `c` that `keep` (by speed) selects and
    /// the baseline has.
    fn residuals(&self, c: &Comparison, keep: &dyn Fn(f64) -> bool) -> (Vec<usize>, Vec<f64>) {
        c.points
            .iter()
            .filter(|r| keep(r.speed))
            .filter_map(|r| Some((*self.index.get(&(r.line, r.quantity))?, r.raw())))
            .unzip()
    }

    /// rᵀ C⁻¹ r over the points `idx` with residuals `r` (∞ for a singular C).
    fn quadratic(&self, idx: &[usize], r: &[f64]) -> f64 {
        let sub =
            nalgebra::DMatrix::from_fn(idx.len(), idx.len(), |i, j| self.cov[(idx[i], idx[j])]);
        let Some(chol) = sub.cholesky() else {
            return f64::INFINITY;
        };
        let r = nalgebra::DVector::from_column_slice(r);
        r.dot(&chol.solve(&r))
    }

    /// χ² of `c` over the points `keep` selects; ∞ when `c` leaves one of the baseline's
    /// points unpaired (a model that loses a measured mode does not explain it, and a χ² over
    /// fewer quantities is not comparable).
    fn chi2_where(&self, c: &Comparison, keep: &dyn Fn(f64) -> bool) -> f64 {
        let (idx, r) = self.residuals(c, keep);
        if idx.len() < self.speeds.iter().filter(|v| keep(**v)).count() {
            return f64::INFINITY;
        }
        self.quadratic(&idx, &r)
    }
}

/// A fitted value: t, the parameter, the comparison and its χ².
struct Fitted {
    t: f64,
    value: f64,
    comparison: Comparison,
    chi2: f64,
}

/// Minimizes χ² over the points `keep` selects, over t ∈ [0, 1]: the grid then Brent's method.
fn minimize(
    ev: &mut Evaluator<'_>,
    search: &Search,
    keep: &dyn Fn(f64) -> bool,
) -> Result<Fitted, CompareError> {
    let at = |t: f64, ev: &mut Evaluator<'_>| -> Result<(f64, Comparison), CompareError> {
        let c = ev.with(Some(&search.set(search.value(t))))?;
        Ok((ev.chi2_where(&c, keep), c))
    };
    let mut best: Option<(usize, f64, Comparison)> = None;
    for k in 0..GRID {
        let t = k as f64 / (GRID - 1) as f64;
        // a value where the model fails (no trim) or loses a measured mode is no fit
        let Ok((f, c)) = at(t, ev) else { continue };
        if !f.is_finite() {
            continue;
        }
        if best.as_ref().is_none_or(|b| f < b.1) {
            best = Some((k, f, c));
        }
    }
    let Some((k, mut f_best, mut c_best)) = best else {
        return Err(CompareError::Unsupported(format!(
            "the model fails or loses a measured mode at every value of {}.{} tried",
            search.effect.name, search.key
        )));
    };
    // Brent's method on the bracket around the best grid point (parabolic steps where χ² is
    // smooth, golden-section steps where it is not), one evaluation per step
    let step = 1.0 / (GRID - 1) as f64;
    let (mut a, mut b) = (
        (k as f64 - 1.0).max(0.0) * step,
        ((k + 1) as f64 * step).min(1.0),
    );
    let mut t_best = k as f64 * step;
    let (mut x, mut w, mut v) = (t_best, t_best, t_best);
    let (mut fx, mut fw, mut fv) = (f_best, f_best, f_best);
    let mut value = |t: f64, ev: &mut Evaluator<'_>| match at(t, ev) {
        Ok((f, c)) => {
            if f < f_best {
                (f_best, c_best, t_best) = (f, c, t);
            }
            f
        }
        Err(_) => f64::INFINITY,
    };
    let shrink = 0.5 * (3.0 - 5f64.sqrt());
    let (mut d, mut e) = (0.0_f64, 0.0_f64);
    for _ in 0..REFINE {
        let xm = 0.5 * (a + b);
        if (x - xm).abs() <= 2.0 * T_TOL - 0.5 * (b - a) {
            break;
        }
        let mut parabolic = false;
        if e.abs() > T_TOL {
            // the parabola through (v, fv), (w, fw), (x, fx); NaN (an infinite χ²) fails the
            // tests below and takes a golden step
            let r = (x - w) * (fx - fv);
            let q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            let mut q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let previous = e;
            e = d;
            if p.abs() < (0.5 * q * previous).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                if x + d - a < 2.0 * T_TOL || b - (x + d) < 2.0 * T_TOL {
                    d = T_TOL.copysign(xm - x);
                }
                parabolic = true;
            }
        }
        if !parabolic {
            e = if x >= xm { a - x } else { b - x };
            d = shrink * e;
        }
        let u = if d.abs() >= T_TOL {
            x + d
        } else {
            x + T_TOL.copysign(d)
        };
        let fu = value(u, ev);
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Ok(Fitted {
        t: t_best,
        value: search.value(t_best),
        comparison: c_best,
        chi2: f_best,
    })
}

/// The end of the 95 % interval on one side of `fit` (towards t = `end`): χ² = χ²_min +
/// [`CHI2_95`] by regula falsi (Illinois) on h(t) = √(χ²(t) − χ²_min) − √[`CHI2_95`], which is
/// linear in t where χ² is quadratic (bisection where χ² is infinite), to |h| < 0.01 or a
/// bracket of 2^−[`INTERVAL_STEPS`] of the way to the end; the range's end when χ² never rises
/// that far.
fn interval_end(
    ev: &mut Evaluator<'_>,
    search: &Search,
    fit: &Fitted,
    end: f64,
) -> Result<f64, CompareError> {
    let h = |t: f64, ev: &mut Evaluator<'_>| {
        let chi2 = ev
            .with(Some(&search.set(search.value(t))))
            .map_or(f64::INFINITY, |c| ev.chi2(&c));
        (chi2 - fit.chi2).max(0.0).sqrt() - CHI2_95.sqrt()
    };
    let h_end = h(end, ev);
    if h_end <= 0.0 {
        return Ok(search.value(end));
    }
    let (mut a, mut ha) = (fit.t, -CHI2_95.sqrt());
    let (mut b, mut hb) = (end, h_end);
    let tolerance = (end - fit.t).abs() * 0.5f64.powi(INTERVAL_STEPS as i32);
    // the root of the chord between the inside end a and the outside end b
    let chord = |a: f64, ha: f64, b: f64, hb: f64| {
        if hb.is_finite() {
            a - ha * (b - a) / (hb - ha)
        } else {
            0.5 * (a + b)
        }
    };
    // which end the last step moved (Illinois: halve the other's h when it is kept twice)
    let mut moved_outside: Option<bool> = None;
    for _ in 0..2 * INTERVAL_STEPS {
        if (b - a).abs() < tolerance {
            break;
        }
        let t = chord(a, ha, b, hb);
        let ht = h(t, ev);
        if ht.abs() < 0.01 {
            return Ok(search.value(t));
        }
        if ht <= 0.0 {
            (a, ha) = (t, ht);
            if moved_outside == Some(false) {
                hb *= 0.5;
            }
            moved_outside = Some(false);
        } else {
            (b, hb) = (t, ht);
            if moved_outside == Some(true) {
                ha *= 0.5;
            }
            moved_outside = Some(true);
        }
    }
    Ok(search.value(chord(a, ha, b, hb)))
}

/// ΔAICc and ΔBIC of adding `k` parameters that lower χ² by `drop` at `n` quantities.
fn information(drop: f64, k: usize, n: usize) -> (f64, f64) {
    let kf = k as f64;
    let nf = n as f64;
    let correction = if n > k + 1 {
        2.0 * kf * (kf + 1.0) / (nf - kf - 1.0)
    } else {
        f64::INFINITY
    };
    (-drop + 2.0 * kf + correction, -drop + kf * nf.ln())
}

/// P(χ²₁ > x) = erfc(√(x/2)).
fn chi2_1_tail(x: f64) -> f64 {
    if x <= 0.0 {
        1.0
    } else {
        erfc((0.5 * x).sqrt())
    }
}

/// The complementary error function (Numerical Recipes' erfcc, relative error < 1.2e-7).
fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let r = t
        * (-z * z - 1.265_512_23
            + t * (1.000_023_68
                + t * (0.374_091_96
                    + t * (0.096_784_18
                        + t * (-0.186_288_06
                            + t * (0.278_868_07
                                + t * (-1.135_203_98
                                    + t * (1.488_515_87
                                        + t * (-0.822_152_23 + t * 0.170_872_77)))))))))
            .exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

/// Fits the primary parameter of `effect` (see the module docs); `candidates` is the number of
/// candidates the p-value is corrected for.
fn fit_candidate(
    ev: &mut Evaluator<'_>,
    effect: &'static Effect,
    baseline: &Comparison,
    candidates: usize,
) -> Result<Candidate, CompareError> {
    let search = Search::of(effect);
    let first = minimize(ev, &search, &|_| true)?;
    // the value and its interval with the errors linearized at the fit (the module docs);
    // where the tolerances cannot be applied there, the round's errors
    let round_noise = ev.noise.clone();
    let fit = match ev.noise_at(Some(&search.set(first.value))) {
        Ok((_, at_fit)) => {
            ev.noise = Some(at_fit);
            minimize(ev, &search, &|_| true)?
        }
        Err(_) => minimize(ev, &search, &|_| true)?,
    };
    let lo = interval_end(ev, &search, &fit, 0.0);
    let hi = interval_end(ev, &search, &fit, 1.0);
    ev.noise = round_noise;
    let (lo, hi) = (lo?, hi?);
    let ci = if lo <= hi { [lo, hi] } else { [hi, lo] };
    // held out: fit to the speeds of even rank, judge on the others
    let mut speeds: Vec<f64> = baseline.points.iter().map(|r| r.speed).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    let train: Vec<f64> = speeds.iter().step_by(2).copied().collect();
    let in_train = |v: f64| train.contains(&v);
    let trained = minimize(ev, &search, &in_train)?;
    let held_out = [
        ev.chi2_where(baseline, &|v| !in_train(v)),
        ev.chi2_where(&trained.comparison, &|v| !in_train(v)),
    ];
    // χ², the likelihood-ratio test and the criteria against the baseline with the baseline's
    // errors, at the value reported (one χ² for every column of the report)
    let base_chi2 = ev.chi2(baseline);
    let chi2 = ev.chi2(&fit.comparison);
    let drop = base_chi2 - chi2;
    let (delta_aicc, delta_bic) = information(drop, 1, baseline.n);
    let p_value = (chi2_1_tail(drop) * candidates as f64).min(1.0);
    Ok(Candidate {
        effect: effect.name,
        parameters: [(search.key, fit.value)].into_iter().collect(),
        ci95: [(search.key, ci)].into_iter().collect(),
        chi2,
        n: fit.comparison.n,
        error_reduction: if base_chi2 > 0.0 {
            1.0 - chi2 / base_chi2
        } else {
            0.0
        },
        delta_aicc,
        delta_bic,
        p_value,
        significant: p_value < ALPHA && drop > 0.0,
        held_out,
        comparison: fit.comparison,
    })
}

/// The decoy: a straight line in speed through each mode's and quantity's residuals, fitted
/// by generalized least squares with the round's errors — its χ² and number of parameters.
fn decoy(ev: &Evaluator<'_>, baseline: &Comparison) -> (f64, usize) {
    let noise = ev.noise.as_ref().expect("baseline() comes first");
    let (idx, r) = noise.residuals(baseline, &|_| true);
    // one (intercept, slope) pair per mode and quantity; a slope only with two speeds
    let mut groups: Vec<(String, Quantity)> = Vec::new();
    let mut columns: Vec<Vec<f64>> = Vec::new();
    let point = |k: usize| &baseline.points[k];
    for &k in &idx {
        let p = point(k);
        let key = (
            p.mode.map_or("steady-turn".into(), |m| m.to_string()),
            p.quantity,
        );
        if !groups.contains(&key) {
            groups.push(key);
        }
    }
    for g in &groups {
        let members: Vec<bool> = idx
            .iter()
            .map(|&k| {
                let p = point(k);
                (
                    p.mode.map_or("steady-turn".into(), |m| m.to_string()),
                    p.quantity,
                ) == *g
            })
            .collect();
        columns.push(members.iter().map(|&m| f64::from(u8::from(m))).collect());
        let speeds: Vec<f64> = idx
            .iter()
            .zip(&members)
            .filter(|(_, m)| **m)
            .map(|(&k, _)| point(k).speed)
            .collect();
        if speeds.iter().any(|v| *v != speeds[0]) {
            columns.push(
                idx.iter()
                    .zip(&members)
                    .map(|(&k, &m)| if m { point(k).speed } else { 0.0 })
                    .collect(),
            );
        }
    }
    let n = idx.len();
    let x = nalgebra::DMatrix::from_fn(n, columns.len(), |i, j| columns[j][i]);
    let c = nalgebra::DMatrix::from_fn(n, n, |i, j| noise.cov[(idx[i], idx[j])]);
    let (Some(chol), rv) = (c.cholesky(), nalgebra::DVector::from_column_slice(&r)) else {
        return (f64::INFINITY, columns.len());
    };
    let ci_x = chol.solve(&x);
    let ci_r = chol.solve(&rv);
    let normal = x.transpose() * &ci_x;
    let Some(b) = normal.lu().solve(&(x.transpose() * &ci_r)) else {
        return (f64::INFINITY, columns.len());
    };
    let left = &rv - &x * b;
    (left.dot(&chol.solve(&left)), columns.len())
}

/// The effects of the catalog to try on `form`: all, or those `names`.
fn candidates_for(
    form: VehicleForm,
    names: &[String],
) -> Result<Vec<&'static Effect>, DiagnoseError> {
    let all: Vec<&'static Effect> = effects::CATALOG
        .iter()
        .filter(|e| e.applies_to(form))
        .collect();
    if names.is_empty() {
        return Ok(all);
    }
    names
        .iter()
        .map(|n| {
            all.iter().copied().find(|e| e.name == n).ok_or_else(|| {
                DiagnoseError::Effect(format!(
                    "`{n}` is not an effect of the catalog for this vehicle ({})",
                    all.iter().map(|e| e.name).collect::<Vec<_>>().join(", ")
                ))
            })
        })
        .collect()
}

/// The vehicle form of the file `path`.
fn form_of(path: &Path, overrides: &[String]) -> Result<VehicleForm, DiagnoseError> {
    let spec = crate::vehicle::load(path, overrides).map_err(CompareError::from)?;
    Ok(match spec {
        crate::vehicle::VehicleSpec::Motorcycle(_) => VehicleForm::Motorcycle,
        crate::vehicle::VehicleSpec::Benchmark(_) => VehicleForm::Benchmark,
    })
}

/// Diagnoses the vehicle `path` with `overrides` against `measurements`: the candidate effects
/// `names` (all of the catalog for the vehicle's form when empty), then up to `steps` effects
/// added one at a time while the best is significant, χ² taken with the measurement noise and
/// the vehicle's `tolerances` (see the module docs).
pub fn diagnose(
    path: &Path,
    overrides: &[String],
    measurements: &Measurements,
    names: &[String],
    steps: usize,
    tolerances: &[Tolerance],
) -> Result<Diagnosis, DiagnoseError> {
    let form = form_of(path, overrides)?;
    let pool = candidates_for(form, names)?;
    let mut ev = Evaluator::new(path, overrides, measurements, tolerances);
    let first = round(&mut ev, &pool)?;
    if steps == 0 {
        return Ok(first);
    }
    let selected = select(&mut ev, overrides, &pool, &first, steps)?;
    let mut discrepancy = first.discrepancy.clone();
    if !selected.is_empty() {
        let mut set = overrides.to_vec();
        set.extend(selected.iter().map(|s| s.set.clone()));
        ev.set_overrides(set);
        let baseline = ev.baseline()?;
        discrepancy = verdict(&ev, &baseline, &[]);
        let names: Vec<&str> = selected.iter().map(|s| s.effect).collect();
        discrepancy.detail = format!(
            "with {} selected: {}",
            names.join(" + "),
            discrepancy.detail
        );
    }
    Ok(Diagnosis {
        selected,
        discrepancy,
        ..first
    })
}

/// Paths the forward selection follows side by side.
pub const BEAM: usize = 3;
/// Passes of the coordinate descent that refits a path's effects jointly.
pub const JOINT_PASSES: usize = 4;

/// A route (path) of the forward selection: effects added one at a time, with their values refitted
/// jointly after each addition.
#[derive(Clone)]
struct Route {
    /// The effects and their primary parameters' values.
    effects: Vec<(Search, f64)>,
    /// χ² after each step (the values refitted after that step).
    chi2: Vec<f64>,
}

impl Route {
    /// The overrides of the path's effects, less the one at `skip`.
    fn sets(&self, skip: Option<usize>) -> Vec<String> {
        self.effects
            .iter()
            .enumerate()
            .filter(|(i, _)| Some(*i) != skip)
            .map(|(_, (search, value))| search.set(*value))
            .collect()
    }

    fn last_chi2(&self) -> f64 {
        *self.chi2.last().expect("a path has a first step")
    }
}

/// Forward selection (see the module docs): up to `steps` effects of `pool`, beginning with the
/// [`BEAM`] best significant candidates of the `first` round, each path extended by its best
/// remaining effect while that is significant, every path's values refitted jointly; the path
/// of the lowest AICc.
fn select(
    ev: &mut Evaluator<'_>,
    base: &[String],
    pool: &[&'static Effect],
    first: &Diagnosis,
    steps: usize,
) -> Result<Vec<Step>, CompareError> {
    // each begun with its effect fitted with the errors at the vehicle as given, as every
    // later step (the candidate's own value is taken with the errors at its fit)
    ev.set_overrides(base.to_vec());
    let mut paths: Vec<Route> = Vec::new();
    for c in first.candidates.iter().filter(|c| c.significant).take(BEAM) {
        let effect = pool
            .iter()
            .find(|e| e.name == c.effect)
            .expect("a candidate of the pool");
        let search = Search::of(effect);
        let fit = minimize(ev, &search, &|_| true)?;
        paths.push(Route {
            effects: vec![(search, fit.value)],
            chi2: vec![fit.chi2],
        });
    }
    let n = first.baseline.n;
    for _ in 1..steps {
        let mut tries = Vec::new();
        for (k, path) in paths.iter().enumerate() {
            let mut set = base.to_vec();
            set.extend(path.sets(None));
            ev.set_overrides(set);
            for effect in pool {
                if path
                    .effects
                    .iter()
                    .any(|(s, _)| s.effect.name == effect.name)
                {
                    continue;
                }
                let search = Search::of(effect);
                if let Ok(fit) = minimize(ev, &search, &|_| true) {
                    tries.push((k, search, fit.value, fit.chi2));
                }
            }
        }
        // Bonferroni over every (path, effect) pair tried at this step
        let tried = tries.len();
        let mut grown = Vec::new();
        for (k, path) in paths.iter().enumerate() {
            let best = tries
                .iter()
                .filter(|t| t.0 == k)
                .min_by(|a, b| a.3.total_cmp(&b.3));
            let Some(&(_, search, value, chi2)) = best else {
                continue;
            };
            let drop = path.last_chi2() - chi2;
            if drop > 0.0 && chi2_1_tail(drop) * tried as f64 <= ALPHA {
                let mut longer = path.clone();
                longer.effects.push((search, value));
                longer.chi2.push(chi2);
                refit_jointly(ev, base, &mut longer)?;
                grown.push(longer);
            }
        }
        if grown.is_empty() {
            break;
        }
        // paths that could not grow are kept: the final choice weighs their AICc
        paths.extend(grown);
        paths.sort_by(|a, b| aicc(a, n).total_cmp(&aicc(b, n)));
        paths.truncate(BEAM);
    }
    let Some(best) = paths
        .into_iter()
        .min_by(|a, b| aicc(a, n).total_cmp(&aicc(b, n)))
    else {
        return Ok(Vec::new());
    };
    let mut steps = Vec::new();
    for (k, ((search, value), chi2)) in best.effects.iter().zip(&best.chi2).enumerate() {
        // the vehicle after this step: every effect up to it at the path's final values
        let mut set = base.to_vec();
        set.extend(best.effects[..=k].iter().map(|(s, v)| s.set(*v)));
        ev.set_overrides(set);
        steps.push(Step {
            effect: search.effect.name,
            parameters: [(search.key, *value)].into_iter().collect(),
            chi2: *chi2,
            set: search.set(*value),
            comparison: ev.with(None)?,
        });
    }
    Ok(steps)
}

/// AICc of `path` at `n` quantities, up to the constant of the baseline.
fn aicc(path: &Route, n: usize) -> f64 {
    let k = path.effects.len();
    path.last_chi2() + information(0.0, k, n).0
}

/// Coordinate descent on the primary parameters of `path`'s effects: each refitted with the
/// others held, [`JOINT_PASSES`] passes or until a pass lowers χ² by less than 0.1.
fn refit_jointly(
    ev: &mut Evaluator<'_>,
    base: &[String],
    path: &mut Route,
) -> Result<(), CompareError> {
    for _ in 0..JOINT_PASSES {
        let before = path.last_chi2();
        for i in 0..path.effects.len() {
            let mut set = base.to_vec();
            set.extend(path.sets(Some(i)));
            ev.set_overrides(set);
            let search = path.effects[i].0;
            let fit = minimize(ev, &search, &|_| true)?;
            if fit.chi2 < path.last_chi2() {
                path.effects[i].1 = fit.value;
                *path.chi2.last_mut().expect("a step") = fit.chi2;
            }
        }
        if before - path.last_chi2() < 0.1 {
            break;
        }
    }
    Ok(())
}

/// One round: the baseline, every candidate of `pool` fitted, the decoy, the ambiguities.
fn round(ev: &mut Evaluator<'_>, pool: &[&'static Effect]) -> Result<Diagnosis, DiagnoseError> {
    let baseline = ev.baseline()?;
    if baseline.n == 0 {
        return Err(DiagnoseError::NothingPaired);
    }
    let base_chi2 = ev.chi2(&baseline);
    let mut candidates = Vec::new();
    let mut skipped = Vec::new();
    for effect in pool {
        match fit_candidate(ev, effect, &baseline, pool.len()) {
            Ok(c) => candidates.push(c),
            Err(e) => skipped.push((effect.name.to_string(), e.to_string())),
        }
    }
    candidates.sort_by(|a, b| a.delta_aicc.total_cmp(&b.delta_aicc));
    let discrepancy = verdict(ev, &baseline, &candidates);
    let ambiguous = ambiguities(&candidates);
    Ok(Diagnosis {
        baseline: Fitness {
            chi2: base_chi2,
            n: baseline.n,
        },
        candidates,
        skipped,
        selected: Vec::new(),
        discrepancy,
        ambiguous,
    })
}

/// The decoy against the vehicle as it is (`baseline`) and the best of `candidates` (fitted to
/// it, best first; none: the decoy against the vehicle alone).
fn verdict(ev: &Evaluator<'_>, baseline: &Comparison, candidates: &[Candidate]) -> Discrepancy {
    let base_chi2 = ev.chi2(baseline);
    let (decoy_chi2, decoy_k) = decoy(ev, baseline);
    let (decoy_aicc, _) = information(base_chi2 - decoy_chi2, decoy_k, baseline.n);
    let best = candidates.first();
    let best_aicc = best.map_or(0.0, |c| c.delta_aicc.min(0.0));
    let outside_noise = chi2_n_tail(base_chi2, baseline.n) < 1e-3;
    let any_significant = candidates.iter().any(|c| c.significant);
    let (flag, detail) = if decoy_aicc < best_aicc - 2.0 {
        (
            true,
            format!(
                "a straight line in speed through each mode's residuals (ΔAICc {decoy_aicc:.1}) \
                 explains the data better than the best candidate ({}, ΔAICc {best_aicc:.1}): \
                 no effect of the catalog explains this",
                best.map_or("none", |c| c.effect)
            ),
        )
    } else if outside_noise && !any_significant {
        (
            true,
            format!(
                "the model is outside the noise (χ² {:.1} for {} quantities) and no candidate \
                 is significant: the cause is not in the catalog, or the stated noise is too \
                 small",
                base_chi2, baseline.n
            ),
        )
    } else {
        (
            false,
            format!(
                "the decoy (ΔAICc {decoy_aicc:.1}) does not beat the best candidate (ΔAICc \
                 {best_aicc:.1})"
            ),
        )
    };
    Discrepancy {
        flag,
        detail,
        chi2: decoy_chi2,
        delta_aicc: decoy_aicc,
    }
}

/// P(χ²_n > x), by the Wilson–Hilferty normal approximation (good to a few per cent in the
/// tail for n ≥ 3; used only to say "outside the noise").
fn chi2_n_tail(x: f64, n: usize) -> f64 {
    if n == 0 {
        return 1.0;
    }
    let nf = n as f64;
    let z = ((x / nf).cbrt() - (1.0 - 2.0 / (9.0 * nf))) / (2.0 / (9.0 * nf)).sqrt();
    0.5 * erfc(z / std::f64::consts::SQRT_2)
}

/// Significant candidates within 2 of the best's ΔAICc, with the measured point their fits
/// differ most at.
fn ambiguities(candidates: &[Candidate]) -> Vec<String> {
    let Some(best) = candidates.first().filter(|c| c.significant) else {
        return Vec::new();
    };
    candidates[1..]
        .iter()
        .filter(|c| c.significant && c.delta_aicc - best.delta_aicc < 2.0)
        .map(|other| {
            let separating = best
                .comparison
                .points
                .iter()
                .filter_map(|a| {
                    let b = other
                        .comparison
                        .points
                        .iter()
                        .find(|b| b.line == a.line && b.quantity == a.quantity)?;
                    Some((a, ((a.model - b.model) / a.sigma).abs()))
                })
                .max_by(|x, y| x.1.total_cmp(&y.1));
            let at = separating.map_or(String::new(), |(r, d)| {
                format!(
                    "; their fits differ most in the {} {} at {} m/s ({d:.2} σ of that \
                     measurement): measure there, more precisely or at nearby speeds",
                    r.mode.map_or("steady-turn".into(), |m| m.to_string()),
                    r.quantity.as_str(),
                    r.speed
                )
            });
            format!(
                "{} and {} fit alike (ΔAICc {:.1} and {:.1}){at}",
                best.effect, other.effect, best.delta_aicc, other.delta_aicc
            )
        })
        .collect()
}

/// Fits the primary parameter of the effect `name` alone (what `wobble fit` writes): the
/// candidate, as [`diagnose`] would report it with one candidate.
pub fn fit_effect(
    path: &Path,
    overrides: &[String],
    measurements: &Measurements,
    name: &str,
    tolerances: &[Tolerance],
) -> Result<(Fitness, Candidate), DiagnoseError> {
    let form = form_of(path, overrides)?;
    let effect = candidates_for(form, &[name.to_string()])?[0];
    let mut ev = Evaluator::new(path, overrides, measurements, tolerances);
    let baseline = ev.baseline()?;
    if baseline.n == 0 {
        return Err(DiagnoseError::NothingPaired);
    }
    let candidate = fit_candidate(&mut ev, effect, &baseline, 1)?;
    let fitness = Fitness {
        chi2: ev.chi2(&baseline),
        n: baseline.n,
    };
    Ok((fitness, candidate))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn erfc_matches_known_values() {
        // erfc(0) = 1, erfc(1) = 0.157299207050285, erfc(2) = 0.004677734981047
        assert!((erfc(0.0) - 1.0).abs() < 1e-7);
        assert!((erfc(1.0) - 0.157_299_207_050_285).abs() < 2e-8);
        assert!((erfc(2.0) - 0.004_677_734_981_047).abs() < 1e-9);
        // the 95 % point of χ²₁
        assert!((chi2_1_tail(CHI2_95) - 0.05).abs() < 1e-6);
    }

    #[test]
    fn information_criteria_of_one_parameter() {
        // Δχ² 10 at n 40: ΔAICc = −10 + 2 + 4/38, ΔBIC = −10 + ln 40
        let (a, b) = information(10.0, 1, 40);
        assert!((a - (-8.0 + 4.0 / 38.0)).abs() < 1e-12);
        assert!((b - (-10.0 + 40f64.ln())).abs() < 1e-12);
    }
}
