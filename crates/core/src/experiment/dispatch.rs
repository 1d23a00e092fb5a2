//! The one dispatch point: a learner's settings into a monomorphised
//! [`Learner`].
//!
//! [`with_learner`] lists every policy × control combination, and
//! [`EnvironmentSpec::with_env`](super::EnvironmentSpec::with_env) every
//! built-in task: one `match` each, so adding a policy or a task is one arm,
//! and the step loop that the visitor runs is compiled for the concrete
//! types, with no dynamic dispatch.

use super::controls::ControlSpec;
use super::meta::{MetaSlot, MetaSpec};
use super::policies::{PolicyKind, PolicySpec};
use crate::agent::{QLambda, QLambdaParams};
use crate::control::{Fixed, ParameterControl, RecGlobal, RecLocal, RecSegment, SlotControl};
use crate::policy::{EpsilonGreedy, MaxBoltzmann, Policy, Scale, Softmax, VdbeSoftmax};
use crate::run::{Learner, LearnerError};

/// What a learner is made of: Q(λ)'s parameters, the policy, the control of
/// its exploration parameter, and the λ and α slots (fixed at the agent's
/// values unless `meta` learns them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LearnerSpec {
    /// Q(λ)'s parameters.
    pub agent: QLambdaParams,
    /// The policy.
    pub policy: PolicySpec,
    /// The exploration control.
    pub control: ControlSpec,
    /// The λ and α slots.
    pub meta: MetaSpec,
}

/// Something that does one thing with a concrete learner: the argument of
/// [`with_learner`], which calls it with the learner's own types.
///
/// The λ and α slots `L` and `A` are both [`Fixed`] when neither is learned
/// (the paper's configurations), else both [`SlotControl`].
pub trait LearnerVisitor {
    /// What the visit returns.
    type Output;
    /// Called once with a fresh learner; clone it for more runs.
    fn visit<P, C, L, A>(self, learner: Learner<P, C, L, A>) -> Self::Output
    where
        P: Policy + Clone + Send + Sync + 'static,
        C: ParameterControl + Clone + Send + Sync + 'static,
        L: ParameterControl + Clone + Send + Sync + 'static,
        A: ParameterControl + Clone + Send + Sync + 'static;
}

/// Builds the learner `spec` describes for a task of `num_states` ×
/// `num_actions` and hands it to `visitor`: the single place that turns
/// every policy × control combination into concrete types.
///
/// ```
/// use rec_lambda::agent::QLambdaParams;
/// use rec_lambda::control::ParameterControl;
/// use rec_lambda::env::{CrawlingRobot, Environment};
/// use rec_lambda::experiment::{ControlSpec, LearnerSpec, LearnerVisitor, MetaSpec, PolicyKind, PolicySpec, with_learner};
/// use rec_lambda::policy::Policy;
/// use rec_lambda::run::{Learner, run_rng};
///
/// /// Runs 5000 steps on the robot and returns the mean reward.
/// struct Crawl;
/// impl LearnerVisitor for Crawl {
///     type Output = f64;
///     fn visit<P, C, L, A>(self, mut learner: Learner<P, C, L, A>) -> f64
///     where
///         P: Policy + Clone + Send + Sync + 'static,
///         C: ParameterControl + Clone + Send + Sync + 'static,
///         L: ParameterControl + Clone + Send + Sync + 'static,
///         A: ParameterControl + Clone + Send + Sync + 'static,
///     {
///         let (mut robot, mut rng, mut total) = (CrawlingRobot::new(1.0), run_rng(1, 0, 0), 0.0);
///         learner.run_continuing(&mut robot, 5000, &mut rng, |_, r| total += r);
///         total / 5000.0
///     }
/// }
/// let spec = LearnerSpec {
///     agent: QLambdaParams::new(1.0, 0.95, 0.9)?,
///     policy: PolicySpec::new(PolicyKind::Egreedy),
///     control: ControlSpec::Fixed { value: 0.1 },
///     meta: MetaSpec::default(), // λ and α fixed at the agent's values
/// };
/// let robot = CrawlingRobot::new(1.0);
/// let mean = with_learner(&spec, robot.num_states(), robot.num_actions(), Crawl)?;
/// assert!(mean > 2.0); // it learned to crawl (5.75 is the optimum, random 0)
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// A part that cannot be built for the task (an out-of-range setting, no
/// states or actions, a λ or α slot that can give values outside the
/// parameter's range): a [`LearnerError`] naming it.
pub fn with_learner<V: LearnerVisitor>(
    spec: &LearnerSpec,
    num_states: usize,
    num_actions: usize,
    visitor: V,
) -> Result<V::Output, LearnerError> {
    let agent = QLambda::new(num_states, num_actions, spec.agent)?;
    let temperature = spec.policy.boltzmann_temperature;
    match spec.policy.kind {
        PolicyKind::Egreedy => with_control(spec, num_states, agent, EpsilonGreedy::new(num_actions), visitor),
        PolicyKind::Softmax => with_control(spec, num_states, agent, Softmax::new(num_actions), visitor),
        PolicyKind::Mbe => with_control(spec, num_states, agent, MaxBoltzmann::new(num_actions, temperature)?, visitor),
        PolicyKind::VdbeSoftmax => {
            with_control(spec, num_states, agent, VdbeSoftmax::new(num_states, num_actions, temperature)?, visitor)
        }
    }
}

