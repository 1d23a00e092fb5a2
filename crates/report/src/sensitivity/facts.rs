//! The facts of a sensitivity report, computed from the result files: each
//! variant's outcome on each figure, the claims over the variants, the
//! robot's levels and replayed steps, REC against the fixed grids.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

use rec_lambda::control::RecParams;
use rec_lambda::env::{RewardModel, TwoGoalSettings};
use rec_lambda::experiment::PolicyKind;
use rec_lambda_sweep::schema::{CI95_HIGH, CI95_LOW, END, MEAN, RUNS, SEM, t_975};

use super::diagnose::{Diagnosis, StateTally};
use super::layout::{Layout, Plan};
use super::variants::{Choice, Variant};
use crate::claims::{Claim, Verdict, compare};
use crate::manifest::{MANIFEST_FILE, Manifest};
use crate::paper::{self, FixedComparison, FixedValue, Paper, ReportError};
use crate::results::{ResultsError, ResultsTable};
use rec_lambda_sweep::output::SUMMARY_FILE;

/// The crawling robot's best average reward per step (MODEL.md §4.1), the
/// core's.
pub(super) const ROBOT_OPTIMUM: f64 = RewardModel::MEASURED_BEST_AVERAGE_REWARD;
/// A uniformly random policy's expected reward per step on the robot
/// (MODEL.md §4.1: the model's 100 entries sum to 0).
pub(super) const ROBOT_RANDOM: f64 = 0.0;

/// The two-goal car's shortest episodes to each goal (MODEL.md §4.3): the
/// right goal in 102 steps, the left in 86.
const CAR_RIGHT_STEPS: f64 = 102.0;
const CAR_LEFT_STEPS: f64 = 86.0;

/// One variant's results on one figure.
pub(super) struct Outcome<'a> {
    pub(super) variant: &'a Variant,
    pub(super) rec_dir: PathBuf,
    pub(super) fixed: Vec<(PolicyKind, PathBuf)>,
    pub(super) claims: Vec<Claim>,
    pub(super) summary: ResultsTable,
    pub(super) comparisons: Vec<FixedComparison>,
    pub(super) random: Option<ResultsTable>,
    /// `None` where the REC directory has no `manifest.json` (results made
    /// by hand, as the tests' synthetic ones): the core's defaults then
    /// stand in for the settings it would give.
    pub(super) manifest: Option<Manifest>,
}

impl Outcome<'_> {
    /// The verdict of the claim `id`, if it was checked.
    pub(super) fn verdict(&self, id: &str) -> Option<Verdict> {
        self.claims.iter().find(|c| c.id == id).map(|c| c.verdict)
    }

    /// The claim `id`, if it was checked.
    pub(super) fn claim(&self, id: &str) -> Option<&Claim> {
        self.claims.iter().find(|c| c.id == id)
    }
}

/// The robot's replayed cells (`diagnosis.json`), none if the run made none.
pub(super) fn diagnosis(layout: &Layout) -> Result<Vec<Diagnosis>, ReportError> {
    let path = layout.diagnosis_file();
    if !path.exists() {
        return Ok(Vec::new());
    }
    let text = fs::read_to_string(&path).map_err(|source| ReportError::Read { path: path.clone(), source })?;
    serde_json::from_str(&text).map_err(|e| ReportError::Read { path, source: std::io::Error::other(e.to_string()) })
}

/// Every variant's outcome on `paper`, in the plan's order, read back
/// and checked.
pub(super) fn outcomes<'a>(layout: &Layout, plan: &'a Plan, paper: Paper) -> Result<Vec<Outcome<'a>>, ReportError> {
    let mut all = Vec::new();
    for variant in plan.variants.iter().filter(|v| v.applies_to(paper)) {
        let rec = layout.rec_dir(paper, variant);
        let fixed = layout.fixed_dirs(paper, variant);
        let fixed_paths: Vec<PathBuf> = fixed.iter().map(|(_, d)| d.clone()).collect();
        let claims = paper::check_claims_in(&rec, &fixed_paths, paper)?;
        let summary = ResultsTable::summary(&rec)?;
        let comparisons = paper::fixed_comparisons(&summary, &fixed)?;
        let random_dir = layout.random_dir(paper, variant);
        let random =
            if random_dir.join(SUMMARY_FILE).exists() { Some(ResultsTable::summary(&random_dir)?) } else { None };
        let manifest = if rec.join(MANIFEST_FILE).exists() { Some(Manifest::read(&rec)?) } else { None };
        all.push(Outcome { variant, rec_dir: rec, fixed, claims, summary, comparisons, random, manifest });
    }
    Ok(all)
}

