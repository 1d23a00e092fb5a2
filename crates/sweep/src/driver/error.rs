//! Why the driver failed, and what to do about it.

use std::path::PathBuf;

use super::marker::OwnershipError;
use super::memory::{Budget, Bytes, MemoryEstimate};
use crate::config::ConfigError;
use crate::output::OutputError;
use crate::output::parts::{AssembleError, PartsError};
use crate::output::q_tables::TablesError;
use rec_lambda::experiment::NumericalError;

/// Why [`run`](super::run()) or [`merge`](super::merge()) failed. Nothing
/// already saved is lost: finished parts stay in `parts/` for the next
/// attempt.
///
/// A variant with a cause keeps it as its [`source`](std::error::Error::source)
/// rather than repeating it in the message: print the whole chain (as
/// `anyhow`'s `{:#}` does) to show both.
#[derive(Debug, thiserror::Error)]
pub enum DriverError {
    /// Another process holds the output directory's lock.
    #[error(
        "{dir} is in use by another rec-lambda process{}: wait for it to finish, or use another output \
         directory (--out); nothing was changed",
        pid.map_or(String::new(), |p| format!(" (pid {p})"))
    )]
    Busy {
        /// The directory.
        dir: PathBuf,
        /// The holder's process id, if it could be read.
        pid: Option<u32>,
    },
    /// A directory given to [`merge`](super::merge()) is still being written by a run.
    #[error(
        "{dir} is still being written by a rec-lambda run{}: wait for it to finish before merging it",
        pid.map_or(String::new(), |p| format!(" (pid {p})"))
    )]
    InputBusy {
        /// The shard's directory.
        dir: PathBuf,
        /// The run's process id, if it could be read.
        pid: Option<u32>,
    },
    /// The lock file could not be opened or locked.
    #[error("cannot lock {path}: does its file system support file locks? Use an output directory on a local disk")]
    Lock {
        /// The lock file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The output directory is one rec-lambda never writes into.
    #[error(
        "--out {out} is {what} ({resolved}): rec-lambda does not write its results and parts/ there; choose a \
         directory of their own for --out, e.g. a new one inside it"
    )]
    ProtectedOut {
        /// The directory as given.
        out: PathBuf,
        /// It resolved.
        resolved: PathBuf,
        /// What it is: the root, home or project directory.
        what: &'static str,
    },
    /// The run is predicted to need more memory than it may use.
    #[error(
        "this run needs {estimate}; that is more than the {} it may use ({}): use fewer threads (--threads), \
         fewer states (environment.bins) or fewer runs per cell, or set the budget yourself with --max-memory \
         (max_memory= in Python)",
        Bytes(budget.bytes), budget.source
    )]
    TooMuchMemory {
        /// The prediction.
        estimate: Box<MemoryEstimate>,
        /// What the run may use.
        budget: Budget,
    },
    /// A user's task could not be built to count its states.
    #[error("cannot build the task to predict the run's memory")]
    TaskShape(#[source] rec_lambda::settings::SettingError),
    /// `threads` was 0.
    #[error("threads = 0: use at least 1 worker thread (or none given, for one per core)")]
    NoThreads,
    /// The worker threads could not be started.
    #[error("cannot start {threads} worker threads: use fewer (--threads)")]
    ThreadPool {
        /// The number asked for.
        threads: usize,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A run went non-finite (see [`NumericalError`]); no results are written.
    #[error("in the cell {cell}")]
    Numerical {
        /// The cell's swept settings, `key = value, …`.
        cell: String,
        /// What went wrong.
        #[source]
        source: NumericalError,
    },
    /// The output directory is not one rec-lambda may write into.
    #[error(transparent)]
    Ownership(#[from] OwnershipError),
    /// A problem with a `parts/` directory.
    #[error(transparent)]
    Parts(#[from] PartsError),
    /// The parts do not add up to results.
    #[error(transparent)]
    Assemble(#[from] AssembleError),
    /// A problem with saved Q tables or policies.
    #[error(transparent)]
    Tables(#[from] TablesError),
    /// A file could not be read.
    #[error("cannot read {path}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A file or directory could not be written.
    #[error("cannot write {path}")]
    Write {
        /// The file or directory.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A file is not what rec-lambda writes there.
    #[error("{path} is damaged or was not written by this version of rec-lambda")]
    Damaged {
        /// The file.
        path: PathBuf,
        /// The parse error.
        #[source]
        source: serde_json::Error,
    },
    /// [`merge`](super::merge()) was given one directory twice.
    #[error(
        "{dir} is given twice{}: give each shard's directory once",
        if first == dir { String::new() } else { format!(" (also as {})", first.display()) }
    )]
    DuplicateInput {
        /// The directory, as given the second time.
        dir: PathBuf,
        /// As given the first time.
        first: PathBuf,
    },
    /// [`merge`](super::merge())'s output directory is one of its inputs.
    #[error(
        "the output directory {out} is one of the shard directories being merged: write the merged results to \
         another one"
    )]
    OutputIsInput {
        /// The output directory.
        out: PathBuf,
    },
    /// [`merge`](super::merge()) was given no directories.
    #[error("nothing to merge: give the output directories of the shards")]
    NoInputs,
    /// Two shard directories hold different experiments.
    #[error(
        "{dir} holds a different experiment (configuration {hash:016x}, {shards} shards) than {first} \
         ({first_hash:016x}, {first_shards} shards): merge only the shards of one experiment"
    )]
    OtherExperiment {
        /// The directory that differs.
        dir: PathBuf,
        /// Its configuration hash.
        hash: u64,
        /// Its shard count.
        shards: usize,
        /// The first directory given.
        first: PathBuf,
        /// Its configuration hash.
        first_hash: u64,
        /// Its shard count.
        first_shards: usize,
    },
    /// A shard directory written by another version of rec-lambda.
    #[error(
        "{dir} was written by rec-lambda {found}, this is {expected}: merge with the version that ran the \
         shards, or run that shard again with this one"
    )]
    OtherVersion {
        /// The shard's directory.
        dir: PathBuf,
        /// The version that wrote it.
        found: String,
        /// This version.
        expected: String,
    },
    /// The configuration a shard stored no longer reads as an experiment.
    #[error("the configuration stored in {dir} is no longer a valid experiment: run the shards again")]
    StoredConfig {
        /// The shard's directory.
        dir: PathBuf,
        /// Why.
        #[source]
        source: ConfigError,
    },
    /// The configuration a shard stored no longer hashes to what it recorded.
    #[error(
        "the configuration stored in {dir} no longer hashes the same: it was written by another version of \
         rec-lambda; run the shards again with this one"
    )]
    Rehashed {
        /// The shard's directory.
        dir: PathBuf,
    },
}

impl From<OutputError> for DriverError {
    fn from(e: OutputError) -> Self {
        Self::Write { path: e.path, source: e.source }
    }
}
