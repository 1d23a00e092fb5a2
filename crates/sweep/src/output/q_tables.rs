//! Learned Q tables and greedy policies, saved when asked (`rec-lambda run
//! --save-q`, [`RunOptions::save_q`](crate::driver::RunOptions::save_q)).
//!
//! One file per cell and kind, every run of the cell in it:
//!
//! - `OUT/q/cell-NNNNN.csv`: `run,state,action,q`, one row per run, state and
//!   action, in that order: the agent's `Q(s,a)` at the end of the run;
//! - `OUT/policy/cell-NNNNN.csv`: `run,state,action`, one row per run and
//!   state: the greedy action of that `Q(s,·)`, the lowest-numbered of tied
//!   maxima (see [`greedy_action`]).
//!
//! `NNNNN` is the cell's index in `manifest.json`'s `cells` (from 0, five
//! digits); numbers are in Rust's shortest round-trip form, as in the other
//! result files. Each file is written atomically when its cell finishes,
//! before the cell's part, so a part saved with `--save-q` always has its
//! tables. `q/config.json` and `policy/config.json` ([`TablesConfig`]) name
//! the configuration the files belong to; a run that finds another
//! configuration's there (after `--force`) deletes them, but only those: a
//! directory rec-lambda cannot show it wrote is refused, never deleted.
//!
//! A shard whose experiment has fewer cells than shards computes blocks of
//! a cell's runs: it writes `cell-NNNNN-chunk-CCCCCC.csv` (the block's rows,
//! `CCCCCC` its first chunk), which [`gather`] joins into the cell's file.

use std::fs;
use std::io::{BufRead, BufReader, Write};
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};

use super::atomic::{OutputError, write_atomically};
use super::owned::{NotWritten, Removal, RemoveError, remove_written};
use super::parts::{CRATE_VERSION, WorkItem, plan};
use crate::config::Experiment;
use rec_lambda::agent::QLambda;

/// The directory of the Q tables in an output directory.
pub const Q_DIR: &str = "q";
/// The directory of the greedy policies in an output directory.
pub const POLICY_DIR: &str = "policy";
/// The file in [`Q_DIR`] and [`POLICY_DIR`] naming their configuration.
pub const TABLES_CONFIG: &str = "config.json";
/// The header of a Q-table file.
pub const Q_HEADER: &str = "run,state,action,q";
/// The header of a policy file.
pub const POLICY_HEADER: &str = "run,state,action";

/// What `q/config.json` and `policy/config.json` record: whose files these are.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TablesConfig {
    /// The configuration hash ([`config_hash`](super::parts::config_hash)),
    /// as `manifest.json` writes it: 16 hexadecimal digits.
    pub config_hash: String,
    /// The shard count of the plan whose blocks the files are (1 for whole
    /// cells, as one machine and a merge write them).
    pub shards: usize,
    /// The version of rec-lambda that wrote them.
    pub crate_version: String,
}

impl TablesConfig {
    /// The record for `experiment` split into `shards`, by this version.
    pub fn new(experiment: &Experiment, shards: usize) -> Self {
        Self {
            config_hash: format!("{:016x}", super::parts::config_hash(experiment)),
            shards,
            crate_version: CRATE_VERSION.into(),
        }
    }

