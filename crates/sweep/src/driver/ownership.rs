//! Which directories rec-lambda writes into: a new or empty one, or one it
//! marked as its own.
//!
//! Every output directory rec-lambda creates gets a marker file,
//! [`MARKER_FILE`], before anything else: what kind of output it is
//! ([`OutputKind`](super::OutputKind)), and for results of one experiment the hash of its
//! configuration. [`Claim::check`] applies one rule for `run`, a shard of
//! it, `merge` and `reproduce` alike:
//!
//! | the directory | without `--force` | with `--force` |
//! |---|---|---|
//! | new, or empty | marked, written | marked, written |
//! | marked, same configuration | resumed (`run`), rewritten (`merge`) | the same |
//! | marked, another configuration | refused | rec-lambda's own files of it deleted, then written |
//! | marked by `reproduce`, asked for `run`/`merge` (or the reverse) | refused | refused |
//! | anything else | refused | refused |
//!
//! "Empty" allows only the lock file ([`DirLock::FILE_NAME`](super::DirLock::FILE_NAME)).
//! `--force` never deletes a file rec-lambda did not write: what it replaces
//! is the result files, `timing.json`, `parts/`, `q/` and `policy/`, each
//! only as far as it holds names rec-lambda writes ([`crate::output::owned`]);
//! anything else in the directory (`figures/`, a user's notes) stays.

use std::fs;
use std::path::{Path, PathBuf};

use super::lock::DirLock;
use super::marker::{MARKER_FILE, OutputMarker, OwnershipError};
use super::out_dir::check_out;
use crate::output::owned::{Removal, some_names};
use crate::output::parts;
use crate::output::q_tables::{POLICY_DIR, Q_DIR, check_own_tables};
use crate::output::{RESULT_FILES, write_atomically};

/// What writing `marker` into a directory takes: decided by [`Claim::check`],
/// done by [`Claim::take`].
#[derive(Debug)]
pub struct Claim {
    dir: PathBuf,
    marker: OutputMarker,
    /// rec-lambda's own results of another configuration, to delete first.
    replace: bool,
}

impl Claim {
    /// Whether `dir` may receive output `marker` (with `force`: replacing
    /// rec-lambda's own results of another configuration), by one rule: a
    /// new or empty directory, or one marked with this configuration, may;
    /// one marked with another configuration of the same kind of output
    /// may with `force`; anything else may not. Nothing is written. Call it before taking the
    /// directory's lock, so that a directory that is refused gets no lock
    /// file, and again under the lock, then [`take`](Self::take) it.
    ///
    /// # Errors
    /// [`check_out`]'s refusal (as [`super::DriverError`]), or an
    /// [`OwnershipError`] saying what is there and what to do.
    pub fn check(dir: &Path, marker: OutputMarker, force: bool) -> Result<Self, super::DriverError> {
        check_out(dir)?;
        let found = match inspect(dir)? {
            Contents::Missing | Contents::Empty => None,
            Contents::Marked(found) => Some(found),
            Contents::Other(entries) => return Err(OwnershipError::NotOurs { dir: dir.into(), entries }.into()),
        };
        let mut replace = false;
        if let Some(found) = found {
            if found.kind.holds_one_experiment() != marker.kind.holds_one_experiment() {
                let found = Box::new(found);
                return Err(OwnershipError::OtherKind { dir: dir.into(), found, wanted: marker.kind }.into());
            }
            if found.config_hash != marker.config_hash {
                if !force {
                    let expected = marker.config_hash.clone().unwrap_or_default();
                    return Err(
                        OwnershipError::OtherResults { dir: dir.into(), found: Box::new(found), expected }.into()
                    );
                }
                replace = true;
            }
        }
        Ok(Self { dir: dir.into(), marker, replace })
    }

    /// Deletes rec-lambda's own results of another configuration if the
    /// check found them, then writes the marker (creating the directory).
    ///
    /// # Errors
    /// A file cannot be removed or written, or a directory to replace holds
    /// files rec-lambda did not write (nothing of it is deleted then).
    pub fn take(self) -> Result<(), OwnershipError> {
        let io = |action, path: &Path| {
            let path = path.to_path_buf();
            move |source| OwnershipError::Io { action, path, source }
        };
        if self.replace {
            remove_own_results(&self.dir)?;
        }
        fs::create_dir_all(&self.dir).map_err(io("write", &self.dir))?;
        let mut json = serde_json::to_vec_pretty(&self.marker).expect("a marker serialises");
        json.push(b'\n');
        write_atomically(&self.dir.join(MARKER_FILE), &json).map_err(|e| OwnershipError::Io {
            action: "write",
            path: e.path,
            source: e.source,
        })
    }
}

