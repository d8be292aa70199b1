//! MathML, written small: the pieces the equations panel builds its rows from.

pub(crate) fn mi(s: &str) -> String {
    format!("<mi>{s}</mi>")
}
pub(crate) fn mo(s: &str) -> String {
    format!("<mo>{s}</mo>")
}
pub(crate) fn sub(base: &str, s: &str) -> String {
    format!("<msub><mi>{base}</mi><mi>{s}</mi></msub>")
}
/// A hatted symbol: the combining circumflex on the base letter renders in every browser.
pub(crate) fn hat(inner: &str) -> String {
    // Put U+0302 after the first letter of the first <mi>.
    inner.replacen("</mi>", "\u{302}</mi>", 1)
}
pub(crate) fn dot(n: usize) -> String {
    if n == 2 {
        "<mi>θ\u{308}</mi>".into()
    } else {
        "<mi>θ\u{307}</mi>".into()
    }
}

/// A number as MathML: 3 significant digits, powers of ten as superscripts.
pub fn num(x: f64) -> String {
    if !x.is_finite() {
        return "<mi>—</mi>".into();
    }
    // Below a nano-unit the quantity is rounding noise: show zero.
    if x.abs() < 1e-9 || (0.01..1000.0).contains(&x.abs()) {
        if x.abs() < 1e-9 {
            return "<mn>0</mn>".into();
        }
        return format!("<mn>{}</mn>", trim(&format!("{x:.3}")));
    }
    let e = x.abs().log10().floor() as i32;
    let m = x / 10f64.powi(e);
    format!(
        "<mrow><mn>{}</mn><mo>×</mo><msup><mn>10</mn><mn>{e}</mn></msup></mrow>",
        trim(&format!("{m:.2}"))
    )
}

/// A factor: a negative number in parentheses, as it follows a "·" or a "−".
pub(crate) fn factor(x: f64) -> String {
    if x < 0.0 && x.abs() >= 1e-9 {
        format!("<mo>(</mo>{}<mo>)</mo>", num(x))
    } else {
        num(x)
    }
}

fn trim(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

pub(crate) fn math(rows: &[String]) -> String {
    let body: String = rows
        .iter()
        .map(|r| format!("<mtr><mtd columnalign=\"left\"><mrow>{r}</mrow></mtd></mtr>"))
        .collect();
    format!("<math display=\"block\"><mtable>{body}</mtable></math>")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_compact() {
        assert_eq!(num(0.5), "<mn>0.5</mn>");
        assert_eq!(num(1e-12), "<mn>0</mn>");
        assert_eq!(factor(-0.5), "<mo>(</mo><mn>-0.5</mn><mo>)</mo>");
        assert!(factor(1.61e-4).contains("<mn>-4</mn>"));
    }
}
