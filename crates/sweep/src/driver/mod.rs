//! The sweep driver: run an experiment into an output directory, resumably
//! and optionally as one shard of several, and merge shards.
//!
//! This is what `rec-lambda run` and `rec-lambda merge` do, as a library, for
//! any front end. [`run`] computes the work of an [`Experiment`] on a thread
//! pool of its own, saving each finished cell to `OUT/parts/` at once (see
//! [`crate::output::parts`]), so that running it again resumes where it
//! stopped; a run without a shard then writes the result files
//! (`summary.csv`, `curves.csv`, `states.csv`, `manifest.json`) and
//! [`timing.json`](Timing). [`merge`] combines the directories of all the
//! shards into the files one machine writes.
//!
//! Both hold an exclusive [`DirLock`] on their output directory while they
//! work: a second process on the same directory fails at once with
//! [`DriverError::Busy`] and changes nothing.
//!
//! ```
//! use rec_lambda_sweep::config::Experiment;
//! use rec_lambda_sweep::driver::{self, NoProgress, RunOptions};
//!
//! let experiment = Experiment::from_toml(
//!     r#"
//!     name = "tiny"
//!     environment.kind = "crawler"
//!     agent = { alpha = 1.0, gamma = 0.95, lambda = [0.0, 0.9] }
//!     exploration = { policy = "egreedy", control = "rec-local" }
//!     run = { runs = 4, steps = 200 }
//!     "#,
//!     &[],
//! )?;
//! let out = tempfile::tempdir()?;
//! let options = RunOptions::new(out.path()).threads(2);
//! let report = driver::run(&experiment, &options, &NoProgress)?;
//! assert_eq!((report.items, report.resumed), (2, 0));
//! assert!(out.path().join("summary.csv").exists());
//!
//! // Again: everything is read back from out/parts, nothing is computed.
//! let again = driver::run(&experiment, &options, &NoProgress)?;
//! assert_eq!((again.resumed, again.timing.agent_steps), (2, 0));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod lock;
mod timing;

pub use lock::DirLock;
pub use timing::{CellTiming, TIMING_FILE, Timing};

use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;
use std::time::Instant;

use rayon::prelude::*;

use crate::config::{ConfigError, Experiment};
use crate::output::parts::{
    self, AssembleError, CRATE_VERSION, FinishedItem, PartStore, PartsConfig, PartsError, WorkItem, assemble,
    chunk_count, config_hash, plan,
};
use crate::output::q_tables::{self, RunTables, ShardTables, TableStore, TablesConfig, TablesError};
use crate::output::{OutputError, write_results};
use rec_lambda::experiment::{NumericalError, fold, run_chunks, run_chunks_observed};

/// Which part of the work one invocation does: shard `index` of `count`.
///
/// Parsed from `I/N` text:
///
/// ```
/// use rec_lambda_sweep::driver::Shard;
/// let shard: Shard = "2/8".parse()?;
/// assert_eq!((shard.index(), shard.count()), (2, 8));
/// assert!("9/8".parse::<Shard>().is_err());
/// # Ok::<(), rec_lambda_sweep::driver::InvalidShard>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    index: usize,
    count: usize,
}

impl Shard {
    /// Shard `index` (1-based) of `count`: `None` unless 1 ≤ index ≤ count.
    pub fn new(index: usize, count: usize) -> Option<Self> {
        (1..=count).contains(&index).then_some(Self { index, count })
    }

    /// The 1-based index.
    pub fn index(&self) -> usize {
        self.index
    }

    /// The number of shards.
    pub fn count(&self) -> usize {
        self.count
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// Text that is not a shard `I/N`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{text}`: use I/N with 1 ≤ I ≤ N, e.g. 2/8")]
pub struct InvalidShard {
    /// The text given.
    pub text: String,
}

impl FromStr for Shard {
    type Err = InvalidShard;

    fn from_str(text: &str) -> Result<Self, InvalidShard> {
        let bad = || InvalidShard { text: text.into() };
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count) = (i.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        Self::new(index, count).ok_or_else(bad)
    }
}

/// Where and how [`run`] works. Built with [`RunOptions::new`] and the
/// setters below.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct RunOptions {
    /// The output directory.
    pub out: PathBuf,
    /// Worker threads; `None` for one per core. The results do not depend on it.
    pub threads: Option<usize>,
    /// Only this shard's work; `None` for all of it.
    pub shard: Option<Shard>,
    /// Discard parts of another configuration, sharding or version found in
    /// `out` instead of refusing to run.
    pub force: bool,
    /// Also save every run's learned Q table and greedy policy, one file per
    /// cell in `out/q/` and `out/policy/` (see [`crate::output::q_tables`]).
    /// Nothing else changes: not the result files, not the configuration
    /// hash, not a random draw.
    pub save_q: bool,
}

impl RunOptions {
    /// All the work into `out`, on every core, refusing foreign parts.
    pub fn new(out: impl Into<PathBuf>) -> Self {
        Self { out: out.into(), threads: None, shard: None, force: false, save_q: false }
    }

