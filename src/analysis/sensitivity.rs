//! Eigenvalue sensitivities ∂λ/∂p: how each mode moves when one parameter of the vehicle
//! changes.
//!
//! For a simple eigenvalue λᵢ of A with right eigenvector vᵢ and left eigenvector wᵢ,
//! ∂λᵢ/∂p = wᵢᴴ (∂A/∂p) vᵢ / (wᵢᴴ vᵢ). With V the matrix of right eigenvectors, the rows of V⁻¹
//! are the left eigenvectors scaled so that wᵢᴴ vᵢ = 1, so ∂λᵢ/∂p = (V⁻¹ (∂A/∂p) V)ᵢᵢ. ∂A/∂p
//! comes from the caller — for a vehicle, a central difference of the state matrices of the
//! vehicle with the parameter moved either way, each about its own equilibrium (a forward
//! difference at the edge of the parameter's range); the eigen analysis is done once, at the
//! nominal value.
//!
//! States frozen in A (identically zero rows, see
//! [`crate::analysis::eigen::eigen_without_frozen`]) are left out of A and ∂A/∂p alike: their
//! eigenvalue 0 does not move and the other eigenvectors are zero there.
//!
//! From ∂λ follow the derivatives of the reported quantities: ∂(Re λ), ∂f = ∂(Im λ)/2π and
//! ∂ζ = −(∂Re λ·|λ| − Re λ·∂|λ|)/|λ|² with ∂|λ| = Re(λ̄ ∂λ)/|λ|.

use std::path::Path;

use nalgebra::DMatrix;
use serde::Serialize;

use super::cornering::Turn;
use super::eigen::{eigen, Complex64, EigenError};
use super::running::{state_matrix, RunningError};
use crate::model::{ModelError, MotorcycleModel};
use crate::vehicle::effects::{self, VehicleForm};
use crate::vehicle::{self, MotorcycleSpec, VehicleError, VehicleSpec};

/// Why sensitivities could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum SensitivityError {
    /// A and ∂A/∂p differ in size or are not square.
    #[error("A is {a:?} and dA/dp is {da:?}: expected two square matrices of one size")]
    Shape {
        /// Rows and columns of A.
        a: (usize, usize),
        /// Rows and columns of ∂A/∂p.
        da: (usize, usize),
    },
    /// The eigendecomposition failed.
    #[error(transparent)]
    Eigen(#[from] EigenError),
    /// The eigenvector matrix is singular: A is defective (two eigenvalues merged into one
    /// with a single eigenvector), where λ is not differentiable in p.
    #[error(
        "the eigenvectors are linearly dependent (a double eigenvalue): the eigenvalues are not \
         differentiable at this point"
    )]
    Defective,
}

/// One eigenvalue and its derivative with respect to a parameter, with the derivatives of the
/// quantities the reports show.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EigenvalueDerivative {
    /// λ (1/s) at the nominal value.
    #[serde(skip)]
    pub value: Complex64,
    /// ∂λ/∂p (1/s per unit of p).
    #[serde(skip)]
    pub derivative: Complex64,
    /// ∂(Re λ)/∂p (1/s per unit of p).
    pub d_real: f64,
    /// ∂f/∂p = ∂(Im λ)/∂p / 2π (Hz per unit of p).
    pub d_frequency_hz: f64,
    /// ∂ζ/∂p (per unit of p); 0 where |λ| = 0.
    pub d_damping_ratio: f64,
}

impl EigenvalueDerivative {
    /// The derivatives of Re λ, f and ζ from λ and ∂λ/∂p. A real λ (of a real matrix) stays
    /// real, so its derivative's imaginary part, rounding error only, is dropped.
    pub fn new(value: Complex64, derivative: Complex64) -> Self {
        let derivative = if value.im == 0.0 {
            Complex64::new(derivative.re, 0.0)
        } else {
            derivative
        };
        let modulus = value.norm();
        let d_damping_ratio = if modulus > 0.0 {
            let d_modulus = (value.conj() * derivative).re / modulus;
            // + 0.0: a ζ that cannot change (a real root) reports 0, not −0
            -(derivative.re * modulus - value.re * d_modulus) / (modulus * modulus) + 0.0
        } else {
            0.0
        };
        EigenvalueDerivative {
            value,
            derivative,
            d_real: derivative.re,
            d_frequency_hz: derivative.im / (2.0 * std::f64::consts::PI),
            d_damping_ratio,
        }
    }
}

