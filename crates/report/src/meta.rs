//! Beyond the paper: the report of `rec-lambda reproduce meta`, REC learning
//! λ and α (docs/MODEL.md §7) measured against the best fixed values in
//! hindsight.
//!
//! The reproduction runs, per task, the [`Part`]s into `<dir>/<task>/<part>/`;
//! this module reads their summaries back, tests each goal with a test stated
//! before the numbers ([`grid_comparison`], [`joint_goal`], [`scale_goal`]), draws
//! the figures and writes `<dir>/report.md`.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use rec_lambda::experiment::{MetaParam, StateMetric};
use rec_lambda_sweep::schema::{Notation, significant};

use crate::claims::{Point, Z_CRITICAL, compare};
use crate::plot::{Band, HeatMapLabels, LineFigure, PlotError, heatmap};
use crate::results::{ResultsError, ResultsTable, same_value};

/// One experiment of a task's meta reproduction, run into `<task>/<name>`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// λ learned (each applicable REC variant, raw and normalised advantage).
    LambdaRec,
    /// The fixed λ grid, under both advantages of the exploration slot.
    LambdaFixed,
    /// α learned.
    AlphaRec,
    /// The fixed α grid.
    AlphaFixed,
    /// Exploration, λ and α all learned, from untuned priors.
    JointRec,
    /// The fixed grid of (exploration parameter, λ, α), with the uniformly
    /// random policy (ε = 1).
    JointFixed,
}

impl Part {
    /// Every part, in the order they run.
    pub const ALL: [Part; 6] =
        [Part::LambdaRec, Part::LambdaFixed, Part::AlphaRec, Part::AlphaFixed, Part::JointRec, Part::JointFixed];

    /// The directory name.
    pub fn name(self) -> &'static str {
        match self {
            Part::LambdaRec => "lambda-rec",
            Part::LambdaFixed => "lambda-fixed",
            Part::AlphaRec => "alpha-rec",
            Part::AlphaFixed => "alpha-fixed",
            Part::JointRec => "joint-rec",
            Part::JointFixed => "joint-fixed",
        }
    }

    /// What it is, for the report.
    pub fn description(self) -> &'static str {
        match self {
            Part::LambdaRec => "λ learned by each REC variant",
            Part::LambdaFixed => "the fixed λ grid",
            Part::AlphaRec => "α learned by each REC variant",
            Part::AlphaFixed => "the fixed α grid",
            Part::JointRec => "exploration, λ and α all learned",
            Part::JointFixed => "the fixed grid of exploration parameter, λ and α",
        }
    }
}

/// The directory of the reward-scale check at factor `scale`: the joint REC
/// cells in `rec`, the best fixed cell and the random policy in `fixed`.
pub fn scale_dir(task_dir: &Path, scale: f64) -> PathBuf {
    task_dir.join(format!("scale-{scale}"))
}

/// How one task was run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaskSetup {
    /// Directory name under the reproduction directory.
    pub name: String,
    /// Title, e.g. "Crawling robot".
    pub title: String,
    /// The shipped experiment file as run, with its comments.
    pub experiment_toml: String,
    /// Every experiment run from the file.
    pub parts: Vec<PartSetup>,
    /// The exploration value of the uniformly random policy in the joint grid.
    pub random_value: String,
    /// The reward factors of the scale check (empty: none on this task).
    pub scales: Vec<f64>,
    /// The joint REC cell the scale check repeats, as (λ control, α control).
    pub scale_cell: Option<(String, String)>,
}

/// One experiment run from a task's file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PartSetup {
    /// Its directory under the task's.
    pub dir: String,
    /// What it is.
    pub description: String,
    /// Keys removed from the file (settings the part's cells do not read).
    pub removed: Vec<String>,
    /// The `--set` changes applied to it.
    pub changes: Vec<String>,
}

/// How the meta reproduction was run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MetaSetup {
    /// The command that made the directory.
    pub command: String,
    /// The tasks.
    pub tasks: Vec<TaskSetup>,
    /// Wall time of all the runs, seconds.
    pub wall_time_seconds: f64,
    /// Threads used.
    pub threads: usize,
}

/// What can go wrong writing the report.
#[derive(Debug, thiserror::Error)]
pub enum MetaError {
    /// A results file is missing, unreadable, or lacks a column or number.
    #[error(transparent)]
    Results(#[from] ResultsError),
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

/// A goal's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GoalVerdict {
    /// The numbers meet the goal by its stated test.
    Met,
    /// They miss it.
    NotMet,
    /// Within noise at this sample size.
    NotResolved,
}

impl std::fmt::Display for GoalVerdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            GoalVerdict::Met => "met",
            GoalVerdict::NotMet => "not met",
            GoalVerdict::NotResolved => "not resolved",
        })
    }
}

/// One value of a fixed grid with its result.
#[derive(Debug, Clone, PartialEq)]
pub struct GridValue {
    /// The value, as the summary writes it.
    pub value: String,
    /// Mean and standard error over runs.
    pub point: Point,
}

/// REC against a fixed grid (goal G1): the best, median and worst value by
/// mean, and the verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct GridComparison {
    /// Which setting, e.g. "α = 1, raw advantage, λ by rec-segment".
    pub setting: String,
    /// The setting without the variant ("α = 1, raw advantage"): the rows
    /// of one group differ only in which REC variant learned.
    pub group: String,
    /// The REC variant ("rec-segment").
    pub variant: String,
    /// REC's result.
    pub rec: Point,
    /// The best fixed value in hindsight (the first of tied maxima).
    pub best: GridValue,
    /// The median (the lower middle one of an even grid).
    pub median: GridValue,
    /// The worst (the first of tied minima).
    pub worst: GridValue,
    /// G1's verdict.
    pub verdict: GoalVerdict,
}

