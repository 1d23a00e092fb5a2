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

// The public items are re-exported here; each file is one side of the work,
// and none imports another both ways: a figure's description (`figure`), its
// data from the table (`data`), drawing it (`lines`, `legend`), and what they
// share (`error`, `output`, `axes`, `palette`).
mod axes; // axis ranges and tick labels
mod data; // the table's rows into panels, lines and bands
mod error; // PlotError
mod figure; // what a line figure shows: LineFigure, Band, Runs
mod heatmap; // per-state heat maps
mod legend; // the legend of a line figure
mod lines; // drawing a line figure
mod output; // the embedded font; a drawing written as PNG and SVG
mod palette; // the series' colours

pub use error::PlotError;
pub use figure::{Band, FIGURE_HEIGHT, LineFigure, PANEL_WIDTH, Runs};
pub use heatmap::{HEATMAP_SIZE, HeatMapLabels, heatmap};
pub use output::FONT_FAMILY;
pub(crate) use output::register_font;
