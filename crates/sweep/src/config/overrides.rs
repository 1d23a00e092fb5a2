//! `--set section.key=value`: a setting given on the command line, applied
//! on top of the experiment file.

use toml::Value;

use super::error::ConfigError;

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

    /// Writes the value into `table` at the dotted key, making the sections
    /// on the way.
    pub(super) fn apply(&self, table: &mut toml::Table) -> Result<(), ConfigError> {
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
