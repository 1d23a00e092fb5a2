//! Watkins' Q(λ) with replacing traces, as Algorithm 1 lines 14-31.
//!
//! This is the paper's variant of Watkins' Q(λ) (docs/MODEL.md §1), not the
//! textbook one: the greedy test is on the action just taken, `a_t`, with the
//! values before this step's update (A1:18-19), and the traces are cut after
//! that exploratory action (A1:29-30), which then gets a one-step backup.
//! Textbook Watkins' Q(λ) instead tests the *next* action `a_{t+1}` and cuts
//! the traces before it.
//!
//! λ and α are not read from [`QLambdaParams`] on every step: [`QLambda::learn`]
//! takes the values the learner's λ and α slots produced for the step (see
//! [`Learner`](crate::run::Learner)); the parameters hold the values the
//! fixed slots are built from.

use std::num::NonZeroUsize;

use serde::{Deserialize, Serialize};

use super::{TraceEntry, TraceList};
use crate::error::{ParameterError, Range, check_table};

/// The learning parameters of Q(λ).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct QLambdaParams {
    /// Step size α ∈ (0, 1] (Eq. 3): the value of a fixed α slot.
    pub alpha: f64,
    /// Discount γ ∈ (0, 1] (Eq. 1).
    pub gamma: f64,
    /// Trace decay λ ∈ [0, 1]: the value of a fixed λ slot.
    pub lambda: f64,
    /// Θ > 0: a trace below it leaves the list (A1:23). Default 0.001 (our choice).
    pub trace_threshold: f64,
    /// Zero the traces of the other actions of a visited state (Singh & Sutton's
    /// variant). Off by default, as in the paper and its reference code.
    pub zero_other_traces: bool,
    /// The initial action value Q(s,a) of every pair (A1:1); default 0.
    /// Above the returns to expect it is optimistic and drives exploration.
    ///
    /// Left out of the serialised form when it is exactly +0.0 (−0.0 is
    /// kept), so that the JSON of existing cells, and with it their keys and
    /// random streams, does not change.
    #[serde(default, skip_serializing_if = "is_default_q_init")]
    pub q_init: f64,
}

/// Whether `q_init` has the bits of the default, +0.0.
fn is_default_q_init(q_init: &f64) -> bool {
    q_init.to_bits() == 0.0f64.to_bits()
}

impl QLambdaParams {
    /// Default Θ (our choice, docs/MODEL.md §1).
    pub const DEFAULT_TRACE_THRESHOLD: f64 = 0.001;

    /// The largest `|q_init|` [`validated`](Self::validated) accepts: the
    /// bound on rewards ([`MAX_REWARD_SCALE`](crate::experiment::MAX_REWARD_SCALE)).
    pub const MAX_Q_INIT: f64 = 1e100;

    /// Checked parameters with the default Θ, traces of other actions kept
    /// and Q(s,a) starting at 0.
    ///
    /// ```
    /// use rec_lambda::agent::QLambdaParams;
    /// let params = QLambdaParams::new(0.1, 0.95, 0.9)?;
    /// assert_eq!(params.trace_threshold, 0.001);
    /// assert!(QLambdaParams::new(0.0, 0.95, 0.9).is_err()); // α must be > 0
    /// # Ok::<(), rec_lambda::ParameterError>(())
    /// ```
    pub fn new(alpha: f64, gamma: f64, lambda: f64) -> Result<Self, ParameterError> {
        Self {
            alpha,
            gamma,
            lambda,
            trace_threshold: Self::DEFAULT_TRACE_THRESHOLD,
            zero_other_traces: false,
            q_init: 0.0,
        }
        .validated()
    }

    /// Checks every field against its allowed range.
    pub fn validated(self) -> Result<Self, ParameterError> {
        Range::OpenClosed(0.0, 1.0).check("alpha", self.alpha)?;
        Range::OpenClosed(0.0, 1.0).check("gamma", self.gamma)?;
        Range::Closed(0.0, 1.0).check("lambda", self.lambda)?;
        Range::Positive.check("trace_threshold", self.trace_threshold)?;
        // Not `Range::Closed`, which would print 1e100 with all its digits.
        if self.q_init.is_nan() || self.q_init.abs() > Self::MAX_Q_INIT {
            return Err(ParameterError {
                name: "q_init",
                value: self.q_init,
                allowed: "-1e100 ≤ q_init ≤ 1e100 (the bound on rewards)".into(),
            });
        }
        Ok(self)
    }
}

