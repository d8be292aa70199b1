//! The page's extra wasm module, loaded when the student first opens the Arm screen or the
//! Estimators panel, so that the page's first load does not carry it.
//!
//! - [`arm_lab::ArmLab`]: the Arm screen's model.
//! - [`Arena`]: the four estimators on the signals the page module's loop measured (handed
//!   over per frame, see [`power_assist_page::tap`]), drawn over the true force, with the live
//!   errors; [`arena_table_json`] (the standard inputs), [`identify_json`] (the excitation) and
//!   [`identify_drag_json`] (the student's own run).
//! - `ArmArena` (`arm.rs`): the momentum observer per joint beside eq. (6).
//!
//! Its settings are the page's own JSON, read by the same code as the page module's.

mod arm;
pub mod arm_lab;

use std::collections::VecDeque;

use power_assist::closed_loop::ClosedLoop;
use power_assist::detector::{Identified, TorqueSource};
use power_assist::error::ParamError;
use power_assist::estimators::{self as est, ArenaScenario, Bank, EstimatorKind};
use power_assist::identification::{self as ident, Excitation, Experiment};
use power_assist::sensors::SensorParams;
use power_assist_page::lessons::significant;
use power_assist_page::settings::Settings;
use power_assist_page::{canvas_arg, draw_chart, js, pixel_ratio, tap, text_arg, PLOT_DECIMATION};
use power_assist_plot::{Chart, Series, Style};
use wasm_bindgen::prelude::*;

/// The palette slot of each estimator's curve: eq. (5) keeps the "detected" colour of the
/// force plot.
const COLOURS: [usize; 4] = [2, 1, 5, 3];

/// Installs the panic hook that shows the message on the page.
#[wasm_bindgen(start)]
pub fn start() {
    power_assist_page::install_panic_hook();
}

/// What the bank was built from: a change rebuilds it (and restarts the estimates).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Design {
    hats: Identified,
    sensors: SensorParams,
    source: TorqueSource,
    settings: est::EstimatorSettings,
    rest_band_rad_s: f64,
    drum_radius_m: f64,
}

impl Design {
    /// The design for the page's settings, validated as the page module's loop is.
    fn of(settings_json: &str) -> Result<Self, String> {
        let s = Settings::from_json(settings_json)?;
        let lp = ClosedLoop::new(s.loop_params()).map_err(|e| e.to_string())?;
        let p = lp.params();
        Ok(Self {
            hats: *lp.hats(),
            sensors: p.sensors,
            source: p.torque_source,
            settings: s.estimator_settings(),
            rest_band_rad_s: p.rest_band_rad_s,
            drum_radius_m: p.winch.drum_radius_m,
        })
    }

    fn bank(&self) -> Result<Bank, ParamError> {
        Bank::new(&self.hats, &self.sensors, self.source, &self.settings)
    }
}

/// The estimators beside the page's loop.
#[wasm_bindgen]
#[derive(Debug, Clone)]
pub struct Arena {
    bank: Bank,
    design: Design,
    /// (t, true T_o, estimates), every [`PLOT_DECIMATION`]-th period.
    history: VecDeque<(f64, f64, [f64; 4])>,
    /// The last period's time: a feed that goes back in time is a new run.
    last_t_s: f64,
    shown: [bool; 4],
}

#[wasm_bindgen]
impl Arena {
    /// The estimators for the page's settings (its JSON, as `Lab.settings_json()` gives it).
    #[wasm_bindgen(constructor)]
    pub fn new(settings_json: &JsValue) -> Result<Arena, JsError> {
        Self::of_settings(&text_arg(settings_json, "settings_json")?)
    }

    /// Follows new settings: the estimators are rebuilt (from zero) only if what they were
    /// designed for changed. On error nothing changes.
    pub fn follow(&mut self, settings_json: &JsValue) -> Result<(), JsError> {
        self.follow_settings(&text_arg(settings_json, "settings_json")?)
    }

    /// Forgets the curves and restarts the estimates.
    pub fn clear(&mut self) {
        self.bank.reset();
        self.history.clear();
        self.last_t_s = f64::NEG_INFINITY;
    }

    /// Steps the estimators through the periods `Lab.take_signals()` gave, and forgets the
    /// curves before `from_s` (the plots' window). A period earlier than the last one starts
    /// a new run. Refused, with nothing done, unless whole rows of finite numbers.
    pub fn feed(&mut self, rows: &JsValue, from_s: f64) -> Result<(), JsError> {
        let rows = numbers_arg(rows, "rows")?;
        let rows = rows.as_slice();
        self.feed_rows(rows, from_s).map_err(js)
    }

