//! Validation: every setting is checked before any run starts, and a bad one
//! is refused with a message that names the setting (its dotted key), the
//! value given and what is allowed. One test per rule. That the binary
//! refuses them (exit code, the message on stderr, nothing written) is tested
//! with the command line, in the workspace's `tests/cli.rs`.

use rec_lambda_sweep::config::{Experiment, Override};

/// A valid crawler experiment; each test breaks one setting.
const CRAWLER: &str = r#"
name = "valid"
[environment]
kind = "crawler"
[agent]
alpha = 0.5
gamma = 0.95
lambda = 0.9
[exploration]
policy = "egreedy"
control = "rec-local"
[run]
runs = 2
steps = 100
"#;

/// A valid two-goal experiment.
const TWO_GOALS: &str = r#"
name = "valid-episodic"
[environment]
kind = "two-goal-mountain-car"
[agent]
alpha = 0.5
gamma = 1.0
lambda = 0.9
[exploration]
policy = "softmax"
control = "rec-global"
[run]
runs = 2
episodes = 3
"#;

/// The error of `text` with `sets` (as `--set` gives them) applied.
fn error(text: &str, sets: &[&str]) -> String {
    let overrides: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    match Experiment::from_toml(text, &overrides) {
        Ok(e) => panic!("{sets:?} should be refused, got {} cells", e.cells.len()),
        Err(e) => e.to_string(),
    }
}

/// `text` with `sets` is refused with a message containing every needle
/// (the dotted key, the value, the allowed range).
fn assert_refused(text: &str, sets: &[&str], needles: &[&str]) {
    let message = error(text, sets);
    for needle in needles {
        assert!(message.contains(needle), "{sets:?}: the message lacks {needle:?}:\n{message}");
    }
}

#[test]
fn the_bases_are_valid() {
    assert_eq!(Experiment::from_toml(CRAWLER, &[]).unwrap().cells.len(), 1);
    assert_eq!(Experiment::from_toml(TWO_GOALS, &[]).unwrap().cells.len(), 1);
}

#[test]
fn an_unknown_key_is_named_with_the_keys_allowed_there() {
    let text = CRAWLER.replace("lambda = 0.9", "lamda = 0.9");
    let message = error(&text, &[]);
    for needle in ["unknown setting `agent.lamda`", "allowed in [agent]", "alpha, gamma, lambda"] {
        assert!(message.contains(needle), "{message}");
    }
    assert_refused(CRAWLER, &["run.step=5"], &["`run.step`", "in [run]", "steps"]);
    assert_refused(&format!("nmae = \"x\"\n{CRAWLER}"), &[], &["`nmae`", "at the top level", "name"]);
    assert_refused(&format!("{CRAWLER}[output]\ndir = \"x\"\n"), &[], &["`output`", "environment, exploration"]);
    assert_refused(
        CRAWLER,
        &["agent.lambda={ from = 0.0, to = 1.0, stop = 0.5 }"],
        &["`agent.lambda.stop`", "from, to, step"],
    );
    // Written for another task: named too.
    assert_refused(CRAWLER, &["environment.right_goal_reward=5"], &["`environment.right_goal_reward`", "no cell uses"]);
}

#[test]
fn alpha_outside_zero_exclusive_to_one_is_refused() {
    for bad in ["0", "-0.1", "1.5"] {
        assert_refused(
            CRAWLER,
            &[&format!("agent.alpha={bad}")],
            &["`agent.alpha`", &format!("= {bad} "), "0 < alpha ≤ 1"],
        );
    }
    // In a sweep the message also names the cell.
    assert_refused(
        CRAWLER,
        &["agent.alpha=[0.5, 2]"],
        &["`agent.alpha` = 2 ", "0 < alpha ≤ 1", "in the cell alpha = 2"],
    );
}

#[test]
fn lambda_outside_zero_to_one_is_refused() {
    for bad in ["-0.1", "1.5"] {
        assert_refused(
            CRAWLER,
            &[&format!("agent.lambda={bad}")],
            &["`agent.lambda`", &format!("= {bad} "), "0 ≤ lambda ≤ 1"],
        );
    }
    assert_refused(
        CRAWLER,
        &["agent.lambda={ from = 0.5, to = 1.5, step = 0.5 }"],
        &["`agent.lambda` = 1.5 ", "0 ≤ lambda ≤ 1"],
    );
}

