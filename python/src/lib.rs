//! `wobble._wobble`: the native module of the Python package, a thin layer over the library
//! facade ([`wobble::Vehicle`]). Results cross as flat columns (lists of floats, names and
//! indices), CSV text written by the same functions as the command line's, and JSON text of
//! the same serializations as its `--json`; `python/wobble/__init__.py` turns them into NumPy
//! arrays, DataFrames and dicts. Every analysis runs with the GIL released.

use std::io::Write;
use std::path::PathBuf;

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use wobble::analysis::cornering::{describe, Turn, TurnFamily};
use wobble::analysis::sweep::{Sweep, CSV_HEADER};
use wobble::analysis::trim::trim_report;
use wobble::analysis::turn_table::{self, turn_report, COLUMNS};
use wobble::sim::history::CHANNELS;
use wobble::sim::plan::Simulation as Run;

create_exception!(
    wobble,
    WobbleError,
    PyException,
    "A wobble call failed: the message names the file, line and problem."
);
create_exception!(
    wobble,
    InputError,
    WobbleError,
    "Bad input: a file that cannot be read or is not valid, an override of a key that does not \
     exist, a setting out of range (the command line's exit code 2)."
);
create_exception!(
    wobble,
    AnalysisError,
    WobbleError,
    "An analysis that did not succeed on good input: no trim at the speed, no steady turn, no \
     speed of a sweep analysed (the command line's exit code 1)."
);

/// The facade's error as the Python exception of its kind, with the whole message.
fn raise(e: wobble::Error) -> PyErr {
    if e.is_input() {
        InputError::new_err(e.message())
    } else {
        AnalysisError::new_err(e.message())
    }
}

/// Bad input said from the bindings themselves.
fn bad(message: String) -> PyErr {
    InputError::new_err(message)
}

/// The turn of `radius` (m, > 0 left) or `lean_deg` (deg, > 0 leans into a left turn), at most
/// one of them; neither is straight running.
fn turn_of(radius: Option<f64>, lean_deg: Option<f64>) -> PyResult<Option<Turn>> {
    match (radius, lean_deg) {
        (Some(_), Some(_)) => Err(bad("give radius or lean_deg, not both".into())),
        (Some(r), None) => Turn::from_radius(r)
            .map(Some)
            .map_err(|e| bad(format!("radius={r}: {e}"))),
        (None, Some(d)) => Turn::from_lean_deg(d).map_err(|e| bad(format!("lean_deg={d}: {e}"))),
        (None, None) => Ok(None),
    }
}

/// Runs `work` on a rayon pool of `threads` workers (`None` or 0: one per core).
fn on_pool<T: Send>(threads: Option<usize>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    match threads {
        None | Some(0) => Ok(work()),
        Some(n) if n > 256 => Err(bad(format!("threads={n}: at most 256"))),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map(|pool| pool.install(work))
            .map_err(|e| bad(format!("threads={n}: {e}"))),
    }
}

/// JSON text of a serializable result.
fn json(value: &impl serde::Serialize) -> PyResult<String> {
    serde_json::to_string(value).map_err(|e| AnalysisError::new_err(e.to_string()))
}

/// The text a CSV writer of the library (the command line's own) writes.
fn csv_text(write: impl FnOnce(&mut Vec<u8>) -> std::io::Result<()>) -> PyResult<String> {
    let mut out = Vec::new();
    write(&mut out).map_err(|e| AnalysisError::new_err(e.to_string()))?;
    String::from_utf8(out).map_err(|e| AnalysisError::new_err(e.to_string()))
}

/// A vehicle file loaded with its overrides.
#[pyclass(frozen, module = "wobble._wobble")]
struct Vehicle {
    inner: wobble::Vehicle,
}

#[pymethods]
impl Vehicle {
    /// Loads `path` with `set`, overrides `path.to.key=value`.
    #[new]
    #[pyo3(signature = (path, set = Vec::new()))]
    fn new(py: Python<'_>, path: PathBuf, set: Vec<String>) -> PyResult<Self> {
        py.detach(|| wobble::Vehicle::load_with(&path, &set))
            .map(|inner| Vehicle { inner })
            .map_err(raise)
    }

