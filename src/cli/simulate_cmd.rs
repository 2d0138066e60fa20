//! `wobble simulate`: the motorcycle in time.

use std::path::PathBuf;

use anyhow::anyhow;
use clap::{Args, ValueEnum};
use wobble::sim::history::TimeHistory;
use wobble::sim::integrate::Method;
use wobble::sim::maneuver::{free_response, Pulse, Record, SimError, PULSE_START};
use wobble::sim::path::Path;
use wobble::sim::ride::{ride, Ride};
use wobble::sim::rider::SpeedTarget;
use wobble::sim::rider_design::DesignPoint;

use super::files::{check_directory, Output};
use super::output::say;
use super::vehicle_analysis::VehicleArgs;
use super::Failure;

/// The manoeuvres.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Maneuver {
    /// Straight running from its trim (with `--no-rider`: the free response).
    Straight,
    /// A straight lead-in, then a circle of `--radius` (seed 003 Fig 11).
    Circle,
    /// A lane change of `--offset` over `--length` (1 − cos shape).
    LaneChange,
}

/// Arguments of `wobble simulate`.
///
/// Integrates the full nonlinear model (ground position, yaw and wheel angles included) with
/// Dormand–Prince 5(4) and error control, output at step points on the sample grid. The PID +
/// preview rider (docs/rider.md; settings in the vehicle file's `[rider]` table or
/// `--set rider.KEY=VALUE`) rides `straight`, `circle` or `lane-change` at `--speed`; its
/// gains are designed from the linear model at the run's speed and checked in its turns, and
/// a check that fails is said. `straight --no-rider` is the free response with the drive
/// torque held and nobody steering, after an optional `--pulse`: what `wobble identify` turns
/// into modes. On a terminal long runs show a progress bar; Ctrl-C stops the simulation at
/// its next sample and writes what was computed (the CSV says so; exit code 130), a second
/// Ctrl-C aborts. CSV columns (SI, angles in deg where the name says so): time, x, y, yaw_deg,
/// speed, roll_deg, steer_deg, roll_rate, steer_rate, yaw_rate, steer_torque,
/// steer_torque_filtered (zero-phase low-pass at `--cutoff`), drive_torque, brake_torque,
/// path_error, target_speed, target_roll_deg.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// The vehicle (a motorcycle file); `--json` prints `{vehicle, maneuver, rider, speed,
    /// pulse, rate, duration, samples, stopped, peak: {roll_deg, steer_deg, steer_torque},
    /// final: {time, speed, roll_deg, steer_deg, y}}` and with the rider `steady: {from,
    /// steer_torque, steer_torque_filtered, roll_deg, steer_deg, path_error_rms,
    /// speed_error}`, `entry: {steer_torque_min, steer_torque_max}`, `torque_limited` (s)
    /// and `design: [{speed, gains, abscissa, turns_real, …}]`.
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// The manoeuvre.
    #[arg(long, value_enum)]
    pub maneuver: Maneuver,
    /// Speed (m/s): of the straight running it starts from, and the rider's target.
    #[arg(long)]
    pub speed: f64,
    /// Path radius of `circle` (m; > 0 turns left, < 0 right).
    #[arg(long, allow_negative_numbers = true)]
    pub radius: Option<f64>,
    /// Straight lead-in before the circle (m; default 4 s at the speed; 0 starts in the
    /// steady turn).
    #[arg(long)]
    pub lead_in: Option<f64>,
    /// Lateral offset of `lane-change` (m; > 0 to the left).
    #[arg(long, allow_negative_numbers = true)]
    pub offset: Option<f64>,
    /// Length of the lane change along the road (m).
    #[arg(long)]
    pub length: Option<f64>,
    /// Where the lane change starts (m; default 4 s at the speed).
    #[arg(long)]
    pub lane_start: Option<f64>,
    /// A steer-torque pulse `TORQUE,DURATION` (N m, s; + turns the front left) from 0.1 s.
    #[arg(
        long,
        value_name = "TORQUE,DURATION",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub pulse: Vec<f64>,
    /// Accelerations along the circle (m/s², comma list; seed 003 Fig 12b): from the steady
    /// turn at `--speed`, held 3 s, up to `--until-speed`; the steer torque against speed per
    /// acceleration (the duration follows from the ramp; `--out` writes the table).
    #[arg(long, value_delimiter = ',')]
    pub accel: Vec<f64>,
    /// The last speed of `--accel` (m/s).
    #[arg(long)]
    pub until_speed: Option<f64>,
    /// With `--accel`: extrapolate the torque at each speed linearly to zero acceleration.
    #[arg(long)]
    pub extrapolate: bool,
    /// Nobody steering: the drive torque held at its trim value (the free response; only
    /// with `straight`).
    #[arg(long)]
    pub no_rider: bool,
    /// Duration (s).
    #[arg(long, default_value_t = 5.0)]
    pub duration: f64,
    /// Sample rate of the output (Hz).
    #[arg(long, default_value_t = 200.0)]
    pub rate: f64,
    /// Cut-off of the filtered steer torque (Hz).
    #[arg(long, default_value_t = 10.0)]
    pub cutoff: f64,
    /// The steady summary is over the last this fraction of the run.
    #[arg(long, default_value_t = 0.25)]
    pub steady_part: f64,
    /// Write the time history as CSV here (`-`: standard output).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Write the figures (PNG and SVG) into this directory: `time-history` (speed, steer
    /// torque raw and filtered, steer angle, roll over time) and `path`.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

