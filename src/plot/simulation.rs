//! Time-history figures of a simulation (seed 003's Figs 10b and 11): speed, steer torque raw
//! and filtered, steer angle and roll against time in one stacked figure, and the path in the
//! ground plane.

use std::path::{Path, PathBuf};

use super::figure::{Figure, LegendPos, Line, Marker, Series};
use super::render::{render, render_stack};
use super::PlotError;
use crate::sim::accelerate::AccelSweep;
use crate::sim::history::TimeHistory;

/// Size of each time panel, pixels.
const PANEL: (u32, u32) = (1000, 360);

/// Writes `<dir>/time-history.{png,svg}` (four panels over time) and `<dir>/path.{png,svg}`
/// (y against x, equal scales, with the `target` path dashed when given); `title` heads both.
pub fn write_simulation_figures(
    title: &str,
    history: &TimeHistory,
    target: &[(f64, f64)],
    dir: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    let channel = |name: &str| history.channel(name).expect("a channel of the history");
    let time = channel("time");
    let over_time =
        |values: Vec<f64>| -> Vec<(f64, f64)> { time.iter().copied().zip(values).collect() };
    let panel = |heading: &str, y: &str| {
        let mut fig = Figure::new(heading, "Time (s)", y);
        fig.size = PANEL;
        fig
    };
    let mut speed = panel(title, "Speed (m/s)").with_subtitle(history.description.clone());
    speed.push(Series::line("speed", over_time(channel("speed"))));
    let mut torque = panel("Steer torque", "Steer torque (N m)").with_legend(LegendPos::Best, None);
    torque.push(Series::line("raw", over_time(channel("steer_torque"))).with_width(1.0));
    torque.push(
        Series::line("filtered", over_time(channel("steer_torque_filtered")))
            .with_line(Line::Dashed)
            .with_width(2.0),
    );
    let mut steer = panel("Steer angle", "Steer angle (deg)");
    steer.push(Series::line("steer", over_time(channel("steer_deg"))));
    let mut roll = panel("Roll angle", "Roll angle (deg)");
    roll.push(Series::line("roll", over_time(channel("roll_deg"))));
    let mut written = render_stack(&[speed, torque, steer, roll], dir, "time-history")?;
    let mut path = Figure::new(format!("{title}: path"), "x (m)", "y (m, + left)")
        .with_equal_aspect()
        .with_legend(LegendPos::Best, None);
    let (x, y) = (channel("x"), channel("y"));
    if !target.is_empty() {
        path.push(
            Series::line("path to follow", target.to_vec())
                .with_line(Line::Dashed)
                .with_width(1.5),
        );
    }
    path.push(Series::line(
        "rear frame origin",
        x.into_iter().zip(y).collect(),
    ));
    written.extend(render(&path, dir, "path")?);
    Ok(written)
}

/// Writes `<dir>/accel-torque.{png,svg}`: the filtered steer torque against speed for each
/// acceleration of `sweep`, the extrapolation to zero (dashed) and the direct steady turns
/// (markers) — seed 003 Fig 12b.
pub fn write_accel_figure(
    title: &str,
    sweep: &AccelSweep,
    extrapolated: Option<&[Option<f64>]>,
    direct: &[Option<f64>],
    dir: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    let curve = |values: &[Option<f64>]| -> Vec<(f64, f64)> {
        sweep
            .speeds
            .iter()
            .zip(values)
            .filter_map(|(v, t)| t.map(|t| (*v, t)))
            .collect()
    };
    let mut fig =
        Figure::new(title, "Speed (m/s)", "Steer torque (N m)").with_legend(LegendPos::Best, None);
    for r in &sweep.runs {
        fig.push(Series::line(format!("{} m/s²", r.accel), curve(&r.torque)));
    }
    if let Some(e) = extrapolated {
        fig.push(
            Series::line("extrapolated to 0 m/s²", curve(e))
                .with_line(Line::Dashed)
                .with_width(2.0),
        );
    }
    fig.push(Series::scatter(
        "direct steady turn",
        curve(direct),
        Marker::Circle,
    ));
    render(&fig, dir, "accel-torque")
}
