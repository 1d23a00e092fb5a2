//! The mountain cars: Gymnasium's `MountainCar-v0` and the two-goal variant of
//! Section 4.2, as tasks with a continuous observation `(position, velocity)`.
//!
//! Both implement [`ContinuousEnvironment`]; a
//! [`StateEncoder`](super::StateEncoder) turns them into tabular tasks through
//! [`Tabular`](super::Tabular), so the physics knows nothing about how it is
//! discretised.

use rand::{Rng, RngExt};

use super::continuous::{ContinuousEnvironment, ObservationError, StepOutcome, check_observation};
use crate::ParameterError;
use crate::error::Range;
use crate::math::clip;

/// The model document's tabular grid for both mountain cars: 20 position bins × 20
/// velocity bins over the observation bounds, 400 states.
///
/// ```
/// use rec_lambda::env::{MOUNTAIN_CAR_BINS, MountainCar, Tabular, Environment};
/// let task = Tabular::grid(MountainCar::new(), &MOUNTAIN_CAR_BINS)?;
/// assert_eq!(task.num_states(), 400);
/// # Ok::<(), rec_lambda::env::GridError>(())
/// ```
pub const MOUNTAIN_CAR_BINS: [usize; 2] = [20, 20];

/// The classic mountain-car physics: the constants of one hill.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Physics {
    force: f64,
    gravity: f64,
    max_speed: f64,
    min_position: f64,
    max_position: f64,
}

impl Physics {
    /// One step under engine push `push` (a multiple of the force: −1 full
    /// left, +1 full right), in Gymnasium's order of evaluation:
    ///
    /// ```text
    /// velocity += push * force + cos(3 * position) * (-gravity)
    /// velocity  = clip(velocity, -max_speed, max_speed)
    /// position += velocity
    /// position  = clip(position, min_position, max_position)
    /// if position == min_position and velocity < 0: velocity = 0
    /// ```
    ///
    /// The grouping matters for bit-equality: Gymnasium adds the bracketed sum
    /// to the old velocity in one `+=`, so the two terms are summed first.
    #[inline]
    fn step(&self, position: f64, velocity: f64, push: f64) -> (f64, f64) {
        let mut velocity = velocity + (push * self.force + crate::math::cos(3.0 * position) * -self.gravity);
        velocity = clip(velocity, -self.max_speed, self.max_speed);
        let position = clip(position + velocity, self.min_position, self.max_position);
        // The left wall is inelastic: the car stops dead against it.
        if position == self.min_position && velocity < 0.0 {
            velocity = 0.0;
        }
        (position, velocity)
    }
}

/// Gymnasium's `MountainCar-v0`, computed in f64: an under-powered car in a
/// valley must rock back and forth to climb the right hill.
///
/// * Observation `[position, velocity]` in `[−1.2, 0.6] × [−0.07, 0.07]`.
/// * Actions 0 (push left), 1 (no push), 2 (push right): push `a − 1`.
/// * `v ← clip(v + ((a−1)·0.001 − cos(3x)·0.0025), ±0.07)`,
///   `x ← clip(x + v, −1.2, 0.6)`, `v ← 0` if `x = −1.2` and `v < 0`.
/// * Terminal when `x ≥ 0.5` and `v ≥ 0` (Gymnasium's `goal_velocity` 0).
/// * Reward −1 every step.
/// * Reset: `x ~ U[−0.6, −0.4)` from the given generator, `v = 0`.
///
/// Gymnasium's 200-step limit is a truncation the run loop applies:
/// [`MountainCar::DEFAULT_MAX_STEPS`].
///
/// Gymnasium keeps its state in float64 and only hands out a float32 copy as
/// the observation; this type computes and observes in f64 throughout, in
/// Gymnasium's order of evaluation, so its trajectories equal Gymnasium's
/// internal ones bit for bit for the same start and actions (the start draw
/// itself comes from our generator, not NumPy's) wherever the platform's
/// `math.cos` is correctly rounded: ours ([`crate::math::cos`]) is, glibc's
/// misrounds about 1 in 700 of the car's arguments, so on glibc a
/// trajectory can differ from Gymnasium's in a last bit from such a step on.
///
/// ```
/// use rec_lambda::env::{ContinuousEnvironment, MountainCar};
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let mut car = MountainCar::new();
/// car.set_state(&[-0.5, 0.0])?;
/// car.step(2, &mut rng); // push right
/// // v = 0 + (0.001 − cos(−1.5)·0.0025) = 0.000823157…, x = −0.5 + v.
/// assert!((car.velocity() - 0.000823156995830743).abs() < 1e-15);
/// assert_eq!(car.position(), -0.5 + car.velocity());
/// # Ok::<(), rec_lambda::env::ObservationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct MountainCar {
    state: [f64; 2],
}

