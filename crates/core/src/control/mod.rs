//! Exploration control: who sets the policy's exploration parameter, and when.
//!
//! - [`Fixed`]: a constant the user gives.
//! - [`RecLocal`]: REC's local variant (Eq. 8-12): a Gaussian per state, a
//!   fresh draw before every action, an update after every step.
//! - [`RecGlobal`]: REC's global variant (Eq. 13): one Gaussian for the single
//!   start state, one draw per episode, an update from the episode's return.
//! - [`RecSegment`] (ours, docs/MODEL.md §7): one Gaussian, one draw per
//!   segment of a fixed number of steps, an update from the segment's mean
//!   reward: a global-style variant for continuing tasks.
//!
//! All REC variants are built on [`GaussianReinforce`], Williams' REINFORCE
//! learner for one bounded Gaussian, which knows nothing of policies: it
//! learns any scalar from any performance signal.
//!
//! The same [`ParameterControl`] trait sets the learner's other parameter
//! slots, λ and α ([`Learner`](crate::run::Learner)). [`SlotControl`] is any
//! of the four chosen at run time, for those slots.

mod gaussian;
mod rec;
mod slot;

pub use gaussian::{Advantage, GaussianReinforce, RecBounds};
pub use rec::{RecGlobal, RecLocal, RecSegment};
pub use slot::SlotControl;

use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::error::{ParameterError, Range};
use crate::policy::ParameterScale;

/// Decides a parameter of each step and learns from feedback: the policy's
/// exploration parameter, or the learner's λ or α.
///
/// The learner calls, in this order: [`begin_episode`](Self::begin_episode)
/// once per episode; per step [`parameter`](Self::parameter) before the
/// action and, if it [wants it](Self::wants_step_feedback),
/// [`observe_step`](Self::observe_step) after the Q update; and
/// [`end_episode`](Self::end_episode) when an episode ends. A continuing task
/// has one endless episode.
///
/// What a control was built for, [`scale`](Self::scale),
/// [`num_states`](Self::num_states) and [`value_range`](Self::value_range),
/// lets a [`Learner`](crate::run::Learner) refuse one that does not fit.
///
/// ```
/// use rec_lambda::control::{ParameterControl, Fixed};
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let mut control = Fixed::new(0.1);
/// assert_eq!(control.parameter(3, &mut rng), 0.1);
/// assert_eq!((control.scale(), control.num_states(), control.value_range()), (None, None, (0.1, 0.1)));
/// ```
pub trait ParameterControl {
    /// Whether every [`parameter`](Self::parameter) is the one value the
    /// control was built with ([`Fixed`]). The learner's step loop then
    /// knows that a fixed α slot listed every traced pair with that α, and
    /// credits them without reading each pair's own. A
    /// [`Learner`](crate::run::Learner) refuses a `CONSTANT` α control whose
    /// [`value_range`](Self::value_range) is not a single value.
    const CONSTANT: bool = false;

    /// A new episode starts.
    fn begin_episode<R: Rng + ?Sized>(&mut self, _rng: &mut R) {}

    /// The parameter value (ε, τ or φ; or λ, α) to act with in `state` now.
    fn parameter<R: Rng + ?Sized>(&mut self, state: usize, rng: &mut R) -> f64;

    /// [`parameter`](Self::parameter) for a `state` the caller has checked
    /// against [`num_states`](Self::num_states): what the learner calls, so
    /// that a table per state is read without a bounds check (REC-local).
    /// By default it is `parameter`.
    ///
    /// # Safety
    ///
    /// If `num_states()` is `Some(n)`, `state < n`. A learner checks
    /// `num_states()` when a run begins and in every `act` and `learn`, and
    /// relies on its contract: it never changes during a run.
    #[inline(always)]
    unsafe fn parameter_unchecked<R: Rng + ?Sized>(&mut self, state: usize, rng: &mut R) -> f64 {
        self.parameter(state, rng)
    }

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
    ///
    /// It never changes during a run, not even through `&self` by interior
    /// mutability (an `on_step` callback sees the learner by shared
    /// reference): a [`Learner`](crate::run::Learner) checks it against the
    /// task's states once, when the run begins, and its step loop then reads
    /// the table unchecked ([`parameter_unchecked`](Self::parameter_unchecked)).
    fn num_states(&self) -> Option<usize> {
        None
    }

    /// After the step from `state`, what it earned ([`StepFeedback`]: the
    /// reward, and the values after the Q update for ρ, A1:33).
    fn observe_step(&mut self, _state: usize, _feedback: &StepFeedback) {}

    /// [`observe_step`](Self::observe_step) for a checked `state`, as
    /// [`parameter_unchecked`](Self::parameter_unchecked) is `parameter`.
    /// By default it is `observe_step`.
    ///
    /// # Safety
    ///
    /// As for [`parameter_unchecked`](Self::parameter_unchecked).
    #[inline(always)]
    unsafe fn observe_step_unchecked(&mut self, state: usize, feedback: &StepFeedback) {
        self.observe_step(state, feedback);
    }

    /// The episode ended with undiscounted return `episode_return` (Eq. 13).
    fn end_episode(&mut self, _episode_return: f64) {}

