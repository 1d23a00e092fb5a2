//! The learner behind `Agent`: any policy and controls, chosen by name at
//! run time and turned into concrete types once, by the core's one dispatch
//! point ([`with_learner`]), so each combination has its own compiled step
//! loop; Python holds it behind the object-safe [`DynLearner`].

use std::any::Any;

use rec_lambda::agent::{QLambda, Transition};
use rec_lambda::control::ParameterControl;
use rec_lambda::experiment::{LearnerSpec, LearnerVisitor, with_learner};
use rec_lambda::policy::Policy;
use rec_lambda::run::{Learner, LearnerError, RunRng};

/// A learner of any policy and control, object-safe. Each method is one
/// virtual call; `DynEnvironment::train` runs it in loops compiled for its
/// combination and the task.
pub trait DynLearner: Send + Sync {
    /// [`Learner::act`].
    fn act(&mut self, state: usize, rng: &mut RunRng) -> usize;
    /// [`Learner::learn`].
    fn learn(&mut self, t: &Transition);
    /// [`Learner::begin_episode`].
    fn begin_episode(&mut self, rng: &mut RunRng);
    /// [`Learner::end_episode`].
    fn end_episode(&mut self, episode_return: f64);
    /// The Q(λ) agent: its values.
    fn agent(&self) -> &QLambda;
    /// The exploration control's Gaussians (μ, σ): one per state under
    /// REC-local, one under the other REC controls, none under a fixed one.
    fn gaussians(&self) -> Vec<(f64, f64)>;
    /// The policy's exploration rate per state (VDBE-Softmax's ε(s)); `None`
    /// for a policy without one.
    fn exploration_rates(&self) -> Option<Vec<f64>>;
    /// The (exploration, λ, α) of the step `act` began and `learn` has not
    /// finished.
    fn exploration(&self) -> Option<(f64, f64, f64)>;
    /// Whether every value the learner holds is finite.
    fn is_finite(&self) -> bool;
    /// The learner as its own type, for a caller that knows it (see
    /// `DynEnvironment::train`).
    fn as_any_mut(&mut self) -> &mut dyn Any;
}

impl<P, C, L, A> DynLearner for Learner<P, C, L, A>
where
    P: Policy + Send + Sync + 'static,
    C: ParameterControl + Send + Sync + 'static,
    L: ParameterControl + Send + Sync + 'static,
    A: ParameterControl + Send + Sync + 'static,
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

    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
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
