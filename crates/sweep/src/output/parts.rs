//! Finished work on disk: what lets a sweep resume, and shards merge.
//!
//! The work of an experiment is a list of [`WorkItem`]s (a cell, or some
//! chunks of a cell when one huge cell is split across shards). Each item's
//! statistics are written to `parts/` the moment it finishes, atomically, so
//! a killed sweep loses only the items in flight. `parts/config.json` holds
//! the hash of the resolved configuration and the version of rec-lambda: a
//! different experiment, or another version, cannot resume into, or merge
//! with, these parts.

use std::fs;
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::atomic::{AtomicFile, OutputError, write_atomically};
use super::owned::{NotWritten, RemoveError, remove_written};
use crate::config::Experiment;
use rec_lambda::experiment::{CHUNK_RUNS, CellStats, chunk_runs};

/// The directory of parts inside an output directory.
pub const PARTS_DIR: &str = "parts";

/// One unit of work: chunks `chunks` of cell `cell` (chunk `k` is runs
/// `k·CHUNK_RUNS ..`).
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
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
        chunk_runs(self.chunks.clone(), total_runs)
    }

    /// Whether it is its cell's every chunk (of `total_runs` runs), not a
    /// block of a cell split over shards.
    pub fn is_whole_cell(&self, total_runs: u64) -> bool {
        self.chunks == (0..chunk_count(total_runs))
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

/// The finished statistics of one [`WorkItem`]: what one file of `parts/`
/// (a *part*) holds, `cell-NNNNN-chunk-NNNNNN.json`.
///
/// `stats` are folded in order after the parts of earlier chunks: a whole
/// cell stores its one merged total, a block of a split cell its chunks one
/// by one, so that merging shards repeats the single-machine sums exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FinishedItem {
    /// The configuration it belongs to.
    pub config_hash: u64,
    /// What was computed.
    pub item: WorkItem,
    /// The statistics, in chunk order.
    pub stats: Vec<CellStats>,
    /// Wall time of the item, in seconds.
    pub seconds: f64,
}

/// A part's [`FinishedItem`] without its statistics: what it says about
/// itself, read without holding its statistics in memory.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct PartHeader {
    /// The configuration it belongs to.
    pub config_hash: u64,
    /// What was computed.
    pub item: WorkItem,
    /// Compute time of the item, in seconds.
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
    /// Which of them (1-based) the directory holds, for a shard's directory
    /// (`None` without shards, and in directories written before it was
    /// recorded).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<usize>,
    /// The version of rec-lambda that wrote the parts (`None` in directories
    /// written before it was recorded).
    #[serde(default)]
    pub crate_version: Option<String>,
}

/// A problem with the parts directory.
///
/// Errors that come from the file system or from parsing keep that cause as
/// their [`source`](std::error::Error::source); their message says which file.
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
    /// The directory holds another shard of this experiment.
    #[error(
        "{dir} holds shard {found}/{shards} of this experiment, not {expected}/{shards}; \
         give each shard its own --out, or use --force to discard it"
    )]
    OtherShard {
        /// The output directory.
        dir: PathBuf,
        /// The shard found there.
        found: usize,
        /// This invocation's shard.
        expected: usize,
        /// The shard count.
        shards: usize,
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
    /// The directory holds parts written by another version of rec-lambda,
    /// whose numbers need not be the same.
    #[error(
        "{dir} holds results of rec-lambda {found}, this is {expected}; \
         use another --out, or --force to discard them and recompute"
    )]
    OtherVersion {
        /// The output directory.
        dir: PathBuf,
        /// The version that wrote it (`unknown` for a version that did not record it).
        found: String,
        /// This version.
        expected: String,
    },
    /// A file could not be read.
    #[error("cannot read {path}")]
    Read {
        /// The file or directory.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A file or directory could not be written, created or removed.
    #[error("cannot write {path}")]
    Write {
        /// The file or directory.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A file is not what rec-lambda writes there.
    #[error("{path} is damaged or was not written by this version of rec-lambda; delete it (its work is recomputed)")]
    Damaged {
        /// The file.
        path: PathBuf,
        /// The parse error.
        #[source]
        source: serde_json::Error,
    },
    /// A directory has no `parts/config.json`.
    #[error("{dir} is not an output directory of rec-lambda run: it has no parts/config.json")]
    NotAnOutput {
        /// The directory.
        dir: PathBuf,
    },
    /// A part whose configuration is not its directory's.
    #[error("{path} belongs to another configuration than its directory; delete it, or run the shard again")]
    ForeignPart {
        /// The part's file.
        path: PathBuf,
    },
    /// `--force` would delete files in `parts/` that rec-lambda did not write.
    #[error(transparent)]
    NotWritten(#[from] NotWritten),
}

impl From<RemoveError> for PartsError {
    fn from(e: RemoveError) -> Self {
        match e {
            RemoveError::NotWritten(e) => Self::NotWritten(e),
            RemoveError::Io(e) => Self::Write { path: e.path, source: e.source },
        }
    }
}

fn read_error(path: &Path) -> impl FnOnce(std::io::Error) -> PartsError + '_ {
    move |source| PartsError::Read { path: path.into(), source }
}

fn write_error(path: &Path) -> impl FnOnce(std::io::Error) -> PartsError + '_ {
    move |source| PartsError::Write { path: path.into(), source }
}

