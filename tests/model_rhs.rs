//! The assembled light-motorcycle model and its right-hand side.

use wobble::analysis::trim::straight_trim;
use wobble::model::{full, reduced, Inputs, ModelWorkspace, MotorcycleModel, StateLayout};
use wobble::multibody::{center_of_mass, configuration_rate};

#[path = "support/light_motorcycle.rs"]
mod light_motorcycle;
use light_motorcycle::{model, symmetric_model};

#[test]
fn tree_has_eleven_dof_and_the_spec_mass_properties() {
    let m = model();
    let tree = &m.tree.model;
    assert_eq!(tree.nv(), 11);
    assert_eq!(tree.nq(), 11);
    let props = m.spec.mass_properties();
    assert!((tree.total_mass() - props.mass).abs() < 1e-12 * props.mass);
    let mut ws = wobble::multibody::Workspace::new(tree);
    let cg = center_of_mass(tree, &mut ws, &[0.0; 11]);
    for k in 0..3 {
        assert!(
            (cg[k] - props.cg[k]).abs() < 1e-12,
            "{k}: {} vs {}",
            cg[k],
            props.cg[k]
        );
    }
}

#[test]
fn design_configuration_points_are_the_spec_points() {
    let m = model();
    let mut ws = ModelWorkspace::new(&m);
    let mut xdot = vec![0.0; full::N];
    m.f_full(&mut ws, &vec![0.0; full::N], &Inputs::default(), &mut xdot)
        .unwrap();
    let p = &m.spec.points;
    let t = &m.tree;
    for (body, point) in [
        (t.front_wheel, p.front_wheel_centre),
        (t.rear_wheel, p.rear_wheel_centre),
        (t.swingarm, p.swingarm_pivot),
        (t.steering_head, p.steering_head),
    ] {
        let at = ws.mb.body_pose(body).translation();
        for k in 0..3 {
            assert!((at[k] - point[k]).abs() < 1e-12);
        }
    }
    // steering about the steer axis leaves the steering-head point in place and moves the
    // front wheel centre sideways (to the left for a positive steer angle, the wheel being
    // ahead of the axis)
    let mut x = vec![0.0; full::N];
    x[full::STEER] = 0.1;
    m.f_full(&mut ws, &x, &Inputs::default(), &mut xdot)
        .unwrap();
    assert!(ws.mb.body_pose(t.front_wheel).translation()[1] > 0.0);
}

#[test]
fn at_rest_in_the_air_the_centre_of_mass_falls_with_g() {
    falls_with_g(&Inputs::default());
}

#[test]
fn inputs_are_internal_force_pairs() {
    // chain pull, steer torque and brakes act between bodies of the vehicle: in the air the
    // centre of mass still falls with g whatever they are
    falls_with_g(&Inputs {
        steer_torque: 8.0,
        drive_torque: 120.0,
        front_brake: 40.0,
        rear_brake: 30.0,
    });
}

fn falls_with_g(u: &Inputs) {
    let m = model();
    let tree = &m.tree.model;
    let mut ws = ModelWorkspace::new(&m);
    // lifted 0.5 m: no tyre force; suspensions pre-loaded (internal forces)
    let mut x = vec![0.0; full::N];
    x[full::Z] = 0.5;
    // wheels spinning (so that the brakes act), everything else at rest
    x[full::V + 8] = 20.0;
    x[full::V + 10] = -15.0;
    let mut xdot = vec![0.0; full::N];
    m.f_full(&mut ws, &x, u, &mut xdot).unwrap();
    assert!(xdot.iter().all(|r| r.is_finite()));
    assert_eq!(ws.front_contact().unwrap().fz, 0.0);
    // at v = 0, d²q/dt² = N(q)·v̇: move along it and watch the centre of mass
    let mut qddot = vec![0.0; 11];
    configuration_rate(tree, &x[..11], &xdot[full::V..full::RELAX], &mut qddot).unwrap();
    let eps = 1e-6;
    let shifted =
        |s: f64| -> Vec<f64> { x[..11].iter().zip(&qddot).map(|(q, a)| q + s * a).collect() };
    let mut mb = wobble::multibody::Workspace::new(tree);
    let a = (center_of_mass(tree, &mut mb, &shifted(eps))
        - center_of_mass(tree, &mut mb, &shifted(-eps)))
        / (2.0 * eps);
    let g = m.spec.gravity;
    assert!(a[0].abs() < 1e-6 && a[1].abs() < 1e-6, "{a:?}");
    assert!((a[2] + g).abs() < 1e-6, "{a:?}");
}