/// One row of a summary.
#[derive(Debug, Clone)]
pub(super) struct Row {
    pub(super) policy: PolicyKind,
    pub(super) alpha: f64,
    /// The fixed parameter value (fixed sweeps only).
    pub(super) value: Option<f64>,
    pub(super) lambda: f64,
    pub(super) mean: f64,
    pub(super) low: f64,
    pub(super) high: f64,
    pub(super) runs: f64,
    pub(super) right: Option<f64>,
}

/// The rows of a summary.
pub(super) fn rows(table: &ResultsTable) -> Result<Vec<Row>, ResultsError> {
    (0..table.len())
        .map(|r| {
            Ok(Row {
                policy: table.policy(r)?,
                alpha: table.number(r, "alpha")?,
                value: if table.has_column("value") { Some(table.number(r, "value")?) } else { None },
                lambda: table.number(r, "lambda")?,
                mean: table.number(r, MEAN)?,
                low: table.number(r, CI95_LOW)?,
                high: table.number(r, CI95_HIGH)?,
                runs: table.number(r, RUNS)?,
                right: if table.has_column("right_goal_rate") {
                    Some(table.number(r, "right_goal_rate")?)
                } else {
                    None
                },
            })
        })
        .collect()
}

/// The row of the highest mean.
pub(super) fn best(rows: &[Row]) -> Option<&Row> {
    rows.iter().max_by(|a, b| a.mean.total_cmp(&b.mean))
}

/// The row of the lowest mean.
pub(super) fn worst(rows: &[Row]) -> Option<&Row> {
    rows.iter().min_by(|a, b| a.mean.total_cmp(&b.mean))
}

/// One claim over the variants.
pub(super) struct ClaimSummary {
    pub(super) statement: String,
    pub(super) baseline: Option<Verdict>,
    pub(super) applicable: usize,
    pub(super) agrees: usize,
    pub(super) same: usize,
    /// Variants whose verdict differs from the baseline's: (label, choice, verdict).
    pub(super) changed: Vec<(String, Choice, Verdict)>,
}

impl ClaimSummary {
    pub(super) fn new(claim: &Claim, row: &[Option<Verdict>], variants: &[Variant]) -> Self {
        let baseline = variants.iter().zip(row).find(|(v, _)| v.is_baseline()).and_then(|(_, v)| *v);
        let mut summary = ClaimSummary {
            statement: claim.statement.to_string(),
            baseline,
            applicable: 0,
            agrees: 0,
            same: 0,
            changed: Vec::new(),
        };
        for (variant, verdict) in variants.iter().zip(row) {
            let Some(verdict) = *verdict else { continue };
            summary.applicable += 1;
            if verdict == Verdict::Agrees {
                summary.agrees += 1;
            }
            if Some(verdict) == baseline {
                summary.same += 1;
            } else {
                summary.changed.push((variant.label.clone(), variant.choice, verdict));
            }
        }
        summary
    }

    pub(super) fn choices(&self) -> BTreeSet<Choice> {
        self.changed.iter().map(|(_, choice, _)| *choice).collect()
    }
}

/// The run length of an outcome, from its curves' last bin.
pub(super) fn run_length(rec_dir: &Path) -> Result<f64, ResultsError> {
    let curves = ResultsTable::curves(rec_dir)?;
    let mut last = 0.0_f64;
    for r in 0..curves.len() {
        last = last.max(curves.number(r, END)?);
    }
    Ok(last)
}

/// The rows of `table` of one (policy, α, λ), compared as numbers.
pub(super) fn rows_at(
    table: &ResultsTable,
    policy: PolicyKind,
    alpha: f64,
    lambda: f64,
) -> Result<Vec<usize>, ResultsError> {
    let mut found = Vec::new();
    for r in 0..table.len() {
        if table.policy(r)? == policy && table.number(r, "alpha")? == alpha && table.number(r, "lambda")? == lambda {
            found.push(r);
        }
    }
    Ok(found)
}

/// A curve point: its mean and the half-width of its 95% interval.
type Band = (f64, f64);