/// What a prospective output directory holds.
enum Contents {
    Missing,
    /// Nothing but a lock file.
    Empty,
    Marked(OutputMarker),
    /// Something else: (the first few of) its entries, for the message.
    Other(String),
}

fn inspect(dir: &Path) -> Result<Contents, OwnershipError> {
    let read_error = |path: &Path| {
        let path = path.to_path_buf();
        move |source| OwnershipError::Io { action: "read", path, source }
    };
    match fs::metadata(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Contents::Missing),
        Err(e) => return Err(read_error(dir)(e)),
        Ok(meta) if !meta.is_dir() => return Err(OwnershipError::NotADirectory { dir: dir.into() }),
        Ok(_) => {}
    }
    let marker = dir.join(MARKER_FILE);
    match fs::read(&marker) {
        Ok(bytes) => {
            return serde_json::from_slice(&bytes)
                .map(Contents::Marked)
                .map_err(|source| OwnershipError::DamagedMarker { path: marker, source });
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(read_error(&marker)(e)),
    }
    let mut entries = Vec::new();
    for entry in fs::read_dir(dir).map_err(read_error(dir))? {
        let name = entry.map_err(read_error(dir))?.file_name().to_string_lossy().into_owned();
        if name != DirLock::FILE_NAME {
            entries.push(name);
        }
    }
    if entries.is_empty() {
        return Ok(Contents::Empty);
    }
    Ok(Contents::Other(some_names(entries)))
}

