//! Tyre–road contact (`wobble::tyre::contact`): geometry of the toroidal tyre, slips from
//! contact-point velocities, radial force, relaxation and the wrench. Expected values are worked
//! out by hand in each test (or come from physics: the sign of a force that must oppose a
//! slip), not read back from the code.

use std::path::{Path, PathBuf};

use nalgebra::Vector3;
use wobble::tyre::contact::{
    self, radial_force, ContactError, ContactOptions, RelaxationLengths, RelaxationState,
    SlipOptions, Slips, Torus, WheelState, Wrench,
};
use wobble::tyre::{EvalOptions, MountedSide, Tyre, TyreOutput};

const R0: f64 = 0.305;
const RC: f64 = 0.09;

fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
    Vector3::new(x, y, z)
}

fn close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got:.15}, want {want:.15} (tolerance {tol:e})"
    );
}

fn close_v(got: &Vector3<f64>, want: &Vector3<f64>, tol: f64, what: &str) {
    assert!(
        (got - want).amax() <= tol,
        "{what}: got {got:?}, want {want:?} (tolerance {tol:e})"
    );
}

fn torus() -> Torus {
    Torus::new(R0, RC).expect("valid torus")
}

fn disc() -> Torus {
    Torus::disc(R0).expect("valid disc")
}

