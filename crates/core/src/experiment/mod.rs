//! Experiments: cells of resolved settings, each run many times in parallel.
//!
//! Every concept a cell is made of is declared once, next to its builder:
//! the tasks (`environments`), the policies (`policies`), the controls
//! (`controls`), the learnable parameters λ and α (`meta`), the agent
//! (`spec`) and the run's length (`horizon`). A [`CellSpec`] holds one
//! resolved choice of each; [`run_cell`] runs it (`chunks`): the runs in
//! fixed chunks, in parallel, merged in order, each chunk on concrete types
//! (`job`, through [`with_learner`] and [`EnvironmentSpec::with_env`]), its
//! metrics recorded (`record`) and checked finite (`numerical`). The
//! [`Registry`] adds a program's own tasks to the built-in ones.
//!
//! The files form layers, each using only those below it: `record`;
//! `numerical`, `horizon`, `policies`; `controls`; `meta`; `dispatch`;
//! `job`; `environments`; `registry`, `spec`; `chunks`, `memory`. This file only
//! re-exports.

mod chunks;
mod controls;
mod dispatch;
mod environments;
mod horizon;
mod job;
mod memory;
mod meta;
mod numerical;
mod policies;
mod record;
mod registry;
mod spec;

pub use chunks::{CHUNK_RUNS, StatsFold, chunk_runs, fold, run_cell, run_chunk};
pub use controls::{
    ControlDecl, ControlKind, ControlSpec, DEFAULT_ADVANTAGE_CLIP, DEFAULT_SEGMENT_STEPS, EXPLORATION_CONTROL,
    EXPLORATION_VALUE, REC_ADVANTAGE, REC_ADVANTAGE_CLIP, REC_RHO, REC_SEGMENT_STEPS, REC_SETTINGS,
    REC_SHARED_SETTINGS, SegmentParams,
};
pub use dispatch::{LearnerSpec, LearnerVisitor, with_learner};
pub use environments::{
    BINS, CustomEntry, CustomEnvironment, CustomSpec, ENVIRONMENT_KIND, EnvironmentDecl, EnvironmentKind,
    EnvironmentSpec, EnvironmentVisitor, MAX_REWARD_SCALE, MAX_STATE_ACTION_PAIRS, REWARD_NOISE_SD, TWO_GOAL_SETTINGS,
};
pub use horizon::{
    CURVE_BIN, HORIZON_SETTINGS, Horizon, MAX_CURVE_POINTS, MAX_EPISODE_STEPS, MAX_RUN_STEPS, RUN_EPISODES, RUN_STEPS,
};
pub use job::RunObserver;
pub use memory::CellMemory;
pub use meta::{META_SECTION, MetaDecl, MetaParam, MetaSlot, MetaSpec};
pub use numerical::{NumericalError, check_learner};
pub use policies::{BOLTZMANN_TEMPERATURE, EXPLORATION_POLICY, PolicyDecl, PolicyKind, PolicySpec};
pub use record::{
    CellStats, ContinuingRecorder, EpisodicMetric, EpisodicRecorder, MetricNames, SlotMean, StateMetric, bin_count,
};
pub use registry::{EnvironmentChoice, Registry, RegistryError};
pub use spec::{
    AGENT_ALPHA, AGENT_GAMMA, AGENT_LAMBDA, CellSpec, Q_INIT, TRACE_THRESHOLD, ZERO_OTHER_TRACES, cell_settings, fnv1a,
    metric_names,
};
