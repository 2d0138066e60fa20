//! Joint loads against free-body hand calculations: each assembly beyond a joint (the front
//! wheel, the sliders with it, the steering head with both, the rear wheel, the swingarm with
//! it) is cut free and Newton's law written for it from the tyre forces, the weights, the chain
//! pull and the shock force alone — nothing of the recursive Newton–Euler pass the loads come
//! from. Static trims balance to 1e-9 of the weight, steady turns (with the centripetal
//! accelerations of the bodies' centres of mass) to 1e-6, left and right turns mirror, and the
//! steering-head bearings add up to the joint's load.

use nalgebra::Vector3;
use wobble::analysis::cornering::{steady_turn, Turn};
use wobble::analysis::trim::straight_trim;
use wobble::model::{Inputs, Loads, ModelWorkspace, MotorcycleModel};
use wobble::multibody::{point_velocity, BodyId};
use wobble::vehicle::load;
use wobble::vehicle::VehicleSpec;

fn model(overrides: &[&str]) -> MotorcycleModel {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("vehicles/light-motorcycle.toml");
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    match load(&path, &overrides).expect("the shipped vehicle loads") {
        VehicleSpec::Motorcycle(spec) => MotorcycleModel::new(&spec).expect("it builds"),
        VehicleSpec::Benchmark(_) => panic!("a motorcycle file"),
    }
}

/// The model evaluated at `x` with `u`: its poses and velocities.
fn evaluated(m: &MotorcycleModel, x: &[f64], u: &Inputs) -> ModelWorkspace {
    let mut ws = ModelWorkspace::new(m);
    let mut xdot = vec![0.0; m.layout.len()];
    m.f_reduced(&mut ws, x, u, &mut xdot).expect("evaluates");
    ws
}

/// Mass (kg) and the acceleration of the centre of mass (m/s², ground axes) of each body, in
/// a steady motion that is a rotation about the vertical at the yaw rate `r` (a = r ẑ × v).
fn bodies(m: &MotorcycleModel, ws: &ModelWorkspace, r: f64) -> Vec<(BodyId, f64, Vector3<f64>)> {
    let tree = &m.tree.model;
    tree.body_ids()
        .map(|b| {
            let p = tree.mass_properties(b);
            let v = point_velocity(&ws.mb, b, &p.com);
            (b, p.mass, r * Vector3::z().cross(&v))
        })
        .collect()
}

/// Σ m (a − g) over `ids`: what the external and cut forces on those bodies must add up to.
fn inertia_less_weight(
    m: &MotorcycleModel,
    all: &[(BodyId, f64, Vector3<f64>)],
    ids: &[BodyId],
) -> Vector3<f64> {
    let g = Vector3::new(0.0, 0.0, -m.spec.gravity);
    all.iter()
        .filter(|(b, _, _)| ids.contains(b))
        .map(|(_, mass, a)| *mass * (a - g))
        .sum()
}

fn v(a: [f64; 3]) -> Vector3<f64> {
    Vector3::from(a)
}

/// The chain pull on the rear wheel (N, ground axes) at the state `x` evaluated in `ws`.
fn chain_on_wheel(m: &MotorcycleModel, ws: &ModelWorkspace, x: &[f64], u: &Inputs) -> Vector3<f64> {
    let swingarm = m
        .layout
        .names()
        .iter()
        .position(|n| *n == "swingarm")
        .expect("a swingarm angle");
    let (along, _, _) = m.chain_run(x[swingarm]);
    // the rear frame's pitch and roll turn the run's direction into ground axes
    ws.mb.body_pose(m.tree.rear_frame).transform_vector(&along)
        * (u.drive_torque / m.spec.drive.rear_sprocket_radius)
}

/// Checks every cut of `loads` against the free bodies; `tolerance` relative to the weight.
fn check_free_bodies(
    m: &MotorcycleModel,
    x: &[f64],
    u: &Inputs,
    yaw_rate: f64,
    tolerance: f64,
) -> Loads {
    let loads = m.loads(x, u).expect("loads");
    let t = &m.tree;
    let ws = evaluated(m, x, u);
    let all = bodies(m, &ws, yaw_rate);
    let weight = t.model.total_mass() * m.spec.gravity;
    let front_tyre = v(loads.tyres[0].force);
    let rear_tyre = v(loads.tyres[1].force);
    let close = |what: &str, got: Vector3<f64>, expected: Vector3<f64>| {
        let error = (got - expected).amax() / weight;
        assert!(
            error < tolerance,
            "{what}: {got:?} vs free body {expected:?} ({error:.1e} of the weight)"
        );
    };
    let force = |joint: &str| {
        v(loads
            .joint(joint)
            .unwrap_or_else(|| panic!("joint {joint}"))
            .force)
    };
    // front: the wheel, the sliders with it, the steering head with both
    close(
        "front axle",
        force("front_spin"),
        inertia_less_weight(m, &all, &[t.front_wheel]) - front_tyre,
    );
    close(
        "fork sliders",
        force("fork"),
        inertia_less_weight(m, &all, &[t.front_wheel, t.fork_sliders]) - front_tyre,
    );
    close(
        "steering head",
        force("steer"),
        inertia_less_weight(m, &all, &[t.front_wheel, t.fork_sliders, t.steering_head])
            - front_tyre,
    );
    // rear: the wheel (with the chain's pull on its sprocket), the swingarm with it (and the shock)
    let chain = chain_on_wheel(m, &ws, x, u);
    close(
        "rear axle",
        force("rear_spin"),
        inertia_less_weight(m, &all, &[t.rear_wheel]) - rear_tyre - chain,
    );
    close(
        "swingarm pivot",
        force("swingarm"),
        inertia_less_weight(m, &all, &[t.rear_wheel, t.swingarm])
            - rear_tyre
            - chain
            - v(loads.shock.on_swingarm),
    );
    assert!(
        loads.base_residual < 1e-9 * weight,
        "base residual {}",
        loads.base_residual
    );
    loads
}

