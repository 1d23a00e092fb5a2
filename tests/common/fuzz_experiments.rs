//! Experiment files and `--set` overrides for tests/fuzz.rs, generated from
//! the schema ([`KEYS`], the tasks of [`Registry`]) so that a setting added
//! to the core is fuzzed without a change here.
//!
//! An experiment starts as a valid small one on a random task and then takes
//! a few mutations: a setting set to a value drawn by its type from
//! adversarial pools (0, −1, 2⁶³ − 1, 1e308, nan, inf, wrong types, empty and
//! mixed lists, ranges, long and unicode strings), a setting removed, an
//! unknown key, a duplicated line, and sometimes a byte of corruption.

use proptest::prelude::*;
use proptest::sample::select;
use rec_lambda::experiment::{HORIZON_SETTINGS, Registry};
use rec_lambda::settings::{Setting, SettingType};
use rec_lambda_sweep::config::{KEYS, RUNS};

/// Whose values an experiment may hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Profile {
    /// Parsed only: any value, however long the run it asks for.
    Parse,
    /// Also run: settings that size the work (runs, horizons, grids, maps)
    /// are small or refused up front, never a legitimately long run.
    Run,
}

/// A TOML value as written in a file.
type Text = String;

/// A finite number, or none, as a string: the values that break arithmetic.
const NUMBERS: &[&str] = &[
    "0",
    "-1",
    "0.5",
    "1",
    "1.0",
    "2",
    "0.1",
    "-0.0",
    "1e12",
    "9223372036854775807",
    "-9223372036854775808",
    "1.8446744073709552e19",
    "1e308",
    "-1e308",
    "5e-324",
    "nan",
    "+inf",
    "-inf",
];

/// Numbers in the range of most settings, so that an experiment gets past
/// its first error often enough to reach the later checks.
const PLAUSIBLE: &[&str] = &["0.1", "0.5", "0.9", "1"];

/// Values of the wrong type for nearly every setting, and malformed ranges.
const WRONG: &[&str] = &[
    "\"text\"",
    "\"\"",
    "true",
    "[]",
    "[1, \"a\", true]",
    "[[1, 2], [3]]",
    "{}",
    "{ a = 1 }",
    "1979-05-27T07:32:00Z",
    "{ from = 0.0, to = 1.0, step = 0.5 }",
    "{ from = 1, to = 0, step = 0.1 }",
    "{ from = 0, to = 1, step = 0 }",
    "{ from = 0, to = 1, step = -0.5 }",
    "{ from = 0, to = 1, step = nan }",
    "{ from = 0, to = inf, step = 1 }",
    "{ from = 0, to = 1e308, step = 1e-308 }",
    "{ from = 0, to = 2000000, step = 1 }",
    "{ from = 0 }",
    "{ from = 0, to = 1, step = 0.5, by = 1 }",
];

/// Strings: names that are not path components, a long one, unicode.
fn strings() -> Vec<Text> {
    let raw = ["fuzz", "", "λ-名前", "../escape", ".hidden", "a/b", "/", "..", "nul\0byte", "CON"];
    let mut all: Vec<Text> = raw.iter().map(|s| quote(s)).collect();
    all.push(quote(&"x".repeat(10_000)));
    all
}

/// `s` as a TOML basic string, escaped.
pub fn quote(s: &str) -> Text {
    toml::Value::String(s.into()).to_string()
}

/// Integers ≥ 1 that keep a run short, and the ones refused up front.
fn counts(profile: Profile) -> Vec<&'static str> {
    let mut all = vec!["1", "2", "3", "50", "0", "-1", "1.5", "\"3\"", "nan", "1.8446744073709552e19", "true"];
    if profile == Profile::Parse {
        all.extend(["1000000000000", "9223372036854775807", "1e12", "1000001", "1000000"]);
    }
    all
}