    /// Reads `dir/config.json`; `None` if there is none.
    ///
    /// # Errors
    /// It cannot be read, or is not a [`TablesConfig`].
    pub fn read(dir: &Path) -> Result<Option<Self>, TablesError> {
        let path = dir.join(TABLES_CONFIG);
        match fs::read(&path) {
            Ok(bytes) => {
                serde_json::from_slice(&bytes).map(Some).map_err(|source| TablesError::Damaged { path, source })
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(source) => Err(TablesError::Read { path, source }),
        }
    }

    fn bytes(&self) -> Vec<u8> {
        let mut json = serde_json::to_vec_pretty(self).expect("the record serialises");
        json.push(b'\n');
        json
    }
}

/// A problem with saved Q tables or policies.
#[derive(Debug, thiserror::Error)]
pub enum TablesError {
    /// A file could not be read.
    #[error("cannot read {path}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A file or directory could not be written or removed.
    #[error("cannot write {path}")]
    Write {
        /// The file or directory.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A `config.json` that is not what rec-lambda writes there.
    #[error(
        "{path} is damaged or was not written by rec-lambda, so rec-lambda does not delete its directory: move \
         the directory away (then run again, with --save-q for tables), or choose another --out"
    )]
    Damaged {
        /// The file.
        path: PathBuf,
        /// The parse error.
        #[source]
        source: serde_json::Error,
    },
    /// Some shards saved their tables and this one did not.
    #[error(
        "{dir} was run without --save-q, the other shards with it: run that shard again with --save-q (its finished \
         cells are read back, only their tables computed), or delete the q/ and policy/ directories of the others to \
         merge without tables"
    )]
    NotSaved {
        /// The shard's directory.
        dir: PathBuf,
    },
    /// A shard's tables belong to another configuration or sharding than its parts.
    #[error(
        "{dir} belongs to another configuration or sharding than the results it is merged with: run that shard again with --save-q"
    )]
    Foreign {
        /// The `q/` directory.
        dir: PathBuf,
    },
    /// A shard saved tables but not those of one of its cells.
    #[error(
        "{path} is missing: cell {cell} of that shard was computed by a run without --save-q; run the shard again \
         with --save-q"
    )]
    Missing {
        /// The file that should be there.
        path: PathBuf,
        /// The cell.
        cell: usize,
    },
    /// A `q/` or `policy/` directory to be replaced holds what rec-lambda did
    /// not write there: it is left alone.
    #[error(transparent)]
    NotWritten(#[from] NotWritten),
}

impl From<RemoveError> for TablesError {
    fn from(e: RemoveError) -> Self {
        match e {
            RemoveError::NotWritten(e) => Self::NotWritten(e),
            RemoveError::Io(e) => e.into(),
        }
    }
}

impl From<OutputError> for TablesError {
    fn from(e: OutputError) -> Self {
        Self::Write { path: e.path, source: e.source }
    }
}

/// The greedy action of `values`: the first (lowest-numbered) of the maxima.
///
/// The agent itself breaks ties uniformly at random when it acts, and its
/// trace rule counts every tied action as greedy; a saved policy needs one
/// action per state, so it takes the lowest, which the Q file lets a reader
/// check. A state the run never updated has all values equal (`agent.q_init`)
/// and gets action 0.
///
/// ```
/// use rec_lambda_sweep::output::q_tables::greedy_action;
/// assert_eq!(greedy_action(&[0.0, 2.0, 1.0, 2.0]), 1);
/// assert_eq!(greedy_action(&[-1.0, -1.0]), 0);
/// ```
pub fn greedy_action(values: &[f64]) -> usize {
    let mut best = 0;
    for (a, &q) in values.iter().enumerate() {
        if q > values[best] {
            best = a;
        }
    }
    best
}

/// The file name of `item`'s tables: `cell-NNNNN.csv` for a whole cell of a
/// `runs`-run experiment, `cell-NNNNN-chunk-CCCCCC.csv` for a block of one.
pub fn file_name(item: &WorkItem, runs: u64) -> String {
    if item.is_whole_cell(runs) {
        cell_file_name(item.cell)
    } else {
        format!("cell-{:05}-chunk-{:06}.csv", item.cell, item.chunks.start)
    }
}

/// The file name of cell `cell`'s tables, in [`Q_DIR`] and [`POLICY_DIR`].
pub fn cell_file_name(cell: usize) -> String {
    format!("cell-{cell:05}.csv")
}

