//! What a line figure shows: [`LineFigure`], its [`Band`] and the [`Runs`]
//! behind a band.

use rec_lambda_sweep::schema::{CI95_HIGH, CI95_LOW, sem_column};

/// Width in pixels of one panel of a [`LineFigure`]'s PNG; a figure with `n`
/// panels is `n × PANEL_WIDTH` wide.
pub const PANEL_WIDTH: u32 = 800;

/// Height in pixels of a [`LineFigure`]'s PNG, whatever its number of panels.
pub const FIGURE_HEIGHT: u32 = 600;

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
    pub fn ci95() -> Self {
        Self::Columns { low: CI95_LOW.into(), high: CI95_HIGH.into() }
    }

    /// A 95% interval from `metric`'s standard-error column: `sem` for `mean`,
    /// `<metric>_sem` for the others ([`sem_column`]).
    pub fn sem_of(metric: &str, runs: Runs) -> Self {
        Self::Sem { sem: sem_column(metric), runs }
    }
}

/// A line figure: one line per value of the `series` column with a shaded
/// band, in one panel per value of the `panels` column, side by side, sharing
/// the y axis range, with one legend below the panels; a title and an
/// optional subtitle above them.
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
    /// What the legend calls the series column (`None`: its name, or its
    /// symbol for the settings `alpha`, `lambda`, …): numeric values are
    /// listed as `ε = 0.01`, text values under the heading `policy:`.
    pub series_label: Option<String>,
    /// One panel per distinct value of this column (one panel if `None`).
    pub panels: Option<String>,
    /// Only rows where each (column, value) matches (see [`ResultsTable::filter`](crate::results::ResultsTable::filter)).
    pub filters: Vec<(String, String)>,
    /// Figure title, above the panels.
    pub title: String,
    /// A second, smaller line under the title (none if empty): the setup,
    /// what the bands are.
    pub subtitle: String,
    /// x axis label, with units.
    pub x_label: String,
    /// y axis label, with units.
    pub y_label: String,
}

impl LineFigure {
    /// A figure of `y` against `x`: one line, one panel, [`Band::Auto`], no
    /// filters, no title or subtitle, the axes labelled with the column names.
    pub fn new(x: &str, y: &str) -> Self {
        Self {
            x: x.into(),
            y: y.into(),
            band: Band::Auto,
            series: None,
            series_label: None,
            panels: None,
            filters: Vec::new(),
            title: String::new(),
            subtitle: String::new(),
            x_label: x.into(),
            y_label: y.into(),
        }
    }

    /// One line per value of `column`.
    pub fn series(mut self, column: &str) -> Self {
        self.series = Some(column.into());
        self
    }

    /// Names the series column `label` in the legend (e.g. `ε` for the
    /// column `value` of a fixed ε-Greedy sweep).
    pub fn series_label(mut self, label: &str) -> Self {
        self.series_label = Some(label.into());
        self
    }

    /// One panel per value of `column`.
    pub fn panels(mut self, column: &str) -> Self {
        self.panels = Some(column.into());
        self
    }

    /// Adds a filter: only rows whose `column` is `value`.
    pub fn filter(mut self, column: &str, value: &str) -> Self {
        self.filters.push((column.into(), value.into()));
        self
    }

    /// Sets how the band is found.
    pub fn band(mut self, band: Band) -> Self {
        self.band = band;
        self
    }

    /// Sets the figure title.
    pub fn title(mut self, title: &str) -> Self {
        self.title = title.into();
        self
    }

    /// Sets the line under the title (the setup, what the bands are).
    pub fn subtitle(mut self, subtitle: &str) -> Self {
        self.subtitle = subtitle.into();
        self
    }

    /// Sets the x axis label (give the units).
    pub fn x_label(mut self, label: &str) -> Self {
        self.x_label = label.into();
        self
    }

    /// Sets the y axis label (give the units).
    pub fn y_label(mut self, label: &str) -> Self {
        self.y_label = label.into();
        self
    }

    /// The PNG size in pixels for `panels` panels: `panels × PANEL_WIDTH` by
    /// `FIGURE_HEIGHT` (one panel counted for zero); the width saturates at
    /// `u32::MAX`.
    ///
    /// # Errors
    ///
    /// `panels` does not fit in a `u32`.
    pub fn size(&self, panels: usize) -> Result<(u32, u32), std::num::TryFromIntError> {
        Ok((u32::try_from(panels.max(1))?.saturating_mul(PANEL_WIDTH), FIGURE_HEIGHT))
    }
}
