//! The page's extra wasm module, loaded when the student first opens the Arm screen or the
//! Estimators panel, so that the page's first load does not carry it.
//!
//! - [`arm_lab::ArmLab`]: the Arm screen's model.
//! - [`StabilityDrawing`]: the stability lab's s-plane and α-β map (its numbers are the main
//!   module's); [`map_cell_behaviour`], one map cell's run, for the page's Web Workers.
//! - [`Arena`]: the four estimators on the signals the main module's loop measured (handed
//!   over per frame, see [`power_assist_web_common::tap`]), drawn over the true force, with the live
//!   errors; [`arena_table_json`] (the standard inputs), [`identify_json`] (the excitation) and
//!   [`identify_drag_json`] (the student's own run).
//! - `ArmArena` (`arm.rs`): the momentum observer per joint beside eq. (6), owned and fed by
//!   the `ArmLab` (only its live values cross to the page).
//!
//! Its settings are the page's own JSON, read by the same code as the main module's.

mod arena;
mod arm;
pub mod arm_lab;
mod bode;
mod identify;
mod map_workers;
mod stability;
mod tables;

pub use arena::Arena;
pub use identify::{identify_drag_json, identify_json};
pub use map_workers::map_cell_behaviour;
pub use stability::StabilityDrawing;
pub use tables::arena_table_json;

use std::collections::VecDeque;

use power_assist::closed_loop::ClosedLoop;
use power_assist::detector::{Identified, TorqueSource};
use power_assist::error::ParamError;
use power_assist::estimators::{self as est, ArenaScenario, Bank, EstimatorKind};
use power_assist::identification::{self as ident, Excitation, Experiment};
use power_assist::sensors::SensorParams;
use power_assist_plot::{Chart, Series, Style};
use power_assist_web_common::lessons::significant;
use power_assist_web_common::settings::Settings;
use power_assist_web_common::{
    canvas_arg, draw_chart, js, pixel_ratio, tap, text_arg, PLOT_DECIMATION,
};
use wasm_bindgen::prelude::*;

/// Installs the panic hook that shows the message on the page.
#[wasm_bindgen(start)]
pub fn start() {
    power_assist_web_common::install_panic_hook();
}

/// Makes `json` the catalog this module's texts come from (the page's, of the language it
/// shows); refused unless it is one.
#[wasm_bindgen]
pub fn set_catalog(json: &JsValue) -> Result<(), JsError> {
    power_assist_web_common::set_catalog(json)
}

/// Sets the charts' text size to `scale` times the usual (the page's present mode). Refused
/// by name outside [1, 2].
#[wasm_bindgen]
pub fn set_chart_text_scale(scale: f64) -> Result<(), JsError> {
    power_assist_web_common::set_text_scale(scale)
}

/// A metric for JSON: a number, or null where it does not apply or was never reached.
pub(crate) fn opt(v: Option<f64>) -> serde_json::Value {
    v.filter(|x| x.is_finite())
        .map_or(serde_json::Value::Null, serde_json::Value::from)
}

