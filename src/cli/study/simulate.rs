//! The `simulate` kind: one manoeuvre in the time domain per variant, set up and run as
//! `wobble simulate` does (the `[simulate]` table takes its settings key for key, with its
//! defaults and checks); per variant the time history (`wobble simulate --out`'s CSV), the
//! steer torque, roll and path overlaid with one colour per variant, and in `summary.md` the
//! steady numbers of `wobble simulate --json` and what changed most.

use std::fmt::Write as _;

use anyhow::anyhow;
use rayon::prelude::*;
use wobble::model::MotorcycleModel;
use wobble::plot::{Figure, LegendPos, Line, Rgb, Series};
use wobble::sim::history::TimeHistory;

use super::super::files::{stop_simulations_on_interrupt, Output};
use super::super::simulate_cmd::{interruption, simulate_failure};
use super::super::vehicle_analysis::Vehicle;
use super::super::Failure;
use super::report::{extremes, Report, Table};
use super::Context;
use wobble::sim::maneuver::SimError;
use wobble::sim::plan::{simulate, summarize, Asked, Plan, Simulation as Run, Spelling, Summary};
use wobble::study_file::{slug, Variant};

/// Size of the time figures, pixels.
const TIME_FIGURE: (u32, u32) = (1000, 520);
/// Line widths of the first and the last variant (pixels of a 1000-pixel-wide figure): each
/// later variant is drawn thinner on top, so that curves that coincide stay visible.
const WIDTHS: (f64, f64) = (3.0, 1.5);
/// Colour of the path to follow (grey, dashed: not a variant's; the variants take the
/// palette's colours in order).
const TARGET: Rgb = Rgb(0x77, 0x77, 0x77);

/// Runs a `simulate` study.
pub(super) fn run(ctx: &Context) -> Result<Report, Failure> {
    let plan = plan(ctx)?;
    let models = motorcycles(ctx)?;
    stop_simulations_on_interrupt();
    let runs = simulate_variants(ctx, &models, &plan)?;
    for (v, r) in ctx.variants.iter().zip(&runs) {
        for w in &r.warnings {
            eprintln!("warning: variant `{}`: {w}", v.label);
        }
        Output::File(ctx.dir.join(format!("{}.csv", slug(&v.label))))
            .write(|w| Ok(r.history.write_csv(w)?))
            .map_err(Failure::analysis)?;
    }
    let summaries: Vec<Summary> = runs.iter().map(|r| summarize(&plan, r)).collect();
    let table = steady_table(&plan, &runs, &summaries, ctx.variants);
    let summary = summary_markdown(
        ctx,
        &plan,
        &table,
        &spreads(&runs, &summaries, ctx.variants),
    )?;
    let figures = write_figures(ctx, &plan, &runs)?;
    let report = Report {
        summary,
        table: ("Steady state per variant".into(), table),
        figure_heading: "Steer torque over time (raw)".into(),
        figures,
        data_files: ctx.variants.len(),
    };
    match interruption() {
        None => Ok(report),
        Some(stopped) => {
            // Ctrl-C: the report of what was computed, then exit 130 as `wobble simulate`
            let text = std::fs::read_to_string(ctx.study).map_err(|e| {
                Failure::analysis(anyhow!(
                    "{}: cannot read it again: {e}",
                    ctx.study.display()
                ))
            })?;
            report.finish(&ctx.file.name, &text, ctx.dir)?;
            Err(stopped)
        }
    }
}

