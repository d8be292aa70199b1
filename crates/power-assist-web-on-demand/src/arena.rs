//! The estimator arena beside the winch: the four estimators on the signals the page
//! module's loop measured (handed over per frame, see [`power_assist_web_common::tap`]), drawn over
//! the true force, with their live errors.

use super::*;
use power_assist_i18n::tr;

/// The palette slot of each estimator's curve: eq. (5) keeps the "detected" colour of the
/// force plot.
pub(crate) const COLOURS: [usize; 4] = [2, 1, 5, 3];

/// What the bank was built from: a change rebuilds it (and restarts the estimates).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Design {
    pub(crate) hats: Identified,
    pub(crate) sensors: SensorParams,
    pub(crate) source: TorqueSource,
    pub(crate) settings: est::EstimatorSettings,
    pub(crate) rest_band_rad_s: f64,
    pub(crate) drum_radius_m: f64,
}

impl Design {
    /// The design for the page's settings, validated as the main module's loop is.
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
    pub(crate) bank: Bank,
    pub(crate) design: Design,
    /// (t, true T_o, estimates), every [`PLOT_DECIMATION`]-th period.
    pub(crate) history: VecDeque<(f64, f64, [f64; 4])>,
    /// The last period's time: a feed that goes back in time is a new run.
    pub(crate) last_t_s: f64,
    pub(crate) shown: [bool; 4],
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

impl Arena {
    /// [`Arena::feed`], its refusal a message.
    pub(crate) fn feed_rows(&mut self, rows: &[f64], from_s: f64) -> Result<(), String> {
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
    pub(crate) fn chart(&self, from_s: f64, to_s: f64) -> Chart {
        let r = self.design.drum_radius_m;
        let h = &self.history;
        let mut series: Vec<Series> = EstimatorKind::ALL
            .iter()
            .enumerate()
            .rev()
            .filter(|(k, _)| self.shown[*k])
            .map(|(k, kind)| Series {
                label: power_assist_web_common::model_text::estimator_name(kind.id()),
                points: h.iter().map(|(t, _, e)| (*t, e[k] / r)).collect(),
                style: Style::Truth(COLOURS[k]),
            })
            .collect();
        series.push(Series {
            label: tr("chart.true-force-weight"),
            points: h.iter().map(|(t, truth, _)| (*t, truth / r)).collect(),
            style: Style::Theory,
        });
        Chart {
            title: tr("chart.four-estimates"),
            x_label: "t (s)".into(),
            y_label: tr("chart.force-axis"),
            x_range: Some((from_s, to_s)),
            y_range: None,
            min_span: 0.2,
            series,
        }
    }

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
