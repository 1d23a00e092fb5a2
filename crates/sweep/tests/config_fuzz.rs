//! Fuzzing the configuration parser and validator: no input may panic, and
//! whatever is accepted is a non-empty list of valid cells.
//!
//! (a) arbitrary text; (b) documents built from the schema's keys with values
//! of random types, and the shipped experiment files, each with random
//! `--set` overrides on top. Failures proptest finds are kept below as
//! regression tests.

use proptest::prelude::*;
use rec_lambda::settings::{Setting as Key, SettingType as Kind};
use rec_lambda_sweep::config::{ConfigError, Experiment, KEYS, Override};
use toml::Value;

const SHIPPED: [&str; 3] = [
    include_str!("../../../experiments/crawler.toml"),
    include_str!("../../../experiments/mountain-car.toml"),
    include_str!("../../../experiments/mountain-car-two-goals.toml"),
];

/// The only property: no panic (a panic fails the test by itself), and an
/// accepted experiment has at least one cell, each of them valid.
fn check(text: &str, overrides: &[Override]) -> Result<(), TestCaseError> {
    if let Ok(experiment) = Experiment::from_toml(text, overrides) {
        prop_assert!(!experiment.cells.is_empty());
        for cell in &experiment.cells {
            let validated = cell.spec.clone().validated();
            prop_assert_eq!(validated.as_ref(), Ok(&cell.spec), "an accepted cell must be valid");
            prop_assert_eq!(cell.labels.len(), experiment.columns.len());
        }
        let _ = experiment.total_steps();
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// Strategies
// ---------------------------------------------------------------------------

fn float() -> impl Strategy<Value = f64> {
    prop_oneof![
        prop::sample::select(vec![
            0.0,
            -0.0,
            0.5,
            1.0,
            -1.0,
            2.0,
            5.0,
            -5.0,
            700.0,
            -800.0,
            1e-9,
            1e100,
            -1e101,
            1e300,
            -1e300,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            5e-324,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ]),
        -2.0..2.0f64,
        any::<f64>(),
    ]
}

fn integer() -> impl Strategy<Value = i64> {
    prop_oneof![
        prop::sample::select(vec![0, 1, 2, -1, 100, 1_000_000, 1 << 40, i64::MAX, i64::MIN]),
        0..30i64,
        any::<i64>(),
    ]
}

/// Strings: every name the schema knows, near misses, and anything.
fn word() -> impl Strategy<Value = String> {
    let mut names: Vec<String> = KEYS
        .iter()
        .flat_map(|k| match k.ty {
            Kind::Choice(choices) => choices.iter().map(|c| c.to_string()).collect(),
            _ => vec![],
        })
        .collect();
    names.extend(["", "x", "Softmax", "rec", "e-greedy"].map(String::from));
    prop_oneof![4 => prop::sample::select(names), 1 => "[a-z-]{0,12}", 1 => any::<String>()]
}

fn scalar() -> impl Strategy<Value = Value> {
    prop_oneof![
        word().prop_map(Value::String),
        integer().prop_map(Value::Integer),
        float().prop_map(Value::Float),
        any::<bool>().prop_map(Value::Boolean),
    ]
}

/// A number as a range end: mostly small, so accepted ranges stay short.
fn range_number() -> impl Strategy<Value = Value> {
    prop_oneof![
        4 => prop::sample::select(vec![0.0, 0.1, 0.5, 1.0, -1.0, 2.0]).prop_map(Value::Float),
        1 => prop::sample::select(vec![0i64, 1, 3, -2]).prop_map(Value::Integer),
        1 => float().prop_map(Value::Float),
        1 => scalar(),
    ]
}

/// `{ from, to, step }` with any of them missing, of the wrong type, a step of
/// 0 or below, inverted, huge; sometimes an extra key.
fn range_table() -> impl Strategy<Value = Value> {
    let step = prop_oneof![
        4 => prop::sample::select(vec![0.25, 0.5, 1.0, 0.0, -0.1, 1e-9, 1e308]).prop_map(Value::Float),
        1 => range_number(),
    ];
    (
        prop::option::weighted(0.9, range_number()),
        prop::option::weighted(0.9, range_number()),
        prop::option::weighted(0.9, step),
        prop::option::weighted(0.05, scalar()),
    )
        .prop_map(|(from, to, step, extra)| {
            let mut table = toml::Table::new();
            for (name, value) in [("from", from), ("to", to), ("step", step), ("stop", extra)] {
                if let Some(value) = value {
                    table.insert(name.into(), value);
                }
            }
            Value::Table(table)
        })
}

/// Any value: scalars, ranges, lists and tables, nested.
fn value() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![4 => scalar(), 1 => range_table()];
    leaf.prop_recursive(3, 24, 4, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..4).prop_map(Value::Array),
            prop::collection::btree_map("[a-z_]{1,8}", inner, 0..4)
                .prop_map(|map| Value::Table(map.into_iter().collect())),
        ]
    })
}