impl MountainCar {
    /// Left end of the track (the left wall).
    pub const MIN_POSITION: f64 = -1.2;
    /// Right end of the track.
    pub const MAX_POSITION: f64 = 0.6;
    /// Largest speed in either direction.
    pub const MAX_SPEED: f64 = 0.07;
    /// The goal: the flag on the right hill.
    pub const GOAL_POSITION: f64 = 0.5;
    /// Least velocity at the goal for the episode to end.
    pub const GOAL_VELOCITY: f64 = 0.0;
    /// Velocity change of a full push.
    pub const FORCE: f64 = 0.001;
    /// Gravity's coefficient: the slope pulls with `−cos(3x)·0.0025`.
    pub const GRAVITY: f64 = 0.0025;
    /// Gymnasium's episode step limit for `MountainCar-v0` (a truncation,
    /// applied by the run loop).
    pub const DEFAULT_MAX_STEPS: u64 = 200;

    const LOWS: [f64; 2] = [Self::MIN_POSITION, -Self::MAX_SPEED];
    const HIGHS: [f64; 2] = [Self::MAX_POSITION, Self::MAX_SPEED];
    const PHYSICS: Physics = Physics {
        force: Self::FORCE,
        gravity: Self::GRAVITY,
        max_speed: Self::MAX_SPEED,
        min_position: Self::MIN_POSITION,
        max_position: Self::MAX_POSITION,
    };

    /// The car at rest at `x = −0.5`, the middle of the start interval, until
    /// the first [`reset`](ContinuousEnvironment::reset) draws a start.
    ///
    /// ```
    /// use rec_lambda::env::MountainCar;
    /// assert_eq!((MountainCar::new().position(), MountainCar::new().velocity()), (-0.5, 0.0));
    /// ```
    pub fn new() -> Self {
        Self { state: [-0.5, 0.0] }
    }

    /// The car's position `x`.
    ///
    /// ```
    /// assert_eq!(rec_lambda::env::MountainCar::new().position(), -0.5);
    /// ```
    pub fn position(&self) -> f64 {
        self.state[0]
    }

    /// The car's velocity `v`.
    ///
    /// ```
    /// assert_eq!(rec_lambda::env::MountainCar::new().velocity(), 0.0);
    /// ```
    pub fn velocity(&self) -> f64 {
        self.state[1]
    }
}

impl Default for MountainCar {
    fn default() -> Self {
        Self::new()
    }
}

impl ContinuousEnvironment for MountainCar {
    fn num_actions(&self) -> usize {
        3
    }

    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) {
        self.state = [rng.random_range(-0.6..-0.4), 0.0];
    }

    /// # Panics
    ///
    /// If `action` is not 0, 1 or 2.
    #[inline]
    fn step<R: Rng + ?Sized>(&mut self, action: usize, _rng: &mut R) -> StepOutcome {
        assert!(action < 3, "mountain car: action {action} is not 0, 1 or 2");
        // Gymnasium's `(action - 1) * force`: an int times a float.
        let push = action as f64 - 1.0;
        let (x, v) = Self::PHYSICS.step(self.state[0], self.state[1], push);
        self.state = [x, v];
        let terminal = x >= Self::GOAL_POSITION && v >= Self::GOAL_VELOCITY;
        StepOutcome { reward: -1.0, terminal }
    }

    fn observation(&self) -> &[f64] {
        &self.state
    }

    fn observation_bounds(&self) -> (&[f64], &[f64]) {
        (&Self::LOWS, &Self::HIGHS)
    }

    fn set_state(&mut self, observation: &[f64]) -> Result<(), ObservationError> {
        check_observation(observation, &Self::LOWS, &Self::HIGHS)?;
        self.state = [observation[0], observation[1]];
        Ok(())
    }
}

