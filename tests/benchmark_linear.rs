//! The canonical linear model of the Whipple bicycle (`wobble::model::benchmark`) against the
//! benchmark of Meijaard et al. (2007): the eigenvalues at every speed of
//! `../shared/reference/whipple/whipple_benchmark_eigs.csv`, the weave and capsize speeds, and
//! properties that do not depend on the benchmark's numbers (a second, perturbed bicycle).

use std::path::{Path, PathBuf};

use nalgebra::{Complex, Matrix2};
use wobble::model::benchmark::{CanonicalModel, CanonicalTerms};
use wobble::vehicle::{self, BenchmarkSpec, VehicleSpec};

#[path = "support/bicycles.rs"]
mod bicycles;
use bicycles::OTHER_BICYCLE;

/// Reference weave and capsize speeds (m/s), shared/reference/README.md.
const WEAVE_SPEED: f64 = 4.29238253634111;
const CAPSIZE_SPEED: f64 = 6.02426201538837;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn reference_dir() -> PathBuf {
    root().join("../shared/reference/whipple")
}

fn load_benchmark(path: &Path, overrides: &[&str]) -> BenchmarkSpec {
    let sets: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    match vehicle::load(path, &sets) {
        Ok(VehicleSpec::Benchmark(b)) => b,
        Ok(VehicleSpec::Motorcycle(_)) => panic!("{}: not a benchmark file", path.display()),
        Err(e) => panic!("{}: {e}", path.display()),
    }
}

fn model(spec: &BenchmarkSpec) -> CanonicalModel {
    CanonicalModel::from_spec(spec).expect("canonical model")
}

/// (speed, the four reference eigenvalues) per row of the CSV.
fn reference_eigenvalues() -> Vec<(f64, [Complex<f64>; 4])> {
    let path = reference_dir().join("whipple_benchmark_eigs.csv");
    let mut reader = csv::Reader::from_path(&path).expect("reference CSV");
    let header: Vec<String> = reader
        .headers()
        .expect("header")
        .iter()
        .map(str::to_owned)
        .collect();
    assert_eq!(
        header,
        ["speed", "re1", "im1", "re2", "im2", "re3", "im3", "re4", "im4"]
    );
    reader
        .records()
        .map(|r| {
            let r = r.expect("CSV row");
            let x: Vec<f64> = r.iter().map(|s| s.parse().expect("number")).collect();
            let eig = [0, 1, 2, 3].map(|k| Complex::new(x[1 + 2 * k], x[2 + 2 * k]));
            (x[0], eig)
        })
        .collect()
}

/// The pairing of `computed` with `reference` that minimizes the largest relative error
/// |Δλ| / max(1, |λ|) (all 24 permutations of four), and that error.
fn matched_error(computed: &[Complex<f64>; 4], reference: &[Complex<f64>; 4]) -> f64 {
    let mut best = f64::INFINITY;
    let mut perm = [0, 1, 2, 3];
    permutations(&mut perm, 0, &mut |p| {
        let e = (0..4)
            .map(|k| (computed[p[k]] - reference[k]).norm() / reference[k].norm().max(1.0))
            .fold(0.0, f64::max);
        best = best.min(e);
    });
    best
}

fn permutations(p: &mut [usize; 4], k: usize, f: &mut impl FnMut(&[usize; 4])) {
    if k == p.len() {
        f(p);
        return;
    }
    for i in k..p.len() {
        p.swap(k, i);
        permutations(p, k + 1, f);
        p.swap(k, i);
    }
}

fn check_against_reference(spec: &BenchmarkSpec, what: &str) -> f64 {
    let c = model(spec);
    let rows = reference_eigenvalues();
    assert_eq!(rows.len(), 21, "v = 0, 0.5, …, 10 m/s");
    let mut worst: f64 = 0.0;
    for (v, reference) in &rows {
        let computed = c.eigenvalues(*v).expect("eigenvalues");
        let e = matched_error(&computed, reference);
        assert!(
            e <= 1e-8,
            "{what}, v = {v} m/s: computed {computed:?}, reference {reference:?}, error {e:e}"
        );
        // Sorted by real part as the CSV is, the order agrees too (up to a conjugate pair).
        for (x, r) in computed.iter().zip(reference) {
            assert!(
                (x.re - r.re).abs() <= 1e-8 * r.norm().max(1.0),
                "{what}, v = {v}"
            );
            assert!((x.im.abs() - r.im.abs()).abs() <= 1e-8 * r.norm().max(1.0));
        }
        worst = worst.max(e);
    }
    println!(
        "{what}: max |Δλ|/max(1, |λ|) over {} speeds = {worst:e}",
        rows.len()
    );
    worst
}