#[test]
fn gamma_outside_zero_exclusive_to_one_is_refused() {
    for bad in ["0", "-1", "1.01"] {
        assert_refused(
            CRAWLER,
            &[&format!("agent.gamma={bad}")],
            &["`agent.gamma`", &format!("= {bad} "), "0 < gamma ≤ 1"],
        );
    }
}

#[test]
fn a_trace_threshold_of_zero_or_less_is_refused() {
    for bad in ["0", "-0.001"] {
        assert_refused(
            CRAWLER,
            &[&format!("agent.trace_threshold={bad}")],
            &["`agent.trace_threshold`", &format!("= {bad} "), "trace_threshold > 0"],
        );
    }
}

#[test]
fn non_finite_numbers_are_refused() {
    for bad in ["nan", "inf", "-inf"] {
        assert_refused(CRAWLER, &[&format!("agent.lambda={bad}")], &["`agent.lambda`", "a finite number"]);
        assert_refused(
            CRAWLER,
            &[&format!("agent.lambda={{ from = 0, to = {bad}, step = 0.5 }}")],
            &["`agent.lambda`", "finite numbers"],
        );
    }
}

#[test]
fn an_empty_list_or_range_is_refused() {
    assert_refused(CRAWLER, &["agent.lambda=[]"], &["`agent.lambda` = []", "a non-empty list"]);
    assert_refused(CRAWLER, &["exploration.policy=[]"], &["`exploration.policy` = []", "a non-empty list"]);
    let message = error(CRAWLER, &["agent.lambda={}"]);
    for needle in ["`agent.lambda` = {}", "a range with from, to and step", "`agent.lambda.from` is missing"] {
        assert!(message.contains(needle), "{message}");
    }
    assert_refused(CRAWLER, &["agent.lambda={ from = 0.0, to = 1.0 }"], &["`agent.lambda.step` is missing"]);
}

#[test]
fn an_inverted_range_is_refused() {
    assert_refused(
        CRAWLER,
        &["agent.lambda={ from = 1.0, to = 0.0, step = 0.1 }"],
        &["`agent.lambda.to` = 0 ", "to ≥ from = 1", "inverted"],
    );
}

#[test]
fn a_range_step_of_zero_or_less_is_refused() {
    for bad in ["0", "0.0", "-0.1"] {
        let set = format!("agent.lambda={{ from = 0.0, to = 1.0, step = {bad} }}");
        assert_refused(CRAWLER, &[&set], &["`agent.lambda.step`", "a step > 0"]);
    }
    assert_refused(CRAWLER, &["agent.lambda={ from = 0.0, to = 1.0, step = -0.1 }"], &["= -0.1 "]);
}

#[test]
fn a_range_of_too_many_values_is_refused() {
    assert_refused(
        CRAWLER,
        &["agent.lambda={ from = 0.0, to = 1.0, step = 1e-9 }"],
        &["`agent.lambda` = { from = 0, to = 1, step = 1e-9 }", "at most 1000000 values"],
    );
    // to − from overflows f64: still a message, not a panic.
    assert_refused(
        CRAWLER,
        &["rec.mu_init={ from = -1e308, to = 1e308, step = 1 }"],
        &["`rec.mu_init`", "from = -1e308"],
    );
}

#[test]
fn a_sweep_of_too_many_cells_is_refused() {
    let sets = [
        "agent.lambda={ from = 0.0, to = 1.0, step = 0.001 }",
        "agent.alpha={ from = 0.001, to = 1.0, step = 0.001 }",
        "agent.gamma={ from = 0.001, to = 1.0, step = 0.001 }",
    ];
    assert_refused(
        CRAWLER,
        &sets,
        &["`agent.alpha × agent.gamma × agent.lambda`", "1000 × 1000 × 1001 values", "at most 1000000 cells"],
    );
}

#[test]
fn an_unknown_policy_is_refused_with_the_choices() {
    assert_refused(
        CRAWLER,
        &["exploration.policy=greedy"],
        &["`exploration.policy` = \"greedy\"", "one of egreedy, softmax, mbe, vdbe-softmax"],
    );
    assert_refused(CRAWLER, &["exploration.policy=[egreedy, Softmax]"], &["= \"Softmax\"", "one of egreedy"]);
}

#[test]
fn an_unknown_control_is_refused_with_the_choices() {
    assert_refused(
        CRAWLER,
        &["exploration.control=rec"],
        &["`exploration.control` = \"rec\"", "one of fixed, rec-local, rec-global"],
    );
}

#[test]
fn an_unknown_environment_is_refused_with_the_choices() {
    assert_refused(
        CRAWLER,
        &["environment.kind=cartpole"],
        &["`environment.kind` = \"cartpole\"", "one of crawler, mountain-car, two-goal-mountain-car"],
    );
}