    /// Draws the true force at the hand and each shown estimator's on `canvas`, over the
    /// time axis `from_s` to `to_s`.
    pub fn draw(&self, canvas: &JsValue, dpr: f64, from_s: f64, to_s: f64) -> Result<(), JsError> {
        let dpr = pixel_ratio(dpr)?;
        let canvas = canvas_arg(canvas, "canvas")?;
        if !(from_s.is_finite() && to_s.is_finite() && from_s < to_s) {
            return Err(js(
                "the time axis must be two finite numbers, from_s < to_s",
            ));
        }
        draw_chart(&canvas, &self.chart(from_s, to_s), dpr)
    }

    /// Shows or hides one estimator's curve (`eq5`, `dob`, `momentum`, `kalman`).
    pub fn set_shown(&mut self, id: &JsValue, shown: bool) -> Result<(), JsError> {
        let id = text_arg(id, "id")?;
        let id = id.as_str();
        let k = EstimatorKind::ALL
            .iter()
            .position(|e| e.id() == id)
            .ok_or_else(|| js("estimator must be one of eq5, dob, momentum, kalman"))?;
        self.shown[k] = shown;
        Ok(())
    }

    /// The live errors over the plotted window, as JSON `{"rows": [{"id", "name", "shown",
    /// "rms_error_n", "mean_error_n", "now_n"}], "true_now_n"}`, in N at the hand.
    pub fn live_json(&self) -> String {
        let r = self.design.drum_radius_m;
        let h = &self.history;
        let n = h.len().max(1) as f64;
        let rows: Vec<serde_json::Value> = EstimatorKind::ALL
            .iter()
            .enumerate()
            .map(|(k, kind)| {
                let err = |(_, truth, e): &(f64, f64, [f64; 4])| (e[k] - truth) / r;
                let rms = (h.iter().map(|x| err(x).powi(2)).sum::<f64>() / n).sqrt();
                let mean = h.iter().map(err).sum::<f64>() / n;
                serde_json::json!({"id": kind.id(), "name": kind.name(), "shown": self.shown[k],
                    "rms_error_n": opt((!h.is_empty()).then_some(rms)),
                    "mean_error_n": opt((!h.is_empty()).then_some(mean)),
                    "now_n": opt(h.back().map(|x| x.2[k] / r))})
            })
            .collect();
        serde_json::json!({"rows": rows, "true_now_n": opt(h.back().map(|x| x.1 / r))}).to_string()
    }
}

