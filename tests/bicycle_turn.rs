//! Steady turns of the benchmark bicycle at small lean: the nonlinear knife-edge multibody model
//! (`wobble::model::knife_edge`), solved by Newton for steer angle and steer torque at a given
//! roll, against the closed-form linear model of Meijaard et al. (2007): the steer torque per
//! roll is −det K(v) / K_φδ (K = g K0 + v² K2), so it changes sign at the capsize speed, where
//! det K(v) = 0 (a zero eigenvalue).

use std::path::Path;

use wobble::analysis::newton::{solve, NewtonOptions};
use wobble::model::benchmark::CanonicalModel;
use wobble::model::knife_edge::{state, KnifeEdgeBicycle, KnifeEdgeWorkspace};
use wobble::vehicle::{self, VehicleSpec};

fn benchmark() -> wobble::vehicle::BenchmarkSpec {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("vehicles/whipple-benchmark.toml");
    match vehicle::load(&path, &[]).unwrap() {
        VehicleSpec::Benchmark(b) => b,
        _ => unreachable!(),
    }
}

/// Steer torque per roll (N m/rad, ISO signs) of the knife-edge bicycle's steady turn at
/// roll `phi` and speed `v`: φ, δ constant, roll and steer rates zero, wheel rate v / r_R; the
/// roll and steer accelerations zero.
fn nonlinear_torque_per_roll(bike: &KnifeEdgeBicycle, rear_radius: f64, v: f64, phi: f64) -> f64 {
    let mut ws = KnifeEdgeWorkspace::new(bike);
    let residual = |p: &[f64]| {
        let mut x = [0.0; state::N];
        x[state::ROLL] = phi;
        x[state::STEER] = p[0];
        x[state::WHEEL_RATE] = v / rear_radius;
        let xdot = bike.f_min(&mut ws, &x, p[1], 0.0)?;
        Ok::<_, wobble::model::knife_edge::KnifeEdgeError>(vec![
            xdot[state::ROLL_RATE],
            xdot[state::STEER_RATE],
        ])
    };
    let opts = NewtonOptions {
        tolerance: 1e-13,
        ..NewtonOptions::default()
    };
    let (p, _) = solve(residual, &[0.0, 0.0], &[0.01, 1.0], &opts).expect("a steady turn");
    p[1] / phi
}

/// T/φ at φ → 0 from leans of 0.5 and 1 mrad by Richardson's extrapolation.
fn extrapolated(bike: &KnifeEdgeBicycle, rear_radius: f64, v: f64) -> f64 {
    (4.0 * nonlinear_torque_per_roll(bike, rear_radius, v, 0.5e-3)
        - nonlinear_torque_per_roll(bike, rear_radius, v, 1e-3))
        / 3.0
}

/// −det K / K_φδ in the paper's signs, turned into ISO (steer and torque change sign).
fn linear_torque_per_roll(c: &CanonicalModel, v: f64) -> f64 {
    let k = c.stiffness(v);
    let paper = -k.determinant() / k[(0, 1)];
    -paper
}

#[test]
fn torque_per_roll_matches_the_linear_model_and_changes_sign_at_capsize() {
    let spec = benchmark();
    let bike = KnifeEdgeBicycle::from_spec(&spec).unwrap();
    let canonical = CanonicalModel::from_spec(&spec).unwrap();
    let r_r = spec.rR;
    println!("speed  T/phi steady turn   T/phi linear  (N m/rad)");
    for v in [1.0, 3.0, 5.0, 6.0, 7.0, 10.0] {
        // T/φ = a + c φ² (large at low speed, where the steer angle is many times the roll):
        // two leans and Richardson's extrapolation give a
        let nonlinear = extrapolated(&bike, r_r, v);
        let linear = linear_torque_per_roll(&canonical, v);
        println!("{v:5.1} {nonlinear:16.8} {linear:14.8}");
        assert!(
            (nonlinear - linear).abs() < 1e-6 * linear.abs().max(1.0),
            "{v}: {nonlinear} vs {linear}"
        );
    }
    // the sign change of the steady turn's torque per roll, by bisection
    let (mut lo, mut hi) = (5.0, 7.0);
    let f = |v: f64| extrapolated(&bike, r_r, v);
    let f_lo = f(lo);
    assert!(
        (f_lo > 0.0) != (f(hi) > 0.0),
        "a sign change between 5 and 7 m/s"
    );
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) > 0.0) == (f_lo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let zero = 0.5 * (lo + hi);
    println!("torque per roll changes sign at {zero:.9} m/s (capsize speed 6.02426201538837)");
    assert!((zero - 6.02426201538837).abs() < 1e-6, "{zero}");
}
