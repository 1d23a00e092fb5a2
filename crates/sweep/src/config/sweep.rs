//! Sweep axes: a setting given as one value, a list, or an inclusive range.

use toml::Value;

use super::error::ConfigError;
use super::values::number_text;

/// The values one setting takes across an experiment, and whether the user
/// asked for a sweep (a list or a range, even of one element).
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The values, in the order given.
    pub values: Vec<Value>,
    /// Whether it was written as a list or range.
    pub swept: bool,
}

/// Reads one setting's value as an axis.
///
/// `natural_list` says the setting's own type is a list (like `bins = [20, 20]`):
/// then only a list *of lists* is a sweep.
pub(super) fn axis(key: &str, value: &Value, natural_list: bool) -> Result<Axis, ConfigError> {
    let sweep_list = match value {
        Value::Array(items) if !natural_list => Some(items),
        Value::Array(items) if items.first().is_some_and(Value::is_array) => Some(items),
        _ => None,
    };
    if let Some(items) = sweep_list {
        if items.is_empty() {
            return Err(ConfigError::invalid(key, "[]", "a non-empty list"));
        }
        return Ok(Axis { values: items.clone(), swept: true });
    }
    if let Value::Table(table) = value {
        return range(key, table).map(|values| Axis { values, swept: true });
    }
    Ok(Axis { values: vec![value.clone()], swept: false })
}

/// The most values one range may expand to.
const MAX_RANGE_VALUES: u64 = 1_000_000;

/// The most cells one experiment may have (the product of its sweep axes).
pub(super) const MAX_CELLS: usize = 1_000_000;

/// Expands `{ from, to, step }` (inclusive).
///
/// Values are `from + k·step`, computed in the decimal places of `from` and
/// `step` where they have at most 15: `(round(from·10^d) + k·round(step·10^d))
/// / 10^d`, so `{ from = 0.0, to = 1.0, step = 0.05 }` yields 0.15, not
/// 0.15000000000000002, and never drifts the way repeated addition does.
fn range(key: &str, table: &toml::Table) -> Result<Vec<Value>, ConfigError> {
    for field in table.keys() {
        if !["from", "to", "step"].contains(&field.as_str()) {
            return Err(ConfigError::UnknownKey {
                key: format!("{key}.{field}"),
                allowed: "a range has exactly the keys from, to, step".into(),
            });
        }
    }
    let number = |field: &str| -> Result<f64, ConfigError> {
        let full = format!("{key}.{field}");
        match table.get(field) {
            Some(Value::Float(x)) => Ok(*x),
            Some(Value::Integer(i)) => Ok(*i as f64),
            Some(other) => Err(ConfigError::wrong_type(&full, "a number", other)),
            None => Err(ConfigError::invalid(
                key,
                &Value::Table(table.clone()).to_string(),
                &format!(
                    "a range with from, to and step, e.g. {{ from = 0.0, to = 1.0, step = 0.1 }} (`{full}` is missing)"
                ),
            )),
        }
    };
    let (from, to, step) = (number("from")?, number("to")?, number("step")?);
    let written = format!("{{ from = {}, to = {}, step = {} }}", number_text(from), number_text(to), number_text(step));
    if !(from.is_finite() && to.is_finite() && step.is_finite()) {
        return Err(ConfigError::invalid(key, &written, "finite numbers for from, to and step"));
    }
    if step <= 0.0 {
        return Err(ConfigError::invalid(&format!("{key}.step"), &number_text(step), "a step > 0"));
    }
    if to < from {
        return Err(ConfigError::invalid(
            &format!("{key}.to"),
            &number_text(to),
            &format!("to ≥ from = {} (the range is inverted)", number_text(from)),
        ));
    }
    // Tolerate the rounding in (to − from)/step: 1.0/0.05 is 19.999999999999996.
    // Compared as a float first: to − from can overflow to ∞ (never NaN here).
    let steps = (to - from) / step + 1e-9;
    if steps >= MAX_RANGE_VALUES as f64 {
        return Err(ConfigError::invalid(
            key,
            &written,
            &format!("at most {MAX_RANGE_VALUES} values in a range (a larger step or a shorter range)"),
        ));
    }
    let count = steps.floor() as u64 + 1;
    let scale = match (decimal_scale(from), decimal_scale(step)) {
        // Exact only while every scaled value is an integer below 2^53.
        (Some(a), Some(b)) if to.abs().max(from.abs()) * a.max(b) < 9.0e15 => Some(a.max(b)),
        _ => None,
    };
    let values = (0..count)
        .map(|k| match scale {
            Some(scale) => ((from * scale).round() + k as f64 * (step * scale).round()) / scale,
            None => from + k as f64 * step,
        })
        .map(Value::Float)
        .collect();
    Ok(values)
}

