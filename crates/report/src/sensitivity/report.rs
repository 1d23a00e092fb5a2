//! `report.md` of a sensitivity run: the verdict matrix, the absolute
//! levels, the α = 0.1 question, and REC against the best, median and worst
//! fixed value, all read back from the result files.

use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use rec_lambda::env::RewardModel;
use rec_lambda::experiment::PolicyKind;
use rec_lambda::policy::ParameterScale;
use rec_lambda_sweep::schema::{CI95_HIGH, CI95_LOW, END, MEAN, Notation, RUNS, SEM, significant, t_975};

use super::matrix::{MATRIX_STEM, VerdictMatrix, draw_matrix};
use super::{CellKind, Choice, Diagnosis, Layout, Plan, Profile, StateTally, Variant};
use crate::claims::{Claim, Verdict, compare};
use crate::paper::{self, FixedComparison, FixedValue, Paper, ReportError};
use crate::results::{ResultsError, ResultsTable};

/// The sensitivity directory's name under a `reproduce` base directory.
pub const SENSITIVITY_DIR: &str = "sensitivity";

/// The crawling robot's best average reward per step (MODEL.md §4.1).
const ROBOT_OPTIMUM: f64 = 5.75;
/// A uniformly random policy's expected reward per step on the robot
/// (MODEL.md §4.1: the model's 100 entries sum to 0).
const ROBOT_RANDOM: f64 = 0.0;
/// The robot's states: 5 × 5 arm positions (MODEL.md §4.1).
const ROBOT_STATES: usize = 25;
/// The two-goal car's shortest episodes to each goal (MODEL.md §4.3): the
/// right goal in 102 steps, the left in 86.
const CAR_RIGHT_STEPS: f64 = 102.0;
const CAR_LEFT_STEPS: f64 = 86.0;

/// `x` to three significant digits.
fn sig(x: f64) -> String {
    significant(x, Notation::Fixed)
}

/// `mean [low, high]`.
fn interval(mean: f64, low: f64, high: f64) -> String {
    format!("{} [{}, {}]", sig(mean), sig(low), sig(high))
}

/// A verdict's mark in the Markdown tables.
fn mark(verdict: Option<Verdict>) -> &'static str {
    match verdict {
        Some(Verdict::Agrees) => "✓",
        Some(Verdict::Disagrees) => "✗",
        Some(Verdict::NotResolved) => "?",
        None => "–",
    }
}

fn short_verdict(verdict: Verdict) -> &'static str {
    match verdict {
        Verdict::Agrees => "agrees",
        Verdict::Disagrees => "disagrees",
        Verdict::NotResolved => "not resolved",
    }
}

/// One variant's results on one figure.
struct Outcome<'a> {
    variant: &'a Variant,
    rec_dir: PathBuf,
    fixed: Vec<(PolicyKind, PathBuf)>,
    claims: Vec<Claim>,
    summary: ResultsTable,
    comparisons: Vec<FixedComparison>,
    random: Option<ResultsTable>,
    manifest: serde_json::Value,
}

impl Outcome<'_> {
    fn verdict(&self, id: &str) -> Option<Verdict> {
        self.claims.iter().find(|c| c.id == id).map(|c| c.verdict)
    }

    fn claim(&self, id: &str) -> Option<&Claim> {
        self.claims.iter().find(|c| c.id == id)
    }
}

fn read_json(path: &Path) -> Result<serde_json::Value, ReportError> {
    let text = fs::read_to_string(path).map_err(|source| ReportError::Read { path: path.into(), source })?;
    serde_json::from_str(&text)
        .map_err(|e| ReportError::Read { path: path.into(), source: std::io::Error::other(e.to_string()) })
}

fn outcomes<'a>(layout: &Layout, plan: &'a Plan, paper: Paper) -> Result<Vec<Outcome<'a>>, ReportError> {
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
            if random_dir.join("summary.csv").exists() { Some(ResultsTable::summary(&random_dir)?) } else { None };
        let manifest_path = rec.join("manifest.json");
        let manifest = if manifest_path.exists() { read_json(&manifest_path)? } else { serde_json::Value::Null };
        all.push(Outcome { variant, rec_dir: rec, fixed, claims, summary, comparisons, random, manifest });
    }
    Ok(all)
}

/// One row of a summary.
#[derive(Debug, Clone)]
struct Row {
    policy: PolicyKind,
    alpha: f64,
    /// The fixed parameter value (fixed sweeps only).
    value: Option<f64>,
    lambda: f64,
    mean: f64,
    low: f64,
    high: f64,
    runs: f64,
    right: Option<f64>,
}

