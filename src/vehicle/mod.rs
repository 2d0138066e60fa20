//! Vehicle description files: the motorcycle TOML form and the benchmark-bicycle form
//! (`docs/vehicle-format.md` is the reference for both).
//!
//! [`load`] reads a file, applies `--set path=value` overrides to the parsed TOML tree, decides
//! the form from the top-level tables, deserialises and checks every number. The result is plain
//! data in SI units and wobble's axes ([`MotorcycleSpec`]), or the benchmark parameters in the
//! paper's symbols and axes ([`BenchmarkSpec`], converted by [`benchmark_to_iso`]). Every error
//! names `file:line: key: what is wrong; expected what` ([`VehicleError`]).

mod benchmark;
pub mod build;
pub mod effects;
mod error;
mod file;
mod rider_table;
mod source;
pub mod spec;
mod validate;

use std::path::Path;

use serde::Deserialize;

use crate::input_file::{read_text, MAX_DESCRIPTION_BYTES};

pub use benchmark::{
    benchmark_to_iso, BenchmarkIso, BenchmarkSpec, BenchmarkWheel, BENCHMARK_KEYS,
};
pub use build::{build_tree, JointCoordinate, MotorcycleTree, TreeError};
pub use error::{Location, Origin, VehicleError};
pub use source::{Document, SourceMap};
pub use spec::{
    static_wheel_loads, Aero, Bodies, Brakes, ChainDrive, Characteristic, Damper, FrontSuspension,
    Geometry, HardPoints, MotorcycleSpec, RearSuspension, RigidBody, Spring, StaticLoads,
    Suspension, TyreSpec, Wheel,
};
pub use validate::STEER_LOCK_DEFAULT_DEG;

/// A vehicle read from a description file.
#[derive(Debug, Clone, PartialEq)]
#[allow(clippy::large_enum_variant)] // read once per run; matching on it should stay plain
pub enum VehicleSpec {
    /// A motorcycle in the full form.
    Motorcycle(MotorcycleSpec),
    /// A benchmark (Whipple) bicycle.
    Benchmark(BenchmarkSpec),
}

/// A vehicle read from a description file, with the warnings of its checks: values accepted
/// but doubtful (an inertia that breaks the triangle inequality, a zero moment …), each as
/// `file:line: key: what and why`, then the tyres' ([`VehicleSpec::warnings`]). The caller
/// decides how to show them.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedVehicle {
    /// The checked vehicle.
    pub spec: VehicleSpec,
    /// Warnings, in file order of the checks.
    pub warnings: Vec<String>,
}

impl VehicleSpec {
    /// What the user should know about the loaded vehicle (the tyres' absent coefficient groups
    /// and reader warnings, [`MotorcycleSpec::warnings`]); the library does not print them.
    pub fn warnings(&self) -> Vec<String> {
        match self {
            VehicleSpec::Motorcycle(m) => m.warnings(),
            VehicleSpec::Benchmark(_) => Vec::new(),
        }
    }
}

/// Reads the vehicle file at `path`, applies `overrides` (`path.to.key=value`, see
/// [`Document::apply_overrides`]) and checks it. The file must be a regular file of at most
/// [`MAX_DESCRIPTION_BYTES`] of UTF-8 text. Drops the warnings: use [`load_with_warnings`]
/// where they can be shown.
pub fn load(path: &Path, overrides: &[String]) -> Result<VehicleSpec, VehicleError> {
    load_with_warnings(path, overrides).map(|l| l.spec)
}

/// As [`load`], keeping the warnings.
pub fn load_with_warnings(
    path: &Path,
    overrides: &[String],
) -> Result<LoadedVehicle, VehicleError> {
    let text = read_text(path, MAX_DESCRIPTION_BYTES).map_err(|cause| VehicleError::Read {
        file: path.to_path_buf(),
        cause,
    })?;
    load_str_with_warnings(&text, path, overrides)
}

/// The number at the dotted key `key` of the vehicle file at `path` after `overrides` (what
/// `--set key=…` would replace), e.g. to perturb it for a sensitivity.
pub fn number_at(path: &Path, overrides: &[String], key: &str) -> Result<f64, VehicleError> {
    let text = read_text(path, MAX_DESCRIPTION_BYTES).map_err(|cause| VehicleError::Read {
        file: path.to_path_buf(),
        cause,
    })?;
    let mut doc = Document::parse(path, &text)?;
    doc.apply_overrides(overrides)?;
    doc.number_at(key)
        .map_err(|problem| VehicleError::Override {
            file: path.to_path_buf(),
            text: key.to_string(),
            problem,
        })
}

