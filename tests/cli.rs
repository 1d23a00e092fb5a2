//! The `rec-lambda` binary as a user runs it.

mod common;
use common::rec_lambda;
use common::tree::paths;

use std::fs;
use std::path::Path;

use predicates::prelude::*;
use tempfile::TempDir;

const SMALL: &str = r#"
name = "small"
[environment]
kind = "crawler"
reward_noise_sd = 1.0
[agent]
gamma = 0.95
alpha = [0.1, 1.0]
lambda = [0.0, 0.9]
[exploration]
policy = ["egreedy", "vdbe-softmax"]
control = "rec-local"
[run]
runs = 20
steps = 300
seed = 7
"#;

fn write_experiment(dir: &TempDir, text: &str) -> std::path::PathBuf {
    let path = dir.path().join("experiment.toml");
    fs::write(&path, text).expect("temp dir is writable");
    path
}

/// Runs [`TINY`] into `dir/out`, which it returns.
fn run_tiny(dir: &TempDir) -> std::path::PathBuf {
    let file = write_experiment(dir, TINY);
    let out = dir.path().join("out");
    rec_lambda().args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()]).assert().success();
    out
}

fn read(path: &Path) -> String {
    fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn a_small_run_writes_the_three_files_with_the_named_columns() {
    let dir = TempDir::new().unwrap();
    let file = write_experiment(&dir, SMALL);
    let out = dir.path().join("out");
    rec_lambda()
        .args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .assert()
        .success()
        .stdout(predicate::str::contains("small: 8 cells x 20 runs"));

    let summary = read(&out.join("summary.csv"));
    let mut lines = summary.lines();
    assert_eq!(
        lines.next().unwrap(),
        "env,policy,control,alpha,lambda,gamma,reward_noise_sd,runs,mean,sem,ci95_low,ci95_high"
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 8, "2 α × 2 λ × 2 policies");
    // Sweep order: policy varies slower than α, α slower than λ.
    assert_eq!(rows[0][..5], ["crawler", "egreedy", "rec-local", "0.1", "0"]);
    assert_eq!(rows[1][..5], ["crawler", "egreedy", "rec-local", "0.1", "0.9"]);
    assert_eq!(rows[4][1], "vdbe-softmax");
    for row in &rows {
        assert_eq!(row[7], "20");
        let [mean, sem, low, high]: [f64; 4] = std::array::from_fn(|i| row[8 + i].parse().unwrap());
        assert!(sem > 0.0 && low < mean && mean < high, "{row:?}");
    }

    let curves = read(&out.join("curves.csv"));
    let mut lines = curves.lines();
    assert_eq!(lines.next().unwrap(), "env,policy,control,alpha,lambda,gamma,reward_noise_sd,bin,end,mean,sem");
    assert_eq!(lines.count(), 8 * 3, "300 steps in bins of 100");
    assert!(curves.contains(",0,100,") && curves.contains(",2,300,"));

    let manifest: serde_json::Value = serde_json::from_str(&read(&out.join("manifest.json"))).unwrap();
    assert_eq!(manifest["seed"], 7);
    assert_eq!(manifest["runs"], 20);
    assert_eq!(manifest["agent_steps"], 8 * 20 * 300);
    assert_eq!(manifest["cells"].as_array().unwrap().len(), 8);
    assert_eq!(manifest["cells"][0]["spec"]["agent"]["trace_threshold"], 0.001);
    let timing: serde_json::Value = serde_json::from_str(&read(&out.join("timing.json"))).unwrap();
    assert_eq!(timing["agent_steps"], 8 * 20 * 300);
    assert!(timing["wall_time_seconds"].as_f64().unwrap() > 0.0);
    assert!(timing["agent_steps_per_second"].as_f64().unwrap() > 0.0);
    assert!(timing["cells"].as_array().unwrap().iter().all(|c| c["computed_now"] == true));
    assert_eq!(manifest["crate_version"], env!("CARGO_PKG_VERSION"));
}

#[test]
fn results_are_byte_identical_for_one_and_two_threads() {
    let dir = TempDir::new().unwrap();
    let file = write_experiment(&dir, SMALL);
    let outputs: Vec<_> = ["1", "2"]
        .iter()
        .map(|threads| {
            let out = dir.path().join(format!("t{threads}"));
            rec_lambda()
                .args(["run", file.to_str().unwrap(), "--threads", threads, "--out", out.to_str().unwrap()])
                .assert()
                .success();
            out
        })
        .collect();
    for name in ["summary.csv", "curves.csv"] {
        assert_eq!(read(&outputs[0].join(name)), read(&outputs[1].join(name)), "{name} differs");
    }
}

#[test]
fn a_cell_gives_the_same_numbers_alone_as_inside_a_sweep() {
    let dir = TempDir::new().unwrap();
    let file = write_experiment(&dir, SMALL);
    let (all, one) = (dir.path().join("all"), dir.path().join("one"));
    rec_lambda().args(["run", file.to_str().unwrap(), "--out", all.to_str().unwrap()]).assert().success();
    rec_lambda()
        .args(["run", file.to_str().unwrap(), "--out", one.to_str().unwrap()])
        .args(["--set", "agent.alpha=1.0", "--set", "agent.lambda=0.9", "--set", "exploration.policy=egreedy"])
        .assert()
        .success();
    let row = read(&one.join("summary.csv")).lines().nth(1).unwrap().to_string();
    assert!(read(&all.join("summary.csv")).lines().any(|l| l == row), "{row} not in the sweep");
}

#[test]
fn overrides_accept_lists_ranges_runs_and_seed() {
    let dir = TempDir::new().unwrap();
    let file = write_experiment(&dir, SMALL);
    let out = dir.path().join("out");
    rec_lambda()
        .args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--runs", "3", "--seed", "9"])
        .args(["--set", "agent.lambda={ from = 0.0, to = 1.0, step = 0.25 }", "--set", "agent.alpha=[1]"])
        .assert()
        .success();
    let summary = read(&out.join("summary.csv"));
    assert_eq!(summary.lines().count(), 1 + 5 * 2, "5 λ × 1 α × 2 policies");
    assert!(summary.lines().skip(1).all(|l| l.split(',').nth(7) == Some("3")));
    let manifest: serde_json::Value = serde_json::from_str(&read(&out.join("manifest.json"))).unwrap();
    assert_eq!(manifest["seed"], 9);
}

/// Runs with a broken setting: exit code ≠ 0, a message naming `needle`, no output.
fn assert_rejected(text: &str, extra: &[&str], needle: &str) {
    assert_rejected_naming(text, extra, &[needle]);
}

/// Runs with a broken setting: exit code ≠ 0 within 10 seconds (a run
/// killed by the timeout, or aborted, has no message), a message containing
/// every one of `needles`, no output.
fn assert_rejected_naming(text: &str, extra: &[&str], needles: &[&str]) {
    let dir = TempDir::new().unwrap();
    let file = write_experiment(&dir, text);
    let out = dir.path().join("out");
    let mut assert = rec_lambda()
        .args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .args(extra)
        .timeout(std::time::Duration::from_secs(10))
        .assert()
        .failure();
    for needle in needles {
        assert = assert.stderr(predicate::str::contains(*needle));
    }
    assert!(!out.exists(), "{extra:?}: nothing may be written for a rejected experiment");
}

/// The shipped two-goal experiment: valid, and checked whole before any run.
const TWO_GOALS: &str = include_str!("../experiments/mountain-car-two-goals.toml");

/// The library's refusals (crates/sweep/tests/validation.rs, one test per
/// rule) reach the user whole: the key, the value and what is allowed.
#[test]
fn the_binary_refuses_bad_settings_and_writes_nothing() {
    assert_rejected_naming(
        &SMALL.replace("lambda = [0.0, 0.9]", "lambda = 1.5"),
        &[],
        &["agent.lambda", "1.5", "0 ≤ lambda ≤ 1"],
    );
    assert_rejected_naming(
        &SMALL.replace("alpha = [0.1, 1.0]", "alhpa = [0.1, 1.0]"),
        &[],
        &["agent.alhpa", "alpha, gamma, lambda"],
    );
    assert_rejected_naming(
        SMALL,
        &["--set", "agent.lambda={ from = 0.0, to = 1.0, step = 0 }"],
        &["agent.lambda.step", "a step > 0"],
    );
    assert_rejected_naming(
        SMALL,
        &["--set", "exploration.policy=egreedy", "--set", "exploration.control=fixed", "--set", "exploration.value=2"],
        &["exploration.value", "0 ≤ value ≤ 1"],
    );
    assert_rejected_naming(
        TWO_GOALS,
        &["--set", "environment.right_goal_reward=1e300"],
        &["environment.right_goal_reward", "1e100"],
    );
    assert_rejected_naming(SMALL, &["--set", "run.runs=0"], &["run.runs", "an integer ≥ 1"]);
    assert_rejected_naming(
        SMALL,
        &["--set", "exploration.policy=softmax", "--set", "rec.softmax.theta_min=-800"],
        &[
            "`rec.softmax.theta_min` = -800 is not allowed: use -700 ≤ theta_min ≤ 700 (θ is the log of the τ of softmax)",
        ],
    );
}

#[test]
fn an_unknown_key_is_named() {
    assert_rejected(&SMALL.replace("gamma = 0.95", "gamma = 0.95\ngama = 0.9"), &[], "agent.gama");
    assert_rejected(SMALL, &["--set", "agent.lamda=0.5"], "agent.lamda");
    assert_rejected(&format!("{SMALL}\n[output]\ndir = \"x\""), &[], "output");
}

#[test]
fn lambda_out_of_range_is_named_with_the_allowed_range() {
    assert_rejected(SMALL, &["--set", "agent.lambda=1.5"], "agent.lambda");
    assert_rejected(SMALL, &["--set", "agent.lambda=1.5"], "0 ≤ lambda ≤ 1");
    assert_rejected(SMALL, &["--set", "agent.lambda=[0.5, -0.1]"], "agent.lambda");
}

#[test]
fn an_unknown_policy_is_named_with_the_choices() {
    assert_rejected(SMALL, &["--set", "exploration.policy=greedy"], "exploration.policy");
    assert_rejected(SMALL, &["--set", "exploration.policy=greedy"], "egreedy, softmax, mbe, vdbe-softmax");
}

#[test]
fn a_missing_file_is_named() {
    let dir = TempDir::new().unwrap();
    let missing = dir.path().join("nope.toml");
    rec_lambda()
        .args(["run", missing.to_str().unwrap()])
        .current_dir(dir.path())
        .assert()
        .failure()
        .stderr(predicate::str::contains("nope.toml"));
    assert!(!dir.path().join("results").exists());
}

#[test]
fn other_bad_input_is_rejected_with_the_setting_named() {
    assert_rejected(SMALL, &["--set", "run.runs=0"], "run.runs");
    assert_rejected(SMALL, &["--set", "agent.alpha=0"], "agent.alpha");
    assert_rejected(SMALL, &["--set", "agent.gamma=\"high\""], "agent.gamma");
    assert_rejected(SMALL, &["--set", "exploration.control=fixed"], "exploration.value");
    assert_rejected(SMALL, &["--set", "exploration.value=0.1"], "exploration.value");
    assert_rejected(SMALL, &["--set", "agent.lambda={ from = 1.0, to = 0.0, step = 0.1 }"], "agent.lambda.to");
    assert_rejected(SMALL, &["--set", "rec.sigma_min=6"], "rec.sigma_max");
    assert_rejected(SMALL, &["--set", "run.runs=[1, 2]"], "run.runs");
    assert_rejected(SMALL, &["--set", "lambda"], "section.key=value");
    assert_rejected("name = \"x\"\n[agent\n", &[], "TOML");
}

/// A one-cell experiment of one short run.
const TINY: &str = r#"
name = "tiny"
environment.kind = "crawler"
agent = { alpha = 1.0, gamma = 0.95, lambda = 0.9 }
exploration = { policy = "egreedy", control = "rec-local" }
run = { runs = 1, steps = 100 }
"#;

#[test]
fn too_many_threads_are_refused_with_the_limit() {
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let limit = (8 * cores).to_string();
    assert_rejected(TINY, &["--threads", "100000"], "--threads 100000: use at most");
    assert_rejected(TINY, &["--threads", "100000"], &limit);
    let too_many = (8 * cores + 1).to_string();
    assert_rejected(TINY, &["--threads", &too_many], "the results are the same for any count");
    let dir = TempDir::new().unwrap();
    let file = write_experiment(&dir, TINY);
    let out = dir.path().join("out");
    rec_lambda()
        .args(["run", file.to_str().unwrap(), "--threads", &limit, "--out", out.to_str().unwrap()])
        .assert()
        .success()
        .stdout(predicate::str::contains(format!("on {limit} threads")));
}

#[test]
fn a_seed_beyond_the_largest_names_the_largest() {
    // clap refuses it (exit code 2) before anything is read or written.
    for flag in ["--seed", "--runs"] {
        let dir = TempDir::new().unwrap();
        let file = write_experiment(&dir, TINY);
        let out = dir.path().join("out");
        rec_lambda()
            .args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), flag, "18446744073709551615"])
            .assert()
            .code(2)
            .stderr(predicate::str::contains("9223372036854775807").and(predicate::str::contains(flag)));
        assert!(!out.exists());
    }
    let dir = TempDir::new().unwrap();
    rec_lambda()
        .args(["reproduce", "fig2", "--quick", "--seed", "9223372036854775808", "--out"])
        .arg(dir.path())
        .assert()
        .code(2)
        .stderr(predicate::str::contains("9223372036854775807"));
    assert!(paths(dir.path()).is_empty());
    // The largest seed itself is a seed.
    let file = write_experiment(&dir, TINY);
    let out = dir.path().join("out");
    rec_lambda()
        .args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--seed", "9223372036854775807"])
        .assert()
        .success();
    let manifest: serde_json::Value = serde_json::from_str(&read(&out.join("manifest.json"))).unwrap();
    assert_eq!(manifest["seed"], 9223372036854775807_u64);
}