    /// The same file with `set` added after this vehicle's overrides.
    fn with_overrides(&self, py: Python<'_>, set: Vec<String>) -> PyResult<Self> {
        py.detach(|| self.inner.with(&set))
            .map(|inner| Vehicle { inner })
            .map_err(raise)
    }

    #[getter]
    fn path(&self) -> PathBuf {
        self.inner.path().to_path_buf()
    }

    #[getter]
    fn overrides(&self) -> Vec<String> {
        self.inner.overrides().to_vec()
    }

    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    #[getter]
    fn dof(&self) -> usize {
        self.inner.dof()
    }

    #[getter]
    fn states(&self) -> Vec<String> {
        self.inner.states().to_vec()
    }

    #[getter]
    fn effects(&self) -> Vec<String> {
        self.inner.effects().iter().map(|s| s.to_string()).collect()
    }

    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner.warnings().to_vec()
    }

    /// `motorcycle` or `bicycle` (the benchmark form).
    #[getter]
    fn kind(&self) -> &'static str {
        match self.inner.model() {
            wobble::Model::Motorcycle(_) => "motorcycle",
            wobble::Model::Bicycle(_) => "bicycle",
        }
    }

    fn speed_warnings(&self, speed: f64) -> Vec<String> {
        self.inner.speed_warnings(speed)
    }

    /// `wobble trim --json` of the straight-running trim at `speed`.
    fn trim_json(&self, py: Python<'_>, speed: f64) -> PyResult<String> {
        let trim = py.detach(|| self.inner.trim(speed)).map_err(raise)?;
        let model = self.inner.motorcycle("trim").map_err(raise)?;
        json(&trim_report(model, &trim))
    }

    /// `wobble trim --radius|--lean-deg --json` of the steady turn at `speed`.
    #[pyo3(signature = (speed, radius = None, lean_deg = None))]
    fn steady_turn_json(
        &self,
        py: Python<'_>,
        speed: f64,
        radius: Option<f64>,
        lean_deg: Option<f64>,
    ) -> PyResult<String> {
        let turn = turn_of(radius, lean_deg)?
            .ok_or_else(|| bad("a steady turn needs radius or lean_deg (not 0)".into()))?;
        let t = py
            .detach(|| self.inner.steady_turn(speed, turn))
            .map_err(raise)?;
        let model = self.inner.motorcycle("trim").map_err(raise)?;
        json(&turn_report(model, &t))
    }

    /// `loads` of `wobble trim --loads --json` at `speed` (straight running or a turn).
    #[pyo3(signature = (speed, radius = None, lean_deg = None))]
    fn loads_json(
        &self,
        py: Python<'_>,
        speed: f64,
        radius: Option<f64>,
        lean_deg: Option<f64>,
    ) -> PyResult<String> {
        let turn = turn_of(radius, lean_deg)?;
        let loads = py.detach(|| self.inner.loads(speed, turn)).map_err(raise)?;
        json(&loads)
    }

    /// The named eigenvalues and shapes at `speed` (straight running or a turn).
    #[pyo3(signature = (speed, radius = None, lean_deg = None))]
    fn modes(
        &self,
        py: Python<'_>,
        speed: f64,
        radius: Option<f64>,
        lean_deg: Option<f64>,
    ) -> PyResult<Eigen> {
        let turn = turn_of(radius, lean_deg)?;
        let modes = py.detach(|| self.inner.modes(speed, turn)).map_err(raise)?;
        let steady_turn = match &modes.steady_turn {
            Some(t) => Some(json(&turn_report(
                self.inner.motorcycle("modes").map_err(raise)?,
                t,
            ))?),
            None => None,
        };
        Ok(Eigen {
            sweep: Sweep {
                points: vec![modes.point],
                branches: Vec::new(),
                critical: Vec::new(),
                failures: Vec::new(),
            },
            turn,
            steady_turn,
        })
    }

    /// The eigenvalues over `speeds`, tracked and named, on `threads` workers.
    #[pyo3(signature = (speeds, radius = None, lean_deg = None, threads = None))]
    fn sweep(
        &self,
        py: Python<'_>,
        speeds: Vec<f64>,
        radius: Option<f64>,
        lean_deg: Option<f64>,
        threads: Option<usize>,
    ) -> PyResult<Eigen> {
        let turn = turn_of(radius, lean_deg)?;
        let sweep = py
            .detach(|| on_pool(threads, || self.inner.sweep(&speeds, turn)))?
            .map_err(raise)?;
        Ok(Eigen {
            sweep,
            turn,
            steady_turn: None,
        })
    }

    /// The steady turns of each radius (m) or lean (deg) at every speed.
    #[pyo3(signature = (speeds, radii = Vec::new(), leans_deg = Vec::new()))]
    fn corner(
        &self,
        py: Python<'_>,
        speeds: Vec<f64>,
        radii: Vec<f64>,
        leans_deg: Vec<f64>,
    ) -> PyResult<Corner> {
        let mut turns = Vec::new();
        for r in &radii {
            turns.extend(turn_of(Some(*r), None)?);
        }
        for d in &leans_deg {
            match turn_of(None, Some(*d))? {
                Some(t) => turns.push(t),
                None => return Err(bad("lean_deg=0 is straight running, not a turn".into())),
            }
        }
        let families = py
            .detach(|| self.inner.corner(&turns, &speeds))
            .map_err(raise)?;
        Ok(Corner { families })
    }

    /// The simulation a JSON object of `[simulate]` keys asks for (`maneuver`, `speed`, …).
    fn simulate(&self, py: Python<'_>, settings_json: &str) -> PyResult<Simulation> {
        let asked: wobble::Asked = serde_json::from_str(settings_json)
            .map_err(|e| bad(format!("simulate settings: {e}")))?;
        let run = py.detach(|| self.inner.simulate(&asked)).map_err(raise)?;
        Ok(Simulation { run })
    }

    /// `wobble compare --json` of the vehicle against the measurement file `measured` (less
    /// its `vehicle` and `measured` paths).
    fn compare_json(&self, py: Python<'_>, measured: PathBuf) -> PyResult<String> {
        let comparison = py
            .detach(|| {
                let m = wobble::read_measurements(&measured)?;
                self.inner.compare(&m)
            })
            .map_err(raise)?;
        let mut value =
            serde_json::to_value(&comparison).map_err(|e| AnalysisError::new_err(e.to_string()))?;
        if let Some(object) = value.as_object_mut() {
            object.insert("verdicts".into(), comparison.verdicts().into());
        }
        json(&value)
    }

    /// `wobble diagnose --json` of the vehicle against `measured`.
    #[pyo3(signature = (measured, effects = Vec::new(), steps = 0, tolerances = Vec::new()))]
    fn diagnose_json(
        &self,
        py: Python<'_>,
        measured: PathBuf,
        effects: Vec<String>,
        steps: usize,
        tolerances: Vec<String>,
    ) -> PyResult<String> {
        let options = wobble::DiagnoseOptions {
            effects,
            steps,
            tolerances,
        };
        let diagnosis = py
            .detach(|| {
                let m = wobble::read_measurements(&measured)?;
                self.inner.diagnose(&m, &options)
            })
            .map_err(raise)?;
        json(&diagnosis)
    }
}