#[test]
fn a_value_of_the_wrong_type_is_refused() {
    assert_refused(
        CRAWLER,
        &["agent.gamma=\"high\""],
        &["`agent.gamma` must be a number", "found a string (\"high\")"],
    );
    assert_refused(CRAWLER, &["run.runs=2.5"], &["`run.runs` must be an integer ≥ 1", "found a float (2.5)"]);
    assert_refused(CRAWLER, &["run.steps=-5"], &["`run.steps` = -5 ", "use an integer ≥ 1"]);
    assert_refused(CRAWLER, &["run.runs=[1, 2]"], &["`run.runs` cannot be swept"]);
}

#[test]
fn a_missing_required_setting_is_named() {
    assert_refused(
        &CRAWLER.replace("gamma = 0.95", ""),
        &[],
        &["missing setting `agent.gamma`: required (Discount γ ∈ (0, 1])"],
    );
    assert_refused(
        &CRAWLER.replace("steps = 100", ""),
        &[],
        &[
            "missing setting `run.steps`: required for continuing tasks (Steps per run of a continuing task (crawler); at most 10^12",
        ],
    );
    assert_refused(
        CRAWLER,
        &["exploration.control=fixed"],
        &["missing setting `exploration.value`: required with fixed"],
    );
}

#[test]
fn rec_theta_bounds_with_min_not_below_max_are_refused() {
    assert_refused(
        CRAWLER,
        &["rec.theta_min=0.8", "rec.theta_max=0.2", "rec.mu_init=0.5"],
        &["`rec.theta_max` = 0.2 ", "theta_max > theta_min = 0.8"],
    );
    assert_refused(
        CRAWLER,
        &["rec.theta_min=0.5", "rec.theta_max=0.5"],
        &["`rec.theta_max` = 0.5 ", "theta_max > theta_min = 0.5"],
    );
}

#[test]
fn rec_sigma_bounds_with_min_not_below_max_are_refused() {
    assert_refused(
        CRAWLER,
        &["rec.sigma_min=2", "rec.sigma_max=1"],
        &["`rec.sigma_max` = 1 ", "sigma_max > sigma_min = 2"],
    );
    assert_refused(CRAWLER, &["rec.sigma_min=0"], &["`rec.sigma_min` = 0 ", "sigma_min > 0"]);
    assert_refused(CRAWLER, &["rec.sigma_max=1e200"], &["`rec.sigma_max` = 1e200 ", "sigma_max ≤ 1e100"]);
}

#[test]
fn rec_start_values_outside_their_bounds_are_refused() {
    assert_refused(CRAWLER, &["rec.mu_init=1.5"], &["`rec.mu_init` = 1.5 ", "0 ≤ mu_init ≤ 1"]);
    assert_refused(CRAWLER, &["rec.sigma_init=6"], &["`rec.sigma_init` = 6 ", "0.001 ≤ sigma_init ≤ 5"]);
    assert_refused(CRAWLER, &["rec.step_size=0"], &["`rec.step_size` = 0 ", "0 < step_size ≤ 1"]);
}

/// θ is ε for egreedy and mbe, so it stays in [0, 1]; it is log τ or log φ
/// for softmax and vdbe-softmax, so e^θ must stay a positive finite number.
#[test]
fn rec_theta_bounds_outside_the_policys_range_are_refused() {
    assert_refused(CRAWLER, &["rec.theta_max=1.5"], &["`rec.theta_max` = 1.5 ", "0 ≤ theta_max ≤ 1", "ε of egreedy"]);
    assert_refused(
        CRAWLER,
        &["exploration.policy=mbe", "rec.theta_min=-0.5"],
        &["`rec.theta_min` = -0.5 ", "0 ≤ theta_min ≤ 1", "ε of mbe"],
    );
    assert_refused(
        CRAWLER,
        &["exploration.policy=vdbe-softmax", "rec.theta_min=-800"],
        &["`rec.theta_min` = -800 ", "-700 ≤ theta_min ≤ 700", "log of the φ of vdbe-softmax"],
    );
    assert_refused(
        TWO_GOALS,
        &["rec.theta_max=710"],
        &["`rec.theta_max` = 710 ", "-700 ≤ theta_max ≤ 700", "τ of softmax"],
    );
}

