//! `manifest.json` and `timing.json` read back, typed: exactly the fields
//! the reports and the command line (`plot`, `trace`) use.
//!
//! The sweep crate writes the manifest ([`ResultsWriter`]) from a borrowed,
//! write-only view of the experiment, and the cells' specs it holds
//! ([`CellSpec`]) serialise but do not read back (a user's task needs its
//! registry), so the reports read their own subset: every field here is
//! required, and a manifest without one is an error naming the file and the
//! field, not a `?` in the report.
//!
//! ```
//! use rec_lambda_report::manifest::Manifest;
//!
//! let dir = std::env::temp_dir().join("rec-lambda-manifest-doc");
//! std::fs::create_dir_all(&dir)?;
//! std::fs::write(dir.join("manifest.json"), r#"{"name": "fig2", "seed": 7, "runs": 3, "cells": []}"#)?;
//! let error = Manifest::read(&dir).unwrap_err();
//! assert!(format!("{error}").contains("manifest.json"));
//! assert!(format!("{}", std::error::Error::source(&error).unwrap()).contains("crate_version"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! [`ResultsWriter`]: rec_lambda_sweep::output::ResultsWriter
//! [`CellSpec`]: rec_lambda::experiment::CellSpec

use std::path::{Path, PathBuf};

use rec_lambda::env::TwoGoalSettings;
use rec_lambda::experiment::{ControlSpec, Horizon, PolicySpec};
use rec_lambda_sweep::driver::TIMING_FILE;
use serde::de::{DeserializeOwned, Error as _};
use serde::{Deserialize, Deserializer};

/// The name of the manifest in an output directory (declared with the
/// writer, in the sweep crate).
pub use rec_lambda_sweep::output::MANIFEST_FILE;

/// A problem reading `manifest.json` or `timing.json`.
#[derive(Debug, thiserror::Error)]
pub enum ManifestError {
    /// The file could not be read.
    #[error("cannot read {path}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The file is not JSON, or lacks a field the report reads.
    #[error("{path} is damaged or not a rec-lambda output file")]
    Damaged {
        /// The file.
        path: PathBuf,
        /// What is wrong (the missing field, for instance).
        #[source]
        source: serde_json::Error,
    },
}

/// What the reports read of an experiment's `manifest.json`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Manifest {
    /// The version of rec-lambda that wrote it.
    pub crate_version: String,
    /// The experiment's name (its file's `name`).
    pub name: String,
    /// The hash of the configuration the results belong to, as `parts/`
    /// and the saved tables record it.
    pub config_hash: String,
    /// The experiment's seed.
    pub seed: u64,
    /// Runs per cell.
    pub runs: u64,
    /// The cells, in the order of the result files.
    pub cells: Vec<ManifestCell>,
}

/// One cell of a [`Manifest`].
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ManifestCell {
    /// The cell's resolved settings.
    pub spec: CellSettings,
}

/// What the reports read of a cell's resolved settings (the serialised
/// [`CellSpec`](rec_lambda::experiment::CellSpec)).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct CellSettings {
    /// The task.
    pub environment: Task,
    /// The policy.
    pub policy: PolicySpec,
    /// The exploration control.
    pub control: ControlSpec,
    /// The length of a run.
    pub horizon: Horizon,
}

/// The task of a cell (the serialised
/// [`EnvironmentSpec`](rec_lambda::experiment::EnvironmentSpec)): its kind
/// and, for the mountain cars, their numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct Task {
    /// The task's `environment.kind`: a built-in task's name or a user's.
    pub kind: String,
    /// The task's numbers, as far as they are read.
    pub settings: TaskSettings,
}

/// The numbers of a cell's task, as far as they are read: the mountain
/// cars' grids (`trace` follows a saved policy on them) and the two-goal
/// car's rewards (its optimum depends on them).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum TaskSettings {
    /// Gymnasium's MountainCar-v0 on a grid.
    MountainCar {
        /// Grid bins of position and velocity.
        bins: [usize; 2],
    },
    /// The two-goal mountain car on a grid, with its numbers.
    TwoGoalMountainCar {
        /// Grid bins of position and velocity.
        bins: [usize; 2],
        /// The task's numbers.
        settings: TwoGoalSettings,
    },
    /// Any other task.
    #[serde(other)]
    Other,
}

