//! `wobble diagnose` and `wobble fit`: which effect of the catalog explains the measurements,
//! and a vehicle file with it.

use std::path::{Path, PathBuf};

use anyhow::anyhow;
use clap::Args;
use wobble::analysis::compare::{compare_vehicle, Comparison};
use wobble::analysis::diagnose::{
    diagnose, fit_effect, Candidate, DiagnoseError, Diagnosis, Tolerance,
};
use wobble::measurement::Measurements;
use wobble::plot::{write_comparison, write_ledger, LedgerStep, ModelVariant};
use wobble::vehicle::effects;

use super::compare_cmd::{compare_failure, figure_curves, read_measurements, say_written};
use super::files::{check_directory, Output};
use super::output::say;
use super::vehicle_analysis::VehicleArgs;
use super::Failure;

/// Arguments of `wobble diagnose`.
///
/// Fits the primary parameter of every effect of the catalog for the vehicle's form (or those
/// of `--effects`) to the measurements, one at a time, and ranks them by ΔAICc; also gives
/// ΔBIC, a likelihood-ratio p-value corrected for the number of candidates, χ² on held-out
/// speeds, a 95 % profile-likelihood interval, a discrepancy decoy (a straight line in speed
/// per mode: "no candidate explains this") and the pairs the data cannot tell apart. Method:
/// the module docs of `analysis::diagnose`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct DiagnoseArgs {
    /// The vehicle; `--json` prints `{baseline: {chi2, n}, candidates: [{effect, parameters,
    /// ci95, chi2, n, error_reduction, delta_aicc, delta_bic, p_value, significant, held_out}],
    /// skipped, selected: [{effect, parameters, chi2, set}], discrepancy: {flag, detail, chi2,
    /// delta_aicc}, ambiguous}`, candidates best first.
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Measurement file (docs/measurements.md).
    pub measured: PathBuf,
    /// The candidate effects (comma-separated names of `wobble effects`); all by default.
    #[arg(long, value_delimiter = ',', value_name = "NAME,…")]
    pub effects: Vec<String>,
    /// Add up to N effects one at a time, each while the best remaining one is significant.
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub steps: usize,
    /// A tolerance of the vehicle as built (repeatable): `KEY=DELTA` in the key's unit or
    /// `KEY=P%` of its value (`bodies.rider.mass=3%`, `bodies.rider.cg.2=0.01`); its effect on
    /// the predictions joins the measurement noise as a correlated error, so that a machine
    /// a little off its drawing is not blamed on an effect.
    #[arg(long = "tolerance", value_name = "KEY=DELTA")]
    pub tolerances: Vec<String>,
    /// Write the figures (PNG and SVG) into this directory: `diagnose-ledger` (χ²/n and the
    /// RMS whitened residual per mode and quantity at every step: the vehicle as given, then
    /// each effect added; without a step, the best candidate) and per measured mode
    /// `diagnose-MODE[-TURN]` (the measured points over the model of every step, residuals
    /// before and after).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

/// The tolerances `texts` (`KEY=DELTA` or `KEY=P%`, as `--tolerance` takes them) of the
/// vehicle file `vehicle` with the overrides `set` (a share is of the value there).
pub fn tolerances(
    texts: &[String],
    vehicle: &Path,
    set: &[String],
) -> Result<Vec<Tolerance>, Failure> {
    texts
        .iter()
        .map(|t| Tolerance::parse(t, vehicle, set).map_err(diagnose_failure))
        .collect()
}

/// The failure of a diagnosis: a bad vehicle, effect name or tolerance is bad input, else
/// analysis.
pub fn diagnose_failure(e: DiagnoseError) -> Failure {
    match e {
        DiagnoseError::Compare(e) => compare_failure(e),
        DiagnoseError::Effect(_) => Failure::input(e),
        DiagnoseError::NothingPaired => Failure::analysis(e),
    }
}

