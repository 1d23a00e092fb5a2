//! The experiment: the file's settings read as sweep axes, checked, and
//! expanded into cells, each built from the core's declarations.

use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};

use toml::Value;

use rec_lambda::experiment::{
    AGENT_ALPHA, AGENT_GAMMA, AGENT_LAMBDA, CHUNK_RUNS, CellSpec, ENVIRONMENT_KIND, EXPLORATION_CONTROL,
    EXPLORATION_POLICY, MetricNames, Registry, metric_names,
};
use rec_lambda::settings::{Lookup, Setting, SettingError, SettingValue};

use super::error::ConfigError;
use super::keys::{MAX_RUNS, NAME, RUNS, SEED};
use super::overrides::Override;
use super::sweep::Axis;
use super::{keys, sweep, values};

/// One cell: its settings and their printable values for the output columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// The resolved settings.
    pub spec: CellSpec,
    /// One value per entry of [`Experiment`]'s `columns`.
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

/// What `name` may be: it names the output directory `results/<name>/`.
const SAFE_NAME: &str = "a name of 1 to 100 letters, digits, `-`, `_` and `.` that does not start with `.`: it \
                         names the directory results/<name>/ (use --out to write elsewhere)";

/// One path component of safe characters: no separator, no `..`, not hidden.
fn is_safe_name(name: &str) -> bool {
    (1..=100).contains(&name.len())
        && !name.starts_with('.')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
}

/// Output columns every experiment has, in order.
const BASE_COLUMNS: [&Setting; 6] =
    [&ENVIRONMENT_KIND, &EXPLORATION_POLICY, &EXPLORATION_CONTROL, &AGENT_ALPHA, &AGENT_LAMBDA, &AGENT_GAMMA];

