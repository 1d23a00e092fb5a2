//! `runs.csv` (issue 29): one row per cell and run, the per-run scores that
//! `summary.csv` averages, the same bytes however the work was split.

mod common;
use common::rec_lambda;

use std::fs;
use std::path::Path;

use tempfile::TempDir;

/// Two cells of 20 runs (three chunks each: 8 + 8 + 4).
const CRAWLER: &str = r#"
name = "runs"
environment.kind = "crawler"
agent = { alpha = 1.0, gamma = 0.95, lambda = [0.0, 0.9] }
exploration = { policy = "egreedy", control = "rec-local" }
run = { runs = 20, steps = 200, seed = 3 }
"#;

const CAR: &str = r#"
name = "car"
environment.kind = "two-goal-mountain-car"
agent = { alpha = 0.5, gamma = 1.0, lambda = 0.5 }
exploration = { policy = "softmax", control = "rec-global" }
run = { runs = 5, episodes = 6 }
"#;

fn run(dir: &Path, text: &str, out: &str, extra: &[&str]) -> std::path::PathBuf {
    let file = dir.join(format!("{out}.toml"));
    fs::write(&file, text).unwrap();
    let out = dir.join(out);
    rec_lambda().arg("run").arg(&file).arg("--out").arg(&out).args(extra).assert().success();
    out
}

/// A CSV file as its header and rows.
fn table(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let header = reader.headers().unwrap().iter().map(String::from).collect();
    let rows = reader.records().map(|r| r.unwrap().iter().map(String::from).collect()).collect();
    (header, rows)
}

#[test]
fn every_run_has_a_row_and_the_summary_is_their_mean() {
    let dir = TempDir::new().unwrap();
    let out = run(dir.path(), CRAWLER, "crawler", &[]);
    let (header, rows) = table(&out.join("runs.csv"));
    assert_eq!(header.join(","), "env,policy,control,alpha,lambda,gamma,run,mean");
    assert_eq!(rows.len(), 2 * 20);
    let (summary_header, summary) = table(&out.join("summary.csv"));
    let column = |name: &str| summary_header.iter().position(|c| c == name).unwrap();
    for (cell, summary_row) in summary.iter().enumerate() {
        let mine = &rows[cell * 20..(cell + 1) * 20];
        // The settings as in summary.csv, the runs in order.
        for (run, row) in mine.iter().enumerate() {
            assert_eq!(row[..6], summary_row[..6]);
            assert_eq!(row[6], run.to_string());
        }
        let values: Vec<f64> = mine.iter().map(|r| r[7].parse().unwrap()).collect();
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let sd = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        let (want_mean, want_sem): (f64, f64) =
            (summary_row[column("mean")].parse().unwrap(), summary_row[column("sem")].parse().unwrap());
        assert!((mean - want_mean).abs() <= 1e-12 * want_mean.abs(), "cell {cell}: {mean} vs {want_mean}");
        assert!((sd / n.sqrt() - want_sem).abs() <= 1e-9 * want_sem, "cell {cell}: sem");
    }
}

#[test]
fn an_episodic_run_keeps_its_rates_and_length() {
    let dir = TempDir::new().unwrap();
    let out = run(dir.path(), CAR, "car", &[]);
    let (header, rows) = table(&out.join("runs.csv"));
    let at = |name: &str| header.iter().position(|c| c == name).unwrap_or_else(|| panic!("no {name}: {header:?}"));
    assert_eq!(
        header[at("run") + 1..],
        ["mean", "right_goal_rate", "left_goal_rate", "timeout_rate", "mean_episode_length"]
    );
    assert_eq!(rows.len(), 5);
    assert!(rows.iter().any(|r| r[at("timeout_rate")] != "1"), "some run reaches a goal");
    for row in &rows {
        let value = |name: &str| row[at(name)].parse::<f64>().unwrap();
        let rates = ["right_goal_rate", "left_goal_rate", "timeout_rate"].map(value);
        // Each of 6 episodes ends one way: the rates are sixths summing to 1.
        assert!(rates.iter().all(|r| (0.0..=1.0).contains(r) && (r * 6.0 - (r * 6.0).round()).abs() < 1e-12));
        assert!((rates.iter().sum::<f64>() - 1.0).abs() < 1e-12, "{row:?}");
        assert!((1.0..=1000.0).contains(&value("mean_episode_length")));
    }
}

#[test]
fn runs_csv_is_the_same_resumed_sharded_split_and_merged() {
    let dir = TempDir::new().unwrap();
    let whole = fs::read(run(dir.path(), CRAWLER, "whole", &[]).join("runs.csv")).unwrap();
    // One cell: three shards split its runs (chunks), merged in order.
    let one_cell = CRAWLER.replace("lambda = [0.0, 0.9]", "lambda = 0.9");
    let single = fs::read(run(dir.path(), &one_cell, "single", &[]).join("runs.csv")).unwrap();
    let shards: Vec<_> =
        (1..=3).map(|i| run(dir.path(), &one_cell, &format!("shard{i}"), &["--shard", &format!("{i}/3")])).collect();
    let merged = dir.path().join("merged");
    rec_lambda().arg("merge").args(&shards).arg("--out").arg(&merged).assert().success();
    assert_eq!(fs::read(merged.join("runs.csv")).unwrap(), single);
    // Resumed: every part read back.
    let again = run(dir.path(), CRAWLER, "whole", &[]);
    assert_eq!(fs::read(again.join("runs.csv")).unwrap(), whole);
    // The single cell's rows are the sweep's second cell's.
    let tail: Vec<&str> = std::str::from_utf8(&whole).unwrap().lines().skip(21).collect();
    let single_rows: Vec<&str> = std::str::from_utf8(&single).unwrap().lines().skip(1).collect();
    assert_eq!(tail, single_rows);
}