/// Goal G1 for REC's result `rec` against a fixed `grid` (non-empty): REC at
/// least the median fixed value, and within 2 combined standard errors of
/// the best fixed value in hindsight, or better.
///
/// - not met: REC is more than 2 combined standard errors below the best,
///   or below the median beyond chance (z < −1.96);
/// - met: otherwise, if REC's mean is at least the median's or above it
///   beyond chance;
/// - not resolved: otherwise (near the best, below the median's mean but
///   not beyond chance).
///
/// ```
/// use rec_lambda_report::claims::Point;
/// use rec_lambda_report::meta::{GoalVerdict, GridValue, grid_comparison};
/// let grid: Vec<GridValue> = [(0.0, 1.0), (0.5, 2.0), (1.0, 3.0)]
///     .iter()
///     .map(|&(v, m)| GridValue { value: v.to_string(), point: Point { mean: m, sem: 0.1 } })
///     .collect();
/// // 2.9 is within 2·√(0.1² + 0.1²) = 0.28 of the best, 3.
/// let near = grid_comparison("s", Point { mean: 2.9, sem: 0.1 }, &grid);
/// assert_eq!((near.verdict, near.best.value.as_str(), near.median.value.as_str()), (GoalVerdict::Met, "1", "0.5"));
/// assert_eq!(grid_comparison("s", Point { mean: 2.5, sem: 0.1 }, &grid).verdict, GoalVerdict::NotMet);
/// ```
///
/// # Panics
///
/// If `grid` is empty.
pub fn grid_comparison(setting: &str, rec: Point, grid: &[GridValue]) -> GridComparison {
    assert!(!grid.is_empty(), "a fixed grid has values");
    let mut ranked: Vec<&GridValue> = grid.iter().collect();
    // Stable: tied means keep the grid's order.
    ranked.sort_by(|a, b| a.point.mean.total_cmp(&b.point.mean));
    let worst = ranked[0].clone();
    let median = ranked[(ranked.len() - 1) / 2].clone();
    let best_mean = ranked[ranked.len() - 1].point.mean;
    let best = grid.iter().find(|g| g.point.mean == best_mean).expect("the maximum is in the grid").clone();
    let to_best = compare(rec, best.point);
    let to_median = compare(rec, median.point);
    let verdict = if to_best.delta < -2.0 * to_best.sem || to_median.z() < -Z_CRITICAL {
        GoalVerdict::NotMet
    } else if to_median.delta >= 0.0 {
        GoalVerdict::Met
    } else {
        GoalVerdict::NotResolved
    };
    GridComparison {
        setting: setting.into(),
        group: String::new(),
        variant: String::new(),
        rec,
        best,
        median,
        worst,
        verdict,
    }
}

/// The normalised score `(x − random)/(best − random)` with its standard
/// error by the delta method (the three estimates independent).
///
/// ```
/// use rec_lambda_report::claims::Point;
/// use rec_lambda_report::meta::normalised_score;
/// let p = |mean| Point { mean, sem: 0.0 };
/// // (3 − 1)/(5 − 1) = 0.5
/// assert_eq!(normalised_score(p(3.0), p(5.0), p(1.0)).mean, 0.5);
/// ```
pub fn normalised_score(x: Point, best: Point, random: Point) -> Point {
    let span = best.mean - random.mean;
    let score = (x.mean - random.mean) / span;
    // ∂s/∂x = 1/span, ∂s/∂best = −s/span, ∂s/∂random = (s − 1)/span.
    let var = x.sem.powi(2) + (score * best.sem).powi(2) + ((score - 1.0) * random.sem).powi(2);
    Point { mean: score, sem: var.sqrt() / span.abs() }
}

/// The joint goal's threshold: G2 asks for a normalised score of at least 0.9.
pub const G2_THRESHOLD: f64 = 0.9;

/// Goal G2 for REC's `x` against the best fixed cell and the random policy:
/// the normalised score at least [`G2_THRESHOLD`]. The test is on
/// `T = x − (0.9·best + 0.1·random)`, which is ≥ 0 exactly when the score
/// is ≥ 0.9 (for best > random): met if T > 0 beyond chance (z > 1.96), not
/// met if T < 0 beyond chance, otherwise not resolved.
///
/// ```
/// use rec_lambda_report::claims::Point;
/// use rec_lambda_report::meta::{GoalVerdict, joint_goal};
/// let p = |mean| Point { mean, sem: 0.01 };
/// assert_eq!(joint_goal(p(4.9), p(5.0), p(0.0)), GoalVerdict::Met); // score 0.98
/// assert_eq!(joint_goal(p(2.0), p(5.0), p(0.0)), GoalVerdict::NotMet); // score 0.4
/// ```
pub fn joint_goal(x: Point, best: Point, random: Point) -> GoalVerdict {
    let t = x.mean - (G2_THRESHOLD * best.mean + (1.0 - G2_THRESHOLD) * random.mean);
    let sem = (x.sem.powi(2) + (G2_THRESHOLD * best.sem).powi(2) + ((1.0 - G2_THRESHOLD) * random.sem).powi(2)).sqrt();
    let z = t / sem;
    if z > Z_CRITICAL {
        GoalVerdict::Met
    } else if z < -Z_CRITICAL {
        GoalVerdict::NotMet
    } else {
        GoalVerdict::NotResolved
    }
}

