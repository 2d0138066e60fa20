//! Tyre coefficient sets in the notation of Sharp, Evangelou & Limebeer (2004) and Evangelou's
//! thesis (2003), read from a small TOML file and written as a PAC-MC `.tir` file.
//!
//! The thesis model (docs/tyre-models-motorcycle.md §1 S2/S3, §14) is the motorcycle Magic
//! Formula wobble evaluates for `PROPERTY_FILE_FORMAT = 'PAC_MC'`, written in other axes and with
//! other names:
//!
//! - forces and moments in SAE-like axes (y right, z down), so Fy(ISO) = −Fy(thesis) and
//!   Mz(ISO) = −Mz(thesis): `PKY1 = −pKy1`, `PKY6 = −pKy6`, `PKY7 = −pKy7`,
//!   `QDZ8…QDZ11 = −qDz8…−qDz11`, `QBZ10 = −qBz10`;
//! - the R0 of the trail peak Dt and of the residual torque Dr is the crown radius, where PAC-MC
//!   has UNLOADED_RADIUS: `QDZ1`, `QDZ2`, `QDZ8…QDZ11` are multiplied by Rc/R0;
//! - `qHz3`, `qHz4` shift the residual-torque slip αr, not the trail's (PAC-MC `QHZ3/4`): they
//!   have no PAC-MC key and are written as commented-out lines only;
//! - `Cx`, `Cy`, `Cga`, `Ega`, `Ct`, `Cxal`, `Cyka` are `PCX1`, `PCY1`, `PCY2`, `PEY5`, `QCZ1`,
//!   `RCX1`, `RCY1`; every other name is its upper-case key.
//!
//! The input file (`tyres/sources/*.toml`):
//!
//! ```toml
//! [tyre]
//! name = "Tire 120/70 ZR17 (front)"      # one line: the COMMENT of the .tir header
//! source = "where the numbers come from"  # any number of lines: the .tir header's source block
//! fz0 = 1100                 # N, FNOMIN
//! unloaded_radius = 0.282    # m, UNLOADED_RADIUS
//! crown_radius = 0.06        # m, CROWN_RADIUS and the thesis's R0 in Dt, Dr
//! width = 0.12               # m, optional
//! aspect_ratio = 0.7         # -, optional
//! rim_radius = 0.2159        # m, optional
//! vertical_stiffness = 130000  # N/m
//! vertical_damping = 800     # N s/m, optional
//!
//! [coefficients]             # the thesis names, spelled as the TUM sheet spells them
//! rBx1 = 13.476
//! # …
//! ```

use std::fmt::Write as _;
use std::ops::Range;
use std::path::{Path, PathBuf};

use toml::de::{DeTable, DeValue};
use toml::Spanned;

use crate::input_file::{line_of, read_text, InputFileError, MAX_DESCRIPTION_BYTES};

/// An error in a coefficient file; always names the file, and the line where there is one.
#[derive(Debug, thiserror::Error)]
pub enum Sharp2004Error {
    /// The file could not be read at all.
    #[error("{}: cannot read the tyre coefficient file: {cause}", path.display())]
    Read {
        /// The file asked for.
        path: PathBuf,
        /// Why (in the message, so not chained as a source).
        cause: InputFileError,
    },
    /// A problem at a line (1-based).
    #[error("{}:{line}: {message}", path.display())]
    At {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// What is wrong and what was expected.
        message: String,
    },
}

impl Sharp2004Error {
    /// The 1-based line the problem is on, if it is on one.
    pub fn line(&self) -> Option<usize> {
        match self {
            Sharp2004Error::At { line, .. } => Some(*line),
            Sharp2004Error::Read { .. } => None,
        }
    }
}

/// How a thesis coefficient becomes the value of its PAC-MC key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// Unchanged.
    Same,
    /// Sign changed (thesis y right, z down → ISO-W y left, z up).
    Negate,
    /// Multiplied by CROWN_RADIUS/UNLOADED_RADIUS (the thesis's R0 in Dt and Dr is the crown
    /// radius).
    CrownRatio,
    /// Sign changed, then multiplied by CROWN_RADIUS/UNLOADED_RADIUS.
    NegateCrownRatio,
    /// No PAC-MC equivalent: written as a commented-out line only, never as a key.
    CommentOnly,
}

impl Rule {
    /// The PAC-MC value of thesis value `raw` (dimensionless), `ratio` = Rc/R0; `None` for
    /// [`Rule::CommentOnly`]. Computed as `±raw · ratio`, in that order, so that a reader can
    /// repeat it bit for bit.
    pub fn apply(self, raw: f64, ratio: f64) -> Option<f64> {
        match self {
            Rule::Same => Some(raw),
            Rule::Negate => Some(-raw),
            Rule::CrownRatio => Some(raw * ratio),
            Rule::NegateCrownRatio => Some(-raw * ratio),
            Rule::CommentOnly => None,
        }
    }

    /// The rule in words for a `.tir` comment (`""` when the value is unchanged).
    fn words(self) -> &'static str {
        match self {
            Rule::Same => "",
            Rule::Negate => ", sign to ISO-W",
            Rule::CrownRatio => ", x Rc/R0",
            Rule::NegateCrownRatio => ", sign to ISO-W and x Rc/R0",
            Rule::CommentOnly => "",
        }
    }
}

