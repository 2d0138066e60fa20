//! The `corner` kind: steady turns over speed per variant at the study's radii or leans; the
//! steer torque at chosen speeds and what changed most.

use std::fmt::Write as _;

use anyhow::anyhow;
use serde::{Deserialize, Serialize};

use wobble::analysis::cornering::{turn_families, SteadyTurn, Turn, TurnFamily};
use wobble::model::MotorcycleModel;

use super::super::turn_args::describe;
use super::super::vehicle_analysis::Vehicle;
use super::super::Failure;
use super::phased::Phased;
use super::report::{extremes, Report, Table};
use super::Context;
use wobble::study_file::Variant;

/// The `corner` kind in its two phases.
pub(super) struct CornerKind;

/// What a corner study asks for.
pub(super) struct Plan {
    /// Speeds (m/s).
    speeds: Vec<f64>,
    /// The turns, radii first.
    turns: Vec<Turn>,
}

/// One variant's steady turns: one family per turn of the study.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Outcome {
    families: Vec<Family>,
}

/// The steady turns of one turn over speed ([`TurnFamily`], its stop kept in words).
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Family {
    /// The turn held.
    turn: Turn,
    /// The steady turns solved, by increasing speed.
    turns: Vec<SteadyTurn>,
    /// Where the curve stopped early and why, in words.
    stopped: Option<Stop>,
}

/// Where and why a family stopped.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Stop {
    /// The first speed without a steady turn (m/s).
    speed: f64,
    /// Why, as the analysis says it.
    reason: String,
}

impl From<TurnFamily> for Family {
    fn from(f: TurnFamily) -> Self {
        Family {
            turn: f.turn,
            turns: f.turns,
            stopped: f.stopped.map(|s| Stop {
                speed: s.speed,
                reason: s.error.to_string(),
            }),
        }
    }
}

impl Phased for CornerKind {
    type Plan = Plan;
    type Input<'c> = &'c MotorcycleModel;
    type Outcome = Outcome;

    fn plan(ctx: &Context) -> Result<Plan, Failure> {
        let speeds = ctx.speeds()?;
        ctx.vehicle_name()?;
        let turns = ctx.turns();
        if turns.is_empty() {
            return Err(ctx.bad(
                "a corner study needs `radius = [...]` (m) or `lean_deg = [...]` (deg)".into(),
            ));
        }
        Ok(Plan { speeds, turns })
    }

    fn input<'c>(ctx: &'c Context, _: &Plan, at: usize) -> Result<&'c MotorcycleModel, Failure> {
        match ctx.loaded_at(at)?.model() {
            Vehicle::Motorcycle(m) => Ok(m.as_ref()),
            Vehicle::Bicycle(_) => Err(Failure::input(anyhow!(
                "variant `{}`: a benchmark bicycle; corner studies need a motorcycle file",
                ctx.variants[ctx.selected[at]].label
            ))),
        }
    }

    fn compute(plan: &Plan, model: &&MotorcycleModel, _: &Variant) -> Result<Outcome, Failure> {
        let families = turn_families(model, &plan.turns, &plan.speeds);
        Ok(Outcome {
            families: families.into_iter().map(Family::from).collect(),
        })
    }

    fn warnings(v: &Variant, o: &Outcome) -> Vec<String> {
        o.families
            .iter()
            .filter_map(|fam| {
                fam.stopped.as_ref().map(|stop| {
                    format!(
                        "variant `{}`, {}: the curve stops: {}",
                        v.label,
                        describe(Some(fam.turn)),
                        stop.reason
                    )
                })
            })
            .collect()
    }

    fn write_csv(o: &Outcome, w: &mut dyn std::io::Write) -> anyhow::Result<()> {
        let turns: Vec<&[SteadyTurn]> = o.families.iter().map(|f| &f.turns[..]).collect();
        super::super::corner_cmd::write_csv(&turns, w)
    }

    fn report(ctx: &Context, plan: &Plan, outcomes: &[Outcome]) -> Result<Report, Failure> {
        report(ctx, plan, outcomes)
    }
}

