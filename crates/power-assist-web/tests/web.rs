//! The exported handle, tested in WebAssembly (node): bad input is refused with a message and
//! leaves the run as it was; presets reproduce the native numbers; the CSV holds the run.
#![cfg(target_arch = "wasm32")]

use power_assist_web::Lab;
use wasm_bindgen_test::wasm_bindgen_test;

/// A text argument as JavaScript passes it.
fn text(s: &str) -> wasm_bindgen::JsValue {
    wasm_bindgen::JsValue::from_str(s)
}

fn report_value(lab: &Lab, quantity: &str) -> f64 {
    let report: serde_json::Value = serde_json::from_str(&lab.preset_report()).unwrap();
    report["rows"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["quantity"] == quantity)
        .and_then(|r| r["live"].as_f64())
        .unwrap_or(f64::NAN)
}

#[wasm_bindgen_test]
fn fig7a_preset_reproduces_the_native_rates() {
    let mut lab = Lab::new(&text("")).unwrap();
    lab.load_preset(&text("fig7a")).unwrap();
    for _ in 0..250 {
        lab.advance(1.0 / 60.0).unwrap();
    }
    // The same 5 % reading tolerance as the native tests of Fig. 7(a).
    let rate = report_value(&lab, "initial rate");
    assert!((rate - 61.0).abs() < 0.05 * 61.0, "initial rate {rate}");
    let w = report_value(&lab, "final velocity");
    assert!((w - 28.0).abs() < 0.05 * 28.0, "final velocity {w}");
}

#[wasm_bindgen_test]
fn bad_settings_are_refused_and_change_nothing() {
    let mut lab = Lab::new(&text("")).unwrap();
    let before = lab.settings_json();
    let mut v: serde_json::Value = serde_json::from_str(&before).unwrap();
    v["alpha"] = serde_json::Value::from(7.0);
    assert!(lab.apply_settings(&text(&v.to_string())).is_err());
    v["alpha"] = serde_json::Value::from("NaN");
    assert!(lab.apply_settings(&text(&v.to_string())).is_err());
    v.as_object_mut().unwrap().remove("alpha");
    assert!(lab.apply_settings(&text(&v.to_string())).is_err());
    assert!(lab.apply_settings(&text("not json")).is_err());
    assert_eq!(lab.settings_json(), before);
    assert!(Lab::new(&text("{\"alpha\": 1}")).is_err());
}

#[wasm_bindgen_test]
fn bad_calls_are_refused_and_the_run_goes_on() {
    let mut lab = Lab::new(&text("")).unwrap();
    lab.advance(0.5).unwrap();
    let t = lab.time_s();
    assert!(lab.advance(f64::NAN).is_err());
    assert!(lab.advance(f64::INFINITY).is_err());
    assert!(lab.advance(-1.0).is_err());
    assert!(lab.grab_at(f64::NAN, 0.0).is_err());
    assert!(lab.push_key(0.5).is_err());
    assert!(lab.load_preset(&text("fig99")).is_err());
    assert_eq!(lab.time_s(), t);
    lab.advance(0.1).unwrap();
    let r: serde_json::Value = serde_json::from_str(&lab.readouts()).unwrap();
    assert!(r["velocity_rad_s"].as_f64().is_some_and(f64::is_finite));
}

