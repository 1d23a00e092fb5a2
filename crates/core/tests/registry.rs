//! The declarations: one per concept, consistent, and cell keys that do not
//! move when settings are added.

use rec_lambda::agent::QLambdaParams;
use rec_lambda::control::RecParams;
use rec_lambda::experiment::{
    CellSpec, ControlKind, ControlSpec, EnvironmentKind, EnvironmentSpec, Horizon, MetaSpec, PolicyKind, PolicySpec,
    cell_settings,
};
use rec_lambda::policy::ParameterScale;
use rec_lambda::settings::{SettingValue, Values};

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
