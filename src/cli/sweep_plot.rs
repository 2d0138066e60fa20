//! `wobble sweep --plot DIR`: a tracked sweep as the plot layer's mode curves and shapes.

use std::path::{Path, PathBuf};

use wobble::analysis::sweep::{Root, SpeedPoint, Sweep};
use wobble::plot::{
    write_sweep_figures, ModeCurve, ModePoint, ModeShape, PlotError, ShapeComponent,
};

/// Smallest magnitude (relative to the largest coordinate) of a coordinate drawn in a phasor
/// diagram.
const SHAPE_FRACTION: f64 = 0.05;

/// Each branch cut into stretches of one name: one curve per stretch (a name changes branch
/// where two modes veer, see [`wobble::analysis::sweep`]).
pub fn curves(sweep: &Sweep) -> Vec<ModeCurve> {
    let mut out: Vec<ModeCurve> = Vec::new();
    for branch in 0..sweep.branches.len() {
        let mut current: Option<ModeCurve> = None;
        for p in &sweep.points {
            let Some(r) = p.roots.iter().find(|r| r.branch == branch) else {
                continue;
            };
            let point = ModePoint {
                speed: p.speed,
                real: r.value.re,
                imag: r.value.im,
                damping_ratio: r.damping_ratio,
            };
            match &mut current {
                Some(c) if c.name == r.name.as_str() => c.points.push(point),
                _ => {
                    out.extend(current.take());
                    current = Some(ModeCurve {
                        name: r.name.as_str().to_string(),
                        points: vec![point],
                    });
                }
            }
        }
        out.extend(current);
    }
    out
}

/// The point of `sweep` nearest to `speed` (m/s).
pub fn nearest(sweep: &Sweep, speed: f64) -> Option<&SpeedPoint> {
    sweep
        .points
        .iter()
        .min_by(|a, b| (a.speed - speed).abs().total_cmp(&(b.speed - speed).abs()))
}

/// The phasor data of every uniquely named mode at `point`.
pub fn shapes(point: &SpeedPoint) -> Vec<ModeShape> {
    point
        .roots
        .iter()
        .filter(|r| r.name.is_unique())
        .map(|r| shape(point.speed, r))
        .collect()
}

fn shape(speed: f64, r: &Root) -> ModeShape {
    let terms = r.shape.dominant(r.name.reference(), SHAPE_FRACTION);
    // the reference actually used is the one with magnitude 1 and phase 0
    let reference = terms
        .iter()
        .find(|(_, m, p)| (*m - 1.0).abs() < 1e-12 && p.abs() < 1e-9)
        .map_or(r.name.reference().as_str(), |(c, _, _)| c.as_str());
    ModeShape {
        name: r.name.as_str().to_string(),
        speed,
        real: r.value.re,
        imag: r.value.im,
        reference: reference.to_string(),
        amplitude_units: "angles in rad, lengths per wheelbase, slips as they are".to_string(),
        components: terms
            .iter()
            .map(|(c, m, p)| ShapeComponent {
                coordinate: c.as_str().to_string(),
                magnitude: *m,
                phase_deg: *p,
            })
            .collect(),
    }
}

/// Writes the sweep figures of `sweep` into `dir`, mode shapes at the speed nearest `at`.
pub fn write(dir: &Path, vehicle: &str, sweep: &Sweep, at: f64) -> Result<Vec<PathBuf>, PlotError> {
    let shapes = nearest(sweep, at).map(shapes).unwrap_or_default();
    write_sweep_figures(dir, vehicle, &curves(sweep), &shapes)
}
