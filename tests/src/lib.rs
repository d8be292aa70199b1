//! Tolerance helpers for the paper's tests: floats are never compared with `==`.

/// Asserts |actual − expected| ≤ tol · |expected|, naming the quantity on failure.
#[track_caller]
pub fn assert_rel(what: &str, actual: f64, expected: f64, tol: f64) {
    assert!(actual.is_finite(), "{what}: got non-finite {actual}");
    let err = (actual - expected).abs();
    assert!(
        err <= tol * expected.abs(),
        "{what}: got {actual}, expected {expected} within {:.2} % (off by {:.2} %)",
        100.0 * tol,
        100.0 * err / expected.abs().max(f64::MIN_POSITIVE)
    );
}

/// Asserts |actual − expected| ≤ tol, naming the quantity on failure.
#[track_caller]
pub fn assert_abs(what: &str, actual: f64, expected: f64, tol: f64) {
    assert!(actual.is_finite(), "{what}: got non-finite {actual}");
    assert!(
        (actual - expected).abs() <= tol,
        "{what}: got {actual}, expected {expected} ± {tol}"
    );
}

/// Asserts lo ≤ actual ≤ hi.
#[track_caller]
pub fn assert_within(what: &str, actual: f64, lo: f64, hi: f64) {
    assert!(
        actual.is_finite() && actual >= lo && actual <= hi,
        "{what}: got {actual}, expected within [{lo}, {hi}]"
    );
}
