//! Axis ranges and tick labels, shared by line figures and heat maps.

/// A tick label on an axis spanning `range`: `v` rounded to 10 significant
/// digits, shortest form, so `1000` rather than `1000.0` and `0.3` rather
/// than `0.30000000000000004`; values within a billionth of the span from
/// zero are `0`.
pub(super) fn tidy(v: f64, range: &std::ops::Range<f64>) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.abs() <= 1e-9 * (range.end - range.start).abs() || v == 0.0 {
        return "0".into();
    }
    if v.is_infinite() {
        return v.to_string();
    }
    let scale = 10f64.powi(9 - v.abs().log10().floor() as i32);
    format!("{}", (v * scale).round() / scale)
}

/// The range of the finite values, widened by `pad` of its width on each
/// side (by a unit or a tenth of the value for a single value).
pub(super) fn padded(values: impl Iterator<Item = f64>, pad: f64) -> std::ops::Range<f64> {
    let (low, high) =
        values.filter(|v| v.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
    if low > high {
        return 0.0..1.0;
    }
    if low == high {
        let half = if low == 0.0 { 0.5 } else { low.abs() * 0.1 };
        return low - half..high + half;
    }
    let width = high - low;
    low - pad * width..high + pad * width
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tidy_tick_labels() {
        let range = -1.0..5000.0;
        assert_eq!(tidy(1000.0, &range), "1000");
        assert_eq!(tidy(0.1 + 0.2, &range), "0.3");
        assert_eq!(tidy(-0.0, &range), "0");
        assert_eq!(tidy(-2.5, &range), "-2.5");
        assert_eq!(tidy(-2.7e-17, &(-0.5..0.5)), "0");
    }
}
