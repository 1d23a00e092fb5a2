//! `Agent`: a Q(λ) learner whose policy and controls are chosen by name at
//! run time. [`build`] turns the names into concrete types once, through the
//! core's one dispatch point, so each combination has its own compiled step
//! loop; Python holds it behind the object-safe [`DynLearner`].

use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};
use rand::RngExt;
use rec_lambda::agent::{QLambda, Transition};
use rec_lambda::control::ParameterControl;
use rec_lambda::env::Environment;
use rec_lambda::experiment::{ControlSpec, LearnerSpec, LearnerVisitor, with_learner};
use rec_lambda::policy::Policy;
use rec_lambda::run::{EpisodeEnd, Learner, LearnerError, RunRng, run_rng};

use crate::convert::{self, index, index_below, insert, to_table, to_toml};
use crate::task::{Task, TaskEnv};

/// A run's length on a [`Task`].
#[derive(Debug, Clone, Copy)]
pub enum Horizon {
    /// A number of episodes, each of at most `max_steps` steps.
    Episodes { episodes: u64, max_steps: u64 },
    /// A number of steps of the one endless episode (continuing tasks), or
    /// episodes until the steps are used up.
    Steps { steps: u64, max_steps: Option<u64> },
}

/// What a run on a [`Task`] produced: per episode, or per step for a
/// continuing task.
#[derive(Debug, Default)]
pub struct Outcome {
    /// Episode returns, or rewards per step on a continuing task.
    pub returns: Vec<f64>,
    /// Episode lengths (empty on a continuing task).
    pub lengths: Vec<u64>,
    /// The goal index each episode ended at, −1 at the step limit.
    pub goals: Vec<i64>,
}

/// A learner of any policy and control, object-safe. Each method is one
/// virtual call; the loops inside `run_task` are compiled per combination.
pub trait DynLearner: Send + Sync {
    fn act(&mut self, state: usize, rng: &mut RunRng) -> usize;
    fn learn(&mut self, t: &Transition);
    fn begin_episode(&mut self, rng: &mut RunRng);
    fn end_episode(&mut self, episode_return: f64);
    fn agent(&self) -> &QLambda;
    fn gaussians(&self) -> Vec<(f64, f64)>;
    fn exploration_rates(&self) -> Option<Vec<f64>>;
    fn exploration(&self) -> Option<(f64, f64, f64)>;
    fn is_finite(&self) -> bool;
    fn run_task(&mut self, env: &mut TaskEnv, horizon: Horizon, rng: &mut RunRng) -> Result<Outcome, LearnerError>;
}

impl<P, C, L, A> DynLearner for Learner<P, C, L, A>
where
    P: Policy + Send + Sync,
    C: ParameterControl + Send + Sync,
    L: ParameterControl + Send + Sync,
    A: ParameterControl + Send + Sync,
{
    fn act(&mut self, state: usize, rng: &mut RunRng) -> usize {
        Learner::act(self, state, rng)
    }

    fn learn(&mut self, t: &Transition) {
        Learner::learn(self, t);
    }

    fn begin_episode(&mut self, rng: &mut RunRng) {
        Learner::begin_episode(self, rng);
    }

    fn end_episode(&mut self, episode_return: f64) {
        Learner::end_episode(self, episode_return);
    }

    fn agent(&self) -> &QLambda {
        &self.agent
    }

    fn gaussians(&self) -> Vec<(f64, f64)> {
        // Per state under REC-local, one for the one-Gaussian controls.
        let states = if self.control.num_states().is_some() { self.agent.num_states() } else { 1 };
        (0..states).filter_map(|s| self.control.gaussian(s)).map(|g| (g.mu(), g.sigma())).collect()
    }

    fn exploration_rates(&self) -> Option<Vec<f64>> {
        let states = self.agent.num_states();
        self.policy.exploration_rate(0)?;
        Some((0..states).map(|s| self.policy.exploration_rate(s).unwrap_or(f64::NAN)).collect())
    }

    fn exploration(&self) -> Option<(f64, f64, f64)> {
        self.step_parameters().map(|p| (p.exploration, p.lambda, p.alpha))
    }

    fn is_finite(&self) -> bool {
        self.agent.table().iter().all(|q| q.is_finite())
            && self.policy.is_finite()
            && self.control.is_finite()
            && self.lambda_control.is_finite()
            && self.alpha_control.is_finite()
    }

    fn run_task(&mut self, env: &mut TaskEnv, horizon: Horizon, rng: &mut RunRng) -> Result<Outcome, LearnerError> {
        match env {
            TaskEnv::Crawler(e) => run_on(self, e, horizon, rng),
            TaskEnv::MountainCar(e) => run_on(self, e, horizon, rng),
            TaskEnv::TwoGoal(e) => run_on(self, e, horizon, rng),
            TaskEnv::Model(e) => run_on(self, e, horizon, rng),
        }
    }
}

