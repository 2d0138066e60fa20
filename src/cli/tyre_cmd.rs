//! `wobble tyre`: one evaluation, a batch from CSV, the standard plots, or a description.

use std::path::PathBuf;

use anyhow::{anyhow, Context};
use clap::{Args, ValueEnum};
use wobble::plot::tyre::{tyre_figures, TyreInfo};
use wobble::tyre::groups::group_status;
use wobble::tyre::limits::input_limits;
use wobble::tyre::mf::has_turn_slip;
use wobble::tyre::params::show;
use wobble::tyre::{EvalOptions, MountedSide, SlipInput, Tyre, TyreOutput};

use super::output::say;
use super::{batch, Failure};

/// Arguments of `wobble tyre`.
///
/// Angles are in radians, in the ISO-W (TYDEX W) contact frame: positive slip angle gives
/// negative Fy; positive inclination tilts the wheel top towards -y.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct TyreArgs {
    /// Tyre property file (.tir): MF 5.2/PAC2002, MF 6.1, MF 6.2 or motorcycle (PAC-MC).
    /// Several files: compared side by side at the same loads (`--loads`, `--plot`, `--json`).
    #[arg(required = true, num_args = 1..)]
    files: Vec<PathBuf>,
    /// Loads of a comparison (N, comma list) [default: 0.5, 1, 1.5 × the first file's FNOMIN].
    #[arg(long, value_delimiter = ',')]
    loads: Vec<f64>,
    /// Vertical load Fz (N) [default: the file's FNOMIN].
    #[arg(long)]
    fz: Option<f64>,
    /// Longitudinal slip κ (-), positive when driving.
    #[arg(long, default_value_t = 0.0)]
    kappa: f64,
    /// Slip angle α (rad).
    #[arg(long, default_value_t = 0.0)]
    alpha: f64,
    /// Inclination (camber) angle γ (rad).
    #[arg(long, default_value_t = 0.0)]
    gamma: f64,
    /// Longitudinal speed Vx (m/s) [default: the file's LONGVL].
    #[arg(long)]
    vx: Option<f64>,
    /// Inflation pressure (Pa) [default, or 0: the file's INFLPRES, else NOMPRES].
    #[arg(long)]
    pressure: Option<f64>,
    /// Wheel spin rate Ω (rad/s) [default: from κ, Vx and the effective rolling radius].
    #[arg(long)]
    omega: Option<f64>,
    /// Do not clamp the inputs to the file's ranges (FZMIN/MAX, KPUMIN/MAX, ALPMIN/MAX, CAMMIN/MAX).
    #[arg(long)]
    no_limits: bool,
    /// Use α* = tan(α)·sign(Vx) instead of α (MFeval's "alpha star").
    #[arg(long)]
    alpha_star: bool,
    /// Pure slip only (no combined-slip weighting).
    #[arg(long)]
    pure: bool,
    /// Include turn slip (MF 6.1/6.2 files with turn-slip coefficients).
    #[arg(long)]
    turn_slip: bool,
    /// Turn slip φt (1/m), used with --turn-slip.
    #[arg(long, default_value_t = 0.0)]
    phit: f64,
    /// Mount the tyre on this side of the vehicle: a file measured for the other side
    /// (TYRESIDE) is mirrored [default: evaluate as the file is written, as MFeval does].
    #[arg(long, value_enum)]
    side: Option<Side>,
    /// Print the result as JSON.
    #[arg(long)]
    json: bool,
    /// Batch input: CSV with columns fz,kappa,alpha,gamma,vx and optional pressure,phit,omega.
    #[arg(long, requires = "csv", conflicts_with_all = ["plot", "info"])]
    points: Option<PathBuf>,
    /// Batch output CSV (with --points; `-`: standard output): the input columns followed by
    /// every output.
    #[arg(long, requires = "points")]
    csv: Option<PathBuf>,
    /// Write the standard tyre plots (PNG and SVG) into this directory.
    #[arg(long, conflicts_with = "info")]
    plot: Option<PathBuf>,
    /// Describe the file: family, dimensions, nominal load, ranges, warnings.
    #[arg(long)]
    info: bool,
}

/// `--side` values.
#[derive(Debug, Clone, Copy, ValueEnum)]
enum Side {
    Left,
    Right,
}

/// A tyre with the options and mounting of one `wobble tyre` run.
pub struct Evaluator<'a> {
    /// The tyre.
    pub tyre: &'a Tyre,
    /// Evaluation switches.
    pub opts: EvalOptions,
    /// Mounting side, `None` for "as written".
    pub side: Option<MountedSide>,
}

