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
use plotters::style::text_anchor::{HPos, Pos, VPos};
use rec_lambda_sweep::schema::{self, BIN, CI95_HIGH, CI95_LOW, MEAN, Notation, RUNS, sem_column, significant};

use crate::results::{ResultsError, ResultsTable};

/// Width in pixels of one panel of a [`LineFigure`]'s PNG; a figure with `n`
/// panels is `n × PANEL_WIDTH` wide.
///
/// ```
/// assert_eq!(rec_lambda_report::plot::PANEL_WIDTH, 800);
/// ```
pub const PANEL_WIDTH: u32 = 800;

/// Height in pixels of a [`LineFigure`]'s PNG, whatever its number of panels.
///
/// ```
/// assert_eq!(rec_lambda_report::plot::FIGURE_HEIGHT, 600);
/// ```
pub const FIGURE_HEIGHT: u32 = 600;

/// Size in pixels (width, height) of a [`heatmap`]'s PNG.
///
/// ```
/// assert_eq!(rec_lambda_report::plot::HEATMAP_SIZE, (760, 600));
/// ```
pub const HEATMAP_SIZE: (u32, u32) = (760, 600);

/// The font family name under which the embedded DejaVu Sans is registered
/// with plotters, and which SVG files name.
///
/// ```
/// assert_eq!(rec_lambda_report::plot::FONT_FAMILY, "sans-serif");
/// ```
pub const FONT_FAMILY: &str = "sans-serif";

static DEJAVU_SANS: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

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
/// Series with at most this many points get a marker at each point.
const MARKER_LIMIT: usize = 25;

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
    #[error("cannot create {path}: {source}")]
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

/// How many runs a standard error comes from, for the t quantile of a
/// [`Band::Sem`].
///
/// ```
/// use rec_lambda_report::plot::{Band, Runs};
///
/// // curves.csv has no `runs` column: take the count from the experiment.
/// let band = Band::sem_of("mean", Runs::Count(20));
/// assert_eq!(band, Band::Sem { sem: "sem".into(), runs: Runs::Count(20) });
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Runs {
    /// Read from this column of each row (`runs` in `summary.csv`).
    Column(String),
    /// The same count for every row.
    Count(u64),
    /// Many runs: use the normal quantile 1.96.
    Large,
}

/// How the shaded band around a line is found.
///
/// ```
/// use rec_lambda_report::plot::{Band, Runs};
///
/// assert_eq!(Band::ci95(), Band::Columns { low: "ci95_low".into(), high: "ci95_high".into() });
/// assert_eq!(
///     Band::sem_of("right_goal_rate", Runs::Column("runs".into())),
///     Band::Sem { sem: "right_goal_rate_sem".into(), runs: Runs::Column("runs".into()) },
/// );
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum Band {
    /// Chosen from the table: for `mean` with `ci95_low` and `ci95_high`
    /// columns (`summary.csv`), those; otherwise, if the table has the
    /// metric's standard-error column (`sem` for `mean`, `<metric>_sem`
    /// otherwise), y ± t·sem with n from the `runs` column if there is one
    /// and the normal 1.96 if not (`curves.csv`: pass [`Band::sem_of`] with
    /// [`Runs::Count`] for small run counts); otherwise no band.
    #[default]
    Auto,
    /// No band.
    None,
    /// From the lower edge in column `low` to the upper edge in column `high`.
    Columns {
        /// Column of the lower edge.
        low: String,
        /// Column of the upper edge.
        high: String,
    },
    /// y ± t_{0.975, n−1} · sem, a two-sided 95% interval, with the standard
    /// error in column `sem` and n from `runs` (no band where n < 2).
    Sem {
        /// Column of the standard error.
        sem: String,
        /// Where n comes from.
        runs: Runs,
    },
}

impl Band {
    /// The 95% interval columns of `summary.csv`: `ci95_low` to `ci95_high`.
    ///
    /// ```
    /// use rec_lambda_report::plot::Band;
    /// assert!(matches!(Band::ci95(), Band::Columns { .. }));
    /// ```
    pub fn ci95() -> Self {
        Self::Columns { low: CI95_LOW.into(), high: CI95_HIGH.into() }
    }

