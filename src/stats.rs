//! Mean, standard error and confidence interval over independent runs.

use statrs::distribution::{ContinuousCDF, StudentsT};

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

    /// Two-sided 95% confidence interval of the mean, `mean ± t·sem` with
    /// Student's t at n − 1 degrees of freedom (NaN below two samples).
    ///
    /// ```
    /// use rec_lambda::stats::RunningStats;
    /// let mut s = RunningStats::default();
    /// for x in [1.0, 3.0] { s.push(x); }
    /// let (low, high) = s.ci95();
    /// // t(0.975, 1) = 12.706…, sem = 1
    /// assert!((high - 2.0 - 12.706204736).abs() < 1e-6 && (2.0 - low - 12.706204736).abs() < 1e-6);
    /// ```
    pub fn ci95(&self) -> (f64, f64) {
        if self.count < 2 {
            return (f64::NAN, f64::NAN);
        }
        let t = StudentsT::new(0.0, 1.0, (self.count - 1) as f64).expect("degrees of freedom ≥ 1").inverse_cdf(0.975);
        let half = t * self.sem();
        (self.mean - half, self.mean + half)
    }
}