/// The `.tir` section a coefficient is written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Section {
    /// `[LONGITUDINAL_COEFFICIENTS]` (Fx0 and its combined-slip reduction).
    Longitudinal,
    /// `[LATERAL_COEFFICIENTS]` (Fy0 and its combined-slip reduction).
    Lateral,
    /// `[ALIGNING_COEFFICIENTS]` (trail and residual torque).
    Aligning,
}

/// One coefficient of the thesis notation and its PAC-MC key.
#[derive(Debug, Clone, Copy)]
pub struct Coefficient {
    /// The thesis name, as the TUM sheet spells it (`pKy1`, `Cga`).
    pub thesis: &'static str,
    /// The PAC-MC key (`PKY1`, `PCY2`).
    pub key: &'static str,
    /// How the value is converted.
    pub rule: Rule,
    /// Where it is written.
    pub section: Section,
    /// Whether a coefficient file must give it (the thesis's extra load terms `pEy3`, `qBz3`,
    /// `qEz3` are optional: the TUM sheet does not have them).
    pub required: bool,
    /// What it is, for the `.tir` comment.
    pub meaning: &'static str,
}

/// Shorthand for the table below.
const fn c(
    thesis: &'static str,
    key: &'static str,
    rule: Rule,
    section: Section,
    required: bool,
    meaning: &'static str,
) -> Coefficient {
    Coefficient {
        thesis,
        key,
        rule,
        section,
        required,
        meaning,
    }
}

use Rule::{CommentOnly, CrownRatio, Negate, NegateCrownRatio, Same};
use Section::{Aligning, Lateral, Longitudinal};

/// Every coefficient the notation has, in `.tir` order within each section.
#[rustfmt::skip]
pub const COEFFICIENTS: &[Coefficient] = &[
    c("Cx", "PCX1", Same, Longitudinal, true, "Shape factor Cfx for longitudinal force"),
    c("pDx1", "PDX1", Same, Longitudinal, true, "Longitudinal friction Mux at Fznom"),
    c("pDx2", "PDX2", Same, Longitudinal, true, "Variation of friction Mux with load"),
    c("pEx1", "PEX1", Same, Longitudinal, true, "Longitudinal curvature Efx at Fznom"),
    c("pEx2", "PEX2", Same, Longitudinal, true, "Variation of curvature Efx with load"),
    c("pEx3", "PEX3", Same, Longitudinal, true, "Variation of curvature Efx with load squared"),
    c("pEx4", "PEX4", Same, Longitudinal, true, "Factor in curvature Efx while driving"),
    c("pKx1", "PKX1", Same, Longitudinal, true, "Longitudinal slip stiffness Kfx/Fz at Fznom"),
    c("pKx2", "PKX2", Same, Longitudinal, true, "Variation of slip stiffness Kfx/Fz with load"),
    c("pKx3", "PKX3", Same, Longitudinal, true, "Exponent in slip stiffness Kfx/Fz with load"),
    c("rBx1", "RBX1", Same, Longitudinal, true, "Slope factor for combined slip Fx reduction"),
    c("rBx2", "RBX2", Same, Longitudinal, true, "Variation of slope Fx reduction with kappa"),
    c("Cxal", "RCX1", Same, Longitudinal, true, "Shape factor for combined slip Fx reduction"),
    c("Cy", "PCY1", Same, Lateral, true, "Shape factor Cfy for lateral forces"),
    c("Cga", "PCY2", Same, Lateral, true, "Shape factor Cfc for camber forces"),
    c("pDy1", "PDY1", Same, Lateral, true, "Lateral friction Muy"),
    c("pDy2", "PDY2", Same, Lateral, true, "Exponent of lateral friction Muy with load"),
    c("pDy3", "PDY3", Same, Lateral, true, "Variation of friction Muy with camber squared"),
    c("pEy1", "PEY1", Same, Lateral, true, "Lateral curvature Efy at Fznom"),
    c("pEy2", "PEY2", Same, Lateral, true, "Variation of curvature Efy with camber squared"),
    c("pEy3", "PEY3", Same, Lateral, false, "Asymmetric curvature Efy (x sgn alpha)"),
    c("pEy4", "PEY4", Same, Lateral, true, "Asymmetric curvature Efy with camber (x gamma x sgn alpha)"),
    c("Ega", "PEY5", Same, Lateral, true, "Camber curvature Efc"),
    c("pKy1", "PKY1", Negate, Lateral, true, "Maximum value of stiffness Kfy/Fznom"),
    c("pKy2", "PKY2", Same, Lateral, true, "Curvature of stiffness Kfy"),
    c("pKy3", "PKY3", Same, Lateral, true, "Peak stiffness factor"),
    c("pKy4", "PKY4", Same, Lateral, true, "Peak stiffness variation with camber squared"),
    c("pKy5", "PKY5", Same, Lateral, true, "Lateral stiffness dependency with camber squared"),
    c("pKy6", "PKY6", Negate, Lateral, true, "Camber stiffness factor Kfc"),
    c("pKy7", "PKY7", Negate, Lateral, true, "Load dependency of camber stiffness"),
    c("rBy1", "RBY1", Same, Lateral, true, "Slope factor for combined Fy reduction"),
    c("rBy2", "RBY2", Same, Lateral, true, "Variation of slope Fy reduction with alpha"),
    c("rBy3", "RBY3", Same, Lateral, true, "Shift term for alpha in slope Fy reduction"),
    c("Cyka", "RCY1", Same, Lateral, true, "Shape factor for combined Fy reduction"),
    c("qBz1", "QBZ1", Same, Aligning, true, "Trail slope factor for trail Bpt at Fznom"),
    c("qBz2", "QBZ2", Same, Aligning, true, "Variation of slope Bpt with load"),
    c("qBz3", "QBZ3", Same, Aligning, false, "Variation of slope Bpt with load squared"),
    c("qBz5", "QBZ5", Same, Aligning, true, "Variation of slope Bpt with absolute camber"),
    c("qBz6", "QBZ6", Same, Aligning, true, "Variation of slope Bpt with camber squared"),
    c("qBz9", "QBZ9", Same, Aligning, true, "Slope factor Br of residual torque Mzr"),
    c("qBz10", "QBZ10", Negate, Aligning, true, "Slope factor Br of residual torque Mzr x By*Cy"),
    c("Ct", "QCZ1", Same, Aligning, true, "Shape factor Cpt for pneumatic trail"),
    c("qDz1", "QDZ1", CrownRatio, Aligning, true, "Peak trail Dpt/(Fz*R0/Fznom)"),
    c("qDz2", "QDZ2", CrownRatio, Aligning, true, "Variation of peak Dpt with load"),
    c("qDz3", "QDZ3", Same, Aligning, true, "Variation of peak Dpt with absolute camber"),
    c("qDz4", "QDZ4", Same, Aligning, true, "Variation of peak Dpt with camber squared"),
    c("qDz8", "QDZ8", NegateCrownRatio, Aligning, true, "Variation of peak factor Dmr with camber"),
    c("qDz9", "QDZ9", NegateCrownRatio, Aligning, true, "Variation of peak factor Dmr with camber and load"),
    c("qDz10", "QDZ10", NegateCrownRatio, Aligning, true, "Variation of peak factor Dmr with camber squared"),
    c("qDz11", "QDZ11", NegateCrownRatio, Aligning, true, "Variation of Dmr with camber squared and load"),
    c("qEz1", "QEZ1", Same, Aligning, true, "Trail curvature Ept at Fznom"),
    c("qEz2", "QEZ2", Same, Aligning, true, "Variation of curvature Ept with load"),
    c("qEz3", "QEZ3", Same, Aligning, false, "Variation of curvature Ept with load squared"),
    c("qEz5", "QEZ5", Same, Aligning, true, "Variation of Ept with camber and sign Alpha-t"),
    c("qHz3", "QHZ3", CommentOnly, Aligning, true, "alpha_r shift with camber"),
    c("qHz4", "QHZ4", CommentOnly, Aligning, true, "alpha_r shift with camber and load"),
];

