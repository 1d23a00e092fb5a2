//! `Agent`, the Python class: a Q(λ) learner chosen by name at run time,
//! stepped from Python (`act`, `learn`) or trained whole on a `Task` or a
//! Gymnasium environment.

use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use rand::RngExt;
use rec_lambda::agent::Transition;
use rec_lambda::experiment::{ControlSpec, LearnerSpec};
use rec_lambda::run::{RunRng, run_rng};

use crate::convert::{self, index, index_below, insert, to_table, to_toml};
use crate::gym::GymTrainer;
use crate::learner::{self, DynLearner};
use crate::runs::{Horizon, Outcome};
use crate::task::Task;

/// The learner settings of `Agent(...)`, checked by the experiment reader
/// (so with the CLI's messages) inside a placeholder experiment on an
/// episodic task, from which only the learner is kept.
fn learner_spec(settings: toml::Table) -> PyResult<LearnerSpec> {
    let mut table = settings;
    insert(&mut table, "name", toml::Value::String("python-agent".into()));
    insert(&mut table, "environment.kind", toml::Value::String("mountain-car".into()));
    insert(&mut table, "run.runs", toml::Value::Integer(1));
    insert(&mut table, "run.episodes", toml::Value::Integer(1));
    let experiment = convert::experiment(&table, &[], None)?;
    match experiment.cells.as_slice() {
        [cell] => Ok(cell.spec.learner()),
        _ => Err(PyTypeError::new_err("an Agent takes single values, not lists: each setting must be one value")),
    }
}

/// A tabular Q(λ) agent with replacing traces (Watkins' cut), one of the
/// policies `egreedy`, `softmax`, `mbe`, `vdbe-softmax` and one of the
/// exploration controls `fixed`, `rec-local`, `rec-global`.
#[pyclass(module = "rec_lambda._core", name = "Agent")]
pub struct Agent {
    inner: Box<dyn DynLearner>,
    rng: RunRng,
    spec: LearnerSpec,
    seed: u64,
    states: usize,
    actions: usize,
    /// The state of the step `act` began and `learn` has not finished.
    pending: Option<usize>,
    lengths: Vec<u64>,
    goals: Vec<i64>,
}

/// The first sign of a non-finite learner, as an exception.
fn check_finite(inner: &dyn DynLearner) -> PyResult<()> {
    if inner.is_finite() {
        Ok(())
    } else {
        Err(PyValueError::new_err(
            "the learner's values went non-finite (overflow): use smaller rewards, a smaller alpha, or gamma < 1",
        ))
    }
}

