//! The `rec-lambda` command line: run experiment files, write result files.
#![forbid(unsafe_code)]

mod cli;

use anyhow::Result;
use clap::{Parser, Subcommand};

/// Q(λ) with replacing traces and REINFORCE exploration control: run
/// reproducible exploration experiments.
#[derive(Parser)]
#[command(version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run every cell of an experiment file and write summary.csv, curves.csv, states.csv and manifest.json.
    Run(cli::run::RunArgs),
    /// Combine the output directories of `run --shard I/N` into the single-machine result files.
    Merge(cli::merge::MergeArgs),
    /// Run the paper's experiments (fig2, fig3 or all), draw the figures and write a claim-by-claim report; check every claim again under changed open choices (sensitivity); or let REC learn λ and α against fixed grids (meta).
    Reproduce(cli::reproduce::ReproduceArgs),
    /// Redraw the figures (and report) of a results directory.
    Plot(cli::plot::PlotArgs),
    /// Print a mountain car's trajectory as CSV under a list of actions or a policy file.
    Trace(cli::trace::TraceArgs),
    /// Print a tabular task's full transition model as CSV (state,action,probability,next_state,reward,terminal).
    Model(cli::model::ModelArgs),
    /// Print every setting an experiment file may contain, as a Markdown table.
    Keys,
}

fn main() -> std::process::ExitCode {
    match Cli::parse().command {
        Command::Run(args) => report(cli::run::run(&args)),
        Command::Trace(args) => report(cli::trace::trace(&args)),
        Command::Reproduce(args) => report(cli::reproduce::reproduce(&args)),
        Command::Merge(args) => report(cli::merge::merge(&args)),
        Command::Plot(args) => report(cli::plot::plot(&args)),
        Command::Model(args) => report(cli::model::model(&args)),
        Command::Keys => {
            print!("{}", rec_lambda_sweep::config::reference_markdown());
            std::process::ExitCode::SUCCESS
        }
    }
}

fn report(result: Result<()>) -> std::process::ExitCode {
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
