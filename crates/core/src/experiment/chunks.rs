//! A cell's runs in fixed chunks of [`CHUNK_RUNS`] runs: the chunks run in
//! parallel (rayon), each folds its runs into its statistics in run order,
//! and the chunks are merged in chunk order. The grouping never depends on
//! the thread count, so neither do the bits of any result.

use std::ops::Range;

use rayon::prelude::*;

use super::environments::{EnvironmentSpec, EnvironmentVisitor};
use super::job::{Job, RunObserver};
use super::numerical::{NumericalError, stats_finite};
use super::record::CellStats;
use super::spec::{CellSpec, metric_names};
use crate::env::Environment;
use crate::stats::{RunningStats, T_975_MAX};

/// Runs per chunk: the unit of parallel work and of merging.
pub const CHUNK_RUNS: u64 = 8;

/// The runs of chunks `chunks` of a cell with `runs` runs: chunk `k` is
/// runs `k·CHUNK_RUNS ..`, the last one cut at `runs`.
///
/// ```
/// use rec_lambda::experiment::chunk_runs;
/// assert_eq!(chunk_runs(0..1, 20), 0..8);
/// assert_eq!(chunk_runs(1..3, 20), 8..20); // chunk 2 is runs 16..20
/// ```
pub fn chunk_runs(chunks: Range<usize>, runs: u64) -> Range<u64> {
    (chunks.start as u64 * CHUNK_RUNS)..(chunks.end as u64 * CHUNK_RUNS).min(runs)
}

/// The statistics of runs `runs` of `cell`, in an experiment seeded `seed`.
///
/// `on_run_done` is called after each run (from any thread), for progress.
///
/// `cell` must be [validated](CellSpec::validated). A run whose learned
/// numbers or rewards stop being finite, or statistics over the runs that
/// overflow, give a [`NumericalError`], never non-finite numbers in `Ok`.
///
/// ```
/// use rec_lambda::agent::QLambdaParams;
/// use rec_lambda::control::RecParams;
/// use rec_lambda::experiment::*;
/// use rec_lambda::policy::ParameterScale;
///
/// let cell = CellSpec {
///     environment: EnvironmentSpec::Crawler { reward_noise_sd: 1.0 },
///     agent: QLambdaParams::new(1.0, 0.95, 0.9)?,
///     policy: PolicySpec::new(PolicyKind::Egreedy),
///     control: ControlSpec::RecLocal(RecParams::defaults(ParameterScale::Linear, 1.0)),
///     horizon: Horizon::Steps { steps: 5000 },
///     curve_bin: 100,
///     meta: MetaSpec::default(),
/// };
/// let stats = run_cell(&cell, 1, 0..16, &|_| {})?;
/// assert_eq!(stats.runs(), 16);
/// assert_eq!(stats.curve.len(), 50); // 5000 steps in bins of 100
/// assert!(stats.summary[0].mean() > 0.5); // average reward per step (random: 0)
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn run_cell(
    cell: &CellSpec,
    seed: u64,
    runs: Range<u64>,
    on_run_done: &(dyn Fn(u64) + Sync),
) -> Result<CellStats, NumericalError> {
    let chunks: Vec<Range<u64>> =
        runs.clone().step_by(CHUNK_RUNS as usize).map(|start| start..(start + CHUNK_RUNS).min(runs.end)).collect();
    fold(run_ranges(cell, seed, &chunks, on_run_done)?, runs)
        .map(|total| total.unwrap_or_else(|| CellStats::new(&metric_names(cell), cell.horizon.bins(cell.curve_bin), 0)))
}

/// The statistics of chunk `chunk` of a cell with `runs` runs (runs
/// `chunk·CHUNK_RUNS ..`), computed on the calling thread: the unit that
/// shards and resumed sweeps store, and the unit of work of a scheduler of
/// its own (the sweep driver's). [`fold`] (or [`StatsFold`]) merges chunks
/// in chunk order into the bits of [`run_cell`].
///
/// `on_agent`, if given, is called as `on_agent(run, agent)` once at the
/// end of every run that finished with finite numbers, before
/// `on_run_done(run)`: once per run, never inside the step loop, which
/// stays monomorphised; the statistics, and every random draw, are the same
/// with it or without.
///
/// ```
/// use std::sync::Mutex;
/// use rec_lambda::agent::QLambdaParams;
/// use rec_lambda::control::RecParams;
/// use rec_lambda::experiment::*;
/// use rec_lambda::policy::ParameterScale;
///
/// let cell = CellSpec {
///     environment: EnvironmentSpec::Crawler { reward_noise_sd: 1.0 },
///     agent: QLambdaParams::new(1.0, 0.95, 0.9)?,
///     policy: PolicySpec::new(PolicyKind::Egreedy),
///     control: ControlSpec::RecLocal(RecParams::defaults(ParameterScale::Linear, 1.0)),
///     horizon: Horizon::Steps { steps: 500 },
///     curve_bin: 100,
///     meta: MetaSpec::default(),
/// };
/// let tables = Mutex::new(Vec::new());
/// let observe = |run, agent: &rec_lambda::agent::QLambda| tables.lock().unwrap().push((run, agent.table().to_vec()));
/// // 10 runs: chunk 0 is runs 0..8, chunk 1 runs 8..10.
/// let observed = run_chunk(&cell, 1, 10, 1, &|_| {}, Some(&observe))?;
/// assert_eq!(observed, run_chunk(&cell, 1, 10, 1, &|_| {}, None)?);
/// assert_eq!(tables.into_inner().unwrap().len(), 2);
/// let chunks = [run_chunk(&cell, 1, 10, 0, &|_| {}, None)?, observed];
/// assert_eq!(fold(chunks, 0..10)?, Some(run_cell(&cell, 1, 0..10, &|_| {})?));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn run_chunk(
    cell: &CellSpec,
    seed: u64,
    runs: u64,
    chunk: usize,
    on_run_done: &(dyn Fn(u64) + Sync),
    on_agent: Option<RunObserver<'_>>,
) -> Result<CellStats, NumericalError> {
    run_range(cell, seed, chunk_runs(chunk..chunk + 1, runs), &metric_names(cell), on_run_done, on_agent)
}

