//! The bad-input suite (issue 14 §2): malformed inputs of every file kind and contradictory or
//! out-of-range options, in one table. Every case states the command, its input, the exit code
//! (2 bad input, 1 an analysis that cannot be done) and the words the message must have (the
//! file and line, or the option). Every case is also checked for what no bad input may do: a
//! panic (`panicked at`, exit code 101), a message that does not start with `error:` (after
//! any `warning:` lines), and a write — each case runs in a scratch directory of its own, as
//! its current directory, with the outputs it is told to write either there beforehand with
//! known bytes (`kept`) or absent (`fresh`); afterwards the whole directory must be as it was,
//! byte for byte: no new file, no temporary file, no empty directory, no output touched.
//!
//! docs/testing.md (“Bad inputs”) says how to add a case.

#![cfg(unix)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[path = "support/cli.rs"]
#[allow(dead_code)] // only `scratch`: the runs here have their own deadline and logs
mod cli;
use cli::scratch;

/// A deadline per case, generous for a loaded 2-core machine; a bad input must never hang.
const DEADLINE: Duration = Duration::from_secs(180);

/// What an existing output holds before a refused run; it must hold it afterwards.
const OLD: &[u8] = b"old bytes: a refused run must leave them as they are\n";

/// The shipped vehicle, tyre and measurement files (`{root}` is the crate directory).
const VEHICLE: &str = "{root}/vehicles/light-motorcycle.toml";
const BICYCLE: &str = "{root}/vehicles/whipple-benchmark.toml";
const TYRE: &str = "{root}/tyres/seed003-180-55R17.tir";
const MEASURED: &str = "{root}/studies/hidden-frame-twist/measured.csv";

/// The file kinds (and the options), for the coverage count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Kind {
    Tyre,
    Vehicle,
    Measurement,
    Study,
    History,
    Options,
}

/// One malformed input and what the command must do with it.
struct Case {
    /// Unique, also the scratch directory's name.
    name: &'static str,
    kind: Kind,
    /// Files written into the scratch directory first: (relative path, bytes); `None` makes a
    /// directory.
    files: Vec<(String, Option<Vec<u8>>)>,
    /// The command line (`{root}` is the crate directory; the current directory is the
    /// scratch directory).
    args: Vec<String>,
    /// The exit code.
    code: i32,
    /// Substrings the error message must contain.
    says: Vec<String>,
    /// Outputs the command is told to write that exist beforehand (holding [`OLD`]).
    kept: Vec<String>,
    /// Outputs the command is told to write that do not exist beforehand.
    fresh: Vec<String>,
}

fn case(kind: Kind, name: &'static str, args: &[&str]) -> Case {
    Case {
        name,
        kind,
        files: Vec::new(),
        args: args.iter().map(|a| a.to_string()).collect(),
        code: 2,
        says: Vec::new(),
        kept: Vec::new(),
        fresh: Vec::new(),
    }
}

impl Case {
    fn file(mut self, path: &str, body: impl AsRef<[u8]>) -> Self {
        self.files
            .push((path.to_string(), Some(body.as_ref().to_vec())));
        self
    }
    fn dir(mut self, path: &str) -> Self {
        self.files.push((path.to_string(), None));
        self
    }
    fn exit(mut self, code: i32) -> Self {
        self.code = code;
        self
    }
    fn says(mut self, words: &[&str]) -> Self {
        self.says.extend(words.iter().map(|w| w.to_string()));
        self
    }
    fn says_owned(mut self, words: Vec<String>) -> Self {
        self.says.extend(words);
        self
    }
    fn kept(mut self, path: &str) -> Self {
        self.kept.push(path.to_string());
        self
    }
    fn fresh(mut self, path: &str) -> Self {
        self.fresh.push(path.to_string());
        self
    }
}

// ---- inputs made from the shipped files ----

fn root() -> &'static str {
    env!("CARGO_MANIFEST_DIR")
}

fn shipped(relative: &str) -> String {
    std::fs::read_to_string(Path::new(root()).join(relative)).unwrap()
}

/// The seed 003 rear tyre file.
fn tir() -> String {
    shipped("tyres/seed003-180-55R17.tir")
}

/// The light motorcycle with its tyre files named by absolute paths (so that a copy in the
/// scratch directory loads).
fn vehicle() -> String {
    shipped("vehicles/light-motorcycle.toml")
        .replace("\"../tyres/", &format!("\"{}/tyres/", root()))
}

/// The 1-based line of the first line of `text` starting with `prefix`.
fn line_of(text: &str, prefix: &str) -> usize {
    1 + text
        .lines()
        .position(|l| l.starts_with(prefix))
        .unwrap_or_else(|| panic!("no line starts with `{prefix}`"))
}

/// `text` with the first line starting with `prefix` replaced by `line` (several lines when it
/// has line ends; empty: removed).
fn set_line(text: &str, prefix: &str, line: &str) -> String {
    let at = line_of(text, prefix) - 1;
    let mut out = String::new();
    for (k, l) in text.lines().enumerate() {
        if k == at {
            if !line.is_empty() {
                out.push_str(line);
                out.push('\n');
            }
        } else {
            out.push_str(l);
            out.push('\n');
        }
    }
    out
}

/// `text` with its first `from` replaced by `to` (`from` must be there).
fn edit(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "`{from}` is not in the text");
    text.replacen(from, to, 1)
}

/// `text` up to and including line `n`.
fn first_lines(text: &str, n: usize) -> String {
    text.lines().take(n).map(|l| format!("{l}\n")).collect()
}

/// A free decay of two modes (1.6 Hz and 6.4 Hz), 100 Hz, `n` samples: `time,roll_rate,
/// steer_rate,event`.
fn history_rows(n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|k| {
            let t = k as f64 * 0.01;
            [
                t,
                (-0.5 * t).exp() * (10.0 * t).sin() + 0.1 * (-2.0 * t).exp() * (40.0 * t).cos(),
                (-2.0 * t).exp() * (40.0 * t).cos(),
            ]
        })
        .collect()
}

fn history_text(rows: &[[f64; 3]]) -> String {
    let mut s = String::from("# a free decay\ntime,roll_rate,steer_rate,event\n");
    for (k, r) in rows.iter().enumerate() {
        let event = if k == 3 { "pulse" } else { "" };
        s.push_str(&format!("{:.2},{},{},{event}\n", r[0], r[1], r[2]));
    }
    s
}

fn history() -> String {
    history_text(&history_rows(200))
}

/// A sweep study of the light motorcycle with `rest` after its first lines.
fn study(kind: &str, rest: &str) -> String {
    format!(
        "name = \"bad\"\nkind = \"{kind}\"\nvehicle = \"{}/vehicles/light-motorcycle.toml\"\n{rest}",
        root()
    )
}

const ONE_VARIANT: &str = "[[variant]]\nname = \"a\"\n";

// ---- the table ----

