//! A simulation as asked for ([`Asked`]: a manoeuvre, its speed and path, a pulse, the
//! record), checked into a [`Plan`] and run ([`simulate`]) on the motorcycle: the free
//! response or the PID + preview rider, with what to warn about and a [`Summary`] (peaks,
//! the steady part). Shared by `wobble simulate`, simulate studies and the library facade.

use std::fmt::Display;

use clap::ValueEnum;
use serde::Deserialize;

use super::history::TimeHistory;
use super::integrate::Method;
use super::maneuver::{free_response, Pulse, Record, SimError};
use super::path::Path;
use super::ride::{ride, Ride};
use super::rider::SpeedTarget;
use super::rider_design::DesignPoint;
use crate::model::MotorcycleModel;

/// The manoeuvres (in a study's `[simulate]` table as on the command line: `"straight"`,
/// `"circle"`, `"lane-change"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Maneuver {
    /// Straight running from its trim (with `--no-rider`: the free response).
    Straight,
    /// A straight lead-in, then a circle of `--radius` (seed 003 Fig 11).
    Circle,
    /// A lane change of `--offset` over `--length` (1 − cos shape).
    LaneChange,
}

/// Time at the speed the default lead-in lasts (s).
pub const LEAD_TIME: f64 = 4.0;
/// Default duration (s).
pub const DURATION: f64 = 5.0;
/// Default sample rate of the output (Hz).
pub const RATE: f64 = 200.0;
/// Default cut-off of the filtered steer torque (Hz).
pub const CUTOFF: f64 = 10.0;
/// Default fraction of the run the steady summary is over.
pub const STEADY_PART: f64 = 0.25;

/// A simulation as asked for, before its checks: `wobble simulate`'s flags (less the
/// acceleration sweep's `--accel`, `--until-speed`, `--extrapolate`) or, key for key, a
/// simulate study's `[simulate]` table. `None` takes the subcommand's default.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Asked {
    /// The manoeuvre (required).
    pub maneuver: Option<Maneuver>,
    /// Speed of the straight running it starts from and the rider's target (m/s; required).
    pub speed: Option<f64>,
    /// Path radius of `circle` (m; > 0 left).
    pub radius: Option<f64>,
    /// Straight lead-in before the circle (m; default 4 s at the speed).
    pub lead_in: Option<f64>,
    /// Lateral offset of `lane-change` (m; > 0 left).
    pub offset: Option<f64>,
    /// Length of the lane change (m).
    pub length: Option<f64>,
    /// Where the lane change starts (m; default 4 s at the speed).
    pub lane_start: Option<f64>,
    /// A steer-torque pulse `[TORQUE, DURATION]` (N m, s) from 0.1 s; empty for none.
    #[serde(default)]
    pub pulse: Vec<f64>,
    /// Nobody steering (the free response; only `straight`).
    #[serde(default)]
    pub no_rider: bool,
    /// Duration (s; default 5).
    pub duration: Option<f64>,
    /// Sample rate of the output (Hz; default 200).
    pub rate: Option<f64>,
    /// Cut-off of the filtered steer torque (Hz; default 10).
    pub cutoff: Option<f64>,
    /// The steady summary's fraction of the run (default 0.25).
    pub steady_part: Option<f64>,
    /// Record the loads at every sample (docs/loads.md).
    #[serde(default)]
    pub loads: bool,
}

/// How a message names a setting: as `wobble simulate`'s flag or as a study's key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spelling {
    /// `--lead-in 5`.
    Flag,
    /// `lead_in = 5`.
    Key,
}

impl Spelling {
    /// The setting `key` (as the study writes it): `--lead-in` or `lead_in`.
    fn name(self, key: &str) -> String {
        match self {
            Spelling::Flag => format!("--{}", key.replace('_', "-")),
            Spelling::Key => key.to_string(),
        }
    }

    /// The setting `key` with `value`: `--radius 0.5` or `radius = 0.5`.
    fn given(self, key: &str, value: impl Display) -> String {
        match self {
            Spelling::Flag => format!("{} {value}", self.name(key)),
            Spelling::Key => format!("{key} = {value}"),
        }
    }

