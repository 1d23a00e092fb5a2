//! VDBE-Softmax: value-difference based exploration (Eq. 6-7).

use rand::Rng;

use super::max_boltzmann::ScaledBoltzmann;
use super::{LogScale, Policy};
use crate::error::{ParameterError, check_count};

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
        // Eq. 7: ε(s_e) ← ε(s_e) + δ·[1 − exp(−|α·Δ·e|/φ) − ε(s_e)]. φ > 0 is
        // validated, so 0/0 cannot arise from a finite change.
        let x = value_change.abs() / sensitivity;
        // 1 − e^−x rounds to 1 once e^−x ≤ 2^-54, that is x ≥ 54·ln 2 ≈ 37.43
        // (e^−37.5 ≈ 0.94·2^-54): there, and at x = ∞ (a tiny φ), the exp is
        // skipped with the same bits. Below, −x is in exp's fast path; NaN
        // stays NaN.
        let novelty = if x >= Self::SURE_CHANGE { 1.0 } else { 1.0 - crate::math::exp_fast(-x) };
        let epsilon = &mut self.epsilon[state];
        *epsilon += self.delta * (novelty - *epsilon);
    }
}

#[cfg(test)]
mod tests {
    use super::VdbeSoftmax;
    use crate::math::exp;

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
}
