//! Where a continuing task's reward comes from: a cell's runs replayed step
//! by step with the experiment's own random streams, each step counted in
//! its state and by whether its action was greedy.
//!
//! The replay builds the learner through [`with_learner`] from the cell's
//! resolved settings and draws from [`run_rng`]`(seed, cell key, run)`, the
//! generator the sweep driver gives that run, calling `act`, the task's
//! step and `learn` in the driver's order: the runs are the experiment's
//! runs, so the replay's mean reward per step equals the summary's `mean`
//! (up to the order of the sums).

use rec_lambda::agent::Transition;
use rec_lambda::control::ParameterControl;
use rec_lambda::env::Environment;
use rec_lambda::experiment::{CellSpec, EnvironmentVisitor, Horizon, LearnerVisitor, PolicyKind, with_learner};
use rec_lambda::policy::{ParameterScale, Policy};
use rec_lambda::run::{Learner, run_rng};

/// The steps of one state, over all runs of a replayed cell.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StateTally {
    /// Steps taken in the state.
    pub steps: u64,
    /// Their summed reward.
    pub reward: f64,
    /// Steps whose action was greedy: `Q(s,a) = max_b Q(s,b)` before the
    /// update, ties included (the test of Watkins' cut, MODEL.md §1.3).
    pub greedy_steps: u64,
    /// The summed reward of the greedy steps.
    pub greedy_reward: f64,
}

/// What a replayed cell is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CellKind {
    /// A cell of the REC-local experiment.
    RecLocal,
    /// The policy with its parameter fixed (the value is `mean_theta`).
    Fixed,
    /// A uniformly random policy (ε-Greedy with ε = 1).
    Random,
}

/// One replayed cell.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Diagnosis {
    /// What the cell is.
    pub kind: CellKind,
    /// The policy.
    pub policy: PolicyKind,
    /// α.
    pub alpha: f64,
    /// λ.
    pub lambda: f64,
    /// Runs replayed (the experiment's first `runs`).
    pub runs: u64,
    /// Steps per run.
    pub steps: u64,
    /// Mean reward per step over all replayed steps.
    pub mean_reward: f64,
    /// Mean over steps of the exploration parameter the step used, in θ
    /// space (ε, or ln τ, ln φ).
    pub mean_theta: f64,
    /// One tally per state, by state index.
    pub states: Vec<StateTally>,
}

/// A cell that cannot be replayed.
#[derive(Debug, thiserror::Error)]
pub enum DiagnoseError {
    /// Only continuing tasks (a fixed number of steps per run) are replayed.
    #[error("only a continuing task's cell can be replayed (one with `run.steps`), not an episodic one")]
    Episodic,
    /// The learner cannot be built (the cell was not validated).
    #[error("the cell's learner cannot be built: {0}")]
    Learner(String),
}

/// Replays the first `runs` runs of `cell`, a cell of kind `kind` of an
/// experiment with seed `seed`.
///
/// # Errors
///
/// The cell is episodic ([`DiagnoseError::Episodic`]) or its learner cannot
/// be built.
pub fn diagnose(kind: CellKind, cell: &CellSpec, seed: u64, runs: u64) -> Result<Diagnosis, DiagnoseError> {
    let Horizon::Steps { steps } = cell.horizon else {
        return Err(DiagnoseError::Episodic);
    };
    let replay = Replay { cell, seed, key: cell.key(), runs, steps };
    let (tallies, theta_sum) = cell.environment.with_env(OnEnv(replay)).map_err(DiagnoseError::Learner)?;
    let total_steps = (runs * steps) as f64;
    let reward: f64 = tallies.iter().map(|t| t.reward).sum();
    Ok(Diagnosis {
        kind,
        policy: cell.policy.kind,
        alpha: cell.agent.alpha,
        lambda: cell.agent.lambda,
        runs,
        steps,
        mean_reward: reward / total_steps,
        mean_theta: theta_sum / total_steps,
        states: tallies,
    })
}

#[derive(Clone, Copy)]
struct Replay<'a> {
    cell: &'a CellSpec,
    seed: u64,
    key: u64,
    runs: u64,
    steps: u64,
}

type Tallies = Result<(Vec<StateTally>, f64), String>;

struct OnEnv<'a>(Replay<'a>);

impl EnvironmentVisitor for OnEnv<'_> {
    type Output = Tallies;
    fn visit<E: Environment + Clone + Send + Sync>(self, env: E) -> Tallies {
        let (states, actions) = (env.num_states(), env.num_actions());
        with_learner(&self.0.cell.learner(), states, actions, OnLearner { replay: self.0, env })
            .map_err(|e| e.to_string())?
    }
}

struct OnLearner<'a, E> {
    replay: Replay<'a>,
    env: E,
}

impl<E: Environment + Clone> LearnerVisitor for OnLearner<'_, E> {
    type Output = Tallies;
    fn visit<P, C, L, A>(self, learner: Learner<P, C, L, A>) -> Tallies
    where
        P: Policy + Clone + Send + Sync + 'static,
        C: ParameterControl + Clone + Send + Sync + 'static,
        L: ParameterControl + Clone + Send + Sync + 'static,
        A: ParameterControl + Clone + Send + Sync + 'static,
    {
        let Replay { cell, seed, key, runs, steps } = self.replay;
        let log = cell.policy.kind.scale() == ParameterScale::Log;
        let mut tallies = vec![StateTally::default(); self.env.num_states()];
        let mut theta_sum = 0.0;
        for run in 0..runs {
            let mut rng = run_rng(seed, key, run);
            let (mut env, mut learner) = (self.env.clone(), learner.clone());
            // As `Learner::run_continuing`: reset, begin, then act, step, learn.
            let mut state = env.reset(&mut rng);
            learner.begin_episode(&mut rng);
            for _ in 0..steps {
                let action = learner.act(state, &mut rng);
                let parameter = learner.step_parameters().map_or(f64::NAN, |p| p.exploration);
                theta_sum += if log { parameter.ln() } else { parameter };
                let greedy = learner.agent.value(state, action) == learner.agent.max_value(state);
                let step = env.step(action, &mut rng);
                let transition =
                    Transition { state, action, reward: step.reward, next_state: step.state, terminal: step.terminal };
                learner.learn(&transition);
                let tally = &mut tallies[state];
                tally.steps += 1;
                tally.reward += step.reward;
                if greedy {
                    tally.greedy_steps += 1;
                    tally.greedy_reward += step.reward;
                }
                state = step.state;
            }
        }
        Ok((tallies, theta_sum))
    }
}
