//! Files written whole or not at all: through a temporary file in the same
//! directory, renamed into place.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

/// A problem writing results.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {path}: {source}")]
pub struct OutputError {
    /// The file or directory.
    pub path: PathBuf,
    /// Why.
    #[source]
    pub source: std::io::Error,
}

/// Writes `bytes` to `path` through a temporary file in the same directory,
/// renamed into place, so that a reader never sees half a file.
///
/// # Errors
///
/// The temporary file cannot be created, written or synced, or cannot be
/// renamed to `path`; the error names `path`.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let tmp = path.with_extension(format!("{}.tmp", path.extension().and_then(|e| e.to_str()).unwrap_or_default()));
    let error = |source| OutputError { path: path.into(), source };
    let mut file = fs::File::create(&tmp).map_err(error)?;
    file.write_all(bytes).and_then(|()| file.sync_all()).map_err(error)?;
    fs::rename(&tmp, path).map_err(error)
}
