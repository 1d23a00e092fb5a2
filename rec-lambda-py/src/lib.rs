//! `rec_lambda._core`: the compiled half of the `rec_lambda` Python package.
//!
//! - `learner`: `Agent`, a Q(λ) learner chosen by name at run time and
//!   dispatched once into a loop compiled for its policy × control;
//! - `task`: `Task`, the crawling robot and the mountain cars as Rust
//!   environments, steppable from Python or run whole inside an agent;
//! - `sweep`: `run_experiment`, the CLI's sweep driver.
//!
//! Settings go through the sweep layer's experiment reader, so a bad value
//! raises the CLI's message. No Rust panic is meant to cross into Python:
//! every input a core function would assert on is checked here first.

mod convert;
mod learner;
mod sweep;
mod task;

use pyo3::prelude::*;

/// The compiled core of `rec_lambda`: `Agent`, `Task`, `run_experiment`.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<learner::Agent>()?;
    m.add_class::<task::Task>()?;
    m.add_function(wrap_pyfunction!(sweep::run_experiment, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::keys, m)?)?;
    m.add("POLICIES", rec_lambda::experiment::PolicyKind::NAMES.to_vec())?;
    m.add("CONTROLS", rec_lambda::experiment::ControlKind::NAMES.to_vec())?;
    m.add("TASKS", task::TASK_KINDS.to_vec())?;
    m.add("EXPERIMENT_TASKS", rec_lambda::experiment::EnvironmentKind::NAMES.to_vec())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
