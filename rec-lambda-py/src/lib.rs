//! `rec_lambda._core`: the compiled half of the `rec_lambda` Python package.
//!
//! | file | job |
//! |---|---|
//! | `agent.rs` | `Agent`, the Python class: settings, `act`/`learn`, `train`, what it learned |
//! | `learner.rs` | the learner behind it: any policy × controls, built by the core's `with_learner` into a loop compiled for them, behind one object-safe trait |
//! | `runs.rs` | `train` on a `Task`: the core's run loops, for a number of episodes or steps |
//! | `gym.rs` | `train` on a Gymnasium environment: the episode loop in Rust, the environment in Python |
//! | `task.rs` | `Task`, the Python class: a built-in task, stepped from Python |
//! | `environment.rs` | the task behind it, built by the core's `with_env`, behind one object-safe trait; `train` runs a learner on it in loops compiled for both |
//! | `sweep.rs` | `run_experiment`, `keys`: the CLI's sweep driver and configuration reference |
//! | `convert.rs` | Python values into settings, errors into exceptions with the CLI's messages |
//!
//! Learners and tasks are chosen by the core's dispatch points, so a policy,
//! control or task added to the core needs no change here. Settings go
//! through the sweep layer's experiment reader, so a bad value raises the
//! CLI's message. No Rust panic is meant to cross into Python: every input a
//! core function would assert on is checked here first.

mod agent;
mod convert;
mod environment;
mod gym;
mod learner;
mod runs;
mod sweep;
mod task;

use pyo3::prelude::*;

/// The compiled core of `rec_lambda`: `Agent`, `Task`, `run_experiment`.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<agent::Agent>()?;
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
