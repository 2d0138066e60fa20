//! `wobble study FILE.toml [--out DIR]`: one analysis over variants of a vehicle (or, for a
//! `tyre` study, over tyre files), one command (docs/studies.md). Every variant (a name and
//! `set` overrides; an array value is a grid, one variant per value, several arrays their
//! combinations) runs in parallel; each kind writes its per-variant CSV and figures, and every
//! study a `summary.md` (the key numbers per variant and what changed most) and a
//! self-contained `report.html` (the figure's SVG inline, the table, the study file).
//!
//! Kinds: `sweep` ([`sweep`]), `corner` ([`corner`]), `tyre` ([`tyre`]), `compare`
//! ([`compare`]), `diagnose` ([`diagnose`]), `simulate` ([`simulate`]). The first three run in
//! two phases ([`phased`]: each variant's result, then the files from all of them), so that
//! `--shard I/N` can run part of the variants and `wobble merge` join the parts into the
//! unsplit run's files ([`shard`], docs/scaling.md).

mod compare;
mod corner;
mod diagnose;
mod phased;
mod report;
mod shard;
mod simulate;
mod sweep;
mod tyre;

pub use shard::{merge, MergeArgs};

use std::path::{Path, PathBuf};

use anyhow::{anyhow, Context as _};
use clap::Args;
use serde::Deserialize;
use wobble::analysis::cornering::Turn;

use super::files::check_directory;
use super::speeds::parse_speeds;
use super::vehicle_analysis::{Loaded, VehicleArgs};
use super::Failure;
use wobble::study_file::{toml_error, StudyFile, Variant};

/// Arguments of `wobble study`.
#[derive(Debug, Args)]
pub struct StudyArgs {
    /// The study file (TOML; docs/studies.md).
    pub study: PathBuf,
    /// Where the outputs go (default: the study's `out`, else `plots/<study file stem>`; with
    /// `--shard I/N`, that followed by `-part-I-of-N`).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Run only part I of N (1 ≤ I ≤ N; variant k, counted from 0, is in part k mod N + 1)
    /// and write its results as a part for `wobble merge` (docs/scaling.md).
    #[arg(long, value_name = "I/N", value_parser = shard::Shard::parse)]
    pub shard: Option<shard::Shard>,
}

/// The kinds `--shard` and `wobble merge` take (their compute and report phases are apart:
/// [`phased::Phased`]).
const SHARDED_KINDS: &[&str] = &["sweep", "corner", "tyre"];

/// What a kind gets: the study, its variants, the vehicles they load, where to write.
struct Context<'a> {
    file: &'a StudyFile,
    /// The study file's path (for messages and relative paths).
    study: &'a Path,
    /// The output directory (exists, checked writable).
    dir: &'a Path,
    /// Every variant of the study.
    variants: &'a [Variant],
    /// The indices (into `variants`) of the variants this run computes, ascending: all of them
    /// unless this is a shard, none when merging.
    selected: &'a [usize],
    /// The selected variants' vehicles, loaded (empty for a study without a vehicle).
    loaded: &'a [Loaded],
    /// True in `wobble merge`: the results come from the parts and no input file is read.
    merging: bool,
    bar: &'a indicatif::ProgressBar,
}

