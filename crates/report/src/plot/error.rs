//! What can go wrong drawing a figure: [`PlotError`].

use std::path::PathBuf;

use crate::results::ResultsError;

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