#[wasm_bindgen_test]
fn a_pull_down_is_detected_and_exported() {
    let mut lab = Lab::new(&text("")).unwrap();
    // Grab the weight at its centre, then keep the pointer 1 cm below it (300 N/m: about 3 N,
    // 0.03 N m) for 1.5 s, through the page's own hit-test and drag.
    let at = |lab: &Lab| -> (f64, f64, f64) {
        let r: serde_json::Value = serde_json::from_str(&lab.readouts()).unwrap();
        let f = |k: &str| r[k].as_f64().unwrap();
        (f("weight_x"), f("weight_y"), f("px_per_m"))
    };
    let (x, y, _) = at(&lab);
    assert!(
        lab.grab_at(x, y).unwrap(),
        "the pointer lands on the weight"
    );
    assert!(
        !Lab::new(&text("")).unwrap().grab_at(x + 200.0, y).unwrap(),
        "beside it, nothing"
    );
    for _ in 0..90 {
        let (x, y, k) = at(&lab);
        lab.grab_at(x, y + 0.01 * k).unwrap();
        lab.advance(1.0 / 60.0).unwrap();
    }
    let csv = lab.csv();
    // Mean true and detected torque over the last 0.5 s of the CSV: the pointer's force is a
    // sawtooth at the 60 Hz frame rate, which the 10 Hz filter averages.
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .filter(|r: &Vec<f64>| r[0] > 1.0)
        .collect();
    let mean = |i: usize| rows.iter().map(|r| r[i]).sum::<f64>() / rows.len() as f64;
    let (t, d) = (mean(6), mean(7));
    assert!(t > 2e-3, "the pull keeps the weight moving: true {t}");
    // Once the filter has settled the detector follows within 10 % on average.
    assert!((d - t).abs() < 0.1 * t, "detected {d} vs true {t}");
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,theta_rad,omega_rad_s,omega_meas_rad_s,accel_meas_rad_s2,motor_torque_nm,manual_torque_nm,detected_manual_torque_nm"
    );
    assert_eq!(lines.count(), lab.recorded_samples());
}

/// The map's grid is refused as the number it was: taken as u32, NaN arrived as 0 and the
/// message said "got 0".
#[wasm_bindgen_test]
fn the_maps_grid_is_refused_as_given() {
    let mut lab = Lab::new(&text("")).unwrap();
    let message = |e: wasm_bindgen::JsError| {
        js_sys::Error::from(wasm_bindgen::JsValue::from(e))
            .message()
            .as_string()
            .unwrap()
    };
    let e = message(lab.map_start(f64::NAN, 13.0, false).unwrap_err());
    assert!(
        e.starts_with("alpha_steps must be a whole number in [") && e.ends_with("got NaN"),
        "{e}"
    );
    let e = message(lab.map_start(23.0, 2.5, false).unwrap_err());
    assert!(e.ends_with("got 2.5"), "{e}");
    assert!(lab.map_start(23.0, 13.0, false).is_ok());
}

/// A number where the API takes text is refused by name. Found by the node fuzz of the API
/// (tests/browser/wasm-api.test.mjs): the glue, given 0 for a `&str`, read outside the
/// module's memory and trapped.
#[wasm_bindgen_test]
fn a_number_for_a_text_argument_is_refused_by_name() {
    let e = Lab::new(&wasm_bindgen::JsValue::from_f64(0.0))
        .err()
        .unwrap();
    let m = js_sys::Error::from(wasm_bindgen::JsValue::from(e))
        .message()
        .as_string()
        .unwrap();
    assert_eq!(m, "settings_json must be a string");
    let mut lab = Lab::new(&text("")).unwrap();
    assert!(lab.load_preset(&wasm_bindgen::JsValue::NULL).is_err());
    assert!(lab.apply_settings(&wasm_bindgen::JsValue::TRUE).is_err());
}

/// The page reads the settings only when their revision changes: every way they change
/// (applied, a preset, a lesson, a drag that makes a preset custom) must change it, and a
/// refused setting or a plain step must not.
#[wasm_bindgen_test]
fn every_change_of_the_settings_changes_their_revision() {
    let mut lab = Lab::new(&text("")).unwrap();
    let mut seen = lab.settings_revision();
    let mut changed = |lab: &Lab, what: &str, expected: bool| {
        let now = lab.settings_revision();
        assert_eq!(now != seen, expected, "{what}: revision {seen} -> {now}");
        seen = now;
    };
    lab.advance(0.1).unwrap();
    changed(&lab, "a step", false);
    let mut s: serde_json::Value = serde_json::from_str(&lab.settings_json()).unwrap();
    s["alpha"] = serde_json::Value::from(0.3);
    lab.apply_settings(&text(&s.to_string())).unwrap();
    changed(&lab, "applied settings", true);
    assert!(lab.apply_settings(&text("{\"alpha\": 9}")).is_err());
    changed(&lab, "refused settings", false);
    lab.load_preset(&text("fig7a")).unwrap();
    changed(&lab, "a preset", true);
    lab.advance(0.1).unwrap();
    lab.push_key(1.0).unwrap();
    lab.advance(0.1).unwrap();
    changed(&lab, "a drag during the preset's protocol", true);
    lab.start_lesson(&text("which-detector")).unwrap();
    changed(&lab, "a lesson", true);
}