    /// A 95% interval from `metric`'s standard-error column: `sem` for `mean`,
    /// `<metric>_sem` for the others ([`schema::sem_column`]).
    ///
    /// ```
    /// use rec_lambda_report::plot::{Band, Runs};
    /// assert_eq!(Band::sem_of("mean", Runs::Large), Band::Sem { sem: "sem".into(), runs: Runs::Large });
    /// ```
    pub fn sem_of(metric: &str, runs: Runs) -> Self {
        Self::Sem { sem: sem_column(metric), runs }
    }

    /// The band this resolves to for plotting `y` from `table`.
    fn resolve(&self, table: &ResultsTable, y: &str) -> Band {
        if *self != Band::Auto {
            return self.clone();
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
}

/// [`schema::t_975`] for a run count read from a table: NaN (no band) unless
/// it is a whole number.
fn t_975_of(runs: f64) -> f64 {
    if runs >= 0.0 && runs.fract() == 0.0 { schema::t_975(runs as u64) } else { f64::NAN }
}

/// A line figure: one line per value of the `series` column with a shaded
/// band, in one panel per value of the `panels` column, side by side, sharing
/// the y axis range, with one legend below the panels.
///
/// The fields can be set directly or with the builder methods.
///
/// ```
/// use rec_lambda_report::plot::{Band, LineFigure};
///
/// let figure = LineFigure::new("lambda", "mean")
///     .series("policy")
///     .panels("alpha")
///     .filter("control", "rec-local")
///     .band(Band::ci95())
///     .title("Crawling robot, REC-local")
///     .x_label("λ")
///     .y_label("average reward per step");
/// assert_eq!(figure.filters, [("control".to_string(), "rec-local".to_string())]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct LineFigure {
    /// Numeric column on the x axis (e.g. `lambda` or `end`).
    pub x: String,
    /// Numeric column on the y axis (e.g. `mean` or `right_goal_rate`).
    pub y: String,
    /// How the band around each line is found.
    pub band: Band,
    /// One line per distinct value of this column (one line if `None`).
    pub series: Option<String>,
    /// One panel per distinct value of this column (one panel if `None`).
    pub panels: Option<String>,
    /// Only rows where each (column, value) matches (see [`ResultsTable::filter`]).
    pub filters: Vec<(String, String)>,
    /// Figure title, above the panels.
    pub title: String,
    /// x axis label, with units.
    pub x_label: String,
    /// y axis label, with units.
    pub y_label: String,
}

impl LineFigure {
    /// A figure of `y` against `x`: one line, one panel, [`Band::Auto`], no
    /// filters, no title, the axes labelled with the column names.
    ///
    /// ```
    /// use rec_lambda_report::plot::{Band, LineFigure};
    ///
    /// let figure = LineFigure::new("end", "mean");
    /// assert_eq!((figure.x_label.as_str(), figure.band), ("end", Band::Auto));
    /// ```
    pub fn new(x: &str, y: &str) -> Self {
        Self {
            x: x.into(),
            y: y.into(),
            band: Band::Auto,
            series: None,
            panels: None,
            filters: Vec::new(),
            title: String::new(),
            x_label: x.into(),
            y_label: y.into(),
        }
    }

    /// One line per value of `column`.
    ///
    /// ```
    /// let figure = rec_lambda_report::plot::LineFigure::new("lambda", "mean").series("policy");
    /// assert_eq!(figure.series.as_deref(), Some("policy"));
    /// ```
    pub fn series(mut self, column: &str) -> Self {
        self.series = Some(column.into());
        self
    }

    /// One panel per value of `column`.
    ///
    /// ```
    /// let figure = rec_lambda_report::plot::LineFigure::new("lambda", "mean").panels("alpha");
    /// assert_eq!(figure.panels.as_deref(), Some("alpha"));
    /// ```
    pub fn panels(mut self, column: &str) -> Self {
        self.panels = Some(column.into());
        self
    }

