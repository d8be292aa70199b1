//! Numerical helpers more than one part of the model uses.

use nalgebra::DMatrix;

/// e^M by scaling and squaring a Taylor series: M is scaled by 2^−s until its norm is at
/// most ½, where 18 terms leave a truncation error under 1e-22 of the norm, then squared s
/// times. (Small and exact enough for the step response's M = A h; it keeps a general
/// matrix exponential out of the page's wasm.)
pub fn expm(m: &DMatrix<f64>) -> DMatrix<f64> {
    let n = m.nrows();
    let norm = m
        .row_iter()
        .map(|r| r.iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let squarings = if norm > 0.5 {
        (norm / 0.5).log2().ceil().min(60.0) as i32
    } else {
        0
    };
    let a = m * 0.5_f64.powi(squarings);
    let mut term = DMatrix::<f64>::identity(n, n);
    let mut sum = term.clone();
    for k in 1..=18 {
        term = &term * &a / f64::from(k);
        sum += &term;
    }
    for _ in 0..squarings {
        sum = &sum * &sum;
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_matrix_exponential_matches_closed_forms() {
        // A rotation generator: e^[[0, −t], [t, 0]] = [[cos t, −sin t], [sin t, cos t]].
        let t = 3.0;
        let m = DMatrix::from_row_slice(2, 2, &[0.0, -t, t, 0.0]);
        let e = expm(&m);
        let want = [t.cos(), -t.sin(), t.sin(), t.cos()];
        for (got, want) in e.transpose().iter().zip(want) {
            assert!((got - want).abs() < 1e-13, "{got} vs {want}");
        }
        // A stiff diagonal (the differentiator's −1000/s over 1 ms) and a nilpotent part.
        let d = DMatrix::from_row_slice(2, 2, &[-1.0, 5.0, 0.0, -1.0]);
        let e = expm(&d);
        let x = (-1.0_f64).exp();
        assert!((e[(0, 0)] - x).abs() < 1e-15 && (e[(0, 1)] - 5.0 * x).abs() < 1e-14);
        assert_eq!(expm(&DMatrix::zeros(3, 3)), DMatrix::identity(3, 3));
    }
}
