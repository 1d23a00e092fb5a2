//! Result files: `summary.csv`, `runs.csv`, `curves.csv`, `states.csv` and
//! `manifest.json`.
//!
//! Numbers are written with Rust's shortest round-trip formatting, so reading
//! a file back gives the same `f64` bits. Each file is written to a temporary
//! name and renamed into place, so a reader never sees half a file.

mod atomic;
pub mod owned;
pub mod parts;
pub mod q_tables;

pub use atomic::{AtomicFile, OutputError, write_atomically};

use std::fs;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::config::Experiment;
use crate::schema::{self, BIN, CI95_HIGH, CI95_LOW, END, MEAN, RUN, RUNS, STATE, sem_column};
use rec_lambda::experiment::{CellStats, Horizon, MetricNames};
use rec_lambda::stats::RunningStats;

/// `summary.csv`: one row per cell.
pub const SUMMARY_FILE: &str = "summary.csv";
/// `runs.csv`: one row per cell and run.
pub const RUNS_FILE: &str = "runs.csv";
/// `curves.csv`: one row per cell and curve bin.
pub const CURVES_FILE: &str = "curves.csv";
/// `states.csv`: one row per cell and state.
pub const STATES_FILE: &str = "states.csv";
/// `manifest.json`: the experiment as run.
pub const MANIFEST_FILE: &str = "manifest.json";
/// Every file [`ResultsWriter`] writes.
pub const RESULT_FILES: [&str; 5] = [SUMMARY_FILE, RUNS_FILE, CURVES_FILE, STATES_FILE, MANIFEST_FILE];

/// The header of `summary.csv` for an experiment with these settings columns
/// and metrics: the settings, then [`RUNS`], [`MEAN`] with its standard error
/// and 95% interval, then each further summary metric with its standard error
/// (see [`schema`]).
pub fn summary_header(columns: &[String], names: &MetricNames) -> Vec<String> {
    let mut header = columns.to_vec();
    header.extend([RUNS.into(), MEAN.into(), sem_column(MEAN), CI95_LOW.into(), CI95_HIGH.into()]);
    for name in &names.summary[1..] {
        header.extend(with_sem(name));
    }
    header
}

/// The header of `runs.csv`: the settings, then [`RUN`] and every summary
/// metric ([`MEAN`] first), one value per run (see [`schema`]).
pub fn runs_header(columns: &[String], names: &MetricNames) -> Vec<String> {
    let mut header = columns.to_vec();
    header.push(RUN.into());
    header.extend(names.summary.iter().cloned());
    header
}

/// The header of `curves.csv`: the settings, then [`BIN`], [`END`], and each
/// curve metric ([`MEAN`] first) with its standard error (see [`schema`]).
pub fn curves_header(columns: &[String], names: &MetricNames) -> Vec<String> {
    let mut header = columns.to_vec();
    header.extend([BIN.into(), END.into(), MEAN.into(), sem_column(MEAN)]);
    for name in &names.curve[1..] {
        header.extend(with_sem(name));
    }
    header
}

/// A metric's two columns: its mean and its standard error.
fn with_sem(metric: &str) -> [String; 2] {
    [metric.into(), sem_column(metric)]
}

/// Writes the result files of an experiment into a directory (created if
/// needed): `summary.csv`, `runs.csv`, `curves.csv`, `states.csv` and
/// `manifest.json`, one cell at a time, so that only one cell's statistics
/// need be in memory: the CSV files are streamed to temporary files and all
/// renamed into place by [`finish`](Self::finish) (a writer dropped
/// unfinished changes no result file).
///
/// Every byte depends on the experiment and the statistics only, so a
/// resumed run or a merge of shards writes the same files as one
/// uninterrupted run; how an invocation went (threads, times) is the sweep
/// driver's `timing.json`.
pub struct ResultsWriter<'a> {
    dir: PathBuf,
    experiment: &'a Experiment,
    summary: csv::Writer<AtomicFile>,
    runs: csv::Writer<AtomicFile>,
    curves: csv::Writer<AtomicFile>,
    states: csv::Writer<AtomicFile>,
    /// Cells written so far.
    cells: usize,
    agent_steps: u64,
}

impl<'a> ResultsWriter<'a> {
    /// Creates `dir` if needed and the temporary files, with their headers.
    ///
    /// # Errors
    /// `dir` or a file cannot be created or written; the error names it.
    pub fn create(dir: &Path, experiment: &'a Experiment) -> Result<Self, OutputError> {
        let names = &experiment.metrics;
        fs::create_dir_all(dir).map_err(|source| OutputError { path: dir.into(), source })?;
        let open = |name: &str| AtomicFile::create(&dir.join(name)).map(csv::Writer::from_writer);
        let mut writer = Self {
            dir: dir.into(),
            experiment,
            summary: open(SUMMARY_FILE)?,
            runs: open(RUNS_FILE)?,
            curves: open(CURVES_FILE)?,
            states: open(STATES_FILE)?,
            cells: 0,
            agent_steps: 0,
        };
        let mut states_header = experiment.columns.clone();
        states_header.push(STATE.into());
        for name in &names.state {
            states_header.extend(with_sem(name));
        }
        write_row(&mut writer.summary, summary_header(&experiment.columns, names))?;
        write_row(&mut writer.runs, runs_header(&experiment.columns, names))?;
        write_row(&mut writer.curves, curves_header(&experiment.columns, names))?;
        write_row(&mut writer.states, states_header)?;
        Ok(writer)
    }

