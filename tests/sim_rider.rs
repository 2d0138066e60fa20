//! The PID + preview rider against outside references: seed 003 Fig 11's circle (R = 30 m at
//! 12 m/s) ridden until steady and compared with the direct steady-turn solution (`wobble
//! corner`'s), the counter-steer of the entry, one set of design rules from 5 to 40 m/s, the
//! 14-DOF machine, and a lane change that ends in the other lane.

#[path = "support/light_motorcycle.rs"]
#[allow(dead_code)] // the mirror-symmetric variants are for other tests
mod light_motorcycle;

use std::path::Path as FilePath;

use wobble::analysis::cornering::{steady_turn, Turn};
use wobble::model::MotorcycleModel;
use wobble::sim::integrate::Method;
use wobble::sim::maneuver::Record;
use wobble::sim::path::Path;
use wobble::sim::ride::{ride, Ridden, Ride};
use wobble::sim::rider::{RiderSettings, SpeedTarget};
use wobble::vehicle::{load, VehicleSpec};

/// Rides `path` at `speed` for `duration` s at 100 Hz with the default rider.
fn ride_at(model: &MotorcycleModel, path: Path, speed: f64, duration: f64) -> Ridden {
    let asked = Ride {
        path,
        target: SpeedTarget::Constant(speed),
        pulse: None,
        settings: RiderSettings::default(),
    };
    let record = Record {
        duration,
        rate: 100.0,
        cutoff: 10.0,
        loads: false,
    };
    ride(model, &asked, record, Method::default()).expect("the ride runs")
}

