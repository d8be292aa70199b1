//! The extra module's estimator exports, tested in WebAssembly (node): bad input is refused with a
//! message and changes nothing; the page's rows drive the estimators; the standard input and
//! identification run.
#![cfg(target_arch = "wasm32")]

use power_assist::closed_loop::{ClosedLoop, Hand};
use power_assist_page::settings::Settings;
use power_assist_page::tap;
use power_assist_web_extra::{arena_table_json, identify_json, Arena};
use wasm_bindgen_test::wasm_bindgen_test;

/// A text argument as JavaScript passes it.
fn text(s: &str) -> wasm_bindgen::JsValue {
    wasm_bindgen::JsValue::from_str(s)
}

/// Numbers as JavaScript passes them (a Float64Array).
fn nums(x: &[f64]) -> wasm_bindgen::JsValue {
    js_sys::Float64Array::from(x).into()
}

fn rows(seconds: f64) -> Vec<f64> {
    let mut lp = ClosedLoop::new(Settings::default().loop_params()).unwrap();
    let mut v = Vec::new();
    lp.step_recording(Hand::Free, seconds, |s| v.extend_from_slice(&tap::row(s)));
    v
}

#[wasm_bindgen_test]
fn bad_input_is_refused_by_name_and_changes_nothing() {
    assert!(Arena::new(&text("{}")).is_err());
    let s = Settings::default().to_json();
    let mut a = Arena::new(&text(&s)).unwrap();
    a.feed(&nums(&rows(0.3)), 0.0).unwrap();
    let live = a.live_json();
    assert!(a.feed(&nums(&[1.0; 3]), 0.0).is_err());
    assert!(a.feed(&nums(&[f64::NAN; tap::WIDTH]), 0.0).is_err());
    assert!(a.set_shown(&text("sensor"), true).is_err());
    let mut v: serde_json::Value = serde_json::from_str(&s).unwrap();
    v["dob_bandwidth_rad_s"] = serde_json::Value::from(1e6);
    assert!(a.follow(&text(&v.to_string())).is_err());
    assert_eq!(a.live_json(), live);
    assert!(arena_table_json(&text("nothing"), &text(&s)).is_err());
    assert!(identify_json(&text("square"), &text(&s)).is_err());
}

#[wasm_bindgen_test]
fn the_standard_input_and_identification_run_in_wasm() {
    let s = Settings::default().to_json();
    let t: serde_json::Value =
        serde_json::from_str(&arena_table_json(&text("fig7a"), &text(&s)).unwrap()).unwrap();
    let rows = t["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for r in rows {
        // docs/estimators.md: 5-17 ms for the four on Fig. 7(a)'s step.
        let lag = r["lag_63_s"].as_f64().unwrap();
        assert!(lag > 0.002 && lag < 0.03, "{r}");
    }
    let id: serde_json::Value =
        serde_json::from_str(&identify_json(&text("chirp"), &text(&s)).unwrap()).unwrap();
    for k in ["hat_j", "hat_fb", "hat_fc", "hat_g"] {
        assert!(id["hat_errors"][k].as_f64().unwrap().abs() < 0.02, "{id}");
    }
}