/// The keys of the `[tyre]` table: `(key, required)`; `name` and `source` are text, the others
/// numbers.
const TYRE_KEYS: &[(&str, bool)] = &[
    ("name", true),
    ("source", true),
    ("fz0", true),
    ("unloaded_radius", true),
    ("crown_radius", true),
    ("width", false),
    ("aspect_ratio", false),
    ("rim_radius", false),
    ("vertical_stiffness", true),
    ("vertical_damping", false),
];

/// One coefficient set in the thesis notation with the tyre data a `.tir` file needs (SI: N, m,
/// N/m, N s/m; coefficients dimensionless).
#[derive(Debug, Clone, PartialEq)]
pub struct Sharp2004Tyre {
    /// The file it was read from.
    pub path: PathBuf,
    /// One line naming the tyre (the `.tir` header's COMMENT).
    pub name: String,
    /// Where the numbers come from (any number of lines; the `.tir` header's source block).
    pub source: String,
    /// Nominal load Fz0 (N), FNOMIN.
    pub fz0: f64,
    /// Unloaded radius (m), UNLOADED_RADIUS.
    pub unloaded_radius: f64,
    /// Crown radius Rc (m), CROWN_RADIUS: the thesis's R0 in Dt and Dr.
    pub crown_radius: f64,
    /// Section width (m), WIDTH.
    pub width: Option<f64>,
    /// Aspect ratio (-), ASPECT_RATIO.
    pub aspect_ratio: Option<f64>,
    /// Rim radius (m), RIM_RADIUS.
    pub rim_radius: Option<f64>,
    /// Vertical stiffness (N/m), VERTICAL_STIFFNESS.
    pub vertical_stiffness: f64,
    /// Vertical damping (N s/m), VERTICAL_DAMPING.
    pub vertical_damping: Option<f64>,
    /// The value of each entry of [`COEFFICIENTS`] (same order), `None` where an optional one
    /// is not given.
    values: Vec<Option<f64>>,
}

/// A coefficient with its thesis value and its PAC-MC value.
#[derive(Debug, Clone, Copy)]
pub struct Converted {
    /// The coefficient.
    pub coefficient: &'static Coefficient,
    /// The value in the thesis notation.
    pub raw: f64,
    /// The PAC-MC value (`None` for [`Rule::CommentOnly`]).
    pub value: Option<f64>,
}

impl Sharp2004Tyre {
    /// Reads and checks the coefficient file at `path` (a regular file of at most 16 MiB).
    pub fn read(path: &Path) -> Result<Self, Sharp2004Error> {
        let text =
            read_text(path, MAX_DESCRIPTION_BYTES).map_err(|cause| Sharp2004Error::Read {
                path: path.to_path_buf(),
                cause,
            })?;
        Self::parse(path, &text)
    }

