//! The results schema: the statistics every result file reports, owned by
//! one module so that the writer ([`output`](crate::output)) and the readers
//! (`rec-lambda-report`) agree.

use rec_lambda::stats::RunningStats;
use statrs::distribution::{ContinuousCDF, StudentsT};

/// Student's t quantile t(0.975, n − 1) for a sample of `n` runs: the factor
/// of a two-sided 95% interval, `mean ± t·sem`. NaN below two runs.
///
/// ```
/// use rec_lambda_sweep::schema::t_975;
/// assert!((t_975(2) - 12.706204736).abs() < 1e-6); // tables: t(0.975, 1)
/// assert!((t_975(5) - 2.776445105).abs() < 1e-6); // t(0.975, 4)
/// assert!(t_975(1).is_nan());
/// ```
pub fn t_975(n: u64) -> f64 {
    if n < 2 {
        return f64::NAN;
    }
    StudentsT::new(0.0, 1.0, (n - 1) as f64).map_or(f64::NAN, |t| t.inverse_cdf(0.975))
}

/// Two-sided 95% confidence interval of the mean of `stats`, `mean ± t·sem`
/// with Student's t at n − 1 degrees of freedom (NaN below two samples).
///
/// ```
/// use rec_lambda::stats::RunningStats;
/// use rec_lambda_sweep::schema::ci95;
/// let mut s = RunningStats::default();
/// for x in [1.0, 3.0] { s.push(x); }
/// let (low, high) = ci95(&s);
/// // mean 2, sem = s/√n = √2/√2 = 1, t(0.975, 1) = 12.706…
/// assert!((high - 2.0 - 12.706204736).abs() < 1e-6 && (2.0 - low - 12.706204736).abs() < 1e-6);
/// ```
pub fn ci95(stats: &RunningStats) -> (f64, f64) {
    if stats.count() < 2 {
        return (f64::NAN, f64::NAN);
    }
    let half = t_975(stats.count()) * stats.sem();
    (stats.mean() - half, stats.mean() + half)
}
