//! A tyre read from a property file, ready to evaluate: the one type the rest of wobble uses.

use std::path::{Path, PathBuf};

use super::params::{TyreProperties, TyreSide};
use super::slip::{EvalOptions, RollingRelaxation, SlipInput, TyreOutput};
use super::tir::TirError;

/// The side of a vehicle a tyre is mounted on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MountedSide {
    /// Left-hand side (+y of the vehicle).
    Left,
    /// Right-hand side.
    Right,
}

/// A Magic Formula tyre: its property file's parameters and the equations of its family.
#[derive(Debug, Clone)]
pub struct Tyre {
    /// The file it was read from.
    pub path: PathBuf,
    /// Parameters, family, side.
    pub props: TyreProperties,
}

impl Tyre {
    /// Reads and checks the property file at `path`.
    pub fn read(path: &Path) -> Result<Self, TirError> {
        Ok(Tyre {
            path: path.to_path_buf(),
            props: TyreProperties::read(path)?,
        })
    }

    /// The file name without directory and extension, for titles and output names.
    pub fn name(&self) -> String {
        self.path
            .file_stem()
            .map_or_else(|| "tyre".to_string(), |s| s.to_string_lossy().into_owned())
    }

    /// Forces and moments at `input` (ISO-W, SI), with the equations as the file writes them
    /// (as MFeval does, whatever the file's `TYRESIDE`).
    pub fn evaluate(&self, input: &SlipInput, opts: &EvalOptions) -> TyreOutput {
        super::mf::evaluate(&self.props, input, opts)
    }

    /// Forces and moments of the tyre mounted on `side` of a vehicle: a file measured for the
    /// other side (`TYRESIDE` LEFT mounted right, or RIGHT mounted left) is mirrored about the
    /// wheel plane — evaluated at (−α, −γ, −φt) with Fy, Mx, Mz and Mzr negated. Symmetric
    /// files and files for `side` evaluate as written. A file without `TYRESIDE` counts as LEFT.
    pub fn evaluate_mounted(
        &self,
        side: MountedSide,
        input: &SlipInput,
        opts: &EvalOptions,
    ) -> TyreOutput {
        let Some(image) = self.mirrored_input(side, input) else {
            return self.evaluate(input, opts);
        };
        let mut out = self.evaluate(&image, opts);
        for x in [
            &mut out.fy,
            &mut out.mx,
            &mut out.mz,
            &mut out.mzr,
            &mut out.alpha,
            &mut out.gamma,
        ] {
            *x = -*x;
        }
        out
    }

    /// The effective rolling radius and relaxation lengths of [`Tyre::evaluate_mounted`] at the
    /// same arguments, without the forces and moments
    /// ([`rolling_and_relaxation`](super::mf::rolling_and_relaxation)); none of them changes sign
    /// in the mirror image.
    pub fn rolling_and_relaxation_mounted(
        &self,
        side: MountedSide,
        input: &SlipInput,
        opts: &EvalOptions,
    ) -> RollingRelaxation {
        let image = self.mirrored_input(side, input);
        super::mf::rolling_and_relaxation(&self.props, image.as_ref().unwrap_or(input), opts)
    }

    /// The input at (−α, −γ, −φt) if the file is for the other side than `side`, else `None`.
    fn mirrored_input(&self, side: MountedSide, input: &SlipInput) -> Option<SlipInput> {
        let mirrored = matches!(
            (self.props.side, side),
            (TyreSide::Left, MountedSide::Right) | (TyreSide::Right, MountedSide::Left)
        );
        mirrored.then(|| SlipInput {
            alpha: -input.alpha,
            gamma: -input.gamma,
            phit: -input.phit,
            ..*input
        })
    }
}
