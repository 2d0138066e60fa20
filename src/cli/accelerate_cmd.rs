//! `wobble simulate --maneuver circle --accel A[,A2,…] --until-speed V1 [--extrapolate]`:
//! seed 003 Fig 12b — steer torque against speed while accelerating slowly along a circle, per
//! acceleration, the seed's extrapolation to zero acceleration and the direct steady turns.

use anyhow::anyhow;
use wobble::analysis::cornering::{turns_over_speed, Turn};
use wobble::model::MotorcycleModel;
use wobble::sim::accelerate::{accelerate_on_circle, AccelSweep, AccelerateOnCircle};
use wobble::sim::integrate::Method;

use super::files::Output;
use super::output::say;
use super::simulate_cmd::{simulate_failure, SimulateArgs};
use super::Failure;

/// Runs the acceleration sweep of `args` on `model` (`radius` checked) and reports it.
pub fn run(
    args: &SimulateArgs,
    model: &MotorcycleModel,
    radius: f64,
    out: Option<&Output>,
) -> Result<(), Failure> {
    let to = args.until_speed.ok_or_else(|| {
        Failure::input(anyhow!(
            "--accel needs --until-speed V1 (m/s), the last speed"
        ))
    })?;
    if args.extrapolate && args.accel.len() < 2 {
        return Err(Failure::input(anyhow!(
            "--extrapolate needs two or more accelerations (--accel 0.05,0.1,0.15)"
        )));
    }
    let asked = AccelerateOnCircle {
        radius,
        from: args.speed,
        to,
        accels: args.accel.clone(),
        settings: model.spec.rider.clone(),
    };
    let sweep = accelerate_on_circle(model, &asked, args.rate, args.cutoff, Method::default())
        .map_err(simulate_failure)?;
    for r in &sweep.runs {
        if let Some(why) = &r.ridden.history.stopped {
            eprintln!("warning: at {} m/s²: the run stopped early: {why}", r.accel);
        }
        if r.ridden.torque_limited > 0.0 {
            eprintln!(
                "warning: at {} m/s²: the steer torque was at the rider's limit for {:.3} s",
                r.accel, r.ridden.torque_limited
            );
        }
    }
    let extrapolated = args.extrapolate.then(|| sweep.extrapolated());
    let family = turns_over_speed(model, Turn::Radius(radius), &sweep.speeds);
    let direct: Vec<Option<f64>> = sweep
        .speeds
        .iter()
        .map(|v| {
            family
                .turns
                .iter()
                .find(|t| (t.speed - v).abs() < 1e-9)
                .map(|t| t.steer_torque)
        })
        .collect();
    if let Some(out) = out {
        out.write(|w| Ok(write_csv(w, &sweep, extrapolated.as_deref(), &direct)?))
            .map_err(Failure::analysis)?;
    }
    if let Some(dir) = &args.plot {
        let title = format!(
            "{}: steer torque accelerating on a {} m circle",
            args.vehicle.vehicle.display(),
            radius
        );
        for path in
            wobble::plot::write_accel_figure(&title, &sweep, extrapolated.as_deref(), &direct, dir)
                .map_err(Failure::analysis)?
        {
            eprintln!("wrote {}", path.display());
        }
    }
    report(args, radius, &sweep, extrapolated.as_deref(), &direct);
    Ok(())
}

/// The table as CSV: `speed`, one `steer_torque_a<accel>` column per acceleration, then
/// `extrapolated` (with `--extrapolate`) and `direct`; an empty field where there is no value.
fn write_csv(
    mut w: impl std::io::Write,
    sweep: &AccelSweep,
    extrapolated: Option<&[Option<f64>]>,
    direct: &[Option<f64>],
) -> std::io::Result<()> {
    let mut header = vec!["speed".to_string()];
    header.extend(
        sweep
            .runs
            .iter()
            .map(|r| format!("steer_torque_a{}", r.accel)),
    );
    if extrapolated.is_some() {
        header.push("extrapolated".into());
    }
    header.push("direct".into());
    writeln!(w, "# wobble simulate: filtered steer torque (N m) as the speed (m/s) passes; accelerations in m/s² in the column names")?;
    writeln!(w, "{}", header.join(","))?;
    let field = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x}"));
    for (k, v) in sweep.speeds.iter().enumerate() {
        let mut row = vec![format!("{v}")];
        row.extend(sweep.runs.iter().map(|r| field(r.torque[k])));
        if let Some(e) = extrapolated {
            row.push(field(e[k]));
        }
        row.push(field(direct[k]));
        writeln!(w, "{}", row.join(","))?;
    }
    Ok(())
}

fn report(
    args: &SimulateArgs,
    radius: f64,
    sweep: &AccelSweep,
    extrapolated: Option<&[Option<f64>]>,
    direct: &[Option<f64>],
) {
    if args.vehicle.json {
        let runs: Vec<serde_json::Value> = sweep
            .runs
            .iter()
            .map(|r| {
                serde_json::json!({
                    "accel": r.accel,
                    "steer_torque": r.torque,
                    "stopped": r.ridden.history.stopped,
                    "torque_limited": r.ridden.torque_limited,
                })
            })
            .collect();
        let json = serde_json::json!({
            "vehicle": args.vehicle.vehicle.display().to_string(),
            "maneuver": "circle",
            "radius": radius,
            "speeds": sweep.speeds,
            "runs": runs,
            "extrapolated": extrapolated,
            "direct": direct,
        });
        say!(
            "{}",
            serde_json::to_string_pretty(&json).expect("plain values")
        );
        return;
    }
    say!(
        "steer torque (N m, filtered) accelerating along a {radius} m circle from {} m/s",
        args.speed
    );
    let mut head = format!("{:>8}", "V (m/s)");
    for r in &sweep.runs {
        head.push_str(&format!(" {:>11}", format!("{} m/s²", r.accel)));
    }
    if extrapolated.is_some() {
        head.push_str(&format!(" {:>11}", "to 0"));
    }
    head.push_str(&format!(" {:>11}", "direct"));
    say!("{head}");
    let cell = |v: Option<f64>| v.map_or(format!("{:>11}", "—"), |x| format!(" {x:>10.4}"));
    for (k, v) in sweep.speeds.iter().enumerate() {
        let mut line = format!("{v:>8.2}");
        for r in &sweep.runs {
            line.push_str(&cell(r.torque[k]));
        }
        if let Some(e) = extrapolated {
            line.push_str(&cell(e[k]));
        }
        line.push_str(&cell(direct[k]));
        say!("{line}");
    }
    say!("'to 0': at each speed the least-squares line in the acceleration, at zero (seed 003 §3.2); 'direct': wobble corner's steady turn; — : not reached");
}
