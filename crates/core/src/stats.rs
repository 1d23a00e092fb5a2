//! Mean and standard error over independent runs. (Confidence intervals,
//! which need Student's t quantiles, are the sweep layer's:
//! `rec_lambda_sweep::schema::ci95`.)

/// Running mean and variance (Welford), mergeable (Chan et al.) so partial
/// results can be combined, always in a fixed order for reproducible bits.
///
/// ```
/// use rec_lambda::stats::RunningStats;
/// let mut s = RunningStats::default();
/// for x in [1.0, 2.0, 3.0, 4.0] { s.push(x); }
/// assert_eq!(s.mean(), 2.5);
/// assert!((s.variance() - 5.0 / 3.0).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RunningStats {
    count: u64,
    mean: f64,
    m2: f64,
}

impl RunningStats {
    /// Adds one sample.
    pub fn push(&mut self, x: f64) {
        self.count += 1;
        let delta = x - self.mean;
        self.mean += delta / self.count as f64;
        self.m2 += delta * (x - self.mean);
    }

    /// Adds all samples of `other`, as if pushed after this one's.
    pub fn merge(&mut self, other: &RunningStats) {
        if other.count == 0 {
            return;
        }
        if self.count == 0 {
            *self = *other;
            return;
        }
        let count = self.count + other.count;
        let delta = other.mean - self.mean;
        let weight = other.count as f64 / count as f64;
        self.mean += delta * weight;
        self.m2 += other.m2 + delta * delta * self.count as f64 * weight;
        self.count = count;
    }

    /// Number of samples.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// Sample mean (NaN without samples).
    pub fn mean(&self) -> f64 {
        if self.count == 0 { f64::NAN } else { self.mean }
    }

    /// Unbiased sample variance (NaN below two samples).
    pub fn variance(&self) -> f64 {
        if self.count < 2 { f64::NAN } else { self.m2 / (self.count - 1) as f64 }
    }

    /// Standard error of the mean, `s/√n` (NaN below two samples).
    pub fn sem(&self) -> f64 {
        (self.variance() / self.count as f64).sqrt()
    }
}

/// Student's t quantile t(0.975, 1) = 12.7062…, the largest 95% two-sided
/// quantile of any sample of two or more runs: `mean ± this·sem` bounds
/// every 95% interval of such a sample.
pub const T_975_MAX: f64 = 12.706_204_736_174_707;