#[test]
fn counts_are_described_as_what_is_allowed() {
    let keys = rec_lambda().arg("keys").assert().success().get_output().stdout.clone();
    let keys = String::from_utf8(keys).unwrap();
    for key in ["run.runs", "run.steps", "run.episodes", "run.max_episode_steps", "run.curve_bin"] {
        assert!(keys.contains(&format!("| `{key}` | an integer ≥ 1 |")), "{key}");
    }
    assert_rejected(TINY, &["--set", "run.runs=0"], "`run.runs` = 0 is not allowed: use an integer ≥ 1");
    assert_rejected(TINY, &["--set", "run.steps=0"], "`run.steps` = 0 is not allowed: use an integer ≥ 1");
}

#[test]
fn a_name_must_be_one_safe_path_component() {
    for bad in ["../../etc", "", "a/b", ".hidden", "..", "a b", "/abs"] {
        let dir = TempDir::new().unwrap();
        let here = dir.path().join("a/b");
        fs::create_dir_all(&here).unwrap();
        let file = write_experiment(&dir, TINY);
        rec_lambda()
            .current_dir(&here)
            .args(["run", file.to_str().unwrap(), "--set", &format!("name={bad:?}")])
            .assert()
            .failure()
            .stderr(
                predicate::str::contains(format!("`name` = {bad:?} is not allowed"))
                    .and(predicate::str::contains("letters, digits"))
                    .and(predicate::str::contains("--out")),
            );
        assert_eq!(paths(dir.path()), [Path::new("a"), Path::new("a/b"), Path::new("experiment.toml")], "{bad:?}");
    }
}