    /// Adds a filter: only rows whose `column` is `value`.
    ///
    /// ```
    /// let figure = rec_lambda_report::plot::LineFigure::new("end", "mean").filter("lambda", "1");
    /// assert_eq!(figure.filters.len(), 1);
    /// ```
    pub fn filter(mut self, column: &str, value: &str) -> Self {
        self.filters.push((column.into(), value.into()));
        self
    }

    /// Sets how the band is found.
    ///
    /// ```
    /// use rec_lambda_report::plot::{Band, LineFigure};
    /// assert_eq!(LineFigure::new("end", "mean").band(Band::None).band, Band::None);
    /// ```
    pub fn band(mut self, band: Band) -> Self {
        self.band = band;
        self
    }

    /// Sets the figure title.
    ///
    /// ```
    /// let figure = rec_lambda_report::plot::LineFigure::new("end", "mean").title("Learning curves");
    /// assert_eq!(figure.title, "Learning curves");
    /// ```
    pub fn title(mut self, title: &str) -> Self {
        self.title = title.into();
        self
    }

    /// Sets the x axis label (give the units).
    ///
    /// ```
    /// let figure = rec_lambda_report::plot::LineFigure::new("end", "mean").x_label("step");
    /// assert_eq!(figure.x_label, "step");
    /// ```
    pub fn x_label(mut self, label: &str) -> Self {
        self.x_label = label.into();
        self
    }

    /// Sets the y axis label (give the units).
    ///
    /// ```
    /// let figure = rec_lambda_report::plot::LineFigure::new("end", "mean").y_label("reward per step");
    /// assert_eq!(figure.y_label, "reward per step");
    /// ```
    pub fn y_label(mut self, label: &str) -> Self {
        self.y_label = label.into();
        self
    }

    /// The PNG size in pixels for `panels` panels: `panels × PANEL_WIDTH` by
    /// `FIGURE_HEIGHT` (one panel counted for zero).
    ///
    /// ```
    /// use rec_lambda_report::plot::LineFigure;
    /// assert_eq!(LineFigure::new("end", "mean").size(2)?, (1600, 600));
    /// # Ok::<(), std::num::TryFromIntError>(())
    /// ```
    pub fn size(&self, panels: usize) -> Result<(u32, u32), std::num::TryFromIntError> {
        Ok((u32::try_from(panels.max(1))?.saturating_mul(PANEL_WIDTH), FIGURE_HEIGHT))
    }

    /// Draws the figure from `table` into `<out_stem>.png` and
    /// `<out_stem>.svg` (creating the directory if needed) and returns those
    /// two paths, PNG first.
    ///
    /// Lines are sorted by x; points whose y is not finite are left out, and
    /// so is the band where its edges are not finite.
    ///
    /// # Errors
    ///
    /// A column (x, y, series, panels, a filter's or the band's) missing from
    /// the table or a non-numeric x or y cell ([`PlotError::Results`], naming
    /// the file and column); no rows left after the filters; two rows of one
    /// line with the same x ([`PlotError::Ambiguous`], naming the columns that
    /// tell them apart); a file that cannot be written.
    ///
    /// ```
    /// use rec_lambda_report::plot::{LineFigure, PlotError};
    /// use rec_lambda_report::results::ResultsTable;
    ///
    /// let summary = ResultsTable::parse(
    ///     "summary.csv",
    ///     "policy,lambda,runs,mean,sem,ci95_low,ci95_high\n\
    ///      mbe,0,5,0.1,0.01,0.08,0.12\nmbe,0.5,5,0.2,0.01,0.18,0.22\nmbe,1,5,0.3,0.02,0.26,0.34\n",
    /// )?;
    /// let stem = std::env::temp_dir().join("rec-lambda-draw-doc");
    /// let files = LineFigure::new("lambda", "mean").series("policy").draw(&summary, &stem)?;
    /// assert!(std::fs::read_to_string(&files[1])?.contains("mbe"));
    ///
    /// let error = LineFigure::new("lambda", "right_goal_rate").draw(&summary, &stem).unwrap_err();
    /// assert!(matches!(error, PlotError::Results(_)));
    /// assert!(error.to_string().contains("right_goal_rate") && error.to_string().contains("summary.csv"));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn draw(&self, table: &ResultsTable, out_stem: &Path) -> Result<Vec<PathBuf>, PlotError> {
        let data = self.prepare(table)?;
        let size = (u32::try_from(data.panels.len()).unwrap_or(u32::MAX).saturating_mul(PANEL_WIDTH), FIGURE_HEIGHT);
        write_both(out_stem, size, &Lines(self, &data))
    }

