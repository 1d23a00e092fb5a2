//! Finished work on disk: what lets a sweep resume, and shards merge.
//!
//! The work of an experiment is a list of [`WorkItem`]s (a cell, or some
//! chunks of a cell when one huge cell is split across shards). Each item's
//! statistics are written to `parts/` the moment it finishes, atomically, so
//! a killed sweep loses only the items in flight. `parts/config.json` holds
//! the hash of the resolved configuration: a different experiment cannot
//! resume into, or merge with, these parts.

use std::fs;
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::write_atomically;
use crate::config::Experiment;
use rec_lambda::experiment::{CHUNK_RUNS, CellStats};

/// One unit of work: chunks `chunks` of cell `cell` (chunk `k` is runs
/// `k·CHUNK_RUNS ..`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct WorkItem {
    /// Index into the experiment's cells.
    pub cell: usize,
    /// The chunks of that cell.
    pub chunks: Range<usize>,
    /// The shard (1-based) that computes it.
    pub shard: usize,
}

impl WorkItem {
    /// Its runs.
    pub fn runs(&self, total_runs: u64) -> Range<u64> {
        (self.chunks.start as u64 * CHUNK_RUNS)..(self.chunks.end as u64 * CHUNK_RUNS).min(total_runs)
    }

    fn file_name(&self) -> String {
        format!("cell-{:05}-chunk-{:06}.json", self.cell, self.chunks.start)
    }
}

/// Number of chunks of a cell with `runs` runs.
pub fn chunk_count(runs: u64) -> usize {
    runs.div_ceil(CHUNK_RUNS) as usize
}

/// The work of `experiment` split over `shards` machines: whole cells dealt
/// out in turn when there are at least as many cells as shards; otherwise
/// each cell's chunks cut into `shards` contiguous blocks.
///
/// ```
/// use rec_lambda_sweep::config::Experiment;
/// use rec_lambda_sweep::output::parts::plan;
/// let text = include_str!("../../../../experiments/crawler.toml");
/// let experiment = Experiment::from_toml(&text, &[])?;
/// let items = plan(&experiment, 3);
/// assert_eq!(items.len(), 168);
/// assert_eq!((items[4].cell, items[4].shard), (4, 2));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn plan(experiment: &Experiment, shards: usize) -> Vec<WorkItem> {
    let chunks = chunk_count(experiment.runs);
    let cells = experiment.cells.len();
    if cells >= shards {
        return (0..cells).map(|cell| WorkItem { cell, chunks: 0..chunks, shard: cell % shards + 1 }).collect();
    }
    let mut items = Vec::new();
    for cell in 0..cells {
        for shard in 0..shards {
            let block = (chunks * shard / shards)..(chunks * (shard + 1) / shards);
            if !block.is_empty() {
                items.push(WorkItem { cell, chunks: block, shard: shard + 1 });
            }
        }
    }
    items
}

/// The finished statistics of one [`WorkItem`].
///
/// `stats` are folded in order after the parts of earlier chunks: a whole
/// cell stores its one merged total, a block of a split cell its chunks one
/// by one, so that merging shards repeats the single-machine sums exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Part {
    /// The configuration it belongs to.
    pub config_hash: u64,
    /// What was computed.
    pub item: WorkItem,
    /// The statistics, in chunk order.
    pub stats: Vec<CellStats>,
    /// Wall time of the item, in seconds.
    pub seconds: f64,
}

/// What `parts/config.json` records.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PartsConfig {
    /// Hash of the resolved configuration ([`config_hash`]).
    pub config_hash: u64,
    /// The experiment's settings, after overrides, as TOML: enough to rebuild it.
    pub experiment: String,
    /// How many shards the work is split into.
    pub shards: usize,
}

