//! One run: the agent-environment loop of Algorithm 1, and the run's generator.
//!
//! [`Learner`] ties together the three parts a run is made of, the Q(λ)
//! [`agent`](crate::agent), a [`policy`](crate::policy) and an exploration
//! [`control`](crate::control), all as type parameters, so the step loop is
//! monomorphised and dispatches nothing at run time.

use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::agent::{QLambda, Transition};
use crate::control::ExplorationControl;
use crate::env::{Environment, Step};
use crate::policy::Policy;

/// The generator every run uses: xoshiro256++, portable and bit-identical on
/// every platform.
pub type RunRng = Xoshiro256PlusPlus;

/// The generator of run `run` of the cell with key `cell` in an experiment
/// with seed `seed`. Nothing else feeds it, so a run's result does not depend
/// on thread count, scheduling, or which other runs or cells are computed.
///
/// The three numbers are folded through SplitMix64's finaliser (a bijection
/// on u64, so distinct runs of a cell never share a stream), and the result
/// seeds xoshiro256++ through SplitMix64, as its authors recommend.
///
/// ```
/// use rand::Rng;
/// let a = rec_lambda::run::run_rng(1, 42, 0).next_u64();
/// assert_eq!(a, rec_lambda::run::run_rng(1, 42, 0).next_u64());
/// assert_ne!(a, rec_lambda::run::run_rng(1, 42, 1).next_u64());
/// ```
pub fn run_rng(seed: u64, cell: u64, run: u64) -> RunRng {
    let key = mix(mix(mix(seed) ^ cell) ^ run);
    Xoshiro256PlusPlus::seed_from_u64(key)
}

/// SplitMix64's output function (Steele, Lea & Flood 2014).
fn mix(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// How an episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EpisodeEnd {
    /// A terminal state: the index of the goal into the environment's
    /// [`goal_names`](Environment::goal_names).
    Goal(usize),
    /// The step limit cut it (a truncation: the last step still bootstrapped).
    StepLimit,
}

/// What one episode produced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Episode {
    /// Undiscounted return `Σ_t r_t`.
    pub episode_return: f64,
    /// Number of steps taken.
    pub length: u64,
    /// How it ended.
    pub end: EpisodeEnd,
}

/// A Q(λ) agent acting through policy `P`, its parameter set by control `C`.
///
/// ```
/// use rec_lambda::agent::{QLambda, QLambdaParams};
/// use rec_lambda::control::Fixed;
/// use rec_lambda::env::{CrawlingRobot, Environment};
/// use rec_lambda::policy::EpsilonGreedy;
/// use rec_lambda::run::{run_rng, Learner};
///
/// let mut rng = run_rng(1, 0, 0);
/// let mut robot = CrawlingRobot::new(1.0);
/// let agent = QLambda::new(25, 4, QLambdaParams::new(1.0, 0.95, 0.9)?);
/// let mut learner = Learner::new(agent, EpsilonGreedy::new(4), Fixed::new(0.1));
/// let mut total = 0.0;
/// learner.run_continuing(&mut robot, 5000, &mut rng, |_, reward| total += reward);
/// assert!(total / 5000.0 > 2.0); // it learned to crawl (5.75 is the optimum)
/// # Ok::<(), rec_lambda::ParameterError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Learner<P, C> {
    /// Action values and traces.
    pub agent: QLambda,
    /// How actions are chosen.
    pub policy: P,
    /// Who sets the policy's parameter.
    pub control: C,
}

impl<P: Policy, C: ExplorationControl> Learner<P, C> {
    /// Puts the parts together.
    pub fn new(agent: QLambda, policy: P, control: C) -> Self {
        Self { agent, policy, control }
    }

    /// One pass through Algorithm 1's loop body (lines 4-36) from `state`.
    pub fn step<E: Environment, R: rand::Rng + ?Sized>(&mut self, env: &mut E, state: usize, rng: &mut R) -> Step {
        // A1:5-11 — exploration parameter (Eq. 8 under REC), then the action.
        let parameter = self.control.parameter(state, rng);
        let action = self.policy.select(self.agent.values(state), state, parameter, rng);
        // A1:12-13
        let step = env.step(action, rng);
        // A1:14-31 — Q(λ) update; VDBE adapts ε(s_e) from each change (Eq. 7).
        let transition =
            Transition { state, action, reward: step.reward, next_state: step.state, terminal: step.terminal };
        let policy = &mut self.policy;
        self.agent.learn(&transition, |s_e, change| policy.observe_value_change(s_e, change, parameter));
        // A1:32-36 — local REC, with ρ from the updated values.
        if self.control.wants_step_feedback() {
            let rho = self.agent.target(step.reward, step.state, step.terminal);
            self.control.observe_step(state, rho);
        }
        step
    }

    /// A continuing task for `steps` steps from the environment's start
    /// state; `on_reward(t, r)` sees every reward.
    pub fn run_continuing<E: Environment, R: rand::Rng + ?Sized>(
        &mut self,
        env: &mut E,
        steps: u64,
        rng: &mut R,
        mut on_reward: impl FnMut(u64, f64),
    ) {
        let mut state = env.reset(rng);
        self.agent.begin_episode();
        self.control.begin_episode(rng);
        for t in 0..steps {
            let step = self.step(env, state, rng);
            on_reward(t, step.reward);
            state = step.state;
        }
    }

    /// One episode of at most `max_steps` steps.
    pub fn run_episode<E: Environment, R: rand::Rng + ?Sized>(
        &mut self,
        env: &mut E,
        max_steps: u64,
        rng: &mut R,
    ) -> Episode {
        let mut state = env.reset(rng);
        self.agent.begin_episode();
        self.control.begin_episode(rng);
        let mut episode = Episode { episode_return: 0.0, length: 0, end: EpisodeEnd::StepLimit };
        while episode.length < max_steps {
            let step = self.step(env, state, rng);
            episode.episode_return += step.reward;
            episode.length += 1;
            if step.terminal {
                episode.end = EpisodeEnd::Goal(env.goal_reached());
                break;
            }
            state = step.state;
        }
        self.control.end_episode(episode.episode_return);
        episode
    }
}