fn tyre_cases() -> Vec<Case> {
    use Kind::Tyre as K;
    let t = tir();
    let info = ["tyre", "t.tir", "--info"];
    let at = |prefix: &str| format!("t.tir:{}:", line_of(&t, prefix));
    let lateral = line_of(&t, "[LATERAL_COEFFICIENTS]");
    let pcy1 = line_of(&t, "PCY1 ");
    vec![
        case(K, "tir-truncated", &info)
            .file("t.tir", first_lines(&t, lateral + 4))
            .says_owned(vec![format!("t.tir:{}:", lateral + 4), "cut off".into()]),
        case(K, "tir-truncated-mid-line", &info)
            .file("t.tir", first_lines(&t, lateral + 3) + "PDY")
            .says_owned(vec![format!("t.tir:{}:", lateral + 4), "`PDY`".into()]),
        case(K, "tir-truncated-after-equals", &info)
            .file("t.tir", first_lines(&t, lateral + 3) + "PDY2 =")
            .says_owned(vec![format!("t.tir:{}:", lateral + 4), "PDY2".into()]),
        case(K, "tir-section-header-cut", &info)
            .file("t.tir", set_line(&t, "[VERTICAL]", "[VERTI"))
            .says_owned(vec![at("[VERTICAL]"), "no closing `]`".into()]),
        case(K, "tir-not-a-number", &info)
            .file("t.tir", set_line(&t, "FNOMIN ", "FNOMIN = 1475N"))
            .says_owned(vec![at("FNOMIN "), "FNOMIN".into(), "not a number".into()]),
        case(K, "tir-nan", &info)
            .file("t.tir", set_line(&t, "FNOMIN ", "FNOMIN = NaN"))
            .says_owned(vec![at("FNOMIN "), "FNOMIN".into()]),
        case(K, "tir-inf", &info)
            .file("t.tir", set_line(&t, "PCY1 ", "PCY1 = -inf"))
            .says_owned(vec![at("PCY1 "), "PCY1".into()]),
        case(K, "tir-overflow", &info)
            .file("t.tir", set_line(&t, "PCY1 ", "PCY1 = 1e999"))
            .says_owned(vec![at("PCY1 "), "PCY1".into()]),
        case(K, "tir-duplicate-key", &info)
            .file("t.tir", set_line(&t, "PCY1 ", "PCY1 = 1.3\nPCY1 = 1.2"))
            .says_owned(vec![
                format!("t.tir:{}:", pcy1 + 1),
                "PCY1".into(),
                format!("line {pcy1}"),
            ]),
        case(K, "tir-missing-required-key", &info)
            .file("t.tir", set_line(&t, "UNLOADED_RADIUS", ""))
            .says(&["t.tir:", "UNLOADED_RADIUS", "missing"]),
        case(K, "tir-empty", &info)
            .file("t.tir", "")
            .says(&["t.tir", "empty"]),
        case(K, "tir-comments-only", &info)
            .file("t.tir", first_lines(&t, line_of(&t, "[MDI_HEADER]") - 1))
            .says(&["t.tir", "empty"]),
        case(K, "tir-binary-garbage", &info)
            .file("t.tir", (0..=255u8).cycle().take(4096).collect::<Vec<u8>>())
            .says(&["t.tir:1:", "binary"]),
        case(K, "tir-binary-without-nul", &info)
            .file(
                "t.tir",
                (0..2048u32)
                    .map(|k| (0x80 + (k * 37) % 0x7f) as u8)
                    .collect::<Vec<u8>>(),
            )
            .says(&["t.tir:1:", "expected `[SECTION]`"]),
        case(K, "tir-a-directory", &info)
            .dir("t.tir")
            .says(&["t.tir", "is a directory"]),
        case(K, "tir-missing-file", &info).says(&["t.tir", "No such file"]),
        case(K, "tir-unclosed-quote", &info)
            .file("t.tir", set_line(&t, "FILE_TYPE", "FILE_TYPE = 'tir"))
            .says_owned(vec![at("FILE_TYPE"), "not closed".into()]),
        case(K, "tir-short-table-row", &info)
            .file("t.tir", set_line(&t, " 0.00300", " 0.00300"))
            .says_owned(vec![at(" 0.00300"), "table row has 1 values".into()]),
        case(K, "tir-empty-table-header", &info)
            .file("t.tir", set_line(&t, "{x y}", "{ }"))
            .says_owned(vec![at("{x y}"), "`{ }` names no columns".into()]),
        case(K, "tir-unknown-unit", &info)
            .file("t.tir", set_line(&t, "LENGTH ", "LENGTH = 'furlong'"))
            .says_owned(vec![at("LENGTH "), "furlong".into()]),
        case(K, "tir-fittyp-not-integer", &info)
            .file(
                "t.tir",
                set_line(&t, "USE_MODE ", "USE_MODE = 14\nFITTYP = 6.5"),
            )
            .says_owned(vec![
                format!("t.tir:{}:", line_of(&t, "USE_MODE ") + 1),
                "FITTYP".into(),
            ]),
        case(K, "tir-negative-radius", &info)
            .file(
                "t.tir",
                set_line(&t, "UNLOADED_RADIUS", "UNLOADED_RADIUS = -0.305"),
            )
            .says_owned(vec![at("UNLOADED_RADIUS"), "UNLOADED_RADIUS".into()]),
        case(K, "tir-bad-second-of-two", &["tyre", TYRE, "t.tir"])
            .file("t.tir", set_line(&t, "FNOMIN ", "FNOMIN = abc"))
            .says_owned(vec![at("FNOMIN ")]),
        case(
            K,
            "tir-bad-with-plot",
            &["tyre", "t.tir", "--plot", "plots"],
        )
        .file("t.tir", set_line(&t, "PCY1 ", "PCY1 = x"))
        .kept("plots/fy_camber.png")
        .says_owned(vec![at("PCY1 ")]),
        case(
            K,
            "tir-named-by-a-vehicle",
            &["trim", "v.toml", "--speed", "10"],
        )
        .file("t.tir", set_line(&t, "FNOMIN ", "FNOMIN = abc"))
        .file(
            "v.toml",
            edit(
                &vehicle(),
                &format!("{}/tyres/seed003-180-55R17.tir", root()),
                "t.tir",
            ),
        )
        .says_owned(vec![at("FNOMIN "), "rear_tyre.file".into()]),
        case(
            K,
            "tir-points-with-nan",
            &["tyre", TYRE, "--points", "p.csv", "--csv", "out.csv"],
        )
        .file(
            "p.csv",
            "fz,kappa,alpha,gamma,vx\n1500,0,0.1,0,20\n1500,0,nan,0,20\n",
        )
        .kept("out.csv")
        .says(&["p.csv:3:", "alpha"]),
        case(
            K,
            "tir-points-short-row",
            &["tyre", TYRE, "--points", "p.csv", "--csv", "out.csv"],
        )
        .file(
            "p.csv",
            "fz,kappa,alpha,gamma,vx\n1500,0,0.1,0,20\n1500,0,0.1\n",
        )
        .kept("out.csv")
        .says(&["p.csv:3:"]),
        case(
            K,
            "tir-points-missing-column",
            &["tyre", TYRE, "--points", "p.csv", "--csv", "new.csv"],
        )
        .file("p.csv", "fz,kappa,alpha,gamma\n1500,0,0.1,0\n")
        .fresh("new.csv")
        .says(&["p.csv:1:", "vx"]),
        case(
            K,
            "tyre-convert-unknown-table",
            &["tyre-convert", "s.toml", "--out", "out.tir"],
        )
        .file("s.toml", "[x]\n")
        .kept("out.tir")
        .says(&["s.toml:1:", "`x`"]),
    ]
}