    /// On `threads` worker threads.
    pub fn threads(mut self, threads: usize) -> Self {
        self.threads = Some(threads);
        self
    }

    /// Only `shard`'s work.
    pub fn shard(mut self, shard: Shard) -> Self {
        self.shard = Some(shard);
        self
    }

    /// Discard foreign parts (see [`RunOptions::force`]).
    pub fn force(mut self, force: bool) -> Self {
        self.force = force;
        self
    }

    /// Save the learned Q tables and greedy policies (see [`RunOptions::save_q`]).
    pub fn save_q(mut self, save_q: bool) -> Self {
        self.save_q = save_q;
        self
    }
}

/// Progress of a [`run`], for a front end to show. Every method has a no-op
/// default; `runs_done` and `item_done` are called from worker threads.
pub trait Progress: Sync {
    /// Before any work: this invocation has `items` work items (cells, or
    /// blocks of a split cell) of `runs` runs in all.
    fn start(&self, items: usize, runs: u64) {
        let _ = (items, runs);
    }

    /// `runs` more runs are done: computed, or read back from `parts/`.
    fn runs_done(&self, runs: u64) {
        let _ = runs;
    }

    /// A work item is done; `resumed` if it was read back, not computed.
    fn item_done(&self, item: &WorkItem, resumed: bool) {
        let _ = (item, resumed);
    }

    /// The runs are over (also when they failed); result files come next.
    fn finish(&self) {}
}

/// A [`Progress`] that shows nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoProgress;

impl Progress for NoProgress {}

/// What a [`run`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct RunReport {
    /// Work items of this invocation (of its shard, if it has one).
    pub items: usize,
    /// Of those, read back from `parts/` rather than computed.
    pub resumed: usize,
    /// Threads, wall time, agent steps computed now; what `timing.json` holds.
    pub timing: Timing,
    /// Whether the result files were written (not by a shard, which leaves
    /// only its parts, for [`merge`]).
    pub results_written: bool,
    /// With [`RunOptions::save_q`]: items read back from `parts/` whose
    /// tables an earlier invocation had not saved, so were computed again
    /// (the same runs, so the same tables; not counted in `timing`).
    pub tables_recomputed: usize,
}

/// What a [`merge`] did.
#[derive(Debug, Clone)]
pub struct MergeReport {
    /// The experiment, rebuilt from the configuration the shards stored.
    pub experiment: Experiment,
    /// The number of shard directories merged.
    pub inputs: usize,
    /// What `timing.json` holds.
    pub timing: Timing,
    /// Whether the shards had saved Q tables and policies, now joined in
    /// `out/q/` and `out/policy/`.
    pub tables_merged: bool,
}

