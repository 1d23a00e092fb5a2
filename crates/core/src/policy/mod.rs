//! Action-selection policies (Section 3), each with one exploration parameter.
//!
//! A [`Policy`] turns the action values `Q(s,·)` and its exploration parameter
//! (ε, τ or φ, in *value space*) into an action. Which parameter it has and
//! how REC searches it is its [`ParameterScale`]: ε directly, τ and φ on a log
//! scale (θ ↦ exp θ), so REC searches their order of magnitude.

mod egreedy;
mod max_boltzmann;
mod select;
mod softmax;
mod vdbe;

pub use egreedy::EpsilonGreedy;
pub use max_boltzmann::MaxBoltzmann;
pub use softmax::Softmax;
pub use vdbe::VdbeSoftmax;

use std::fmt;

use rand::Rng;

/// How a policy's parameter relates to the θ that REC draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ParameterScale {
    /// The parameter is θ (ε of ε-Greedy and MBE).
    Linear,
    /// The parameter is exp θ (τ of Softmax, φ of VDBE-Softmax).
    Log,
}

/// `linear` or `log`.
impl std::fmt::Display for ParameterScale {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl ParameterScale {
    /// Both scales.
    pub const ALL: [ParameterScale; 2] = [Self::Linear, Self::Log];

    /// Their names in settings: `linear`, `log`.
    pub const NAMES: [&'static str; 2] = ["linear", "log"];

    /// The scale's name.
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    /// The scale named `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// θ ↦ parameter value.
    ///
    /// ```
    /// use rec_lambda::policy::ParameterScale;
    /// assert_eq!(ParameterScale::Linear.value(0.3), 0.3);
    /// assert_eq!(ParameterScale::Log.value(0.0), 1.0);
    /// ```
    #[inline(always)]
    pub fn value(self, theta: f64) -> f64 {
        self.value_in_range(theta, false)
    }

    /// [`value`](Self::value), for a θ that is NaN or of magnitude below 512
    /// when `in_fast_range` is true, as a θ clipped into such bounds is: the
    /// log scale then takes `exp`'s fast path without `exp`'s range test,
    /// which gives the same bits there. A wrong `true` gives a wrong value,
    /// never undefined behaviour.
    #[inline(always)]
    pub(crate) fn value_in_range(self, theta: f64, in_fast_range: bool) -> f64 {
        match self {
            ParameterScale::Linear => theta,
            ParameterScale::Log if in_fast_range => crate::math::exp_fast(theta),
            ParameterScale::Log => crate::math::exp(theta),
        }
    }

    /// Whether every θ in `[low, high]` is in `exp`'s fast path (see
    /// [`value_in_range`](Self::value_in_range)); false for NaN bounds.
    pub(crate) fn in_fast_range(low: f64, high: f64) -> bool {
        low > -crate::math::EXP_FAST_LIMIT && high < crate::math::EXP_FAST_LIMIT
    }
}

/// A map θ ↦ parameter value: a [`ParameterScale`] chosen at run time, or
/// one fixed at compile time ([`LinearScale`], [`LogScale`]).
///
/// REC's controls are generic over it. The one dispatch point builds the
/// exploration control with its policy's [`Policy::Scale`], so ε-Greedy's
/// and MBE's loops never compute an `exp` (with a run-time scale the
/// compiler computes `exp θ` on every draw and picks θ after it); the λ and
/// α slots, whose scale is a setting, keep a run-time [`ParameterScale`].
///
/// ```
/// use rec_lambda::policy::{LinearScale, LogScale, ParameterScale, Scale};
/// assert_eq!((LinearScale.value(0.3), LinearScale.scale()), (0.3, ParameterScale::Linear));
/// assert_eq!(LogScale.value(0.0), ParameterScale::Log.value(0.0));
/// ```
pub trait Scale: Copy + fmt::Debug + Send + Sync + 'static {
    /// Which scale this is.
    fn scale(self) -> ParameterScale;

    /// θ ↦ parameter value, [`ParameterScale::value`] of [`scale`](Self::scale)
    /// (for a compile-time scale the `match` there folds away).
    #[inline(always)]
    fn value(self, theta: f64) -> f64 {
        self.scale().value(theta)
    }
}

impl Scale for ParameterScale {
    #[inline(always)]
    fn scale(self) -> ParameterScale {
        self
    }
}

/// [`ParameterScale::Linear`] at compile time: the parameter is θ.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LinearScale;

impl Scale for LinearScale {
    #[inline(always)]
    fn scale(self) -> ParameterScale {
        ParameterScale::Linear
    }
}

/// [`ParameterScale::Log`] at compile time: the parameter is exp θ.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LogScale;

impl Scale for LogScale {
    #[inline(always)]
    fn scale(self) -> ParameterScale {
        ParameterScale::Log
    }
}

/// An action-selection policy.
///
/// `parameter` is the value of the policy's exploration parameter for this
/// step, as an [`ParameterControl`](crate::control::ParameterControl)
/// chose it. Implementations draw all their randomness from `rng`.
///
/// ```
/// use rec_lambda::policy::{EpsilonGreedy, Policy};
/// let mut policy = EpsilonGreedy::new(3);
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// // ε = 0: always the greedy action.
/// assert_eq!(policy.select(&[0.0, 2.0, 1.0], 0, 0.0, &mut rng), 1);
/// let mut p = [0.0; 3];
/// policy.probabilities(&[0.0, 2.0, 1.0], 0, 0.3, &mut p);
/// // Eq. 4: ε/|A| everywhere, plus 1 − ε on the greedy action
/// for (p, want) in p.iter().zip([0.1, 0.8, 0.1]) { assert!((p - want).abs() < 1e-15); }
/// ```
pub trait Policy {
    /// How REC's θ maps to this policy's parameter, known at compile time
    /// ([`LinearScale`] or [`LogScale`]).
    type Scale: Scale + Default;