#[test]
fn static_trim_balances_the_weight_to_1e_9() {
    let m = model(&[]);
    for speed in [5.0, 20.0] {
        let trim = straight_trim(&m, speed).expect("a trim");
        let loads = check_free_bodies(&m, &trim.state, &trim.inputs(), 0.0, 1e-9);
        // and what the axles carry is most of the weight, upwards on the wheels' carriers
        let weight = m.tree.model.total_mass() * m.spec.gravity;
        let tyres = loads.tyres[0].force[2] + loads.tyres[1].force[2];
        let lift = weight - tyres;
        assert!(
            lift.abs() < 0.05 * weight,
            "tyres carry the weight less aero lift: {lift}"
        );
        assert!(
            loads.joint("steer").expect("head").force[2] < 0.0,
            "the frame pushes the head down"
        );
    }
}

#[test]
fn steady_turns_balance_with_their_centripetal_loads_to_1e_6() {
    let m = model(&[]);
    for (speed, radius) in [(12.0, 50.0), (15.0, -80.0)] {
        let t = steady_turn(&m, speed, Turn::Radius(radius)).expect("a steady turn");
        let loads = check_free_bodies(&m, &t.state, &t.inputs(), t.yaw_rate, 1e-6);
        // the lateral loads are real: the front tyre's side force passes through the head
        let head = loads.joint("steer").expect("head").force;
        assert!(
            head[1].abs() > 100.0 && head[1].signum() == -radius.signum(),
            "{head:?}"
        );
    }
}

#[test]
fn left_and_right_turns_mirror() {
    // the shipped chain runs 70 mm left of the centreline, which makes the rear asymmetric:
    // on the centreline the machine is symmetric and so must be its loads
    let m = model(&["drive.front_sprocket_centre.1=0"]);
    let left = steady_turn(&m, 12.0, Turn::Radius(50.0)).expect("left");
    let right = steady_turn(&m, 12.0, Turn::Radius(-50.0)).expect("right");
    let (l, r) = (
        m.loads(&left.state, &left.inputs()).unwrap(),
        m.loads(&right.state, &right.inputs()).unwrap(),
    );
    let weight = m.tree.model.total_mass() * m.spec.gravity;
    for (a, b) in l.joints.iter().zip(&r.joints) {
        assert_eq!(a.joint, b.joint);
        // y → −y: forces (x, −y, z), moments (−x, y, −z)
        let mirrored_force = [b.force[0], -b.force[1], b.force[2]];
        let mirrored_moment = [-b.moment[0], b.moment[1], -b.moment[2]];
        for k in 0..3 {
            assert!(
                (a.force[k] - mirrored_force[k]).abs() < 1e-6 * weight,
                "{} force {k}: {:?} {:?}",
                a.joint,
                a.force,
                b.force
            );
            assert!(
                (a.moment[k] - mirrored_moment[k]).abs() < 1e-6 * weight,
                "{} moment {k}: {:?} {:?}",
                a.joint,
                a.moment,
                b.moment
            );
        }
    }
}

#[test]
fn head_bearings_add_up_to_the_joint() {
    let m = model(&[]);
    let t = steady_turn(&m, 12.0, Turn::Radius(50.0)).expect("a steady turn");
    let loads = m.loads(&t.state, &t.inputs()).unwrap();
    let head = loads.joint("steer").unwrap();
    let b = loads.head_bearings.as_ref().expect("the spacing is given");
    let (upper, lower) = (v(b.upper), v(b.lower));
    let (f, mo, e, o) = (v(head.force), v(head.moment), v(head.axis), v(head.origin));
    assert!(
        (upper + lower - f).amax() < 1e-9 * f.norm(),
        "forces add up"
    );
    // the bearings' moments about the joint origin are the joint's, less its axial moment
    let moments = (v(b.upper_at) - o).cross(&upper) + (v(b.lower_at) - o).cross(&lower);
    let perpendicular = mo - e.dot(&mo) * e;
    assert!(
        (moments - perpendicular).amax() < 1e-9 * mo.norm(),
        "{moments:?} vs {perpendicular:?}"
    );
    assert!(
        upper.dot(&e).abs() < 1e-9 * f.norm(),
        "the upper bearing takes no thrust"
    );
    // the axial moment is the rider's steer torque (no damper on the shipped machine)
    assert!(
        (head.axial - t.steer_torque).abs() < 1e-6,
        "{} vs {}",
        head.axial,
        t.steer_torque
    );
    assert_eq!(b.spacing, 0.16, "the shipped file's");
}

#[test]
fn the_pivot_transmits_no_moment_about_its_axis_once_the_shock_is_taken_out() {
    let m = model(&[]);
    let trim = straight_trim(&m, 15.0).expect("a trim");
    let loads = m.loads(&trim.state, &trim.inputs()).unwrap();
    let pivot = loads.joint("swingarm").unwrap();
    assert!(
        pivot.axial.abs() < 1e-6,
        "axial moment at the pivot {}",
        pivot.axial
    );
    assert!(
        loads.shock.force > 1000.0,
        "the shock holds the rear up: {}",
        loads.shock.force
    );
    // the fork sliders' axial force is the fork spring–damper's (compression positive)
    let fork = loads.joint("fork").unwrap();
    assert!(
        fork.axial < -100.0,
        "the spring pushes the sliders down the axis: {}",
        fork.axial
    );
}