pub fn simulate_failure(e: SimError) -> Failure {
    match e {
        SimError::Settings(_) => Failure::input(e),
        e => Failure::analysis(e),
    }
}

/// Time at the speed the default lead-in lasts (s).
const LEAD_TIME: f64 = 4.0;

/// What was simulated, for the report.
struct Run {
    history: TimeHistory,
    pulse: Option<Pulse>,
    ridden: Option<(Vec<DesignPoint>, f64)>,
}

/// The path of the manoeuvre, its settings checked.
fn path_of(args: &SimulateArgs) -> Result<Path, Failure> {
    let lead = |given: Option<f64>, what: &str| -> Result<f64, Failure> {
        let v = given.unwrap_or(LEAD_TIME * args.speed);
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(Failure::input(anyhow!("--{what} {v}: a distance ≥ 0 (m)")))
        }
    };
    let only = |what: &str, given: bool| -> Result<(), Failure> {
        if given {
            Err(Failure::input(anyhow!(
                "--{what} belongs to another manoeuvre than `{:?}`",
                args.maneuver
            )))
        } else {
            Ok(())
        }
    };
    match args.maneuver {
        Maneuver::Straight => {
            only("radius", args.radius.is_some())?;
            only("offset", args.offset.is_some())?;
            Ok(Path::Straight)
        }
        Maneuver::Circle => {
            only("offset", args.offset.is_some())?;
            let radius = args.radius.ok_or_else(|| {
                Failure::input(anyhow!(
                    "`circle` needs --radius R (m; > 0 left, < 0 right)"
                ))
            })?;
            if !(radius.is_finite() && radius.abs() >= 1.0) {
                return Err(Failure::input(anyhow!(
                    "--radius {radius}: a finite radius of at least 1 m in size"
                )));
            }
            Ok(Path::Circle {
                lead_in: lead(args.lead_in, "lead-in")?,
                radius,
            })
        }
        Maneuver::LaneChange => {
            only("radius", args.radius.is_some())?;
            let (Some(offset), Some(length)) = (args.offset, args.length) else {
                return Err(Failure::input(anyhow!(
                    "`lane-change` needs --offset D (m) and --length L (m)"
                )));
            };
            if !(offset.is_finite() && offset != 0.0 && length.is_finite() && length > 0.0) {
                return Err(Failure::input(anyhow!(
                    "--offset {offset} --length {length}: a finite offset ≠ 0 and a length > 0 (m)"
                )));
            }
            Ok(Path::LaneChange {
                start: lead(args.lane_start, "lane-start")?,
                length,
                offset,
            })
        }
    }
}