    /// Several settings with their values, as the user would write them together.
    fn all_given(self, given: &[String]) -> String {
        given.join(match self {
            Spelling::Flag => " ",
            Spelling::Key => ", ",
        })
    }

    /// The manoeuvre's name: `Circle` (the subcommand's messages) or `circle`.
    fn maneuver(self, maneuver: Maneuver) -> String {
        // as both spell it: `--maneuver straight`, `maneuver = "straight"`
        maneuver
            .to_possible_value()
            .map_or_else(|| format!("{maneuver:?}"), |v| v.get_name().to_string())
    }
}

/// A simulation, its settings checked: what [`simulate`] runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plan {
    /// The manoeuvre.
    pub maneuver: Maneuver,
    /// Speed (m/s).
    pub speed: f64,
    /// The path to follow (the rider's; `Straight` for the free response).
    pub path: Path,
    /// The steer-torque pulse.
    pub pulse: Option<Pulse>,
    /// Nobody steering.
    pub no_rider: bool,
    /// Duration, sample rate and cut-off.
    pub record: Record,
    /// The steady summary's fraction of the run.
    pub steady_part: f64,
}

impl Plan {
    /// The path to follow over the distance the run could travel, (x, y) in m: empty for the
    /// free response, which has none.
    pub fn target(&self) -> Vec<(f64, f64)> {
        if self.no_rider {
            Vec::new()
        } else {
            self.path.points(1.1 * self.speed * self.record.duration)
        }
    }

    /// Start of the steady part (s).
    pub fn steady_from(&self) -> f64 {
        self.record.duration * (1.0 - self.steady_part)
    }
}

impl Asked {
    /// Checks the settings (messages in `spelling`): bad ones are input failures.
    pub fn check(&self, spelling: Spelling) -> Result<Plan, SimError> {
        let s = spelling;
        let bad = SimError::Settings;
        let maneuver = self.maneuver.ok_or_else(|| {
            bad(format!(
                "a simulation needs {} (straight, circle or lane-change)",
                s.given("maneuver", "M")
            ))
        })?;
        let speed = self.speed.ok_or_else(|| {
            bad(format!(
                "a simulation needs {} (m/s)",
                s.given("speed", "V")
            ))
        })?;
        if !(speed.is_finite() && speed > 0.0) {
            return Err(bad(format!(
                "{}: a speed > 0 (m/s)",
                s.given("speed", speed)
            )));
        }
        if self.no_rider && maneuver != Maneuver::Straight {
            return Err(bad(format!(
                "{}: only `straight` is ridden by nobody (a path needs the rider)",
                s.name("no_rider")
            )));
        }
        let steady_part = self.steady_part.unwrap_or(STEADY_PART);
        if !(steady_part > 0.0 && steady_part <= 1.0) {
            return Err(bad(format!(
                "{}: a fraction in (0, 1]",
                s.given("steady_part", steady_part)
            )));
        }
        let path = self.path_of(maneuver, speed, s)?;
        let pulse = self.pulse_of(s)?;
        let record = Record {
            duration: self.duration.unwrap_or(DURATION),
            rate: self.rate.unwrap_or(RATE),
            cutoff: self.cutoff.unwrap_or(CUTOFF),
            loads: self.loads,
        };
        check_record(&record, s)?;
        Ok(Plan {
            maneuver,
            speed,
            path,
            pulse,
            no_rider: self.no_rider,
            record,
            steady_part,
        })
    }