fn vehicle_cases() -> Vec<Case> {
    use Kind::Vehicle as K;
    let v = vehicle();
    let trim = ["trim", "v.toml", "--speed", "10"];
    let at = |prefix: &str| format!("v.toml:{}:", line_of(&v, prefix));
    let rider_cg = "cg = [-0.025, 0.0, 0.53]";
    vec![
        case(K, "vehicle-negative-mass", &trim)
            .file("v.toml", set_line(&v, "mass = 45.10", "mass = -45.1"))
            .says_owned(vec![at("mass = 45.10"), "bodies.rear_frame.mass".into()]),
        case(K, "vehicle-missing-table", &trim)
            .file("v.toml", edit(&v, "[brakes]", "[brakes_are_gone]"))
            .says(&["v.toml:", "brakes"]),
        case(K, "vehicle-missing-key", &trim)
            .file("v.toml", set_line(&v, "wheelbase = ", ""))
            .says(&["v.toml:", "geometry.wheelbase", "missing"]),
        case(K, "vehicle-unknown-key", &trim)
            .file(
                "v.toml",
                set_line(&v, "wheelbase = ", "wheelbase = 1.26\nwheelbse = 1.3"),
            )
            .says_owned(vec![
                format!("v.toml:{}:", line_of(&v, "wheelbase = ") + 1),
                "geometry.wheelbse".into(),
                "unknown key".into(),
            ]),
        case(K, "vehicle-unknown-table", &trim)
            .file("v.toml", format!("{v}\n[colour]\nred = 1\n"))
            .says(&["v.toml:", "colour", "unknown key"]),
        case(K, "vehicle-nan", &trim)
            .file("v.toml", set_line(&v, "wheelbase = ", "wheelbase = nan"))
            .says_owned(vec![at("wheelbase = "), "geometry.wheelbase".into()]),
        case(K, "vehicle-inf", &trim)
            .file("v.toml", set_line(&v, "caster_deg = ", "caster_deg = inf"))
            .says_owned(vec![at("caster_deg = "), "geometry.caster_deg".into()]),
        case(K, "vehicle-string-for-number", &trim)
            .file(
                "v.toml",
                set_line(&v, "wheelbase = ", "wheelbase = \"long\""),
            )
            .says_owned(vec![at("wheelbase = "), "expected a number".into()]),
        case(K, "vehicle-tyre-does-not-exist", &trim)
            .file(
                "v.toml",
                edit(&v, "seed003-180-55R17.tir", "no-such-tyre.tir"),
            )
            .says_owned(vec![
                at(&format!("file = \"{}/tyres/seed003", root())),
                "rear_tyre.file".into(),
                "no-such-tyre.tir".into(),
            ])
            .says(&["No such file"]),
        case(K, "vehicle-tyre-is-a-directory", &trim)
            .dir("tyre.tir")
            .file(
                "v.toml",
                edit(
                    &v,
                    &format!("{}/tyres/seed003-180-55R17.tir", root()),
                    "tyre.tir",
                ),
            )
            .says(&["v.toml:", "tyre.tir", "is a directory"]),
        case(K, "vehicle-inertia-not-positive-definite", &trim)
            .file(
                "v.toml",
                edit(
                    &v,
                    "inertia = { ixx = 8.0, iyy = 7.0, izz = 6.0 }",
                    "inertia = { ixx = 8.0, iyy = 7.0, izz = 6.0, ixy = 20.0 }",
                ),
            )
            .says_owned(vec![
                at("inertia = { ixx = 8.0"),
                "bodies.rider.inertia".into(),
                "positive definite".into(),
            ]),
        case(K, "vehicle-suspension-travel-not-increasing", &trim)
            .file(
                "v.toml",
                edit(
                    &v,
                    "travel_mm = [0.0, 20.0, 40.0, 60.0, 80.0, 100.0]",
                    "travel_mm = [0.0, 20.0, 40.0, 30.0, 80.0, 100.0]",
                ),
            )
            .says_owned(vec![
                at("travel_mm = [0.0, 20.0, 40.0"),
                "rear_suspension.spring.travel_mm[3]".into(),
            ]),
        case(K, "vehicle-spring-force-falling", &trim)
            .file(
                "v.toml",
                edit(
                    &v,
                    "force = [0.0, 540.0, 1120.0, 1740.0",
                    "force = [0.0, 540.0, 1120.0, 1000.0",
                ),
            )
            .says_owned(vec![
                at("force = [0.0, 540.0"),
                "rear_suspension.spring.force[3]".into(),
            ]),
        case(K, "vehicle-cg-far-behind", &trim)
            .file("v.toml", edit(&v, rider_cg, "cg = [-5.0, 0.0, 0.53]"))
            .says_owned(vec![at(rider_cg), "bodies.rider.cg".into()]),
        case(K, "vehicle-cg-far-ahead", &trim)
            .file("v.toml", edit(&v, rider_cg, "cg = [8.0, 0.0, 0.53]"))
            .says_owned(vec![at(rider_cg), "bodies.rider.cg".into()]),
        case(K, "vehicle-toml-unquoted-string", &trim)
            .file(
                "v.toml",
                set_line(&v, "caster_deg = ", "caster_deg = twenty"),
            )
            .says_owned(vec![at("caster_deg = "), "TOML syntax error".into()]),
        case(K, "vehicle-toml-unclosed-header", &trim)
            .file("v.toml", edit(&v, "[drive]", "[drive"))
            .says_owned(vec![at("[drive]"), "TOML syntax error".into()]),
        case(K, "vehicle-toml-duplicate-key", &trim)
            .file(
                "v.toml",
                set_line(&v, "wheelbase = ", "wheelbase = 1.26\nwheelbase = 1.3"),
            )
            .says_owned(vec![
                format!("v.toml:{}:", line_of(&v, "wheelbase = ") + 1),
                "TOML syntax error".into(),
            ]),
        case(K, "vehicle-empty", &trim)
            .file("v.toml", "")
            .says(&["v.toml:1:", "empty"]),
        case(K, "vehicle-not-utf8", &trim)
            .file("v.toml", b"[motorcycle]\nname = \"\xff\xfe\"\n")
            .says(&["v.toml", "not UTF-8"]),
        case(K, "vehicle-a-directory", &trim)
            .dir("v.toml")
            .says(&["v.toml", "is a directory"]),
        case(K, "vehicle-unknown-effect", &trim)
            .file(
                "v.toml",
                format!("{v}\n[effects.stear-damper]\ndamping = 5\n"),
            )
            .says(&["v.toml:", "effects.stear-damper"]),
        case(K, "vehicle-effect-out-of-range", &trim)
            .file(
                "v.toml",
                format!("{v}\n[effects.steer-damper]\ndamping = -3\n"),
            )
            .says(&["v.toml:", "effects.steer-damper.damping"]),
        case(K, "vehicle-wheel-floats-above-tyre", &trim)
            .file("v.toml", set_line(&v, "radius = 0.305", "radius = 0.5"))
            .says_owned(vec![at("radius = 0.305"), "rear_wheel.radius".into()]),
        case(
            K,
            "vehicle-set-negative-mass",
            &[
                "trim",
                VEHICLE,
                "--speed",
                "10",
                "--set",
                "bodies.rider.mass=-5",
            ],
        )
        .says(&["--set bodies.rider.mass=-5", "bodies.rider.mass"]),
        case(
            K,
            "vehicle-set-missing-key",
            &[
                "trim",
                VEHICLE,
                "--speed",
                "10",
                "--set",
                "bodies.ridr.mass=80",
            ],
        )
        .says(&["--set bodies.ridr.mass=80", "`bodies.ridr` does not exist"]),
        case(
            K,
            "vehicle-set-without-equals",
            &[
                "sweep",
                VEHICLE,
                "--speeds",
                "10",
                "--set",
                "bodies.rider.mass",
            ],
        )
        .says(&["--set bodies.rider.mass", "path.to.key=value"]),
        case(
            K,
            "vehicle-benchmark-negative-mass",
            &["sweep", "b.toml", "--speeds", "5"],
        )
        .file(
            "b.toml",
            set_line(
                &shipped("vehicles/whipple-benchmark.toml"),
                "mB = ",
                "mB = -85.0",
            ),
        )
        .says_owned(vec![
            format!(
                "b.toml:{}:",
                line_of(&shipped("vehicles/whipple-benchmark.toml"), "mB = ")
            ),
            "mB".into(),
        ]),
        case(
            K,
            "vehicle-bad-with-csv-and-plot",
            &[
                "sweep", "v.toml", "--speeds", "10", "--csv", "out.csv", "--plot", "plots",
            ],
        )
        .file("v.toml", set_line(&v, "mass = 45.10", "mass = 0"))
        .kept("out.csv")
        .kept("plots/frequency.png")
        .says_owned(vec![at("mass = 45.10")]),
        case(
            K,
            "vehicle-bicycle-for-trim",
            &["trim", BICYCLE, "--speed", "5"],
        )
        .says(&["whipple-benchmark.toml"]),
    ]
}

