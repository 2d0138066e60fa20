//! Load figures (docs/loads.md): the loads of a steady state as bars per joint, and the loads
//! of a simulated run over time.

use std::path::{Path, PathBuf};

use super::figure::{Align, Axis, ColorScheme, Figure, LegendPos, Line, Marker, Series};
use super::render::render_stack;
use super::PlotError;
use crate::model::Loads;
use crate::sim::history::TimeHistory;

/// Size of each panel, pixels.
const PANEL: (u32, u32) = (1000, 360);

/// Width of one bar, pixels.
const BAR: f64 = 22.0;

/// One group of bars: its label, a force (N) and a moment (N m), ground axes.
type Bars = (String, [f64; 3], [f64; 3]);

/// Writes `<dir>/loads.{png,svg}` for a steady state (`wobble trim --loads --plot`): per
/// joint, tyre and bearing the force
/// components Fx, Fy, Fz on the child side in ground axes as grouped bars, and the moments
/// Mx, My, Mz about the joint's origin below; `title` heads it.
pub fn write_load_bars(title: &str, loads: &Loads, dir: &Path) -> Result<Vec<PathBuf>, PlotError> {
    let mut items: Vec<Bars> = loads
        .joints
        .iter()
        .map(|j| (j.label.clone(), j.force, j.moment))
        .collect();
    for t in &loads.tyres {
        items.push((format!("{} tyre", t.tyre), t.force, t.moment));
    }
    if let Some(b) = &loads.head_bearings {
        items.push(("upper bearing".into(), b.upper, [0.0; 3]));
        items.push(("lower bearing".into(), b.lower, [0.0; 3]));
    }
    let ticks: Vec<(f64, String)> = items
        .iter()
        .enumerate()
        .map(|(k, (label, _, _))| (k as f64 + 1.0, label.clone()))
        .collect();
    let panel = |heading: &str, y: &str| {
        let mut fig = Figure::new(heading, "", y).with_legend(LegendPos::Best, None);
        fig.size = (1250, 420);
        fig.x = Axis::new("")
            .with_ticks(ticks.clone())
            .including(&[0.4, items.len() as f64 + 0.6]);
        fig
    };
    let bars = |fig: &mut Figure, pick: &dyn Fn(&Bars) -> [f64; 3], names: [&str; 3]| {
        for (c, name) in names.iter().enumerate() {
            let offset = (c as f64 - 1.0) * 0.25;
            for (k, item) in items.iter().enumerate() {
                let x = k as f64 + 1.0 + offset;
                let series = Series::line(
                    if k == 0 { *name } else { "" },
                    vec![(x, 0.0), (x, pick(item)[c])],
                )
                .with_width(BAR)
                .with_color(ColorScheme::Categorical.color(c, 3));
                fig.push(series);
            }
        }
    };
    let mut forces = panel(
        &format!("{title}: loads on the child side of each joint"),
        "Force (N)",
    )
    .with_subtitle("ground axes: x forward, y left, z up; tyres: the road on the tyre");
    bars(&mut forces, &|i| i.1, ["Fx", "Fy", "Fz"]);
    let mut moments = panel("Moments about each joint's origin", "Moment (N m)");
    bars(&mut moments, &|i| i.2, ["Mx", "My", "Mz"]);
    render_stack(&[forces, moments], dir, "loads")
}

/// Writes `<dir>/loads.{png,svg}` for a run that recorded its loads: the size of the force
/// through every joint over time, the steering head's force components with its peak marked,
/// and, when the file gives their spacing, the two steering-head bearings; nothing for a run
/// without loads.
pub fn write_load_histories(
    title: &str,
    history: &TimeHistory,
    dir: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    let Some(first) = history.loads.first() else {
        return Ok(Vec::new());
    };
    let time: Vec<f64> = history.samples.iter().map(|s| s[0]).collect();
    let norm = |f: &[f64; 3]| (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
    let over_time = |value: &dyn Fn(&crate::model::Loads) -> f64| -> Vec<(f64, f64)> {
        time.iter()
            .zip(&history.loads)
            .map(|(t, l)| (*t, value(l)))
            .collect()
    };
    let panel = |heading: &str, y: &str| {
        let mut fig = Figure::new(heading, "Time (s)", y).with_legend(LegendPos::Best, None);
        fig.size = PANEL;
        fig
    };
    let mut joints = panel(&format!("{title}: force through each joint"), "|force| (N)")
        .with_subtitle(history.description.clone());
    for (k, j) in first.joints.iter().enumerate() {
        joints.push(Series::line(
            j.label.clone(),
            over_time(&|l| norm(&l.joints[k].force)),
        ));
    }
    let mut panels = vec![joints];
    if let Some(head) = first.joints.iter().position(|j| j.joint == "steer") {
        let mut fig = panel(
            "Steering head: force on the head from the frame (axes turned with the heading)",
            "Force (N)",
        );
        for (c, name) in ["Fx", "Fy", "Fz"].iter().enumerate() {
            fig.push(Series::line(*name, over_time(&|l| l.joints[head].force[c])));
        }
        let peak = history.load_peaks().into_iter().find(|p| p.load == "steer");
        if let Some(p) = peak {
            fig.push(
                Series::line("|F|", over_time(&|l| norm(&l.joints[head].force)))
                    .with_line(Line::Dashed)
                    .with_width(1.5),
            );
            fig.push(Series::scatter("", vec![(p.time, p.force)], Marker::Circle));
            fig.note(
                (p.time, p.force),
                (8.0, -8.0),
                Align::Left,
                format!("peak {:.0} N at {:.2} s", p.force, p.time),
            );
        }
        panels.push(fig);
    }
    if first.head_bearings.is_some() {
        let mut fig = panel("Steering-head bearings", "|force| (N)");
        let bearing = |l: &crate::model::Loads, upper: bool| {
            l.head_bearings
                .as_ref()
                .map_or(f64::NAN, |b| norm(if upper { &b.upper } else { &b.lower }))
        };
        fig.push(Series::line("upper", over_time(&|l| bearing(l, true))));
        fig.push(Series::line("lower", over_time(&|l| bearing(l, false))));
        panels.push(fig);
    }
    render_stack(&panels, dir, "loads")
}
