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
    explore: ScaledBoltzmann,
}

impl MaxBoltzmann {
    /// Default Boltzmann temperature of the exploring actions (our choice).
    pub const DEFAULT_TEMPERATURE: f64 = 1.0;

    /// MBE over `num_actions` ≥ 1 actions with a finite `temperature` > 0
    /// (named `boltzmann_temperature` in errors, as in experiment files).
    pub fn new(num_actions: usize, temperature: f64) -> Result<Self, ParameterError> {
        Ok(Self { explore: ScaledBoltzmann::new(num_actions, temperature)? })
    }

    /// The temperature of the exploring actions.
    pub fn temperature(&self) -> f64 {
        self.explore.temperature()
    }
}

/// The part that MBE and VDBE-Softmax share: with probability ε a Boltzmann
/// action over `Q(s,·)` scaled to [−1, 1] at a fixed temperature τ, else a
/// greedy one.
#[derive(Debug, Clone)]
pub(super) struct ScaledBoltzmann {
    temperature: f64,
    /// The weight of a least-valued action, whose scaled value is −1: it is
    /// `exp(−2/τ)` every step, so it is computed once.
    worst_weight: f64,
    weights: Vec<f64>,
}

impl ScaledBoltzmann {
    /// Over `num_actions` ≥ 1 actions, at a finite `temperature` > 0 (named
    /// `boltzmann_temperature` in errors, as in experiment files).
    pub(super) fn new(num_actions: usize, temperature: f64) -> Result<Self, ParameterError> {
        check_count("num_actions", num_actions)?;
        let temperature = Range::Positive.check("boltzmann_temperature", temperature)?;
        let worst_weight = select::scaled_weight(-1.0, temperature);
        Ok(Self { temperature, worst_weight, weights: vec![0.0; num_actions] })
    }

    /// The temperature τ.
    pub(super) fn temperature(&self) -> f64 {
        self.temperature
    }

    /// The number of actions.
    pub(super) fn num_actions(&self) -> usize {
        self.weights.len()
    }

    /// With probability `epsilon` a scaled-Boltzmann action, else a greedy one.
    #[inline(always)]
    pub(super) fn select<R: Rng + ?Sized>(&mut self, values: &[f64], epsilon: f64, rng: &mut R) -> usize {
        if rng.random::<f64>() < epsilon {
            let weights = &mut self.weights[..values.len()];
            let sum = select::scaled_boltzmann_weights(values, self.temperature, self.worst_weight, weights);
            select::sample(weights, sum, rng)
        } else {
            select::greedy(values, rng)
        }
    }

    /// `π = ε·Boltzmann(scaled Q) + (1 − ε)·greedy`.
    pub(super) fn probabilities(&self, values: &[f64], epsilon: f64, out: &mut [f64]) {
        let sum = select::scaled_boltzmann_weights(values, self.temperature, self.worst_weight, out);
        select::normalise(out, sum);
        select::mix_with_greedy(values, epsilon, out);
    }
}

impl Policy for MaxBoltzmann {
    type Scale = LinearScale;

    const OBSERVES_VALUE_CHANGES: bool = false;

    fn num_actions(&self) -> usize {
        self.explore.num_actions()
    }

    // Inlined into the step loop, where `values.len()` is often a constant.
    #[inline(always)]
    fn select<R: Rng + ?Sized>(&mut self, values: &[f64], _state: usize, epsilon: f64, rng: &mut R) -> usize {
        self.explore.select(values, epsilon, rng)
    }

    fn probabilities(&self, values: &[f64], _state: usize, epsilon: f64, out: &mut [f64]) {
        self.explore.probabilities(values, epsilon, out);
    }
}