/// Goal G4 for normalised scores at several reward scales: the same within
/// noise. Not met if any two differ beyond chance (|z| > 1.96), met
/// otherwise. Returns the verdict and the largest |z|.
///
/// ```
/// use rec_lambda_report::claims::Point;
/// use rec_lambda_report::meta::{GoalVerdict, scale_goal};
/// let p = |mean| Point { mean, sem: 0.02 };
/// assert_eq!(scale_goal(&[p(0.8), p(0.81), p(0.79)]).0, GoalVerdict::Met);
/// assert_eq!(scale_goal(&[p(0.8), p(0.2), p(0.79)]).0, GoalVerdict::NotMet);
/// ```
pub fn scale_goal(scores: &[Point]) -> (GoalVerdict, f64) {
    let mut largest: f64 = 0.0;
    for (i, a) in scores.iter().enumerate() {
        for b in &scores[i + 1..] {
            largest = largest.max(compare(*a, *b).z().abs());
        }
    }
    (if largest > Z_CRITICAL { GoalVerdict::NotMet } else { GoalVerdict::Met }, largest)
}

/// The single row of `table` where every (column, value) matches.
fn row_where(table: &ResultsTable, conditions: &[(&str, &str)]) -> Result<Point, MetaError> {
    point(&matching(table, conditions)?, 0)
}

fn point(table: &ResultsTable, row: usize) -> Result<Point, MetaError> {
    Ok(Point { mean: table.number(row, "mean")?, sem: table.number(row, "sem")? })
}

/// The grid of `table` over `column`, for the rows matching `conditions`.
fn grid(table: &ResultsTable, column: &str, conditions: &[(&str, &str)]) -> Result<Vec<GridValue>, MetaError> {
    let t = matching(table, conditions)?;
    (0..t.len()).map(|r| Ok(GridValue { value: t.text(r, column)?.to_string(), point: point(&t, r)? })).collect()
}

/// The rows of `table` where every (column, value) of `conditions` matches;
/// an error naming them if there are none.
fn matching(table: &ResultsTable, conditions: &[(&str, &str)]) -> Result<ResultsTable, MetaError> {
    let mut t = table.clone();
    for (column, value) in conditions {
        t = t.filter(column, value)?;
    }
    if t.is_empty() {
        let what = conditions.iter().map(|(c, v)| format!("{c} = {v}")).collect::<Vec<_>>().join(", ");
        return Err(MetaError::NoRows { path: table.path().into(), what });
    }
    Ok(t)
}

/// What the report reads of a learnable parameter's results, beyond its
/// declaration (name, symbol).
trait Compared {
    /// Its REC part and its fixed-grid part.
    fn parts(self) -> (Part, Part);
    /// The summary column of the fixed grid, and of the slot's control.
    fn columns(self) -> (&'static str, &'static str);
    /// Its symbol, λ or α.
    fn symbol(self) -> &'static str;
    /// The column of the slot's mean (curves and states).
    fn mu_column(self) -> &'static str;
}

impl Compared for MetaParam {
    fn parts(self) -> (Part, Part) {
        match self {
            MetaParam::Lambda => (Part::LambdaRec, Part::LambdaFixed),
            MetaParam::Alpha => (Part::AlphaRec, Part::AlphaFixed),
        }
    }
    fn columns(self) -> (&'static str, &'static str) {
        let control = match self {
            MetaParam::Lambda => "lambda_control",
            MetaParam::Alpha => "alpha_control",
        };
        (self.decl().name, control)
    }
    fn symbol(self) -> &'static str {
        self.decl().symbol
    }
    fn mu_column(self) -> &'static str {
        match self {
            MetaParam::Lambda => StateMetric::MuLambda.name(),
            MetaParam::Alpha => StateMetric::MuAlpha.name(),
        }
    }
}

/// G1 for `learned` on one task: every (α panel for λ, advantage, variant).
fn learned_goal(task_dir: &Path, learned: MetaParam) -> Result<Vec<GridComparison>, MetaError> {
    let (rec_part, fixed_part) = learned.parts();
    let rec = ResultsTable::summary(task_dir.join(rec_part.name()))?;
    let fixed = ResultsTable::summary(task_dir.join(fixed_part.name()))?;
    let (grid_column, control_column) = learned.columns();
    let alphas = if learned == MetaParam::Lambda { rec.distinct("alpha")? } else { vec![String::new()] };
    let mut out = Vec::new();
    for alpha in &alphas {
        for advantage in rec.distinct("advantage")? {
            for variant in rec.distinct(control_column)? {
                let mut at = vec![("advantage", advantage.as_str())];
                if !alpha.is_empty() {
                    at.push(("alpha", alpha.as_str()));
                }
                let grid = grid(&fixed, grid_column, &at)?;
                at.push((control_column, variant.as_str()));
                let rec_point = row_where(&rec, &at)?;
                let place = if alpha.is_empty() { String::new() } else { format!("α = {alpha}, ") };
                let group = format!("{place}{advantage} advantage");
                let setting = format!("{group}, {} by {variant}", learned.symbol());
                out.push(GridComparison { group, variant, ..grid_comparison(&setting, rec_point, &grid) });
            }
        }
    }
    Ok(out)
}