/// The Q tables of a range of runs, filled in as the runs finish (from any
/// thread): what a [`RunObserver`](rec_lambda::experiment::RunObserver) of
/// the sweep driver collects.
#[derive(Debug)]
pub struct RunTables {
    runs: Range<u64>,
    /// `(num_states, num_actions)`, from the first agent observed.
    shape: Mutex<Option<(usize, usize)>>,
    tables: Mutex<Vec<Option<Vec<f64>>>>,
}

impl RunTables {
    /// Empty, for runs `runs`.
    pub fn new(runs: Range<u64>) -> Self {
        let slots = (runs.end - runs.start) as usize;
        Self { runs, shape: Mutex::new(None), tables: Mutex::new(vec![None; slots]) }
    }

    /// Keeps a copy of `agent`'s table as run `run`'s.
    ///
    /// # Panics
    /// If `run` is outside the range.
    pub fn observe(&self, run: u64, agent: &QLambda) {
        assert!(self.runs.contains(&run), "run {run} outside {:?}", self.runs);
        self.shape.lock().expect("not poisoned").get_or_insert((agent.num_states(), agent.num_actions()));
        self.tables.lock().expect("not poisoned")[(run - self.runs.start) as usize] = Some(agent.table().to_vec());
    }

    /// The Q file's bytes: its header, then `run,state,action,q` rows.
    ///
    /// # Panics
    /// If a run of the range was not observed.
    pub fn q_csv(&self) -> Vec<u8> {
        self.write(Q_HEADER, |out, run, state, values| {
            for (action, q) in values.iter().enumerate() {
                writeln!(out, "{run},{state},{action},{q}").expect("writing to memory cannot fail");
            }
        })
    }

    /// The policy file's bytes: its header, then `run,state,action` rows.
    ///
    /// # Panics
    /// If a run of the range was not observed.
    pub fn policy_csv(&self) -> Vec<u8> {
        self.write(POLICY_HEADER, |out, run, state, values| {
            writeln!(out, "{run},{state},{}", greedy_action(values)).expect("writing to memory cannot fail");
        })
    }

    fn write(&self, header: &str, mut row: impl FnMut(&mut Vec<u8>, u64, usize, &[f64])) -> Vec<u8> {
        let tables = self.tables.lock().expect("not poisoned");
        let actions = self.shape.lock().expect("not poisoned").map_or(1, |(_, a)| a);
        let mut out = Vec::new();
        writeln!(out, "{header}").expect("writing to memory cannot fail");
        for (run, table) in self.runs.clone().zip(tables.iter()) {
            let table = table.as_ref().unwrap_or_else(|| panic!("run {run} finished without its table"));
            for (state, values) in table.chunks(actions).enumerate() {
                row(&mut out, run, state, values);
            }
        }
        out
    }
}

/// The `q/` and `policy/` directories of one output directory, bound to one
/// configuration and sharding.
#[derive(Debug, Clone)]
pub struct TableStore {
    out: PathBuf,
    runs: u64,
}

impl TableStore {
    /// Opens (creating) `out/q` and `out/policy` for `experiment` split into
    /// `shards`, first deleting them if they hold another configuration's,
    /// sharding's or version's files ([`clear_stale`]).
    ///
    /// # Errors
    /// A directory or `config.json` cannot be read, removed or written.
    pub fn open(out: &Path, experiment: &Experiment, shards: usize) -> Result<Self, TablesError> {
        let config = TablesConfig::new(experiment, shards);
        clear_stale(out, &config)?;
        for dir in [Q_DIR, POLICY_DIR] {
            let dir = out.join(dir);
            fs::create_dir_all(&dir).map_err(|source| TablesError::Write { path: dir.clone(), source })?;
            write_atomically(&dir.join(TABLES_CONFIG), &config.bytes())?;
        }
        Ok(Self { out: out.into(), runs: experiment.runs })
    }

    /// Whether both of `item`'s files are there.
    pub fn has(&self, item: &WorkItem) -> bool {
        let name = file_name(item, self.runs);
        [Q_DIR, POLICY_DIR].iter().all(|dir| self.out.join(dir).join(&name).is_file())
    }

