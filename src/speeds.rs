//! Speeds and other numbers as the command line takes them (`START:STOP:STEP` or a list; a
//! forward speed; a finite number), as clap value parsers and for the Python bindings: a bad
//! value is an error in words naming what was expected.

/// Most speeds one sweep takes.
const MAX_SPEEDS: usize = 1_000_000;

/// Smallest step of a `START:STOP:STEP` range (m/s).
const MIN_STEP: f64 = 1e-6;

/// Decimals (m/s) to which the speeds of a range are rounded: `0.05 + 11 × 0.05` is
/// 0.6000000000000001 in floating point and prints so; rounded it is 0.6.
const PER_METRE_PER_SECOND: f64 = 1e9;

/// The speeds of `--speeds` (m/s), each finite and > 0, in the order given.
#[derive(Debug, Clone, PartialEq)]
pub struct Speeds(pub Vec<f64>);

impl Speeds {
    /// The lowest and the highest speed (m/s).
    pub fn bounds(&self) -> [f64; 2] {
        self.0
            .iter()
            .fold([f64::INFINITY, f64::NEG_INFINITY], |[lo, hi], v| {
                [lo.min(*v), hi.max(*v)]
            })
    }
}

/// `--speeds`: `START:STOP:STEP` (STOP included; when STEP does not divide the range, STOP is
/// added as the last speed) or a comma-separated list.
pub fn parse_speeds(text: &str) -> Result<Speeds, String> {
    let speeds = if text.contains(':') {
        let parts: Vec<&str> = text.split(':').collect();
        let [start, stop, step] = parts[..] else {
            return Err("expected START:STOP:STEP".into());
        };
        let (start, stop, step) = (number(start)?, number(stop)?, number(step)?);
        if !(step.is_finite() && step >= MIN_STEP) {
            return Err(format!(
                "STEP {step}: expected a finite step ≥ {MIN_STEP} m/s"
            ));
        }
        if !(start.is_finite() && stop.is_finite() && stop >= start) {
            return Err(format!("{start}:{stop}: expected finite START ≤ STOP"));
        }
        let intervals = ((stop - start) / step + 1e-9).floor();
        if intervals >= MAX_SPEEDS as f64 {
            return Err(format!("more than {MAX_SPEEDS} speeds"));
        }
        let mut v: Vec<f64> = (0..=intervals as usize)
            .map(|k| round(start + k as f64 * step))
            .collect();
        if let Some(&last) = v.last() {
            if stop - last > 1e-9 * step {
                v.push(stop);
            } else {
                *v.last_mut().expect("non-empty") = stop;
            }
        }
        v
    } else {
        text.split(',').map(number).collect::<Result<_, _>>()?
    };
    check_speeds(&speeds)?;
    Ok(Speeds(speeds))
}

/// Speeds as an analysis takes them: at least one, each a forward speed, finite and > 0 (m/s).
pub fn check_speeds(speeds: &[f64]) -> Result<(), String> {
    if speeds.is_empty() {
        return Err("no speeds".into());
    }
    match speeds.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
        Some(bad) => Err(format!(
            "speed {bad} m/s: speeds are forward speeds, finite and > 0 (a machine running \
             backwards is not modelled)"
        )),
        None => Ok(()),
    }
}

/// `--speed`: one forward speed (m/s), finite and > 0.
pub fn parse_speed(text: &str) -> Result<f64, String> {
    let v = number(text)?;
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!(
            "{v}: expected a forward speed in m/s, finite and > 0"
        ))
    }
}

/// A finite number (for comma-separated flags such as `--radius 30,-50`).
pub fn parse_finite(text: &str) -> Result<f64, String> {
    let v = number(text)?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{v}: expected a finite number"))
    }
}

fn number(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| format!("`{}` is not a number", s.trim()))
}

fn round(v: f64) -> f64 {
    (v * PER_METRE_PER_SECOND).round() / PER_METRE_PER_SECOND
}