/// The eigenvalues of a state matrix with its right eigenvectors V and V⁻¹ (whose rows are the
/// left eigenvectors scaled so that wᵢᴴ vᵢ = 1): computed once, it gives ∂λ/∂p for any number
/// of parameters (see the module docs).
#[derive(Debug, Clone)]
pub struct EigenBasis {
    /// Size of the state matrix, frozen states included.
    n: usize,
    /// The states that are not frozen (rows of A not identically zero).
    kept: Vec<usize>,
    /// The eigenvalues, in the order of [`eigen`](crate::analysis::eigen::eigen()).
    values: Vec<Complex64>,
    /// Right eigenvectors (columns), over the kept states.
    v: DMatrix<Complex64>,
    /// V⁻¹.
    w: DMatrix<Complex64>,
}

impl EigenBasis {
    /// The eigendecomposition of `a` with frozen states left out; an error if `a` is not square
    /// or defective.
    pub fn new(a: &DMatrix<f64>) -> Result<Self, SensitivityError> {
        if !a.is_square() {
            return Err(SensitivityError::Shape {
                a: a.shape(),
                da: a.shape(),
            });
        }
        let n = a.nrows();
        let kept: Vec<usize> = (0..n)
            .filter(|&i| a.row(i).iter().any(|x| *x != 0.0))
            .collect();
        let pairs = eigen(&sub_matrix(a, &kept))?;
        let m = pairs.len();
        let v = DMatrix::from_fn(m, m, |i, j| pairs[j].vector[i]);
        let w = v.clone().try_inverse().ok_or(SensitivityError::Defective)?;
        if !w.iter().all(|x| x.re.is_finite() && x.im.is_finite()) {
            return Err(SensitivityError::Defective);
        }
        Ok(EigenBasis {
            n,
            kept,
            values: pairs.iter().map(|p| p.value).collect(),
            v,
            w,
        })
    }

    /// ∂λ/∂p of every eigenvalue (conjugates included, in the order of
    /// [`eigen`](crate::analysis::eigen::eigen())), given `da` = ∂A/∂p.
    pub fn derivatives(
        &self,
        da: &DMatrix<f64>,
    ) -> Result<Vec<EigenvalueDerivative>, SensitivityError> {
        if da.shape() != (self.n, self.n) {
            return Err(SensitivityError::Shape {
                a: (self.n, self.n),
                da: da.shape(),
            });
        }
        let da = sub_matrix(da, &self.kept).map(|x| Complex64::new(x, 0.0));
        let dv = &da * &self.v;
        Ok(self
            .values
            .iter()
            .enumerate()
            .map(|(i, &value)| {
                let derivative = (0..self.values.len())
                    .map(|k| self.w[(i, k)] * dv[(k, i)])
                    .sum::<Complex64>();
                EigenvalueDerivative::new(value, derivative)
            })
            .collect())
    }
}

/// The rows and columns `kept` of `m`.
fn sub_matrix(m: &DMatrix<f64>, kept: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(kept.len(), kept.len(), |i, j| m[(kept[i], kept[j])])
}

/// ∂λ/∂p of every eigenvalue of `a` (conjugates included, in the order of
/// [`eigen`](crate::analysis::eigen::eigen())), given `da` = ∂A/∂p (see the module docs).
pub fn eigenvalue_derivatives(
    a: &DMatrix<f64>,
    da: &DMatrix<f64>,
) -> Result<Vec<EigenvalueDerivative>, SensitivityError> {
    EigenBasis::new(a)?.derivatives(da)
}

/// The step for a central difference in a parameter of value `p`: a thousandth of it (the
/// truncation error is then about 1e-6 relative while the equilibria, solved to about 1e-10,
/// stay far below the difference), or 1e-6 for a parameter that is 0.
pub fn parameter_step(p: f64) -> f64 {
    if p == 0.0 {
        1e-6
    } else {
        1e-3 * p.abs()
    }
}

/// Why the sensitivity to a vehicle-file parameter could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum ParameterError {
    /// The file, the key or a perturbed value is not acceptable (bad input).
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// The perturbed vehicle cannot be built.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A benchmark bicycle: sensitivities are computed for motorcycle files.
    #[error("{0}: a benchmark bicycle; sensitivities need a motorcycle file")]
    NotMotorcycle(String),
    /// No equilibrium or no linearization for the nominal vehicle or a perturbed one.
    #[error("{at}: {source}")]
    Running {
        /// Which vehicle: `the nominal vehicle` or `KEY = VALUE`.
        at: String,
        /// Why (boxed: it is large and rare).
        #[source]
        source: Box<RunningError>,
    },
    /// The eigenvalues are not differentiable here.
    #[error(transparent)]
    Sensitivity(#[from] SensitivityError),
}