/// The best cell of the joint fixed grid (the random policy excluded) with
/// its settings, and the random policy's result (averaged over its cells:
/// with ε = 1 the actions do not depend on Q, so every (λ, α) estimates the
/// same).
#[derive(Debug, Clone, PartialEq)]
pub struct JointReference {
    /// The best cell's exploration value, λ and α.
    pub best_cell: (String, String, String),
    /// Its result.
    pub best: Point,
    /// The uniformly random policy's result.
    pub random: Point,
}

/// The best cell and the random policy of a joint fixed grid summary.
///
/// # Errors
///
/// The summary lacks a column, or has no random or no other cell.
pub fn joint_reference(fixed: &ResultsTable, random_value: &str) -> Result<JointReference, MetaError> {
    let mut best: Option<(usize, f64)> = None;
    let mut random = Vec::new();
    for r in 0..fixed.len() {
        let p = point(fixed, r)?;
        if same_value(fixed.text(r, "value")?, random_value) {
            random.push(p);
        } else if best.is_none_or(|(_, m)| p.mean > m) {
            best = Some((r, p.mean));
        }
    }
    let missing = |what: &str| MetaError::NoRows { path: fixed.path().into(), what: what.into() };
    let (b, _) = best.ok_or_else(|| missing("a fixed cell other than the random policy"))?;
    if random.is_empty() {
        return Err(missing(&format!("value = {random_value} (the random policy)")));
    }
    Ok(JointReference {
        best_cell: (
            fixed.text(b, "value")?.to_string(),
            fixed.text(b, "lambda")?.to_string(),
            fixed.text(b, "alpha")?.to_string(),
        ),
        best: point(fixed, b)?,
        random: Point::average(&random),
    })
}

/// One joint REC cell against the joint grid.
#[derive(Debug, Clone, PartialEq)]
pub struct JointComparison {
    /// Which cell: "raw advantage, λ by rec-local, α by rec-segment".
    pub setting: String,
    /// Its result.
    pub rec: Point,
    /// Its normalised score.
    pub score: Point,
    /// G2's verdict.
    pub verdict: GoalVerdict,
}

fn joint_goals(task_dir: &Path, reference: &JointReference) -> Result<Vec<JointComparison>, MetaError> {
    let rec = ResultsTable::summary(task_dir.join(Part::JointRec.name()))?;
    let mut out = Vec::new();
    for advantage in rec.distinct("advantage")? {
        for lambda in rec.distinct("lambda_control")? {
            for alpha in rec.distinct("alpha_control")? {
                let at = [("advantage", advantage.as_str()), ("lambda_control", &lambda), ("alpha_control", &alpha)];
                let x = row_where(&rec, &at)?;
                out.push(JointComparison {
                    setting: format!("{advantage} advantage, λ by {lambda}, α by {alpha}"),
                    rec: x,
                    score: normalised_score(x, reference.best, reference.random),
                    verdict: joint_goal(x, reference.best, reference.random),
                });
            }
        }
    }
    Ok(out)
}

/// The scale check of one advantage: the normalised score at each factor.
#[derive(Debug, Clone, PartialEq)]
pub struct ScaleCheck {
    /// The advantage.
    pub advantage: String,
    /// (factor, REC's result, best fixed, random, normalised score).
    pub scores: Vec<(f64, Point, Point, Point, Point)>,
    /// G4's verdict and the largest |z| between two scores.
    pub verdict: (GoalVerdict, f64),
}

fn scale_checks(task_dir: &Path, task: &TaskSetup, reference: &JointReference) -> Result<Vec<ScaleCheck>, MetaError> {
    let Some((lambda, alpha)) = &task.scale_cell else { return Ok(Vec::new()) };
    let joint = ResultsTable::summary(task_dir.join(Part::JointRec.name()))?;
    let mut out = Vec::new();
    for advantage in joint.distinct("advantage")? {
        let mut scores = Vec::new();
        let mut factors: Vec<f64> = task.scales.clone();
        factors.push(1.0);
        factors.sort_by(f64::total_cmp);
        for factor in factors {
            let (x, best, random) = if factor == 1.0 {
                let at = [("advantage", advantage.as_str()), ("lambda_control", lambda), ("alpha_control", alpha)];
                (row_where(&joint, &at)?, reference.best, reference.random)
            } else {
                // The scaled runs hold only this cell's controls (no columns).
                let dir = scale_dir(task_dir, factor);
                let rec = ResultsTable::summary(dir.join("rec"))?;
                let fixed = ResultsTable::summary(dir.join("fixed"))?;
                let r = joint_reference(&fixed, &task.random_value)?;
                (row_where(&rec, &[("advantage", advantage.as_str())])?, r.best, r.random)
            };
            scores.push((factor, x, best, random, normalised_score(x, best, random)));
        }
        let verdict = scale_goal(&scores.iter().map(|s| s.4).collect::<Vec<_>>());
        out.push(ScaleCheck { advantage, scores, verdict });
    }
    Ok(out)
}

/// A figure of the report.
struct Figure {
    png: String,
    caption: String,
}

/// Writes `rows` (header first) as CSV to `path`, and reads it back.
fn data_table(path: &Path, rows: &[Vec<String>]) -> Result<ResultsTable, MetaError> {
    let mut csv = csv::Writer::from_writer(Vec::new());
    for row in rows {
        csv.write_record(row).expect("writing to memory cannot fail");
    }
    let bytes = csv.into_inner().expect("writing to memory cannot fail");
    if let Some(parent) = path.parent() {
        fs::create_dir_all(parent).map_err(|source| MetaError::Write { path: parent.into(), source })?;
    }
    fs::write(path, bytes).map_err(|source| MetaError::Write { path: path.into(), source })?;
    Ok(ResultsTable::read(path)?)
}