    /// Reads, filters and groups the rows into lines.
    fn prepare(&self, table: &ResultsTable) -> Result<Prepared, PlotError> {
        let mut rows = table.clone();
        for (column, value) in &self.filters {
            rows = rows.filter(column, value)?;
        }
        // Check every named column before looking for rows, so that a wrong
        // name is reported as such even when the filters leave nothing.
        let band = self.band.resolve(&rows, &self.y);
        for column in [Some(&self.x), Some(&self.y), self.series.as_ref(), self.panels.as_ref()].into_iter().flatten() {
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
            return Err(PlotError::NoRows { path: table.path().into(), filters: self.filters.clone() });
        }
        let panel_values = match &self.panels {
            Some(column) => rows.distinct(column)?.into_iter().map(Some).collect(),
            None => vec![None],
        };
        let series_values = match &self.series {
            Some(column) => rows.distinct(column)?.into_iter().map(Some).collect(),
            None => vec![None],
        };
        let mut panels = Vec::new();
        for panel in &panel_values {
            let in_panel = match (&self.panels, panel) {
                (Some(column), Some(value)) => rows.filter(column, value)?,
                _ => rows.clone(),
            };
            let mut lines = Vec::new();
            for series in &series_values {
                let in_line = match (&self.series, series) {
                    (Some(column), Some(value)) => in_panel.filter(column, value)?,
                    _ => in_panel.clone(),
                };
                lines.push(self.line(&in_line, &band)?);
            }
            let title = match (&self.panels, panel) {
                (Some(column), Some(value)) => label(column, value),
                _ => String::new(),
            };
            panels.push(Panel { title, lines });
        }
        let legend = match &self.series {
            Some(column) => series_values.iter().flatten().map(|value| label(column, value)).collect(),
            None => Vec::new(),
        };
        Ok(Prepared { panels, legend, legend_title: self.series.clone() })
    }

