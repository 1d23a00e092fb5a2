//! A line figure's data: the table's rows filtered, grouped into panels and
//! lines, with their bands.

use rec_lambda_sweep::schema::{self, BIN, CI95_HIGH, CI95_LOW, MEAN, RUNS, sem_column};

use super::axes::padded;
use super::error::PlotError;
use super::figure::{Band, LineFigure, Runs};
use crate::results::ResultsTable;

/// The band `band` resolves to for plotting `y` from `table`:
/// [`Band::Auto`] chooses by the table's columns.
fn resolve(band: &Band, table: &ResultsTable, y: &str) -> Band {
    if *band != Band::Auto {
        return band.clone();
    }
    if y == MEAN && table.has_column(CI95_LOW) && table.has_column(CI95_HIGH) {
        return Band::ci95();
    }
    let sem = sem_column(y);
    if !table.has_column(&sem) {
        return Band::None;
    }
    let runs = if table.has_column(RUNS) { Runs::Column(RUNS.into()) } else { Runs::Large };
    Band::Sem { sem, runs }
}

impl Prepared {
    /// Reads, filters and groups the rows of `table` into `figure`'s panels
    /// and lines.
    pub(super) fn of(figure: &LineFigure, table: &ResultsTable) -> Result<Prepared, PlotError> {
        let mut rows = table.clone();
        for (column, value) in &figure.filters {
            rows = rows.filter(column, value)?;
        }
        // Check every named column before looking for rows, so that a wrong
        // name is reported as such even when the filters leave nothing.
        let band = resolve(&figure.band, &rows, &figure.y);
        for column in
            [Some(&figure.x), Some(&figure.y), figure.series.as_ref(), figure.panels.as_ref()].into_iter().flatten()
        {
            rows.column_index(column)?;
        }
        match &band {
            Band::Columns { low, high } => {
                rows.column_index(low)?;
                rows.column_index(high)?;
            }
            Band::Sem { sem, runs } => {
                rows.column_index(sem)?;
                if let Runs::Column(runs) = runs {
                    rows.column_index(runs)?;
                }
            }
            Band::Auto | Band::None => {}
        }
        if rows.is_empty() {
            return Err(PlotError::NoRows { path: table.path().into(), filters: figure.filters.clone() });
        }
        let panel_values = match &figure.panels {
            Some(column) => rows.distinct(column)?.into_iter().map(Some).collect(),
            None => vec![None],
        };
        let series_values = match &figure.series {
            Some(column) => rows.distinct(column)?.into_iter().map(Some).collect(),
            None => vec![None],
        };
        let mut panels = Vec::new();
        for panel in &panel_values {
            let in_panel = match (&figure.panels, panel) {
                (Some(column), Some(value)) => rows.filter(column, value)?,
                _ => rows.clone(),
            };
            let mut lines = Vec::new();
            for series in &series_values {
                let in_line = match (&figure.series, series) {
                    (Some(column), Some(value)) => in_panel.filter(column, value)?,
                    _ => in_panel.clone(),
                };
                lines.push(line(figure, &in_line, &band)?);
            }
            let title = match (&figure.panels, panel) {
                (Some(column), Some(value)) => label(column, value),
                _ => String::new(),
            };
            panels.push(Panel { title, lines });
        }
        // Numeric values name themselves (`ε = 0.01`); text values (`egreedy`)
        // get a heading (`policy:`).
        let (legend, legend_title) = match &figure.series {
            Some(column) => {
                let name = figure.series_label.as_deref().unwrap_or_else(|| symbol(column));
                let values = series_values.iter().flatten();
                let heading = values.clone().any(|value| !is_number(value)).then(|| name.to_string());
                (values.map(|value| named(name, value)).collect(), heading)
            }
            None => (Vec::new(), None),
        };
        Ok(Prepared { panels, legend, legend_title })
    }
}

/// The points of one line of `figure` from `rows`, sorted by x.
fn line(figure: &LineFigure, rows: &ResultsTable, band: &Band) -> Result<Vec<Point>, PlotError> {
    let mut points = Vec::with_capacity(rows.len());
    for row in 0..rows.len() {
        let (x, y) = (rows.number(row, &figure.x)?, rows.number(row, &figure.y)?);
        let (low, high) = match band {
            Band::Columns { low, high } => (rows.number(row, low)?, rows.number(row, high)?),
            Band::Sem { sem, runs } => {
                let n = match runs {
                    Runs::Column(column) => t_975_of(rows.number(row, column)?),
                    Runs::Count(n) => schema::t_975(*n),
                    Runs::Large => 1.96,
                };
                let half = n * rows.number(row, sem)?;
                (y - half, y + half)
            }
            Band::Auto | Band::None => (f64::NAN, f64::NAN),
        };
        points.push(Point { row, x, y, low, high });
    }
    points.sort_by(|a, b| a.x.total_cmp(&b.x));
    if let Some(pair) = points.windows(2).find(|w| w[0].x == w[1].x) {
        let shared: Vec<usize> = points.iter().filter(|p| p.x == pair[0].x).map(|p| p.row).collect();
        return Err(PlotError::Ambiguous {
            path: rows.path().into(),
            x: figure.x.clone(),
            value: rows.text(pair[0].row, &figure.x)?.into(),
            count: shared.len(),
            varying: varying_settings(rows, &shared),
        });
    }
    Ok(points)
}

