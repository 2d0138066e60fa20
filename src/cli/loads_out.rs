//! `--loads` and `--loads-csv` of `wobble trim`, `wobble corner` and `wobble simulate`: the
//! joint loads of a steady state or of every sample of a run (docs/loads.md) as a table, in
//! the JSON and as CSV.

use std::path::PathBuf;

use clap::Args;
use wobble::model::{Loads, MotorcycleModel, LOADS_CSV_HEADER};

use super::files::Output;
use super::output::{fixed, say};
use super::Failure;

/// The loads flags.
#[derive(Debug, Args)]
pub struct LoadsArgs {
    /// Also give the loads: the wrench every joint transmits (steering head, fork sliders,
    /// axles, swingarm pivot, the joints effects add), the tyre contacts, the shock, and the
    /// steering-head bearings when `geometry.head_bearing_spacing` is given (docs/loads.md);
    /// a table, or `loads` in the JSON (of a simulation: at every sample, reported as peaks).
    #[arg(long)]
    pub loads: bool,
    /// Write the loads as CSV (`-`: standard output): `[turn,speed,|time,]load,on,axes,x,y,z,
    /// fx,fy,fz,mx,my,mz` (m, N, N m; a joint's load in ground and in joint axes).
    #[arg(long, value_name = "LOADS.csv", requires = "loads")]
    pub loads_csv: Option<PathBuf>,
}

impl LoadsArgs {
    /// The CSV output, checked before anything is computed.
    pub fn output(&self) -> Result<Option<Output>, Failure> {
        self.loads_csv
            .as_deref()
            .map(Output::check)
            .transpose()
            .map_err(Failure::input)
    }
}

/// The loads at the reduced state `x` with `inputs`; a failure is the analysis's.
pub fn loads_at(
    model: &MotorcycleModel,
    x: &[f64],
    inputs: &wobble::model::Inputs,
) -> Result<Loads, Failure> {
    model.loads(x, inputs).map_err(Failure::analysis)
}

/// Writes `rows` (a lead for each, `turn,speed,` or empty, and its loads) to `out` under the
/// header with `lead_header` before it.
pub fn write_csv(
    out: &Output,
    lead_header: &str,
    rows: &[(String, &Loads)],
) -> Result<(), Failure> {
    out.write(|w| {
        writeln!(w, "{lead_header}{LOADS_CSV_HEADER}")?;
        for (lead, loads) in rows {
            loads.write_csv_rows(lead, w)?;
        }
        Ok(())
    })
    .map_err(Failure::input)
}

/// The loads as a table: every joint's force and moment in ground axes, then the tyres, the
/// shock and the bearings.
pub fn table(loads: &Loads) {
    let n = |x: f64| fixed(x, 1);
    say!("");
    say!(
        "loads on the child side of each joint, ground axes (x forward, y left, z up), about the \
         joint's origin:"
    );
    say!(
        "{:<22} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>10}",
        "joint",
        "Fx (N)",
        "Fy (N)",
        "Fz (N)",
        "Mx (N m)",
        "My (N m)",
        "Mz (N m)",
        "axial"
    );
    for j in &loads.joints {
        say!(
            "{:<22} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>10}",
            j.label,
            n(j.force[0]),
            n(j.force[1]),
            n(j.force[2]),
            n(j.moment[0]),
            n(j.moment[1]),
            n(j.moment[2]),
            fixed(j.axial, 2)
        );
    }
    for t in &loads.tyres {
        say!(
            "{:<22} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}",
            format!("{} tyre (road)", t.tyre),
            n(t.force[0]),
            n(t.force[1]),
            n(t.force[2]),
            n(t.moment[0]),
            n(t.moment[1]),
            n(t.moment[2])
        );
    }
    let s = &loads.shock;
    say!(
        "{:<22} {:>9} {:>9} {:>9}   along the shock {} N (+ compression)",
        "shock on swingarm",
        n(s.on_swingarm[0]),
        n(s.on_swingarm[1]),
        n(s.on_swingarm[2]),
        n(s.force)
    );
    match &loads.head_bearings {
        Some(b) => {
            for (name, f) in [
                ("upper head bearing", b.upper),
                ("lower head bearing", b.lower),
            ] {
                say!("{:<22} {:>9} {:>9} {:>9}", name, n(f[0]), n(f[1]), n(f[2]));
            }
            say!(
                "(bearings {} m apart on the steer axis; the lower takes the axial {} N)",
                b.spacing,
                n(b.axial)
            );
        }
        None => {
            say!("(steering-head bearings: give geometry.head_bearing_spacing to split the load)")
        }
    }
    say!(
        "axial: the component along the joint's axis (N m or N), its force element's (steer \
         torque, fork spring-damper); the rest is carried by the bearings"
    );
}

/// The size of every joint's force (N) in each steady state of `rows` (turn, speed, loads): one
/// line per state, one column per joint.
pub fn magnitudes(rows: &[(String, f64, Loads)]) {
    let Some((_, _, first)) = rows.first() else {
        return;
    };
    say!("");
    say!("|force| through each joint (N; --json or --loads-csv for the components):");
    let mut head = format!("{:<14} {:>8}", "turn", "speed");
    for j in &first.joints {
        head.push_str(&format!(" {:>15}", j.label));
    }
    say!("{head}");
    for (turn, speed, loads) in rows {
        let mut line = format!("{turn:<14} {speed:>8}");
        for j in &loads.joints {
            let f = j.force;
            line.push_str(&format!(
                " {:>15.1}",
                (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt()
            ));
        }
        say!("{line}");
    }
}

/// The largest force through each joint and bearing over a run, and when.
pub fn peaks(peaks: &[wobble::sim::history::LoadPeak]) {
    say!("");
    say!("peak loads over the run (|force|, N; components in axes turned with the heading):");
    say!(
        "{:<22} {:>10} {:>9} {:>9} {:>9} {:>9}",
        "joint",
        "|F| (N)",
        "at t (s)",
        "Fx",
        "Fy",
        "Fz"
    );
    for p in peaks {
        say!(
            "{:<22} {:>10.1} {:>9.3} {:>9.1} {:>9.1} {:>9.1}",
            p.label,
            p.force,
            p.time,
            p.components[0],
            p.components[1],
            p.components[2]
        );
    }
}