fn measurement_cases() -> Vec<Case> {
    use Kind::Measurement as K;
    let compare = ["compare", VEHICLE, "m.csv"];
    vec![
        case(K, "measured-missing-column", &compare)
            .file("m.csv", "speed,mode,real\n10,weave,-1\n")
            .says(&["m.csv:1:", "frequency"]),
        case(K, "measured-unknown-column", &compare)
            .file("m.csv", "speed,mode,real,frequncy\n10,weave,-1,1\n")
            .says(&["m.csv:1:", "frequncy"]),
        case(K, "measured-unknown-mode", &compare)
            .file(
                "m.csv",
                "# comment\nspeed,mode,real,frequency\n10,weave,-1,1\n12,wobbel,-1,7\n",
            )
            .says(&["m.csv:4:", "unknown mode `wobbel`"]),
        case(K, "measured-duplicate-rows-out-of-order", &compare)
            .file(
                "m.csv",
                "speed,mode,real,frequency\n20,weave,-1,2\n10,weave,-1,1\n20,weave,-1.1,2.1\n",
            )
            .says(&["m.csv:4:", "line 2"]),
        case(K, "measured-duplicate-turns", &compare)
            .file(
                "m.csv",
                "speed,radius,steer_torque\n10,50,-2\n10,50.0,-2.1\n",
            )
            .says(&["m.csv:3:", "line 2"]),
        case(K, "measured-nan", &compare)
            .file("m.csv", "speed,mode,real,frequency\n10,weave,NaN,1\n")
            .says(&["m.csv:2:", "real"]),
        case(K, "measured-inf", &compare)
            .file("m.csv", "speed,mode,real,frequency\n10,weave,-1,inf\n")
            .says(&["m.csv:2:", "frequency"]),
        case(K, "measured-not-a-number", &compare)
            .file("m.csv", "speed,mode,real,frequency\n10,weave,-1,seven\n")
            .says(&["m.csv:2:", "`seven`"]),
        case(K, "measured-empty-required-cell", &compare)
            .file("m.csv", "speed,mode,real,frequency\n10,weave,,1\n")
            .says(&["m.csv:2:", "real"]),
        case(K, "measured-negative-sigma", &compare)
            .file(
                "m.csv",
                "speed,mode,real,frequency,real_sigma\n10,weave,-1,1,-0.2\n",
            )
            .says(&["m.csv:2:", "real_sigma"]),
        case(K, "measured-zero-speed", &compare)
            .file("m.csv", "speed,mode,real,frequency\n0,weave,-1,1\n")
            .says(&["m.csv:2:", "speed"]),
        case(K, "measured-negative-frequency", &compare)
            .file("m.csv", "speed,mode,real,frequency\n10,weave,-1,-1\n")
            .says(&["m.csv:2:", "frequency"]),
        case(K, "measured-radius-zero", &compare)
            .file("m.csv", "speed,radius,steer_torque\n10,0,-1\n")
            .says(&["m.csv:2:", "radius 0"]),
        case(K, "measured-lean-90", &compare)
            .file(
                "m.csv",
                "speed,mode,real,frequency,lean_deg\n10,weave,-1,1,90\n",
            )
            .says(&["m.csv:2:", "lean"]),
        case(K, "measured-empty", &compare)
            .file("m.csv", "")
            .says(&["m.csv", "no header"]),
        case(K, "measured-comments-only", &compare)
            .file("m.csv", "# nothing measured yet\n\n")
            .says(&["m.csv", "no header"]),
        case(K, "measured-header-only", &compare)
            .file("m.csv", "speed,mode,real,frequency\n")
            .says(&["m.csv:1:", "no data rows"]),
        case(K, "measured-no-header", &compare)
            .file("m.csv", "10,weave,-1,1\n")
            .says(&["m.csv:1:", "header"]),
        case(K, "measured-wrong-field-count", &compare)
            .file("m.csv", "speed,mode,real,frequency\n10,weave,-1\n")
            .says(&["m.csv:2:", "3 fields"]),
        case(K, "measured-kind-undecidable", &compare)
            .file("m.csv", "speed,real\n10,-1\n")
            .says(&["m.csv:1:", "a modal file needs a column `mode`"]),
        case(K, "measured-not-utf8", &compare)
            .file("m.csv", b"speed,mode,real,frequency\n10,w\xe9ave,-1,1\n")
            .says(&["m.csv", "UTF-8"]),
        case(K, "measured-a-directory", &compare)
            .dir("m.csv")
            .says(&["m.csv", "directory"]),
        case(
            K,
            "measured-bad-for-compare-plot",
            &["compare", VEHICLE, "m.csv", "--plot", "plots"],
        )
        .file("m.csv", "speed,mode,real,frequency\n10,wobbel,-1,1\n")
        .fresh("plots")
        .says(&["m.csv:2:"]),
        case(
            K,
            "measured-bad-for-diagnose",
            &["diagnose", VEHICLE, "m.csv", "--plot", "plots"],
        )
        .file(
            "m.csv",
            "speed,mode,real,frequency,frequency_sigma\n10,weave,-1,1,0\n",
        )
        .kept("plots/diagnose-ledger.png")
        .says(&["m.csv:2:", "frequency_sigma"]),
        case(
            K,
            "measured-bad-for-fit",
            &[
                "fit",
                VEHICLE,
                "m.csv",
                "--effect",
                "frame-twist",
                "--out",
                "fitted.toml",
            ],
        )
        .file(
            "m.csv",
            "speed,mode,real,frequency\n10,weave,-1,1\n10,weave,-1,1\n",
        )
        .kept("fitted.toml")
        .says(&["m.csv:3:", "line 2"]),
    ]
}