/// Runs `wobble simulate`.
pub fn run(args: SimulateArgs) -> Result<(), Failure> {
    if !(args.speed.is_finite() && args.speed > 0.0) {
        return Err(Failure::input(anyhow!(
            "--speed {}: a speed > 0 (m/s)",
            args.speed
        )));
    }
    if args.no_rider && args.maneuver != Maneuver::Straight {
        return Err(Failure::input(anyhow!(
            "--no-rider: only `straight` is ridden by nobody (a path needs the rider)"
        )));
    }
    if !(args.steady_part > 0.0 && args.steady_part <= 1.0) {
        return Err(Failure::input(anyhow!(
            "--steady-part {}: a fraction in (0, 1]",
            args.steady_part
        )));
    }
    let path = path_of(&args)?;
    let pulse = match args.pulse.as_slice() {
        [] => None,
        [torque, duration] if torque.is_finite() && *duration > 0.0 && duration.is_finite() => {
            Some(Pulse {
                torque: *torque,
                duration: *duration,
            })
        }
        _ => {
            return Err(Failure::input(anyhow!(
                "--pulse {:?}: TORQUE,DURATION with a finite torque (N m) and a duration > 0 (s)",
                args.pulse
            )))
        }
    };
    let out = args
        .out
        .as_deref()
        .map(Output::check)
        .transpose()
        .map_err(Failure::input)?;
    if let Some(dir) = &args.plot {
        check_directory(dir).map_err(Failure::input)?;
    }
    let model = args.vehicle.load_motorcycle("simulate")?;
    super::files::stop_simulations_on_interrupt();
    if !args.accel.is_empty() {
        let Path::Circle { radius, .. } = path else {
            return Err(Failure::input(anyhow!(
                "--accel: accelerating is on a circle (`--maneuver circle --radius R`)"
            )));
        };
        let to = args.until_speed.unwrap_or(args.speed);
        let expected: f64 = args
            .accel
            .iter()
            .map(|a| {
                (wobble::sim::accelerate::SETTLE
                    + (to - args.speed).abs() / a
                    + wobble::sim::accelerate::HOLD)
                    * args.rate
            })
            .sum();
        let progress = Progress::start(expected);
        let result = super::accelerate_cmd::run(&args, &model, radius, out.as_ref());
        drop(progress);
        result?;
        return interrupted();
    }
    if args.until_speed.is_some() || args.extrapolate {
        return Err(Failure::input(anyhow!(
            "--until-speed and --extrapolate go with --accel"
        )));
    }
    let record = Record {
        duration: args.duration,
        rate: args.rate,
        cutoff: args.cutoff,
    };
    let progress = Progress::start(args.duration * args.rate);
    let run = if args.no_rider {
        Run {
            history: free_response(&model, args.speed, pulse, record, Method::default())
                .map_err(simulate_failure)?,
            pulse,
            ridden: None,
        }
    } else {
        let ride_it = Ride {
            path,
            target: SpeedTarget::Constant(args.speed),
            pulse,
            settings: model.spec.rider.clone(),
        };
        let ridden = ride(&model, &ride_it, record, Method::default()).map_err(simulate_failure)?;
        warn_design(&ridden.design, &model.spec.rider);
        if ridden.torque_limited > 0.0 {
            eprintln!(
                "warning: the rider's steer torque was at its limit ({} N m, rider.max_steer_torque) \
                 for {:.3} s",
                model.spec.rider.max_steer_torque, ridden.torque_limited
            );
        }
        Run {
            history: ridden.history,
            pulse,
            ridden: Some((ridden.design, ridden.torque_limited)),
        }
    };
    drop(progress);
    let history = &run.history;
    if let Some(why) = &history.stopped {
        eprintln!("warning: the run stopped early: {why}");
    }
    if let Some(out) = &out {
        out.write(|w| Ok(history.write_csv(w)?))
            .map_err(Failure::analysis)?;
        if let Output::File(path) = out {
            eprintln!(
                "wrote {} ({} samples)",
                path.display(),
                history.samples.len()
            );
        }
    }
    if let Some(dir) = &args.plot {
        let what = match (run.ridden.is_some(), path) {
            (false, _) => format!("free response at {} m/s", args.speed),
            (true, p) => format!("rider on {} at {} m/s", p.describe(), args.speed),
        };
        let title = format!("{}: {what}", args.vehicle.vehicle.display());
        // the path to follow over the distance the run could travel (a free response has none)
        let target = if run.ridden.is_some() {
            path.points(1.1 * args.speed * args.duration)
        } else {
            Vec::new()
        };
        for path in wobble::plot::write_simulation_figures(&title, history, &target, dir)
            .map_err(Failure::analysis)?
        {
            eprintln!("wrote {}", path.display());
        }
    }
    report(&args, &run);
    interrupted()
}