impl Context<'_> {
    /// The vehicle of the `at`-th selected variant.
    fn loaded_at(&self, at: usize) -> Result<&Loaded, Failure> {
        self.vehicle_name()?;
        self.loaded.get(at).ok_or_else(|| {
            Failure::analysis(anyhow!(
                "{}: variant {at} has no vehicle loaded",
                self.study.display()
            ))
        })
    }

    /// Bad input in the study file: exit 2 with the file's name.
    fn bad(&self, message: String) -> Failure {
        Failure::input(anyhow!("{}: {message}", self.study.display()))
    }

    /// The `speeds` the kind needs.
    fn speeds(&self) -> Result<Vec<f64>, Failure> {
        let text = self.file.speeds.as_deref().ok_or_else(|| {
            self.bad(format!(
                "a {} study needs `speeds = \"START:STOP:STEP\"` (m/s)",
                self.file.kind
            ))
        })?;
        parse_speeds(text)
            .map(|s| s.0)
            .map_err(|e| self.bad(format!("speeds: {e}")))
    }

    /// The steady turns the study names (`radius`, `lean_deg`), in that order.
    fn turns(&self) -> Vec<Turn> {
        let f = self.file;
        let mut turns: Vec<Turn> = f
            .radius
            .iter()
            .flatten()
            .map(|r| Turn::Radius(*r))
            .collect();
        turns.extend(
            f.lean_deg
                .iter()
                .flatten()
                .map(|d| Turn::Roll(-d.to_radians())),
        );
        turns
    }

    /// The variants' vehicles (a kind that needs them; the study must name a vehicle).
    fn vehicles(&self) -> Result<&[Loaded], Failure> {
        self.vehicle_name()?;
        Ok(self.loaded)
    }

    /// The vehicle file as the study names it.
    fn vehicle_name(&self) -> Result<&Path, Failure> {
        self.file.vehicle.as_deref().ok_or_else(|| {
            self.bad(format!(
                "a {} study needs `vehicle = \"…\"`",
                self.file.kind
            ))
        })
    }

    /// A path of the study file, relative to it.
    fn relative(&self, path: &Path) -> PathBuf {
        beside(self.study, path)
    }

    /// The kind's settings table `[name]` (absent: `T::default()`), read strictly: an
    /// unknown key or a value of the wrong type is bad input naming the table.
    fn settings<T: serde::de::DeserializeOwned + Default>(
        &self,
        table: &Option<toml::Table>,
        name: &str,
    ) -> Result<T, Failure> {
        match table {
            None => Ok(T::default()),
            Some(t) => t.clone().try_into().map_err(|e| {
                // the table alone has lost its lines: read it again from the file's text
                settings_error::<T>(self.study, &self.file.text, name)
                    .map(Failure::input)
                    .unwrap_or_else(|| self.bad(format!("[{name}]: {e}")))
            }),
        }
    }
}

/// Runs `wobble study` (with `--shard`, one part of it).
pub fn run(args: StudyArgs) -> Result<(), Failure> {
    // as every other input: a regular file, UTF-8, at most MAX_DESCRIPTION_BYTES
    let text =
        wobble::input_file::read_text(&args.study, wobble::input_file::MAX_DESCRIPTION_BYTES)
            .with_context(|| format!("{}: cannot read the study file", args.study.display()))
            .map_err(Failure::input)?;
    let (file, variants) = read_study(&args.study, &text)?;
    if args.shard.is_some() && !SHARDED_KINDS.contains(&file.kind.as_str()) {
        return Err(Failure::input(anyhow!(
            "{}: --shard: a {} study cannot be split yet; the kinds that can are {}",
            args.study.display(),
            file.kind,
            SHARDED_KINDS.join(", ")
        )));
    }
    let selected: Vec<usize> = match args.shard {
        Some(shard) => shard.indices(variants.len()),
        None => (0..variants.len()).collect(),
    };
    let stem = args
        .study
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "study".into());
    let dir = match (&args.out, args.shard) {
        (Some(out), _) => out.clone(),
        (None, shard) => {
            let out = file
                .out
                .clone()
                .unwrap_or_else(|| PathBuf::from("plots").join(&stem));
            match shard {
                Some(s) => s.default_dir(&out),
                None => out,
            }
        }
    };
    // a tyre study has no vehicle (it says so if one is named)
    let loaded = match &file.vehicle {
        Some(vehicle) if file.kind != "tyre" => {
            let chosen: Vec<&Variant> = selected.iter().map(|&k| &variants[k]).collect();
            load_variants(&args.study, vehicle, &chosen)?
        }
        _ => Vec::new(),
    };
    let _created = CreatedDir::before_creating(&dir);
    std::fs::create_dir_all(&dir)
        .with_context(|| format!("cannot create {}", dir.display()))
        .map_err(Failure::input)?;
    check_directory(&dir).map_err(Failure::input)?;
    let bar = if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        indicatif::ProgressBar::new(selected.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let ctx = Context {
        file: &file,
        study: &args.study,
        dir: &dir,
        variants: &variants,
        selected: &selected,
        loaded: &loaded,
        merging: false,
        bar: &bar,
    };
    if let Some(shard) = args.shard {
        return match file.kind.as_str() {
            "sweep" => shard::write_part::<sweep::SweepKind>(&ctx, shard, &text),
            "corner" => shard::write_part::<corner::CornerKind>(&ctx, shard, &text),
            "tyre" => shard::write_part::<tyre::TyreKind>(&ctx, shard, &text),
            other => unreachable!("kind `{other}` was checked against SHARDED_KINDS"),
        };
    }
    let report = match file.kind.as_str() {
        "sweep" => unsplit::<sweep::SweepKind>(&ctx)?,
        "corner" => unsplit::<corner::CornerKind>(&ctx)?,
        "tyre" => unsplit::<tyre::TyreKind>(&ctx)?,
        "compare" => compare::run(&ctx)?,
        "diagnose" => diagnose::run(&ctx)?,
        "simulate" => simulate::run(&ctx)?,
        other => unreachable!("kind `{other}` was checked against KINDS"),
    };
    report.finish(&file.name, &text, &dir)
}

