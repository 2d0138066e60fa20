//! Manoeuvres: what is simulated from which start, as a [`TimeHistory`].
//!
//! - [`free_response`]: straight running at a speed from its trim, nobody steering (drive
//!   torque held at its trim value), an optional steer-torque pulse — the free response a test
//!   rider records for the modes (`wobble identify` reads it);
//! - [`super::ride::ride`]: the PID + preview rider on a path at a target speed.

use super::history::{Probe, Sample, TimeHistory};
use super::integrate::{integrate, Flow, IntegrateError, Method};
use super::path::Path;
use super::vehicles::{OpenLoop, Rider, Riding};
use crate::analysis::trim::{straight_trim, TrimError};
use crate::model::{Inputs, Loads, ModelError, ModelWorkspace, MotorcycleModel};

/// Time the pulse starts (s): the record shows the trim before it.
pub const PULSE_START: f64 = 0.1;

/// Roll beyond which the machine has fallen and the run ends (deg).
pub const FALLEN_DEG: f64 = 60.0;

/// Steer angle beyond which the front has flipped and the run ends (deg).
pub const FLIPPED_DEG: f64 = 80.0;

/// A steer-torque pulse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pulse {
    /// Torque (N m; + turns the front left).
    pub torque: f64,
    /// Duration (s), from [`PULSE_START`].
    pub duration: f64,
}

impl Pulse {
    /// The torque at `t`.
    pub fn at(&self, t: f64) -> f64 {
        if (PULSE_START..PULSE_START + self.duration).contains(&t) {
            self.torque
        } else {
            0.0
        }
    }
}