fn rows(table: &ResultsTable) -> Result<Vec<Row>, ResultsError> {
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

impl Row {
    fn interval(&self) -> String {
        interval(self.mean, self.low, self.high)
    }

    fn value_text(&self) -> String {
        self.value.map_or("–".into(), |v| v.to_string())
    }
}

fn best(rows: &[Row]) -> Option<&Row> {
    rows.iter().max_by(|a, b| a.mean.total_cmp(&b.mean))
}

fn worst(rows: &[Row]) -> Option<&Row> {
    rows.iter().min_by(|a, b| a.mean.total_cmp(&b.mean))
}

/// Draws the figures, checks every claim of every variant and writes
/// `root/report.md` (and `root/plan.json`).
///
/// # Errors
///
/// A results file a variant needs is missing or unreadable
/// ([`ReportError::Results`], [`ReportError::Read`]); the figure or the
/// report cannot be written.
pub fn write_report(root: &Path, plan: &Plan) -> Result<PathBuf, ReportError> {
    let layout = Layout::new(root);
    let robot = outcomes(&layout, plan, Paper::Figure2)?;
    let car = outcomes(&layout, plan, Paper::Figure3)?;
    let diagnosis: Vec<Diagnosis> = if layout.diagnosis_file().exists() {
        serde_json::from_value(read_json(&layout.diagnosis_file())?).map_err(|e| ReportError::Read {
            path: layout.diagnosis_file(),
            source: std::io::Error::other(e.to_string()),
        })?
    } else {
        Vec::new()
    };

    // The claims, in the baseline's order, and the matrix.
    let mut claim_rows: Vec<(Paper, Claim)> = Vec::new();
    for (paper, outcomes) in [(Paper::Figure2, &robot), (Paper::Figure3, &car)] {
        if let Some(first) = outcomes.iter().find(|o| o.variant.is_baseline()).or(outcomes.first()) {
            claim_rows.extend(first.claims.iter().map(|c| (paper, c.clone())));
        }
    }
    let of = |paper: Paper| if paper == Paper::Figure2 { &robot } else { &car };
    let verdict_of = |paper: Paper, variant: &Variant, id: &str| -> Option<Verdict> {
        of(paper).iter().find(|o| o.variant.name == variant.name).and_then(|o| o.verdict(id))
    };
    let cells: Vec<Vec<Option<Verdict>>> = claim_rows
        .iter()
        .map(|(paper, claim)| plan.variants.iter().map(|v| verdict_of(*paper, v, claim.id)).collect())
        .collect();
    let summaries: Vec<ClaimSummary> =
        claim_rows.iter().zip(&cells).map(|((_, claim), row)| ClaimSummary::new(claim, row, &plan.variants)).collect();

    let figures_dir = root.join("figures");
    let matrix = VerdictMatrix {
        title: "Which findings survive the choices the paper left open".into(),
        subtitle: format!(
            "claim verdicts under one-at-a-time changes around the shipped defaults ({} profile)",
            plan.profile.name()
        ),
        rows: claim_rows.iter().map(|(_, c)| c.statement.to_string()).collect(),
        columns: plan.variants.iter().map(|v| v.label.clone()).collect(),
        cells: cells.clone(),
        totals: summaries.iter().map(|s| format!("{} of {}", s.agrees, s.applicable)).collect(),
        totals_heading: "agrees in".into(),
    };
    draw_matrix(&matrix, &figures_dir.join(MATRIX_STEM))?;

    let mut md = String::new();
    let _ = writeln!(md, "# Sensitivity of the findings to the choices the paper left open\n");
    let _ = writeln!(md, "{}\n", headline(&summaries, &median_sentence(&robot, &car)));
    let version = robot
        .first()
        .or(car.first())
        .and_then(|o| o.manifest["crate_version"].as_str().map(str::to_string))
        .unwrap_or_else(|| "?".into());
    let time = if plan.invocations > 1 {
        format!(
            "in {:.0} s of wall time over {} invocations (the last {:.0} s, which read {} of the {} variants back \
             from the earlier ones)",
            plan.total_wall_seconds,
            plan.invocations,
            plan.wall_seconds,
            plan.resumed.len(),
            plan.variants.len()
        )
    } else {
        format!("in {:.0} s", plan.wall_seconds)
    };
    let _ = writeln!(
        md,
        "Made by `{}` (rec-lambda {version}, {} profile) {time} on {} threads. Each variant changes one open choice \
         of docs/MODEL.md (marked *ours* there, or read two ways) and reruns the shipped experiment file of each \
         figure it applies to, through the same config reader and the same claim checkers as `rec-lambda \
         reproduce` (the tests of docs/fig2-report.md and docs/fig3-report.md). {}\n",
        plan.command,
        plan.profile.name(),
        plan.threads,
        profile_note(plan.profile),
    );

    let _ = writeln!(md, "## Verdicts: claim × variant\n");
    let _ = writeln!(md, "![The verdict matrix: claims against variants](figures/{MATRIX_STEM}.png)\n");
    let _ = writeln!(
        md,
        "✓ agrees with the paper, ✗ disagrees, ? not resolved at this sample size, – the variant does not apply to \
         the claim's task. *Agrees in* counts ✓ over the variants that apply, the baseline included; *same as \
         baseline* counts verdicts equal to the baseline's.\n"
    );
    let _ = write!(md, "| claim | agrees in | same as baseline |");
    for v in &plan.variants {
        let _ = write!(md, " {} |", v.label);
    }
    let _ = write!(md, "\n|---|---|---|");
    md.push_str(&"---|".repeat(plan.variants.len()));
    md.push('\n');
    for ((_, claim), (summary, row)) in claim_rows.iter().zip(summaries.iter().zip(&cells)) {
        let _ = write!(
            md,
            "| {} | {} of {} | {} of {} |",
            claim.statement, summary.agrees, summary.applicable, summary.same, summary.applicable
        );
        for verdict in row {
            let _ = write!(md, " {} |", mark(*verdict));
        }
        md.push('\n');
    }
    md.push('\n');

    write_variants(&mut md, plan, &layout);
    write_alpha_question(&mut md, &robot, &diagnosis)?;
    write_levels(&mut md, &robot, &car)?;
    write_versus_fixed(&mut md, &robot, &car);
    write_changed_evidence(&mut md, &claim_rows, &summaries, &robot, &car);

    let path = root.join("report.md");
    fs::write(&path, md).map_err(|source| ReportError::Io { path: path.clone(), source })?;
    let plan_path = root.join("plan.json");
    let plan_json = serde_json::to_string_pretty(plan).expect("a plan serialises") + "\n";
    fs::write(&plan_path, plan_json).map_err(|source| ReportError::Io { path: plan_path, source })?;
    Ok(path)
}

fn profile_note(profile: Profile) -> &'static str {
    match profile {
        Profile::Quick => {
            "The quick profile is a smoke test of the code path (a handful of runs per cell): its verdicts say \
             nothing about the paper."
        }
        Profile::Full => {
            "The full profile runs the shipped experiment files with their run lengths and fixed grids, trimmed to \
             fit some forty experiments on 2 shared cores: 500 runs per robot cell (Figure 2: 1000; a run is the \
             same run in a larger experiment, so these are the first 500 of docs/fig2-report.md's) and 30 per \
             two-goal-car cell on the λ grid 0, 0.2, 0.4, 0.5, 0.6, 0.8, 1 (Figure 3: 200 runs, λ = 0, 0.1, …, 1); \
             the car's fixed-parameter sweeps (50 runs) for the baseline only. Fewer runs leave more verdicts *not \
             resolved* than the figures' reports."
        }
    }
}

/// One claim over the variants.
struct ClaimSummary {
    statement: String,
    baseline: Option<Verdict>,
    applicable: usize,
    agrees: usize,
    same: usize,
    /// Variants whose verdict differs from the baseline's: (label, choice, verdict).
    changed: Vec<(String, Choice, Verdict)>,
}