/// Sets the charts' text size to `scale` times the usual (the page's present mode). Refused
/// by name outside [1, 2].
#[wasm_bindgen]
pub fn set_chart_text_scale(scale: f64) -> Result<(), JsError> {
    power_assist_page::set_text_scale(scale)
}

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
fn arena_table_json_text(scenario: &str, settings_json: &str) -> Result<String, JsError> {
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
fn identify_json_text(waveform: &str, settings_json: &str) -> Result<String, JsError> {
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
fn identification_json(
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
fn identify_drag(record: &[f64], settings_json: &str) -> Result<String, String> {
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

/// A metric for JSON: a number, or null where it does not apply or was never reached.
pub(crate) fn opt(v: Option<f64>) -> serde_json::Value {
    v.filter(|x| x.is_finite())
        .map_or(serde_json::Value::Null, serde_json::Value::from)
}

/// A rig's true J (with a hung weight), F_b, F_c and the main weight's g: what
/// identification finds when the model fits.
fn rig_truth(w: &power_assist::plant::WinchParams) -> [f64; 4] {
    [
        w.rig_inertia_kg_m2(),
        w.viscous_nm_s_per_rad,
        w.coulomb_dynamic_nm,
        w.gravity_torque_nm(),
    ]
}

/// The bare rig's true J, F_b, F_c and g, as the identification sees it.
fn truth_of(x: &Experiment) -> [f64; 4] {
    rig_truth(&power_assist::plant::WinchParams {
        aux_mass_kg: 0.0,
        hand_mass_kg: 0.0,
        ..x.winch
    })
}

fn table_json(t: &est::ArenaTable, observation: Option<String>) -> String {
    let rows: Vec<serde_json::Value> = t
        .rows
        .iter()
        .map(|r| {
            let m = &r.metrics;
            serde_json::json!({"id": r.id, "name": r.name, "rms_error_nm": m.rms_error_nm,
                "lag_63_s": opt(m.lag_63_s), "noise_rms_nm": opt(m.noise_rms_nm),
                "bias_nm": opt(m.bias_nm), "detection_delay_s": opt(m.detection_delay_s),
                "peak_before_contact_nm": opt(m.peak_before_contact_nm)})
        })
        .collect();
    serde_json::json!({"scenario": t.scenario.id(), "title": t.scenario.title(),
        "applies": {"lag": t.applies[0], "noise": t.applies[1], "bias": t.applies[2], "detection": t.applies[3]},
        "threshold_nm": est::COLLISION_THRESHOLD_NM, "rows": rows,
        "observation": observation})
    .to_string()
}

/// The lesson's sentence for an arm-collision table: when each joint's eq. (6) and momentum
/// observer crossed the threshold.
fn detection_sentence(t: &est::ArenaTable) -> String {
    let ms = |id: &str| {
        t.rows
            .iter()
            .find(|r| r.id == id)
            .map_or("?".to_string(), |r| {
                r.metrics
                    .detection_delay_s
                    .map_or("never".into(), |d| format!("{:.1} ms", 1e3 * d))
            })
    };
    format!(
        "Your settings: at joint 1, eq. (6) crossed {} N·m after {}, the momentum observer after {}; at joint 2 (the post does not load it) eq. (6): {}, momentum observer: {}.",
        est::COLLISION_THRESHOLD_NM,
        ms("eq6-joint1"),
        ms("momentum-joint1"),
        ms("eq6-joint2"),
        ms("momentum-joint2")
    )
}

/// The lesson's sentence for the Kalman filter, which only the winch has: its lag on the
/// Fig. 7(a) step and its scatter at rest before the drag, beside eq. (5)'s and the momentum
/// observer's, in N at the hand (drum radius `r`).
fn kalman_sentence(step: &est::ArenaTable, rest: &est::ArenaTable, r: f64) -> String {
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
    format!(
        "On the winch, the Kalman filter met 63 % of the paper's step after {} (eq. (5): {}, the momentum observer: {}), but at rest its reading scattered by {} (eq. (5): {}, the momentum observer: {}).",
        lag("kalman"),
        lag("eq5"),
        lag("momentum"),
        noise("kalman"),
        noise("eq5"),
        noise("momentum")
    )
}

impl Arena {
    /// [`Arena::feed`], its refusal a message.
    fn feed_rows(&mut self, rows: &[f64], from_s: f64) -> Result<(), String> {
        tap::check_rows(rows, tap::WIDTH, from_s)?;
        let period_s = self.design.sensors.control_period_s;
        for r in rows.chunks_exact(tap::WIDTH) {
            let p = tap::period(
                r.try_into().expect("a chunk of WIDTH"),
                self.design.rest_band_rad_s,
            );
            if p.t_s < self.last_t_s {
                self.clear();
            }
            self.last_t_s = p.t_s;
            let e = self.bank.step(&p.signals);
            if ((p.t_s / period_s).round() as u64).is_multiple_of(PLOT_DECIMATION) {
                self.history.push_back((p.t_s, p.manual_torque_nm, e));
            }
        }
        while self.history.front().is_some_and(|h| h.0 < from_s) {
            self.history.pop_front();
        }
        Ok(())
    }

    /// The true force at the hand and the shown estimates.
    fn chart(&self, from_s: f64, to_s: f64) -> Chart {
        let r = self.design.drum_radius_m;
        let h = &self.history;
        let mut series: Vec<Series> = EstimatorKind::ALL
            .iter()
            .enumerate()
            .rev()
            .filter(|(k, _)| self.shown[*k])
            .map(|(k, kind)| Series {
                label: kind.name().into(),
                points: h.iter().map(|(t, _, e)| (*t, e[k] / r)).collect(),
                style: Style::Truth(COLOURS[k]),
            })
            .collect();
        series.push(Series {
            label: "true force (hand and weight)".into(),
            points: h.iter().map(|(t, truth, _)| (*t, truth / r)).collect(),
            style: Style::Theory,
        });
        Chart {
            title: "Force at the hand: true and four estimates".into(),
            x_label: "t (s)".into(),
            y_label: "force (N)".into(),
            x_range: Some((from_s, to_s)),
            y_range: None,
            min_span: 0.2,
            series,
        }
    }
}

impl Arena {
    /// [`Arena::new`] on the settings' text (what native code and tests call).
    pub(crate) fn of_settings(settings_json: &str) -> Result<Arena, JsError> {
        let design = Design::of(settings_json).map_err(js)?;
        Ok(Self {
            bank: design.bank().map_err(js)?,
            design,
            history: VecDeque::new(),
            last_t_s: f64::NEG_INFINITY,
            shown: [true; 4],
        })
    }

    /// [`Arena::follow`] on the settings' text.
    pub(crate) fn follow_settings(&mut self, settings_json: &str) -> Result<(), JsError> {
        let design = Design::of(settings_json).map_err(js)?;
        if design != self.design {
            self.bank = design.bank().map_err(js)?;
            self.design = design;
        }
        Ok(())
    }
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
            // A fraction of a percent off the truth, and not zero.
            assert!(e != 0.0 && e.abs() < 0.02, "{k} {e}");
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