    /// The points of one line, sorted by x.
    fn line(&self, rows: &ResultsTable, band: &Band) -> Result<Vec<Point>, PlotError> {
        let mut points = Vec::with_capacity(rows.len());
        for row in 0..rows.len() {
            let (x, y) = (rows.number(row, &self.x)?, rows.number(row, &self.y)?);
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
                x: self.x.clone(),
                value: rows.text(pair[0].row, &self.x)?.into(),
                count: shared.len(),
                varying: varying_settings(rows, &shared),
            });
        }
        Ok(points)
    }

    fn render<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, data: &Prepared) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let root = root.margin(8, 0, 0, 0);
        let body = if self.title.is_empty() {
            root.clone()
        } else {
            root.titled(&self.title, (FONT_FAMILY, 28).into_font().color(&BLACK))?
        };
        let legend_style = || TextStyle::from((FONT_FAMILY, 17).into_font()).color(&BLACK);
        let rows = legend_rows(&body, data, &legend_style())?;
        let legend_height = if rows.is_empty() { 0 } else { 14 + 28 * rows.len() as i32 };
        let (plots, legend) = body.split_vertically(body.dim_in_pixel().1 as i32 - legend_height);

        let (x_range, y_range) = data.ranges();
        for (panel, area) in data.panels.iter().zip(plots.split_evenly((1, data.panels.len()))) {
            let mut builder = ChartBuilder::on(&area);
            builder.margin(12).margin_right(24).x_label_area_size(56).y_label_area_size(80);
            if !panel.title.is_empty() {
                builder.caption(&panel.title, (FONT_FAMILY, 22).into_font().color(&BLACK));
            }
            let mut chart = builder.build_cartesian_2d(x_range.clone(), y_range.clone())?;
            chart
                .configure_mesh()
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
                .x_labels(8)
                .y_labels(8)
                .x_label_formatter(&|v| tidy(*v, &x_range))
                .y_label_formatter(&|v| tidy(*v, &y_range))
                .label_style((FONT_FAMILY, 15).into_font().color(&BLACK))
                .axis_desc_style((FONT_FAMILY, 18).into_font().color(&BLACK))
                .light_line_style(WHITE.mix(0.0))
                .bold_line_style(BLACK.mix(0.12))
                .axis_style(BLACK.mix(0.6))
                .draw()?;
            for (index, line) in panel.lines.iter().enumerate() {
                let colour = PALETTE[index % PALETTE.len()];
                for segment in band_segments(line) {
                    if let [p] = segment {
                        let edge = [(p.x, p.low), (p.x, p.high)];
                        chart.draw_series(std::iter::once(PathElement::new(edge, colour.mix(0.5).stroke_width(2))))?;
                    } else {
                        let outline =
                            segment.iter().map(|p| (p.x, p.high)).chain(segment.iter().rev().map(|p| (p.x, p.low)));
                        let band = Polygon::new(outline.collect::<Vec<_>>(), colour.mix(BAND_OPACITY).filled());
                        chart.draw_series(std::iter::once(band))?;
                    }
                }
            }
            // Lines over all bands, so no band hides another series' line.
            for (index, line) in panel.lines.iter().enumerate() {
                let colour = PALETTE[index % PALETTE.len()];
                for segment in line.split(|p| !p.y.is_finite()).filter(|s| !s.is_empty()) {
                    chart.draw_series(LineSeries::new(segment.iter().map(|p| (p.x, p.y)), colour.stroke_width(2)))?;
                }
                if line.len() <= MARKER_LIMIT {
                    let markers =
                        line.iter().filter(|p| p.y.is_finite()).map(|p| Circle::new((p.x, p.y), 4, colour.filled()));
                    chart.draw_series(markers)?;
                }
            }
        }
        draw_legend(&legend, &rows, &legend_style())
    }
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

/// `α = 0.1` for `alpha`, `0.1`; the value alone for text values.
fn label(column: &str, value: &str) -> String {
    if value.trim().parse::<f64>().is_err() {
        return value.into();
    }
    let symbol = match column {
        "alpha" => "α",
        "lambda" => "λ",
        "gamma" => "γ",
        "epsilon" => "ε",
        "tau" => "τ",
        "mu" => "μ",
        other => other,
    };
    format!("{symbol} = {value}")
}

/// The settings columns (those before `runs` in a summary, before `bin` in
/// curves, all others elsewhere) whose values differ among `rows`.
fn varying_settings(table: &ResultsTable, rows: &[usize]) -> Vec<String> {
    let columns = table.columns();
    let end = columns.iter().position(|c| c == RUNS || c == BIN).unwrap_or(columns.len());
    (0..end)
        .filter(|&c| rows.iter().any(|&r| table.row(r)[c] != table.row(rows[0])[c]))
        .map(|c| columns[c].clone())
        .collect()
}

/// One point of a line; `row` is its row in the line's table.
#[derive(Debug, Clone, Copy)]
struct Point {
    row: usize,
    x: f64,
    y: f64,
    low: f64,
    high: f64,
}

/// Runs of consecutive points whose band edges are finite.
fn band_segments(line: &[Point]) -> impl Iterator<Item = &[Point]> {
    line.split(|p| !(p.low.is_finite() && p.high.is_finite())).filter(|s| !s.is_empty())
}

#[derive(Debug)]
struct Panel {
    title: String,
    lines: Vec<Vec<Point>>,
}

#[derive(Debug)]
struct Prepared {
    panels: Vec<Panel>,
    legend: Vec<String>,
    legend_title: Option<String>,
}

