//! Episodic experiments and `rec-lambda trace` through the binary.

mod common;
use common::rec_lambda;

use std::fs;

use predicates::prelude::*;
use tempfile::TempDir;

const TWO_GOALS: &str = r#"
name = "two-goals-small"
[environment]
kind = "two-goal-mountain-car"
[agent]
gamma = 1.0
alpha = 0.5
lambda = [0.0, 0.9]
[exploration]
policy = ["egreedy", "vdbe-softmax"]
control = "rec-global"
[run]
runs = 9
episodes = 20
max_episode_steps = 300
curve_bin = 5
"#;

fn run_two_goals(dir: &TempDir, threads: &str) -> std::path::PathBuf {
    let file = dir.path().join("two.toml");
    fs::write(&file, TWO_GOALS).unwrap();
    let out = dir.path().join(format!("out{threads}"));
    rec_lambda()
        .args(["run", file.to_str().unwrap(), "--threads", threads, "--out", out.to_str().unwrap()])
        .assert()
        .success();
    out
}

#[test]
fn episodic_summary_and_curves_have_the_outcome_columns() {
    let dir = TempDir::new().unwrap();
    let out = run_two_goals(&dir, "2");
    let summary = fs::read_to_string(out.join("summary.csv")).unwrap();
    let header: Vec<&str> = summary.lines().next().unwrap().split(',').collect();
    assert_eq!(
        header,
        [
            "env",
            "policy",
            "control",
            "alpha",
            "lambda",
            "gamma",
            "runs",
            "mean",
            "sem",
            "ci95_low",
            "ci95_high",
            "right_goal_rate",
            "right_goal_rate_sem",
            "left_goal_rate",
            "left_goal_rate_sem",
            "timeout_rate",
            "timeout_rate_sem",
            "mean_episode_length",
            "mean_episode_length_sem"
        ]
    );
    let mut rows = csv::Reader::from_reader(summary.as_bytes());
    let rows: Vec<csv::StringRecord> = rows.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 4);
    for row in &rows {
        let number = |i: usize| row[i].parse::<f64>().unwrap();
        let (mean, right, left, timeout, length) = (number(7), number(11), number(13), number(15), number(17));
        // Rates of the three endings add up to 1; a return is at least −1 per step.
        assert!((right + left + timeout - 1.0).abs() < 1e-12, "{row:?}");
        assert!((1.0..=300.0).contains(&length));
        assert!((-300.0..=99.0).contains(&mean), "{row:?}");
    }
    let curves = fs::read_to_string(out.join("curves.csv")).unwrap();
    let header = curves.lines().next().unwrap();
    assert!(header.ends_with(
        "bin,end,mean,sem,right_goal_rate,right_goal_rate_sem,left_goal_rate,left_goal_rate_sem,timeout_rate,timeout_rate_sem"
    ));
    assert_eq!(curves.lines().count(), 1 + 4 * 4, "20 episodes in bins of 5, 4 cells");
}

#[test]
fn episodic_results_are_byte_identical_for_one_and_two_threads() {
    let dir = TempDir::new().unwrap();
    let (one, two) = (run_two_goals(&dir, "1"), run_two_goals(&dir, "2"));
    for name in ["summary.csv", "runs.csv", "curves.csv", "states.csv"] {
        assert_eq!(fs::read(one.join(name)).unwrap(), fs::read(two.join(name)).unwrap(), "{name}");
    }
}

#[test]
fn the_classic_car_learns_to_reach_the_flag() {
    let dir = TempDir::new().unwrap();
    let out = dir.path().join("mc");
    rec_lambda()
        .args(["run", "experiments/mountain-car.toml", "--runs", "8", "--set", "agent.lambda=0.9"])
        .args(["--set", "run.episodes=1500", "--out", out.to_str().unwrap()])
        .assert()
        .success();
    let curves = fs::read_to_string(out.join("curves.csv")).unwrap();
    let mut reader = csv::Reader::from_reader(curves.as_bytes());
    let headers = reader.headers().unwrap().clone();
    let column = |name: &str| headers.iter().position(|h| h == name).unwrap();
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    let (first, last) = (&rows[0], rows.last().unwrap());
    let goal = |row: &csv::StringRecord| row[column("goal_rate")].parse::<f64>().unwrap();
    let mean = |row: &csv::StringRecord| row[column("mean")].parse::<f64>().unwrap();
    // Random-ish at first: the flag is rarely reached in 200 steps.
    assert!(goal(first) < 0.2, "first block goal rate {}", goal(first));
    assert!(goal(last) > 0.9, "last block goal rate {}", goal(last));
    assert!(mean(last) > -175.0, "last block mean return {}", mean(last));
}