/// The study file `text` read from `path`, as [`wobble::study_file::read`]: bad input.
fn read_study(path: &Path, text: &str) -> Result<(StudyFile, Vec<Variant>), Failure> {
    wobble::study_file::read(path, text).map_err(|e| Failure::input(anyhow!(e)))
}

/// A kind in two phases over every variant: compute, then report.
fn unsplit<K: phased::Phased>(ctx: &Context) -> Result<report::Report, Failure> {
    let plan = K::plan(ctx)?;
    let outcomes = phased::compute::<K>(ctx, &plan)?;
    phased::report::<K>(ctx, &plan, &outcomes)
}

/// `path`, written in the study file `study`, relative to that file's directory.
fn beside(study: &Path, path: &Path) -> PathBuf {
    study.parent().unwrap_or(Path::new(".")).join(path)
}

/// Every variant's vehicle, loaded before any runs: a bad override is bad input and nothing is
/// written; the warnings the variants share are said once.
fn load_variants(
    study: &Path,
    vehicle: &Path,
    variants: &[&Variant],
) -> Result<Vec<Loaded>, Failure> {
    let vehicle = beside(study, vehicle);
    let warnings = std::sync::Mutex::new(Vec::<String>::new());
    let note = |w: &str| {
        let mut seen = warnings.lock().unwrap_or_else(|e| e.into_inner());
        if !seen.iter().any(|s| s == w) {
            eprintln!("warning: {w}");
            seen.push(w.to_string());
        }
    };
    variants
        .iter()
        .map(|v| {
            VehicleArgs {
                vehicle: vehicle.clone(),
                set: v.set.clone(),
                json: false,
            }
            .load_with(&note)
            .map_err(|f| f.context(format!("{}: variant `{}`", study.display(), v.label)))
        })
        .collect()
}

/// The error of the kind's table `[name]` read as `T` from the whole study file `text`, where
/// it has its line (`None` if it reads there).
fn settings_error<T: serde::de::DeserializeOwned>(
    path: &Path,
    text: &str,
    name: &str,
) -> Option<anyhow::Error> {
    // the file with only `[name]` looked at (every other key ignored)
    macro_rules! only {
        ($key:ident) => {{
            #[derive(Deserialize)]
            struct Only<T> {
                #[allow(dead_code)]
                $key: Option<T>,
            }
            toml::from_str::<Only<T>>(text).err()
        }};
    }
    let e = match name {
        "simulate" => only!(simulate),
        "compare" => only!(compare),
        "diagnose" => only!(diagnose),
        "tyre" => only!(tyre),
        _ => None,
    }?;
    Some(anyhow!(toml_error(path, text, &e, &format!("[{name}]: "))))
}

/// The output directory's missing ancestors, removed again (each if empty, innermost first)
/// when the run ends: a study refused before it wrote anything leaves no empty directory
/// behind; one that wrote its files keeps them.
struct CreatedDir(Vec<PathBuf>);

impl CreatedDir {
    /// The directories creating `dir` will make.
    fn before_creating(dir: &Path) -> Self {
        let mut missing = Vec::new();
        let mut at = Some(dir);
        while let Some(d) = at.filter(|d| !d.as_os_str().is_empty() && !d.exists()) {
            missing.push(d.to_path_buf());
            at = d.parent();
        }
        CreatedDir(missing)
    }
}

impl Drop for CreatedDir {
    fn drop(&mut self) {
        for d in &self.0 {
            // fails, and stops, at the first directory with something in it
            if std::fs::remove_dir(d).is_err() {
                break;
            }
        }
    }
}
