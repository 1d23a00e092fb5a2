//! The learner: tabular Q(λ) with replacing eligibility traces (Algorithm 1).

mod q_lambda;
mod traces;

pub(crate) use q_lambda::ValueChanges;
pub use q_lambda::{QLambda, QLambdaParams, Transition};
pub(crate) use q_lambda::{max_value, max_value_fast};
pub use traces::{TraceEntry, TraceList};