#[pymethods]
impl Agent {
    /// Agent(n_states, n_actions, *, alpha, gamma, lambda_, policy="egreedy", control="fixed", value=None,
    /// boltzmann_temperature=None, trace_threshold=None, zero_other_traces=None, q_init=None, rec=None, meta=None,
    /// seed=0)
    ///
    /// A Q(λ) agent for `n_states` × `n_actions`. Settings are the experiment
    /// file's `[agent]`, `[exploration]` and `[rec]` keys and are checked as
    /// the CLI checks them (same messages): `alpha` ∈ (0, 1], `gamma` ∈ (0, 1],
    /// `lambda_` ∈ [0, 1] (fixed values); `policy` one of `egreedy`, `softmax`,
    /// `mbe`, `vdbe-softmax`; `control` one of `fixed` (then `value`: ε ∈ [0, 1]
    /// or τ, φ > 0), `rec-local`, `rec-global`; `rec` a dict of REC settings
    /// (`{"sigma_init": 0.3, "softmax": {"theta_max": 2}}`); `meta` a dict of
    /// the learned λ and α slots, the file's `[meta.lambda]` and `[meta.alpha]`
    /// (`{"lambda": {"control": "rec-segment"}, "alpha": {"control": "rec-local"}}`;
    /// docs/MODEL.md §7). Every random draw comes from one xoshiro256++
    /// generator seeded from `seed`.
    #[new]
    #[pyo3(signature = (n_states, n_actions, *, alpha, gamma, lambda_, policy=None, control=None,
        value=None, boltzmann_temperature=None, trace_threshold=None, zero_other_traces=None, q_init=None, rec=None, meta=None, seed=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        n_states: &Bound<'_, PyAny>,
        n_actions: &Bound<'_, PyAny>,
        alpha: &Bound<'_, PyAny>,
        gamma: &Bound<'_, PyAny>,
        lambda_: &Bound<'_, PyAny>,
        policy: Option<Bound<'_, PyAny>>,
        control: Option<Bound<'_, PyAny>>,
        value: Option<&Bound<'_, PyAny>>,
        boltzmann_temperature: Option<&Bound<'_, PyAny>>,
        trace_threshold: Option<&Bound<'_, PyAny>>,
        zero_other_traces: Option<&Bound<'_, PyAny>>,
        q_init: Option<&Bound<'_, PyAny>>,
        rec: Option<&Bound<'_, PyAny>>,
        meta: Option<&Bound<'_, PyAny>>,
        seed: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let py = n_states.py();
        let policy = policy.unwrap_or_else(|| PyString::new(py, "egreedy").into_any());
        let control = control.unwrap_or_else(|| PyString::new(py, "fixed").into_any());
        let states = index("n_states", n_states)?;
        let actions = index("n_actions", n_actions)?;
        for (name, n) in [("n_states", states), ("n_actions", actions)] {
            if n < 1 {
                return Err(PyValueError::new_err(format!("{name} = {n} is not allowed: use {name} ≥ 1")));
            }
        }
        let seed = match seed {
            Some(seed) => index("seed", seed)?,
            None => 0,
        };
        if seed < 0 {
            return Err(PyValueError::new_err(format!("seed = {seed} is not allowed: use an integer ≥ 0")));
        }
        let mut table = toml::Table::new();
        let scalars: [(&str, Option<&Bound<'_, PyAny>>); 10] = [
            ("agent.alpha", Some(alpha)),
            ("agent.gamma", Some(gamma)),
            ("agent.lambda", Some(lambda_)),
            ("agent.trace_threshold", trace_threshold),
            ("agent.zero_other_traces", zero_other_traces),
            ("agent.q_init", q_init),
            ("exploration.policy", Some(&policy)),
            ("exploration.control", Some(&control)),
            ("exploration.value", value),
            ("exploration.boltzmann_temperature", boltzmann_temperature),
        ];
        for (path, obj) in scalars {
            let Some(obj) = obj else { continue };
            let v = to_toml(path, obj)?;
            if matches!(v, toml::Value::Array(_) | toml::Value::Table(_)) {
                return Err(PyTypeError::new_err(format!("`{path}` must be a single value, found {}", obj.repr()?)));
            }
            insert(&mut table, path, v);
        }
        for (section, obj, what) in [
            ("rec", rec, "rec must be a dict of REC settings"),
            (
                "meta",
                meta,
                "meta must be a dict of the λ and α slots: {\"lambda\": {\"control\": ...}, \"alpha\": {...}}",
            ),
        ] {
            let Some(obj) = obj else { continue };
            let dict = obj.cast::<PyDict>().map_err(|_| PyTypeError::new_err(what))?;
            table.insert(section.into(), toml::Value::Table(to_table(section, dict)?));
        }
        let spec = learner_spec(table)?;
        let inner = learner::build(&spec, states as usize, actions as usize).map_err(|e| convert::value_error(&e))?;
        Ok(Self {
            inner,
            rng: run_rng(seed as u64, 0, 0),
            spec,
            seed: seed as u64,
            states: states as usize,
            actions: actions as usize,
            pending: None,
            lengths: Vec::new(),
            goals: Vec::new(),
        })
    }

    /// The first half of a step: draws this step's exploration parameter and
    /// returns the policy's action in `state` (0 ≤ state < n_states).
    fn act(&mut self, state: &Bound<'_, PyAny>) -> PyResult<usize> {
        let state = index_below("state", state, self.states, "the agent's states")?;
        let action = self.inner.act(state, &mut self.rng);
        self.pending = Some(state);
        Ok(action)
    }

    /// The second half of a step: the Q(λ) update for the transition from
    /// the state `act` was called with. `terminated` cuts bootstrapping;
    /// `truncated` (a time limit) does not: the step bootstraps, and the
    /// caller starts a new episode with `begin_episode`.
    #[pyo3(signature = (state, action, reward, next_state, terminated, truncated=false))]
    fn learn(
        &mut self,
        state: &Bound<'_, PyAny>,
        action: &Bound<'_, PyAny>,
        reward: f64,
        next_state: &Bound<'_, PyAny>,
        terminated: bool,
        truncated: bool,
    ) -> PyResult<()> {
        let _ = truncated;
        let state = index_below("state", state, self.states, "the agent's states")?;
        let action = index_below("action", action, self.actions, "the agent's actions")?;
        let next_state = index_below("next_state", next_state, self.states, "the agent's states")?;
        if !reward.is_finite() {
            return Err(PyValueError::new_err(format!("reward = {reward}: rewards must be finite")));
        }
        self.check_pending(state)?;
        self.inner.learn(&Transition { state, action, reward, next_state, terminal: terminated });
        self.pending = None;
        Ok(())
    }

