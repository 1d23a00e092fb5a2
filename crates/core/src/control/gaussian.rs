//! Williams' REINFORCE with a bounded Gaussian (Eq. 8-12).

use rand::Rng;
use rand::distr::Distribution;
use serde::{Deserialize, Serialize};

// The paper's bound[·].
use crate::math::clip as bound;
use crate::normal::StandardNormal;

/// How REC scales the advantage `ρ − ρ̄` before it moves μ and σ
/// (docs/MODEL.md §7).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Advantage {
    /// The paper's: `ρ − ρ̄` as it is (Eq. 9-10). Its steps grow with the
    /// scale of the rewards.
    #[default]
    Raw,
    /// Scale-free (ours): first `v ← v + α·((ρ − ρ̄)² − v)`, the running
    /// variance of `ρ − ρ̄`; then `A = clip((ρ − ρ̄)/√v, −clip, clip)` (0 when
    /// v = 0, which happens only while every ρ − ρ̄ has been 0),
    /// `μ ← μ + α·A·(θ − μ)` and `ln σ ← ln σ + α·A·(z² − 1)`, `z = (θ − μ)/σ`.
    /// Multiplying every ρ by a constant c > 0 multiplies ρ − ρ̄ by c and √v
    /// by c, so A, μ and σ do not change (up to rounding).
    Normalized {
        /// The bound `c` of |A| (> 0).
        clip: f64,
    },
}

impl Advantage {
    /// The names of the two forms in settings.
    pub const NAMES: [&'static str; 2] = ["raw", "normalized"];

    /// The form's name.
    pub fn name(&self) -> &'static str {
        match self {
            Advantage::Raw => Self::NAMES[0],
            Advantage::Normalized { .. } => Self::NAMES[1],
        }
    }

    /// The form named `name`, with bound `clip` if it is normalized.
    pub fn from_name(name: &str, clip: f64) -> Option<Self> {
        [Advantage::Raw, Advantage::Normalized { clip }].into_iter().find(|a| a.name() == name)
    }

    /// Whether this is [`Raw`](Self::Raw), the default (which the serialised
    /// form of a cell leaves out, keeping existing cells' keys).
    pub fn is_raw(&self) -> bool {
        *self == Self::Raw
    }
}

/// Bounds of the drawn θ (also of μ) and of σ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RecBounds {
    /// Lower bound of θ and μ.
    pub theta_min: f64,
    /// Upper bound of θ and μ.
    pub theta_max: f64,
    /// Lower bound of σ (> 0).
    pub sigma_min: f64,
    /// Upper bound of σ.
    pub sigma_max: f64,
}

/// One Gaussian `N(μ, σ)` over a bounded scalar θ, learned by REINFORCE with
/// a reinforcement-comparison baseline ρ̄.
///
/// It is independent of what θ means: REC uses it for exploration
/// parameters, and it serves any other scalar to be meta-learned.
///
/// ```
/// use rec_lambda::control::{GaussianReinforce, RecBounds};
/// let bounds = RecBounds { theta_min: 0.0, theta_max: 1.0, sigma_min: 0.001, sigma_max: 5.0 };
/// let mut learner = GaussianReinforce::new(0.5, 0.5, bounds, 0.1);
/// // θ = 0.7 earned ρ = 2 against baseline 0: μ moves towards 0.7.
/// learner.update(0.7, 2.0);
/// assert!((learner.mu() - 0.54).abs() < 1e-15);     // 0.5 + 0.1·2·0.2
/// assert!((learner.baseline() - 0.2).abs() < 1e-15); // 0 + 0.1·(2 − 0)
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussianReinforce {
    mu: f64,
    sigma: f64,
    baseline: f64,
    /// The running variance v of `ρ − ρ̄` ([`Advantage::Normalized`]).
    variance: f64,
    bounds: RecBounds,
    step_size: f64,
    advantage: Advantage,
}

