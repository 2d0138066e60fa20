//! Reading a time-history CSV file: a header naming the columns, one of them `time` (s), the
//! others any numeric signals (`roll_rate`, `steer_rate`, …, in any unit: the identified poles
//! do not depend on it); one row per sample.
//!
//! Lines starting with `#` are comments and blank lines are skipped (both still count for the
//! line numbers of messages); fields may be quoted and surrounding spaces are ignored, as in a
//! measurement file ([`crate::measurement::read::read()`]); column
//! names are matched without regard to case. Only the columns asked for ([`TimeHistory::window`])
//! must be numeric, so a file may carry text columns (an event marker) beside the signals.
//!
//! # Sampling
//!
//! The identification needs uniform sampling; nothing is resampled. The step is
//! Δt = (t_last − t_first) / (n − 1), and every time must lie on the grid t_first + k Δt
//! within [`GRID_TOLERANCE`] of a step or within one unit of the finest decimal the times are
//! written with (a time and the first each rounded by up to half a unit), whichever is larger:
//! times written as `0.003`, `0.007`, `0.010` by a 300 Hz recorder are on the grid to the
//! precision written. A time that is not larger than the one
//! before, or off the grid (a dropped or repeated sample, a change of rate), is an error at its
//! line. A file whose sampling is not uniform must be resampled before.

use std::path::{Path, PathBuf};

use crate::input_file::{read_text, InputFileError};
use crate::measurement::read::split_fields;

/// The cap on a time-history file (bytes): 256 MiB, some millions of samples.
pub const MAX_HISTORY_BYTES: u64 = 256 * 1024 * 1024;

/// Largest distance of a sample time from the uniform grid, as a fraction of a step (a 7 Hz
/// mode sampled at 200 Hz moves by 0.01 rad of phase at this error).
pub const GRID_TOLERANCE: f64 = 0.05;

/// Why a time-history file, or a window of it, could not be used. Every message starts with
/// `FILE:LINE:` when the problem is on a line, else `FILE:`; all are bad input.
#[derive(Debug, thiserror::Error)]
pub enum HistoryError {
    /// The file is missing, not a regular file, too large or not UTF-8.
    #[error("{}: cannot read time-history file: {source}", file.display())]
    Read {
        /// The file.
        file: PathBuf,
        /// Why.
        source: InputFileError,
    },
    /// A line the CSV reader could not split (an unclosed quote, …).
    #[error("{}:{line}: {message}", file.display())]
    Csv {
        /// The file.
        file: PathBuf,
        /// Line of the problem.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// Nothing but blank and comment lines.
    #[error("{}: no header and no rows: a time history starts with a header such as `time,roll_rate,steer_rate`", file.display())]
    Empty {
        /// The file.
        file: PathBuf,
    },
    /// The first line that is not a comment holds a number, not column names.
    #[error("{}:{line}: expected a header naming the columns (such as `time,roll_rate`), found the value `{first}`", file.display())]
    NoHeader {
        /// The file.
        file: PathBuf,
        /// Line of the would-be header.
        line: usize,
        /// Its first field.
        first: String,
    },
    /// A header field that is empty or repeats another.
    #[error("{}:{line}: column {index}: {problem}", file.display())]
    BadColumnName {
        /// The file.
        file: PathBuf,
        /// Line of the header.
        line: usize,
        /// Position (1-based).
        index: usize,
        /// What is wrong.
        problem: String,
    },
    /// A column asked for (or `time`) is not in the header.
    #[error("{}:{line}: no column `{column}`; the columns are: {known}", file.display())]
    MissingColumn {
        /// The file.
        file: PathBuf,
        /// Line of the header.
        line: usize,
        /// The column asked for.
        column: String,
        /// The header's columns.
        known: String,
    },
    /// A row with another number of fields than the header.
    #[error("{}:{line}: {found} fields, the header has {expected}", file.display())]
    FieldCount {
        /// The file.
        file: PathBuf,
        /// Line of the row.
        line: usize,
        /// Fields in the row.
        found: usize,
        /// Fields in the header.
        expected: usize,
    },
    /// A cell of a column that must be numeric is not a finite number.
    #[error("{}:{line}: {column}: `{text}` is not a finite number", file.display())]
    NotANumber {
        /// The file.
        file: PathBuf,
        /// Line of the row.
        line: usize,
        /// The column.
        column: String,
        /// The cell.
        text: String,
    },
    /// A time not larger than the one before.
    #[error("{}:{line}: time {time} s is not after the previous sample's {previous} s (times must increase)", file.display())]
    NotIncreasing {
        /// The file.
        file: PathBuf,
        /// Line of the row.
        line: usize,
        /// Its time (s).
        time: f64,
        /// The time before (s).
        previous: f64,
    },
    /// A time off the uniform grid.
    #[error(
        "{}:{line}: time {time} s is {off:.3} steps off the uniform grid (step {step} s from \
         {first} s; tolerated: {tolerance:.3} steps): a dropped sample or a change of rate; \
         resample the file to a uniform rate",
        file.display()
    )]
    NonUniform {
        /// The file.
        file: PathBuf,
        /// Line of the row.
        line: usize,
        /// Its time (s).
        time: f64,
        /// Distance from the grid (steps).
        off: f64,
        /// Grid step (s).
        step: f64,
        /// First time (s).
        first: f64,
        /// The tolerance (steps).
        tolerance: f64,
    },
    /// Too few samples in the file or in the window.
    #[error("{}: {found} samples {range}; the identification needs at least {need}", file.display())]
    TooFewSamples {
        /// The file.
        file: PathBuf,
        /// Samples found.
        found: usize,
        /// Where (`in the file`, `between 1 s and 2 s`).
        range: String,
        /// Samples needed.
        need: usize,
    },
    /// `--from` not before `--to`.
    #[error("{}: the window from {from} s to {to} s is empty (from must be before to)", file.display())]
    EmptyWindow {
        /// The file.
        file: PathBuf,
        /// Start (s).
        from: f64,
        /// End (s).
        to: f64,
    },
}