/// One value of `setting`'s own type (a single value, not a sweep).
fn typed(setting: &'static Setting, profile: Profile) -> BoxedStrategy<Text> {
    let texts = |v: Vec<Text>| select(v).boxed();
    let words = |v: &[&str]| select(v.iter().map(|s| s.to_string()).collect::<Vec<_>>()).boxed();
    match setting.ty {
        SettingType::Text => texts(strings()),
        SettingType::Choice(choices) => {
            let mut all: Vec<Text> = choices.iter().map(|c| quote(c)).collect();
            all.push(quote("nonsense"));
            texts(all)
        }
        SettingType::Number => prop_oneof![2 => words(PLAUSIBLE), 3 => words(NUMBERS)].boxed(),
        SettingType::Count => prop_oneof![2 => words(&["1", "2", "3"]), 3 => words(&counts(profile))].boxed(),
        SettingType::Seed => words(&["0", "1", "9223372036854775807", "-1", "1.5"]),
        SettingType::Bool => words(&["true", "false", "1", "\"true\""]),
        SettingType::Counts(n) => counts_list(n),
        SettingType::Numbers => words(&["[0.1]", "[]", "[nan]", "[0.5, 1]", "[1, \"a\"]", "[1e308, -inf]"]),
        SettingType::Texts => texts(
            [&["SF", "FG"][..], &["SFFF", "FHFH", "FFFH", "HFFG"], &["S", "FG"], &[""], &[], &["λλ", "GS"]]
                .iter()
                .map(|rows| format!("[{}]", rows.iter().map(|r| quote(r)).collect::<Vec<_>>().join(", ")))
                .chain(["[1]".to_string()])
                .collect(),
        ),
    }
}

/// A list of `n` integers (a grid's bins), small, of the wrong length or
/// shape, or huge.
fn counts_list(n: usize) -> BoxedStrategy<Text> {
    let small = proptest::collection::vec(1u64..6, n).prop_map(|v| format!("{v:?}"));
    let mut odd: Vec<Text> =
        ["[]", "[0, 0]", "[1]", "[2, 2, 2]", "[-1, 3]", "[1.5, 2]", "[\"a\", 2]"].map(String::from).into();
    // 10⁵ × 10⁵ bins ask terabytes for the Q table: `run` refuses them up front.
    odd.extend(["[100000, 100000]", "[18446744073709551615, 2]", "[9223372036854775807, 2]"].map(String::from));
    prop_oneof![3 => small, 2 => select(odd)].boxed()
}

/// A value for `setting`: its type's own (most often), a wrong type, or,
/// when it sweeps, a list of up to 3 of its values (duplicates included).
pub fn value(setting: &'static Setting, profile: Profile) -> BoxedStrategy<Text> {
    let one = typed(setting, profile);
    let list = proptest::collection::vec(typed(setting, profile), 0..=3).prop_map(|v| format!("[{}]", v.join(", ")));
    // A run-length setting never gets a range there: a range of integers
    // may be long and valid.
    let wrong: Vec<Text> = WRONG
        .iter()
        .filter(|w| profile == Profile::Parse || !w.starts_with('{') || !sizes_the_work(setting))
        .map(|w| w.to_string())
        .collect();
    if setting.sweepable {
        prop_oneof![6 => one, 2 => select(wrong), 2 => list].boxed()
    } else {
        prop_oneof![8 => one, 2 => select(wrong)].boxed()
    }
}

/// Whether `setting` sizes a run's work: its runs, its length, its grid or map.
fn sizes_the_work(setting: &Setting) -> bool {
    *setting == RUNS
        || HORIZON_SETTINGS.iter().any(|h| h.path == setting.path)
        || matches!(setting.ty, SettingType::Count | SettingType::Counts(_) | SettingType::Texts)
}

