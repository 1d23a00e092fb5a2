//! The marker of a directory rec-lambda owns, [`MARKER_FILE`]: what wrote
//! it and for which configuration, and why a directory is refused
//! ([`OwnershipError`]). [`Claim`](super::Claim) applies the rule.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::config::Experiment;
use crate::output::owned::RemoveError;
use crate::output::parts::{self, CRATE_VERSION};
use crate::output::q_tables::TablesError;

/// The marker file of a directory rec-lambda owns.
pub const MARKER_FILE: &str = "rec-lambda-output.json";

/// What wrote an output directory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum OutputKind {
    /// `rec-lambda run` (or `run_experiment`) without a shard.
    Run,
    /// `rec-lambda run --shard I/N`.
    Shard,
    /// `rec-lambda merge`.
    Merge,
    /// `rec-lambda reproduce`: a directory of experiments' directories,
    /// figures and a report.
    Reproduce,
}

impl OutputKind {
    /// The command that writes it, for messages.
    pub(super) fn command(self) -> &'static str {
        match self {
            Self::Run => "rec-lambda run",
            Self::Shard => "rec-lambda run --shard",
            Self::Merge => "rec-lambda merge",
            Self::Reproduce => "rec-lambda reproduce",
        }
    }

    /// Whether it holds one experiment's results (not a reproduction's tree).
    pub(super) fn holds_one_experiment(self) -> bool {
        !matches!(self, Self::Reproduce)
    }
}

/// What [`MARKER_FILE`] holds.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct OutputMarker {
    /// What wrote the directory.
    pub kind: OutputKind,
    /// The experiment's name, for messages (`None` for [`OutputKind::Reproduce`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub experiment: Option<String>,
    /// The configuration hash of its results, as 16 hex digits (`None` for
    /// [`OutputKind::Reproduce`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub config_hash: Option<String>,
    /// The version of rec-lambda that wrote it.
    pub crate_version: String,
}

impl OutputMarker {
    /// The marker of `experiment`'s results, written by `kind`.
    pub fn results(kind: OutputKind, experiment: &Experiment) -> Self {
        Self {
            kind,
            experiment: Some(experiment.name.clone()),
            config_hash: Some(format!("{:016x}", parts::config_hash(experiment))),
            crate_version: CRATE_VERSION.into(),
        }
    }

    /// The marker of a `reproduce` directory.
    pub fn reproduce() -> Self {
        Self { kind: OutputKind::Reproduce, experiment: None, config_hash: None, crate_version: CRATE_VERSION.into() }
    }

    /// `kind` and experiment, for messages: "rec-lambda run results of `crawler`".
    pub(super) fn describe(&self) -> String {
        match &self.experiment {
            Some(name) => format!("the results of `{name}` written by {}", self.kind.command()),
            None => format!("the output of {}", self.kind.command()),
        }
    }
}

/// Why rec-lambda will not write into a directory.
#[derive(Debug, thiserror::Error)]
pub enum OwnershipError {
    /// The directory holds files and no marker.
    #[error(
        "{dir} is not empty and not marked as rec-lambda's ({MARKER_FILE} is missing): it holds {entries}; \
         rec-lambda writes only into a new or empty directory, or one it marked as its own: choose another --out"
    )]
    NotOurs {
        /// The directory.
        dir: PathBuf,
        /// (The first few of) its entries.
        entries: String,
    },
    /// The directory holds rec-lambda's results of another configuration.
    #[error(
        "{dir} holds {} (configuration {}), not this configuration ({expected}): use another --out, or \
         --force to replace them (only files rec-lambda wrote are deleted)",
        found.describe(), found.config_hash.as_deref().unwrap_or("unknown")
    )]
    OtherResults {
        /// The directory.
        dir: PathBuf,
        /// Its marker.
        found: Box<OutputMarker>,
        /// This configuration's hash.
        expected: String,
    },
    /// The directory holds another kind of output.
    #[error(
        "{dir} holds {}, and {} does not write there, even with --force: use another --out",
        found.describe(), wanted.command()
    )]
    OtherKind {
        /// The directory.
        dir: PathBuf,
        /// Its marker.
        found: Box<OutputMarker>,
        /// What would have written it.
        wanted: OutputKind,
    },
    /// `out` is not a directory.
    #[error("--out {dir} exists and is not a directory: choose a directory for --out")]
    NotADirectory {
        /// The path.
        dir: PathBuf,
    },
    /// The marker cannot be read as one.
    #[error(
        "{path} is damaged or not rec-lambda's, so rec-lambda cannot tell what the directory holds and will not \
         write there: choose another --out"
    )]
    DamagedMarker {
        /// The marker file.
        path: PathBuf,
        /// The parse error.
        #[source]
        source: serde_json::Error,
    },
    /// Replacing rec-lambda's own files (`--force`) met something it did not write.
    #[error(transparent)]
    Remove(#[from] RemoveError),
    /// Replacing the saved tables (`--force`) failed.
    #[error(transparent)]
    Tables(#[from] Box<TablesError>),
    /// The directory or its marker could not be read or written.
    #[error("cannot {action} {path}")]
    Io {
        /// "read" or "write".
        action: &'static str,
        /// The path.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
}