/// One column of the file: its name as written, and its cells (parsed when asked for).
#[derive(Debug, Clone)]
struct Column {
    name: String,
    cells: Vec<String>,
}

/// A time-history file, read, with a uniform time column.
#[derive(Debug, Clone)]
pub struct TimeHistory {
    /// The file it was read from.
    pub file: PathBuf,
    /// Sample times (s), increasing, uniform within the tolerance of the module docs.
    pub time: Vec<f64>,
    /// Sampling step Δt (s): (t_last − t_first) / (n − 1).
    pub step: f64,
    /// Line of each sample in the file (1-based).
    lines: Vec<usize>,
    /// Line of the header.
    header_line: usize,
    /// Every column but `time`, in file order.
    columns: Vec<Column>,
}

/// The samples of some columns over a window of time.
#[derive(Debug, Clone, PartialEq)]
pub struct Window {
    /// Time of the first sample (s).
    pub start: f64,
    /// Time of the last sample (s).
    pub end: f64,
    /// Sampling step (s).
    pub step: f64,
    /// The columns' names as the header writes them, in the order asked for.
    pub names: Vec<String>,
    /// The columns' samples, in the order asked for; all of one length.
    pub signals: Vec<Vec<f64>>,
    /// Lines of the first and last sample.
    pub lines: (usize, usize),
}

/// Reads the time-history file at `path` (a regular file of at most [`MAX_HISTORY_BYTES`]).
pub fn read(path: &Path) -> Result<TimeHistory, HistoryError> {
    let text = read_text(path, MAX_HISTORY_BYTES).map_err(|source| HistoryError::Read {
        file: path.to_path_buf(),
        source,
    })?;
    read_str(&text, path)
}

/// The records of `text` that are neither blank nor comments, each with its line (1-based),
/// split as a measurement file's ([`crate::measurement::read::read()`]).
fn records(text: &str, file: &Path) -> Result<Vec<(usize, Vec<String>)>, HistoryError> {
    // a byte-order mark, as spreadsheets write it, is not part of the first column's name
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let trimmed = line.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        let fields = split_fields(trimmed).map_err(|message| HistoryError::Csv {
            file: file.to_path_buf(),
            line: i + 1,
            message,
        })?;
        out.push((i + 1, fields));
    }
    Ok(out)
}

/// Reads a time-history file's `text`; `path` names it in messages.
pub fn read_str(text: &str, path: &Path) -> Result<TimeHistory, HistoryError> {
    let file = path.to_path_buf();
    let mut rows = records(text, path)?.into_iter();
    let (header_line, header) = rows
        .next()
        .ok_or(HistoryError::Empty { file: file.clone() })?;
    if header[0].parse::<f64>().is_ok() {
        return Err(HistoryError::NoHeader {
            file,
            line: header_line,
            first: header[0].clone(),
        });
    }
    for (i, name) in header.iter().enumerate() {
        let problem = if name.is_empty() {
            Some("an empty name".to_string())
        } else {
            header[..i]
                .iter()
                .position(|n| n.eq_ignore_ascii_case(name))
                .map(|j| format!("`{name}` repeats column {}", j + 1))
        };
        if let Some(problem) = problem {
            return Err(HistoryError::BadColumnName {
                file,
                line: header_line,
                index: i + 1,
                problem,
            });
        }
    }
    let time_at = header
        .iter()
        .position(|n| n.eq_ignore_ascii_case("time"))
        .ok_or_else(|| HistoryError::MissingColumn {
            file: file.clone(),
            line: header_line,
            column: "time".into(),
            known: header.join(", "),
        })?;
    let mut columns: Vec<Column> = header
        .iter()
        .map(|name| Column {
            name: name.clone(),
            cells: Vec::new(),
        })
        .collect();
    let mut lines = Vec::new();
    for (line, record) in rows {
        if record.len() != header.len() {
            return Err(HistoryError::FieldCount {
                file,
                line,
                found: record.len(),
                expected: header.len(),
            });
        }
        for (column, cell) in columns.iter_mut().zip(record) {
            column.cells.push(cell);
        }
        lines.push(line);
    }
    let time_column = columns.remove(time_at);
    let time = numbers(&time_column, &lines, &file)?;
    if time.len() < 2 {
        return Err(HistoryError::TooFewSamples {
            file,
            found: time.len(),
            range: "in the file".into(),
            need: super::MIN_SAMPLES,
        });
    }
    let step = check_uniform(&time, &time_column.cells, &lines, &file)?;
    Ok(TimeHistory {
        file,
        time,
        step,
        lines,
        header_line,
        columns,
    })
}