    /// Parses and checks `text`, the contents of a file at `path` (used in messages).
    pub fn parse(path: &Path, text: &str) -> Result<Self, Sharp2004Error> {
        let doc = Doc { path, text };
        let root = DeTable::parse(text).map_err(|e| {
            doc.at(
                e.span().map_or(0, |s| s.start),
                format!(
                    "TOML syntax error: {}",
                    e.message().trim().replace('\n', "; ")
                ),
            )
        })?;
        let root = root.get_ref();
        for (key, _) in root.iter() {
            let name = key.get_ref().as_ref();
            if name != "tyre" && name != "coefficients" {
                return Err(doc.at(
                    key.span().start,
                    format!("`{name}`: unknown table; expected [tyre] and [coefficients]"),
                ));
            }
        }
        let (tyre, tyre_at) = doc.table(root, "tyre")?;
        let mut set = doc.tyre_table(tyre, tyre_at)?;
        let (coefficients, coefficients_at) = doc.table(root, "coefficients")?;
        set.values = doc.coefficients_table(coefficients, coefficients_at)?;
        Ok(set)
    }

    /// The value of the thesis coefficient `thesis` (`pKy1`), if the file gives it.
    pub fn coefficient(&self, thesis: &str) -> Option<f64> {
        COEFFICIENTS
            .iter()
            .position(|c| c.thesis == thesis)
            .and_then(|i| self.values[i])
    }

    /// CROWN_RADIUS / UNLOADED_RADIUS (-), the factor of [`Rule::CrownRatio`].
    pub fn crown_ratio(&self) -> f64 {
        self.crown_radius / self.unloaded_radius
    }

    /// Every coefficient the file gives, converted, in [`COEFFICIENTS`] order.
    pub fn converted(&self) -> Vec<Converted> {
        let ratio = self.crown_ratio();
        COEFFICIENTS
            .iter()
            .zip(&self.values)
            .filter_map(|(coefficient, value)| {
                value.map(|raw| Converted {
                    coefficient,
                    raw,
                    value: coefficient.rule.apply(raw, ratio),
                })
            })
            .collect()
    }

    /// The PAC-MC `.tir` file of this set: a header saying where the numbers come from and how
    /// they were converted, then `[MDI_HEADER]`, `[UNITS]`, `[MODEL]`, `[DIMENSION]`, `[VERTICAL]`,
    /// `[INCLINATION_ANGLE_RANGE]`, `[SCALING_COEFFICIENTS]` (all 1) and the longitudinal, lateral
    /// and aligning coefficients, each line with a comment giving the thesis name, its raw value
    /// and the rule applied. Values are written so that they read back to the same `f64`.
    pub fn tir_text(&self) -> String {
        let mut out = String::new();
        self.write_header(&mut out);
        self.write_model_sections(&mut out);
        let converted = self.converted();
        for (section, title, label) in [
            (Longitudinal, "LONGITUDINAL_COEFFICIENTS", "longitudinal"),
            (Lateral, "LATERAL_COEFFICIENTS", "lateral"),
            (Aligning, "ALIGNING_COEFFICIENTS", "aligning"),
        ] {
            banner(&mut out, label);
            let _ = writeln!(out, "[{title}]");
            for item in converted
                .iter()
                .filter(|c| c.coefficient.section == section)
            {
                self.write_coefficient(&mut out, item);
            }
        }
        out
    }

    /// The comment block before [MDI_HEADER].
    fn write_header(&self, out: &mut String) {
        let input = self
            .path
            .file_name()
            .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
        let rule = "$-----------------------------------------------------------------------------";
        let ratio = self.crown_ratio();
        let mut h = Vec::<String>::new();
        h.push(rule.to_string());
        h.push(format!("$ {}", self.name));
        h.push("$ motorcycle Magic Formula, PAC-MC keys, converted from the notation of".into());
        h.push("$ Sharp, Evangelou & Limebeer (2004) / Evangelou's thesis (2003)".into());
        h.push("$".into());
        h.push(format!(
            "$ GENERATED by `wobble tyre-convert {input}`: do not edit; change the"
        ));
        h.push("$ coefficient file and convert again.".into());
        h.push("$".into());
        h.push("$ SOURCE OF THE NUMBERS (the coefficient file's [tyre] source)".into());
        for line in self.source.trim().lines() {
            h.push(format!("$  {}", line.trim_end()).trim_end().to_string());
        }
        h.push("$".into());
        h.extend(CONVERSION_TEXT.lines().map(str::to_string));
        h.push(format!(
            "$     = {}/{} = {}  (after the sign change above).",
            number(self.crown_radius),
            number(self.unloaded_radius),
            number(ratio)
        ));
        h.extend(NAMES_TEXT.lines().map(str::to_string));
        h.push("$".into());
        h.push("$ NOT IN THE SOURCE".into());
        h.extend(NOT_IN_SOURCE_TEXT.lines().map(str::to_string));
        let absent: Vec<&str> = COEFFICIENTS
            .iter()
            .zip(&self.values)
            .filter(|(_, v)| v.is_none())
            .map(|(c, _)| c.key)
            .collect();
        if !absent.is_empty() {
            h.push(format!(
                "$    Not given by this set either (neutral 0): {}.",
                absent.join(", ")
            ));
        }
        h.push(rule.to_string());
        for line in h {
            let _ = writeln!(out, "{line}");
        }
    }

