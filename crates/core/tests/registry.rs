//! The declarations: one per concept, consistent, and cell keys that do not
//! move when settings are added.

use rec_lambda::agent::QLambdaParams;
use rec_lambda::control::RecParams;
use rec_lambda::experiment::{
    CellSpec, ControlKind, ControlSpec, EnvironmentKind, EnvironmentSpec, Horizon, MetaSpec, PolicyKind, PolicySpec,
    TWO_GOAL_SETTINGS, cell_settings,
};
use rec_lambda::policy::ParameterScale;
use rec_lambda::settings::{SettingError, SettingType, SettingValue, Values};

#[test]
fn every_setting_is_declared_once_and_every_name_is_unique() {
    let settings = cell_settings();
    for (i, a) in settings.iter().enumerate() {
        assert!(settings[i + 1..].iter().all(|b| b.path != a.path), "{} declared twice", a.path);
        assert!(!a.doc.is_empty() && !a.default.is_empty(), "{} lacks its doc or default", a.path);
    }
    let names: Vec<&str> =
        EnvironmentKind::NAMES.iter().chain(&PolicyKind::NAMES).chain(&ControlKind::NAMES).copied().collect();
    for (i, a) in names.iter().enumerate() {
        assert!(!names[i + 1..].contains(a), "{a} names two concepts");
    }
    for kind in PolicyKind::ALL {
        assert_eq!(PolicyKind::from_name(kind.name()), Some(kind));
        for setting in kind.decl().rec_settings {
            // `[rec.<policy>]` belongs to the policy that declares it.
            assert!(setting.path.starts_with(&format!("rec.{}.", kind.name())), "{}", setting.path);
            assert!(settings.contains(&setting), "{} is not in the reference", setting.path);
        }
    }
    for kind in EnvironmentKind::ALL {
        assert_eq!(EnvironmentKind::from_name(kind.decl().name), Some(kind));
        for setting in kind.decl().settings {
            assert!(settings.contains(setting), "{} is not in the reference", setting.path);
        }
    }
}

fn crawler_cell() -> CellSpec {
    CellSpec {
        environment: EnvironmentSpec::Crawler { reward_noise_sd: 1.0 },
        agent: QLambdaParams::new(0.1, 0.95, 0.9).unwrap(),
        policy: PolicySpec::new(PolicyKind::Egreedy),
        control: ControlSpec::RecLocal(RecParams::defaults(ParameterScale::Linear, 0.1)),
        horizon: Horizon::Steps { steps: 5000 },
        curve_bin: 100,
        meta: MetaSpec::default(),
    }
}

#[test]
fn a_cell_key_is_the_key_it_had_before_settings_were_added() {
    // Recorded before the registry, parameter slots and agent.q_init were
    // added: the Figure 2 cell (egreedy, α = 0.1, λ = 0.9). Its random streams
    // hang on this number; a change here changes every published result.
    assert_eq!(crawler_cell().key(), KEY_BEFORE_THE_REDESIGN);
    let optimistic = CellSpec { agent: QLambdaParams { q_init: 1.0, ..crawler_cell().agent }, ..crawler_cell() };
    assert_ne!(optimistic.key(), KEY_BEFORE_THE_REDESIGN, "a setting away from its default is part of the key");
}

const KEY_BEFORE_THE_REDESIGN: u64 = 16_481_710_801_977_683_621;

#[test]
fn a_cell_built_from_settings_equals_the_cell_written_out() {
    let values = Values::new([
        ("agent.alpha", SettingValue::Number(0.1)),
        ("agent.gamma", SettingValue::Number(0.95)),
        ("agent.lambda", SettingValue::Number(0.9)),
        ("exploration.policy", SettingValue::Text("egreedy".into())),
        ("exploration.control", SettingValue::Text("rec-local".into())),
        ("run.steps", SettingValue::Integer(5000)),
    ]);
    let environment = EnvironmentKind::Crawler.build(&values).unwrap();
    assert_eq!(CellSpec::build(environment, &values).unwrap(), crawler_cell());
    let global = Values::new(values.iter().map(|(p, v)| {
        (p.to_string(), if p == "exploration.control" { SettingValue::Text("rec-global".into()) } else { v.clone() })
    }));
    let err = CellSpec::build(EnvironmentKind::Crawler.build(&global).unwrap(), &global).unwrap_err().to_string();
    assert!(err.contains("rec-global") && err.contains("continuing task"), "{err}");
}