impl From<OutputError> for PartsError {
    fn from(e: OutputError) -> Self {
        Self::Write { path: e.path, source: e.source }
    }
}

/// This crate's version, as `parts/config.json` records it.
pub const CRATE_VERSION: &str = env!("CARGO_PKG_VERSION");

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
    /// Parts of another configuration, another shard count or another
    /// version of rec-lambda are refused, or with `force` deleted.
    ///
    /// Two processes must not open the same directory at once: the sweep
    /// driver holds [`crate::driver::DirLock`] on `out` while it works.
    pub fn open(out: &Path, experiment: &Experiment, shards: usize, force: bool) -> Result<Self, PartsError> {
        Self::open_shard(out, experiment, shards, None, force)
    }

    /// [`open`](Self::open) for shard `shard` (1-based) of `shards`, which
    /// `parts/config.json` records: the parts of another shard of the same
    /// experiment are refused too ([`PartsError::OtherShard`]), or with
    /// `force` deleted.
    pub fn open_shard(
        out: &Path,
        experiment: &Experiment,
        shards: usize,
        shard: Option<usize>,
        force: bool,
    ) -> Result<Self, PartsError> {
        let dir = out.join(PARTS_DIR);
        let config_hash = config_hash(experiment);
        let config_file = dir.join("config.json");
        if let Some(found) = read_config(&config_file)? {
            let conflict = if found.config_hash != config_hash {
                Some(PartsError::OtherConfiguration {
                    dir: out.into(),
                    found: found.config_hash,
                    expected: config_hash,
                })
            } else if !found.same_version() {
                Some(PartsError::OtherVersion {
                    dir: out.into(),
                    found: found.version_name(),
                    expected: CRATE_VERSION.into(),
                })
            } else if found.shards != shards {
                Some(PartsError::OtherSharding { dir: out.into(), found: found.shards, expected: shards })
            } else if let (Some(found), Some(expected)) = (found.shard, shard)
                && found != expected
            {
                Some(PartsError::OtherShard { dir: out.into(), found, expected, shards })
            } else {
                None
            };
            match conflict {
                Some(conflict) if !force => return Err(conflict),
                Some(_) => remove_written(&dir, "json")?,
                None => {}
            }
        }
        fs::create_dir_all(&dir).map_err(write_error(&dir))?;
        let config = PartsConfig {
            config_hash,
            experiment: toml::to_string(&experiment.settings).expect("settings came from TOML"),
            shards,
            shard,
            crate_version: Some(CRATE_VERSION.into()),
        };
        let json = serde_json::to_vec_pretty(&config).expect("the config serialises");
        write_atomically(&config_file, &json)?;
        Ok(Self { dir, config_hash })
    }

    /// The hash of the configuration.
    pub fn config_hash(&self) -> u64 {
        self.config_hash
    }

    /// Whether `item` is done, and how long it took: the header of its part
    /// saved in this directory, if there is one of this configuration, read
    /// without holding its statistics in memory ([`PartSource::load`] reads
    /// those).
    ///
    /// # Errors
    /// The file exists but cannot be read or parsed; the error names it.
    pub fn load_header(&self, item: &WorkItem) -> Result<Option<PartHeader>, PartsError> {
        let header: Option<PartHeader> = read_part(&self.dir.join(item.file_name()))?;
        Ok(header.filter(|p| p.config_hash == self.config_hash && p.item == *item))
    }

    /// Where `item`'s part is saved in this directory (whether it is there or not).
    pub fn source(&self, header: PartHeader) -> PartSource {
        let path = self.dir.join(header.item.file_name());
        PartSource { header, path }
    }

    /// Saves `part` atomically, streamed to its file.
    ///
    /// # Errors
    /// The file cannot be written; the error names it.
    pub fn save(&self, part: &FinishedItem) -> Result<(), PartsError> {
        let mut file = AtomicFile::create(&self.dir.join(part.item.file_name()))?;
        serde_json::to_writer(&mut file, part).map_err(|e| file.error(e.into()))?;
        Ok(file.commit()?)
    }
}