    /// [MDI_HEADER] … [SCALING_COEFFICIENTS].
    fn write_model_sections(&self, out: &mut String) {
        let _ = writeln!(out, "[MDI_HEADER]");
        let _ = writeln!(out, "FILE_TYPE                = 'tir'");
        let _ = writeln!(out, "FILE_VERSION             = 3.0");
        let _ = writeln!(out, "FILE_FORMAT              = 'ASCII'");
        let _ = writeln!(
            out,
            "! : TIRE_VERSION :      motorcycle MF (PAC-MC), from Sharp, Evangelou & Limebeer 2004 notation"
        );
        let _ = writeln!(out, "! : COMMENT :           {}", self.name);
        banner(out, "units");
        let _ = writeln!(out, "[UNITS]");
        for (key, unit) in [
            ("LENGTH", "meter"),
            ("FORCE", "newton"),
            ("ANGLE", "radians"),
            ("MASS", "kg"),
            ("TIME", "second"),
        ] {
            let _ = writeln!(out, "{key:<25}= '{unit}'");
        }
        banner(out, "model");
        let _ = writeln!(out, "[MODEL]");
        let _ = writeln!(out, "PROPERTY_FILE_FORMAT     = 'PAC_MC'");
        let _ = writeln!(out, "TYRESIDE                 = 'SYMMETRIC'");
        banner(out, "dimensions");
        let _ = writeln!(out, "[DIMENSION]");
        let dimensions = [
            (
                "UNLOADED_RADIUS",
                Some(self.unloaded_radius),
                "Free tyre radius",
            ),
            ("WIDTH", self.width, "Nominal section width"),
            ("ASPECT_RATIO", self.aspect_ratio, "Nominal aspect ratio"),
            ("RIM_RADIUS", self.rim_radius, "Nominal rim radius"),
            (
                "CROWN_RADIUS",
                Some(self.crown_radius),
                "Crown (section) radius; the thesis's R0 in Dt and Dr",
            ),
        ];
        for (key, value, comment) in dimensions {
            if let Some(value) = value {
                entry(out, key, &number(value), comment);
            }
        }
        banner(out, "parameter");
        let _ = writeln!(out, "[VERTICAL]");
        entry(out, "FNOMIN", &number(self.fz0), "Nominal wheel load Fz0");
        entry(
            out,
            "VERTICAL_STIFFNESS",
            &number(self.vertical_stiffness),
            "Tyre vertical stiffness",
        );
        if let Some(damping) = self.vertical_damping {
            entry(
                out,
                "VERTICAL_DAMPING",
                &number(damping),
                "Tyre vertical damping",
            );
        }
        banner(out, "inclination_slip_range");
        let _ = writeln!(out, "[INCLINATION_ANGLE_RANGE]");
        entry(
            out,
            "CAMMIN",
            "-1.0",
            "Minimum valid camber angle (wobble's convention)",
        );
        entry(
            out,
            "CAMMAX",
            "1.0",
            "Maximum valid camber angle (wobble's convention)",
        );
        banner(out, "scaling");
        let _ = writeln!(out, "[SCALING_COEFFICIENTS]");
        for key in SCALING_KEYS {
            entry(out, key, "1", "neutral");
        }
    }

    /// One coefficient line: the key, or a commented-out line for [`Rule::CommentOnly`].
    fn write_coefficient(&self, out: &mut String, item: &Converted) {
        let c = item.coefficient;
        match item.value {
            Some(value) => {
                let ratio = if matches!(c.rule, CrownRatio | NegateCrownRatio) {
                    format!(
                        " = {}/{}",
                        number(self.crown_radius),
                        number(self.unloaded_radius)
                    )
                } else {
                    String::new()
                };
                let comment = format!(
                    "{} (thesis {} = {}{}{ratio})",
                    c.meaning,
                    c.thesis,
                    number(item.raw),
                    c.rule.words()
                );
                entry(out, c.key, &number(value), &comment);
            }
            None => {
                if !self.has_comment_only_before(c) {
                    let _ = writeln!(
                        out,
                        "$ thesis qHz3/qHz4 shift the residual-torque slip alpha_r, not Sht: NOT \
                         PAC-MC QHZ3/QHZ4 (see header)"
                    );
                }
                let line = format!(
                    "{:<25}= {:<18} $thesis {}: {} (inactive)",
                    c.key,
                    number(item.raw),
                    c.thesis,
                    c.meaning
                );
                let _ = writeln!(out, "${line}");
            }
        }
    }

    /// Whether a [`Rule::CommentOnly`] coefficient before `c` is given (so the explanation line
    /// is written once).
    fn has_comment_only_before(&self, c: &Coefficient) -> bool {
        COEFFICIENTS
            .iter()
            .zip(&self.values)
            .take_while(|(other, _)| other.thesis != c.thesis)
            .any(|(other, v)| other.rule == CommentOnly && v.is_some())
    }
}

/// The scaling factors written (all 1), as in the other motorcycle files of `tyres/`.
const SCALING_KEYS: &[&str] = &[
    "LFZO", "LCX", "LMUX", "LEX", "LKX", "LHX", "LVX", "LGAX", "LCY", "LMUY", "LEY", "LKY", "LCC",
    "LKC", "LEC", "LHY", "LVY", "LGAY", "LTR", "LRES", "LGAZ", "LXAL", "LYKA", "LVYKA", "LS",
    "LSGKP", "LSGAL", "LGYR", "LMX", "LVMX", "LMY",
];