/// As [`load`], for the contents `text` of a file at `path` (used in messages and to find tyre
/// files, which are relative to the vehicle file's directory).
pub fn load_str(
    text: &str,
    path: &Path,
    overrides: &[String],
) -> Result<VehicleSpec, VehicleError> {
    load_str_with_warnings(text, path, overrides).map(|l| l.spec)
}

/// As [`load_str`], keeping the warnings.
pub fn load_str_with_warnings(
    text: &str,
    path: &Path,
    overrides: &[String],
) -> Result<LoadedVehicle, VehicleError> {
    let mut doc = Document::parse(path, text)?;
    doc.apply_overrides(overrides)?;
    let map = doc.source_map();
    let form_of = form(&doc, &map)?;
    match form_of {
        Form::Motorcycle => {
            let raw = file::MotorcycleFile::deserialize(doc.into_deserializer())
                .map_err(|e| map.translate(e))?;
            let (spec, mut warnings) = validate::motorcycle(raw, &map, path)?;
            warnings.extend(spec.warnings());
            Ok(LoadedVehicle {
                spec: VehicleSpec::Motorcycle(spec),
                warnings,
            })
        }
        Form::BenchmarkTable | Form::BenchmarkBare => {
            let tables =
                benchmark::EffectTables::deserialize(doc.split_off("effects").into_deserializer())
                    .map_err(|e| map.translate(e))?;
            let (mut spec, prefix) = match form_of {
                Form::BenchmarkTable => (
                    benchmark::BenchmarkFile::deserialize(doc.into_deserializer())
                        .map_err(|e| map.translate(e))?
                        .benchmark,
                    "benchmark.",
                ),
                _ => (
                    BenchmarkSpec::deserialize(doc.into_deserializer())
                        .map_err(|e| map.translate(e))?,
                    "",
                ),
            };
            let warnings = spec.validate(&map, prefix)?;
            spec.effects = tables.check(&map)?;
            Ok(LoadedVehicle {
                spec: VehicleSpec::Benchmark(spec),
                warnings,
            })
        }
    }
}

#[derive(Clone, Copy)]
enum Form {
    Motorcycle,
    /// `[benchmark]` table.
    BenchmarkTable,
    /// The benchmark keys at the top level, as in the shared reference file.
    BenchmarkBare,
}

/// Which form the document is in: any motorcycle table makes it a motorcycle; `[benchmark]` or
/// any benchmark key at the top level makes it a benchmark. Both, or neither, is an error.
fn form(doc: &Document<'_>, map: &SourceMap) -> Result<Form, VehicleError> {
    let root = doc.root();
    let first_of = |names: &[&str]| -> Option<(String, usize)> {
        names
            .iter()
            .filter(|n| root.contains_key(**n))
            .map(|n| (n.to_string(), map.locate(n).line().unwrap_or(usize::MAX)))
            .min_by_key(|(_, line)| *line)
    };
    let moto = first_of(file::MOTORCYCLE_TABLES);
    let table = first_of(&["benchmark"]);
    let bare = first_of(&BENCHMARK_KEYS);
    let bench = match (&table, &bare) {
        (Some(t), Some(b)) => Some(if t.1 <= b.1 { t.clone() } else { b.clone() }),
        (t, b) => t.clone().or(b.clone()),
    };
    match (moto, bench) {
        (Some((m, m_line)), Some((b, b_line))) => {
            let later = if m_line > b_line { &m } else { &b };
            let bench_name = if b == "benchmark" {
                "[benchmark]".to_string()
            } else {
                format!("the benchmark key `{b}`")
            };
            Err(VehicleError::Form {
                at: map.locate(later),
                problem: format!(
                    "this file holds both a motorcycle ([{m}], line {}) and a benchmark bicycle \
                     ({bench_name}, line {}); expected one vehicle per file: either the \
                     motorcycle tables or the benchmark parameters",
                    show_line(m_line),
                    show_line(b_line)
                ),
            })
        }
        (Some(_), None) => Ok(Form::Motorcycle),
        (None, Some(_)) if table.is_some() => Ok(Form::BenchmarkTable),
        (None, Some(_)) => Ok(Form::BenchmarkBare),
        (None, None) => {
            let found: Vec<String> = root.keys().map(|k| format!("`{}`", k.get_ref())).collect();
            let found = if found.is_empty() {
                "the file is empty".to_string()
            } else {
                format!("found only {}", found.join(", "))
            };
            Err(VehicleError::Form {
                at: map.locate(""),
                problem: format!(
                    "no vehicle in this file ({found}); expected a motorcycle ([motorcycle], \
                     [geometry], [bodies.*], …) or a benchmark bicycle ([benchmark] with its \
                     26 parameters)"
                ),
            })
        }
    }
}

fn show_line(line: usize) -> String {
    if line == usize::MAX {
        "--set".into()
    } else {
        line.to_string()
    }
}
