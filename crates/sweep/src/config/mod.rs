//! Experiment files: TOML in, [`Experiment`] (a list of resolved cells) out.
//!
//! Every setting may be one value, a list, or an inclusive range
//! `{ from = 0.0, to = 1.0, step = 0.05 }`. Lists and ranges are sweep axes;
//! the cells are their Cartesian product, in the order of [`KEYS`] with the
//! last axis varying fastest. Unknown keys, wrong types, out-of-range values
//! and keys no cell uses are errors that name the key: nothing is guessed.
//!
//! ```
//! use rec_lambda_sweep::config::Experiment;
//! let text = r#"
//!     name = "demo"
//!     [environment]
//!     kind = "crawler"
//!     [agent]
//!     gamma = 0.95
//!     alpha = [0.1, 1.0]
//!     lambda = { from = 0.0, to = 1.0, step = 0.5 }
//!     [exploration]
//!     policy = "egreedy"
//!     control = "rec-local"
//!     [run]
//!     runs = 10
//!     steps = 1000
//! "#;
//! let experiment = Experiment::from_toml(text, &[])?;
//! assert_eq!(experiment.cells.len(), 6); // 2 α × 3 λ
//! assert_eq!(experiment.cells[1].labels, ["crawler", "egreedy", "rec-local", "0.1", "0.5", "0.95"]);
//!
//! let err = Experiment::from_toml(&text.replace("lambda =", "lamda ="), &[]).unwrap_err();
//! assert!(err.to_string().contains("agent.lamda"));
//! # Ok::<(), rec_lambda_sweep::config::ConfigError>(())
//! ```

mod keys;
mod sweep;

pub use keys::{KEYS, Key, Kind, reference_markdown};
pub use sweep::Axis;

use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};

use toml::Value;

use rec_lambda::ParameterError;
use rec_lambda::agent::QLambdaParams;
use rec_lambda::control::RecParams;
use rec_lambda::env::{MOUNTAIN_CAR_BINS, TwoGoalSettings};
use rec_lambda::experiment::{
    CellSpec, ControlSpec, EnvironmentSpec, Horizon, MetricNames, PolicyKind, PolicySpec, metric_names,
};

/// A problem with an experiment's configuration.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file is not valid TOML.
    #[error("not valid TOML: {0}")]
    Parse(String),
    /// A key the schema does not have.
    #[error("unknown setting `{key}`: {allowed}")]
    UnknownKey {
        /// The dotted key.
        key: String,
        /// What is allowed there.
        allowed: String,
    },
    /// A value of the wrong type.
    #[error("`{key}` must be {expected}, found {found}")]
    WrongType {
        /// The dotted key.
        key: String,
        /// The type wanted.
        expected: String,
        /// What was written.
        found: String,
    },
    /// A value outside what the setting allows.
    #[error("`{key}` = {value} is not allowed: use {allowed}")]
    Invalid {
        /// The dotted key.
        key: String,
        /// The rejected value.
        value: String,
        /// What is allowed.
        allowed: String,
    },
    /// A required setting is absent.
    #[error("missing setting `{key}`{}", keys::missing_hint(key))]
    Missing {
        /// The dotted key.
        key: String,
    },
    /// A list or range where only one value makes sense.
    #[error("`{key}` cannot be swept: give a single value")]
    NotSweepable {
        /// The dotted key.
        key: String,
    },
    /// A setting that no cell of the experiment uses.
    #[error("`{key}` is set but no cell uses it ({why}); remove it")]
    Unused {
        /// The dotted key.
        key: String,
        /// Why it is unused.
        why: String,
    },
    /// A `--set` that is not `section.key=value`.
    #[error("--set {text}: {reason}")]
    BadOverride {
        /// The override as given.
        text: String,
        /// What is wrong with it.
        reason: String,
    },
}

impl ConfigError {
    pub(crate) fn invalid(key: &str, value: &str, allowed: &str) -> Self {
        Self::Invalid { key: key.into(), value: value.into(), allowed: allowed.into() }
    }

    pub(crate) fn wrong_type(key: &str, expected: &str, found: &Value) -> Self {
        Self::WrongType { key: key.into(), expected: expected.into(), found: describe(found) }
    }
}

