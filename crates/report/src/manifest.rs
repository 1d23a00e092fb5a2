//! `manifest.json` and `timing.json` read back, typed: exactly the fields
//! the reports use.
//!
//! The sweep crate writes the manifest ([`write_results`]) from a borrowed,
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
//! [`write_results`]: rec_lambda_sweep::output::write_results
//! [`CellSpec`]: rec_lambda::experiment::CellSpec

use std::path::{Path, PathBuf};

use rec_lambda::env::TwoGoalSettings;
use rec_lambda::experiment::{ControlSpec, PolicySpec};
use rec_lambda_sweep::driver::TIMING_FILE;
use serde::Deserialize;
use serde::de::DeserializeOwned;

/// The name of the manifest in an output directory.
pub const MANIFEST_FILE: &str = "manifest.json";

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
    pub environment: TaskSettings,
    /// The policy.
    pub policy: PolicySpec,
    /// The exploration control.
    pub control: ControlSpec,
}

/// The task of a cell, as far as the reports need it: the two-goal car's
/// rewards (its optimum depends on them).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum TaskSettings {
    /// The two-goal mountain car, with its numbers.
    TwoGoalMountainCar {
        /// The task's numbers.
        settings: TwoGoalSettings,
    },
    /// Any other task.
    #[serde(other)]
    Other,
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
        match &self.cells.first()?.spec.environment {
            TaskSettings::TwoGoalMountainCar { settings } => Some(settings),
            TaskSettings::Other => None,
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
