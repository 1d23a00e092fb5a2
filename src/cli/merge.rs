//! `rec-lambda merge`: shard outputs in, the single-machine result files out.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;

use rec_lambda_sweep::config::Experiment;
use rec_lambda_sweep::output::parts::{PartsConfig, assemble, cell_records, config_hash, read_dir};
use rec_lambda_sweep::output::{RunInfo, write_results};

#[derive(Args)]
pub struct MergeArgs {
    /// The shards' output directories (each written by `run --shard I/N`).
    #[arg(required = true)]
    dirs: Vec<PathBuf>,
    /// Where to write summary.csv, curves.csv, states.csv and manifest.json.
    #[arg(long)]
    out: PathBuf,
}

/// Combines the shards into exactly the files one machine would have written.
pub fn merge(args: &MergeArgs) -> Result<()> {
    let mut first: Option<(&PathBuf, PartsConfig)> = None;
    let mut parts = Vec::new();
    for dir in &args.dirs {
        let (config, mut found) = read_dir(dir)?;
        if let Some((first_dir, first_config)) = &first {
            if (config.config_hash, config.shards) != (first_config.config_hash, first_config.shards) {
                bail!(
                    "{} holds a different experiment (configuration {:016x}, {} shards) than {} ({:016x}, {} shards): \
                     merge only the shards of one experiment",
                    dir.display(),
                    config.config_hash,
                    config.shards,
                    first_dir.display(),
                    first_config.config_hash,
                    first_config.shards
                );
            }
        } else {
            first = Some((dir, config));
        }
        parts.append(&mut found);
    }
    let (_, config) = first.expect("clap requires a directory");
    let experiment = Experiment::from_toml(&config.experiment, &[])
        .with_context(|| format!("the configuration stored in {}", args.dirs[0].display()))?;
    if config_hash(&experiment) != config.config_hash {
        bail!(
            "the shards were written by another version of rec-lambda: their configuration no longer hashes the same"
        );
    }
    let stats = assemble(&experiment, config.shards, &parts)?;
    // Nothing is computed by a merge: every part was computed by a shard.
    let records = cell_records(experiment.cells.len(), &parts, &vec![false; parts.len()]);
    let info = RunInfo {
        threads: 0,
        wall_time_seconds: records.iter().map(|r| r.seconds).sum(),
        agent_steps: stats.iter().map(|s| s.agent_steps).sum(),
    };
    write_results(&args.out, &experiment, &stats, &records, &info)?;
    println!(
        "{}: merged {} shards ({} cells x {} runs) -> {}",
        experiment.name,
        args.dirs.len(),
        experiment.cells.len(),
        experiment.runs,
        args.out.display()
    );
    Ok(())
}