/// A policy's own section (`[rec.softmax]`) overrides `[rec]` for its
/// cells; a bad value there is named by its own key, with the value and
/// what is allowed, in every cell of a mixed sweep that reads it.
#[test]
fn a_bad_value_in_a_policys_rec_section_names_that_section() {
    let softmax = r#"
[exploration]
policy = "softmax"
control = "rec-local"
[rec.softmax]
theta_min = -800
"#;
    let text = CRAWLER.replace("[exploration]\npolicy = \"egreedy\"\ncontrol = \"rec-local\"\n", softmax);
    assert_eq!(
        error(&text, &[]),
        "`rec.softmax.theta_min` = -800 is not allowed: use -700 ≤ theta_min ≤ 700 (θ is the log of the τ of softmax)"
    );
    let message = error(CRAWLER, &["exploration.policy=[egreedy, softmax]", "rec.softmax.theta_min=-800"]);
    assert_eq!(
        message,
        "`rec.softmax.theta_min` = -800 is not allowed: use -700 ≤ theta_min ≤ 700 (θ is the log of the τ of softmax) \
         (in the cell policy = \"softmax\")"
    );
    assert_refused(
        CRAWLER,
        &["exploration.policy=softmax", "rec.softmax.mu_init=9"],
        &["`rec.softmax.mu_init` = 9 ", "-5 ≤ mu_init ≤ 5"],
    );
}

#[test]
fn zero_runs_are_refused() {
    assert_refused(CRAWLER, &["run.runs=0"], &["`run.runs` = 0 ", "use an integer ≥ 1"]);
    assert_refused(CRAWLER, &["run.steps=0"], &["`run.steps` = 0 ", "use an integer ≥ 1"]);
    assert_refused(TWO_GOALS, &["run.episodes=0"], &["`run.episodes` = 0 ", "use an integer ≥ 1"]);
    assert_refused(TWO_GOALS, &["run.max_episode_steps=0"], &["`run.max_episode_steps` = 0 ", "use an integer ≥ 1"]);
}

#[test]
fn a_fixed_epsilon_outside_zero_to_one_is_refused() {
    for policy in ["egreedy", "mbe"] {
        for bad in ["-0.1", "1.5"] {
            let (policy_set, value_set) = (format!("exploration.policy={policy}"), format!("exploration.value={bad}"));
            assert_refused(
                CRAWLER,
                &[&policy_set, "exploration.control=fixed", &value_set],
                &["`exploration.value`", &format!("= {bad} "), "0 ≤ value ≤ 1", &format!("ε of {policy}")],
            );
        }
    }
}

#[test]
fn a_fixed_temperature_or_sensitivity_of_zero_or_less_is_refused() {
    for (policy, symbol) in [("softmax", "τ"), ("vdbe-softmax", "φ")] {
        for bad in ["0", "-1"] {
            let (policy_set, value_set) = (format!("exploration.policy={policy}"), format!("exploration.value={bad}"));
            assert_refused(
                CRAWLER,
                &[&policy_set, "exploration.control=fixed", &value_set],
                &["`exploration.value`", &format!("= {bad} "), "value > 0", &format!("{symbol} of {policy}")],
            );
        }
    }
    assert_refused(
        CRAWLER,
        &["exploration.policy=mbe", "exploration.boltzmann_temperature=0"],
        &["`exploration.boltzmann_temperature` = 0 ", "boltzmann_temperature > 0"],
    );
}

#[test]
fn rewards_beyond_1e100_are_refused() {
    assert_refused(
        TWO_GOALS,
        &["environment.right_goal_reward=1e300"],
        &["`environment.right_goal_reward` = 1e300 ", "-1e100 ≤ right_goal_reward ≤ 1e100"],
    );
    assert_refused(
        TWO_GOALS,
        &["environment.step_reward=-1e101"],
        &["`environment.step_reward` = -1e101 ", "step_reward ≤ 1e100"],
    );
    assert_refused(
        CRAWLER,
        &["environment.reward_noise_sd=1e150"],
        &["`environment.reward_noise_sd` = 1e150 ", "reward_noise_sd ≤ 1e100"],
    );
    assert_refused(
        CRAWLER,
        &["environment.reward_noise_sd=-1"],
        &["`environment.reward_noise_sd` = -1 ", "0 ≤ reward_noise_sd ≤ 1e100"],
    );
    // The bound itself is allowed.
    let ok = Override::parse("environment.right_goal_reward=1e100").unwrap();
    assert!(Experiment::from_toml(TWO_GOALS, &[ok]).is_ok());
}

