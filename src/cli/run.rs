//! `rec-lambda run`: an experiment file in, result files out.
//!
//! The work is [`rec_lambda_sweep::driver::run`]'s; this module reads the
//! arguments, shows the progress (a bar, or a line a minute outside a terminal) and prints the summary line and the
//! command that draws the figures.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

use super::plural;
use rec_lambda_sweep::config::{Experiment, Override};
pub use rec_lambda_sweep::driver::Shard;
use rec_lambda_sweep::driver::{self, Progress, RunOptions, RunReport};

#[derive(Args)]
pub struct RunArgs {
    /// The experiment file (TOML), e.g. experiments/crawler.toml.
    pub file: PathBuf,
    /// Runs per cell (overrides run.runs).
    #[arg(long, value_parser = clap::value_parser!(u64).range(..=MAX_INTEGER))]
    runs: Option<u64>,
    /// Experiment seed, 0 to 9223372036854775807 (overrides run.seed).
    #[arg(long, value_parser = clap::value_parser!(u64).range(..=MAX_INTEGER))]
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
    /// Run only shard I of N (1 ≤ I ≤ N ≤ 10000) of the work; combine the shards with `rec-lambda merge`.
    #[arg(long, value_name = "I/N")]
    shard: Option<Shard>,
    /// Replace rec-lambda's own results of another configuration in --out (files it did not write are never deleted).
    #[arg(long)]
    force: bool,
    /// Also save every run's learned Q table and greedy policy: OUT/q/cell-NNNNN.csv (run,state,action,q) and
    /// OUT/policy/cell-NNNNN.csv (run,state,action), read by `rec-lambda trace --from OUT`. Changes no other file.
    #[arg(long)]
    save_q: bool,
    /// The memory the run may use, e.g. 512M or 4G [default: what the system, its cgroup and ulimit leave].
    /// A run predicted to need more is refused before it starts.
    #[arg(long, value_name = "SIZE", value_parser = driver::parse_size)]
    max_memory: Option<u64>,
}

/// How `execute` treats existing results and which work it does.
#[derive(Debug, Clone, Copy, Default)]
pub struct Options {
    /// Only this shard's work.
    pub shard: Option<Shard>,
    /// Discard results of another configuration.
    pub force: bool,
}

/// The largest `--runs` and `--seed`: TOML's largest integer, 2⁶³ − 1, as
/// experiment files (and the configuration stored for resuming) hold them.
pub const MAX_INTEGER: u64 = i64::MAX as u64;

/// `--threads` may be at most this many times the cores: more only add
/// overhead (the results do not depend on the count), thousands take longer
/// to start than the work.
pub const MAX_THREADS_PER_CORE: usize = 8;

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
            let Ok(value) = i64::try_from(value) else {
                bail!("{key} = {value} is too large: the largest is {MAX_INTEGER} (2^63 - 1)");
            };
            overrides.push(Override { key: key.into(), value: toml::Value::Integer(value) });
        }
    }
    Experiment::from_toml(text, &overrides).with_context(|| origin.to_string())
}

/// Runs every cell, writes the results and prints how to plot them.
pub fn run(args: &RunArgs) -> Result<()> {
    let experiment = load(&args.file, args.runs, args.seed, &args.overrides)?;
    let threads = thread_count(args.threads)?;
    let out = args.out.clone().unwrap_or_else(|| Path::new("results").join(&experiment.name));
    let mut options = RunOptions::new(&out).threads(threads).force(args.force).save_q(args.save_q);
    options.shard = args.shard;
    options.max_memory = args.max_memory;
    execute_options(&experiment, &options)?;
    // `run` writes tables only; say how to see them. A shard's directory
    // cannot be plotted until it is merged, and its line says so already.
    if args.shard.is_none() {
        println!("figures: rec-lambda plot {}", out.display());
    }
    Ok(())
}