impl ClaimSummary {
    fn new(claim: &Claim, row: &[Option<Verdict>], variants: &[Variant]) -> Self {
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

    fn choices(&self) -> BTreeSet<Choice> {
        self.changed.iter().map(|(_, choice, _)| *choice).collect()
    }
}

/// The first paragraph: which findings are robust, which hinge on one
/// choice, which on several; and REC against the median fixed value.
fn headline(summaries: &[ClaimSummary], median: &str) -> String {
    let baseline = |s: &ClaimSummary| s.baseline.map_or("no baseline verdict", short_verdict);
    let robust: Vec<String> = summaries
        .iter()
        .filter(|s| s.changed.is_empty())
        .map(|s| format!("*{}* ({} in all {})", s.statement, baseline(s), s.applicable))
        .collect();
    let turns = |s: &ClaimSummary| -> String {
        s.changed
            .iter()
            .map(|(label, _, v)| format!("{} with {label}", short_verdict(*v)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let one: Vec<String> = summaries
        .iter()
        .filter(|s| s.choices().len() == 1)
        .map(|s| format!("*{}* ({} in the baseline, {})", s.statement, baseline(s), turns(s)))
        .collect();
    let several: Vec<String> = summaries
        .iter()
        .filter(|s| s.choices().len() > 1)
        .map(|s| {
            format!(
                "*{}* ({} in the baseline and {} of {} variants; agrees in {} of {}; changes with {})",
                s.statement,
                baseline(s),
                s.same,
                s.applicable,
                s.agrees,
                s.applicable,
                s.changed.iter().map(|(label, _, _)| label.as_str()).collect::<Vec<_>>().join(", ")
            )
        })
        .collect();
    // "1 claim hinges", "2 claims hinge".
    let claims = |n: usize, one: &str, many: &str| {
        if n == 1 { format!("1 claim {one}") } else { format!("{n} claims {many}") }
    };
    let mut text = format!("**Headline.** Of the paper's {} claims, ", summaries.len());
    if robust.is_empty() {
        text.push_str("none keeps its verdict under every choice varied here.");
    } else {
        let keep = if robust.len() == 1 { "keeps its" } else { "keep their" };
        let _ = write!(text, "{} {keep} verdict under every choice varied here: {}.", robust.len(), robust.join("; "));
    }
    if !one.is_empty() {
        let _ = write!(text, " {} on one choice: {}.", claims(one.len(), "hinges", "hinge"), one.join("; "));
    }
    if !several.is_empty() {
        let _ = write!(
            text,
            " {} under several choices: {}.",
            claims(several.len(), "changes", "change"),
            several.join("; ")
        );
    }
    let agree_all = summaries.iter().filter(|s| s.applicable > 0 && s.agrees == s.applicable).count();
    let agree_none = summaries.iter().filter(|s| s.agrees == 0).count();
    let _ = write!(
        text,
        " {agree_all} of {} agree with the paper in every variant that applies to them, {agree_none} in none. {median}",
        summaries.len()
    );
    text
}

fn write_variants(md: &mut String, plan: &Plan, layout: &Layout) {
    let _ = writeln!(md, "## The variants\n");
    let _ = writeln!(
        md,
        "Each row changes one choice; everything else is the baseline. Overrides are `--set` settings applied to the \
         figure's shipped experiment file (after the profile's sizes) and, except `rec.*` settings, which no fixed \
         cell reads, to its fixed-parameter sweeps and the random reference; a variant that changes only `rec.*` \
         settings shares the baseline's fixed sweeps. *No fixed sweeps*: the profile runs the task's fixed sweeps \
         for the baseline only, to save time, so the variant has no REC-against-fixed comparison.\n"
    );
    let _ = writeln!(md, "| variant | choice | what changes | robot (fig2) | car (fig3) |\n|---|---|---|---|---|");
    for v in &plan.variants {
        let figure = |paper: Paper| match v.set(paper) {
            None => "–".to_string(),
            Some(set) if set.is_empty() => "(none)".to_string(),
            Some(set) => {
                let shared = if v.shares_fixed(paper) {
                    " (fixed sweeps shared)"
                } else if !plan.profile.fixed_per_variant(paper) {
                    " (no fixed sweeps)"
                } else {
                    ""
                };
                format!("`{}`{shared}", set.join("`, `"))
            }
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} |",
            v.label,
            v.choice.describe(),
            v.description,
            figure(Paper::Figure2),
            figure(Paper::Figure3)
        );
    }
    md.push('\n');
    let _ = writeln!(
        md,
        "Results: `{}/<fig>/<variant>/`.\n",
        layout.root.file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned())
    );
}

/// The run length of an outcome, from its curves' last bin.
fn run_length(rec_dir: &Path) -> Result<f64, ResultsError> {
    let curves = ResultsTable::curves(rec_dir)?;
    let mut last = 0.0_f64;
    for r in 0..curves.len() {
        last = last.max(curves.number(r, END)?);
    }
    Ok(last)
}

/// The rows of `table` of one (policy, α, λ), compared as numbers.
fn rows_at(table: &ResultsTable, policy: PolicyKind, alpha: f64, lambda: f64) -> Result<Vec<usize>, ResultsError> {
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
fn curve_ends(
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

/// REC's start μ₀ and θ bounds for `policy`, from a manifest's cells (the
/// defaults of MODEL.md §3.3 if the manifest does not say).
fn rec_start(manifest: &serde_json::Value, policy: PolicyKind) -> (f64, f64, f64) {
    let defaults = match policy.scale() {
        ParameterScale::Linear => (0.5, 0.0, 1.0),
        ParameterScale::Log => (0.0, -5.0, 5.0),
    };
    let Some(cells) = manifest["cells"].as_array() else { return defaults };
    for cell in cells {
        let spec = &cell["spec"];
        let Ok(kind) = serde_json::from_value::<PolicyKind>(spec["policy"]["kind"].clone()) else { continue };
        if kind != policy {
            continue;
        }
        let control = &spec["control"];
        if let (Some(mu), Some(low), Some(high)) = (
            control["mu_init"].as_f64(),
            control["bounds"]["theta_min"].as_f64(),
            control["bounds"]["theta_max"].as_f64(),
        ) {
            return (mu, low, high);
        }
    }
    defaults
}

/// μ(s) at the end of the runs of one cell, in θ space.
struct MuStates {
    /// Mean over the states.
    mean: f64,
    min: f64,
    max: f64,
    /// States within 5% of the θ range of μ₀.
    near: usize,
    states: usize,
}

fn mu_states(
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

/// The value-space parameter of θ for `policy`.
fn value_of(policy: PolicyKind, theta: f64) -> f64 {
    match policy.scale() {
        ParameterScale::Linear => theta,
        ParameterScale::Log => theta.exp(),
    }
}

/// The α of the robot's slow-learning panel (Figure 2 runs α ∈ {0.1, 1}).
const LOW_ALPHA: f64 = 0.1;
const HIGH_ALPHA: f64 = 1.0;

fn write_alpha_question(md: &mut String, robot: &[Outcome<'_>], diagnosis: &[Diagnosis]) -> Result<(), ReportError> {
    let _ = writeln!(md, "## Does REC-local learn at all on the robot at α = 0.1?\n");
    let Some(baseline) = robot.iter().find(|o| o.variant.is_baseline()) else {
        let _ = writeln!(md, "No baseline robot results.\n");
        return Ok(());
    };
    // The baseline and the run-length variants, by run length.
    let mut lengths: Vec<(f64, &Outcome<'_>)> = Vec::new();
    for o in robot.iter().filter(|o| o.variant.is_baseline() || o.variant.choice == Choice::RunLength) {
        lengths.push((run_length(&o.rec_dir)?, o));
    }
    lengths.sort_by(|a, b| a.0.total_cmp(&b.0));
    let _ = writeln!(
        md,
        "Absolute levels against a uniformly random policy, which earns {ROBOT_RANDOM} per step on average \
         (MODEL.md §4.1; measured below), and the optimum {ROBOT_OPTIMUM} per step (the 4-cycle of MODEL.md §4.1). \
         Means over runs with 95% intervals; *below random up to* is the largest λ up to which every λ of the grid \
         has its whole interval below 0; *first → last bin* is the learning curve's first and last bin (reward per \
         step, bins of 100 steps) at the smallest and the largest λ.\n"
    );
    let _ = writeln!(
        md,
        "| steps per run | policy | λ = 0 | λ = 1 | below random up to | best α = 0.1 cell (share of optimum) | first → last bin, λ = 0 | first → last bin, λ = 1 |\n|---|---|---|---|---|---|---|---|"
    );
    let mut answer = Vec::new();
    for (steps, o) in &lengths {
        let all = rows(&o.summary)?;
        let curves = ResultsTable::curves(&o.rec_dir)?;
        let mut below_counts = 0;
        let mut policies = 0;
        let mut best_here: Option<Row> = None;
        for policy in PolicyKind::ALL {
            let mut cells: Vec<&Row> = all.iter().filter(|r| r.policy == policy && r.alpha == LOW_ALPHA).collect();
            if cells.is_empty() {
                continue;
            }
            policies += 1;
            cells.sort_by(|a, b| a.lambda.total_cmp(&b.lambda));
            let (first, last) = (cells[0], cells[cells.len() - 1]);
            let below_to = cells.iter().take_while(|c| c.high < ROBOT_RANDOM).last().map(|c| c.lambda);
            if first.high < ROBOT_RANDOM {
                below_counts += 1;
            }
            let best_cell = best_of(&cells);
            if best_here.as_ref().is_none_or(|b| best_cell.mean > b.mean) {
                best_here = Some(best_cell.clone());
            }
            let ends = |lambda: f64| -> Result<String, ResultsError> {
                Ok(match curve_ends(&curves, policy, LOW_ALPHA, lambda, first.runs)? {
                    Some(((m0, h0), (m1, h1))) => format!("{} ± {} → {} ± {}", sig(m0), sig(h0), sig(m1), sig(h1)),
                    None => "–".into(),
                })
            };
            let _ = writeln!(
                md,
                "| {steps} | {} | {} | {} | {} | λ = {}: {} ({:.0}%) | {} | {} |",
                policy.name(),
                first.interval(),
                last.interval(),
                below_to.map_or("never".to_string(), |l| format!("λ = {l}")),
                best_cell.lambda,
                sig(best_cell.mean),
                100.0 * best_cell.mean / ROBOT_OPTIMUM,
                ends(first.lambda)?,
                ends(last.lambda)?,
            );
        }
        // Curves at the smallest λ whose last bin is below their first.
        let mut falling = Vec::new();
        let mut below_random_at_end = true;
        for policy in PolicyKind::ALL {
            let lambdas = all.iter().filter(|r| r.policy == policy && r.alpha == LOW_ALPHA).map(|r| r.lambda);
            let Some(first) = lambdas.reduce(f64::min) else { continue };
            if let Some(((m0, _), (m1, _))) = curve_ends(&curves, policy, LOW_ALPHA, first, 2.0)?
                && m1 < m0
            {
                below_random_at_end &= m1 < ROBOT_RANDOM;
                falling.push(format!("{} at λ = {first}: {} → {}", policy.name(), sig(m0), sig(m1)));
            }
        }
        if !falling.is_empty() {
            let tail = if below_random_at_end {
                ": these cells learn, and what they learn pays less than acting at random"
            } else {
                ""
            };
            answer.push(format!(
                "with {steps} steps per run the learning curve at the smallest λ falls from its first bin to its last \
                 for {} of {policies} policies ({}){tail}",
                falling.len(),
                falling.join(", ")
            ));
        }
        if let Some(b) = best_here {
            answer.push(format!(
                "with {steps} steps per run, {below_counts} of {policies} policies are below random at λ = 0 and the \
                 best α = 0.1 cell is {} at λ = {}, {} ({:.0}% of the optimum)",
                b.policy.name(),
                b.lambda,
                b.interval(),
                100.0 * b.mean / ROBOT_OPTIMUM
            ));
        }
    }
    md.push('\n');
    let overall = best(&rows(&baseline.summary)?).cloned();
    let random = baseline.random.as_ref().map(rows).transpose()?.and_then(|r| r.first().cloned());
    let _ = writeln!(
        md,
        "**Levels.** At α = 0.1, {}. The uniformly random policy measured on the robot (ε-Greedy with a fixed ε = 1) \
         earns {} per step{}. The best baseline cell at any α is {} at α = {}, λ = {}: {} per step, {:.0}% of the \
         optimum {ROBOT_OPTIMUM}.\n",
        answer.join("; "),
        random.as_ref().map_or("–".into(), Row::interval),
        random.as_ref().map_or(String::new(), |r| format!(" ({} runs)", r.runs)),
        overall.as_ref().map_or("–", |r| r.policy.name()),
        overall.as_ref().map_or(f64::NAN, |r| r.alpha),
        overall.as_ref().map_or(f64::NAN, |r| r.lambda),
        overall.as_ref().map_or("–".into(), Row::interval),
        overall.as_ref().map_or(f64::NAN, |r| 100.0 * r.mean / ROBOT_OPTIMUM),
    );

    write_mu(md, &lengths)?;
    write_fixed_at_start(md, baseline)?;
    write_diagnosis(md, baseline, diagnosis)?;
    Ok(())
}

/// μ(s) at the end of the runs, per run length.
fn write_mu(md: &mut String, lengths: &[(f64, &Outcome<'_>)]) -> Result<(), ReportError> {
    let _ = writeln!(md, "### Where REC-local's μ(s) ends\n");
    let _ = writeln!(
        md,
        "μ(s) in θ space (ε, or log τ, log φ) at the end of the runs, averaged over runs, per state: the mean over the \
         25 states [smallest, largest], and how many states end within 5% of the θ range of their start μ₀ (0.05 for \
         ε, 0.5 for log τ and log φ). Every state counts once here, however rarely the robot visits it; the \
         replay below weighs them by visits.\n"
    );
    let _ = writeln!(
        md,
        "| steps per run | policy | μ₀ | α = 0.1, λ = 0 | α = 0.1, λ = 1 | α = 1, λ = 0 | α = 1, λ = 1 |\n|---|---|---|---|---|---|---|"
    );
    let mut near = [(0, 0); 2];
    for (steps, o) in lengths {
        let states = ResultsTable::read(o.rec_dir.join("states.csv"))?;
        let (first, last) = lambda_ends(&o.summary)?;
        for policy in PolicyKind::ALL {
            let start = rec_start(&o.manifest, policy);
            let mut cells = Vec::new();
            for (i, alpha, lambda) in
                [(0, LOW_ALPHA, first), (0, LOW_ALPHA, last), (1, HIGH_ALPHA, first), (1, HIGH_ALPHA, last)]
            {
                cells.push(match mu_states(&states, policy, alpha, lambda, start)? {
                    Some(m) => {
                        if o.variant.is_baseline() {
                            near[i].0 += m.near;
                            near[i].1 += m.states;
                        }
                        format!("{} [{}, {}]; {} of {} near μ₀", sig(m.mean), sig(m.min), sig(m.max), m.near, m.states)
                    }
                    None => "–".into(),
                });
            }
            let _ = writeln!(md, "| {steps} | {} | {} | {} |", policy.name(), start.0, cells.join(" | "));
        }
    }
    md.push('\n');
    let _ = writeln!(
        md,
        "In the baseline, {} of {} (state, cell) pairs at α = 0.1 end within 5% of μ₀, against {} of {} at α = 1. \
         REC's own step size is α (α_R = α·σ², A1:34-35): at α = 0.1 a Gaussian moves a tenth as fast per update, \
         and a rarely visited state is hardly updated at all.\n",
        near[0].0, near[0].1, near[1].0, near[1].1
    );
    Ok(())
}

/// The smallest and the largest λ of a summary.
fn lambda_ends(summary: &ResultsTable) -> Result<(f64, f64), ResultsError> {
    let mut first = f64::INFINITY;
    let mut last = f64::NEG_INFINITY;
    for r in 0..summary.len() {
        let lambda = summary.number(r, "lambda")?;
        first = first.min(lambda);
        last = last.max(lambda);
    }
    Ok((first, last))
}

/// REC-local at α = 0.1 against the same policy fixed at REC's start value.
fn write_fixed_at_start(md: &mut String, baseline: &Outcome<'_>) -> Result<(), ReportError> {
    let _ = writeln!(md, "### The same policy with its parameter fixed at REC's start value\n");
    let _ = writeln!(
        md,
        "If μ(s) hardly moved, REC-local at α = 0.1 would act like the policy with its parameter fixed at μ₀ (ε = \
         0.5, τ = e⁰ = 1, φ = e⁰ = 1), blurred by σ. The baseline's fixed sweeps hold those values: REC-local against \
         them, and against the best fixed value there, at α = 0.1.\n"
    );
    let _ = writeln!(md, "| policy | λ | REC-local | fixed at μ₀ | best fixed value |\n|---|---|---|---|---|");
    let rec_rows = rows(&baseline.summary)?;
    for (policy, dir) in &baseline.fixed {
        if !dir.join("summary.csv").exists() {
            continue;
        }
        let table = ResultsTable::summary(dir)?;
        let start = value_of(*policy, rec_start(&baseline.manifest, *policy).0);
        let fixed_rows = rows(&table)?;
        let mut lambdas: Vec<f64> = fixed_rows.iter().filter(|r| r.alpha == LOW_ALPHA).map(|r| r.lambda).collect();
        lambdas.sort_by(f64::total_cmp);
        lambdas.dedup();
        for lambda in lambdas {
            let Some(rec) = rec_rows.iter().find(|r| r.policy == *policy && r.alpha == LOW_ALPHA && r.lambda == lambda)
            else {
                continue;
            };
            let at: Vec<&Row> = fixed_rows.iter().filter(|r| r.alpha == LOW_ALPHA && r.lambda == lambda).collect();
            let symbol = policy.parameter_symbol();
            let describe = |r: &Row| format!("{symbol} = {}: {}", r.value_text(), r.interval());
            let start_text = at
                .iter()
                .find(|r| r.value.is_some_and(|v| (v - start).abs() <= 1e-9 * start.abs().max(1.0)))
                .map_or("not in the grid".to_string(), |r| describe(r));
            let best_text = if at.is_empty() { "–".to_string() } else { describe(best_of(&at)) };
            let _ = writeln!(md, "| {} | {lambda} | {} | {start_text} | {best_text} |", policy.name(), rec.interval());
        }
    }
    md.push('\n');
    Ok(())
}

fn best_of<'r>(rows: &[&'r Row]) -> &'r Row {
    rows.iter().copied().max_by(|a, b| a.mean.total_cmp(&b.mean)).expect("a non-empty list")
}

/// The robot's expected reward of a uniformly random move in each arm row
/// (the mean of the model over the row's 5 states × 4 moves).
fn uniform_by_row(model: &RewardModel) -> Vec<f64> {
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
struct Replayed {
    steps: u64,
    reward: f64,
    greedy_steps: u64,
    greedy_reward: f64,
}

impl Replayed {
    fn of<'t>(tallies: impl IntoIterator<Item = &'t StateTally>) -> Self {
        let mut sum = Replayed { steps: 0, reward: 0.0, greedy_steps: 0, greedy_reward: 0.0 };
        for t in tallies {
            sum.steps += t.steps;
            sum.reward += t.reward;
            sum.greedy_steps += t.greedy_steps;
            sum.greedy_reward += t.greedy_reward;
        }
        sum
    }

    fn other_steps(&self) -> u64 {
        self.steps - self.greedy_steps
    }

    fn per_greedy(&self) -> f64 {
        self.greedy_reward / self.greedy_steps as f64
    }

    fn per_other(&self) -> f64 {
        (self.reward - self.greedy_reward) / self.other_steps() as f64
    }

    fn greedy_share(&self) -> f64 {
        self.greedy_steps as f64 / self.steps as f64
    }
}

/// `x` per step, or `–` without steps.
fn per_step(reward: f64, steps: u64) -> String {
    if steps == 0 { "–".to_string() } else { sig(reward / steps as f64) }
}

fn diagnosis_label(d: &Diagnosis) -> String {
    match d.kind {
        CellKind::RecLocal => "REC-local".into(),
        CellKind::Fixed => format!("fixed {} = {}", d.policy.parameter_symbol(), sig(value_of(d.policy, d.mean_theta))),
        CellKind::Random => "random (ε = 1)".into(),
    }
}

fn write_diagnosis(md: &mut String, baseline: &Outcome<'_>, diagnosis: &[Diagnosis]) -> Result<(), ReportError> {
    if diagnosis.is_empty() {
        return Ok(());
    }
    let model = RewardModel::measured();
    let zero: Vec<bool> = (0..ROBOT_STATES).map(|s| (0..4).all(|a| model.expected_reward(s, a) == 0.0)).collect();
    let zero_count = zero.iter().filter(|z| **z).count();
    let uniform = uniform_by_row(&model);
    let _ = writeln!(md, "### Where the reward goes: every step replayed\n");
    let _ = writeln!(
        md,
        "Each cell below is replayed step by step from its experiment's own random streams (the same runs: the \
         replay's mean equals the summary's, in parentheses), counting each step in its state and by whether its \
         action was greedy (Q(s,a) = max Q(s,·) before the update, ties included). *Mean parameter* is the \
         exploration parameter the steps used, averaged over steps (so weighted by visits; geometric for τ, φ). \
         Rows are the robot's arm rows (state = row·5 + column); {zero_count} states, all of rows 0 and 1 but \
         (1,3) and (1,4), pay 0 for every move, and the optimal cycle runs in rows 3–4. *Steps by row* and *reward \
         per step by row* list rows 0/1/2/3/4; a uniformly random move pays {} on average in rows 0/1/2/3/4 \
         (the model's means).\n",
        uniform.iter().map(|u| sig(*u)).collect::<Vec<_>>().join(" / ")
    );
    let _ = writeln!(
        md,
        "| cell | policy | α | λ | runs | mean reward per step (summary) | mean parameter | greedy steps | reward per greedy / other step | steps in zero-reward states | steps by row | reward per step by row |\n|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    let rec_rows = rows(&baseline.summary)?;
    for d in diagnosis {
        let all = Replayed::of(&d.states);
        let zero_steps: u64 = d.states.iter().zip(&zero).filter(|(_, z)| **z).map(|(t, _)| t.steps).sum();
        let mut by_row = Vec::new();
        let mut reward_row = Vec::new();
        for row in 0..5 {
            let r = Replayed::of(d.states.iter().skip(row * 5).take(5));
            by_row.push(format!("{:.0}%", 100.0 * r.steps as f64 / all.steps as f64));
            reward_row.push(per_step(r.reward, r.steps));
        }
        let summary_mean = match d.kind {
            CellKind::RecLocal => rec_rows
                .iter()
                .find(|r| r.policy == d.policy && r.alpha == d.alpha && r.lambda == d.lambda)
                .map(|r| format!(" ({})", sig(r.mean)))
                .unwrap_or_default(),
            CellKind::Fixed | CellKind::Random => String::new(),
        };
        let symbol = d.policy.parameter_symbol();
        let parameter = match d.policy.scale() {
            ParameterScale::Log => format!("{symbol} = {}", sig(d.mean_theta.exp())),
            ParameterScale::Linear => format!("{symbol} = {}", sig(d.mean_theta)),
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {}{summary_mean} | {parameter} | {:.0}% | {} / {} | {:.0}% | {} | {} |",
            diagnosis_label(d),
            d.policy.name(),
            d.alpha,
            d.lambda,
            d.runs,
            per_step(all.reward, all.steps),
            100.0 * all.greedy_share(),
            per_step(all.greedy_reward, all.greedy_steps),
            per_step(all.reward - all.greedy_reward, all.other_steps()),
            100.0 * zero_steps as f64 / all.steps as f64,
            by_row.join(" / "),
            reward_row.join(" / "),
        );
    }
    md.push('\n');
    write_why_below_random(md, baseline, diagnosis, &zero)
}

/// What one replayed REC-local cell shows, for the diagnosis in words.
struct CellFacts {
    policy: PolicyKind,
    mean: f64,
    greedy_share: f64,
    per_greedy: f64,
    per_other: f64,
    zero_share: f64,
    /// The most visited state, its share of the steps, and the reward per
    /// greedy step there.
    top_state: usize,
    top_share: f64,
    top_greedy: f64,
    top_other: f64,
    /// The exploration parameter the steps used (value space, visit-weighted)
    /// and μ(s) averaged over the states without weights (value space), with
    /// the states near μ₀.
    weighted: f64,
    over_states: Option<(f64, usize, usize)>,
    start: f64,
}

impl CellFacts {
    fn of(
        d: &Diagnosis,
        zero: &[bool],
        states: &ResultsTable,
        manifest: &serde_json::Value,
    ) -> Result<Self, ResultsError> {
        let all = Replayed::of(&d.states);
        let zero_steps: u64 = d.states.iter().zip(zero).filter(|(_, z)| **z).map(|(t, _)| t.steps).sum();
        let (top_state, top) =
            d.states.iter().enumerate().max_by_key(|(_, t)| t.steps).expect("a replayed cell has states");
        let start = rec_start(manifest, d.policy);
        let over_states = mu_states(states, d.policy, d.alpha, d.lambda, start)?
            .map(|m| (value_of(d.policy, m.mean), m.near, m.states));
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
            weighted: value_of(d.policy, d.mean_theta),
            over_states,
            start: value_of(d.policy, start.0),
        })
    }
}

/// A range `a to b` of values, or one value.
fn range(values: impl IntoIterator<Item = f64>, format: impl Fn(f64) -> String) -> String {
    let values: Vec<f64> = values.into_iter().collect();
    let low = values.iter().copied().fold(f64::INFINITY, f64::min);
    let high = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if low == high { format(low) } else { format!("{} to {}", format(low), format(high)) }
}

fn percent(x: f64) -> String {
    format!("{:.0}%", 100.0 * x)
}

/// `(row, column)` of a robot state.
fn arm(state: usize) -> String {
    format!("({}, {})", state / 5, state % 5)
}

/// The diagnosis in words, from the replayed cells: REC-local at α = 0.1
/// and the smallest λ, against α = 1 at the same λ.
fn write_why_below_random(
    md: &mut String,
    baseline: &Outcome<'_>,
    diagnosis: &[Diagnosis],
    zero: &[bool],
) -> Result<(), ReportError> {
    let Some(first) = diagnosis.iter().filter(|d| d.kind == CellKind::RecLocal).map(|d| d.lambda).reduce(f64::min)
    else {
        return Ok(());
    };
    let states = ResultsTable::read(baseline.rec_dir.join("states.csv"))?;
    let facts = |alpha: f64| -> Result<Vec<CellFacts>, ResultsError> {
        diagnosis
            .iter()
            .filter(|d| d.kind == CellKind::RecLocal && d.alpha == alpha && d.lambda == first)
            .map(|d| CellFacts::of(d, zero, &states, &baseline.manifest))
            .collect()
    };
    let (low, high) = (facts(LOW_ALPHA)?, facts(HIGH_ALPHA)?);
    if low.is_empty() {
        return Ok(());
    }
    let model = RewardModel::measured();
    let _ = writeln!(md, "### Why REC-local at α = 0.1 scores below random\n");
    let n = low.len();
    let below = low.iter().filter(|f| f.mean < ROBOT_RANDOM).count();
    let _ = writeln!(
        md,
        "The replayed REC-local cells at α = 0.1 and λ = {first} (all their runs), {below} of {n} below random:\n"
    );
    for f in &low {
        let over = f.over_states.map_or(String::new(), |(mean, near, count)| {
            format!(
                "; μ(s) averaged over the {count} states is {} ({near} within 5% of μ₀ = {}), the steps used {} = {} \
                 on average",
                sig(mean),
                sig(f.start),
                f.policy.parameter_symbol(),
                sig(f.weighted)
            )
        });
        let _ = writeln!(
            md,
            "- **{}**: {} per step = {} greedy steps at {} + {} other steps at {}; the most visited state {} takes {} \
             of the steps, its greedy steps paying {} and its other steps {}; zero-reward states take {}{over}.",
            f.policy.name(),
            sig(f.mean),
            percent(f.greedy_share),
            sig(f.per_greedy),
            percent(1.0 - f.greedy_share),
            sig(f.per_other),
            arm(f.top_state),
            percent(f.top_share),
            sig(f.top_greedy),
            sig(f.top_other),
            percent(f.zero_share),
        );
    }
    md.push('\n');

    let mut findings = Vec::new();
    // Where the loss is: exploratory steps lose, greedy ones do not.
    if low.iter().all(|f| f.per_other < 0.0) {
        findings.push(format!(
            "The loss is the exploratory steps': in all {n} cells a non-greedy step pays {} on average, a greedy step \
             {}.",
            range(low.iter().map(|f| f.per_other), sig),
            range(low.iter().map(|f| f.per_greedy), sig)
        ));
    }
    // A trap: one state holds most steps, and its greedy moves pay about 0.
    let mut trap_states: Vec<usize> = low.iter().map(|f| f.top_state).collect();
    trap_states.sort_unstable();
    trap_states.dedup();
    if low.iter().all(|f| f.top_share > 0.5 && f.top_greedy.abs() < 0.5) {
        let moves = trap_states
            .iter()
            .map(|&s| {
                let pays: Vec<String> = (0..4).map(|a| sig(model.expected_reward(s, a))).collect();
                format!("{} pays {} (up, down, left, right)", arm(s), pays.join(", "))
            })
            .collect::<Vec<_>>()
            .join("; ");
        // The fixed-parameter and random cells: whether the same state holds them.
        let others = diagnosis
            .iter()
            .filter(|d| d.kind != CellKind::RecLocal && d.alpha == LOW_ALPHA)
            .map(|d| {
                let all = Replayed::of(&d.states);
                let (state, top) = d.states.iter().enumerate().max_by_key(|(_, t)| t.steps).expect("states");
                format!(
                    "{} at λ = {}: {} per step, its most visited state {} {}",
                    diagnosis_label(d),
                    d.lambda,
                    sig(all.reward / all.steps as f64),
                    arm(state),
                    percent(top.steps as f64 / all.steps as f64)
                )
            })
            .collect::<Vec<_>>();
        let others = if others.is_empty() {
            String::new()
        } else {
            format!(" The same replay of ε-Greedy without REC, at α = 0.1: {}.", others.join("; "))
        };
        let escaped = if high.is_empty() {
            String::new()
        } else {
            format!(
                " At α = 1 the most visited state takes {} of the steps and the mean is {}.",
                range(high.iter().map(|f| f.top_share), percent),
                range(high.iter().map(|f| f.mean), sig)
            )
        };
        // Whether every move of those states pays 0 or less in the model: a
        // greedy step at about 0 is then the best there is in the state.
        let zero_is_best = trap_states.iter().all(|&s| (0..4).all(|a| model.expected_reward(s, a) <= 0.0));
        let why = if zero_is_best {
            "the greedy action is a move that pays nothing (a push against a wall, in the model), and every other \
             move of the state pays less"
        } else {
            "the greedy action is a move that pays nothing"
        };
        findings.push(format!(
            "The robot is stuck: in every cell one state, {}, holds {} of the steps, and there the greedy steps pay \
             about 0 ({}): {why} (the model: {moves}). Values start at 0, so the zero-paying move keeps the best \
             value there until the values of the states beyond a costly move out have grown enough to pay for it, \
             which takes ten times as many updates at α = 0.1 as at α = 1; meanwhile each exploratory step, a move \
             out, costs {} on average.{escaped}{others}",
            trap_states.iter().map(|&s| arm(s)).collect::<Vec<_>>().join(" or "),
            range(low.iter().map(|f| f.top_share), percent),
            range(low.iter().map(|f| f.top_greedy), sig),
            range(low.iter().map(|f| f.top_other), sig),
        ));
    }
    // μ(s): near its start by count of states, but not where the robot is.
    let weighted_moves = low.iter().filter(|f| {
        f.over_states.is_some_and(|(mean, _, _)| (f.weighted - f.start).abs() > 2.0 * (mean - f.start).abs())
    });
    let moved = weighted_moves.count();
    if let Some(near) =
        low.iter().map(|f| f.over_states.map(|(_, near, count)| (near, count))).collect::<Option<Vec<_>>>()
    {
        findings.push(format!(
            "μ(s) does stay near its start in many states ({} of 25 per cell within 5% of μ₀), but those are the \
             states the robot rarely visits: in {moved} of {n} cells the parameter the steps actually used is more \
             than twice as far from μ₀ as the unweighted state average.",
            range(near.iter().map(|(k, _)| *k as f64), |x| format!("{x}")),
        ));
    }
    let max_zero = low.iter().map(|f| f.zero_share).fold(0.0, f64::max);
    findings.push(format!(
        "Exploration into the zero-reward rows {}: those states take at most {} of any of these cells' steps, and \
         a step there pays 0, which can pull a mean towards random but never below it.",
        if max_zero < 0.2 { "is not the cause" } else { "dilutes the mean but cannot cause it" },
        percent(max_zero)
    ));
    let _ = writeln!(md, "{}\n", findings.join(" "));
    Ok(())
}

/// The two-goal car's optimum return under a manifest's task settings: the
/// better of the shortest episode to either goal (MODEL.md §4.3).
fn car_optimum(manifest: &serde_json::Value) -> f64 {
    let settings = &manifest["cells"][0]["spec"]["environment"]["settings"];
    let get = |key: &str, default: f64| settings[key].as_f64().unwrap_or(default);
    let step = get("step_reward", -1.0);
    (get("right_goal_reward", 100.0) + CAR_RIGHT_STEPS * step)
        .max(get("left_goal_reward", 50.0) + CAR_LEFT_STEPS * step)
}

fn write_levels(md: &mut String, robot: &[Outcome<'_>], car: &[Outcome<'_>]) -> Result<(), ReportError> {
    let _ = writeln!(md, "## Absolute levels in every variant\n");
    let _ = writeln!(
        md,
        "Trends are what the claims test; these are the levels. Robot: reward per step, random {ROBOT_RANDOM}, \
         optimum {ROBOT_OPTIMUM}. *α = 0.1 cells below random*: cells whose whole 95% interval is below 0.\n"
    );
    let _ = writeln!(
        md,
        "| variant | best cell | share of optimum | best at α = 0.1 | α = 0.1 cells below random | worst cell | random policy |\n|---|---|---|---|---|---|---|"
    );
    for o in robot {
        let all = rows(&o.summary)?;
        let low: Vec<Row> = all.iter().filter(|r| r.alpha == LOW_ALPHA).cloned().collect();
        let below = low.iter().filter(|r| r.high < ROBOT_RANDOM).count();
        let cell = |r: Option<&Row>| {
            r.map_or("–".into(), |r| {
                format!("{} α = {} λ = {}: {}", r.policy.name(), r.alpha, r.lambda, interval(r.mean, r.low, r.high))
            })
        };
        let random = o.random.as_ref().map(rows).transpose()?.and_then(|r| r.first().cloned());
        let _ = writeln!(
            md,
            "| {} | {} | {:.0}% | {} | {} of {} | {} | {} |",
            o.variant.label,
            cell(best(&all)),
            best(&all).map_or(f64::NAN, |r| 100.0 * r.mean / ROBOT_OPTIMUM),
            cell(best(&low)),
            below,
            low.len(),
            cell(worst(&all)),
            random.map_or("–".into(), |r| interval(r.mean, r.low, r.high)),
        );
    }
    md.push('\n');
    let _ = writeln!(
        md,
        "Car: mean return per episode (learning included) and the share of episodes ending at the right goal; the \
         optimum is the better of the shortest episodes to either goal under the variant's rewards (right in 102 \
         steps, left in 86; MODEL.md §4.3); the random policy is ε-Greedy with a fixed ε = 1.\n"
    );
    let _ = writeln!(
        md,
        "| variant | best cell | its right-goal share | worst cell | optimum | random policy |\n|---|---|---|---|---|---|"
    );
    for o in car {
        let all = rows(&o.summary)?;
        let cell = |r: Option<&Row>| {
            r.map_or("–".into(), |r| {
                format!("{} λ = {}: {}", r.policy.name(), r.lambda, interval(r.mean, r.low, r.high))
            })
        };
        let random = o.random.as_ref().map(rows).transpose()?.and_then(|r| r.first().cloned());
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} |",
            o.variant.label,
            cell(best(&all)),
            best(&all).and_then(|r| r.right).map_or("–".into(), |x| format!("{:.1}%", 100.0 * x)),
            cell(worst(&all)),
            sig(car_optimum(&o.manifest)),
            random.map_or("–".into(), |r| interval(r.mean, r.low, r.high)),
        );
    }
    md.push('\n');
    Ok(())
}

/// Wins, ties and losses of REC against one pick of the fixed grid.
#[derive(Default, Clone, Copy)]
struct Tally {
    wins: usize,
    ties: usize,
    losses: usize,
}

impl Tally {
    fn of(comparisons: &[FixedComparison], pick: impl Fn(&FixedComparison) -> &FixedValue) -> Self {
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

    fn add(&mut self, other: Tally) {
        self.wins += other.wins;
        self.ties += other.ties;
        self.losses += other.losses;
    }

    fn total(&self) -> usize {
        self.wins + self.ties + self.losses
    }
}

impl std::fmt::Display for Tally {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} / {} / {}", self.wins, self.ties, self.losses)
    }
}

/// The picks of the fixed grid REC is compared with: best, median, worst.
const PICKS: [fn(&FixedComparison) -> &FixedValue; 3] = [|c| &c.best, |c| &c.median, |c| &c.worst];

/// REC's wins / ties / losses against the best, median and worst fixed
/// value: in the baselines of both tasks, and over all variants.
fn fixed_totals(robot: &[Outcome<'_>], car: &[Outcome<'_>]) -> ([Tally; 3], [Tally; 3]) {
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

/// The headline's sentence on REC against the median fixed value.
fn median_sentence(robot: &[Outcome<'_>], car: &[Outcome<'_>]) -> String {
    let (baseline, all) = fixed_totals(robot, car);
    if all[1].total() == 0 {
        return String::new();
    }
    format!(
        "REC beats the median fixed value of the grid in {} of {} (policy, α, λ) settings of the baselines and loses \
         to it in {}; over all variants it beats the median in {} of {} and loses in {} (the best fixed value in \
         hindsight: {} of {}).",
        baseline[1].wins,
        baseline[1].total(),
        baseline[1].losses,
        all[1].wins,
        all[1].total(),
        all[1].losses,
        all[0].wins,
        all[0].total()
    )
}

fn write_versus_fixed(md: &mut String, robot: &[Outcome<'_>], car: &[Outcome<'_>]) {
    let _ = writeln!(md, "## REC against the best, the median and the worst fixed value\n");
    let (baseline_totals, totals) = fixed_totals(robot, car);
    let mut table = String::new();
    for (task, outcomes) in [("robot", robot), ("car", car)] {
        for o in outcomes {
            if o.comparisons.is_empty() {
                let _ = writeln!(
                    table,
                    "| {} | {task} | 0: no fixed sweeps in this variant | – | – | – |",
                    o.variant.label
                );
                continue;
            }
            let tallies = PICKS.map(|pick| Tally::of(&o.comparisons, pick));
            let _ = writeln!(
                table,
                "| {} | {task} | {} | {} | {} | {} |",
                o.variant.label,
                o.comparisons.len(),
                tallies[0],
                tallies[1],
                tallies[2]
            );
        }
    }
    let _ = writeln!(
        md,
        "A method that removes tuning should be compared with what an untuned choice gets, not only with the best value \
         chosen in hindsight. For each (policy, α, λ) of the fixed grids (λ ∈ {{0, 0.5, 1}}), the grid's values are \
         ranked by mean: the best (picked after seeing the results), the median (the middle of five) and the worst. \
         REC against each by a z-test at 5% on the difference of means.\n"
    );
    let _ = writeln!(
        md,
        "**Baseline:** REC beats the best fixed value in {} of {} settings, the median in {} of {} (loses to it in \
         {}), the worst in {} of {}. **All variants:** best {} of {}, median {} of {} (loses in {}), worst {} of {}.\n",
        baseline_totals[0].wins,
        baseline_totals[0].total(),
        baseline_totals[1].wins,
        baseline_totals[1].total(),
        baseline_totals[1].losses,
        baseline_totals[2].wins,
        baseline_totals[2].total(),
        totals[0].wins,
        totals[0].total(),
        totals[1].wins,
        totals[1].total(),
        totals[1].losses,
        totals[2].wins,
        totals[2].total(),
    );
    let _ = writeln!(
        md,
        "REC wins / within noise / loses:\n\n| variant | task | settings | vs best | vs median | vs worst |\n|---|---|---|---|---|---|"
    );
    md.push_str(&table);
    md.push('\n');
    for (task, outcomes) in [("Robot", robot), ("Car", car)] {
        let Some(o) = outcomes.iter().find(|o| o.variant.is_baseline()) else { continue };
        let _ = writeln!(md, "{task}, baseline, per setting (mean ± standard error; z of REC − fixed):\n");
        let _ = writeln!(
            md,
            "| policy | α | λ | REC | best fixed | z | median fixed | z | worst fixed | z |\n|---|---|---|---|---|---|---|---|---|---|"
        );
        for c in &o.comparisons {
            let symbol = c.policy.parameter_symbol();
            let cell = |v: &FixedValue| format!("{symbol} = {}: {}", v.value, v.point);
            let z = |v: &FixedValue| format!("{:.1}", compare(c.rec, v.point).z());
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                c.policy.name(),
                c.alpha,
                c.lambda,
                c.rec,
                cell(&c.best),
                z(&c.best),
                cell(&c.median),
                z(&c.median),
                cell(&c.worst),
                z(&c.worst)
            );
        }
        md.push('\n');
    }
}

fn write_changed_evidence(
    md: &mut String,
    claim_rows: &[(Paper, Claim)],
    summaries: &[ClaimSummary],
    robot: &[Outcome<'_>],
    car: &[Outcome<'_>],
) {
    let _ = writeln!(md, "## Evidence where a verdict changes\n");
    let _ = writeln!(
        md,
        "For each claim whose verdict differs from the baseline's in some variant: the test, then the baseline's \
         evidence and that of each variant that changes it.\n"
    );
    let mut any = false;
    for ((paper, claim), summary) in claim_rows.iter().zip(summaries) {
        if summary.changed.is_empty() {
            continue;
        }
        any = true;
        let outcomes = if *paper == Paper::Figure2 { robot } else { car };
        let _ = writeln!(md, "### {}\n\n*Test:* {}\n", summary.statement, claim.criterion);
        for o in outcomes {
            let Some(c) = o.claim(claim.id) else { continue };
            if !o.variant.is_baseline() && Some(c.verdict) == summary.baseline {
                continue;
            }
            let _ = writeln!(md, "**{}: {}.**\n", o.variant.label, c.verdict);
            for e in &c.evidence {
                let _ = writeln!(md, "- {e}");
            }
            md.push('\n');
        }
    }
    if !any {
        let _ = writeln!(md, "No verdict changes.\n");
    }
}
