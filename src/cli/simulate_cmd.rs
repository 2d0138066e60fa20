//! `wobble simulate`: the motorcycle in time.

use std::path::PathBuf;

use anyhow::anyhow;
use clap::Args;
use wobble::sim::maneuver::{SimError, PULSE_START};
use wobble::sim::path::Path;
use wobble::sim::plan::{
    num, simulate, summarize, Asked, Maneuver, Plan, Simulation, Spelling, Summary, CUTOFF,
    DURATION, MAX_SAMPLES, RATE, STEADY_PART,
};

use super::files::{check_directory, Output};
use super::loads_out::{self, LoadsArgs};
use super::output::say;
use super::vehicle_analysis::VehicleArgs;
use super::Failure;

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
#[command(allow_negative_numbers = true)]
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
    /// Duration (s); duration × rate at most 10 million samples.
    #[arg(long, default_value_t = DURATION)]
    pub duration: f64,
    /// Sample rate of the output (Hz).
    #[arg(long, default_value_t = RATE)]
    pub rate: f64,
    /// Cut-off of the filtered steer torque (Hz).
    #[arg(long, default_value_t = CUTOFF)]
    pub cutoff: f64,
    /// The steady summary is over the last this fraction of the run.
    #[arg(long, default_value_t = STEADY_PART)]
    pub steady_part: f64,
    /// Write the time history as CSV here (`-`: standard output).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Write the figures (PNG and SVG) into this directory: `time-history` (speed, steer
    /// torque raw and filtered, steer angle, roll over time) and `path`.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// `--loads`: the loads at every sample (docs/loads.md), their peak per joint in the report
    /// (`loads_peak` in the JSON) and, with `--plot`, the `loads` figure; `--loads-csv`: every
    /// sample's loads, `time,` first (at most 200 000 samples).
    #[command(flatten)]
    pub loads: LoadsArgs,
}

/// A simulation error as a failure: bad settings are input (exit 2), the rest analysis (1).
pub fn simulate_failure(e: SimError) -> Failure {
    match e {
        SimError::Settings(_) => Failure::input(e),
        e => Failure::analysis(e),
    }
}

/// The acceleration sweep's flags (`--accel`, `--until-speed`), checked before anything is
/// loaded: each acceleration finite and > 0, the last speed above `--speed`, the runs within
/// [`MAX_SAMPLES`].
fn check_accel(args: &SimulateArgs) -> Result<(), Failure> {
    if args.accel.is_empty() {
        return Ok(());
    }
    if let Some(a) = args.accel.iter().find(|a| !(a.is_finite() && **a > 0.0)) {
        return Err(Failure::input(anyhow!(
            "--accel {}: each acceleration a finite number > 0 (m/s²)",
            num(*a)
        )));
    }
    let Some(to) = args.until_speed else {
        return Ok(()); // said by the sweep itself, with the radius checked first
    };
    if !(to.is_finite() && to > args.speed) {
        return Err(Failure::input(anyhow!(
            "--until-speed {}: the last speed, finite and above --speed {} (m/s)",
            num(to),
            num(args.speed)
        )));
    }
    let samples: f64 = args
        .accel
        .iter()
        .map(|a| {
            (wobble::sim::accelerate::SETTLE
                + (to - args.speed) / a
                + wobble::sim::accelerate::HOLD)
                * args.rate
        })
        .sum();
    if samples > MAX_SAMPLES {
        return Err(Failure::input(anyhow!(
            "--accel {}: the runs to --until-speed {} at --rate {} would record {samples:.3e} \
             samples; at most {MAX_SAMPLES:.0e}",
            args.accel
                .iter()
                .map(|a| num(*a))
                .collect::<Vec<_>>()
                .join(","),
            num(to),
            num(args.rate)
        )));
    }
    Ok(())
}

