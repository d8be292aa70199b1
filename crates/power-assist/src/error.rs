//! The crate's one error type: every variant names the parameter and its valid range.

use std::fmt;

/// A parameter outside its valid range, found once at construction.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamError {
    /// A number that must be finite was NaN or infinite.
    NotFinite {
        /// The parameter's name, with its unit.
        name: &'static str,
    },
    /// A number outside a closed range `[min, max]`.
    OutOfRange {
        /// The parameter's name, with its unit.
        name: &'static str,
        /// Lowest valid value.
        min: f64,
        /// Highest valid value.
        max: f64,
        /// The value given.
        got: f64,
    },
    /// A number that must be strictly positive.
    NotPositive {
        /// The parameter's name, with its unit.
        name: &'static str,
        /// The value given.
        got: f64,
    },
    /// A number that must be one of a few values or ranges (a filter's order, 2 or 4).
    Choice {
        /// The parameter's name, with its unit.
        name: &'static str,
        /// What it may be, in words ("2 or 4").
        valid: &'static str,
        /// The value given.
        got: f64,
    },
    /// Two parameters that contradict each other.
    Inconsistent {
        /// What must hold.
        rule: &'static str,
    },
    /// A field of one link of an arm description.
    Link {
        /// Link index, from 1 (the base link) as on the page.
        link: usize,
        /// The inner error, naming the field and its range.
        error: Box<ParamError>,
    },
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite { name } => write!(f, "{name} must be a finite number"),
            Self::OutOfRange {
                name,
                min,
                max,
                got,
            } => write!(
                f,
                "{name} must be in [{}, {}], got {}",
                number(*min),
                number(*max),
                number(*got)
            ),
            Self::NotPositive { name, got } => {
                write!(f, "{name} must be > 0, got {}", number(*got))
            }
            Self::Choice { name, valid, got } => {
                write!(f, "{name} must be {valid}, got {}", number(*got))
            }
            Self::Inconsistent { rule } => write!(f, "{rule}"),
            Self::Link { link, error } => write!(f, "link {link}: {error}"),
        }
    }
}

impl std::error::Error for ParamError {}

/// Longest piece of a user's value that a message repeats.
pub const ECHO_MAX_CHARS: usize = 40;

/// A number for a message: as typed for ordinary magnitudes, in exponent form beyond them, so
/// that 1e300 never prints as 301 digits.
pub fn number(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || (1e-4..1e6).contains(&a) {
        let s = format!("{x}");
        if s.len() <= 12 {
            return s;
        }
        return format!("{x:.6}")
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string();
    }
    format!("{x:e}")
}

/// A user's text for a message: control characters (newlines among them) escaped, cut to
/// [`ECHO_MAX_CHARS`] characters with an ellipsis, so one bad value is one short line.
pub fn echo(text: &str) -> String {
    let mut out = String::new();
    for (i, c) in text.chars().enumerate() {
        if i == ECHO_MAX_CHARS {
            out.push('…');
            break;
        }
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// Checks that `value` is finite and within `[min, max]`.
pub fn check_range(name: &'static str, value: f64, min: f64, max: f64) -> Result<(), ParamError> {
    if !value.is_finite() {
        return Err(ParamError::NotFinite { name });
    }
    if value < min || value > max {
        return Err(ParamError::OutOfRange {
            name,
            min,
            max,
            got: value,
        });
    }
    Ok(())
}

/// Checks that `value` is finite and strictly positive.
pub fn check_positive(name: &'static str, value: f64) -> Result<(), ParamError> {
    if !value.is_finite() {
        return Err(ParamError::NotFinite { name });
    }
    if value <= 0.0 {
        return Err(ParamError::NotPositive { name, got: value });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_parameter_and_range() {
        let e = check_range("alpha", 1.5, 0.0, 1.2).unwrap_err();
        assert_eq!(e.to_string(), "alpha must be in [0, 1.2], got 1.5");
        let e = check_positive("drum_radius_m", 0.0).unwrap_err();
        assert_eq!(e.to_string(), "drum_radius_m must be > 0, got 0");
        let e = check_range("beta", f64::NAN, 0.0, 1.0).unwrap_err();
        assert_eq!(e.to_string(), "beta must be a finite number");
    }

    #[test]
    fn messages_stay_one_short_line() {
        let e = check_range("alpha", 1e300, 0.0, 1.2).unwrap_err();
        assert_eq!(e.to_string(), "alpha must be in [0, 1.2], got 1e300");
        assert_eq!(number(0.1 + 0.2), "0.3");
        assert_eq!(number(1.2000000000000002), "1.2");
        let long = format!("12{}\n3", "9".repeat(300));
        let e = echo(&long);
        assert!(
            e.chars().count() <= ECHO_MAX_CHARS + 1 && !e.contains('\n'),
            "{e}"
        );
        assert_eq!(echo("a\nb"), "a\\nb");
    }
}
