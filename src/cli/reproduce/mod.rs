//! `rec-lambda reproduce`: the paper's figures and a claim-by-claim report
//! from the shipped experiment files ([`paper`]), every claim again under
//! changed open choices ([`sensitivity`]), and REC learning λ and α against
//! fixed grids ([`meta`]). This module holds the subcommand's arguments and
//! dispatch; [`shipped`] the experiment files and the helpers that run them.

mod meta;
mod paper;
mod sensitivity;
mod shipped;

use std::path::PathBuf;

use anyhow::Result;
use clap::{Args, ValueEnum};

use rec_lambda_report::paper::Paper;
use rec_lambda_sweep::driver;

use crate::cli::run::{MAX_INTEGER, thread_count};

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Which {
    /// Figure 2: the crawling robot under REC-local.
    Fig2,
    /// Figure 3: the two-goal mountain car under REC-global.
    Fig3,
    /// Both.
    All,
    /// Every claim of both again under one-at-a-time changes of the choices the paper left open.
    Sensitivity,
    /// Beyond the paper: REC learns λ and α too, against fixed grids (docs/MODEL.md §7).
    Meta,
}

#[derive(Args)]
pub struct ReproduceArgs {
    /// Which figure.
    #[arg(value_enum)]
    which: Which,
    /// A small profile (few runs, a coarse λ grid) through the same code path: seconds, not minutes.
    #[arg(long)]
    quick: bool,
    /// Base directory: results go to <OUT>/fig2 and <OUT>/fig3 (sensitivity: <OUT>/sensitivity; meta: <OUT>/meta).
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// Worker threads [default: all cores].
    #[arg(long)]
    threads: Option<usize>,
    /// Experiment seed, 0 to 9223372036854775807 (overrides run.seed of every experiment).
    #[arg(long, value_parser = clap::value_parser!(u64).range(..=MAX_INTEGER))]
    seed: Option<u64>,
}

/// Runs the chosen reproduction's experiments, then draws and reports.
pub fn reproduce(args: &ReproduceArgs) -> Result<()> {
    let threads = thread_count(args.threads)?;
    // The base, where the figures and the report go, is claimed here as a
    // reproduction's; each experiment's run claims its own subdirectory.
    driver::Claim::check(&args.out, driver::OutputMarker::reproduce(), false)?.take()?;
    let (out, quick, seed) = (&args.out, args.quick, args.seed);
    match args.which {
        Which::Fig2 => paper::reproduce(&[Paper::Figure2], out, quick, seed, threads),
        Which::Fig3 => paper::reproduce(&[Paper::Figure3], out, quick, seed, threads),
        Which::All => paper::reproduce(&[Paper::Figure2, Paper::Figure3], out, quick, seed, threads),
        Which::Sensitivity => sensitivity::reproduce(out, quick, seed, threads),
        Which::Meta => meta::reproduce(out, quick, seed, threads),
    }
}