/// Runs TINY's two shards (a 2-cell sweep) into `dir/sh1` and `dir/sh2`.
fn two_shards(dir: &TempDir) -> (std::path::PathBuf, [std::path::PathBuf; 2]) {
    let file = write_experiment(dir, &TINY.replace("lambda = 0.9", "lambda = [0.0, 0.9]"));
    let shards = [dir.path().join("sh1"), dir.path().join("sh2")];
    for (i, shard) in shards.iter().enumerate() {
        rec_lambda()
            .args(["run", file.to_str().unwrap(), "--shard", &format!("{}/2", i + 1), "--out"])
            .arg(shard)
            .assert()
            .success();
    }
    (file, shards)
}

#[test]
fn merge_refuses_a_shard_given_twice_and_an_output_among_its_inputs() {
    let dir = TempDir::new().unwrap();
    let (_, [sh1, sh2]) = two_shards(&dir);
    let before = paths(dir.path());
    let merged = dir.path().join("merged");
    rec_lambda()
        .arg("merge")
        .args([&sh1, &sh1, &sh2])
        .arg("--out")
        .arg(&merged)
        .assert()
        .failure()
        .stderr(predicate::str::contains("sh1 is given twice: give each shard's directory once"));
    // The same directory under another name.
    rec_lambda()
        .current_dir(dir.path())
        .args(["merge", "sh1", "./sh1/", "sh2", "--out", "merged"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("./sh1/ is given twice (also as sh1)"));
    rec_lambda()
        .arg("merge")
        .args([&sh1, &sh2])
        .arg("--out")
        .arg(&sh2)
        .assert()
        .failure()
        .stderr(predicate::str::contains("is one of the shard directories being merged"));
    assert_eq!(paths(dir.path()), before, "nothing written");
    rec_lambda()
        .arg("merge")
        .args([&sh1, &sh2])
        .arg("--out")
        .arg(&merged)
        .assert()
        .success()
        .stdout(predicate::str::contains("tiny: merged 2 shards (2 cells x 1 run) -> "));
}

#[test]
fn a_shard_is_refused_in_another_shards_directory_unless_forced() {
    let dir = TempDir::new().unwrap();
    let (file, [sh1, _]) = two_shards(&dir);
    let before = fs::read(sh1.join("parts/config.json")).unwrap();
    let parts = paths(&sh1);
    let shard_2_into_1 = || {
        let mut command = rec_lambda();
        command.args(["run", file.to_str().unwrap(), "--shard", "2/2", "--out"]).arg(&sh1);
        command
    };
    shard_2_into_1().assert().failure().stderr(
        predicate::str::contains("holds shard 1/2 of this experiment, not 2/2")
            .and(predicate::str::contains("--force")),
    );
    assert_eq!(fs::read(sh1.join("parts/config.json")).unwrap(), before);
    assert_eq!(paths(&sh1), parts, "nothing written");
    // Its own shard resumes; --force discards the other's parts.
    rec_lambda()
        .args(["run", file.to_str().unwrap(), "--shard", "1/2", "--out"])
        .arg(&sh1)
        .assert()
        .success()
        .stdout(predicate::str::contains("1 work item (1 already done)"));
    shard_2_into_1().arg("--force").assert().success();
}

#[test]
fn plot_names_a_missing_or_unfinished_directory_once() {
    let dir = TempDir::new().unwrap();
    let missing = dir.path().join("no-such-dir");
    let output = rec_lambda().arg("plot").arg(&missing).assert().failure().get_output().stderr.clone();
    let message = String::from_utf8(output).unwrap();
    assert_eq!(message.matches(&*missing.display().to_string()).count(), 1, "{message}");
    assert!(message.contains("is not a directory") && !message.contains("os error"), "{message}");
    let (_, [sh1, _]) = two_shards(&dir);
    rec_lambda()
        .arg("plot")
        .arg(&sh1)
        .assert()
        .failure()
        .stderr(predicate::str::contains("is not a results directory").and(predicate::str::contains("merge")));
    assert!(!sh1.join("figures").exists());
}

/// `run` writes tables only; its last line is the command that draws them,
/// and that command works. A shard, which cannot be drawn before `merge`,
/// prints no such line.
#[test]
fn run_prints_the_command_that_draws_its_figures() {
    let dir = TempDir::new().unwrap();
    let file = write_experiment(&dir, TINY);
    let out = dir.path().join("out");
    let output = rec_lambda().args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()]).assert().success();
    let stdout = String::from_utf8(output.get_output().stdout.clone()).unwrap();
    let last = stdout.lines().last().unwrap();
    assert_eq!(last, format!("figures: rec-lambda plot {}", out.display()));
    let plot: Vec<&str> = last.strip_prefix("figures: rec-lambda ").unwrap().split(' ').collect();
    rec_lambda().args(&plot).assert().success();
    assert!(out.join("figures").join("mean-vs-lambda.png").exists());

    let shard = dir.path().join("shard");
    rec_lambda()
        .args(["run", file.to_str().unwrap(), "--shard", "1/2", "--out", shard.to_str().unwrap()])
        .assert()
        .success()
        .stdout(predicate::str::contains("figures:").not());
}

