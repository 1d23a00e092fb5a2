//! Declared settings: what each concept (an environment, a policy, a
//! control, a learnable parameter, a run's length) can be configured with.
//!
//! Every setting is declared once, as a [`Setting`]: its dotted path, type,
//! whether it may be swept, its default in words (marked *paper* or *ours*)
//! and what it means. The declarations live beside the concept's builder in
//! [`experiment`](crate::experiment); the experiment-file reader, `rec-lambda
//! keys` and the docs all read them. A builder reads values through a
//! [`Lookup`], so the reader knows which settings a cell used.

use crate::ParameterError;

/// The type of a setting's single value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SettingType {
    /// Any string.
    Text,
    /// One of these strings.
    Choice(&'static [&'static str]),
    /// A finite number (integers are accepted).
    Number,
    /// An integer ≥ 1.
    Count,
    /// An integer ≥ 0.
    Seed,
    /// `true` or `false`.
    Bool,
    /// A list of this many integers ≥ 1.
    Counts(usize),
    /// A non-empty list of finite numbers.
    Numbers,
    /// A non-empty list of strings.
    Texts,
}

impl SettingType {
    /// Whether the setting's own value is a list (so only a list of lists sweeps).
    pub fn is_list(self) -> bool {
        matches!(self, SettingType::Counts(_) | SettingType::Numbers | SettingType::Texts)
    }

    /// The type in words, as the configuration reference prints it.
    pub fn describe(self) -> String {
        match self {
            SettingType::Text => "a string".into(),
            SettingType::Choice(choices) => format!("one of {}", choices.join(", ")),
            SettingType::Number => "a number".into(),
            SettingType::Count => "an integer ≥ 1".into(),
            SettingType::Seed => "an integer ≥ 0".into(),
            SettingType::Bool => "true or false".into(),
            SettingType::Counts(n) => format!("a list of {n} integers ≥ 1"),
            SettingType::Numbers => "a non-empty list of numbers".into(),
            SettingType::Texts => "a non-empty list of strings".into(),
        }
    }
}

/// One declared setting.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Setting {
    /// Dotted path in an experiment file, e.g. `agent.lambda`.
    pub path: &'static str,
    /// Type of one value.
    pub ty: SettingType,
    /// Whether it may be a list or range (a sweep axis).
    pub sweepable: bool,
    /// The default in words, with where it comes from (`1.0 (paper)`), or
    /// `required`.
    pub default: &'static str,
    /// What it means.
    pub doc: &'static str,
    /// Who reads it, for the message when a file sets it but no cell reads
    /// it: "it is read only with control = \"fixed\"".
    pub read_by: &'static str,
}

impl Setting {
    /// The last path component: the setting's output-column name, and the
    /// name of the parameter it sets in the part built from it (so the name
    /// a [`ParameterError`] about it carries).
    pub fn name(&self) -> &'static str {
        self.path.rsplit('.').next().unwrap_or(self.path)
    }
}

/// A setting's value, typed by its [`SettingType`].
#[derive(Debug, Clone, PartialEq)]
pub enum SettingValue {
    /// [`SettingType::Text`] or [`SettingType::Choice`].
    Text(String),
    /// [`SettingType::Number`].
    Number(f64),
    /// [`SettingType::Count`] or [`SettingType::Seed`].
    Integer(u64),
    /// [`SettingType::Bool`].
    Bool(bool),
    /// [`SettingType::Counts`].
    Integers(Vec<u64>),
    /// [`SettingType::Numbers`].
    Numbers(Vec<f64>),
    /// [`SettingType::Texts`].
    Texts(Vec<String>),
}

/// Why a builder could not build a concept from its settings.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SettingError {
    /// A required setting is absent.
    #[error("missing setting `{}`: {} ({})", .0.path, .0.default, .0.doc.trim_end_matches('.'))]
    Missing(&'static Setting),
    /// A value outside its range.
    #[error("`{}` = {} is out of range: allowed is {}", .setting.path, .error.value, .error.allowed)]
    Invalid {
        /// The setting the value was read from (or, for a value at its
        /// default, the setting that would set it).
        setting: &'static Setting,
        /// What the part built from it refused: the value and what is
        /// allowed, in the part's own words.
        error: ParameterError,
    },
    /// A combination of settings that cannot work together.
    #[error("`{}` = {value} is not allowed: use {allowed}", .setting.path)]
    Conflict {
        /// The setting whose value is refused.
        setting: &'static Setting,
        /// Its value, as written.
        value: String,
        /// What is allowed instead.
        allowed: String,
    },
}

impl SettingError {
    /// `error` about the value of `setting`.
    ///
    /// ```
    /// use rec_lambda::ParameterError;
    /// use rec_lambda::experiment::AGENT_LAMBDA;
    /// use rec_lambda::settings::SettingError;
    /// let error = ParameterError { name: "lambda", value: 1.5, allowed: "0 ≤ lambda ≤ 1".into() };
    /// let err = SettingError::invalid(&AGENT_LAMBDA, error);
    /// assert_eq!(err.to_string(), "`agent.lambda` = 1.5 is out of range: allowed is 0 ≤ lambda ≤ 1");
    /// ```
    pub fn invalid(setting: &'static Setting, error: ParameterError) -> Self {
        SettingError::Invalid { setting, error }
    }

