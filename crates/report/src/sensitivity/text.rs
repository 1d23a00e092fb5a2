//! How the sensitivity report writes numbers, verdicts and rows.

use rec_lambda_sweep::schema::{Notation, significant};

use super::facts::{Row, Tally};
use crate::claims::Verdict;

/// `x` to three significant digits.
pub(super) fn sig(x: f64) -> String {
    significant(x, Notation::Fixed)
}

/// `mean [low, high]`.
pub(super) fn interval(mean: f64, low: f64, high: f64) -> String {
    format!("{} [{}, {}]", sig(mean), sig(low), sig(high))
}

/// A verdict's mark in the Markdown tables.
pub(super) fn mark(verdict: Option<Verdict>) -> &'static str {
    match verdict {
        Some(Verdict::Agrees) => "✓",
        Some(Verdict::Disagrees) => "✗",
        Some(Verdict::NotResolved) => "?",
        None => "–",
    }
}

pub(super) fn short_verdict(verdict: Verdict) -> &'static str {
    match verdict {
        Verdict::Agrees => "agrees",
        Verdict::Disagrees => "disagrees",
        Verdict::NotResolved => "not resolved",
    }
}

/// A row's `mean [low, high]`.
pub(super) fn row_interval(row: &Row) -> String {
    interval(row.mean, row.low, row.high)
}

/// A row's fixed parameter value, `–` for a REC row.
pub(super) fn value_text(row: &Row) -> String {
    row.value.map_or("–".into(), |v| v.to_string())
}

/// `x` per step, or `–` without steps.
pub(super) fn per_step(reward: f64, steps: u64) -> String {
    if steps == 0 { "–".to_string() } else { sig(reward / steps as f64) }
}

/// A range `a to b` of values, or one value.
pub(super) fn range(values: impl IntoIterator<Item = f64>, format: impl Fn(f64) -> String) -> String {
    let values: Vec<f64> = values.into_iter().collect();
    let low = values.iter().copied().fold(f64::INFINITY, f64::min);
    let high = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if low == high { format(low) } else { format!("{} to {}", format(low), format(high)) }
}

pub(super) fn percent(x: f64) -> String {
    format!("{:.0}%", 100.0 * x)
}

/// `(row, column)` of a robot state.
pub(super) fn arm(state: usize) -> String {
    format!("({}, {})", state / 5, state % 5)
}

impl std::fmt::Display for Tally {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} / {} / {}", self.wins, self.ties, self.losses)
    }
}
