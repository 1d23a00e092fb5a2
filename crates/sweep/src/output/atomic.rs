//! Files written whole or not at all: through a temporary file in the same
//! directory, renamed into place.

use std::fs;
use std::io::{BufWriter, Write};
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

/// A file being written under a temporary name beside `path`, renamed to
/// `path` by [`commit`](Self::commit): a reader never sees half a file, and
/// a file dropped uncommitted leaves only its `….tmp` (which rec-lambda
/// recognises as its own). Writes are buffered, so a large file is streamed
/// rather than held in memory.
#[derive(Debug)]
pub struct AtomicFile {
    path: PathBuf,
    tmp: PathBuf,
    file: BufWriter<fs::File>,
}

impl AtomicFile {
    /// Creates the temporary file of `path`.
    ///
    /// # Errors
    /// It cannot be created; the error names `path`.
    pub fn create(path: &Path) -> Result<Self, OutputError> {
        let tmp = path.with_extension(format!("{}.tmp", path.extension().and_then(|e| e.to_str()).unwrap_or_default()));
        let file = fs::File::create(&tmp).map_err(|source| OutputError { path: path.into(), source })?;
        Ok(Self { path: path.into(), tmp, file: BufWriter::new(file) })
    }

    /// The error of a failed write to this file.
    pub fn error(&self, source: std::io::Error) -> OutputError {
        OutputError { path: self.path.clone(), source }
    }

    /// Flushes and syncs the file and renames it into place.
    ///
    /// # Errors
    /// Any of those fails; the error names the path.
    pub fn commit(self) -> Result<(), OutputError> {
        let error = |source| OutputError { path: self.path.clone(), source };
        let file = self.file.into_inner().map_err(|e| error(e.into_error()))?;
        file.sync_all().map_err(error)?;
        fs::rename(&self.tmp, &self.path).map_err(error)
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.file.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.file.flush()
    }
}

/// Writes `bytes` to `path` through an [`AtomicFile`].
///
/// # Errors
///
/// The temporary file cannot be created, written or synced, or cannot be
/// renamed to `path`; the error names `path`.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let mut file = AtomicFile::create(path)?;
    file.write_all(bytes).map_err(|e| file.error(e))?;
    file.commit()
}