#[test]
fn mountain_car_keys_are_checked() {
    let dir = TempDir::new().unwrap();
    let file = dir.path().join("two.toml");
    fs::write(&file, TWO_GOALS).unwrap();
    let reject = |set: &str, needle: &str| {
        rec_lambda()
            .args(["run", file.to_str().unwrap(), "--out", dir.path().join("x").to_str().unwrap(), "--set", set])
            .assert()
            .failure()
            .stderr(predicate::str::contains(needle));
        assert!(!dir.path().join("x").exists());
    };
    reject("environment.bins=[20]", "environment.bins");
    reject("environment.bins=[20, 0]", "environment.bins");
    reject("environment.start_position=0.55", "environment.start_position");
    reject("environment.accelerations=[]", "environment.accelerations");
    reject("environment.reward_noise_sd=1.0", "environment.reward_noise_sd");
    reject("run.steps=100", "use run.episodes");
    reject("environment.kind=crawler", "missing setting `run.steps`");
}

#[test]
fn trace_prints_gymnasium_steps() {
    // v ← v + (a − 1)·0.001 − cos(3x)·0.0025; x ← x + v.
    // From (−0.5, 0) with a = 2: v = 0.001 − cos(−1.5)·0.0025 = 0.000823156995830743,
    // x = −0.499176843004169.
    let output = rec_lambda()
        .args(["trace", "--env", "mountain-car", "--start=-0.5,0", "--actions", "2,1"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(output).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "t,position,velocity,action,reward,terminal");
    assert_eq!(lines[1], "0,-0.5,0,,,false");
    let fields: Vec<&str> = lines[2].split(',').collect();
    let (x, v): (f64, f64) = (fields[1].parse().unwrap(), fields[2].parse().unwrap());
    let expected_v = 0.001 - (3.0f64 * -0.5).cos() * 0.0025;
    assert_eq!(v, expected_v);
    assert_eq!(x, -0.5 + expected_v);
    assert!((v - 0.000823156995830743).abs() < 1e-17);
    assert_eq!(&fields[3..], ["2", "-1", "false"]);
    assert_eq!(lines.len(), 4);
}

#[test]
fn trace_stops_at_the_goal_and_at_the_wall_resets_velocity() {
    let goal = rec_lambda()
        .args(["trace", "--env", "mountain-car", "--start=0.49,0.02", "--actions", "2,2,2"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let goal = String::from_utf8(goal).unwrap();
    assert_eq!(goal.lines().count(), 3, "header, start, one step to the flag:\n{goal}");
    assert!(goal.lines().last().unwrap().ends_with(",2,-1,true"));

    let wall = rec_lambda()
        .args(["trace", "--env", "mountain-car", "--start=-1.19,-0.05", "--actions", "0"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    assert!(String::from_utf8(wall).unwrap().lines().last().unwrap().starts_with("1,-1.2,0,0,"));
}

#[test]
fn trace_rejects_bad_actions_and_starts() {
    rec_lambda()
        .args(["trace", "--env", "mountain-car", "--actions", "1,3"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("action 3 at step 2"))
        .stdout(predicate::str::is_empty());
    rec_lambda()
        .args(["trace", "--env", "mountain-car", "--start=0.7,0", "--actions", "1"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("--start"));
}

#[test]
fn trace_follows_a_policy_file() {
    let dir = TempDir::new().unwrap();
    let policy = dir.path().join("policy.csv");
    // Bang-bang on velocity: push right when moving right (velocity bin ≥ 10), else left.
    let mut text = String::from("state,action\n");
    for state in 0..400 {
        text += &format!("{state},{}\n", if state % 20 >= 10 { 2 } else { 0 });
    }
    fs::write(&policy, text).unwrap();
    let out = rec_lambda()
        .args(["trace", "--env", "mountain-car", "--start=-0.5,0", "--policy", policy.to_str().unwrap()])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let out = String::from_utf8(out).unwrap();
    assert!(out.lines().last().unwrap().ends_with(",true"), "the energy-pumping policy reaches the flag");
    assert!(out.lines().count() < 200);

    fs::write(&policy, "state,action\n0,1\n").unwrap();
    rec_lambda()
        .args(["trace", "--env", "mountain-car", "--policy", policy.to_str().unwrap()])
        .assert()
        .failure()
        .stderr(predicate::str::contains("state 1 has no action"));
}