fn study_cases() -> Vec<Case> {
    use Kind::Study as K;
    let run = ["study", "s.toml", "--out", "out"];
    let sweep = |rest: &str| study("sweep", &format!("speeds = \"10:20:5\"\n{rest}"));
    // the line of `needle` in `text`
    let line = |text: &str, needle: &str| {
        format!(
            "s.toml:{}:",
            1 + text.lines().position(|l| l.contains(needle)).unwrap()
        )
    };
    let unknown_variant_key =
        sweep("[[variant]]\nname = \"a\"\nsett = { \"bodies.rider.mass\" = 80 }\n");
    let unknown_simulate_key = study(
        "simulate",
        &format!("[simulate]\nmaneuver = \"straight\"\nspeed = 10\nspeeed = 3\n{ONE_VARIANT}"),
    );
    let wrong_type = study(
        "simulate",
        &format!("[simulate]\nmaneuver = \"straight\"\nspeed = \"fast\"\n{ONE_VARIANT}"),
    );
    let unknown_top = sweep(&format!("colour = \"red\"\n{ONE_VARIANT}"));
    let syntax = sweep("[[variant]\nname = \"a\"\n");
    let unknown_kind = study("bode", ONE_VARIANT);
    vec![
        // a study file that never ends (read with the other inputs' size cap and file check)
        case(K, "study-file-is-a-device", &["study", "/dev/zero", "--out", "out"])
            .says(&["/dev/zero", "not a regular file"]),
        case(K, "study-file-is-not-utf8", &run)
            .file("s.toml", b"name = \"\xff\xfe\"\n")
            .says(&["s.toml", "UTF-8"]),
        case(K, "study-unknown-kind", &run)
            .file("s.toml", &unknown_kind)
            .kept("out/summary.md")
            .says_owned(vec![line(&unknown_kind, "bode"), "kind = \"bode\"".into()]),
        case(K, "study-unknown-variant-key", &run)
            .file("s.toml", &unknown_variant_key)
            .fresh("out")
            .says_owned(vec![line(&unknown_variant_key, "sett"), "`sett`".into()]),
        case(K, "study-unknown-key-in-kind-table", &run)
            .file("s.toml", &unknown_simulate_key)
            .fresh("out")
            .says_owned(vec![
                line(&unknown_simulate_key, "speeed"),
                "[simulate]".into(),
                "`speeed`".into(),
            ]),
        case(K, "study-wrong-type-in-kind-table", &run)
            .file("s.toml", &wrong_type)
            .fresh("out")
            .says_owned(vec![line(&wrong_type, "fast"), "[simulate]".into()]),
        case(K, "study-unknown-top-level-key", &run)
            .file("s.toml", &unknown_top)
            .fresh("out")
            .says_owned(vec![line(&unknown_top, "colour"), "`colour`".into()]),
        case(K, "study-toml-syntax", &run)
            .file("s.toml", &syntax)
            .fresh("out")
            .says_owned(vec![line(&syntax, "[[variant]")]),
        case(K, "study-empty-grid", &run)
            .file(
                "s.toml",
                sweep("[[variant]]\nname = \"a\"\nset = { \"bodies.rider.mass\" = [] }\n"),
            )
            .fresh("out")
            .says(&["s.toml", "variant `a`", "empty grid"]),
        case(K, "study-override-does-not-exist", &run)
            .file(
                "s.toml",
                sweep("[[variant]]\nname = \"a\"\nset = { \"bodies.ridr.mass\" = 80 }\n"),
            )
            .kept("out/summary.md")
            .says(&["s.toml", "variant `a`", "`bodies.ridr` does not exist"]),
        case(K, "study-override-out-of-range", &run)
            .file(
                "s.toml",
                sweep("[[variant]]\nname = \"a\"\nset = { \"bodies.rider.mass\" = [80.0, -5.0] }\n"),
            )
            .fresh("out")
            .says(&["s.toml", "variant `a mass=-5.0`", "bodies.rider.mass"]),
        case(K, "study-missing-vehicle-file", &run)
            .file(
                "s.toml",
                format!(
                    "name = \"bad\"\nkind = \"sweep\"\nvehicle = \"no-such.toml\"\n\
                     speeds = \"10:20:5\"\n{ONE_VARIANT}"
                ),
            )
            .fresh("out")
            .says(&["s.toml", "no-such.toml", "No such file"]),
        case(K, "study-no-vehicle-key", &run)
            .file(
                "s.toml",
                format!("name = \"bad\"\nkind = \"sweep\"\nspeeds = \"10:20:5\"\n{ONE_VARIANT}"),
            )
            .fresh("out")
            .says(&["s.toml", "needs `vehicle"]),
        case(K, "study-no-variants", &run)
            .file("s.toml", sweep(""))
            .fresh("out")
            .says(&["s.toml", "variant"]),
        case(K, "study-two-variants-one-label", &run)
            .file("s.toml", sweep(&format!("{ONE_VARIANT}{ONE_VARIANT}")))
            .fresh("out")
            .says(&["s.toml", "two variants are called `a`"]),
        case(K, "study-bad-speeds", &run)
            .file(
                "s.toml",
                study("sweep", &format!("speeds = \"20:10:1\"\n{ONE_VARIANT}")),
            )
            .fresh("out")
            .says(&["s.toml", "speeds"]),
        case(K, "study-tyre-variant-in-sweep", &run)
            .file(
                "s.toml",
                sweep(&format!("[[variant]]\nname = \"a\"\ntyre = \"{TYRE}\"\n").replace("{root}", root())),
            )
            .fresh("out")
            .says(&["s.toml", "variant `a`", "tyre study"]),
        case(K, "study-tyre-unknown-coefficient", &run)
            .file(
                "s.toml",
                format!(
                    "name = \"bad\"\nkind = \"tyre\"\n[[variant]]\nname = \"a\"\ntyre = \"{}\"\n\
                     set = {{ LMUYY = 0.9 }}\n",
                    TYRE.replace("{root}", root())
                ),
            )
            .fresh("out")
            .says(&["s.toml", "LMUYY"]),
        case(K, "study-tyre-file-bad", &run)
            .file("t.tir", set_line(&tir(), "FNOMIN ", "FNOMIN = abc"))
            .file(
                "s.toml",
                "name = \"bad\"\nkind = \"tyre\"\n[[variant]]\nname = \"a\"\ntyre = \"t.tir\"\n",
            )
            .fresh("out")
            .says_owned(vec![format!("t.tir:{}:", line_of(&tir(), "FNOMIN "))]),
        case(K, "study-compare-measured-bad", &run)
            .file("m.csv", "speed,mode,real,frequency\n10,wobbel,-1,1\n")
            .file(
                "s.toml",
                study("compare", &format!("[compare]\nmeasured = \"m.csv\"\n{ONE_VARIANT}")),
            )
            .fresh("out")
            .says(&["s.toml", "m.csv:2:", "wobbel"]),
        case(K, "study-diagnose-unknown-effect", &run)
            .file(
                "s.toml",
                study(
                    "diagnose",
                    &format!(
                        "[diagnose]\nmeasured = \"{}\"\neffects = [\"frame-twisst\"]\n{ONE_VARIANT}",
                        MEASURED.replace("{root}", root())
                    ),
                ),
            )
            .fresh("out")
            .says(&["s.toml", "frame-twisst"]),
        case(K, "study-simulate-circle-without-radius", &run)
            .file(
                "s.toml",
                study(
                    "simulate",
                    &format!("[simulate]\nmaneuver = \"circle\"\nspeed = 12\n{ONE_VARIANT}"),
                ),
            )
            .fresh("out")
            .says(&["s.toml", "radius"]),
        case(K, "study-simulate-with-speeds", &run)
            .file(
                "s.toml",
                study(
                    "simulate",
                    &format!(
                        "speeds = \"10:20:5\"\n[simulate]\nmaneuver = \"straight\"\nspeed = 12\n\
                         {ONE_VARIANT}"
                    ),
                ),
            )
            .fresh("out")
            .says(&["s.toml", "speeds"]),
        case(K, "study-a-directory", &run)
            .dir("s.toml")
            .fresh("out")
            .says(&["s.toml", "directory"]),
        case(K, "study-out-is-a-file", &["study", "s.toml", "--out", "out"])
            .file("s.toml", sweep(ONE_VARIANT))
            .kept("out")
            .says(&["out"]),
    ]
}