/// A problem with the parts directory.
#[derive(Debug, thiserror::Error)]
pub enum PartsError {
    /// The directory holds this experiment split into a different number of shards.
    #[error(
        "{dir} holds this experiment split into {found} shard(s), not {expected}; \
         use the same N in --shard I/N, another --out, or --force to discard them"
    )]
    OtherSharding {
        /// The output directory.
        dir: PathBuf,
        /// The shard count found there.
        found: usize,
        /// This invocation's shard count.
        expected: usize,
    },
    /// Reading or writing a file.
    #[error("{path}: {message}")]
    File {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// The directory holds results of another configuration.
    #[error(
        "{dir} holds results of a different configuration (hash {found:016x}, this one is {expected:016x}); \
         use another --out, or --force to discard them"
    )]
    OtherConfiguration {
        /// The output directory.
        dir: PathBuf,
        /// The hash found there.
        found: u64,
        /// This experiment's hash.
        expected: u64,
    },
}

fn file_error(path: &Path, message: impl ToString) -> PartsError {
    PartsError::File { path: path.into(), message: message.to_string() }
}

/// FNV-1a over the canonical JSON of everything that determines the results:
/// seed, runs, columns, metrics and every cell's labels and settings.
pub fn config_hash(experiment: &Experiment) -> u64 {
    #[derive(Serialize)]
    struct Canonical<'a> {
        seed: u64,
        runs: u64,
        columns: &'a [String],
        metrics: &'a rec_lambda::experiment::MetricNames,
        cells: Vec<(&'a [String], &'a rec_lambda::experiment::CellSpec)>,
    }
    let canonical = Canonical {
        seed: experiment.seed,
        runs: experiment.runs,
        columns: &experiment.columns,
        metrics: &experiment.metrics,
        cells: experiment.cells.iter().map(|c| (c.labels.as_slice(), &c.spec)).collect(),
    };
    rec_lambda::experiment::fnv1a(&serde_json::to_vec(&canonical).expect("the configuration serialises"))
}

/// The `parts/` directory of one output directory, bound to one configuration.
#[derive(Debug, Clone)]
pub struct PartStore {
    dir: PathBuf,
    config_hash: u64,
}

impl PartStore {
    /// Opens (creating) `out/parts` for `experiment` split into `shards`.
    /// Parts of another configuration are refused, or with `force` deleted.
    pub fn open(out: &Path, experiment: &Experiment, shards: usize, force: bool) -> Result<Self, PartsError> {
        let dir = out.join("parts");
        let config_hash = config_hash(experiment);
        let config_file = dir.join("config.json");
        if let Some(found) = read_config(&config_file)?
            && (found.config_hash != config_hash || found.shards != shards)
        {
            if !force && found.config_hash != config_hash {
                return Err(PartsError::OtherConfiguration {
                    dir: out.into(),
                    found: found.config_hash,
                    expected: config_hash,
                });
            }
            if !force {
                return Err(PartsError::OtherSharding { dir: out.into(), found: found.shards, expected: shards });
            }
            fs::remove_dir_all(&dir).map_err(|e| file_error(&dir, e))?;
        }
        fs::create_dir_all(&dir).map_err(|e| file_error(&dir, e))?;
        let config = PartsConfig {
            config_hash,
            experiment: toml::to_string(&experiment.settings).expect("settings came from TOML"),
            shards,
        };
        let json = serde_json::to_vec_pretty(&config).expect("the config serialises");
        write_atomically(&config_file, &json).map_err(|e| file_error(&config_file, e))?;
        Ok(Self { dir, config_hash })
    }

    /// The hash of the configuration.
    pub fn config_hash(&self) -> u64 {
        self.config_hash
    }

    /// The finished part of `item`, if an earlier invocation wrote it.
    pub fn load(&self, item: &WorkItem) -> Result<Option<Part>, PartsError> {
        let path = self.dir.join(item.file_name());
        let part = match fs::read(&path) {
            Ok(bytes) => serde_json::from_slice::<Part>(&bytes).map_err(|e| file_error(&path, e))?,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(file_error(&path, e)),
        };
        Ok((part.config_hash == self.config_hash && part.item == *item).then_some(part))
    }

    /// Writes a finished part.
    pub fn save(&self, part: &Part) -> Result<(), PartsError> {
        let path = self.dir.join(part.item.file_name());
        let json = serde_json::to_vec(part).expect("a part serialises");
        write_atomically(&path, &json).map_err(|e| file_error(&path, e))
    }
}