/// Why [`run`] or [`merge`] failed. Nothing already saved is lost: finished
/// parts stay in `parts/` for the next attempt.
///
/// A variant with a cause keeps it as its [`source`](std::error::Error::source)
/// rather than repeating it in the message: print the whole chain (as
/// `anyhow`'s `{:#}` does) to show both.
#[derive(Debug, thiserror::Error)]
pub enum DriverError {
    /// Another process holds the output directory's lock.
    #[error(
        "{dir} is in use by another rec-lambda process{}: wait for it to finish, or use another output \
         directory (--out); nothing was changed",
        pid.map_or(String::new(), |p| format!(" (pid {p})"))
    )]
    Busy {
        /// The directory.
        dir: PathBuf,
        /// The holder's process id, if it could be read.
        pid: Option<u32>,
    },
    /// A directory given to [`merge`] is still being written by a run.
    #[error(
        "{dir} is still being written by a rec-lambda run{}: wait for it to finish before merging it",
        pid.map_or(String::new(), |p| format!(" (pid {p})"))
    )]
    InputBusy {
        /// The shard's directory.
        dir: PathBuf,
        /// The run's process id, if it could be read.
        pid: Option<u32>,
    },
    /// The lock file could not be opened or locked.
    #[error("cannot lock {path}: does its file system support file locks? Use an output directory on a local disk")]
    Lock {
        /// The lock file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// `threads` was 0.
    #[error("threads = 0: use at least 1 worker thread (or none given, for one per core)")]
    NoThreads,
    /// The thread pool could not be started.
    #[error("cannot start {threads} worker threads")]
    ThreadPool {
        /// The number asked for.
        threads: usize,
        /// Why.
        #[source]
        source: rayon::ThreadPoolBuildError,
    },
    /// A run went non-finite (see [`NumericalError`]); no results are written.
    #[error("in the cell {cell}")]
    Numerical {
        /// The cell's swept settings, `key = value, …`.
        cell: String,
        /// What went wrong.
        #[source]
        source: NumericalError,
    },
    /// A problem with a `parts/` directory.
    #[error(transparent)]
    Parts(#[from] PartsError),
    /// The parts do not add up to results.
    #[error(transparent)]
    Assemble(#[from] AssembleError),
    /// A problem with saved Q tables or policies.
    #[error(transparent)]
    Tables(#[from] TablesError),
    /// A file could not be read.
    #[error("cannot read {path}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A file or directory could not be written.
    #[error("cannot write {path}")]
    Write {
        /// The file or directory.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A file is not what rec-lambda writes there.
    #[error("{path} is damaged or was not written by this version of rec-lambda")]
    Damaged {
        /// The file.
        path: PathBuf,
        /// The parse error.
        #[source]
        source: serde_json::Error,
    },
    /// [`merge`] was given one directory twice.
    #[error(
        "{dir} is given twice{}: give each shard's directory once",
        if first == dir { String::new() } else { format!(" (also as {})", first.display()) }
    )]
    DuplicateInput {
        /// The directory, as given the second time.
        dir: PathBuf,
        /// As given the first time.
        first: PathBuf,
    },
    /// [`merge`]'s output directory is one of its inputs.
    #[error(
        "the output directory {out} is one of the shard directories being merged: write the merged results to \
         another one"
    )]
    OutputIsInput {
        /// The output directory.
        out: PathBuf,
    },
    /// [`merge`] was given no directories.
    #[error("nothing to merge: give the output directories of the shards")]
    NoInputs,
    /// Two shard directories hold different experiments.
    #[error(
        "{dir} holds a different experiment (configuration {hash:016x}, {shards} shards) than {first} \
         ({first_hash:016x}, {first_shards} shards): merge only the shards of one experiment"
    )]
    OtherExperiment {
        /// The directory that differs.
        dir: PathBuf,
        /// Its configuration hash.
        hash: u64,
        /// Its shard count.
        shards: usize,
        /// The first directory given.
        first: PathBuf,
        /// Its configuration hash.
        first_hash: u64,
        /// Its shard count.
        first_shards: usize,
    },
    /// A shard directory written by another version of rec-lambda.
    #[error(
        "{dir} was written by rec-lambda {found}, this is {expected}: merge with the version that ran the \
         shards, or run that shard again with this one"
    )]
    OtherVersion {
        /// The shard's directory.
        dir: PathBuf,
        /// The version that wrote it.
        found: String,
        /// This version.
        expected: String,
    },
    /// The configuration a shard stored no longer reads as an experiment.
    #[error("the configuration stored in {dir} is no longer a valid experiment: run the shards again")]
    StoredConfig {
        /// The shard's directory.
        dir: PathBuf,
        /// Why.
        #[source]
        source: ConfigError,
    },
    /// The configuration a shard stored no longer hashes to what it recorded.
    #[error(
        "the configuration stored in {dir} no longer hashes the same: it was written by another version of \
         rec-lambda; run the shards again with this one"
    )]
    Rehashed {
        /// The shard's directory.
        dir: PathBuf,
    },
}

impl From<OutputError> for DriverError {
    fn from(e: OutputError) -> Self {
        Self::Write { path: e.path, source: e.source }
    }
}