fn with_control<P: Policy + Clone + Send + Sync + 'static, V: LearnerVisitor>(
    spec: &LearnerSpec,
    states: usize,
    agent: QLambda,
    policy: P,
    visitor: V,
) -> Result<V::Output, LearnerError> {
    // The policy's scale as a type: a linear-scale loop has no `exp`.
    let scale = P::Scale::default();
    debug_assert_eq!(scale.scale(), spec.policy.kind.scale(), "the policy's declaration has its type's scale");
    const AGREE: &str = "agent, policy and control are built for one task, the control on the policy's scale";
    match spec.control {
        ControlSpec::Fixed { value } => {
            with_slots(spec, states, Learner::new(agent, policy, Fixed::new(value)).expect(AGREE), visitor)
        }
        ControlSpec::RecLocal(rec) => with_slots(
            spec,
            states,
            Learner::new(agent, policy, RecLocal::new(states, scale, rec)).expect(AGREE),
            visitor,
        ),
        ControlSpec::RecGlobal(rec) => {
            with_slots(spec, states, Learner::new(agent, policy, RecGlobal::new(scale, rec)).expect(AGREE), visitor)
        }
        ControlSpec::RecSegment(segment) => {
            let control = RecSegment::new(scale, segment.rec, segment.segment_steps);
            with_slots(spec, states, Learner::new(agent, policy, control).expect(AGREE), visitor)
        }
    }
}

/// Hands `learner` over as it is when λ and α are both fixed (its slots are
/// then [`Fixed`], the paper's loop); else with both slots a [`SlotControl`].
fn with_slots<P, C, V>(
    spec: &LearnerSpec,
    states: usize,
    learner: Learner<P, C>,
    visitor: V,
) -> Result<V::Output, LearnerError>
where
    P: Policy + Clone + Send + Sync + 'static,
    C: ParameterControl + Clone + Send + Sync + 'static,
    V: LearnerVisitor,
{
    if spec.meta.is_fixed() {
        return Ok(visitor.visit(learner));
    }
    let QLambdaParams { lambda, alpha, .. } = spec.agent;
    let learner = learner
        .with_lambda_control(slot_control(spec.meta.lambda, lambda, states))?
        .with_alpha_control(slot_control(spec.meta.alpha, alpha, states))?;
    Ok(visitor.visit(learner))
}

/// The control of a λ or α slot: `fixed` when the slot is not learned.
fn slot_control(slot: Option<MetaSlot>, fixed: f64, states: usize) -> SlotControl {
    let Some(MetaSlot { control, scale }) = slot else { return SlotControl::Fixed(Fixed::new(fixed)) };
    match control {
        ControlSpec::Fixed { value } => SlotControl::Fixed(Fixed::new(value)),
        ControlSpec::RecLocal(rec) => SlotControl::Local(RecLocal::new(states, scale, rec)),
        ControlSpec::RecGlobal(rec) => SlotControl::Global(RecGlobal::new(scale, rec)),
        ControlSpec::RecSegment(segment) => {
            SlotControl::Segment(RecSegment::new(scale, segment.rec, segment.segment_steps))
        }
    }
}
