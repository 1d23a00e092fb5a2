//! `rec-lambda reproduce sensitivity`: every claim of both figures checked
//! again under one-at-a-time changes of the choices the paper left open.
//!
//! The variants are data ([`rec_lambda_report::sensitivity::variants`]);
//! each runs through the figures' own experiment path ([`run_rec`],
//! [`run_fixed`]: the shipped experiment files, overrides through the same
//! config reader), resuming finished work, and the report reads the result
//! files back through the same claim checkers.

use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result};

use rec_lambda_report::paper::Paper;
use rec_lambda_report::sensitivity::{
    CellKind, Diagnosis, Layout, Plan, Profile, SENSITIVITY_DIR, diagnose, random_overrides, variants, write_report,
};
use rec_lambda_sweep::config::Experiment;
use rec_lambda_sweep::driver::RunReport;

use super::shipped::{RESUME, command, experiment, figure_toml, run_fixed, run_rec};
use crate::cli::run::execute;

/// Runs every variant into `<out>/sensitivity` and writes its report.
pub fn reproduce(out: &Path, quick: bool, seed: Option<u64>, threads: usize) -> Result<()> {
    let start = Instant::now();
    let profile = if quick { Profile::Quick } else { Profile::Full };
    let root = out.join(SENSITIVITY_DIR);
    let layout = Layout::new(&root);
    let run = variants(profile);
    let mut resumed: Vec<String> = Vec::new();
    let mut diagnosis_experiment = None;
    for paper in [Paper::Figure2, Paper::Figure3] {
        let mut base = profile.overrides(paper);
        if let Some(seed) = seed {
            base.push(format!("run.seed={seed}"));
        }
        for variant in run.iter().filter(|v| v.applies_to(paper)) {
            let variant_start = Instant::now();
            let dir = layout.variant_dir(paper, variant);
            let mut changes = base.clone();
            changes.extend(variant.set(paper).unwrap_or_default());
            let rec_dir = layout.rec_dir(paper, variant);
            let (rec, rec_run) = run_rec(paper, &rec_dir, &changes, threads)
                .with_context(|| format!("sensitivity variant {} ({})", variant.name, paper.name()))?;
            let mut all_resumed = was_resumed(&rec_run);
            if !variant.shares_fixed(paper) {
                let fixed_runs = profile.fixed_runs(paper);
                if variant.is_baseline() || profile.fixed_per_variant(paper) {
                    let mut fixed_changes = base.clone();
                    fixed_changes.extend(variant.fixed_set(paper));
                    run_fixed(paper, &dir, &fixed_changes, fixed_runs, threads)?;
                }
                let mut random_changes = base.clone();
                random_changes.extend(random_overrides(paper));
                random_changes.extend(variant.fixed_set(paper));
                random_changes.push(format!("run.runs={fixed_runs}"));
                let random = experiment(figure_toml(paper), &random_changes)?;
                all_resumed &= was_resumed(&execute(&random, &layout.random_dir(paper, variant), threads, RESUME)?);
            }
            if all_resumed && !resumed.contains(&variant.name) {
                resumed.push(variant.name.clone());
            }
            if paper == Paper::Figure2 && variant.is_baseline() {
                diagnosis_experiment = Some((rec, base.clone()));
            }
            println!(
                "sensitivity: {} {} done in {:.1} s",
                paper.name(),
                variant.name,
                variant_start.elapsed().as_secs_f64()
            );
        }
    }
    if let Some((rec, base)) = diagnosis_experiment {
        let diagnosis_start = Instant::now();
        let diagnoses = diagnose_robot(&rec, &base, threads)?;
        let file = layout.diagnosis_file();
        std::fs::write(&file, serde_json::to_string_pretty(&diagnoses)? + "\n")
            .with_context(|| format!("cannot write {}", file.display()))?;
        println!(
            "sensitivity: replayed {} robot cells in {:.1} s -> {}",
            diagnoses.len(),
            diagnosis_start.elapsed().as_secs_f64(),
            file.display()
        );
    }
    let command = command("sensitivity", quick, seed);
    let wall_seconds = start.elapsed().as_secs_f64();
    // An earlier invocation of the same command into the same directory
    // (interrupted, or rerun to redraw) adds its wall time; any other plan
    // belongs to results this run has replaced.
    let earlier = std::fs::read_to_string(root.join("plan.json"))
        .ok()
        .and_then(|text| serde_json::from_str::<Plan>(&text).ok())
        .filter(|p| p.profile == profile && p.command == command);
    let plan = Plan {
        profile,
        command,
        variants: run,
        threads,
        wall_seconds,
        invocations: earlier.as_ref().map_or(1, |p| p.invocations + 1),
        total_wall_seconds: earlier.as_ref().map_or(0.0, |p| p.total_wall_seconds) + wall_seconds,
        resumed,
    };
    let report = write_report(&root, &plan)?;
    println!("sensitivity: done in {:.1} s -> {}", start.elapsed().as_secs_f64(), report.display());
    Ok(())
}

/// Whether a run read every cell back from `parts/`.
fn was_resumed(run: &RunReport) -> bool {
    run.timing.cells.iter().all(|cell| !cell.computed_now)
}

/// The robot's cells replayed step by step (the report's "where the reward
/// goes"): REC-local for every policy at both α and the ends of the λ grid,
/// ε-Greedy fixed at REC's start ε = 0.5 and at 0.01, and the random policy,
/// each with all the experiment's runs.
fn diagnose_robot(rec: &Experiment, base: &[String], threads: usize) -> Result<Vec<Diagnosis>> {
    let lambdas: Vec<f64> = rec.cells.iter().map(|c| c.spec.agent.lambda).collect();
    let (first, last) = (
        lambdas.iter().copied().fold(f64::INFINITY, f64::min),
        lambdas.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let mut jobs: Vec<(CellKind, Experiment, usize)> = Vec::new();
    for (i, cell) in rec.cells.iter().enumerate() {
        if cell.spec.agent.lambda == first || cell.spec.agent.lambda == last {
            jobs.push((CellKind::RecLocal, rec.clone(), i));
        }
    }
    let fixed = |value: &str, lambda: f64| -> Result<Experiment> {
        let mut changes = base.to_vec();
        changes.extend([
            "exploration.policy=egreedy".to_string(),
            "exploration.control=fixed".into(),
            format!("exploration.value={value}"),
            format!("agent.lambda={lambda}"),
            "agent.alpha=0.1".into(),
        ]);
        experiment(figure_toml(Paper::Figure2), &changes)
    };
    for (kind, value, lambda) in [
        (CellKind::Fixed, "0.5", first),
        (CellKind::Fixed, "0.5", last),
        (CellKind::Fixed, "0.01", first),
        (CellKind::Random, "1", first),
    ] {
        jobs.push((kind, fixed(value, lambda)?, 0));
    }
    // Each cell on its own thread, in turn; the results in the jobs' order.
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<std::sync::Mutex<Option<Result<Diagnosis>>>> = jobs.iter().map(|_| Default::default()).collect();
    std::thread::scope(|scope| {
        for _ in 0..threads.min(jobs.len()) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some((kind, experiment, cell)) = jobs.get(i) else { break };
                    let result = diagnose(*kind, &experiment.cells[*cell].spec, experiment.seed, experiment.runs)
                        .map_err(anyhow::Error::from);
                    *results[i].lock().expect("no thread panicked") = Some(result);
                }
            });
        }
    });
    results.into_iter().map(|r| r.into_inner().expect("no thread panicked").expect("every job ran")).collect()
}
