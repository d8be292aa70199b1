//! The texts the page shows for the model's own registries, in the page's language: the
//! presets' names, the report's quantities and notes, the estimators' names and the standard
//! inputs. Their keys are named from the registries' ids (`model.preset.<id>.menu`, ...), and
//! each English message is the model's own text: the test below checks both, exactly, in
//! every catalog (the command-line tool and the native report keep the model's English).

use power_assist::error::{number, ParamError};
use power_assist::experiments::{Metric, Readout};
use power_assist_i18n::{tr, trf};

/// A preset's name in the menu (`gravity only (Sec. 4.2)`).
pub fn preset_menu(id: &str) -> String {
    tr(&format!("model.preset.{id}.menu"))
}

/// A preset's title over its table (`Fig. 7(a): α = β = 0, γ = δ = 1`).
pub fn preset_title(id: &str) -> String {
    tr(&format!("model.preset.{id}.title"))
}

/// What a metric measures (`initial rate`).
pub fn metric_label(m: &Metric) -> String {
    tr(&format!("model.metric.{}", m.key))
}

/// Why a preset's metric differs from the paper's number, or what it is; empty for none.
pub fn metric_note(readout: Readout, m: &Metric) -> String {
    if m.note.is_empty() {
        String::new()
    } else {
        tr(&format!("model.metric-note.{readout:?}.{}", m.key))
    }
}

/// An estimator's name in a table or a legend, by its row id (`eq5`, `momentum-joint1`).
pub fn estimator_name(id: &str) -> String {
    tr(&format!("model.estimator.{id}"))
}

/// A standard input's one line (the Estimators panel's menu), by its id.
pub fn standard_input_title(id: &str) -> String {
    tr(&format!("model.standard-input.{id}"))
}

/// A parameter the model refused, in the page's language: the parameter's name and its
/// valid range (a rule between two parameters stays the model's own words, in terms of the
/// parameters' names).
pub fn param_error(e: &ParamError) -> String {
    match e {
        ParamError::NotFinite { name } => trf!("refusal.param.not-finite", [("name", name)]),
        ParamError::OutOfRange {
            name,
            min,
            max,
            got,
        } => trf!(
            "refusal.param.out-of-range",
            [
                ("name", name),
                ("min", &number(*min)),
                ("max", &number(*max)),
                ("got", &number(*got)),
            ],
        ),
        ParamError::NotPositive { name, got } => trf!(
            "refusal.param.not-positive",
            [("name", name), ("got", &number(*got))]
        ),
        ParamError::Choice { name, valid, got } => trf!(
            "refusal.param.choice",
            [("name", name), ("valid", valid), ("got", &number(*got))],
        ),
        ParamError::Inconsistent { rule } => (*rule).to_string(),
        ParamError::Link { link, error } => trf!(
            "refusal.param.link",
            [("link", link), ("error", &param_error(error))]
        ),
    }
}

#[cfg(test)]
mod tests {
    use power_assist::estimators::{EstimatorKind, ARENA_SCENARIOS};
    use power_assist::experiments::{self as ex, PRESETS};

    fn model_keys(lang: &str) -> Vec<(String, String)> {
        crate::catalog_family(lang, "model.")
    }

    /// Every `model.` key with the model's English for it.
    fn wanted() -> Vec<(String, String)> {
        let mut w: Vec<(String, String)> = Vec::new();
        for p in &PRESETS {
            w.push((format!("model.preset.{}.menu", p.id), p.menu.into()));
            w.push((format!("model.preset.{}.title", p.id), p.title.into()));
            let sc = ex::preset(p.id).unwrap();
            for m in ex::metrics(&sc, &[]) {
                w.push((format!("model.metric.{}", m.key), m.label.into()));
                if !m.note.is_empty() {
                    let k = format!("model.metric-note.{:?}.{}", sc.readout, m.key);
                    w.push((k, m.note.into()));
                }
            }
        }
        for k in EstimatorKind::ALL {
            w.push((format!("model.estimator.{}", k.id()), k.name().into()));
        }
        for (id, name) in [("eq6", "eq. (6)"), ("momentum", "momentum observer")] {
            for j in 1..=2 {
                w.push((
                    format!("model.estimator.{id}-joint{j}"),
                    format!("{name}, joint {j}"),
                ));
            }
        }
        for s in ARENA_SCENARIOS {
            w.push((format!("model.standard-input.{}", s.id()), s.title().into()));
        }
        w.sort();
        w.dedup();
        w
    }

    #[test]
    fn the_model_s_texts_are_in_every_catalog_and_english_is_the_model_s_own() {
        // The page's catalogs test (tests/browser/unit/catalogs.test.mjs) leaves the
        // `model.` keys to this one: they are named from the model's registries' ids.
        let wanted = wanted();
        let keys: Vec<&String> = wanted.iter().map(|(k, _)| k).collect();
        for lang in ["en", "ja"] {
            let mut have = model_keys(lang);
            have.sort();
            let have_keys: Vec<&String> = have.iter().map(|(k, _)| k).collect();
            assert_eq!(have_keys, keys, "web/i18n/{lang}.json's model texts");
            if lang == "en" {
                assert_eq!(have, wanted, "English is the model's own text");
            }
        }
    }

    #[test]
    fn a_refused_parameter_reads_as_the_model_says_it_natively() {
        use power_assist::error::ParamError;
        for e in [
            ParamError::NotFinite { name: "alpha" },
            ParamError::OutOfRange {
                name: "alpha",
                min: 0.0,
                max: 1.2,
                got: 2.0,
            },
            ParamError::NotPositive {
                name: "mass_kg",
                got: -1.0,
            },
            ParamError::Choice {
                name: "filter_order",
                valid: "2 or 4",
                got: 3.0,
            },
            ParamError::Inconsistent {
                rule: "coulomb_static_nm must be >= coulomb_dynamic_nm",
            },
            ParamError::Link {
                link: 2,
                error: Box::new(ParamError::NotFinite { name: "mass_kg" }),
            },
        ] {
            assert_eq!(super::param_error(&e), e.to_string());
        }
    }

    #[test]
    fn natively_the_model_s_texts_read_in_english() {
        assert_eq!(
            super::preset_menu("fig7a"),
            "Fig. 7(a) step: Coulomb + gravity"
        );
        assert_eq!(
            super::estimator_name("momentum-joint2"),
            "momentum observer, joint 2"
        );
    }
}