/// The `[simulate]` table, read strictly and checked as `wobble simulate` checks its flags;
/// the top-level keys of the other kinds are refused (a `radius = [...]` there is easily
/// meant for the manoeuvre).
fn plan(ctx: &Context) -> Result<Plan, Failure> {
    let f = ctx.file;
    let misplaced = [
        ("speeds", f.speeds.is_some()),
        ("modes", f.modes.is_some()),
        ("radius", f.radius.is_some()),
        ("lean_deg", f.lean_deg.is_some()),
        ("report_speeds", f.report_speeds.is_some()),
    ];
    if let Some((key, _)) = misplaced.iter().find(|(_, given)| *given) {
        return Err(ctx.bad(format!(
            "`{key}` at the top level is for sweep and corner studies; a simulate study sets \
             its manoeuvre in [simulate] (maneuver, speed, radius, …)"
        )));
    }
    if f.simulate.is_none() {
        return Err(ctx.bad(
            "a simulate study needs a [simulate] table (maneuver = \"circle\", speed = 12.0, \
             radius = 30.0, …)"
                .into(),
        ));
    }
    let asked: Asked = ctx.settings(&f.simulate, "simulate")?;
    asked
        .check(Spelling::Key)
        .map_err(|e| ctx.bad(format!("[simulate]: {e}")))
}

/// The variants' motorcycle models (a benchmark bicycle is bad input).
fn motorcycles<'c>(ctx: &'c Context) -> Result<Vec<&'c MotorcycleModel>, Failure> {
    ctx.vehicles()?
        .iter()
        .zip(ctx.variants)
        .map(|(l, v)| match l.model() {
            Vehicle::Motorcycle(m) => Ok(m.as_ref()),
            Vehicle::Bicycle(_) => Err(ctx.bad(format!(
                "variant `{}`: a benchmark bicycle; simulate studies need a motorcycle file",
                v.label
            ))),
        })
        .collect()
}

/// Every variant simulated as `plan` says, in parallel (one tick of the bar each); a
/// failure names the variant (bad settings also the study file).
fn simulate_variants(
    ctx: &Context,
    models: &[&MotorcycleModel],
    plan: &Plan,
) -> Result<Vec<Run>, Failure> {
    let runs = models
        .par_iter()
        .zip(ctx.variants.par_iter())
        .map(|(m, v)| {
            let run = simulate(m, plan).map_err(|e| match e {
                SimError::Settings(_) => ctx.bad(format!("[simulate], variant `{}`: {e}", v.label)),
                e => simulate_failure(e).context(format!("variant `{}`", v.label)),
            });
            ctx.bar.inc(1);
            run
        })
        .collect::<Result<Vec<_>, _>>();
    ctx.bar.finish_and_clear();
    runs
}

/// A number of the summary, or "—" where there is none.
fn cell(value: Option<f64>) -> String {
    value.map_or("—".into(), |x| format!("{x:.4}"))
}

/// The steady numbers of one run (its summary `s`), by name (unit), as `wobble simulate
/// --json` gives them: `None` where the run has none (the free response has no steady part
/// and no entry, a run stopped early no steady part).
fn numbers(r: &Run, s: &Summary) -> [(&'static str, &'static str, Option<f64>); 8] {
    let steady = s.steady;
    let entry = r.ridden.as_ref().map(|_| s.entry);
    [
        ("steady steer torque", "N m", steady.map(|x| x.steer_torque)),
        ("steady roll", "deg", steady.map(|x| x.roll_deg)),
        ("steady steer", "deg", steady.map(|x| x.steer_deg)),
        ("path error RMS", "m", steady.map(|x| x.path_error_rms)),
        ("speed error", "m/s", steady.map(|x| x.speed_error)),
        ("torque ripple RMS", "N m", Some(s.ripple)),
        ("entry peak torque", "N m", entry.map(larger)),
        ("peak roll magnitude", "deg", Some(s.roll_peak)),
    ]
}

/// Of the run's smallest and largest steer torque (N m), the one larger in magnitude: the
/// entry's peak (the torque starts at its trim value).
fn larger((lo, hi): (f64, f64)) -> f64 {
    if lo.abs() >= hi.abs() {
        lo
    } else {
        hi
    }
}