    /// The path of `maneuver` at `speed` (m/s), its settings checked.
    fn path_of(&self, maneuver: Maneuver, speed: f64, s: Spelling) -> Result<Path, SimError> {
        let bad = SimError::Settings;
        let lead = |given: Option<f64>, key: &str| -> Result<f64, SimError> {
            let v = given.unwrap_or(LEAD_TIME * speed);
            if v.is_finite() && v >= 0.0 {
                Ok(v)
            } else {
                Err(bad(format!("{}: a distance ≥ 0 (m)", s.given(key, v))))
            }
        };
        let only = |key: &str, given: bool| -> Result<(), SimError> {
            if given {
                Err(bad(format!(
                    "{} belongs to another manoeuvre than `{}`",
                    s.name(key),
                    s.maneuver(maneuver)
                )))
            } else {
                Ok(())
            }
        };
        match maneuver {
            Maneuver::Straight => {
                only("radius", self.radius.is_some())?;
                only("offset", self.offset.is_some())?;
                Ok(Path::Straight)
            }
            Maneuver::Circle => {
                only("offset", self.offset.is_some())?;
                let radius = self.radius.ok_or_else(|| {
                    bad(format!(
                        "`circle` needs {} (m; > 0 left, < 0 right)",
                        s.given("radius", "R")
                    ))
                })?;
                if !(radius.is_finite() && radius.abs() >= 1.0) {
                    return Err(bad(format!(
                        "{}: a finite radius of at least 1 m in size",
                        s.given("radius", radius)
                    )));
                }
                Ok(Path::Circle {
                    lead_in: lead(self.lead_in, "lead_in")?,
                    radius,
                })
            }
            Maneuver::LaneChange => {
                only("radius", self.radius.is_some())?;
                let (Some(offset), Some(length)) = (self.offset, self.length) else {
                    return Err(bad(format!(
                        "`lane-change` needs {} (m) and {} (m)",
                        s.given("offset", "D"),
                        s.given("length", "L")
                    )));
                };
                if !(offset.is_finite() && offset != 0.0 && length.is_finite() && length > 0.0) {
                    return Err(bad(format!(
                        "{}: a finite offset ≠ 0 and a length > 0 (m)",
                        s.all_given(&[s.given("offset", offset), s.given("length", length)])
                    )));
                }
                Ok(Path::LaneChange {
                    start: lead(self.lane_start, "lane_start")?,
                    length,
                    offset,
                })
            }
        }
    }

    /// The steer-torque pulse, checked.
    fn pulse_of(&self, s: Spelling) -> Result<Option<Pulse>, SimError> {
        match self.pulse.as_slice() {
            [] => Ok(None),
            [torque, duration] if torque.is_finite() && *duration > 0.0 && duration.is_finite() => {
                Ok(Some(Pulse {
                    torque: *torque,
                    duration: *duration,
                }))
            }
            _ => Err(SimError::Settings(format!(
                "{}: TORQUE,DURATION with a finite torque (N m) and a duration > 0 (s)",
                s.given("pulse", format!("{:?}", self.pulse))
            ))),
        }
    }
}

/// Most samples one run, or an acceleration sweep's runs together, may record (duration ×
/// rate): ten million, 1.4 GB of history (a 20 s run at 200 Hz has 4000). Beyond it the run
/// would exhaust the memory or never end; a rate of 1e300 Hz is a typo, not a request.
pub const MAX_SAMPLES: f64 = 1e7;

/// Duration, rate and cut-off, checked (messages in `s`): finite, > 0, the cut-off below half
/// the rate, at most [`MAX_SAMPLES`] samples.
fn check_record(record: &Record, s: Spelling) -> Result<(), SimError> {
    let bad = SimError::Settings;
    let Record {
        duration,
        rate,
        cutoff,
        ..
    } = *record;
    if !(duration.is_finite() && duration > 0.0) {
        return Err(bad(format!(
            "{}: a duration > 0 (s)",
            s.given("duration", num(duration))
        )));
    }
    if !(rate.is_finite() && rate > 0.0) {
        return Err(bad(format!(
            "{}: a sample rate > 0 (Hz)",
            s.given("rate", num(rate))
        )));
    }
    if !(cutoff.is_finite() && cutoff > 0.0 && cutoff < 0.5 * rate) {
        return Err(bad(format!(
            "{}: a cut-off > 0 below half the sample rate ({} Hz at {})",
            s.given("cutoff", num(cutoff)),
            num(0.5 * rate),
            s.given("rate", num(rate))
        )));
    }
    if duration * rate > MAX_SAMPLES {
        return Err(bad(format!(
            "{}: {:.3e} samples; at most {MAX_SAMPLES:.0e} (duration × rate)",
            s.all_given(&[
                s.given("duration", num(duration)),
                s.given("rate", num(rate))
            ]),
            duration * rate
        )));
    }
    Ok(())
}

/// A number of a message as a user writes it: `200`, `0.05`, `1e300`, `1e-12` (Rust's
/// `Display` writes 1e300 with 300 zeros).
pub fn num(x: f64) -> String {
    if x == 0.0 || !x.is_finite() || (1e-4..1e7).contains(&x.abs()) {
        x.to_string()
    } else {
        format!("{x:e}")
    }
}

