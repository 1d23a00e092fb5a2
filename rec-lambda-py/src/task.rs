//! `Task`: the built-in tasks (crawling robot, the mountain cars,
//! Gymnasium's toy-text tasks) as Rust environments for Python, each built
//! from its settings by the core (`environment.rs`).

use numpy::PyArray1;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rec_lambda::experiment::{EnvironmentKind, EnvironmentSpec, LearnerSpec};
use rec_lambda::run::{LearnerError, RunRng, run_rng};

use crate::convert::{self, index, index_below, insert, to_toml};
use crate::environment::{self, DynEnvironment};
use crate::learner::DynLearner;
use crate::runs::{Horizon, Outcome};

/// Two float64 arrays, `(lows, highs)`, for Python.
type PyBounds<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// The tasks a [`Task`] can be: every built-in one.
pub const TASK_KINDS: [&str; EnvironmentKind::NAMES.len()] = EnvironmentKind::NAMES;

/// Task(kind, *, seed=0, time_limit=True, **settings)
///
/// A built-in task, `kind` one of `crawler`, `mountain-car`,
/// `two-goal-mountain-car`, `frozen-lake`, `cliff-walking`, `taxi` (the
/// last three equal to Gymnasium's FrozenLake-v1, CliffWalking-v1 and
/// Taxi-v4), with the experiment file's `[environment]` settings as keyword
/// arguments (`reward_noise_sd=0.0`, `bins=[20, 20]`, `map_name="8x8"`,
/// ...), checked as the CLI checks them. States are indices (the mountain
/// cars on their position × velocity grid); `observation` is the continuous
/// state of the cars. `step` truncates at the task's step limit (200, 1000,
/// Gymnasium's for the toy-text tasks; the crawler has none) unless
/// `time_limit=False`. Passed to `Agent.train`, the whole run happens in
/// Rust.
#[pyclass(module = "rec_lambda._core", name = "Task")]
pub struct Task {
    env: Box<dyn DynEnvironment>,
    spec: EnvironmentSpec,
    rng: RunRng,
    limit: Option<u64>,
    time_limit: bool,
    steps: u64,
    state: usize,
    started: bool,
    last_terminal: bool,
}

impl Task {
    pub fn n_states(&self) -> usize {
        self.env.num_states()
    }

    pub fn n_actions(&self) -> usize {
        self.env.num_actions()
    }

    pub fn kind(&self) -> &'static str {
        self.spec.kind()
    }

    /// The step limit a run on this task uses by default.
    pub fn max_episode_steps(&self) -> Option<u64> {
        self.limit
    }

    /// `Agent.train` on the task: [`DynEnvironment::train`]. A fresh episode
    /// must then start with `reset`.
    pub fn train(
        &mut self,
        learner: &mut dyn DynLearner,
        spec: &LearnerSpec,
        horizon: Horizon,
        rng: &mut RunRng,
    ) -> Result<Outcome, LearnerError> {
        let outcome = self.env.train(learner, spec, horizon, rng)?;
        self.started = false;
        Ok(outcome)
    }
}

#[pymethods]
impl Task {
    #[new]
    #[pyo3(signature = (kind, *, seed=None, time_limit=true, **settings))]
    fn new(
        kind: &Bound<'_, PyAny>,
        seed: Option<&Bound<'_, PyAny>>,
        time_limit: bool,
        settings: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let kind_text: String = kind.extract().map_err(|_| {
            PyTypeError::new_err(format!("kind must be a string, one of {}", EnvironmentKind::NAMES.join(", ")))
        })?;
        let kind = EnvironmentKind::from_name(&kind_text).ok_or_else(|| {
            PyValueError::new_err(format!(
                "`environment.kind` = {kind_text:?} is not allowed: use one of {}",
                EnvironmentKind::NAMES.join(", ")
            ))
        })?;
        let seed = match seed {
            Some(seed) => index("seed", seed)?,
            None => 0,
        };
        if seed < 0 {
            return Err(PyValueError::new_err(format!("seed = {seed} is not allowed: use an integer ≥ 0")));
        }
        let mut table = toml::Table::new();
        insert(&mut table, "name", toml::Value::String("python-task".into()));
        insert(&mut table, "environment.kind", toml::Value::String(kind_text.clone()));
        if let Some(settings) = settings {
            for (k, v) in settings.iter() {
                let k: String = k.extract()?;
                let path = format!("environment.{k}");
                let value = to_toml(&path, &v)?;
                insert(&mut table, &path, value);
            }
        }
        for (path, value) in [
            ("agent.alpha", toml::Value::Float(0.5)),
            ("agent.gamma", toml::Value::Float(1.0)),
            ("agent.lambda", toml::Value::Float(0.0)),
            ("exploration.policy", toml::Value::String("egreedy".into())),
            ("exploration.control", toml::Value::String("fixed".into())),
            ("exploration.value", toml::Value::Float(0.1)),
            ("run.runs", toml::Value::Integer(1)),
        ] {
            insert(&mut table, path, value);
        }
        let episodic = kind.decl().is_episodic();
        insert(&mut table, if episodic { "run.episodes" } else { "run.steps" }, toml::Value::Integer(1));
        let experiment = convert::experiment(&table, &[], None)?;
        if experiment.cells.len() != 1 {
            return Err(PyTypeError::new_err("a Task takes single values, not lists to sweep"));
        }
        let cell = experiment.cells.into_iter().next().expect("one cell");
        let spec = cell.spec.environment;
        let env = environment::build(&spec)?;
        let limit = spec.default_max_episode_steps();
        Ok(Self {
            env,
            spec,
            rng: run_rng(seed as u64, 0, 0),
            limit,
            time_limit,
            steps: 0,
            state: 0,
            started: false,
            last_terminal: false,
        })
    }