/// One observed transition `(s, a, r, s')`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// The state `s` the action was taken in.
    pub state: usize,
    /// The action `a`.
    pub action: usize,
    /// The reward `r`.
    pub reward: f64,
    /// The successor `s'`.
    pub next_state: usize,
    /// Whether `s'` is terminal (then nothing is bootstrapped from it).
    pub terminal: bool,
}

/// Tabular Q(λ): the action values `Q(s,a)` and the trace list.
///
/// ```
/// use rec_lambda::agent::{QLambda, QLambdaParams, Transition};
/// let params = QLambdaParams::new(0.5, 0.9, 0.8)?;
/// let mut agent = QLambda::new(2, 2, params)?;
/// let t = Transition { state: 0, action: 1, reward: 2.0, next_state: 1, terminal: false };
/// let td_error = agent.learn(&t, params.lambda, params.alpha, |_, _| {});
/// assert_eq!(td_error, 2.0);                 // Δ = 2 + 0.9·0 − 0
/// assert_eq!(agent.value(0, 1), 1.0);        // Q += α·Δ·e = 0.5·2·1
/// assert!(QLambda::new(10, 0, params).is_err()); // no actions
/// # Ok::<(), rec_lambda::ParameterError>(())
/// ```
#[derive(Debug, Clone)]
pub struct QLambda {
    params: QLambdaParams,
    num_states: usize,
    num_actions: NonZeroUsize,
    q: Vec<f64>,
    traces: TraceList,
}

impl QLambda {
    /// All values `q_init` (A1:1), no traces.
    ///
    /// Refuses parameters that [`QLambdaParams::validated`] refuses, and a
    /// table without states or actions or with more than
    /// [`TraceList::MAX_PAIRS`]
    /// pairs.
    pub fn new(num_states: usize, num_actions: usize, params: QLambdaParams) -> Result<Self, ParameterError> {
        let params = params.validated()?;
        let num_pairs = check_table(num_states, num_actions)?;
        let num_actions = NonZeroUsize::new(num_actions).expect("checked: at least one action");
        let (q, traces) = (vec![params.q_init; num_pairs], TraceList::new(num_pairs));
        Ok(Self { params, num_states, num_actions, q, traces })
    }

    /// Number of states the table has.
    pub fn num_states(&self) -> usize {
        self.num_states
    }

    /// Number of actions per state.
    pub fn num_actions(&self) -> usize {
        self.num_actions.get()
    }

    /// The parameters.
    pub fn params(&self) -> &QLambdaParams {
        &self.params
    }

    /// `Q(s, ·)`, the values of every action in `state`.
    ///
    /// # Panics
    ///
    /// If `state` is not one of the table's.
    pub fn values(&self, state: usize) -> &[f64] {
        assert!(state < self.num_states, "state {state} of a table of {} states", self.num_states);
        // SAFETY: the state is checked just now; the width is the table's.
        unsafe { self.row_unchecked(state, self.num_actions.get()) }
    }

    /// [`values`](Self::values) without its check, for a caller that knows
    /// the row width `actions` itself: the step loop passes its
    /// environment's `num_actions()`, a constant for tasks with a fixed
    /// action set, so the row and every scan over it compile for that width
    /// (unrolled). It checks each state once, when the environment gives
    /// it, and the width once per run, so the four rows a step reads cost
    /// no bounds checks.
    ///
    /// # Safety
    ///
    /// `state < num_states()` and `actions == num_actions()`: the table has
    /// `num_states · num_actions` values (fixed by [`new`](Self::new)).
    #[inline(always)]
    pub(crate) unsafe fn row_unchecked(&self, state: usize, actions: usize) -> &[f64] {
        debug_assert!(state < self.num_states && actions == self.num_actions.get(), "a row of the table");
        let start = state * actions;
        // SAFETY: start + actions ≤ num_states · num_actions = q.len() by the
        // caller's promise.
        unsafe { self.q.get_unchecked(start..start + actions) }
    }

    /// `Q(s, a)`.
    pub fn value(&self, state: usize, action: usize) -> f64 {
        self.q[state * self.num_actions.get() + action]
    }

    /// The whole table, state-major: `Q(s,a)` is at `s · |A| + a`.
    pub fn table(&self) -> &[f64] {
        &self.q
    }

    /// The trace list.
    pub fn traces(&self) -> &TraceList {
        &self.traces
    }

    /// `max_b Q(s, b)`.
    pub fn max_value(&self, state: usize) -> f64 {
        max_value(self.values(state))
    }

