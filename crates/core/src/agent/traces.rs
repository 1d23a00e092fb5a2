//! The sparse eligibility-trace list of Algorithm 1.

use std::ops::Range;

/// One entry `(s_e, a_e) ↦ e(s_e, a_e)` of the trace list.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceEntry {
    /// The pair's flat index `s · |A| + a`.
    pub pair: usize,
    /// Its eligibility `e(s_e, a_e)`.
    pub trace: f64,
    /// The step size α drawn at the pair's last visit: the pair's updates
    /// use it while it stays traced (docs/MODEL.md §7, per-pair α). With a
    /// fixed α it is that α.
    pub alpha: f64,
}

/// Eligibility traces kept as a short list of the pairs that have one.
///
/// Only pairs with `e ≥ Θ` are stored, so a step costs time in proportion to
/// the list, not the table. Entries stay in the order they were added, so
/// every pass over the list is deterministic.
///
/// The list holds the traces as the last step set them. Algorithm 1 decays
/// them at the end of that step (A1:24); here the decay is applied at the
/// start of the next greedy step, inside its one pass
/// ([`decay_replace_credit`](Self::decay_replace_credit)), with the λ of the
/// state that step starts in: the state-dependent λ(s′) of docs/MODEL.md §7.
/// With a fixed λ the two orders compute the same numbers in the same order.
///
/// ```
/// use rec_lambda::agent::TraceList;
/// let mut traces = TraceList::new(8);
/// // Three greedy steps (decay γλ = 0.5, Θ = 0.1): pairs 3, 5, then 3 again.
/// traces.decay_replace_credit(0.5, 0.1, 3, 0.1, None, |_, _, _| {});
/// traces.decay_replace_credit(0.5, 0.1, 5, 0.1, None, |_, _, _| {});
/// let mut credited = Vec::new();
/// traces.decay_replace_credit(0.5, 0.1, 3, 0.2, None, |pair, alpha, e| credited.push((pair, alpha, e)));
/// // 3 is reset to 1 in place (replacing), with this visit's α; 5 decayed to 0.5.
/// assert_eq!(credited, [(3, 0.2, 1.0), (5, 0.1, 0.5)]);
/// assert_eq!((traces.len(), traces.trace(3), traces.trace(4)), (2, 1.0, 0.0));
/// ```
#[derive(Debug, Clone)]
pub struct TraceList {
    entries: Vec<TraceEntry>,
}

impl TraceList {
    /// The most state-action pairs a table may have: more would need over
    /// 32 GiB for the action values alone.
    pub const MAX_PAIRS: usize = u32::MAX as usize - 1;

    /// An empty list for a table of `num_pairs` state-action pairs.
    ///
    /// # Panics
    ///
    /// If `num_pairs` exceeds [`Self::MAX_PAIRS`]
    /// ([`QLambda::new`](super::QLambda::new) refuses such a table).
    pub fn new(num_pairs: usize) -> Self {
        assert!(num_pairs <= Self::MAX_PAIRS, "at most {} state-action pairs", Self::MAX_PAIRS);
        Self { entries: Vec::with_capacity(num_pairs.min(1024)) }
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
        self.entries.iter().find(|e| e.pair == pair).map_or(0.0, |e| e.trace)
    }

    /// Empties the list (A1:30, and at every episode start).
    pub fn clear(&mut self) {
        self.entries.clear();
    }

    /// A greedy step's one pass over the list, visiting `pair` with step
    /// size `alpha`:
    ///
    /// 1. every listed trace decays, `e ← decay · e`, and leaves the list if
    ///    `e < threshold` (A1:24-26, deferred from the previous step);
    /// 2. the pairs in `row` other than `pair` leave (the visited state's
    ///    other actions, when their traces are zeroed; `None` keeps them);
    /// 3. `e(pair) ← 1`, tagged with `alpha` (A1:17, replacing): in place if
    ///    it is still listed, else appended;
    /// 4. every entry, in list order, is credited (A1:20-22):
    ///    `credit(pair, alpha_e, e)`.
    ///
    /// The order of the entries, and of the credits, is that of Algorithm 1
    /// with its decay at the end of each step.
    // Inlined into the learner's step loop (see `Learner::update`).
    #[inline(always)]
    pub fn decay_replace_credit(
        &mut self,
        decay: f64,
        threshold: f64,
        pair: usize,
        alpha: f64,
        row: Option<Range<usize>>,
        credit: impl FnMut(usize, f64, f64),
    ) {
        // Two copies of the pass, so the usual case (no row) tests nothing
        // per entry for it.
        match row {
            None => self.pass(decay, threshold, pair, alpha, |_| false, credit),
            Some(row) => self.pass(decay, threshold, pair, alpha, |p| p != pair && row.contains(&p), credit),
        }
    }

    /// [`decay_replace_credit`](Self::decay_replace_credit)'s pass, with
    /// `zeroed(p)` telling whether pair `p` leaves as another action of the
    /// visited state.
    #[inline(always)]
    fn pass(
        &mut self,
        decay: f64,
        threshold: f64,
        pair: usize,
        alpha: f64,
        zeroed: impl Fn(usize) -> bool,
        mut credit: impl FnMut(usize, f64, f64),
    ) {
        // A pair whose decayed trace is below Θ leaves first (it would have
        // left at the end of the previous step), even the visited one: it is
        // appended again below, as Algorithm 1 does.
        let leaves = |p: usize, decayed: f64| decayed < threshold || zeroed(p);
        let len = self.entries.len();
        let mut visited = false;
        // Up to the first entry that leaves, every entry stays where it is
        // and only what changed is written: the decayed trace, or 1 and this
        // visit's α for `pair`.
        let mut i = 0;
        while i < len {
            let e = &mut self.entries[i];
            let decayed = decay * e.trace;
            if leaves(e.pair, decayed) {
                break;
            }
            if e.pair == pair {
                visited = true;
                e.trace = 1.0;
                e.alpha = alpha;
            } else {
                e.trace = decayed;
            }
            credit(e.pair, e.alpha, e.trace);
            i += 1;
        }
        // After it, the kept entries close up over those that left: each one
        // moves down and is written whole.
        let mut kept = i;
        for j in i + 1..len {
            let TraceEntry { pair: p, trace, alpha: alpha_p } = self.entries[j];
            let decayed = decay * trace;
            if leaves(p, decayed) {
                continue;
            }
            let entry = if p == pair {
                visited = true;
                TraceEntry { pair, trace: 1.0, alpha }
            } else {
                TraceEntry { pair: p, trace: decayed, alpha: alpha_p }
            };
            self.entries[kept] = entry;
            kept += 1;
            credit(entry.pair, entry.alpha, entry.trace);
        }
        self.entries.truncate(kept);
        if !visited {
            self.entries.push(TraceEntry { pair, trace: 1.0, alpha });
            credit(pair, alpha, 1.0);
        }
    }
}
