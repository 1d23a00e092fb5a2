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
/// `path` by [`commit`](Self::commit): a reader never sees half a file. A
/// file dropped uncommitted (a failed merge, say) removes its `….tmp`; a
/// killed process leaves it, under a name rec-lambda recognises as its
/// own. Writes are buffered, so a large file is streamed rather than held
/// in memory.
#[derive(Debug)]
pub struct AtomicFile {
    path: PathBuf,
    tmp: PathBuf,
    /// `None` once committed.
    file: Option<BufWriter<fs::File>>,
}

impl AtomicFile {
    /// Creates the temporary file of `path`.
    ///
    /// # Errors
    /// It cannot be created; the error names `path`.
    pub fn create(path: &Path) -> Result<Self, OutputError> {
        let tmp = path.with_extension(format!("{}.tmp", path.extension().and_then(|e| e.to_str()).unwrap_or_default()));
        let file = fs::File::create(&tmp).map_err(|source| OutputError { path: path.into(), source })?;
        Ok(Self { path: path.into(), tmp, file: Some(BufWriter::new(file)) })
    }

    /// The error of a failed write to this file.
    pub fn error(&self, source: std::io::Error) -> OutputError {
        OutputError { path: self.path.clone(), source }
    }

    /// Flushes and syncs the file and renames it into place.
    ///
    /// # Errors
    /// Any of those fails; the error names the path.
    pub fn commit(mut self) -> Result<(), OutputError> {
        let error = |source| OutputError { path: self.path.clone(), source };
        let buffered = self.file.take().expect("committed once: commit takes self");
        let file = buffered.into_inner().map_err(|e| error(e.into_error()))?;
        file.sync_all().map_err(error)?;
        fs::rename(&self.tmp, &self.path).map_err(error)
    }

    fn buffered(&mut self) -> &mut BufWriter<fs::File> {
        self.file.as_mut().expect("written before commit: commit takes self")
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.buffered().write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.buffered().flush()
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        // Uncommitted (an error on the way): the temporary file is ours and
        // half written. A failed commit has taken the file too, and may
        // have left it: remove it either way, if it is still there.
        if self.file.take().is_some() || self.tmp.exists() {
            let _ = fs::remove_file(&self.tmp);
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_is_in_place_once_committed_and_gone_if_dropped() {
        let dir = tempfile::tempdir().unwrap();
        let (kept, dropped) = (dir.path().join("kept.csv"), dir.path().join("dropped.csv"));
        let mut file = AtomicFile::create(&kept).unwrap();
        file.write_all(b"a,b\n").unwrap();
        assert!(!kept.exists(), "not before the commit");
        file.commit().unwrap();
        assert_eq!(fs::read(&kept).unwrap(), b"a,b\n");
        let mut file = AtomicFile::create(&dropped).unwrap();
        file.write_all(b"half").unwrap();
        drop(file);
        let names: Vec<_> = fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names, ["kept.csv"], "no dropped.csv, no dropped.csv.tmp");
    }
}