/// `10^d` for the fewest decimal places `d ≤ 15` that write `x` exactly
/// (as its shortest round-trip representation does), if there are such.
fn decimal_scale(x: f64) -> Option<f64> {
    let text = format!("{x}");
    let decimals = text.split_once('.').map_or(0, |(_, fraction)| fraction.len());
    (decimals <= 15).then(|| 10f64.powi(decimals as i32))
}

/// The number of cells the axes of `lengths` make, if at most [`MAX_CELLS`].
pub(super) fn cell_count(lengths: &[usize]) -> Option<usize> {
    lengths.iter().try_fold(1usize, |total, &n| total.checked_mul(n).filter(|&t| t <= MAX_CELLS))
}

/// The Cartesian product of `axes`, each combination as indices into the axes,
/// the last axis varying fastest. Call it for at most [`MAX_CELLS`] cells.
pub(super) fn product(lengths: &[usize]) -> Vec<Vec<usize>> {
    let total: usize = lengths.iter().product();
    (0..total)
        .map(|mut i| {
            let mut index = vec![0; lengths.len()];
            for (slot, &len) in index.iter_mut().zip(lengths).rev() {
                *slot = i % len;
                i /= len;
            }
            index
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn floats(values: &[Value]) -> Vec<f64> {
        values.iter().map(|v| v.as_float().unwrap()).collect()
    }

    fn table(text: &str) -> toml::Table {
        text.parse().unwrap()
    }

    #[test]
    fn range_is_inclusive_and_exact_in_decimals() {
        let values = range("agent.lambda", &table("from = 0.0\nto = 1.0\nstep = 0.05")).unwrap();
        let values = floats(&values);
        assert_eq!(values.len(), 21);
        assert_eq!(values[3], 0.15);
        assert_eq!(values[7], 0.35);
        assert_eq!(values[20], 1.0);
    }

    #[test]
    fn range_of_one_and_integer_bounds() {
        assert_eq!(floats(&range("k", &table("from = 2\nto = 2\nstep = 1")).unwrap()), [2.0]);
        assert_eq!(floats(&range("k", &table("from = 0\nto = 1\nstep = 0.3")).unwrap()), [0.0, 0.3, 0.6, 0.9]);
    }

    #[test]
    fn bad_ranges_name_the_key() {
        let err = range("agent.lambda", &table("from = 1.0\nto = 0.0\nstep = 0.1")).unwrap_err();
        assert!(err.to_string().contains("agent.lambda.to"), "{err}");
        let err = range("agent.lambda", &table("from = 0.0\nto = 1.0\nstep = 0.0")).unwrap_err();
        assert!(err.to_string().contains("agent.lambda.step"), "{err}");
        let err = range("agent.lambda", &table("from = 0.0\nto = 1.0")).unwrap_err();
        assert!(err.to_string().contains("agent.lambda.step"), "{err}");
        let err = range("agent.lambda", &table("from = -1e308\nto = 1e308\nstep = 1")).unwrap_err();
        assert!(err.to_string().contains("at most 1000000 values"), "{err}");
        assert!(err.to_string().contains("from = -1e308"), "{err}");
        let err = range("agent.lambda", &table("from = 0.0\nto = 1.0\nstep = 0.5\nstop = 2")).unwrap_err();
        assert!(err.to_string().contains("agent.lambda.stop"), "{err}");
    }

    #[test]
    fn lists_and_natural_lists() {
        let list: Value = toml::from_str::<toml::Table>("v = [0.1, 1.0]").unwrap()["v"].clone();
        assert_eq!(axis("k", &list, false).unwrap().values.len(), 2);
        assert!(!axis("k", &list, true).unwrap().swept);
        let nested: Value = toml::from_str::<toml::Table>("v = [[20, 20], [10, 10]]").unwrap()["v"].clone();
        assert_eq!(axis("k", &nested, true).unwrap().values.len(), 2);
    }

    #[test]
    fn product_varies_last_fastest() {
        assert_eq!(product(&[2, 3]), vec![vec![0, 0], vec![0, 1], vec![0, 2], vec![1, 0], vec![1, 1], vec![1, 2]]);
        assert_eq!(product(&[]), vec![Vec::<usize>::new()]);
    }
}