#[test]
fn eigenvalues_match_the_reference_at_every_speed() {
    let from_vehicle = load_benchmark(&root().join("vehicles/whipple-benchmark.toml"), &[]);
    let from_reference = load_benchmark(&reference_dir().join("benchmark_parameters.toml"), &[]);
    assert_eq!(from_vehicle, from_reference);
    let e1 = check_against_reference(&from_vehicle, "vehicles/whipple-benchmark.toml");
    let e2 = check_against_reference(&from_reference, "benchmark_parameters.toml");
    assert!(e1.max(e2) <= 1e-8);
}

/// The real part of the weave pair: the complex pair of eigenvalues (for speeds above the
/// 0.684 m/s where the two real roots merge into it, and below the 10 m/s of the sweep).
fn weave_real(c: &CanonicalModel, v: f64) -> f64 {
    let e = c.eigenvalues(v).expect("eigenvalues");
    let pair: Vec<&Complex<f64>> = e.iter().filter(|x| x.im.abs() > 1e-9).collect();
    assert_eq!(
        pair.len(),
        2,
        "v = {v}: one complex pair expected, got {e:?}"
    );
    pair[0].re
}

/// The capsize root: the real eigenvalue of largest real part (above the weave speed the
/// real eigenvalues are capsize and castor; castor is far left).
fn capsize_real(c: &CanonicalModel, v: f64) -> f64 {
    let e = c.eigenvalues(v).expect("eigenvalues");
    e.iter()
        .filter(|x| x.im.abs() <= 1e-9)
        .map(|x| x.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The zero of `f` in [lo, hi], bracketed by a scan of `steps` intervals (exactly one sign
/// change expected) and refined by bisection to machine precision.
fn zero_crossing(f: impl Fn(f64) -> f64, lo: f64, hi: f64, steps: usize) -> f64 {
    let grid: Vec<f64> = (0..=steps)
        .map(|k| lo + (hi - lo) * k as f64 / steps as f64)
        .collect();
    let values: Vec<f64> = grid.iter().map(|&v| f(v)).collect();
    let brackets: Vec<usize> = (0..steps)
        .filter(|&k| values[k].signum() != values[k + 1].signum())
        .collect();
    assert_eq!(brackets.len(), 1, "one sign change in [{lo}, {hi}]");
    let k = brackets[0];
    let (mut a, mut b, fa) = (grid[k], grid[k + 1], values[k]);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        if f(m).signum() == fa.signum() {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[test]
fn weave_and_capsize_speeds() {
    let spec = load_benchmark(&root().join("vehicles/whipple-benchmark.toml"), &[]);
    let c = model(&spec);
    let weave = zero_crossing(|v| weave_real(&c, v), 1.0, 10.0, 90);
    let capsize = zero_crossing(|v| capsize_real(&c, v), 4.5, 10.0, 55);
    println!(
        "weave speed {weave:.14} m/s (reference {WEAVE_SPEED}, Δ = {:e}); capsize speed \
         {capsize:.14} m/s (reference {CAPSIZE_SPEED}, Δ = {:e})",
        weave - WEAVE_SPEED,
        capsize - CAPSIZE_SPEED
    );
    assert!((weave - WEAVE_SPEED).abs() <= 1e-8, "weave speed {weave}");
    assert!(
        (capsize - CAPSIZE_SPEED).abs() <= 1e-8,
        "capsize speed {capsize}"
    );
    // The weave pair goes from unstable to stable, the capsize root from stable to unstable.
    assert!(weave_real(&c, weave - 0.01) > 0.0 && weave_real(&c, weave + 0.01) < 0.0);
    assert!(capsize_real(&c, capsize - 0.01) < 0.0 && capsize_real(&c, capsize + 0.01) > 0.0);
}

// ------------------------------------------------------------------ a second bicycle

/// The benchmark with a heavier, taller rider, a longer wheelbase, less trail, a steeper head
/// and other wheels, through `--set` overrides (so the file checks run on them).
fn other_bicycle() -> BenchmarkSpec {
    load_benchmark(
        &root().join("vehicles/whipple-benchmark.toml"),
        &OTHER_BICYCLE,
    )
}

#[test]
fn a_second_bicycle_has_a_positive_definite_m_and_symmetric_k0() {
    let base = load_benchmark(&root().join("vehicles/whipple-benchmark.toml"), &[]);
    let p = other_bicycle();
    assert_ne!(p, base);
    let c = model(&p);
    assert_eq!(c.m, c.m.transpose(), "M symmetric");
    assert_eq!(c.k0, c.k0.transpose(), "K0 symmetric");
    assert!(
        c.m[(0, 0)] > 0.0 && c.m.determinant() > 0.0,
        "M positive definite"
    );
    assert!(c.m.cholesky().is_some());
    // The structure of the equations: no roll term in K2 and C1 (the bicycle's yaw and
    // sideways motion follow from steer alone), and the rear-frame x–z terms only in M, C1.
    assert_eq!(c.k2.column(0).norm(), 0.0);
    assert_eq!(c.c1[(0, 0)], 0.0);
    assert!(c.k2[(0, 1)] > 0.0 && c.k2[(1, 1)] > 0.0);
}

/// Total mass, centre of mass and the roll inertia about the ground line x, computed a second
/// way: from wobble's ISO form of the same bicycle (z up, [`vehicle::benchmark_to_iso`]), body
/// by body with the parallel-axis theorem. They must agree with the paper-axes Appendix A
/// quantities: this exercises the sign conversion too.
#[test]
fn mass_properties_agree_with_the_iso_form() {
    for p in [
        load_benchmark(&root().join("vehicles/whipple-benchmark.toml"), &[]),
        other_bicycle(),
    ] {
        let t = CanonicalTerms::from_spec(&p);
        let iso = vehicle::benchmark_to_iso(&p);
        let wheels = [(&iso.rear_wheel, 0.0), (&iso.front_wheel, iso.wheelbase)];
        let mut mass = 0.0;
        let mut moment_x = 0.0;
        let mut moment_z = 0.0;
        let mut roll_inertia = 0.0;
        let mut xz_product = 0.0;
        for (wh, x) in wheels {
            mass += wh.mass;
            moment_x += wh.mass * x;
            moment_z += wh.mass * wh.radius;
            roll_inertia += wh.inertia_diametral + wh.mass * wh.radius * wh.radius;
            // ISO product-of-inertia tensor entry about the rear contact: −m x z.
            xz_product += -wh.mass * x * wh.radius;
        }
        for b in [&iso.rear_body, &iso.front_frame] {
            let [x, y, z] = b.cg;
            assert_eq!(y, 0.0);
            mass += b.mass;
            moment_x += b.mass * x;
            moment_z += b.mass * z;
            roll_inertia += b.inertia[0][0] + b.mass * z * z;
            xz_product += b.inertia[0][2] - b.mass * x * z;
        }
        let close = |a: f64, b: f64, what: &str| {
            assert!(
                (a - b).abs() <= 1e-12 * b.abs().max(1.0),
                "{what}: {a} vs {b}"
            );
        };
        close(mass, t.m_t, "total mass");
        close(moment_x / mass, t.x_t, "x_T");
        close(
            moment_z / mass,
            -t.z_t,
            "height of the centre of mass (z_T is down)",
        );
        close(roll_inertia, t.i_txx, "I_Txx");
        // The half turn about x flips the xz product of inertia.
        close(xz_product, -t.i_txz, "I_Txz");
        // M φφ is the roll inertia about the ground line; K0 φφ = m_T z_T is minus the
        // gravitational overturning moment per unit roll / g.
        let c = model(&p);
        close(c.m[(0, 0)], roll_inertia, "M φφ");
        close(c.k0[(0, 0)], -moment_z, "K0 φφ");
    }
}

/// At v = 0 the system is M q̈ + g K0 q = 0: the eigenvalues are ±√μ for the two roots μ of
/// det(μ M + g K0) = 0, a quadratic computed here directly from the 2×2 entries. Checked
/// against the 4×4 state matrix's eigenvalues, for the benchmark and the second bicycle.
#[test]
fn static_eigenvalues_from_the_generalized_2x2_problem() {
    for (what, p) in [
        (
            "benchmark",
            load_benchmark(&root().join("vehicles/whipple-benchmark.toml"), &[]),
        ),
        ("second bicycle", other_bicycle()),
    ] {
        let c = model(&p);
        let k: Matrix2<f64> = c.k0 * p.g;
        let m = c.m;
        // det(μ M + K) = det M μ² + (m11 k22 + m22 k11 − m12 k21 − m21 k12) μ + det K.
        let a = m.determinant();
        let b = m[(0, 0)] * k[(1, 1)] + m[(1, 1)] * k[(0, 0)]
            - m[(0, 1)] * k[(1, 0)]
            - m[(1, 0)] * k[(0, 1)];
        let det_k = k[(0, 0)] * k[(1, 1)] - k[(0, 1)] * k[(1, 0)];
        let disc = b * b - 4.0 * a * det_k;
        assert!(disc > 0.0, "{what}: symmetric definite pencil, real roots");
        // λ² = μ with det(μ M + K) = a μ² + b μ + det K = 0.
        let mu1 = (-b - disc.sqrt()) / (2.0 * a);
        let mu2 = (-b + disc.sqrt()) / (2.0 * a);
        // An upright bicycle at rest falls: g K0 is negative definite (det > 0, trace < 0),
        // so both μ = λ² are positive: λ = ±√μ, real, one of each pair unstable.
        assert!(
            det_k > 0.0 && k.trace() < 0.0,
            "{what}: g K0 negative definite"
        );
        assert!(mu1 > 0.0 && mu2 > 0.0);
        let mut expected = [-mu1.sqrt(), -mu2.sqrt(), mu2.sqrt(), mu1.sqrt()];
        expected.sort_by(f64::total_cmp);
        let computed = c.eigenvalues(0.0).expect("eigenvalues");
        for (x, e) in computed.iter().zip(expected) {
            assert!(x.im == 0.0, "{what}: real root expected, got {x}");
            assert!(
                (x.re - e).abs() <= 1e-12 * e.abs().max(1.0),
                "{what}: {computed:?} vs {expected:?}"
            );
        }
        // The product of the eigenvalues is det A = det(M⁻¹ g K0).
        let product: Complex<f64> = computed.iter().product();
        let det_a = det_k / a;
        assert!((product.re - det_a).abs() <= 1e-10 * det_a.abs());
    }
}

/// det A(v) = det(g K0 + v² K2) / det M and trace A(v) = −v tr(M⁻¹ C1) at every speed, for the
/// second bicycle: the eigenvalues of the 4×4 against the 2×2 blocks.
#[test]
fn eigenvalue_invariants_of_the_second_bicycle() {
    let c = model(&other_bicycle());
    for k in 0..=40 {
        let v = 0.25 * k as f64;
        let e = c.eigenvalues(v).expect("eigenvalues");
        let product: Complex<f64> = e.iter().product();
        let sum: Complex<f64> = e.iter().sum();
        let det_a = c.stiffness(v).determinant() / c.m.determinant();
        let trace_a = -(c.mass_inverse() * c.damping(v)).trace();
        assert!(
            (product.re - det_a).abs() <= 1e-10 * det_a.abs().max(1.0) && product.im.abs() < 1e-9,
            "v = {v}: Πλ = {product} vs det A = {det_a}"
        );
        assert!(
            (sum.re - trace_a).abs() <= 1e-10 * trace_a.abs().max(1.0) && sum.im.abs() < 1e-9,
            "v = {v}: Σλ = {sum} vs tr A = {trace_a}"
        );
        // Each eigenvalue makes the quadratic eigenproblem det(M λ² + v C1 λ + K) singular.
        for l in e {
            let to_c = |a: Matrix2<f64>| a.map(|x| Complex::new(x, 0.0));
            let q = to_c(c.m) * (l * l) + to_c(c.damping(v)) * l + to_c(c.stiffness(v));
            let scale =
                c.m.norm() * l.norm_sqr() + c.damping(v).norm() * l.norm() + c.stiffness(v).norm();
            assert!(
                q.determinant().norm() <= 1e-10 * scale * scale,
                "v = {v}, λ = {l}: det = {}",
                q.determinant()
            );
        }
    }
}
