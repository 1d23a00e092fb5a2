//! What a [`run`](super::run()) tells a front end while it works.

use crate::output::parts::WorkItem;

/// Progress of a [`run`](super::run()), for a front end to show. Every
/// method has a no-op default; `runs_done` and `item_done` are called from
/// worker threads.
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