#[test]
fn plot_and_trace_name_the_manifest_field_that_is_missing() {
    let dir = TempDir::new().unwrap();
    let out = run_tiny(&dir);
    let manifest_path = out.join("manifest.json");
    let written = read(&manifest_path);
    let without = |field: &str| {
        let mut manifest: serde_json::Value = serde_json::from_str(&written).unwrap();
        manifest.as_object_mut().unwrap().remove(field).unwrap_or_else(|| panic!("the manifest has {field}"));
        fs::write(&manifest_path, serde_json::to_string_pretty(&manifest).unwrap()).unwrap();
    };
    let names = |field: &str| {
        predicate::str::contains(manifest_path.display().to_string())
            .and(predicate::str::contains(format!("missing field `{field}`")))
    };
    without("name");
    rec_lambda().arg("plot").arg(&out).assert().failure().stderr(names("name"));
    assert!(!out.join("figures").exists());
    without("config_hash");
    rec_lambda().args(["trace", "--cell", "0", "--from"]).arg(&out).assert().failure().stderr(names("config_hash"));
}

#[test]
fn counts_of_one_are_singular() {
    let dir = TempDir::new().unwrap();
    let file = write_experiment(&dir, TINY);
    let out = dir.path().join("out");
    rec_lambda()
        .args(["run", file.to_str().unwrap(), "--threads", "1", "--out", out.to_str().unwrap()])
        .assert()
        .success()
        .stdout(
            predicate::str::contains("tiny: 1 cell x 1 run, 100 agent steps in ")
                .and(predicate::str::contains(" on 1 thread) -> ")),
        );
    let shard = dir.path().join("shard");
    rec_lambda()
        .args(["run", file.to_str().unwrap(), "--shard", "1/1", "--out", shard.to_str().unwrap()])
        .assert()
        .success()
        .stdout(predicate::str::contains("tiny shard 1/1: 1 work item (0 already done)"));
    let merged = dir.path().join("merged");
    rec_lambda()
        .arg("merge")
        .arg(&shard)
        .arg("--out")
        .arg(&merged)
        .assert()
        .success()
        .stdout(predicate::str::contains("tiny: merged 1 shard (1 cell x 1 run) -> "));
}

