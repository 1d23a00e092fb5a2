//! A task whose number of actions is known at compile time.

use rand::Rng;

use super::{Environment, ObservationBounds, Step, TabularModel};

/// `env` with its number of actions `A` fixed in the type: the same task,
/// step for step and draw for draw, but its
/// [`num_actions`](Environment::num_actions) is the constant `A`.
///
/// The learner's step loop takes the width of Q's rows from its
/// environment's `num_actions()`; for a constant it is compiled for that
/// width (every scan over a row unrolled, no bounds checks). Tasks with a
/// fixed action set return a constant themselves; this wraps a task whose
/// action count is a setting (the two-goal car's `accelerations`) when it
/// has its usual count, so that case gets the fast loop too.
///
/// It can only be built around a task that has `A` actions.
///
/// ```
/// use rec_lambda::env::{Environment, FixedActions, Tabular, TwoGoalMountainCar};
/// let car = Tabular::grid(TwoGoalMountainCar::default(), &[20, 20])?;
/// let fixed = FixedActions::<_, 5>::new(car).expect("the default car has 5 actions");
/// assert_eq!(fixed.num_actions(), 5);
/// let car = fixed.into_inner();
/// assert!(FixedActions::<_, 3>::new(car).is_err()); // handed back: it has 5
/// # Ok::<(), rec_lambda::env::GridError>(())
/// ```
#[derive(Debug, Clone)]
pub struct FixedActions<E, const A: usize> {
    env: E,
}

impl<E: Environment, const A: usize> FixedActions<E, A> {
    /// `env` with `A` actions known at compile time; `Err(env)` back if it
    /// has another number of actions.
    pub fn new(env: E) -> Result<Self, E> {
        if env.num_actions() == A { Ok(Self { env }) } else { Err(env) }
    }

    /// The task inside.
    pub fn inner(&self) -> &E {
        &self.env
    }

    /// The task inside, taken out.
    pub fn into_inner(self) -> E {
        self.env
    }
}

impl<E: Environment, const A: usize> Environment for FixedActions<E, A> {
    fn num_states(&self) -> usize {
        self.env.num_states()
    }

    #[inline(always)]
    fn num_actions(&self) -> usize {
        A
    }

    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) -> usize {
        self.env.reset(rng)
    }

    #[inline(always)]
    fn step<R: Rng + ?Sized>(&mut self, action: usize, rng: &mut R) -> Step {
        self.env.step(action, rng)
    }

    fn goal_names(&self) -> &'static [&'static str] {
        self.env.goal_names()
    }

    fn goal_reached(&self) -> usize {
        self.env.goal_reached()
    }

    fn model(&self) -> Option<&TabularModel> {
        self.env.model()
    }

    fn continuous_observation(&self) -> Option<(&[f64], ObservationBounds<'_>)> {
        self.env.continuous_observation()
    }
}
