//! The equations panel: the active law in its corrected form (docs/equations.md) as
//! MathML, with the live numbers substituted.

use power_assist::assist::AssistLaw;
use power_assist::closed_loop::Sample;
use power_assist::detector::Identified;
use power_assist_i18n::{tr, trf};

use crate::mathml::{dot, factor, hat, math, mi, mo, num, sub};

/// One term of an equation with the live numbers: the factors the controller multiplied, in
/// the order the symbolic row shows them.
#[derive(Debug, Clone, PartialEq)]
pub struct Term(pub Vec<f64>);

impl Term {
    /// The term's value.
    #[cfg(test)]
    pub fn value(&self) -> f64 {
        self.0.iter().product()
    }

    fn mathml(&self) -> String {
        self.0
            .iter()
            .map(|&x| factor(x))
            .collect::<Vec<_>>()
            .join(&mo("·"))
    }
}

/// The terms of the active law, substituted with what the controller used at this sample (the
/// filtered signals, its Coulomb direction, the detector's T̂_o): they add up to
/// `s.command_nm`. `None` for the unpowered motor.
pub fn law_terms(law: &AssistLaw, h: &Identified, s: &Sample) -> Option<Vec<Term>> {
    let (a, v, dir) = (s.accel_filtered_rad_s2, s.omega_filtered_rad_s, s.direction);
    let fc = dir * h.coulomb_dynamic_nm;
    Some(match *law {
        AssistLaw::Off => return None,
        AssistLaw::GainCurrent { gain } => vec![
            Term(vec![gain - 1.0, s.detected_manual_torque_nm]),
            Term(vec![h.gravity_torque_nm]),
        ],
        AssistLaw::GainVoltage { gain } => {
            let k = 1.0 - 1.0 / gain;
            vec![
                Term(vec![k, h.inertia_kg_m2, a]),
                Term(vec![k, h.viscous_nm_s_per_rad, v]),
                Term(vec![k, fc]),
                Term(vec![h.gravity_torque_nm]),
            ]
        }
        AssistLaw::Variable(c) => {
            let mut t = vec![
                Term(vec![c.alpha, h.inertia_kg_m2, a]),
                Term(vec![c.beta, h.viscous_nm_s_per_rad, v]),
                Term(vec![c.gamma, fc]),
                Term(vec![c.delta, h.gravity_torque_nm]),
            ];
            if c.home_stiffness_nm_per_rad > 0.0 {
                t.push(Term(vec![
                    -c.home_stiffness_nm_per_rad,
                    s.theta_rad - c.home_theta_rad,
                ]));
            }
            t
        }
    })
}

/// The detector's terms, eq. (5), with what it used: they add up to `s.detected_manual_torque_nm`
/// while moving. `None` at rest, where the static friction is unknown.
pub fn detector_terms(h: &Identified, s: &Sample) -> Option<Vec<Term>> {
    (!s.at_rest).then(|| {
        vec![
            Term(vec![h.inertia_kg_m2, s.accel_filtered_rad_s2]),
            Term(vec![h.viscous_nm_s_per_rad, s.omega_filtered_rad_s]),
            Term(vec![s.direction * h.coulomb_dynamic_nm]),
            Term(vec![h.gravity_torque_nm]),
            Term(vec![-s.measured_motor_torque_nm]),
        ]
    })
}

fn sum_row(terms: &[Term]) -> String {
    terms
        .iter()
        .map(Term::mathml)
        .collect::<Vec<_>>()
        .join(&mo("+"))
}

/// The law's symbolic row (the corrected equation and its number).
fn law_symbols(law: &AssistLaw) -> String {
    let tm = sub("T", "m");
    let j = hat(&mi("J"));
    let fb = hat(&sub("F", "b"));
    let fc = hat(&sub("F", "c"));
    let g = format!("{}<mo>(</mo><mi>θ</mi><mo>)</mo>", hat(&mi("g")));
    let (eq, plus) = (mo("="), mo("+"));
    let (a, v) = (dot(2), dot(1));
    match law {
        AssistLaw::Off => format!("{tm}{eq}<mn>0</mn>"),
        AssistLaw::GainCurrent { .. } => format!(
            "{tm}{eq}<mo>(</mo><mi>G</mi><mo>−</mo><mn>1</mn><mo>)</mo>{}{plus}{g}<mspace width=\"1em\"/><mtext>{}</mtext>",
            hat(&sub("T", "o")),
            trf!("equations.eq", [("n", &7)])
        ),
        AssistLaw::GainVoltage { .. } => format!(
            "{tm}{eq}<mo>(</mo><mn>1</mn><mo>−</mo><mfrac><mn>1</mn><mi>G</mi></mfrac><mo>)</mo><mo>(</mo>{j}{a}{plus}{fb}{v}{plus}{fc}<mo>)</mo>{plus}{g}<mspace width=\"1em\"/><mtext>{}</mtext>",
            trf!("equations.eq", [("n", &13)])
        ),
        AssistLaw::Variable(c) => {
            let home = if c.home_stiffness_nm_per_rad > 0.0 {
                format!("{}<mi>k</mi><mo>(</mo><mi>θ</mi><mo>−</mo>{}<mo>)</mo>", mo("−"), sub("θ", "home"))
            } else {
                String::new()
            };
            format!(
                "{tm}{eq}<mi>α</mi>{j}{a}{plus}<mi>β</mi>{fb}{v}{plus}<mi>γ</mi>{fc}{plus}<mi>δ</mi>{g}{home}<mspace width=\"1em\"/><mtext>{}</mtext>",
                trf!("equations.eq", [("n", &16)])
            )
        }
    }
}

