//! The work of a [`run`](super::run()) on threads of its own, in bounded
//! memory.
//!
//! Every work item is cut into its chunks, and the chunks of all items form
//! one queue in the plan's order. Each thread takes the next chunk, computes
//! it ([`run_chunk`]) and hands its statistics to the chunk's item, which
//! folds them in chunk order ([`StatsFold`]) as soon as the chunks before
//! them are in, and saves its part the moment its last chunk is folded. So
//! the bits never depend on the thread count or on which thread finishes
//! first, the last item's chunks are spread over all threads, and at most
//! [`window`] chunks' statistics wait in memory at any time: a thread takes
//! no new chunk while that many are computed or waiting to be folded. (The
//! earliest unfolded chunk of every item is always being computed, so the
//! queue never stalls.)

use std::collections::BTreeMap;
use std::sync::{Condvar, Mutex, MutexGuard};
use std::time::Instant;

use super::error::DriverError;
use super::memory::window;
use super::progress::Progress;
use super::timing::ItemRecord;
use crate::config::Experiment;
use crate::output::parts::{FinishedItem, PartHeader, PartStore, WorkItem};
use crate::output::q_tables::{RunTables, TableStore};
use rec_lambda::agent::QLambda;
use rec_lambda::experiment::{CellStats, NumericalError, RunObserver, StatsFold, run_chunk};

/// What a work item needs computed.
#[derive(Debug, Clone)]
pub(super) struct Task {
    /// The item.
    pub item: WorkItem,
    /// Its part is saved already: only its Q tables are computed again
    /// (for `--save-q`), its statistics dropped.
    pub tables_only: bool,
}

/// What the computed tasks give: per task, in order, its record for
/// `timing.json` and, unless it was `tables_only`, its part's header.
pub(super) struct Computed {
    pub records: Vec<(ItemRecord, Option<PartHeader>)>,
    /// Agent steps of the statistics computed.
    pub agent_steps: u64,
}

/// Computes `tasks` on `threads` threads as the [module](self) says,
/// saving each item's part in `store` (and its tables in `tables`).
///
/// # Errors
/// The first failure: a cell's numbers stop being finite, a part or table
/// cannot be saved, or a thread cannot be started. Parts saved before it
/// stay saved.
pub(super) fn compute(
    experiment: &Experiment,
    store: &PartStore,
    tables: Option<&TableStore>,
    tasks: &[Task],
    threads: usize,
    progress: &dyn Progress,
) -> Result<Computed, DriverError> {
    let jobs: Vec<(usize, usize)> =
        tasks.iter().enumerate().flat_map(|(t, task)| task.item.chunks.clone().map(move |c| (t, c))).collect();
    let queue = Queue { state: Mutex::new(QueueState::default()), wake: Condvar::new(), window: window(threads) };
    let items: Vec<Mutex<ItemState>> = tasks
        .iter()
        .map(|task| {
            Mutex::new(ItemState {
                next_chunk: task.item.chunks.start,
                waiting: BTreeMap::new(),
                fold: StatsFold::default(),
                chunks: Vec::new(),
                seconds: 0.0,
                agent_steps: 0,
                header: None,
            })
        })
        .collect();
    let run_tables: Vec<Mutex<Option<RunTables>>> =
        tasks.iter().map(|task| Mutex::new(tables.map(|_| RunTables::new(task.item.runs(experiment.runs))))).collect();
    let work = Work { experiment, store, tables, tasks, items: &items, run_tables: &run_tables, progress };
    std::thread::scope(|scope| {
        for i in 0..threads {
            let spawned = std::thread::Builder::new()
                .name(format!("rec-lambda-{i}"))
                .spawn_scoped(scope, || work.worker(&queue, &jobs));
            if let Err(source) = spawned {
                queue.fail(DriverError::ThreadPool { threads, source });
                break;
            }
        }
    });
    if let Some(error) = queue.lock().failed.take() {
        return Err(error);
    }
    let mut agent_steps = 0;
    let records = tasks
        .iter()
        .zip(items)
        .map(|(task, state)| {
            let state = state.into_inner().expect("no thread panicked");
            agent_steps += state.agent_steps;
            (ItemRecord { cell: task.item.cell, seconds: state.seconds, fresh: !task.tables_only }, state.header)
        })
        .collect();
    Ok(Computed { records, agent_steps })
}

/// The queue of chunks, shared by the threads.
struct Queue {
    state: Mutex<QueueState>,
    wake: Condvar,
    window: usize,
}

#[derive(Default)]
struct QueueState {
    /// The next job to take.
    next: usize,
    /// Chunks taken and not yet folded.
    held: usize,
    /// The first failure: no job is taken after it.
    failed: Option<DriverError>,
}