/// What can go wrong.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// No trim to start from.
    #[error(transparent)]
    Trim(#[from] TrimError),
    /// The integration failed before the first sample after the start.
    #[error(transparent)]
    Integrate(#[from] IntegrateError<ModelError>),
    /// Bad settings.
    #[error("{0}")]
    Settings(String),
    /// The rider's gains could not be designed.
    #[error(transparent)]
    Design(#[from] super::rider_design::DesignError),
    /// A steady state the rider needs does not exist.
    #[error(transparent)]
    Steady(#[from] super::steady::SteadyError),
}

/// How long, how often, and the filtered torque's cut-off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Record {
    /// Duration (s).
    pub duration: f64,
    /// Sample rate (Hz).
    pub rate: f64,
    /// Cut-off of `steer_torque_filtered` (Hz; below rate/2).
    pub cutoff: f64,
    /// Also record the loads at every sample ([`TimeHistory::loads`], docs/loads.md).
    pub loads: bool,
}

impl Default for Record {
    /// 5 s at 200 Hz, filtered at 10 Hz (seed 003's filter).
    fn default() -> Self {
        Record {
            duration: 5.0,
            rate: 200.0,
            cutoff: 10.0,
            loads: false,
        }
    }
}

/// Straight running at `speed` (m/s) from its trim with the drive torque held and `pulse`
/// on the steer, recorded as `record` says. A run that fails (a tyre leaves the
/// ground, the machine falls past [`FALLEN_DEG`]) ends there with what was computed and the
/// reason in [`TimeHistory::stopped`].
pub fn free_response(
    model: &MotorcycleModel,
    speed: f64,
    pulse: Option<Pulse>,
    record: Record,
    method: Method,
) -> Result<TimeHistory, SimError> {
    check_record(&record)?;
    let trim = straight_trim(model, speed)?;
    let x0 = model.full_from_reduced(&trim.state);
    let drive = trim.drive_torque;
    let rider = OpenLoop {
        drive_torque: drive,
        steer_torque: move |t: f64| trim.steer_torque + pulse.map_or(0.0, |p| p.at(t)),
    };
    let probe = Probe::of(model);
    let observe = |t: f64, x: &[f64], z: &[f64]| {
        let inputs = rider.act(model, t, x, z, &mut []);
        let (px, py) = probe.position(x);
        (inputs, speed, 0.0, -Path::Straight.error_at(px, py).lateral)
    };
    let (samples, stopped) = record_run(model, &rider, x0, record, method, observe)?;
    let pulse_text = pulse.map_or("no pulse".to_string(), |p| {
        format!(
            "steer-torque pulse {} N m for {} s from {PULSE_START} s",
            p.torque, p.duration
        )
    });
    finish(
        format!(
            "wobble simulate: free response from straight running at {speed} m/s, drive torque \
             held at {drive:.4} N m, nobody steering, {pulse_text}; {} Hz",
            record.rate
        ),
        samples,
        stopped,
        record,
    )
}

/// What a run recorded: its samples and, when asked, the loads at each.
pub(super) type Recorded = (Vec<Sample>, Vec<Loads>);

/// The samples and the filtered torque into a history.
pub(super) fn finish(
    description: String,
    (samples, loads): Recorded,
    stopped: Option<String>,
    record: Record,
) -> Result<TimeHistory, SimError> {
    let mut history = TimeHistory {
        description,
        samples,
        rate: record.rate,
        stopped,
        loads,
    };
    history
        .filter_steer_torque(record.cutoff)
        .map_err(|e| SimError::Settings(e.to_string()))?;
    Ok(history)
}

/// Checks `record`'s numbers.
pub(super) fn check_record(record: &Record) -> Result<(), SimError> {
    let Record {
        duration,
        rate,
        cutoff,
        ..
    } = *record;
    if rate > 2.0 * cutoff && cutoff > 0.0 && duration > 0.0 && duration.is_finite() {
        Ok(())
    } else {
        Err(SimError::Settings(format!(
            "need a duration > 0 and a cut-off > 0 below half the sample rate (duration \
             {duration} s, rate {rate} Hz, cut-off {cutoff} Hz)"
        )))
    }
}

/// Integrates `model` ridden by `rider` from `x0` (the model's full state, then the rider's
/// states) as `record` says and samples it; `observe(t, x, z)` says what the rider did at a
/// sample and where the machine is (inputs, target speed in m/s, target roll in rad, distance
/// from the path in m, + left of it). A run that fails (a tyre leaves
/// the ground, the machine falls past [`FALLEN_DEG`], the steer passes [`FLIPPED_DEG`]) ends there with what was computed and
/// the reason; a failure before the first step is an error.
pub(super) fn record_run<R: Rider>(
    model: &MotorcycleModel,
    rider: &R,
    x0: Vec<f64>,
    record: Record,
    method: Method,
    observe: impl Fn(f64, &[f64], &[f64]) -> (Inputs, f64, f64, f64),
) -> Result<(Recorded, Option<String>), SimError> {
    let mut sim = Riding::new(model, rider);
    let n = sim.model_len();
    let probe = Probe::of(model);
    let mut samples = Vec::new();
    let mut loads = Vec::new();
    // the loads' own evaluation buffers, made only when the run records loads
    let mut loads_ws = record.loads.then(|| ModelWorkspace::new(model));
    let mut fallen = None;
    let result = integrate(
        &mut sim,
        0.0,
        &x0,
        record.duration,
        1.0 / record.rate,
        method,
        |t, x| {
            let (xm, z) = x.split_at(n);
            let (inputs, speed, roll, path_error) = observe(t, xm, z);
            samples.push(probe.sample(t, xm, &inputs, path_error, (speed, roll)));
            super::watch::sampled();
            if let Some(ws) = loads_ws.as_mut() {
                match model.loads_in(ws, &model.reduced_from_full(xm), &inputs) {
                    Ok(l) => loads.push(l),
                    Err(e) => {
                        fallen = Some(format!("at t = {t:.3} s the loads failed: {e}"));
                        return Flow::Stop;
                    }
                }
            }
            if super::watch::stop_requested() {
                fallen = Some(format!("at t = {t:.3} s: interrupted"));
                Flow::Stop
            } else if probe.roll(xm).to_degrees().abs() > FALLEN_DEG {
                fallen = Some(format!(
                    "at t = {t:.3} s the roll passed {FALLEN_DEG}°: the machine has fallen"
                ));
                Flow::Stop
            } else if probe.steer(xm).to_degrees().abs() > FLIPPED_DEG {
                fallen = Some(format!(
                    "at t = {t:.3} s the steer angle passed {FLIPPED_DEG}°: the front has flipped"
                ));
                Flow::Stop
            } else {
                Flow::Continue
            }
        },
    );
    let stopped = match result {
        Ok(_) => fallen,
        Err(e) if samples.len() > 1 => Some(e.to_string()),
        Err(e) => return Err(e.into()),
    };
    if record.loads {
        // a sample whose loads failed ended the run: both lists end together
        samples.truncate(loads.len());
    }
    Ok(((samples, loads), stopped))
}
