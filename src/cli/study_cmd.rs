//! `wobble study FILE.toml [--out DIR]`: one command for a speed sweep over variants of a
//! vehicle (docs/studies.md). Today the `sweep` kind: every variant (a name and `set`
//! overrides; an array value is a grid, one variant per value, several arrays their
//! combinations) is swept in parallel; per-variant CSV, the overlay figure (one colour per
//! variant, one panel per mode), `summary.md` (critical speeds per mode and variant, what moved
//! most) and a self-contained `report.html` (the figure's SVG inline, the tables, the study
//! file).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, Context};
use clap::Args;
use rayon::prelude::*;
use serde::Deserialize;
use wobble::analysis::modes::ModeName;
use wobble::analysis::sweep::Sweep;

use super::files::{check_directory, Output};
use super::output::say;
use super::speeds::parse_speeds;
use super::sweep_cmd::{write_points, SweepTask};
use super::vehicle_analysis::VehicleArgs;
use super::Failure;

/// Arguments of `wobble study`.
#[derive(Debug, Args)]
pub struct StudyArgs {
    /// The study file (TOML; docs/studies.md).
    pub study: PathBuf,
    /// Where the outputs go (default: the study's `out`, else `plots/<study file stem>`).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// The study file as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct StudyFile {
    /// Title.
    name: String,
    /// `sweep` (the only kind so far).
    kind: String,
    /// The vehicle file, relative to the study file.
    vehicle: PathBuf,
    /// `START:STOP:STEP` or a list, m/s.
    speeds: String,
    /// Modes to draw (default weave, wobble, capsize).
    modes: Option<Vec<String>>,
    /// Output directory, relative to the current directory.
    out: Option<PathBuf>,
    /// The variants.
    variant: Vec<VariantTable>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct VariantTable {
    name: String,
    #[serde(default)]
    set: BTreeMap<String, toml::Value>,
}

/// A variant after the grids are expanded: its label and its `--set` overrides.
#[derive(Debug, Clone, PartialEq)]
struct Variant {
    label: String,
    set: Vec<String>,
}

/// The variants of `tables`: an array value of `set` is a grid (one variant per value; several
/// arrays, every combination, in the order of the keys).
fn expand(tables: &[VariantTable]) -> Result<Vec<Variant>, String> {
    let mut out = Vec::new();
    for t in tables {
        let mut partial = vec![(Vec::<String>::new(), Vec::<String>::new())];
        for (key, value) in &t.set {
            let values: Vec<&toml::Value> = match value {
                toml::Value::Array(items) if items.is_empty() => {
                    return Err(format!("variant `{}`: `{key}` is an empty grid", t.name))
                }
                toml::Value::Array(items) => items.iter().collect(),
                other => vec![other],
            };
            let grid = matches!(value, toml::Value::Array(_));
            let mut next = Vec::new();
            for (sets, labels) in &partial {
                for v in &values {
                    let mut sets = sets.clone();
                    sets.push(format!("{key}={v}"));
                    let mut labels = labels.clone();
                    if grid {
                        labels.push(format!("{}={v}", key.rsplit('.').next().unwrap_or(key)));
                    }
                    next.push((sets, labels));
                }
            }
            partial = next;
        }
        for (set, labels) in partial {
            let label = if labels.is_empty() {
                t.name.clone()
            } else {
                format!("{} {}", t.name, labels.join(" "))
            };
            out.push(Variant { label, set });
        }
    }
    let mut seen = std::collections::BTreeSet::new();
    for v in &out {
        if !seen.insert(v.label.clone()) {
            return Err(format!("two variants are called `{}`", v.label));
        }
    }
    Ok(out)
}

/// A file name for a variant label.
fn slug(label: &str) -> String {
    label
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '.' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// Runs `wobble study`.
pub fn run(args: StudyArgs) -> Result<(), Failure> {
    let text = std::fs::read_to_string(&args.study)
        .with_context(|| format!("{}: cannot read the study file", args.study.display()))
        .map_err(Failure::input)?;
    let file: StudyFile = toml::from_str(&text)
        .map_err(|e| Failure::input(anyhow!("{}: {e}", args.study.display())))?;
    if file.kind != "sweep" {
        return Err(Failure::input(anyhow!(
            "{}: kind = \"{}\": this version runs `sweep` studies (corner, simulate, tyre, \
             compare and diagnose studies are not in yet)",
            args.study.display(),
            file.kind
        )));
    }
    let speeds = parse_speeds(&file.speeds)
        .map_err(|e| Failure::input(anyhow!("{}: speeds: {e}", args.study.display())))?;
    let modes: Vec<ModeName> = match &file.modes {
        None => vec![ModeName::Weave, ModeName::Wobble, ModeName::Capsize],
        Some(names) => names
            .iter()
            .map(|n| {
                ModeName::ALL
                    .iter()
                    .copied()
                    .find(|m| m.as_str() == n)
                    .ok_or_else(|| {
                        Failure::input(anyhow!(
                            "{}: modes: unknown mode `{n}`",
                            args.study.display()
                        ))
                    })
            })
            .collect::<Result<_, _>>()?,
    };
    let variants = expand(&file.variant)
        .map_err(|e| Failure::input(anyhow!("{}: {e}", args.study.display())))?;
    if variants.is_empty() {
        return Err(Failure::input(anyhow!(
            "{}: no [[variant]]: a study needs at least one",
            args.study.display()
        )));
    }
    let base = args.study.parent().unwrap_or(Path::new("."));
    let vehicle = base.join(&file.vehicle);
    let stem = args
        .study
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "study".into());
    let dir = args
        .out
        .clone()
        .or(file.out.clone())
        .unwrap_or_else(|| PathBuf::from("plots").join(&stem));
    std::fs::create_dir_all(&dir)
        .with_context(|| format!("cannot create {}", dir.display()))
        .map_err(Failure::input)?;
    check_directory(&dir).map_err(Failure::input)?;

    // every variant loads before any runs: a bad override is bad input, nothing written
    let loaded = variants
        .iter()
        .map(|v| {
            VehicleArgs {
                vehicle: vehicle.clone(),
                set: v.set.clone(),
                json: false,
            }
            .load()
            .map_err(|f| Failure {
                error: f.error.context(format!("variant `{}`", v.label)),
                code: f.code,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let bar = if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        indicatif::ProgressBar::new(variants.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let sweeps: Vec<Sweep> = loaded
        .par_iter()
        .map(|l| {
            let s = l.with_speed_model(None, SweepTask { speeds: &speeds.0 });
            bar.inc(1);
            s
        })
        .collect::<Result<_, _>>()?;
    bar.finish_and_clear();

    let mut written = Vec::new();
    for (v, s) in variants.iter().zip(&sweeps) {
        let out = Output::File(dir.join(format!("{}.csv", slug(&v.label))));
        out.write(|w| write_points(s, "", w))
            .map_err(Failure::analysis)?;
        written.push(out.to_string());
        for f in &s.failures {
            eprintln!(
                "warning: variant `{}`: left out {} m/s: {}",
                v.label, f.speed, f.reason
            );
        }
    }
    let labelled: Vec<(String, &Sweep)> = variants
        .iter()
        .zip(&sweeps)
        .map(|(v, s)| (v.label.clone(), s))
        .collect();
    let figures = wobble::plot::write_variants(
        &dir,
        "overlay",
        &file.name,
        &format!("{} variants of {}", variants.len(), file.vehicle.display()),
        &labelled,
        &modes,
    )
    .map_err(Failure::analysis)?;
    let table = critical_table(&labelled, &modes);
    let moved = what_moved(&labelled, &modes);
    let summary = summary_markdown(
        &file.name,
        &file.vehicle,
        &file.speeds,
        &table,
        &moved,
        &modes,
    );
    Output::File(dir.join("summary.md"))
        .write(|w| Ok(w.write_all(summary.as_bytes())?))
        .map_err(Failure::analysis)?;
    let svg = figures
        .iter()
        .find(|p| p.extension().is_some_and(|e| e == "svg"))
        .map(std::fs::read_to_string)
        .transpose()
        .map_err(|e| Failure::analysis(anyhow!("reading the overlay figure: {e}")))?
        .unwrap_or_default();
    let html = report_html(&file.name, &summary_table_html(&table, &modes), &svg, &text);
    Output::File(dir.join("report.html"))
        .write(|w| Ok(w.write_all(html.as_bytes())?))
        .map_err(Failure::analysis)?;
    say!("{summary}");
    say!(
        "wrote {} CSV files, {} figure files, summary.md and report.html into {}",
        written.len(),
        figures.len(),
        dir.display()
    );
    Ok(())
}

/// Per variant and mode: its critical speeds in words (`unstable above 41.2`, `stable above
/// 6.1`, `stable`/`unstable` throughout, `—` where the mode is not found).
fn critical_table(variants: &[(String, &Sweep)], modes: &[ModeName]) -> Vec<(String, Vec<String>)> {
    variants
        .iter()
        .map(|(label, s)| {
            let cells = modes
                .iter()
                .map(|&m| {
                    let crossings: Vec<String> = s
                        .critical
                        .iter()
                        .filter(|c| c.mode == m)
                        .map(|c| {
                            format!(
                                "{} above {:.2} m/s",
                                if c.unstable_above {
                                    "unstable"
                                } else {
                                    "stable"
                                },
                                c.speed
                            )
                        })
                        .collect();
                    if !crossings.is_empty() {
                        return crossings.join(", ");
                    }
                    let reals = finite_real_parts(s, m);
                    let unstable: Vec<&(f64, f64)> =
                        reals.iter().filter(|(_, re)| *re >= 0.0).collect();
                    match (reals.is_empty(), unstable.first(), unstable.last()) {
                        (true, _, _) => "—".into(),
                        (false, None, _) => "stable throughout".into(),
                        _ if unstable.len() == reals.len() => "unstable throughout".into(),
                        (false, Some(a), Some(b)) => format!(
                            "unstable at {:.2}–{:.2} m/s (Re λ up to {:.3} 1/s)",
                            a.0,
                            b.0,
                            unstable.iter().map(|p| p.1).fold(0.0, f64::max)
                        ),
                        _ => unreachable!("a first implies a last"),
                    }
                })
                .collect();
            (label.clone(), cells)
        })
        .collect()
}

fn summary_markdown(
    name: &str,
    vehicle: &Path,
    speeds: &str,
    table: &[(String, Vec<String>)],
    moved: &[String],
    modes: &[ModeName],
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# {name}\n");
    let _ = writeln!(
        s,
        "Speed sweep of `{}` at {speeds} m/s, {} variants.\n",
        vehicle.display(),
        table.len()
    );
    let names: Vec<&str> = modes.iter().map(|m| m.as_str()).collect();
    let _ = writeln!(s, "| variant | {} |", names.join(" | "));
    let _ = writeln!(s, "|---|{}", "---|".repeat(modes.len()));
    for (label, cells) in table {
        let _ = writeln!(s, "| {label} | {} |", cells.join(" | "));
    }
    let _ = writeln!(s, "\nWhat moved:\n");
    for line in moved {
        let _ = writeln!(s, "- {line}");
    }
    s
}

/// Per mode, how its critical speeds move across the variants, in words: for each kind of
/// crossing (onset of instability, return to stability) the lowest and highest speed and their
/// variants, and the variants unstable throughout the range.
fn what_moved(variants: &[(String, &Sweep)], modes: &[ModeName]) -> Vec<String> {
    modes
        .iter()
        .map(|&m| {
            let mut parts = Vec::new();
            for (unstable_above, words) in [(true, "turns unstable"), (false, "turns stable")] {
                let at: Vec<(f64, &str)> = variants
                    .iter()
                    .filter_map(|(label, s)| {
                        s.critical
                            .iter()
                            .find(|c| c.mode == m && c.unstable_above == unstable_above)
                            .map(|c| (c.speed, label.as_str()))
                    })
                    .collect();
                let lo = at.iter().min_by(|a, b| a.0.total_cmp(&b.0));
                let hi = at.iter().max_by(|a, b| a.0.total_cmp(&b.0));
                if let (Some(lo), Some(hi)) = (lo, hi) {
                    parts.push(format!(
                        "{words} at {:.2} m/s ({}) to {:.2} m/s ({}) in {} of {} variants",
                        lo.0,
                        lo.1,
                        hi.0,
                        hi.1,
                        at.len(),
                        variants.len()
                    ));
                }
            }
            let throughout: Vec<&str> = variants
                .iter()
                .filter(|(_, s)| {
                    let reals = finite_real_parts(s, m);
                    !reals.is_empty() && reals.iter().all(|(_, re)| *re >= 0.0)
                })
                .map(|(label, _)| label.as_str())
                .collect();
            if !throughout.is_empty() {
                parts.push(format!("unstable throughout in {}", throughout.join(", ")));
            }
            if parts.is_empty() {
                parts.push("no change of stability in the range in any variant".into());
            }
            format!("{}: {}", m.as_str(), parts.join("; "))
        })
        .collect()
}

/// (speed, Re λ) of `mode` where a root carries the name (the figure's gaps left out).
fn finite_real_parts(sweep: &Sweep, mode: ModeName) -> Vec<(f64, f64)> {
    wobble::plot::mode_real_parts(sweep, mode)
        .into_iter()
        .filter(|(_, re)| re.is_finite())
        .collect()
}

/// `text` with the HTML special characters escaped.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn summary_table_html(table: &[(String, Vec<String>)], modes: &[ModeName]) -> String {
    let mut s = String::from("<table><tr><th>variant</th>");
    for m in modes {
        let _ = write!(s, "<th>{}</th>", m.as_str());
    }
    s.push_str("</tr>");
    for (label, cells) in table {
        let _ = write!(s, "<tr><td>{}</td>", escape(label));
        for c in cells {
            let _ = write!(s, "<td>{}</td>", escape(c));
        }
        s.push_str("</tr>");
    }
    s.push_str("</table>");
    s
}

/// The self-contained report: no scripts, no network, the figure inline.
fn report_html(name: &str, table: &str, svg: &str, study: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>{title}</title><style>body{{font-family:sans-serif;max-width:1100px;margin:2em auto;\
         padding:0 1em;color:#222}}table{{border-collapse:collapse;margin:1em 0}}td,th{{border:1px \
         solid #bbb;padding:4px 8px;text-align:left}}th{{background:#eee}}pre{{background:#f6f6f6;\
         padding:1em;overflow:auto}}figure svg{{max-width:100%;height:auto}}</style></head><body>\
         <h1>{title}</h1><h2>Critical speeds</h2>{table}<h2>Real parts over speed</h2>\
         <figure>{svg}</figure><h2>The study file</h2><pre>{study}</pre></body></html>\n",
        title = escape(name),
        study = escape(study),
    )
}