/// The channel `name` from `from` s on.
fn after(r: &Ridden, name: &str, from: f64) -> Vec<f64> {
    let time = r.history.channel("time").unwrap();
    let start = time.partition_point(|t| *t < from);
    r.history.channel(name).unwrap()[start..].to_vec()
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

fn largest(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

#[test]
fn fig_11_circle_agrees_with_the_steady_turn_and_counter_steers_on_entry() {
    let model = light_motorcycle::model();
    let (speed, radius) = (12.0, 30.0);
    let r = ride_at(
        &model,
        Path::Circle {
            lead_in: 24.0,
            radius,
        },
        speed,
        20.0,
    );
    assert!(r.history.stopped.is_none(), "{:?}", r.history.stopped);
    assert!(r.design.iter().all(|d| d.stable()), "{:?}", r.design);
    assert!(
        r.design
            .iter()
            .all(|d| d.turns_real.iter().all(|x| *x < 0.0)),
        "{:?}",
        r.design
    );
    // after the entry transient (the circle starts at 2 s)
    let path_error = largest(&after(&r, "path_error", 10.0));
    let speeds = after(&r, "speed", 10.0);
    let speed_error = largest(&speeds.iter().map(|v| v - speed).collect::<Vec<_>>());
    assert!(path_error < 0.5, "path error {path_error} m");
    assert!(speed_error < 0.3, "speed error {speed_error} m/s");
    // the direct solution, an independent route: Newton on the steady-turn equations
    let direct = steady_turn(&model, speed, Turn::Radius(radius)).unwrap();
    let torque = mean(&after(&r, "steer_torque", 15.0));
    let tolerance = (0.05 * direct.steer_torque.abs()).max(0.3);
    assert!(
        (torque - direct.steer_torque).abs() < tolerance,
        "simulated {torque} N m, direct {} N m",
        direct.steer_torque
    );
    let roll = mean(&after(&r, "roll_deg", 15.0));
    assert!(
        (roll - direct.roll.to_degrees()).abs() < 0.5,
        "simulated roll {roll}°, direct {}°",
        direct.roll.to_degrees()
    );
    // the entry: the rider turns the bar right (torque < 0) and the front goes right, out of
    // the left turn, before it settles steered left, into it
    let steer = after(&r, "steer_deg", 0.0);
    let torque_all = after(&r, "steer_torque", 0.0);
    let first_left = steer.iter().position(|s| *s > 0.5).expect("it steers left");
    let outward = steer[..first_left].iter().copied().fold(0.0, f64::min);
    assert!(
        outward < -0.1,
        "counter-steer {outward}° before steering in"
    );
    let entry_torque = torque_all[..first_left].iter().copied().fold(0.0, f64::min);
    assert!(entry_torque < -0.5, "entry torque {entry_torque} N m");
    assert!(direct.steer > 0.0 && mean(&after(&r, "steer_deg", 15.0)) > 0.0);
}

#[test]
fn one_set_of_design_rules_rides_circles_from_5_to_40_m_s() {
    let model = light_motorcycle::model();
    for (speed, radius) in [(5.0, 20.0), (12.0, 60.0), (20.0, 100.0), (40.0, 400.0)] {
        let r = ride_at(
            &model,
            Path::Circle {
                lead_in: 2.0 * speed,
                radius,
            },
            speed,
            25.0,
        );
        assert!(
            r.history.stopped.is_none(),
            "{speed} m/s: {:?}",
            r.history.stopped
        );
        let path_error = largest(&after(&r, "path_error", 18.0));
        assert!(
            path_error < 0.5,
            "{speed} m/s, R {radius} m: path error {path_error} m"
        );
        let direct = steady_turn(&model, speed, Turn::Radius(radius)).unwrap();
        let torque = mean(&after(&r, "steer_torque", 20.0));
        let tolerance = (0.05 * direct.steer_torque.abs()).max(0.3);
        assert!(
            (torque - direct.steer_torque).abs() < tolerance,
            "{speed} m/s: simulated {torque} N m, direct {} N m",
            direct.steer_torque
        );
    }
}

#[test]
fn the_14_dof_machine_is_ridden_by_the_same_rules() {
    let path =
        FilePath::new(env!("CARGO_MANIFEST_DIR")).join("vehicles/light-motorcycle-14dof.toml");
    let VehicleSpec::Motorcycle(spec) = load(&path, &[]).unwrap() else {
        panic!("a motorcycle")
    };
    let model = MotorcycleModel::new(&spec).unwrap();
    let r = ride_at(
        &model,
        Path::Circle {
            lead_in: 24.0,
            radius: 60.0,
        },
        12.0,
        20.0,
    );
    assert!(r.history.stopped.is_none(), "{:?}", r.history.stopped);
    assert!(largest(&after(&r, "path_error", 12.0)) < 0.5);
    let direct = steady_turn(&model, 12.0, Turn::Radius(60.0)).unwrap();
    let torque = mean(&after(&r, "steer_torque", 15.0));
    assert!((torque - direct.steer_torque).abs() < (0.05 * direct.steer_torque.abs()).max(0.3));
}

#[test]
fn a_lane_change_ends_in_the_other_lane() {
    let model = light_motorcycle::model();
    let offset = 3.5;
    let r = ride_at(
        &model,
        Path::LaneChange {
            start: 30.0,
            length: 40.0,
            offset,
        },
        15.0,
        15.0,
    );
    assert!(r.history.stopped.is_none(), "{:?}", r.history.stopped);
    let y = after(&r, "y", 12.0);
    let miss = largest(&y.iter().map(|v| v - offset).collect::<Vec<_>>());
    assert!(miss < 0.5, "{miss} m from the new lane");
    // it leaned left into the move, then right out of it
    let roll = after(&r, "roll_deg", 0.0);
    assert!(roll.iter().copied().fold(0.0, f64::min) < -1.0);
    assert!(roll.iter().copied().fold(0.0, f64::max) > 1.0);
}

#[test]
fn fig_12b_slow_accelerations_extrapolate_to_the_steady_turns() {
    use wobble::sim::accelerate::{accelerate_on_circle, AccelerateOnCircle};
    let model = light_motorcycle::model();
    let asked = AccelerateOnCircle {
        radius: 50.0,
        from: 8.0,
        to: 18.0,
        accels: vec![0.05, 0.10, 0.15],
        settings: RiderSettings::default(),
    };
    let sweep = accelerate_on_circle(&model, &asked, 50.0, 5.0, Method::default()).unwrap();
    for r in &sweep.runs {
        assert!(
            r.ridden.history.stopped.is_none(),
            "{}: {:?}",
            r.accel,
            r.ridden.history.stopped
        );
        assert!(
            r.torque.iter().all(Option::is_some),
            "{} m/s² missed a speed",
            r.accel
        );
    }
    let extrapolated = sweep.extrapolated();
    let mut worst = 0.0f64;
    for (v, e) in sweep.speeds.iter().zip(&extrapolated) {
        let direct = steady_turn(&model, *v, Turn::Radius(50.0))
            .unwrap()
            .steer_torque;
        let e = e.expect("three runs reach every speed");
        let miss = (e - direct).abs();
        assert!(
            miss < (0.05 * direct.abs()).max(0.3),
            "{v} m/s: extrapolated {e} N m, direct {direct} N m"
        );
        worst = worst.max(miss / direct.abs());
    }
    // the faster the acceleration, the more torque at the same speed (the seed's ordering)
    let mid = sweep.speeds.len() / 2;
    let at_mid: Vec<f64> = sweep.runs.iter().map(|r| r.torque[mid].unwrap()).collect();
    assert!(at_mid[0] > at_mid[1] && at_mid[1] > at_mid[2], "{at_mid:?}");
    eprintln!(
        "extrapolated within {:.2} % of the direct torque",
        100.0 * worst
    );
}

#[test]
fn a_second_lap_stays_on_the_circle() {
    // the lead-in's ray meets the circle where a lap ends: it must not catch the rider there
    let model = light_motorcycle::model();
    let r = ride_at(
        &model,
        Path::Circle {
            lead_in: 20.0,
            radius: 40.0,
        },
        12.0,
        50.0,
    );
    assert!(r.history.stopped.is_none(), "{:?}", r.history.stopped);
    let path_error = largest(&after(&r, "path_error", 12.0));
    assert!(path_error < 0.05, "path error {path_error} m over two laps");
}

#[test]
fn a_right_circle_is_designed_on_straight_running_like_a_left_one() {
    // regression: the grid sorts its curvatures, so a right turn came before straight running
    // and the gains were designed on the turn (R = -30 m at 12 m/s: roll gain 4.1 for 15.0)
    let model = light_motorcycle::symmetric_model();
    let design = |radius: f64| {
        ride_at(
            &model,
            Path::Circle {
                lead_in: 12.0,
                radius,
            },
            12.0,
            0.5,
        )
        .design
    };
    let (left, right) = (design(30.0), design(-30.0));
    assert_eq!(left.len(), right.len());
    for (l, r) in left.iter().zip(&right) {
        assert_eq!(
            r.curvatures[0], 0.0,
            "straight running first: {:?}",
            r.curvatures
        );
        assert!((r.curvatures[1] + l.curvatures[1]).abs() < 1e-15);
        for (a, b) in [
            (l.gains.roll, r.gains.roll),
            (l.gains.roll_rate, r.gains.roll_rate),
            (l.gains.steer_damping, r.gains.steer_damping),
            (l.gains.path, r.gains.path),
            (l.gains.preview_time, r.gains.preview_time),
            (l.turns_real[0], r.turns_real[0]),
        ] {
            assert!((a - b).abs() <= 1e-6 * a.abs().max(1.0), "{l:?}\n{r:?}");
        }
    }
}
