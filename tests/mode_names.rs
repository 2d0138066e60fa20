//! Mode names from shapes (`wobble::analysis::modes::classify`) and their tracking over speed
//! (`wobble::analysis::sweep::track`) on synthetic shapes with known answers: every rule of the
//! classifier, MAC invariance, names kept through a frequency crossing, a real pair merging
//! into an oscillatory pair, and a unique name claimed by two branches.

use nalgebra::Complex;
use wobble::analysis::modes::{classify, Coordinate as C, ModeName, ModeShape};
use wobble::analysis::sweep::{track, Root, SpeedPoint};

fn c(re: f64, im: f64) -> Complex<f64> {
    Complex::new(re, im)
}

fn shape(parts: &[(C, Complex<f64>)]) -> ModeShape {
    let mut s = ModeShape::default();
    for (coord, v) in parts {
        s.set(*coord, *v);
    }
    s
}

fn weave_shape() -> ModeShape {
    shape(&[
        (C::Roll, c(1.0, 0.0)),
        (C::Yaw, c(0.2, 0.6)),
        (C::Steer, c(-0.3, -0.4)),
        (C::Lateral, c(0.0, 0.2)),
    ])
}

fn bounce_shape() -> ModeShape {
    shape(&[
        (C::FrontSprung, c(0.02, 0.0)),
        (C::RearSprung, c(0.015, 0.002)),
        (C::Pitch, c(0.004, 0.0)),
    ])
}

#[test]
fn every_rule_names_its_mode() {
    let osc = c(-2.0, 10.0);
    let real = c(-3.0, 0.0);
    let cases: Vec<(Complex<f64>, ModeShape, ModeName)> = vec![
        (osc, weave_shape(), ModeName::Weave),
        (
            c(-20.0, 40.0),
            shape(&[
                (C::Steer, c(1.0, 0.0)),
                (C::Yaw, c(0.1, 0.1)),
                (C::Roll, c(0.05, 0.0)),
            ]),
            ModeName::Wobble,
        ),
        (
            c(-30.0, 30.0),
            shape(&[
                (C::RearSlipLag, c(1.0, 0.0)),
                (C::Steer, c(0.3, 0.2)),
                (C::Roll, c(0.1, 0.0)),
            ]),
            ModeName::RearWobble,
        ),
        (
            real,
            shape(&[
                (C::Roll, c(1.0, 0.0)),
                (C::Yaw, c(0.4, 0.0)),
                (C::Steer, c(0.1, 0.0)),
            ]),
            ModeName::Capsize,
        ),
        (
            c(-20.0, 0.0),
            shape(&[(C::Steer, c(1.0, 0.0)), (C::Roll, c(0.01, 0.0))]),
            ModeName::Castor,
        ),
        (
            c(-80.0, 0.0),
            shape(&[(C::RearSlipLag, c(1.0, 0.0)), (C::Roll, c(0.1, 0.0))]),
            ModeName::TyreLag,
        ),
        (osc, bounce_shape(), ModeName::Bounce),
        (
            osc,
            shape(&[
                (C::FrontSprung, c(0.02, 0.0)),
                (C::RearSprung, c(-0.015, 0.002)),
                (C::Pitch, c(0.03, 0.0)),
            ]),
            ModeName::Pitch,
        ),
        (
            c(-20.0, 85.0),
            shape(&[(C::FrontWheel, c(1.0, 0.0)), (C::FrontSprung, c(0.2, 0.0))]),
            ModeName::FrontHop,
        ),
        (
            c(-40.0, 95.0),
            shape(&[(C::RearWheel, c(1.0, 0.0)), (C::RearSprung, c(0.3, 0.1))]),
            ModeName::RearHop,
        ),
        (
            c(-300.0, 0.0),
            shape(&[(C::FrontSpin, c(1.0, 0.0)), (C::Pitch, c(0.1, 0.0))]),
            ModeName::TyreLag,
        ),
        (
            // the front wheel's spin follows a pitching frame: still a body mode
            c(-7.0, 12.0),
            shape(&[
                (C::FrontSpin, c(1.0, 0.0)),
                (C::Pitch, c(-1.0, 0.05)),
                (C::FrontSprung, c(0.97, 0.2)),
                (C::RearSprung, c(0.05, 0.01)),
            ]),
            ModeName::Bounce,
        ),
        (c(1e-9, 0.0), weave_shape(), ModeName::Other),
    ];
    for (value, s, want) in cases {
        let (got, confidence) = classify(value, &s);
        assert_eq!(got, want, "{value}: {s:?}");
        assert!((0.0..=1.0).contains(&confidence), "{want}: {confidence}");
    }
}

