//! Writing a modal measurement file in the canonical columns (what [`super::read::read()`] reads back).

use std::io::Write;

use super::ModalPoint;
use crate::analysis::cornering::Turn;

/// Decimals (deg) a lean angle is written with: the lean comes back from radians as
/// 29.999999999999996; rounded it is 30, and reads back as the same turn.
const LEAN_PER_DEG: f64 = 1e9;

/// Writes `points` as a modal file: `speed,mode,real,frequency,real_sigma,frequency_sigma`
/// (m/s, -, 1/s, Hz, 1/s, Hz) and, when any point is in a steady turn, `radius` (m, + left) or
/// `lean_deg` (deg, + into a left turn; straight points leave it empty). Numbers are written in
/// the shortest form that reads back to the same `f64` (a lean rounded to 1e-9 deg). Points
/// whose turns mix radii and leans cannot be one file: an `InvalidInput` error, nothing written.
pub fn write_modal(points: &[ModalPoint], mut out: impl Write) -> std::io::Result<()> {
    let radius = points
        .iter()
        .any(|p| matches!(p.turn, Some(Turn::Radius(_))));
    let lean = points.iter().any(|p| matches!(p.turn, Some(Turn::Roll(_))));
    let turn_column = match (radius, lean) {
        (true, true) => {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "points in turns given by radius and by lean cannot share one measurement file",
            ))
        }
        (true, false) => ",radius",
        (false, true) => ",lean_deg",
        (false, false) => "",
    };
    writeln!(
        out,
        "speed,mode,real,frequency,real_sigma,frequency_sigma{turn_column}"
    )?;
    for p in points {
        write!(
            out,
            "{},{},{},{},{},{}",
            p.speed, p.mode, p.real, p.frequency, p.real_sigma, p.frequency_sigma
        )?;
        match (turn_column.is_empty(), p.turn) {
            (true, _) => {}
            (false, None) => write!(out, ",")?,
            (false, Some(Turn::Radius(r))) => write!(out, ",{r}")?,
            (false, Some(Turn::Roll(phi))) => {
                let lean = (-phi.to_degrees() * LEAN_PER_DEG).round() / LEAN_PER_DEG;
                write!(out, ",{lean}")?
            }
        }
        writeln!(out)?;
    }
    Ok(())
}