/// A `summary.csv` with a header and no rows is refused with the file, what
/// is missing and the fix: an error, not a panic.
#[test]
fn plot_refuses_an_empty_summary() {
    let dir = TempDir::new().unwrap();
    let out = run_tiny(&dir);
    let summary = out.join("summary.csv");
    let header = fs::read_to_string(&summary).unwrap().lines().next().unwrap().to_string();
    fs::write(&summary, header + "\n").unwrap();
    rec_lambda()
        .arg("plot")
        .arg(&out)
        .assert()
        .code(1)
        .stderr(predicate::str::contains(format!("{} has a header and no rows", summary.display())))
        .stderr(predicate::str::contains("rerun `rec-lambda run`"))
        .stderr(predicate::str::contains("panicked").not());
    assert!(!out.join("figures").exists());
}

/// `run.runs = 10^12` aborted (2 TB allocated before the first run) and
/// `2^63 - 1` panicked (capacity overflow).
#[test]
fn more_runs_than_a_cell_can_hold_are_refused() {
    for runs in ["1000000000000", "9223372036854775807"] {
        assert_rejected_naming(
            TINY,
            &["--set", &format!("run.runs={runs}")],
            &[&format!("`run.runs` = {runs} is not allowed"), "at most 1000000 runs per cell"],
        );
    }
    assert_rejected_naming(TINY, &["--runs", "1000001"], &["`run.runs` = 1000001 is not allowed"]);
}