fn describe(value: &Value) -> String {
    let kind = match value {
        Value::String(_) => "a string",
        Value::Integer(_) => "an integer",
        Value::Float(_) => "a float",
        Value::Boolean(_) => "a boolean",
        Value::Datetime(_) => "a date",
        Value::Array(_) => "a list",
        Value::Table(_) => "a table",
    };
    format!("{kind} ({value})")
}

/// A `--set section.key=value` override. The value is read as TOML, so lists
/// and ranges work; a bare word is taken as a string.
///
/// ```
/// use rec_lambda_sweep::config::Override;
/// let o = Override::parse("agent.lambda=[0, 0.5, 1]")?;
/// assert_eq!(o.key, "agent.lambda");
/// assert_eq!(Override::parse("exploration.policy=egreedy")?.value.as_str(), Some("egreedy"));
/// assert_eq!(Override::parse("exploration.policy=[egreedy, mbe]")?.value.as_array().unwrap().len(), 2);
/// assert!(Override::parse("lambda").is_err());
/// # Ok::<(), rec_lambda_sweep::config::ConfigError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// The dotted key.
    pub key: String,
    /// The new value.
    pub value: Value,
}

impl Override {
    /// Parses `section.key=value`.
    pub fn parse(text: &str) -> Result<Self, ConfigError> {
        let bad = |reason: &str| ConfigError::BadOverride { text: text.into(), reason: reason.into() };
        let (key, raw) = text.split_once('=').ok_or_else(|| bad("expected section.key=value"))?;
        let key = key.trim();
        if key.is_empty() || key.split('.').any(str::is_empty) {
            return Err(bad("the key is empty; expected section.key=value"));
        }
        let raw = raw.trim();
        let bare_word = |w: &str| !w.is_empty() && w.chars().all(|c| c.is_alphanumeric() || "-_".contains(c));
        let value = match format!("value = {raw}").parse::<toml::Table>() {
            Ok(mut table) => table.remove("value").expect("just parsed"),
            Err(_) if bare_word(raw) => Value::String(raw.into()),
            // `[egreedy, mbe]`: a list of bare words, as a shell user types it.
            Err(_) if raw.starts_with('[') && raw.ends_with(']') => {
                let words: Vec<&str> = raw[1..raw.len() - 1].split(',').map(str::trim).collect();
                if !words.iter().all(|w| bare_word(w)) {
                    return Err(bad("the value is not TOML, nor a list of bare words"));
                }
                Value::Array(words.into_iter().map(|w| Value::String(w.into())).collect())
            }
            Err(e) => return Err(bad(&format!("the value is not TOML: {}", e.message().trim()))),
        };
        Ok(Self { key: key.into(), value })
    }

    fn apply(&self, table: &mut toml::Table) -> Result<(), ConfigError> {
        let mut parts: Vec<&str> = self.key.split('.').collect();
        let last = parts.pop().expect("split yields at least one part");
        let mut node = table;
        for part in parts {
            let entry = node.entry(part).or_insert_with(|| Value::Table(toml::Table::new()));
            node = entry.as_table_mut().ok_or_else(|| ConfigError::BadOverride {
                text: self.key.clone(),
                reason: format!("`{part}` is not a section"),
            })?;
        }
        node.insert(last.into(), self.value.clone());
        Ok(())
    }
}

/// One cell: its settings and their printable values for the output columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// The resolved settings.
    pub spec: CellSpec,
    /// One value per [`Experiment::columns`] entry.
    pub labels: Vec<String>,
}

/// A parsed, validated experiment.
#[derive(Debug, Clone)]
pub struct Experiment {
    /// `name`.
    pub name: String,
    /// `run.seed`.
    pub seed: u64,
    /// `run.runs`.
    pub runs: u64,
    /// Names of the columns that identify a cell.
    pub columns: Vec<String>,
    /// The cells, in sweep order.
    pub cells: Vec<Cell>,
    /// What every cell measures.
    pub metrics: MetricNames,
    /// The settings as given (after overrides).
    pub settings: toml::Table,
}

/// Output columns every experiment has, in order.
const BASE_COLUMNS: [&str; 6] =
    ["environment.kind", "exploration.policy", "exploration.control", "agent.alpha", "agent.lambda", "agent.gamma"];