/// A value of the kind the schema wants, mostly in a typical range; for a
/// sweepable key sometimes a list of such (rarely empty) or a range. These
/// get past the type checks to the range checks.
fn plausible(key: &Key) -> BoxedStrategy<Value> {
    let one: BoxedStrategy<Value> = match key.ty {
        Kind::Text => word().prop_map(Value::String).boxed(),
        Kind::Choice(choices) => prop::sample::select(choices).prop_map(|c| Value::String(c.into())).boxed(),
        Kind::Number => prop_oneof![
            12 => (0.0..=1.0f64).prop_map(Value::Float),
            2 => float().prop_map(Value::Float),
            1 => integer().prop_map(Value::Integer),
        ]
        .boxed(),
        Kind::Count | Kind::Seed => {
            prop_oneof![8 => (1..6i64).prop_map(Value::Integer), 1 => integer().prop_map(Value::Integer)].boxed()
        }
        Kind::Bool => any::<bool>().prop_map(Value::Boolean).boxed(),
        Kind::Counts(n) => prop::collection::vec(prop_oneof![3 => 1..30i64, 1 => integer()], n..=n)
            .prop_map(|v| Value::Array(v.into_iter().map(Value::Integer).collect()))
            .boxed(),
        Kind::Numbers => prop::collection::vec(prop_oneof![6 => -1.0..=1.0f64, 1 => float()], 1..4)
            .prop_map(|v| Value::Array(v.into_iter().map(Value::Float).collect()))
            .boxed(),
        // Maps: rows of one length over S, F, H, G (valid once an S is drawn); sometimes any words.
        Kind::Texts => prop_oneof![
            3 => (1..4usize, 1..4usize).prop_flat_map(|(rows, cols)| {
                prop::collection::vec(prop::collection::vec(prop::sample::select(vec!['S', 'F', 'H', 'G']), cols), rows)
            })
            .prop_map(|rows| Value::Array(rows.into_iter().map(|r| Value::String(r.into_iter().collect())).collect())),
            1 => prop::collection::vec(word(), 0..3).prop_map(|w| Value::Array(w.into_iter().map(Value::String).collect())),
        ]
        .boxed(),
    };
    if !key.sweepable {
        return prop_oneof![40 => one.clone(), 1 => prop::collection::vec(one, 0..3).prop_map(Value::Array)].boxed();
    }
    let list = prop_oneof![40 => prop::collection::vec(one.clone(), 1..4), 1 => Just(vec![])].prop_map(Value::Array);
    let range = if key.ty == Kind::Number { 1 } else { 0 };
    prop_oneof![8 => one, 2 => list, range => range_table()].boxed()
}

/// A setting: a schema key (or a near miss) with a plausible or any value.
fn setting() -> impl Strategy<Value = (String, Value)> {
    let known = (0..KEYS.len()).prop_flat_map(|i| {
        let key = KEYS[i];
        let value = prop_oneof![3 => plausible(key), 1 => value()];
        (Just(key.path.to_string()), value)
    });
    let other = (prop_oneof![Just("agent.lamda".to_string()), "[a-z]{1,6}(\\.[a-z_]{1,8}){0,2}"], value());
    prop_oneof![19 => known, 1 => other]
}

