//! Comparing sets of eigenvalues.

use nalgebra::Complex;

/// Largest |λ_found − λ_ref| / max(1, |λ_ref|) after pairing each reference value with the
/// nearest unused found one (for well-separated values greedy pairing is the pairing).
pub fn matched_error(found: &[Complex<f64>], reference: &[Complex<f64>]) -> f64 {
    assert_eq!(found.len(), reference.len(), "{found:?} vs {reference:?}");
    let mut used = vec![false; found.len()];
    let mut worst = 0.0_f64;
    for r in reference {
        let k = (0..found.len())
            .filter(|&k| !used[k])
            .min_by(|&p, &q| (found[p] - r).norm().total_cmp(&(found[q] - r).norm()))
            .expect("an unused value");
        used[k] = true;
        worst = worst.max((found[k] - r).norm() / r.norm().max(1.0));
    }
    worst
}