/// Runs `experiment` as `options` say, reporting to `progress`.
///
/// Takes the lock on `options.out` for the whole call (failing at once with
/// [`DriverError::Busy`] if another process holds it), opens its `parts/`
/// (refusing parts of another configuration, sharding or version unless
/// `options.force`), computes every work item of the shard (all of them
/// without a shard) that `parts/` does not already hold, saving each as it
/// finishes, on a thread pool of its own of `options.threads` threads. Then,
/// without a shard, it writes the result files and `timing.json`.
///
/// The results are the same bytes for any thread count, resumed or not.
pub fn run(experiment: &Experiment, options: &RunOptions, progress: &dyn Progress) -> Result<RunReport, DriverError> {
    let threads = match options.threads {
        Some(0) => return Err(DriverError::NoThreads),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, usize::from),
    };
    let out = options.out.as_path();
    let _lock = DirLock::exclusive(out)?;
    let shards = options.shard.map_or(1, |s| s.count);
    let store = PartStore::open_shard(out, experiment, shards, options.shard.map(|s| s.index), options.force)?;
    // Saved tables always belong to the parts beside them: another
    // configuration's (left by --force) go, asked for tables or not.
    let tables = if options.save_q {
        Some(TableStore::open(out, experiment, shards)?)
    } else {
        q_tables::clear_stale(out, &TablesConfig::new(experiment, shards))?;
        None
    };
    let items: Vec<WorkItem> = plan(experiment, shards)
        .into_iter()
        .filter(|item| options.shard.is_none_or(|s| item.shard == s.index))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|source| DriverError::ThreadPool { threads, source })?;
    progress.start(items.len(), items.iter().map(|i| i.runs(experiment.runs).count() as u64).sum());
    let start = Instant::now();
    let finished: Result<Vec<Finished>, DriverError> = pool.install(|| {
        items.par_iter().map(|item| finish_item(experiment, &store, tables.as_ref(), item, progress)).collect()
    });
    progress.finish();
    let wall_time_seconds = start.elapsed().as_secs_f64();
    let finished = finished?;
    let tables_recomputed = finished.iter().filter(|f| f.tables_recomputed).count();
    let (parts, fresh): (Vec<FinishedItem>, Vec<bool>) = finished.into_iter().map(|f| (f.part, f.fresh)).unzip();
    let agent_steps =
        parts.iter().zip(&fresh).filter(|(_, f)| **f).flat_map(|(p, _)| &p.stats).map(|s| s.agent_steps).sum();
    let timing = Timing::new(experiment, &parts, &fresh, threads, wall_time_seconds, agent_steps);
    let resumed = fresh.iter().filter(|f| !**f).count();
    let results_written = options.shard.is_none();
    if results_written {
        let stats = assemble(experiment, shards, &parts)?;
        write_result_files(out, experiment, &stats, &timing)?;
    }
    Ok(RunReport { items: items.len(), resumed, timing, results_written, tables_recomputed })
}

/// A work item done by [`finish_item`].
struct Finished {
    part: FinishedItem,
    /// Computed now, not read back.
    fresh: bool,
    /// Read back, but its tables computed now.
    tables_recomputed: bool,
}

/// The part of `item`: read back if an earlier invocation finished it
/// (`fresh: false`), else computed and saved at once (`fresh: true`). With
/// `tables`, the item's Q tables and policies are saved before its part; a
/// part read back without them has its runs computed again for them.
fn finish_item(
    experiment: &Experiment,
    store: &PartStore,
    tables: Option<&TableStore>,
    item: &WorkItem,
    progress: &dyn Progress,
) -> Result<Finished, DriverError> {
    let cell = &experiment.cells[item.cell];
    let numerical = |source| {
        let settings: Vec<String> =
            experiment.columns.iter().zip(&cell.labels).map(|(c, v)| format!("{c} = {v}")).collect();
        DriverError::Numerical { cell: settings.join(", "), source }
    };
    if let Some(part) = store.load(item)? {
        progress.runs_done(item.runs(experiment.runs).count() as u64);
        let mut tables_recomputed = false;
        if let Some(tables) = tables.filter(|t| !t.has(item)) {
            let collected = RunTables::new(item.runs(experiment.runs));
            run_chunks_observed(
                &cell.spec,
                experiment.seed,
                experiment.runs,
                item.chunks.clone(),
                &|_| {},
                &|run, agent| collected.observe(run, agent),
            )
            .map_err(numerical)?;
            tables.save(item, &collected)?;
            tables_recomputed = true;
        }
        progress.item_done(item, true);
        return Ok(Finished { part, fresh: false, tables_recomputed });
    }
    let started = Instant::now();
    let on_run_done = |_| progress.runs_done(1);
    let (spec, seed, runs) = (&cell.spec, experiment.seed, experiment.runs);
    let chunks = match tables {
        None => run_chunks(spec, seed, runs, item.chunks.clone(), &on_run_done),
        Some(tables) => {
            let collected = RunTables::new(item.runs(runs));
            let chunks = run_chunks_observed(spec, seed, runs, item.chunks.clone(), &on_run_done, &|run, agent| {
                collected.observe(run, agent)
            });
            if chunks.is_ok() {
                tables.save(item, &collected)?;
            }
            chunks
        }
    }
    .map_err(numerical)?;
    // A whole cell keeps its merged total; a block of a split cell keeps its
    // chunks, so that `merge` can repeat the single-machine sums.
    let stats = if item.chunks == (0..chunk_count(experiment.runs)) {
        vec![fold(chunks, 0..experiment.runs).map_err(numerical)?.expect("a cell has chunks")]
    } else {
        chunks
    };
    let part = FinishedItem {
        config_hash: store.config_hash(),
        item: item.clone(),
        stats,
        seconds: started.elapsed().as_secs_f64(),
    };
    store.save(&part)?;
    progress.item_done(item, false);
    Ok(Finished { part, fresh: true, tables_recomputed: false })
}