/// Deletes rec-lambda's own results from `dir`: the result files and
/// `timing.json` where they exist, and `parts/`, `q/` and `policy/` as
/// [`Removal`] and [`check_own_tables`] allow. Every directory is checked
/// before any file goes, so a refusal deletes nothing.
fn remove_own_results(dir: &Path) -> Result<(), OwnershipError> {
    let parts = dir.join(parts::PARTS_DIR);
    let mut removals = Vec::new();
    if parts.exists() {
        removals.push(Removal::check(&parts, "json")?);
    }
    for table_dir in [Q_DIR, POLICY_DIR].map(|d| dir.join(d)).iter().filter(|d| d.exists()) {
        removals.push(check_own_tables(table_dir).map_err(Box::new)?);
    }
    for removal in removals {
        removal.apply()?;
    }
    for name in RESULT_FILES.iter().chain([&super::TIMING_FILE]) {
        let path = dir.join(name);
        match fs::remove_file(&path) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                return Err(OwnershipError::Io { action: "write", path, source: e });
            }
            _ => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Experiment;
    use crate::driver::OutputKind;

    fn experiment(lambda: f64) -> Experiment {
        let text = format!(
            r#"
            name = "t"
            environment.kind = "crawler"
            agent = {{ alpha = 1.0, gamma = 0.95, lambda = {lambda} }}
            exploration = {{ policy = "egreedy", control = "rec-local" }}
            run = {{ runs = 2, steps = 10 }}
            "#
        );
        Experiment::from_toml(&text, &[]).unwrap()
    }

    fn claim(dir: &Path, marker: OutputMarker, force: bool) -> Result<(), super::super::DriverError> {
        Ok(Claim::check(dir, marker, force)?.take()?)
    }

    #[test]
    fn a_new_or_empty_directory_is_marked() {
        let tmp = tempfile::tempdir().unwrap();
        let new = tmp.path().join("new");
        claim(&new, OutputMarker::results(OutputKind::Run, &experiment(0.5)), false).unwrap();
        let marker: OutputMarker = serde_json::from_slice(&fs::read(new.join(MARKER_FILE)).unwrap()).unwrap();
        assert_eq!(marker, OutputMarker::results(OutputKind::Run, &experiment(0.5)));
        // Only a lock file counts as empty.
        let locked = tmp.path().join("locked");
        fs::create_dir(&locked).unwrap();
        fs::write(locked.join(DirLock::FILE_NAME), "1\n").unwrap();
        claim(&locked, OutputMarker::reproduce(), false).unwrap();
        assert!(locked.join(MARKER_FILE).is_file());
    }

    #[test]
    fn a_directory_with_anything_else_is_refused_untouched() {
        let tmp = tempfile::tempdir().unwrap();
        fs::write(tmp.path().join(".keep"), "").unwrap();
        let err = claim(tmp.path(), OutputMarker::reproduce(), true).unwrap_err().to_string();
        assert!(err.contains("not marked as rec-lambda's") && err.contains("holds .keep"), "{err}");
        assert_eq!(fs::read_dir(tmp.path()).unwrap().count(), 1);
    }

    #[test]
    fn another_configuration_needs_force_and_loses_only_its_own_files() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path();
        claim(dir, OutputMarker::results(OutputKind::Merge, &experiment(0.5)), false).unwrap();
        fs::write(dir.join("summary.csv"), "old").unwrap();
        fs::write(dir.join("notes.txt"), "mine").unwrap();
        let other = OutputMarker::results(OutputKind::Run, &experiment(0.9));
        let err = claim(dir, other.clone(), false).unwrap_err().to_string();
        assert!(err.contains("results of `t` written by rec-lambda merge") && err.contains("--force"), "{err}");
        assert!(dir.join("summary.csv").exists());
        claim(dir, other, true).unwrap();
        assert!(!dir.join("summary.csv").exists());
        assert_eq!(fs::read_to_string(dir.join("notes.txt")).unwrap(), "mine");
        // The same configuration again needs no force, and deletes nothing.
        fs::write(dir.join("summary.csv"), "new").unwrap();
        claim(dir, OutputMarker::results(OutputKind::Shard, &experiment(0.9)), false).unwrap();
        assert!(dir.join("summary.csv").exists());
    }

    #[test]
    fn force_refuses_parts_it_did_not_write_and_deletes_nothing() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path();
        claim(dir, OutputMarker::results(OutputKind::Run, &experiment(0.5)), false).unwrap();
        fs::create_dir(dir.join("parts")).unwrap();
        fs::write(dir.join("parts/data.bin"), "mine").unwrap();
        fs::write(dir.join("summary.csv"), "old").unwrap();
        let err = claim(dir, OutputMarker::results(OutputKind::Run, &experiment(0.9)), true).unwrap_err();
        assert!(err.to_string().contains("data.bin"), "{err}");
        assert!(dir.join("parts/data.bin").exists() && dir.join("summary.csv").exists());
    }

    #[test]
    fn a_refusal_of_one_directory_deletes_none_of_the_others() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path();
        claim(dir, OutputMarker::results(OutputKind::Run, &experiment(0.5)), false).unwrap();
        // parts/ as rec-lambda writes it, and a q/ it did not write.
        fs::create_dir(dir.join("parts")).unwrap();
        fs::write(dir.join("parts/config.json"), "{}").unwrap();
        fs::write(dir.join("parts/cell-00000-chunk-000000.json"), "{}").unwrap();
        fs::create_dir(dir.join("q")).unwrap();
        fs::write(dir.join("q/mine.txt"), "mine").unwrap();
        let err = claim(dir, OutputMarker::results(OutputKind::Run, &experiment(0.9)), true).unwrap_err();
        assert!(err.to_string().contains("q was not written by rec-lambda (it has no config.json)"), "{err}");
        assert!(dir.join("parts/cell-00000-chunk-000000.json").exists(), "parts/ kept: q/ was refused first");
        assert!(dir.join("q/mine.txt").exists());
    }

    #[test]
    fn reproduce_and_results_never_replace_each_other() {
        let tmp = tempfile::tempdir().unwrap();
        let (results, reproduction) = (tmp.path().join("r"), tmp.path().join("p"));
        claim(&results, OutputMarker::results(OutputKind::Run, &experiment(0.5)), false).unwrap();
        claim(&reproduction, OutputMarker::reproduce(), false).unwrap();
        let err = claim(&results, OutputMarker::reproduce(), true).unwrap_err().to_string();
        assert!(err.contains("rec-lambda reproduce does not write there"), "{err}");
        let err = claim(&reproduction, OutputMarker::results(OutputKind::Merge, &experiment(0.5)), true)
            .unwrap_err()
            .to_string();
        assert!(err.contains("holds the output of rec-lambda reproduce"), "{err}");
        // reproduce resumes or replaces its own, whatever the profile.
        claim(&reproduction, OutputMarker::reproduce(), false).unwrap();
    }

    #[test]
    fn a_damaged_marker_or_a_file_is_refused() {
        let tmp = tempfile::tempdir().unwrap();
        fs::write(tmp.path().join(MARKER_FILE), "{").unwrap();
        let err = claim(tmp.path(), OutputMarker::reproduce(), true).unwrap_err().to_string();
        assert!(err.contains("is damaged"), "{err}");
        let file = tmp.path().join("f");
        fs::write(&file, "").unwrap();
        let err = claim(&file, OutputMarker::reproduce(), true).unwrap_err().to_string();
        assert!(err.contains("is not a directory"), "{err}");
    }
}