impl PartsConfig {
    /// Written by this version of rec-lambda.
    pub fn same_version(&self) -> bool {
        self.crate_version.as_deref() == Some(CRATE_VERSION)
    }

    /// The version that wrote it, for messages.
    pub fn version_name(&self) -> String {
        self.crate_version.clone().unwrap_or_else(|| "(a version that did not record it)".into())
    }
}

fn parse<T: serde::de::DeserializeOwned>(path: &Path, bytes: &[u8]) -> Result<T, PartsError> {
    serde_json::from_slice(bytes).map_err(|source| PartsError::Damaged { path: path.into(), source })
}

/// The part (or its header) in file `path`, streamed; `None` if there is no such file.
fn read_part<T: serde::de::DeserializeOwned>(path: &Path) -> Result<Option<T>, PartsError> {
    let file = match fs::File::open(path) {
        Ok(file) => file,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(read_error(path)(e)),
    };
    let mut reader = std::io::BufReader::new(file);
    match serde_json::from_reader(&mut reader) {
        Ok(part) => Ok(Some(part)),
        Err(e) if e.is_io() => Err(read_error(path)(e.into())),
        Err(source) => Err(PartsError::Damaged { path: path.into(), source }),
    }
}

fn read_config(path: &Path) -> Result<Option<PartsConfig>, PartsError> {
    match fs::read(path) {
        Ok(bytes) => parse(path, &bytes).map(Some),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(read_error(path)(e)),
    }
}

/// A finished part on disk: its header, and its file.
#[derive(Debug, Clone, PartialEq)]
pub struct PartSource {
    /// What the part says about itself.
    pub header: PartHeader,
    /// Its file, in some output directory's `parts/`.
    pub path: PathBuf,
}

impl PartSource {
    /// The part, statistics and all, streamed from its file.
    ///
    /// # Errors
    /// The file is gone, unreadable, damaged, or no longer the part its
    /// header said (rewritten since); the error names it.
    pub fn load(&self) -> Result<FinishedItem, PartsError> {
        match read_part::<FinishedItem>(&self.path)? {
            Some(part) if part.config_hash == self.header.config_hash && part.item == self.header.item => Ok(part),
            Some(_) => Err(PartsError::ForeignPart { path: self.path.clone() }),
            None => Err(read_error(&self.path)(std::io::ErrorKind::NotFound.into())),
        }
    }
}

/// Reads the configuration and the header of every part of a (shard's)
/// output directory; the statistics stay on disk.
///
/// # Errors
/// There is no `parts/config.json`, a file cannot be read or parsed, or a
/// part belongs to another configuration; the error names it.
pub fn read_dir(out: &Path) -> Result<(PartsConfig, Vec<PartSource>), PartsError> {
    let dir = out.join(PARTS_DIR);
    let config_file = dir.join("config.json");
    let config = read_config(&config_file)?.ok_or_else(|| PartsError::NotAnOutput { dir: out.into() })?;
    let mut parts = Vec::new();
    let mut names: Vec<PathBuf> = fs::read_dir(&dir)
        .map_err(read_error(&dir))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("cell-")))
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    names.sort();
    for path in names {
        let header: PartHeader =
            read_part(&path)?.ok_or_else(|| read_error(&path)(std::io::ErrorKind::NotFound.into()))?;
        if header.config_hash != config.config_hash {
            return Err(PartsError::ForeignPart { path });
        }
        parts.push(PartSource { header, path });
    }
    Ok((config, parts))
}