impl Evaluator<'_> {
    /// Forces and moments at `input`.
    pub fn evaluate(&self, input: &SlipInput) -> TyreOutput {
        match self.side {
            None => self.tyre.evaluate(input, &self.opts),
            Some(side) => self.tyre.evaluate_mounted(side, input, &self.opts),
        }
    }
}

/// Runs `wobble tyre`.
pub fn run(args: TyreArgs) -> Result<(), Failure> {
    if args.files.len() > 1 {
        if args.points.is_some() || args.info || args.fz.is_some() {
            return Err(Failure::input(anyhow!(
                "several files are compared (--loads, --plot, --json); --points, --info and \
                 single-point options take one file"
            )));
        }
        return super::tyre_compare::run(&args.files, &args.loads, args.plot.as_deref(), args.json);
    }
    if !args.loads.is_empty() {
        return Err(Failure::input(anyhow!(
            "--loads goes with several files (a comparison); one file takes --fz"
        )));
    }
    let tyre = Tyre::read(&args.files[0]).map_err(Failure::input)?;
    for w in tyre.props.load_warnings() {
        eprintln!("warning: {}: {w}", tyre.path.display());
    }
    let opts = EvalOptions {
        limits: !args.no_limits,
        alpha_star: args.alpha_star,
        combined: !args.pure,
        turn_slip: args.turn_slip,
    };
    for note in ineffective_flags(&args, &tyre) {
        eprintln!("note: {note}");
    }
    let evaluator = Evaluator {
        tyre: &tyre,
        opts,
        side: args.side.map(|side| match side {
            Side::Left => MountedSide::Left,
            Side::Right => MountedSide::Right,
        }),
    };
    if args.info {
        return print_info(&evaluator, args.json);
    }
    if let (Some(points), Some(csv)) = (&args.points, &args.csv) {
        let summary = batch::run(&evaluator, points, csv).map_err(Failure::input)?;
        eprintln!(
            "wrote {} ({} points in {:.3} s: {:.0} points/s)",
            summary.output,
            summary.points,
            summary.seconds,
            summary.points as f64 / summary.seconds.max(1e-9)
        );
        for (kind, count) in &summary.limited {
            eprintln!("note: {count} of {} points: {kind}", summary.points);
        }
        return Ok(());
    }
    if let Some(dir) = &args.plot {
        return plot(&evaluator, dir);
    }
    let input = single_input(&args, &tyre).map_err(Failure::input)?;
    for limit in input_limits(&tyre.props, &input, &opts) {
        eprintln!("note: {}", limit.describe());
    }
    let out = evaluator.evaluate(&input);
    if let Some(problem) = out.problem() {
        return Err(Failure::input(anyhow!(
            "{}: at {} the model gives {problem}; the point is outside what the file describes{}",
            tyre.path.display(),
            describe_input(&input),
            if opts.limits { "" } else { " (--no-limits)" }
        )));
    }
    if args.json {
        let text = serde_json::to_string_pretty(&out).map_err(Failure::input)?;
        say!("{text}");
    } else {
        print_single(&tyre, &input, &out);
    }
    Ok(())
}

/// Flags given that change nothing for this file and these options.
fn ineffective_flags(args: &TyreArgs, tyre: &Tyre) -> Vec<String> {
    let mut notes = Vec::new();
    if args.phit != 0.0 && !args.turn_slip {
        notes.push("--phit has no effect without --turn-slip".to_string());
    }
    if args.turn_slip && !has_turn_slip(&tyre.props) {
        notes.push(format!(
            "--turn-slip has no effect: {} ({}) has no turn-slip coefficients (PDXP*, PKYP*, \
             QDTP* …)",
            tyre.path.display(),
            tyre.props.family.name()
        ));
    }
    if args.points.is_some() && (args.phit != 0.0 || args.fz.is_some() || args.vx.is_some()) {
        notes.push(
            "--fz, --vx and --phit have no effect with --points (the points file gives them)"
                .to_string(),
        );
    }
    notes
}