fn num(x: f64) -> String {
    x.to_string()
}

/// REC against the fixed grid over the grid's values: the fixed line and
/// each variant's result as a flat line, with 95% bands, one panel per
/// (α, advantage).
fn grid_figure(dir: &Path, task: &TaskSetup, learned: MetaParam) -> Result<Figure, MetaError> {
    let task_dir = dir.join(&task.name);
    let (rec_part, fixed_part) = learned.parts();
    let rec = ResultsTable::summary(task_dir.join(rec_part.name()))?;
    let fixed = ResultsTable::summary(task_dir.join(fixed_part.name()))?;
    let (grid_column, control_column) = learned.columns();
    let x_name = if learned == MetaParam::Alpha { "log10_alpha" } else { "lambda" };
    let x_of = |v: f64| if learned == MetaParam::Alpha { v.log10() } else { v };
    let mut rows = vec![["panel", "series", x_name, "mean", "ci95_low", "ci95_high"].map(String::from).to_vec()];
    let alphas = if learned == MetaParam::Lambda { rec.distinct("alpha")? } else { vec![String::new()] };
    for alpha in &alphas {
        for advantage in rec.distinct("advantage")? {
            let panel = if alpha.is_empty() {
                format!("{advantage} advantage")
            } else {
                format!("α = {alpha}, {advantage} advantage")
            };
            let mut at = vec![("advantage", advantage.as_str())];
            if !alpha.is_empty() {
                at.push(("alpha", alpha.as_str()));
            }
            let grid = grid(&fixed, grid_column, &at)?;
            let band = |p: Point| [num(p.mean), num(p.mean - 1.96 * p.sem), num(p.mean + 1.96 * p.sem)];
            for g in &grid {
                let x: f64 = g.value.parse().unwrap_or(f64::NAN);
                let mut row = vec![panel.clone(), format!("fixed {}", learned.symbol()), num(x_of(x))];
                row.extend(band(g.point));
                rows.push(row);
            }
            for variant in rec.distinct(control_column)? {
                let mut here = at.clone();
                here.push((control_column, variant.as_str()));
                let p = row_where(&rec, &here)?;
                for g in &grid {
                    let x: f64 = g.value.parse().unwrap_or(f64::NAN);
                    let mut row = vec![panel.clone(), format!("{} by {variant}", learned.symbol()), num(x_of(x))];
                    row.extend(band(p));
                    rows.push(row);
                }
            }
        }
    }
    let stem = format!("meta-{}-{}", task.name, grid_column);
    let table = data_table(&dir.join("figures").join("data").join(format!("{stem}.csv")), &rows)?;
    let symbol = learned.symbol();
    let x_label =
        if learned == MetaParam::Alpha { "log₁₀ α (fixed grid)".to_string() } else { "λ (fixed grid)".into() };
    let y_label = if task.name == "crawler" { "average reward per step" } else { "return per episode" };
    LineFigure::new(x_name, "mean")
        .series("series")
        .series_label(&format!("{symbol} from"))
        .panels("panel")
        .band(Band::ci95())
        .title(&format!("{}: learned {symbol} against fixed {symbol}", task.title))
        .subtitle("learned: flat lines at their result; bands: 95% intervals over runs")
        .x_label(&x_label)
        .y_label(y_label)
        .draw(&table, &dir.join("figures").join(&stem))?;
    Ok(Figure {
        png: format!("figures/{stem}.png"),
        caption: format!(
            "{}: REC-learned {symbol} (flat lines) against the fixed {symbol} grid, with 95% bands.",
            task.title
        ),
    })
}

/// μ of the global and segment slots over time.
fn mu_figure(dir: &Path, task: &TaskSetup, learned: MetaParam) -> Result<Option<Figure>, MetaError> {
    let task_dir = dir.join(&task.name);
    let curves = ResultsTable::curves(task_dir.join(learned.parts().0.name()))?;
    let mu = learned.mu_column();
    let sem = format!("{mu}_sem");
    let (_, control_column) = learned.columns();
    let has_alpha = learned == MetaParam::Lambda && curves.distinct("alpha")?.len() > 1;
    let mut rows = vec![["panel", "series", "end", "mu", "mu_low", "mu_high"].map(String::from).to_vec()];
    for r in 0..curves.len() {
        let value = curves.text(r, mu)?;
        if value.is_empty() {
            continue; // rec-local: μ per state, in the heat maps
        }
        let (m, s) = (curves.number(r, mu)?, curves.number(r, &sem)?);
        let advantage = curves.text(r, "advantage")?;
        let panel = if has_alpha {
            format!("α = {}, {advantage} advantage", curves.text(r, "alpha")?)
        } else {
            format!("{advantage} advantage")
        };
        rows.push(vec![
            panel,
            curves.text(r, control_column)?.to_string(),
            curves.text(r, "end")?.to_string(),
            num(m),
            num(m - 1.96 * s),
            num(m + 1.96 * s),
        ]);
    }
    if rows.len() == 1 {
        return Ok(None);
    }
    let stem = format!("meta-{}-mu-{}", task.name, learned.columns().0);
    let table = data_table(&dir.join("figures").join("data").join(format!("{stem}.csv")), &rows)?;
    let symbol = learned.symbol();
    let (y_label, what) = match learned {
        MetaParam::Lambda => ("μ_λ (λ)".to_string(), "μ_λ"),
        MetaParam::Alpha => ("μ_α (ln α)".to_string(), "μ_α"),
    };
    let x_label = if task.name == "crawler" { "step" } else { "episode" };
    LineFigure::new("end", "mu")
        .series("series")
        .series_label(&format!("{symbol} by"))
        .panels("panel")
        .band(Band::Columns { low: "mu_low".into(), high: "mu_high".into() })
        .title(&format!("{}: {what} over time", task.title))
        .subtitle("mean over runs of the Gaussian's μ at the end of each bin; bands: ±1.96 s.e.")
        .x_label(x_label)
        .y_label(&y_label)
        .draw(&table, &dir.join("figures").join(&stem))?;
    Ok(Some(Figure {
        png: format!("figures/{stem}.png"),
        caption: format!("{}: {what} of the one-Gaussian variants (global, segment) over time.", task.title),
    }))
}

