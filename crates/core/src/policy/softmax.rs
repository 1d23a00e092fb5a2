//! Softmax / Boltzmann selection (Eq. 5).

use rand::Rng;

use super::{LogScale, Policy, select};

/// Boltzmann selection over the raw values with temperature τ (Eq. 5).
///
/// Computed as `exp((Q − max Q)/τ)`, so no weight overflows: for any finite
/// values and any τ > 0 the probabilities are finite and sum to 1.
///
/// ```
/// use rec_lambda::policy::{Policy, Softmax};
/// let policy = Softmax::new(2);
/// let mut p = [0.0; 2];
/// policy.probabilities(&[0.0, 1000.0], 0, 1.0, &mut p);
/// assert_eq!(p, [0.0, 1.0]); // exp(−1000) underflows; no NaN
/// ```
#[derive(Debug, Clone)]
pub struct Softmax {
    weights: Vec<f64>,
}

impl Softmax {
    /// Softmax over `num_actions` actions. A learner refuses it unless
    /// `num_actions` is its agent's.
    pub fn new(num_actions: usize) -> Self {
        Self { weights: vec![0.0; num_actions] }
    }
}

impl Policy for Softmax {
    type Scale = LogScale;

    const OBSERVES_VALUE_CHANGES: bool = false;

    fn num_actions(&self) -> usize {
        self.weights.len()
    }

    // Inlined into the step loop, where `values.len()` is often a constant.
    #[inline(always)]
    fn select<R: Rng + ?Sized>(&mut self, values: &[f64], _state: usize, temperature: f64, rng: &mut R) -> usize {
        let mut local = [0.0; select::SCRATCH];
        let weights = select::scratch(&mut local, &mut self.weights, values.len());
        let sum = select::boltzmann_weights(values, temperature, weights);
        select::sample(weights, sum, rng)
    }

    fn probabilities(&self, values: &[f64], _state: usize, temperature: f64, out: &mut [f64]) {
        let sum = select::boltzmann_weights(values, temperature, out);
        select::normalise(out, sum);
    }
}