fn single_input(args: &TyreArgs, tyre: &Tyre) -> anyhow::Result<SlipInput> {
    let p = &tyre.props.params;
    let input = SlipInput {
        fz: args.fz.unwrap_or(p.fnomin),
        kappa: args.kappa,
        alpha: args.alpha,
        gamma: args.gamma,
        vx: args.vx.unwrap_or(p.longvl),
        pressure: args.pressure,
        phit: args.phit,
        omega: args.omega,
    };
    let checks = [
        ("--fz", Some(input.fz)),
        ("--kappa", Some(input.kappa)),
        ("--alpha", Some(input.alpha)),
        ("--gamma", Some(input.gamma)),
        ("--vx", Some(input.vx)),
        ("--pressure", input.pressure),
        ("--phit", Some(input.phit)),
        ("--omega", input.omega),
    ];
    for (flag, value) in checks {
        if let Some(v) = value {
            if !v.is_finite() {
                return Err(anyhow!("{flag} {v}: expected a finite number"));
            }
        }
    }
    if input.fz < 0.0 {
        return Err(anyhow!(
            "--fz {}: a negative load; Fz is the compressive load in N (Fz = 0: the tyre is off \
             the ground and has no contact forces)",
            input.fz
        ));
    }
    if input.fz == 0.0 {
        eprintln!("note: Fz = 0: the tyre is off the ground, every contact force is 0");
    }
    if let Some(pressure) = input.pressure {
        if pressure < 0.0 {
            return Err(anyhow!(
                "--pressure {pressure}: expected the inflation pressure in Pa (0 = the file's INFLPRES)"
            ));
        }
    }
    Ok(input)
}

/// `Fz 5000 N, kappa 0, alpha 0 rad, gamma 0 rad, Vx 16.7 m/s` for messages.
pub fn describe_input(input: &SlipInput) -> String {
    format!(
        "Fz {} N, kappa {}, alpha {} rad, gamma {} rad, Vx {} m/s",
        show(input.fz),
        show(input.kappa),
        show(input.alpha),
        show(input.gamma),
        show(input.vx)
    )
}

fn print_single(tyre: &Tyre, input: &SlipInput, out: &TyreOutput) {
    say!("{}  ({})", tyre.path.display(), tyre.props.family.name());
    say!(
        "input   Fz {:.1} N   kappa {:.4}   alpha {:.4} rad ({:.2} deg)   gamma {:.4} rad ({:.2} deg)   Vx {:.2} m/s",
        input.fz,
        input.kappa,
        input.alpha,
        input.alpha.to_degrees(),
        input.gamma,
        input.gamma.to_degrees(),
        input.vx
    );
    let rows: [(&str, f64, &str); 16] = [
        ("Fx", out.fx, "N"),
        ("Fy", out.fy, "N"),
        ("Fz", out.fz, "N"),
        ("Mx", out.mx, "N m"),
        ("My", out.my, "N m"),
        ("Mz", out.mz, "N m"),
        ("Kxk", out.kxk, "N"),
        ("Kya", out.kya, "N/rad"),
        ("mux", out.mux, "-"),
        ("muy", out.muy, "-"),
        ("trail", out.trail, "m"),
        ("Mzr", out.mzr, "N m"),
        ("sigma_kappa", out.sigma_kappa, "m"),
        ("sigma_alpha", out.sigma_alpha, "m"),
        ("Re", out.re, "m"),
        ("omega", out.omega, "rad/s"),
    ];
    for (name, value, unit) in rows {
        say!("  {name:<12} {value:>14.6}  {unit}");
    }
}