/// What was simulated.
pub struct Simulation {
    /// The time history.
    pub history: TimeHistory,
    /// The pulse it had.
    pub pulse: Option<Pulse>,
    /// With the rider: the gain design per speed and the time the torque was at its limit (s).
    pub ridden: Option<(Vec<DesignPoint>, f64)>,
    /// What to say about it, as `warning: …` lines say it (without the `warning: `).
    pub warnings: Vec<String>,
}

/// Runs `plan` on `model`: the free response, or the rider on the manoeuvre's path at the
/// plan's speed with the vehicle file's `[rider]` settings. Where the rider's design is
/// unstable, the torque hit its limit or the run stopped early, [`Simulation::warnings`] says so.
pub fn simulate(model: &MotorcycleModel, plan: &Plan) -> Result<Simulation, SimError> {
    let mut run = if plan.no_rider {
        Simulation {
            history: free_response(
                model,
                plan.speed,
                plan.pulse,
                plan.record,
                Method::default(),
            )?,
            pulse: plan.pulse,
            ridden: None,
            warnings: Vec::new(),
        }
    } else {
        let ride_it = Ride {
            path: plan.path,
            target: SpeedTarget::Constant(plan.speed),
            pulse: plan.pulse,
            settings: model.spec.rider.clone(),
        };
        let ridden = ride(model, &ride_it, plan.record, Method::default())?;
        let mut warnings = design_warnings(&ridden.design, &model.spec.rider);
        if ridden.torque_limited > 0.0 {
            warnings.push(format!(
                "the rider's steer torque was at its limit ({} N m, rider.max_steer_torque) \
                 for {:.3} s",
                model.spec.rider.max_steer_torque, ridden.torque_limited
            ));
        }
        Simulation {
            history: ridden.history,
            pulse: plan.pulse,
            ridden: Some((ridden.design, ridden.torque_limited)),
            warnings,
        }
    };
    if let Some(why) = &run.history.stopped {
        run.warnings.push(format!("the run stopped early: {why}"));
    }
    Ok(run)
}

/// Where the rider's design is not stable, in words: in straight running, or in a turn of
/// the path with the straight-running gains.
pub fn design_warnings(
    design: &[DesignPoint],
    settings: &crate::sim::rider::RiderSettings,
) -> Vec<String> {
    let mut warnings = Vec::new();
    for d in design {
        if !d.stable() {
            warnings.push(format!(
                "at {} m/s the rider's closed loop is unstable in straight running \
                 (largest real part {:+.3} 1/s){}",
                d.speed,
                d.abscissa,
                if settings.roll_gain.is_some() || settings.path_gain.is_some() {
                    " with the gains the [rider] table fixes"
                } else {
                    ": no gains in the design's range stabilize it"
                }
            ));
        }
        for (k, real) in d.curvatures.iter().skip(1).zip(&d.turns_real) {
            if *real >= 0.0 {
                warnings.push(format!(
                    "at {} m/s on the path's {:.1} m turn the rider's closed loop \
                     (straight-running gains) is unstable: largest real part {:+.3} 1/s; \
                     expect the oscillation to grow (docs/rider.md)",
                    d.speed,
                    1.0 / k,
                    real
                ));
            }
        }
    }
    warnings
}

/// The steady part of a ridden run (the JSON's `steady`).
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct Steady {
    /// Start of the part (s).
    pub from: f64,
    /// Mean steer torque (N m).
    pub steer_torque: f64,
    /// Mean filtered steer torque (N m).
    pub steer_torque_filtered: f64,
    /// Mean roll (deg).
    pub roll_deg: f64,
    /// Mean steer (deg).
    pub steer_deg: f64,
    /// RMS distance from the path (m).
    pub path_error_rms: f64,
    /// Largest |distance from the path| (m).
    pub path_error_max: f64,
    /// Mean |speed − target| (m/s).
    pub speed_error: f64,
    /// Largest |speed − target| (m/s).
    pub speed_error_max: f64,
}

