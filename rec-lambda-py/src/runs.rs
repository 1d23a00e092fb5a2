//! `Agent.train` on a `Task`: the core's run loops for a number of
//! episodes or steps, and what they produced.

use rec_lambda::control::ParameterControl;
use rec_lambda::env::Environment;
use rec_lambda::policy::Policy;
use rec_lambda::run::{Episode, EpisodeEnd, Learner, LearnerError, RunRng};

/// A run's length on a `Task`.
#[derive(Debug, Clone, Copy)]
pub enum Horizon {
    /// A number of episodes, each of at most `max_steps` steps.
    Episodes { episodes: u64, max_steps: u64 },
    /// A number of steps of the one endless episode (continuing tasks), or
    /// episodes until the steps are used up.
    Steps { steps: u64, max_steps: Option<u64> },
}

/// What `Agent.train` produced: per episode, or per step for a continuing
/// task.
#[derive(Debug, Default)]
pub struct Outcome {
    /// Episode returns, or rewards per step on a continuing task.
    pub returns: Vec<f64>,
    /// Episode lengths (empty on a continuing task).
    pub lengths: Vec<u64>,
    /// The goal index each episode ended at, −1 at the step limit.
    pub goals: Vec<i64>,
}

/// The core's run loops on one concrete task: `run_continuing` for steps of
/// a task without episodes, `run_episode` otherwise, exactly as the CLI runs
/// a cell (the environment draws from the learner's generator).
pub fn run_on<P: Policy, C: ParameterControl, L: ParameterControl, A: ParameterControl, E: Environment>(
    learner: &mut Learner<P, C, L, A>,
    env: &mut E,
    horizon: Horizon,
    rng: &mut RunRng,
) -> Result<Outcome, LearnerError> {
    let mut out = Outcome::default();
    let record = |out: &mut Outcome, episode: Episode| {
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