impl Prepared {
    /// Shared axis ranges over all panels, lines and bands, padded.
    fn ranges(&self) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
        let points = || self.panels.iter().flat_map(|p| &p.lines).flatten();
        let xs = points().filter(|p| p.y.is_finite()).map(|p| p.x);
        let ys = points().flat_map(|p| [p.y, p.low, p.high]);
        (padded(xs, 0.02), padded(ys, 0.06))
    }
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

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// One legend entry: its text, where it starts (pixels from the legend's left
/// edge) and the series whose colour its swatch shows (`None`: the legend
/// title, no swatch).
#[derive(Debug)]
struct LegendEntry {
    text: String,
    x: i32,
    swatch: Option<usize>,
}

const SWATCH: i32 = 34;
const SWATCH_GAP: i32 = 8;
const ENTRY_GAP: i32 = 28;

/// Lays the legend out in centred rows that fit the figure width.
fn legend_rows<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &Prepared,
    style: &TextStyle,
) -> Result<Vec<Vec<LegendEntry>>, DrawingAreaErrorKind<DB::ErrorType>> {
    if data.legend.is_empty() {
        return Ok(Vec::new());
    }
    let width = area.dim_in_pixel().0 as i32;
    let mut items = Vec::new();
    if let Some(title) = &data.legend_title {
        let text = format!("{title}:");
        items.push((area.estimate_text_size(&text, style)?.0 as i32, text, None));
    }
    for (index, text) in data.legend.iter().enumerate() {
        let w = SWATCH + SWATCH_GAP + area.estimate_text_size(text, style)?.0 as i32;
        items.push((w, text.clone(), Some(index)));
    }
    let mut rows: Vec<Vec<(i32, String, Option<usize>)>> = vec![Vec::new()];
    let mut used = 0;
    for item in items {
        let needed = if used == 0 { item.0 } else { used + ENTRY_GAP + item.0 };
        if used > 0 && needed > width - 40 {
            rows.push(Vec::new());
            used = item.0;
        } else {
            used = needed;
        }
        rows.last_mut().expect("one row at least").push(item);
    }
    Ok(rows
        .into_iter()
        .map(|row| {
            let total: i32 = row.iter().map(|i| i.0).sum::<i32>() + ENTRY_GAP * (row.len() as i32 - 1);
            let mut x = (width - total) / 2;
            row.into_iter()
                .map(|(w, text, swatch)| {
                    let entry = LegendEntry { text, x, swatch };
                    x += w + ENTRY_GAP;
                    entry
                })
                .collect()
        })
        .collect())
}

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    rows: &[Vec<LegendEntry>],
    style: &TextStyle,
) -> DrawResult<DB> {
    let style = style.pos(Pos::new(HPos::Left, VPos::Center));
    for (index, row) in rows.iter().enumerate() {
        let y = 4 + 28 * index as i32 + 14;
        for entry in row {
            let text_x = match entry.swatch {
                Some(series) => {
                    let colour = PALETTE[series % PALETTE.len()];
                    let (x0, x1) = (entry.x, entry.x + SWATCH);
                    area.draw(&Rectangle::new([(x0, y - 7), (x1, y + 7)], colour.mix(BAND_OPACITY).filled()))?;
                    area.draw(&PathElement::new(vec![(x0, y), (x1, y)], colour.stroke_width(2)))?;
                    area.draw(&Circle::new((x0 + SWATCH / 2, y), 4, colour.filled()))?;
                    x1 + SWATCH_GAP
                }
                None => entry.x,
            };
            area.draw(&Text::new(entry.text.as_str(), (text_x, y), style.clone()))?;
        }
    }
    Ok(())
}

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

/// A line figure with its data.
struct Lines<'a>(&'a LineFigure, &'a Prepared);

impl Render for Lines<'_> {
    fn render<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        self.0.render(root, self.1)
    }
}

/// A heat map's grid and labels.
struct Grid<'a> {
    values: &'a [f64],
    rows: usize,
    cols: usize,
    labels: &'a HeatMapLabels,
}