/// The core's run loops on one concrete task: `run_continuing` for steps of
/// a task without episodes, `run_episode` otherwise, exactly as the CLI runs
/// a cell (the environment draws from the learner's generator).
fn run_on<P: Policy, C: ParameterControl, L: ParameterControl, A: ParameterControl, E: Environment>(
    learner: &mut Learner<P, C, L, A>,
    env: &mut E,
    horizon: Horizon,
    rng: &mut RunRng,
) -> Result<Outcome, LearnerError> {
    let mut out = Outcome::default();
    let record = |out: &mut Outcome, episode: rec_lambda::run::Episode| {
        out.returns.push(episode.episode_return);
        out.lengths.push(episode.length);
        out.goals.push(match episode.end {
            EpisodeEnd::Goal(g) => g as i64,
            EpisodeEnd::StepLimit => -1,
        });
    };
    match horizon {
        Horizon::Episodes { episodes, max_steps } => {
            out.returns.reserve(episodes as usize);
            for _ in 0..episodes {
                let episode = learner.run_episode(env, max_steps, rng)?;
                record(&mut out, episode);
            }
        }
        Horizon::Steps { steps, max_steps: None } => {
            out.returns.reserve(steps as usize);
            let returns = &mut out.returns;
            learner.run_continuing(env, steps, rng, |_, r| returns.push(r))?;
        }
        Horizon::Steps { steps, max_steps: Some(limit) } => {
            let mut left = steps;
            while left > 0 {
                let episode = learner.run_episode(env, limit.min(left), rng)?;
                left -= episode.length;
                record(&mut out, episode);
            }
        }
    }
    Ok(out)
}

/// Boxes the learner the core's one dispatch point
/// ([`with_learner`](rec_lambda::experiment::with_learner)) builds, so each
/// combination of policy and controls keeps its own compiled step loop.
struct Boxed;

impl LearnerVisitor for Boxed {
    type Output = Box<dyn DynLearner>;

    fn visit<P, C, L, A>(self, learner: Learner<P, C, L, A>) -> Self::Output
    where
        P: Policy + Clone + Send + Sync + 'static,
        C: ParameterControl + Clone + Send + Sync + 'static,
        L: ParameterControl + Clone + Send + Sync + 'static,
        A: ParameterControl + Clone + Send + Sync + 'static,
    {
        Box::new(learner)
    }
}

/// The learner `spec` describes for `states` × `actions`.
pub fn build(spec: &LearnerSpec, states: usize, actions: usize) -> Result<Box<dyn DynLearner>, LearnerError> {
    with_learner(spec, states, actions, Boxed)
}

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

impl Agent {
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

    /// One Python-environment episode loop (Gymnasium API), in Rust.
    #[allow(clippy::too_many_arguments)]
    fn gym_episode(
        &mut self,
        py: Python<'_>,
        env: &Bound<'_, PyAny>,
        seed: Option<u64>,
        budget: Option<u64>,
    ) -> PyResult<(f64, u64, bool)> {
        let kwargs = PyDict::new(py);
        if let Some(seed) = seed {
            kwargs.set_item("seed", seed)?;
        }
        let reset = env.call_method("reset", (), Some(&kwargs))?;
        let obs = reset.cast::<PyTuple>().map(|t| t.get_item(0)).unwrap_or_else(|_| Ok(reset.clone()))?;
        let mut state = self.observed_state(&obs)?;
        self.inner.begin_episode(&mut self.rng);
        self.pending = None;
        let (mut total, mut length) = (0.0, 0u64);
        loop {
            let action = self.inner.act(state, &mut self.rng);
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
            self.inner.learn(&Transition { state, action, reward, next_state: next, terminal: terminated });
            total += reward;
            length += 1;
            if terminated || truncated || budget.is_some_and(|b| length >= b) {
                self.inner.end_episode(total);
                return Ok((total, length, terminated));
            }
            state = next;
        }
    }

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
        let inner = build(&spec, states as usize, actions as usize).map_err(|e| convert::value_error(&e))?;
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
            let Self { inner, rng, .. } = self;
            let env = task.env_mut();
            let outcome = py.detach(|| inner.run_task(env, horizon, rng)).map_err(|e| convert::value_error(&e))?;
            task.after_run();
            check_finite(self.inner.as_ref())?;
            self.lengths = outcome.lengths;
            self.goals = outcome.goals;
            return Ok(PyArray1::from_vec(py, outcome.returns));
        }
        if !env.hasattr("step")? || !env.hasattr("reset")? {
            return Err(PyTypeError::new_err(format!(
                "env must be a Gymnasium environment (with reset and step) or a rec_lambda.Task, found {}",
                env.get_type().name()?
            )));
        }
        let mut first_seed = match seed {
            Some(s) => Some(index("seed", s)? as u64),
            None => Some(self.seed),
        };
        let (mut returns, mut lengths, mut goals) = (Vec::new(), Vec::new(), Vec::new());
        let mut used = 0u64;
        loop {
            let budget = match (steps, limit) {
                (Some(s), Some(l)) => Some((s - used).min(l)),
                (Some(s), None) => Some(s - used),
                (None, l) => l,
            };
            let (total, length, terminated) = self.gym_episode(py, env, first_seed.take(), budget)?;
            returns.push(total);
            lengths.push(length);
            goals.push(if terminated { 0 } else { -1 });
            used += length;
            let done = match (episodes, steps) {
                (Some(e), _) => returns.len() as u64 >= e,
                (None, Some(s)) => used >= s,
                (None, None) => true,
            };
            if done {
                break;
            }
        }
        check_finite(self.inner.as_ref())?;
        self.lengths = lengths;
        self.goals = goals;
        Ok(PyArray1::from_vec(py, returns))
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