fn read_config(path: &Path) -> Result<Option<PartsConfig>, PartsError> {
    match fs::read(path) {
        Ok(bytes) => serde_json::from_slice(&bytes).map(Some).map_err(|e| file_error(path, e)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(file_error(path, e)),
    }
}

/// Reads the configuration and every part of a (shard's) output directory.
pub fn read_dir(out: &Path) -> Result<(PartsConfig, Vec<Part>), PartsError> {
    let dir = out.join("parts");
    let config_file = dir.join("config.json");
    let config = read_config(&config_file)?
        .ok_or_else(|| file_error(&config_file, "missing: is this an output directory of rec-lambda run?"))?;
    let mut parts = Vec::new();
    let mut names: Vec<PathBuf> = fs::read_dir(&dir)
        .map_err(|e| file_error(&dir, e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("cell-")))
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    names.sort();
    for path in names {
        let bytes = fs::read(&path).map_err(|e| file_error(&path, e))?;
        let part: Part = serde_json::from_slice(&bytes).map_err(|e| file_error(&path, e))?;
        if part.config_hash != config.config_hash {
            return Err(file_error(&path, "belongs to another configuration than its directory"));
        }
        parts.push(part);
    }
    Ok((config, parts))
}

/// Every cell's statistics from the parts of a complete plan: for each cell,
/// its parts' statistics folded in chunk order. Errors name what is missing.
pub fn assemble(experiment: &Experiment, shards: usize, parts: &[Part]) -> Result<Vec<CellStats>, AssembleError> {
    let missing: Vec<WorkItem> =
        plan(experiment, shards).into_iter().filter(|item| !parts.iter().any(|p| p.item == *item)).collect();
    if !missing.is_empty() {
        return Err(MissingParts { items: missing, shards }.into());
    }
    let mut cells = Vec::with_capacity(experiment.cells.len());
    for cell in 0..experiment.cells.len() {
        let mut mine: Vec<&Part> = parts.iter().filter(|p| p.item.cell == cell).collect();
        mine.sort_by_key(|p| p.item.chunks.start);
        mine.dedup_by_key(|p| p.item.chunks.start);
        let runs = 0..experiment.runs;
        let stats = rec_lambda::experiment::fold(mine.iter().flat_map(|p| p.stats.iter().cloned()), runs)
            .map_err(AssembleError::Numerical)?
            .expect("a planned cell has at least one chunk");
        cells.push(stats);
    }
    Ok(cells)
}

/// Why parts cannot be assembled into results.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum AssembleError {
    /// Some work has no finished part.
    #[error(transparent)]
    Missing(#[from] MissingParts),
    /// The merged statistics overflow.
    #[error(transparent)]
    Numerical(rec_lambda::experiment::NumericalError),
}

/// Work items with no finished part.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}", describe_missing(.items, *.shards))]
pub struct MissingParts {
    /// The missing items.
    pub items: Vec<WorkItem>,
    /// The number of shards of the plan.
    pub shards: usize,
}

fn describe_missing(items: &[WorkItem], shards: usize) -> String {
    let mut by_shard: Vec<usize> = items.iter().map(|i| i.shard).collect();
    by_shard.sort_unstable();
    by_shard.dedup();
    let cells: Vec<String> = items.iter().take(10).map(|i| i.cell.to_string()).collect();
    let more = if items.len() > 10 { format!(" and {} more", items.len() - 10) } else { String::new() };
    let shard_list: Vec<String> = by_shard.iter().map(|s| format!("{s}/{shards}")).collect();
    format!(
        "results of shard {} are missing (cells {}{more}): run it, or pass its output directory",
        shard_list.join(", "),
        cells.join(", ")
    )
}

/// Each cell's record for the manifest: whether any of its parts was
/// computed now (`fresh[i]` belongs to `parts[i]`) and their total wall time.
pub fn cell_records(cells: usize, parts: &[Part], fresh: &[bool]) -> Vec<super::CellRecord> {
    (0..cells)
        .map(|cell| {
            let mine = || parts.iter().zip(fresh).filter(move |(p, _)| p.item.cell == cell);
            super::CellRecord { computed_now: mine().any(|(_, f)| *f), seconds: mine().map(|(p, _)| p.seconds).sum() }
        })
        .collect()
}