impl Render for Grid<'_> {
    fn render<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        render_heatmap(root, self.values, self.rows, self.cols, self.labels)
    }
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

/// The labels of a [`heatmap`].
///
/// ```
/// use rec_lambda_report::plot::HeatMapLabels;
///
/// let labels = HeatMapLabels {
///     title: "Learned μ(s), VDBE-Softmax, α = 1".into(),
///     value: "μ(s)".into(),
///     rows: "arm position (row)".into(),
///     cols: "hand position (column)".into(),
/// };
/// assert_eq!(labels.value, "μ(s)");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct HeatMapLabels {
    /// Figure title.
    pub title: String,
    /// What the colours mean, with units: the colour bar's label.
    pub value: String,
    /// The row axis label (rows run top to bottom).
    pub rows: String,
    /// The column axis label (columns run left to right).
    pub cols: String,
}

/// Draws a `rows × cols` grid of `values` (row-major: `values[r · cols + c]`,
/// as the crawling robot numbers its states) as a heat map into
/// `<out_stem>.png` and `<out_stem>.svg`, [`HEATMAP_SIZE`] pixels, and returns
/// those two paths, PNG first. Each cell is coloured on a viridis scale from
/// the smallest to the largest finite value, shown by a colour bar, and
/// annotated with its value to three significant digits; non-finite cells are
/// grey and say `NaN`.
///
/// # Errors
///
/// `values.len() != rows · cols` or an empty grid ([`PlotError::Shape`]); a
/// file that cannot be written.
///
/// ```
/// use rec_lambda_report::plot::{heatmap, HeatMapLabels, PlotError};
///
/// let mu: Vec<f64> = (0..25).map(|s| s as f64 / 24.0).collect();
/// let labels = HeatMapLabels { title: "μ(s)".into(), value: "μ".into(), rows: "row".into(), cols: "column".into() };
/// let stem = std::env::temp_dir().join("rec-lambda-heatmap-doc");
/// let files = heatmap(&mu, 5, 5, &labels, &stem)?;
/// assert!(std::fs::read_to_string(&files[1])?.contains("0.500"));
/// assert!(matches!(heatmap(&mu, 4, 5, &labels, &stem), Err(PlotError::Shape { .. })));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn heatmap(
    values: &[f64],
    rows: usize,
    cols: usize,
    labels: &HeatMapLabels,
    out_stem: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    if rows == 0 || cols == 0 || values.len() != rows * cols {
        return Err(PlotError::Shape { len: values.len(), rows, cols });
    }
    write_both(out_stem, HEATMAP_SIZE, &Grid { values, rows, cols, labels })
}