/// [`schema::t_975`] for a run count read from a table: NaN (no band) unless
/// it is a whole number.
fn t_975_of(runs: f64) -> f64 {
    if runs >= 0.0 && runs.fract() == 0.0 { schema::t_975(runs as u64) } else { f64::NAN }
}

/// `α = 0.1` for `alpha`, `0.1`; the value alone for text values.
pub(super) fn label(column: &str, value: &str) -> String {
    named(symbol(column), value)
}

/// `name = value` for a numeric value; a text value alone.
fn named(name: &str, value: &str) -> String {
    if is_number(value) { format!("{name} = {value}") } else { value.into() }
}

fn is_number(value: &str) -> bool {
    value.trim().parse::<f64>().is_ok()
}

/// The symbol of a settings column (`α` for `alpha`), else the column name.
fn symbol(column: &str) -> &str {
    match column {
        "alpha" => "α",
        "lambda" => "λ",
        "gamma" => "γ",
        "epsilon" => "ε",
        "tau" => "τ",
        "mu" => "μ",
        other => other,
    }
}

/// The settings columns (those before `runs` in a summary, before `bin` in
/// curves, all others elsewhere) whose values differ among `rows`.
pub(super) fn varying_settings(table: &ResultsTable, rows: &[usize]) -> Vec<String> {
    let columns = table.columns();
    let end = columns.iter().position(|c| c == RUNS || c == BIN).unwrap_or(columns.len());
    (0..end)
        .filter(|&c| rows.iter().any(|&r| table.row(r)[c] != table.row(rows[0])[c]))
        .map(|c| columns[c].clone())
        .collect()
}

/// One point of a line; `row` is its row in the line's table.
#[derive(Debug, Clone, Copy)]
pub(super) struct Point {
    pub(super) row: usize,
    pub(super) x: f64,
    pub(super) y: f64,
    pub(super) low: f64,
    pub(super) high: f64,
}

/// Runs of consecutive points whose band edges are finite.
pub(super) fn band_segments(line: &[Point]) -> impl Iterator<Item = &[Point]> {
    line.split(|p| !(p.low.is_finite() && p.high.is_finite())).filter(|s| !s.is_empty())
}

#[derive(Debug)]
pub(super) struct Panel {
    pub(super) title: String,
    pub(super) lines: Vec<Vec<Point>>,
}

#[derive(Debug)]
pub(super) struct Prepared {
    pub(super) panels: Vec<Panel>,
    pub(super) legend: Vec<String>,
    pub(super) legend_title: Option<String>,
}

impl Prepared {
    /// Shared axis ranges over all panels, lines and bands, padded.
    pub(super) fn ranges(&self) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
        let points = || self.panels.iter().flat_map(|p| &p.lines).flatten();
        let xs = points().filter(|p| p.y.is_finite()).map(|p| p.x);
        let ys = points().flat_map(|p| [p.y, p.low, p.high]);
        (padded(xs, 0.02), padded(ys, 0.06))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_use_symbols_for_numeric_settings() {
        assert_eq!(label("alpha", "0.1"), "α = 0.1");
        assert_eq!(label("policy", "softmax"), "softmax");
        assert_eq!(label("seed", "3"), "seed = 3");
    }

    fn legend(figure: &LineFigure, csv: &str) -> (Vec<String>, Option<String>) {
        let prepared = Prepared::of(figure, &ResultsTable::parse("summary.csv", csv).unwrap()).unwrap();
        (prepared.legend, prepared.legend_title)
    }

    #[test]
    fn numeric_series_name_themselves_and_text_series_get_a_heading() {
        let fixed = "lambda,value,mean\n0,0.01,1\n0,0.5,2\n";
        let figure = LineFigure::new("lambda", "mean").series("value");
        assert_eq!(legend(&figure, fixed), (vec!["value = 0.01".into(), "value = 0.5".into()], None));
        let figure = figure.series_label("ε");
        assert_eq!(legend(&figure, fixed), (vec!["ε = 0.01".into(), "ε = 0.5".into()], None));
        let policies = "lambda,policy,mean\n0,egreedy,1\n0,mbe,2\n";
        let figure = LineFigure::new("lambda", "mean").series("policy");
        assert_eq!(legend(&figure, policies), (vec!["egreedy".into(), "mbe".into()], Some("policy".into())));
    }
}
