//! A finite Markov decision process given as a table, and the environment
//! that steps from it.
//!
//! [`TabularModel`] lists, for every state-action pair, its outcomes
//! (probability, successor, reward, terminal), as Gymnasium's toy-text
//! tasks list them in `env.unwrapped.P`, and a start distribution. The
//! toy-text tasks ([`FrozenLakeSettings`](super::FrozenLakeSettings),
//! [`CliffWalkingSettings`](super::CliffWalkingSettings),
//! [`TaxiSettings`](super::TaxiSettings)) build one once; a
//! [`ModelEnvironment`] steps from it without allocating.
//!
//! Sampling is ours, not NumPy's: an outcome is drawn as Gymnasium's
//! `categorical_sample` does (the first outcome whose cumulative probability
//! exceeds one uniform draw in [0, 1)), from the run's generator, and a pair
//! with a single outcome (a deterministic move) draws nothing. What equals
//! Gymnasium is the model, not the random streams.

use std::fmt;
use std::sync::Arc;

use rand::{Rng, RngExt};

use super::{Environment, Step};

/// One outcome of a state-action pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// Its probability, in [0, 1].
    pub probability: f64,
    /// The successor state.
    pub next_state: usize,
    /// The reward.
    pub reward: f64,
    /// Whether the episode ends there.
    pub terminal: bool,
    /// For a terminal outcome, the index of its kind in the model's
    /// [`goal_names`](TabularModel::goal_names) (0 otherwise).
    pub goal: usize,
}

/// Why a table is not a model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// No states or no actions.
    #[error("a model needs at least one state and one action ({states} states, {actions} actions)")]
    Empty {
        /// States.
        states: usize,
        /// Actions.
        actions: usize,
    },
    /// A pair's probabilities are not a distribution, or an outcome is out of range.
    #[error("state {state}, action {action}: {problem}")]
    Outcomes {
        /// The state.
        state: usize,
        /// The action.
        action: usize,
        /// What is wrong.
        problem: String,
    },
    /// The start distribution is not one.
    #[error("start distribution: {0}")]
    Start(String),
}

/// Probabilities may sum to 1 within this (Gymnasium's FrozenLake sums
/// 1/3 + 2 · 0.33333333333333337 = 1 + 2⁻⁵²).
const SUM_TOLERANCE: f64 = 1e-9;

/// A finite MDP: outcomes per state-action pair, and where episodes start.
#[derive(Debug, Clone, PartialEq)]
pub struct TabularModel {
    num_states: usize,
    num_actions: usize,
    /// The outcomes of pair `s·A + a` are `outcomes[offsets[i]..offsets[i + 1]]`.
    offsets: Vec<usize>,
    outcomes: Vec<Outcome>,
    /// Cumulative probability of each outcome within its pair's list.
    cumulative: Vec<f64>,
    /// Start states with positive probability, and their cumulative probability.
    start: Vec<(usize, f64)>,
    goal_names: &'static [&'static str],
}