fn print_info(evaluator: &Evaluator, json: bool) -> Result<(), Failure> {
    let tyre = evaluator.tyre;
    let props = &tyre.props;
    let p = &props.params;
    let nominal = evaluator.evaluate(&SlipInput::new(p.fnomin, p.longvl));
    if json {
        let value = serde_json::json!({
            "file": tyre.path.display().to_string(),
            "family": props.family.name(),
            "fittyp": props.fittyp,
            "property_file_format": props.property_file_format,
            "file_version": props.file_version,
            "tyre_side": props.side,
            "unloaded_radius": p.unloaded_radius,
            "width": p.width,
            "rim_radius": p.rim_radius,
            "fnomin": p.fnomin,
            "nompres": p.nompres,
            "inflpres": p.inflpres,
            "vertical_stiffness": p.vertical_stiffness,
            "longvl": p.longvl,
            "vxlow": p.vxlow,
            "ranges": {
                "fz": [p.fzmin, finite_or_null(p.fzmax)],
                "kappa": [finite_or_null(p.kpumin), finite_or_null(p.kpumax)],
                "alpha": [finite_or_null(p.alpmin), finite_or_null(p.alpmax)],
                "gamma": [finite_or_null(p.cammin), finite_or_null(p.cammax)],
                "pressure": [finite_or_null(p.presmin), finite_or_null(p.presmax)],
            },
            "at_nominal_load": nominal,
            "coefficient_groups": group_status(props),
            "warnings": props.load_warnings(),
        });
        say!(
            "{}",
            serde_json::to_string_pretty(&value).map_err(Failure::input)?
        );
        return Ok(());
    }
    say!("file            {}", tyre.path.display());
    say!(
        "family          {}{}{}",
        props.family.name(),
        props
            .fittyp
            .map_or(String::new(), |f| format!("   FITTYP {f}")),
        props
            .property_file_format
            .as_ref()
            .map_or(String::new(), |f| format!("   PROPERTY_FILE_FORMAT '{f}'"))
    );
    if let Some(version) = &props.file_version {
        say!("file version    {version}");
    }
    say!("tyre side       {:?}", props.side);
    say!(
        "dimensions      R0 {:.4} m   width {:.4} m   rim radius {:.4} m",
        p.unloaded_radius,
        p.width,
        p.rim_radius
    );
    let pressure = |key: &str, value: f64| {
        if props.given.contains(key) {
            format!("{value:.0} Pa")
        } else {
            "(not given)".to_string()
        }
    };
    say!(
        "nominal         FNOMIN {:.1} N   NOMPRES {}   INFLPRES {}",
        p.fnomin,
        pressure("NOMPRES", p.nompres),
        pressure("INFLPRES", p.inflpres)
    );
    say!(
        "vertical        stiffness {:.4e} N/m   damping {:.1} N s/m",
        p.vertical_stiffness,
        p.vertical_damping
    );
    say!(
        "speeds          LONGVL {:.2} m/s   VXLOW {:.2} m/s",
        p.longvl,
        p.vxlow
    );
    say!(
        "ranges          Fz    {}",
        range(p.fzmin, p.fzmax, 1.0, "N")
    );
    say!(
        "                kappa {}",
        range(p.kpumin, p.kpumax, 1.0, "-")
    );
    say!(
        "                alpha {}",
        range(p.alpmin, p.alpmax, 1f64.to_degrees(), "deg")
    );
    say!(
        "                gamma {}",
        range(p.cammin, p.cammax, 1f64.to_degrees(), "deg")
    );
    say!(
        "                p     {}",
        range(p.presmin, p.presmax, 1.0, "Pa")
    );
    say!(
        "at FNOMIN       Kxk/Fz {:.2}   Kya/Fz {:.2} 1/rad   mux {:.3}   muy {:.3}   sigma_kappa {:.3} m   sigma_alpha {:.3} m   Re {:.4} m",
        nominal.kxk / p.fnomin,
        nominal.kya / p.fnomin,
        nominal.mux,
        nominal.muy,
        nominal.sigma_kappa,
        nominal.sigma_alpha,
        nominal.re
    );
    for (i, g) in group_status(props).iter().enumerate() {
        let state = match (g.present, g.off) {
            (true, false) => "present".to_string(),
            (true, true) => format!("off: {}", g.effect),
            (false, _) => format!("missing: {}", g.effect),
        };
        let head = if i == 0 { "groups" } else { "" };
        say!("{head:<15} {:<37} {:<36} {state}", g.name, g.keys);
    }
    let warnings = props.load_warnings();
    if warnings.is_empty() {
        say!("warnings        none");
    } else {
        for w in &warnings {
            say!("warning         {w}");
        }
    }
    Ok(())
}

fn finite_or_null(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

fn range(lo: f64, hi: f64, scale: f64, unit: &str) -> String {
    let show = |x: f64| {
        if x.is_finite() {
            format!("{:.4}", x * scale)
        } else {
            "(none)".to_string()
        }
    };
    format!("{} … {} {unit}", show(lo), show(hi))
}

fn plot(evaluator: &Evaluator, dir: &std::path::Path) -> Result<(), Failure> {
    let tyre = evaluator.tyre;
    let p = &tyre.props.params;
    let info = TyreInfo {
        name: tyre.name(),
        fnomin: p.fnomin,
        speed: p.longvl,
        alpha_max: p.alpmax,
        kappa_max: p.kpumax,
        camber_max: p.cammax,
    };
    let evaluate = |input: &SlipInput| evaluator.evaluate(input);
    let written = tyre_figures(&evaluate, &info, dir)
        .with_context(|| format!("plotting {}", tyre.path.display()))
        .map_err(Failure::input)?;
    say!(
        "wrote {} figure files into {}",
        written.len(),
        dir.display()
    );
    Ok(())
}
