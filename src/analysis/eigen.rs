//! Dense non-symmetric eigendecomposition of a state matrix: eigenvalues, right eigenvectors,
//! frequency and damping ratio.
//!
//! [`eigen`] balances A first (Parlett–Reinsch: B = D⁻¹ A D with D diagonal, its entries powers
//! of 2 so the similarity is exact in floating point), then calls faer's dense real
//! eigendecomposition ([`faer::Mat::eigen`]) on B. faer does not balance; a state matrix with
//! mixed units (rad, m, rad/s, N) can be scaled 1e-4…1e4, and then the unbalanced eigenvalues
//! can be off by far more than the residual ‖A v − λ v‖ suggests (see DESIGN.md §5).
//! Eigenvectors of A are v = D w for the eigenvectors w of B; each is normalised to unit
//! 2-norm with its largest-modulus component real and positive.
//!
//! [`eigen_unbalanced`] is the bare faer decomposition, for comparison and benchmarks.

use nalgebra::{Complex, DMatrix, DVector};

/// Complex double.
pub type Complex64 = Complex<f64>;

/// One eigenvalue with its right eigenvector.
#[derive(Debug, Clone, PartialEq)]
pub struct Eigenpair {
    /// λ (1/s).
    pub value: Complex64,
    /// Right eigenvector v (A v = λ v), unit 2-norm, largest component real positive.
    pub vector: DVector<Complex64>,
    /// |Im λ| / 2π (Hz).
    pub frequency_hz: f64,
    /// −Re λ / |λ| (1 for a real negative root, −1 for a real positive one; 0 for λ = 0).
    pub damping_ratio: f64,
}

impl Eigenpair {
    /// Builds the pair, computing frequency and damping ratio.
    pub fn new(value: Complex64, vector: DVector<Complex64>) -> Self {
        let modulus = value.norm();
        Eigenpair {
            value,
            vector,
            frequency_hz: value.im.abs() / (2.0 * std::f64::consts::PI),
            damping_ratio: if modulus > 0.0 {
                -value.re / modulus
            } else {
                0.0
            },
        }
    }

    /// Re λ > 0.
    pub fn is_unstable(&self) -> bool {
        self.value.re > 0.0
    }
}

/// Failure of an eigendecomposition.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EigenError {
    /// The matrix has a non-finite entry.
    #[error("non-finite matrix entry at ({row}, {col})")]
    NonFinite {
        /// Row.
        row: usize,
        /// Column.
        col: usize,
    },
    /// The matrix is not square.
    #[error("matrix is {rows} × {cols}, not square")]
    NotSquare {
        /// Rows.
        rows: usize,
        /// Columns.
        cols: usize,
    },
    /// The QR iteration did not converge.
    #[error("eigenvalue iteration did not converge")]
    NoConvergence,
}

/// Largest number of balancing sweeps.
const MAX_BALANCE_SWEEPS: usize = 100;

/// Parlett–Reinsch balancing in place (LAPACK xGEBAL's scaling step, radix 2, off-diagonal
/// 2-norms, no permutation): on return `a` holds B = D⁻¹ A D; returns diag(D) (powers of 2).
pub fn balance(a: &mut DMatrix<f64>) -> Vec<f64> {
    assert!(a.is_square(), "balancing needs a square matrix");
    let n = a.nrows();
    let mut d = vec![1.0; n];
    const RADIX: f64 = 2.0;
    const SMALL: f64 = 1e-300;
    const BIG: f64 = 1e300;
    for _ in 0..MAX_BALANCE_SWEEPS {
        let mut converged = true;
        for i in 0..n {
            let mut c = 0.0;
            let mut r = 0.0;
            for k in 0..n {
                if k != i {
                    c += a[(k, i)] * a[(k, i)];
                    r += a[(i, k)] * a[(i, k)];
                }
            }
            let mut c = c.sqrt();
            let mut r = r.sqrt();
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c * c + r * r;
            let mut f = 1.0;
            let g = r / RADIX;
            while c < g && f < BIG && c > SMALL {
                f *= RADIX;
                c *= RADIX;
                r /= RADIX;
            }
            let g = r * RADIX;
            while c >= g && f > SMALL {
                f /= RADIX;
                c /= RADIX;
                r *= RADIX;
            }
            if c * c + r * r < 0.95 * s {
                converged = false;
                d[i] *= f;
                for k in 0..n {
                    a[(k, i)] *= f;
                    a[(i, k)] /= f;
                }
            }
        }
        if converged {
            break;
        }
    }
    d
}

fn check(a: &DMatrix<f64>) -> Result<(), EigenError> {
    if !a.is_square() {
        return Err(EigenError::NotSquare {
            rows: a.nrows(),
            cols: a.ncols(),
        });
    }
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            if !a[(i, j)].is_finite() {
                return Err(EigenError::NonFinite { row: i, col: j });
            }
        }
    }
    Ok(())
}