    /// The one-step target `r + γ·max_b Q(s', b)`, or `r` if `s'` is terminal.
    ///
    /// It is Δ's target (Eq. 3, A1:15) before the update and REC-local's
    /// performance measure ρ (A1:33) after it. For ρ we follow A1:33, which
    /// has the discount γ; the paper's Eq. 11 omits it (`ρ = r + max_b
    /// Q(s',b)`). With γ = 1 the two agree (docs/MODEL.md §3).
    ///
    /// # Panics
    ///
    /// If `next_state` is not one of the table's.
    pub fn target(&self, reward: f64, next_state: usize, terminal: bool) -> f64 {
        if terminal { reward } else { reward + self.params.gamma * self.max_value(next_state) }
    }

    /// Clears the trace list: call at the start of every episode (docs/MODEL.md §1.6).
    pub fn begin_episode(&mut self) {
        self.traces.clear();
    }

    /// One learning step, A1:14-31, with this step's trace decay `lambda`
    /// and step size `alpha` (the values the learner's λ and α slots
    /// produced for the state `t` starts in; [`QLambdaParams`]' `lambda` and
    /// `alpha` are not read here). Returns the TD error Δ.
    ///
    /// - `lambda` is λ(s_t): the traces left by the earlier steps decay by
    ///   γ·λ(s_t) before this step credits them. Algorithm 1 decays them at
    ///   the end of the previous step (A1:24) with the same λ; deferring the
    ///   decay to here gives the state-dependent λ(s′) of docs/MODEL.md §7,
    ///   and with a fixed λ the same numbers.
    /// - `alpha` is the step size of the visited pair: its trace entry keeps
    ///   it, and every later credit to that pair uses it (per-pair α,
    ///   docs/MODEL.md §7).
    ///
    /// `on_update(s_e, α_e·Δ·e(s_e,a_e))` is called for every value it
    /// changes, with the change, once all are made, in the order they were
    /// made; VDBE-Softmax adapts its ε(s_e) from them (Eq. 7).
    ///
    /// # Panics
    ///
    /// If a state or the action of `t` is outside the table.
    #[inline]
    pub fn learn(&mut self, t: &Transition, lambda: f64, alpha: f64, mut on_update: impl FnMut(usize, f64)) -> f64 {
        let states = self.num_states;
        assert!(t.state < states && t.next_state < states, "the transition's states are not the table's");
        let each = |changes: ValueChanges| changes.for_each(&mut on_update);
        // SAFETY: both states checked just now; the width is the table's.
        unsafe { self.learn_unchecked(t, self.num_actions, lambda, alpha, false, Some(each)) }
    }

