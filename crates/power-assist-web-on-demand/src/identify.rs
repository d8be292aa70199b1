//! Identification for the page: the excitation experiment, and the same least squares on the
//! student's own drag.

use super::*;
use crate::tables::{rig_truth, truth_of};

/// Identifies the page's rig (without its auxiliary weight) by the excitation (`multisine`
/// or `chirp`), with the page's sensors, as JSON `{"rows": [{"name", "unit", "value",
/// "std", "truth", "error"}], "samples", "notes", "hat_errors": {"hat_j", "hat_fb",
/// "hat_fc", "hat_g"}}`: the hat errors are the page's settings that make the detector use
/// the identified values ("use these hats").
#[wasm_bindgen]
pub fn identify_json(waveform: &JsValue, settings_json: &JsValue) -> Result<String, JsError> {
    identify_json_text(
        &text_arg(waveform, "waveform")?,
        &text_arg(settings_json, "settings_json")?,
    )
}

/// [`identify_json`] on text (what native code and tests call).
pub(crate) fn identify_json_text(waveform: &str, settings_json: &str) -> Result<String, JsError> {
    let waveform = ident::Waveform::from_name(waveform)
        .ok_or_else(|| js("waveform must be multisine or chirp"))?;
    let p = Settings::from_json(settings_json)
        .map_err(js)?
        .loop_params();
    let x = Experiment {
        excitation: Excitation {
            waveform,
            ..Excitation::default()
        },
        winch: p.winch,
        sensors: p.sensors,
        known_mass_kg: None,
    };
    let r = ident::identify(&x).map_err(js)?;
    Ok(identification_json(&r, truth_of(&x), None))
}

/// An identification as JSON: the rows (value, standard error, truth, error, and the law's
/// share where one is given) and the hat errors that would make the detector use the values.
pub(crate) fn identification_json(
    r: &ident::Identification,
    truth: [f64; 4],
    gains: Option<[f64; 4]>,
) -> String {
    let (v, s) = (&r.value, &r.std);
    let found = [
        v.inertia_kg_m2,
        v.viscous_nm_s_per_rad,
        v.coulomb_nm,
        v.gravity_nm,
    ];
    let rows: Vec<serde_json::Value> = [
        ("Ĵ", "kg·m²", s.inertia_kg_m2),
        ("F̂_b", "N·m·s/rad", s.viscous_nm_s_per_rad),
        ("F̂_c", "N·m", s.coulomb_nm),
        ("ĝ", "N·m", s.gravity_nm),
    ]
    .iter()
    .enumerate()
    .map(|(k, (name, unit, std))| {
        serde_json::json!({"name": name, "unit": unit, "value": found[k], "std": std,
            "truth": truth[k], "error": found[k] / truth[k] - 1.0,
            "share": gains.map(|g| g[k] * truth[k])})
    })
    .collect();
    let e = |k: usize| found[k] / truth[k] - 1.0;
    serde_json::json!({"rows": rows, "samples": r.samples_used, "notes": r.notes,
        "hat_errors": {"hat_j": e(0), "hat_fb": e(1), "hat_fc": e(2), "hat_g": e(3)}})
    .to_string()
}

/// Identifies the rig from the student's own run (`Lab.drag_record()`: the tacho's and the
/// current monitor's readings, a pair per control period) with the page's settings, as
/// JSON like [`identify_json`]'s, each row with its `share`: what the assist law's gain times
/// the truth predicts (null unless the law is eq. 16's). While the law runs, the motor's
/// current is the law's output, so a drag finds the law's share, not the rig.
#[wasm_bindgen]
pub fn identify_drag_json(record: &JsValue, settings_json: &JsValue) -> Result<String, JsError> {
    let record = numbers_arg(record, "record")?;
    let record = record.as_slice();
    let settings_json = text_arg(settings_json, "settings_json")?;
    let settings_json = settings_json.as_str();
    identify_drag(record, settings_json).map_err(js)
}

/// [`identify_drag_json`], its refusal a message.
pub(crate) fn identify_drag(record: &[f64], settings_json: &str) -> Result<String, String> {
    let s = Settings::from_json(settings_json)?;
    let p = s.loop_params();
    let rec = tap::record_of_pairs(record, p.sensors.control_period_s)?;
    let r = ident::identify_record(&rec, p.winch, p.sensors).map_err(|e| e.to_string())?;
    let truth = rig_truth(&p.winch);
    let share = match p.law {
        power_assist::assist::AssistLaw::Variable(c) => Some([c.alpha, c.beta, c.gamma, c.delta]),
        _ => None,
    };
    Ok(identification_json(&r, truth, share))
}
