//! What can go wrong writing the meta reproduction's report.

use std::path::PathBuf;

use rec_lambda_sweep::driver::DriverError;

use crate::plot::PlotError;
use crate::results::ResultsError;

/// What can go wrong writing the report.
#[derive(Debug, thiserror::Error)]
pub enum MetaError {
    /// A results file is missing, unreadable, or lacks a column or number.
    #[error(transparent)]
    Results(#[from] ResultsError),
    /// An experiment's `timing.json` is missing or damaged.
    #[error(transparent)]
    Timing(#[from] DriverError),
    /// A figure cannot be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// A results file lacks the rows a goal needs.
    #[error("{path}: no rows with {what}; was the reproduction interrupted? Run it again to finish it")]
    NoRows {
        /// The results file.
        path: PathBuf,
        /// The rows looked for.
        what: String,
    },
    /// A file cannot be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}