/// Combines the output directories of all the shards of one experiment
/// (`rec-lambda run --shard I/N` for every I) into the result files and
/// `timing.json` in `out`: exactly the result files one machine writes.
///
/// Refuses, naming the directory, shards of different experiments or of
/// another version of rec-lambda, a shard still being written by a run, a
/// directory given twice and an `out` that is one of the inputs; refuses,
/// naming the shard, a missing shard. `out` is only created (and
/// locked) once the shards are known to be complete.
pub fn merge(inputs: &[PathBuf], out: &Path) -> Result<MergeReport, DriverError> {
    check_merge_dirs(inputs, out)?;
    let mut first: Option<(&PathBuf, PartsConfig)> = None;
    let mut all = Vec::new();
    let mut shard_tables = Vec::new();
    for dir in inputs {
        let (config, mut found) = {
            let _reading = DirLock::shared(dir)?;
            parts::read_dir(dir)?
        };
        if !config.same_version() {
            return Err(DriverError::OtherVersion {
                dir: dir.clone(),
                found: config.version_name(),
                expected: CRATE_VERSION.into(),
            });
        }
        if let Some((first_dir, first_config)) = &first {
            if (config.config_hash, config.shards) != (first_config.config_hash, first_config.shards) {
                return Err(DriverError::OtherExperiment {
                    dir: dir.clone(),
                    hash: config.config_hash,
                    shards: config.shards,
                    first: (*first_dir).clone(),
                    first_hash: first_config.config_hash,
                    first_shards: first_config.shards,
                });
            }
        } else {
            first = Some((dir, config));
        }
        shard_tables.push(ShardTables { dir: dir.clone(), items: found.iter().map(|p| p.item.clone()).collect() });
        all.append(&mut found);
    }
    let (first_dir, config) = first.ok_or(DriverError::NoInputs)?;
    let experiment = Experiment::from_toml(&config.experiment, &[])
        .map_err(|source| DriverError::StoredConfig { dir: first_dir.clone(), source })?;
    if config_hash(&experiment) != config.config_hash {
        return Err(DriverError::Rehashed { dir: first_dir.clone() });
    }
    let stats = assemble(&experiment, config.shards, &all)?;
    let tables = q_tables::gather(&experiment, config.shards, &shard_tables)?;
    let _lock = DirLock::exclusive(out)?;
    let tables_merged = tables.write(out)?;
    // Nothing is computed by a merge: every part was computed by a shard.
    let seconds = all.iter().map(|p| p.seconds).sum();
    let agent_steps = stats.iter().map(|s| s.agent_steps).sum();
    let timing = Timing::new(&experiment, &all, &vec![false; all.len()], 0, seconds, agent_steps);
    write_result_files(out, &experiment, &stats, &timing)?;
    Ok(MergeReport { experiment, inputs: inputs.len(), timing, tables_merged })
}

/// The result files and `timing.json`.
fn write_result_files(
    out: &Path,
    experiment: &Experiment,
    stats: &[rec_lambda::experiment::CellStats],
    timing: &Timing,
) -> Result<(), DriverError> {
    write_results(out, experiment, stats)?;
    timing.write(out)
}

/// Refuses a directory given twice to [`merge`], and an output directory
/// that is one of the inputs, comparing the directories themselves (`a` and
/// `./a` are one).
fn check_merge_dirs(inputs: &[PathBuf], out: &Path) -> Result<(), DriverError> {
    // A directory that does not exist is refused later, by name.
    let real = |dir: &Path| std::fs::canonicalize(dir).ok();
    let mut seen: Vec<(PathBuf, &PathBuf)> = Vec::new();
    for dir in inputs {
        let Some(path) = real(dir) else { continue };
        if let Some((_, first)) = seen.iter().find(|(p, _)| *p == path) {
            return Err(DriverError::DuplicateInput { dir: dir.clone(), first: (*first).clone() });
        }
        seen.push((path, dir));
    }
    if let Some(out_path) = real(out)
        && seen.iter().any(|(p, _)| *p == out_path)
    {
        return Err(DriverError::OutputIsInput { out: out.into() });
    }
    Ok(())
}
