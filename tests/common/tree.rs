//! What a directory holds, to check what a command wrote (or did not).

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

/// Every file and directory under `dir`, relative to it, with a file's
/// bytes (`None` for a directory).
pub fn contents(dir: &Path) -> BTreeMap<PathBuf, Option<Vec<u8>>> {
    let mut found = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(here) = stack.pop() {
        for entry in fs::read_dir(&here).unwrap() {
            let path = entry.unwrap().path();
            let bytes = if path.is_dir() {
                stack.push(path.clone());
                None
            } else {
                Some(fs::read(&path).unwrap())
            };
            found.insert(path.strip_prefix(dir).unwrap().to_path_buf(), bytes);
        }
    }
    found
}

/// Every file and directory under `dir`, relative to it, sorted.
pub fn paths(dir: &Path) -> Vec<PathBuf> {
    contents(dir).into_keys().collect()
}
