//! `--radius` / `--lean-deg`: the steady turn an analysis is made about.

use anyhow::anyhow;
use clap::Args;
pub use wobble::analysis::cornering::{describe, round6, Turn};

use super::speeds::parse_finite;
use super::Failure;

/// The turn of `wobble trim`, `modes`, `sweep` and `corner` (straight running when neither is
/// given, which `corner` refuses).
#[derive(Debug, Args)]
pub struct TurnArgs {
    /// A steady turn of this path radius (m) instead of straight running; > 0 turns left,
    /// < 0 right (a comma list with `sweep` and `corner`: one sweep or curve per radius).
    #[arg(long, conflicts_with = "lean_deg", allow_hyphen_values = true, value_delimiter = ',',
          value_parser = parse_finite, num_args = 1)]
    radius: Vec<f64>,
    /// A steady turn at this lean (roll) angle (deg; > 0 leans into a left turn, < 0 into a
    /// right turn, 0 is straight running; a comma list with `sweep` and `corner`).
    #[arg(long, allow_hyphen_values = true, value_delimiter = ',', value_parser = parse_finite,
          num_args = 1)]
    lean_deg: Vec<f64>,
}

impl TurnArgs {
    /// The turns asked for (`None` = straight running); `single` refuses lists.
    pub fn turns(&self, single: bool) -> Result<Vec<Option<Turn>>, Failure> {
        let (flag, values) = match (self.radius.is_empty(), self.lean_deg.is_empty()) {
            (false, _) => ("--radius", &self.radius),
            (true, false) => ("--lean-deg", &self.lean_deg),
            (true, true) => return Ok(vec![None]),
        };
        let text = || {
            values
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(",")
        };
        if single && values.len() > 1 {
            return Err(Failure::input(anyhow!(
                "{flag} {}: one value here (lists are for `wobble sweep` and `wobble corner`)",
                text()
            )));
        }
        values
            .iter()
            .map(|v| parse_turn(flag == "--radius", *v))
            .collect::<Result<_, String>>()
            .map_err(|e| Failure::input(anyhow!("{flag} {}: {e}", text())))
    }
}

/// A radius (m) or lean (deg) as a turn (see [`Turn::from_radius`], [`Turn::from_lean_deg`]).
fn parse_turn(is_radius: bool, value: f64) -> Result<Option<Turn>, String> {
    if is_radius {
        Turn::from_radius(value).map(Some)
    } else {
        Turn::from_lean_deg(value)
    }
}