/// faer's decomposition of `a`; eigenvector columns multiplied row-wise by `d` (if given),
/// then normalised.
fn decompose(a: &DMatrix<f64>, d: Option<&[f64]>) -> Result<Vec<Eigenpair>, EigenError> {
    let n = a.nrows();
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
    let evd = m.eigen().map_err(|_| EigenError::NoConvergence)?;
    let s = evd.S().column_vector();
    let u = evd.U();
    let mut out = Vec::with_capacity(n);
    for j in 0..n {
        let value = s[j];
        if !(value.re.is_finite() && value.im.is_finite()) {
            return Err(EigenError::NoConvergence);
        }
        let mut v = DVector::from_fn(n, |i, _| {
            let scale = d.map_or(1.0, |d| d[i]);
            u[(i, j)] * scale
        });
        normalise(&mut v);
        out.push(Eigenpair::new(value, v));
    }
    Ok(out)
}

/// Scales `v` to unit 2-norm with its largest-modulus component real positive.
fn normalise(v: &mut DVector<Complex64>) {
    let mut k = 0;
    let mut big2 = 0.0;
    let mut norm2 = 0.0;
    for (i, c) in v.iter().enumerate() {
        let m2 = c.norm_sqr();
        norm2 += m2;
        if m2 > big2 {
            big2 = m2;
            k = i;
        }
    }
    if big2 == 0.0 || !norm2.is_finite() {
        return;
    }
    // Multiply by conj(v_k)/|v_k| (phase) and 1/‖v‖.
    let big = v[k];
    let factor = big.conj() / (big2.sqrt() * norm2.sqrt());
    for c in v.iter_mut() {
        *c *= factor;
    }
    // The largest component is now real positive up to rounding; make it exactly so.
    v[k] = Complex64::new(v[k].norm(), 0.0);
}

/// Eigenvalues and right eigenvectors of the square matrix `a`: balanced (see the module docs),
/// faer's dense eigendecomposition, eigenvectors un-balanced and normalised. Order as faer
/// returns them (conjugate pairs adjacent, positive imaginary part first).
pub fn eigen(a: &DMatrix<f64>) -> Result<Vec<Eigenpair>, EigenError> {
    check(a)?;
    let mut b = a.clone();
    let d = balance(&mut b);
    decompose(&b, Some(&d))
}

/// The same without balancing (faer on `a` directly), for comparison.
pub fn eigen_unbalanced(a: &DMatrix<f64>) -> Result<Vec<Eigenpair>, EigenError> {
    check(a)?;
    decompose(a, None)
}

/// Eigenvalues only (balanced), the same order as [`eigen`].
pub fn eigenvalues(a: &DMatrix<f64>) -> Result<Vec<Complex64>, EigenError> {
    Ok(eigen(a)?.into_iter().map(|p| p.value).collect())
}

/// Relative residual ‖A v − λ v‖₂ / (‖A‖_F ‖v‖₂) of an eigenpair.
pub fn residual(a: &DMatrix<f64>, pair: &Eigenpair) -> f64 {
    let n = a.nrows();
    let v = &pair.vector;
    let mut r2 = 0.0;
    for i in 0..n {
        let mut s = -pair.value * v[i];
        for k in 0..n {
            s += v[k] * a[(i, k)];
        }
        r2 += s.norm_sqr();
    }
    let an = a.norm();
    let vn = v.norm();
    if an == 0.0 || vn == 0.0 {
        return r2.sqrt();
    }
    r2.sqrt() / (an * vn)
}

/// The eigenpairs of `a` after removing its *frozen* states — those whose row of `a` is
/// exactly zero (their rate never changes, e.g. the lag state of a tyre without relaxation
/// length). Each frozen state only adds an eigenvalue 0 (expand det(λI − A) along its row),
/// and every other eigenvector has a zero there, so the pairs returned are those of the
/// remaining matrix with the eigenvectors padded back to full length. Also returns the
/// indices of the frozen states.
pub fn eigen_without_frozen(a: &DMatrix<f64>) -> Result<(Vec<Eigenpair>, Vec<usize>), EigenError> {
    check(a)?;
    let n = a.nrows();
    let frozen: Vec<usize> = (0..n)
        .filter(|&i| a.row(i).iter().all(|x| *x == 0.0))
        .collect();
    if frozen.is_empty() {
        return Ok((eigen(a)?, frozen));
    }
    let kept: Vec<usize> = (0..n).filter(|i| !frozen.contains(i)).collect();
    let sub = DMatrix::from_fn(kept.len(), kept.len(), |i, j| a[(kept[i], kept[j])]);
    let pairs = eigen(&sub)?
        .into_iter()
        .map(|p| {
            let mut v = DVector::zeros(n);
            for (k, &i) in kept.iter().enumerate() {
                v[i] = p.vector[k];
            }
            Eigenpair { vector: v, ..p }
        })
        .collect();
    Ok((pairs, frozen))
}