#[test]
fn two_goal_settings_that_describe_no_task_are_refused() {
    assert_refused(
        TWO_GOALS,
        &["environment.start_position=0.55"],
        &["`environment.start_position` = 0.55 ", "-1.2 < start_position < 0.5"],
    );
    assert_refused(TWO_GOALS, &["environment.max_speed=0"], &["`environment.max_speed` = 0 ", "max_speed > 0"]);
    assert_refused(TWO_GOALS, &["environment.accelerations=[]"], &["`environment.accelerations`", "non-empty list"]);
}

#[test]
fn a_grid_too_large_for_the_table_is_refused() {
    assert_refused(
        TWO_GOALS,
        &["environment.bins=[0, 20]"],
        &["`environment.bins`", "= [0, 20] ", "a list of 2 integers ≥ 1"],
    );
    assert_refused(
        TWO_GOALS,
        &["environment.bins=[100000, 100000]"],
        &[
            "`environment.bins` = [100000, 100000] ",
            "100000 × 100000 states × 5 actions",
            "4294967294 state-action pairs",
        ],
    );
}

#[test]
fn a_learning_curve_of_too_many_points_is_refused() {
    assert_refused(
        CRAWLER,
        &["run.steps=1000000000000"],
        &["`run.curve_bin` = 100 ", "curve_bin ≥ 1000000", "1000000000000 steps", "at most 1000000 curve points"],
    );
    assert_refused(CRAWLER, &["run.curve_bin=0"], &["`run.curve_bin` = 0 ", "use an integer ≥ 1"]);
}

#[test]
fn rec_global_on_a_continuing_task_is_refused() {
    let text = include_str!("../../../experiments/crawler.toml");
    let set = Override::parse("exploration.control=rec-global").unwrap();
    let err = Experiment::from_toml(text, &[set]).unwrap_err().to_string();
    assert!(err.contains("exploration.control") && err.contains("rec-global") && err.contains("rec-local"), "{err}");
}

/// `run.runs = 10^12` aborted in the driver (a range per chunk of 8 runs,
/// 2 TB, allocated before the first run) and `2^63 - 1` panicked with a
/// capacity overflow: both are refused when the file is read.
#[test]
fn more_runs_than_a_cell_can_hold_are_refused() {
    for runs in ["1000000000000", "9223372036854775807", "1000001"] {
        assert_refused(
            CRAWLER,
            &[&format!("run.runs={runs}")],
            &[&format!("`run.runs` = {runs} "), "at most 1000000 runs per cell"],
        );
    }
    let most = Override::parse("run.runs=1000000").unwrap();
    assert_eq!(Experiment::from_toml(CRAWLER, &[most]).unwrap().runs, rec_lambda_sweep::config::MAX_RUNS);
}

/// `run.max_episode_steps = 10^18` on a task whose goal is never reached ran
/// for ever: a run may take at most 10^12 steps, however they are counted.
#[test]
fn runs_longer_than_can_be_finished_are_refused() {
    assert_refused(
        TWO_GOALS,
        &["run.max_episode_steps=1000000000000000000"],
        &[
            "`run.max_episode_steps` = 1000000000000000000 ",
            "max_episode_steps ≤ 333333333333",
            "the 3 episodes of a run take at most 1000000000000 steps",
        ],
    );
    assert_refused(
        TWO_GOALS,
        &["run.episodes=2000000000000", "run.curve_bin=10000000"],
        &["`run.episodes` = 2000000000000 ", "episodes ≤ 1000000000000"],
    );
    assert_refused(
        CRAWLER,
        &["run.steps=1000000000001", "run.curve_bin=1000000"],
        &["`run.steps` = 1000000000001 ", "steps ≤ 1000000000000", "never split"],
    );
    let most = ["run.episodes=1000", "run.max_episode_steps=1000000000"].map(|s| Override::parse(s).unwrap());
    assert!(Experiment::from_toml(TWO_GOALS, &most).is_ok());
}

/// `--shard 1/18446744073709551615` spun for ever planning the work; a
/// shard count above `MAX_SHARDS` is not a shard.
#[test]
fn more_shards_than_the_most_are_refused() {
    use rec_lambda_sweep::driver::{MAX_SHARDS, Shard};
    let message = "1/18446744073709551615".parse::<Shard>().unwrap_err().to_string();
    assert!(message.contains("`1/18446744073709551615`") && message.contains("1 ≤ I ≤ N ≤ 10000"), "{message}");
    assert!(Shard::new(1, MAX_SHARDS + 1).is_none());
    assert_eq!(Shard::new(MAX_SHARDS, MAX_SHARDS).map(|s| s.count()), Some(MAX_SHARDS));
}