fn history_cases() -> Vec<Case> {
    use Kind::History as K;
    let identify = ["identify", "h.csv", "--signal", "roll_rate,steer_rate"];
    let rows = history_rows(200);
    // header on line 2, sample k on line k + 3
    let with = |k: usize, row: &str| {
        let mut lines: Vec<String> = history().lines().map(str::to_string).collect();
        lines[k + 2] = row.to_string();
        lines.join("\n") + "\n"
    };
    vec![
        case(K, "history-non-monotone-time", &identify)
            .file(
                "h.csv",
                with(50, &format!("0.30,{},{},", rows[50][1], rows[50][2])),
            )
            .says(&["h.csv:53:", "time 0.3 s is not after"]),
        case(K, "history-repeated-time", &identify)
            .file(
                "h.csv",
                with(50, &format!("0.49,{},{},", rows[50][1], rows[50][2])),
            )
            .says(&["h.csv:53:", "not after"]),
        case(K, "history-dropped-sample", &identify)
            .file(
                "h.csv",
                with(50, &format!("0.505,{},{},", rows[50][1], rows[50][2])),
            )
            .says(&["h.csv:", "grid"]),
        case(
            K,
            "history-missing-signal-column",
            &["identify", "h.csv", "--signal", "roll_rate,yaw_rate"],
        )
        .file("h.csv", history())
        .says(&["h.csv:2:", "`yaw_rate`"]),
        case(K, "history-no-time-column", &identify)
            .file("h.csv", history().replacen("time,", "t,", 1))
            .says(&["h.csv:2:", "`time`"]),
        case(K, "history-too-few-samples", &identify)
            .file("h.csv", history_text(&rows[..10]))
            .says(&["h.csv", "10 samples", "at least 20"]),
        case(K, "history-nan", &identify)
            .file("h.csv", with(40, &format!("0.40,nan,{},", rows[40][2])))
            .says(&["h.csv:43:", "roll_rate"]),
        case(K, "history-not-a-number", &identify)
            .file("h.csv", with(40, &format!("0.40,{},fast,", rows[40][1])))
            .says(&["h.csv:43:", "steer_rate"]),
        case(K, "history-nan-time", &identify)
            .file(
                "h.csv",
                with(40, &format!("NaN,{},{},", rows[40][1], rows[40][2])),
            )
            .says(&["h.csv:43:", "time"]),
        case(K, "history-wrong-field-count", &identify)
            .file("h.csv", with(40, "0.40,1"))
            .says(&["h.csv:43:"]),
        case(K, "history-empty", &identify)
            .file("h.csv", "")
            .says(&["h.csv", "header"]),
        case(K, "history-header-only", &identify)
            .file("h.csv", "time,roll_rate,steer_rate\n")
            .says(&["h.csv", "0 samples"]),
        case(
            K,
            "history-window-reversed",
            &[
                "identify",
                "h.csv",
                "--signal",
                "roll_rate",
                "--from",
                "1",
                "--to",
                "0.5",
            ],
        )
        .file("h.csv", history())
        .says(&["h.csv", "from", "to"]),
        case(
            K,
            "history-window-too-short",
            &[
                "identify",
                "h.csv",
                "--signal",
                "roll_rate",
                "--from",
                "1.9",
                "--to",
                "1.95",
            ],
        )
        .file("h.csv", history())
        .says(&["h.csv", "at least 20"]),
        case(
            K,
            "history-bad-with-out",
            &[
                "identify",
                "h.csv",
                "--signal",
                "roll_rate",
                "--speed",
                "10",
                "--out",
                "modes.csv",
            ],
        )
        .file(
            "h.csv",
            with(50, &format!("0.30,{},{},", rows[50][1], rows[50][2])),
        )
        .kept("modes.csv")
        .says(&["h.csv:53:"]),
        case(
            K,
            "history-constant-signal",
            &[
                "identify",
                "h.csv",
                "--signal",
                "event_free",
                "--speed",
                "10",
                "--out",
                "modes.csv",
            ],
        )
        .file(
            "h.csv",
            (0..100).fold(String::from("time,event_free\n"), |s, k| {
                s + &format!("{:.2},0\n", k as f64 * 0.01)
            }),
        )
        .kept("modes.csv")
        .says(&["h.csv", "constant"]),
        case(
            K,
            "history-noise-only",
            &[
                "identify",
                "h.csv",
                "--signal",
                "roll_rate",
                "--speed",
                "10",
                "--out",
                "modes.csv",
            ],
        )
        .file("h.csv", {
            let mut x: u64 = 12345;
            (0..400).fold(String::from("time,roll_rate\n"), |s, k| {
                x = (1_103_515_245 * x + 12_345) % (1 << 31);
                s + &format!(
                    "{:.2},{:.6}\n",
                    k as f64 * 0.01,
                    x as f64 / (1u64 << 31) as f64 - 0.5
                )
            })
        })
        .kept("modes.csv")
        .exit(1)
        .says(&["h.csv", "no mode found"]),
        case(K, "history-a-directory", &identify)
            .dir("h.csv")
            .says(&["h.csv", "directory"]),
    ]
}

