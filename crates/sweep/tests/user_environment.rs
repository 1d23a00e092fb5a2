//! A user's own task runs through the same sweeps, resume and result files
//! as the built-in ones (`examples/gridworld.rs`).

#[path = "../../../examples/gridworld.rs"]
mod gridworld;

use std::fs;

use rec_lambda::experiment::Registry;
use rec_lambda_sweep::config::Experiment;
use tempfile::TempDir;

#[test]
fn a_registered_gridworld_sweeps_resumes_and_writes_named_columns() {
    let dir = TempDir::new().unwrap();
    let out = dir.path().join("gridworld");
    let first = gridworld::run(&out).unwrap();
    assert_eq!((first.items, first.resumed), (2, 0), "two cells, both computed");
    let summary = fs::read_to_string(out.join("summary.csv")).unwrap();
    let mut lines = summary.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&header[..8], ["env", "policy", "control", "alpha", "lambda", "gamma", "size", "slip"]);
    // The episodic metrics of a one-goal task, each where its name says.
    for metric in ["mean", "goal_rate", "timeout_rate", "mean_episode_length"] {
        assert!(header.contains(&metric), "{metric} in {header:?}");
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 2);
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    for row in &rows {
        assert_eq!(&row[..3], ["gridworld", "egreedy", "rec-global"]);
        // 6 × 6 grid: the shortest path takes 10 steps (return −10); a
        // random walk with a 200-step limit does far worse. It learned:
        let mean_return: f64 = row[column("mean")].parse().unwrap();
        assert!(mean_return > -60.0, "mean return {mean_return}");
        let goal_rate: f64 = row[column("goal_rate")].parse().unwrap();
        let timeouts: f64 = row[column("timeout_rate")].parse().unwrap();
        assert!((goal_rate + timeouts - 1.0).abs() < 1e-12, "every episode ends at the goal or the limit");
    }
    assert_eq!(rows[0][column("lambda")], "0");
    assert_eq!(rows[1][column("lambda")], "0.9");

    // A rerun resumes both cells and writes the same bytes.
    let second = gridworld::run(&out).unwrap();
    assert_eq!((second.items, second.resumed), (2, 2));
    assert_eq!(fs::read_to_string(out.join("summary.csv")).unwrap(), summary);
}

#[test]
fn a_user_environment_is_validated_by_its_own_builder_and_unknown_without_registration() {
    let bad = gridworld::EXPERIMENT.replace("slip = 0.1", "slip = 1.5");
    let mut registry = Registry::new();
    registry.register::<gridworld::Gridworld>().unwrap();
    let err = Experiment::from_toml_with(&bad, &[], &registry).unwrap_err().to_string();
    assert!(err.contains("environment.slip") && err.contains("0 ≤ slip ≤ 1"), "{err}");

    // Unregistered, its settings are unknown, and so is its name.
    let err = Experiment::from_toml(gridworld::EXPERIMENT, &[]).unwrap_err().to_string();
    assert!(err.contains("unknown setting `environment.size`"), "{err}");
    let bare = "name = \"g\"\n[environment]\nkind = \"gridworld\"\n[agent]\nalpha = 0.5\ngamma = 1.0\nlambda = 0.0\n\
                [exploration]\npolicy = \"egreedy\"\ncontrol = \"rec-global\"\n[run]\nruns = 2\nepisodes = 3\n";
    let err = Experiment::from_toml(bare, &[]).unwrap_err().to_string();
    assert!(
        err.contains("environment.kind") && err.contains("one of crawler, mountain-car, two-goal-mountain-car"),
        "{err}"
    );
    assert!(Experiment::from_toml_with(bare, &[], &registry).is_ok());

    assert!(registry.register::<gridworld::Gridworld>().unwrap_err().to_string().contains("already registered"));
}
