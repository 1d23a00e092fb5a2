//! [`merge`]: the output directories of all the shards into the result
//! files of one machine.

use std::path::{Path, PathBuf};

use super::error::DriverError;
use super::lock::DirLock;
use super::marker::{OutputKind, OutputMarker};
use super::out_dir::check_out;
use super::ownership::Claim;
use super::results;
use super::timing::{ItemRecord, Timing};
use crate::config::Experiment;
use crate::output::parts::{self, AssembleError, CRATE_VERSION, PartsConfig, check_complete, config_hash};
use crate::output::q_tables::{self, ShardTables};

/// What a [`merge`] did.
#[derive(Debug, Clone)]
pub struct MergeReport {
    /// The experiment, rebuilt from the configuration the shards stored.
    pub experiment: Experiment,
    /// The number of shard directories merged.
    pub inputs: usize,
    /// What `timing.json` holds.
    pub timing: Timing,
    /// Whether the shards had saved Q tables and policies, now joined in
    /// `out/q/` and `out/policy/`.
    pub tables_merged: bool,
}

/// Combines the output directories of all the shards of one experiment
/// (`rec-lambda run --shard I/N` for every I) into the result files and
/// `timing.json` in `out`: exactly the result files one machine writes.
///
/// Refuses, naming the directory, shards of different experiments or of
/// another version of rec-lambda, a shard still being written by a run, a
/// directory given twice, an `out` that is one of the inputs or that
/// [`Claim::check`] refuses (with `force`, rec-lambda's own results of
/// another configuration in `out` are replaced); refuses,
/// naming the shard, a missing shard. `out` is only created (and
/// locked) once the shards are known to be complete.
pub fn merge(inputs: &[PathBuf], out: &Path, force: bool) -> Result<MergeReport, DriverError> {
    check_out(out)?;
    check_merge_dirs(inputs, out)?;
    let mut first: Option<(&PathBuf, PartsConfig)> = None;
    let mut all = Vec::new();
    let mut shard_tables = Vec::new();
    for dir in inputs {
        let (config, mut found) = {
            let _reading = DirLock::shared(dir)?;
            parts::read_dir(dir)?
        };
        if !config.same_version() {
            return Err(DriverError::OtherVersion {
                dir: dir.clone(),
                found: config.version_name(),
                expected: CRATE_VERSION.into(),
            });
        }
        if let Some((first_dir, first_config)) = &first {
            if (config.config_hash, config.shards) != (first_config.config_hash, first_config.shards) {
                return Err(DriverError::OtherExperiment {
                    dir: dir.clone(),
                    hash: config.config_hash,
                    shards: config.shards,
                    first: (*first_dir).clone(),
                    first_hash: first_config.config_hash,
                    first_shards: first_config.shards,
                });
            }
        } else {
            first = Some((dir, config));
        }
        shard_tables
            .push(ShardTables { dir: dir.clone(), items: found.iter().map(|p| p.header.item.clone()).collect() });
        all.append(&mut found);
    }
    let (first_dir, config) = first.ok_or(DriverError::NoInputs)?;
    let experiment = Experiment::from_toml(&config.experiment, &[])
        .map_err(|source| DriverError::StoredConfig { dir: first_dir.clone(), source })?;
    if config_hash(&experiment) != config.config_hash {
        return Err(DriverError::Rehashed { dir: first_dir.clone() });
    }
    let marker = OutputMarker::results(OutputKind::Merge, &experiment);
    Claim::check(out, marker.clone(), force)?;
    check_complete(&experiment, config.shards, all.iter().map(|p| &p.header.item)).map_err(AssembleError::from)?;
    let tables = q_tables::gather(&experiment, config.shards, &shard_tables)?;
    let _lock = DirLock::exclusive(out)?;
    Claim::check(out, marker, force)?.take()?;
    let tables_merged = tables.write(out)?;
    // Nothing is computed by a merge: every part was computed by a shard.
    let records: Vec<ItemRecord> = all.iter().map(|p| ItemRecord::read_back(&p.header)).collect();
    let seconds = records.iter().map(|r| r.seconds).sum();
    let timing = results::write(out, &experiment, config.shards, &all, |agent_steps| {
        Timing::new(&experiment, &records, 0, seconds, agent_steps)
    })?;
    Ok(MergeReport { experiment, inputs: inputs.len(), timing, tables_merged })
}

/// Refuses a directory given twice to [`merge`], and an output directory
/// that is one of the inputs, comparing the directories themselves (`a` and
/// `./a` are one).
fn check_merge_dirs(inputs: &[PathBuf], out: &Path) -> Result<(), DriverError> {
    // A directory that does not exist is refused later, by name.
    let real = |dir: &Path| std::fs::canonicalize(dir).ok();
    let mut seen: Vec<(PathBuf, &PathBuf)> = Vec::new();
    for dir in inputs {
        let Some(path) = real(dir) else { continue };
        if let Some((_, first)) = seen.iter().find(|(p, _)| *p == path) {
            return Err(DriverError::DuplicateInput { dir: dir.clone(), first: (*first).clone() });
        }
        seen.push((path, dir));
    }
    if let Some(out_path) = real(out)
        && seen.iter().any(|(p, _)| *p == out_path)
    {
        return Err(DriverError::OutputIsInput { out: out.into() });
    }
    Ok(())
}