/// Eigenvalues at one or more speeds: one row per root (imag ≥ 0), by speed.
#[pyclass(frozen, module = "wobble._wobble")]
struct Eigen {
    sweep: Sweep,
    turn: Option<Turn>,
    steady_turn: Option<String>,
}

impl Eigen {
    /// One value per row.
    fn rows<T>(&self, f: impl Fn(f64, &wobble::analysis::sweep::Root) -> T) -> Vec<T> {
        self.sweep
            .points
            .iter()
            .flat_map(|p| p.roots.iter().map(move |r| (p.speed, r)))
            .map(|(v, r)| f(v, r))
            .collect()
    }
}

#[pymethods]
impl Eigen {
    /// The turn in words, `None` for straight running (the CSV's `turn` column).
    #[getter]
    fn turn(&self) -> Option<String> {
        self.turn.map(|t| describe(Some(t)))
    }

    /// `wobble trim --json` of the steady turn of a `modes` call in a turn.
    #[getter]
    fn steady_turn_json(&self) -> Option<String> {
        self.steady_turn.clone()
    }

    #[getter]
    fn speed(&self) -> Vec<f64> {
        self.rows(|v, _| v)
    }

    #[getter]
    fn mode(&self) -> Vec<String> {
        self.rows(|_, r| r.name.to_string())
    }