    /// Starts an episode: clears the traces; REC-global draws its θ.
    fn begin_episode(&mut self) {
        self.inner.begin_episode(&mut self.rng);
        self.pending = None;
    }

    /// Ends an episode with its undiscounted return (REC-global learns from it).
    fn end_episode(&mut self, episode_return: f64) -> PyResult<()> {
        if !episode_return.is_finite() {
            return Err(PyValueError::new_err(format!("episode_return = {episode_return}: it must be finite")));
        }
        self.inner.end_episode(episode_return);
        Ok(())
    }

    /// train(env, episodes=None, steps=None, max_episode_steps=None, seed=None) -> numpy.ndarray
    ///
    /// Learns on `env` for `episodes` episodes or `steps` steps (one of the
    /// two) and returns one undiscounted return per episode (on a continuing
    /// `Task`, the crawler, one reward per step). `env` is a Gymnasium
    /// environment with a `Discrete` observation space (the loop runs in Rust
    /// and calls `env.reset`/`env.step`; the first reset gets `seed`, default
    /// the agent's seed), or a `rec_lambda.Task`, run whole inside Rust
    /// with the GIL released, as the CLI runs a cell (the task draws from the
    /// agent's generator). `max_episode_steps` cuts episodes (truncation,
    /// which bootstraps); a `Task`'s default is its own limit.
    #[pyo3(signature = (env, episodes=None, steps=None, max_episode_steps=None, seed=None))]
    fn train<'py>(
        &mut self,
        py: Python<'py>,
        env: &Bound<'py, PyAny>,
        episodes: Option<&Bound<'py, PyAny>>,
        steps: Option<&Bound<'py, PyAny>>,
        max_episode_steps: Option<&Bound<'py, PyAny>>,
        seed: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let count = |name: &str, obj: Option<&Bound<'py, PyAny>>| -> PyResult<Option<u64>> {
            obj.map(|o| {
                let n = index(name, o)?;
                if n < 1 {
                    return Err(PyValueError::new_err(format!("{name} = {n} is not allowed: use {name} ≥ 1")));
                }
                Ok(n as u64)
            })
            .transpose()
        };
        let episodes = count("episodes", episodes)?;
        let steps = count("steps", steps)?;
        let limit = count("max_episode_steps", max_episode_steps)?;
        if episodes.is_some() == steps.is_some() {
            return Err(PyValueError::new_err("give exactly one of episodes= and steps="));
        }
        self.pending = None;
        if let Ok(task) = env.cast::<Task>() {
            let mut task = task.borrow_mut();
            if task.n_states() != self.states || task.n_actions() != self.actions {
                return Err(PyValueError::new_err(format!(
                    "the task has {} states × {} actions but the agent {} × {}: build the agent for the task \
                     (Agent(task.n_states, task.n_actions, ...))",
                    task.n_states(),
                    task.n_actions(),
                    self.states,
                    self.actions
                )));
            }
            let limit = limit.or(task.max_episode_steps());
            let horizon = match (episodes, steps) {
                (Some(episodes), _) => {
                    let max_steps = limit.ok_or_else(|| {
                        PyValueError::new_err(format!(
                            "{} is a continuing task (one endless episode): train it for steps=, or give \
                             max_episode_steps=",
                            task.kind()
                        ))
                    })?;
                    Horizon::Episodes { episodes, max_steps }
                }
                (None, Some(steps)) => Horizon::Steps { steps, max_steps: limit },
                (None, None) => unreachable!("checked above"),
            };
            let Self { inner, rng, spec, .. } = self;
            let task = &mut *task;
            let outcome =
                py.detach(|| task.train(inner.as_mut(), spec, horizon, rng)).map_err(|e| convert::value_error(&e))?;
            return self.trained(py, outcome);
        }
        let mut gym = GymTrainer { learner: self.inner.as_mut(), rng: &mut self.rng, states: self.states };
        let outcome = gym.train(env, episodes, steps, limit, seed, self.seed)?;
        self.trained(py, outcome)
    }

    /// Q(s, a) as a (n_states, n_actions) float64 array (a copy).
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let table = self.inner.agent().table().to_vec();
        PyArray1::from_vec(py, table).reshape([self.states, self.actions])
    }

    /// The greedy action of every state (lowest index among ties), shape (n_states,).
    fn greedy_policy<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        let agent = self.inner.agent();
        let greedy = (0..self.states)
            .map(|s| {
                let row = agent.values(s);
                let best = row.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                row.iter().position(|&q| q == best).unwrap_or(0) as i64
            })
            .collect();
        PyArray1::from_vec(py, greedy)
    }

    /// REC's learned means μ in θ space: per state (shape (n_states,)) under
    /// REC-local, a float under REC-global, None under a fixed control.
    #[getter]
    fn mu<'py>(&self, py: Python<'py>) -> PyResult<Option<Py<PyAny>>> {
        self.gaussian_part(py, |(mu, _)| mu)
    }

    /// REC's learned standard deviations σ, shaped as `mu`.
    #[getter]
    fn sigma<'py>(&self, py: Python<'py>) -> PyResult<Option<Py<PyAny>>> {
        self.gaussian_part(py, |(_, sigma)| sigma)
    }

    /// VDBE-Softmax's per-state exploration rate ε(s), shape (n_states,); None for other policies.
    #[getter]
    fn epsilon<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner.exploration_rates().map(|e| PyArray1::from_vec(py, e))
    }

    /// The (exploration, lambda, alpha) values of the step `act` began and `learn` has not finished, else None.
    #[getter]
    fn step_parameters(&self) -> Option<(f64, f64, f64)> {
        self.inner.exploration()
    }

    /// Episode lengths of the last `train` call.
    #[getter]
    fn episode_lengths<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u64>> {
        PyArray1::from_vec(py, self.lengths.clone())
    }

    /// How each episode of the last `train` ended: the goal index (0 for a
    /// Gymnasium termination), −1 at the step limit.
    #[getter]
    fn episode_goals<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        PyArray1::from_vec(py, self.goals.clone())
    }

    #[getter]
    fn n_states(&self) -> usize {
        self.states
    }

    #[getter]
    fn n_actions(&self) -> usize {
        self.actions
    }

    #[getter]
    fn policy(&self) -> &'static str {
        self.spec.policy.kind.name()
    }

    #[getter]
    fn control(&self) -> &'static str {
        self.spec.control.name()
    }

    #[getter]
    fn alpha(&self) -> f64 {
        self.spec.agent.alpha
    }

    #[getter]
    fn gamma(&self) -> f64 {
        self.spec.agent.gamma
    }

    #[getter]
    fn lambda_(&self) -> f64 {
        self.spec.agent.lambda
    }

    #[getter]
    fn seed(&self) -> u64 {
        self.seed
    }

    /// Re-seeds the agent's generator (the values are kept).
    fn reseed(&mut self, seed: &Bound<'_, PyAny>) -> PyResult<()> {
        let seed = index("seed", seed)?;
        if seed < 0 {
            return Err(PyValueError::new_err(format!("seed = {seed} is not allowed: use an integer ≥ 0")));
        }
        self.seed = seed as u64;
        self.rng = run_rng(self.seed, 0, 0);
        Ok(())
    }

    /// A uniform random number in [0, 1) from the agent's generator (for tests).
    fn _draw(&mut self) -> f64 {
        self.rng.random()
    }

    fn __repr__(&self) -> String {
        let a = &self.spec.agent;
        format!(
            "Agent(n_states={}, n_actions={}, alpha={}, gamma={}, lambda_={}, policy={:?}, control={:?}, seed={})",
            self.states,
            self.actions,
            a.alpha,
            a.gamma,
            a.lambda,
            self.policy(),
            self.control(),
            self.seed
        )
    }
}

