//! Exploration control: who sets the policy's exploration parameter, and when.
//!
//! - [`Fixed`]: a constant the user gives.
//! - [`RecLocal`]: REC's local variant (Eq. 8-12): a Gaussian per state, a
//!   fresh draw before every action, an update after every step.
//! - [`RecGlobal`]: REC's global variant (Eq. 13): one Gaussian for the single
//!   start state, one draw per episode, an update from the episode's return.
//!
//! Both REC variants are built on [`GaussianReinforce`], Williams' REINFORCE
//! learner for one bounded Gaussian, which knows nothing of policies: it can
//! learn any scalar (λ or α, say) from any performance signal.
//!
//! The same [`ExplorationControl`] trait sets the learner's other parameter
//! slots, λ and α ([`Learner`](crate::run::Learner)); for now they are
//! [`Fixed`] (REC for λ and α is future work).

mod gaussian;
mod rec;

pub use gaussian::{GaussianReinforce, RecBounds};
pub use rec::{RecGlobal, RecLocal};

use rand::Rng;

use crate::error::{ParameterError, Range};
use crate::policy::ParameterScale;

/// Decides a parameter of each step and learns from feedback: the policy's
/// exploration parameter, or the learner's λ or α.
///
/// The learner calls, in this order: [`begin_episode`](Self::begin_episode)
/// once per episode; per step [`parameter`](Self::parameter) before the
/// action and [`observe_step`](Self::observe_step) after the Q update; and
/// [`end_episode`](Self::end_episode) when an episode ends. A continuing task
/// has one endless episode.
///
/// What a control was built for, [`scale`](Self::scale),
/// [`num_states`](Self::num_states) and [`value_range`](Self::value_range),
/// lets a [`Learner`](crate::run::Learner) refuse one that does not fit.
///
/// ```
/// use rec_lambda::control::{ExplorationControl, Fixed};
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let mut control = Fixed::new(0.1);
/// assert_eq!(control.parameter(3, &mut rng), 0.1);
/// assert_eq!((control.scale(), control.num_states(), control.value_range()), (None, None, (0.1, 0.1)));
/// ```
pub trait ExplorationControl {
    /// A new episode starts.
    fn begin_episode<R: Rng + ?Sized>(&mut self, _rng: &mut R) {}

    /// The parameter value (ε, τ or φ; or λ, α) to act with in `state` now.
    fn parameter<R: Rng + ?Sized>(&mut self, state: usize, rng: &mut R) -> f64;

    /// The closed interval `[low, high]` that every value of
    /// [`parameter`](Self::parameter) lies in (for REC: its θ bounds mapped
    /// through its scale).
    fn value_range(&self) -> (f64, f64);

    /// How the control maps its θ to the parameter, for controls that draw
    /// θ (REC); `None` for a [`Fixed`] value.
    fn scale(&self) -> Option<ParameterScale> {
        None
    }

    /// The number of states, for controls that keep a table per state
    /// (REC-local); `None` for the others, which serve any.
    fn num_states(&self) -> Option<usize> {
        None
    }

    /// After the step from `state`: `rho = r + γ·max_b Q(s',b)`, computed from
    /// the values after the Q update (A1:33).
    fn observe_step(&mut self, _state: usize, _rho: f64) {}

    /// The episode ended with undiscounted return `episode_return` (Eq. 13).
    fn end_episode(&mut self, _episode_return: f64) {}

    /// Whether [`observe_step`](Self::observe_step) uses its `rho`, so the
    /// learner can skip computing it.
    fn wants_step_feedback(&self) -> bool {
        false
    }

    /// The learned mean μ(s) of `state`'s parameter distribution, in θ
    /// space, for controls that learn one per state.
    fn learned_mean(&self, _state: usize) -> Option<f64> {
        None
    }

    /// Whether every number the control has learned is finite.
    fn is_finite(&self) -> bool {
        true
    }
}

/// A constant parameter value, given in value space (ε, τ or φ; λ or α).
/// It draws no random number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fixed {
    value: f64,
}

impl Fixed {
    /// Always `value`. Whether it is allowed is checked where it is used
    /// ([`Learner::new`](crate::run::Learner::new)).
    pub fn new(value: f64) -> Self {
        Self { value }
    }