/// Runs each range of runs as one chunk, in parallel; results in range order.
fn run_ranges(
    cell: &CellSpec,
    seed: u64,
    ranges: &[Range<u64>],
    on_run_done: &(dyn Fn(u64) + Sync),
) -> Result<Vec<CellStats>, NumericalError> {
    let names = &metric_names(cell);
    ranges.par_iter().map(|runs| run_range(cell, seed, runs.clone(), names, on_run_done, None)).collect()
}

/// Runs `runs` of `cell` as one chunk, on the calling thread.
fn run_range(
    cell: &CellSpec,
    seed: u64,
    runs: Range<u64>,
    names: &super::record::MetricNames,
    on_run_done: &(dyn Fn(u64) + Sync),
    on_agent: Option<RunObserver<'_>>,
) -> Result<CellStats, NumericalError> {
    let job = Job {
        learner: cell.learner(),
        horizon: cell.horizon,
        curve_bin: cell.curve_bin,
        seed,
        key: cell.key(),
        runs,
        names,
        goals: cell.environment.decl().goal_names.len(),
        on_run_done,
        on_agent,
    };
    match &cell.environment {
        EnvironmentSpec::Custom(custom) => (custom.entry.run)(&job, &custom.values),
        builtin => builtin.with_env(OnEnvironment(&job)),
    }
}

/// Runs a job on the built-in task [`EnvironmentSpec::with_env`] builds.
struct OnEnvironment<'a>(&'a Job<'a>);

impl EnvironmentVisitor for OnEnvironment<'_> {
    type Output = Result<CellStats, NumericalError>;
    fn visit<E: Environment + Clone + Send + Sync>(self, env: E) -> Self::Output {
        self.0.on_env(env)
    }
}

/// Merges chunk statistics in the order given (always the chunk order, so
/// the sums are the same whichever thread or machine computed a chunk), and
/// checks that the totals over `runs` are finite. `None` for no chunks.
/// [`StatsFold`] does the same one chunk at a time.
pub fn fold(
    chunks: impl IntoIterator<Item = CellStats>,
    runs: Range<u64>,
) -> Result<Option<CellStats>, NumericalError> {
    let mut total = StatsFold::default();
    for chunk in chunks {
        total.push(chunk);
    }
    total.finish(runs)
}

/// [`fold`], one chunk at a time: only the total and the chunk being added
/// are in memory, and the bits are [`fold`]'s for the same chunks in the
/// same order.
#[derive(Debug, Clone, Default)]
pub struct StatsFold {
    total: Option<CellStats>,
}

impl StatsFold {
    /// Adds the next chunk's statistics.
    pub fn push(&mut self, chunk: CellStats) {
        match &mut self.total {
            None => self.total = Some(chunk),
            Some(total) => total.merge(&chunk),
        }
    }

    /// The total over `runs` (`None` if no chunk was added), checked finite.
    ///
    /// # Errors
    /// A [`NumericalError`] naming `runs` if a mean, variance or interval of
    /// the total overflowed.
    pub fn finish(self, runs: Range<u64>) -> Result<Option<CellStats>, NumericalError> {
        let Some(total) = self.total else { return Ok(None) };
        // Merging can overflow what each chunk kept finite; the 95% interval is
        // what the summary reports besides mean and standard error, and it lies
        // within mean ± T_975_MAX·sem whatever the number of runs.
        let ci_finite = |m: &RunningStats| {
            let half = T_975_MAX * m.sem();
            m.count() < 2 || ((m.mean() - half).is_finite() && (m.mean() + half).is_finite())
        };
        if !(stats_finite(&total) && total.summary.iter().all(ci_finite)) {
            return Err(NumericalError {
                runs,
                what: "statistics over runs (a mean, variance or confidence interval)",
            });
        }
        Ok(Some(total))
    }
}