impl Experiment {
    /// Reads an experiment from TOML text with `overrides` applied on top.
    pub fn from_toml(text: &str, overrides: &[Override]) -> Result<Self, ConfigError> {
        let mut settings: toml::Table = text.parse().map_err(|e: toml::de::Error| ConfigError::Parse(e.to_string()))?;
        for o in overrides {
            o.apply(&mut settings)?;
        }
        let mut present = BTreeMap::new();
        flatten("", &settings, &mut present)?;

        let mut axes = BTreeMap::new();
        for key in KEYS {
            if let Some(value) = present.get(key.path) {
                let axis = sweep::axis(key.path, value, key.kind.is_list())?;
                if axis.swept && !key.sweepable {
                    return Err(ConfigError::NotSweepable { key: key.path.into() });
                }
                for v in &axis.values {
                    key.kind.check(key.path, v)?;
                }
                axes.insert(key.path, axis);
            }
        }

        let single = |path: &str| axes.get(path).map(|a: &Axis| &a.values[0]);
        let name = single("name").ok_or(ConfigError::Missing { key: "name".into() })?;
        let name = name.as_str().expect("checked as text").to_string();
        let runs = single("run.runs").ok_or(ConfigError::Missing { key: "run.runs".into() })?;
        let runs = keys::as_u64("run.runs", runs)?;
        if runs == 0 {
            return Err(ConfigError::invalid("run.runs", "0", "runs ≥ 1"));
        }
        let seed = single("run.seed").map_or(Ok(keys::DEFAULT_SEED), |v| keys::as_u64("run.seed", v))?;

        let columns: Vec<&str> = BASE_COLUMNS
            .into_iter()
            .chain(
                axes.iter()
                    .filter(|(path, axis)| {
                        !BASE_COLUMNS.contains(path)
                            && (axis.swept || (path.starts_with("environment.") && **path != "environment.kind"))
                    })
                    .map(|(path, _)| *path),
            )
            .collect();

        let used = RefCell::new(BTreeSet::new());
        let ordered: Vec<(&str, &Axis)> = KEYS.iter().filter_map(|k| axes.get(k.path).map(|a| (k.path, a))).collect();
        let lengths: Vec<usize> = ordered.iter().map(|(_, a)| a.values.len()).collect();
        let swept: Vec<&str> = ordered.iter().filter(|(_, a)| a.swept).map(|(path, _)| *path).collect();
        if sweep::cell_count(&lengths).is_none() {
            let sizes: Vec<String> =
                ordered.iter().filter(|(_, a)| a.swept).map(|(_, a)| a.values.len().to_string()).collect();
            return Err(ConfigError::invalid(
                &swept.join(" × "),
                &format!("{} values", sizes.join(" × ")),
                &format!("at most {} cells in one experiment (sweep fewer values)", sweep::MAX_CELLS),
            ));
        }
        let mut cells = Vec::new();
        for combination in sweep::product(&lengths) {
            let values: BTreeMap<&str, &Value> =
                ordered.iter().zip(&combination).map(|((path, axis), &i)| (*path, &axis.values[i])).collect();
            let resolved = Resolved { values: &values, swept: &swept, used: &used };
            let spec = resolved.cell()?;
            let labels = columns.iter().map(|c| resolved.label(c, &spec)).collect();
            cells.push(Cell { spec, labels });
        }
        for key in ["name", "run.runs", "run.seed"] {
            used.borrow_mut().insert(key);
        }
        if let Some(unused) = axes.keys().find(|k| !used.borrow().contains(*k)) {
            return Err(ConfigError::Unused { key: unused.to_string(), why: keys::unused_reason(unused) });
        }
        let metrics = metric_names(&cells[0].spec);
        if let Some(other) = cells.iter().find(|c| metric_names(&c.spec) != metrics) {
            return Err(ConfigError::invalid(
                "environment.kind",
                other.spec.environment.kind(),
                &format!(
                    "tasks that measure the same as {} (one experiment cannot mix continuing and episodic tasks)",
                    cells[0].spec.environment.kind()
                ),
            ));
        }
        let columns = columns.iter().map(|c| keys::column_name(c).to_string()).collect();
        Ok(Self { name, seed, runs, columns, cells, metrics, settings })
    }

