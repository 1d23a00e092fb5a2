//! `report.md` of a sensitivity run, written from the facts
//! ([`facts`](super::facts)): the verdict matrix, the variants, the α = 0.1
//! question ([`alpha_question`](super::alpha_question)), the absolute
//! levels, REC against the best, median and worst fixed value, and the
//! evidence where a verdict changes.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use super::alpha_question::write_alpha_question;
use super::facts::{
    ClaimSummary, LOW_ALPHA, Outcome, PICKS, ROBOT_OPTIMUM, ROBOT_RANDOM, Row, Tally, best, car_optimum, diagnosis,
    fixed_totals, outcomes, rows, worst,
};
use super::layout::{Layout, Plan};
use super::matrix::{MATRIX_STEM, VerdictMatrix, draw_matrix};
use super::text::{interval, mark, short_verdict, sig};
use super::variants::{Profile, Variant};
use crate::claims::{Claim, Verdict, compare};
use crate::paper::{FixedValue, Paper, ReportError};

/// The sensitivity directory's name under a `reproduce` base directory.
pub const SENSITIVITY_DIR: &str = "sensitivity";

/// Draws the figures, checks every claim of every variant and writes
/// `root/report.md` (and `root/plan.json`).
///
/// # Errors
///
/// A results file a variant needs is missing or unreadable
/// ([`ReportError::Results`], [`ReportError::Read`]); a variant's
/// `manifest.json` is there but unreadable or lacks a field
/// ([`ReportError::Manifest`]); the figure or the report cannot be written.
pub fn write_report(root: &Path, plan: &Plan) -> Result<PathBuf, ReportError> {
    let layout = Layout::new(root);
    let robot = outcomes(&layout, plan, Paper::Figure2)?;
    let car = outcomes(&layout, plan, Paper::Figure3)?;
    let diagnosis = diagnosis(&layout)?;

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
    // `?` only for results made without a manifest (by hand, as in tests).
    let manifest = robot.first().or(car.first()).and_then(|o| o.manifest.as_ref());
    let version = manifest.map_or("?", |m| m.crate_version.as_str());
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
            sig(car_optimum(o.manifest.as_ref())),
            random.map_or("–".into(), |r| interval(r.mean, r.low, r.high)),
        );
    }
    md.push('\n');
    Ok(())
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