#[test]
fn on_the_ground_at_the_design_position_the_rhs_is_finite() {
    let m = model();
    let mut ws = ModelWorkspace::new(&m);
    let x = vec![0.0; reduced::N];
    let mut xdot = vec![0.0; reduced::N];
    m.f_reduced(&mut ws, &x, &Inputs::default(), &mut xdot)
        .unwrap();
    assert!(xdot.iter().all(|r| r.is_finite()));
    assert_eq!(StateLayout::reduced().names.len(), reduced::N);
    assert_eq!(
        StateLayout::reduced().index("rear_kappa"),
        Some(reduced::REAR_KAPPA)
    );
}

/// A state near the 10 m/s trim with every out-of-plane entry disturbed.
fn disturbed_state(m: &MotorcycleModel) -> (Vec<f64>, f64) {
    let t = straight_trim(m, 10.0).unwrap();
    let mut x = t.state.clone();
    let d = [
        (reduced::ROLL, 0.12),
        (reduced::STEER, -0.03),
        (reduced::OMEGA_X, 0.4),
        (reduced::OMEGA_Z, -0.2),
        (reduced::U_Y, 0.15),
        (reduced::STEER_RATE, 0.7),
        (reduced::FRONT_TAN_ALPHA, 0.01),
        (reduced::REAR_TAN_ALPHA, -0.02),
        // and some in-plane motion
        (reduced::OMEGA_Y, 0.05),
        (reduced::FORK_RATE, -0.1),
        (reduced::SWINGARM_RATE, 0.2),
        (reduced::FRONT_KAPPA, 0.01),
    ];
    for (k, v) in d {
        x[k] += v;
    }
    (x, t.drive_torque)
}

/// Entries that change sign under the mirror image in the x–z plane.
const ODD: [usize; 8] = [
    reduced::ROLL,
    reduced::STEER,
    reduced::OMEGA_X,
    reduced::OMEGA_Z,
    reduced::U_Y,
    reduced::STEER_RATE,
    reduced::FRONT_TAN_ALPHA,
    reduced::REAR_TAN_ALPHA,
];

#[test]
fn mirrored_state_gives_mirrored_rates() {
    let m = symmetric_model();
    let mut ws = ModelWorkspace::new(&m);
    let (x, drive) = disturbed_state(&m);
    let mut mirrored = x.clone();
    for k in ODD {
        mirrored[k] = -mirrored[k];
    }
    let u = Inputs {
        drive_torque: drive,
        steer_torque: 3.0,
        front_brake: 5.0,
        rear_brake: 2.0,
    };
    let um = Inputs {
        steer_torque: -3.0,
        ..u
    };
    let mut f = vec![0.0; reduced::N];
    let mut fm = vec![0.0; reduced::N];
    m.f_reduced(&mut ws, &x, &u, &mut f).unwrap();
    m.f_reduced(&mut ws, &mirrored, &um, &mut fm).unwrap();
    let layout = StateLayout::reduced();
    for k in 0..reduced::N {
        let sign = if ODD.contains(&k) { -1.0 } else { 1.0 };
        let tol = 1e-9 * (1.0 + f[k].abs());
        assert!(
            (fm[k] - sign * f[k]).abs() < tol,
            "{}: {} vs {}",
            layout.names[k],
            fm[k],
            sign * f[k]
        );
    }
    // the disturbance is felt out of plane (the check is not vacuous)
    assert!(f[reduced::OMEGA_X].abs() > 1e-3 && f[reduced::STEER_RATE].abs() > 1e-3);
}