    /// Starts an episode and returns the start state. `seed` re-seeds the
    /// task's generator first (start states, reward noise).
    #[pyo3(signature = (seed=None))]
    fn reset(&mut self, seed: Option<&Bound<'_, PyAny>>) -> PyResult<usize> {
        if let Some(seed) = seed {
            let seed = index("seed", seed)?;
            if seed < 0 {
                return Err(PyValueError::new_err(format!("seed = {seed} is not allowed: use an integer ≥ 0")));
            }
            self.rng = run_rng(seed as u64, 0, 0);
        }
        let rng = &mut self.rng;
        self.state = self.env.reset(rng);
        self.steps = 0;
        self.started = true;
        self.last_terminal = false;
        Ok(self.state)
    }

    /// Takes `action`: returns (state, reward, terminated, truncated).
    fn step(&mut self, action: &Bound<'_, PyAny>) -> PyResult<(usize, f64, bool, bool)> {
        let actions = self.n_actions();
        let action = index_below("action", action, actions, "the task's actions")?;
        if !self.started {
            return Err(PyValueError::new_err("step before reset: call reset() to start an episode"));
        }
        let rng = &mut self.rng;
        let step = self.env.step(action, rng);
        self.steps += 1;
        self.state = step.state;
        let truncated = !step.terminal && self.time_limit && self.limit.is_some_and(|l| self.steps >= l);
        if step.terminal || truncated {
            self.started = false;
        }
        self.last_terminal = step.terminal;
        Ok((step.state, step.reward, step.terminal, truncated))
    }

    /// The current state index.
    #[getter]
    fn state(&self) -> usize {
        self.state
    }

    /// The continuous state (position, velocity) of a mountain car as float64; None for the crawler.
    #[getter]
    fn observation<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.env.continuous_observation().map(|(obs, _)| PyArray1::from_slice(py, obs))
    }

    /// The box (lows, highs) the observation lies in; None for the crawler.
    #[getter]
    fn observation_bounds<'py>(&self, py: Python<'py>) -> Option<PyBounds<'py>> {
        self.env
            .continuous_observation()
            .map(|(_, (lo, hi))| (PyArray1::from_slice(py, lo), PyArray1::from_slice(py, hi)))
    }

    /// The name of the goal the last step reached, if it was terminal.
    #[getter]
    fn goal(&self) -> Option<&'static str> {
        self.last_terminal.then(|| self.env.goal_names()[self.env.goal_reached()])
    }

    #[getter(n_states)]
    fn py_n_states(&self) -> usize {
        self.n_states()
    }

    #[getter(n_actions)]
    fn py_n_actions(&self) -> usize {
        self.n_actions()
    }

    #[getter(kind)]
    fn py_kind(&self) -> &'static str {
        self.kind()
    }

    /// Whether the task has episodes (the crawler is continuing).
    #[getter]
    fn episodic(&self) -> bool {
        self.limit.is_some()
    }

    /// The step limit `step` truncates at (None: none, or time_limit=False).
    #[getter(max_episode_steps)]
    fn py_max_episode_steps(&self) -> Option<u64> {
        self.limit.filter(|_| self.time_limit)
    }

    #[getter]
    fn goal_names(&self) -> Vec<&'static str> {
        self.env.goal_names().to_vec()
    }

    /// The grid bins (position, velocity) of a mountain car; None for the crawler.
    #[getter]
    fn bins(&self) -> Option<Vec<usize>> {
        match &self.spec {
            EnvironmentSpec::MountainCar { bins } | EnvironmentSpec::TwoGoalMountainCar { bins, .. } => {
                Some(bins.to_vec())
            }
            _ => None,
        }
    }

    fn __repr__(&self) -> String {
        format!("Task({:?}, n_states={}, n_actions={})", self.kind(), self.n_states(), self.n_actions())
    }
}