/// `--shard 1/18446744073709551615` spun for ever planning the work.
#[test]
fn more_shards_than_the_most_are_refused() {
    assert_rejected_naming(
        TINY,
        &["--shard", "1/18446744073709551615"],
        &["--shard", "`1/18446744073709551615`", "1 ≤ I ≤ N ≤ 10000"],
    );
}

/// `run.max_episode_steps = 10^18` on a task whose goal is not reached ran
/// for ever, silently outside a terminal.
#[test]
fn runs_longer_than_can_be_finished_are_refused() {
    assert_rejected_naming(
        TWO_GOALS,
        &["--runs", "1", "--set", "run.episodes=1", "--set", "run.max_episode_steps=1000000000000000000"],
        &["`run.max_episode_steps` = 1000000000000000000 is not allowed", "max_episode_steps ≤ 1000000000000"],
    );
}

/// `run` into a directory holding `q/` and `policy/` folders it did not
/// write deleted both, and every file in them, silently.
#[test]
fn run_refuses_tables_folders_it_did_not_write_and_keeps_their_files() {
    let dir = TempDir::new().unwrap();
    let file = write_experiment(&dir, TINY);
    let out = dir.path().join("out");
    for folder in ["q", "policy"] {
        fs::create_dir_all(out.join(folder)).unwrap();
        fs::write(out.join(folder).join("mine.txt"), "the user's").unwrap();
    }
    rec_lambda()
        .args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .assert()
        .failure()
        .stderr(predicate::str::contains("not marked as rec-lambda's"))
        .stderr(predicate::str::contains("it holds policy, q"))
        .stderr(predicate::str::contains("another --out"));
    for folder in ["q", "policy"] {
        assert_eq!(read(&out.join(folder).join("mine.txt")), "the user's");
    }
    // Refused before anything was written: no lock, no marker, no parts.
    let mut names: Vec<String> =
        fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    names.sort();
    assert_eq!(names, ["policy", "q"]);
}