/// The report phase of a corner study: the torque table at the report speeds, what changed
/// most, the figures.
fn report(ctx: &Context, plan: &Plan, outcomes: &[Outcome]) -> Result<Report, Failure> {
    let speeds = &plan.speeds[..];
    let turns = &plan.turns;
    let variants = ctx.variants;
    let f = ctx.file;
    let families: Vec<&[Family]> = outcomes.iter().map(|o| &o.families[..]).collect();
    let (lo, hi) = (speeds[0], speeds[speeds.len() - 1]);
    let report_speeds = f
        .report_speeds
        .clone()
        .unwrap_or_else(|| vec![lo, 0.5 * (lo + hi), hi]);
    // the torque at a speed: the solved turn there, else linear between its neighbours
    let torque_at = |fam: &Family, v: f64| -> Option<f64> {
        let t = &fam.turns;
        let k = t.partition_point(|x| x.speed < v - 1e-9);
        let exact = t.get(k).filter(|x| (x.speed - v).abs() <= 1e-9);
        if let Some(x) = exact {
            return Some(x.steer_torque);
        }
        let (a, b) = (t.get(k.checked_sub(1)?)?, t.get(k)?);
        let w = (v - a.speed) / (b.speed - a.speed);
        Some(a.steer_torque + w * (b.steer_torque - a.steer_torque))
    };
    let mut md = String::new();
    let _ = writeln!(md, "# {}\n", f.name);
    let _ = writeln!(
        md,
        "Steady turns of `{}` at {} m/s, {} variants: steer torque (N m; < 0 in a left turn \
         is counter-steering).\n",
        ctx.vehicle_name()?.display(),
        f.speeds.as_deref().unwrap_or_default(),
        variants.len()
    );
    let mut head = vec!["variant".to_string()];
    for t in turns {
        for v in &report_speeds {
            head.push(format!("{} at {v} m/s", describe(Some(*t))));
        }
    }
    let rows: Vec<(String, Vec<String>)> = variants
        .iter()
        .zip(&families)
        .map(|(v, fams)| {
            let cells = fams
                .iter()
                .flat_map(|fam| {
                    report_speeds.iter().map(move |s| {
                        torque_at(fam, *s)
                            .map_or("— (no steady turn)".into(), |x| format!("{x:.3}"))
                    })
                })
                .collect();
            (v.label.clone(), cells)
        })
        .collect();
    let table = Table { head, rows };
    md.push_str(&table.markdown());
    let _ = writeln!(md, "\nWhat changed most:\n");
    for (k, t) in turns.iter().enumerate() {
        for s in &report_speeds {
            let values: Vec<(f64, &str)> = families
                .iter()
                .zip(variants)
                .filter_map(|(fams, v)| torque_at(&fams[k], *s).map(|x| (x, v.label.as_str())))
                .collect();
            if let Some((lo, hi)) = extremes(&values) {
                let _ = writeln!(
                    md,
                    "- {} at {s} m/s: {:.3} N m ({}) to {:.3} N m ({}), a spread of {:.3} N m",
                    describe(Some(*t)),
                    lo.0,
                    lo.1,
                    hi.0,
                    hi.1,
                    hi.0 - lo.0
                );
            }
        }
    }
    let curves: Vec<wobble::plot::CorneringCurve> = variants
        .iter()
        .zip(&families)
        .flat_map(|(v, fams)| {
            fams.iter()
                .filter(|fam| !fam.turns.is_empty())
                .map(move |fam| {
                    let label = format!("{}, {}", v.label, describe(Some(fam.turn)));
                    super::super::corner_cmd::curve(label, &fam.turns)
                })
        })
        .collect();
    let mut written = Vec::new();
    for (stem, fig) in wobble::plot::cornering_figures(&f.name, "per variant", &curves) {
        let paths = wobble::plot::render(&fig, ctx.dir, &stem).map_err(Failure::analysis)?;
        // the torque figure first: the one the report shows
        if stem == "steer-torque" {
            written.splice(0..0, paths);
        } else {
            written.extend(paths);
        }
    }
    Ok(Report {
        summary: md,
        table: ("Steer torque (N m)".into(), table),
        figure_heading: "Steer torque over speed".into(),
        figures: written,
        data_files: variants.len(),
    })
}
