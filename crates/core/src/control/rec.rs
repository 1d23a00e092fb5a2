//! The REC variants: local (per state, per step), global (per episode) and
//! segment (per fixed number of steps).

use std::num::NonZeroU64;

use rand::Rng;

use super::{GaussianReinforce, ParameterControl, RecBounds, RecParams, Rho, StepFeedback};
use crate::policy::{ParameterScale, Scale};

/// Local REC (Eq. 8-12, A1:5-6 and A1:33-36): a Gaussian per state.
///
/// Before each action in `s` it draws θ from `N(μ(s), σ(s))`; after the step
/// it reinforces that θ with `ρ = r + γ·max_b Q(s',b)` against ρ̄(s) (or
/// without γ, [`Rho::Undiscounted`]).
///
/// ```
/// use rec_lambda::control::{ParameterControl, RecLocal, RecParams, StepFeedback};
/// use rec_lambda::policy::ParameterScale;
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let params = RecParams::defaults(ParameterScale::Linear, 0.1);
/// let mut rec = RecLocal::new(25, ParameterScale::Linear, params);
/// let epsilon = rec.parameter(0, &mut rng);
/// assert!((0.0..=1.0).contains(&epsilon));
/// rec.observe_step(0, &StepFeedback { reward: 1.0, next_value: None, gamma: 0.95 });
/// assert_ne!(rec.learner(0).mu(), 0.5); // μ(0) moved; other states did not
/// assert_eq!(rec.learner(1).mu(), 0.5);
/// ```
///
/// `S` is the scale θ ↦ parameter: a run-time [`ParameterScale`] by default,
/// or one fixed at compile time ([`Scale`]), as the dispatch point builds it
/// for a policy's exploration parameter.
#[derive(Debug, Clone)]
pub struct RecLocal<S = ParameterScale> {
    learners: Vec<GaussianReinforce>,
    scale: S,
    bounds: RecBounds,
    rho: Rho,
    theta: f64,
    /// Every drawn θ is in `exp`'s fast path: the bounds are (see
    /// [`ParameterScale::value_in_range`]).
    theta_in_fast_range: bool,
}

impl<S: Scale> RecLocal<S> {
    /// One learner per state, each starting from `params`.
    pub fn new(num_states: usize, scale: S, params: RecParams) -> Self {
        Self {
            learners: vec![params.learner(); num_states],
            scale,
            bounds: params.bounds,
            rho: params.rho,
            theta: params.mu_init,
            theta_in_fast_range: ParameterScale::in_fast_range(params.bounds.theta_min, params.bounds.theta_max),
        }
    }

    /// The Gaussian of `state`.
    pub fn learner(&self, state: usize) -> &GaussianReinforce {
        &self.learners[state]
    }

    /// The Gaussians of all states, by state.
    pub fn learners(&self) -> &[GaussianReinforce] {
        &self.learners
    }

    /// Panics unless `state` has a Gaussian.
    #[inline(always)]
    fn check_state(&self, state: usize) {
        let states = self.learners.len();
        assert!(state < states, "state {state} of a REC-local control for {states} states");
    }
}

impl<S: Scale> ParameterControl for RecLocal<S> {
    #[inline(always)]
    fn parameter<R: Rng + ?Sized>(&mut self, state: usize, rng: &mut R) -> f64 {
        self.check_state(state);
        // SAFETY: checked just now.
        unsafe { self.parameter_unchecked(state, rng) }
    }

    #[inline(always)]
    fn observe_step(&mut self, state: usize, feedback: &StepFeedback) {
        self.check_state(state);
        // SAFETY: checked just now.
        unsafe { self.observe_step_unchecked(state, feedback) }
    }

    // The same without the bounds check, which keeps the table's length
    // live through the step loop.
    #[inline(always)]
    unsafe fn parameter_unchecked<R: Rng + ?Sized>(&mut self, state: usize, rng: &mut R) -> f64 {
        // SAFETY: `state < self.learners.len()`, which is `num_states()`,
        // by the caller's promise; nothing resizes `learners`.
        self.theta = unsafe { self.learners.get_unchecked(state) }.draw(rng);
        // The draw is clipped into the learners' bounds, which are
        // `self.bounds`: no range test where they are in exp's fast path.
        self.scale.scale().value_in_range(self.theta, self.theta_in_fast_range)
    }

