//! The standard inputs' tables: each estimator's error on a named test input, and the
//! sentence a lesson reads from them.

use super::*;
use power_assist_i18n::{tr, trf};
use power_assist_web_common::model_text;

/// The arena's table for a standard input (`fig7a`, `drag`, `below-static`,
/// `arm-collision`) with the page's estimator settings and sensors, as JSON `{"scenario",
/// "title", "applies", "threshold_nm", "rows": [{"id", "name", metric: value|null}],
/// "observation"}`; the observation (arm collision only) is the lesson's sentence.
#[wasm_bindgen]
pub fn arena_table_json(scenario: &JsValue, settings_json: &JsValue) -> Result<String, JsError> {
    arena_table_json_text(
        &text_arg(scenario, "scenario")?,
        &text_arg(settings_json, "settings_json")?,
    )
}

/// [`arena_table_json`] on text (what native code and tests call).
pub(crate) fn arena_table_json_text(
    scenario: &str,
    settings_json: &str,
) -> Result<String, JsError> {
    let sc = ArenaScenario::from_id(scenario)
        .ok_or_else(|| js("scenario must be one of fig7a, drag, below-static, arm-collision"))?;
    let s = Settings::from_json(settings_json).map_err(js)?;
    let (es, sensors) = (s.estimator_settings(), s.loop_params().sensors);
    let t = est::table(sc, &es, sensors).map_err(js)?;
    // The lesson "Which detector beside people?" asks about the Kalman filter too, which
    // only the winch has: its step and its rest, from the same settings, beside the arm's.
    let observation = if sc == ArenaScenario::ArmCollision {
        let step = est::table(ArenaScenario::Fig7aStep, &es, sensors).map_err(js)?;
        let rest = est::table(ArenaScenario::Drag, &es, sensors).map_err(js)?;
        let r = s.loop_params().winch.drum_radius_m;
        Some(format!(
            "{} {}",
            detection_sentence(&t),
            kalman_sentence(&step, &rest, r)
        ))
    } else {
        None
    };
    Ok(table_json(&t, observation))
}

/// A rig's true J (with a hung weight), F_b, F_c and the main weight's g: what
/// identification finds when the model fits.
pub(crate) fn rig_truth(w: &power_assist::plant::WinchParams) -> [f64; 4] {
    [
        w.rig_inertia_kg_m2(),
        w.viscous_nm_s_per_rad,
        w.coulomb_dynamic_nm,
        w.gravity_torque_nm(),
    ]
}

/// The bare rig's true J, F_b, F_c and g, as the identification sees it.
pub(crate) fn truth_of(x: &Experiment) -> [f64; 4] {
    rig_truth(&power_assist::plant::WinchParams {
        aux_mass_kg: 0.0,
        hand_mass_kg: 0.0,
        ..x.winch
    })
}

pub(crate) fn table_json(t: &est::ArenaTable, observation: Option<String>) -> String {
    let rows: Vec<serde_json::Value> = t
        .rows
        .iter()
        .map(|r| {
            let m = &r.metrics;
            serde_json::json!({"id": r.id, "name": model_text::estimator_name(&r.id), "rms_error_nm": m.rms_error_nm,
                "lag_63_s": opt(m.lag_63_s), "noise_rms_nm": opt(m.noise_rms_nm),
                "bias_nm": opt(m.bias_nm), "detection_delay_s": opt(m.detection_delay_s),
                "peak_before_contact_nm": opt(m.peak_before_contact_nm)})
        })
        .collect();
    serde_json::json!({"scenario": t.scenario.id(), "title": model_text::standard_input_title(t.scenario.id()),
        "applies": {"lag": t.applies[0], "noise": t.applies[1], "bias": t.applies[2], "detection": t.applies[3]},
        "threshold_nm": est::COLLISION_THRESHOLD_NM, "rows": rows,
        "observation": observation})
    .to_string()
}

/// The lesson's sentence for an arm-collision table: when each joint's eq. (6) and momentum
/// observer crossed the threshold.
pub(crate) fn detection_sentence(t: &est::ArenaTable) -> String {
    let ms = |id: &str| {
        t.rows
            .iter()
            .find(|r| r.id == id)
            .map_or("?".to_string(), |r| {
                r.metrics.detection_delay_s.map_or(tr("arena.never"), |d| {
                    trf!("arena.ms", [("ms", &format!("{:.1}", 1e3 * d))])
                })
            })
    };
    trf!(
        "arena.collision-sentence",
        [
            ("threshold", &est::COLLISION_THRESHOLD_NM),
            ("eq6_1", &ms("eq6-joint1")),
            ("mo_1", &ms("momentum-joint1")),
            ("eq6_2", &ms("eq6-joint2")),
            ("mo_2", &ms("momentum-joint2")),
        ],
    )
}

/// The lesson's sentence for the Kalman filter, which only the winch has: its lag on the
/// Fig. 7(a) step and its scatter at rest before the drag, beside eq. (5)'s and the momentum
/// observer's, in N at the hand (drum radius `r`).
pub(crate) fn kalman_sentence(step: &est::ArenaTable, rest: &est::ArenaTable, r: f64) -> String {
    let find = |t: &est::ArenaTable,
                id: &str,
                f: fn(&est::Metrics) -> Option<f64>,
                scale: f64,
                unit: &str| {
        t.rows
            .iter()
            .find(|row| row.id == id)
            .and_then(|row| f(&row.metrics))
            .map_or("?".to_string(), |v| {
                format!("{} {unit}", significant(v * scale))
            })
    };
    let lag = |id| find(step, id, |m| m.lag_63_s, 1e3, "ms");
    let noise = |id| find(rest, id, |m| m.noise_rms_nm, 1.0 / r, "N");
    trf!(
        "arena.kalman-sentence",
        [
            ("kalman_lag", &lag("kalman")),
            ("eq5_lag", &lag("eq5")),
            ("mo_lag", &lag("momentum")),
            ("kalman_noise", &noise("kalman")),
            ("eq5_noise", &noise("eq5")),
            ("mo_noise", &noise("momentum")),
        ],
    )
}
