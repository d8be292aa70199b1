//! The equations panel: the active law in its corrected form (shared/paper/ERRATA.md) as
//! MathML, with the live numbers substituted.

use power_assist::assist::AssistLaw;
use power_assist::closed_loop::Sample;
use power_assist::detector::Identified;

fn mi(s: &str) -> String {
    format!("<mi>{s}</mi>")
}
fn mo(s: &str) -> String {
    format!("<mo>{s}</mo>")
}
fn sub(base: &str, s: &str) -> String {
    format!("<msub><mi>{base}</mi><mi>{s}</mi></msub>")
}
/// A hatted symbol: the combining circumflex on the base letter renders in every browser.
fn hat(inner: &str) -> String {
    // Put U+0302 after the first letter of the first <mi>.
    inner.replacen("</mi>", "\u{302}</mi>", 1)
}
fn dot(n: usize) -> String {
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
fn factor(x: f64) -> String {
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

fn math(rows: &[String]) -> String {
    let body: String = rows
        .iter()
        .map(|r| format!("<mtr><mtd columnalign=\"left\"><mrow>{r}</mrow></mtd></mtr>"))
        .collect();
    format!("<math display=\"block\"><mtable>{body}</mtable></math>")
}

/// The law with symbols, then with the live numbers and the result.
pub fn law_mathml(law: &AssistLaw, h: &Identified, s: &Sample, dir: f64) -> String {
    let tm = sub("T", "m");
    let j = hat(&mi("J"));
    let fb = hat(&sub("F", "b"));
    let fc = hat(&sub("F", "c"));
    let g = format!("{}<mo>(</mo><mi>θ</mi><mo>)</mo>", hat(&mi("g")));
    let to_hat = hat(&sub("T", "o"));
    let (a, v) = (s.accel_filtered_rad_s2, s.omega_filtered_rad_s);
    let times = mo("·");
    let result = format!("{}{}<mi>N·m</mi>", mo("="), num(s.motor_torque_nm));
    match *law {
        AssistLaw::Off => math(&[
            format!("{tm}{}<mn>0</mn>", mo("=")),
            "<mtext>motor unpowered: the weight falls to the floor</mtext>".into(),
        ]),
        AssistLaw::GainCurrent { gain } => math(&[
            format!("{tm}{}<mo>(</mo><mi>G</mi><mo>−</mo><mn>1</mn><mo>)</mo>{to_hat}{}{g}<mspace width=\"1em\"/><mtext>eq. (7)</mtext>", mo("="), mo("+")),
            format!(
                "{}<mo>(</mo>{}<mo>−</mo><mn>1</mn><mo>)</mo>{times}{}{}{}{result}",
                mo("="),
                factor(gain),
                factor(s.detected_manual_torque_nm),
                mo("+"),
                factor(h.gravity_torque_nm)
            ),
        ]),
        AssistLaw::GainVoltage { gain } => math(&[
            format!(
                "{tm}{}<mo>(</mo><mn>1</mn><mo>−</mo><mfrac><mn>1</mn><mi>G</mi></mfrac><mo>)</mo><mo>(</mo>{j}{}{}{fb}{}{}{fc}<mo>)</mo>{}{g}<mspace width=\"1em\"/><mtext>eq. (13)</mtext>",
                mo("="), dot(2), mo("+"), dot(1), mo("+"), mo("+")
            ),
            format!(
                "{}{}<mo>(</mo>{}{times}{}{}{}{times}{}{}{}<mo>)</mo>{}{}{result}",
                mo("="),
                factor(1.0 - 1.0 / gain),
                factor(h.inertia_kg_m2),
                factor(a),
                mo("+"),
                factor(h.viscous_nm_s_per_rad),
                factor(v),
                mo("+"),
                factor(dir * h.coulomb_dynamic_nm),
                mo("+"),
                factor(h.gravity_torque_nm)
            ),
        ]),
        AssistLaw::Variable(c) => {
            let mut rows = vec![format!(
                "{tm}{}<mi>α</mi>{j}{}{}<mi>β</mi>{fb}{}{}<mi>γ</mi>{fc}{}<mi>δ</mi>{g}<mspace width=\"1em\"/><mtext>eq. (16)</mtext>",
                mo("="), dot(2), mo("+"), dot(1), mo("+"), mo("+")
            )];
            rows.push(format!(
                "{}{}{times}{}{times}{}{}{}{times}{}{times}{}{}{}{times}{}{}{}{times}{}",
                mo("="),
                factor(c.alpha),
                factor(h.inertia_kg_m2),
                factor(a),
                mo("+"),
                factor(c.beta),
                factor(h.viscous_nm_s_per_rad),
                factor(v),
                mo("+"),
                factor(c.gamma),
                factor(dir * h.coulomb_dynamic_nm),
                mo("+"),
                factor(c.delta),
                factor(h.gravity_torque_nm)
            ));
            if c.home_stiffness_nm_per_rad > 0.0 {
                rows.push(format!(
                    "{}{}<mo>(</mo><mi>θ</mi><mo>−</mo>{}<mo>)</mo><mspace width=\"1em\"/><mtext>weak home potential (Sec. 3.2)</mtext>",
                    mo("−"),
                    factor(c.home_stiffness_nm_per_rad),
                    sub("θ", "home")
                ));
            }
            rows.push(result);
            rows.push(format!(
                "{}{}<mo>(</mo><mn>1</mn><mo>−</mo><mi>α</mi><mo>)</mo><mi>J</mi>{}{}<mo>(</mo><mn>1</mn><mo>−</mo><mi>β</mi><mo>)</mo>{}{}{}<mo>(</mo><mn>1</mn><mo>−</mo><mi>γ</mi><mo>)</mo>{}{}<mo>(</mo><mn>1</mn><mo>−</mo><mi>δ</mi><mo>)</mo><mi>g</mi><mo>(</mo><mi>θ</mi><mo>)</mo><mspace width=\"1em\"/><mtext>felt by the hand, eq. (21)</mtext>",
                sub("T", "o"),
                mo("="),
                dot(2),
                mo("+"),
                sub("F", "b"),
                dot(1),
                mo("+"),
                sub("F", "c"),
                mo("+")
            ));
            math(&rows)
        }
    }
}

/// The detector, eq. (5), with the live numbers.
pub fn detector_mathml(h: &Identified, s: &Sample, dir: f64, at_rest: bool) -> String {
    let to_hat = hat(&sub("T", "o"));
    if at_rest {
        return math(&[
            format!("{to_hat}<mo>=</mo>{}<mi>N·m</mi>", num(s.detected_manual_torque_nm)),
            "<mtext>at rest F_c is static and unknown within ±F̂_s (the exception after eq. 4): the smallest consistent T̂_o is shown</mtext>".into(),
        ]);
    }
    math(&[
        format!(
            "{to_hat}<mo>=</mo>{}{}<mo>+</mo>{}{}<mo>+</mo>{}<mo>+</mo>{}<mo>(</mo><mi>θ</mi><mo>)</mo><mo>−</mo>{}<mo>(</mo><mi>I</mi><mo>)</mo><mspace width=\"1em\"/><mtext>eq. (5)</mtext>",
            hat(&mi("J")), dot(2), hat(&sub("F", "b")), dot(1), hat(&sub("F", "c")), hat(&mi("g")), hat(&sub("T", "m"))
        ),
        format!(
            "<mo>=</mo>{}<mo>·</mo>{}<mo>+</mo>{}<mo>·</mo>{}<mo>+</mo>{}<mo>+</mo>{}<mo>−</mo>{}<mo>=</mo>{}<mi>N·m</mi>",
            factor(h.inertia_kg_m2),
            factor(s.accel_filtered_rad_s2),
            factor(h.viscous_nm_s_per_rad),
            factor(s.omega_filtered_rad_s),
            factor(dir * h.coulomb_dynamic_nm),
            factor(h.gravity_torque_nm),
            factor(s.motor_torque_nm),
            num(s.detected_manual_torque_nm)
        ),
    ])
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
