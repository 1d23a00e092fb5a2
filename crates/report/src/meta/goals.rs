//! The goals of the meta reproduction and their tests, stated before the
//! numbers: G1 ([`grid_comparison`]: learned against a fixed grid), G2
//! ([`joint_goal`]: all three learned, by the normalised score) and G4
//! ([`scale_goal`]: the same score at every reward scale), applied to a
//! task's summaries.

use std::path::Path;

use rec_lambda::experiment::MetaParam;

use super::error::MetaError;
use super::plan::{Compared, MetaExperiment, TaskSetup, scale_dir};
use crate::claims::{Point, Z_CRITICAL, compare};
use crate::results::{ResultsTable, same_value};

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
pub(super) fn row_where(table: &ResultsTable, conditions: &[(&str, &str)]) -> Result<Point, MetaError> {
    point(&matching(table, conditions)?, 0)
}

fn point(table: &ResultsTable, row: usize) -> Result<Point, MetaError> {
    Ok(Point { mean: table.number(row, "mean")?, sem: table.number(row, "sem")? })
}

/// The grid of `table` over `column`, for the rows matching `conditions`.
pub(super) fn grid(
    table: &ResultsTable,
    column: &str,
    conditions: &[(&str, &str)],
) -> Result<Vec<GridValue>, MetaError> {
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

/// G1 for `learned` on one task: every (α panel for λ, advantage, variant).
pub(super) fn learned_goal(task_dir: &Path, learned: MetaParam) -> Result<Vec<GridComparison>, MetaError> {
    let (rec_experiment, fixed_experiment) = learned.experiments();
    let rec = ResultsTable::summary(task_dir.join(rec_experiment.name()))?;
    let fixed = ResultsTable::summary(task_dir.join(fixed_experiment.name()))?;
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

/// G2 for every joint REC cell of one task against the joint grid's
/// `reference`.
pub(super) fn joint_goals(task_dir: &Path, reference: &JointReference) -> Result<Vec<JointComparison>, MetaError> {
    let rec = ResultsTable::summary(task_dir.join(MetaExperiment::JointRec.name()))?;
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

/// G4 on one task, per advantage: the joint cell [`TaskSetup::scale_cell`]
/// at every reward factor (none if the task has no scale check).
pub(super) fn scale_checks(
    task_dir: &Path,
    task: &TaskSetup,
    reference: &JointReference,
) -> Result<Vec<ScaleCheck>, MetaError> {
    let Some((lambda, alpha)) = &task.scale_cell else { return Ok(Vec::new()) };
    let joint = ResultsTable::summary(task_dir.join(MetaExperiment::JointRec.name()))?;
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