/// The conversion rules of the header, up to the line with this file's Rc/R0.
const CONVERSION_TEXT: &str = "\
$ CONVERSIONS (thesis notation -> ISO-W PAC-MC keys; docs/tyre-models-motorcycle.md,
$ sections 14 and 17)
$  The thesis writes forces and moments in SAE-like axes (y right, z down), with
$  lateral slip beta = -Vy/|Vx| (= tan(alpha) of ISO-W, same sign) and camber gamma
$  positive leaning right (as ISO-W). ISO-W has Fy(ISO) = -Fy(thesis) and
$  Mz(ISO) = -Mz(thesis). The sine and the B*x - E*(B*x - atan(B*x)) shape are odd
$  in B, so this is obtained by:
$   * PKY1 = -pKy1; PKY6 = -pKy6; PKY7 = -pKy7   (Kya and Kyg change sign)
$   * QDZ8..QDZ11 = -qDz8..-qDz11                (residual torque Mzr changes sign)
$   * QBZ10 = -qBz10  (Br = QBZ9 + QBZ10*By*Cy and By changes sign with PKY1)
$   everything else keeps its sign (trail, shape factors, friction, curvatures,
$   longitudinal and combined-slip coefficients; alpha and gamma keep their signs).
$  R0 in Dt = Fz*(R0/Fz0)*(...) and Dr = Fz*R0*(...) is the CROWN radius in the
$  thesis model and UNLOADED_RADIUS in PAC-MC, so
$   * QDZ1, QDZ2, QDZ8..QDZ11 are multiplied by CROWN_RADIUS/UNLOADED_RADIUS";

/// The name map and the qHz3/qHz4 note of the header.
const NAMES_TEXT: &str = "\
$  Names: Cx -> PCX1, Cxal -> RCX1, Cy -> PCY1, Cga -> PCY2, Ega -> PEY5,
$  Cyka -> RCY1, Ct -> QCZ1; every other thesis name is its key in upper case
$  (rBx1 -> RBX1, pDy1 -> PDY1, qBz9 -> QBZ9, ...). Each coefficient line's comment
$  gives the thesis name, its raw value and the rule applied; values are written
$  with enough digits to read back exactly (value = +-raw * (Rc/R0) in floating
$  point, in that order).
$  qHz3/qHz4: in the thesis model they shift the RESIDUAL-torque slip angle,
$  alpha_r = alpha + (qHz3 + qHz4*dfz)*gamma, whereas the PAC-MC keys QHZ3/QHZ4
$  shift the TRAIL slip angle. They are therefore NOT written as keys; their values
$  are in commented-out lines at the end of [ALIGNING_COEFFICIENTS].";

/// What the file has that the source does not give.
const NOT_IN_SOURCE_TEXT: &str = "\
$  * Relaxation: the source has no relaxation coefficients, so no PTY* or PTX* keys
$    are written (no side-slip or longitudinal lag with this file).
$  * No overturning moment (QSX*: the thesis model gets Mx from the contact point
$    moving around the crown, CROWN_RADIUS), no rolling resistance (QSY*), no Fx
$    arm (SSZ*). PDX3, PHX*, PVX*, PHY*, QBZ4, QDZ6, QDZ7, QEZ4, QHZ*, RBX3, RBY4,
$    REX*, REY*, RHX1, RHY*, RVY*: not in the thesis model, left out (neutral 0).
$  * CAMMIN/CAMMAX = -/+1.0 rad: wobble's convention for motorcycle tyres. No
$    slip, load or kappa ranges. Scaling factors: all 1 (neutral).";

/// A `$---name` banner line before a section, as the other files of `tyres/` have.
fn banner(out: &mut String, name: &str) {
    let _ = writeln!(out, "${name:->69}");
}

/// A `KEY = value $comment` line in the layout of the other files of `tyres/`.
fn entry(out: &mut String, key: &str, value: &str, comment: &str) {
    let _ = writeln!(out, "{key:<25}= {value:<18} ${comment}");
}

/// `x` as the shortest decimal that reads back to the same `f64`: plain between 1e-3 and 1e7
/// (`13.476`, `130000`, `-0.001154`), in exponent form outside (`-1.61e-8`), `0` for zero.
pub fn number(x: f64) -> String {
    if x == 0.0 {
        "0".to_string()
    } else if (1e-3..1e7).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The file being parsed, for messages.
struct Doc<'a> {
    path: &'a Path,
    text: &'a str,
}