/// A list of numbers from JavaScript (a `Float64Array` or an array, its entries converted as
/// JavaScript converts them), refused by name otherwise: the glue, given anything else for a
/// `&[f64]`, read outside the module's memory and trapped.
pub(crate) fn numbers_arg(value: &JsValue, name: &str) -> Result<Vec<f64>, JsError> {
    if value.is_instance_of::<js_sys::Float64Array>() || js_sys::Array::is_array(value) {
        Ok(js_sys::Float64Array::new(value).to_vec())
    } else {
        Err(js(format!("{name} must be an array of numbers")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arena::*;
    use crate::identify::*;
    use crate::tables::*;

    const SETTINGS: fn() -> String = || Settings::default().to_json();

    #[test]
    fn the_estimators_follow_the_fed_run_and_a_run_that_goes_back_restarts_them() {
        let s = Settings::default();
        let mut lp = ClosedLoop::new(s.loop_params()).unwrap();
        let mut rows = Vec::new();
        lp.step_recording(power_assist::closed_loop::Hand::Free, 0.5, |x| {
            rows.extend_from_slice(&tap::row(x));
        });
        let mut a = Arena::of_settings(&SETTINGS()).map_err(|_| ()).unwrap();
        a.feed_rows(&rows, 0.0).map_err(|_| ()).unwrap();
        let live: serde_json::Value = serde_json::from_str(&a.live_json()).unwrap();
        assert_eq!(live["rows"].as_array().unwrap().len(), 4);
        assert!(live["rows"][1]["rms_error_n"].as_f64().is_some());
        let n = a.history.len();
        assert!(n > 60, "{n}");
        // The same run again from t = 0: the curves restart, they do not double.
        a.feed_rows(&rows, 0.0).map_err(|_| ()).unwrap();
        assert_eq!(a.history.len(), n);
        // The window trims what is older.
        a.feed_rows(&[], 0.25).map_err(|_| ()).unwrap();
        assert!(a.history.len() < n);
    }

    #[test]
    fn identified_hats_are_settings_the_page_accepts() {
        let id: serde_json::Value = serde_json::from_str(
            &identify_json_text("multisine", &SETTINGS())
                .map_err(|_| ())
                .unwrap(),
        )
        .unwrap();
        assert_eq!(id["rows"].as_array().unwrap().len(), 4);
        let mut s: serde_json::Value = serde_json::from_str(&SETTINGS()).unwrap();
        for (k, v) in id["hat_errors"].as_object().unwrap() {
            let e = v.as_f64().unwrap();
            // Within the identification's accuracy over noise seeds (at worst 6 % for F_b,
            // tests/tests/paper/estimator_arena.rs), and not zero.
            assert!(e != 0.0 && e.abs() < 0.09, "{k} {e}");
            s[k] = v.clone();
        }
        let s = Settings::from_json(&s.to_string()).unwrap();
        assert!(s.hat_j != 0.0 && s.hat_g != 0.0);
        let mut a = Arena::of_settings(&SETTINGS()).map_err(|_| ()).unwrap();
        let before = a.design;
        a.follow_settings(&s.to_json()).map_err(|_| ()).unwrap();
        assert_ne!(a.design.hats.inertia_kg_m2, before.hats.inertia_kg_m2);
    }

    /// The lesson's explanation of the Kalman filter, held to numbers: at its default drift it
    /// is quick on the step and pays with over twice the scatter at rest; tuned to the
    /// momentum observer's lag (a drift of 0.01 N·m/√s) it is no quieter than the observer.
    #[test]
    fn the_kalman_filter_is_quick_only_because_it_is_wider() {
        let metric = |drift: f64, sc, id: &str, f: fn(&est::Metrics) -> Option<f64>| {
            let s = Settings {
                kalman_drift_nm_per_sqrt_s: drift,
                ..Settings::default()
            };
            let t = est::table(sc, &s.estimator_settings(), s.loop_params().sensors).unwrap();
            f(&t.rows.iter().find(|r| r.id == id).unwrap().metrics).unwrap()
        };
        let lag = |drift, id| metric(drift, ArenaScenario::Fig7aStep, id, |m| m.lag_63_s);
        let noise = |drift, id| metric(drift, ArenaScenario::Drag, id, |m| m.noise_rms_nm);
        let d = Settings::default().kalman_drift_nm_per_sqrt_s;
        assert!(lag(d, "kalman") < 0.5 * lag(d, "momentum"));
        assert!(noise(d, "kalman") > 2.0 * noise(d, "momentum"));
        let (l, n) = (lag(0.01, "kalman"), noise(0.01, "kalman"));
        assert!((l / lag(d, "momentum") - 1.0).abs() < 0.2, "{l}");
        assert!(n > 0.9 * noise(d, "momentum"), "{n}");
    }

    #[test]
    fn the_arm_table_carries_the_lessons_sentence() {
        let t: serde_json::Value = serde_json::from_str(
            &arena_table_json_text("arm-collision", &SETTINGS())
                .map_err(|_| ())
                .unwrap(),
        )
        .unwrap();
        let o = t["observation"].as_str().unwrap();
        assert!(o.contains("at joint 1") && o.contains(" ms"), "{o}");
        // The Kalman filter, the lesson's third choice, with its numbers from the winch
        // (at the defaults: 5.2 ms against 15.3 ms, and 0.132 N against 0.0512 N).
        assert!(
            o.contains(
                "the Kalman filter met 63 % of the paper's step after 5.20 ms (eq. (5): 15.3 ms"
            ) && o.contains("scattered by 0.132 N (eq. (5): 0.0512 N"),
            "{o}"
        );
        assert!(
            o.chars().count() <= 600,
            "the page's note_detectors takes at most 600: {o}"
        );
        let t: serde_json::Value = serde_json::from_str(
            &arena_table_json_text("fig7a", &SETTINGS())
                .map_err(|_| ())
                .unwrap(),
        )
        .unwrap();
        assert!(t["observation"].is_null());
    }

    #[test]
    fn a_drag_identifies_the_laws_share_and_says_what_it_predicts() {
        let s = Settings::default();
        let params = s.loop_params();
        let mut lp = ClosedLoop::new(params).unwrap();
        let period = params.sensors.control_period_s;
        let mut samples = Vec::new();
        for k in 0..(6.0 / period) as usize {
            let hand = ArenaScenario::Drag.hand(&params.winch, k as f64 * period);
            lp.step_recording(hand, period, |x| samples.push(*x));
        }
        let rec = ident::Record::of_samples(&samples, period, lp.hats().torque_constant_nm_per_a);
        let flat = tap::record_pairs(&rec);
        let j: serde_json::Value =
            serde_json::from_str(&identify_drag(&flat, &s.to_json()).unwrap()).unwrap();
        let rows = j["rows"].as_array().unwrap();
        // The page's default law is eq. (16): each row says what α, β, γ, δ times the truth is.
        let gains = [s.alpha, s.beta, s.gamma, s.delta];
        for (row, g) in rows.iter().zip(gains) {
            let (truth, share) = (
                row["truth"].as_f64().unwrap(),
                row["share"].as_f64().unwrap(),
            );
            assert_eq!(share, g * truth);
        }
        assert!(identify_drag(&flat[1..], &s.to_json())
            .unwrap_err()
            .contains("pair"));
    }

    #[test]
    fn bad_rows_are_refused_and_change_nothing() {
        let mut a = Arena::of_settings(&SETTINGS()).map_err(|_| ()).unwrap();
        assert!(a.feed_rows(&[0.0; 7], 0.0).is_err());
        let mut row = [0.0; tap::WIDTH];
        row[3] = f64::NAN;
        assert!(a.feed_rows(&row, 0.0).is_err());
        assert!(a.history.is_empty() && a.last_t_s == f64::NEG_INFINITY);
    }
}