    /// Total agent steps of the experiment (an upper bound for episodic tasks),
    /// `u64::MAX` if more.
    pub fn total_steps(&self) -> u64 {
        self.cells.iter().fold(0, |total, c| total.saturating_add(c.spec.steps_per_run().saturating_mul(self.runs)))
    }
}

/// Collects every leaf setting as `dotted.path ↦ value`; a table is a section
/// unless its path is a setting (then it is a range).
fn flatten<'a>(prefix: &str, table: &'a toml::Table, out: &mut BTreeMap<String, &'a Value>) -> Result<(), ConfigError> {
    for (name, value) in table {
        let path = if prefix.is_empty() { name.clone() } else { format!("{prefix}.{name}") };
        if keys::find(&path).is_some() {
            out.insert(path, value);
        } else if let (Value::Table(inner), true) = (value, keys::is_section(&path)) {
            flatten(&path, inner, out)?;
        } else {
            return Err(ConfigError::UnknownKey { allowed: keys::allowed_in(prefix), key: path });
        }
    }
    Ok(())
}

/// One combination of sweep values, read into a [`CellSpec`]. Records which
/// keys it read, so keys that no cell reads can be reported.
struct Resolved<'a> {
    values: &'a BTreeMap<&'a str, &'a Value>,
    /// The swept keys, which tell one cell from another in messages.
    swept: &'a [&'a str],
    used: &'a RefCell<BTreeSet<&'static str>>,
}