    #[getter]
    fn real(&self) -> Vec<f64> {
        self.rows(|_, r| r.value.re)
    }

    #[getter]
    fn imag(&self) -> Vec<f64> {
        self.rows(|_, r| r.value.im)
    }

    #[getter]
    fn frequency_hz(&self) -> Vec<f64> {
        self.rows(|_, r| r.frequency_hz)
    }

    #[getter]
    fn damping_ratio(&self) -> Vec<f64> {
        self.rows(|_, r| r.damping_ratio)
    }

    #[getter]
    fn branch(&self) -> Vec<usize> {
        self.rows(|_, r| r.branch)
    }

    #[getter]
    fn uncertain(&self) -> Vec<bool> {
        self.rows(|_, r| r.uncertain)
    }

    #[getter]
    fn confidence(&self) -> Vec<f64> {
        self.rows(|_, r| r.confidence())
    }

    /// The shape coordinates' names (the columns of `shape_real`, `shape_imag`).
    #[getter]
    fn shape_coordinates(&self) -> Vec<String> {
        self.sweep
            .points
            .iter()
            .flat_map(|p| p.roots.first())
            .next()
            .map(|r| r.shape.named().map(|(n, _)| n.to_string()).collect())
            .unwrap_or_default()
    }

    /// Real parts of the mode shapes, one list per row.
    #[getter]
    fn shape_real(&self) -> Vec<Vec<f64>> {
        self.rows(|_, r| r.shape.named().map(|(_, z)| z.re).collect())
    }

    /// Imaginary parts of the mode shapes, one list per row.
    #[getter]
    fn shape_imag(&self) -> Vec<Vec<f64>> {
        self.rows(|_, r| r.shape.named().map(|(_, z)| z.im).collect())
    }

    /// `(speed, reason)` of each speed that could not be analysed.
    #[getter]
    fn failures(&self) -> Vec<(f64, String)> {
        self.sweep
            .failures
            .iter()
            .map(|f| (f.speed, f.reason.clone()))
            .collect()
    }

    /// The critical speeds as `wobble sweep --json` serializes them.
    fn critical_speeds_json(&self) -> PyResult<String> {
        json(&self.sweep.critical)
    }

    /// The name each tracked branch carries at most of its speeds (index = `branch`).
    #[getter]
    fn branches(&self) -> Vec<String> {
        self.sweep.branches.iter().map(|b| b.to_string()).collect()
    }

    /// The CSV `wobble sweep --csv` writes for the same run, byte for byte.
    fn csv(&self) -> PyResult<String> {
        let (head, lead) = match self.turn {
            None => (String::new(), String::new()),
            Some(t) => ("turn,".to_string(), format!("{},", describe(Some(t)))),
        };
        csv_text(|out| {
            writeln!(out, "{head}{CSV_HEADER}")?;
            self.sweep.write_csv_rows(&lead, out)
        })
    }
}

/// Steady turns over speed, one curve per turn.
#[pyclass(frozen, module = "wobble._wobble")]
struct Corner {
    families: Vec<TurnFamily>,
}