/// Per variant: the steady numbers, the time the torque was at its limit and whether the run
/// stopped early.
fn steady_table(plan: &Plan, runs: &[Run], summaries: &[Summary], variants: &[Variant]) -> Table {
    let mut head = vec!["variant".to_string()];
    if let (Some(r), Some(s)) = (runs.first(), summaries.first()) {
        head.extend(
            numbers(r, s)
                .iter()
                .map(|(name, unit, _)| format!("{name} ({unit})")),
        );
    }
    head.push("torque at its limit (s)".into());
    head.push("stopped early".into());
    let rows = variants
        .iter()
        .zip(runs.iter().zip(summaries))
        .map(|(v, (r, s))| {
            let mut cells: Vec<String> = numbers(r, s).iter().map(|(_, _, x)| cell(*x)).collect();
            if !plan.no_rider && s.steady.is_none() {
                cells[0] = format!("— (stopped before {:.2} s)", s.steady_from);
            }
            cells.push(
                r.ridden
                    .as_ref()
                    .map_or("—".into(), |(_, limited)| format!("{limited:.3}")),
            );
            cells.push(r.history.stopped.clone().unwrap_or_else(|| "no".into()));
            (v.label.clone(), cells)
        })
        .collect();
    Table { head, rows }
}

/// Per steady number, its spread across the variants in words: the lowest and highest value
/// with their variants.
fn spreads(runs: &[Run], summaries: &[Summary], variants: &[Variant]) -> Vec<String> {
    let per_run: Vec<_> = runs
        .iter()
        .zip(summaries)
        .map(|(r, s)| numbers(r, s))
        .collect();
    let Some(first) = per_run.first() else {
        return Vec::new();
    };
    (0..first.len())
        .filter_map(|k| {
            let (name, unit, _) = first[k];
            let values: Vec<(f64, &str)> = per_run
                .iter()
                .zip(variants)
                .filter_map(|(n, v)| n[k].2.map(|x| (x, v.label.as_str())))
                .collect();
            let (lo, hi) = extremes(&values)?;
            Some(format!(
                "{name}: {:.4} {unit} ({}) to {:.4} {unit} ({}), a spread of {:.4} {unit}",
                lo.0,
                lo.1,
                hi.0,
                hi.1,
                hi.0 - lo.0
            ))
        })
        .collect()
}

/// The manoeuvre in words, for the summary and the figures.
fn what(plan: &Plan) -> String {
    if plan.no_rider {
        format!("free response at {} m/s, nobody steering", plan.speed)
    } else {
        format!(
            "PID + preview rider on {} at {} m/s",
            plan.path.describe(),
            plan.speed
        )
    }
}

/// `summary.md`: what was simulated, the table, what changed most.
fn summary_markdown(
    ctx: &Context,
    plan: &Plan,
    table: &Table,
    spreads: &[String],
) -> Result<String, Failure> {
    let mut md = String::new();
    let _ = writeln!(md, "# {}\n", ctx.file.name);
    let pulse = plan.pulse.map_or(String::new(), |p| {
        format!(
            ", a steer-torque pulse of {} N m for {} s",
            p.torque, p.duration
        )
    });
    let _ = writeln!(
        md,
        "Time histories of `{}`: {}{pulse}, {} s at {} Hz, {} variants. Steady numbers are \
         means over the last {} % of the run (from {:.2} s), as `wobble simulate --json` gives \
         them; the torque ripple is the RMS of raw − filtered steer torque ({} Hz low-pass) over \
         the whole run; the entry peak torque is the run's steer torque largest in magnitude (N m; \
         of the JSON's `entry` minimum and maximum; < 0 turns the front right). Roll > 0 leans \
         right.\n",
        ctx.vehicle_name()?.display(),
        what(plan),
        plan.record.duration,
        plan.record.rate,
        ctx.variants.len(),
        100.0 * plan.steady_part,
        plan.steady_from(),
        plan.record.cutoff,
    );
    md.push_str(&table.markdown());
    let _ = writeln!(md, "\nWhat changed most:\n");
    for line in spreads {
        let _ = writeln!(md, "- {line}");
    }
    Ok(md)
}

/// The width of the `k`-th of `n` variants' lines (see [`WIDTHS`]).
fn width(k: usize, n: usize) -> f64 {
    if n < 2 {
        return 0.5 * (WIDTHS.0 + WIDTHS.1);
    }
    WIDTHS.0 + (WIDTHS.1 - WIDTHS.0) * k as f64 / (n - 1) as f64
}

