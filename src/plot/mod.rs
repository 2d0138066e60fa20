//! Figures: every plot wobble writes, as PNG and SVG, with an embedded font.
//!
//! A figure is described as plain data ([`Figure`]: title, axes with units, [`Series`],
//! shaded x-ranges, legend) and written by [`render`]; one module per figure kind builds the
//! description from result structs (tyre curves in [`tyre`]; eigenvalue sweeps, root loci and
//! cornering curves to come). Inside:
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
mod draw;
mod figure;
mod font;
mod geometry;
mod layout;
mod legend;
mod palette;
mod render;
pub mod tyre;

use std::path::PathBuf;

pub use figure::{
    Align, Axis, ColorBar, ColorScheme, Figure, Legend, LegendPos, Line, Marker, Note, Rgb, Series,
    Shade, ShadeAxis, Style,
};
pub use render::render;
pub use tyre::{tyre_figures, TyreInfo};

/// Why a figure could not be written. Every variant names the file (or directory) concerned.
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
    /// The embedded font could not be loaded (a build problem, not a user one).
    #[error("{}: the embedded DejaVu Sans font could not be loaded", path.display())]
    Font {
        /// The figure's PNG path.
        path: PathBuf,
    },
}
