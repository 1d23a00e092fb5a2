//! `Agent.train` on a Gymnasium environment: the episode loop in Rust,
//! calling the environment's `reset` and `step` in Python.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use rec_lambda::agent::Transition;
use rec_lambda::run::RunRng;

use crate::convert::{index, index_below};
use crate::learner::DynLearner;
use crate::runs::Outcome;

/// An agent's learner and generator, lent to the loop on a Gymnasium
/// environment.
pub struct GymTrainer<'a> {
    /// The learner.
    pub learner: &'a mut dyn DynLearner,
    /// The agent's generator.
    pub rng: &'a mut RunRng,
    /// The agent's number of states: observations must be below it.
    pub states: usize,
}

impl GymTrainer<'_> {
    /// Learns on `env` for `episodes` episodes or `steps` steps (exactly one
    /// is given), each episode cut at `limit` steps if given; the first
    /// reset gets `seed`, else `default_seed`. A Gymnasium termination is
    /// goal 0.
    pub fn train(
        &mut self,
        env: &Bound<'_, PyAny>,
        episodes: Option<u64>,
        steps: Option<u64>,
        limit: Option<u64>,
        seed: Option<&Bound<'_, PyAny>>,
        default_seed: u64,
    ) -> PyResult<Outcome> {
        if !env.hasattr("step")? || !env.hasattr("reset")? {
            return Err(PyTypeError::new_err(format!(
                "env must be a Gymnasium environment (with reset and step) or a rec_lambda.Task, found {}",
                env.get_type().name()?
            )));
        }
        let mut first_seed = match seed {
            Some(s) => Some(index("seed", s)? as u64),
            None => Some(default_seed),
        };
        let mut out = Outcome::default();
        let mut used = 0u64;
        loop {
            let budget = match (steps, limit) {
                (Some(s), Some(l)) => Some((s - used).min(l)),
                (Some(s), None) => Some(s - used),
                (None, l) => l,
            };
            let (total, length, terminated) = self.episode(env, first_seed.take(), budget)?;
            out.returns.push(total);
            out.lengths.push(length);
            out.goals.push(if terminated { 0 } else { -1 });
            used += length;
            let done = match (episodes, steps) {
                (Some(e), _) => out.returns.len() as u64 >= e,
                (None, Some(s)) => used >= s,
                (None, None) => true,
            };
            if done {
                return Ok(out);
            }
        }
    }

    /// One episode of at most `budget` steps: (return, length, terminated).
    fn episode(
        &mut self,
        env: &Bound<'_, PyAny>,
        seed: Option<u64>,
        budget: Option<u64>,
    ) -> PyResult<(f64, u64, bool)> {
        let kwargs = PyDict::new(env.py());
        if let Some(seed) = seed {
            kwargs.set_item("seed", seed)?;
        }
        let reset = env.call_method("reset", (), Some(&kwargs))?;
        let obs = reset.cast::<PyTuple>().map(|t| t.get_item(0)).unwrap_or_else(|_| Ok(reset.clone()))?;
        let mut state = self.observed_state(&obs)?;
        self.learner.begin_episode(self.rng);
        let (mut total, mut length) = (0.0, 0u64);
        loop {
            let action = self.learner.act(state, self.rng);
            let out = env.call_method1("step", (action,))?;
            let out = out.cast::<PyTuple>().map_err(|_| {
                PyTypeError::new_err("env.step must return (observation, reward, terminated, truncated, info)")
            })?;
            if out.len() != 5 {
                return Err(PyTypeError::new_err(format!(
                    "env.step returned {} values: a Gymnasium environment returns (observation, reward, terminated, \
                     truncated, info)",
                    out.len()
                )));
            }
            let next = self.observed_state(&out.get_item(0)?)?;
            let reward: f64 =
                out.get_item(1)?.extract().map_err(|_| PyTypeError::new_err("the reward must be a number"))?;
            if !reward.is_finite() {
                return Err(PyValueError::new_err(format!("reward = {reward}: rewards must be finite")));
            }
            let terminated = out.get_item(2)?.is_truthy()?;
            let truncated = out.get_item(3)?.is_truthy()?;
            self.learner.learn(&Transition { state, action, reward, next_state: next, terminal: terminated });
            total += reward;
            length += 1;
            if terminated || truncated || budget.is_some_and(|b| length >= b) {
                self.learner.end_episode(total);
                return Ok((total, length, terminated));
            }
            state = next;
        }
    }

    /// The state index an observation stands for, checked.
    fn observed_state(&self, obs: &Bound<'_, PyAny>) -> PyResult<usize> {
        if obs.extract::<i64>().is_err() {
            return Err(PyTypeError::new_err(format!(
                "the observation {} is not a state index: Agent learns tabular tasks (a Discrete observation space); \
                 discretise a continuous one first, e.g. with rec_lambda.envs.Discretize",
                obs.repr()?
            )));
        }
        index_below("observation", obs, self.states, "the agent's states")
    }
}
