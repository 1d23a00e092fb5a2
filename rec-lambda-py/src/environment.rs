//! The task behind a `Task`: built by the core's one dispatch point,
//! [`EnvironmentSpec::with_env`], and kept behind the object-safe
//! [`DynEnvironment`], so a task added to the core needs nothing here.
//!
//! Python steps it one call at a time, so one virtual call a step costs
//! nothing next to the call from Python. `Agent.train` on a `Task` runs the
//! core's loops ([`run_on`]) on it, compiled for its type and the learner's.

use std::any::Any;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rec_lambda::control::ParameterControl;
use rec_lambda::env::{Environment, ObservationBounds, Step};
use rec_lambda::experiment::{
    EnvironmentKind, EnvironmentSpec, EnvironmentVisitor, LearnerSpec, LearnerVisitor, with_learner,
};
use rec_lambda::policy::Policy;
use rec_lambda::run::{Learner, LearnerError, RunRng};

use crate::learner::DynLearner;
use crate::runs::{Horizon, Outcome, run_on};

/// A task of any type, object-safe: [`Environment`] with the run's
/// generator as its generator type.
pub trait DynEnvironment: Send + Sync {
    /// [`Environment::num_states`].
    fn num_states(&self) -> usize;
    /// [`Environment::num_actions`].
    fn num_actions(&self) -> usize;
    /// [`Environment::reset`].
    fn reset(&mut self, rng: &mut RunRng) -> usize;
    /// [`Environment::step`].
    fn step(&mut self, action: usize, rng: &mut RunRng) -> Step;
    /// [`Environment::goal_names`].
    fn goal_names(&self) -> &'static [&'static str];
    /// [`Environment::goal_reached`].
    fn goal_reached(&self) -> usize;
    /// [`Environment::continuous_observation`].
    fn continuous_observation(&self) -> Option<(&[f64], ObservationBounds<'_>)>;
    /// Runs `learner`, which [`with_learner`] built from `spec`, for
    /// `horizon` on this task, in the core's loops compiled for the task's
    /// type and the learner's.
    fn train(
        &mut self,
        learner: &mut dyn DynLearner,
        spec: &LearnerSpec,
        horizon: Horizon,
        rng: &mut RunRng,
    ) -> Result<Outcome, LearnerError>;
}

impl<E: Environment + Send + Sync> DynEnvironment for E {
    fn num_states(&self) -> usize {
        Environment::num_states(self)
    }

    fn num_actions(&self) -> usize {
        Environment::num_actions(self)
    }

    fn reset(&mut self, rng: &mut RunRng) -> usize {
        Environment::reset(self, rng)
    }

    fn step(&mut self, action: usize, rng: &mut RunRng) -> Step {
        Environment::step(self, action, rng)
    }

    fn goal_names(&self) -> &'static [&'static str] {
        Environment::goal_names(self)
    }

    fn goal_reached(&self) -> usize {
        Environment::goal_reached(self)
    }

    fn continuous_observation(&self) -> Option<(&[f64], ObservationBounds<'_>)> {
        Environment::continuous_observation(self)
    }

    fn train(
        &mut self,
        learner: &mut dyn DynLearner,
        spec: &LearnerSpec,
        horizon: Horizon,
        rng: &mut RunRng,
    ) -> Result<Outcome, LearnerError> {
        let (states, actions) = (learner.agent().num_states(), learner.agent().num_actions());
        with_learner(spec, states, actions, TrainOn { env: self, learner: learner.as_any_mut(), horizon, rng })?
    }
}

/// Runs a learner of known settings on a task of known type.
///
/// Both are held behind trait objects, so neither knows the other's type;
/// the task's is known inside [`DynEnvironment::train`], and the learner's
/// is named by the learner that [`with_learner`] builds again from the same
/// settings, whose type is the same (it depends on the settings alone).
/// That copy only names the type: the run is the held learner's.
struct TrainOn<'a, E> {
    env: &'a mut E,
    learner: &'a mut dyn Any,
    horizon: Horizon,
    rng: &'a mut RunRng,
}

impl<E: Environment> LearnerVisitor for TrainOn<'_, E> {
    type Output = Result<Outcome, LearnerError>;

    fn visit<P, C, L, A>(self, _same_type: Learner<P, C, L, A>) -> Self::Output
    where
        P: Policy + Clone + Send + Sync + 'static,
        C: ParameterControl + Clone + Send + Sync + 'static,
        L: ParameterControl + Clone + Send + Sync + 'static,
        A: ParameterControl + Clone + Send + Sync + 'static,
    {
        let learner = self
            .learner
            .downcast_mut::<Learner<P, C, L, A>>()
            .expect("with_learner builds one type for one learner's settings");
        run_on(learner, self.env, self.horizon, self.rng)
    }
}

/// Boxes the task [`EnvironmentSpec::with_env`] builds.
struct Boxed;

impl EnvironmentVisitor for Boxed {
    type Output = Box<dyn DynEnvironment>;

    fn visit<E: Environment + Clone + Send + Sync + 'static>(self, env: E) -> Self::Output {
        Box::new(env)
    }
}

/// The built-in task `spec` describes (validated by the experiment reader).
///
/// # Errors
/// A user's task: `with_env` builds only the built-in ones.
pub fn build(spec: &EnvironmentSpec) -> PyResult<Box<dyn DynEnvironment>> {
    if let EnvironmentSpec::Custom(_) = spec {
        return Err(PyValueError::new_err(format!(
            "{:?} is not available as a Task: use one of {}",
            spec.kind(),
            EnvironmentKind::NAMES.join(", ")
        )));
    }
    Ok(spec.with_env(Boxed))
}
