//! Max-Boltzmann exploration (MBE, Wiering): ε-Greedy whose exploring actions
//! are Boltzmann-weighted.

use rand::{Rng, RngExt};

use super::{LinearScale, Policy, select};
use crate::error::{ParameterError, Range, check_count};

/// With probability ε a Boltzmann action over `Q(s,·)` scaled to [−1, 1] with
/// a fixed temperature (default 1, our choice), else a greedy one.
///
/// ```
/// use rec_lambda::policy::{MaxBoltzmann, Policy};
/// let policy = MaxBoltzmann::new(2, 1.0)?;
/// let mut p = [0.0; 2];
/// policy.probabilities(&[-3.0, 5.0], 0, 1.0, &mut p); // scaled: [−1, 1]
/// let e = (-2.0f64).exp();
/// assert!((p[0] - e / (1.0 + e)).abs() < 1e-15);
/// assert!(MaxBoltzmann::new(2, 0.0).is_err()); // the temperature must be > 0
/// # Ok::<(), rec_lambda::ParameterError>(())
/// ```
#[derive(Debug, Clone)]
pub struct MaxBoltzmann {
    temperature: f64,
    weights: Vec<f64>,
}

impl MaxBoltzmann {
    /// Default Boltzmann temperature of the exploring actions (our choice).
    pub const DEFAULT_TEMPERATURE: f64 = 1.0;

    /// MBE over `num_actions` ≥ 1 actions with a finite `temperature` > 0
    /// (named `boltzmann_temperature` in errors, as in experiment files).
    pub fn new(num_actions: usize, temperature: f64) -> Result<Self, ParameterError> {
        check_count("num_actions", num_actions)?;
        let temperature = check_temperature(temperature)?;
        Ok(Self { temperature, weights: vec![0.0; num_actions] })
    }

    /// The temperature of the exploring actions.
    pub fn temperature(&self) -> f64 {
        self.temperature
    }
}

/// A Boltzmann temperature of MBE or VDBE-Softmax: finite and > 0.
pub(super) fn check_temperature(temperature: f64) -> Result<f64, ParameterError> {
    Range::Positive.check("boltzmann_temperature", temperature)
}

/// The explore-or-exploit step that MBE and VDBE-Softmax share: with
/// probability `epsilon` a scaled-Boltzmann action, else a greedy one.
#[inline(always)]
pub(super) fn select_max_boltzmann<R: Rng + ?Sized>(
    values: &[f64],
    epsilon: f64,
    temperature: f64,
    weights: &mut [f64],
    rng: &mut R,
) -> usize {
    if rng.random::<f64>() < epsilon {
        let weights = &mut weights[..values.len()];
        let sum = select::scaled_boltzmann_weights(values, temperature, weights);
        select::sample(weights, sum, rng)
    } else {
        select::greedy(values, rng)
    }
}

/// `π = ε·Boltzmann(scaled Q) + (1 − ε)·greedy`.
pub(super) fn max_boltzmann_probabilities(values: &[f64], epsilon: f64, temperature: f64, out: &mut [f64]) {
    let sum = select::scaled_boltzmann_weights(values, temperature, out);
    select::normalise(out, sum);
    select::mix_with_greedy(values, epsilon, out);
}

impl Policy for MaxBoltzmann {
    type Scale = LinearScale;

    fn num_actions(&self) -> usize {
        self.weights.len()
    }

    // Inlined into the step loop, where `values.len()` is often a constant.
    #[inline(always)]
    fn select<R: Rng + ?Sized>(&mut self, values: &[f64], _state: usize, epsilon: f64, rng: &mut R) -> usize {
        select_max_boltzmann(values, epsilon, self.temperature, &mut self.weights, rng)
    }

    fn probabilities(&self, values: &[f64], _state: usize, epsilon: f64, out: &mut [f64]) {
        max_boltzmann_probabilities(values, epsilon, self.temperature, out);
    }
}
