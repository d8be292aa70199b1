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
            } => write!(f, "{name} must be in [{min}, {max}], got {got}"),
            Self::NotPositive { name, got } => write!(f, "{name} must be > 0, got {got}"),
            Self::Inconsistent { rule } => write!(f, "{rule}"),
            Self::Link { link, error } => write!(f, "link {link}: {error}"),
        }
    }
}

impl std::error::Error for ParamError {}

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
}