/// Exit 130 after a Ctrl-C that stopped the simulation (what it computed is written).
fn interrupted() -> Result<(), Failure> {
    if wobble::sim::watch::stop_requested() {
        Err(Failure {
            error: anyhow!("interrupted: the outputs hold what was computed until then"),
            code: super::files::EXIT_INTERRUPTED,
        })
    } else {
        Ok(())
    }
}

/// A progress bar over the samples the runs record, on a terminal and for long runs only,
/// fed from [`wobble::sim::watch::samples`] by a thread.
struct Progress {
    bar: indicatif::ProgressBar,
    done: std::sync::Arc<std::sync::atomic::AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Progress {
    /// Samples beyond which a bar is shown (about 50 s at 200 Hz).
    const LONG: f64 = 10_000.0;

    fn start(expected: f64) -> Self {
        use std::io::IsTerminal;
        use std::sync::atomic::{AtomicBool, Ordering};
        let done = std::sync::Arc::new(AtomicBool::new(false));
        if !(std::io::stderr().is_terminal() && expected > Self::LONG) {
            return Progress {
                bar: indicatif::ProgressBar::hidden(),
                done,
                thread: None,
            };
        }
        let bar = indicatif::ProgressBar::new(expected as u64);
        let base = wobble::sim::watch::samples();
        let (b, d) = (bar.clone(), done.clone());
        let thread = std::thread::spawn(move || {
            while !d.load(Ordering::Relaxed) {
                b.set_position(wobble::sim::watch::samples() - base);
                std::thread::sleep(std::time::Duration::from_millis(100));
            }
        });
        Progress {
            bar,
            done,
            thread: Some(thread),
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.done.store(true, std::sync::atomic::Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
        self.bar.finish_and_clear();
    }
}

/// Says out loud where the rider's design is not stable: in straight running, or in a turn
/// of the path with the straight-running gains.
fn warn_design(design: &[DesignPoint], settings: &wobble::sim::rider::RiderSettings) {
    for d in design {
        if !d.stable() {
            eprintln!(
                "warning: at {} m/s the rider's closed loop is unstable in straight running \
                 (largest real part {:+.3} 1/s){}",
                d.speed,
                d.abscissa,
                if settings.roll_gain.is_some() || settings.path_gain.is_some() {
                    " with the gains the [rider] table fixes"
                } else {
                    ": no gains in the design's range stabilize it"
                }
            );
        }
        for (k, real) in d.curvatures.iter().skip(1).zip(&d.turns_real) {
            if *real >= 0.0 {
                eprintln!(
                    "warning: at {} m/s on the path's {:.1} m turn the rider's closed loop \
                     (straight-running gains) is unstable: largest real part {:+.3} 1/s; \
                     expect the oscillation to grow (docs/rider.md)",
                    d.speed,
                    1.0 / k,
                    real
                );
            }
        }
    }
}

/// The steady part of a ridden run (the JSON's `steady`).
#[derive(Debug, Clone, Copy, serde::Serialize)]
struct Steady {
    /// Start of the part (s).
    from: f64,
    /// Mean steer torque, raw and filtered (N m).
    steer_torque: f64,
    steer_torque_filtered: f64,
    /// Mean roll and steer (deg).
    roll_deg: f64,
    steer_deg: f64,
    /// RMS and largest |distance from the path| (m).
    path_error_rms: f64,
    path_error_max: f64,
    /// Mean and largest |speed − target| (m/s).
    speed_error: f64,
    speed_error_max: f64,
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

fn report(args: &SimulateArgs, run: &Run) {
    let h = &run.history;
    let (roll_peak, roll_last) = peak_and_last(h, "roll_deg");
    let (steer_peak, steer_last) = peak_and_last(h, "steer_deg");
    let (torque_peak, _) = peak_and_last(h, "steer_torque");
    let (_, speed_last) = peak_and_last(h, "speed");
    let (_, y_last) = peak_and_last(h, "y");
    let t_last = h.samples.last().map_or(0.0, |s| s[0]);
    let steady_from = args.duration * (1.0 - args.steady_part);
    let torque = h.channel("steer_torque").expect("a channel");
    let entry = serde_json::json!({
        "steer_torque_min": torque.iter().copied().fold(f64::INFINITY, f64::min),
        "steer_torque_max": torque.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    });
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
    if args.vehicle.json {
        let mut json = serde_json::json!({
            "vehicle": args.vehicle.vehicle.display().to_string(),
            "maneuver": format!("{:?}", args.maneuver).to_lowercase(),
            "rider": run.ridden.is_some(),
            "speed": args.speed,
            "pulse": run.pulse.map(|p| serde_json::json!({"torque": p.torque, "duration": p.duration, "start": PULSE_START})),
            "rate": h.rate,
            "duration": args.duration,
            "samples": h.samples.len(),
            "stopped": h.stopped,
            "peak": {"roll_deg": roll_peak, "steer_deg": steer_peak, "steer_torque": torque_peak},
            "torque_ripple_rms": ripple,
            "final": {"time": t_last, "speed": speed_last, "roll_deg": roll_last, "steer_deg": steer_last, "y": y_last},
        });
        if let Some((design, limited)) = &run.ridden {
            // null: the run stopped before it
            json["steady"] = serde_json::to_value(steady).expect("plain values");
            json["entry"] = entry;
            json["torque_limited"] = serde_json::json!(limited);
            json["design"] = serde_json::to_value(design).expect("plain values");
        }
        say!(
            "{}",
            serde_json::to_string_pretty(&json).expect("plain values")
        );
    } else {
        say!("{}", h.description);
        say!(
            "{} samples to t = {t_last:.3} s{}",
            h.samples.len(),
            h.stopped
                .as_ref()
                .map_or(String::new(), |w| format!(" (stopped: {w})"))
        );
        say!("peak |roll| {roll_peak:.4} deg, |steer| {steer_peak:.4} deg, |steer torque| {torque_peak:.3} N m");
        say!(
            "steer torque above the {} Hz low-pass (raw − filtered): RMS {ripple:.4} N m",
            args.cutoff
        );
        say!(
            "at the end: speed {speed_last:.4} m/s, roll {roll_last:.4} deg, steer \
             {steer_last:.4} deg, y {y_last:.4} m"
        );
        if run.ridden.is_some() && steady.is_none() {
            say!("no steady part: the run stopped before {steady_from:.2} s");
        }
        if let Some(s) = steady {
            say!(
                "steady (from {steady_from:.2} s): steer torque {:.4} N m (filtered {:.4}), roll \
                 {:.4} deg, steer {:.4} deg, path error RMS {:.4} m (max {:.4}), speed error \
                 {:.4} m/s (max {:.4})",
                s.steer_torque,
                s.steer_torque_filtered,
                s.roll_deg,
                s.steer_deg,
                s.path_error_rms,
                s.path_error_max,
                s.speed_error,
                s.speed_error_max,
            );
        }
    }
}