/// A setting's new value (`None` removes it).
type Change<'a> = (&'a str, Option<SettingValue>);

/// The error of building a cell of `kind` from a valid egreedy REC-local
/// cell's settings with `changes` made.
fn build_error(kind: EnvironmentKind, changes: &[Change<'_>]) -> SettingError {
    use SettingValue::{Integer, Number, Text};
    let base = [
        ("agent.alpha", Number(0.1)),
        ("agent.gamma", Number(0.95)),
        ("agent.lambda", Number(0.9)),
        ("exploration.policy", Text("egreedy".into())),
        ("exploration.control", Text("rec-local".into())),
        ("run.steps", Integer(5000)),
        ("run.episodes", Integer(10)),
    ];
    let mut values: Vec<(String, SettingValue)> = base.into_iter().map(|(p, v)| (p.to_string(), v)).collect();
    for (path, value) in changes {
        values.retain(|(p, _)| p != path);
        values.extend(value.clone().map(|v| (path.to_string(), v)));
    }
    let values = Values::new(values);
    match kind.build(&values) {
        Err(e) => e,
        Ok(environment) => CellSpec::build(environment, &values).expect_err(&format!("{changes:?} should be refused")),
    }
}

fn number(path: &str, x: f64) -> Change<'_> {
    (path, Some(SettingValue::Number(x)))
}

fn text<'a>(path: &'a str, t: &str) -> Change<'a> {
    (path, Some(SettingValue::Text(t.into())))
}

/// A bad value in a policy's own REC section is reported under its own
/// path, not `[rec]`'s: the error carries the setting the builder read.
#[test]
fn a_bad_policy_section_value_names_its_own_setting() {
    let softmax = [text("exploration.policy", "softmax")];
    let err = build_error(EnvironmentKind::Crawler, &[softmax[0].clone(), number("rec.softmax.theta_min", -800.0)]);
    assert!(matches!(err, SettingError::Invalid { .. }), "{err:?}");
    assert_eq!(err.setting().path, "rec.softmax.theta_min");
    assert_eq!(
        err.to_string(),
        "`rec.softmax.theta_min` = -800 is out of range: allowed is -700 ≤ theta_min ≤ 700 (θ is the log of the τ of \
         softmax)"
    );
    // [rec]'s own, when the policy's section does not set it.
    let err = build_error(EnvironmentKind::Crawler, &[softmax[0].clone(), number("rec.theta_min", -800.0)]);
    assert_eq!(err.setting().path, "rec.theta_min");
    // The policy's section overrides [rec]'s: the bad shared value is not read.
    let good = [softmax[0].clone(), number("rec.theta_min", -800.0), number("rec.softmax.theta_min", -1.0)];
    let err = build_error(EnvironmentKind::Crawler, &[&good[..], &[number("agent.lambda", 2.0)]].concat());
    assert_eq!(err.setting().path, "agent.lambda");
    let err = build_error(EnvironmentKind::Crawler, &[softmax[0].clone(), number("rec.softmax.mu_init", 9.0)]);
    assert_eq!(err.to_string(), "`rec.softmax.mu_init` = 9 is out of range: allowed is -5 ≤ mu_init ≤ 5");
    let err = build_error(EnvironmentKind::Crawler, &[softmax[0].clone(), number("rec.softmax.theta_max", -6.0)]);
    assert_eq!(err.setting().path, "rec.softmax.theta_max");
}