/// `--threads` (from 1 to [`MAX_THREADS_PER_CORE`] × the cores), or every core.
pub fn thread_count(threads: Option<usize>) -> Result<usize> {
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let most = MAX_THREADS_PER_CORE * cores;
    match threads {
        Some(0) => bail!("--threads 0: use at least 1 thread"),
        Some(n) if n > most => bail!(
            "--threads {n}: use at most {most} ({MAX_THREADS_PER_CORE} x the {} here); more threads than cores \
             only add overhead, and the results are the same for any count",
            plural(cores, "core")
        ),
        Some(n) => Ok(n),
        None => Ok(cores),
    }
}

/// Runs `experiment` on `threads` threads into `out` ([`driver::run`]) with
/// progress (see `Bar`), and prints a summary line.
pub fn execute(experiment: &Experiment, out: &Path, threads: usize, options: Options) -> Result<RunReport> {
    let mut run_options = RunOptions::new(out).threads(threads).force(options.force);
    run_options.shard = options.shard;
    execute_options(experiment, &run_options)
}

/// Runs `experiment` as `options` say ([`driver::run`]) with progress (`Bar`),
/// and prints a summary line (and, with `save_q`, where the tables went).
pub fn execute_options(experiment: &Experiment, options: &RunOptions) -> Result<RunReport> {
    let out = options.out.as_path();
    let report = driver::run(experiment, options, &Bar::new())?;
    let timing = &report.timing;
    let tables = || {
        if report.tables_recomputed > 0 {
            println!(
                "Q tables of {} work items read back from parts/ were not saved by the run that computed them: \
                 recomputed",
                report.tables_recomputed
            );
        }
        println!("Q tables and greedy policies: {} and {}", out.join("q").display(), out.join("policy").display());
    };
    if let Some(shard) = options.shard {
        println!(
            "{} shard {shard}: {} ({} already done), {} agent steps in {:.2} s -> {}; \
             combine with rec-lambda merge",
            experiment.name,
            plural(report.items, "work item"),
            report.resumed,
            timing.agent_steps,
            timing.wall_time_seconds,
            out.display()
        );
        if options.save_q {
            tables();
        }
        return Ok(report);
    }
    println!(
        "{}: {} x {}, {} agent steps in {:.2} s ({:.1} M steps/s on {}){} -> {}",
        experiment.name,
        plural(experiment.cells.len(), "cell"),
        plural(experiment.runs, "run"),
        timing.agent_steps,
        timing.wall_time_seconds,
        timing.agent_steps_per_second / 1e6,
        plural(timing.threads, "thread"),
        if report.resumed > 0 { format!(", {} resumed", plural(report.resumed, "cell")) } else { String::new() },
        out.display()
    );
    if options.save_q {
        tables();
    }
    Ok(report)
}

/// How often a run outside a terminal says that it is alive.
const HEARTBEAT: Duration = Duration::from_secs(60);

/// The progress of a run: a bar over runs on a terminal; elsewhere (a log
/// file, CI, a batch job), where a bar cannot be drawn, a line on stderr
/// every [`HEARTBEAT`], so that a run that takes long is visibly alive.
enum Bar {
    Terminal(ProgressBar),
    Lines(Heartbeat),
}

impl Bar {
    fn new() -> Self {
        if !std::io::stderr().is_terminal() {
            return Self::Lines(Heartbeat::new(HEARTBEAT, Arc::new(|line: &str| eprintln!("{line}"))));
        }
        let bar = ProgressBar::no_length();
        bar.set_style(
            ProgressStyle::with_template("{elapsed_precise} [{wide_bar}] {pos}/{len} runs, eta {eta}")
                .expect("the template is valid"),
        );
        Self::Terminal(bar)
    }
}

impl Progress for Bar {
    fn start(&self, items: usize, runs: u64) {
        match self {
            Self::Terminal(bar) => bar.set_length(runs),
            Self::Lines(heartbeat) => heartbeat.start(items, runs),
        }
    }

