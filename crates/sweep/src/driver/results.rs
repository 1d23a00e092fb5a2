//! The result files from the parts on disk, one cell at a time: what a run
//! without a shard writes at its end, and a merge of all the shards.

use std::path::Path;

use super::error::DriverError;
use super::timing::Timing;
use crate::config::Experiment;
use crate::output::ResultsWriter;
use crate::output::parts::{AssembleError, PartSource, check_complete};
use rec_lambda::experiment::StatsFold;

/// Writes the result files of `experiment` into `out` from `parts`, which
/// must cover its plan over `shards`, then the `timing.json` that `timing`
/// makes from the agent steps of the results, and returns that timing.
/// Each cell's parts are read and folded in chunk order, and its rows
/// written, before the next cell's are read: memory holds one cell's
/// statistics and one part at a time, however many cells.
///
/// # Errors
/// A part is missing, unreadable or damaged, the totals overflow, or a file
/// cannot be written.
pub(super) fn write(
    out: &Path,
    experiment: &Experiment,
    shards: usize,
    parts: &[PartSource],
    timing: impl FnOnce(u64) -> Timing,
) -> Result<Timing, DriverError> {
    check_complete(experiment, shards, parts.iter().map(|p| &p.header.item)).map_err(AssembleError::from)?;
    let mut by_cell: Vec<Vec<&PartSource>> = vec![Vec::new(); experiment.cells.len()];
    for part in parts {
        by_cell[part.header.item.cell].push(part);
    }
    let mut writer = ResultsWriter::create(out, experiment)?;
    for mut mine in by_cell {
        // Shards given twice hold the same parts: the first is folded.
        mine.sort_by_key(|p| p.header.item.chunks.start);
        mine.dedup_by_key(|p| p.header.item.chunks.start);
        let mut total = StatsFold::default();
        for source in mine {
            for chunk in source.load()?.stats {
                total.push(chunk);
            }
        }
        let stats =
            total.finish(0..experiment.runs).map_err(AssembleError::Numerical)?.expect("a planned cell has chunks");
        writer.cell(&stats)?;
    }
    let timing = timing(writer.finish()?);
    timing.write(out)?;
    Ok(timing)
}
