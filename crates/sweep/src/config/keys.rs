//! The schema: every setting an experiment file may contain.

use toml::Value;

use super::ConfigError;
use rec_lambda::experiment::PolicyKind;

/// `run.seed` when the file gives none.
pub const DEFAULT_SEED: u64 = 1;

/// The type of a setting's (single) value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Any string.
    Text,
    /// One of these strings.
    Choice(&'static [&'static str]),
    /// A finite number (integers are accepted).
    Float,
    /// A non-negative integer.
    Count,
    /// `true` or `false`.
    Bool,
    /// A list of this many non-negative integers.
    Counts(usize),
    /// A non-empty list of finite numbers.
    Floats,
}

impl Kind {
    /// Whether the setting's own value is a list (so only a list of lists sweeps).
    pub(super) fn is_list(self) -> bool {
        matches!(self, Kind::Counts(_) | Kind::Floats)
    }

    fn describe(self) -> String {
        match self {
            Kind::Text => "a string".into(),
            Kind::Choice(choices) => format!("one of {}", choices.join(", ")),
            Kind::Float => "a number".into(),
            Kind::Count => "a non-negative integer".into(),
            Kind::Bool => "true or false".into(),
            Kind::Counts(n) => format!("a list of {n} integers ≥ 1"),
            Kind::Floats => "a non-empty list of numbers".into(),
        }
    }

    /// Checks one value.
    pub(super) fn check(self, key: &str, value: &Value) -> Result<(), ConfigError> {
        let ok = match (self, value) {
            (Kind::Text, Value::String(_)) => true,
            (Kind::Choice(choices), Value::String(s)) => {
                if !choices.contains(&s.as_str()) {
                    return Err(ConfigError::invalid(key, &format!("{s:?}"), &self.describe()));
                }
                true
            }
            (Kind::Float, Value::Float(x)) => {
                if !x.is_finite() {
                    return Err(ConfigError::invalid(key, &number_text(*x), "a finite number"));
                }
                true
            }
            (Kind::Float, Value::Integer(_)) | (Kind::Bool, Value::Boolean(_)) => true,
            (Kind::Count, Value::Integer(i)) => {
                if *i < 0 {
                    return Err(ConfigError::invalid(key, &i.to_string(), "an integer ≥ 0"));
                }
                true
            }
            (Kind::Counts(n), Value::Array(items)) => {
                if items.len() != n || !items.iter().all(|v| v.as_integer().is_some_and(|i| i >= 1)) {
                    return Err(ConfigError::invalid(key, &value_text(value), &self.describe()));
                }
                true
            }
            (Kind::Floats, Value::Array(items)) => {
                let finite = |v: &Value| Kind::Float.check(key, v).is_ok();
                if items.is_empty() || !items.iter().all(finite) {
                    return Err(ConfigError::invalid(key, &value_text(value), &self.describe()));
                }
                true
            }
            _ => false,
        };
        if ok { Ok(()) } else { Err(ConfigError::wrong_type(key, &self.describe(), value)) }
    }
}

/// One setting of the schema.
#[derive(Debug, Clone, Copy)]
pub struct Key {
    /// Dotted path, e.g. `agent.lambda`.
    pub path: &'static str,
    /// Type of one value.
    pub kind: Kind,
    /// Whether it may be a list or range.
    pub sweepable: bool,
    /// The default, in words (`required` if there is none).
    pub default: &'static str,
    /// What it means.
    pub doc: &'static str,
}

const fn key(path: &'static str, kind: Kind, sweepable: bool, default: &'static str, doc: &'static str) -> Key {
    Key { path, kind, sweepable, default, doc }
}

const POLICIES: &[&str] = &["egreedy", "softmax", "mbe", "vdbe-softmax"];
const CONTROLS: &[&str] = &["fixed", "rec-local", "rec-global"];
const ENVIRONMENTS: &[&str] = &["crawler", "mountain-car", "two-goal-mountain-car"];

/// The two-goal mountain car's settings, by their keys in `[environment]`
/// (the field names of [`TwoGoalSettings`](rec_lambda::env::TwoGoalSettings)).
pub(super) const TWO_GOAL_KEYS: &[&str] = &[
    "environment.step_reward",
    "environment.left_goal_reward",
    "environment.right_goal_reward",
    "environment.start_position",
    "environment.start_velocity",
    "environment.accelerations",
    "environment.force",
    "environment.gravity",
    "environment.max_speed",
    "environment.min_position",
    "environment.max_position",
    "environment.left_goal_position",
    "environment.right_goal_position",
];