impl GaussianReinforce {
    /// A learner at `N(mu, sigma)` with baseline ρ̄ = 0, step size α and the
    /// paper's raw advantage.
    pub fn new(mu: f64, sigma: f64, bounds: RecBounds, step_size: f64) -> Self {
        Self { mu, sigma, baseline: 0.0, variance: 0.0, bounds, step_size, advantage: Advantage::Raw }
    }

    /// The same learner with `advantage` scaling (v starts at 0).
    pub fn with_advantage(self, advantage: Advantage) -> Self {
        Self { advantage, ..self }
    }

    /// The mean μ.
    pub fn mu(&self) -> f64 {
        self.mu
    }

    /// The standard deviation σ.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// The baseline ρ̄.
    pub fn baseline(&self) -> f64 {
        self.baseline
    }

    /// The running variance v of `ρ − ρ̄` (0 under the raw advantage).
    pub fn variance(&self) -> f64 {
        self.variance
    }

    /// Whether μ, σ, ρ̄ and v are all finite.
    pub fn is_finite(&self) -> bool {
        self.mu.is_finite() && self.sigma.is_finite() && self.baseline.is_finite() && self.variance.is_finite()
    }

    /// Eq. 8: θ ~ bound[N(μ, σ)], clipped into `[theta_min, theta_max]`.
    #[inline(always)]
    pub fn draw<R: Rng + ?Sized>(&self, rng: &mut R) -> f64 {
        let z: f64 = StandardNormal.sample(rng);
        bound(self.mu + self.sigma * z, self.bounds.theta_min, self.bounds.theta_max)
    }

    /// Learns from the performance `rho` that the drawn `theta` earned.
    ///
    /// With Williams' step size α_R = α·σ², Eq. 9 and 10 become A1:34-35:
    /// the σ² of α_R cancels against the gradient's denominators, which is
    /// how it is computed here (exactly, without the round trip). μ and σ
    /// update simultaneously from their old values; ρ̄ follows (Eq. 12).
    /// Under [`Advantage::Normalized`] the advantage is first divided by its
    /// running standard deviation and clipped, and σ moves on a log scale.
    #[inline(always)]
    pub fn update(&mut self, theta: f64, rho: f64) {
        let RecBounds { theta_min, theta_max, sigma_min, sigma_max } = self.bounds;
        let (mu, sigma, step_size) = (self.mu, self.sigma, self.step_size);
        // Overflows only for |ρ| near f64::MAX / 2 (ρ̄ is an average of past
        // ρ): validated rewards are at most 1e100, and a run that gets there
        // anyway ends in a NaN or ∞ that its finiteness check reports.
        let advantage = rho - self.baseline;
        let deviation = theta - mu;
        match self.advantage {
            Advantage::Raw => {
                // Eq. 9 / A1:34
                self.mu = bound(mu + step_size * advantage * deviation, theta_min, theta_max);
                // Eq. 10 / A1:35
                self.sigma = bound(
                    sigma + step_size * advantage * (deviation * deviation - sigma * sigma) / sigma,
                    sigma_min,
                    sigma_max,
                );
            }
            Advantage::Normalized { clip } => {
                // v first: then v ≥ α·δ², so δ ≠ 0 never divides by 0 (and
                // |δ|/√v ≤ 1/√α). No additive guard such as √v + 10⁻⁸: it
                // would make A depend on the scale of ρ.
                self.variance += step_size * (advantage * advantage - self.variance);
                let a = if self.variance > 0.0 { bound(advantage / self.variance.sqrt(), -clip, clip) } else { 0.0 };
                self.mu = bound(mu + step_size * a * deviation, theta_min, theta_max);
                let z = deviation / sigma;
                self.sigma = bound(sigma * crate::math::exp(step_size * a * (z * z - 1.0)), sigma_min, sigma_max);
            }
        }
        // Eq. 12 / A1:36
        self.baseline += step_size * advantage;
    }
}