impl TabularModel {
    /// Builds a model of `num_states` × `num_actions` pairs: `outcomes(s, a,
    /// list)` pushes the outcomes of each pair onto `list` (called in state,
    /// then action order), `start` gives each start state's probability,
    /// `goal_names` the kinds of terminal outcome.
    ///
    /// # Errors
    /// A pair without outcomes, probabilities that are negative or do not
    /// sum to 1, a successor out of range, a non-finite reward, a goal index
    /// without a name, or a start distribution that is not one.
    pub fn new(
        num_states: usize,
        num_actions: usize,
        goal_names: &'static [&'static str],
        start: &[(usize, f64)],
        mut outcomes: impl FnMut(usize, usize, &mut Vec<Outcome>),
    ) -> Result<Self, ModelError> {
        if num_states == 0 || num_actions == 0 {
            return Err(ModelError::Empty { states: num_states, actions: num_actions });
        }
        let mut model = TabularModel {
            num_states,
            num_actions,
            offsets: vec![0],
            outcomes: Vec::new(),
            cumulative: Vec::new(),
            start: Vec::new(),
            goal_names,
        };
        for state in 0..num_states {
            for action in 0..num_actions {
                let first = model.outcomes.len();
                outcomes(state, action, &mut model.outcomes);
                let fail = |problem: String| ModelError::Outcomes { state, action, problem };
                let list = &model.outcomes[first..];
                if list.is_empty() {
                    return Err(fail("no outcomes".into()));
                }
                let mut total = 0.0;
                for o in list {
                    if !(0.0..=1.0).contains(&o.probability) {
                        return Err(fail(format!("probability {} is not in [0, 1]", o.probability)));
                    }
                    if o.next_state >= num_states {
                        return Err(fail(format!("successor {} is not one of the {num_states} states", o.next_state)));
                    }
                    if !o.reward.is_finite() {
                        return Err(fail(format!("reward {} is not finite", o.reward)));
                    }
                    if o.goal >= goal_names.len().max(1) {
                        return Err(fail(format!("goal {} has no name in {goal_names:?}", o.goal)));
                    }
                    total += o.probability;
                    model.cumulative.push(total);
                }
                if (total - 1.0).abs() > SUM_TOLERANCE {
                    return Err(fail(format!("probabilities sum to {total}, not 1")));
                }
                model.offsets.push(model.outcomes.len());
            }
        }
        let mut total = 0.0;
        for &(state, p) in start {
            if state >= num_states || !(0.0..=1.0).contains(&p) {
                return Err(ModelError::Start(format!("state {state} with probability {p}")));
            }
            if p > 0.0 {
                total += p;
                model.start.push((state, total));
            }
        }
        if (total - 1.0).abs() > SUM_TOLERANCE {
            return Err(ModelError::Start(format!("probabilities sum to {total}, not 1")));
        }
        Ok(model)
    }

    /// Number of states.
    pub fn num_states(&self) -> usize {
        self.num_states
    }

    /// Number of actions in every state.
    pub fn num_actions(&self) -> usize {
        self.num_actions
    }

    /// The kinds of terminal outcome, by [`Outcome::goal`].
    pub fn goal_names(&self) -> &'static [&'static str] {
        self.goal_names
    }

    /// The outcomes of `action` in `state`, in the order the task lists them.
    ///
    /// # Panics
    /// If `state` or `action` is out of range.
    pub fn outcomes(&self, state: usize, action: usize) -> &[Outcome] {
        let i = self.pair(state, action);
        &self.outcomes[self.offsets[i]..self.offsets[i + 1]]
    }

    /// The start states with positive probability, and each one's probability.
    pub fn start_distribution(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        let mut before = 0.0;
        self.start.iter().map(move |&(state, cumulative)| {
            let p = cumulative - before;
            before = cumulative;
            (state, p)
        })
    }

    fn pair(&self, state: usize, action: usize) -> usize {
        assert!(state < self.num_states && action < self.num_actions, "no pair ({state}, {action}) in this model");
        state * self.num_actions + action
    }

    /// Draws an outcome of `action` in `state`: nothing is drawn for a
    /// single outcome; else one uniform `u` in [0, 1) picks the first
    /// outcome whose cumulative probability exceeds `u` (the last one of
    /// positive probability should rounding leave `u` above them all).
    pub fn sample<R: Rng + ?Sized>(&self, state: usize, action: usize, rng: &mut R) -> &Outcome {
        let i = self.pair(state, action);
        let (first, end) = (self.offsets[i], self.offsets[i + 1]);
        if end - first == 1 {
            return &self.outcomes[first];
        }
        let u: f64 = rng.random();
        let k = first + self.cumulative[first..end].partition_point(|&c| c <= u);
        if k < end {
            &self.outcomes[k]
        } else {
            self.outcomes[first..end].iter().rev().find(|o| o.probability > 0.0).expect("probabilities sum to 1")
        }
    }

    /// Draws a start state (nothing is drawn when there is only one).
    pub fn sample_start<R: Rng + ?Sized>(&self, rng: &mut R) -> usize {
        if let [(state, _)] = self.start[..] {
            return state;
        }
        let u: f64 = rng.random();
        let k = self.start.partition_point(|&(_, c)| c <= u);
        self.start.get(k).unwrap_or(&self.start[self.start.len() - 1]).0
    }

    /// Every outcome as a row `(state, action, outcome)`, sorted by state,
    /// action, probability, successor, reward, terminal: the order of
    /// [`write_csv`](Self::write_csv).
    pub fn sorted_rows(&self) -> Vec<(usize, usize, Outcome)> {
        let mut rows: Vec<(usize, usize, Outcome)> = (0..self.num_states)
            .flat_map(|s| (0..self.num_actions).flat_map(move |a| self.outcomes(s, a).iter().map(move |o| (s, a, *o))))
            .collect();
        rows.sort_by(|(s, a, x), (t, b, y)| {
            (s, a)
                .cmp(&(t, b))
                .then(x.probability.total_cmp(&y.probability))
                .then(x.next_state.cmp(&y.next_state))
                .then(x.reward.total_cmp(&y.reward))
                .then(x.terminal.cmp(&y.terminal))
        });
        rows
    }

    /// Writes the model as CSV, `state,action,probability,next_state,reward,terminal`:
    /// one row per outcome (an outcome listed twice, as Gymnasium's
    /// FrozenLake lists a slide into the wall, is two rows), sorted as
    /// [`sorted_rows`](Self::sorted_rows), numbers in Rust's shortest
    /// round-trip form.
    ///
    /// # Errors
    /// Those of `out`.
    pub fn write_csv(&self, out: &mut impl fmt::Write) -> fmt::Result {
        writeln!(out, "state,action,probability,next_state,reward,terminal")?;
        for (s, a, o) in self.sorted_rows() {
            writeln!(out, "{s},{a},{},{},{},{}", o.probability, o.next_state, o.reward, o.terminal)?;
        }
        Ok(())
    }
}

/// A task that steps from a [`TabularModel`]: states and actions are the
/// model's, each step draws an outcome of the current pair, each episode a
/// start state. Clones share the model.
#[derive(Debug, Clone)]
pub struct ModelEnvironment {
    model: Arc<TabularModel>,
    state: usize,
    goal: usize,
}

impl ModelEnvironment {
    /// A task on `model`, in its first start state until [`reset`](Environment::reset).
    pub fn new(model: TabularModel) -> Self {
        let state = model.start[0].0;
        Self { model: Arc::new(model), state, goal: 0 }
    }

    /// The current state.
    pub fn state(&self) -> usize {
        self.state
    }
}

impl Environment for ModelEnvironment {
    fn num_states(&self) -> usize {
        self.model.num_states
    }

    fn num_actions(&self) -> usize {
        self.model.num_actions
    }

    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) -> usize {
        self.state = self.model.sample_start(rng);
        self.state
    }

    fn step<R: Rng + ?Sized>(&mut self, action: usize, rng: &mut R) -> Step {
        let o = *self.model.sample(self.state, action, rng);
        self.state = o.next_state;
        self.goal = o.goal;
        Step { state: o.next_state, reward: o.reward, terminal: o.terminal }
    }

    fn goal_names(&self) -> &'static [&'static str] {
        self.model.goal_names
    }

    fn goal_reached(&self) -> usize {
        self.goal
    }

    fn model(&self) -> Option<&TabularModel> {
        Some(&self.model)
    }
}