/// Heat maps of the learned λ(s) and α(s) under rec-local on the robot grid.
fn heat_maps(dir: &Path, task: &TaskSetup) -> Result<Vec<Figure>, MetaError> {
    let task_dir = dir.join(&task.name);
    let mut figures = Vec::new();
    for learned in [MetaParam::Lambda, MetaParam::Alpha] {
        let states = ResultsTable::read(task_dir.join(learned.parts().0.name()).join("states.csv"))?;
        let (_, control_column) = learned.columns();
        let mut local = states.filter(control_column, "rec-local")?;
        if local.is_empty() {
            continue;
        }
        if learned == MetaParam::Lambda {
            let alphas = local.distinct("alpha")?;
            local = local.filter("alpha", alphas.last().expect("non-empty"))?;
        }
        for advantage in local.distinct("advantage")? {
            let here = local.filter("advantage", &advantage)?;
            let mut values = vec![f64::NAN; 25];
            for r in 0..here.len() {
                let s: usize = here.number(r, "state")? as usize;
                let m = here.number(r, learned.mu_column())?;
                if s < values.len() {
                    values[s] = if learned == MetaParam::Alpha { m.exp() } else { m };
                }
            }
            let (name, value) = match learned {
                MetaParam::Lambda => ("lambda", "μ_λ(s)"),
                MetaParam::Alpha => ("alpha", "e^μ_α(s)"),
            };
            let alpha_note =
                if learned == MetaParam::Lambda { format!(", α = {}", here.text(0, "alpha")?) } else { String::new() };
            let labels = HeatMapLabels {
                title: format!("Robot: learned {} per state (rec-local, {advantage}{alpha_note})", learned.symbol()),
                value: value.into(),
                rows: "row (leg joint)".into(),
                cols: "column (arm joint)".into(),
            };
            let stem = format!("meta-{}-{name}-map-{advantage}", task.name);
            heatmap(&values, 5, 5, &labels, &dir.join("figures").join(&stem))?;
            figures.push(Figure {
                png: format!("figures/{stem}.png"),
                caption: format!(
                    "Heat map: the learned {} of each state at the end of the runs (mean over runs; rec-local, {advantage} advantage{alpha_note}).",
                    learned.symbol()
                ),
            });
        }
    }
    Ok(figures)
}

/// Everything the report says about one task.
struct TaskResults {
    lambda: Vec<GridComparison>,
    alpha: Vec<GridComparison>,
    reference: JointReference,
    joint: Vec<JointComparison>,
    scale: Vec<ScaleCheck>,
    figures: Vec<Figure>,
}

fn task_results(dir: &Path, task: &TaskSetup) -> Result<TaskResults, MetaError> {
    let task_dir = dir.join(&task.name);
    let fixed = ResultsTable::summary(task_dir.join(Part::JointFixed.name()))?;
    let reference = joint_reference(&fixed, &task.random_value)?;
    let mut figures = vec![grid_figure(dir, task, MetaParam::Lambda)?, grid_figure(dir, task, MetaParam::Alpha)?];
    for learned in [MetaParam::Lambda, MetaParam::Alpha] {
        figures.extend(mu_figure(dir, task, learned)?);
    }
    if task.name == "crawler" {
        figures.extend(heat_maps(dir, task)?);
    }
    Ok(TaskResults {
        lambda: learned_goal(&task_dir, MetaParam::Lambda)?,
        alpha: learned_goal(&task_dir, MetaParam::Alpha)?,
        joint: joint_goals(&task_dir, &reference)?,
        scale: scale_checks(&task_dir, task, &reference)?,
        reference,
        figures,
    })
}

fn count(verdicts: impl IntoIterator<Item = GoalVerdict>) -> (usize, usize, usize, usize) {
    let (mut met, mut not, mut open, mut n) = (0, 0, 0, 0);
    for v in verdicts {
        n += 1;
        match v {
            GoalVerdict::Met => met += 1,
            GoalVerdict::NotMet => not += 1,
            GoalVerdict::NotResolved => open += 1,
        }
    }
    (met, not, open, n)
}

fn tally(verdicts: impl IntoIterator<Item = GoalVerdict>) -> String {
    let (met, not, open, n) = count(verdicts);
    format!("met in {met} of {n} settings, not met in {not}, not resolved in {open}")
}

