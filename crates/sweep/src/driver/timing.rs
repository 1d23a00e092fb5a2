//! `timing.json`: how one invocation went, kept apart from the results.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::config::Experiment;
use crate::output::parts::PartHeader;
use crate::output::write_atomically;

use super::error::DriverError;

/// The name of the timing file in an output directory.
pub const TIMING_FILE: &str = "timing.json";

/// What `timing.json` records: the numbers that differ from one invocation
/// to the next even when the results are the same bytes (`manifest.json`
/// holds only what the results depend on).
///
/// A `run` writes it with its result files; a `merge` writes it too, with
/// `threads` 0 (it runs nothing), `computed_now` false for every cell, the
/// shards' per-cell times, and as wall time their sum. A shard writes none.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Timing {
    /// Worker threads (0 for a merge).
    pub threads: usize,
    /// Wall time of the runs, in seconds (for a merge: the sum of the cells' `seconds`).
    pub wall_time_seconds: f64,
    /// Agent steps taken by this invocation (for a merge: by all the shards).
    pub agent_steps: u64,
    /// `agent_steps / wall_time_seconds` (0 when no time passed).
    pub agent_steps_per_second: f64,
    /// One entry per cell, in the order of the cells of `manifest.json`.
    pub cells: Vec<CellTiming>,
}

/// One cell's line of [`Timing`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CellTiming {
    /// The cell's key, as in `manifest.json`.
    pub key: u64,
    /// Computed (at least in part) by this invocation, not read back from
    /// `parts/` (resumed) or merged from shards.
    pub computed_now: bool,
    /// Compute time of the cell, in thread-seconds (its chunks' times
    /// summed), whenever it happened.
    pub seconds: f64,
}

/// How one work item went, for [`Timing`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ItemRecord {
    /// Its cell.
    pub cell: usize,
    /// Compute time of its chunks, summed, in seconds.
    pub seconds: f64,
    /// Computed by this invocation, not read back.
    pub fresh: bool,
}

impl ItemRecord {
    /// The record of a part read back (resumed, or merged from a shard):
    /// its compute time as saved, not computed now.
    pub(super) fn read_back(header: &PartHeader) -> Self {
        Self { cell: header.item.cell, seconds: header.seconds, fresh: false }
    }
}

impl Timing {
    /// The timing of the finished `items`, `agent_steps` taken in
    /// `wall_time_seconds` on `threads` threads.
    pub(super) fn new(
        experiment: &Experiment,
        items: &[ItemRecord],
        threads: usize,
        wall_time_seconds: f64,
        agent_steps: u64,
    ) -> Self {
        let cells = experiment
            .cells
            .iter()
            .enumerate()
            .map(|(cell, c)| {
                let mine = || items.iter().filter(move |r| r.cell == cell);
                CellTiming {
                    key: c.spec.key(),
                    computed_now: mine().any(|r| r.fresh),
                    seconds: mine().map(|r| r.seconds).sum(),
                }
            })
            .collect();
        Self {
            threads,
            wall_time_seconds,
            agent_steps,
            agent_steps_per_second: if wall_time_seconds > 0.0 { agent_steps as f64 / wall_time_seconds } else { 0.0 },
            cells,
        }
    }

    /// Writes `dir/timing.json`.
    pub fn write(&self, dir: &Path) -> Result<(), DriverError> {
        let mut json = serde_json::to_vec_pretty(self).expect("the timing serialises");
        json.push(b'\n');
        write_atomically(&dir.join(TIMING_FILE), &json)?;
        Ok(())
    }

    /// Reads `dir/timing.json`.
    pub fn read(dir: &Path) -> Result<Self, DriverError> {
        let path = dir.join(TIMING_FILE);
        let bytes = std::fs::read(&path).map_err(|source| DriverError::Read { path: path.clone(), source })?;
        serde_json::from_slice(&bytes).map_err(|source| DriverError::Damaged { path, source })
    }
}
