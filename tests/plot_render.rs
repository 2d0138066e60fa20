//! Rendering the tyre figures (and generic figures) to PNG and SVG files, with a fake analytic
//! tyre: files exist, are real PNGs of the right size with something drawn, SVGs carry their
//! titles, and figures without finite data fail cleanly instead of panicking.

use std::path::PathBuf;
use std::time::{SystemTime, UNIX_EPOCH};

use wobble::plot::{render, tyre_figures, Figure, Line, Marker, PlotError, Series, TyreInfo};
use wobble::tyre::{SlipInput, TyreOutput};

#[path = "support/figures.rs"]
mod figures;
use figures::{check_png, check_svg};

const FZ0: f64 = 1500.0;

/// A Magic-Formula-like tyre: one sin(C atan(B s)) curve of the combined slip magnitude
/// (similarity method), load-sensitive friction, camber thrust, and a pneumatic trail that
/// falls with slip angle.
fn fake_tyre(input: &SlipInput) -> TyreOutput {
    let fz = input.fz;
    let mu = 1.3 - 0.1 * (fz / FZ0 - 1.0);
    let (c, b) = (1.4, 12.0);
    let sx = input.kappa;
    let sy = input.alpha.tan() - 0.12 * input.gamma;
    let s = sx.hypot(sy);
    let f = mu * fz * (c * (b * s).atan()).sin();
    let (fx, fy) = if s > 0.0 {
        (f * sx / s, -f * sy / s)
    } else {
        (0.0, 0.0)
    };
    let fy = fy + 0.25 * fz * input.gamma.sin() * (1.0 - (b * s).min(1.0) * 0.5);
    let trail = 0.04 * (1.0 - input.alpha.abs() / 0.15);
    TyreOutput {
        fx,
        fy,
        fz,
        mz: -trail * fy,
        ..TyreOutput::default()
    }
}

fn info() -> TyreInfo {
    TyreInfo {
        name: "fake 180/55".to_string(),
        fnomin: FZ0,
        speed: 16.7,
        alpha_max: std::f64::consts::FRAC_PI_2,
        kappa_max: 1.5,
        camber_max: 1.0996,
    }
}

/// A fresh directory under the system temp dir, unique per test and run.
fn scratch(tag: &str) -> PathBuf {
    let nanos = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    std::env::temp_dir().join(format!("wobble-plot-{tag}-{}-{nanos}", std::process::id()))
}

#[test]
fn tyre_figures_are_written_as_png_and_svg() {
    let dir = scratch("tyre");
    let written = tyre_figures(&fake_tyre, &info(), &dir).expect("tyre figures");
    let stems = [
        ("fy_alpha_load", "lateral force vs slip angle"),
        ("fy_alpha_camber", "at camber"),
        ("fx_kappa_load", "longitudinal force vs slip"),
        ("mz_alpha_load", "self-aligning moment"),
        ("fy_camber", "camber thrust"),
        ("friction_ellipse", "friction ellipse"),
    ];
    assert_eq!(written.len(), 2 * stems.len(), "{written:?}");
    for (stem, title) in stems {
        let png = dir.join(format!("{stem}.png"));
        let svg = dir.join(format!("{stem}.svg"));
        assert!(written.contains(&png) && written.contains(&svg), "{stem}");
        check_png(&png);
        check_svg(&svg, &["fake 180/55", title, "font-family=\"sans-serif\""]);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn gaps_styles_and_markers_render() {
    let dir = scratch("styles");
    let wave: Vec<_> = (0..200)
        .map(|i| {
            let x = i as f64 * 0.05;
            (
                x,
                if (80..90).contains(&i) {
                    f64::NAN
                } else {
                    x.sin()
                },
            )
        })
        .collect();
    let mut fig = Figure::new("Styles & gaps <check>", "Time t (s)", "Signal (−)")
        .with_subtitle("a NaN gap, dashes, dots, markers, a shaded range")
        .with_series(Series::line("sin, with a gap", wave.clone()))
        .with_series(
            Series::line(
                "shifted, dashed",
                wave.iter().map(|&(x, y)| (x, y + 0.5)).collect(),
            )
            .with_line(Line::Dashed),
        )
        .with_series(
            Series::line("dotted", wave.iter().map(|&(x, y)| (x, 0.5 * y)).collect())
                .with_line(Line::Dotted),
        )
        .with_series(Series::scatter(
            "measured",
            (0..10).map(|i| (i as f64, 0.1 * i as f64 - 0.5)).collect(),
            Marker::Cross,
        ));
    fig.shade(4.0, 6.0, Some("unstable"));
    let written = render(&fig, &dir, "styles").expect("render");
    check_png(&written[0]);
    // The SVG escapes markup in text.
    check_svg(
        &written[1],
        &["Styles &amp; gaps &lt;check&gt;", "unstable"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn figures_without_finite_data_are_errors_not_panics() {
    let dir = scratch("nan");
    let fig = Figure::new("NaN only", "x (-)", "y (-)").with_series(Series::line(
        "nan",
        vec![(f64::NAN, 1.0), (2.0, f64::INFINITY)],
    ));
    match render(&fig, &dir, "nan") {
        Err(e @ PlotError::Empty { .. }) => assert!(e.to_string().contains("nan.png"), "{e}"),
        other => panic!("expected an Empty error, got {other:?}"),
    }
    let empty = Figure::new("nothing", "x (-)", "y (-)");
    assert!(matches!(
        render(&empty, &dir, "empty"),
        Err(PlotError::Empty { .. })
    ));

    let nan_tyre = |_: &SlipInput| TyreOutput {
        fx: f64::NAN,
        fy: f64::NAN,
        mz: f64::NAN,
        ..TyreOutput::default()
    };
    assert!(tyre_figures(&nan_tyre, &info(), &dir).is_err());

    let mut bad = info();
    bad.fnomin = -1.0;
    assert!(matches!(
        tyre_figures(&fake_tyre, &bad, &dir),
        Err(PlotError::Invalid { .. })
    ));

    let flipped = Figure {
        x: wobble::plot::Axis {
            limits: Some((1.0, 0.0)),
            ..wobble::plot::Axis::new("x (-)")
        },
        ..Figure::new("bad limits", "x (-)", "y (-)")
    }
    .with_series(Series::line("ok", vec![(0.0, 0.0), (1.0, 1.0)]));
    assert!(matches!(
        render(&flipped, &dir, "flipped"),
        Err(PlotError::Invalid { .. })
    ));
    let _ = std::fs::remove_dir_all(&dir);
}
