//! Golden outputs: the exact `summary.csv`, `runs.csv`, `curves.csv` and
//! `states.csv` of small runs, checked in under `tests/golden/`. A change that legitimately
//! moves a number regenerates them with `REC_LAMBDA_BLESS=1 cargo test` and
//! says why in its commit message.

use std::fs;
use std::path::{Path, PathBuf};

const RESULT_FILES: [&str; 4] = ["summary.csv", "runs.csv", "curves.csv", "states.csv"];

/// Where the golden copy of case `name` lives.
fn golden_dir(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden").join(name)
}

/// Every results directory under `root` (those holding a `summary.csv`),
/// relative to `root`, sorted.
fn result_dirs(root: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut stack = vec![PathBuf::new()];
    while let Some(rel) = stack.pop() {
        let dir = root.join(&rel);
        if dir.join("summary.csv").exists() {
            found.push(rel.clone());
        }
        for entry in fs::read_dir(&dir).unwrap() {
            let entry = entry.unwrap();
            if entry.file_type().unwrap().is_dir() && entry.file_name() != "parts" {
                stack.push(rel.join(entry.file_name()));
            }
        }
    }
    found.sort();
    found
}

/// Compares (or, with `REC_LAMBDA_BLESS=1`, rewrites) the result files under
/// `out` against the golden case `name`.
pub fn check(name: &str, out: &Path) {
    let golden = golden_dir(name);
    let dirs = result_dirs(out);
    assert!(!dirs.is_empty(), "{name}: no results written under {}", out.display());
    if std::env::var_os("REC_LAMBDA_BLESS").is_some() {
        let _ = fs::remove_dir_all(&golden);
        for rel in &dirs {
            fs::create_dir_all(golden.join(rel)).unwrap();
            for file in RESULT_FILES {
                fs::copy(out.join(rel).join(file), golden.join(rel).join(file)).unwrap();
            }
        }
        return;
    }
    assert_eq!(dirs, result_dirs(&golden), "{name}: the results directories differ from the golden ones");
    for rel in &dirs {
        for file in RESULT_FILES {
            let (got, want) = (out.join(rel).join(file), golden.join(rel).join(file));
            let (got_text, want_text) = (fs::read_to_string(&got).unwrap(), fs::read_to_string(&want).unwrap());
            if got_text != want_text {
                let line = got_text.lines().zip(want_text.lines()).position(|(a, b)| a != b);
                panic!(
                    "{name}: {} differs from {} (first differing line: {:?}; {} vs {} lines)",
                    got.display(),
                    want.display(),
                    line.map(|l| l + 1),
                    got_text.lines().count(),
                    want_text.lines().count()
                );
            }
        }
    }
}
