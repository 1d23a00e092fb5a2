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
    for name in ["summary.csv", "runs.csv", "curves.csv", "states.csv"] {
        assert_eq!(fs::read(a.join(name)).unwrap(), fs::read(b.join(name)).unwrap(), "{name} differs");
    }
}

/// `timing.json`: per cell whether this invocation computed it, and its time.
fn timing(out: &Path) -> serde_json::Value {
    serde_json::from_str(&fs::read_to_string(out.join("timing.json")).unwrap()).unwrap()
}

/// Edits a shard's `parts/config.json`.
fn edit_config(out: &Path, edit: impl FnOnce(&mut serde_json::Value)) {
    let path = out.join("parts/config.json");
    let mut config: serde_json::Value = serde_json::from_str(&fs::read_to_string(&path).unwrap()).unwrap();
    edit(&mut config);
    fs::write(&path, serde_json::to_vec_pretty(&config).unwrap()).unwrap();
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
    let cells = timing(&killed)["cells"].as_array().unwrap().clone();
    let resumed = cells.iter().filter(|c| c["computed_now"] == false).count();
    assert_eq!(resumed, finished, "exactly the finished cells were taken from disk");
    assert_eq!(cells.len() - resumed, 84 - finished);
    assert!(cells.iter().all(|c| c["seconds"].as_f64().unwrap() > 0.0), "resumed cells keep their time");

    // A third invocation computes nothing.
    run(&file, &killed, &[]);
    assert!(timing(&killed)["cells"].as_array().unwrap().iter().all(|c| c["computed_now"] == false));
    assert_eq!(timing(&killed)["agent_steps"], 0);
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
    let cells = timing(&merged)["cells"].as_array().unwrap().clone();
    assert_eq!(cells.len(), 84);
    assert!(cells.iter().all(|c| c["computed_now"] == false), "a merge computes nothing");
    assert_eq!(timing(&merged)["agent_steps"], 84 * 16 * 3000);
}

#[test]
fn sharded_and_merged_manifest_equals_the_single_run_byte_for_byte() {
    let (dir, file) = setup();
    let whole = dir.path().join("whole");
    run(&file, &whole, &["--threads", "2"]);
    let shards: Vec<PathBuf> = (1..=2).map(|i| dir.path().join(format!("shard{i}"))).collect();
    for (i, shard) in shards.iter().enumerate() {
        run(&file, shard, &["--shard", &format!("{}/2", i + 1), "--threads", "1"]);
    }
    let merged = dir.path().join("merged");
    rec_lambda().arg("merge").args(&shards).arg("--out").arg(&merged).assert().success();
    let manifest = |out: &Path| fs::read(out.join("manifest.json")).unwrap();
    assert!(manifest(&whole) == manifest(&merged), "manifest.json differs");
    // A resumed run writes it unchanged, too.
    run(&file, &whole, &["--threads", "1"]);
    assert!(manifest(&whole) == manifest(&merged), "manifest.json of the resumed run differs");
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

    let nowhere = dir.path().join("nowhere");
    rec_lambda()
        .arg("merge")
        .args(&shards[..2])
        .arg(&nowhere)
        .arg("--out")
        .arg(&merged)
        .assert()
        .failure()
        .stderr(predicate::str::contains("nowhere").and(predicate::str::contains("not an output directory")));
    assert!(!merged.exists());
}

#[test]
fn shards_of_another_version_or_a_changed_configuration_are_refused_by_name() {
    let (dir, file) = setup();
    let one = ["--set", "agent.lambda=0.5", "--runs", "2"];
    let shards: Vec<PathBuf> = (1..=2).map(|i| dir.path().join(format!("shard{i}"))).collect();
    for (i, shard) in shards.iter().enumerate() {
        let index = format!("{}/2", i + 1);
        let mut args = one.to_vec();
        args.extend(["--shard", &index]);
        run(&file, shard, &args);
    }
    let merged = dir.path().join("merged");
    let merge = || rec_lambda().arg("merge").args(&shards).arg("--out").arg(&merged).assert();

    edit_config(&shards[1], |c| c["crate_version"] = "0.0.0-other".into());
    merge().failure().stderr(
        predicate::str::contains("shard2")
            .and(predicate::str::contains("rec-lambda 0.0.0-other"))
            .and(predicate::str::contains(env!("CARGO_PKG_VERSION"))),
    );
    assert!(!merged.exists());
    // Nor does a run resume into it.
    rec_lambda()
        .arg("run")
        .arg(&file)
        .arg("--out")
        .arg(&shards[1])
        .args(one)
        .args(["--shard", "2/2"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("0.0.0-other").and(predicate::str::contains("--force")));
    edit_config(&shards[1], |c| c["crate_version"] = env!("CARGO_PKG_VERSION").into());

    // The stored configuration no longer hashes as recorded: as after a
    // change of what a setting means.
    for shard in &shards {
        edit_config(shard, |c| {
            let text = c["experiment"].as_str().unwrap().replace("steps = 3000", "steps = 3001");
            c["experiment"] = text.into();
        });
    }
    merge().failure().stderr(predicate::str::contains("shard1").and(predicate::str::contains("no longer hashes")));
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
        .stderr(predicate::str::contains("not this configuration").and(predicate::str::contains("--force")));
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