/// Which variant works: per group (α, advantage), the variants by mean,
/// best first, and whether the best beats the next beyond chance.
fn variant_ranking(rows: &[GridComparison]) -> Vec<String> {
    let mut groups: Vec<&str> = Vec::new();
    for r in rows {
        if !groups.contains(&r.group.as_str()) {
            groups.push(&r.group);
        }
    }
    groups
        .iter()
        .map(|g| {
            let mut here: Vec<&GridComparison> = rows.iter().filter(|r| r.group == *g).collect();
            here.sort_by(|a, b| b.rec.mean.total_cmp(&a.rec.mean));
            let order = here.iter().map(|r| format!("{} {}", r.variant, r.rec)).collect::<Vec<_>>().join(" > ");
            let margin = match here.as_slice() {
                [first, second, ..] => {
                    let d = compare(first.rec, second.rec);
                    let beyond = if d.z() > Z_CRITICAL { "beyond chance" } else { "within noise" };
                    format!(" ({} ahead of {} {beyond}, z = {:.1})", first.variant, second.variant, d.z())
                }
                _ => String::new(),
            };
            format!("- {g}: {order}{margin}")
        })
        .collect()
}

fn grid_table(md: &mut String, rows: &[GridComparison], symbol: &str) {
    let _ = writeln!(
        md,
        "| setting | REC | best fixed {symbol} | median fixed | worst fixed | REC − best (z) | G1 |\n|---|---|---|---|---|---|---|"
    );
    for c in rows {
        let d = compare(c.rec, c.best.point);
        let _ = writeln!(
            md,
            "| {} | {} | {symbol} = {}: {} | {symbol} = {}: {} | {symbol} = {}: {} | {} ({:.1}) | **{}** |",
            c.setting,
            c.rec,
            c.best.value,
            c.best.point,
            c.median.value,
            c.median.point,
            c.worst.value,
            c.worst.point,
            significant(d.delta, Notation::Fixed),
            d.z(),
            c.verdict
        );
    }
}

/// The summed wall times of every cell of every part, from their timing
/// files (a resumed run keeps the time of the cell's computation).
fn compute_seconds(dir: &Path, setup: &MetaSetup) -> f64 {
    let mut total = 0.0;
    for task in &setup.tasks {
        for part in &task.parts {
            let file = dir.join(&task.name).join(&part.dir).join(rec_lambda_sweep::driver::TIMING_FILE);
            let timing: Option<rec_lambda_sweep::driver::Timing> =
                fs::read_to_string(&file).ok().and_then(|t| serde_json::from_str(&t).ok());
            total += timing.map_or(0.0, |t| t.cells.iter().map(|c| c.seconds).sum());
        }
    }
    total
}

/// μ_λ of the per-episode variant early and late in the runs, under each
/// advantage: how fast the raw advantage throws μ to a bound.
fn early_mu(task_dir: &Path) -> Result<Vec<String>, MetaError> {
    let curves = ResultsTable::curves(task_dir.join(Part::LambdaRec.name()))?;
    let global = curves.filter("lambda_control", "rec-global")?;
    if global.is_empty() {
        return Ok(Vec::new());
    }
    let last = global.distinct("end")?.last().cloned().unwrap_or_default();
    let mut lines = Vec::new();
    for advantage in global.distinct("advantage")? {
        let here = global.filter("advantage", &advantage)?;
        let mut cells = Vec::new();
        for end in ["1", "2", "5", "20", last.as_str()] {
            let at = here.filter("end", end)?;
            if at.is_empty() {
                continue;
            }
            let p = Point { mean: at.number(0, "mu_lambda")?, sem: at.number(0, "mu_lambda_sem")? };
            cells.push(format!("episode {end}: {p}"));
        }
        lines.push(format!("| {advantage} | {} |", cells.join(" · ")));
    }
    Ok(lines)
}