impl SimulateArgs {
    /// The simulation these flags ask for (the acceleration sweep's flags aside).
    fn asked(&self) -> Asked {
        Asked {
            maneuver: Some(self.maneuver),
            speed: Some(self.speed),
            radius: self.radius,
            lead_in: self.lead_in,
            offset: self.offset,
            length: self.length,
            lane_start: self.lane_start,
            pulse: self.pulse.clone(),
            no_rider: self.no_rider,
            duration: Some(self.duration),
            rate: Some(self.rate),
            cutoff: Some(self.cutoff),
            steady_part: Some(self.steady_part),
            loads: self.loads.loads,
        }
    }
}

/// Runs `wobble simulate`.
pub fn run(args: SimulateArgs) -> Result<(), Failure> {
    let plan = args
        .asked()
        .check(Spelling::Flag)
        .map_err(simulate_failure)?;
    check_accel(&args)?;
    let loads_csv = args.loads.output()?;
    if args.loads.loads && !args.accel.is_empty() {
        return Err(Failure::input(anyhow!(
            "--loads goes with one run, not with --accel"
        )));
    }
    if args.loads.loads && args.duration * args.rate > MAX_LOAD_SAMPLES {
        return Err(Failure::input(anyhow!(
            "--loads records every sample's loads: --duration {} at --rate {} is {:.3e} \
             samples, at most {MAX_LOAD_SAMPLES:.0e}",
            num(args.duration),
            num(args.rate),
            args.duration * args.rate
        )));
    }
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
        let Path::Circle { radius, .. } = plan.path else {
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
    let progress = Progress::start(args.duration * args.rate);
    let run = simulate(&model, &plan);
    drop(progress);
    let run = run.map_err(simulate_failure)?;
    for w in &run.warnings {
        eprintln!("warning: {w}");
    }
    let history = &run.history;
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
        let what = match (run.ridden.is_some(), plan.path) {
            (false, _) => format!("free response at {} m/s", args.speed),
            (true, p) => format!("rider on {} at {} m/s", p.describe(), args.speed),
        };
        let title = format!("{}: {what}", args.vehicle.vehicle.display());
        for path in wobble::plot::write_simulation_figures(&title, history, &plan.target(), dir)
            .map_err(Failure::analysis)?
        {
            eprintln!("wrote {}", path.display());
        }
        if args.loads.loads {
            for path in wobble::plot::write_load_histories(&title, history, dir)
                .map_err(Failure::analysis)?
            {
                eprintln!("wrote {}", path.display());
            }
        }
    }
    if let Some(out) = &loads_csv {
        let rows: Vec<(String, &wobble::model::Loads)> = history
            .samples
            .iter()
            .zip(&history.loads)
            .map(|(s, l)| (format!("{},", s[0]), l))
            .collect();
        loads_out::write_csv(out, "time,", &rows)?;
    }
    report(&args, &plan, &run);
    interrupted()
}

/// Most samples a run with `--loads` may record (each keeps every joint's wrench).
const MAX_LOAD_SAMPLES: f64 = 2e5;

/// Exit 130 after a Ctrl-C that stopped the simulation (what it computed is written).
fn interrupted() -> Result<(), Failure> {
    interruption().map_or(Ok(()), Err)
}

/// After a Ctrl-C that stopped the simulations: the failure to exit with (130, what they
/// computed being written).
pub fn interruption() -> Option<Failure> {
    wobble::sim::watch::stop_requested().then(|| Failure {
        error: anyhow!("interrupted: the outputs hold what was computed until then"),
        code: super::files::EXIT_INTERRUPTED,
    })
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

fn report(args: &SimulateArgs, plan: &Plan, run: &Simulation) {
    let h = &run.history;
    let Summary {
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
    } = summarize(plan, run);
    let entry = serde_json::json!({
        "steer_torque_min": entry.0,
        "steer_torque_max": entry.1,
    });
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
        if args.loads.loads {
            json["loads_peak"] = serde_json::to_value(h.load_peaks()).expect("plain values");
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
        if args.loads.loads {
            loads_out::peaks(&h.load_peaks());
        }
    }
}
