//! [`run`]: an experiment into an output directory, resumably, whole or as
//! one shard.

use std::time::Instant;

use super::error::DriverError;
use super::lock::DirLock;
use super::marker::{OutputKind, OutputMarker};
use super::memory::{self, Budget};
use super::options::RunOptions;
use super::ownership::Claim;
use super::progress::Progress;
use super::results;
use super::schedule::{self, Task};
use super::timing::{ItemRecord, Timing};
use crate::config::Experiment;
use crate::output::parts::{PartSource, PartStore, WorkItem, plan};
use crate::output::q_tables::{self, TableStore, TablesConfig};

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
/// Refuses an `options.out` that [`Claim::check`] refuses (one that is
/// neither new, nor empty, nor marked as rec-lambda's; or that holds
/// another configuration's results, unless `options.force`), then takes the
/// lock on it for the whole call (failing at once with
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
    let shards = options.shard.map_or(1, |s| s.count());
    let items: Vec<WorkItem> = plan(experiment, shards)
        .into_iter()
        .filter(|item| options.shard.is_none_or(|s| item.shard == s.index()))
        .collect();
    // Before anything is written: a plan that cannot fit is refused whole.
    let estimate = memory::estimate(experiment, &items, threads, options.save_q).map_err(DriverError::TaskShape)?;
    let budget = match options.max_memory {
        Some(bytes) => Some(Budget { bytes, source: "--max-memory".into() }),
        None => Budget::detect(),
    };
    if let Some(budget) = budget.filter(|b| estimate.bytes > b.bytes) {
        return Err(DriverError::TooMuchMemory { estimate: Box::new(estimate), budget });
    }
    let kind = if options.shard.is_some() { OutputKind::Shard } else { OutputKind::Run };
    let marker = OutputMarker::results(kind, experiment);
    // Checked before the lock file is created, and again once it is held.
    Claim::check(out, marker.clone(), options.force)?;
    let _lock = DirLock::exclusive(out)?;
    Claim::check(out, marker, options.force)?.take()?;
    let store = PartStore::open_shard(out, experiment, shards, options.shard.map(|s| s.index()), options.force)?;
    // Saved tables always belong to the parts beside them: another
    // configuration's (left by --force) go, asked for tables or not.
    let tables = if options.save_q {
        Some(TableStore::open(out, experiment, shards)?)
    } else {
        q_tables::clear_stale(out, &TablesConfig::new(experiment, shards))?;
        None
    };
    progress.start(items.len(), items.iter().map(|i| i.runs(experiment.runs).count() as u64).sum());
    let start = Instant::now();
    // Parts read back are done; a part read back without the tables asked
    // for has its runs computed again for them (the same runs, so the same
    // tables).
    let mut done = Vec::new();
    let mut tasks = Vec::new();
    for item in &items {
        match store.load_header(item) {
            Err(error) => {
                progress.finish();
                return Err(error.into());
            }
            Ok(Some(header)) => {
                progress.runs_done(item.runs(experiment.runs).count() as u64);
                progress.item_done(item, true);
                if tables.as_ref().is_some_and(|t| !t.has(item)) {
                    tasks.push(Task { item: item.clone(), tables_only: true });
                }
                done.push(header);
            }
            Ok(None) => tasks.push(Task { item: item.clone(), tables_only: false }),
        }
    }
    let computed = schedule::compute(experiment, &store, tables.as_ref(), &tasks, threads, progress);
    progress.finish();
    let wall_time_seconds = start.elapsed().as_secs_f64();
    let computed = computed?;
    let tables_recomputed = tasks.iter().filter(|t| t.tables_only).count();
    let mut records: Vec<ItemRecord> = done.iter().map(ItemRecord::read_back).collect();
    for (record, header) in computed.records {
        // A recomputation for tables only is left out: its part was read back.
        if record.fresh {
            records.push(record);
            done.extend(header);
        }
    }
    let timing = Timing::new(experiment, &records, threads, wall_time_seconds, computed.agent_steps);
    let resumed = items.len() - tasks.iter().filter(|t| !t.tables_only).count();
    let results_written = options.shard.is_none();
    let timing = if results_written {
        let sources: Vec<PartSource> = done.into_iter().map(|header| store.source(header)).collect();
        results::write(out, experiment, shards, &sources, |_| timing)?
    } else {
        timing
    };
    Ok(RunReport { items: items.len(), resumed, timing, results_written, tables_recomputed })
}