/// Runs `wobble diagnose`.
pub fn run(args: DiagnoseArgs) -> Result<(), Failure> {
    if let Some(dir) = &args.plot {
        check_directory(dir).map_err(Failure::input)?;
    }
    let measurements = read_measurements(&args.measured)?;
    let loaded = args.vehicle.load()?;
    let tolerances = tolerances(&args.tolerances, &args.vehicle.vehicle, &args.vehicle.set)?;
    let d = diagnose(
        &args.vehicle.vehicle,
        &args.vehicle.set,
        &measurements,
        &args.effects,
        args.steps,
        &tolerances,
    )
    .map_err(diagnose_failure)?;
    let written = match &args.plot {
        Some(dir) => {
            let v = &args.vehicle;
            ledger(
                &v.vehicle,
                &v.set,
                args.steps,
                loaded.name(),
                &measurements,
                &d,
            )?
            .write(&v.vehicle, dir, "diagnose", loaded.name(), &measurements)?
        }
        None => Vec::new(),
    };
    if args.vehicle.json {
        let text = serde_json::to_string_pretty(&d).map_err(Failure::analysis)?;
        say!("{text}");
    } else {
        table(&args, &d);
    }
    say_written(&written);
    Ok(())
}

/// One column of the figures: a label, χ² as the diagnosis takes it, the comparison and the
/// `--set` overrides of the vehicle at that step.
struct Column {
    label: String,
    chi2: f64,
    comparison: Comparison,
    set: Vec<String>,
}

/// What the figures of a diagnosis draw: the vehicle as given, then each step (or, without a
/// step, the best candidate), with the ledger's title and its note of the fitted values.
pub struct Ledger {
    /// Title of the ledger.
    pub title: String,
    /// The fitted values, for under the title.
    pub subtitle: String,
    columns: Vec<Column>,
}

impl Ledger {
    /// The ledger's columns, for [`wobble::plot::ledger_panels`].
    pub fn steps(&self) -> Vec<LedgerStep<'_>> {
        self.columns
            .iter()
            .map(|c| LedgerStep {
                label: &c.label,
                chi2: c.chi2,
                comparison: &c.comparison,
            })
            .collect()
    }

    /// Writes the figures of `diagnose --plot DIR` into `dir`: `<prefix>-ledger` and per
    /// measured mode `<prefix>-MODE[-TURN]` (the model of every column of the vehicle file
    /// `vehicle` against the measurements; `name` in the titles); returns the files written.
    pub fn write(
        &self,
        vehicle: &Path,
        dir: &Path,
        prefix: &str,
        name: &str,
        measurements: &Measurements,
    ) -> Result<Vec<PathBuf>, Failure> {
        let mut written = write_ledger(
            dir,
            &format!("{prefix}-ledger"),
            &self.title,
            &self.subtitle,
            &self.steps(),
        )
        .map_err(Failure::analysis)?;
        let curves = self
            .columns
            .iter()
            .map(|c| figure_curves(vehicle, &c.set, measurements))
            .collect::<Result<Vec<_>, _>>()?;
        let variants: Vec<ModelVariant<'_>> = self
            .columns
            .iter()
            .zip(&curves)
            .map(|(c, curves)| ModelVariant {
                label: &c.label,
                comparison: &c.comparison,
                curves,
            })
            .collect();
        written.extend(
            write_comparison(dir, prefix, name, measurements, &variants)
                .map_err(Failure::analysis)?,
        );
        Ok(written)
    }
}

/// The ledger of the diagnosis `d` of the vehicle file `vehicle` with the overrides `set`
/// against `measurements`, asked for `steps` steps; `name` heads the title.
pub fn ledger(
    vehicle: &Path,
    set: &[String],
    steps: usize,
    name: &str,
    measurements: &Measurements,
    d: &Diagnosis,
) -> Result<Ledger, Failure> {
    let base = compare_vehicle(vehicle, set, measurements).map_err(compare_failure)?;
    let mut columns = vec![Column {
        label: "baseline".into(),
        chi2: d.baseline.chi2,
        comparison: base,
        set: set.to_vec(),
    }];
    let mut fitted = Vec::new();
    for s in &d.selected {
        let mut step_set = columns.last().map_or_else(Vec::new, |c| c.set.clone());
        step_set.push(s.set.clone());
        fitted.push(format!(
            "+ {}: {}",
            s.effect,
            values(s.effect, &s.parameters)
        ));
        columns.push(Column {
            label: format!("+ {}", s.effect),
            chi2: s.chi2,
            comparison: s.comparison.clone(),
            set: step_set,
        });
    }
    let title = if d.selected.is_empty() {
        let why = if steps == 0 {
            "--steps 0"
        } else if d.discrepancy.flag {
            "the discrepancy is flagged"
        } else {
            "no candidate is significant"
        };
        match d.candidates.first() {
            Some(best) => {
                let mut best_set = set.to_vec();
                best_set.extend(best.parameters.iter().map(|(key, value)| {
                    // as diagnose writes a step's override
                    format!("effects.{}.{key}={value:e}", best.effect)
                }));
                fitted.push(format!(
                    "best candidate {}: {}",
                    best.effect,
                    values(best.effect, &best.parameters)
                ));
                columns.push(Column {
                    label: format!("best: {} (not added)", best.effect),
                    chi2: best.chi2,
                    comparison: best.comparison.clone(),
                    set: best_set,
                });
                format!("{name}: baseline and the best candidate, no step taken ({why})")
            }
            None => format!("{name}: the baseline, no candidate fitted"),
        }
    } else {
        if d.selected.len() < steps {
            fitted.push(format!(
                "stopped after {} of {} steps",
                d.selected.len(),
                steps
            ));
        }
        format!("{name}: the error ledger of diagnose --steps {steps}")
    };
    Ok(Ledger {
        title,
        subtitle: fitted.join("; "),
        columns,
    })
}

