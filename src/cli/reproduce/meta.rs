//! `rec-lambda reproduce meta`: REC learning λ and α (docs/MODEL.md §7)
//! against fixed grids, on the robot and the two-goal car.
//!
//! What runs is the report crate's [`MetaPlan`]: per task, its shipped
//! experiment file with keys removed and `--set` changes. This module runs
//! each experiment through the same config reader and driver as
//! `rec-lambda run`, resuming finished work, and writes the report, which
//! lists each experiment's changes, so any of them can be rerun by hand.

use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result};

use rec_lambda_report::meta::{
    self, META_DIR, MetaExperiment, MetaExperimentSetup, MetaPlan, MetaSetup, MetaTask, RANDOM_VALUE, joint_reference,
};
use rec_lambda_report::results::ResultsTable;

use super::shipped::{RESUME, command, experiment, meta_toml};
use crate::cli::run::execute;

/// Runs every experiment of both tasks into `<out>/meta` and writes the report.
pub fn reproduce(out: &Path, quick: bool, seed: Option<u64>, threads: usize) -> Result<()> {
    let start = Instant::now();
    let root = out.join(META_DIR);
    let plan = MetaPlan { quick, seed };
    let mut tasks = Vec::new();
    for task in MetaTask::ALL {
        let task_dir = root.join(task.name());
        let mut experiments = plan.experiments(task);
        for setup in &experiments {
            run_experiment(task, &task_dir, setup, threads)?;
        }
        if !task.scales().is_empty() {
            let fixed = ResultsTable::summary(task_dir.join(MetaExperiment::JointFixed.name()))?;
            let best_cell = joint_reference(&fixed, RANDOM_VALUE)?.best_cell;
            let scale_experiments = plan.scale_experiments(task, &best_cell);
            for setup in &scale_experiments {
                run_experiment(task, &task_dir, setup, threads)?;
            }
            experiments.extend(scale_experiments);
        }
        tasks.push(task.setup(meta_toml(task), experiments));
    }
    let setup = MetaSetup {
        command: command("meta", quick, seed),
        tasks,
        wall_time_seconds: start.elapsed().as_secs_f64(),
        threads,
    };
    let report = meta::write_report(&root, &setup)?;
    std::fs::write(root.join("setup.json"), serde_json::to_string_pretty(&setup)? + "\n")
        .with_context(|| format!("cannot write {}", root.join("setup.json").display()))?;
    println!("meta: done in {:.1} s -> {}", start.elapsed().as_secs_f64(), report.display());
    Ok(())
}

/// Runs one experiment of `task`: its shipped file without the setup's
/// removed keys, with its changes, into `<task_dir>/<dir>`.
fn run_experiment(task: MetaTask, task_dir: &Path, setup: &MetaExperimentSetup, threads: usize) -> Result<()> {
    let dir = task_dir.join(&setup.dir);
    let removed: Vec<&str> = setup.removed.iter().map(String::as_str).collect();
    let text = without(meta_toml(task), &removed)?;
    let experiment = experiment(&text, &setup.changes).with_context(|| format!("{}", dir.display()))?;
    execute(&experiment, &dir, threads, RESUME)?;
    Ok(())
}

/// `text` without the dotted `keys`.
fn without(text: &str, keys: &[&str]) -> Result<String> {
    if keys.is_empty() {
        return Ok(text.to_string());
    }
    let mut table: toml::Table = text.parse().context("a shipped experiment file")?;
    for key in keys {
        let (sections, leaf) = key.rsplit_once('.').map_or((None, *key), |(s, l)| (Some(s), l));
        let mut at = &mut table;
        for section in sections.into_iter().flat_map(|s| s.split('.')) {
            at = at.get_mut(section).and_then(|v| v.as_table_mut()).with_context(|| format!("no [{section}]"))?;
        }
        at.remove(leaf).with_context(|| format!("no {key}"))?;
    }
    Ok(toml::to_string(&table)?)
}