#[test]
fn ignorable_coordinates_do_not_change_the_rates() {
    let m = model();
    let mut ws = ModelWorkspace::new(&m);
    let (xr, drive) = disturbed_state(&m);
    let u = Inputs {
        drive_torque: drive,
        ..Inputs::default()
    };
    let base = m.full_from_reduced(&xr);
    let mut f0 = vec![0.0; full::N];
    m.f_full(&mut ws, &base, &u, &mut f0).unwrap();
    let mut moved = base.clone();
    moved[full::X] = 123.0;
    moved[full::Y] = -45.0;
    moved[full::YAW] = 2.1;
    moved[full::FRONT_SPIN] = 0.9;
    moved[full::REAR_SPIN] = -2.5;
    let mut f1 = vec![0.0; full::N];
    m.f_full(&mut ws, &moved, &u, &mut f1).unwrap();
    // everything but the ground-position rates (which turn with the yaw) is unchanged
    for k in 0..full::N {
        if k == full::X || k == full::Y {
            continue;
        }
        assert!(
            (f1[k] - f0[k]).abs() < 1e-9 * (1.0 + f0[k].abs()),
            "{k}: {} vs {}",
            f1[k],
            f0[k]
        );
    }
    let h0 = f0[full::X].hypot(f0[full::Y]);
    let h1 = f1[full::X].hypot(f1[full::Y]);
    assert!((h0 - h1).abs() < 1e-9 * h0);
    // the reduced rates are the full ones
    let mut fr = vec![0.0; reduced::N];
    m.f_reduced(&mut ws, &xr, &u, &mut fr).unwrap();
    assert_eq!(fr[reduced::V..], f0[full::V..]);
}

#[test]
fn suspension_forces_push_the_way_they_should() {
    let m = model();
    let mut ws = ModelWorkspace::new(&m);
    // in the air, fork compressed beyond design and swingarm raised: both springs extend
    let mut x = vec![0.0; full::N];
    x[full::Z] = 0.5;
    let mut f_design = vec![0.0; full::N];
    m.f_full(&mut ws, &x, &Inputs::default(), &mut f_design)
        .unwrap();
    x[full::FORK] = 0.03;
    x[full::SWINGARM] = 0.05;
    let mut f = vec![0.0; full::N];
    m.f_full(&mut ws, &x, &Inputs::default(), &mut f).unwrap();
    assert!(f[full::V + 7] < f_design[full::V + 7]);
    assert!(f[full::V + 9] < f_design[full::V + 9]);
    // the shock shortens as the wheel rises
    assert!(m.shock_travel(0.05) > m.shock_travel(0.0));
}

#[test]
fn shock_and_chain_geometry() {
    let m = model();
    // dL/dq of the shock against a central difference
    for a in [-0.1, 0.0, 0.07] {
        let h = 1e-6;
        let fd = (m.shock_length(a + h).0 - m.shock_length(a - h).0) / (2.0 * h);
        assert!((m.shock_length(a).1 - fd).abs() < 1e-8, "{a}");
    }
    // design length from the spec's mounts
    assert!((m.shock_length(0.0).0 - m.spec.rear_suspension.design_length()).abs() < 1e-12);
    // the upper chain run is tangent to both sprockets, and at the design position it rises
    // at the spec's upper-run angle
    let d = &m.spec.drive;
    let rwc = m.spec.points.rear_wheel_centre;
    let (along, rear, front) = m.chain_run(0.0);
    let c_r = nalgebra::Vector3::new(rwc[0], d.front_sprocket_centre[1], rwc[2]);
    let c_f = nalgebra::Vector3::from(d.front_sprocket_centre);
    assert!(((rear - c_r).norm() - d.rear_sprocket_radius).abs() < 1e-12);
    assert!(((front - c_f).norm() - d.front_sprocket_radius).abs() < 1e-12);
    assert!((rear - c_r).dot(&along).abs() < 1e-12);
    assert!((front - c_f).dot(&along).abs() < 1e-12);
    assert!(((front - rear).normalize() - along).norm() < 1e-12);
    let angle = along.z.atan2(along.x);
    assert!((angle - d.upper_run_angle(rwc)).abs() < 1e-12);
}