/// The numbers of the two-goal mountain car, all configurable. The paper
/// (Section 4.2) gives none of them; the defaults are our reconstruction
/// (MODEL.md §4).
///
/// As configuration, every key is optional (a missing key takes its default)
/// and an unknown key is an error:
///
/// ```
/// use rec_lambda::env::TwoGoalSettings;
/// let s: TwoGoalSettings = toml::from_str("left_goal_reward = 20.0\nstart_position = -0.6")?;
/// assert_eq!((s.left_goal_reward, s.start_position, s.right_goal_reward), (20.0, -0.6, 100.0));
/// assert!(toml::from_str::<TwoGoalSettings>("left_goal = 20.0").is_err());
/// # Ok::<(), toml::de::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TwoGoalSettings {
    /// Reward of every step, the goal steps included. Default −1.
    pub step_reward: f64,
    /// Added to the step reward on reaching the left goal. Default +50.
    pub left_goal_reward: f64,
    /// Added to the step reward on reaching the right goal. Default +100.
    pub right_goal_reward: f64,
    /// Start position; the start is the same every episode. Default −0.5.
    pub start_position: f64,
    /// Start velocity. Default 0.
    pub start_velocity: f64,
    /// The actions: action `i` pushes with `accelerations[i] × force`.
    /// Default `[−1, −0.5, 0, 0.5, 1]` (5 actions).
    pub accelerations: Vec<f64>,
    /// Velocity change of a push with multiplier 1. Default 0.001.
    pub force: f64,
    /// Gravity's coefficient: the slope pulls with `−cos(3x)·gravity`.
    /// Default 0.0025.
    pub gravity: f64,
    /// Largest speed in either direction. Default 0.07.
    pub max_speed: f64,
    /// Left end of the track (the left wall). Default −1.2.
    pub min_position: f64,
    /// Right end of the track. Default 0.6.
    pub max_position: f64,
    /// The episode ends at the left goal when `x ≤ left_goal_position`.
    /// Default −1.2: the left wall.
    pub left_goal_position: f64,
    /// The episode ends at the right goal when `x ≥ right_goal_position`.
    /// Default 0.5: Gymnasium's flag.
    pub right_goal_position: f64,
}

impl Default for TwoGoalSettings {
    fn default() -> Self {
        Self {
            step_reward: -1.0,
            left_goal_reward: 50.0,
            right_goal_reward: 100.0,
            start_position: -0.5,
            start_velocity: 0.0,
            accelerations: Self::DEFAULT_ACCELERATIONS.to_vec(),
            force: MountainCar::FORCE,
            gravity: MountainCar::GRAVITY,
            max_speed: MountainCar::MAX_SPEED,
            min_position: MountainCar::MIN_POSITION,
            max_position: MountainCar::MAX_POSITION,
            left_goal_position: MountainCar::MIN_POSITION,
            right_goal_position: MountainCar::GOAL_POSITION,
        }
    }
}

/// Settings of a two-goal mountain car that describe no sensible task.
///
/// ```
/// use rec_lambda::env::{TwoGoalSettings, TwoGoalSettingsError};
/// let none = TwoGoalSettings { accelerations: vec![], ..Default::default() };
/// assert_eq!(none.validate(), Err(TwoGoalSettingsError::NoActions));
/// let nan = TwoGoalSettings { gravity: f64::NAN, ..Default::default() };
/// match nan.validate() {
///     Err(TwoGoalSettingsError::Parameter(p)) => assert_eq!(p.name, "gravity"),
///     other => panic!("{other:?}"),
/// }
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TwoGoalSettingsError {
    /// A number outside its allowed range; `name` is its configuration key.
    #[error("two-goal mountain car: {0}")]
    Parameter(#[from] ParameterError),
    /// `accelerations` is empty.
    #[error("two-goal mountain car: accelerations is empty; the car needs at least one action")]
    NoActions,
}

impl TwoGoalSettings {
    /// The default actions: full and half pushes left and right, and none.
    pub const DEFAULT_ACCELERATIONS: [f64; 5] = [-1.0, -0.5, 0.0, 0.5, 1.0];

    /// Checks that the settings describe a task: every number finite; force
    /// and gravity ≥ 0, max_speed > 0; at least one action;
    /// `min_position ≤ left_goal_position < start_position <
    /// right_goal_position ≤ max_position` (so a goal is reachable and the
    /// start is not already one); `|start_velocity| ≤ max_speed`.
    ///
    /// ```
    /// use rec_lambda::env::TwoGoalSettings;
    /// assert!(TwoGoalSettings::default().validate().is_ok());
    /// let bad = TwoGoalSettings { start_position: 0.55, ..Default::default() };
    /// let err = bad.validate().unwrap_err();
    /// assert_eq!(
    ///     err.to_string(),
    ///     "two-goal mountain car: start_position = 0.55 is out of range: \
    ///      allowed is -1.2 < start_position < 0.5 (between the goals)"
    /// );
    /// ```
    pub fn validate(&self) -> Result<(), TwoGoalSettingsError> {
        for (name, value) in [
            ("step_reward", self.step_reward),
            ("left_goal_reward", self.left_goal_reward),
            ("right_goal_reward", self.right_goal_reward),
            ("start_position", self.start_position),
            ("start_velocity", self.start_velocity),
            ("min_position", self.min_position),
            ("max_position", self.max_position),
            ("left_goal_position", self.left_goal_position),
            ("right_goal_position", self.right_goal_position),
        ] {
            Range::Finite.check(name, value)?;
        }
        if self.accelerations.is_empty() {
            return Err(TwoGoalSettingsError::NoActions);
        }
        for &a in &self.accelerations {
            Range::Finite.check("accelerations", a)?;
        }
        Range::NonNegative.check("force", self.force)?;
        Range::NonNegative.check("gravity", self.gravity)?;
        Range::Positive.check("max_speed", self.max_speed)?;
        let between = |name: &'static str, value: f64, low: f64, high: f64, why: &str| {
            if low < value && value < high {
                Ok(())
            } else {
                Err(ParameterError { name, value, allowed: format!("{low} < {name} < {high} ({why})") })
            }
        };
        let within = |name: &'static str, value: f64, low: f64, high: f64, why: &str| {
            if low <= value && value <= high {
                Ok(())
            } else {
                Err(ParameterError { name, value, allowed: format!("{low} ≤ {name} ≤ {high} ({why})") })
            }
        };
        between("max_position", self.max_position, self.min_position, f64::INFINITY, "above min_position")?;
        within("left_goal_position", self.left_goal_position, self.min_position, self.max_position, "on the track")?;
        within("right_goal_position", self.right_goal_position, self.min_position, self.max_position, "on the track")?;
        between(
            "right_goal_position",
            self.right_goal_position,
            self.left_goal_position,
            f64::INFINITY,
            "right of the left goal",
        )?;
        between(
            "start_position",
            self.start_position,
            self.left_goal_position,
            self.right_goal_position,
            "between the goals",
        )?;
        within("start_velocity", self.start_velocity, -self.max_speed, self.max_speed, "within ±max_speed")?;
        Ok(())
    }
}