/// One change to the valid base experiment.
#[derive(Debug, Clone)]
enum Mutation {
    /// Set (or add) a setting of the schema.
    Set(&'static str, Text),
    /// Remove the setting at this index of the entries, if any.
    Remove(usize),
    /// A key the schema does not have, in a section it may or may not have.
    Unknown(String, Text),
    /// The entry at this index written twice.
    Duplicate(usize),
}

/// A mutation, its setting drawn from the task's own settings, the
/// learner's (not the environment's), or the whole schema (mostly settings
/// no cell of the task reads).
fn mutation(task_settings: Vec<&'static Setting>, profile: Profile) -> impl Strategy<Value = Mutation> {
    let all: Vec<&'static Setting> = KEYS.to_vec();
    let learner: Vec<&'static Setting> = KEYS.iter().copied().filter(|k| !k.path.starts_with("environment.")).collect();
    let set = |pool: Vec<&'static Setting>| {
        select(pool).prop_flat_map(move |s| value(s, profile).prop_map(move |v| Mutation::Set(s.path, v)))
    };
    let unknown = (select(UNKNOWN_SECTIONS), select(UNKNOWN_NAMES), select(NUMBERS))
        .prop_map(|(section, name, v)| Mutation::Unknown(join(section, name), v.to_string()));
    prop_oneof![
        8 => set(task_settings),
        8 => set(learner),
        3 => set(all),
        2 => any::<usize>().prop_map(Mutation::Remove),
        2 => unknown,
        // A duplicated line is a TOML error, found before any setting is read.
        1 => any::<usize>().prop_map(Mutation::Duplicate),
    ]
}

/// Where an unknown key goes: real sections, a section's parent, none.
const UNKNOWN_SECTIONS: &[&str] =
    &["", "agent", "environment", "run", "meta", "meta.lambda", "meta.alpha", "rec", "nonsense"];

/// Unknown keys: a typo, unicode, a space, empty, and real names in the wrong section.
const UNKNOWN_NAMES: &[&str] = &["lamda", "λ", "x y", "", "kind", "control", "runs"];

fn join(section: &str, name: &str) -> String {
    if section.is_empty() { name.into() } else { format!("{section}.{name}") }
}

/// The tasks with whether each is episodic.
fn tasks() -> Vec<(&'static str, bool)> {
    let registry = Registry::new();
    registry
        .environment_names()
        .into_iter()
        .map(|name| (name, registry.environment(name).expect("a listed task").decl().is_episodic()))
        .collect()
}

/// An experiment file: a valid small one on a random task, mutated up to
/// `max_mutations` times, in the Parse profile sometimes corrupted.
pub fn experiment(profile: Profile, max_mutations: usize) -> impl Strategy<Value = Text> {
    select(tasks()).prop_flat_map(move |(task, episodic)| {
        let decl = Registry::new().environment(task).expect("a listed task").decl();
        // None half the time: each mutation is likely an error, and an
        // experiment with one stops there.
        let count = prop_oneof![Just(0), 1..=max_mutations];
        let mutations = (count, proptest::collection::vec(mutation(decl.settings.to_vec(), profile), max_mutations))
            .prop_map(|(n, m)| m.into_iter().take(n).collect::<Vec<_>>());
        let corruption = match profile {
            Profile::Parse => proptest::option::weighted(0.1, (0.0..1.0f64, select(CORRUPTIONS))).boxed(),
            Profile::Run => Just(None).boxed(),
        };
        (1u64..=3, 1u64..=300, 1u64..=3, 1u64..=60, mutations, corruption).prop_map(
            move |(runs, steps, episodes, max_steps, mutations, corruption)| {
                let mut entries: Vec<(String, Text)> = vec![
                    ("name".into(), quote("fuzz")),
                    ("environment.kind".into(), quote(task)),
                    ("agent.alpha".into(), "0.5".into()),
                    ("agent.gamma".into(), "0.9".into()),
                    ("agent.lambda".into(), "0.5".into()),
                    ("exploration.policy".into(), quote("egreedy")),
                    ("exploration.control".into(), quote("fixed")),
                    ("exploration.value".into(), "0.1".into()),
                    ("run.runs".into(), runs.to_string()),
                ];
                if episodic {
                    entries.push(("run.episodes".into(), episodes.to_string()));
                    entries.push(("run.max_episode_steps".into(), max_steps.to_string()));
                } else {
                    entries.push(("run.steps".into(), steps.to_string()));
                }
                for m in mutations {
                    apply(&mut entries, m);
                }
                let text = render(&entries);
                corruption.map_or_else(|| text.clone(), |(at, what)| corrupt(&text, at, what))
            },
        )
    })
}

