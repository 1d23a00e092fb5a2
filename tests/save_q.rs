//! `run --save-q` and `trace --from` through the binary: the tables saved,
//! nothing else changed, and the trace following a saved policy on the run's
//! own grid. What the tables hold, and that resume and shards give the same
//! files, is tested with the library, in crates/sweep/tests/q_tables.rs.

mod common;
use common::rec_lambda;

use std::collections::HashMap;
use std::fs;
use std::path::{Path, PathBuf};

use predicates::prelude::*;
use tempfile::TempDir;

use rec_lambda::env::{GridEncoder, StateEncoder, TwoGoalMountainCar, TwoGoalSettings};

/// A two-goal car on a 7 × 5 grid (not the default 20 × 20) with a left
/// goal worth 30 and a step limit of 300: two cells of 20 runs.
const CAR: &str = include_str!("../crates/sweep/tests/data/q-tables-car.toml");

/// A crawler: its tables are saved, but `trace` follows mountain cars only.
const CRAWLER: &str = r#"
name = "crawl"
environment.kind = "crawler"
agent = { alpha = 1.0, gamma = 0.95, lambda = 0.9 }
exploration = { policy = "egreedy", control = "rec-local" }
run = { runs = 1, steps = 100 }
"#;

/// The saved greedy policy of `cell` in the results directory `out`.
fn policy_file(out: &Path, cell: usize) -> PathBuf {
    out.join("policy").join(format!("cell-{cell:05}.csv"))
}

/// State ↦ greedy action of run `run` in a policy file (`run,state,action` rows).
fn policy_of_run(path: &Path, run: usize) -> HashMap<usize, usize> {
    let text = fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("run,state,action"));
    lines
        .map(|line| line.split(',').map(|f| f.parse().unwrap()).collect::<Vec<usize>>())
        .filter(|fields| fields[0] == run)
        .map(|fields| (fields[1], fields[2]))
        .collect()
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    fs::write(&path, text).unwrap();
    path
}

fn stdout(args: &[&str]) -> String {
    String::from_utf8(rec_lambda().args(args).assert().success().get_output().stdout.clone()).unwrap()
}

fn fails(args: &[&str], needle: &str) {
    rec_lambda()
        .args(args)
        .assert()
        .failure()
        .stderr(predicate::str::contains(needle))
        .stdout(predicate::str::is_empty());
}

#[test]
fn the_cli_saves_tables_and_trace_follows_them_on_the_runs_own_grid() {
    let dir = TempDir::new().unwrap();
    let file = write(dir.path(), "car.toml", CAR);
    let (out, plain) = (dir.path().join("out"), dir.path().join("plain"));
    let (file, out_s, plain_s) = (file.to_str().unwrap(), out.to_str().unwrap(), plain.to_str().unwrap());
    rec_lambda()
        .args(["run", file, "--out", out_s, "--save-q", "--threads", "2"])
        .assert()
        .success()
        .stdout(predicate::str::contains("Q tables and greedy policies"));
    rec_lambda().args(["run", file, "--out", plain_s]).assert().success();
    for name in ["summary.csv", "curves.csv", "states.csv", "manifest.json"] {
        assert_eq!(fs::read(out.join(name)).unwrap(), fs::read(plain.join(name)).unwrap(), "{name}");
    }

    // Run 5 of cell 1, followed on the 7 × 5 grid with the cell's step limit (300).
    let trace = stdout(&["trace", "--from", out_s, "--cell", "1", "--run", "5"]);
    let policy = policy_of_run(&policy_file(&out, 1), 5);
    let settings = TwoGoalSettings { left_goal_reward: 30.0, ..TwoGoalSettings::default() };
    let grid = GridEncoder::for_environment(&TwoGoalMountainCar::new(settings).unwrap(), &[7, 5]).unwrap();
    assert_eq!(grid.num_states(), 35);
    let rows: Vec<Vec<&str>> = trace.lines().skip(1).map(|l| l.split(',').collect()).collect();
    assert_eq!(rows[0], ["0", "-0.5", "0", "", "", "false"]);
    assert!(rows.len() <= 301, "the cell's own step limit");
    let mut states = std::collections::HashSet::new();
    for pair in rows.windows(2) {
        let at: Vec<f64> = pair[0][1..3].iter().map(|x| x.parse().unwrap()).collect();
        let state = grid.encode(&at);
        states.insert(state);
        assert_eq!(pair[1][3].parse::<usize>().unwrap(), policy[&state], "step {}", pair[1][0]);
    }
    assert!(states.len() > 1);
    // The same file through --policy, with the grid given.
    let via_file = stdout(&[
        "trace",
        "--env",
        "two-goal-mountain-car",
        "--bins",
        "7,5",
        "--max-steps",
        "300",
        "--policy",
        policy_file(&out, 1).to_str().unwrap(),
        "--run",
        "5",
    ]);
    // The default two-goal car differs only in the left goal's reward: the same path.
    let without_rewards = |text: &str| -> Vec<String> {
        text.lines().map(|l| l.split(',').enumerate().filter(|&(i, _)| i != 4).map(|(_, f)| f).collect()).collect()
    };
    assert_eq!(without_rewards(&via_file), without_rewards(&trace));

    // Bad input, named.
    let missing = dir.path().join("nowhere");
    fails(&["trace", "--from", missing.to_str().unwrap(), "--cell", "0"], "no such directory");
    fails(&["trace", "--from", out_s, "--cell", "2"], "--cell 2: ");
    fails(&["trace", "--from", out_s, "--cell", "2"], "has 2 cells, 0..1");
    fails(&["trace", "--from", out_s, "--cell", "0", "--run", "20"], "--run 20: the cell has 20 runs, 0..19");
    fails(&["trace", "--from", plain_s, "--cell", "0"], "run without --save-q");
    fs::remove_file(policy_file(&out, 0)).unwrap();
    fails(&["trace", "--from", out_s, "--cell", "0"], "cell-00000.csv is missing");
    let shard = dir.path().join("shard");
    rec_lambda().args(["run", file, "--out", shard.to_str().unwrap(), "--shard", "1/2", "--save-q"]).assert().success();
    fails(&["trace", "--from", shard.to_str().unwrap(), "--cell", "0"], "no manifest.json");
    fails(&["trace", "--from", out_s], "--cell");
    fails(&["trace", "--env", "mountain-car", "--run", "1", "--actions", "1"], "--run");

    let crawl_file = write(dir.path(), "crawl.toml", CRAWLER);
    let crawl = dir.path().join("crawl");
    rec_lambda()
        .args(["run", crawl_file.to_str().unwrap(), "--out", crawl.to_str().unwrap(), "--save-q"])
        .assert()
        .success();
    fails(&["trace", "--from", crawl.to_str().unwrap(), "--cell", "0"], "environment.kind is crawler");
    fails(&["trace", "--from", crawl.to_str().unwrap(), "--cell", "0"], "mountain cars only");
}