/// Puts `value` at the dotted `path`, making sections on the way; a
/// non-table on the way is replaced.
fn insert(table: &mut toml::Table, path: &str, value: Value) {
    let mut parts: Vec<&str> = path.split('.').collect();
    let last = parts.pop().unwrap();
    let mut node = table;
    for part in parts {
        let entry = node.entry(part).or_insert_with(|| Value::Table(toml::Table::new()));
        if !entry.is_table() {
            *entry = Value::Table(toml::Table::new());
        }
        node = entry.as_table_mut().unwrap();
    }
    node.insert(last.into(), value);
}

/// The schema entry at `path`.
fn key(path: &str) -> &'static Key {
    KEYS.iter().find(|k| k.path == path).unwrap()
}

/// A document built from the schema: a task and a control, the settings they
/// require, a few optional settings, each with a plausible value (see
/// [`plausible`]), and sometimes a setting of any key (or an unknown one)
/// with any value. Written out as TOML text.
fn document() -> impl Strategy<Value = String> {
    let environments = ["crawler", "mountain-car", "two-goal-mountain-car"];
    let controls = ["fixed", "rec-local", "rec-global"];
    let core: Vec<BoxedStrategy<(String, Value)>> =
        ["name", "exploration.policy", "agent.alpha", "agent.gamma", "agent.lambda", "run.runs"]
            .into_iter()
            .map(|p| plausible(key(p)).prop_map(move |v| (p.to_string(), v)).boxed())
            .collect();
    let optional = prop::collection::vec(
        (0..KEYS.len()).prop_flat_map(|i| plausible(KEYS[i]).prop_map(move |v| (KEYS[i].path.to_string(), v))),
        0..3,
    );
    (
        prop::sample::select(environments.to_vec()),
        prop::sample::select(controls.to_vec()),
        core,
        plausible(key("exploration.value")),
        plausible(key("run.steps")),
        optional,
        prop::option::weighted(0.2, setting()),
    )
        .prop_map(|(environment, control, core, value, length, optional, junk)| {
            let mut table = toml::Table::new();
            insert(&mut table, "environment.kind", Value::String(environment.into()));
            insert(&mut table, "exploration.control", Value::String(control.into()));
            if control == "fixed" {
                insert(&mut table, "exploration.value", value);
            }
            let horizon = if environment == "crawler" { "run.steps" } else { "run.episodes" };
            insert(&mut table, horizon, length);
            for (path, value) in core.into_iter().chain(optional).chain(junk) {
                insert(&mut table, &path, value);
            }
            toml::to_string(&table).unwrap_or_default()
        })
}

/// `--set` text: a key (known, dotted, broken), `=` or not, and a value as
/// TOML, as a bare word, or anything.
fn override_text() -> impl Strategy<Value = String> {
    let key = prop_oneof![
        4 => prop::sample::select(KEYS.iter().map(|k| k.path.to_string()).collect::<Vec<_>>()),
        1 => "[a-z.]{0,12}",
        1 => Just("name.x".to_string()),
        1 => Just("run.runs.deep".to_string()),
    ];
    let raw = prop_oneof![
        3 => value().prop_map(|v| v.to_string()),
        2 => word(),
        1 => "\\[[a-z, -]{0,20}\\]",
        1 => any::<String>(),
    ];
    (key, prop::sample::select(vec!["=", "=", "=", " = ", "", "=="]), raw).prop_map(|(k, eq, v)| format!("{k}{eq}{v}"))
}

/// Overrides: parsed from text (the ones that parse), or built directly with
/// any value.
fn overrides() -> impl Strategy<Value = Vec<Override>> {
    let parsed = override_text().prop_map(|text| Override::parse(&text).ok());
    let direct = setting().prop_map(|(key, value)| Some(Override { key, value }));
    prop::collection::vec(prop_oneof![parsed, direct], 0..4).prop_map(|v| v.into_iter().flatten().collect())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_never_panics(text in any::<String>()) {
        check(&text, &[])?;
    }

    #[test]
    fn toml_like_text_never_panics(text in "([a-z_.]{1,12} *= *([0-9.e+-]{1,8}|\"[a-z-]{0,8}\"|\\[[0-9., ]{0,12}\\]|\\{[a-z =0-9.,]{0,30}\\}|true|nan|inf)\n|\\[[a-z.]{1,12}\\]\n){0,12}") {
        check(&text, &[])?;
    }

    #[test]
    fn override_parsing_never_panics(text in override_text()) {
        let _ = Override::parse(&text);
    }

    #[test]
    fn generated_documents_with_overrides_never_panic(text in document(), overrides in overrides()) {
        check(&text, &[])?;
        check(&text, &overrides)?;
    }

    #[test]
    fn shipped_experiments_with_random_overrides_never_panic(
        file in 0..SHIPPED.len(),
        settings in prop::collection::vec(setting(), 0..4),
        overrides in overrides(),
    ) {
        let mut all: Vec<Override> = settings.into_iter().map(|(key, value)| Override { key, value }).collect();
        all.extend(overrides);
        check(SHIPPED[file], &all)?;
    }
}