    /// Writes the rows of the next cell (in the experiment's order).
    ///
    /// # Errors
    /// A file cannot be written; the error names it.
    ///
    /// # Panics
    /// If every cell was written already.
    pub fn cell(&mut self, stats: &CellStats) -> Result<(), OutputError> {
        let cell = &self.experiment.cells[self.cells];
        let names = &self.experiment.metrics;
        self.cells += 1;
        self.agent_steps += stats.agent_steps;
        let main = &stats.summary[0];
        let (low, high) = schema::ci95(main);
        let mut row = cell.labels.clone();
        row.extend([stats.runs().to_string(), num(main.mean()), num(main.sem()), num(low), num(high)]);
        row.extend(stats.summary[1..].iter().flat_map(mean_sem));
        write_row(&mut self.summary, row)?;
        for run in 0..stats.runs() as usize {
            let mut row = cell.labels.clone();
            row.push(run.to_string());
            row.extend(stats.run_values(run).iter().map(|&v| num(v)));
            write_row(&mut self.runs, row)?;
        }
        let length = match cell.spec.horizon {
            Horizon::Steps { steps } => steps,
            Horizon::Episodes { episodes, .. } => episodes,
        };
        for (bin, metrics) in stats.curve.iter().enumerate() {
            let end = ((bin as u64 + 1) * cell.spec.curve_bin).min(length);
            let mut row = cell.labels.clone();
            row.extend([bin.to_string(), end.to_string()]);
            row.extend(padded(metrics, names.curve.len()));
            write_row(&mut self.curves, row)?;
        }
        // Per-state values at the end of the runs, for the states a cell
        // learned any of; a metric a cell does not have is left empty.
        for (state, metrics) in stats.states.iter().enumerate() {
            if metrics.iter().all(|m| m.count() == 0) {
                continue;
            }
            let mut row = cell.labels.clone();
            row.push(state.to_string());
            row.extend(padded(metrics, names.state.len()));
            write_row(&mut self.states, row)?;
        }
        Ok(())
    }

    /// Writes `manifest.json` and renames every file into place; returns the
    /// agent steps of all the cells' runs, as the manifest records them.
    ///
    /// # Errors
    /// A file cannot be written or renamed; the error names it.
    ///
    /// # Panics
    /// If not every cell was written.
    pub fn finish(self) -> Result<u64, OutputError> {
        assert_eq!(self.cells, self.experiment.cells.len(), "every cell's statistics are written");
        for csv in [self.summary, self.runs, self.curves, self.states] {
            commit(csv)?;
        }
        let manifest = manifest_json(self.experiment, &self.experiment.metrics, self.agent_steps);
        write_atomically(&self.dir.join(MANIFEST_FILE), &manifest)?;
        Ok(self.agent_steps)
    }
}

/// The experiment as run: its settings, every cell's resolved settings and
/// key, the configuration hash, seed, runs, crate version and the agent
/// steps of all the runs. Nothing about the invocation that wrote it.
fn manifest_json(experiment: &Experiment, names: &MetricNames, agent_steps: u64) -> Vec<u8> {
    #[derive(Serialize)]
    struct Cell<'a> {
        labels: &'a [String],
        key: u64,
        spec: &'a rec_lambda::experiment::CellSpec,
    }
    #[derive(Serialize)]
    struct Manifest<'a> {
        name: &'a str,
        crate_version: &'static str,
        config_hash: String,
        seed: u64,
        runs: u64,
        agent_steps: u64,
        columns: &'a [String],
        metrics: &'a MetricNames,
        settings: &'a toml::Table,
        cells: Vec<Cell<'a>>,
    }
    let manifest = Manifest {
        name: &experiment.name,
        crate_version: env!("CARGO_PKG_VERSION"),
        config_hash: format!("{:016x}", parts::config_hash(experiment)),
        seed: experiment.seed,
        runs: experiment.runs,
        agent_steps,
        columns: &experiment.columns,
        metrics: names,
        settings: &experiment.settings,
        cells: experiment.cells.iter().map(|c| Cell { labels: &c.labels, key: c.spec.key(), spec: &c.spec }).collect(),
    };
    let mut json = serde_json::to_vec_pretty(&manifest).expect("the manifest always serialises");
    json.push(b'\n');
    json
}

/// Mean and standard error of each of a cell's `metrics`, then empty fields
/// up to `width` metrics: a metric without values, or one the cell does not
/// measure (a fixed-λ cell beside a REC-λ cell has no `mu_lambda`), is left
/// empty.
fn padded(metrics: &[RunningStats], width: usize) -> Vec<String> {
    let mut fields: Vec<String> = metrics
        .iter()
        .flat_map(|m| if m.count() == 0 { [String::new(), String::new()] } else { mean_sem(m) })
        .collect();
    fields.resize(2 * width, String::new());
    fields
}

fn mean_sem(stats: &RunningStats) -> [String; 2] {
    [num(stats.mean()), num(stats.sem())]
}

/// Shortest representation that reads back as the same `f64`.
fn num(x: f64) -> String {
    x.to_string()
}

/// Flushes `csv` and renames its file into place.
fn commit(mut csv: csv::Writer<AtomicFile>) -> Result<(), OutputError> {
    csv.flush().map_err(|e| csv.get_ref().error(e))?;
    match csv.into_inner() {
        Ok(file) => file.commit(),
        Err(e) => {
            let source = std::io::Error::new(e.error().kind(), e.error().to_string());
            Err(e.into_inner().get_ref().error(source))
        }
    }
}

fn write_row(csv: &mut csv::Writer<AtomicFile>, row: Vec<String>) -> Result<(), OutputError> {
    csv.write_record(row).map_err(|e| {
        let source = match e.into_kind() {
            csv::ErrorKind::Io(source) => source,
            other => std::io::Error::other(format!("{other:?}")),
        };
        csv.get_ref().error(source)
    })
}