/// Checks that `done` (the finished items) cover the plan of `experiment`
/// over `shards`.
///
/// # Errors
/// [`MissingParts`], naming the shards and cells without a part.
pub fn check_complete<'a>(
    experiment: &Experiment,
    shards: usize,
    done: impl Iterator<Item = &'a WorkItem>,
) -> Result<(), MissingParts> {
    let done: std::collections::HashSet<&WorkItem> = done.collect();
    let missing: Vec<WorkItem> = plan(experiment, shards).into_iter().filter(|item| !done.contains(item)).collect();
    if missing.is_empty() { Ok(()) } else { Err(MissingParts { items: missing, shards }) }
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error as _;

    fn experiment() -> Experiment {
        let text = r#"
            name = "t"
            environment.kind = "crawler"
            agent = { alpha = 1.0, gamma = 0.95, lambda = 0.5 }
            exploration = { policy = "egreedy", control = "rec-local" }
            run = { runs = 2, steps = 10 }
        "#;
        Experiment::from_toml(text, &[]).unwrap()
    }

    #[test]
    fn file_errors_name_the_file_and_keep_their_cause() {
        let out = tempfile::tempdir().unwrap();
        let experiment = experiment();
        let store = PartStore::open(out.path(), &experiment, 1, false).unwrap();
        let item = &plan(&experiment, 1)[0];
        let path = out.path().join("parts").join(item.file_name());

        fs::write(&path, "not json").unwrap();
        let damaged = store.load_header(item).unwrap_err();
        assert!(matches!(damaged, PartsError::Damaged { .. }), "{damaged:?}");
        assert!(damaged.to_string().contains(&path.display().to_string()), "{damaged}");
        assert!(damaged.source().unwrap().is::<serde_json::Error>());

        fs::remove_file(&path).unwrap();
        fs::create_dir(&path).unwrap(); // a directory where the part should be
        let unreadable = store.load_header(item).unwrap_err();
        assert!(matches!(unreadable, PartsError::Read { .. }), "{unreadable:?}");
        assert!(unreadable.source().unwrap().is::<std::io::Error>());
    }

    #[test]
    fn another_shard_of_the_experiment_is_refused_unless_forced() {
        let out = tempfile::tempdir().unwrap();
        let experiment = experiment();
        PartStore::open_shard(out.path(), &experiment, 2, Some(1), false).unwrap();
        PartStore::open_shard(out.path(), &experiment, 2, Some(1), false).unwrap(); // its own: resumes
        let refused = PartStore::open_shard(out.path(), &experiment, 2, Some(2), false).unwrap_err();
        assert!(matches!(refused, PartsError::OtherShard { found: 1, expected: 2, shards: 2, .. }), "{refused:?}");
        PartStore::open_shard(out.path(), &experiment, 2, Some(2), true).unwrap();
        assert_eq!(read_config(&out.path().join("parts/config.json")).unwrap().unwrap().shard, Some(2));
    }

    #[test]
    fn parts_of_another_version_are_refused_unless_forced() {
        let out = tempfile::tempdir().unwrap();
        let experiment = experiment();
        PartStore::open(out.path(), &experiment, 1, false).unwrap();
        let config = out.path().join("parts/config.json");
        let text = fs::read_to_string(&config).unwrap().replace(CRATE_VERSION, "0.0.0-old");
        fs::write(&config, text).unwrap();
        let refused = PartStore::open(out.path(), &experiment, 1, false).unwrap_err();
        assert!(matches!(&refused, PartsError::OtherVersion { found, .. } if found == "0.0.0-old"), "{refused:?}");
        PartStore::open(out.path(), &experiment, 1, true).unwrap();
        assert!(read_config(&config).unwrap().unwrap().same_version());
    }
}
