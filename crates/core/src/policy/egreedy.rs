//! ε-Greedy (Eq. 4).

use rand::{Rng, RngExt};

use super::{LinearScale, Policy, select};

/// With probability ε a uniformly random action, else a greedy one (Eq. 4).
///
/// ```
/// use rec_lambda::policy::{EpsilonGreedy, Policy};
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let mut policy = EpsilonGreedy::new(4);
/// let a = policy.select(&[1.0, 3.0, 3.0, 0.0], 0, 0.0, &mut rng);
/// assert!(a == 1 || a == 2); // a greedy action, ties broken at random
/// ```
#[derive(Debug, Clone)]
pub struct EpsilonGreedy {
    num_actions: usize,
}

impl EpsilonGreedy {
    /// ε-Greedy over `num_actions` actions. A learner refuses it unless
    /// `num_actions` is its agent's.
    pub fn new(num_actions: usize) -> Self {
        Self { num_actions }
    }
}

impl Policy for EpsilonGreedy {
    type Scale = LinearScale;

    const OBSERVES_VALUE_CHANGES: bool = false;

    fn num_actions(&self) -> usize {
        self.num_actions
    }

    // Inlined into the step loop, where `values.len()` is often a constant.
    #[inline(always)]
    fn select<R: Rng + ?Sized>(&mut self, values: &[f64], _state: usize, epsilon: f64, rng: &mut R) -> usize {
        // A1:5-11 — explore iff ξ < ε. (`values` has the policy's
        // `num_actions` values: the learner checked that they agree.)
        if rng.random::<f64>() < epsilon {
            select::uniform_below(values.len(), rng)
        } else {
            select::greedy(values, rng)
        }
    }

    fn probabilities(&self, values: &[f64], _state: usize, epsilon: f64, out: &mut [f64]) {
        out.fill(1.0 / self.num_actions as f64);
        select::mix_with_greedy(values, epsilon, out);
    }
}
