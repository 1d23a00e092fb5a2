//! The meta report itself: every task's goals and figures gathered, and
//! `report.md` written.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use rec_lambda::experiment::MetaParam;
use rec_lambda_sweep::driver::Timing;
use rec_lambda_sweep::schema::{Notation, significant};

use super::error::MetaError;
use super::figures::{Figure, grid_figure, heat_maps, mu_figure};
use super::goals::{
    GoalVerdict, GridComparison, JointComparison, JointReference, ScaleCheck, joint_goals, joint_reference,
    learned_goal, scale_checks,
};
use super::plan::{MetaExperiment, MetaSetup, MetaTask, TaskSetup};
use crate::claims::{Point, Z_CRITICAL, compare};
use crate::results::ResultsTable;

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
    let fixed = ResultsTable::summary(task_dir.join(MetaExperiment::JointFixed.name()))?;
    let reference = joint_reference(&fixed, &task.random_value)?;
    let mut figures = vec![grid_figure(dir, task, MetaParam::Lambda)?, grid_figure(dir, task, MetaParam::Alpha)?];
    for learned in [MetaParam::Lambda, MetaParam::Alpha] {
        figures.extend(mu_figure(dir, task, learned)?);
    }
    if task.name == MetaTask::Crawler.name() {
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

/// The summed wall times of every cell of every experiment, from their timing
/// files (a resumed run keeps the time of the cell's computation).
fn compute_seconds(dir: &Path, setup: &MetaSetup) -> Result<f64, MetaError> {
    let mut total = 0.0;
    for task in &setup.tasks {
        for experiment in &task.experiments {
            let timing = Timing::read(&dir.join(&task.name).join(&experiment.dir))?;
            total += timing.cells.iter().map(|c| c.seconds).sum::<f64>();
        }
    }
    Ok(total)
}

/// μ_λ of the per-episode variant early and late in the runs, under each
/// advantage: how fast the raw advantage throws μ to a bound.
fn early_mu(task_dir: &Path) -> Result<Vec<String>, MetaError> {
    let curves = ResultsTable::curves(task_dir.join(MetaExperiment::LambdaRec.name()))?;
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
/// An experiment's results or `timing.json` are missing or incomplete, a
/// figure cannot be drawn, or the report cannot be written.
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
        compute_seconds(dir, setup)?,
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
        for p in &task.experiments {
            let set = p.changes.iter().map(|c| format!("`{c}`")).collect::<Vec<_>>().join(" ");
            let _ = writeln!(md, "| {}/{} | {} | {} | {set} |", task.name, p.dir, p.description, p.removed.join(", "));
        }
        let _ = writeln!(md);
    }
    let path = dir.join("report.md");
    fs::write(&path, md).map_err(|source| MetaError::Write { path: path.clone(), source })?;
    Ok(path)
}