/// The first and last bin of a learning curve.
pub(super) fn curve_ends(
    curves: &ResultsTable,
    policy: PolicyKind,
    alpha: f64,
    lambda: f64,
    runs: f64,
) -> Result<Option<(Band, Band)>, ResultsError> {
    let mut points = Vec::new();
    for r in rows_at(curves, policy, alpha, lambda)? {
        points.push((curves.number(r, END)?, curves.number(r, MEAN)?, curves.number(r, SEM)?));
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let t = t_975(runs as u64);
    Ok(match (points.first(), points.last()) {
        (Some(first), Some(last)) => Some(((first.1, t * first.2), (last.1, t * last.2))),
        _ => None,
    })
}

/// REC's start μ₀ and θ bounds for `policy`: those of the manifest's first
/// REC cell of `policy`, else the core's defaults for its scale (MODEL.md
/// §3.3).
pub(super) fn rec_start(manifest: Option<&Manifest>, policy: PolicyKind) -> (f64, f64, f64) {
    let cells = manifest.into_iter().flat_map(|m| &m.cells);
    let rec = cells
        .filter(|cell| cell.spec.policy.kind == policy)
        .find_map(|cell| cell.spec.control.rec().copied())
        // The step size is not read here.
        .unwrap_or_else(|| RecParams::defaults(policy.scale(), f64::NAN));
    (rec.mu_init, rec.bounds.theta_min, rec.bounds.theta_max)
}

/// μ(s) at the end of the runs of one cell, in θ space.
pub(super) struct MuStates {
    /// Mean over the states.
    pub(super) mean: f64,
    pub(super) min: f64,
    pub(super) max: f64,
    /// States within 5% of the θ range of μ₀.
    pub(super) near: usize,
    pub(super) states: usize,
}

pub(super) fn mu_states(
    states: &ResultsTable,
    policy: PolicyKind,
    alpha: f64,
    lambda: f64,
    start: (f64, f64, f64),
) -> Result<Option<MuStates>, ResultsError> {
    let mut mus = Vec::new();
    for r in rows_at(states, policy, alpha, lambda)? {
        mus.push(states.number(r, "mu")?);
    }
    if mus.is_empty() {
        return Ok(None);
    }
    let (mu0, low, high) = start;
    Ok(Some(MuStates {
        mean: mus.iter().sum::<f64>() / mus.len() as f64,
        min: mus.iter().copied().fold(f64::INFINITY, f64::min),
        max: mus.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        near: mus.iter().filter(|m| (*m - mu0).abs() < 0.05 * (high - low)).count(),
        states: mus.len(),
    }))
}

/// The α of the robot's slow-learning panel (Figure 2 runs α ∈ {0.1, 1}).
pub(super) const LOW_ALPHA: f64 = 0.1;
pub(super) const HIGH_ALPHA: f64 = 1.0;

/// The smallest and the largest λ of a summary.
pub(super) fn lambda_ends(summary: &ResultsTable) -> Result<(f64, f64), ResultsError> {
    let mut first = f64::INFINITY;
    let mut last = f64::NEG_INFINITY;
    for r in 0..summary.len() {
        let lambda = summary.number(r, "lambda")?;
        first = first.min(lambda);
        last = last.max(lambda);
    }
    Ok((first, last))
}

pub(super) fn best_of<'r>(rows: &[&'r Row]) -> &'r Row {
    rows.iter().copied().max_by(|a, b| a.mean.total_cmp(&b.mean)).expect("a non-empty list")
}

/// The robot's expected reward of a uniformly random move in each arm row
/// (the mean of the model over the row's 5 states × 4 moves).
pub(super) fn uniform_by_row(model: &RewardModel) -> Vec<f64> {
    (0..5)
        .map(|row| {
            (0..5)
                .flat_map(|col| (0..4).map(move |a| (row * 5 + col, a)))
                .map(|(s, a)| model.expected_reward(s, a))
                .sum::<f64>()
                / 20.0
        })
        .collect()
}

/// The sums of a replayed cell.
pub(super) struct Replayed {
    pub(super) steps: u64,
    pub(super) reward: f64,
    pub(super) greedy_steps: u64,
    pub(super) greedy_reward: f64,
}

impl Replayed {
    pub(super) fn of<'t>(tallies: impl IntoIterator<Item = &'t StateTally>) -> Self {
        let mut sum = Replayed { steps: 0, reward: 0.0, greedy_steps: 0, greedy_reward: 0.0 };
        for t in tallies {
            sum.steps += t.steps;
            sum.reward += t.reward;
            sum.greedy_steps += t.greedy_steps;
            sum.greedy_reward += t.greedy_reward;
        }
        sum
    }

    pub(super) fn other_steps(&self) -> u64 {
        self.steps - self.greedy_steps
    }

    pub(super) fn per_greedy(&self) -> f64 {
        self.greedy_reward / self.greedy_steps as f64
    }

    pub(super) fn per_other(&self) -> f64 {
        (self.reward - self.greedy_reward) / self.other_steps() as f64
    }

    pub(super) fn greedy_share(&self) -> f64 {
        self.greedy_steps as f64 / self.steps as f64
    }
}