/// The settings as written, one sweep axis per setting present, in schema order.
type Axes = Vec<(&'static Setting, Axis)>;

impl Experiment {
    /// Reads an experiment from TOML text with `overrides` applied on top,
    /// for the built-in tasks.
    ///
    /// # Errors
    /// Invalid TOML, an unknown key, a wrong type, a value out of range, a
    /// missing required setting, a setting no cell reads: a [`ConfigError`]
    /// that names the key and says what is allowed.
    pub fn from_toml(text: &str, overrides: &[Override]) -> Result<Self, ConfigError> {
        Self::from_toml_with(text, overrides, &Registry::new())
    }

    /// Reads an experiment whose `environment.kind` may also name a task of
    /// `registry`.
    ///
    /// # Errors
    /// As [`from_toml`](Self::from_toml).
    pub fn from_toml_with(text: &str, overrides: &[Override], registry: &Registry) -> Result<Self, ConfigError> {
        let schema = keys::keys(registry);
        let settings = Self::parse(text, overrides)?;
        let axes = Self::axes(&schema, &settings)?;
        let single = |setting: &Setting| axes.iter().find(|(s, _)| s.path == setting.path).map(|(_, a)| &a.values[0]);
        let name = single(&NAME).ok_or(ConfigError::Missing { key: NAME.path.into() })?;
        let name = name.as_str().expect("checked as text").to_string();
        if !is_safe_name(&name) {
            return Err(ConfigError::invalid(NAME.path, &format!("{name:?}"), SAFE_NAME));
        }
        let runs = single(&RUNS).ok_or(ConfigError::Missing { key: RUNS.path.into() })?;
        let runs = values::as_u64(RUNS.path, runs)?;
        if runs > MAX_RUNS {
            return Err(ConfigError::invalid(
                RUNS.path,
                &runs.to_string(),
                &format!(
                    "at most {MAX_RUNS} runs per cell (every chunk of {CHUNK_RUNS} runs keeps its statistics in \
                     memory while the cell runs)"
                ),
            ));
        }
        let seed = single(&SEED).map_or(Ok(keys::DEFAULT_SEED), |v| values::as_u64(SEED.path, v))?;
        let columns = Self::columns(&axes);
        let used = RefCell::new(BTreeSet::new());
        let cells = Self::cells(&axes, &columns, registry, &used)?;
        for setting in [&NAME, &RUNS, &SEED] {
            used.borrow_mut().insert(setting.path);
        }
        if let Some((unused, _)) = axes.iter().find(|(s, _)| !used.borrow().contains(s.path)) {
            return Err(ConfigError::Unused { key: unused.path.to_string(), why: keys::unused_reason(unused) });
        }
        let metrics = Self::common_metrics(&cells)?;
        let columns = columns.iter().map(|c| keys::column_name(c.path)).collect();
        Ok(Self { name, seed, runs, columns, cells, metrics, settings })
    }

    /// Step 1: the TOML text with the overrides applied.
    fn parse(text: &str, overrides: &[Override]) -> Result<toml::Table, ConfigError> {
        let mut settings: toml::Table = text.parse().map_err(|e: toml::de::Error| ConfigError::Parse(e.to_string()))?;
        for o in overrides {
            o.apply(&mut settings)?;
        }
        Ok(settings)
    }

    /// Step 2: every setting present as a sweep axis, each value checked
    /// against the setting's declared type.
    fn axes(schema: &[&'static Setting], settings: &toml::Table) -> Result<Axes, ConfigError> {
        let mut present = BTreeMap::new();
        flatten(schema, "", settings, &mut present)?;
        let mut axes = Vec::new();
        for &setting in schema {
            if let Some(value) = present.get(setting.path) {
                let axis = sweep::axis(setting.path, value, setting.ty.is_list())?;
                if axis.swept && !setting.sweepable {
                    return Err(ConfigError::NotSweepable { key: setting.path.into() });
                }
                for v in &axis.values {
                    values::check(setting, v)?;
                }
                axes.push((setting, axis));
            }
        }
        Ok(axes)
    }

    /// Step 3: the columns that tell cells apart: the base columns, every
    /// swept setting, and every environment setting given.
    /// The extra columns are in the order of their paths (as since the
    /// first release: existing result files keep their column order).
    fn columns(axes: &Axes) -> Vec<&'static Setting> {
        let mut extra: Vec<&'static Setting> = axes
            .iter()
            .filter(|(setting, axis)| {
                !BASE_COLUMNS.contains(setting)
                    && (axis.swept || (setting.path.starts_with("environment.") && **setting != ENVIRONMENT_KIND))
            })
            .map(|(setting, _)| *setting)
            .collect();
        extra.sort_by_key(|setting| setting.path);
        BASE_COLUMNS.into_iter().chain(extra).collect()
    }

    /// Step 4: one cell per combination of the axes' values (the last axis
    /// varying fastest), each built from the declarations.
    fn cells<'a>(
        axes: &'a Axes,
        columns: &[&'static Setting],
        registry: &Registry,
        used: &'a RefCell<BTreeSet<&'static str>>,
    ) -> Result<Vec<Cell>, ConfigError> {
        let lengths: Vec<usize> = axes.iter().map(|(_, a)| a.values.len()).collect();
        let swept: Vec<&'static Setting> = axes.iter().filter(|(_, a)| a.swept).map(|(s, _)| *s).collect();
        if sweep::cell_count(&lengths).is_none() {
            let sizes: Vec<String> =
                axes.iter().filter(|(_, a)| a.swept).map(|(_, a)| a.values.len().to_string()).collect();
            let names: Vec<&str> = swept.iter().map(|s| s.path).collect();
            return Err(ConfigError::invalid(
                &names.join(" × "),
                &format!("{} values", sizes.join(" × ")),
                &format!("at most {} cells in one experiment (sweep fewer values)", sweep::MAX_CELLS),
            ));
        }
        let mut cells = Vec::new();
        for combination in sweep::product(&lengths) {
            let values: Vec<(&'static Setting, &Value)> =
                axes.iter().zip(&combination).map(|((setting, axis), &i)| (*setting, &axis.values[i])).collect();
            let resolved = Resolved { values: &values, swept: &swept, used };
            let spec = resolved.cell(registry)?;
            let labels = columns
                .iter()
                .map(|c| values::label(resolved.value(c.path).expect("base columns are required")))
                .collect();
            cells.push(Cell { spec, labels });
        }
        Ok(cells)
    }

    /// Step 5: what the cells measure: the same for all, except that cells
    /// which learn λ or α add the slots' columns (the others leave them empty).
    fn common_metrics(cells: &[Cell]) -> Result<MetricNames, ConfigError> {
        let names: Vec<MetricNames> = cells.iter().map(|c| metric_names(&c.spec)).collect();
        MetricNames::common(&names).ok_or_else(|| {
            // The first cell that does not fit with the first one; if each
            // fits with it, they fit together, so one exists.
            let other = cells.iter().zip(&names).find(|(_, n)| MetricNames::common([&names[0], *n]).is_none());
            let other = other.map_or(&cells[0], |(c, _)| c);
            ConfigError::invalid(
                ENVIRONMENT_KIND.path,
                other.spec.environment.kind(),
                &format!(
                    "tasks that measure the same as {} (one experiment cannot mix continuing and episodic tasks)",
                    cells[0].spec.environment.kind()
                ),
            )
        })
    }

    /// Total agent steps of the experiment (an upper bound for episodic tasks),
    /// `u64::MAX` if more.
    pub fn total_steps(&self) -> u64 {
        self.cells.iter().fold(0, |total, c| total.saturating_add(c.spec.steps_per_run().saturating_mul(self.runs)))
    }

    /// Cell `cell`'s settings as `column = value, …`, for messages.
    ///
    /// # Panics
    /// If there is no such cell.
    pub fn describe_cell(&self, cell: usize) -> String {
        let labels = &self.cells[cell].labels;
        self.columns.iter().zip(labels).map(|(c, v)| format!("{c} = {v}")).collect::<Vec<_>>().join(", ")
    }
}

/// Collects every leaf setting as `dotted.path ↦ value`; a table is a section
/// unless its path is a setting (then it is a range).
fn flatten<'a>(
    schema: &[&'static Setting],
    prefix: &str,
    table: &'a toml::Table,
    out: &mut BTreeMap<String, &'a Value>,
) -> Result<(), ConfigError> {
    for (name, value) in table {
        let path = if prefix.is_empty() { name.clone() } else { format!("{prefix}.{name}") };
        if keys::find(schema, &path).is_some() {
            out.insert(path, value);
        } else if let (Value::Table(inner), true) = (value, keys::is_section(schema, &path)) {
            flatten(schema, &path, inner, out)?;
        } else {
            return Err(ConfigError::UnknownKey { allowed: keys::allowed_in(schema, prefix), key: path });
        }
    }
    Ok(())
}

/// One combination of sweep values, read into a [`CellSpec`] by the
/// concepts' builders. Records which settings they read, so settings that
/// no cell reads can be reported.
struct Resolved<'a> {
    values: &'a [(&'static Setting, &'a Value)],
    /// The swept settings, which tell one cell from another in messages.
    swept: &'a [&'static Setting],
    used: &'a RefCell<BTreeSet<&'static str>>,
}