/// Every setting, in sweep order (earlier keys vary slower).
pub const KEYS: &[Key] = &[
    key("name", Kind::Text, false, "required", "Experiment name; the default output directory is results/<name>/."),
    key("environment.kind", Kind::Choice(ENVIRONMENTS), true, "required", "The task."),
    key("environment.reward_noise_sd", Kind::Float, true, "1.0 (paper)", "crawler: s.d. of the Gaussian reward noise."),
    key(
        "environment.bins",
        Kind::Counts(2),
        true,
        "[20, 20] (ours)",
        "Mountain cars: grid bins of position and velocity (the tabular state).",
    ),
    key("environment.step_reward", Kind::Float, true, "-1 (ours)", "two-goal-mountain-car: reward of every step."),
    key(
        "environment.left_goal_reward",
        Kind::Float,
        true,
        "50 (ours)",
        "two-goal-mountain-car: added on reaching the left goal.",
    ),
    key(
        "environment.right_goal_reward",
        Kind::Float,
        true,
        "100 (ours)",
        "two-goal-mountain-car: added on reaching the right goal.",
    ),
    key(
        "environment.start_position",
        Kind::Float,
        true,
        "-0.5 (ours)",
        "two-goal-mountain-car: the single start position.",
    ),
    key("environment.start_velocity", Kind::Float, true, "0 (ours)", "two-goal-mountain-car: the start velocity."),
    key(
        "environment.accelerations",
        Kind::Floats,
        true,
        "[-1, -0.5, 0, 0.5, 1] (ours)",
        "two-goal-mountain-car: action i pushes with accelerations[i] × force.",
    ),
    key("environment.force", Kind::Float, true, "0.001 (Gymnasium)", "two-goal-mountain-car: push of multiplier 1."),
    key(
        "environment.gravity",
        Kind::Float,
        true,
        "0.0025 (Gymnasium)",
        "two-goal-mountain-car: the slope pulls with −cos(3x)·gravity.",
    ),
    key("environment.max_speed", Kind::Float, true, "0.07 (Gymnasium)", "two-goal-mountain-car: speed limit."),
    key("environment.min_position", Kind::Float, true, "-1.2 (Gymnasium)", "two-goal-mountain-car: the left wall."),
    key(
        "environment.max_position",
        Kind::Float,
        true,
        "0.6 (Gymnasium)",
        "two-goal-mountain-car: right end of the track.",
    ),
    key(
        "environment.left_goal_position",
        Kind::Float,
        true,
        "-1.2 (ours)",
        "two-goal-mountain-car: the left goal is x ≤ this.",
    ),
    key(
        "environment.right_goal_position",
        Kind::Float,
        true,
        "0.5 (Gymnasium's flag)",
        "two-goal-mountain-car: the right goal is x ≥ this.",
    ),
    key("exploration.policy", Kind::Choice(POLICIES), true, "required", "Action-selection policy (MODEL.md §2)."),
    key(
        "exploration.control",
        Kind::Choice(CONTROLS),
        true,
        "required",
        "Who sets the exploration parameter (MODEL.md §3).",
    ),
    key(
        "exploration.value",
        Kind::Float,
        true,
        "required with fixed",
        "fixed: ε (egreedy, mbe) in [0,1], or τ (softmax) / φ (vdbe-softmax) > 0.",
    ),
    key(
        "exploration.boltzmann_temperature",
        Kind::Float,
        true,
        "1.0 (paper for VDBE; ours for MBE)",
        "Temperature of the exploring Boltzmann actions of mbe and vdbe-softmax over values scaled to [−1, 1].",
    ),
    key("agent.alpha", Kind::Float, true, "required", "Step size α ∈ (0, 1]."),
    key("agent.gamma", Kind::Float, true, "required", "Discount γ ∈ (0, 1]."),
    key("agent.lambda", Kind::Float, true, "required", "Trace decay λ ∈ [0, 1]."),
    key("agent.trace_threshold", Kind::Float, true, "0.001 (ours)", "Θ > 0: traces below it leave the list."),
    key(
        "agent.zero_other_traces",
        Kind::Bool,
        true,
        "false (paper)",
        "Zero the traces of a visited state's other actions (Singh & Sutton).",
    ),
    key("rec.step_size", Kind::Float, true, "agent.alpha", "REC step size α in Eq. 9-12 (α_R = α·σ²)."),
    key("rec.theta_min", Kind::Float, true, "0 (ε, paper) / −5 (log τ, φ; ours)", "Lower bound of θ and μ."),
    key("rec.theta_max", Kind::Float, true, "1 (ε, paper) / 5 (log τ, φ; ours)", "Upper bound of θ and μ."),
    key("rec.mu_init", Kind::Float, true, "0.5 (ε) / 0 (log τ, φ); ours", "Initial μ, in θ space."),
    key("rec.sigma_init", Kind::Float, true, "0.5 (ours)", "Initial σ."),
    key("rec.sigma_min", Kind::Float, true, "0.001 (paper)", "Lower bound of σ."),
    key("rec.sigma_max", Kind::Float, true, "5 (paper)", "Upper bound of σ."),
    key("run.runs", Kind::Count, false, "required", "Independent runs per cell."),
    key(
        "run.seed",
        Kind::Count,
        false,
        "1",
        "Experiment seed; a run's stream depends on it, the cell's settings and the run index only.",
    ),
    key("run.steps", Kind::Count, false, "required for crawler", "Steps per run of a continuing task."),
    key("run.episodes", Kind::Count, false, "required for mountain cars", "Episodes per run of an episodic task."),
    key(
        "run.max_episode_steps",
        Kind::Count,
        false,
        "200 (mountain-car, Gymnasium) / 1000 (two-goal, ours)",
        "Step limit of an episode: a truncation, which still bootstraps.",
    ),
    key("run.curve_bin", Kind::Count, false, "100 steps / 1 episode", "Learning-curve bin width."),
];

