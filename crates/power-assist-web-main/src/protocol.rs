//! A preset's protocol: run for the same whole periods `reproduce` runs, then frozen into
//! the paper-versus-live table with its quantisation bands.

use super::*;
use power_assist_i18n::tr;
use power_assist_web_common::model_text::{self, preset_title};

/// One row of the page's paper-versus-live table.
#[derive(Debug, Clone)]
pub(crate) struct ReportRow {
    /// The row's id in `reproduce --json` (`fig7a.initial_rate`), empty for the student's own.
    pub(crate) id: String,
    pub(crate) quantity: String,
    pub(crate) unit: &'static str,
    pub(crate) paper: Option<f64>,
    pub(crate) live: Option<f64>,
    pub(crate) theory: Option<f64>,
    /// The quantisation band of the preset's metric (D/A offsets of ±½ LSB), as the report's.
    pub(crate) band: Option<(f64, f64)>,
    /// The paper's number is a calibration input of the model.
    pub(crate) input: bool,
    /// Why model and paper differ, or what the row is (the report's note), empty if nothing.
    pub(crate) note: String,
}

/// Each metric's quantisation band for a preset, as `reproduce` reports it.
pub(crate) fn preset_bands(sc: &Scenario) -> Vec<Option<(f64, f64)>> {
    let runs: Vec<Vec<ex::Metric>> = sc
        .band_scenarios()
        .unwrap_or_default()
        .into_iter()
        .filter_map(|shifted| shifted.run().ok().map(|s| ex::metrics(&shifted, &s)))
        .collect();
    let n = runs.first().map_or(0, Vec::len);
    (0..n)
        .map(|i| {
            let values: Vec<f64> = runs.iter().filter_map(|r| r.get(i)?.model).collect();
            let lo = values.iter().copied().reduce(f64::min)?;
            let hi = values.iter().copied().reduce(f64::max)?;
            Some((lo, hi))
        })
        .collect()
}

/// Keeps a sample in the recording and, every [`PLOT_DECIMATION`]-th period, in the plots'
/// history; `window` (in periods) trims the history to a rolling window, `None` keeps it whole.
pub(crate) fn keep(
    rec: &mut VecDeque<Sample>,
    hist: &mut VecDeque<Sample>,
    s: &Sample,
    window: Option<u64>,
    period: f64,
) {
    rec.push_back(*s);
    let k = (s.t_s / period).round() as u64;
    if k.is_multiple_of(PLOT_DECIMATION) {
        hist.push_back(*s);
        if let Some(w) = window {
            while hist.len() as u64 > w / PLOT_DECIMATION {
                hist.pop_front();
            }
        }
    }
}

#[wasm_bindgen]
impl Lab {
    /// The presets of the model's registry for the page's menu, as JSON
    /// `[{"id", "menu", "title"}]` in the paper's order.
    pub fn presets_json() -> String {
        let items: Vec<serde_json::Value> = ex::PRESETS
            .iter()
            .map(|p| serde_json::json!({"id": p.id, "menu": model_text::preset_menu(p.id), "title": model_text::preset_title(p.id)}))
            .collect();
        serde_json::Value::Array(items).to_string()
    }

    /// Restarts the run from the initial state of the settings (or of the active preset,
    /// whose protocol then runs again).
    pub fn reset(&mut self) {
        self.lp.reset();
        self.clear_records();
        self.run = self.protocol_of(self.scenario.as_ref());
    }

    /// Advances the simulation by `dt_s` of simulated time (0 to 1 s) at the 0.26 ms period.
    /// A preset's protocol stops at its end: then the table freezes and `true` is returned
    /// (the page pauses). A hand on the weight during a protocol makes the run custom.
    pub fn advance(&mut self, dt_s: f64) -> Result<bool, JsError> {
        if !dt_s.is_finite() || !(0.0..=MAX_ADVANCE_S).contains(&dt_s) {
            return Err(js(format!(
                "dt_s must be a number in [0, {MAX_ADVANCE_S}], got {}",
                power_assist::error::number(dt_s)
            )));
        }
        if let Run::Protocol { periods } = self.run {
            if self.grip == Grip::Free {
                return Ok(self.advance_protocol(dt_s, periods));
            }
            self.become_custom();
        }
        if self.run == Run::Done && dt_s > 0.0 {
            // Played on after the protocol's end: free play, the frozen table kept.
            self.run = Run::Free;
        }
        self.advance_free(dt_s);
        Ok(false)
    }

    /// The paper-versus-live table as JSON `{"state", "preset", "title", "rows"}`: `state` is
    /// `running` (a preset's protocol; `live` is null until it ends), `done` (its table frozen),
    /// `last` (free play after a completed preset: that preset's frozen table) or `free` (the
    /// student's own effort). Rows: `{"quantity", "unit", "paper", "live", "theory", "band":
    /// [min, max], "role"}`, `role` `input` for a calibration number.
    pub fn preset_report(&self) -> String {
        let (state, preset, title, rows) = match (&self.scenario, self.run, &self.frozen) {
            (Some(sc), Run::Protocol { .. }, _) => (
                "running",
                sc.id,
                preset_title(sc.id),
                self.metric_rows(sc, false),
            ),
            (_, Run::Done, Some(f)) => ("done", f.preset, preset_title(f.preset), f.rows.clone()),
            // A preset with no protocol (Sec. 4.5's free handling) is the student's own run
            // under its gains: their effort, not the last completed table "now custom".
            (Some(sc), Run::Free, _) if sc.readout == ex::Readout::None => {
                let rec = self.record();
                ("free", sc.id, preset_title(sc.id), self.effort_rows(&rec))
            }
            (_, _, Some(f)) => ("last", f.preset, preset_title(f.preset), f.rows.clone()),
            _ => {
                let rec = self.record();
                ("free", "custom", String::new(), self.effort_rows(&rec))
            }
        };
        let items: Vec<serde_json::Value> = rows
            .into_iter()
            .map(|r| {
                serde_json::json!({"id": r.id, "quantity": r.quantity, "unit": r.unit, "paper": r.paper, "live": r.live,
                    "theory": r.theory, "band": r.band.map(|b| [b.0, b.1]),
                    "role": if r.input { "input" } else { "output" }, "note": r.note})
            })
            .collect();
        serde_json::json!({"state": state, "preset": preset, "title": title, "rows": items})
            .to_string()
    }
}

