//! `rec-lambda reproduce fig2|fig3|all`: the paper's figures and a
//! claim-by-claim report, from the shipped experiment files.

use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result};

use rec_lambda::experiment::PolicyKind;
use rec_lambda_report::paper::{self, Paper, Setup};

use super::shipped::{command, figure_toml, run_fixed, run_rec};

/// Runs each of `figures`' experiments into `<out>/<figure>`, then draws
/// and reports.
pub fn reproduce(figures: &[Paper], out: &Path, quick: bool, seed: Option<u64>, threads: usize) -> Result<()> {
    for &figure in figures {
        let start = Instant::now();
        let dir = out.join(figure.name());
        let setup = run_figure(figure, &dir, quick, seed, threads)?;
        let report = paper::write_report(&dir, figure, &setup)?;
        std::fs::write(dir.join("setup.json"), serde_json::to_string_pretty(&setup)? + "\n")
            .with_context(|| format!("cannot write {}", dir.join("setup.json").display()))?;
        println!("{}: done in {:.1} s -> {}", figure.name(), start.elapsed().as_secs_f64(), report.display());
    }
    Ok(())
}

/// The settings `--quick` changes, per figure.
fn quick_overrides(figure: Paper) -> &'static [&'static str] {
    match figure {
        Paper::Figure2 => &["run.runs=20", "agent.lambda=[0, 0.5, 1]"],
        Paper::Figure3 => &["run.runs=10", "run.episodes=100", "agent.lambda=[0, 0.4, 1]"],
    }
}

fn run_figure(figure: Paper, dir: &Path, quick: bool, seed: Option<u64>, threads: usize) -> Result<Setup> {
    let mut changes: Vec<String> = Vec::new();
    if quick {
        changes.extend(quick_overrides(figure).iter().map(|s| s.to_string()));
    }
    if let Some(seed) = seed {
        changes.push(format!("run.seed={seed}"));
    }
    let (rec, _) = run_rec(figure, &dir.join("rec"), &changes, threads)?;
    // As many runs as the REC experiment, at most 50 on the car.
    let fixed_runs = match figure {
        Paper::Figure2 => rec.runs,
        Paper::Figure3 => rec.runs.min(50),
    };
    run_fixed(figure, dir, &changes, fixed_runs, threads)?;
    Ok(Setup {
        figure: figure.name().into(),
        command: command(figure.name(), quick, seed),
        experiment_toml: figure_toml(figure).into(),
        overrides: changes,
        fixed_note: format!(
            "Beyond the paper, each policy also ran under fixed control (our choice of grid: ε ∈ {{{}}} for \
             egreedy and mbe, τ ∈ {{{}}} for softmax, φ ∈ {{{}}} for vdbe-softmax) at λ ∈ {{0, 0.5, 1}} with \
             {fixed_runs} runs per cell, otherwise as above.",
            join(paper::fixed_grid(PolicyKind::Egreedy)),
            join(paper::fixed_grid(PolicyKind::Softmax)),
            join(paper::fixed_grid(PolicyKind::VdbeSoftmax)),
        ),
    })
}

fn join(values: &[f64]) -> String {
    values.iter().map(f64::to_string).collect::<Vec<_>>().join(", ")
}
