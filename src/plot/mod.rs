//! Figures: every plot wobble writes, as PNG and SVG, with an embedded font.
//!
//! A figure is described as plain data ([`Figure`]: title, axes with units, [`Series`],
//! shaded x-ranges, legend) and written by [`render`]; one module per figure kind builds the
//! description from result structs (tyre curves in [`tyre`]; eigenvalue sweeps, root loci and
//! mode shapes in [`modes`]; several variants of one vehicle overlaid in [`variants`];
//! cornering curves in [`cornering`]; the model against measurements in [`compare`]; the
//! error ledger of a forward selection in [`ledger`]). Inside:
//!
//! - `figure`: the description types;
//! - `axis`: round tick steps and padded limits;
//! - `geometry`: NaN gaps, clipping, dashes;
//! - `layout`: frame, label and legend positions from measured text;
//! - `legend`: legend entries and placement;
//! - `palette`: Okabe–Ito and viridis colours;
//! - `font`: the embedded DejaVu Sans;
//! - `draw`: drawing on any plotters backend; `render`: the PNG and SVG files.

mod axis;
pub mod compare;
pub mod cornering;
mod draw;
mod figure;
mod font;
mod geometry;
mod layout;
pub mod ledger;
mod legend;
mod loads;
pub mod modes;
mod palette;
mod render;
pub mod simulation;
pub mod sweep;
pub mod tyre;
pub mod variants;

use std::path::PathBuf;

pub use compare::{
    comparison_panels, overlay_panels, write_comparison, write_overlay, ModelVariant,
};
pub use cornering::{cornering_figures, CorneringCurve, CorneringPoint};
pub use figure::{
    Align, Axis, ColorBar, ColorScheme, Figure, Legend, LegendPos, Line, Marker, Note, Rgb, Series,
    Shade, ShadeAxis, Style,
};
pub use ledger::{ledger_panels, write_ledger, LedgerStep};
pub use loads::{write_load_bars, write_load_histories};
pub use modes::{
    sweep_figures, write_sweep_figures, ModeCurve, ModePoint, ModeShape, ShapeComponent,
};
pub use render::{render, render_stack};
pub use simulation::{write_accel_figure, write_simulation_figures};
pub use sweep::{write_tracked_sweep, write_turn_comparison};
pub use tyre::{tyre_figures, TyreInfo};
pub use variants::{mode_real_parts, variant_panels, write_variants};

/// Why a figure could not be made or written. Every variant names the file (or directory)
/// concerned, except [`PlotError::NoModes`], which is raised before any file is named.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// No series has a single finite point.
    #[error("{}: nothing to plot: no series has a finite point", path.display())]
    Empty {
        /// The figure's PNG path.
        path: PathBuf,
    },
    /// The figure description is unusable (bad fixed limits, size, sweep settings …).
    #[error("{}: {what}", path.display())]
    Invalid {
        /// The figure's PNG path.
        path: PathBuf,
        /// What is wrong and what was expected.
        what: String,
    },
    /// The output directory could not be created.
    #[error("{}: cannot create the output directory", path.display())]
    CreateDir {
        /// The directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The plotting backend failed (usually writing the file).
    #[error("{}: cannot draw or write the figure: {message}", path.display())]
    Draw {
        /// The file being written.
        path: PathBuf,
        /// The backend's message.
        message: String,
    },
    /// An eigenvalue sweep has no mode curve with a finite point: nothing to plot.
    #[error(
        "{vehicle}: nothing to plot: no mode curve has a point with a finite speed and eigenvalue"
    )]
    NoModes {
        /// The vehicle named in the figure titles.
        vehicle: String,
    },
    /// The embedded font could not be loaded (a build problem, not a user one).
    #[error("{}: the embedded DejaVu Sans font could not be loaded", path.display())]
    Font {
        /// The figure's PNG path.
        path: PathBuf,
    },
}