    /// Writes `item`'s Q table and policy file, each atomically.
    ///
    /// # Errors
    /// A file cannot be written; the error names it.
    pub fn save(&self, item: &WorkItem, tables: &RunTables) -> Result<(), TablesError> {
        let name = file_name(item, self.runs);
        write_atomically(&self.out.join(Q_DIR).join(&name), &tables.q_csv())?;
        Ok(write_atomically(&self.out.join(POLICY_DIR).join(&name), &tables.policy_csv())?)
    }
}

/// Deletes `out/q` and `out/policy` if they hold files of another
/// configuration, sharding or version than `config`: what is left there
/// then always belongs to the parts beside it. Only what rec-lambda wrote
/// is deleted ([`remove_own_tables`]); an empty directory is removed.
///
/// # Errors
/// A directory cannot be read or removed, or is not (only) rec-lambda's.
pub fn clear_stale(out: &Path, config: &TablesConfig) -> Result<(), TablesError> {
    for dir in [Q_DIR, POLICY_DIR] {
        let dir = out.join(dir);
        if dir.exists() && TablesConfig::read(&dir).ok().flatten().as_ref() != Some(config) {
            remove_own_tables(&dir)?;
        }
    }
    Ok(())
}

/// Removes a `q/` or `policy/` directory if rec-lambda can show it wrote it:
/// its [`TABLES_CONFIG`] is a [`TablesConfig`] and every other entry is a
/// table file ([`is_written_name`](super::owned::is_written_name)). An empty directory goes too (a run
/// killed before writing its config leaves one); anything else is refused
/// and left as it is.
///
/// # Errors
/// [`TablesError::NotWritten`] (no config beside other files, or files
/// rec-lambda does not write), [`TablesError::Damaged`], or the directory
/// cannot be read or removed.
pub fn remove_own_tables(dir: &Path) -> Result<(), TablesError> {
    Ok(check_own_tables(dir)?.apply()?)
}

/// What [`remove_own_tables`] would remove from `dir`, checked, nothing
/// removed yet.
///
/// # Errors
/// As [`remove_own_tables`].
pub fn check_own_tables(dir: &Path) -> Result<Removal, TablesError> {
    if TablesConfig::read(dir)?.is_none() {
        let empty =
            fs::read_dir(dir).map_err(|source| TablesError::Read { path: dir.into(), source })?.next().is_none();
        if !empty {
            let why = format!("it has no {TABLES_CONFIG}");
            return Err(NotWritten { dir: dir.into(), why }.into());
        }
    }
    Ok(Removal::check(dir, "csv")?)
}

/// One shard's output directory and the work items its parts hold.
#[derive(Debug, Clone)]
pub struct ShardTables {
    /// The directory.
    pub dir: PathBuf,
    /// Its finished work items.
    pub items: Vec<WorkItem>,
}

/// The shards' tables, checked and ready to be joined ([`gather`]).
#[derive(Debug, Clone)]
pub struct Gathered {
    /// Each planned item and the shard directory holding its files; empty
    /// when no shard saved tables.
    sources: Vec<(WorkItem, PathBuf)>,
    cells: usize,
    runs: u64,
    /// What the joined directories record: whole cells, as one machine writes.
    single: TablesConfig,
}

