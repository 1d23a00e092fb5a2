//! The sparse eligibility-trace list of Algorithm 1.

/// Marks a state-action pair that has no entry in the list.
const ABSENT: u32 = u32::MAX;

/// One entry `(s_e, a_e) ↦ e(s_e, a_e)` of the trace list.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceEntry {
    /// The pair's flat index `s · |A| + a`.
    pub pair: usize,
    /// Its eligibility `e(s_e, a_e)`.
    pub trace: f64,
}

/// Eligibility traces kept as a short list of the pairs that have one.
///
/// Only pairs with `e ≥ Θ` are stored, so a step costs time in proportion to
/// the list, not the table. A slot index per pair gives O(1) lookup, which
/// the replacing rule `e(s,a) ← 1` needs. Entries stay in insertion order, so
/// every pass over the list is deterministic.
///
/// ```
/// use rec_lambda::agent::TraceList;
/// let mut traces = TraceList::new(8);
/// traces.replace(3);
/// traces.replace(5);
/// traces.replace(3); // already listed: reset to 1, not added twice
/// assert_eq!(traces.len(), 2);
/// assert_eq!(traces.trace(3), 1.0);
/// assert_eq!(traces.trace(4), 0.0);
/// ```
#[derive(Debug, Clone)]
pub struct TraceList {
    entries: Vec<TraceEntry>,
    slot: Vec<u32>,
}

impl TraceList {
    /// The most state-action pairs a list can index: slots are 32 bits, one
    /// value marks an absent pair.
    pub const MAX_PAIRS: usize = ABSENT as usize - 1;

    /// An empty list for a table of `num_pairs` state-action pairs.
    ///
    /// # Panics
    ///
    /// If `num_pairs` exceeds [`Self::MAX_PAIRS`]
    /// ([`QLambda::new`](super::QLambda::new) refuses such a table).
    pub fn new(num_pairs: usize) -> Self {
        assert!(num_pairs <= Self::MAX_PAIRS, "at most {} state-action pairs", Self::MAX_PAIRS);
        Self { entries: Vec::with_capacity(num_pairs.min(1024)), slot: vec![ABSENT; num_pairs] }
    }

    /// Number of pairs with a trace.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether no pair has a trace.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The entries, in the order they were first added.
    pub fn entries(&self) -> &[TraceEntry] {
        &self.entries
    }

    /// `e(pair)`, 0 for a pair that is not listed.
    pub fn trace(&self, pair: usize) -> f64 {
        match self.slot[pair] {
            ABSENT => 0.0,
            i => self.entries[i as usize].trace,
        }
    }

    /// The replacing trace `e(pair) ← 1` (A1:17): reset if listed, else added.
    pub fn replace(&mut self, pair: usize) {
        match self.slot[pair] {
            ABSENT => {
                self.slot[pair] = self.entries.len() as u32;
                self.entries.push(TraceEntry { pair, trace: 1.0 });
            }
            i => self.entries[i as usize].trace = 1.0,
        }
    }

    /// Drops `pair`'s trace, if it has one.
    pub fn remove(&mut self, pair: usize) {
        let i = self.slot[pair];
        if i == ABSENT {
            return;
        }
        self.slot[pair] = ABSENT;
        self.entries.remove(i as usize);
        for (j, entry) in self.entries.iter().enumerate().skip(i as usize) {
            self.slot[entry.pair] = j as u32;
        }
    }

    /// Empties the list (A1:30, and at every episode start).
    pub fn clear(&mut self) {
        for entry in &self.entries {
            self.slot[entry.pair] = ABSENT;
        }
        self.entries.clear();
    }

    /// For every entry in order: `credit(pair, e)`, then `e ← decay · e`, and
    /// the entry is dropped when `e < threshold` (A1:20-27).
    // Inlined into the learner's step loop (see `Learner::update`).
    #[inline(always)]
    pub fn credit_and_decay(&mut self, decay: f64, threshold: f64, mut credit: impl FnMut(usize, f64)) {
        let mut kept = 0;
        for i in 0..self.entries.len() {
            let TraceEntry { pair, trace } = self.entries[i];
            credit(pair, trace);
            let trace = decay * trace;
            if trace < threshold {
                self.slot[pair] = ABSENT;
            } else {
                self.slot[pair] = kept as u32;
                self.entries[kept] = TraceEntry { pair, trace };
                kept += 1;
            }
        }
        self.entries.truncate(kept);
    }
}
