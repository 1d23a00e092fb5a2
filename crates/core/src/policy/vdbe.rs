//! VDBE-Softmax: value-difference based exploration (Eq. 6-7).

use rand::Rng;

use super::max_boltzmann::ScaledBoltzmann;
use super::{LogScale, Policy};
use crate::error::{ParameterError, check_count};
use crate::math::{exp_fast, exp_fast_pair};

/// Max-Boltzmann with a per-state exploration rate ε(s) that follows the size
/// of recent value changes: large changes (uncertain knowledge) push ε(s)
/// towards 1, small ones towards 0. The explored parameter is the
/// sensitivity φ (Eq. 6).
///
/// ```
/// use rec_lambda::policy::{Policy, VdbeSoftmax};
/// let mut policy = VdbeSoftmax::new(3, 4, 1.0)?;
/// assert_eq!(policy.epsilon(0), 1.0); // ε(s) starts at 1
/// policy.observe_value_change(0, 0.0, 1.0); // no change: ε moves towards 0
/// assert_eq!(policy.epsilon(0), 0.75); // 1 + ¼·(1 − e⁰ − 1)
/// assert!(VdbeSoftmax::new(25, 4, -1.0).is_err()); // the temperature must be > 0
/// # Ok::<(), rec_lambda::ParameterError>(())
/// ```
#[derive(Debug, Clone)]
pub struct VdbeSoftmax {
    epsilon: Vec<f64>,
    delta: f64,
    explore: ScaledBoltzmann,
}

impl VdbeSoftmax {
    /// Temperature of the exploring Boltzmann actions (the paper: 1).
    pub const DEFAULT_TEMPERATURE: f64 = 1.0;

    /// From this `|α·Δ·e|/φ` on, Eq. 7's `1 − exp(−|α·Δ·e|/φ)` is exactly 1.
    const SURE_CHANGE: f64 = 37.5;

    /// VDBE-Softmax for `num_states` ≥ 1 states and `num_actions` ≥ 1
    /// actions, its exploring actions at a finite `temperature` > 0 (named
    /// `boltzmann_temperature` in errors, as in experiment files);
    /// δ = 1/|A(s)| (Section 3.1), ε(s) = 1 everywhere.
    pub fn new(num_states: usize, num_actions: usize, temperature: f64) -> Result<Self, ParameterError> {
        check_count("num_states", num_states)?;
        let explore = ScaledBoltzmann::new(num_actions, temperature)?;
        Ok(Self { epsilon: vec![1.0; num_states], delta: 1.0 / num_actions as f64, explore })
    }

    /// The temperature of the exploring actions.
    pub fn temperature(&self) -> f64 {
        self.explore.temperature()
    }

    /// The exploration rate ε(s).
    pub fn epsilon(&self, state: usize) -> f64 {
        self.epsilon[state]
    }

    /// All ε(s), by state.
    pub fn epsilons(&self) -> &[f64] {
        &self.epsilon
    }
}

/// Eq. 7, ε(s_e) ← ε(s_e) + δ·[1 − exp(−|α·Δ·e|/φ) − ε(s_e)], in two parts.
impl VdbeSoftmax {
    /// The argument of Eq. 7's exponential, −|α·Δ·e|/φ, but not below
    /// −`SURE_CHANGE`: from there on 1 − e^x is exactly 1 anyway, also for
    /// x = −∞ (a tiny φ), and the argument stays in exp's fast path. NaN
    /// stays NaN. φ > 0 is validated, so 0/0 cannot arise from a finite
    /// change.
    #[inline(always)]
    fn novelty_exponent(value_change: f64, sensitivity: f64) -> f64 {
        let x = -(value_change.abs() / sensitivity);
        if x < -Self::SURE_CHANGE { -Self::SURE_CHANGE } else { x }
    }

    /// ε(s) moves by δ towards the novelty 1 − e^x, given e^x.
    #[inline(always)]
    fn adapt(&mut self, state: usize, exp_x: f64) {
        let epsilon = &mut self.epsilon[state];
        *epsilon += self.delta * (1.0 - exp_x - *epsilon);
    }
}

impl Policy for VdbeSoftmax {
    type Scale = LogScale;

    fn num_actions(&self) -> usize {
        self.explore.num_actions()
    }

    fn num_states(&self) -> Option<usize> {
        Some(self.epsilon.len())
    }

    // Inlined into the step loop, where `values.len()` is often a constant.
    #[inline(always)]
    fn select<R: Rng + ?Sized>(&mut self, values: &[f64], state: usize, _sensitivity: f64, rng: &mut R) -> usize {
        self.explore.select(values, self.epsilon[state], rng)
    }