/// The steady summary over the samples from `from` (s): means of the steer torques, roll
/// and steer, the RMS path error and the mean |speed − target|; `None` when the run stopped
/// before `from`.
fn steady_summary(h: &TimeHistory, from: f64) -> Option<Steady> {
    let time = h.channel("time").expect("a channel");
    let start = time.partition_point(|t| *t < from);
    if start >= time.len() {
        return None;
    }
    let part = |name: &str| -> Vec<f64> { h.channel(name).expect("a channel")[start..].to_vec() };
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let largest = |v: &[f64]| v.iter().fold(0.0f64, |m, e| m.max(e.abs()));
    let path = part("path_error");
    let (speed, target) = (part("speed"), part("target_speed"));
    let speed_error: Vec<f64> = speed
        .iter()
        .zip(&target)
        .map(|(v, t)| (v - t).abs())
        .collect();
    Some(Steady {
        from,
        steer_torque: mean(&part("steer_torque")),
        steer_torque_filtered: mean(&part("steer_torque_filtered")),
        roll_deg: mean(&part("roll_deg")),
        steer_deg: mean(&part("steer_deg")),
        path_error_rms: mean(&path.iter().map(|e| e * e).collect::<Vec<_>>()).sqrt(),
        path_error_max: largest(&path),
        speed_error: mean(&speed_error),
        speed_error_max: largest(&speed_error),
    })
}

/// The largest |value| of a channel and the channel's last value.
fn peak_and_last(h: &TimeHistory, name: &str) -> (f64, f64) {
    let v = h.channel(name).expect("a channel");
    let peak = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    (peak, v.last().copied().unwrap_or(f64::NAN))
}

/// The numbers a run is reported with (the JSON's `peak`, `torque_ripple_rms`, `final`,
/// `entry`, `steady`).
#[derive(Debug, Clone, Copy)]
pub struct Summary {
    /// Largest |roll| (deg).
    pub roll_peak: f64,
    /// Largest |steer| (deg).
    pub steer_peak: f64,
    /// Largest |steer torque| (N m).
    pub torque_peak: f64,
    /// Time of the last sample (s).
    pub t_last: f64,
    /// Speed at the last sample (m/s).
    pub speed_last: f64,
    /// Roll at the last sample (deg).
    pub roll_last: f64,
    /// Steer at the last sample (deg).
    pub steer_last: f64,
    /// Ground y at the last sample (m).
    pub y_last: f64,
    /// RMS of what the low-pass takes out of the steer torque (raw − filtered, N m).
    pub ripple: f64,
    /// The smallest and largest steer torque of the run (N m; the JSON's `entry`).
    pub entry: (f64, f64),
    /// Start of the steady part (s).
    pub steady_from: f64,
    /// With the rider, the steady part (`None`: free response, or the run stopped before it).
    pub steady: Option<Steady>,
}

/// The summary of `run` as `plan` asked for it.
pub fn summarize(plan: &Plan, run: &Simulation) -> Summary {
    let h = &run.history;
    let (roll_peak, roll_last) = peak_and_last(h, "roll_deg");
    let (steer_peak, steer_last) = peak_and_last(h, "steer_deg");
    let (torque_peak, _) = peak_and_last(h, "steer_torque");
    let (_, speed_last) = peak_and_last(h, "speed");
    let (_, y_last) = peak_and_last(h, "y");
    let t_last = h.samples.last().map_or(0.0, |s| s[0]);
    let steady_from = plan.steady_from();
    let torque = h.channel("steer_torque").expect("a channel");
    let entry = (
        torque.iter().copied().fold(f64::INFINITY, f64::min),
        torque.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    // what the low-pass takes out of the torque: the controller-made high frequencies
    let filtered = h.channel("steer_torque_filtered").expect("a channel");
    let ripple = (torque
        .iter()
        .zip(&filtered)
        .map(|(r, f)| (r - f).powi(2))
        .sum::<f64>()
        / torque.len().max(1) as f64)
        .sqrt();
    let steady = run
        .ridden
        .as_ref()
        .and_then(|_| steady_summary(h, steady_from));
    Summary {
        roll_peak,
        steer_peak,
        torque_peak,
        t_last,
        speed_last,
        roll_last,
        steer_last,
        y_last,
        ripple,
        entry,
        steady_from,
        steady,
    }
}
