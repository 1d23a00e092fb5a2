//! The results schema: the columns and statistics every result file reports,
//! and how their numbers are written in text, owned by one module so that the
//! writer ([`output`](crate::output)) and the readers (`rec-lambda-report`)
//! agree.
//!
//! A result file's columns are the cell's settings, then the statistics:
//! `summary.csv` has [`RUNS`], [`MEAN`], [`SEM`], [`CI95_LOW`], [`CI95_HIGH`];
//! `curves.csv` has [`BIN`], [`END`], [`MEAN`], [`SEM`]; `states.csv` has
//! [`STATE`]. Each further metric is followed by its standard error, in the
//! column [`sem_column`] names. `runs.csv` has [`RUN`] and each run's value
//! of every summary metric, [`MEAN`] first, without standard errors.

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

/// `summary.csv`: the number of runs of the cell, the first column after the
/// settings.
pub const RUNS: &str = "runs";
/// The main metric, in `summary.csv` and `curves.csv`: the average reward per
/// step of a continuing task, the mean return per episode of an episodic one.
pub const MEAN: &str = "mean";
/// The standard error over runs of [`MEAN`]; other metrics' standard errors
/// are named by [`sem_column`].
pub const SEM: &str = "sem";
/// `summary.csv`: lower edge of the 95% interval of [`MEAN`] ([`ci95`]).
pub const CI95_LOW: &str = "ci95_low";
/// `summary.csv`: upper edge of the 95% interval of [`MEAN`] ([`ci95`]).
pub const CI95_HIGH: &str = "ci95_high";
/// `curves.csv`: the bin's index, from 0, the first column after the settings.
pub const BIN: &str = "bin";
/// `curves.csv`: the last step (or episode) of the bin.
pub const END: &str = "end";
/// `states.csv`: the state's index, the first column after the settings.
pub const STATE: &str = "state";
/// `runs.csv`: the run's index in its cell, from 0, the first column after
/// the settings.
pub const RUN: &str = "run";

/// The column holding the standard error of `metric`: [`SEM`] for [`MEAN`],
/// `<metric>_sem` for every other metric.
///
/// ```
/// use rec_lambda_sweep::schema::sem_column;
/// assert_eq!(sem_column("mean"), "sem");
/// assert_eq!(sem_column("right_goal_rate"), "right_goal_rate_sem");
/// ```
pub fn sem_column(metric: &str) -> String {
    if metric == MEAN { SEM.into() } else { format!("{metric}_sem") }
}

/// How [`significant`] writes a number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Notation {
    /// For text (reports, claim evidence): always positional notation, so
    /// very small and very large numbers keep all their leading or trailing
    /// zeros; zero, NaN and infinities as Rust displays them (`0`, `-0`,
    /// `NaN`, `inf`). Rounding is not re-checked, so a value just below a
    /// power of ten can gain a digit (0.9996 → `1.000`).
    Fixed,
    /// For labels in figures: positional from 0.001 to below 100 000,
    /// scientific with three digits outside (`1.23e-5`); a value that rounds
    /// up to the next power of ten keeps three digits (0.9996 → `1.00`);
    /// `0` for both zeros and `NaN` for every non-finite value.
    Compact,
}

/// `x` to three significant digits, in `notation`; where positional notation
/// is used from 1000 up, it shows the whole integer part (1234.4 → `1234`).
///
/// ```
/// use rec_lambda_sweep::schema::{Notation, significant};
///
/// assert_eq!(significant(0.123456, Notation::Fixed), "0.123");
/// assert_eq!(significant(1234.4, Notation::Fixed), "1234");
/// assert_eq!(significant(0.00001234, Notation::Fixed), "0.0000123");
/// assert_eq!(significant(0.00001234, Notation::Compact), "1.23e-5");
/// assert_eq!(significant(0.9996, Notation::Fixed), "1.000");
/// assert_eq!(significant(0.9996, Notation::Compact), "1.00");
/// assert_eq!(significant(f64::INFINITY, Notation::Fixed), "inf");
/// assert_eq!(significant(f64::INFINITY, Notation::Compact), "NaN");
/// ```
pub fn significant(x: f64, notation: Notation) -> String {
    match notation {
        Notation::Fixed => {
            if x == 0.0 || !x.is_finite() {
                return format!("{x}");
            }
            positional(x, magnitude(x))
        }
        Notation::Compact => {
            if !x.is_finite() {
                return "NaN".into();
            }
            if x == 0.0 {
                return "0".into();
            }
            let m = magnitude(x);
            if !(-3..5).contains(&m) {
                return format!("{x:.2e}");
            }
            let text = positional(x, m);
            // Rounding can carry into a new digit (0.9996 → "1.000"): redo from the text.
            match text.parse::<f64>() {
                Ok(rounded) if magnitude(rounded) > m => positional(rounded, m + 1),
                _ => text,
            }
        }
    }
}

/// The decimal exponent of `x`: ⌊log₁₀ |x|⌋.
fn magnitude(x: f64) -> i32 {
    x.abs().log10().floor() as i32
}

/// `x` with enough decimals for three significant digits, given its
/// [`magnitude`] `m` (none at and above 100).
fn positional(x: f64, m: i32) -> String {
    let decimals = (2 - m).max(0) as usize;
    format!("{x:.decimals$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_notation_as_the_report_writes_it() {
        let fixed = |x| significant(x, Notation::Fixed);
        assert_eq!(fixed(0.5), "0.500");
        assert_eq!(fixed(12.345), "12.3");
        assert_eq!(fixed(-0.0421), "-0.0421");
        assert_eq!(fixed(123456.0), "123456");
        assert_eq!(fixed(0.0), "0");
        assert_eq!(fixed(-0.0), "-0");
        assert_eq!(fixed(f64::NAN), "NaN");
        assert_eq!(fixed(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn compact_notation_as_the_heat_maps_write_it() {
        let compact = |x| significant(x, Notation::Compact);
        assert_eq!(compact(0.5), "0.500");
        assert_eq!(compact(0.123456), "0.123");
        assert_eq!(compact(12.345), "12.3");
        assert_eq!(compact(1234.4), "1234");
        assert_eq!(compact(-0.0421), "-0.0421");
        assert_eq!(compact(0.9996), "1.00");
        assert_eq!(compact(123456.0), "1.23e5");
        assert_eq!(compact(f64::NAN), "NaN");
        assert_eq!(compact(0.0), "0");
        assert_eq!(compact(-0.0), "0");
    }
}