/// The mountain car with two goals (MODEL.md §4, after the paper's Section 4.2):
/// the classic physics, but both hilltops end the episode. The right goal
/// pays more and is the global optimum; the left one is nearer and is where
/// random behaviour ends.
///
/// * Observation `[position, velocity]` in
///   `[min_position, max_position] × [−max_speed, max_speed]`.
/// * Action `i` pushes with `accelerations[i]` (default 5 actions:
///   −1, −0.5, 0, +0.5, +1 times the force 0.001).
/// * Each step is one step of [`MountainCar`]'s physics (clips and the
///   inelastic left wall included), then the goal tests on the *clipped*
///   position: right goal if `x ≥ right_goal_position`, else left goal if
///   `x ≤ left_goal_position`. Since validation keeps both goals on the
///   track, testing before or after the clip gives the same answer; with the
///   default `left_goal_position = min_position = −1.2`, the left goal is
///   reached exactly when the car hits the left wall (`x + v ≤ −1.2`, clipped
///   to `x = −1.2`, velocity zeroed). Neither goal asks for a velocity: the
///   car can only arrive at a goal moving towards it.
/// * Reward `step_reward` (−1) every step, plus `right_goal_reward` (+100) or
///   `left_goal_reward` (+50) on the step that reaches that goal.
/// * Reset: the fixed start `(start_position, start_velocity)` (−0.5, 0); it
///   draws nothing from the generator.
/// * [`goal_names`](ContinuousEnvironment::goal_names) are
///   `["right_goal", "left_goal"]`: [`RIGHT_GOAL`](Self::RIGHT_GOAL) = 0,
///   [`LEFT_GOAL`](Self::LEFT_GOAL) = 1.
///
/// The step limit (default 1000) is a truncation the run loop applies:
/// [`TwoGoalMountainCar::DEFAULT_MAX_STEPS`].
///
/// ```
/// use rec_lambda::env::{ContinuousEnvironment, TwoGoalMountainCar};
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let mut car = TwoGoalMountainCar::default();
/// car.reset(&mut rng);
/// assert_eq!(car.observation(), &[-0.5, 0.0]);
/// car.set_state(&[0.49, 0.02])?;
/// let outcome = car.step(2, &mut rng); // no push; momentum carries it over
/// assert_eq!((outcome.reward, outcome.terminal), (99.0, true));
/// assert_eq!(car.goal_names()[car.goal_reached()], "right_goal");
/// # Ok::<(), rec_lambda::env::ObservationError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TwoGoalMountainCar {
    settings: TwoGoalSettings,
    physics: Physics,
    lows: [f64; 2],
    highs: [f64; 2],
    state: [f64; 2],
    goal: usize,
}