/// What a derivative is taken with respect to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Variable {
    /// The number itself.
    Value,
    /// Its inverse, the compliance 1/k of a stiffness k at k = ∞ (a rigid joint), where ∂/∂k
    /// is 0 and says nothing: ∂λ/∂(1/k) (per rad/(N m), or m/N).
    Compliance,
}

/// The derivatives of every eigenvalue with respect to one number of a vehicle file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParameterSensitivity {
    /// The dotted key (`geometry.caster_deg`).
    pub parameter: String,
    /// Its value in the file, after the overrides (in the file's unit; `inf` for a rigid
    /// joint).
    #[serde(serialize_with = "effects::number_or_infinity")]
    pub value: f64,
    /// What the derivatives are with respect to.
    pub with_respect_to: Variable,
    /// The difference step (in the file's unit).
    pub step: f64,
    /// True when p − step is outside the parameter's range (a damper at 0): then ∂A/∂p is the
    /// forward difference (A(p + step) − A(p)) / step.
    pub one_sided: bool,
    /// ∂λ/∂p of every eigenvalue of the nominal state matrix (conjugates included).
    #[serde(skip)]
    pub eigenvalues: Vec<EigenvalueDerivative>,
}

impl ParameterSensitivity {
    /// The derivative of the eigenvalue nearest `value` (1/s).
    pub fn nearest(&self, value: Complex64) -> Option<&EigenvalueDerivative> {
        self.eigenvalues.iter().min_by(|a, b| {
            (a.value - value)
                .norm()
                .total_cmp(&(b.value - value).norm())
        })
    }
}

/// ∂λ/∂p at `speed` (m/s) about straight running or the steady turn `turn` for each p of
/// `keys`, a number of the vehicle file `path` with `overrides` applied: ∂A/∂p by a central
/// difference of the vehicle with the key moved by ±[`parameter_step`] (each trimmed from
/// scratch) — a forward difference where p − step is outside the parameter's range — with the
/// eigenvectors of the nominal vehicle, solved once for all keys.
pub fn vehicle_sensitivities(
    path: &Path,
    overrides: &[String],
    keys: &[String],
    speed: f64,
    turn: Option<Turn>,
) -> Result<Vec<ParameterSensitivity>, ParameterError> {
    if keys.is_empty() {
        return Ok(Vec::new());
    }
    // the state matrix with a key set to a value (`None`: the nominal vehicle)
    let state_matrix_at = |change: Option<(&str, f64)>| -> Result<DMatrix<f64>, ParameterError> {
        let mut set = overrides.to_vec();
        if let Some((key, p)) = change {
            set.push(format!("{key}={p:e}"));
        }
        let VehicleSpec::Motorcycle(spec) = vehicle::load(path, &set)? else {
            return Err(ParameterError::NotMotorcycle(path.display().to_string()));
        };
        let model = MotorcycleModel::new(&spec)?;
        state_matrix(&model, speed, turn).map_err(|source| ParameterError::Running {
            at: change.map_or("the nominal vehicle".to_string(), |(k, p)| {
                format!("{k} = {p}")
            }),
            source: Box::new(source),
        })
    };
    let a = state_matrix_at(None)?;
    let basis = EigenBasis::new(&a)?;
    keys.iter()
        .map(|key| {
            let value = vehicle::number_at(path, overrides, key)?;
            let step = parameter_step(value);
            let plus = state_matrix_at(Some((key, value + step)))?;
            let (da, one_sided) = match state_matrix_at(Some((key, value - step))) {
                Ok(minus) => ((plus - minus) / (2.0 * step), false),
                Err(ParameterError::Vehicle(_)) => ((plus - &a) / step, true),
                Err(e) => return Err(e),
            };
            Ok(ParameterSensitivity {
                parameter: key.to_string(),
                value,
                with_respect_to: Variable::Value,
                step,
                one_sided,
                eigenvalues: basis.derivatives(&da)?,
            })
        })
        .collect()
}

/// The motorcycle of `path` with `overrides`.
fn motorcycle(path: &Path, overrides: &[String]) -> Result<MotorcycleSpec, ParameterError> {
    match vehicle::load(path, overrides)? {
        VehicleSpec::Motorcycle(spec) => Ok(spec),
        VehicleSpec::Benchmark(_) => Err(ParameterError::NotMotorcycle(path.display().to_string())),
    }
}