    #[inline(always)]
    unsafe fn observe_step_unchecked(&mut self, state: usize, feedback: &StepFeedback) {
        // SAFETY: as in `parameter_unchecked`.
        unsafe { self.learners.get_unchecked_mut(state) }.update(self.theta, feedback.rho(self.rho));
    }

    fn value_range(&self) -> (f64, f64) {
        value_range(self.scale, &self.bounds)
    }

    fn scale(&self) -> Option<ParameterScale> {
        Some(self.scale.scale())
    }

    fn num_states(&self) -> Option<usize> {
        Some(self.learners.len())
    }

    fn wants_step_feedback(&self) -> bool {
        true
    }

    fn gaussian(&self, state: usize) -> Option<&GaussianReinforce> {
        self.learners.get(state)
    }

    fn is_finite(&self) -> bool {
        self.learners.iter().all(GaussianReinforce::is_finite)
    }
}

/// One stateless Gaussian and the θ drawn from it, held until the next
/// draw: the common part of REC-global (held for an episode) and REC-segment
/// (held for a segment).
#[derive(Debug, Clone)]
struct HeldGaussian<S> {
    learner: GaussianReinforce,
    scale: S,
    bounds: RecBounds,
    theta: f64,
    /// `scale.value(theta)`, what the policy gets.
    value: f64,
}

impl<S: Scale> HeldGaussian<S> {
    fn new(scale: S, params: RecParams) -> Self {
        let theta = params.mu_init;
        Self { learner: params.learner(), scale, bounds: params.bounds, theta, value: scale.value(theta) }
    }

    /// Eq. 8: a new θ, held from now on.
    fn draw<R: Rng + ?Sized>(&mut self, rng: &mut R) {
        self.theta = self.learner.draw(rng);
        self.value = self.scale.value(self.theta);
    }

    /// Reinforces the held θ with `rho`.
    fn reinforce(&mut self, rho: f64) {
        self.learner.update(self.theta, rho);
    }
}

/// The [`ParameterControl`] methods that only read the [`HeldGaussian`]
/// in field `held`: REC-global's and REC-segment's (their `global_mean` is
/// the trait's, from `gaussian`).
macro_rules! held_gaussian_methods {
    () => {
        fn value_range(&self) -> (f64, f64) {
            value_range(self.held.scale, &self.held.bounds)
        }

        fn scale(&self) -> Option<ParameterScale> {
            Some(self.held.scale.scale())
        }

        fn gaussian(&self, _state: usize) -> Option<&GaussianReinforce> {
            Some(&self.held.learner)
        }

        fn is_finite(&self) -> bool {
            self.held.learner.is_finite()
        }
    };
}

/// Global REC (Eq. 13): one stateless Gaussian, as the tasks here have a
/// single start state. θ is drawn at the start of an episode, held for all of
/// it, and reinforced with the episode's undiscounted return.
///
/// ```
/// use rec_lambda::control::{ParameterControl, RecGlobal, RecParams};
/// use rec_lambda::policy::ParameterScale;
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let mut rec = RecGlobal::new(ParameterScale::Log, RecParams::defaults(ParameterScale::Log, 0.5));
/// rec.begin_episode(&mut rng);
/// let tau = rec.parameter(0, &mut rng);
/// assert_eq!(rec.parameter(7, &mut rng), tau); // held for the whole episode
/// ```
///
/// `S` is the scale, as for [`RecLocal`].
#[derive(Debug, Clone)]
pub struct RecGlobal<S = ParameterScale> {
    held: HeldGaussian<S>,
}

impl<S: Scale> RecGlobal<S> {
    /// A learner starting from `params`.
    pub fn new(scale: S, params: RecParams) -> Self {
        Self { held: HeldGaussian::new(scale, params) }
    }

    /// The Gaussian.
    pub fn learner(&self) -> &GaussianReinforce {
        &self.held.learner
    }

