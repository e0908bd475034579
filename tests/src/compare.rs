//! Comparing GPU output with the CPU twin: ULP distance, absolute error,
//! and a tolerance that says why it is what it is.

use serde::Serialize;

/// How far a GPU value may be from the twin's. A value passes when it is
/// bit-identical, within `ulp` units in the last place, or within `abs`.
/// Subnormals compare as zero: Vulkan and GL let devices flush them.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Tolerance {
    pub ulp: u32,
    pub abs: f32,
    pub reason: &'static str,
}

impl Tolerance {
    pub const EXACT: Tolerance = Tolerance {
        ulp: 0,
        abs: 0.0,
        reason: "integer-only arithmetic: every device computes the same bits",
    };
}

/// For a packed encoding, a value within `exact` of the twin's can still
/// round to the neighbouring code: one step of the format's mantissa (f16:
/// 2^-11, 6-bit: 2^-7, 5-bit: 2^-6, RGB9E5: one shared-exponent step),
/// relative to the peak. F32 keeps `exact`.
pub fn code_step(encoding: ddgi::encoding::Encoding, peak: f32, exact: Tolerance) -> Tolerance {
    use ddgi::encoding::Encoding;
    let step = match encoding {
        Encoding::F32 => return exact,
        Encoding::F16 => 4.9e-4,
        Encoding::R11G11B10F => 1.6e-2,
        Encoding::Rgb9e5 => 2.0e-3,
    };
    Tolerance {
        ulp: u32::MAX,
        abs: peak * step,
        reason: "one code step of the encoding, relative to the peak",
    }
}

/// The result of comparing one output array with its expectation.
#[derive(Clone, Debug, Serialize)]
pub struct Check {
    pub what: String,
    pub tolerance: Tolerance,
    pub count: usize,
    pub failures: usize,
    pub max_abs: f64,
    pub max_ulp: u64,
    /// The worst failing element, described.
    pub worst: Option<String>,
}

impl Check {
    pub fn new(what: &str, tolerance: Tolerance, count: usize) -> Self {
        Self {
            what: what.into(),
            tolerance,
            count,
            failures: 0,
            max_abs: 0.0,
            max_ulp: 0,
            worst: None,
        }
    }

    /// Count one failure; the first one described is kept.
    pub fn fail(&mut self, description: String) {
        self.failures += 1;
        self.worst.get_or_insert(description);
    }

    pub fn passed(&self) -> bool {
        self.failures == 0 && self.count > 0
    }
}

fn flush(x: f32) -> f32 {
    ddgi::reference::float::flush_subnormal(x)
}

/// A rule with no numeric tolerance, checked over `count` elements: each
/// item of `failures` describes one element that broke it (none: passed).
pub fn rule(
    what: &str,
    reason: &'static str,
    count: usize,
    failures: impl IntoIterator<Item = String>,
) -> Check {
    let exact = Tolerance {
        ulp: 0,
        abs: 0.0,
        reason,
    };
    let mut check = Check::new(what, exact, count);
    failures.into_iter().for_each(|f| check.fail(f));
    check
}

/// Distance in representable f32 values (0 for +0 vs -0).
pub fn ulp_distance(a: f32, b: f32) -> u64 {
    fn ordered(x: f32) -> i64 {
        let bits = x.to_bits() as i32;
        i64::from(if bits < 0 { i32::MIN - bits } else { bits })
    }
    (ordered(a) - ordered(b)).unsigned_abs()
}