impl Agent {
    /// Refuses a `learn` of a step `act` did not begin in `state`.
    fn check_pending(&self, state: usize) -> PyResult<()> {
        match self.pending {
            Some(s) if s == state => Ok(()),
            Some(s) => Err(PyValueError::new_err(format!(
                "learn(state={state}, ...) after act({s}): the transition must start in the state act was called with"
            ))),
            None => Err(PyValueError::new_err(
                "learn without act: call act(state) first, then learn with the transition it led to",
            )),
        }
    }

    /// The end of a `train`: refuses a learner gone non-finite, keeps the
    /// episodes' lengths and goals, and returns the returns.
    fn trained<'py>(&mut self, py: Python<'py>, outcome: Outcome) -> PyResult<Bound<'py, PyArray1<f64>>> {
        check_finite(self.inner.as_ref())?;
        self.lengths = outcome.lengths;
        self.goals = outcome.goals;
        Ok(PyArray1::from_vec(py, outcome.returns))
    }

    fn gaussian_part(&self, py: Python<'_>, pick: fn((f64, f64)) -> f64) -> PyResult<Option<Py<PyAny>>> {
        let g = self.inner.gaussians();
        Ok(match self.spec.control {
            ControlSpec::Fixed { .. } => None,
            ControlSpec::RecGlobal(_) | ControlSpec::RecSegment(_) => {
                Some(pick(g[0]).into_pyobject(py)?.into_any().unbind())
            }
            ControlSpec::RecLocal(_) => {
                Some(PyArray1::from_vec(py, g.into_iter().map(pick).collect()).into_any().unbind())
            }
        })
    }
}
