//! Python values into TOML settings, and Rust errors into Python exceptions
//! with the CLI's messages.

use std::error::Error;

use pyo3::exceptions::{PyFileExistsError, PyMemoryError, PyOSError, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use rec_lambda_sweep::config::{ConfigError, Experiment, Override};
use toml::Value;

/// A Python value as the TOML value an experiment file would hold at `key`.
/// `bool` before `int` (Python's bool is an int); NumPy scalars through
/// `__index__` and `__float__`.
pub fn to_toml(key: &str, obj: &Bound<'_, PyAny>) -> PyResult<Value> {
    if obj.is_instance_of::<PyBool>() {
        return Ok(Value::Boolean(obj.extract()?));
    }
    if obj.is_instance_of::<PyInt>() {
        let i: i64 = obj.extract().map_err(|_| PyValueError::new_err(format!("`{key}` = {obj} is too large")))?;
        return Ok(Value::Integer(i));
    }
    if obj.is_instance_of::<PyFloat>() {
        return Ok(Value::Float(obj.extract()?));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.to_cow()?.into_owned()));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for item in obj.try_iter()? {
            items.push(to_toml(key, &item?)?);
        }
        return Ok(Value::Array(items));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        return Ok(Value::Table(to_table(key, d)?));
    }
    // NumPy scalars and arrays.
    let type_name = obj.get_type().name()?.to_string();
    if type_name.starts_with("bool") {
        return Ok(Value::Boolean(obj.is_truthy()?));
    }
    if obj.hasattr("tolist")? && type_name == "ndarray" {
        return to_toml(key, &obj.call_method0("tolist")?);
    }
    if obj.hasattr("__index__")? {
        return Ok(Value::Integer(obj.call_method0("__index__")?.extract()?));
    }
    if obj.hasattr("__float__")? && !obj.is_none() {
        return Ok(Value::Float(obj.call_method0("__float__")?.extract()?));
    }
    Err(PyTypeError::new_err(format!(
        "`{key}` must be a number, string, boolean, list or dict, found {type_name} ({})",
        obj.repr()?
    )))
}

/// A dict with string keys as a TOML table; `prefix` names it in messages.
pub fn to_table(prefix: &str, dict: &Bound<'_, PyDict>) -> PyResult<toml::Table> {
    let mut table = toml::Table::new();
    for (k, v) in dict.iter() {
        let k: String = k.extract().map_err(|_| {
            PyTypeError::new_err(format!(
                "the keys of `{prefix}` must be strings, found {}",
                k.repr().map_or_else(|_| "?".into(), |r| r.to_string())
            ))
        })?;
        let path = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
        table.insert(k, to_toml(&path, &v)?);
    }
    Ok(table)
}

/// Puts `value` at dotted `path` into `table`, making sections on the way.
pub fn insert(table: &mut toml::Table, path: &str, value: Value) {
    let mut parts: Vec<&str> = path.split('.').collect();
    let last = parts.pop().expect("a path has a last part");
    let mut node = table;
    for part in parts {
        node = node
            .entry(part)
            .or_insert_with(|| Value::Table(toml::Table::new()))
            .as_table_mut()
            .expect("sections are tables");
    }
    node.insert(last.into(), value);
}

/// The message of `e` and of its sources, `outer: inner`, as the CLI prints
/// errors (anyhow's `{:#}`).
pub fn chain(e: &dyn Error) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        text.push_str(": ");
        text.push_str(&s.to_string());
        source = s.source();
    }
    text
}

/// A configuration error as the exception Python code expects: a wrong type
/// is a `TypeError`, everything else a `ValueError`; `origin` (a file name)
/// leads the message, as on the command line.
pub fn config_error(origin: Option<&str>, e: &ConfigError) -> PyErr {
    let text = match origin {
        Some(o) => format!("{o}: {e}"),
        None => e.to_string(),
    };
    match e {
        ConfigError::WrongType { .. } => PyTypeError::new_err(text),
        _ => PyValueError::new_err(text),
    }
}

/// A value error with the message chain of `e`.
pub fn value_error(e: &dyn Error) -> PyErr {
    PyValueError::new_err(chain(e))
}

/// A runtime (or, for files, OS; for a directory rec-lambda does not own,
/// `FileExistsError`; for a run that does not fit, `MemoryError`) error
/// with the message chain of `e`.
pub fn runtime_error(e: &rec_lambda_sweep::driver::DriverError) -> PyErr {
    use rec_lambda_sweep::driver::{DriverError, OwnershipError};
    match e {
        DriverError::Read { .. } | DriverError::Write { .. } | DriverError::Lock { .. } => PyOSError::new_err(chain(e)),
        DriverError::NoThreads | DriverError::ProtectedOut { .. } => PyValueError::new_err(chain(e)),
        DriverError::TooMuchMemory { .. } => PyMemoryError::new_err(chain(e)),
        DriverError::Ownership(OwnershipError::NotOurs { .. } | OwnershipError::NotADirectory { .. }) => {
            PyFileExistsError::new_err(chain(e))
        }
        DriverError::Ownership(OwnershipError::Io { .. } | OwnershipError::Remove(_)) => PyOSError::new_err(chain(e)),
        _ => PyRuntimeError::new_err(chain(e)),
    }
}

/// Reads an experiment from `table` with `overrides`, as the CLI reads a
/// file: every setting checked through its declaration.
pub fn experiment(table: &toml::Table, overrides: &[Override], origin: Option<&str>) -> PyResult<Experiment> {
    let text =
        toml::to_string(table).map_err(|e| PyValueError::new_err(format!("cannot write the settings as TOML: {e}")))?;
    Experiment::from_toml(&text, overrides).map_err(|e| config_error(origin, &e))
}

/// An integer argument that must be a count in `0..` (a `ValueError`, not
/// an `OverflowError`, for a negative one).
pub fn index(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<i64> {
    if obj.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(format!("{name} must be an integer, found a bool ({obj})")));
    }
    obj.extract::<i64>().map_err(|_| {
        let type_name = obj.get_type().name().map_or_else(|_| "?".into(), |n| n.to_string());
        if obj.is_instance_of::<PyInt>() {
            PyValueError::new_err(format!("{name} = {obj} is out of range"))
        } else {
            PyTypeError::new_err(format!(
                "{name} must be an integer, found {type_name} ({})",
                obj.repr().map_or_else(|_| "?".into(), |r| r.to_string())
            ))
        }
    })
}

/// `index`, checked to lie in `0..n`.
pub fn index_below(name: &str, obj: &Bound<'_, PyAny>, n: usize, what: &str) -> PyResult<usize> {
    let i = index(name, obj)?;
    if i < 0 || i as u64 >= n as u64 {
        return Err(PyValueError::new_err(format!("{name} = {i} is out of range: {what} are 0 ≤ {name} < {n}")));
    }
    Ok(i as usize)
}
