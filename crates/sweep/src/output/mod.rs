//! Result files: `summary.csv`, `curves.csv`, `states.csv` and `manifest.json`.
//!
//! Numbers are written with Rust's shortest round-trip formatting, so reading
//! a file back gives the same `f64` bits. Each file is written to a temporary
//! name and renamed into place, so a reader never sees half a file.

mod atomic;
pub mod owned;
pub mod parts;
pub mod q_tables;

pub use atomic::{OutputError, write_atomically};

use std::fs;
use std::path::Path;

use serde::Serialize;

use crate::config::Experiment;
use crate::schema::{self, BIN, CI95_HIGH, CI95_LOW, END, MEAN, RUNS, STATE, sem_column};
use rec_lambda::experiment::{CellStats, Horizon, MetricNames};
use rec_lambda::stats::RunningStats;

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

/// Writes the result files of `experiment` into `dir` (created if needed):
/// `summary.csv`, `curves.csv`, `states.csv` and `manifest.json`.
/// `stats[i]` belongs to `experiment.cells[i]`.
///
/// Every byte depends on the experiment and the statistics only, so a
/// resumed run or a merge of shards writes the same files as one
/// uninterrupted run; how an invocation went (threads, times) is the sweep
/// driver's `timing.json`.
///
/// # Errors
///
/// `dir` cannot be created, or a file in it cannot be written or renamed
/// into place; the error names the path.
pub fn write_results(dir: &Path, experiment: &Experiment, stats: &[CellStats]) -> Result<(), OutputError> {
    let names = &experiment.metrics;
    fs::create_dir_all(dir).map_err(|source| OutputError { path: dir.into(), source })?;
    write_atomically(&dir.join("summary.csv"), &summary_csv(experiment, names, stats))?;
    write_atomically(&dir.join("curves.csv"), &curves_csv(experiment, names, stats))?;
    write_atomically(&dir.join("states.csv"), &states_csv(experiment, names, stats))?;
    write_atomically(&dir.join("manifest.json"), &manifest_json(experiment, names, stats))
}

fn summary_csv(experiment: &Experiment, names: &MetricNames, stats: &[CellStats]) -> Vec<u8> {
    let mut csv = csv::Writer::from_writer(Vec::new());
    write_row(&mut csv, summary_header(&experiment.columns, names));
    for (cell, stats) in experiment.cells.iter().zip(stats) {
        let main = &stats.summary[0];
        let (low, high) = schema::ci95(main);
        let mut row = cell.labels.clone();
        row.extend([stats.runs().to_string(), num(main.mean()), num(main.sem()), num(low), num(high)]);
        row.extend(stats.summary[1..].iter().flat_map(mean_sem));
        write_row(&mut csv, row);
    }
    csv.into_inner().expect("writing to memory cannot fail")
}

fn curves_csv(experiment: &Experiment, names: &MetricNames, stats: &[CellStats]) -> Vec<u8> {
    let mut csv = csv::Writer::from_writer(Vec::new());
    write_row(&mut csv, curves_header(&experiment.columns, names));
    for (cell, stats) in experiment.cells.iter().zip(stats) {
        let length = match cell.spec.horizon {
            Horizon::Steps { steps } => steps,
            Horizon::Episodes { episodes, .. } => episodes,
        };
        for (bin, metrics) in stats.curve.iter().enumerate() {
            let end = ((bin as u64 + 1) * cell.spec.curve_bin).min(length);
            let mut row = cell.labels.clone();
            row.extend([bin.to_string(), end.to_string()]);
            row.extend(padded(metrics, names.curve.len()));
            write_row(&mut csv, row);
        }
    }
    csv.into_inner().expect("writing to memory cannot fail")
}

/// Per-state values at the end of the runs, for cells that learn any; a
/// metric a cell does not have is left empty.
fn states_csv(experiment: &Experiment, names: &MetricNames, stats: &[CellStats]) -> Vec<u8> {
    let mut csv = csv::Writer::from_writer(Vec::new());
    let mut header = experiment.columns.clone();
    header.push(STATE.into());
    for name in &names.state {
        header.extend(with_sem(name));
    }
    write_row(&mut csv, header);
    for (cell, stats) in experiment.cells.iter().zip(stats) {
        for (state, metrics) in stats.states.iter().enumerate() {
            if metrics.iter().all(|m| m.count() == 0) {
                continue;
            }
            let mut row = cell.labels.clone();
            row.push(state.to_string());
            row.extend(padded(metrics, names.state.len()));
            write_row(&mut csv, row);
        }
    }
    csv.into_inner().expect("writing to memory cannot fail")
}

/// The experiment as run: its settings, every cell's resolved settings and
/// key, the configuration hash, seed, runs, crate version and the agent
/// steps of all the runs. Nothing about the invocation that wrote it.
fn manifest_json(experiment: &Experiment, names: &MetricNames, stats: &[CellStats]) -> Vec<u8> {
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
        agent_steps: stats.iter().map(|s| s.agent_steps).sum(),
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

fn write_row(csv: &mut csv::Writer<Vec<u8>>, row: Vec<String>) {
    csv.write_record(row).expect("writing to memory cannot fail");
}