#[test]
fn mac_ignores_the_eigenvector_scale_and_phase() {
    let a = weave_shape();
    let mut b = ModeShape::default();
    let factor = c(-0.3, 2.1);
    for coord in C::ALL {
        b.set(coord, a.get(coord) * factor);
    }
    assert!((a.mac(&b) - 1.0).abs() < 1e-14);
    assert!(a.mac(&bounce_shape()) < 1e-12, "orthogonal coordinate sets");
}

fn point(speed: f64, roots: Vec<Root>) -> SpeedPoint {
    SpeedPoint {
        speed,
        roots,
        linearization_error: 0.0,
        frozen: Vec::new(),
    }
}

#[test]
fn names_survive_a_frequency_crossing() {
    // weave frequency rises through bounce's constant 2 Hz between 5 and 6 m/s; the roots are
    // listed in frequency order, so they swap places in the list
    let hz = |f: f64| 2.0 * std::f64::consts::PI * f;
    let mut points: Vec<SpeedPoint> = (0..11)
        .map(|k| {
            let v = k as f64;
            let weave = Root::new(c(-1.0, hz(1.0 + 0.2 * v)), weave_shape());
            let bounce = Root::new(c(-1.1, hz(2.05)), bounce_shape());
            let mut roots = vec![weave, bounce];
            roots.sort_by(|a, b| a.value.im.total_cmp(&b.value.im));
            point(v, roots)
        })
        .collect();
    let names = track(&mut points);
    assert_eq!(names.len(), 2, "two branches, none broken: {names:?}");
    for p in &points {
        for r in &p.roots {
            let want = if r.shape.magnitude(C::Roll) > 0.0 {
                ModeName::Weave
            } else {
                ModeName::Bounce
            };
            assert_eq!(r.name, want, "at {} m/s", p.speed);
        }
    }
}

#[test]
fn a_real_pair_merging_into_an_oscillation_keeps_one_branch() {
    // two real steer-roll roots approach and merge into a weave pair at 3 m/s
    let s1 = shape(&[(C::Roll, c(1.0, 0.0)), (C::Steer, c(0.8, 0.0))]);
    let s2 = shape(&[(C::Roll, c(1.0, 0.0)), (C::Steer, c(1.6, 0.0))]);
    let mut points: Vec<SpeedPoint> = (0..7)
        .map(|k| {
            let v = k as f64;
            if v < 3.0 {
                let gap = 3.0 - v;
                point(
                    v,
                    vec![
                        Root::new(c(-2.0 - gap, 0.0), s1.clone()),
                        Root::new(c(-2.0 + gap, 0.0), s2.clone()),
                    ],
                )
            } else {
                let merged = shape(&[(C::Roll, c(1.0, 0.0)), (C::Steer, c(1.2, 0.5))]);
                point(v, vec![Root::new(c(-2.0, 0.8 * (v - 2.9)), merged)])
            }
        })
        .collect();
    let names = track(&mut points);
    assert_eq!(names.len(), 2);
    let oscillating_branch = points[6].roots[0].branch;
    assert!(
        points[0]
            .roots
            .iter()
            .any(|r| r.branch == oscillating_branch),
        "the pair continues one of the real roots"
    );
    assert_eq!(points[6].roots[0].name, ModeName::Weave);
}

#[test]
fn a_unique_name_goes_to_the_stronger_claim() {
    // two roots that both look like weave at one speed: the one with the larger share of roll,
    // yaw and steer keeps the name
    let strong = weave_shape();
    let weak = shape(&[
        (C::Roll, c(1.0, 0.0)),
        (C::Yaw, c(0.2, 0.1)),
        (C::RearSlipLag, c(0.9, 0.0)),
        (C::Steer, c(0.1, 0.0)),
    ]);
    assert_eq!(classify(c(-1.0, 5.0), &weak).0, ModeName::Weave);
    let mut points = vec![point(
        10.0,
        vec![
            Root::new(c(-1.0, 5.0), weak),
            Root::new(c(-2.0, 9.0), strong),
        ],
    )];
    track(&mut points);
    assert_eq!(points[0].roots[1].name, ModeName::Weave);
    assert_ne!(points[0].roots[0].name, ModeName::Weave);
}