impl Lab {
    /// The protocol a preset runs, or free play.
    pub(crate) fn protocol_of(&self, sc: Option<&Scenario>) -> Run {
        match sc {
            Some(sc) if sc.readout != ex::Readout::None => {
                let period = sc.params.sensors.control_period_s;
                let periods = PeriodClock::default().due(sc.duration_s, period, MAX_STEP_S);
                Run::Protocol {
                    periods: periods as usize,
                }
            }
            _ => Run::Free,
        }
    }

    /// Whole control periods of the protocol, no more than it has left; at its end the table
    /// freezes. Returns whether it ended now.
    pub(crate) fn advance_protocol(&mut self, dt_s: f64, periods: usize) -> bool {
        let period = self.lp.params().sensors.control_period_s;
        let due = self.protocol_clock.due(dt_s, period, MAX_ADVANCE_S) as usize;
        let k = due.min(periods.saturating_sub(self.recording.len()));
        if k > 0 {
            let start = self.run_start_s;
            let (rec, hist, tap) = (&mut self.recording, &mut self.history, &mut self.tap);
            self.lp.step_recording(Hand::Free, k as f64 * period, |s| {
                let mut s = *s;
                s.t_s -= start;
                keep(rec, hist, &s, None, period);
                power_assist_web_common::tap::push(tap, &s);
            });
        }
        if self.recording.len() < periods {
            return false;
        }
        self.run = Run::Done;
        if let Some(sc) = self.scenario {
            self.frozen = Some(Frozen {
                preset: sc.id,
                rows: self.metric_rows(&sc, true),
            });
        }
        true
    }

    /// Free play: the pointer's target ramps across the frame from the last frame's, and the
    /// anchor follows it smoothed in slices of ANCHOR_SLICE_S; the plots roll.
    pub(crate) fn advance_free(&mut self, dt_s: f64) {
        let start = self.run_start_s;
        let period = self.lp.params().sensors.control_period_s;
        let cap = (RECORD_S / period) as usize;
        let window = (PLOT_WINDOW_S / period) as u64;
        let mut left = dt_s;
        while left > 0.0 {
            let h = left.min(ANCHOR_SLICE_S);
            left -= h;
            let hand = self.hand(h, 1.0 - left / dt_s);
            self.log_hand(hand, h);
            let (rec, hist, dropped) = (&mut self.recording, &mut self.history, &mut self.dropped);
            let tap = &mut self.tap;
            self.lp.step_recording(hand, h, |s| {
                let mut s = *s;
                s.t_s -= start;
                if rec.len() >= cap {
                    rec.pop_front();
                    *dropped = true;
                }
                keep(rec, hist, &s, Some(window), period);
                power_assist_web_common::tap::push(tap, &s);
            });
        }
        // A frame of no time moves no target: the next frame ramps from where this one began.
        if dt_s > 0.0 {
            self.target_from = match self.grip {
                Grip::Pointer { anchor_depth_m } => Some(anchor_depth_m),
                _ => None,
            };
        }
    }

    /// The preset turns custom: its protocol stops, the last frozen table stays.
    pub(crate) fn become_custom(&mut self) {
        self.settings.preset = "custom".into();
        self.revision = self.revision.wrapping_add(1);
        self.scenario = None;
        self.bands.clear();
        self.run = Run::Free;
    }

    /// A preset's metrics over the record; `done`: the protocol is complete, so the live
    /// values are read (before, they are not yet defined).
    pub(crate) fn metric_rows(&self, sc: &Scenario, done: bool) -> Vec<ReportRow> {
        let rec = self.record();
        ex::metrics(sc, &rec)
            .into_iter()
            .enumerate()
            .map(|(i, m)| ReportRow {
                id: power_assist::report::metric_row_id(sc.id, m.key),
                quantity: model_text::metric_label(&m),
                unit: m.unit,
                paper: m.paper,
                live: m.model.filter(|x| done && x.is_finite()),
                theory: m.theory,
                band: self.bands.get(i).copied().flatten(),
                input: m.role == ex::Role::Input,
                note: model_text::metric_note(sc.readout, &m),
            })
            .collect()
    }

    pub(crate) fn effort_rows(&self, rec: &[Sample]) -> Vec<ReportRow> {
        let r = self.lp.params().winch.drum_radius_m;
        let aux = self.lp.params().winch.aux_weight_torque_nm();
        let forces: Vec<f64> = rec.iter().map(|s| (s.manual_torque_nm - aux) / r).collect();
        if forces.is_empty() {
            return Vec::new();
        }
        let peak = forces.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        let rms = (forces.iter().map(|f| f * f).sum::<f64>() / forces.len() as f64).sqrt();
        let row = |quantity, live| ReportRow {
            id: String::new(),
            quantity,
            unit: "N",
            paper: None,
            live: Some(live),
            theory: None,
            band: None,
            input: false,
            note: String::new(),
        };
        vec![
            row(tr("report.peak-hand"), peak),
            row(tr("report.rms-hand"), rms),
        ]
    }
}
