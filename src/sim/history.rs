//! A simulated time history: the motorcycle's standard channels at each sample, as a CSV a
//! spreadsheet or `wobble identify` reads.

use std::io::Write;

use crate::model::{Inputs, MotorcycleModel};

/// The channels, their units and what they are (CSV columns in this order).
pub const CHANNELS: [(&str, &str, &str); 17] = [
    ("time", "s", "time"),
    ("x", "m", "ground x of the rear frame's origin"),
    ("y", "m", "ground y of the rear frame's origin (+ left)"),
    ("yaw_deg", "deg", "yaw of the rear frame (+ left)"),
    ("speed", "m/s", "forward speed of the rear frame"),
    ("roll_deg", "deg", "roll of the rear frame (+ leans right)"),
    ("steer_deg", "deg", "steer angle (+ turns the front left)"),
    ("roll_rate", "rad/s", "roll rate of the rear frame (body x)"),
    ("steer_rate", "rad/s", "steer rate"),
    ("yaw_rate", "rad/s", "yaw rate of the rear frame (body z)"),
    (
        "steer_torque",
        "N m",
        "steer torque applied (+ turns the front left)",
    ),
    (
        "steer_torque_filtered",
        "N m",
        "steer torque, zero-phase low-passed",
    ),
    ("drive_torque", "N m", "drive torque on the rear wheel"),
    ("brake_torque", "N m", "front plus rear brake torque"),
    (
        "path_error",
        "m",
        "distance of the rear frame's origin from the path (+ left of it)",
    ),
    ("target_speed", "m/s", "the rider's target speed"),
    (
        "target_roll_deg",
        "deg",
        "the rider's target roll after its lag (0 with nobody steering)",
    ),
];

/// One sample: the values of [`CHANNELS`] in order.
pub type Sample = [f64; CHANNELS.len()];

/// Full-state indices of the channels read from the state (the rider reads them too).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probe {
    pub(crate) x: usize,
    pub(crate) y: usize,
    pub(crate) yaw: usize,
    pub(crate) speed: usize,
    pub(crate) roll: usize,
    pub(crate) steer: usize,
    pub(crate) roll_rate: usize,
    pub(crate) steer_rate: usize,
    pub(crate) yaw_rate: usize,
}

impl Probe {
    /// The probe of `model`'s full state.
    pub fn of(model: &MotorcycleModel) -> Self {
        let l = model.layout();
        let pos = |n: &str| l.full_position(n).expect("every motorcycle has it");
        let rate = |n: &str| l.full_index(l.at(n));
        Probe {
            x: pos("x"),
            y: pos("y"),
            yaw: pos("yaw"),
            speed: rate("forward_speed"),
            roll: pos("roll"),
            steer: pos("steer"),
            roll_rate: rate("roll_rate"),
            steer_rate: rate("steer_rate"),
            yaw_rate: rate("yaw_rate"),
        }
    }

    /// The sample at time `t` of the full state `x` with `inputs`, the signed distance from
    /// the path `path_error` (m, + left of it) and the rider's `targets` (speed in m/s, roll
    /// in rad); `steer_torque_filtered` is NaN until [`TimeHistory::filter_steer_torque`].
    pub fn sample(
        &self,
        t: f64,
        x: &[f64],
        inputs: &Inputs,
        path_error: f64,
        targets: (f64, f64),
    ) -> Sample {
        [
            t,
            x[self.x],
            x[self.y],
            x[self.yaw].to_degrees(),
            x[self.speed],
            x[self.roll].to_degrees(),
            x[self.steer].to_degrees(),
            x[self.roll_rate],
            x[self.steer_rate],
            x[self.yaw_rate],
            inputs.steer_torque,
            f64::NAN,
            inputs.drive_torque,
            inputs.front_brake + inputs.rear_brake,
            path_error,
            targets.0,
            targets.1.to_degrees(),
        ]
    }

    /// Ground position (x, y) of the rear frame's origin (m) in the full state `x`.
    pub fn position(&self, x: &[f64]) -> (f64, f64) {
        (x[self.x], x[self.y])
    }

    /// Steer angle (rad) of the full state `x`.
    pub fn steer(&self, x: &[f64]) -> f64 {
        x[self.steer]
    }

    /// Roll (rad) of the full state `x`.
    pub fn roll(&self, x: &[f64]) -> f64 {
        x[self.roll]
    }
}

