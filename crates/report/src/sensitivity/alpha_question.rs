//! The report's section on the robot at α = 0.1: does REC-local learn at
//! all, where μ(s) ends, the policy fixed at REC's start, and every step
//! replayed to say why it scores below random.

use std::fmt::Write as _;

use rec_lambda::env::{CrawlingRobot, Environment, RewardModel};
use rec_lambda::experiment::PolicyKind;

use super::diagnose::{CellKind, Diagnosis};
use super::facts::{
    CellFacts, HIGH_ALPHA, LOW_ALPHA, Outcome, ROBOT_OPTIMUM, ROBOT_RANDOM, Replayed, Row, best, best_of, curve_ends,
    lambda_ends, mu_states, rec_start, rows, run_length, uniform_by_row,
};
use super::text::{arm, per_step, percent, range, row_interval, sig, value_text};
use super::variants::Choice;
use crate::paper::ReportError;
use crate::results::{ResultsError, ResultsTable};
use rec_lambda_sweep::output::{STATES_FILE, SUMMARY_FILE};

pub(super) fn write_alpha_question(
    md: &mut String,
    robot: &[Outcome<'_>],
    diagnosis: &[Diagnosis],
) -> Result<(), ReportError> {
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
                row_interval(first),
                row_interval(last),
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
                row_interval(&b),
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
        random.as_ref().map_or("–".into(), row_interval),
        random.as_ref().map_or(String::new(), |r| format!(" ({} runs)", r.runs)),
        overall.as_ref().map_or("–", |r| r.policy.name()),
        overall.as_ref().map_or(f64::NAN, |r| r.alpha),
        overall.as_ref().map_or(f64::NAN, |r| r.lambda),
        overall.as_ref().map_or("–".into(), row_interval),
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
        let states = ResultsTable::read(o.rec_dir.join(STATES_FILE))?;
        let (first, last) = lambda_ends(&o.summary)?;
        for policy in PolicyKind::ALL {
            let start = rec_start(o.manifest.as_ref(), policy);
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
        if !dir.join(SUMMARY_FILE).exists() {
            continue;
        }
        let table = ResultsTable::summary(dir)?;
        let start = policy.scale().value(rec_start(baseline.manifest.as_ref(), *policy).0);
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
            let describe = |r: &Row| format!("{symbol} = {}: {}", value_text(r), row_interval(r));
            let start_text = at
                .iter()
                .find(|r| r.value.is_some_and(|v| (v - start).abs() <= 1e-9 * start.abs().max(1.0)))
                .map_or("not in the grid".to_string(), |r| describe(r));
            let best_text = if at.is_empty() { "–".to_string() } else { describe(best_of(&at)) };
            let _ =
                writeln!(md, "| {} | {lambda} | {} | {start_text} | {best_text} |", policy.name(), row_interval(rec));
        }
    }
    md.push('\n');
    Ok(())
}

fn diagnosis_label(d: &Diagnosis) -> String {
    match d.kind {
        CellKind::RecLocal => "REC-local".into(),
        CellKind::Fixed => {
            format!("fixed {} = {}", d.policy.parameter_symbol(), sig(d.policy.scale().value(d.mean_theta)))
        }
        CellKind::Random => "random (ε = 1)".into(),
    }
}

fn write_diagnosis(md: &mut String, baseline: &Outcome<'_>, diagnosis: &[Diagnosis]) -> Result<(), ReportError> {
    if diagnosis.is_empty() {
        return Ok(());
    }
    let model = RewardModel::measured();
    let states = CrawlingRobot::new(0.0).num_states();
    let zero: Vec<bool> = (0..states).map(|s| (0..4).all(|a| model.expected_reward(s, a) == 0.0)).collect();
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
        let parameter = format!("{symbol} = {}", sig(d.policy.scale().value(d.mean_theta)));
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
    let states = ResultsTable::read(baseline.rec_dir.join(STATES_FILE))?;
    let facts = |alpha: f64| -> Result<Vec<CellFacts>, ResultsError> {
        diagnosis
            .iter()
            .filter(|d| d.kind == CellKind::RecLocal && d.alpha == alpha && d.lambda == first)
            .map(|d| CellFacts::of(d, zero, &states, baseline.manifest.as_ref()))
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