fn apply(entries: &mut Vec<(String, Text)>, mutation: Mutation) {
    match mutation {
        Mutation::Set(path, value) => match entries.iter_mut().find(|(p, _)| p == path) {
            Some(entry) => entry.1 = value,
            None => entries.push((path.into(), value)),
        },
        Mutation::Remove(i) if !entries.is_empty() => {
            entries.remove(i % entries.len());
        }
        Mutation::Unknown(path, value) => entries.push((path, value)),
        Mutation::Duplicate(i) if !entries.is_empty() => entries.push(entries[i % entries.len()].clone()),
        Mutation::Remove(_) | Mutation::Duplicate(_) => {}
    }
}

/// The entries as a TOML file: the top-level keys first, then one
/// `[section]` per section in order of first appearance.
fn render(entries: &[(String, Text)]) -> Text {
    let split =
        |path: &str| path.rsplit_once('.').map_or((String::new(), path.to_string()), |(s, k)| (s.into(), k.into()));
    let mut sections: Vec<String> = Vec::new();
    for (path, _) in entries {
        let (section, _) = split(path);
        if !sections.contains(&section) {
            sections.push(section);
        }
    }
    sections.sort_by_key(|s| !s.is_empty());
    let mut text = String::new();
    for section in sections {
        if !section.is_empty() {
            text += &format!("\n[{}]\n", section.split('.').map(key).collect::<Vec<_>>().join("."));
        }
        for (path, value) in entries {
            let (s, k) = split(path);
            if s == section {
                text += &format!("{} = {value}\n", key(&k));
            }
        }
    }
    text
}

/// A key component, quoted unless it is a bare key.
fn key(component: &str) -> String {
    let bare = !component.is_empty() && component.chars().all(|c| c.is_ascii_alphanumeric() || "-_".contains(c));
    if bare { component.into() } else { quote(component) }
}

/// What a corruption inserts (an empty string truncates the file there).
const CORRUPTIONS: &[&str] = &["", "=", "[", "\"", "\0", "\u{feff}", "\n[", "]]", "\\", "\n[agent]\n"];

/// `text` with `what` inserted (or, if empty, cut) at fraction `at` of its length.
fn corrupt(text: &str, at: f64, what: &str) -> Text {
    let mut i = (text.len() as f64 * at) as usize;
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    if what.is_empty() { text[..i].into() } else { format!("{}{what}{}", &text[..i], &text[i..]) }
}

/// A `--set section.key=value` argument: a real key with a value of the
/// experiments' pools, a bare word or list of them, or a malformed one.
pub fn set_override(profile: Profile) -> impl Strategy<Value = String> {
    let real =
        select(KEYS.to_vec()).prop_flat_map(move |s| value(s, profile).prop_map(move |v| format!("{}={v}", s.path)));
    let paths: Vec<&'static str> = KEYS.iter().map(|k| k.path).collect();
    let bare = (select(paths), select(BARE_WORDS)).prop_map(|(p, w)| format!("{p}={w}"));
    prop_oneof![5 => real, 2 => bare, 1 => select(ODD_OVERRIDES).prop_map(String::from)]
}

/// Values as a shell user types them: bare words, a list of them, broken TOML.
const BARE_WORDS: &[&str] = &["egreedy", "[egreedy, mbe]", "[a, 1]", "", "{", "\"unterminated", "8x8", "rec-local"];

/// Overrides with no key, an empty component, a section or a value replaced.
const ODD_OVERRIDES: &[&str] =
    &["=1", "lambda", "a..b=1", ".x=1", "run=3", "environment.kind.x=1", "name=fuzz2", "name=../escape", "λ=1"];