fn seed() -> Tyre {
    let path: PathBuf = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tyres")
        .join("seed003-180-55R17.tir");
    Tyre::read(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// Rotation about the vertical by `psi`.
fn yaw(psi: f64, a: &Vector3<f64>) -> Vector3<f64> {
    let (s, c) = psi.sin_cos();
    v(c * a.x - s * a.y, s * a.x + c * a.y, a.z)
}

/// Spin axis of a wheel with heading `psi` and camber `gamma` (top leaning to the wheel's
/// right for γ > 0): Rz(ψ)·Rx(γ)·(0, 1, 0).
fn axle(gamma: f64, psi: f64) -> Vector3<f64> {
    yaw(psi, &v(0.0, gamma.cos(), gamma.sin()))
}

/// Upward in-plane direction of the same wheel: Rz(ψ)·Rx(γ)·(0, 0, 1).
fn up(gamma: f64, psi: f64) -> Vector3<f64> {
    yaw(psi, &v(0.0, -gamma.sin(), gamma.cos()))
}

fn slip_opts() -> SlipOptions {
    SlipOptions {
        v_floor: 0.01,
        vxlow: 1.0,
    }
}

fn slips_of(
    t: &Torus,
    p: Vector3<f64>,
    ax: Vector3<f64>,
    vel: Vector3<f64>,
    omega: Vector3<f64>,
    re: f64,
) -> Slips {
    t.contact(&p, &ax)
        .expect("geometry")
        .kinematics(&vel, &omega)
        .expect("kinematics")
        .slips(re, &slip_opts())
}

fn mf(t: &Tyre, s: &Slips, fz: f64) -> TyreOutput {
    t.evaluate(&s.input(fz, None), &EvalOptions::default())
}

#[test]
fn upright_wheel_touches_straight_below() {
    let h = 0.29;
    let g = torus().contact(&v(1.0, 2.0, h), &v(0.0, 1.0, 0.0)).unwrap();
    close_v(
        &g.p_contact_ground,
        &v(1.0, 2.0, 0.0),
        1e-15,
        "contact point",
    );
    close(g.penetration, R0 - h, 1e-15, "penetration");
    close(g.loaded_radius, h, 1e-15, "loaded radius");
    close(g.gamma, 0.0, 0.0, "camber");
    close_v(&g.x_contact(), &v(1.0, 0.0, 0.0), 1e-15, "x");
    close_v(&g.y_contact(), &v(0.0, 1.0, 0.0), 1e-15, "y");
    close_v(&g.z_contact(), &v(0.0, 0.0, 1.0), 0.0, "z");
    assert!(g.in_contact());
    // An axle of any length is the same axle.
    let g2 = torus().contact(&v(1.0, 2.0, h), &v(0.0, 7.0, 0.0)).unwrap();
    close(
        g2.penetration,
        R0 - h,
        1e-15,
        "penetration, unnormalised axle",
    );
}

#[test]
fn wheel_in_the_air_has_no_contact_and_no_force() {
    let g = torus()
        .contact(&v(0.0, 0.0, 0.4), &v(0.0, 1.0, 0.0))
        .unwrap();
    close(g.penetration, R0 - 0.4, 1e-15, "minus the clearance");
    assert!(!g.in_contact());
    // Moving down fast: the damper must not create a force before the tyre touches.
    assert_eq!(radial_force(g.penetration, 5.0, 1.2e5, 50.0), 0.0);
}

#[test]
fn cambered_torus_contact_moves_across_the_crown() {
    let gamma = 30f64.to_radians();
    let (s, c) = (0.5, 0.866_025_403_784_438_6);
    // Where the disc just touches (h = R0 cos 30°), its contact point is its lowest point,
    // R0 down the wheel plane: y = R0 sin 30° = 0.1525. The torus's crown centre is (R0 − rc)
    // down the wheel plane, y = (R0 − rc) sin 30° = 0.1075: rc·sin γ = 0.045 to the lean side.
    let h_touch = R0 * c;
    let p = v(0.0, 0.0, h_touch);
    let g = torus().contact(&p, &axle(gamma, 0.0)).unwrap();
    let d = disc().contact(&p, &axle(gamma, 0.0)).unwrap();
    close(g.gamma, gamma, 1e-15, "camber");
    close(d.penetration, 0.0, 1e-15, "disc just touching");
    close_v(
        &d.p_contact_ground,
        &v(0.0, R0 * s, 0.0),
        1e-15,
        "disc contact",
    );
    close_v(
        &g.p_contact_ground,
        &v(0.0, (R0 - RC) * s, 0.0),
        1e-15,
        "torus contact",
    );
    close(
        g.p_contact_ground.y - d.p_contact_ground.y,
        -RC * s,
        1e-15,
        "shift rc·sin γ towards the lean side (−y)",
    );
    // ρ = (R0 − rc)·cos γ + rc − h = rc·(1 − cos 30°) here.
    close(
        g.penetration,
        RC * (1.0 - c),
        1e-15,
        "torus penetration, touching disc",
    );
    // Lower, h = 0.26: the torus contact stays below the crown centre and ρ grows by 0.0061;
    // ρ = 0.215·cos 30° + 0.09 − 0.26.
    let p = v(0.0, 0.0, 0.26);
    let g = torus().contact(&p, &axle(gamma, 0.0)).unwrap();
    close_v(
        &g.p_contact_ground,
        &v(0.0, 0.1075, 0.0),
        1e-15,
        "torus contact",
    );
    close(
        g.penetration,
        0.016_195_461_813_654_277,
        1e-15,
        "torus penetration",
    );
    close(
        g.loaded_radius,
        R0 - 0.016_195_461_813_654_277,
        1e-15,
        "loaded radius",
    );
    // The top of the wheel is at −y: that is γ > 0 in ISO-W.
    let top = p + R0 * up(gamma, 0.0);
    assert!(top.y < 0.0);
}

#[test]
fn knife_edge_contact_stays_in_the_wheel_plane() {
    let gamma = 30f64.to_radians();
    let p = v(0.4, -1.0, 0.26);
    let ax = axle(gamma, 0.2);
    let g = disc().contact(&p, &ax).unwrap();
    close(
        (g.p_contact_ground - p).dot(&ax),
        0.0,
        1e-15,
        "contact point off the wheel plane",
    );
    close(g.p_contact_ground.z, 0.0, 0.0, "on the road");
    close(g.penetration, R0 * gamma.cos() - 0.26, 1e-15, "penetration");
    // By hand: P = p_wc − (h/cos γ)·ẑw, the wheel plane's point on the road.
    let want = p - (0.26 / gamma.cos()) * up(gamma, 0.2);
    close_v(&g.p_contact_ground, &want, 1e-15, "contact point");
    close(
        g.axle_to_contact,
        0.26 / gamma.cos(),
        1e-15,
        "rolling radius",
    );
    // A torus pressed beyond its crown radius (ρ > rc) switches to the same rule.
    // (rc = 5 mm, h = 0.25: ρ = 0.3·cos 30° + 0.005 − 0.25 = 0.0148.)
    let p2 = v(0.4, -1.0, 0.25);
    let deep = Torus::new(R0, 0.005).unwrap().contact(&p2, &ax).unwrap();
    assert!(deep.penetration > 0.005);
    let want2 = p2 - (0.25 / gamma.cos()) * up(gamma, 0.2);
    close_v(&deep.p_contact_ground, &want2, 1e-15, "torus with ρ > rc");
}

#[test]
fn knife_edge_rolling_without_slip_has_zero_slips() {
    // Disc in contact (ρ > 0), yawing, rolling over, spinning, with the material point at P at
    // rest: κ = α = 0 with Re = h/cos γ.
    let (gamma, psi) = (0.4_f64, -0.6_f64);
    let h = 0.27; // R0 cos γ = 0.2809: ρ = 0.0109
    let p_wc = v(0.0, 0.0, h);
    let ax = axle(gamma, psi);
    let x = v(psi.cos(), psi.sin(), 0.0);
    let r = -(h / gamma.cos()) * up(gamma, psi);
    let omega = 0.3 * v(0.0, 0.0, 1.0) + 0.9 * x + 35.0 * ax;
    let v_wc = -omega.cross(&r);
    let g = disc().contact(&p_wc, &ax).unwrap();
    close_v(&g.r_wc_contact_ground, &r, 1e-15, "P − p_wc");
    let s = g
        .kinematics(&v_wc, &omega)
        .unwrap()
        .slips(h / gamma.cos(), &slip_opts());
    close(s.kappa, 0.0, 1e-13, "κ");
    close(s.alpha, 0.0, 1e-13, "α");
}

#[test]
fn yawing_the_wheel_rotates_the_frame_only() {
    let gamma = 30f64.to_radians();
    let psi = 0.7;
    let p = v(0.3, -0.2, 0.26);
    let g = torus().contact(&p, &axle(gamma, 0.0)).unwrap();
    let r = torus().contact(&yaw(psi, &p), &axle(gamma, psi)).unwrap();
    close(r.gamma, g.gamma, 1e-15, "camber");
    close(r.penetration, g.penetration, 1e-15, "penetration");
    close_v(&r.x_contact(), &v(psi.cos(), psi.sin(), 0.0), 1e-15, "x");
    close_v(&r.y_contact(), &v(-psi.sin(), psi.cos(), 0.0), 1e-15, "y");
    close_v(
        &r.p_contact_ground,
        &yaw(psi, &g.p_contact_ground),
        1e-15,
        "contact point",
    );
}

#[test]
fn pure_rolling_has_no_slip() {
    let re = 0.3;
    let s = slips_of(
        &torus(),
        v(0.0, 0.0, 0.29),
        v(0.0, 1.0, 0.0),
        v(10.0, 0.0, 0.0),
        v(0.0, 10.0 / re, 0.0),
        re,
    );
    close(s.kappa, 0.0, 1e-15, "κ");
    close(s.alpha, 0.0, 0.0, "α");
    close(s.phit, 0.0, 0.0, "φt");
    close(s.vx, 10.0, 1e-15, "Vx");
    // Cambered and heading 0.5 rad, rolling straight: ω = Ω·ŷw.
    let gamma = 0.6;
    let psi = 0.5;
    let ax = axle(gamma, psi);
    let s = slips_of(
        &torus(),
        v(2.0, 3.0, 0.25),
        ax,
        yaw(psi, &v(10.0, 0.0, 0.0)),
        (10.0 / re) * ax,
        re,
    );
    close(s.kappa, 0.0, 1e-14, "κ cambered");
    close(s.alpha, 0.0, 1e-14, "α cambered");
    close(s.phit, 0.0, 1e-14, "φt cambered");
    close(s.gamma, gamma, 1e-15, "γ cambered");
}

#[test]
fn side_velocity_gives_iso_slip_angle_and_an_opposing_force() {
    let tyre = seed();
    let re = 0.3;
    for psi in [0.0, 0.7] {
        for vy in [0.5, -0.5] {
            let s = slips_of(
                &torus(),
                yaw(psi, &v(0.0, 0.0, 0.29)),
                axle(0.0, psi),
                yaw(psi, &v(10.0, vy, 0.0)),
                yaw(psi, &v(0.0, 10.0 / re, 0.0)),
                re,
            );
            // ISO-W: tan α = Vsy/|Vx|, positive when the contact point slides left.
            close(s.alpha.tan(), vy / 10.0, 1e-15, "tan α");
            let out = mf(&tyre, &s, 1475.0);
            assert!(
                out.fy * vy < 0.0 && out.fy.abs() > 100.0,
                "Fy = {} must oppose the side velocity {vy}",
                out.fy
            );
        }
    }
}

#[test]
fn braking_gives_negative_slip_and_force() {
    let tyre = seed();
    let re = 0.3;
    // Ω·Re = 9 m/s at Vx = 10 m/s: Vsx = 1 m/s, κ = −0.1.
    let s = slips_of(
        &torus(),
        v(0.0, 0.0, 0.29),
        v(0.0, 1.0, 0.0),
        v(10.0, 0.0, 0.0),
        v(0.0, 9.0 / re, 0.0),
        re,
    );
    close(s.kappa, -0.1, 1e-14, "κ");
    close(s.vsx, 1.0, 1e-14, "Vsx");
    let out = mf(&tyre, &s, 1475.0);
    assert!(
        out.fx < -500.0,
        "braking force {} must point backwards",
        out.fx
    );
    // Driving: κ > 0, Fx > 0.
    let s = slips_of(
        &torus(),
        v(0.0, 0.0, 0.29),
        v(0.0, 1.0, 0.0),
        v(10.0, 0.0, 0.0),
        v(0.0, 11.0 / re, 0.0),
        re,
    );
    close(s.kappa, 0.1, 1e-14, "κ driving");
    assert!(mf(&tyre, &s, 1475.0).fx > 500.0);
}

#[test]
fn roll_rate_moves_the_contact_point_sideways() {
    // Upright wheel at h = 0.29 rolling at 10 m/s with roll rate γ̇ = ω_x = 1 rad/s: the top
    // moves to −y, the contact point to +y at h·γ̇ = 0.29 m/s; the wheel centre not at all.
    let re = 0.3;
    let g = torus()
        .contact(&v(0.0, 0.0, 0.29), &v(0.0, 1.0, 0.0))
        .unwrap();
    let k = g
        .kinematics(&v(10.0, 0.0, 0.0), &v(1.0, 10.0 / re, 0.0))
        .unwrap();
    close(k.camber_rate, 1.0, 1e-15, "γ̇");
    close(k.vy, 0.29, 1e-15, "Vy of the contact point");
    close(k.vy_wc, 0.0, 0.0, "Vy of the wheel centre");
    close(k.slips(re, &slip_opts()).alpha.tan(), 0.029, 1e-15, "tan α");
    // Cambered torus: ρ = (R0 − rc) cos γ + rc − h changes at −(R0 − rc) sin γ·γ̇.
    let gamma = 0.5;
    let g = torus()
        .contact(&v(0.0, 0.0, 0.25), &axle(gamma, 0.0))
        .unwrap();
    let omega = v(1.0, 0.0, 0.0) + 20.0 * axle(gamma, 0.0);
    let k = g.kinematics(&v(10.0, 0.0, 0.0), &omega).unwrap();
    close(
        k.penetration_rate,
        -(R0 - RC) * gamma.sin(),
        1e-14,
        "ρ̇ from camber rate",
    );
    // Descending at 0.5 m/s: ρ̇ = +0.5.
    let g = torus()
        .contact(&v(0.0, 0.0, 0.29), &v(0.0, 1.0, 0.0))
        .unwrap();
    let k = g
        .kinematics(&v(10.0, 0.0, -0.5), &v(0.0, 30.0, 0.0))
        .unwrap();
    close(k.penetration_rate, 0.5, 1e-15, "ρ̇ descending");
}

#[test]
fn torus_rolling_without_slip_has_zero_slips() {
    // A cambered torus that yaws, rolls over its crown and spins, with the material point at
    // the contact point at rest (the no-slip constraint of a knife-edge/Whipple wheel, on a
    // crown): κ = α = 0 when Re is P's distance from the axle, and ρ stays constant.
    let (gamma, psi) = (0.5_f64, 0.3_f64);
    let (psi_dot, gamma_dot, spin) = (0.4, -0.7, 30.0);
    let rho = 0.01;
    let (s, c) = gamma.sin_cos();
    let h = (R0 - RC) * c + RC - rho;
    let p_wc = v(1.0, 2.0, h);
    let x = v(psi.cos(), psi.sin(), 0.0);
    let ax = axle(gamma, psi);
    let zw = up(gamma, psi);
    // P = p_wc − (R0 − rc)·ẑw − (rc − ρ)·n.
    let r = -(R0 - RC) * zw - (RC - rho) * v(0.0, 0.0, 1.0);
    let omega = psi_dot * v(0.0, 0.0, 1.0) + gamma_dot * x + spin * ax;
    let v_wc = -omega.cross(&r);
    let re = (R0 - RC) + (RC - rho) * c;
    let g = torus().contact(&p_wc, &ax).unwrap();
    close_v(&g.r_wc_contact_ground, &r, 1e-15, "P − p_wc");
    close(g.axle_to_contact, re, 1e-15, "axle to contact");
    let k = g.kinematics(&v_wc, &omega).unwrap();
    close(k.yaw_rate, psi_dot, 1e-13, "ψ̇");
    close(k.camber_rate, gamma_dot, 1e-13, "γ̇");
    close(k.spin_rate, spin, 1e-12, "ω_s");
    close(k.omega_axle, spin + psi_dot * s, 1e-12, "Ω");
    close(k.penetration_rate, 0.0, 1e-13, "ρ̇");
    let sl = k.slips(re, &slip_opts());
    close(sl.kappa, 0.0, 1e-13, "κ");
    close(sl.alpha, 0.0, 1e-13, "α");
    // The MF's spin: φt·V'c + ω_s·sin γ is the road-normal component of ω.
    let vc = sl.vx.hypot(sl.vsy);
    close(
        sl.phit * vc + sl.omega * s,
        omega.z,
        1e-12,
        "total spin about the road normal",
    );
}

#[test]
fn steady_turn_turn_slip_is_the_path_curvature() {
    // Upright wheel on a left-hand circle of radius 20 m at 10 m/s: ψ̇ = 0.5 rad/s, φt = 1/R.
    let re = 0.3;
    let s = slips_of(
        &torus(),
        v(0.0, 0.0, 0.29),
        v(0.0, 1.0, 0.0),
        v(10.0, 0.0, 0.0),
        v(0.0, 10.0 / re, 0.5),
        re,
    );
    close(s.phit, 0.05, 1e-15, "φt");
    close(s.kappa, 0.0, 1e-15, "κ");
    // Right-hand turn: φt < 0.
    let s = slips_of(
        &torus(),
        v(0.0, 0.0, 0.29),
        v(0.0, 1.0, 0.0),
        v(10.0, 0.0, 0.0),
        v(0.0, 10.0 / re, -0.5),
        re,
    );
    close(s.phit, -0.05, 1e-15, "φt right turn");
}

#[test]
fn camber_thrust_points_to_the_lean_side() {
    // Top of the wheel leaning to −y (right): γ > 0, and the camber thrust of the seed tyre at
    // α = 0 pushes to the right (Fy < 0), docs/tyre-models-motorcycle.md §2.
    let tyre = seed();
    let gamma = 30f64.to_radians();
    let re = 0.3;
    let ax = axle(gamma, 0.0);
    let s = slips_of(
        &torus(),
        v(0.0, 0.0, 0.25),
        ax,
        v(10.0, 0.0, 0.0),
        (10.0 / re) * ax,
        re,
    );
    assert!(s.gamma > 0.0);
    close(s.alpha, 0.0, 1e-15, "α");
    let out = mf(&tyre, &s, 1475.0);
    assert!(out.fy < -300.0, "camber thrust {}", out.fy);
}

#[test]
fn radial_force_is_spring_plus_damper_and_never_pulls() {
    close(radial_force(0.01, -1.0, 1.2e5, 50.0), 1150.0, 1e-9, "Fz");
    close(
        radial_force(0.01, 2.0, 1.2e5, 50.0),
        1300.0,
        1e-9,
        "Fz loading",
    );
    assert_eq!(radial_force(0.01, -30.0, 1.2e5, 50.0), 0.0);
    assert_eq!(radial_force(-0.01, 1.0, 1.2e5, 50.0), 0.0);
    assert_eq!(radial_force(0.0, 1.0, 1.2e5, 50.0), 0.0);
}

#[test]
fn wrench_about_the_wheel_centre_is_r_cross_f_plus_m() {
    let (gamma, psi) = (30f64.to_radians(), 0.4_f64);
    let (s, c) = gamma.sin_cos();
    let (sp, cp) = psi.sin_cos();
    let p_wc = v(1.0, -2.0, 0.26);
    let g = torus().contact(&p_wc, &axle(gamma, psi)).unwrap();
    let (fx, fy, fz) = (300.0, -500.0, 1500.0);
    let (mx, my, mz) = (-20.0, -4.0, 7.0);
    let out = TyreOutput {
        fx,
        fy,
        fz: 1234.0, // a limited MF load must not be used
        mx,
        my,
        mz,
        ..TyreOutput::default()
    };
    let w = Wrench::from_mf(&g, fz, &out);
    // By hand: x = (cos ψ, sin ψ, 0), y = (−sin ψ, cos ψ, 0); ẑw = (sin ψ sin γ, −cos ψ sin γ,
    // cos γ); P − p_wc = −(R0 − rc)·ẑw − (rc − ρ)·n with ρ = (R0 − rc) cos γ + rc − h.
    let rho = (R0 - RC) * c + RC - 0.26;
    let (rx, ry, rz) = (
        -(R0 - RC) * sp * s,
        (R0 - RC) * cp * s,
        -(R0 - RC) * c - (RC - rho),
    );
    let (gx, gy, gz) = (fx * cp - fy * sp, fx * sp + fy * cp, fz);
    let (hx, hy, hz) = (mx * cp - my * sp, mx * sp + my * cp, mz);
    let want_f = v(gx, gy, gz);
    let want_m = v(hx, hy, hz);
    let want_wc = v(
        ry * gz - rz * gy + hx,
        rz * gx - rx * gz + hy,
        rx * gy - ry * gx + hz,
    );
    close_v(&w.force_ground, &want_f, 1e-12, "force");
    close_v(&w.moment_contact_ground, &want_m, 1e-12, "moment about P");
    close_v(
        &w.moment_wc_ground,
        &want_wc,
        1e-12,
        "moment about the wheel centre",
    );
    close_v(
        &w.p_contact_ground,
        &v(p_wc.x + rx, p_wc.y + ry, 0.0),
        1e-15,
        "point of application",
    );
    close_v(&w.moment_about(&p_wc), &want_wc, 1e-12, "moment_about");
}

fn rk4(
    state: RelaxationState,
    slips: &Slips,
    lengths: &RelaxationLengths,
    t_end: f64,
) -> RelaxationState {
    let n = 2000;
    let dt = t_end / n as f64;
    let add = |a: RelaxationState, b: RelaxationState, k: f64| RelaxationState {
        kappa: a.kappa + k * b.kappa,
        tan_alpha: a.tan_alpha + k * b.tan_alpha,
    };
    let mut x = state;
    for _ in 0..n {
        let k1 = x.rates(slips, lengths);
        let k2 = add(x, k1, 0.5 * dt).rates(slips, lengths);
        let k3 = add(x, k2, 0.5 * dt).rates(slips, lengths);
        let k4 = add(x, k3, dt).rates(slips, lengths);
        x = RelaxationState {
            kappa: x.kappa + dt / 6.0 * (k1.kappa + 2.0 * k2.kappa + 2.0 * k3.kappa + k4.kappa),
            tan_alpha: x.tan_alpha
                + dt / 6.0
                    * (k1.tan_alpha + 2.0 * k2.tan_alpha + 2.0 * k3.tan_alpha + k4.tan_alpha),
        };
    }
    x
}

#[test]
fn relaxation_follows_the_slip_with_time_constant_sigma_over_speed() {
    let re = 0.3;
    // κ = −0.1, tan α = 0.05 at |Vx| = 10 m/s.
    let s = slips_of(
        &torus(),
        v(0.0, 0.0, 0.29),
        v(0.0, 1.0, 0.0),
        v(10.0, 0.5, 0.0),
        v(0.0, 9.0 / re, 0.0),
        re,
    );
    let lengths = RelaxationLengths {
        sigma_kappa: 0.1,
        sigma_alpha: 0.2,
    };
    let e = 1.0 - (-1.0_f64).exp();
    let at_tau_kappa = rk4(RelaxationState::ZERO, &s, &lengths, 0.1 / 10.0);
    close(at_tau_kappa.kappa, -0.1 * e, 1e-10, "κ′ after σκ/|Vx|");
    let at_tau_alpha = rk4(RelaxationState::ZERO, &s, &lengths, 0.2 / 10.0);
    close(at_tau_alpha.tan_alpha, 0.05 * e, 1e-10, "a′ after σα/|Vx|");
    let late = rk4(RelaxationState::ZERO, &s, &lengths, 0.4);
    close(late.kappa, -0.1, 1e-9, "κ′ settles on κ");
    close(late.tan_alpha, 0.05, 1e-9, "a′ settles on tan α");
    // At the steady state nothing moves.
    let rates = RelaxationState::steady(&s).rates(&s, &lengths);
    close(rates.kappa, 0.0, 1e-12, "steady dκ′/dt");
    close(rates.tan_alpha, 0.0, 1e-12, "steady da′/dt");
    // Lagged slips replace κ, α; camber and turn slip do not lag.
    let lagged = s.lagged(&at_tau_alpha, &lengths);
    close(lagged.alpha, (0.05 * e).atan(), 1e-10, "α′");
    close(lagged.gamma, s.gamma, 0.0, "γ unlagged");
    // Zero lengths: no lag, no rate.
    let none = RelaxationLengths::NONE;
    let r = RelaxationState::ZERO.rates(&s, &none);
    assert_eq!((r.kappa, r.tan_alpha), (0.0, 0.0));
    let l = s.lagged(&RelaxationState::ZERO, &none);
    close(l.kappa, s.kappa, 0.0, "κ without lag");
    close(l.alpha, s.alpha, 0.0, "α without lag");
}

fn all_finite(c: &contact::TyreContact) -> bool {
    let g = &c.geometry;
    let k = &c.kinematics;
    let s = [&c.slips, &c.used];
    let o = &c.output;
    let mut xs = vec![
        g.gamma,
        g.penetration,
        g.loaded_radius,
        k.vx,
        k.vy,
        k.omega_axle,
        k.spin_rate,
        k.yaw_rate,
        k.camber_rate,
        k.penetration_rate,
        c.fz,
        o.fx,
        o.fy,
        o.mx,
        o.my,
        o.mz,
        o.re,
        c.lengths.sigma_alpha,
        c.lengths.sigma_kappa,
        c.relaxation_rates.kappa,
        c.relaxation_rates.tan_alpha,
    ];
    for sl in s {
        xs.extend([
            sl.vx, sl.vsx, sl.vsy, sl.kappa, sl.alpha, sl.gamma, sl.phit, sl.omega,
        ]);
    }
    xs.extend(c.wrench.force_ground.iter());
    xs.extend(c.wrench.moment_wc_ground.iter());
    xs.extend(c.wrench.moment_contact_ground.iter());
    xs.iter().all(|x| x.is_finite())
}

#[test]
fn nothing_is_nan_at_standstill() {
    let tyre = seed();
    let t = Torus::from_properties(&tyre.props).unwrap();
    let mut opts = ContactOptions::for_tyre(&tyre, MountedSide::Left);
    for turn_slip in [false, true] {
        opts.eval.turn_slip = turn_slip;
        for (vel, omega) in [
            (v(0.0, 0.0, 0.0), v(0.0, 0.0, 0.0)),
            (v(0.0, 0.0, 0.0), v(0.0, 5.0, 0.0)),
            (v(0.0, 0.2, 0.0), v(0.0, 0.0, 0.3)),
            (v(0.0, 0.0, -0.1), v(0.5, 0.0, 0.0)),
        ] {
            for state in [None, Some(RelaxationState::ZERO)] {
                let wheel = WheelState {
                    p_wc_ground: v(0.0, 0.0, 0.29),
                    axle_ground: axle(0.3, 0.0),
                    v_wc_ground: vel,
                    omega_ground: omega,
                };
                let c = contact::evaluate(&tyre, &t, &wheel, state.as_ref(), &opts).unwrap();
                assert!(all_finite(&c), "NaN at v = {vel:?}, ω = {omega:?}: {c:?}");
                assert!(c.fz > 0.0);
            }
        }
    }
    // A zero floor is held away from zero.
    let k = torus()
        .contact(&v(0.0, 0.0, 0.29), &v(0.0, 1.0, 0.0))
        .unwrap()
        .kinematics(&v(0.0, 0.1, 0.0), &v(0.0, 1.0, 0.0))
        .unwrap();
    let s = k.slips(
        0.3,
        &SlipOptions {
            v_floor: 0.0,
            vxlow: 0.0,
        },
    );
    assert!(s.kappa.is_finite() && s.alpha.is_finite() && s.phit.is_finite());
}

#[test]
fn degenerate_inputs_are_errors_not_nans() {
    let t = torus();
    assert!(matches!(
        t.contact(&v(0.0, 0.0, 0.2), &v(0.0, 0.0, 1.0)),
        Err(ContactError::AxleNormalToRoad { .. })
    ));
    assert!(matches!(
        t.contact(&v(0.0, 0.0, 0.2), &v(1e-9, 0.0, -1.0)),
        Err(ContactError::AxleNormalToRoad { .. })
    ));
    assert_eq!(
        t.contact(&v(0.0, 0.0, 0.2), &v(0.0, 0.0, 0.0)),
        Err(ContactError::ZeroAxle)
    );
    assert!(matches!(
        t.contact(&v(f64::NAN, 0.0, 0.2), &v(0.0, 1.0, 0.0)),
        Err(ContactError::NonFinite { .. })
    ));
    let g = t.contact(&v(0.0, 0.0, 0.29), &v(0.0, 1.0, 0.0)).unwrap();
    assert!(g
        .kinematics(&v(f64::INFINITY, 0.0, 0.0), &v(0.0, 0.0, 0.0))
        .is_err());
    assert!(Torus::new(0.3, 0.4).is_err());
    assert!(Torus::new(0.0, 0.0).is_err());
    assert!(Torus::new(0.3, -0.01).is_err());
    assert!(Torus::new(f64::NAN, 0.0).is_err());
    let tyre = seed();
    let wheel = WheelState {
        p_wc_ground: v(0.0, 0.0, 0.29),
        axle_ground: v(0.0, 0.0, 2.0),
        v_wc_ground: v(10.0, 0.0, 0.0),
        omega_ground: v(0.0, 0.0, 0.0),
    };
    let opts = ContactOptions::for_tyre(&tyre, MountedSide::Left);
    assert!(contact::evaluate(&tyre, &t, &wheel, None, &opts).is_err());
}

/// Image of a wheel state in the x–z plane: y of positions and velocities negated; the axle and
/// the angular velocity are axial vectors, (x, y, z) → (−x, y, −z).
fn mirror(w: &WheelState) -> WheelState {
    let polar = |a: Vector3<f64>| v(a.x, -a.y, a.z);
    let axial = |a: Vector3<f64>| v(-a.x, a.y, -a.z);
    WheelState {
        p_wc_ground: polar(w.p_wc_ground),
        axle_ground: axial(w.axle_ground),
        v_wc_ground: polar(w.v_wc_ground),
        omega_ground: axial(w.omega_ground),
    }
}

#[test]
fn mirrored_wheel_has_mirrored_slips_and_forces() {
    let tyre = seed();
    let t = Torus::from_properties(&tyre.props).unwrap();
    let gamma = 0.4;
    let psi = 0.3;
    let ax = axle(gamma, psi);
    let wheel = WheelState {
        p_wc_ground: v(1.0, 2.0, 0.27),
        axle_ground: ax,
        v_wc_ground: yaw(psi, &v(12.0, 0.4, -0.05)),
        omega_ground: 38.0 * ax + v(0.3, -0.2, 0.25),
    };
    let mut opts = ContactOptions::for_tyre(&tyre, MountedSide::Left);
    let a = contact::evaluate(&tyre, &t, &wheel, None, &opts).unwrap();
    opts.side = MountedSide::Right; // a SYMMETRIC file is not mirrored by the MF itself
    let b = contact::evaluate(&tyre, &t, &mirror(&wheel), None, &opts).unwrap();
    close(b.geometry.penetration, a.geometry.penetration, 1e-15, "ρ");
    close(b.geometry.gamma, -a.geometry.gamma, 1e-15, "γ");
    close(b.slips.kappa, a.slips.kappa, 1e-12, "κ");
    close(b.slips.alpha, -a.slips.alpha, 1e-12, "α");
    close(b.slips.phit, -a.slips.phit, 1e-12, "φt");
    close(b.fz, a.fz, 1e-9, "Fz");
    close(b.output.fx, a.output.fx, 1e-9, "Fx");
    close(b.output.fy, -a.output.fy, 1e-9, "Fy");
    close(b.output.mz, -a.output.mz, 1e-9, "Mz");
    let f = a.wrench.force_ground;
    close_v(
        &b.wrench.force_ground,
        &v(f.x, -f.y, f.z),
        1e-9,
        "force mirrored",
    );
}

#[test]
fn crown_radius_from_files() {
    // An exact circle of radius 0.08 m sampled to 0.05 m off the centre line.
    let rows: Vec<(f64, f64)> = (0..=10)
        .map(|i| {
            let y = 0.005 * i as f64;
            (y, 0.08 - (0.08_f64 * 0.08 - y * y).sqrt())
        })
        .collect();
    close(
        contact::crown_radius_from_profile(&rows).unwrap(),
        0.08,
        1e-7,
        "circle",
    );
    assert_eq!(contact::crown_radius_from_profile(&[(0.0, 0.0)]), None);
    // The seed's SECTION_PROFILE_TABLE: ≈ 0.091 m by docs/tyre-models-motorcycle.md §8.
    let seed_torus = Torus::from_properties(&seed().props).unwrap();
    close(seed_torus.crown_radius, 0.091, 1.5e-3, "seed crown radius");
    close(seed_torus.unloaded_radius, 0.305, 0.0, "seed R0");
    // The literature file gives CROWN_RADIUS = 0.06 m.
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tyres")
        .join("evangelou2003-front-120-70ZR17.tir");
    let front = Tyre::read(&path).unwrap();
    let ft = Torus::from_properties(&front.props).unwrap();
    close(ft.crown_radius, 0.06, 0.0, "front crown radius");
}

#[test]
fn evaluate_puts_the_mf_wrench_at_the_contact_point() {
    let tyre = seed();
    let t = Torus::from_properties(&tyre.props).unwrap();
    let opts = ContactOptions::for_tyre(&tyre, MountedSide::Left);
    let gamma = 0.5;
    let ax = axle(gamma, 0.0);
    let h = 0.24;
    let wheel = WheelState {
        p_wc_ground: v(0.0, 0.0, h),
        axle_ground: ax,
        v_wc_ground: v(15.0, 0.3, 0.0),
        omega_ground: 50.0 * ax + v(0.0, 0.0, -0.3),
    };
    let c = contact::evaluate(&tyre, &t, &wheel, None, &opts).unwrap();
    // Fz from the file's spring and damper: ρ̇ = 0 here (no vertical motion, no roll rate).
    let rho = (R0 - t.crown_radius) * gamma.cos() + t.crown_radius - h;
    close(c.fz, 1.2e5 * rho, 1e-9, "Fz = Cz·ρ");
    // Re from the MF at this load and spin, as the caller would get it.
    let out = tyre.evaluate(&c.slips.input(c.fz, None), &EvalOptions::default());
    close(c.slips.re, out.re, 1e-12, "Re");
    close(c.output.fy, out.fy, 1e-9, "Fy");
    let f = c.wrench.force_ground;
    close(f.z, c.fz, 1e-9, "vertical force");
    let r = c.geometry.p_contact_ground - wheel.p_wc_ground;
    let m = c.wrench.moment_contact_ground;
    let want = v(
        r.y * f.z - r.z * f.y + m.x,
        r.z * f.x - r.x * f.z + m.y,
        r.x * f.y - r.y * f.x + m.z,
    );
    close_v(
        &c.wrench.moment_wc_ground,
        &want,
        1e-9,
        "moment about the centre",
    );
    // Off the road: nothing.
    let air = WheelState {
        p_wc_ground: v(0.0, 0.0, 0.5),
        ..wheel
    };
    let c = contact::evaluate(&tyre, &t, &air, Some(&RelaxationState::ZERO), &opts).unwrap();
    assert_eq!(c.fz, 0.0);
    assert_eq!(c.wrench.force_ground, Vector3::zeros());
    assert_eq!(c.wrench.moment_wc_ground, Vector3::zeros());
    assert!(all_finite(&c));
}

#[test]
fn evaluate_uses_the_lagged_slips() {
    let tyre = seed();
    let t = Torus::from_properties(&tyre.props).unwrap();
    let opts = ContactOptions::for_tyre(&tyre, MountedSide::Left);
    let wheel = WheelState {
        p_wc_ground: v(0.0, 0.0, 0.29),
        axle_ground: v(0.0, 1.0, 0.0),
        v_wc_ground: v(10.0, 0.5, 0.0),
        omega_ground: v(0.0, 32.0, 0.0),
    };
    // From rest: the lagged slips are zero, the force too (but for the MF's residual shifts),
    // and the rates push towards the slip with |Vx|/σ.
    let c = contact::evaluate(&tyre, &t, &wheel, Some(&RelaxationState::ZERO), &opts).unwrap();
    assert!(c.lengths.sigma_alpha > 0.05 && c.lengths.sigma_kappa > 0.05);
    close(c.used.alpha, 0.0, 0.0, "lagged α");
    close(c.used.kappa, 0.0, 0.0, "lagged κ");
    close(
        c.relaxation_rates.tan_alpha,
        c.slips.vsy / c.lengths.sigma_alpha,
        1e-12,
        "da′/dt from rest",
    );
    close(
        c.relaxation_rates.kappa,
        -c.slips.vsx / c.lengths.sigma_kappa,
        1e-12,
        "dκ′/dt from rest",
    );
    assert!(c.output.fy.abs() < 5.0, "lagged Fy {}", c.output.fy);
    // Settled: the same force as without relaxation.
    let free = contact::evaluate(&tyre, &t, &wheel, None, &opts).unwrap();
    let settled = RelaxationState::steady(&free.slips);
    let c = contact::evaluate(&tyre, &t, &wheel, Some(&settled), &opts).unwrap();
    close(c.output.fy, free.output.fy, 1e-9, "settled Fy");
    close(c.relaxation_rates.tan_alpha, 0.0, 1e-9, "settled rate");
}

/// `Tyre::rolling_and_relaxation_mounted`, which `contact::evaluate` takes Re and the relaxation
/// lengths from, gives exactly the `re`, `sigma_kappa`, `sigma_alpha` of the full evaluation at
/// the same input: every family (the MFeval reference files and the shipped motorcycle files),
/// both sides, with and without turn slip, over load, slips, camber, speed and spin (given and
/// iterated).
#[test]
fn rolling_and_relaxation_equal_the_full_evaluation() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<PathBuf> = ["52", "61", "62"]
        .iter()
        .map(|v| {
            root.join(format!(
                "../shared/reference/mfeval/MagicFormula{v}_Parameters.tir"
            ))
        })
        .collect();
    files.extend(
        std::fs::read_dir(root.join("tyres"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "tir")),
    );
    let mut checked = 0;
    for file in &files {
        let tyre = Tyre::read(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        for turn_slip in [false, true] {
            let opts = EvalOptions {
                turn_slip,
                ..EvalOptions::default()
            };
            for side in [MountedSide::Left, MountedSide::Right] {
                for (fz, kappa, alpha, gamma, vx, omega, phit) in [
                    (0.0, 0.0, 0.0, 0.0, 15.0, Some(50.0), 0.0),
                    (1500.0, 0.05, -0.1, 0.4, 15.0, Some(48.0), 0.2),
                    (3000.0, -0.3, 0.2, -0.6, 30.0, None, -0.5),
                    (800.0, 0.0, 0.05, 0.1, 0.4, Some(1.2), 1.0),
                    (5000.0, 0.9, -0.3, 0.0, -5.0, Some(0.0), 0.0),
                ] {
                    let input = wobble::tyre::SlipInput {
                        fz,
                        kappa,
                        alpha,
                        gamma,
                        vx,
                        pressure: None,
                        phit,
                        omega,
                    };
                    let full = tyre.evaluate_mounted(side, &input, &opts);
                    let short = tyre.rolling_and_relaxation_mounted(side, &input, &opts);
                    let what = format!("{} at {input:?}, {opts:?}, {side:?}", file.display());
                    assert_eq!(short.re.to_bits(), full.re.to_bits(), "Re of {what}");
                    assert_eq!(
                        short.sigma_kappa.to_bits(),
                        full.sigma_kappa.to_bits(),
                        "σκ of {what}"
                    );
                    assert_eq!(
                        short.sigma_alpha.to_bits(),
                        full.sigma_alpha.to_bits(),
                        "σα of {what}"
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 60, "only {checked} cases");
}
