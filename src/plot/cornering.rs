//! Steady-cornering figures: steer torque, roll angle and steer angle against speed, one curve
//! per path radius (or roll angle) — seed 003's Fig 12b for the torque.

use super::figure::{ColorScheme, Figure, LegendPos, Series};

/// One family member: the steady turns at one radius (or roll angle) over speed.
#[derive(Debug, Clone, PartialEq)]
pub struct CorneringCurve {
    /// Legend entry, e.g. `"R = 50 m"`.
    pub label: String,
    /// The turns, by speed.
    pub points: Vec<CorneringPoint>,
}

/// One steady turn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CorneringPoint {
    /// Speed (m/s).
    pub speed: f64,
    /// Steer torque (N m; + turns the front left).
    pub steer_torque: f64,
    /// Roll angle (deg; + leans right).
    pub roll_deg: f64,
    /// Steer angle (deg; + turns left).
    pub steer_deg: f64,
}

/// The three figures (stem, figure): `steer-torque`, `roll`, `steer-angle`. `conditions` goes
/// into each subtitle (e.g. the turn direction and the sign conventions).
pub fn cornering_figures(
    vehicle: &str,
    conditions: &str,
    curves: &[CorneringCurve],
) -> Vec<(String, Figure)> {
    let quantity = |stem: &str, what: &str, axis: &str, get: fn(&CorneringPoint) -> f64| {
        let mut fig = Figure::new(
            format!("{vehicle}: {what} in steady turns"),
            "Speed (m/s)",
            axis,
        )
        .with_subtitle(conditions.to_string())
        .with_colors(ColorScheme::Sequential)
        .with_legend(LegendPos::Best, Some("Turn"));
        fig.y = fig.y.clone().including(&[0.0]);
        for c in curves {
            fig.push(Series::line(
                c.label.clone(),
                c.points.iter().map(|p| (p.speed, get(p))).collect(),
            ));
        }
        (stem.to_string(), fig)
    };
    vec![
        quantity("steer-torque", "steer torque", "Steer torque (N m)", |p| {
            p.steer_torque
        }),
        quantity("roll", "roll angle", "Roll angle (deg)", |p| p.roll_deg),
        quantity("steer-angle", "steer angle", "Steer angle (deg)", |p| {
            p.steer_deg
        }),
    ]
}
