//! Damped Newton's method for a square system r(p) = 0 in scaled unknowns, as the equilibrium
//! solvers use it: a central-difference Jacobian, rows equilibrated afresh at every iterate
//! (each divided by its largest scaled entry), and a backtracking line search on the
//! equilibrated residual norm.

use nalgebra::{DMatrix, DVector};

/// Options of [`solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Converged when every residual is below this (in the residuals' units).
    pub tolerance: f64,
    /// Most iterations.
    pub max_iterations: usize,
    /// Jacobian step as a fraction of each unknown's scale.
    pub step: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            tolerance: 1e-9,
            max_iterations: 40,
            step: 1e-6,
        }
    }
}

/// Why [`solve`] stopped without converging.
#[derive(Debug, Clone, PartialEq)]
pub enum Stuck<E> {
    /// The residual `equation` stayed at `residual` after `iterations`.
    Equation {
        /// Index of the largest equilibrated residual.
        equation: usize,
        /// Its value.
        residual: f64,
        /// Iterations done.
        iterations: usize,
    },
    /// The residual could not be evaluated at the start.
    Model(E),
}

/// Solves `residual(p) = 0` from `p0`; `scale[k]` is a typical size of unknown k (the Jacobian
/// is taken and the step limited in p/scale). Returns the solution and the iterations.
pub fn solve<E>(
    mut residual: impl FnMut(&[f64]) -> Result<Vec<f64>, E>,
    p0: &[f64],
    scale: &[f64],
    opts: &NewtonOptions,
) -> Result<(Vec<f64>, usize), Stuck<E>> {
    let n = p0.len();
    let mut p = p0.to_vec();
    let mut r = residual(&p).map_err(Stuck::Model)?;
    let mut weights = vec![1.0; n];
    let converged = |r: &[f64]| r.iter().all(|x| x.abs() < opts.tolerance);
    for it in 0..opts.max_iterations {
        if converged(&r) {
            return Ok((p, it));
        }
        let Some(j) = jacobian(&mut residual, &p, scale, opts.step) else {
            break;
        };
        for (row, w) in weights.iter_mut().enumerate() {
            let m = j.row(row).amax();
            *w = if m > 0.0 { 1.0 / m } else { 1.0 };
        }
        let merit =
            |r: &[f64]| -> f64 { r.iter().zip(&weights).map(|(x, w)| (x * w).powi(2)).sum() };
        let Some(step) = j.lu().solve(&DVector::from_column_slice(&r)) else {
            break;
        };
        let m0 = merit(&r);
        let mut alpha = 1.0;
        let mut accepted = false;
        for _ in 0..12 {
            let trial: Vec<f64> = (0..n).map(|k| p[k] - alpha * step[k] * scale[k]).collect();
            if let Ok(rt) = residual(&trial) {
                if rt.iter().all(|x| x.is_finite()) && merit(&rt) < (1.0 - 1e-4 * alpha) * m0 {
                    p = trial;
                    r = rt;
                    accepted = true;
                    break;
                }
            }
            alpha *= 0.5;
        }
        if !accepted {
            let equation = worst(&r, &weights);
            return Err(Stuck::Equation {
                equation,
                residual: r[equation],
                iterations: it + 1,
            });
        }
    }
    if converged(&r) {
        return Ok((p, opts.max_iterations));
    }
    let equation = worst(&r, &weights);
    Err(Stuck::Equation {
        equation,
        residual: r[equation],
        iterations: opts.max_iterations,
    })
}

/// Central-difference Jacobian in scaled unknowns (column k times `scale[k]`); `None` when the
/// residual cannot be evaluated at a trial point.
fn jacobian<E>(
    residual: &mut impl FnMut(&[f64]) -> Result<Vec<f64>, E>,
    p: &[f64],
    scale: &[f64],
    step: f64,
) -> Option<DMatrix<f64>> {
    let n = p.len();
    let mut j = DMatrix::zeros(n, n);
    let mut trial = p.to_vec();
    for c in 0..n {
        let h = step * scale[c];
        trial[c] = p[c] + h;
        let rp = residual(&trial).ok()?;
        trial[c] = p[c] - h;
        let rm = residual(&trial).ok()?;
        trial[c] = p[c];
        for row in 0..n {
            j[(row, c)] = (rp[row] - rm[row]) / (2.0 * h) * scale[c];
        }
    }
    Some(j)
}

/// Index of the largest equilibrated residual (a NaN counts as largest).
fn worst(r: &[f64], w: &[f64]) -> usize {
    let mut k = 0;
    for i in 0..r.len() {
        if !(r[i] * w[i]).abs().le(&(r[k] * w[k]).abs()) {
            k = i;
        }
    }
    k
}