impl Doc<'_> {
    /// An error at byte `offset` of the text.
    fn at(&self, offset: usize, message: impl Into<String>) -> Sharp2004Error {
        Sharp2004Error::At {
            path: self.path.to_path_buf(),
            line: line_of(self.text.as_bytes(), offset),
            message: message.into(),
        }
    }

    /// The table `name` of the root and the offset of its header.
    fn table<'t, 'a>(
        &self,
        root: &'t DeTable<'a>,
        name: &str,
    ) -> Result<(&'t DeTable<'a>, usize), Sharp2004Error> {
        let Some((key, value)) = root.get_key_value(name) else {
            let what = if name == "tyre" {
                "name, source, fz0, unloaded_radius, crown_radius, vertical_stiffness, …"
            } else {
                "the thesis coefficients rBx1, rBx2, Cxal, Cx, pDx1, …"
            };
            return Err(self.at(
                self.text.len(),
                format!("no [{name}] table; expected [{name}] with {what}"),
            ));
        };
        match value.get_ref() {
            DeValue::Table(table) => Ok((table, key.span().start)),
            other => Err(self.at(
                key.span().start,
                format!(
                    "`{name}` is {}, expected a table [{name}]",
                    a(other.type_str())
                ),
            )),
        }
    }

    /// The `[tyre]` table (header at byte `at`), coefficients still empty.
    fn tyre_table(&self, table: &DeTable<'_>, at: usize) -> Result<Sharp2004Tyre, Sharp2004Error> {
        let known: Vec<&str> = TYRE_KEYS.iter().map(|k| k.0).collect();
        for (key, _) in table.iter() {
            let name = key.get_ref().as_ref();
            if !known.contains(&name) {
                return Err(self.at(
                    key.span().start,
                    format!(
                        "[tyre] `{name}`: unknown key; the keys are: {}",
                        known.join(", ")
                    ),
                ));
            }
        }
        let missing: Vec<&str> = TYRE_KEYS
            .iter()
            .filter(|(key, required)| *required && table.get(*key).is_none())
            .map(|k| k.0)
            .collect();
        if !missing.is_empty() {
            return Err(self.at(
                at,
                format!(
                    "[tyre] is missing {}; it needs {}",
                    missing.join(", "),
                    TYRE_KEYS
                        .iter()
                        .filter(|k| k.1)
                        .map(|k| k.0)
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ));
        }
        let name = self.text_value(table, "name")?;
        if name.trim().is_empty() || name.chars().any(char::is_control) {
            return Err(self.at(
                self.value_span(table, "name").start,
                "[tyre] name: one line of text expected (it becomes the .tir COMMENT)",
            ));
        }
        let source = self.text_value(table, "source")?;
        if source.trim().is_empty() {
            return Err(self.at(
                self.value_span(table, "source").start,
                "[tyre] source is empty; say where the numbers come from (it heads the .tir file)",
            ));
        }
        let number = |key: &str| self.number_value(table, "tyre", key);
        let set = Sharp2004Tyre {
            path: self.path.to_path_buf(),
            name,
            source,
            fz0: number("fz0")?.unwrap_or(f64::NAN),
            unloaded_radius: number("unloaded_radius")?.unwrap_or(f64::NAN),
            crown_radius: number("crown_radius")?.unwrap_or(f64::NAN),
            width: number("width")?,
            aspect_ratio: number("aspect_ratio")?,
            rim_radius: number("rim_radius")?,
            vertical_stiffness: number("vertical_stiffness")?.unwrap_or(f64::NAN),
            vertical_damping: number("vertical_damping")?,
            values: Vec::new(),
        };
        self.check_tyre(table, &set)?;
        Ok(set)
    }

    /// Signs and sizes of the `[tyre]` numbers.
    fn check_tyre(&self, table: &DeTable<'_>, set: &Sharp2004Tyre) -> Result<(), Sharp2004Error> {
        let positive = [
            ("fz0", Some(set.fz0), "N"),
            ("unloaded_radius", Some(set.unloaded_radius), "m"),
            ("crown_radius", Some(set.crown_radius), "m"),
            ("width", set.width, "m"),
            ("aspect_ratio", set.aspect_ratio, ""),
            ("rim_radius", set.rim_radius, "m"),
            ("vertical_stiffness", Some(set.vertical_stiffness), "N/m"),
        ];
        for (key, value, unit) in positive {
            if let Some(value) = value.filter(|v| *v <= 0.0) {
                return Err(self.at(
                    self.value_span(table, key).start,
                    format!("[tyre] {key} = {} {unit}: must be positive", number(value)),
                ));
            }
        }
        for (key, value) in [
            ("crown_radius", Some(set.crown_radius)),
            ("rim_radius", set.rim_radius),
        ] {
            if let Some(value) = value.filter(|v| *v >= set.unloaded_radius) {
                return Err(self.at(
                    self.value_span(table, key).start,
                    format!(
                        "[tyre] {key} = {} m: must be smaller than unloaded_radius = {} m",
                        number(value),
                        number(set.unloaded_radius)
                    ),
                ));
            }
        }
        if let Some(damping) = set.vertical_damping.filter(|d| *d < 0.0) {
            return Err(self.at(
                self.value_span(table, "vertical_damping").start,
                format!(
                    "[tyre] vertical_damping = {} N s/m: must not be negative",
                    number(damping)
                ),
            ));
        }
        Ok(())
    }

    /// The `[coefficients]` table (header at byte `at`): one value per entry of
    /// [`COEFFICIENTS`]; unknown names and missing required ones are errors.
    fn coefficients_table(
        &self,
        table: &DeTable<'_>,
        at: usize,
    ) -> Result<Vec<Option<f64>>, Sharp2004Error> {
        for (key, _) in table.iter() {
            let name = key.get_ref().as_ref();
            if !COEFFICIENTS.iter().any(|c| c.thesis == name) {
                return Err(self.at(key.span().start, unknown_coefficient(name)));
            }
        }
        let missing: Vec<&str> = COEFFICIENTS
            .iter()
            .filter(|c| c.required && table.get(c.thesis).is_none())
            .map(|c| c.thesis)
            .collect();
        if !missing.is_empty() {
            return Err(self.at(
                at,
                format!(
                    "[coefficients] is missing {} (required; optional are only {})",
                    missing.join(", "),
                    optional_names()
                ),
            ));
        }
        COEFFICIENTS
            .iter()
            .map(|c| self.number_value(table, "coefficients", c.thesis))
            .collect()
    }

    /// The text at `key` of `table` (which has it).
    fn text_value(&self, table: &DeTable<'_>, key: &str) -> Result<String, Sharp2004Error> {
        let Some(value) = table.get(key) else {
            return Ok(String::new());
        };
        match value.get_ref() {
            DeValue::String(s) => Ok(s.to_string()),
            other => Err(self.at(
                value.span().start,
                format!(
                    "[tyre] {key}: expected a quoted string, found {}",
                    a(other.type_str())
                ),
            )),
        }
    }

    /// The finite number at `key` of `table` (named `table_name` in messages), `None` if absent.
    fn number_value(
        &self,
        table: &DeTable<'_>,
        table_name: &str,
        key: &str,
    ) -> Result<Option<f64>, Sharp2004Error> {
        let Some(value) = table.get(key) else {
            return Ok(None);
        };
        finite_number(value).map(Some).map_err(|problem| {
            self.at(
                value.span().start,
                format!("[{table_name}] {key} {problem}"),
            )
        })
    }

    /// The span of the value at `key` (the start of the file if absent).
    fn value_span(&self, table: &DeTable<'_>, key: &str) -> Range<usize> {
        table.get(key).map_or(0..0, Spanned::span)
    }
}