/// The law with symbols, then with the numbers the controller used and its command, then what
/// the motor delivered (the D/A step and the current limit lie between).
pub fn law_mathml(law: &AssistLaw, h: &Identified, s: &Sample) -> String {
    let mut rows = vec![law_symbols(law)];
    match law_terms(law, h, s) {
        None => rows.push(format!("<mtext>{}</mtext>", tr("equations.unpowered"))),
        Some(terms) => {
            rows.push(format!(
                "{}{}{}{}<mi>N·m</mi>",
                mo("="),
                sum_row(&terms),
                mo("="),
                num(s.command_nm)
            ));
            rows.push(format!(
                "<mtext>{}</mtext>{}{}{}<mi>N·m</mi>",
                tr("equations.delivered"),
                sub("K", "t"),
                "<mi>I</mi><mo>=</mo>",
                num(s.motor_torque_nm)
            ));
        }
    }
    if matches!(law, AssistLaw::Variable(_)) {
        rows.push(format!(
            "{}{}<mo>(</mo><mn>1</mn><mo>−</mo><mi>α</mi><mo>)</mo><mi>J</mi>{}{}<mo>(</mo><mn>1</mn><mo>−</mo><mi>β</mi><mo>)</mo>{}{}{}<mo>(</mo><mn>1</mn><mo>−</mo><mi>γ</mi><mo>)</mo>{}{}<mo>(</mo><mn>1</mn><mo>−</mo><mi>δ</mi><mo>)</mo><mi>g</mi><mo>(</mo><mi>θ</mi><mo>)</mo><mspace width=\"1em\"/><mtext>{}</mtext>",
            sub("T", "o"), mo("="), dot(2), mo("+"), sub("F", "b"), dot(1), mo("+"), sub("F", "c"), mo("+"), tr("equations.felt")
        ));
    }
    math(&rows)
}

/// The detector, eq. (5), with the numbers it used.
pub fn detector_mathml(h: &Identified, s: &Sample) -> String {
    let to_hat = hat(&sub("T", "o"));
    let Some(terms) = detector_terms(h, s) else {
        return math(&[
            format!(
                "{to_hat}<mo>=</mo>{}<mi>N·m</mi>",
                num(s.detected_manual_torque_nm)
            ),
            format!("<mtext>{}</mtext>", tr("equations.at-rest")),
        ]);
    };
    math(&[
        format!(
            "{to_hat}<mo>=</mo>{}{}<mo>+</mo>{}{}<mo>+</mo>{}<mo>+</mo>{}<mo>(</mo><mi>θ</mi><mo>)</mo><mo>−</mo>{}<mo>(</mo><mi>I</mi><mo>)</mo><mspace width=\"1em\"/><mtext>{}</mtext>",
            hat(&mi("J")), dot(2), hat(&sub("F", "b")), dot(1), hat(&sub("F", "c")), hat(&mi("g")), hat(&sub("T", "m")), trf!("equations.eq", [("n", &5)])
        ),
        format!("<mo>=</mo>{}<mo>=</mo>{}<mi>N·m</mi>", sum_row(&terms), num(s.detected_manual_torque_nm)),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The defect this guards against: the panel recomputed the Coulomb direction (+1 inside
    /// the rest band) and substituted K_t I for the filtered T̂_m, so its numbers did not add
    /// up to what the controller computed. Now every displayed term is one the controller used.
    #[test]
    fn displayed_numbers_add_up_to_what_the_controller_computed() {
        use power_assist::assist::Compensation;
        use power_assist::closed_loop::{ClosedLoop, Hand, LoopParams};
        let law = AssistLaw::Variable(Compensation::new(0.3, 0.5, 1.0, 1.0));
        let mut lp = ClosedLoop::new(LoopParams {
            law,
            initial_theta_rad: 50.0,
            ..LoopParams::default()
        })
        .unwrap();
        let h = *lp.hats();
        // Pull the weight up, then let go: it slows through the rest band moving up (−1).
        lp.step(Hand::Torque { torque_nm: -0.05 }, 0.5);
        let mut checked = (0, 0);
        for _ in 0..4000 {
            lp.step(Hand::Free, 2.6e-4);
            let s = *lp.sample();
            let law_sum: f64 = law_terms(&law, &h, &s)
                .unwrap()
                .iter()
                .map(Term::value)
                .sum();
            assert!(
                (law_sum - s.command_nm).abs() < 1e-12,
                "{law_sum} vs {}",
                s.command_nm
            );
            if let Some(t) = detector_terms(&h, &s) {
                let d: f64 = t.iter().map(Term::value).sum();
                assert!((d - s.detected_manual_torque_nm).abs() < 1e-12);
                checked.1 += 1;
            }
            // Where the old panel went wrong: inside the rest band it showed +1.
            if s.at_rest && s.direction < 0.0 {
                checked.0 += 1;
            }
        }
        assert!(checked.0 > 0 && checked.1 > 0, "{checked:?}");
    }
}
