//! The steady states a ride passes through: straight running and the steady turns of the
//! path's curvatures on a grid of speeds ([`crate::analysis::cornering::steady_turn`]), solved
//! once before a run, and tables over that grid interpolated linearly in speed and curvature
//! during it — the rider's feed-forward ([`Steady`]) and gains.

use crate::analysis::cornering::{steady_turn, steady_turn_near, CorneringError, SteadyTurn, Turn};
use crate::analysis::trim::straight_trim;
use crate::model::{Inputs, MotorcycleModel};

/// What holds a steady turn: the feed-forward at one speed and curvature.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Steady {
    /// Roll (rad, + right).
    pub roll: f64,
    /// Steer torque (N m, + turns the front left).
    pub steer_torque: f64,
    /// Drive torque on the rear wheel (N m).
    pub drive_torque: f64,
    /// Sideslip of the rear frame origin's velocity from the heading (rad, + left).
    pub sideslip: f64,
}

/// A value that can be interpolated: `a + w·(b − a)`.
pub trait Mix: Copy {
    /// `a + w·(b − a)`, entry by entry.
    fn mix(a: Self, b: Self, w: f64) -> Self;
}

impl Mix for Steady {
    fn mix(a: Self, b: Self, w: f64) -> Self {
        let m = |x: f64, y: f64| x + w * (y - x);
        Steady {
            roll: m(a.roll, b.roll),
            steer_torque: m(a.steer_torque, b.steer_torque),
            drive_torque: m(a.drive_torque, b.drive_torque),
            sideslip: m(a.sideslip, b.sideslip),
        }
    }
}

/// Values on a grid of speeds × curvatures.
#[derive(Debug, Clone, PartialEq)]
pub struct Table<T> {
    /// Speeds (m/s), increasing.
    pub speeds: Vec<f64>,
    /// Curvatures (1/m, + left), increasing, 0 among them.
    pub curvatures: Vec<f64>,
    /// `values[i][j]`: at `speeds[i]` and `curvatures[j]`.
    pub values: Vec<Vec<T>>,
}

impl<T: Mix> Table<T> {
    /// The value at `speed` (m/s) and `curvature` (1/m), linear in both between the grid's
    /// points; outside the grid, the nearest edge's value (a run's target speeds and its
    /// path's curvatures are inside by construction).
    pub fn at(&self, speed: f64, curvature: f64) -> T {
        let (i, wi) = bracket(&self.speeds, speed);
        let (j, wj) = bracket(&self.curvatures, curvature);
        let i1 = (i + 1).min(self.speeds.len() - 1);
        let j1 = (j + 1).min(self.curvatures.len() - 1);
        let v = &self.values;
        let low = T::mix(v[i][j], v[i][j1], wj);
        let high = T::mix(v[i1][j], v[i1][j1], wj);
        T::mix(low, high, wi)
    }
}

impl<T> Table<T> {
    /// The same grid with `f` of each value.
    pub fn map<U>(&self, f: impl Fn(&T) -> U) -> Table<U> {
        Table {
            speeds: self.speeds.clone(),
            curvatures: self.curvatures.clone(),
            values: self
                .values
                .iter()
                .map(|row| row.iter().map(&f).collect())
                .collect(),
        }
    }
}

/// The index k and weight w with `value` ≈ grid[k] + w·(grid[k+1] − grid[k]), w ∈ [0, 1]
/// (w = 0 at and beyond the ends).
fn bracket(grid: &[f64], value: f64) -> (usize, f64) {
    let k = grid.partition_point(|g| *g <= value);
    if k == 0 {
        return (0, 0.0);
    }
    if k == grid.len() {
        return (grid.len() - 1, 0.0);
    }
    let (a, b) = (grid[k - 1], grid[k]);
    (k - 1, (value - a) / (b - a))
}

/// A steady state of the grid: what holds it and the state itself.
#[derive(Debug, Clone, PartialEq)]
pub struct OperatingPoint {
    /// Speed (m/s).
    pub speed: f64,
    /// Path curvature (1/m, + left; 0: straight running).
    pub curvature: f64,
    /// The model's reduced state.
    pub state: Vec<f64>,
    /// The inputs that hold it.
    pub inputs: Inputs,
    /// Roll, torques and sideslip.
    pub steady: Steady,
    /// Total mass (kg) and height of the centre of mass (m) of the straight trim.
    pub mass_height: (f64, f64),
}

/// Why the steady states of a ride could not all be found.
#[derive(Debug, thiserror::Error)]
#[error(
    "the rider needs the steady state at {speed} m/s with path radius {radius:.3} m (its gains \
     and feed-forward come from it), and there is none: {cause}"
)]
pub struct SteadyError {
    /// Speed (m/s).
    pub speed: f64,
    /// Radius (m, + left; inf: straight).
    pub radius: f64,
    /// Why (boxed: the cornering error is large).
    pub cause: Box<CorneringError>,
}

/// The steady states of `model` at every speed of `speeds` (m/s) and curvature of
/// `curvatures` (1/m; 0 is added, duplicates dropped); each turn's Newton starts from the
/// previous speed's.
pub fn solve(
    model: &MotorcycleModel,
    speeds: &[f64],
    curvatures: &[f64],
) -> Result<Table<OperatingPoint>, SteadyError> {
    let mut speeds = speeds.to_vec();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    let mut curvatures: Vec<f64> = curvatures.iter().copied().chain([0.0]).collect();
    curvatures.sort_by(f64::total_cmp);
    curvatures.dedup();
    let fail = |speed: f64, radius: f64| {
        move |cause| SteadyError {
            speed,
            radius,
            cause: Box::new(cause),
        }
    };
    let mut values = Vec::with_capacity(speeds.len());
    let mut previous: Vec<Option<SteadyTurn>> = vec![None; curvatures.len()];
    for &speed in &speeds {
        let trim = straight_trim(model, speed).map_err(|e| fail(speed, f64::INFINITY)(e.into()))?;
        let mass_height = (trim.total_mass, trim.cg[2]);
        let mut row = Vec::with_capacity(curvatures.len());
        for (j, &curvature) in curvatures.iter().enumerate() {
            if curvature == 0.0 {
                row.push(OperatingPoint {
                    speed,
                    curvature,
                    state: trim.state.clone(),
                    inputs: trim.inputs(),
                    steady: Steady {
                        roll: 0.0,
                        steer_torque: trim.steer_torque,
                        drive_torque: trim.drive_torque,
                        sideslip: 0.0,
                    },
                    mass_height,
                });
                continue;
            }
            let turn = Turn::Radius(1.0 / curvature);
            let solved = match &previous[j] {
                Some(near) => steady_turn_near(model, speed, turn, near),
                None => steady_turn(model, speed, turn),
            }
            .map_err(fail(speed, 1.0 / curvature))?;
            row.push(OperatingPoint {
                speed,
                curvature,
                state: solved.state.clone(),
                inputs: solved.inputs(),
                steady: Steady {
                    roll: solved.roll,
                    steer_torque: solved.steer_torque,
                    drive_torque: solved.drive_torque,
                    sideslip: solved.sideslip,
                },
                mass_height,
            });
            previous[j] = Some(solved);
        }
        values.push(row);
    }
    Ok(Table {
        speeds,
        curvatures,
        values,
    })
}