/// Every parameter a part refuses is named by the setting it was read
/// from: each setting of the agent, REC, a learned slot and the two-goal
/// car, given a bad value, is the setting the error names.
#[test]
fn every_refused_value_names_the_setting_it_was_read_from() {
    use EnvironmentKind::{Crawler, TwoGoalMountainCar};
    let normalized = text("rec.advantage", "normalized");
    let learned = text("meta.alpha.control", "rec-local");
    let mut cases: Vec<(EnvironmentKind, Vec<Change<'_>>, &str)> = vec![
        (Crawler, vec![number("agent.alpha", 0.0)], "agent.alpha"),
        (Crawler, vec![number("agent.gamma", 0.0)], "agent.gamma"),
        (Crawler, vec![number("agent.lambda", 2.0)], "agent.lambda"),
        (Crawler, vec![number("agent.trace_threshold", 0.0)], "agent.trace_threshold"),
        (Crawler, vec![number("agent.q_init", 1e200)], "agent.q_init"),
        (Crawler, vec![number("exploration.boltzmann_temperature", 0.0)], "exploration.boltzmann_temperature"),
        (Crawler, vec![text("exploration.control", "fixed"), number("exploration.value", 2.0)], "exploration.value"),
        (Crawler, vec![number("environment.reward_noise_sd", -1.0)], "environment.reward_noise_sd"),
        (Crawler, vec![number("rec.step_size", 0.0)], "rec.step_size"),
        (Crawler, vec![number("rec.theta_min", f64::NAN)], "rec.theta_min"),
        (Crawler, vec![number("rec.theta_max", 0.0)], "rec.theta_max"),
        (Crawler, vec![number("rec.mu_init", 2.0)], "rec.mu_init"),
        (Crawler, vec![number("rec.sigma_init", 9.0)], "rec.sigma_init"),
        (Crawler, vec![number("rec.sigma_min", 0.0)], "rec.sigma_min"),
        (Crawler, vec![number("rec.sigma_max", 1e200)], "rec.sigma_max"),
        (Crawler, vec![normalized.clone(), number("rec.advantage_clip", 0.0)], "rec.advantage_clip"),
        (Crawler, vec![learned.clone(), number("meta.alpha.step_size", 0.0)], "meta.alpha.step_size"),
        (Crawler, vec![learned.clone(), number("meta.alpha.theta_min", -800.0)], "meta.alpha.theta_min"),
        (Crawler, vec![learned.clone(), number("meta.alpha.theta_max", 1.0)], "meta.alpha.theta_max"),
        (Crawler, vec![learned.clone(), number("meta.alpha.mu_init", -9.0)], "meta.alpha.mu_init"),
        (Crawler, vec![learned.clone(), number("meta.alpha.sigma_init", 9.0)], "meta.alpha.sigma_init"),
        (Crawler, vec![learned.clone(), number("meta.alpha.sigma_min", 0.0)], "meta.alpha.sigma_min"),
        (Crawler, vec![learned.clone(), number("meta.alpha.sigma_max", 1e200)], "meta.alpha.sigma_max"),
        (Crawler, vec![learned, normalized, number("rec.advantage_clip", 0.0)], "rec.advantage_clip"),
        (Crawler, vec![("run.steps", Some(SettingValue::Integer(0)))], "run.steps"),
        (Crawler, vec![("run.curve_bin", Some(SettingValue::Integer(0)))], "run.curve_bin"),
        (TwoGoalMountainCar, vec![("run.episodes", Some(SettingValue::Integer(0)))], "run.episodes"),
        (TwoGoalMountainCar, vec![("run.max_episode_steps", Some(SettingValue::Integer(0)))], "run.max_episode_steps"),
        (TwoGoalMountainCar, vec![("environment.bins", Some(SettingValue::Integers(vec![0, 20])))], "environment.bins"),
        (
            TwoGoalMountainCar,
            vec![("environment.accelerations", Some(SettingValue::Numbers(vec![])))],
            "environment.accelerations",
        ),
    ];
    // Each number of the two-goal car, not finite.
    for setting in TWO_GOAL_SETTINGS.iter().filter(|s| s.ty == SettingType::Number) {
        cases.push((TwoGoalMountainCar, vec![number(setting.path, f64::NAN)], setting.path));
    }
    for (path, value) in [
        ("environment.max_position", -2.0),
        ("environment.left_goal_position", -2.0),
        ("environment.right_goal_position", -1.5),
        ("environment.start_position", 0.55),
        ("environment.start_velocity", 1.0),
        ("environment.force", -1.0),
        ("environment.gravity", -1.0),
        ("environment.max_speed", 0.0),
        ("environment.step_reward", 1e200),
    ] {
        cases.push((TwoGoalMountainCar, vec![number(path, value)], path));
    }
    for (kind, changes, path) in cases {
        let err = build_error(kind, &changes);
        assert!(matches!(err, SettingError::Invalid { .. }), "{changes:?}: {err:?}");
        assert_eq!(err.setting().path, path, "{changes:?}: {err}");
    }
}