    /// The θ of the current episode.
    pub fn theta(&self) -> f64 {
        self.held.theta
    }
}

impl<S: Scale> ParameterControl for RecGlobal<S> {
    fn begin_episode<R: Rng + ?Sized>(&mut self, rng: &mut R) {
        self.held.draw(rng);
    }

    fn parameter<R: Rng + ?Sized>(&mut self, _state: usize, _rng: &mut R) -> f64 {
        self.held.value
    }

    fn end_episode(&mut self, episode_return: f64) {
        self.held.reinforce(episode_return);
    }

    held_gaussian_methods!();
}

/// Segment REC (ours, docs/MODEL.md §7): one stateless Gaussian, like
/// [`RecGlobal`], whose episode is a segment of `segment_steps` steps. θ is
/// drawn before the first action of a segment, held for all of it, and
/// reinforced with the segment's mean reward per step. Segments run on
/// across episode boundaries; a run's last, unfinished segment is not
/// reinforced. On a continuing task, where an episode never ends, this is
/// the variant that learns one θ for the whole task.
///
/// ```
/// use std::num::NonZeroU64;
/// use rec_lambda::control::{ParameterControl, RecParams, RecSegment, StepFeedback};
/// use rec_lambda::policy::ParameterScale;
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let params = RecParams::defaults(ParameterScale::Linear, 0.1);
/// let mut rec = RecSegment::new(ParameterScale::Linear, params, NonZeroU64::new(2).unwrap());
/// let reward = |r| StepFeedback { reward: r, next_value: None, gamma: 1.0 };
/// let epsilon = rec.parameter(0, &mut rng);
/// rec.observe_step(0, &reward(1.0));
/// assert_eq!(rec.parameter(3, &mut rng), epsilon); // the same segment
/// rec.observe_step(3, &reward(3.0));               // ends it: ρ = (1 + 3)/2
/// assert!((rec.learner().baseline() - 0.2).abs() < 1e-15); // 0 + 0.1·(2 − 0)
/// ```
///
/// `S` is the scale, as for [`RecLocal`].
#[derive(Debug, Clone)]
pub struct RecSegment<S = ParameterScale> {
    held: HeldGaussian<S>,
    segment_steps: NonZeroU64,
    /// Steps of the current segment still to come; 0 before its first draw.
    left: u64,
    reward_sum: f64,
}

impl<S: Scale> RecSegment<S> {
    /// A learner starting from `params`, with segments of `segment_steps`.
    pub fn new(scale: S, params: RecParams, segment_steps: NonZeroU64) -> Self {
        Self { held: HeldGaussian::new(scale, params), segment_steps, left: 0, reward_sum: 0.0 }
    }

    /// The Gaussian.
    pub fn learner(&self) -> &GaussianReinforce {
        &self.held.learner
    }

    /// The θ of the current segment.
    pub fn theta(&self) -> f64 {
        self.held.theta
    }
}

impl<S: Scale> ParameterControl for RecSegment<S> {
    fn parameter<R: Rng + ?Sized>(&mut self, _state: usize, rng: &mut R) -> f64 {
        if self.left == 0 {
            self.held.draw(rng);
            self.left = self.segment_steps.get();
            self.reward_sum = 0.0;
        }
        self.held.value
    }

    fn observe_step(&mut self, _state: usize, feedback: &StepFeedback) {
        // Only after a draw (the learner always draws first).
        if self.left == 0 {
            return;
        }
        self.reward_sum += feedback.reward;
        self.left -= 1;
        if self.left == 0 {
            let steps = self.segment_steps.get();
            self.held.reinforce(self.reward_sum / steps as f64);
        }
    }

    fn wants_step_feedback(&self) -> bool {
        true
    }

    held_gaussian_methods!();
}

/// The values REC can give: its θ bounds through its scale (θ ↦ θ or
/// θ ↦ exp θ, both increasing).
fn value_range(scale: impl Scale, bounds: &RecBounds) -> (f64, f64) {
    (scale.value(bounds.theta_min), scale.value(bounds.theta_max))
}