impl Lookup for Resolved<'_> {
    fn get(&self, setting: &'static Setting) -> Option<SettingValue> {
        let value = self.value(setting.path)?;
        self.used.borrow_mut().insert(setting.path);
        Some(values::check(setting, value).expect("checked when the axes were read"))
    }
}

impl Resolved<'_> {
    fn value(&self, path: &str) -> Option<&Value> {
        self.values.iter().find(|(s, _)| s.path == path).map(|(_, v)| *v)
    }

    fn cell(&self, registry: &Registry) -> Result<CellSpec, ConfigError> {
        let kind = self.text(&ENVIRONMENT_KIND).ok_or(ConfigError::Missing { key: ENVIRONMENT_KIND.path.into() })?;
        let choice = registry.environment(&kind).ok_or_else(|| {
            ConfigError::invalid(
                ENVIRONMENT_KIND.path,
                &format!("{kind:?}"),
                &format!("one of {}", registry.environment_names().join(", ")),
            )
        })?;
        let environment = choice.build(self).map_err(|e| self.locate(e))?;
        CellSpec::build(environment, self).map_err(|e| self.locate(e))
    }

    /// Turns a builder's error into one that names the configuration key
    /// and, in a sweep, the cell.
    fn locate(&self, e: SettingError) -> ConfigError {
        let (key, error) = match e {
            SettingError::Missing(setting) => return ConfigError::Missing { key: setting.path.into() },
            SettingError::Conflict { setting, value, allowed } => {
                return ConfigError::Invalid { key: setting.path.into(), value, allowed };
            }
            SettingError::Invalid { setting, error } => (setting.path, error),
        };
        let cell: Vec<String> = self
            .swept
            .iter()
            .map(|s| {
                format!("{} = {}", keys::column_name(s.path), values::value_text(self.value(s.path).expect("swept")))
            })
            .collect();
        let allowed = if cell.is_empty() {
            error.allowed
        } else {
            format!("{} (in the cell {})", error.allowed, cell.join(", "))
        };
        // As the user wrote it where the file sets it (`bins = [a, b]`), else the default's value.
        let value = self.value(key).map_or_else(|| values::number_text(error.value), values::value_text);
        ConfigError::Invalid { key: key.into(), value, allowed }
    }
}