    /// The value.
    pub fn value(&self) -> f64 {
        self.value
    }
}

impl ExplorationControl for Fixed {
    fn parameter<R: Rng + ?Sized>(&mut self, _state: usize, _rng: &mut R) -> f64 {
        self.value
    }

    fn value_range(&self) -> (f64, f64) {
        (self.value, self.value)
    }
}

/// Every REC setting of docs/MODEL.md §3, in θ space.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RecParams {
    /// Bounds of θ (and of μ) and of σ.
    pub bounds: RecBounds,
    /// μ₀.
    pub mu_init: f64,
    /// σ₀.
    pub sigma_init: f64,
    /// The REC step size α (Eq. 9-12); α_R = α·σ².
    pub step_size: f64,
}

impl RecParams {
    /// The largest σ bound [`validated`](Self::validated) accepts.
    pub const MAX_SIGMA: f64 = 1e100;

    /// docs/MODEL.md §3's defaults for a policy's scale, with REC step size `step_size`
    /// (by default the Q-learning α).
    ///
    /// ```
    /// use rec_lambda::control::RecParams;
    /// use rec_lambda::policy::ParameterScale;
    /// let rec = RecParams::defaults(ParameterScale::Linear, 0.1);
    /// assert_eq!((rec.bounds.theta_min, rec.bounds.theta_max, rec.mu_init), (0.0, 1.0, 0.5));
    /// ```
    pub fn defaults(scale: ParameterScale, step_size: f64) -> Self {
        let (theta_min, theta_max, mu_init) = match scale {
            // Paper: 0 ≤ ε, μ ≤ 1. μ₀ = 0.5 is our choice.
            ParameterScale::Linear => (0.0, 1.0, 0.5),
            // Our choice: τ, φ ∈ [e⁻⁵, e⁵], starting at 1.
            ParameterScale::Log => (-5.0, 5.0, 0.0),
        };
        Self {
            // σ bounds from the paper; σ₀ = 0.5 is our choice.
            bounds: RecBounds { theta_min, theta_max, sigma_min: 0.001, sigma_max: 5.0 },
            mu_init,
            sigma_init: 0.5,
            step_size,
        }
    }

    /// Checks the settings: ordered bounds, 0 < σ_min < σ_max ≤
    /// [`MAX_SIGMA`](Self::MAX_SIGMA), start values inside their bounds, step
    /// size in (0, 1]. Which θ bounds suit a policy is checked with the policy
    /// ([`CellSpec::validated`](crate::experiment::CellSpec::validated)).
    pub fn validated(self) -> Result<Self, ParameterError> {
        let b = self.bounds;
        Range::Finite.check("theta_min", b.theta_min)?;
        Range::Finite.check("theta_max", b.theta_max)?;
        if b.theta_min >= b.theta_max {
            return Err(ParameterError {
                name: "theta_max",
                value: b.theta_max,
                allowed: format!("theta_max > theta_min = {}", b.theta_min),
            });
        }
        Range::Positive.check("sigma_min", b.sigma_min)?;
        Range::Positive.check("sigma_max", b.sigma_max)?;
        if b.sigma_min >= b.sigma_max {
            return Err(ParameterError {
                name: "sigma_max",
                value: b.sigma_max,
                allowed: format!("sigma_max > sigma_min = {}", b.sigma_min),
            });
        }
        // Eq. 10 squares σ: a σ whose square overflows turns an update with
        // ρ = ρ̄ into 0·∞ = NaN.
        if b.sigma_max > Self::MAX_SIGMA {
            return Err(ParameterError {
                name: "sigma_max",
                value: b.sigma_max,
                allowed: "sigma_min < sigma_max ≤ 1e100 (σ² must not overflow)".into(),
            });
        }
        Range::Closed(b.theta_min, b.theta_max).check("mu_init", self.mu_init)?;
        Range::Closed(b.sigma_min, b.sigma_max).check("sigma_init", self.sigma_init)?;
        Range::OpenClosed(0.0, 1.0).check("step_size", self.step_size)?;
        Ok(self)
    }

    /// The Gaussian learner these settings describe.
    pub fn learner(&self) -> GaussianReinforce {
        GaussianReinforce::new(self.mu_init, self.sigma_init, self.bounds, self.step_size)
    }
}