/// The finite number a TOML value holds (a decimal integer or a float), or what is wrong with
/// it, phrased to follow the key (`= "abc": expected a number, found a string`).
fn finite_number(value: &Spanned<DeValue<'_>>) -> Result<f64, String> {
    let text = match value.get_ref() {
        DeValue::Float(f) => f.as_str().to_string(),
        DeValue::Integer(i) if i.radix() == 10 => i.as_str().to_string(),
        DeValue::Integer(i) => {
            return Err(format!(
                "= {}: expected a decimal number, found a base-{} integer",
                i.as_str(),
                i.radix()
            ))
        }
        DeValue::String(s) => return Err(format!("= \"{s}\": expected a number, found a string")),
        other => return Err(format!("expected a number, found {}", a(other.type_str()))),
    };
    let text = text.replace('_', "");
    let bare = text.trim_start_matches(['+', '-']);
    if bare == "inf" || bare == "nan" {
        return Err(format!("= {text}: not finite; expected a finite number"));
    }
    match text.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        Ok(_) => Err(format!(
            "= {text}: not finite (too large for a double); expected a finite number"
        )),
        Err(_) => Err(format!("= {text}: not a number")),
    }
}

/// The message for an unknown coefficient name: a case-insensitive match as a suggestion, and
/// every name there is.
fn unknown_coefficient(name: &str) -> String {
    let suggestion = COEFFICIENTS
        .iter()
        .find(|c| c.thesis.eq_ignore_ascii_case(name))
        .map_or(String::new(), |c| {
            format!(" (did you mean `{}`? names are case-sensitive)", c.thesis)
        });
    let names: Vec<&str> = COEFFICIENTS.iter().map(|c| c.thesis).collect();
    format!(
        "[coefficients] `{name}`: unknown coefficient{suggestion}; the thesis names are: {}",
        names.join(", ")
    )
}

/// The optional coefficient names, comma-separated.
fn optional_names() -> String {
    COEFFICIENTS
        .iter()
        .filter(|c| !c.required)
        .map(|c| c.thesis)
        .collect::<Vec<_>>()
        .join(", ")
}

/// `a integer` → `an integer`: the TOML type name with its article.
fn a(kind: &str) -> String {
    if kind.starts_with(['a', 'e', 'i', 'o', 'u']) {
        format!("an {kind}")
    } else {
        format!("a {kind}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_exactly() {
        let sheet = [
            "13.476000000000001",
            "-1.6100000000000002E-8",
            "-1.1540000000000001E-3",
        ];
        let mut values: Vec<f64> = sheet.iter().map(|t| t.parse().unwrap()).collect();
        values.extend([0.19796 * (0.06 / 0.282), 130000.0, 1100.0, 1e7, 0.0]);
        for x in values {
            let text = number(x);
            assert_eq!(
                text.parse::<f64>().unwrap().to_bits(),
                x.to_bits(),
                "{text}"
            );
        }
        assert_eq!(number(1100.0), "1100");
        assert_eq!(number(-1.61e-8), "-1.61e-8");
    }

    #[test]
    fn every_name_and_key_is_unique() {
        for (i, a) in COEFFICIENTS.iter().enumerate() {
            for b in &COEFFICIENTS[i + 1..] {
                assert_ne!(a.thesis, b.thesis);
                assert_ne!(a.key, b.key);
            }
        }
    }

    #[test]
    fn rules_apply_sign_then_ratio() {
        assert_eq!(Rule::NegateCrownRatio.apply(0.5, 0.2), Some(-0.1));
        assert_eq!(Rule::CommentOnly.apply(0.5, 0.2), None);
    }
}