impl<'de> Deserialize<'de> for Task {
    /// The task's JSON is buffered and read twice: once for its `kind`, once
    /// as [`TaskSettings`], whose tag it is. (Serde's fallback variant of a
    /// tagged enum keeps no tag, and an untagged one would also swallow a
    /// mountain car that lacks a field.)
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        struct Kind {
            kind: String,
        }
        let json = serde_json::Value::deserialize(deserializer)?;
        let Kind { kind } = Kind::deserialize(&json).map_err(D::Error::custom)?;
        let settings = TaskSettings::deserialize(&json).map_err(D::Error::custom)?;
        Ok(Self { kind, settings })
    }
}

impl Manifest {
    /// Reads `dir/manifest.json`.
    ///
    /// # Errors
    ///
    /// The file cannot be read, is not JSON, or lacks a field of [`Manifest`].
    pub fn read(dir: &Path) -> Result<Self, ManifestError> {
        read_json(&dir.join(MANIFEST_FILE))
    }

    /// The two-goal car's settings of the first cell, if it runs on that car.
    pub fn two_goal_settings(&self) -> Option<&TwoGoalSettings> {
        match &self.cells.first()?.spec.environment.settings {
            TaskSettings::TwoGoalMountainCar { settings, .. } => Some(settings),
            TaskSettings::MountainCar { .. } | TaskSettings::Other => None,
        }
    }
}

/// How an experiment's run went, as the reports state it.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
pub struct RunTiming {
    /// Worker threads (0 for a merge).
    pub threads: usize,
    /// Wall time of the runs, in seconds.
    pub wall_time_seconds: f64,
    /// Agent steps per second of wall time.
    pub agent_steps_per_second: f64,
}

impl RunTiming {
    /// Reads the timing of the run that wrote `dir`: from its `timing.json`
    /// or, in a directory written before `timing.json` existed, from its
    /// `manifest.json`, which then held these fields.
    ///
    /// # Errors
    ///
    /// The file cannot be read, is not JSON, or lacks a field of [`RunTiming`].
    pub fn read(dir: &Path) -> Result<Self, ManifestError> {
        let timing = dir.join(TIMING_FILE);
        read_json(&if timing.exists() { timing } else { dir.join(MANIFEST_FILE) })
    }
}

/// Reads the JSON file `path` as a `T`.
fn read_json<T: DeserializeOwned>(path: &Path) -> Result<T, ManifestError> {
    let text = std::fs::read_to_string(path).map_err(|source| ManifestError::Read { path: path.into(), source })?;
    serde_json::from_str(&text).map_err(|source| ManifestError::Damaged { path: path.into(), source })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn task(json: &str) -> Result<Task, serde_json::Error> {
        serde_json::from_str(json)
    }

    #[test]
    fn a_task_keeps_its_kind_and_reads_the_cars_grids() {
        let gridworld = task(r#"{"kind": "gridworld", "size": 5}"#).unwrap();
        assert_eq!((gridworld.kind.as_str(), gridworld.settings), ("gridworld", TaskSettings::Other));
        let car = task(r#"{"kind": "mountain-car", "bins": [20, 10]}"#).unwrap();
        assert_eq!(car.settings, TaskSettings::MountainCar { bins: [20, 10] });
    }

    #[test]
    fn a_car_without_its_grid_is_an_error_naming_the_field_not_another_task() {
        let error = task(r#"{"kind": "two-goal-mountain-car", "settings": {}}"#).unwrap_err();
        assert!(error.to_string().contains("missing field `bins`"), "{error}");
        let error = task(r#"{"bins": [20, 20]}"#).unwrap_err();
        assert!(error.to_string().contains("missing field `kind`"), "{error}");
    }
}
