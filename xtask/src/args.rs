//! Reading the command line. Every value a flag takes goes through one of
//! these, with its bound, so that no argument can panic or pass unchecked
//! into arithmetic; each refusal names the flag, the value and the rule.
//! Values are quoted with `{:?}`, so control characters in them are shown
//! escaped rather than sent to the terminal.

use std::ffi::OsString;

/// The arguments as UTF-8; else which one (1 = the command, after the
/// program's own name) is not. Its bytes are not shown: they may be
/// anything.
pub fn utf8(args: impl IntoIterator<Item = OsString>) -> Result<Vec<String>, String> {
    args.into_iter()
        .enumerate()
        .map(|(i, a)| {
            a.into_string()
                .map_err(|_| format!("argument {} is not valid UTF-8", i + 1))
        })
        .collect()
}

/// An environment variable, `default` when unset; refused when set but not
/// UTF-8 (reading it as unset would silently ignore it).
pub fn env(name: &str, default: &str) -> Result<String, String> {
    match std::env::var(name) {
        Ok(v) => Ok(v),
        Err(std::env::VarError::NotPresent) => Ok(default.into()),
        Err(std::env::VarError::NotUnicode(_)) => Err(format!("{name} is not valid UTF-8")),
    }
}

/// What a real number must be, besides finite: a test and its wording.
#[derive(Clone, Copy)]
pub struct Real {
    pub ok: fn(f32) -> bool,
    pub rule: &'static str,
}

pub const FINITE: Real = Real {
    ok: |_| true,
    rule: "a finite number",
};

pub const NON_NEGATIVE: Real = Real {
    ok: |x| x >= 0.0,
    rule: "a finite number >= 0",
};

pub const POSITIVE: Real = Real {
    ok: |x| x > 0.0,
    rule: "a finite number > 0",
};

fn whole(value: &str, lo: u64, hi: u64) -> Option<u64> {
    value.parse().ok().filter(|n| (lo..=hi).contains(n))
}

fn real(value: &str, r: Real) -> Option<f32> {
    // f32 parsing reads "NaN", "inf" and 1e39 (as inf): all refused here.
    value
        .trim()
        .parse::<f32>()
        .ok()
        .filter(|x| x.is_finite() && (r.ok)(*x))
}

/// A whole number in lo..=hi (`hi` must fit T).
pub fn count<T: TryFrom<u64>>(flag: &str, value: &str, lo: u64, hi: u64) -> Result<T, String> {
    whole(value, lo, hi)
        .and_then(|n| T::try_from(n).ok())
        .ok_or_else(|| format!("{flag} {value:?}: must be a whole number in {lo}..={hi}"))
}

/// A finite number that `r` accepts.
pub fn number(flag: &str, value: &str, r: Real) -> Result<f32, String> {
    real(value, r).ok_or_else(|| format!("{flag} {value:?}: must be {}", r.rule))
}

/// Three comma-separated items, each read by `item`, else `rule`.
fn three<T: Copy + Default>(
    flag: &str,
    value: &str,
    each: &str,
    item: impl Fn(&str) -> Option<T>,
) -> Result<[T; 3], String> {
    let refuse = || format!("{flag} {value:?}: must be three comma-separated values, each {each}");
    let parts: Vec<&str> = value.split(',').collect();
    if parts.len() != 3 {
        return Err(refuse());
    }
    let mut out = [T::default(); 3];
    for (o, p) in out.iter_mut().zip(parts) {
        *o = item(p.trim()).ok_or_else(refuse)?;
    }
    Ok(out)
}

/// Three whole numbers, each in lo..=hi (`hi` <= u32::MAX).
pub fn counts3(flag: &str, value: &str, lo: u64, hi: u64) -> Result<[u32; 3], String> {
    let each = format!("a whole number in {lo}..={hi}");
    three(flag, value, &each, |p| {
        whole(p, lo, hi).and_then(|n| u32::try_from(n).ok())
    })
}

/// Three finite numbers, each accepted by `r`.
pub fn numbers3(flag: &str, value: &str, r: Real) -> Result<[f32; 3], String> {
    three(flag, value, r.rule, |p| real(p, r))
}

