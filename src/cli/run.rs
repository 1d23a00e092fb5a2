//! `rec-lambda run`: an experiment file in, result files out.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use rec_lambda::experiment::{fold, run_chunks};
use rec_lambda_sweep::config::{Experiment, Override};
use rec_lambda_sweep::output::parts::{Part, PartStore, WorkItem, assemble, cell_records, chunk_count, plan};
use rec_lambda_sweep::output::{RunInfo, write_results};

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
    /// Run only shard I of N (1 ≤ I ≤ N) of the work; combine the shards with `rec-lambda merge`.
    #[arg(long, value_name = "I/N", value_parser = parse_shard)]
    shard: Option<Shard>,
    /// Discard results of a different configuration found in the output directory.
    #[arg(long)]
    force: bool,
}

/// Which part of the work this invocation does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 1-based index.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

fn parse_shard(text: &str) -> Result<Shard, String> {
    let bad = || format!("`{text}`: use I/N with 1 ≤ I ≤ N, e.g. 2/8");
    let (i, n) = text.split_once('/').ok_or_else(bad)?;
    let (index, count) = (i.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
    if index == 0 || index > count {
        return Err(bad());
    }
    Ok(Shard { index, count })
}

/// How `execute` treats existing results and which work it does.
#[derive(Debug, Clone, Copy, Default)]
pub struct Options {
    /// Only this shard's work.
    pub shard: Option<Shard>,
    /// Discard results of another configuration.
    pub force: bool,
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
    execute(&experiment, &out, threads, Options { shard: args.shard, force: args.force })?;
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
///
/// Each finished cell (or block of a split cell) is saved to `out/parts/` at
/// once; work saved by an earlier invocation with the same configuration is
/// not repeated. Without a shard the result files are then written; a shard
/// only leaves its parts, for `merge`.
pub fn execute(experiment: &Experiment, out: &Path, threads: usize, options: Options) -> Result<RunInfo> {
    let shards = options.shard.map_or(1, |s| s.count);
    let store = PartStore::open(out, experiment, shards, options.force)?;
    let items: Vec<_> = plan(experiment, shards)
        .into_iter()
        .filter(|item| options.shard.is_none_or(|s| item.shard == s.index))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build()?;
    let total_runs: u64 = items.iter().map(|i| i.runs(experiment.runs).count() as u64).sum();
    let progress = progress_bar(total_runs);
    let start = Instant::now();
    let parts: Vec<(Part, bool)> = pool.install(|| {
        items.par_iter().map(|item| finish_item(experiment, &store, item, &progress)).collect::<Result<_>>()
    })?;
    progress.finish_and_clear();
    let (parts, fresh): (Vec<Part>, Vec<bool>) = parts.into_iter().unzip();
    let info = RunInfo {
        threads,
        wall_time_seconds: start.elapsed().as_secs_f64(),
        agent_steps: parts
            .iter()
            .zip(&fresh)
            .filter(|(_, f)| **f)
            .flat_map(|(p, _)| &p.stats)
            .map(|s| s.agent_steps)
            .sum(),
    };
    let resumed = fresh.iter().filter(|f| !**f).count();
    if let Some(shard) = options.shard {
        println!(
            "{} shard {}/{}: {} work items ({resumed} already done), {} agent steps in {:.2} s -> {}; combine with rec-lambda merge",
            experiment.name,
            shard.index,
            shard.count,
            parts.len(),
            info.agent_steps,
            info.wall_time_seconds,
            out.display()
        );
        return Ok(info);
    }
    let stats = assemble(experiment, shards, &parts)?;
    let records = cell_records(experiment.cells.len(), &parts, &fresh);
    write_results(out, experiment, &stats, &records, &info)?;
    println!(
        "{}: {} cells x {} runs, {} agent steps in {:.2} s ({:.1} M steps/s on {} threads){} -> {}",
        experiment.name,
        experiment.cells.len(),
        experiment.runs,
        info.agent_steps,
        info.wall_time_seconds,
        info.steps_per_second() / 1e6,
        threads,
        if resumed > 0 { format!(", {resumed} cells resumed") } else { String::new() },
        out.display()
    );
    Ok(info)
}

/// The part of `item`: read back if an earlier invocation finished it
/// (`false`), else computed and saved at once (`true`).
fn finish_item(
    experiment: &Experiment,
    store: &PartStore,
    item: &WorkItem,
    progress: &ProgressBar,
) -> Result<(Part, bool)> {
    if let Some(part) = store.load(item)? {
        progress.inc(item.runs(experiment.runs).count() as u64);
        return Ok((part, false));
    }
    let cell = &experiment.cells[item.cell];
    let in_cell = || {
        let settings: Vec<String> =
            experiment.columns.iter().zip(&cell.labels).map(|(c, v)| format!("{c} = {v}")).collect();
        format!("in the cell {}", settings.join(", "))
    };
    let started = Instant::now();
    let chunks = run_chunks(&cell.spec, experiment.seed, experiment.runs, item.chunks.clone(), &|_| progress.inc(1))
        .with_context(in_cell)?;
    // A whole cell keeps its merged total; a block of a split cell keeps its
    // chunks, so that `merge` can repeat the single-machine sums.
    let stats = if item.chunks == (0..chunk_count(experiment.runs)) {
        vec![fold(chunks, 0..experiment.runs).with_context(in_cell)?.expect("a cell has chunks")]
    } else {
        chunks
    };
    let part =
        Part { config_hash: store.config_hash(), item: item.clone(), stats, seconds: started.elapsed().as_secs_f64() };
    store.save(&part)?;
    Ok((part, true))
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