fn render_heatmap<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    values: &[f64],
    rows: usize,
    cols: usize,
    labels: &HeatMapLabels,
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let root = root.margin(8, 0, 0, 0);
    let body = if labels.title.is_empty() {
        root.clone()
    } else {
        root.titled(&labels.title, (FONT_FAMILY, 26).into_font().color(&BLACK))?
    };
    let (grid_area, bar_area) = body.split_horizontally(HEATMAP_SIZE.0 as i32 - 170);
    let range = padded(values.iter().copied(), 0.0);
    let (rows_f, cols_f) = (rows as f64, cols as f64);

    // Cell (r, c) is the unit square centred on (c, rows − 1 − r): row 0 at
    // the top, integer ticks at the cell centres.
    let mut grid = ChartBuilder::on(&grid_area)
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(64)
        .build_cartesian_2d(-0.5..cols_f - 0.5, -0.5..rows_f - 0.5)?;
    let index = |v: f64, n: f64| {
        let i = v.round();
        if (v - i).abs() < 1e-6 && (0.0..n).contains(&i) { Some(i) } else { None }
    };
    let col_label = |v: &f64| index(*v, cols_f).map(|c| c.to_string()).unwrap_or_default();
    let row_label = |v: &f64| index(*v, rows_f).map(|y| (rows_f - 1.0 - y).to_string()).unwrap_or_default();
    grid.configure_mesh()
        .disable_mesh()
        .x_desc(&labels.cols)
        .y_desc(&labels.rows)
        .x_labels(cols)
        .y_labels(rows)
        .x_label_formatter(&col_label)
        .y_label_formatter(&row_label)
        .label_style((FONT_FAMILY, 16).into_font().color(&BLACK))
        .axis_desc_style((FONT_FAMILY, 18).into_font().color(&BLACK))
        .draw()?;
    for (cell, &value) in values.iter().enumerate() {
        let (x, y) = ((cell % cols) as f64, rows_f - 1.0 - (cell / cols) as f64);
        let fill = if value.is_finite() { viridis(fraction(value, &range)) } else { RGBColor(200, 200, 200) };
        let corners = [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)];
        grid.draw_series(std::iter::once(Rectangle::new(corners, fill.filled())))?;
        grid.draw_series(std::iter::once(Rectangle::new(corners, WHITE.stroke_width(1))))?;
        let ink = if luminance(fill) < 0.5 { WHITE } else { BLACK };
        let style =
            TextStyle::from((FONT_FAMILY, 18).into_font()).color(&ink).pos(Pos::new(HPos::Center, VPos::Center));
        grid.draw_series(std::iter::once(Text::new(significant(value, Notation::Compact), (x, y), style)))?;
    }

    // The colour bar: a column of thin strips from the smallest value up.
    let mut bar = ChartBuilder::on(&bar_area)
        .margin_top(16)
        .margin_bottom(16 + 56)
        .margin_left(10)
        .margin_right(20)
        .y_label_area_size(0)
        .right_y_label_area_size(90)
        .build_cartesian_2d(0.0..1.0, range.clone())?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(&labels.value)
        .y_labels(6)
        .y_label_formatter(&|v| tidy(*v, &range))
        .label_style((FONT_FAMILY, 15).into_font().color(&BLACK))
        .axis_desc_style((FONT_FAMILY, 18).into_font().color(&BLACK))
        .draw()?;
    const STRIPS: usize = 128;
    let step = (range.end - range.start) / STRIPS as f64;
    let strips = (0..STRIPS).map(|i| {
        let low = range.start + step * i as f64;
        let colour = viridis((i as f64 + 0.5) / STRIPS as f64);
        Rectangle::new([(0.0, low), (1.0, low + step)], colour.filled())
    });
    bar.draw_series(strips)?;
    Ok(())
}

/// Where `value` falls in `range`, from 0 to 1.
fn fraction(value: f64, range: &std::ops::Range<f64>) -> f64 {
    ((value - range.start) / (range.end - range.start)).clamp(0.0, 1.0)
}

/// The viridis colour map at `t` in [0, 1], interpolated between nine stops.
fn viridis(t: f64) -> RGBColor {
    const STOPS: [(u8, u8, u8); 9] = [
        (68, 1, 84),
        (71, 45, 123),
        (59, 82, 139),
        (44, 114, 142),
        (33, 145, 140),
        (40, 174, 128),
        (94, 201, 98),
        (173, 220, 48),
        (253, 231, 37),
    ];
    let scaled = t.clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (scaled.floor() as usize).min(STOPS.len() - 2);
    let f = scaled - i as f64;
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * f).round() as u8;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Relative luminance in [0, 1] (Rec. 709 weights on the sRGB values).
fn luminance(colour: RGBColor) -> f64 {
    (0.2126 * colour.0 as f64 + 0.7152 * colour.1 as f64 + 0.0722 * colour.2 as f64) / 255.0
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

    #[test]
    fn tidy_tick_labels() {
        let range = -1.0..5000.0;
        assert_eq!(tidy(1000.0, &range), "1000");
        assert_eq!(tidy(0.1 + 0.2, &range), "0.3");
        assert_eq!(tidy(-0.0, &range), "0");
        assert_eq!(tidy(-2.5, &range), "-2.5");
        assert_eq!(tidy(-2.7e-17, &(-0.5..0.5)), "0");
    }

    #[test]
    fn viridis_ends() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
    }
}
