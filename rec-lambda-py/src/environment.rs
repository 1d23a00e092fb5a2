//! The task a `Task` steps: built by the core's one dispatch point,
//! [`EnvironmentSpec::with_env`], and kept behind the object-safe
//! [`DynEnvironment`], so a task added to the core needs nothing here.
//!
//! Python steps it one call at a time, so one virtual call a step costs
//! nothing next to the call from Python; `Agent.train` on a `Task` runs the
//! core's loops on a task of its own, compiled for its type (`runs.rs`).

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rec_lambda::env::{Environment, ObservationBounds, Step};
use rec_lambda::experiment::{EnvironmentKind, EnvironmentSpec, EnvironmentVisitor};
use rec_lambda::run::RunRng;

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
