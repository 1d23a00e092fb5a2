//! Sweeps that survive: resume after SIGKILL, shards merged, wrong merges and
//! changed configurations refused.

mod common;
use common::rec_lambda;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Stdio;
use std::time::{Duration, Instant};

use predicates::prelude::*;
use tempfile::TempDir;

const SWEEP: &str = r#"
name = "sweep"
[environment]
kind = "crawler"
[agent]
gamma = 0.95
alpha = 1.0
lambda = { from = 0.0, to = 1.0, step = 0.05 }
[exploration]
policy = ["egreedy", "softmax", "mbe", "vdbe-softmax"]
control = "rec-local"
[run]
runs = 16
steps = 3000
"#;

fn setup() -> (TempDir, PathBuf) {
    let dir = TempDir::new().unwrap();
    let file = dir.path().join("sweep.toml");
    fs::write(&file, SWEEP).unwrap();
    (dir, file)
}

fn run(file: &Path, out: &Path, extra: &[&str]) {
    rec_lambda().arg("run").arg(file).arg("--out").arg(out).args(extra).assert().success();
}

fn parts(out: &Path) -> usize {
    fs::read_dir(out.join("parts")).map_or(0, |d| {
        d.filter(|e| e.as_ref().unwrap().file_name().to_string_lossy().ends_with(".json"))
            .filter(|e| e.as_ref().unwrap().file_name().to_string_lossy().starts_with("cell-"))
            .count()
    })
}

fn assert_same_results(a: &Path, b: &Path) {
    for name in ["summary.csv", "curves.csv", "states.csv"] {
        assert_eq!(fs::read(a.join(name)).unwrap(), fs::read(b.join(name)).unwrap(), "{name} differs");
    }
}

fn manifest(out: &Path) -> serde_json::Value {
    serde_json::from_str(&fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap()
}

#[test]
fn a_killed_sweep_resumes_to_the_same_bytes_without_recomputing_finished_cells() {
    let (dir, file) = setup();
    let (killed, whole) = (dir.path().join("killed"), dir.path().join("whole"));
    let binary = assert_cmd::cargo::cargo_bin("rec-lambda");
    let mut child = std::process::Command::new(binary)
        .arg("run")
        .arg(&file)
        .arg("--out")
        .arg(&killed)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let deadline = Instant::now() + Duration::from_secs(60);
    while parts(&killed) < 3 && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let finished = parts(&killed);
    assert!(finished >= 3, "the sweep wrote its first cells before the kill");
    assert!(finished < 84, "the kill came before the end ({finished} of 84 cells)");
    assert!(!killed.join("summary.csv").exists(), "no result files from an interrupted sweep");

    run(&file, &killed, &[]);
    run(&file, &whole, &[]);
    assert_same_results(&killed, &whole);
    let cells = manifest(&killed)["cells"].as_array().unwrap().clone();
    let resumed = cells.iter().filter(|c| c["computed_now"] == false).count();
    assert_eq!(resumed, finished, "exactly the finished cells were taken from disk");
    assert_eq!(cells.len() - resumed, 84 - finished);

    // A third invocation computes nothing.
    run(&file, &killed, &[]);
    assert!(manifest(&killed)["cells"].as_array().unwrap().iter().all(|c| c["computed_now"] == false));
    assert_eq!(manifest(&killed)["agent_steps"], 0);
    assert_same_results(&killed, &whole);
}

#[test]
fn three_shards_merged_equal_the_single_run() {
    let (dir, file) = setup();
    let whole = dir.path().join("whole");
    run(&file, &whole, &[]);
    let shards: Vec<PathBuf> = (1..=3).map(|i| dir.path().join(format!("shard{i}"))).collect();
    for (i, shard) in shards.iter().enumerate() {
        run(&file, shard, &["--shard", &format!("{}/3", i + 1)]);
        assert!(!shard.join("summary.csv").exists(), "a shard writes only its parts");
    }
    let merged = dir.path().join("merged");
    rec_lambda().arg("merge").args(&shards).arg("--out").arg(&merged).assert().success();
    assert_same_results(&whole, &merged);
}

#[test]
fn one_huge_cell_is_split_by_runs_and_merges_to_the_same_bytes() {
    let (dir, file) = setup();
    let one = ["--set", "agent.lambda=0.9", "--set", "exploration.policy=vdbe-softmax", "--runs", "40"];
    let whole = dir.path().join("whole");
    run(&file, &whole, &one);
    let shards: Vec<PathBuf> = (1..=3).map(|i| dir.path().join(format!("shard{i}"))).collect();
    for (i, shard) in shards.iter().enumerate() {
        let index = format!("{}/3", i + 1);
        let mut args = one.to_vec();
        args.extend(["--shard", &index]);
        run(&file, shard, &args);
    }
    let merged = dir.path().join("merged");
    rec_lambda().arg("merge").args(&shards).arg("--out").arg(&merged).assert().success();
    assert_same_results(&whole, &merged);
}

#[test]
fn a_missing_or_foreign_shard_is_refused_by_name() {
    let (dir, file) = setup();
    let shards: Vec<PathBuf> = (1..=3).map(|i| dir.path().join(format!("shard{i}"))).collect();
    for (i, shard) in shards.iter().enumerate() {
        run(&file, shard, &["--shard", &format!("{}/3", i + 1)]);
    }
    let merged = dir.path().join("merged");
    rec_lambda()
        .arg("merge")
        .args(&shards[..2])
        .arg("--out")
        .arg(&merged)
        .assert()
        .failure()
        .stderr(predicate::str::contains("shard 3/3 are missing"));
    assert!(!merged.exists());

    let foreign = dir.path().join("foreign");
    run(&file, &foreign, &["--shard", "3/3", "--seed", "2"]);
    rec_lambda()
        .arg("merge")
        .args(&shards[..2])
        .arg(&foreign)
        .arg("--out")
        .arg(&merged)
        .assert()
        .failure()
        .stderr(predicate::str::contains("foreign").and(predicate::str::contains("different experiment")));
    assert!(!merged.exists());
}

#[test]
fn a_changed_configuration_is_refused_unless_forced() {
    let (dir, file) = setup();
    let out = dir.path().join("out");
    run(&file, &out, &["--runs", "4"]);
    let before = fs::read(out.join("summary.csv")).unwrap();
    rec_lambda()
        .arg("run")
        .arg(&file)
        .arg("--out")
        .arg(&out)
        .args(["--runs", "5"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("different configuration").and(predicate::str::contains("--force")));
    assert_eq!(before, fs::read(out.join("summary.csv")).unwrap(), "refused: nothing changed");
    run(&file, &out, &["--runs", "5", "--force"]);
    assert!(fs::read_to_string(out.join("summary.csv")).unwrap().lines().nth(1).unwrap().contains(",5,"));
}

#[test]
fn a_bad_shard_is_rejected() {
    let (dir, file) = setup();
    for bad in ["0/3", "4/3", "3", "a/b"] {
        rec_lambda()
            .arg("run")
            .arg(&file)
            .arg("--out")
            .arg(dir.path().join("x"))
            .args(["--shard", bad])
            .assert()
            .failure()
            .stderr(predicate::str::contains("I/N"));
    }
}