/// A command's flags parsed alone, or the refusal our reader (else clap)
/// gave: for the commands' tests.
#[cfg(test)]
pub fn parse_flags<A: clap::Args + clap::FromArgMatches>(
    command: &'static str,
    args: &[&str],
) -> Result<A, String> {
    use std::error::Error as _;
    let message = |e: clap::Error| e.source().map_or_else(|| e.to_string(), |s| s.to_string());
    let matches = A::augment_args(clap::Command::new(command))
        .try_get_matches_from(std::iter::once(command).chain(args.iter().copied()))
        .map_err(message)?;
    A::from_arg_matches(&matches).map_err(message)
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(unix)]
    use std::os::unix::ffi::OsStringExt;

    #[test]
    fn counts_refuse_zero_overflow_signs_and_words_naming_flag_value_and_range() {
        let refused = |v: &str| count::<u32>("--cascades", v, 1, 8).unwrap_err();
        for v in [
            "0",
            "9",
            "100",
            "2147483648",
            "18446744073709551616",
            "-1",
            "1.5",
            "",
            "x",
        ] {
            assert_eq!(
                refused(v),
                format!("--cascades {v:?}: must be a whole number in 1..=8")
            );
        }
        assert_eq!(count::<usize>("--cascades", "8", 1, 8), Ok(8));
        assert_eq!(count::<u32>("--updates", "1", 1, 10), Ok(1));
        // A bound past the target type is refused, not truncated.
        assert!(count::<u8>("--n", "300", 1, 1000).is_err());
    }

    #[test]
    fn reals_refuse_nan_infinity_overflow_and_the_rule() {
        for v in ["NaN", "nan", "inf", "-inf", "infinity", "1e39", "", "one"] {
            assert_eq!(
                number("--scroll-to", v, FINITE).unwrap_err(),
                format!("--scroll-to {v:?}: must be a finite number")
            );
        }
        assert_eq!(
            number("--sky", "-0.5", NON_NEGATIVE).unwrap_err(),
            "--sky \"-0.5\": must be a finite number >= 0"
        );
        assert_eq!(number("--sky", " 2.5 ", NON_NEGATIVE), Ok(2.5));
    }

    #[test]
    fn triples_need_exactly_three_valid_items() {
        let rule =
            "--probes \"%\": must be three comma-separated values, each a whole number in 1..=128";
        for v in ["6,6", "6,6,6,6", "6,0,6", "6,,6", "6,6,129", "a,b,c", ""] {
            assert_eq!(
                counts3("--probes", v, 1, 128).unwrap_err(),
                rule.replace("\"%\"", &format!("{v:?}"))
            );
        }
        assert_eq!(counts3("--probes", "2, 3 ,4", 1, 128), Ok([2, 3, 4]));
        let e = numbers3("--sky", "1,NaN,1", NON_NEGATIVE).unwrap_err();
        assert_eq!(
            e,
            "--sky \"1,NaN,1\": must be three comma-separated values, each a finite number >= 0"
        );
        assert!(numbers3("--sky", "1,-1,1", NON_NEGATIVE).is_err());
        assert_eq!(
            numbers3("--scroll-to", "-1,0,2e3", FINITE),
            Ok([-1.0, 0.0, 2000.0])
        );
    }

    #[test]
    fn control_characters_in_a_value_are_escaped() {
        let e = count::<u32>("--rays", "\u{1b}[2J", 1, 2).unwrap_err();
        assert!(!e.contains('\u{1b}'), "{e}");
        assert!(e.contains("\\u{1b}"), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn a_non_utf8_argument_is_named_by_position_without_its_bytes() {
        let args = vec![
            OsString::from("eval"),
            OsString::from("--scene"),
            OsString::from_vec(vec![b'a', 0xff, b'b']),
        ];
        assert_eq!(utf8(args).unwrap_err(), "argument 3 is not valid UTF-8");
        let ok = vec![OsString::from("scene"), OsString::from("info")];
        assert_eq!(utf8(ok), Ok(vec!["scene".to_string(), "info".to_string()]));
    }
}