/// A run's samples with what produced them.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeHistory {
    /// One line saying what was simulated (the CSV's first comment).
    pub description: String,
    /// The samples, in time order.
    pub samples: Vec<Sample>,
    /// Sample rate (Hz).
    pub rate: f64,
    /// Why the run ended before its end time, if it did.
    pub stopped: Option<String>,
    /// The loads at every sample when the run recorded them ([`super::maneuver::Record::loads`]),
    /// else empty; in axes turned with the heading (x forward, y left, z up).
    pub loads: Vec<crate::model::Loads>,
}

/// The column of the channel `name` in a [`Sample`].
fn column(name: &str) -> Option<usize> {
    CHANNELS.iter().position(|c| c.0 == name)
}

impl TimeHistory {
    /// The channel `name`'s values.
    pub fn channel(&self, name: &str) -> Option<Vec<f64>> {
        let k = column(name)?;
        Some(self.samples.iter().map(|s| s[k]).collect())
    }

    /// Fills `steer_torque_filtered` with the steer torque low-passed at `cutoff` Hz (zero
    /// phase, [`super::filter`]).
    pub fn filter_steer_torque(&mut self, cutoff: f64) -> Result<(), super::filter::FilterError> {
        let raw = self.channel("steer_torque").expect("a channel");
        let filtered = super::filter::zero_phase_low_pass(&raw, self.rate, cutoff)?;
        let k = column("steer_torque_filtered").expect("a channel");
        for (s, f) in self.samples.iter_mut().zip(filtered) {
            s[k] = f;
        }
        Ok(())
    }

    /// Writes the CSV: `#` comments (what was simulated, the units), the header, one row per
    /// sample in the shortest form that reads back to the same number.
    pub fn write_csv(&self, mut out: impl Write) -> std::io::Result<()> {
        writeln!(out, "# {}", self.description)?;
        if let Some(why) = &self.stopped {
            writeln!(out, "# stopped early: {why}")?;
        }
        let units: Vec<String> = CHANNELS
            .iter()
            .map(|(n, u, _)| format!("{n} ({u})"))
            .collect();
        writeln!(out, "# units: {}", units.join(", "))?;
        let names: Vec<&str> = CHANNELS.iter().map(|c| c.0).collect();
        writeln!(out, "{}", names.join(","))?;
        for s in &self.samples {
            let row: Vec<String> = s.iter().map(|v| format!("{v}")).collect();
            writeln!(out, "{}", row.join(","))?;
        }
        Ok(())
    }
}

/// The largest load of one joint (or bearing) over a run.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LoadPeak {
    /// The joint's coordinate name, or `upper_head_bearing` / `lower_head_bearing`.
    pub load: String,
    /// What it is, in words.
    pub label: String,
    /// Largest |force| over the run (N).
    pub force: f64,
    /// When (s).
    pub time: f64,
    /// The force then (N; axes turned with the heading).
    pub components: [f64; 3],
}

impl TimeHistory {
    /// The largest force through every joint and steering-head bearing over the run, with when
    /// it occurred; empty when the run did not record its loads.
    pub fn load_peaks(&self) -> Vec<LoadPeak> {
        let Some(first) = self.loads.first() else {
            return Vec::new();
        };
        let norm = |f: &[f64; 3]| (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
        let mut peaks: Vec<LoadPeak> = first
            .joints
            .iter()
            .map(|j| LoadPeak {
                load: j.joint.to_string(),
                label: j.label.clone(),
                force: f64::NEG_INFINITY,
                time: f64::NAN,
                components: [f64::NAN; 3],
            })
            .collect();
        if first.head_bearings.is_some() {
            for (load, label) in [
                ("upper_head_bearing", "upper head bearing"),
                ("lower_head_bearing", "lower head bearing"),
            ] {
                peaks.push(LoadPeak {
                    load: load.into(),
                    label: label.into(),
                    force: f64::NEG_INFINITY,
                    time: f64::NAN,
                    components: [f64::NAN; 3],
                });
            }
        }
        for (sample, loads) in self.samples.iter().zip(&self.loads) {
            let bearings = loads.head_bearings.iter().flat_map(|b| [b.upper, b.lower]);
            let forces = loads.joints.iter().map(|j| j.force).chain(bearings);
            for (peak, f) in peaks.iter_mut().zip(forces) {
                if norm(&f) > peak.force {
                    peak.force = norm(&f);
                    peak.time = sample[0];
                    peak.components = f;
                }
            }
        }
        peaks
    }
}