    /// The same as a value: [`Self::Scale`]'s.
    fn scale(&self) -> ParameterScale {
        Self::Scale::default().scale()
    }

    /// The number of actions the policy was built for.
    fn num_actions(&self) -> usize;

    /// The number of states, for policies that keep a table per state
    /// (VDBE-Softmax's ε(s)); `None` for the others, which serve any. It
    /// never changes during a run: a [`Learner`](crate::run::Learner) checks
    /// it against the task's states once, when the run begins.
    fn num_states(&self) -> Option<usize> {
        None
    }

    /// Chooses an action in `state` from its action values.
    fn select<R: Rng + ?Sized>(&mut self, values: &[f64], state: usize, parameter: f64, rng: &mut R) -> usize;

    /// Writes `π(state, a)` for every action into `out` (same length as `values`).
    fn probabilities(&self, values: &[f64], state: usize, parameter: f64, out: &mut [f64]);

    /// Called by the learner for each change `α·Δ·e` of a value of `state`,
    /// once the step has made them all, in their order (two at a time
    /// through [`observe_value_change_pair`](Self::observe_value_change_pair)).
    /// Of our policies only VDBE-Softmax listens.
    fn observe_value_change(&mut self, _state: usize, _value_change: f64, _parameter: f64) {}

    /// Whether the learner reports its value changes to
    /// [`observe_value_change`](Self::observe_value_change). A policy that
    /// ignores them says `false`, and the learner's step then skips the
    /// work of reporting them.
    const OBSERVES_VALUE_CHANGES: bool = true;

    /// Two changes of [`observe_value_change`](Self::observe_value_change),
    /// in this order, with the same effect as the two calls (which is what
    /// it does unless overridden). The learner hands its changes over in
    /// pairs, so that VDBE-Softmax computes two Eq. 7 exponentials at once.
    #[inline(always)]
    fn observe_value_change_pair(&mut self, changes: [(usize, f64); 2], parameter: f64) {
        for (state, value_change) in changes {
            self.observe_value_change(state, value_change, parameter);
        }
    }

    /// The policy's own exploration rate in `state`, for policies that keep
    /// one per state (VDBE-Softmax's ε(s)).
    fn exploration_rate(&self, _state: usize) -> Option<f64> {
        None
    }

    /// Whether every number the policy has learned is finite.
    fn is_finite(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::ParameterScale;

    /// The fast range is −512 < low and high < 512, and no NaN.
    #[test]
    fn the_fast_range_is_inside_plus_minus_512() {
        let in_range = ParameterScale::in_fast_range;
        assert!(in_range(-5.0, 5.0)); // MODEL.md's log-scale defaults
        assert!(in_range(-511.999, 511.999));
        assert!(!in_range(-512.0, 0.0));
        assert!(!in_range(0.0, 512.0));
        assert!(!in_range(f64::NAN, 0.0));
        assert!(!in_range(0.0, f64::NAN));
    }

    proptest! {
        /// In the fast range `value_in_range` is θ on the linear scale and
        /// `exp θ` on the log scale, bit for bit: for any θ of magnitude below
        /// 512, ±0, tiny and subnormal θ (where exp is 1 + θ) and NaN.
        #[test]
        fn the_value_in_range_is_the_value(
            theta in prop_oneof![
                4 => -511.9999f64..511.9999,
                1 => -1e-15f64..1e-15,
                1 => prop_oneof![Just(0.0), Just(-0.0), Just(5e-324), Just(-2.2e-308), Just(f64::NAN)],
            ],
        ) {
            let linear = ParameterScale::Linear.value_in_range(theta, true);
            prop_assert_eq!(linear.to_bits(), theta.to_bits());
            // A NaN's sign and payload are the hardware's: NaN is all that is asked.
            let (log, exp) = (ParameterScale::Log.value_in_range(theta, true), crate::math::exp(theta));
            prop_assert!(log.to_bits() == exp.to_bits() || (log.is_nan() && exp.is_nan()), "{} against {}", log, exp);
        }
    }
}
