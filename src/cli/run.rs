//! `rec-lambda run`: an experiment file in, result files out.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use rec_lambda::config::{Experiment, Override};
use rec_lambda::experiment::{CellStats, run_cell};
use rec_lambda::output::{RunInfo, write_results};

#[derive(Args)]
pub struct RunArgs {
    /// The experiment file (TOML), e.g. experiments/crawler.toml.
    pub file: PathBuf,
    /// Runs per cell (overrides run.runs).
    #[arg(long)]
    runs: Option<u64>,
    /// Experiment seed (overrides run.seed).
    #[arg(long)]
    seed: Option<u64>,
    /// Worker threads [default: all cores]. Results do not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// Output directory [default: results/<name>].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Override a setting, e.g. --set agent.lambda=0.9 or --set "agent.lambda=[0, 0.5, 1]". Repeatable.
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE")]
    overrides: Vec<String>,
}

/// Reads and validates an experiment file with the command-line overrides.
pub fn load(file: &Path, runs: Option<u64>, seed: Option<u64>, sets: &[String]) -> Result<Experiment> {
    let text = std::fs::read_to_string(file).with_context(|| format!("cannot read {}", file.display()))?;
    parse(&text, &file.display().to_string(), runs, seed, sets)
}

/// Parses experiment `text` (from `origin`, for messages) with the overrides.
pub fn parse(text: &str, origin: &str, runs: Option<u64>, seed: Option<u64>, sets: &[String]) -> Result<Experiment> {
    let mut overrides = sets.iter().map(|s| Override::parse(s)).collect::<Result<Vec<_>, _>>()?;
    let flags = [("run.runs", runs), ("run.seed", seed)];
    for (key, value) in flags {
        if let Some(value) = value {
            let value = i64::try_from(value).with_context(|| format!("{key} = {value} is too large"))?;
            overrides.push(Override { key: key.into(), value: toml::Value::Integer(value) });
        }
    }
    Experiment::from_toml(text, &overrides).with_context(|| origin.to_string())
}

/// Runs every cell and writes the results.
pub fn run(args: &RunArgs) -> Result<()> {
    let experiment = load(&args.file, args.runs, args.seed, &args.overrides)?;
    let threads = thread_count(args.threads)?;
    let out = args.out.clone().unwrap_or_else(|| Path::new("results").join(&experiment.name));
    execute(&experiment, &out, threads)?;
    Ok(())
}

/// `--threads`, or every core.
pub fn thread_count(threads: Option<usize>) -> Result<usize> {
    match threads {
        Some(0) => bail!("--threads 0: use at least 1 thread"),
        Some(n) => Ok(n),
        None => Ok(std::thread::available_parallelism().map_or(1, usize::from)),
    }
}

/// Runs `experiment` on `threads` threads into `out`, and prints a summary line.
pub fn execute(experiment: &Experiment, out: &Path, threads: usize) -> Result<RunInfo> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build()?;
    let progress = progress_bar(experiment.cells.len() as u64 * experiment.runs);
    let start = Instant::now();
    let stats: Vec<CellStats> = pool.install(|| {
        experiment
            .cells
            .par_iter()
            .map(|cell| {
                run_cell(&cell.spec, experiment.seed, 0..experiment.runs, &|_| progress.inc(1)).with_context(|| {
                    let settings: Vec<String> =
                        experiment.columns.iter().zip(&cell.labels).map(|(c, v)| format!("{c} = {v}")).collect();
                    format!("in the cell {}", settings.join(", "))
                })
            })
            .collect::<Result<_>>()
    })?;
    progress.finish_and_clear();
    let info = RunInfo {
        threads,
        wall_time_seconds: start.elapsed().as_secs_f64(),
        agent_steps: stats.iter().map(|s| s.agent_steps).sum(),
    };
    write_results(out, experiment, &stats, &info)?;
    println!(
        "{}: {} cells x {} runs, {} agent steps in {:.2} s ({:.1} M steps/s on {} threads) -> {}",
        experiment.name,
        experiment.cells.len(),
        experiment.runs,
        info.agent_steps,
        info.wall_time_seconds,
        info.steps_per_second() / 1e6,
        threads,
        out.display()
    );
    Ok(info)
}

fn progress_bar(total: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total);
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{wide_bar}] {pos}/{len} runs, eta {eta}")
            .expect("the template is valid"),
    );
    bar
}
