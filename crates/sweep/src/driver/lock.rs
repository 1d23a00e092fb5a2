//! The advisory lock that keeps two processes out of one output directory.

use std::fs::{self, File, OpenOptions, TryLockError};
use std::io::{Seek, Write};
use std::path::{Path, PathBuf};

use super::error::DriverError;

/// A lock on an output directory, held until dropped.
///
/// The lock is the operating system's advisory file lock (`flock` on Unix,
/// `LockFileEx` on Windows, through [`File::try_lock`]) on
/// [`DirLock::FILE_NAME`] inside the directory, so it disappears with the
/// process that holds it, however that process ends: there is no stale lock
/// to clean up. The file itself stays (deleting it would let a third process
/// lock a new file while a second still waits on the old one); it holds the
/// process id of the last holder, for messages.
///
/// ```
/// use rec_lambda_sweep::driver::DirLock;
/// let dir = tempfile::tempdir()?;
/// let held = DirLock::exclusive(dir.path())?;
/// let refused = DirLock::exclusive(dir.path()).unwrap_err();
/// assert!(refused.to_string().contains("another rec-lambda process"));
/// drop(held);
/// DirLock::exclusive(dir.path())?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug)]
pub struct DirLock {
    file: File,
    path: PathBuf,
}

impl Drop for DirLock {
    /// Unlocks before the file closes. Closing alone is not enough: a child
    /// process forked by another thread between its fork and exec holds a
    /// copy of the descriptor, and with it the lock, for a moment after this
    /// one closes (a merge right after a run in the same process, as the
    /// tests do, then saw the directory busy).
    fn drop(&mut self) {
        let _ = self.file.unlock();
    }
}

impl DirLock {
    /// The lock file's name inside the output directory.
    pub const FILE_NAME: &'static str = "rec-lambda.lock";

    /// Locks `dir` (created if needed) for this process alone, or fails at
    /// once with [`DriverError::Busy`] if another process holds it.
    pub fn exclusive(dir: &Path) -> Result<Self, DriverError> {
        fs::create_dir_all(dir).map_err(|source| DriverError::Write { path: dir.into(), source })?;
        let path = dir.join(Self::FILE_NAME);
        let lock_error = |source| DriverError::Lock { path: path.clone(), source };
        // Neither truncated nor rewritten before the lock is ours: it holds the holder's pid.
        let mut file =
            OpenOptions::new().read(true).write(true).create(true).truncate(false).open(&path).map_err(lock_error)?;
        match file.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => return Err(DriverError::Busy { dir: dir.into(), pid: holder(&path) }),
            Err(TryLockError::Error(source)) => return Err(lock_error(source)),
        }
        // The pid is only for messages: failing to record it does not matter.
        let _ = file.set_len(0).and_then(|()| file.rewind()).and_then(|()| writeln!(file, "{}", std::process::id()));
        Ok(Self { file, path })
    }

    /// Takes a shared lock on `dir` if it has a lock file: fails with
    /// [`DriverError::InputBusy`] while a process holds it exclusively (a
    /// run still writing there). Nothing is created or written in `dir`, so
    /// read-only directories can be read; `Ok(None)` if there is no lock file.
    pub fn shared(dir: &Path) -> Result<Option<Self>, DriverError> {
        let path = dir.join(Self::FILE_NAME);
        let file = match File::open(&path) {
            Ok(file) => file,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(source) => return Err(DriverError::Lock { path, source }),
        };
        match file.try_lock_shared() {
            Ok(()) => Ok(Some(Self { file, path })),
            Err(TryLockError::WouldBlock) => Err(DriverError::InputBusy { dir: dir.into(), pid: holder(&path) }),
            Err(TryLockError::Error(source)) => Err(DriverError::Lock { path, source }),
        }
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// The process id the holder of `lock_file` wrote into it, if any.
fn holder(lock_file: &Path) -> Option<u32> {
    fs::read_to_string(lock_file).ok().and_then(|text| text.trim().parse().ok())
}
