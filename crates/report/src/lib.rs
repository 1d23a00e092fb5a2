//! Reading a results directory back, and drawing figures from it.
//!
//! [`results`] loads `summary.csv` and `curves.csv` (as written by
//! [`output`](rec_lambda_sweep::output)) into a [`ResultsTable`](results::ResultsTable)
//! with typed, by-name access; [`plot`] draws line figures with confidence
//! bands ([`LineFigure`](plot::LineFigure)) and per-state heat maps
//! ([`heatmap`](plot::heatmap)) as PNG and SVG, byte-identical for the same
//! input; [`labels`] says what a column means, for axis labels.
//!
//! ```
//! use rec_lambda_report::plot::{Band, LineFigure};
//! use rec_lambda_report::results::ResultsTable;
//!
//! let summary = ResultsTable::parse(
//!     "summary.csv",
//!     "policy,lambda,runs,mean,sem,ci95_low,ci95_high\n\
//!      softmax,0,5,0.1,0.01,0.08,0.12\n\
//!      softmax,1,5,0.3,0.02,0.26,0.34\n",
//! )?;
//! let figure = LineFigure::new("lambda", "mean").series("policy").band(Band::ci95());
//! let stem = std::env::temp_dir().join("rec-lambda-report-doc");
//! let files = figure.draw(&summary, &stem)?;
//! assert_eq!(files.len(), 2);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![forbid(unsafe_code)]

pub mod claims;
pub mod labels;
pub mod manifest;
pub mod meta;
pub mod paper;
pub mod plot;
pub mod results;
pub mod sensitivity;
