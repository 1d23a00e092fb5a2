//! Figures from results tables: line figures with confidence bands, and
//! per-state heat maps, each written as PNG and SVG.
//!
//! Drawing is deterministic: the same table and settings give byte-identical
//! files. Text is set in DejaVu Sans, embedded in the crate (no system fonts
//! are looked up) and registered with plotters under [`FONT_FAMILY`]; SVG
//! files name that family and leave the font to the viewer.
//!
//! ```
//! use rec_lambda_report::plot::{LineFigure, FIGURE_HEIGHT, PANEL_WIDTH};
//! use rec_lambda_report::results::ResultsTable;
//!
//! let curves = ResultsTable::parse(
//!     "curves.csv",
//!     "policy,alpha,end,mean,sem\n\
//!      mbe,0.1,100,0.1,0.02\nmbe,0.1,200,0.2,0.02\n\
//!      mbe,1,100,0.3,0.02\nmbe,1,200,0.35,0.02\n",
//! )?;
//! let figure = LineFigure::new("end", "mean")
//!     .series("policy")
//!     .panels("alpha")
//!     .title("Learning curves")
//!     .x_label("step")
//!     .y_label("reward per step");
//! let files = figure.draw(&curves, &std::env::temp_dir().join("rec-lambda-plot-doc"))?;
//! assert!(files[0].extension().unwrap() == "png" && files[1].extension().unwrap() == "svg");
//! assert_eq!(figure.size(2)?, (2 * PANEL_WIDTH, FIGURE_HEIGHT));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::results::ResultsError;

// The public types are re-exported below; the modules split the work by concern.
mod data; // the table's rows into panels, lines and bands
mod figure; // what a line figure shows: LineFigure, Band, Runs
mod heatmap; // per-state heat maps
mod legend; // the legend of a line figure
mod lines; // drawing a line figure

pub use figure::{Band, LineFigure, Runs};
pub use heatmap::{HeatMapLabels, heatmap};

/// Width in pixels of one panel of a [`LineFigure`]'s PNG; a figure with `n`
/// panels is `n × PANEL_WIDTH` wide.
pub const PANEL_WIDTH: u32 = 800;

/// Height in pixels of a [`LineFigure`]'s PNG, whatever its number of panels.
pub const FIGURE_HEIGHT: u32 = 600;

/// Size in pixels (width, height) of a [`heatmap()`]'s PNG.
pub const HEATMAP_SIZE: (u32, u32) = (760, 600);

/// The font family name under which the embedded DejaVu Sans is registered
/// with plotters, and which SVG files name.
pub const FONT_FAMILY: &str = "sans-serif";

static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Registers the embedded font with plotters, once per process.
fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let registered = plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, DEJAVU_SANS).is_ok();
        assert!(registered, "the embedded DejaVu Sans is a valid TrueType font");
    });
}

/// Line colours, one per series in order (Tableau 10); the band is the same
/// colour, mostly transparent.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Opacity of a confidence band.
const BAND_OPACITY: f64 = 0.2;
/// A problem drawing a figure.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// A column is missing or a cell is not a number.
    #[error(transparent)]
    Results(#[from] ResultsError),
    /// No rows are left to draw after the filters.
    #[error("{path}: no rows to plot{}", describe_filters(.filters))]
    NoRows {
        /// The results file.
        path: PathBuf,
        /// The filters applied, as (column, value).
        filters: Vec<(String, String)>,
    },
    /// Several rows of one line share an x value: a column that varies
    /// among them needs a filter, or should be the series or the panels.
    #[error(
        "{path}: {count} rows of one line share {x} = {value}; they differ in {}: add a filter, or make one of them the series or the panels",
        .varying.join(", ")
    )]
    Ambiguous {
        /// The results file.
        path: PathBuf,
        /// The x column.
        x: String,
        /// The shared x value.
        value: String,
        /// How many rows share it.
        count: usize,
        /// The settings columns whose values differ among those rows.
        varying: Vec<String>,
    },
    /// A heat map's values do not fill its grid.
    #[error("heat map: {len} values do not fill a {rows} x {cols} grid")]
    Shape {
        /// The number of values.
        len: usize,
        /// Rows asked for.
        rows: usize,
        /// Columns asked for.
        cols: usize,
    },
    /// The output directory could not be created.
    #[error("cannot create {path}")]
    Io {
        /// The directory.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// plotters failed to draw or write a file.
    #[error("cannot draw {path}: {message}")]
    Draw {
        /// The file being written.
        path: PathBuf,
        /// plotters' message.
        message: String,
    },
}

fn describe_filters(filters: &[(String, String)]) -> String {
    if filters.is_empty() {
        String::new()
    } else {
        let list: Vec<String> = filters.iter().map(|(c, v)| format!("{c} = {v}")).collect();
        format!(" with {}", list.join(", "))
    }
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// The output file `<stem>.<extension>`.
fn with_suffix(stem: &Path, extension: &str) -> PathBuf {
    let mut name = OsString::from(stem.as_os_str());
    name.push(".");
    name.push(extension);
    name.into()
}

/// Something drawn the same way on any backend.
trait Render {
    fn render<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

/// Draws `figure` into `<stem>.png` and `<stem>.svg`, both `size` pixels.
fn write_both(stem: &Path, size: (u32, u32), figure: &impl Render) -> Result<Vec<PathBuf>, PlotError> {
    register_font();
    if let Some(dir) = stem.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| PlotError::Io { path: dir.into(), source })?;
    }
    let (png, svg) = (with_suffix(stem, "png"), with_suffix(stem, "svg"));
    let failed = |path: &Path, message: String| PlotError::Draw { path: path.into(), message };
    {
        let root = BitMapBackend::new(&png, size).into_drawing_area();
        figure.render(&root).and_then(|()| root.present()).map_err(|e| failed(&png, e.to_string()))?;
    }
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        figure.render(&root).and_then(|()| root.present()).map_err(|e| failed(&svg, e.to_string()))?;
    }
    Ok(vec![png, svg])
}

/// A tick label on an axis spanning `range`: `v` rounded to 10 significant
/// digits, shortest form, so `1000` rather than `1000.0` and `0.3` rather
/// than `0.30000000000000004`; values within a billionth of the span from
/// zero are `0`.
fn tidy(v: f64, range: &std::ops::Range<f64>) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.abs() <= 1e-9 * (range.end - range.start).abs() || v == 0.0 {
        return "0".into();
    }
    if v.is_infinite() {
        return v.to_string();
    }
    let scale = 10f64.powi(9 - v.abs().log10().floor() as i32);
    format!("{}", (v * scale).round() / scale)
}

/// The range of the finite values, widened by `pad` of its width on each
/// side (by a unit or a tenth of the value for a single value).
fn padded(values: impl Iterator<Item = f64>, pad: f64) -> std::ops::Range<f64> {
    let (low, high) =
        values.filter(|v| v.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
    if low > high {
        return 0.0..1.0;
    }
    if low == high {
        let half = if low == 0.0 { 0.5 } else { low.abs() * 0.1 };
        return low - half..high + half;
    }
    let width = high - low;
    low - pad * width..high + pad * width
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tidy_tick_labels() {
        let range = -1.0..5000.0;
        assert_eq!(tidy(1000.0, &range), "1000");
        assert_eq!(tidy(0.1 + 0.2, &range), "0.3");
        assert_eq!(tidy(-0.0, &range), "0");
        assert_eq!(tidy(-2.5, &range), "-2.5");
        assert_eq!(tidy(-2.7e-17, &(-0.5..0.5)), "0");
    }
}