    fn runs_done(&self, runs: u64) {
        match self {
            Self::Terminal(bar) => bar.inc(runs),
            Self::Lines(heartbeat) => heartbeat.runs_done(runs),
        }
    }

    fn finish(&self) {
        match self {
            Self::Terminal(bar) => bar.finish_and_clear(),
            Self::Lines(heartbeat) => heartbeat.finish(),
        }
    }
}

/// Where a [`Heartbeat`] writes its lines.
type LineSink = Arc<dyn Fn(&str) + Send + Sync>;

/// A line `HH:MM:SS D/N runs done` every `every`, from a thread of its own
/// between `start` and `finish`: a single run may take hours without
/// finishing one, so the lines cannot wait for the runs' reports.
struct Heartbeat {
    every: Duration,
    line: LineSink,
    state: Arc<BeatState>,
    thread: Mutex<Option<JoinHandle<()>>>,
}

/// What the heartbeat's thread shares with the workers.
#[derive(Default)]
struct BeatState {
    done: AtomicU64,
    total: AtomicU64,
    /// Set by `finish`; the condition variable wakes the thread for it.
    stopped: Mutex<bool>,
    wake: Condvar,
}

impl Heartbeat {
    fn new(every: Duration, line: LineSink) -> Self {
        Self { every, line, state: Arc::default(), thread: Mutex::new(None) }
    }
}

impl Progress for Heartbeat {
    fn start(&self, _items: usize, runs: u64) {
        self.state.total.store(runs, Ordering::Relaxed);
        let (every, line, state) = (self.every, Arc::clone(&self.line), Arc::clone(&self.state));
        let started = Instant::now();
        let beat = std::thread::spawn(move || {
            let mut stopped = state.stopped.lock().expect("no holder panics");
            loop {
                let (guard, wait) =
                    state.wake.wait_timeout_while(stopped, every, |stopped| !*stopped).expect("no holder panics");
                stopped = guard;
                if !wait.timed_out() {
                    return;
                }
                let seconds = started.elapsed().as_secs();
                let (done, total) = (state.done.load(Ordering::Relaxed), state.total.load(Ordering::Relaxed));
                line(&format!(
                    "{:02}:{:02}:{:02} {done}/{total} runs done",
                    seconds / 3600,
                    seconds / 60 % 60,
                    seconds % 60
                ));
            }
        });
        *self.thread.lock().expect("no holder panics") = Some(beat);
    }

    fn runs_done(&self, runs: u64) {
        self.state.done.fetch_add(runs, Ordering::Relaxed);
    }

    fn finish(&self) {
        *self.state.stopped.lock().expect("no holder panics") = true;
        self.state.wake.notify_all();
        if let Some(beat) = self.thread.lock().expect("no holder panics").take() {
            beat.join().expect("the heartbeat does not panic");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Outside a terminal a run says it is alive while it works, and stops
    /// saying so when it finishes.
    #[test]
    fn a_heartbeat_reports_the_runs_done_until_the_end() {
        let lines = Arc::new(Mutex::new(Vec::<String>::new()));
        let sink = Arc::clone(&lines);
        let heartbeat =
            Heartbeat::new(Duration::from_millis(20), Arc::new(move |l: &str| sink.lock().unwrap().push(l.into())));
        heartbeat.start(1, 10);
        heartbeat.runs_done(3);
        std::thread::sleep(Duration::from_millis(200));
        heartbeat.finish();
        let seen = lines.lock().unwrap().clone();
        assert!(!seen.is_empty() && seen.iter().all(|l| l.starts_with("00:00:00 ")), "{seen:?}");
        assert!(seen.last().unwrap().ends_with(" 3/10 runs done"), "{seen:?}");
        std::thread::sleep(Duration::from_millis(100));
        assert_eq!(lines.lock().unwrap().len(), seen.len(), "no line after finish");
    }
}