/// `--out /` was accepted and wrote results and `parts/` into the root; the
/// home directory (here a temporary `HOME`) the same.
#[test]
fn the_root_and_home_directories_are_refused_as_outputs() {
    let dir = TempDir::new().unwrap();
    let file = write_experiment(&dir, TINY);
    let home = dir.path().join("home");
    fs::create_dir(&home).unwrap();
    let home_via_dot_dot = home.join("sub/..");
    let cases: [(&str, &str, &str); 4] = [
        ("run", "/", "the root directory"),
        ("run", home.to_str().unwrap(), "the home directory"),
        ("run", home_via_dot_dot.to_str().unwrap(), "the home directory"),
        ("reproduce", home.to_str().unwrap(), "the home directory"),
    ];
    for (command, out, what) in cases {
        let args: Vec<&str> = if command == "run" {
            vec!["run", file.to_str().unwrap(), "--out", out]
        } else {
            vec!["reproduce", "fig2", "--quick", "--out", out]
        };
        rec_lambda()
            .env("HOME", &home)
            .args(&args)
            .assert()
            .failure()
            .stderr(predicate::str::contains(format!("--out {out} is {what}")));
    }
    rec_lambda()
        .env("HOME", &home)
        .args(["merge", dir.path().join("none").to_str().unwrap(), "--out", "/tmp/.."])
        .assert()
        .failure()
        .stderr(predicate::str::contains("is the root directory"));
    assert!(fs::read_dir(&home).unwrap().next().is_none(), "nothing written in HOME");
}
