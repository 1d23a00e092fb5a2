//! The sweep driver: run an experiment into an output directory, resumably
//! and optionally as one shard of several, and merge shards.
//!
//! This is what `rec-lambda run` and `rec-lambda merge` do, as a library, for
//! any front end. [`run`](fn@run) computes the work of an
//! [`Experiment`](crate::config::Experiment) on a thread pool of its own,
//! saving each finished cell to `OUT/parts/` at once (see
//! [`crate::output::parts`]), so that running it again resumes where it
//! stopped; a run without a shard then writes the result files
//! (`summary.csv`, `curves.csv`, `states.csv`, `manifest.json`) and
//! [`timing.json`](Timing). [`merge`](fn@merge) combines the directories of
//! all the shards into the files one machine writes.
//!
//! | file | job |
//! |---|---|
//! | `options.rs` | [`RunOptions`] and [`Shard`]: where and how a run works |
//! | `progress.rs` | [`Progress`]: what a run tells its front end |
//! | `run.rs` | [`run`](fn@run) and its [`RunReport`] |
//! | `schedule.rs` | a run's chunks on its threads, folded in order, in bounded memory |
//! | `results.rs` | the result files from the parts on disk, a cell at a time |
//! | `merge.rs` | [`merge`](fn@merge) and its [`MergeReport`] |
//! | `error.rs` | [`DriverError`], for both |
//! | `lock.rs` | [`DirLock`], the output directory's lock |
//! | `memory.rs` | [`estimate`] and [`Budget`]: a run's memory, predicted and bounded |
//! | `out_dir.rs` | [`check_out`]: directories never written into |
//! | `marker.rs` | [`OutputMarker`], the [`MARKER_FILE`] of the directories rec-lambda owns, and [`OwnershipError`] |
//! | `ownership.rs` | [`Claim`]: which directories rec-lambda writes into |
//! | `timing.rs` | [`Timing`], `timing.json` |
//!
//! Both hold an exclusive [`DirLock`] on their output directory while they
//! work: a second process on the same directory fails at once with
//! [`DriverError::Busy`] and changes nothing.
//!
//! ```
//! use rec_lambda_sweep::config::Experiment;
//! use rec_lambda_sweep::driver::{self, NoProgress, RunOptions};
//!
//! let experiment = Experiment::from_toml(
//!     r#"
//!     name = "tiny"
//!     environment.kind = "crawler"
//!     agent = { alpha = 1.0, gamma = 0.95, lambda = [0.0, 0.9] }
//!     exploration = { policy = "egreedy", control = "rec-local" }
//!     run = { runs = 4, steps = 200 }
//!     "#,
//!     &[],
//! )?;
//! let out = tempfile::tempdir()?;
//! let options = RunOptions::new(out.path()).threads(2);
//! let report = driver::run(&experiment, &options, &NoProgress)?;
//! assert_eq!((report.items, report.resumed), (2, 0));
//! assert!(out.path().join("summary.csv").exists());
//!
//! // Again: everything is read back from out/parts, nothing is computed.
//! let again = driver::run(&experiment, &options, &NoProgress)?;
//! assert_eq!((again.resumed, again.timing.agent_steps), (2, 0));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod error;
mod lock;
mod marker;
mod memory;
mod merge;
mod options;
mod out_dir;
mod ownership;
mod progress;
mod results;
mod run;
mod schedule;
mod timing;

pub use error::DriverError;
pub use lock::DirLock;
pub use marker::{MARKER_FILE, OutputKind, OutputMarker, OwnershipError};
pub use memory::{BASE_BYTES, Budget, Bytes, MemoryEstimate, estimate, parse_size};
pub use merge::{MergeReport, merge};
pub use options::{InvalidShard, MAX_SHARDS, RunOptions, Shard};
pub use out_dir::{check_out, resolve};
pub use ownership::Claim;
pub use progress::{NoProgress, Progress};
pub use run::{RunReport, run};
pub use timing::{CellTiming, TIMING_FILE, Timing};