/// Draws the figures and writes `<dir>/report.md` for the meta reproduction
/// in `dir`; returns the report's path.
///
/// # Errors
///
/// A part's results are missing or incomplete, a figure cannot be drawn, or
/// the report cannot be written.
pub fn write_report(dir: &Path, setup: &MetaSetup) -> Result<PathBuf, MetaError> {
    let results: Vec<(&TaskSetup, TaskResults)> =
        setup.tasks.iter().map(|t| task_results(dir, t).map(|r| (t, r))).collect::<Result<_, _>>()?;
    let mut md = String::new();
    let _ = writeln!(md, "# Beyond the paper: REC learns λ and α\n");
    let _ = writeln!(
        md,
        "Made by `{}` (rec-lambda {}) on {} threads; the cells' computations took {:.0} s summed over \
         cells (whenever computed; this invocation took {:.1} s). The paper leaves the meta-learning of λ and \
         α open; docs/MODEL.md §7 defines what is learned here and how.\n",
        setup.command,
        env!("CARGO_PKG_VERSION"),
        setup.threads,
        compute_seconds(dir, setup),
        setup.wall_time_seconds,
    );
    // The headline, from the verdicts.
    let all = |f: &dyn Fn(&TaskResults) -> Vec<GoalVerdict>| results.iter().flat_map(|(_, r)| f(r)).collect::<Vec<_>>();
    let _ = writeln!(
        md,
        "In short: learned λ (G1) is {}; learned α (G1) is {}; learning all three at once (G2, normalised score ≥ 0.9) is {}{}.\n",
        tally(all(&|r| r.lambda.iter().map(|c| c.verdict).collect())),
        tally(all(&|r| r.alpha.iter().map(|c| c.verdict).collect())),
        tally(all(&|r| r.joint.iter().map(|c| c.verdict).collect())),
        {
            let scale = all(&|r| r.scale.iter().filter(|s| s.advantage == "normalized").map(|s| s.verdict.0).collect());
            if scale.is_empty() {
                String::new()
            } else {
                format!("; the normalised advantage's scale invariance (G4) is {}", tally(scale))
            }
        }
    );
    let _ = writeln!(md, "## Goals and their tests (stated before the numbers)\n");
    let _ = writeln!(
        md,
        "- **G1** (learned λ, learned α): REC at least the median fixed value of the grid, and within 2 combined \
         standard errors of the best fixed value in hindsight, or better. *Not met* if REC is more than \
         2·√(s.e.² + s.e.²) below the best, or below the median beyond chance (z < −1.96); *met* otherwise if \
         REC's mean is at least the median's; *not resolved* otherwise.\n\
         - **G2** (all three learned, from untuned priors): the normalised score (x − random)/(best fixed − random) \
         at least 0.9, where *best fixed* is the best cell of the fixed grid of (exploration parameter, λ, α) and \
         *random* the uniformly random policy (ε = 1, averaged over its cells). Tested on x − (0.9·best + 0.1·random): \
         *met* if above 0 beyond chance (z > 1.96), *not met* if below beyond chance, *not resolved* otherwise.\n\
         - **G4** (normalised advantage): rewards × 0.01, × 1 and × 100 give the same normalised score within \
         noise: *not met* if any two differ beyond chance (|z| > 1.96), *met* otherwise. The raw advantage is \
         shown beside it.\n\n\
         All comparisons are z-tests on differences of means over independent runs (each cell has its own \
         random streams), as in the paper-claim reports. The best fixed value is chosen in hindsight, on the \
         same runs, which favours it."
    );
    for (task, r) in &results {
        let _ = writeln!(md, "\n## {}\n", task.title);
        let _ = writeln!(md, "### Learned λ against fixed λ (G1)\n");
        grid_table(&mut md, &r.lambda, "λ");
        let _ =
            writeln!(md, "\nWhich variant works for λ here, by mean:\n\n{}\n", variant_ranking(&r.lambda).join("\n"));
        let early = early_mu(&dir.join(&task.name))?;
        if !early.is_empty() {
            let _ = writeln!(
                md,
                "μ_λ of rec-global (mean over runs ± s.e.; its bounds are 0 and 1): a mean between the bounds with \
                 a large s.e. early on is runs thrown to either bound.\n\n| advantage | μ_λ |\n|---|---|\n{}\n",
                early.join("\n")
            );
        }
        let _ = writeln!(md, "### Learned α against fixed α (G1)\n");
        grid_table(&mut md, &r.alpha, "α");
        let _ =
            writeln!(md, "\nWhich variant works for α here, by mean:\n\n{}\n", variant_ranking(&r.alpha).join("\n"));
        let _ = writeln!(md, "### All three learned (G2)\n");
        let (value, lambda, alpha) = &r.reference.best_cell;
        let _ = writeln!(
            md,
            "Best fixed cell: exploration value {value}, λ = {lambda}, α = {alpha}: {}. Uniformly random policy: {}.\n",
            r.reference.best, r.reference.random
        );
        let _ = writeln!(md, "| setting | REC | normalised score | G2 |\n|---|---|---|---|");
        for j in &r.joint {
            let _ = writeln!(md, "| {} | {} | {} | **{}** |", j.setting, j.rec, j.score, j.verdict);
        }
        let _ = writeln!(md);
        if !r.scale.is_empty() {
            let _ = writeln!(md, "\n### Reward scale (G4)\n");
            if let Some((l, a)) = &task.scale_cell {
                let _ = writeln!(
                    md,
                    "The joint cell with λ by {l} and α by {a}, with every reward multiplied by a factor; best fixed \
                     cell and random policy rerun at each factor.\n"
                );
            }
            let _ = writeln!(
                md,
                "| advantage | factor | REC | best fixed | random | normalised score |\n|---|---|---|---|---|---|"
            );
            for s in &r.scale {
                for (factor, x, best, random, score) in &s.scores {
                    let _ = writeln!(md, "| {} | × {factor} | {x} | {best} | {random} | {score} |", s.advantage);
                }
            }
            for s in &r.scale {
                let _ = writeln!(
                    md,
                    "\n{} advantage: the largest difference between two factors' scores is |z| = {:.1}: same within noise **{}**.",
                    s.advantage,
                    s.verdict.1,
                    if s.verdict.0 == GoalVerdict::Met { "yes" } else { "no" }
                );
            }
            let _ = writeln!(md);
        }
        let _ = writeln!(md, "### Figures\n");
        for f in &r.figures {
            let _ = writeln!(md, "![{}]({})\n\n*{}*\n", f.caption, f.png, f.caption);
        }
    }
    let _ = writeln!(md, "## Setup\n");
    for task in &setup.tasks {
        let _ =
            writeln!(md, "### {}\n\nThe shipped file as run:\n\n```toml\n{}```\n", task.title, task.experiment_toml);
        let _ = writeln!(md, "Each part is this file with these changes (`rec-lambda run FILE --set …` runs one):\n");
        let _ = writeln!(md, "| directory | what | keys removed | `--set` |\n|---|---|---|---|");
        for p in &task.parts {
            let set = p.changes.iter().map(|c| format!("`{c}`")).collect::<Vec<_>>().join(" ");
            let _ = writeln!(md, "| {}/{} | {} | {} | {set} |", task.name, p.dir, p.description, p.removed.join(", "));
        }
        let _ = writeln!(md);
    }
    let path = dir.join("report.md");
    fs::write(&path, md).map_err(|source| MetaError::Write { path: path.clone(), source })?;
    Ok(path)
}