#[pymethods]
impl Corner {
    /// The columns of `wobble corner --csv`.
    #[getter]
    fn columns(&self) -> Vec<&'static str> {
        COLUMNS.to_vec()
    }

    /// One list per column, the curves one after the other.
    #[getter]
    fn values(&self) -> Vec<Vec<f64>> {
        let rows: Vec<[f64; 23]> = self
            .families
            .iter()
            .flat_map(|f| f.turns.iter().map(turn_table::row))
            .collect();
        (0..COLUMNS.len())
            .map(|k| rows.iter().map(|r| r[k]).collect())
            .collect()
    }

    /// The turn of each row in words (`R = 50 m`, `lean 30°`).
    #[getter]
    fn turn(&self) -> Vec<String> {
        self.families
            .iter()
            .flat_map(|f| f.turns.iter().map(|_| describe(Some(f.turn))))
            .collect()
    }

    /// `(turn, speed, reason)` of each curve that stopped before the last speed.
    #[getter]
    fn stopped(&self) -> Vec<(String, f64, String)> {
        self.families
            .iter()
            .filter_map(|f| {
                f.stopped
                    .as_ref()
                    .map(|s| (describe(Some(f.turn)), s.speed, s.error.to_string()))
            })
            .collect()
    }

    /// The CSV `wobble corner --csv` writes for the same run, byte for byte.
    fn csv(&self) -> PyResult<String> {
        let turns: Vec<&[wobble::analysis::cornering::SteadyTurn]> =
            self.families.iter().map(|f| &f.turns[..]).collect();
        csv_text(|out| turn_table::write_csv(&turns, out))
    }
}

/// A simulated run: its time history, warnings and why it stopped early.
#[pyclass(frozen, module = "wobble._wobble")]
struct Simulation {
    run: Run,
}

#[pymethods]
impl Simulation {
    /// The channel names (the CSV's columns).
    #[getter]
    fn channels(&self) -> Vec<&'static str> {
        CHANNELS.iter().map(|c| c.0).collect()
    }

    /// The channels' units.
    #[getter]
    fn units(&self) -> Vec<&'static str> {
        CHANNELS.iter().map(|c| c.1).collect()
    }

    /// One list per channel.
    #[getter]
    fn values(&self) -> Vec<Vec<f64>> {
        let samples = &self.run.history.samples;
        (0..CHANNELS.len())
            .map(|k| samples.iter().map(|s| s[k]).collect())
            .collect()
    }

    /// What to warn about (unstable rider design, torque at its limit, an early stop).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.run.warnings.clone()
    }

    /// Why the run ended before its end time, if it did.
    #[getter]
    fn stopped(&self) -> Option<String> {
        self.run.history.stopped.clone()
    }

    /// `loads_peak` of `wobble simulate --loads --json` (empty without `loads`).
    fn load_peaks_json(&self) -> PyResult<String> {
        json(&self.run.history.load_peaks())
    }

    /// Every sample's loads as JSON (a list; empty without `loads`).
    fn loads_json(&self) -> PyResult<String> {
        json(&self.run.history.loads)
    }

    /// The CSV `wobble simulate --out` writes for the same run, byte for byte.
    fn csv(&self) -> PyResult<String> {
        csv_text(|out| self.run.history.write_csv(out))
    }
}

/// The speeds of `text`, `START:STOP:STEP` (STOP included) or a list `5,10,20`, exactly as
/// `--speeds` makes them.
#[pyfunction]
fn parse_speeds(text: &str) -> PyResult<Vec<f64>> {
    wobble::speeds::parse_speeds(text)
        .map(|s| s.0)
        .map_err(|e| bad(format!("speeds {text:?}: {e}")))
}

/// The native module.
#[pymodule]
fn _wobble(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("WobbleError", py.get_type::<WobbleError>())?;
    m.add("InputError", py.get_type::<InputError>())?;
    m.add("AnalysisError", py.get_type::<AnalysisError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(parse_speeds, m)?)?;
    m.add_class::<Vehicle>()?;
    m.add_class::<Eigen>()?;
    m.add_class::<Corner>()?;
    m.add_class::<Simulation>()?;
    Ok(())
}