/// The cells of `column` as finite numbers.
fn numbers(column: &Column, lines: &[usize], file: &Path) -> Result<Vec<f64>, HistoryError> {
    column
        .cells
        .iter()
        .zip(lines)
        .map(|(text, &line)| match text.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(HistoryError::NotANumber {
                file: file.to_path_buf(),
                line,
                column: column.name.clone(),
                text: text.clone(),
            }),
        })
        .collect()
}

/// The decimals `text` is written with: `0.005` → 3, `2e-3` → 3, `2.5e-3` → 4, `3` → 0.
fn decimals(text: &str) -> i32 {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(i) => (&text[..i], text[i + 1..].parse::<i32>().unwrap_or(0)),
        None => (text, 0),
    };
    let written = mantissa
        .find('.')
        .map_or(0, |i| (mantissa.len() - i - 1) as i32);
    written - exponent
}

/// The step of the uniform grid `time` lies on (see the module docs), or the first sample that
/// does not.
fn check_uniform(
    time: &[f64],
    texts: &[String],
    lines: &[usize],
    file: &Path,
) -> Result<f64, HistoryError> {
    for k in 1..time.len() {
        if time[k] <= time[k - 1] {
            return Err(HistoryError::NotIncreasing {
                file: file.to_path_buf(),
                line: lines[k],
                time: time[k],
                previous: time[k - 1],
            });
        }
    }
    let n = time.len();
    let step = (time[n - 1] - time[0]) / (n - 1) as f64;
    // the file's precision: the finest decimal any time is written with (`0` and `0.01` are
    // both written to the hundredth); a time and the first are each within half a unit
    let unit = 10f64.powi(-texts.iter().map(|t| decimals(t)).max().unwrap_or(0));
    let tolerance = GRID_TOLERANCE.max(unit / step);
    for k in 0..n {
        let off = (time[k] - time[0] - k as f64 * step).abs() / step;
        if off > tolerance {
            return Err(HistoryError::NonUniform {
                file: file.to_path_buf(),
                line: lines[k],
                time: time[k],
                off,
                step,
                first: time[0],
                tolerance,
            });
        }
    }
    Ok(step)
}

impl TimeHistory {
    /// The names of the columns other than `time`, in file order.
    pub fn column_names(&self) -> Vec<&str> {
        self.columns.iter().map(|c| c.name.as_str()).collect()
    }

    /// The samples of the columns `names` (matched without regard to case) with times in
    /// [`from`, `to`] (s; `None`: the file's first or last sample). Errors: a column missing,
    /// a cell in the window that is not a finite number, an empty window, fewer than
    /// [`super::MIN_SAMPLES`] samples in it.
    pub fn window(
        &self,
        names: &[String],
        from: Option<f64>,
        to: Option<f64>,
    ) -> Result<Window, HistoryError> {
        let file = self.file.clone();
        let n = self.time.len();
        let (t0, t1) = (from.unwrap_or(self.time[0]), to.unwrap_or(self.time[n - 1]));
        if t0 >= t1 {
            return Err(HistoryError::EmptyWindow {
                file,
                from: t0,
                to: t1,
            });
        }
        // half a step of slack, so that `--from 1` takes the sample written 0.99999999
        let slack = 0.5 * self.step;
        let first = self.time.partition_point(|&t| t < t0 - slack);
        let end = self.time.partition_point(|&t| t <= t1 + slack);
        let count = end.saturating_sub(first);
        if count < super::MIN_SAMPLES {
            return Err(HistoryError::TooFewSamples {
                file,
                found: count,
                range: match (from, to) {
                    (None, None) => "in the file".into(),
                    _ => format!("between {t0} s and {t1} s"),
                },
                need: super::MIN_SAMPLES,
            });
        }
        let mut columns = Vec::with_capacity(names.len());
        for name in names {
            let column = self
                .columns
                .iter()
                .find(|c| c.name.eq_ignore_ascii_case(name))
                .ok_or_else(|| HistoryError::MissingColumn {
                    file: file.clone(),
                    line: self.header_line,
                    column: name.clone(),
                    known: std::iter::once("time")
                        .chain(self.column_names())
                        .collect::<Vec<_>>()
                        .join(", "),
                })?;
            let part = Column {
                name: column.name.clone(),
                cells: column.cells[first..end].to_vec(),
            };
            columns.push(part);
        }
        let lines = &self.lines[first..end];
        let signals = columns
            .iter()
            .map(|c| numbers(c, lines, &file))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Window {
            start: self.time[first],
            end: self.time[end - 1],
            step: self.step,
            names: columns.into_iter().map(|c| c.name).collect(),
            signals,
            lines: (lines[0], lines[count - 1]),
        })
    }
}
