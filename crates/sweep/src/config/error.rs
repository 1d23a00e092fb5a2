//! What can be wrong with an experiment's configuration: every error names
//! the dotted key it is about.

use toml::Value;

use super::keys::{KEYS, missing_hint};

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
    #[error("missing setting `{key}`{}", missing_hint(&KEYS, key))]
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
    /// `key` = `value` is not allowed: use `allowed`.
    pub(crate) fn invalid(key: &str, value: &str, allowed: &str) -> Self {
        Self::Invalid { key: key.into(), value: value.into(), allowed: allowed.into() }
    }

    /// `key` must be `expected`; `found` is described by its TOML type and value.
    pub(crate) fn wrong_type(key: &str, expected: &str, found: &Value) -> Self {
        Self::WrongType { key: key.into(), expected: expected.into(), found: describe(found) }
    }
}

/// A TOML value as a message shows it: its type, then the value.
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