/// Compare `got` with `expected` element by element; `label(i)` names an
/// element for the report (e.g. its input).
pub fn compare_f32(
    what: &str,
    got: &[f32],
    expected: &[f32],
    tolerance: Tolerance,
    label: impl Fn(usize) -> String,
) -> Check {
    let mut check = Check::new(what, tolerance, expected.len());
    if got.len() != expected.len() {
        check.fail(format!("{} values, expected {}", got.len(), expected.len()));
        return check;
    }
    let mut worst_ulp = 0;
    for (i, (&g, &e)) in got.iter().zip(expected).enumerate() {
        let (g, e) = (flush(g), flush(e));
        let (ulp, abs) = if g.is_nan() || e.is_nan() {
            if g.is_nan() && e.is_nan() {
                (0, 0.0)
            } else {
                (u64::MAX, f64::INFINITY)
            }
        } else {
            (ulp_distance(g, e), (f64::from(g) - f64::from(e)).abs())
        };
        check.max_abs = check.max_abs.max(abs);
        check.max_ulp = check.max_ulp.max(ulp);
        let ok = ulp <= u64::from(tolerance.ulp) || abs <= f64::from(tolerance.abs);
        if !ok {
            check.failures += 1;
            if ulp >= worst_ulp {
                worst_ulp = ulp;
                check.worst = Some(format!(
                    "[{i}] {}: got {g:e}, expected {e:e} ({ulp} ulp)",
                    label(i)
                ));
            }
        }
    }
    check
}

/// Words that must match exactly, or within `max_step` in a 16-bit lane
/// (for f16 halves, where adjacent codes are adjacent values).
pub fn compare_words(
    what: &str,
    got: &[u32],
    expected: &[u32],
    max_half_step: u32,
    tolerance: Tolerance,
    label: impl Fn(usize) -> String,
) -> Check {
    let mut check = Check::new(what, tolerance, expected.len());
    if got.len() != expected.len() {
        check.fail(format!("{} words, expected {}", got.len(), expected.len()));
        return check;
    }
    for (i, (&g, &e)) in got.iter().zip(expected).enumerate() {
        let step = [0, 16]
            .iter()
            .map(|s| ((g >> s) & 0xffff).abs_diff((e >> s) & 0xffff))
            .max()
            .unwrap_or(0);
        let step = if max_half_step == 0 && g != e {
            u32::MAX
        } else {
            step
        };
        check.max_ulp = check.max_ulp.max(u64::from(step));
        if step > max_half_step {
            check.failures += 1;
            check.worst = Some(format!(
                "[{i}] {}: got {g:#010x}, expected {e:#010x}",
                label(i)
            ));
        }
    }
    check
}

/// Every value finite: the kernels promise never to write Inf or NaN.
pub fn check_finite(what: &str, got: &[f32]) -> Check {
    let tolerance = Tolerance {
        ulp: 0,
        abs: 0.0,
        reason: "documented contract: no Inf or NaN out, whatever the input",
    };
    let mut check = Check::new(what, tolerance, got.len());
    for (i, x) in got.iter().enumerate().filter(|(_, x)| !x.is_finite()) {
        check.fail(format!("[{i}] = {x}"));
    }
    check
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rule_fails_on_any_failure_and_on_nothing_checked() {
        assert!(rule("r", "why", 3, None).passed());
        assert!(!rule("r", "why", 3, Some("element 1".to_string())).passed());
        assert!(!rule("r", "why", 0, None).passed());
    }

    #[test]
    fn ulp_distance_crosses_zero_and_counts_steps() {
        assert_eq!(ulp_distance(1.0, 1.0), 0);
        assert_eq!(ulp_distance(1.0, f32::from_bits(1.0f32.to_bits() + 3)), 3);
        assert_eq!(ulp_distance(0.0, -0.0), 0);
        assert_eq!(ulp_distance(f32::from_bits(1), -f32::from_bits(1)), 2);
    }

    #[test]
    fn a_wrong_value_fails_and_is_reported() {
        let tol = Tolerance {
            ulp: 2,
            abs: 0.0,
            reason: "test",
        };
        let c = compare_f32("x", &[1.0, 2.0], &[1.0, 2.001], tol, |i| i.to_string());
        assert_eq!(c.failures, 1);
        assert!(c.worst.unwrap().starts_with("[1]"));
        let w = compare_words("w", &[0x3c01], &[0x3c00], 0, Tolerance::EXACT, |i| {
            i.to_string()
        });
        assert!(!w.passed());
        let w = compare_words("w", &[0x3c01], &[0x3c00], 1, Tolerance::EXACT, |i| {
            i.to_string()
        });
        assert!(w.passed());
        assert!(!check_finite("f", &[1.0, f32::INFINITY]).passed());
    }
}