/// Sections that may hold settings.
const SECTIONS: &[&str] = &["environment", "exploration", "agent", "rec", "run"];

/// The schema entry at `path`.
pub(super) fn find(path: &str) -> Option<&'static Key> {
    KEYS.iter().find(|k| k.path == path)
}

/// Whether `path` is a section.
pub(super) fn is_section(path: &str) -> bool {
    SECTIONS.contains(&path)
}

/// What may stand inside `section` ("" for the top level), for error messages.
pub(super) fn allowed_in(section: &str) -> String {
    let names: Vec<&str> = if section.is_empty() {
        KEYS.iter().filter(|k| !k.path.contains('.')).map(|k| k.path).chain(SECTIONS.iter().copied()).collect()
    } else if is_section(section) {
        KEYS.iter().filter_map(|k| k.path.strip_prefix(section)?.strip_prefix('.')).collect()
    } else {
        return format!("`{section}` is not a section; sections are {}", SECTIONS.join(", "));
    };
    let place = if section.is_empty() { "at the top level".to_string() } else { format!("in [{section}]") };
    format!("allowed {place}: {}", names.join(", "))
}

/// The output-column name of a setting: its last path component, `env` for the task.
pub(super) fn column_name(path: &str) -> &str {
    match path {
        "environment.kind" => "env",
        _ => path.rsplit('.').next().unwrap_or(path),
    }
}

/// The dotted path of a library parameter name (`lambda` ↦ `agent.lambda`).
pub(super) fn path_of(name: &str) -> String {
    match name {
        "steps" | "episodes" | "max_episode_steps" | "curve_bin" => format!("run.{name}"),
        _ => KEYS.iter().find(|k| column_name(k.path) == name).map_or_else(|| name.to_string(), |k| k.path.to_string()),
    }
}

/// What a missing setting is, from the schema: `: required (Discount γ ∈ (0, 1])`.
pub(super) fn missing_hint(path: &str) -> String {
    find(path).map_or_else(String::new, |k| format!(": {} ({})", k.default, k.doc.trim_end_matches('.')))
}

/// Why nothing reads `path`.
pub(super) fn unused_reason(path: &str) -> String {
    match path {
        "exploration.value" => "it is read only with control = \"fixed\"".into(),
        p if p.starts_with("rec.") => "it is read only with control = \"rec-local\" or \"rec-global\"".into(),
        "exploration.boltzmann_temperature" => "it is read only by policy = \"mbe\" or \"vdbe-softmax\"".into(),
        "run.steps" => "only the continuing crawler runs for steps; episodic tasks use run.episodes".into(),
        "run.episodes" | "run.max_episode_steps" => "only episodic tasks (the mountain cars) have episodes".into(),
        _ => "the environment kind does not have this setting".into(),
    }
}

/// A value as a number (checked before).
pub(super) fn as_f64(value: &Value) -> f64 {
    match value {
        Value::Integer(i) => *i as f64,
        Value::Float(x) => *x,
        other => unreachable!("checked as a number: {other}"),
    }
}

/// A value as a count (checked before, but a count can be required to be ≥ 0 only).
pub(super) fn as_u64(path: &str, value: &Value) -> Result<u64, ConfigError> {
    value
        .as_integer()
        .and_then(|i| u64::try_from(i).ok())
        .ok_or_else(|| ConfigError::wrong_type(path, "a non-negative integer", value))
}

/// A policy name (checked before).
pub(super) fn policy_kind(name: &str) -> PolicyKind {
    PolicyKind::ALL.into_iter().find(|k| k.name() == name).expect("checked against POLICIES")
}

/// A number as a message shows it: in exponent form where plain digits would
/// be long (`1e300`, not 301 digits).
pub(super) fn number_text(x: f64) -> String {
    let magnitude = x.abs();
    if magnitude != 0.0 && !(1e-6..1e16).contains(&magnitude) { format!("{x:e}") } else { x.to_string() }
}

/// A value as a message shows it: as written, but numbers as [`number_text`].
pub(super) fn value_text(value: &Value) -> String {
    match value {
        Value::Float(x) => number_text(*x),
        Value::Array(items) => format!("[{}]", items.iter().map(value_text).collect::<Vec<_>>().join(", ")),
        other => other.to_string(),
    }
}

/// A value as it appears in an output column.
pub(super) fn label(value: &Value) -> String {
    match value {
        Value::String(s) => s.clone(),
        Value::Float(x) => x.to_string(),
        other => other.to_string(),
    }
}

/// The configuration reference as a Markdown table (`rec-lambda keys`).
pub fn reference_markdown() -> String {
    let mut text = String::from("| key | type | sweepable | default | meaning |\n|---|---|---|---|---|\n");
    for k in KEYS {
        let sweep = if k.sweepable { "yes" } else { "no" };
        text += &format!("| `{}` | {} | {sweep} | {} | {} |\n", k.path, k.kind.describe(), k.default, k.doc);
    }
    text
}
