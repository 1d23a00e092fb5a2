//! Numbers that stop being finite: the check after every run and the error
//! that stops a cell.

use std::ops::Range;

use super::record::CellStats;
use crate::control::ParameterControl;
use crate::policy::Policy;
use crate::run::Learner;
use crate::stats::RunningStats;

/// Numbers that stopped being finite: what a run learned or earned, or the
/// statistics over runs. No validated cell is known to cause one (its rewards
/// are bounded by [`MAX_REWARD_SCALE`](super::MAX_REWARD_SCALE)); a cell that does is stopped, not
/// averaged in.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{} produced non-finite {what}; no results are written", describe_runs(runs))]
pub struct NumericalError {
    /// The runs concerned: one run, or all of them when only the statistics
    /// over them overflowed.
    pub runs: Range<u64>,
    /// What was not finite.
    pub what: &'static str,
}

fn describe_runs(runs: &Range<u64>) -> String {
    if runs.end == runs.start + 1 { format!("run {}", runs.start) } else { format!("runs {runs:?}") }
}

/// Checks that every number `learner` has learned is finite: the action
/// values Q(s,a), every control's μ, σ and ρ̄ (exploration, λ, α), the
/// policy's ε(s). `run` is the run index the error names. [`run_cell`](super::run_cell) calls
/// it after every run.
///
/// ```
/// use rec_lambda::agent::{QLambda, QLambdaParams};
/// use rec_lambda::control::Fixed;
/// use rec_lambda::experiment::check_learner;
/// use rec_lambda::policy::EpsilonGreedy;
/// use rec_lambda::run::Learner;
///
/// let learner = Learner::new(QLambda::new(2, 2, QLambdaParams::new(0.5, 0.9, 0.8)?)?, EpsilonGreedy::new(2), Fixed::new(0.1))?;
/// assert_eq!(check_learner(&learner, 3), Ok(()));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn check_learner<P: Policy, C: ParameterControl, L: ParameterControl, A: ParameterControl>(
    learner: &Learner<P, C, L, A>,
    run: u64,
) -> Result<(), NumericalError> {
    let fail = |what| Err(NumericalError { runs: run..run + 1, what });
    if !learner.agent.table().iter().all(|q| q.is_finite()) {
        return fail("action values Q(s,a)");
    }
    if !learner.control.is_finite() {
        return fail("REC parameters (μ, σ or ρ̄)");
    }
    if !learner.lambda_control.is_finite() {
        return fail("REC parameters of λ (μ, σ or ρ̄)");
    }
    if !learner.alpha_control.is_finite() {
        return fail("REC parameters of α (μ, σ or ρ̄)");
    }
    if !learner.policy.is_finite() {
        return fail("VDBE exploration rates ε(s)");
    }
    Ok(())
}

/// Whether every recorded mean and variance is finite (a variance needs two
/// runs; the standard error then is finite too).
pub(super) fn stats_finite(stats: &CellStats) -> bool {
    let finite = |m: &RunningStats| m.mean().is_finite() && (m.count() < 2 || m.variance().is_finite());
    let curve = stats.curve.iter().chain(&stats.states).flatten();
    stats.summary.iter().chain(curve).filter(|m| m.count() > 0).all(finite)
}
