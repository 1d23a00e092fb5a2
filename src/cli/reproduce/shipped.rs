//! The shipped experiment files every reproduction starts from, compiled in
//! so `reproduce` works from any directory, and the helpers that run them
//! with `--set`-style changes through the same config reader and driver as
//! `rec-lambda run`.

use std::path::Path;

use anyhow::Result;

use rec_lambda::experiment::PolicyKind;
use rec_lambda_report::meta::MetaTask;
use rec_lambda_report::paper::{self, Paper};
use rec_lambda_sweep::config::{Experiment, Override};
use rec_lambda_sweep::driver::RunReport;

use crate::cli::run::{Options, execute};

const FIG2_TOML: &str = include_str!("../../../experiments/crawler.toml");
const FIG3_TOML: &str = include_str!("../../../experiments/mountain-car-two-goals.toml");
const META_CRAWLER_TOML: &str = include_str!("../../../experiments/meta-crawler.toml");
const META_CAR_TOML: &str = include_str!("../../../experiments/meta-mountain-car-two-goals.toml");

/// The shipped experiment file of `figure`.
pub(super) fn figure_toml(figure: Paper) -> &'static str {
    match figure {
        Paper::Figure2 => FIG2_TOML,
        Paper::Figure3 => FIG3_TOML,
    }
}

/// The shipped experiment file of the meta reproduction's `task`.
pub(super) fn meta_toml(task: MetaTask) -> &'static str {
    match task {
        MetaTask::Crawler => META_CRAWLER_TOML,
        MetaTask::Car => META_CAR_TOML,
    }
}

/// How `reproduce` treats an output directory: it resumes an interrupted
/// reproduction of the same profile and replaces another profile's results.
pub(super) const RESUME: Options = Options { shard: None, force: true };

/// Experiment `text` with `changes` (`key=value`, as `--set`) applied.
pub(super) fn experiment(text: &str, changes: &[String]) -> Result<Experiment> {
    let overrides = changes.iter().map(|c| Override::parse(c)).collect::<Result<Vec<_>, _>>()?;
    Ok(Experiment::from_toml(text, &overrides)?)
}

/// Runs `figure`'s shipped experiment file with `changes` into `out`; the
/// experiment, and what the run did.
pub(super) fn run_rec(
    figure: Paper,
    out: &Path,
    changes: &[String],
    threads: usize,
) -> Result<(Experiment, RunReport)> {
    let rec = experiment(figure_toml(figure), changes)?;
    let report = execute(&rec, out, threads, RESUME)?;
    Ok((rec, report))
}

/// Beyond the paper: each policy of `figure` under fixed parameters, on a
/// coarse λ grid, into `dir/fixed-<policy>`, with `changes` and `fixed_runs`
/// runs per cell.
pub(super) fn run_fixed(figure: Paper, dir: &Path, changes: &[String], fixed_runs: u64, threads: usize) -> Result<()> {
    let text = figure_toml(figure);
    for policy in PolicyKind::ALL {
        let name = policy.name();
        let values: Vec<String> = paper::fixed_grid(policy).iter().map(f64::to_string).collect();
        let mut fixed_changes = changes.to_vec();
        fixed_changes.extend([
            format!("exploration.policy={name}"),
            "exploration.control=fixed".into(),
            format!("exploration.value=[{}]", values.join(", ")),
            "agent.lambda=[0, 0.5, 1]".into(),
            format!("run.runs={fixed_runs}"),
        ]);
        let fixed = experiment(text, &fixed_changes)?;
        execute(&fixed, &dir.join(format!("fixed-{name}")), threads, RESUME)?;
    }
    Ok(())
}

/// The command line that makes reproduction `which` (`fig2`, `meta`, …)
/// with these options, as its setup records it.
pub(super) fn command(which: &str, quick: bool, seed: Option<u64>) -> String {
    let mut command = format!("rec-lambda reproduce {which}");
    if quick {
        command += " --quick";
    }
    if let Some(seed) = seed {
        command += &format!(" --seed {seed}");
    }
    command
}