fn option_cases() -> Vec<Case> {
    use Kind::Options as K;
    vec![
        case(
            K,
            "speeds-reversed",
            &["sweep", VEHICLE, "--speeds", "10:5:1"],
        )
        .says(&["--speeds", "START ≤ STOP"]),
        case(
            K,
            "speeds-zero-step",
            &["sweep", VEHICLE, "--speeds", "0:10:0"],
        )
        .says(&["--speeds", "STEP 0"]),
        case(
            K,
            "speeds-negative-step",
            &["corner", VEHICLE, "--radius", "50", "--speeds", "5:10:-1"],
        )
        .says(&["--speeds", "STEP -1"]),
        case(K, "speeds-no-step", &["sweep", VEHICLE, "--speeds", "5:10"])
            .says(&["--speeds", "START:STOP:STEP"]),
        case(K, "speeds-nan", &["sweep", VEHICLE, "--speeds", "5,nan"]).says(&["--speeds", "NaN"]),
        case(
            K,
            "speeds-negative",
            &[
                "synth", VEHICLE, "--speeds", "-5,10", "--modes", "weave", "--out", "s.csv",
            ],
        )
        .fresh("s.csv")
        .says(&["--speeds", "speed -5"]),
        case(K, "speed-negative", &["trim", VEHICLE, "--speed", "-5"]).says(&["--speed", "-5"]),
        case(
            K,
            "radius-zero",
            &["corner", VEHICLE, "--speeds", "10", "--radius", "0"],
        )
        .says(&["--radius 0"]),
        case(
            K,
            "radius-negative-zero",
            &[
                "corner", VEHICLE, "--speeds", "10", "--radius", "-0", "--csv", "out.csv",
            ],
        )
        .kept("out.csv")
        .says(&["--radius -0"]),
        case(
            K,
            "radius-nan",
            &["modes", VEHICLE, "--speed", "10", "--radius", "nan"],
        )
        .says(&["--radius", "NaN"]),
        case(
            K,
            "radius-and-lean",
            &[
                "corner",
                VEHICLE,
                "--speeds",
                "10",
                "--radius",
                "50",
                "--lean-deg",
                "10",
            ],
        )
        .says(&["--radius", "--lean-deg"]),
        case(
            K,
            "corner-without-turn",
            &["corner", VEHICLE, "--speeds", "10"],
        )
        .says(&["--radius", "--lean-deg"]),
        case(
            K,
            "lean-95",
            &["modes", VEHICLE, "--speed", "10", "--lean-deg", "95"],
        )
        .says(&["--lean-deg 95", "85"]),
        case(
            K,
            "lean-minus-95",
            &["sweep", VEHICLE, "--speeds", "10", "--lean-deg", "0,-95"],
        )
        .says(&["--lean-deg", "-95", "85"]),
        case(
            K,
            "threads-over-cap",
            &["sweep", VEHICLE, "--speeds", "10", "--threads", "300"],
        )
        .says(&["--threads 300", "at most 256"]),
        case(
            K,
            "threads-negative",
            &["sweep", VEHICLE, "--speeds", "10", "--threads", "-1"],
        )
        .says(&["--threads"]),
        case(
            K,
            "threads-not-a-number",
            &["sweep", VEHICLE, "--speeds", "10", "--threads", "two"],
        )
        .says(&["--threads", "two"]),
        case(
            K,
            "shape-speed-negative",
            &[
                "sweep",
                VEHICLE,
                "--speeds",
                "10",
                "--shape-speed",
                "-5",
                "--plot",
                "plots",
            ],
        )
        .fresh("plots")
        .says(&["--shape-speed", "-5"]),
        case(
            K,
            "simulate-circle-without-radius",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "circle",
                "--speed",
                "10",
                "--out",
                "run.csv",
            ],
        )
        .kept("run.csv")
        .says(&["circle", "--radius"]),
        case(
            K,
            "simulate-radius-too-small",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "circle",
                "--speed",
                "10",
                "--radius",
                "0.5",
            ],
        )
        .says(&["--radius 0.5"]),
        case(
            K,
            "simulate-radius-for-straight",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "straight",
                "--speed",
                "10",
                "--radius",
                "30",
            ],
        )
        .says(&["--radius", "straight"]),
        case(
            K,
            "simulate-no-rider-on-circle",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "circle",
                "--speed",
                "10",
                "--radius",
                "30",
                "--no-rider",
            ],
        )
        .says(&["--no-rider"]),
        case(
            K,
            "simulate-lane-change-without-offset",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "lane-change",
                "--speed",
                "10",
                "--length",
                "30",
            ],
        )
        .says(&["lane-change", "--offset"]),
        case(
            K,
            "simulate-negative-duration",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "straight",
                "--speed",
                "10",
                "--duration",
                "-1",
            ],
        )
        .says(&["--duration"]),
        case(
            K,
            "simulate-negative-speed",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "straight",
                "--speed",
                "-10",
            ],
        )
        .says(&["--speed", "-10"]),
        case(
            K,
            "simulate-zero-rate",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "straight",
                "--speed",
                "10",
                "--rate",
                "0",
            ],
        )
        .says(&["--rate 0"]),
        case(
            K,
            "simulate-cutoff-above-nyquist",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "straight",
                "--speed",
                "10",
                "--cutoff",
                "150",
            ],
        )
        .says(&["--cutoff 150"]),
        case(
            K,
            "simulate-infinite-rate",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "straight",
                "--speed",
                "10",
                "--rate",
                "inf",
            ],
        )
        .says(&["--rate inf"]),
        case(
            K,
            "simulate-endless-run",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "straight",
                "--speed",
                "10",
                "--rate",
                "1e300",
                "--out",
                "run.csv",
            ],
        )
        .kept("run.csv")
        .says(&["--rate 1e300", "samples"]),
        case(
            K,
            "simulate-accel-endless",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "circle",
                "--speed",
                "8",
                "--radius",
                "50",
                "--accel",
                "1e-12",
                "--until-speed",
                "12",
            ],
        )
        .says(&["--accel 1e-12", "samples"]),
        case(
            K,
            "simulate-until-speed-below",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "circle",
                "--speed",
                "8",
                "--radius",
                "50",
                "--accel",
                "0.1",
                "--until-speed",
                "6",
            ],
        )
        .says(&["--until-speed 6"]),
        case(
            K,
            "simulate-steady-part-2",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "straight",
                "--speed",
                "10",
                "--steady-part",
                "2",
            ],
        )
        .says(&["--steady-part 2"]),
        case(
            K,
            "simulate-negative-lead-in",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "circle",
                "--speed",
                "10",
                "--radius",
                "30",
                "--lead-in",
                "-4",
            ],
        )
        .says(&["--lead-in"]),
        case(
            K,
            "simulate-pulse-one-number",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "straight",
                "--speed",
                "10",
                "--pulse",
                "2",
            ],
        )
        .says(&["--pulse"]),
        case(
            K,
            "simulate-accel-without-until",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "circle",
                "--speed",
                "8",
                "--radius",
                "50",
                "--accel",
                "0.1",
            ],
        )
        .says(&["--until-speed"]),
        case(
            K,
            "simulate-accel-negative",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "circle",
                "--speed",
                "8",
                "--radius",
                "50",
                "--accel",
                "-0.1",
                "--until-speed",
                "12",
            ],
        )
        .says(&["--accel"]),
        case(
            K,
            "simulate-out-in-missing-directory",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "straight",
                "--speed",
                "10",
                "--out",
                "no-such-dir/run.csv",
            ],
        )
        .fresh("no-such-dir")
        .says(&["no-such-dir/run.csv", "does not exist"]),
        case(
            K,
            "simulate-plot-onto-a-file",
            &[
                "simulate",
                VEHICLE,
                "--maneuver",
                "straight",
                "--speed",
                "10",
                "--plot",
                "plots",
            ],
        )
        .kept("plots")
        .says(&["plots", "not a directory"]),
        case(
            K,
            "sweep-csv-is-a-directory",
            &["sweep", VEHICLE, "--speeds", "10", "--csv", "out"],
        )
        .dir("out")
        .says(&["out", "is a directory"]),
        case(
            K,
            "sweep-csv-in-missing-directory",
            &[
                "sweep",
                VEHICLE,
                "--speeds",
                "10",
                "--csv",
                "no-such-dir/out.csv",
            ],
        )
        .fresh("no-such-dir")
        .says(&["no-such-dir/out.csv", "does not exist"]),
        case(
            K,
            "corner-csv-under-a-file",
            &[
                "corner",
                VEHICLE,
                "--speeds",
                "10",
                "--radius",
                "50",
                "--csv",
                "file/out.csv",
            ],
        )
        .kept("file")
        .says(&["file/out.csv", "not a directory"]),
        case(
            K,
            "corner-no-turn-at-any-speed",
            &[
                "corner", VEHICLE, "--radius", "30", "--speeds", "40", "--csv", "out.csv",
            ],
        )
        .kept("out.csv")
        .exit(1)
        .says(&["no steady turn"]),
        case(
            K,
            "trim-front-wheel-lifts",
            &[
                "trim",
                VEHICLE,
                "--speed",
                "40",
                "--set",
                "aero.drag_coefficient=5",
            ],
        )
        .exit(1)
        .says(&["no straight-running equilibrium"]),
        case(
            K,
            "synth-out-is-a-directory",
            &[
                "synth", VEHICLE, "--speeds", "10", "--modes", "weave", "--out", "out",
            ],
        )
        .dir("out")
        .says(&["out", "is a directory"]),
        case(
            K,
            "synth-ambiguous-mode",
            &[
                "synth", VEHICLE, "--speeds", "10", "--modes", "castor", "--out", "s.csv",
            ],
        )
        .fresh("s.csv")
        .says(&["--modes", "castor"]),
        case(
            K,
            "synth-negative-noise",
            &[
                "synth",
                VEHICLE,
                "--speeds",
                "10",
                "--modes",
                "weave",
                "--noise-real",
                "-1",
                "--out",
                "s.csv",
            ],
        )
        .kept("s.csv")
        .says(&["--noise-real -1"]),
        case(K, "tyre-negative-load", &["tyre", TYRE, "--fz", "-100"]).says(&["--fz -100"]),
        case(K, "tyre-nan-slip", &["tyre", TYRE, "--alpha", "nan"]).says(&["--alpha"]),
        case(K, "tyre-bad-side", &["tyre", TYRE, "--side", "up"]).says(&["--side", "up"]),
        case(
            K,
            "tyre-negative-compare-load",
            &["tyre", TYRE, TYRE, "--loads", "-5"],
        )
        .says(&["--loads", "-5"]),
        case(
            K,
            "tyre-csv-without-points",
            &["tyre", TYRE, "--csv", "out.csv"],
        )
        .fresh("out.csv")
        .says(&["--points"]),
        case(
            K,
            "tyre-convert-out-is-a-directory",
            &[
                "tyre-convert",
                "{root}/tyres/sources/sel2004-front-120-70ZR17.toml",
                "--out",
                "out",
            ],
        )
        .dir("out")
        .says(&["out", "is a directory"]),
        case(
            K,
            "identify-out-without-speed",
            &[
                "identify",
                "h.csv",
                "--signal",
                "roll_rate",
                "--out",
                "modes.csv",
            ],
        )
        .file("h.csv", history())
        .fresh("modes.csv")
        .says(&["--speed"]),
        case(
            K,
            "identify-negative-speed",
            &[
                "identify",
                "h.csv",
                "--signal",
                "roll_rate",
                "--speed",
                "-3",
            ],
        )
        .file("h.csv", history())
        .says(&["--speed", "-3"]),
        case(
            K,
            "diagnose-unknown-effect",
            &["diagnose", VEHICLE, MEASURED, "--effects", "frame-twisst"],
        )
        .says(&["frame-twisst"]),
        case(
            K,
            "diagnose-unknown-tolerance-key",
            &[
                "diagnose",
                VEHICLE,
                MEASURED,
                "--tolerance",
                "bodies.ridr.mass=3%",
            ],
        )
        .says(&["bodies.ridr"]),
        case(
            K,
            "diagnose-tolerance-not-a-number",
            &[
                "diagnose",
                VEHICLE,
                MEASURED,
                "--tolerance",
                "bodies.rider.mass=lots",
            ],
        )
        .says(&["--tolerance `bodies.rider.mass=lots`"]),
        case(
            K,
            "diagnose-negative-steps",
            &["diagnose", VEHICLE, MEASURED, "--steps", "-1"],
        )
        .says(&["--steps"]),
        case(
            K,
            "fit-unknown-effect",
            &[
                "fit",
                VEHICLE,
                MEASURED,
                "--effect",
                "nope",
                "--out",
                "fitted.toml",
            ],
        )
        .kept("fitted.toml")
        .says(&["`nope`"]),
        case(
            K,
            "modes-unknown-sensitivity-key",
            &[
                "modes",
                VEHICLE,
                "--speed",
                "10",
                "--sensitivity-params",
                "geometry.nope",
            ],
        )
        .says(&["--sensitivity-params", "geometry.nope"]),
        case(K, "unknown-subcommand", &["swep", VEHICLE]).says(&["swep"]),
    ]
}

