//! Beyond the paper: `rec-lambda reproduce meta`, REC learning λ and α
//! (docs/MODEL.md §7) measured against the best fixed values in hindsight.
//!
//! [`MetaPlan`] says what runs: per [`MetaTask`], its
//! [`MetaExperiment`]s (the task's shipped experiment file with keys
//! removed and `--set` changes, into `<dir>/<task>/<experiment>/`) and the
//! reward-scale check after them; the command line runs them and records
//! them as a [`MetaSetup`]. [`write_report`] reads their summaries back,
//! tests each goal with a test stated before the numbers
//! ([`grid_comparison`], [`joint_goal`], [`scale_goal`]), draws the figures
//! and writes `<dir>/report.md`.
//!
//! The files: `plan.rs` (tasks, experiments, grids, the setup record),
//! `goals.rs` (the goal tests on the summaries), `figures.rs`,
//! `markdown.rs` (the report's prose), `error.rs`.

mod error;
mod figures;
mod goals;
mod markdown;
mod plan;

pub use error::MetaError;
pub use goals::{
    G2_THRESHOLD, GoalVerdict, GridComparison, GridValue, JointComparison, JointReference, ScaleCheck, grid_comparison,
    joint_goal, joint_reference, normalised_score, scale_goal,
};
pub use markdown::write_report;
pub use plan::{
    META_DIR, MetaExperiment, MetaExperimentSetup, MetaPlan, MetaSetup, MetaTask, RANDOM_VALUE, SCALE_CELL, TaskSetup,
    scale_dir,
};