impl TwoGoalMountainCar {
    /// Index of the right goal in the goal names.
    pub const RIGHT_GOAL: usize = 0;
    /// Index of the left goal in the goal names.
    pub const LEFT_GOAL: usize = 1;
    /// The goal names, in index order.
    pub const GOAL_NAMES: [&'static str; 2] = ["right_goal", "left_goal"];
    /// Default episode step limit (a truncation, applied by the run loop).
    pub const DEFAULT_MAX_STEPS: u64 = 1000;

    /// The task with `settings`, after [`TwoGoalSettings::validate`]. The car
    /// stands at the start.
    ///
    /// ```
    /// use rec_lambda::env::{ContinuousEnvironment, TwoGoalMountainCar, TwoGoalSettings};
    /// let car = TwoGoalMountainCar::new(TwoGoalSettings {
    ///     accelerations: vec![-1.0, 1.0],
    ///     ..Default::default()
    /// })?;
    /// assert_eq!(car.num_actions(), 2);
    /// assert!(TwoGoalMountainCar::new(TwoGoalSettings { accelerations: vec![], ..Default::default() }).is_err());
    /// # Ok::<(), rec_lambda::env::TwoGoalSettingsError>(())
    /// ```
    pub fn new(settings: TwoGoalSettings) -> Result<Self, TwoGoalSettingsError> {
        settings.validate()?;
        let physics = Physics {
            force: settings.force,
            gravity: settings.gravity,
            max_speed: settings.max_speed,
            min_position: settings.min_position,
            max_position: settings.max_position,
        };
        Ok(Self {
            lows: [settings.min_position, -settings.max_speed],
            highs: [settings.max_position, settings.max_speed],
            state: [settings.start_position, settings.start_velocity],
            physics,
            settings,
            goal: Self::RIGHT_GOAL,
        })
    }

    /// The settings the task was built with.
    ///
    /// ```
    /// use rec_lambda::env::TwoGoalMountainCar;
    /// assert_eq!(TwoGoalMountainCar::default().settings().right_goal_reward, 100.0);
    /// ```
    pub fn settings(&self) -> &TwoGoalSettings {
        &self.settings
    }

    /// The car's position `x`.
    ///
    /// ```
    /// assert_eq!(rec_lambda::env::TwoGoalMountainCar::default().position(), -0.5);
    /// ```
    pub fn position(&self) -> f64 {
        self.state[0]
    }

    /// The car's velocity `v`.
    ///
    /// ```
    /// assert_eq!(rec_lambda::env::TwoGoalMountainCar::default().velocity(), 0.0);
    /// ```
    pub fn velocity(&self) -> f64 {
        self.state[1]
    }
}

impl Default for TwoGoalMountainCar {
    /// The task with [`TwoGoalSettings::default`].
    fn default() -> Self {
        Self::new(TwoGoalSettings::default()).expect("the default settings are valid")
    }
}

impl ContinuousEnvironment for TwoGoalMountainCar {
    fn num_actions(&self) -> usize {
        self.settings.accelerations.len()
    }

    fn reset<R: Rng + ?Sized>(&mut self, _rng: &mut R) {
        self.state = [self.settings.start_position, self.settings.start_velocity];
    }

    /// # Panics
    ///
    /// If `action` is not below [`num_actions`](ContinuousEnvironment::num_actions).
    #[inline]
    fn step<R: Rng + ?Sized>(&mut self, action: usize, _rng: &mut R) -> StepOutcome {
        let s = &self.settings;
        let push = *s
            .accelerations
            .get(action)
            .unwrap_or_else(|| panic!("two-goal mountain car: action {action} is not below {}", s.accelerations.len()));
        let (x, v) = self.physics.step(self.state[0], self.state[1], push);
        self.state = [x, v];
        let mut reward = s.step_reward;
        let terminal = if x >= s.right_goal_position {
            self.goal = Self::RIGHT_GOAL;
            reward += s.right_goal_reward;
            true
        } else if x <= s.left_goal_position {
            self.goal = Self::LEFT_GOAL;
            reward += s.left_goal_reward;
            true
        } else {
            false
        };
        StepOutcome { reward, terminal }
    }

    fn observation(&self) -> &[f64] {
        &self.state
    }

    fn observation_bounds(&self) -> (&[f64], &[f64]) {
        (&self.lows, &self.highs)
    }

    fn set_state(&mut self, observation: &[f64]) -> Result<(), ObservationError> {
        check_observation(observation, &self.lows, &self.highs)?;
        self.state = [observation[0], observation[1]];
        Ok(())
    }

    fn goal_names(&self) -> &'static [&'static str] {
        &Self::GOAL_NAMES
    }

    fn goal_reached(&self) -> usize {
        self.goal
    }
}