/// What one replayed REC-local cell shows, for the diagnosis in words.
pub(super) struct CellFacts {
    pub(super) policy: PolicyKind,
    pub(super) mean: f64,
    pub(super) greedy_share: f64,
    pub(super) per_greedy: f64,
    pub(super) per_other: f64,
    pub(super) zero_share: f64,
    /// The most visited state, its share of the steps, and the reward per
    /// greedy step there.
    pub(super) top_state: usize,
    pub(super) top_share: f64,
    pub(super) top_greedy: f64,
    pub(super) top_other: f64,
    /// The exploration parameter the steps used (value space, visit-weighted)
    /// and μ(s) averaged over the states without weights (value space), with
    /// the states near μ₀.
    pub(super) weighted: f64,
    pub(super) over_states: Option<(f64, usize, usize)>,
    pub(super) start: f64,
}

impl CellFacts {
    pub(super) fn of(
        d: &Diagnosis,
        zero: &[bool],
        states: &ResultsTable,
        manifest: Option<&Manifest>,
    ) -> Result<Self, ResultsError> {
        let all = Replayed::of(&d.states);
        let zero_steps: u64 = d.states.iter().zip(zero).filter(|(_, z)| **z).map(|(t, _)| t.steps).sum();
        let (top_state, top) =
            d.states.iter().enumerate().max_by_key(|(_, t)| t.steps).expect("a replayed cell has states");
        let start = rec_start(manifest, d.policy);
        let over_states = mu_states(states, d.policy, d.alpha, d.lambda, start)?
            .map(|m| (d.policy.scale().value(m.mean), m.near, m.states));
        Ok(CellFacts {
            policy: d.policy,
            mean: all.reward / all.steps as f64,
            greedy_share: all.greedy_share(),
            per_greedy: all.per_greedy(),
            per_other: all.per_other(),
            zero_share: zero_steps as f64 / all.steps as f64,
            top_state,
            top_share: top.steps as f64 / all.steps as f64,
            top_greedy: top.greedy_reward / top.greedy_steps.max(1) as f64,
            top_other: (top.reward - top.greedy_reward) / (top.steps - top.greedy_steps).max(1) as f64,
            weighted: d.policy.scale().value(d.mean_theta),
            over_states,
            start: d.policy.scale().value(start.0),
        })
    }
}

/// The two-goal car's optimum return under a manifest's task settings (the
/// core's defaults without one): the better of the shortest episode to
/// either goal (MODEL.md §4.3).
pub(super) fn car_optimum(manifest: Option<&Manifest>) -> f64 {
    let defaults = TwoGoalSettings::default();
    let settings = manifest.and_then(Manifest::two_goal_settings).unwrap_or(&defaults);
    let step = settings.step_reward;
    (settings.right_goal_reward + CAR_RIGHT_STEPS * step).max(settings.left_goal_reward + CAR_LEFT_STEPS * step)
}

/// Wins, ties and losses of REC against one pick of the fixed grid.
#[derive(Default, Clone, Copy)]
pub(super) struct Tally {
    pub(super) wins: usize,
    pub(super) ties: usize,
    pub(super) losses: usize,
}

impl Tally {
    pub(super) fn of(comparisons: &[FixedComparison], pick: impl Fn(&FixedComparison) -> &FixedValue) -> Self {
        let mut tally = Tally::default();
        for c in comparisons {
            match compare(c.rec, pick(c).point).verdict() {
                Verdict::Agrees => tally.wins += 1,
                Verdict::NotResolved => tally.ties += 1,
                Verdict::Disagrees => tally.losses += 1,
            }
        }
        tally
    }

    pub(super) fn add(&mut self, other: Tally) {
        self.wins += other.wins;
        self.ties += other.ties;
        self.losses += other.losses;
    }

    pub(super) fn total(&self) -> usize {
        self.wins + self.ties + self.losses
    }
}

/// The picks of the fixed grid REC is compared with: best, median, worst.
pub(super) const PICKS: [fn(&FixedComparison) -> &FixedValue; 3] = [|c| &c.best, |c| &c.median, |c| &c.worst];

/// REC's wins / ties / losses against the best, median and worst fixed
/// value: in the baselines of both tasks, and over all variants.
pub(super) fn fixed_totals(robot: &[Outcome<'_>], car: &[Outcome<'_>]) -> ([Tally; 3], [Tally; 3]) {
    let mut totals = [Tally::default(); 3];
    let mut baseline_totals = [Tally::default(); 3];
    for o in robot.iter().chain(car) {
        let tallies = PICKS.map(|pick| Tally::of(&o.comparisons, pick));
        for (total, t) in totals.iter_mut().zip(tallies) {
            total.add(t);
        }
        if o.variant.is_baseline() {
            for (total, t) in baseline_totals.iter_mut().zip(tallies) {
                total.add(t);
            }
        }
    }
    (baseline_totals, totals)
}
