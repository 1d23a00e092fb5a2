//! Values as an experiment file writes them: checked against their setting's
//! declared type, and shown in messages and output columns as written.

use rec_lambda::experiment::ENVIRONMENT_KIND;
use rec_lambda::settings::{Setting, SettingType, SettingValue};
use toml::Value;

use super::error::ConfigError;

/// Checks one value against its declared type and converts it.
pub(super) fn check(setting: &Setting, value: &Value) -> Result<SettingValue, ConfigError> {
    let key = setting.path;
    let ty = setting.ty;
    let wrong = || ConfigError::wrong_type(key, &ty.describe(), value);
    let number = |x: &Value| match x {
        Value::Float(f) if f.is_finite() => Ok(*f),
        Value::Float(f) => Err(ConfigError::invalid(key, &number_text(*f), "a finite number")),
        Value::Integer(i) => Ok(*i as f64),
        _ => Err(wrong()),
    };
    Ok(match (ty, value) {
        (SettingType::Text, Value::String(s)) => SettingValue::Text(s.clone()),
        // The task's name is checked against the registry, which may hold more.
        (SettingType::Choice(choices), Value::String(s)) => {
            if *setting != ENVIRONMENT_KIND && !choices.contains(&s.as_str()) {
                return Err(ConfigError::invalid(key, &format!("{s:?}"), &ty.describe()));
            }
            SettingValue::Text(s.clone())
        }
        (SettingType::Number, _) => SettingValue::Number(number(value)?),
        (SettingType::Bool, Value::Boolean(b)) => SettingValue::Bool(*b),
        (SettingType::Count | SettingType::Seed, Value::Integer(i)) => {
            let least = if ty == SettingType::Count { 1 } else { 0 };
            if *i < least {
                return Err(ConfigError::invalid(key, &i.to_string(), &ty.describe()));
            }
            SettingValue::Integer(*i as u64)
        }
        (SettingType::Counts(n), Value::Array(items)) => {
            let counts: Option<Vec<u64>> =
                items.iter().map(|v| v.as_integer().filter(|&i| i >= 1).map(|i| i as u64)).collect();
            match counts {
                Some(c) if c.len() == n => SettingValue::Integers(c),
                _ => return Err(ConfigError::invalid(key, &value_text(value), &ty.describe())),
            }
        }
        (SettingType::Numbers, Value::Array(items)) => {
            let finite: Option<Vec<f64>> = items.iter().map(|v| number(v).ok()).collect();
            match finite {
                Some(x) if !x.is_empty() => SettingValue::Numbers(x),
                _ => return Err(ConfigError::invalid(key, &value_text(value), &ty.describe())),
            }
        }
        (SettingType::Texts, Value::Array(items)) => {
            let texts: Option<Vec<String>> = items.iter().map(|v| v.as_str().map(str::to_string)).collect();
            match texts {
                Some(t) if !t.is_empty() => SettingValue::Texts(t),
                _ => return Err(ConfigError::invalid(key, &value_text(value), &ty.describe())),
            }
        }
        _ => return Err(wrong()),
    })
}

/// A value as a count (checked before, but a count can be required to be ≥ 0 only).
pub(super) fn as_u64(path: &str, value: &Value) -> Result<u64, ConfigError> {
    value
        .as_integer()
        .and_then(|i| u64::try_from(i).ok())
        .ok_or_else(|| ConfigError::wrong_type(path, "a non-negative integer", value))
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
