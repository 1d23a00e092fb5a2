//! One process per output directory: a second `run` or `merge` on a
//! directory a run is working in fails at once, and the first is unharmed.

mod common;
use common::rec_lambda;

use std::fs;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use predicates::prelude::*;
use tempfile::TempDir;

/// Long enough (seconds: the core is optimised in test builds too, see
/// Cargo.toml) for the others to start meanwhile.
const LONG: [&str; 6] = ["--runs", "16", "--set", "run.steps=10000", "--threads", "1"];

fn assert_same_results(a: &Path, b: &Path) {
    for name in ["summary.csv", "runs.csv", "curves.csv", "states.csv"] {
        assert!(fs::read(a.join(name)).unwrap() == fs::read(b.join(name)).unwrap(), "{name} differs");
    }
}

#[test]
fn a_second_process_on_a_running_output_directory_fails_fast_and_the_first_is_unharmed() {
    let dir = TempDir::new().unwrap();
    let (out, undisturbed) = (dir.path().join("out"), dir.path().join("undisturbed"));
    let mut first = Command::new(assert_cmd::cargo::cargo_bin("rec-lambda"))
        .args(["run", "experiments/crawler.toml", "--out"])
        .arg(&out)
        .args(LONG)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The lock is taken before parts/ is opened.
    let deadline = Instant::now() + Duration::from_secs(60);
    while !out.join("parts/config.json").exists() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(5));
    }
    assert!(out.join("rec-lambda.lock").exists(), "the run locks its directory");

    // A second run, even with --force, is refused at once and deletes nothing.
    let started = Instant::now();
    rec_lambda()
        .args(["run", "experiments/crawler.toml", "--out"])
        .arg(&out)
        .args(LONG)
        .arg("--force")
        .assert()
        .failure()
        .stderr(
            predicate::str::contains(out.display().to_string())
                .and(predicate::str::contains("is in use by another rec-lambda process")),
        );
    assert!(started.elapsed() < Duration::from_secs(10), "refused at once, not after waiting");

    // A merge into it, or from it, is refused too.
    let small = dir.path().join("small");
    rec_lambda()
        .args(["run", "experiments/crawler.toml", "--runs", "1", "--set", "run.steps=10", "--out"])
        .arg(&small)
        .assert()
        .success();
    // (With --force: without, the other configuration's results there
    // are refused first.)
    rec_lambda()
        .arg("merge")
        .arg(&small)
        .arg("--out")
        .arg(&out)
        .arg("--force")
        .assert()
        .failure()
        .stderr(predicate::str::contains("is in use by another rec-lambda process"));
    let merged = dir.path().join("merged");
    rec_lambda().arg("merge").arg(&out).arg("--out").arg(&merged).assert().failure().stderr(
        predicate::str::contains(out.display().to_string())
            .and(predicate::str::contains("is still being written by a rec-lambda run")),
    );
    assert!(!merged.exists());

    assert!(first.try_wait().unwrap().is_none(), "the first run was still running: make LONG longer");
    let finished = first.wait_with_output().unwrap();
    assert!(finished.status.success(), "{}", String::from_utf8_lossy(&finished.stderr));

    rec_lambda().args(["run", "experiments/crawler.toml", "--out"]).arg(&undisturbed).args(LONG).assert().success();
    assert_same_results(&out, &undisturbed);
}

#[test]
fn the_lock_is_released_when_a_run_ends() {
    let dir = TempDir::new().unwrap();
    let out = dir.path().join("out");
    let small = ["run", "experiments/crawler.toml", "--runs", "1", "--set", "run.steps=10", "--out"];
    rec_lambda().args(small).arg(&out).assert().success();
    // Again, a merge reading it, and a run after the merge: each finds it
    // free. (A merge may not write into one of its inputs.)
    rec_lambda().args(small).arg(&out).assert().success().stdout(predicate::str::contains("168 cells resumed"));
    let copy = dir.path().join("copy");
    rec_lambda().arg("merge").arg(&out).arg("--out").arg(&copy).assert().success();
    rec_lambda().args(small).arg(&out).assert().success().stdout(predicate::str::contains("168 cells resumed"));
    assert_same_results(&out, &copy);
}
