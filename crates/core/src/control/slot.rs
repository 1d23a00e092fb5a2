//! A control chosen at run time, for the λ and α slots.

use rand::Rng;

use super::{Fixed, GaussianReinforce, ParameterControl, RecGlobal, RecLocal, RecSegment, StepFeedback};
use crate::policy::ParameterScale;

/// Any of the four controls, chosen at run time: what the learner's λ and α
/// slots hold when either of them is learned.
///
/// The one dispatch point ([`with_learner`](crate::experiment::with_learner))
/// builds a learner with `Fixed` λ and α slots when neither is learned, so
/// the paper's configurations keep their monomorphised loop; otherwise both
/// slots are a `SlotControl` (one compiled loop for every combination of
/// their controls). Its `match` is on a value that never changes during a
/// run, so the branch predicts perfectly; a [`Fixed`] variant draws nothing,
/// which keeps the other slot's results those of a fixed slot bit for bit.
///
/// ```
/// use rec_lambda::control::{ParameterControl, Fixed, SlotControl};
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let mut lambda = SlotControl::Fixed(Fixed::new(0.9));
/// assert_eq!(lambda.parameter(0, &mut rng), 0.9);
/// ```
#[derive(Debug, Clone)]
pub enum SlotControl {
    /// A constant.
    Fixed(Fixed),
    /// REC-local: a Gaussian per state.
    Local(RecLocal),
    /// REC-global: one Gaussian, one draw per episode.
    Global(RecGlobal),
    /// REC-segment: one Gaussian, one draw per segment of steps.
    Segment(RecSegment),
}

/// Evaluates `$call` with `$control` bound to whichever control `$self` holds.
macro_rules! each {
    ($self:expr, $control:ident => $call:expr) => {
        match $self {
            SlotControl::Fixed($control) => $call,
            SlotControl::Local($control) => $call,
            SlotControl::Global($control) => $call,
            SlotControl::Segment($control) => $call,
        }
    };
}

impl ParameterControl for SlotControl {
    #[inline]
    fn begin_episode<R: Rng + ?Sized>(&mut self, rng: &mut R) {
        each!(self, c => c.begin_episode(rng))
    }

    #[inline]
    fn parameter<R: Rng + ?Sized>(&mut self, state: usize, rng: &mut R) -> f64 {
        each!(self, c => c.parameter(state, rng))
    }

    fn value_range(&self) -> (f64, f64) {
        each!(self, c => c.value_range())
    }

    fn scale(&self) -> Option<ParameterScale> {
        each!(self, c => c.scale())
    }

    fn num_states(&self) -> Option<usize> {
        each!(self, c => c.num_states())
    }

    #[inline]
    fn observe_step(&mut self, state: usize, feedback: &StepFeedback) {
        each!(self, c => c.observe_step(state, feedback))
    }

    #[inline]
    unsafe fn parameter_unchecked<R: Rng + ?Sized>(&mut self, state: usize, rng: &mut R) -> f64 {
        // SAFETY: the held control's `num_states()` is this one's.
        each!(self, c => unsafe { c.parameter_unchecked(state, rng) })
    }

    #[inline]
    unsafe fn observe_step_unchecked(&mut self, state: usize, feedback: &StepFeedback) {
        // SAFETY: as above.
        each!(self, c => unsafe { c.observe_step_unchecked(state, feedback) })
    }

    #[inline]
    fn end_episode(&mut self, episode_return: f64) {
        each!(self, c => c.end_episode(episode_return))
    }

    #[inline]
    fn wants_step_feedback(&self) -> bool {
        each!(self, c => c.wants_step_feedback())
    }

    fn gaussian(&self, state: usize) -> Option<&GaussianReinforce> {
        each!(self, c => c.gaussian(state))
    }

    fn is_finite(&self) -> bool {
        each!(self, c => c.is_finite())
    }
}
