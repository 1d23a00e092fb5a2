//! What a cell's work holds in memory, predicted from its settings before
//! anything is allocated: a front end can refuse a plan that does not fit
//! rather than be killed half-way through it.
//!
//! Each figure is an upper bound built from the sizes of the types the runs
//! allocate (docs/PERFORMANCE.md compares it with measured peaks): the
//! per-state arrays of the Q table, the traces at their longest (every pair
//! traced), the policy and the controls, and the per-state statistics. A
//! task's own data (the robot's reward model, a map) is small and left to
//! the front end's fixed allowance.

use std::mem::size_of;

use super::controls::ControlSpec;
use super::environments::EnvironmentSpec;
use super::policies::PolicyKind;
use super::spec::{CellSpec, metric_names};
use crate::agent::TraceEntry;
use crate::control::GaussianReinforce;
use crate::settings::SettingError;
use crate::stats::RunningStats;

/// The memory of one cell's work, in bytes, as upper bounds.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CellMemory {
    /// The task's number of states.
    pub states: usize,
    /// Its number of actions.
    pub actions: usize,
    /// One chunk being computed, its statistics aside: the learner as built
    /// and the copy the current run changes, with every pair traced.
    pub chunk: u64,
    /// One set of the cell's statistics ([`CellStats`](super::CellStats)):
    /// a chunk's, or the cell's total.
    pub stats: u64,
    /// One run's Q table, as kept for saving (`--save-q`).
    pub table: u64,
    /// One run's summary metrics, which the statistics keep for every run
    /// ([`CellStats::per_run`](super::CellStats::per_run)): add it once per
    /// run to `stats`.
    pub per_run: u64,
}

impl CellSpec {
    /// The memory its work holds ([`CellMemory`]); builds the task only to
    /// count its states and actions.
    ///
    /// ```
    /// use rec_lambda::agent::QLambdaParams;
    /// use rec_lambda::experiment::*;
    ///
    /// let cell = CellSpec {
    ///     environment: EnvironmentSpec::MountainCar { bins: [100, 100] },
    ///     agent: QLambdaParams::new(0.1, 1.0, 0.9)?,
    ///     policy: PolicySpec::new(PolicyKind::Egreedy),
    ///     control: ControlSpec::Fixed { value: 0.1 },
    ///     horizon: Horizon::Episodes { episodes: 100, max_steps: 10_000 },
    ///     curve_bin: 1,
    ///     meta: MetaSpec::default(),
    /// };
    /// let memory = cell.memory()?;
    /// assert_eq!((memory.states, memory.actions), (10_000, 3));
    /// assert_eq!(memory.table, 10_000 * 3 * 8); // one f64 per pair
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// A user's task that cannot be built from the cell's settings.
    pub fn memory(&self) -> Result<CellMemory, SettingError> {
        let (states, actions) = self.environment.shape()?;
        let (s, pairs) = (states as u64, states as u64 * actions as u64);
        let per_state_controls: u64 = std::iter::once(&self.control)
            .chain(self.meta.lambda.iter().map(|slot| &slot.control))
            .chain(self.meta.alpha.iter().map(|slot| &slot.control))
            .map(|control| match control {
                ControlSpec::RecLocal(_) => s * size_of::<GaussianReinforce>() as u64,
                ControlSpec::Fixed { .. } | ControlSpec::RecGlobal(_) | ControlSpec::RecSegment(_) => 0,
            })
            .sum();
        let policy = match self.policy.kind {
            PolicyKind::VdbeSoftmax => s * size_of::<f64>() as u64,
            PolicyKind::Egreedy | PolicyKind::Softmax | PolicyKind::Mbe => actions as u64 * size_of::<f64>() as u64,
        };
        let table = pairs * size_of::<f64>() as u64;
        let learner = table + policy + per_state_controls;
        let traces = pairs * size_of::<TraceEntry>() as u64;
        let names = metric_names(self);
        let row = |metrics: usize| (size_of::<Vec<RunningStats>>() + metrics * size_of::<RunningStats>()) as u64;
        let bins = self.horizon.bins(self.curve_bin) as u64;
        let stats = s * row(names.state.len()) + bins * row(names.curve.len()) + row(names.summary.len());
        let per_run = (names.summary.len() * size_of::<f64>()) as u64;
        Ok(CellMemory { states, actions, chunk: 2 * learner + traces, stats, table, per_run })
    }
}

impl EnvironmentSpec {
    /// Its numbers of states and actions; builds the task to count them.
    ///
    /// # Errors
    /// A user's task that cannot be built from these settings.
    pub fn shape(&self) -> Result<(usize, usize), SettingError> {
        struct Shape;
        impl super::environments::EnvironmentVisitor for Shape {
            type Output = (usize, usize);
            fn visit<E: crate::env::Environment + Clone + Send + Sync>(self, env: E) -> (usize, usize) {
                (env.num_states(), env.num_actions())
            }
        }
        match self {
            EnvironmentSpec::Custom(custom) => (custom.entry.check)(&custom.values),
            builtin => Ok(builtin.with_env(Shape)),
        }
    }
}
