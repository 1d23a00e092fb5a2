//! Golden outputs of small runs of every shipped experiment file (see
//! `common/golden.rs`); `reproduce all --quick` is compared in
//! `tests/reproduce.rs`, which runs it anyway.

mod common;
use common::golden::check;
use common::rec_lambda;

use tempfile::TempDir;

/// Runs `rec-lambda run FILE ARGS…` into a temporary directory and checks it.
fn run_case(name: &str, file: &str, args: &[&str]) {
    let dir = TempDir::new().unwrap();
    let out = dir.path().join(name);
    rec_lambda().args(["run", file]).args(args).args(["--out", out.to_str().unwrap()]).assert().success();
    check(name, &out);
}

#[test]
fn crawler_small_run_is_unchanged() {
    run_case("crawler", "experiments/crawler.toml", &["--runs", "3", "--set", "run.steps=300"]);
}

#[test]
fn two_goal_mountain_car_small_run_is_unchanged() {
    run_case(
        "mountain-car-two-goals",
        "experiments/mountain-car-two-goals.toml",
        &["--runs", "2", "--set", "run.episodes=4"],
    );
}

#[test]
fn settings_added_later_at_their_defaults_change_nothing() {
    // λ and α slots fixed, the paper's raw advantage and A1:33's ρ, set
    // explicitly: the same bytes as the files that do not name them.
    let fixed =
        ["--set", "meta.lambda.control=fixed", "--set", "meta.alpha.control=fixed", "--set", "rec.advantage=raw"];
    let crawler = [&["--runs", "3", "--set", "run.steps=300", "--set", "rec.rho=discounted"][..], &fixed].concat();
    run_case("crawler", "experiments/crawler.toml", &crawler);
    let car = [&["--runs", "2", "--set", "run.episodes=4"][..], &fixed].concat();
    run_case("mountain-car-two-goals", "experiments/mountain-car-two-goals.toml", &car);
}

#[test]
fn mountain_car_small_run_is_unchanged() {
    run_case("mountain-car", "experiments/mountain-car.toml", &["--runs", "3", "--set", "run.episodes=30"]);
}

#[test]
fn fixed_controls_and_options_are_unchanged() {
    // The settings the shipped files leave at their defaults: fixed values,
    // zeroed other traces, another Θ, REC bounds and Boltzmann temperature.
    run_case(
        "crawler-options",
        "experiments/crawler.toml",
        &[
            "--runs",
            "9",
            "--set",
            "run.steps=400",
            "--set",
            "agent.alpha=0.5",
            "--set",
            "agent.lambda=[0, 0.7]",
            "--set",
            "agent.zero_other_traces=[false, true]",
            "--set",
            "agent.trace_threshold=0.01",
            "--set",
            "exploration.control=[fixed, rec-local]",
            "--set",
            "exploration.policy=[egreedy, vdbe-softmax]",
            "--set",
            "exploration.value=0.3",
            "--set",
            "exploration.boltzmann_temperature=0.5",
            "--set",
            "rec.sigma_init=0.2",
            "--set",
            "run.curve_bin=70",
        ],
    );
}

#[test]
fn toy_text_small_runs_are_unchanged() {
    // Gymnasium's toy-text tasks: their tables, start draws and step limits.
    run_case("frozen-lake", "experiments/frozen-lake.toml", &["--runs", "3", "--set", "run.episodes=40"]);
    run_case(
        "cliff-walking",
        "experiments/cliff-walking.toml",
        &["--runs", "2", "--set", "run.episodes=10", "--set", "environment.is_slippery=true"],
    );
    run_case(
        "taxi",
        "experiments/taxi.toml",
        &[
            "--runs",
            "2",
            "--set",
            "run.episodes=10",
            "--set",
            "exploration.control=fixed",
            "--set",
            "exploration.value=[0.05, 0.2]",
        ],
    );
}
