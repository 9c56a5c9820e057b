//! Axis tick labels as plain numbers: as many decimals as the tick spacing needs, no
//! exponent unless the values are very small or very large.

/// Formats `v` for an axis spanning `lo..hi`: `800`, `1.5`, `0.002`, `12000`; `2.5e-6` only
/// when the largest value is below 1e-3 or above 1e6 in magnitude.
pub fn format_tick(v: f64, lo: f64, hi: f64) -> String {
    let span = (hi - lo).abs();
    let mag = lo.abs().max(hi.abs());
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    if mag > 0.0 && !(1e-3..1e6).contains(&mag) {
        return compact_exponent(v);
    }
    let step = if span > 0.0 { span / 8.0 } else { mag.max(1.0) };
    let decimals = (-step.log10().floor()).clamp(0.0, 6.0) as usize;
    let s = format!("{v:.decimals$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".into()
    } else {
        s
    }
}

/// `v` with two significant decimals in the mantissa, trailing zeros dropped: `1.5e-6`.
fn compact_exponent(v: f64) -> String {
    let s = format!("{v:.2e}");
    match s.split_once('e') {
        Some((m, e)) => {
            let m = if m.contains('.') {
                m.trim_end_matches('0').trim_end_matches('.')
            } else {
                m
            };
            format!("{m}e{e}")
        }
        None => s,
    }
}

#[cfg(test)]
mod tests {
    use super::format_tick;

    #[test]
    fn plain_labels() {
        assert_eq!(format_tick(800.0, 0.0, 1800.0), "800");
        assert_eq!(format_tick(10000.0, 500.0, 10000.0), "10000");
        assert_eq!(format_tick(1.155, 1.148, 1.2), "1.155");
        assert_eq!(format_tick(0.2, 0.0, 1.0), "0.2");
        assert_eq!(format_tick(0.05, 0.0, 0.5), "0.05");
        assert_eq!(format_tick(-0.0001, -1.0, 1.0), "0");
        assert_eq!(format_tick(2.5e-6, 0.0, 1e-5), "2.5e-6");
        assert_eq!(format_tick(3.0e6, 0.0, 4e6), "3e6");
    }
}