/// The sensitivity of every eigenvalue to the primary parameter of every motorcycle effect of
/// the catalog, at its value in the file of `path` with `overrides` — the effect's null where
/// the file does not switch it on (set it to its null with `--set` to get the null of an
/// effect the file has). Analytic ([`vehicle_sensitivities`]) at a finite value; for a
/// compliance at its null (a rigid joint, k = ∞) the derivative with respect to the
/// compliance 1/k, by differences of the eigenvalues ([`rigid_compliance`]).
pub fn effect_sensitivities(
    path: &Path,
    overrides: &[String],
    speed: f64,
    turn: Option<Turn>,
) -> Result<Vec<ParameterSensitivity>, ParameterError> {
    let spec = motorcycle(path, overrides)?;
    let mut out = Vec::new();
    for effect in effects::CATALOG
        .iter()
        .filter(|e| e.applies_to(VehicleForm::Motorcycle))
    {
        let primary = effect.primary_parameter();
        let key = format!("effects.{}.{}", effect.name, primary.name);
        let value = spec
            .effects
            .iter()
            .find(|e| e.name == effect.name)
            .and_then(|e| e.values.iter().find(|(n, _)| *n == primary.name))
            .map_or(primary.null, |(_, v)| *v);
        if value.is_infinite() {
            out.push(rigid_compliance(
                path,
                overrides,
                &key,
                primary.default,
                speed,
                turn,
            )?);
        } else {
            let mut set = overrides.to_vec();
            set.push(format!("{key}={value:e}"));
            out.extend(vehicle_sensitivities(path, &set, &[key], speed, turn)?);
        }
    }
    Ok(out)
}

/// ∂λ/∂(1/k) of every eigenvalue of the rigid vehicle (the stiffness `key` at ∞: no joint) at
/// 1/k = 0: the joint built with compliances h = 1/(1000·`typical`) and h/2, each rigid
/// eigenvalue paired with the nearest of each compliant model's (which has one more, very fast,
/// pair: the joint's own mode), and the forward differences D(h) = (λ(h) − λ(0)) / h combined
/// by Richardson extrapolation, 2·D(h/2) − D(h), to an error of order h² (D(h) alone is off by
/// about a percent on the light motorcycle's wobble).
pub fn rigid_compliance(
    path: &Path,
    overrides: &[String],
    key: &str,
    typical: f64,
    speed: f64,
    turn: Option<Turn>,
) -> Result<ParameterSensitivity, ParameterError> {
    let values = |k: f64| -> Result<Vec<Complex64>, ParameterError> {
        let mut set = overrides.to_vec();
        set.push(format!("{key}={k:e}"));
        let model = MotorcycleModel::new(&motorcycle(path, &set)?)?;
        let a = state_matrix(&model, speed, turn).map_err(|source| ParameterError::Running {
            at: format!("{key} = {k}"),
            source: Box::new(source),
        })?;
        let pairs = eigen(&a).map_err(SensitivityError::from)?;
        Ok(pairs.iter().map(|p| p.value).collect())
    };
    let h = 1.0 / (1000.0 * typical);
    let rigid = values(f64::INFINITY)?;
    let moved = |compliant: Vec<Complex64>| paired(&rigid, compliant);
    let (at_h, at_half) = (moved(values(1.0 / h)?), moved(values(2.0 / h)?));
    let eigenvalues = rigid
        .iter()
        .zip(at_h.iter().zip(&at_half))
        .map(|(l0, (l1, l2))| {
            let (d1, d2) = ((l1 - l0) / h, (l2 - l0) / (0.5 * h));
            EigenvalueDerivative::new(*l0, 2.0 * d2 - d1)
        })
        .collect();
    Ok(ParameterSensitivity {
        parameter: key.to_string(),
        value: f64::INFINITY,
        with_respect_to: Variable::Compliance,
        step: h,
        one_sided: true,
        eigenvalues,
    })
}

/// For each of `to`, the nearest of `from` not taken by an earlier one.
fn paired(to: &[Complex64], mut from: Vec<Complex64>) -> Vec<Complex64> {
    to.iter()
        .map(|v| {
            let nearest = (0..from.len())
                .min_by(|&a, &b| (from[a] - v).norm().total_cmp(&(from[b] - v).norm()))
                .expect("the compliant model has more eigenvalues than the rigid one");
            from.swap_remove(nearest)
        })
        .collect()
}