fn cases() -> Vec<Case> {
    let mut all = tyre_cases();
    all.extend(vehicle_cases());
    all.extend(measurement_cases());
    all.extend(study_cases());
    all.extend(history_cases());
    all.extend(option_cases());
    all
}

// ---- running a case ----

/// Every file and directory under `dir`: relative path → contents (`None`: a directory).
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Option<Vec<u8>>> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<PathBuf, Option<Vec<u8>>>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            let relative = path.strip_prefix(root).unwrap().to_path_buf();
            let meta = std::fs::symlink_metadata(&path).unwrap();
            if meta.is_dir() {
                out.insert(relative, None);
                walk(root, &path, out);
            } else {
                out.insert(relative, Some(std::fs::read(&path).unwrap()));
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

fn substitute(text: &str) -> String {
    text.replace("{root}", root())
}

/// Runs `case`; the problems found (empty: it passed).
fn run(case: &Case, logs: &Path) -> Vec<String> {
    let dir = scratch("bad_inputs", case.name);
    for (path, body) in &case.files {
        let path = dir.join(path);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        match body {
            Some(bytes) => std::fs::write(&path, bytes).unwrap(),
            None => std::fs::create_dir_all(&path).unwrap(),
        }
    }
    for path in &case.kept {
        let path = dir.join(path);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, OLD).unwrap();
    }
    let mut problems = Vec::new();
    for path in &case.fresh {
        if dir.join(path).exists() {
            problems.push(format!("the fresh output {path} exists before the run"));
        }
    }
    let before = snapshot(&dir);
    let args: Vec<String> = case.args.iter().map(|a| substitute(a)).collect();
    let stdout_path = logs.join(format!("{}.stdout", case.name));
    let stderr_path = logs.join(format!("{}.stderr", case.name));
    let mut child = Command::new(env!("CARGO_BIN_EXE_wobble"))
        .current_dir(&dir)
        .args(&args)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&stdout_path).unwrap())
        .stderr(std::fs::File::create(&stderr_path).unwrap())
        .spawn()
        .expect("the wobble binary starts");
    let begin = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if begin.elapsed() > DEADLINE {
            let _ = child.kill();
            let _ = child.wait();
            return vec![format!("still running after {DEADLINE:?}: it hangs")];
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let stdout = String::from_utf8_lossy(&std::fs::read(&stdout_path).unwrap()).into_owned();
    let stderr = String::from_utf8_lossy(&std::fs::read(&stderr_path).unwrap()).into_owned();
    let code = status.code();
    if code != Some(case.code) {
        problems.push(format!("exit code {code:?}, expected {}", case.code));
    }
    if code == Some(101) || stderr.contains("panicked at") || stdout.contains("panicked at") {
        problems.push("it panicked".to_string());
    }
    // after any warnings (and their indented continuation lines), the error
    let lines: Vec<&str> = stderr.lines().collect();
    match lines.iter().position(|l| l.starts_with("error: ")) {
        None => problems.push("no line of stderr starts with `error: `".into()),
        Some(k) => {
            if let Some(l) = lines[..k]
                .iter()
                .find(|l| !(l.starts_with("warning: ") || l.starts_with(' ') || l.is_empty()))
            {
                problems.push(format!("stderr has `{l}` before the error"));
            }
            let message = lines[k..].join("\n");
            for word in &case.says {
                let word = substitute(word);
                if !message.contains(&word) {
                    problems.push(format!("the message lacks `{word}`"));
                }
            }
        }
    }
    let after = snapshot(&dir);
    for (path, contents) in &after {
        match before.get(path) {
            None => problems.push(format!("it wrote {}", path.display())),
            Some(old) if old != contents => problems.push(format!("it changed {}", path.display())),
            Some(_) => {}
        }
    }
    for path in before.keys() {
        if !after.contains_key(path) {
            problems.push(format!("it removed {}", path.display()));
        }
    }
    if !problems.is_empty() {
        problems.push(format!(
            "command: wobble {}\n      stderr: {}",
            args.join(" "),
            stderr.trim_end().replace('\n', "\n              ")
        ));
    }
    problems
}

#[test]
fn every_bad_input_is_refused_cleanly() {
    let all = cases();
    let logs = scratch("bad_inputs", "logs");
    let workers = std::thread::available_parallelism()
        .map_or(2, |n| n.get())
        .clamp(2, 4);
    let next = std::sync::atomic::AtomicUsize::new(0);
    let failures = std::sync::Mutex::new(Vec::<String>::new());
    std::thread::scope(|s| {
        for _ in 0..workers {
            s.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(case) = all.get(k) else { break };
                let problems = run(case, &logs);
                if !problems.is_empty() {
                    failures.lock().unwrap().push(format!(
                        "{} ({:?}):\n    {}",
                        case.name,
                        case.kind,
                        problems.join("\n    ")
                    ));
                }
            });
        }
    });
    let mut failures = failures.into_inner().unwrap();
    failures.sort();
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        all.len(),
        failures.join("\n")
    );
}

#[test]
fn the_suite_covers_every_file_kind_and_the_options() {
    let all = cases();
    let mut per_kind = BTreeMap::<Kind, usize>::new();
    let mut names = std::collections::BTreeSet::new();
    for c in &all {
        *per_kind.entry(c.kind).or_default() += 1;
        assert!(names.insert(c.name), "two cases are called {}", c.name);
        assert!(
            !c.says.is_empty(),
            "{}: a case names its message class",
            c.name
        );
        assert!(
            c.code == 1 || c.code == 2,
            "{}: exit code {}",
            c.name,
            c.code
        );
    }
    println!("{} cases: {per_kind:?}", all.len());
    assert!(all.len() >= 40, "{} cases", all.len());
    for kind in [
        Kind::Tyre,
        Kind::Vehicle,
        Kind::Measurement,
        Kind::Study,
        Kind::History,
        Kind::Options,
    ] {
        assert!(
            per_kind.get(&kind).copied().unwrap_or(0) >= 8,
            "{kind:?}: {per_kind:?}"
        );
    }
}