/// `key = value unit` of fitted parameters.
pub fn values(effect: &str, parameters: &std::collections::BTreeMap<&'static str, f64>) -> String {
    parameters
        .iter()
        .map(|(k, v)| format!("{k} = {} {}", short(*v), unit(effect, k)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `name = value unit` of a candidate's parameters.
pub fn parameters(c: &Candidate) -> String {
    values(c.effect, &c.parameters)
}

/// The unit of the parameter `key` of `effect` (empty for an unknown one).
pub fn unit(effect: &str, key: &str) -> &'static str {
    effects::find(effect)
        .and_then(|e| e.parameters.iter().find(|p| p.name == key))
        .map_or("", |p| p.unit)
}

/// A number in 4 significant digits.
pub fn short(x: f64) -> String {
    if x.is_infinite() {
        "inf".into()
    } else if x != 0.0 && (x.abs() >= 1e5 || x.abs() < 1e-3) {
        format!("{x:.3e}")
    } else {
        format!("{:.4}", x)
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    }
}

/// The 95 % interval of a candidate's (first) parameter, `[lo, hi]` (empty without one).
pub fn interval(c: &Candidate) -> String {
    c.ci95.values().next().map_or(String::new(), |[lo, hi]| {
        format!("[{}, {}]", short(*lo), short(*hi))
    })
}

fn table(args: &DiagnoseArgs, d: &Diagnosis) {
    say!(
        "{} against {}: baseline chi2 {:.2} for {} quantities",
        args.vehicle.vehicle.display(),
        args.measured.display(),
        d.baseline.chi2,
        d.baseline.n
    );
    say!("");
    say!(
        "{:<16} {:<36} {:>24} {:>10} {:>9} {:>10} {:>10} {:>9}  {:<5} held out (base → fit)",
        "candidate",
        "fitted",
        "95 % interval",
        "chi2",
        "reduced",
        "ΔAICc",
        "ΔBIC",
        "p (corr)",
        "sig"
    );
    for c in &d.candidates {
        let interval = interval(c);
        say!(
            "{:<16} {:<36} {:>24} {:>10.2} {:>8.1}% {:>10.1} {:>10.1} {:>9.1e}  {:<5} {:.1} → {:.1}",
            c.effect,
            parameters(c),
            interval,
            c.chi2,
            100.0 * c.error_reduction,
            c.delta_aicc,
            c.delta_bic,
            c.p_value,
            if c.significant { "yes" } else { "no" },
            c.held_out[0],
            c.held_out[1]
        );
    }
    for (effect, why) in &d.skipped {
        say!("{effect:<16} not fitted: {why}");
    }
    say!("");
    say!(
        "discrepancy: {}{}",
        if d.discrepancy.flag { "FLAGGED: " } else { "" },
        d.discrepancy.detail
    );
    for a in &d.ambiguous {
        say!("ambiguous: {a}");
    }
    if !d.selected.is_empty() {
        say!("");
        say!("added one at a time (--steps):");
        let mut chi2 = d.baseline.chi2;
        for s in &d.selected {
            say!(
                "  + {:<16} chi2 {:.2} → {:.2}   (--set {})",
                s.effect,
                chi2,
                s.chi2,
                s.set
            );
            chi2 = s.chi2;
        }
    }
}

/// Arguments of `wobble fit`.
///
/// Fits the primary parameter of one effect to the measurements (as `diagnose` does), reports
/// the error before and after, and with `--out` writes the vehicle file with an
/// `[effects.NAME]` table holding the fitted value (a comment says from which data).
/// `wobble compare NEW.toml MEASURED.csv` then shows the fall.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct FitArgs {
    /// The vehicle; `--json` prints `{baseline: {chi2, n}, candidate: {…as in diagnose}}`.
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Measurement file (docs/measurements.md).
    pub measured: PathBuf,
    /// The effect to fit (a name of `wobble effects`).
    #[arg(long)]
    pub effect: String,
    /// Write the vehicle file with the fitted effect here (`-`: standard output).
    #[arg(long, value_name = "NEW.toml")]
    pub out: Option<PathBuf>,
    /// A tolerance of the vehicle as built (repeatable), as for `diagnose`.
    #[arg(long = "tolerance", value_name = "KEY=DELTA")]
    pub tolerances: Vec<String>,
}

/// The vehicle file's `text` written at `out` instead of `from`: where the directories differ,
/// the relative paths of its `file = "…"` keys (the tyre files) are rewritten relative to the
/// new file's directory, so the new file finds the same tyres (and a repository stays movable).
fn relocated(text: &str, from: &std::path::Path, out: &Output) -> String {
    let Output::File(to) = out else {
        return text.to_string();
    };
    let dir = |p: &std::path::Path| {
        p.parent()
            .map(|d| {
                if d.as_os_str().is_empty() {
                    std::path::Path::new(".")
                } else {
                    d
                }
            })
            .and_then(|d| d.canonicalize().ok())
    };
    let (Some(source), Some(target)) = (dir(from), dir(to)) else {
        return text.to_string();
    };
    if source == target {
        return text.to_string();
    }
    text.lines()
        .map(|line| {
            let trimmed = line.trim_start();
            let Some(rest) = trimmed.strip_prefix("file") else {
                return line.to_string();
            };
            let Some(quoted) = rest.trim_start().strip_prefix('=').map(str::trim_start) else {
                return line.to_string();
            };
            let Some(inner) = quoted.strip_prefix('"').and_then(|q| q.split_once('"')) else {
                return line.to_string();
            };
            let (path, tail) = inner;
            if std::path::Path::new(path).is_absolute() {
                return line.to_string();
            }
            let Ok(tyre) = source.join(path).canonicalize() else {
                return line.to_string(); // a missing file: left for the loader to report
            };
            let indent = &line[..line.len() - trimmed.len()];
            format!(
                "{indent}file = \"{}\"{tail}",
                relative(&tyre, &target).display()
            )
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// `path` relative to the directory `base` (both canonical): `../` for each of `base`'s
/// components below their common prefix, then the rest of `path`.
fn relative(path: &std::path::Path, base: &std::path::Path) -> PathBuf {
    let common = path
        .components()
        .zip(base.components())
        .take_while(|(a, b)| a == b)
        .count();
    let mut out = PathBuf::new();
    for _ in base.components().skip(common) {
        out.push("..");
    }
    for c in path.components().skip(common) {
        out.push(c);
    }
    out
}

/// The vehicle file's `text` with the fitted `parameters` of `effect`, after the comment
/// `note`: in its `[effects.NAME]` table where the file has one (a fitted key's line replaced,
/// the old line kept as a comment; a key the table lacks added under the header), else in a
/// new table at the end. Line-based, so every other line and comment stays as written.
fn with_fitted(
    text: &str,
    effect: &str,
    parameters: &std::collections::BTreeMap<&'static str, f64>,
    note: &str,
) -> String {
    let header = format!("[effects.{effect}]");
    let is_header = |l: &str| {
        l.trim_start()
            .strip_prefix(&header)
            .is_some_and(|rest| rest.trim_start().is_empty() || rest.trim_start().starts_with('#'))
    };
    let lines: Vec<&str> = text.trim_end().lines().collect();
    let Some(start) = lines.iter().position(|l| is_header(l)) else {
        let mut body = text.trim_end().to_string();
        body.push_str(&format!("\n\n{note}\n{header}\n"));
        for (k, v) in parameters {
            body.push_str(&format!("{k} = {v:e}\n"));
        }
        return body;
    };
    let end = lines[start + 1..]
        .iter()
        .position(|l| l.trim_start().starts_with('['))
        .map_or(lines.len(), |k| start + 1 + k);
    let key_of = |l: &str| {
        l.split_once('=')
            .map(|(k, _)| k.trim().to_string())
            .filter(|k| !k.starts_with('#'))
    };
    let mut out: Vec<String> = lines[..start].iter().map(|l| l.to_string()).collect();
    out.push(note.to_string());
    out.push(lines[start].to_string());
    let in_table = |k: &str| {
        lines[start + 1..end]
            .iter()
            .any(|l| key_of(l).as_deref() == Some(k))
    };
    for (k, v) in parameters.iter().filter(|(k, _)| !in_table(k)) {
        out.push(format!("{k} = {v:e}"));
    }
    for l in &lines[start + 1..end] {
        match key_of(l).and_then(|k| parameters.get_key_value(k.as_str())) {
            Some((k, v)) => {
                out.push(format!("# before the fit: {}", l.trim()));
                out.push(format!("{k} = {v:e}"));
            }
            None => out.push(l.to_string()),
        }
    }
    out.extend(lines[end..].iter().map(|l| l.to_string()));
    out.join("\n") + "\n"
}

/// Runs `wobble fit`.
pub fn run_fit(args: FitArgs) -> Result<(), Failure> {
    let out = match &args.out {
        Some(path) => {
            if !args.vehicle.set.is_empty() {
                return Err(Failure::input(anyhow!(
                    "--out writes the vehicle file as it is plus the fitted effect; the --set \
                     overrides ({}) would not be in it: put them into the file first",
                    args.vehicle.set.join(", ")
                )));
            }
            Some(Output::check(path).map_err(Failure::input)?)
        }
        None => None,
    };
    let text = std::fs::read_to_string(&args.vehicle.vehicle)
        .map_err(|e| Failure::input(anyhow!("{}: {e}", args.vehicle.vehicle.display())))?;
    let measurements = read_measurements(&args.measured)?;
    args.vehicle.load()?;
    let tolerances = tolerances(&args.tolerances, &args.vehicle.vehicle, &args.vehicle.set)?;
    let (baseline, c) = fit_effect(
        &args.vehicle.vehicle,
        &args.vehicle.set,
        &measurements,
        &args.effect,
        &tolerances,
    )
    .map_err(diagnose_failure)?;
    if args.vehicle.json {
        #[derive(serde::Serialize)]
        struct Report<'a> {
            baseline: wobble::analysis::diagnose::Fitness,
            candidate: &'a Candidate,
        }
        let report = Report {
            baseline,
            candidate: &c,
        };
        let json = serde_json::to_string_pretty(&report).map_err(Failure::analysis)?;
        say!("{json}");
    } else {
        say!(
            "{} against {}: {} fitted, {}",
            args.vehicle.vehicle.display(),
            args.measured.display(),
            c.effect,
            parameters(&c)
        );
        for (k, [lo, hi]) in &c.ci95 {
            say!("  95 % interval of {k}: [{}, {}]", short(*lo), short(*hi));
        }
        say!(
            "  chi2 {:.2} → {:.2} for {} quantities (chi2/dof {:.3} → {:.3}); ΔAICc {:.1}, \
             p (likelihood ratio) {:.1e}",
            baseline.chi2,
            c.chi2,
            c.n,
            baseline.chi2 / baseline.n as f64,
            c.chi2 / (c.n.saturating_sub(1)).max(1) as f64,
            c.delta_aicc,
            c.p_value
        );
    }
    if let Some(out) = out {
        let note = format!(
            "# wobble fit: {} fitted to {} (chi2 {:.2} -> {:.2} for {} quantities; 95 % interval {})",
            args.effect,
            args.measured.display(),
            baseline.chi2,
            c.chi2,
            c.n,
            c.ci95
                .iter()
                .map(|(k, [lo, hi])| format!("{k} [{lo:e}, {hi:e}]"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        let relocated = relocated(&text, &args.vehicle.vehicle, &out);
        let body = with_fitted(&relocated, &args.effect, &c.parameters, &note);
        out.write(|w| Ok(w.write_all(body.as_bytes())?))
            .map_err(Failure::analysis)?;
        eprintln!("wrote {out}");
    }
    Ok(())
}
