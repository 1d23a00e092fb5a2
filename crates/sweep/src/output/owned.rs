//! Deleting only what rec-lambda wrote: the directories it replaces
//! (`parts/`, `q/`, `policy/`) are emptied file by file, and only when every
//! entry is a name it writes there; anything else is refused, never deleted.

use std::fs;
use std::path::{Path, PathBuf};

use super::atomic::OutputError;

/// A directory rec-lambda would replace but did not (only) write: it is left
/// as it is.
#[derive(Debug, thiserror::Error)]
#[error(
    "{dir} was not written by rec-lambda ({why}); rec-lambda deletes only files it wrote: move {dir} away, or \
     choose another --out"
)]
pub struct NotWritten {
    /// The directory.
    pub dir: PathBuf,
    /// What is there that rec-lambda does not write.
    pub why: String,
}

/// Why a directory was not removed.
#[derive(Debug, thiserror::Error)]
pub enum RemoveError {
    /// It holds something rec-lambda does not write.
    #[error(transparent)]
    NotWritten(#[from] NotWritten),
    /// It could not be read or removed.
    #[error(transparent)]
    Io(#[from] OutputError),
}

/// Whether `name` is one rec-lambda writes in a directory of per-cell files
/// with extension `ext`: `config.json`, `cell-N.EXT` or
/// `cell-N-chunk-C.EXT`, or one of their temporary files (`….tmp`, left by
/// a killed write).
///
/// ```
/// use rec_lambda_sweep::output::owned::is_written_name;
/// assert!(is_written_name("cell-00003-chunk-000001.json", "json"));
/// assert!(is_written_name("cell-00003.csv.tmp", "csv"));
/// assert!(!is_written_name("notes.txt", "csv"));
/// ```
pub fn is_written_name(name: &str, ext: &str) -> bool {
    let name = name.strip_suffix(".tmp").unwrap_or(name);
    if name == "config.json" {
        return true;
    }
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    let Some(stem) = name.strip_prefix("cell-").and_then(|s| s.strip_suffix(ext)?.strip_suffix('.')) else {
        return false;
    };
    match stem.split_once("-chunk-") {
        Some((cell, chunk)) => digits(cell) && digits(chunk),
        None => digits(stem),
    }
}

/// A directory of files rec-lambda wrote, checked and ready to be removed
/// ([`Removal::check`], then [`Removal::apply`]): checking every directory
/// of a replacement first lets a refusal delete nothing.
#[derive(Debug)]
pub struct Removal {
    dir: PathBuf,
    files: Vec<PathBuf>,
}

impl Removal {
    /// `dir`, whose entries must all be regular files named as
    /// [`is_written_name`] says for `ext`; otherwise the error lists (the
    /// first few of) the other entries.
    ///
    /// # Errors
    /// [`RemoveError::NotWritten`], or the directory cannot be read.
    pub fn check(dir: &Path, ext: &str) -> Result<Self, RemoveError> {
        let mut files = Vec::new();
        let mut others = Vec::new();
        for entry in fs::read_dir(dir).map_err(io(dir))? {
            let entry = entry.map_err(io(dir))?;
            let name = entry.file_name().to_string_lossy().into_owned();
            let is_file = entry.file_type().map_err(io(&entry.path()))?.is_file();
            if is_file && is_written_name(&name, ext) { files.push(entry.path()) } else { others.push(name) }
        }
        if !others.is_empty() {
            return Err(NotWritten { dir: dir.into(), why: format!("it holds {}", some_names(others)) }.into());
        }
        Ok(Self { dir: dir.into(), files })
    }

    /// Removes the checked files, then the directory.
    ///
    /// # Errors
    /// A file or the directory cannot be removed (a file put there since
    /// the check keeps the directory).
    pub fn apply(self) -> Result<(), RemoveError> {
        for path in &self.files {
            fs::remove_file(path).map_err(io(path))?;
        }
        Ok(fs::remove_dir(&self.dir).map_err(io(&self.dir))?)
    }
}

/// Removes `dir` and the files in it, which must all be regular files named
/// as [`is_written_name`] says for `ext` ([`Removal`]); otherwise nothing
/// is removed.
///
/// # Errors
/// [`RemoveError::NotWritten`], or the directory cannot be read or removed.
pub fn remove_written(dir: &Path, ext: &str) -> Result<(), RemoveError> {
    Removal::check(dir, ext)?.apply()
}

/// A directory's entries `names` for a message, sorted: the first five, and
/// how many more there are.
///
/// ```
/// use rec_lambda_sweep::output::owned::some_names;
/// let names = ["g", "f", "e", "d", "c", "b", "a"].map(String::from).to_vec();
/// assert_eq!(some_names(names), "a, b, c, d, e and 2 more");
/// assert_eq!(some_names(vec!["notes.txt".into()]), "notes.txt");
/// ```
pub fn some_names(mut names: Vec<String>) -> String {
    const SHOWN: usize = 5;
    names.sort();
    let more = names.len().saturating_sub(SHOWN);
    names.truncate(SHOWN);
    let more = if more > 0 { format!(" and {more} more") } else { String::new() };
    format!("{}{more}", names.join(", "))
}

/// The error of an I/O failure on `path`.
fn io(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError {
    let path = path.to_path_buf();
    move |source| OutputError { path, source }
}
