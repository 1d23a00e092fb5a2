//! [`run`]: an experiment into an output directory, resumably, whole or as
//! one shard.

use std::path::Path;
use std::time::Instant;

use rayon::prelude::*;

use super::error::DriverError;
use super::lock::DirLock;
use super::options::RunOptions;
use super::out_dir::check_out;
use super::progress::Progress;
use super::timing::Timing;
use crate::config::Experiment;
use crate::output::parts::{FinishedItem, PartStore, WorkItem, assemble, chunk_count, plan};
use crate::output::q_tables::{self, RunTables, TableStore, TablesConfig};
use crate::output::write_results;
use rec_lambda::experiment::{CellStats, fold, run_chunks, run_chunks_observed};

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
    /// only its parts, for [`merge`](super::merge())).
    pub results_written: bool,
    /// With [`RunOptions::save_q`]: items read back from `parts/` whose
    /// tables an earlier invocation had not saved, so were computed again
    /// (the same runs, so the same tables; not counted in `timing`).
    pub tables_recomputed: usize,
}

/// Runs `experiment` as `options` say, reporting to `progress`.
///
/// Refuses an `options.out` that [`check_out`] refuses, then takes the lock
/// on it for the whole call (failing at once with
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
    check_out(out)?;
    let _lock = DirLock::exclusive(out)?;
    let shards = options.shard.map_or(1, |s| s.count());
    let store = PartStore::open_shard(out, experiment, shards, options.shard.map(|s| s.index()), options.force)?;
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
        .filter(|item| options.shard.is_none_or(|s| item.shard == s.index()))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|source| DriverError::ThreadPool { threads, source })?;
    progress.start(items.len(), items.iter().map(|i| i.runs(experiment.runs).count() as u64).sum());
    let start = Instant::now();
    let outcomes: Result<Vec<ItemOutcome>, DriverError> = pool.install(|| {
        items.par_iter().map(|item| finish_item(experiment, &store, tables.as_ref(), item, progress)).collect()
    });
    progress.finish();
    let wall_time_seconds = start.elapsed().as_secs_f64();
    let outcomes = outcomes?;
    let tables_recomputed = outcomes.iter().filter(|o| o.tables_recomputed).count();
    let (finished, fresh): (Vec<FinishedItem>, Vec<bool>) = outcomes.into_iter().map(|o| (o.finished, o.fresh)).unzip();
    let agent_steps =
        finished.iter().zip(&fresh).filter(|(_, f)| **f).flat_map(|(p, _)| &p.stats).map(|s| s.agent_steps).sum();
    let timing = Timing::new(experiment, &finished, &fresh, threads, wall_time_seconds, agent_steps);
    let resumed = fresh.iter().filter(|f| !**f).count();
    let results_written = options.shard.is_none();
    if results_written {
        let stats = assemble(experiment, shards, &finished)?;
        write_result_files(out, experiment, &stats, &timing)?;
    }
    Ok(RunReport { items: items.len(), resumed, timing, results_written, tables_recomputed })
}

/// A work item done by [`finish_item`].
struct ItemOutcome {
    finished: FinishedItem,
    /// Computed now, not read back.
    fresh: bool,
    /// Read back, but its tables computed now.
    tables_recomputed: bool,
}

/// The finished `item`: read back if an earlier invocation finished it
/// (`fresh: false`), else computed and saved at once (`fresh: true`). With
/// `tables`, the item's Q tables and policies are saved before its part; a
/// part read back without them has its runs computed again for them.
fn finish_item(
    experiment: &Experiment,
    store: &PartStore,
    tables: Option<&TableStore>,
    item: &WorkItem,
    progress: &dyn Progress,
) -> Result<ItemOutcome, DriverError> {
    let cell = &experiment.cells[item.cell];
    let numerical = |source| {
        let settings: Vec<String> =
            experiment.columns.iter().zip(&cell.labels).map(|(c, v)| format!("{c} = {v}")).collect();
        DriverError::Numerical { cell: settings.join(", "), source }
    };
    if let Some(finished) = store.load(item)? {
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
        return Ok(ItemOutcome { finished, fresh: false, tables_recomputed });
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
    let finished = FinishedItem {
        config_hash: store.config_hash(),
        item: item.clone(),
        stats,
        seconds: started.elapsed().as_secs_f64(),
    };
    store.save(&finished)?;
    progress.item_done(item, false);
    Ok(ItemOutcome { finished, fresh: true, tables_recomputed: false })
}

/// The result files and `timing.json`: what a [`run`] without a shard
/// writes, and a [`merge`](super::merge()) of all the shards.
pub(super) fn write_result_files(
    out: &Path,
    experiment: &Experiment,
    stats: &[CellStats],
    timing: &Timing,
) -> Result<(), DriverError> {
    write_results(out, experiment, stats)?;
    timing.write(out)
}
