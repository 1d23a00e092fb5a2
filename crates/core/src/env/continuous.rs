//! Tasks with a continuous observation: the trait the mountain cars
//! implement, which a [`StateEncoder`](super::StateEncoder) turns into a
//! tabular [`Environment`](super::Environment) through
//! [`Tabular`](super::Tabular).

use rand::Rng;

/// What one step of a [`ContinuousEnvironment`] returns besides the new
/// observation, which the task keeps (read it with
/// [`observation`](ContinuousEnvironment::observation)).
///
/// ```
/// use rec_lambda::env::{ContinuousEnvironment, MountainCar, StepOutcome};
/// let mut car = MountainCar::new();
/// car.set_state(&[0.49, 0.02])?;
/// let outcome = car.step(1, &mut rec_lambda::run::run_rng(1, 0, 0));
/// assert_eq!(outcome, StepOutcome { reward: -1.0, terminal: true });
/// # Ok::<(), rec_lambda::env::ObservationError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    /// The reward `r`.
    pub reward: f64,
    /// Whether the new state is terminal (a step limit is *not* terminal).
    pub terminal: bool,
}

/// An observation handed to [`set_state`](ContinuousEnvironment::set_state)
/// that the task cannot be in.
///
/// ```
/// use rec_lambda::env::{ContinuousEnvironment, MountainCar, ObservationError};
/// let mut car = MountainCar::new();
/// let err = car.set_state(&[0.7, 0.0]).unwrap_err();
/// assert!(matches!(err, ObservationError::OutOfBounds { index: 0, .. }));
/// assert_eq!(err.to_string(), "observation component 0 = 0.7 is outside [-1.2, 0.6]");
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ObservationError {
    /// Wrong number of components.
    #[error("an observation of this task has {expected} components, got {got}")]
    Length {
        /// The task's observation dimension.
        expected: usize,
        /// Components given.
        got: usize,
    },
    /// A component outside the task's bounds (or NaN).
    #[error("observation component {index} = {value} is outside [{low}, {high}]")]
    OutOfBounds {
        /// Which component.
        index: usize,
        /// The rejected value.
        value: f64,
        /// Lower bound of that component.
        low: f64,
        /// Upper bound of that component.
        high: f64,
    },
}

/// A task whose state is observed as a vector of reals, with a finite set of
/// actions `0..num_actions()`.
///
/// The observation is the full Markov state (both mountain cars: position and
/// velocity), so [`set_state`](Self::set_state) can put the task anywhere,
/// for tests and for tracing trajectories from chosen starts. Randomness comes
/// from the run's generator, passed in on every call, as in
/// [`Environment`](super::Environment).
///
/// # Example
///
/// ```
/// use rec_lambda::env::{ContinuousEnvironment, MountainCar};
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let mut car = MountainCar::new();
/// car.reset(&mut rng);
/// let (lows, highs) = car.observation_bounds();
/// assert!(lows[0] <= car.observation()[0] && car.observation()[0] <= highs[0]);
/// let outcome = car.step(2, &mut rng);
/// assert_eq!((outcome.reward, outcome.terminal), (-1.0, false));
/// ```
pub trait ContinuousEnvironment {
    /// Number of actions in every state; actions are `0..num_actions()`.
    fn num_actions(&self) -> usize;

    /// Starts a new episode.
    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R);

    /// Takes `action` in the current state.
    fn step<R: Rng + ?Sized>(&mut self, action: usize, rng: &mut R) -> StepOutcome;

    /// The current observation.
    fn observation(&self) -> &[f64];

    /// The closed box every observation lies in, `(lows, highs)`, one entry
    /// per component: what an encoder needs to cover the state space.
    fn observation_bounds(&self) -> (&[f64], &[f64]);

    /// Puts the task in the state `observation`. Refused if it has the wrong
    /// length or lies outside [`observation_bounds`](Self::observation_bounds).
    fn set_state(&mut self, observation: &[f64]) -> Result<(), ObservationError>;

    /// Names of the ways an episode can end at a terminal state.
    fn goal_names(&self) -> &'static [&'static str] {
        &["goal"]
    }

    /// Index into [`goal_names`](Self::goal_names) of the terminal state the
    /// last step reached. Only asked after a step that returned `terminal`.
    fn goal_reached(&self) -> usize {
        0
    }
}

/// Checks `observation` against the box `lows`..=`highs`.
pub(super) fn check_observation(observation: &[f64], lows: &[f64], highs: &[f64]) -> Result<(), ObservationError> {
    if observation.len() != lows.len() {
        return Err(ObservationError::Length { expected: lows.len(), got: observation.len() });
    }
    for (index, ((&value, &low), &high)) in observation.iter().zip(lows).zip(highs).enumerate() {
        // Written so that NaN fails too.
        if !(low <= value && value <= high) {
            return Err(ObservationError::OutOfBounds { index, value, low, high });
        }
    }
    Ok(())
}