/// One figure over time of `channel` (`y_label` with its unit) from `from` (s) on, one line
/// per variant; from a later time than 0 the axes are fitted to that part alone (a zoom).
fn over_time(
    title: String,
    subtitle: &str,
    y_label: &str,
    channel: &str,
    runs: &[(&str, &TimeHistory)],
    from: f64,
) -> Figure {
    let mut fig = Figure::new(title, "Time (s)", y_label)
        .with_subtitle(subtitle)
        .with_legend(LegendPos::Best, Some("Variant"));
    fig.size = TIME_FIGURE;
    if from > 0.0 {
        fig.x.include_zero = false;
        fig.y.include_zero = false;
    }
    let n = runs.len();
    for (k, (label, h)) in runs.iter().enumerate() {
        let points = match (h.channel("time"), h.channel(channel)) {
            (Some(t), Some(v)) => t.into_iter().zip(v).filter(|(t, _)| *t >= from).collect(),
            _ => Vec::new(),
        };
        fig.push(Series::line(*label, points).with_width(width(k, n)));
    }
    fig
}

/// The path (y against x, equal scales): the path to follow dashed, one line per variant.
fn path_figure(
    title: String,
    subtitle: &str,
    plan: &Plan,
    runs: &[(&str, &TimeHistory)],
) -> Figure {
    let mut fig = Figure::new(title, "x (m)", "y (m, + left)")
        .with_subtitle(subtitle)
        .with_equal_aspect()
        .with_legend(LegendPos::Best, None);
    let target = plan.target();
    if !target.is_empty() {
        fig.push(
            Series::line("path to follow", target)
                .with_line(Line::Dashed)
                .with_color(TARGET)
                .with_width(1.5),
        );
    }
    let n = runs.len();
    for (k, (label, h)) in runs.iter().enumerate() {
        let points = match (h.channel("x"), h.channel("y")) {
            (Some(x), Some(y)) => x.into_iter().zip(y).collect(),
            _ => Vec::new(),
        };
        fig.push(Series::line(*label, points).with_width(width(k, n)));
    }
    fig
}

/// Writes `steer-torque`, `roll` and `path` (PNG and SVG) into the output directory; the
/// steer torque's files first (the report shows its SVG).
fn write_figures(
    ctx: &Context,
    plan: &Plan,
    runs: &[Run],
) -> Result<Vec<std::path::PathBuf>, Failure> {
    let name = &ctx.file.name;
    let labelled: Vec<(&str, &TimeHistory)> = ctx
        .variants
        .iter()
        .zip(runs)
        .map(|(v, r)| (v.label.as_str(), &r.history))
        .collect();
    let subtitle = format!("{}, one colour per variant", what(plan));
    let from = plan.steady_from();
    let torque = |title: String, subtitle: &str, from: f64| {
        over_time(
            title,
            subtitle,
            "Steer torque, raw (N m; + turns the front left)",
            "steer_torque",
            &labelled,
            from,
        )
    };
    // the whole run, and its steady part zoomed (where a run reached it)
    let mut torque_panels = vec![torque(format!("{name}: steer torque"), &subtitle, 0.0)];
    let steady = torque(
        format!("Steady part (from {from:.2} s)"),
        "the last part of the run, the axes fitted to it",
        from,
    );
    if from > 0.0 && steady.has_data() {
        torque_panels.push(steady);
    }
    let figures = [
        ("steer-torque", torque_panels),
        (
            "roll",
            vec![over_time(
                format!("{name}: roll angle"),
                &subtitle,
                "Roll angle (deg; + leans right)",
                "roll_deg",
                &labelled,
                0.0,
            )],
        ),
        (
            "path",
            vec![path_figure(
                format!("{name}: path"),
                &subtitle,
                plan,
                &labelled,
            )],
        ),
    ];
    let mut written = Vec::new();
    for (stem, panels) in &figures {
        written
            .extend(wobble::plot::render_stack(panels, ctx.dir, stem).map_err(Failure::analysis)?);
    }
    Ok(written)
}