    /// `error` of a part built from `settings` (a [`ParameterError`] names
    /// the part's parameter, `lambda`), about the one of them whose
    /// [`name`](Setting::name) is that parameter's: the builder that read the
    /// settings says which they are, nothing is looked up elsewhere.
    ///
    /// A parameter none of `settings` is named as is a builder's mistake
    /// (tests build every part's errors); the first setting stands in for it.
    pub(crate) fn invalid_in(settings: impl IntoIterator<Item = &'static Setting>, error: ParameterError) -> Self {
        let mut settings = settings.into_iter().peekable();
        let first = *settings.peek().expect("a part is built from at least one setting");
        let setting = settings.find(|s| s.name() == error.name);
        debug_assert!(setting.is_some(), "no setting of the part is named {:?}", error.name);
        SettingError::invalid(setting.unwrap_or(first), error)
    }

    /// The setting concerned.
    pub fn setting(&self) -> &'static Setting {
        match self {
            SettingError::Missing(setting)
            | SettingError::Invalid { setting, .. }
            | SettingError::Conflict { setting, .. } => setting,
        }
    }
}

/// Where a builder reads the values of one cell.
///
/// The experiment-file reader implements it over a cell's resolved values
/// and records each setting asked for; a program can implement it over
/// anything (a map, fixed values).
pub trait Lookup {
    /// The value of `setting` in this cell, if set. Values have the declared
    /// type (the reader checked them).
    fn get(&self, setting: &'static Setting) -> Option<SettingValue>;

    /// A number, or `default` when unset.
    fn number_or(&self, setting: &'static Setting, default: f64) -> f64 {
        self.number(setting).unwrap_or(default)
    }

    /// A number, if set.
    fn number(&self, setting: &'static Setting) -> Option<f64> {
        match self.get(setting)? {
            SettingValue::Number(x) => Some(x),
            SettingValue::Integer(i) => Some(i as f64),
            other => unreachable!("{} is declared a number, read {other:?}", setting.path),
        }
    }

    /// A required number.
    ///
    /// # Errors
    /// [`SettingError::Missing`] when unset.
    fn required_number(&self, setting: &'static Setting) -> Result<f64, SettingError> {
        self.number(setting).ok_or(SettingError::Missing(setting))
    }

    /// An integer, if set.
    fn integer(&self, setting: &'static Setting) -> Option<u64> {
        match self.get(setting)? {
            SettingValue::Integer(i) => Some(i),
            other => unreachable!("{} is declared an integer, read {other:?}", setting.path),
        }
    }

    /// A boolean, or `default` when unset.
    fn bool_or(&self, setting: &'static Setting, default: bool) -> bool {
        match self.get(setting) {
            None => default,
            Some(SettingValue::Bool(b)) => b,
            Some(other) => unreachable!("{} is declared a boolean, read {other:?}", setting.path),
        }
    }

    /// A list of numbers, if set.
    fn numbers(&self, setting: &'static Setting) -> Option<Vec<f64>> {
        match self.get(setting)? {
            SettingValue::Numbers(x) => Some(x),
            other => unreachable!("{} is declared a list of numbers, read {other:?}", setting.path),
        }
    }

    /// A list of integers, if set.
    fn integers(&self, setting: &'static Setting) -> Option<Vec<u64>> {
        match self.get(setting)? {
            SettingValue::Integers(x) => Some(x),
            other => unreachable!("{} is declared a list of integers, read {other:?}", setting.path),
        }
    }

    /// A list of strings, if set.
    fn texts(&self, setting: &'static Setting) -> Option<Vec<String>> {
        match self.get(setting)? {
            SettingValue::Texts(x) => Some(x),
            other => unreachable!("{} is declared a list of strings, read {other:?}", setting.path),
        }
    }

    /// A text, if set.
    fn text(&self, setting: &'static Setting) -> Option<String> {
        match self.get(setting)? {
            SettingValue::Text(t) => Some(t),
            other => unreachable!("{} is declared a text, read {other:?}", setting.path),
        }
    }
}

/// The choice `setting` names in `lookup`, read with `from_name`, or
/// `None` when unset.
///
/// # Errors
/// [`SettingError::Conflict`] for a name `from_name` does not know.
pub fn choice<K>(
    lookup: &dyn Lookup,
    setting: &'static Setting,
    from_name: fn(&str) -> Option<K>,
) -> Result<Option<K>, SettingError> {
    let Some(name) = lookup.text(setting) else { return Ok(None) };
    from_name(&name).map(Some).ok_or_else(|| SettingError::Conflict {
        setting,
        value: format!("{name:?}"),
        allowed: setting.ty.describe(),
    })
}

/// A [`Lookup`] over a list of `(path, value)` pairs: settings not listed
/// are unset. For programs that build cells without an experiment file.
///
/// ```
/// use rec_lambda::settings::{Lookup, SettingValue, Values};
/// use rec_lambda::experiment::AGENT_LAMBDA;
/// let values = Values::new([("agent.lambda", SettingValue::Number(0.9))]);
/// assert_eq!(values.number(&AGENT_LAMBDA), Some(0.9));
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Values(Vec<(String, SettingValue)>);

impl Values {
    /// The given values, by dotted path.
    pub fn new<S: Into<String>>(values: impl IntoIterator<Item = (S, SettingValue)>) -> Self {
        Self(values.into_iter().map(|(path, value)| (path.into(), value)).collect())
    }

    /// The values, by dotted path, in the order given.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &SettingValue)> {
        self.0.iter().map(|(path, value)| (path.as_str(), value))
    }
}

impl Lookup for Values {
    fn get(&self, setting: &'static Setting) -> Option<SettingValue> {
        self.0.iter().find(|(path, _)| path == setting.path).map(|(_, value)| value.clone())
    }
}