/// Shipped files, untouched, are accepted: the generator's baseline.
#[test]
fn the_shipped_experiments_are_valid() {
    for text in SHIPPED {
        let experiment = Experiment::from_toml(text, &[]).unwrap();
        assert!(!experiment.cells.is_empty());
    }
}

// ---------------------------------------------------------------------------
// Regressions: inputs that panicked before their fix
// ---------------------------------------------------------------------------

fn set(text: &str) -> Override {
    Override::parse(text).unwrap()
}

fn crawler_with(sets: &[&str]) -> Result<Experiment, ConfigError> {
    Experiment::from_toml(SHIPPED[0], &sets.iter().map(|s| set(s)).collect::<Vec<_>>())
}

/// `to − from` overflowed to ∞, and `∞ as u64 + 1` overflowed.
#[test]
fn a_range_wider_than_f64_is_an_error_not_an_overflow() {
    let err = crawler_with(&["rec.mu_init={ from = -1e308, to = 1e308, step = 1 }"]).unwrap_err();
    assert!(err.to_string().contains("rec.mu_init"), "{err}");
    let err = crawler_with(&["agent.lambda={ from = 0, to = 1, step = 5e-324 }"]).unwrap_err();
    assert!(err.to_string().contains("at most 1000000 values"), "{err}");
}

/// The product of the sweep sizes overflowed `usize` (and huge products
/// were expanded in memory).
#[test]
fn a_sweep_of_more_cells_than_usize_is_an_error_not_an_overflow() {
    let keys = [
        "agent.alpha",
        "agent.gamma",
        "agent.trace_threshold",
        "rec.step_size",
        "rec.mu_init",
        "rec.sigma_init",
        "rec.sigma_min",
        "rec.sigma_max",
        "rec.theta_min",
        "rec.theta_max",
    ];
    let sets: Vec<String> = keys.iter().map(|k| format!("{k}={{ from = 0.01, to = 1.0, step = 0.01 }}")).collect();
    let err = crawler_with(&sets.iter().map(String::as_str).collect::<Vec<_>>()).unwrap_err();
    assert!(err.to_string().contains("at most 1000000 cells"), "{err}");
}

/// Total agent steps of an accepted experiment overflowed `u64` in a sum:
/// the most runs of the longest runs, over 100 values of λ, make over 10^20
/// steps.
#[test]
fn total_steps_saturate_instead_of_overflowing() {
    let experiment = crawler_with(&[
        &format!("run.runs={}", rec_lambda_sweep::config::MAX_RUNS),
        &format!("run.steps={}", rec_lambda::experiment::MAX_RUN_STEPS),
        "run.curve_bin=1000000",
        "agent.lambda={ from = 0.0, to = 0.99, step = 0.01 }",
    ])
    .unwrap();
    assert_eq!(experiment.total_steps(), u64::MAX);
}

/// A grid too large for the table passed validation and then failed in the
/// run (an `expect` on the grid, or the trace list's 32-bit assertion).
#[test]
fn a_grid_too_large_is_refused_before_any_run() {
    let text = SHIPPED[2];
    let err =
        Experiment::from_toml(text, &[set("environment.bins=[9223372036854775807, 9223372036854775807]")]).unwrap_err();
    assert!(err.to_string().contains("environment.bins"), "{err}");
    let err = Experiment::from_toml(text, &[set("environment.bins=[65536, 65536]")]).unwrap_err();
    assert!(err.to_string().contains("state-action pairs"), "{err}");
}
