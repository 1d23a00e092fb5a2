//! `run_experiment`: the CLI's sweep driver (resume, shards, result files)
//! for Python, with progress reported to a Python callback.

use std::path::PathBuf;

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use rec_lambda_sweep::config::{Override, reference_markdown};
use rec_lambda_sweep::driver::{self, MAX_SHARDS, Progress, RunOptions, Shard};

use crate::convert::{self, to_table, to_toml};

/// Progress as calls of a Python callable `callback(event, n)`: `("start",
/// runs)`, `("runs", n)` from the worker threads, `("finish", 0)`.
struct PyProgress(Option<Py<PyAny>>);

impl PyProgress {
    fn send(&self, event: &str, n: u64) {
        if let Some(callback) = &self.0 {
            Python::attach(|py| {
                if let Err(e) = callback.call1(py, (event, n)) {
                    e.write_unraisable(py, Some(callback.bind(py)));
                }
            });
        }
    }
}

impl Progress for PyProgress {
    fn start(&self, _items: usize, runs: u64) {
        self.send("start", runs);
    }

    fn runs_done(&self, runs: u64) {
        self.send("runs", runs);
    }

    fn finish(&self) {
        self.send("finish", 0);
    }
}

/// Runs an experiment as `rec-lambda run` does and writes its result files
/// to `out`. `config` is the TOML text of an experiment file or a dict of
/// the same settings; `overrides` a list of `"section.key=value"` strings
/// or `(key, value)` pairs, applied before `runs` and `seed`, as `--set`,
/// `--runs` and `--seed`; `max_memory` (bytes, or a size such as `"4G"`)
/// is `--max-memory`. Returns what the run did, as a dict.
#[pyfunction]
#[pyo3(signature = (config, out, *, origin=None, overrides=Vec::new(), runs=None, seed=None, threads=None, shard=None, force=false, max_memory=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn run_experiment<'py>(
    py: Python<'py>,
    config: &Bound<'py, PyAny>,
    out: PathBuf,
    origin: Option<String>,
    overrides: Vec<Bound<'py, PyAny>>,
    runs: Option<&Bound<'py, PyAny>>,
    seed: Option<&Bound<'py, PyAny>>,
    threads: Option<&Bound<'py, PyAny>>,
    shard: Option<&Bound<'py, PyAny>>,
    force: bool,
    max_memory: Option<&Bound<'py, PyAny>>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let table = if let Ok(text) = config.cast::<PyString>() {
        text.to_cow()?.parse::<toml::Table>().map_err(|e| {
            let message = rec_lambda_sweep::config::ConfigError::Parse(e.to_string());
            convert::config_error(origin.as_deref(), &message)
        })?
    } else if let Ok(dict) = config.cast::<PyDict>() {
        to_table("", dict)?
    } else {
        return Err(PyTypeError::new_err("an experiment is a path to a TOML file, or a dict of its settings"));
    };
    let mut parsed = Vec::new();
    for o in &overrides {
        if let Ok(text) = o.cast::<PyString>() {
            parsed.push(Override::parse(&text.to_cow()?).map_err(|e| convert::config_error(None, &e))?);
        } else {
            let (key, value): (String, Bound<'py, PyAny>) = o.extract().map_err(|_| {
                PyTypeError::new_err("set= takes a dict {\"section.key\": value} or strings \"section.key=value\"")
            })?;
            let value = to_toml(&key, &value)?;
            parsed.push(Override { key, value });
        }
    }
    for (key, value) in [("run.runs", runs), ("run.seed", seed)] {
        if let Some(value) = value {
            let value = convert::index(key.trim_start_matches("run."), value)?;
            parsed.push(Override { key: key.into(), value: toml::Value::Integer(value) });
        }
    }
    let experiment = convert::experiment(&table, &parsed, origin.as_deref())?;
    let mut options = RunOptions::new(out).force(force);
    if let Some(threads) = threads {
        let n = convert::index("threads", threads)?;
        if n < 1 {
            return Err(PyValueError::new_err(format!(
                "threads = {n}: use at least 1 worker thread (or None, for one per core)"
            )));
        }
        options = options.threads(n as usize);
    }
    if let Some(shard) = shard {
        let shard: Shard = if let Ok(text) = shard.cast::<PyString>() {
            text.to_cow()?.parse().map_err(|e| PyValueError::new_err(format!("shard {e}")))?
        } else {
            let (i, n): (usize, usize) = shard
                .extract()
                .map_err(|_| PyTypeError::new_err("shard is \"I/N\" or a pair (I, N) with 1 ≤ I ≤ N"))?;
            Shard::new(i, n).ok_or_else(|| {
                PyValueError::new_err(format!("shard ({i}, {n}): use 1 ≤ I ≤ N ≤ {MAX_SHARDS} (the most shards)"))
            })?
        };
        options = options.shard(shard);
    }
    if let Some(max_memory) = max_memory {
        options = options.max_memory(memory_size(max_memory)?);
    }
    let progress = PyProgress(progress);
    let report = py.detach(|| driver::run(&experiment, &options, &progress)).map_err(|e| convert::runtime_error(&e))?;
    let result = PyDict::new(py);
    result.set_item("name", &experiment.name)?;
    result.set_item("cells", experiment.cells.len())?;
    result.set_item("runs", experiment.runs)?;
    result.set_item("seed", experiment.seed)?;
    result.set_item("columns", experiment.columns.clone())?;
    result.set_item("items", report.items)?;
    result.set_item("resumed", report.resumed)?;
    result.set_item("results_written", report.results_written)?;
    result.set_item("threads", report.timing.threads)?;
    result.set_item("wall_time_seconds", report.timing.wall_time_seconds)?;
    result.set_item("agent_steps", report.timing.agent_steps)?;
    result.set_item("agent_steps_per_second", report.timing.agent_steps_per_second)?;
    Ok(result)
}

/// `max_memory`: bytes (an `int`) or a size such as `"4G"`, as `--max-memory`.
fn memory_size(value: &Bound<'_, PyAny>) -> PyResult<u64> {
    if let Ok(text) = value.cast::<PyString>() {
        return driver::parse_size(&text.to_cow()?).map_err(|e| PyValueError::new_err(format!("max_memory = {e}")));
    }
    let bytes = convert::index("max_memory", value)?;
    if bytes < 1 {
        return Err(PyValueError::new_err(format!(
            "max_memory = {bytes}: give at least 1 byte, or a size such as \"4G\""
        )));
    }
    Ok(bytes as u64)
}

/// The configuration reference (every key, its type, default and meaning) as Markdown.
#[pyfunction]
pub fn keys() -> String {
    reference_markdown()
}
