//! Environments: tabular tasks whose states and actions are indices.
//!
//! [`Environment`] is the one trait a task implements to be learned by
//! [`QLambda`](crate::agent::QLambda). States are `0..num_states()`, actions
//! `0..num_actions()` (the same action set in every state). An environment
//! draws its randomness (start states, reward noise) from the run's generator,
//! passed in on every call, so a run is reproducible from its seed alone.

mod cliff_walking;
mod continuous;
mod crawler;
mod encoder;
mod fixed_actions;
mod frozen_lake;
mod mountain_car;
mod tabular_model;
mod taxi;

pub use continuous::{ContinuousEnvironment, ObservationError, StepOutcome};
pub use crawler::{CrawlerAction, CrawlingRobot, RewardModel, RewardModelError};
pub use encoder::{GridEncoder, GridError, StateEncoder, Tabular};
pub use fixed_actions::FixedActions;
pub use mountain_car::{MOUNTAIN_CAR_BINS, MountainCar, TwoGoalMountainCar, TwoGoalSettings, TwoGoalSettingsError};

pub use cliff_walking::{CLIFF_COLS, CLIFF_GOAL, CLIFF_ROWS, CLIFF_START, CliffWalkingSettings};
pub use frozen_lake::{FROZEN_LAKE_4X4, FROZEN_LAKE_8X8, FROZEN_LAKE_GOALS, FrozenLakeError, FrozenLakeSettings};
pub use tabular_model::{ModelEnvironment, ModelError, Outcome, TabularModel};
pub use taxi::{TAXI_PADS, TaxiError, TaxiSettings, taxi_state};

use rand::Rng;

/// What one environment step returns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// The successor state `s'`.
    pub state: usize,
    /// The reward `r`.
    pub reward: f64,
    /// Whether `s'` is terminal. A terminal successor has no future: Q(λ)
    /// does not bootstrap from it. A step limit is *not* terminal.
    pub terminal: bool,
}

/// The box `(lows, highs)` a continuous observation lies in, one entry per
/// dimension each.
pub type ObservationBounds<'a> = (&'a [f64], &'a [f64]);

/// A tabular task: states and actions are indices.
///
/// # Example
///
/// A two-state chain that pays 1 for action 1 in state 0 and ends there:
///
/// ```
/// use rand::Rng;
/// use rec_lambda::env::{Environment, Step};
///
/// struct Chain { state: usize }
///
/// impl Environment for Chain {
///     fn num_states(&self) -> usize { 2 }
///     fn num_actions(&self) -> usize { 2 }
///     fn reset<R: Rng + ?Sized>(&mut self, _rng: &mut R) -> usize {
///         self.state = 0;
///         self.state
///     }
///     fn step<R: Rng + ?Sized>(&mut self, action: usize, _rng: &mut R) -> Step {
///         let done = self.state == 0 && action == 1;
///         self.state = usize::from(done);
///         Step { state: self.state, reward: if done { 1.0 } else { 0.0 }, terminal: done }
///     }
/// }
///
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let mut chain = Chain { state: 0 };
/// assert_eq!(chain.reset(&mut rng), 0);
/// assert_eq!(chain.step(1, &mut rng).reward, 1.0);
/// ```
pub trait Environment {
    /// Number of states; states are `0..num_states()`.
    fn num_states(&self) -> usize;

    /// Number of actions in every state; actions are `0..num_actions()`.
    fn num_actions(&self) -> usize;

    /// Starts a new episode (or the single, endless one of a continuing task)
    /// and returns the start state.
    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) -> usize;

    /// Takes `action` in the current state.
    fn step<R: Rng + ?Sized>(&mut self, action: usize, rng: &mut R) -> Step;

    /// Names of the ways an episode can end at a terminal state, for
    /// per-episode outcome statistics. Most tasks have one.
    fn goal_names(&self) -> &'static [&'static str] {
        &["goal"]
    }

    /// Index into [`goal_names`](Self::goal_names) of the terminal state the
    /// last step reached. Only asked after a step that returned `terminal`.
    fn goal_reached(&self) -> usize {
        0
    }

    /// The task's full transition model, if it is a finite table
    /// ([`ModelEnvironment`]); `None` for tasks with continuous dynamics or
    /// noise (the default). `rec-lambda model` prints it.
    fn model(&self) -> Option<&TabularModel> {
        None
    }

    /// The continuous observation the current state index stands for, and
    /// the box `(lows, highs)` every observation lies in, for a continuous
    /// task seen through a [`StateEncoder`] ([`Tabular`]); `None` for a
    /// task whose states are its own (the default).
    ///
    /// ```
    /// use rec_lambda::env::{CrawlingRobot, Environment, FixedActions, MountainCar, Tabular};
    /// let car = FixedActions::<_, 3>::new(Tabular::grid(MountainCar::new(), &[20, 20])?).unwrap();
    /// let (observation, (lows, highs)) = car.continuous_observation().expect("a car on a grid");
    /// assert_eq!((observation, lows[0], highs[0]), (&[-0.5, 0.0][..], -1.2, 0.6));
    /// assert!(CrawlingRobot::new(1.0).continuous_observation().is_none());
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    fn continuous_observation(&self) -> Option<(&[f64], ObservationBounds<'_>)> {
        None
    }
}
