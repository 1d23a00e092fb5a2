//! The library's error for a parameter outside its allowed range, sizes of
//! tables included. (A learner whose parts disagree is a
//! [`LearnerError`](crate::run::LearnerError).)

/// A parameter value outside the range its equation allows.
///
/// `name` is the parameter's name in its part (e.g. `lambda`), which is also
/// the last component of the setting it is read from; a builder that reads
/// the setting wraps the error in a
/// [`SettingError::Invalid`](crate::settings::SettingError::Invalid) naming
/// the declared setting itself (`agent.lambda`). Constructors report
/// impossible sizes with it too (`num_states`, `num_actions`).
///
/// ```
/// use rec_lambda::agent::QLambdaParams;
/// let err = QLambdaParams::new(0.1, 0.95, 1.5).unwrap_err();
/// assert_eq!(err.name, "lambda");
/// assert_eq!(err.to_string(), "lambda = 1.5 is out of range: allowed is 0 ≤ lambda ≤ 1");
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{name} = {value} is out of range: allowed is {allowed}")]
pub struct ParameterError {
    /// The parameter's configuration key.
    pub name: &'static str,
    /// The rejected value.
    pub value: f64,
    /// The allowed range, in words.
    pub allowed: String,
}

use crate::agent::TraceList;

/// Checks the size of a table of `states × actions`: at least one of each,
/// at most [`TraceList::MAX_PAIRS`] pairs. Returns the number of pairs.
pub(crate) fn check_table(states: usize, actions: usize) -> Result<usize, ParameterError> {
    check_count("num_states", states)?;
    check_count("num_actions", actions)?;
    match states.checked_mul(actions) {
        Some(pairs) if pairs <= TraceList::MAX_PAIRS => Ok(pairs),
        _ => Err(ParameterError {
            name: "num_states × num_actions",
            value: states as f64 * actions as f64,
            allowed: format!(
                "at most {} state-action pairs (a Q table of more would need over 32 GiB)",
                TraceList::MAX_PAIRS
            ),
        }),
    }
}

/// Checks a count of states or actions: at least one.
pub(crate) fn check_count(name: &'static str, count: usize) -> Result<usize, ParameterError> {
    if count == 0 { Err(ParameterError { name, value: 0.0, allowed: format!("{name} ≥ 1") }) } else { Ok(count) }
}

/// Which values a parameter accepts. Every check rejects NaN.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Range {
    /// `low < v ≤ high`.
    OpenClosed(f64, f64),
    /// `low ≤ v ≤ high`.
    Closed(f64, f64),
    /// `0 < v < ∞`.
    Positive,
    /// `0 ≤ v < ∞`.
    NonNegative,
    /// Any finite value.
    Finite,
}

impl Range {
    fn contains(self, v: f64) -> bool {
        match self {
            Range::OpenClosed(lo, hi) => lo < v && v <= hi,
            Range::Closed(lo, hi) => lo <= v && v <= hi,
            Range::Positive => v > 0.0 && v.is_finite(),
            Range::NonNegative => v >= 0.0 && v.is_finite(),
            Range::Finite => v.is_finite(),
        }
    }

    /// Checks `value` of the parameter `name`.
    pub(crate) fn check(self, name: &'static str, value: f64) -> Result<f64, ParameterError> {
        if self.contains(value) { Ok(value) } else { Err(ParameterError { name, value, allowed: self.describe(name) }) }
    }

    fn describe(self, name: &str) -> String {
        match self {
            Range::OpenClosed(lo, hi) => format!("{lo} < {name} ≤ {hi}"),
            Range::Closed(lo, hi) => format!("{lo} ≤ {name} ≤ {hi}"),
            Range::Positive => format!("a finite {name} > 0"),
            Range::NonNegative => format!("a finite {name} ≥ 0"),
            Range::Finite => format!("a finite {name}"),
        }
    }
}
