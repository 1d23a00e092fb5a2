//! `rec-lambda merge`: shard outputs in, the single-machine result files out.
//!
//! The work is [`rec_lambda_sweep::driver::merge`]'s; this module reads the
//! arguments and prints the summary line.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use super::plural;
use rec_lambda_sweep::driver;

#[derive(Args)]
pub struct MergeArgs {
    /// The shards' output directories (each written by `run --shard I/N`).
    #[arg(required = true)]
    dirs: Vec<PathBuf>,
    /// Where to write summary.csv, curves.csv, states.csv, manifest.json and timing.json.
    #[arg(long)]
    out: PathBuf,
    /// Replace rec-lambda's own results of another configuration in --out (files it did not write are never deleted).
    #[arg(long)]
    force: bool,
}

/// Combines the shards into exactly the files one machine would have written.
pub fn merge(args: &MergeArgs) -> Result<()> {
    let report = driver::merge(&args.dirs, &args.out, args.force)?;
    let experiment = &report.experiment;
    println!(
        "{}: merged {} ({} x {}) -> {}",
        experiment.name,
        plural(report.inputs, "shard"),
        plural(experiment.cells.len(), "cell"),
        plural(experiment.runs, "run"),
        args.out.display()
    );
    Ok(())
}