    /// [`learn`](Self::learn) with rows of width `actions`, without
    /// checking the states (see [`row_unchecked`](Self::row_unchecked)).
    /// The action is checked: it comes from a policy.
    ///
    /// The changes go to `on_update`, unless it is `None` (the learner's
    /// policy ignores them), in pairs (VDBE's Eq. 7 computes two
    /// exponentials at once) and the last one alone if their number is odd.
    ///
    /// `uniform_alpha` says that every listed pair was listed with this
    /// `alpha` (the learner's loops with a fixed α slot: they begin with an
    /// empty list and list every pair with that α). The pass then credits
    /// with `α·Δ`, computed once, instead of reading each pair's own α: the
    /// same products, since `α_e·Δ·e = (α·Δ)·e` when `α_e = α`.
    ///
    /// # Safety
    ///
    /// `t.state` and `t.next_state` are below `num_states()`, and `actions`
    /// is `num_actions()`.
    // Inlined into the learner's step loop (see `Learner::update`).
    #[inline(always)]
    pub(crate) unsafe fn learn_unchecked(
        &mut self,
        t: &Transition,
        actions: NonZeroUsize,
        lambda: f64,
        alpha: f64,
        uniform_alpha: bool,
        mut on_update: Option<impl FnMut(ValueChanges)>,
    ) -> f64 {
        debug_assert!((0.0..=1.0).contains(&lambda) && alpha > 0.0 && alpha <= 1.0, "λ = {lambda}, α = {alpha}");
        debug_assert!(t.state.max(t.next_state) < self.num_states, "the transition's states");
        debug_assert_eq!(actions, self.num_actions, "the row width is the table's");
        let QLambdaParams { gamma, trace_threshold, zero_other_traces, .. } = self.params;
        // Non-zero, so `p / actions` cannot panic.
        let n = actions.get();
        // An action past the row would silently update the next state's.
        // (A constant message: a formatted one grows the step loop.)
        assert!(t.action < n, "the transition's action is not one of the table's actions");
        let pair = t.state * n + t.action;
        // SAFETY: the caller's states are rows of the table. (For `pair` and
        // the traced pairs below: the action is checked above, so `pair` is
        // in the table; every pair on the trace list was such a `pair` when
        // it was listed, and only this function lists.)
        let (values, next_values) = unsafe { (self.row_unchecked(t.state, n), self.row_unchecked(t.next_state, n)) };
        let value = values[t.action];

        // A1:15 — Δ ← r + γ·max_b Q(s',b) − Q(s,a)
        let target = if t.terminal { t.reward } else { t.reward + gamma * max_value_fast(next_values) };
        let td_error = target - value;

        // A1:18-19 — greedy test on the values before this update; ties count.
        let greedy = value == max_value_fast(values);

        if greedy {
            // A1:17 and A1:20-27 in one pass — the earlier traces decay by
            // γ·λ(s_t) and those below Θ leave; e(s,a) ← 1 (replacing, the
            // state's other actions zeroed if so configured); every traced
            // pair is credited with its own α.
            let row = zero_other_traces.then(|| t.state * n..(t.state + 1) * n);
            let q = &mut self.q;
            let alpha_td_error = alpha * td_error;
            let change = move |alpha_p: f64, trace: f64| {
                if uniform_alpha { alpha_td_error * trace } else { alpha_p * td_error * trace }
            };
            self.traces.decay_replace_credit(
                gamma * lambda,
                trace_threshold,
                pair,
                alpha,
                row,
                #[inline(always)]
                |p, alpha_p, trace| {
                    // A1:21 — Q(s_e,a_e) += α_e·Δ·e(s_e,a_e)
                    // SAFETY: a listed pair (see above).
                    unsafe { *q.get_unchecked_mut(p) += change(alpha_p, trace) };
                },
            );
            // The list now holds the credited pairs, in the order credited.
            if let Some(on_update) = &mut on_update {
                let by_state = |e: &TraceEntry| (e.pair / actions, change(e.alpha, e.trace));
                let mut twos = self.traces.entries().chunks_exact(2);
                for two in &mut twos {
                    on_update(ValueChanges::Two([by_state(&two[0]), by_state(&two[1])]));
                }
                if let [last] = twos.remainder() {
                    on_update(ValueChanges::One(by_state(last)));
                }
            }
        } else {
            // A1:29-30 — exploratory action: one-step backup, traces cut.
            let change = alpha * td_error;
            // SAFETY: see above.
            unsafe { *self.q.get_unchecked_mut(pair) += change };
            if let Some(on_update) = &mut on_update {
                on_update(ValueChanges::One((t.state, change)));
            }
            self.traces.clear();
        }
        td_error
    }
}

/// Changes `α_e·Δ·e(s_e,a_e)` of action values, each with the state `s_e`
/// of its value, as a learning step hands them over: one, or two in their
/// order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum ValueChanges {
    /// One change.
    One((usize, f64)),
    /// Two changes, the first one first.
    Two([(usize, f64); 2]),
}

impl ValueChanges {
    /// `f(s_e, change)` for each change, in order.
    #[inline(always)]
    pub(crate) fn for_each(self, mut f: impl FnMut(usize, f64)) {
        match self {
            Self::One((state, change)) => f(state, change),
            Self::Two(two) => two.into_iter().for_each(|(state, change)| f(state, change)),
        }
    }
}

/// [`max_value`] of a row whose first value is not NaN; NaN if it is.
///
/// One `maxsd` fewer a scan than `max_value`, which starts from −∞ so that
/// it skips every NaN: this one starts from the first value. The learning
/// step takes it as it is: a NaN in Q stays NaN whatever the step makes of
/// it (an experiment reports it as a numerical error). The greedy choice
/// falls back to `max_value` where it gives NaN.
#[inline(always)]
pub(crate) fn max_value_fast(values: &[f64]) -> f64 {
    let (&first, rest) = values.split_first().expect("a row has an action");
    rest.iter().fold(first, |best, &q| if q > best { q } else { best })
}

/// The largest of `values` that are not NaN (−∞ if there is none).
pub(crate) fn max_value(values: &[f64]) -> f64 {
    // A plain comparison, not `f64::max`: one `maxsd` a value, which keeps
    // `best` where `q` is NaN, and no other NaN handling.
    values.iter().fold(f64::NEG_INFINITY, |best, &q| if q > best { q } else { best })
}