/// Checks the shards' tables before a merge writes anything: refuses a mix
/// of shards with and without tables, tables of another configuration or
/// sharding, and a shard whose tables lack one of its items, naming it.
/// `shards` is the plan's shard count; every planned item must be in some
/// shard's `items` (the merge checks that first). [`Gathered::write`] then
/// joins them.
///
/// # Errors
/// See [`TablesError`].
pub fn gather(experiment: &Experiment, shards: usize, inputs: &[ShardTables]) -> Result<Gathered, TablesError> {
    let own = TablesConfig::new(experiment, shards);
    let mut saved = Vec::new();
    for input in inputs {
        let q = input.dir.join(Q_DIR);
        match TablesConfig::read(&q)? {
            None => saved.push(false),
            Some(found) if found == own => saved.push(true),
            Some(_) => return Err(TablesError::Foreign { dir: q }),
        }
    }
    let mut gathered = Gathered {
        sources: Vec::new(),
        cells: experiment.cells.len(),
        runs: experiment.runs,
        single: TablesConfig::new(experiment, 1),
    };
    if !saved.iter().any(|&s| s) {
        return Ok(gathered);
    }
    if let Some(i) = saved.iter().position(|&s| !s) {
        return Err(TablesError::NotSaved { dir: inputs[i].dir.clone() });
    }
    for item in plan(experiment, shards) {
        let Some(input) = inputs.iter().find(|input| input.items.contains(&item)) else { continue };
        let name = file_name(&item, experiment.runs);
        for dir in [Q_DIR, POLICY_DIR] {
            let path = input.dir.join(dir).join(&name);
            if !path.is_file() {
                return Err(TablesError::Missing { path, cell: item.cell });
            }
        }
        gathered.sources.push((item, input.dir.clone()));
    }
    Ok(gathered)
}

impl Gathered {
    /// Whether the shards saved tables.
    pub fn any(&self) -> bool {
        !self.sources.is_empty()
    }

    /// Joins the tables into `out/q` and `out/policy`: for every cell the
    /// one file a single machine writes, byte for byte. Without tables it
    /// only deletes stale files of another configuration from `out`.
    /// Returns [`Gathered::any`].
    ///
    /// # Errors
    /// A file cannot be read or written; the error names it.
    pub fn write(&self, out: &Path) -> Result<bool, TablesError> {
        if !self.any() {
            clear_stale(out, &self.single)?;
            return Ok(false);
        }
        // Each directory is built beside its place and swapped in whole:
        // `out` may be one of the shards, and whatever `out` held goes.
        for dir in [Q_DIR, POLICY_DIR] {
            let (target, staging) = (out.join(dir), out.join(format!("{dir}.merging")));
            if staging.exists() {
                remove_written(&staging, "csv")?;
            }
            fs::create_dir_all(&staging).map_err(write_error(&staging))?;
            for cell in 0..self.cells {
                let mut blocks: Vec<&(WorkItem, PathBuf)> =
                    self.sources.iter().filter(|(item, _)| item.cell == cell).collect();
                blocks.sort_by_key(|(item, _)| item.chunks.start);
                let files: Vec<PathBuf> =
                    blocks.iter().map(|(item, from)| from.join(dir).join(file_name(item, self.runs))).collect();
                join_files(&files, &staging.join(cell_file_name(cell)))?;
            }
            write_atomically(&staging.join(TABLES_CONFIG), &self.single.bytes())?;
            if target.exists() {
                remove_own_tables(&target)?;
            }
            fs::rename(&staging, &target).map_err(write_error(&target))?;
        }
        Ok(true)
    }
}

fn write_error(path: &Path) -> impl FnOnce(std::io::Error) -> TablesError + '_ {
    move |source| TablesError::Write { path: path.into(), source }
}

/// Writes `files` one after the other into `path`, keeping the header line
/// of the first only.
fn join_files(files: &[PathBuf], path: &Path) -> Result<(), TablesError> {
    let write_error = |source| TablesError::Write { path: path.into(), source };
    let mut writer = std::io::BufWriter::new(fs::File::create(path).map_err(write_error)?);
    for (i, file) in files.iter().enumerate() {
        let read_error = |source| TablesError::Read { path: file.clone(), source };
        let mut reader = BufReader::new(fs::File::open(file).map_err(read_error)?);
        if i > 0 {
            let mut header = String::new();
            reader.read_line(&mut header).map_err(read_error)?;
        }
        std::io::copy(&mut reader, &mut writer).map_err(write_error)?;
    }
    let file = writer.into_inner().map_err(|e| write_error(e.into_error()))?;
    file.sync_all().map_err(write_error)
}
