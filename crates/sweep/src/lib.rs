//! # rec-lambda-sweep
//!
//! The sweep layer over the [`rec_lambda`] core: experiment files (TOML) into
//! cells, and the result files they produce.
//!
//! | module | job |
//! |---|---|
//! | [`config`] | experiment files and their sweep axes, into cells |
//! | [`driver`] | running an experiment into an output directory (locked, resumable, sharded) and merging shards: what `rec-lambda run` and `merge` do |
//! | [`output`] | `summary.csv`, `curves.csv`, `states.csv`, `manifest.json`; the per-cell parts that let sweeps resume and shards merge |
#![forbid(unsafe_code)]

pub mod config;
pub mod driver;
pub mod output;
pub mod schema;