    /// Whether [`observe_step`](Self::observe_step) uses its feedback, so the
    /// learner can skip computing it.
    fn wants_step_feedback(&self) -> bool {
        false
    }

    /// The Gaussian that `state`'s parameter is drawn from (the one
    /// Gaussian of REC-global and REC-segment, whatever the state); `None`
    /// for a fixed control or a state outside the control's table. For
    /// inspection (outputs, Python's `Agent.mu`), not for the step loop.
    fn gaussian(&self, _state: usize) -> Option<&GaussianReinforce> {
        None
    }

    /// The learned mean μ(s) of `state`'s own Gaussian, in θ space, for
    /// controls that learn one per state (those with a
    /// [`num_states`](Self::num_states)).
    fn learned_mean(&self, state: usize) -> Option<f64> {
        self.num_states()?;
        self.gaussian(state).map(GaussianReinforce::mu)
    }

    /// The learned mean μ of the one Gaussian, in θ space, for controls that
    /// learn a single one (REC-global, REC-segment).
    fn global_mean(&self) -> Option<f64> {
        if self.num_states().is_some() {
            return None;
        }
        self.gaussian(0).map(GaussianReinforce::mu)
    }

    /// Whether every number the control has learned is finite.
    fn is_finite(&self) -> bool {
        true
    }
}

/// What one step gives the controls that learn from steps
/// ([`ParameterControl::observe_step`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepFeedback {
    /// The reward r.
    pub reward: f64,
    /// `max_b Q(s',b)` after the Q update; `None` if s′ is terminal.
    pub next_value: Option<f64>,
    /// The discount γ.
    pub gamma: f64,
}

impl StepFeedback {
    /// REC-local's performance measure ρ: `r + γ·max_b Q(s',b)` (A1:33) or
    /// `r + max_b Q(s',b)` (Eq. 11), and `r` if s′ is terminal.
    ///
    /// ```
    /// use rec_lambda::control::{Rho, StepFeedback};
    /// let feedback = StepFeedback { reward: 1.0, next_value: Some(2.0), gamma: 0.5 };
    /// assert_eq!(feedback.rho(Rho::Discounted), 2.0);   // 1 + 0.5·2
    /// assert_eq!(feedback.rho(Rho::Undiscounted), 3.0); // 1 + 2
    /// ```
    #[inline]
    pub fn rho(&self, rho: Rho) -> f64 {
        match (self.next_value, rho) {
            (None, _) => self.reward,
            (Some(value), Rho::Discounted) => self.reward + self.gamma * value,
            (Some(value), Rho::Undiscounted) => self.reward + value,
        }
    }
}

/// Which ρ REC-local reinforces with (docs/MODEL.md §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Rho {
    /// `ρ = r + γ·max_b Q(s',b)`, Algorithm 1 line 33 (the default).
    #[default]
    Discounted,
    /// `ρ = r + max_b Q(s',b)`, the paper's Eq. 11.
    Undiscounted,
}

impl Rho {
    /// Both.
    pub const ALL: [Rho; 2] = [Self::Discounted, Self::Undiscounted];

    /// Their names in settings.
    pub const NAMES: [&'static str; 2] = ["discounted", "undiscounted"];

    /// The name.
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    /// The ρ named `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|r| r.name() == name)
    }

    /// Whether this is the default, [`Discounted`](Self::Discounted).
    pub fn is_discounted(&self) -> bool {
        *self == Self::Discounted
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

impl ParameterControl for Fixed {
    const CONSTANT: bool = true;

    fn parameter<R: Rng + ?Sized>(&mut self, _state: usize, _rng: &mut R) -> f64 {
        self.value
    }

    fn value_range(&self) -> (f64, f64) {
        (self.value, self.value)
    }
}

/// Every REC setting of docs/MODEL.md §3 and §6, in θ space.
///
/// The two settings added after the paper's, `advantage` and `rho`, are
/// left out of the serialised form at their defaults, so the cells that
/// existed before them keep their keys and random streams.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RecParams {
    /// Bounds of θ (and of μ) and of σ.
    pub bounds: RecBounds,
    /// μ₀.
    pub mu_init: f64,
    /// σ₀.
    pub sigma_init: f64,
    /// The REC step size α (Eq. 9-12); α_R = α·σ².
    pub step_size: f64,
    /// How the advantage `ρ − ρ̄` is scaled (default: the paper's, raw).
    #[serde(default, skip_serializing_if = "Advantage::is_raw")]
    pub advantage: Advantage,
    /// Which ρ REC-local reinforces with (default: A1:33's, with γ).
    #[serde(default, skip_serializing_if = "Rho::is_discounted")]
    pub rho: Rho,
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
            advantage: Advantage::Raw,
            rho: Rho::Discounted,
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
        if let Advantage::Normalized { clip } = self.advantage {
            Range::Positive.check("advantage_clip", clip)?;
        }
        Ok(self)
    }

    /// The Gaussian learner these settings describe.
    pub fn learner(&self) -> GaussianReinforce {
        GaussianReinforce::new(self.mu_init, self.sigma_init, self.bounds, self.step_size)
            .with_advantage(self.advantage)
    }
}
