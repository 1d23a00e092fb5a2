//! The learner: tabular Q(λ) with replacing eligibility traces (Algorithm 1).

mod q_lambda;
mod traces;

pub(crate) use q_lambda::ValueChanges;
pub(crate) use q_lambda::max_value;
pub use q_lambda::{QLambda, QLambdaParams, Transition};
pub use traces::{TraceEntry, TraceList};