impl Queue {
    fn lock(&self) -> MutexGuard<'_, QueueState> {
        self.state.lock().expect("no thread panicked")
    }

    /// The next job, once the window allows; `None` when all are taken or
    /// one failed.
    fn take(&self, jobs: usize) -> Option<usize> {
        let mut state = self.lock();
        loop {
            if state.failed.is_some() || state.next == jobs {
                return None;
            }
            if state.held < self.window {
                state.held += 1;
                state.next += 1;
                return Some(state.next - 1);
            }
            state = self.wake.wait(state).expect("no thread panicked");
        }
    }

    /// `folded` chunks left memory.
    fn release(&self, folded: usize) {
        if folded > 0 {
            self.lock().held -= folded;
            self.wake.notify_all();
        }
    }

    fn fail(&self, error: DriverError) {
        self.lock().failed.get_or_insert(error);
        self.wake.notify_all();
    }
}

/// One item's progress.
struct ItemState {
    /// Its next chunk to fold.
    next_chunk: usize,
    /// Chunks computed before an earlier one of the item, by chunk index.
    waiting: BTreeMap<usize, CellStats>,
    /// The fold of a whole cell's chunks.
    fold: StatsFold,
    /// A block of a split cell keeps its chunks unfolded, for `merge`.
    chunks: Vec<CellStats>,
    /// Compute time of its chunks, summed.
    seconds: f64,
    agent_steps: u64,
    /// Its saved part, when done.
    header: Option<PartHeader>,
}

/// What every thread shares.
struct Work<'a> {
    experiment: &'a Experiment,
    store: &'a PartStore,
    tables: Option<&'a TableStore>,
    tasks: &'a [Task],
    items: &'a [Mutex<ItemState>],
    /// Per task, its runs' Q tables while they are collected (`--save-q`).
    run_tables: &'a [Mutex<Option<RunTables>>],
    progress: &'a dyn Progress,
}

impl Work<'_> {
    fn worker(&self, queue: &Queue, jobs: &[(usize, usize)]) {
        while let Some(job) = queue.take(jobs.len()) {
            let (task, chunk) = jobs[job];
            if let Err(error) = self.chunk(queue, task, chunk) {
                queue.fail(error);
                return;
            }
        }
    }

    /// Computes chunk `chunk` of task `task` and folds what it can.
    fn chunk(&self, queue: &Queue, task: usize, chunk: usize) -> Result<(), DriverError> {
        let Task { item, tables_only } = &self.tasks[task];
        let cell = &self.experiment.cells[item.cell];
        let started = Instant::now();
        // A part read back was counted as done when it was read.
        let on_run_done = |_| {
            if !tables_only {
                self.progress.runs_done(1);
            }
        };
        let observe = |run, agent: &QLambda| {
            if let Some(tables) = &*self.run_tables[task].lock().expect("no thread panicked") {
                tables.observe(run, agent);
            }
        };
        let observer: Option<RunObserver<'_>> = if self.tables.is_some() { Some(&observe) } else { None };
        let stats = run_chunk(&cell.spec, self.experiment.seed, self.experiment.runs, chunk, &on_run_done, observer)
            .map_err(|source| self.numerical(item, source))?;
        let mut guard = self.items[task].lock().expect("no thread panicked");
        let state = &mut *guard;
        state.seconds += started.elapsed().as_secs_f64();
        state.waiting.insert(chunk, stats);
        let mut folded = 0;
        while let Some(stats) = state.waiting.remove(&state.next_chunk) {
            state.next_chunk += 1;
            folded += 1;
            if *tables_only {
                continue;
            }
            state.agent_steps += stats.agent_steps;
            // A whole cell keeps its merged total; a block of a split cell
            // keeps its chunks, so that `merge` can repeat the
            // single-machine sums.
            if item.is_whole_cell(self.experiment.runs) {
                state.fold.push(stats);
            } else {
                state.chunks.push(stats);
            }
        }
        let done = state.next_chunk == item.chunks.end;
        let result = if done { self.finish(task, state) } else { Ok(()) };
        drop(guard);
        queue.release(folded);
        result
    }

    /// Saves a finished item: its tables, then its part.
    fn finish(&self, task: usize, state: &mut ItemState) -> Result<(), DriverError> {
        let Task { item, tables_only } = &self.tasks[task];
        let collected = self.run_tables[task].lock().expect("no thread panicked").take();
        if let (Some(store), Some(tables)) = (self.tables, collected) {
            store.save(item, &tables)?;
        }
        if *tables_only {
            return Ok(());
        }
        let stats = if state.chunks.is_empty() {
            let total = std::mem::take(&mut state.fold).finish(item.runs(self.experiment.runs));
            vec![total.map_err(|e| self.numerical(item, e))?.expect("a cell has chunks")]
        } else {
            std::mem::take(&mut state.chunks)
        };
        let (config_hash, seconds) = (self.store.config_hash(), state.seconds);
        self.store.save(&FinishedItem { config_hash, item: item.clone(), stats, seconds })?;
        state.header = Some(PartHeader { config_hash, item: item.clone(), seconds });
        self.progress.item_done(item, false);
        Ok(())
    }

    fn numerical(&self, item: &WorkItem, source: NumericalError) -> DriverError {
        DriverError::Numerical { cell: self.experiment.describe_cell(item.cell), source }
    }
}