impl Resolved<'_> {
    fn get(&self, path: &'static str) -> Option<&Value> {
        let value = self.values.get(path).copied();
        if value.is_some() {
            self.used.borrow_mut().insert(path);
        }
        value
    }

    fn required(&self, path: &'static str) -> Result<&Value, ConfigError> {
        self.get(path).ok_or(ConfigError::Missing { key: path.into() })
    }

    fn float(&self, path: &'static str) -> Result<f64, ConfigError> {
        Ok(keys::as_f64(self.required(path)?))
    }

    fn float_or(&self, path: &'static str, default: f64) -> f64 {
        self.get(path).map_or(default, keys::as_f64)
    }

    fn text(&self, path: &'static str) -> Result<&str, ConfigError> {
        Ok(self.required(path)?.as_str().expect("checked as text"))
    }

    fn count_or(&self, path: &'static str, default: Option<u64>) -> Result<u64, ConfigError> {
        match (self.get(path), default) {
            (Some(v), _) => keys::as_u64(path, v),
            (None, Some(d)) => Ok(d),
            (None, None) => Err(ConfigError::Missing { key: path.into() }),
        }
    }

    fn cell(&self) -> Result<CellSpec, ConfigError> {
        let environment = match self.text("environment.kind")? {
            "crawler" => {
                EnvironmentSpec::Crawler { reward_noise_sd: self.float_or("environment.reward_noise_sd", 1.0) }
            }
            "mountain-car" => EnvironmentSpec::MountainCar { bins: self.bins() },
            _ => EnvironmentSpec::TwoGoalMountainCar { bins: self.bins(), settings: self.two_goal_settings()? },
        };
        let alpha = self.float("agent.alpha")?;
        let agent = QLambdaParams {
            alpha,
            gamma: self.float("agent.gamma")?,
            lambda: self.float("agent.lambda")?,
            trace_threshold: self.float_or("agent.trace_threshold", QLambdaParams::DEFAULT_TRACE_THRESHOLD),
            zero_other_traces: self.get("agent.zero_other_traces").and_then(Value::as_bool).unwrap_or(false),
        };
        let kind = keys::policy_kind(self.text("exploration.policy")?);
        let policy = PolicySpec {
            kind,
            boltzmann_temperature: self
                .float_or("exploration.boltzmann_temperature", PolicySpec::new(kind).boltzmann_temperature),
        };
        let control = match self.text("exploration.control")? {
            "fixed" => ControlSpec::Fixed { value: self.float("exploration.value")? },
            "rec-local" => ControlSpec::RecLocal(self.rec(kind, alpha)),
            _ => ControlSpec::RecGlobal(self.rec(kind, alpha)),
        };
        let horizon = match environment.default_max_episode_steps() {
            None => Horizon::Steps { steps: self.count_or("run.steps", None)? },
            limit => Horizon::Episodes {
                episodes: self.count_or("run.episodes", None)?,
                max_steps: self.count_or("run.max_episode_steps", limit)?,
            },
        };
        let default_bin = match horizon {
            Horizon::Steps { .. } => 100,
            Horizon::Episodes { .. } => 1,
        };
        let curve_bin = self.count_or("run.curve_bin", Some(default_bin))?;
        if matches!((control, horizon), (ControlSpec::RecGlobal(_), Horizon::Steps { .. })) {
            return Err(ConfigError::invalid(
                "exploration.control",
                "\"rec-global\"",
                &format!(
                    "\"fixed\" or \"rec-local\" for {}: rec-global learns from episode returns, \
                     and a continuing task has one endless episode",
                    environment.kind()
                ),
            ));
        }
        CellSpec { environment, agent, policy, control, horizon, curve_bin }.validated().map_err(|e| self.locate(e))
    }

    fn bins(&self) -> [usize; 2] {
        self.get("environment.bins").map_or(MOUNTAIN_CAR_BINS, |v| {
            let bins = v.as_array().expect("checked as a list of 2");
            [0, 1].map(|i| bins[i].as_integer().expect("checked as integers") as usize)
        })
    }

    /// The two-goal settings: the defaults, with every key the cell sets.
    fn two_goal_settings(&self) -> Result<TwoGoalSettings, ConfigError> {
        let mut table = toml::Table::new();
        for &path in keys::TWO_GOAL_KEYS {
            if let Some(value) = self.get(path) {
                let value = match value {
                    // Integers are numbers here, as everywhere in the file.
                    Value::Integer(i) => Value::Float(*i as f64),
                    Value::Array(items) => Value::Array(items.iter().map(|v| Value::Float(keys::as_f64(v))).collect()),
                    other => other.clone(),
                };
                table.insert(keys::column_name(path).into(), value);
            }
        }
        Value::Table(table).try_into().map_err(|e: toml::de::Error| ConfigError::Parse(e.to_string()))
    }

    fn rec(&self, kind: PolicyKind, alpha: f64) -> RecParams {
        let defaults = RecParams::defaults(kind.scale(), self.float_or("rec.step_size", alpha));
        let mut rec = defaults;
        rec.bounds.theta_min = self.float_or("rec.theta_min", defaults.bounds.theta_min);
        rec.bounds.theta_max = self.float_or("rec.theta_max", defaults.bounds.theta_max);
        rec.bounds.sigma_min = self.float_or("rec.sigma_min", defaults.bounds.sigma_min);
        rec.bounds.sigma_max = self.float_or("rec.sigma_max", defaults.bounds.sigma_max);
        rec.mu_init = self.float_or("rec.mu_init", defaults.mu_init);
        rec.sigma_init = self.float_or("rec.sigma_init", defaults.sigma_init);
        rec
    }

    /// Turns a library range error into one that names the configuration key.
    fn locate(&self, e: ParameterError) -> ConfigError {
        let key = keys::path_of(e.name);
        let cell: Vec<String> = self
            .swept
            .iter()
            .map(|k| format!("{} = {}", keys::column_name(k), keys::value_text(self.values[k])))
            .collect();
        let allowed =
            if cell.is_empty() { e.allowed } else { format!("{} (in the cell {})", e.allowed, cell.join(", ")) };
        // As the user wrote it where the file sets it (`bins = [a, b]`), else the default's value.
        let value = self.values.get(key.as_str()).map_or_else(|| keys::number_text(e.value), |v| keys::value_text(v));
        ConfigError::Invalid { key, value, allowed }
    }

    /// The printable value of column `path` for this cell.
    fn label(&self, path: &str, spec: &CellSpec) -> String {
        match path {
            "environment.kind" => spec.environment.kind().into(),
            "exploration.policy" => spec.policy.kind.name().into(),
            "exploration.control" => spec.control.name().into(),
            "agent.alpha" => spec.agent.alpha.to_string(),
            "agent.lambda" => spec.agent.lambda.to_string(),
            "agent.gamma" => spec.agent.gamma.to_string(),
            _ => keys::label(self.values[path]),
        }
    }
}