    fn probabilities(&self, values: &[f64], state: usize, _sensitivity: f64, out: &mut [f64]) {
        self.explore.probabilities(values, self.epsilon[state], out);
    }

    fn is_finite(&self) -> bool {
        self.epsilon.iter().all(|e| e.is_finite())
    }

    fn exploration_rate(&self, state: usize) -> Option<f64> {
        Some(self.epsilon[state])
    }

    #[inline(always)]
    fn observe_value_change(&mut self, state: usize, value_change: f64, sensitivity: f64) {
        self.adapt(state, exp_fast(Self::novelty_exponent(value_change, sensitivity)));
    }

    // Both exponentials at once, with the same bits as one at a time: the
    // two-goal car's trace lists are long.
    #[inline(always)]
    fn observe_value_change_pair(&mut self, [(s0, change0), (s1, change1)]: [(usize, f64); 2], sensitivity: f64) {
        let x = [change0, change1].map(|change| Self::novelty_exponent(change, sensitivity));
        let exp_x = exp_fast_pair(x);
        self.adapt(s0, exp_x[0]);
        self.adapt(s1, exp_x[1]);
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::VdbeSoftmax;
    use crate::math::exp;
    use crate::policy::Policy;

    /// Eq. 7's `1 − e^−x` is exactly 1 from `SURE_CHANGE` on: e^−37.5 ≈
    /// 5.2·10^-17 ≤ 2^-54 ≈ 5.55·10^-17, half an ulp below 1, so `1 − e^−x`
    /// rounds to 1 (a tie at 2^-54 rounds to even, 1); `exp` is monotone
    /// (tests/math.rs), so every larger x gives 1 too. Just below 37.43 it
    /// does not: the threshold is not far from the exact one.
    #[test]
    fn eq7_is_exactly_one_from_the_sure_change_on() {
        let x = VdbeSoftmax::SURE_CHANGE;
        assert!(exp(-x) <= 2f64.powi(-54));
        assert_eq!(1.0 - exp(-x), 1.0);
        assert_ne!(1.0 - exp(-37.4), 1.0);
    }

    /// The exponent is −|change|/φ down to −37.5 and −37.5 below (so the
    /// novelty is exactly 1 there, as unclamped); NaN stays NaN.
    #[test]
    fn the_novelty_exponent_is_clamped_where_it_cannot_matter() {
        let exponent = VdbeSoftmax::novelty_exponent;
        // −|−3|/2 = −1.5; 75/2 = 37.5 is the clamp itself; 80/2 = 40 is past it.
        assert_eq!(exponent(-3.0, 2.0), -1.5);
        assert_eq!(exponent(75.0, 2.0), -37.5);
        assert_eq!(exponent(80.0, 2.0), -37.5);
        assert_eq!(exponent(1.0, 1e-300), -37.5); // 1e300: the tiny φ
        assert_eq!(exponent(f64::INFINITY, 1.0), -37.5);
        assert!(exponent(f64::NAN, 1.0).is_nan());
        for past in [40.0, 1e10, f64::INFINITY] {
            assert_eq!(1.0 - exp(-past), 1.0, "unclamped at {past}");
        }
    }

    proptest! {
        /// A pair of changes moves ε(s) exactly as the two changes one after
        /// the other, also when both are of one state.
        #[test]
        fn a_pair_of_changes_is_the_two_changes_in_order(
            states in (0..3usize, 0..3usize),
            changes in (change(), change()),
            sensitivity in prop_oneof![0.01f64..100.0, Just(1e-300)],
            warm_up in prop::collection::vec((0..3usize, change()), 0..4),
        ) {
            let mut one_by_one = VdbeSoftmax::new(3, 4, 1.0).unwrap();
            for (state, change) in warm_up {
                one_by_one.observe_value_change(state, change, 1.0);
            }
            let mut paired = one_by_one.clone();
            one_by_one.observe_value_change(states.0, changes.0, sensitivity);
            one_by_one.observe_value_change(states.1, changes.1, sensitivity);
            paired.observe_value_change_pair([(states.0, changes.0), (states.1, changes.1)], sensitivity);
            let bits = |p: &VdbeSoftmax| p.epsilons().iter().map(|e| e.to_bits()).collect::<Vec<_>>();
            prop_assert_eq!(bits(&paired), bits(&one_by_one));
        }
    }

    fn change() -> impl Strategy<Value = f64> {
        prop_oneof![4 => -10.0f64..10.0, 1 => -100.0f64..100.0, 1 => Just(0.0), 1 => Just(f64::INFINITY)]
    }
}
