//! What the page shows each frame: the readouts, the winch scene, the plots and the
//! equations with the values the controller used.

use super::*;
use power_assist_i18n::tr;

#[wasm_bindgen]
impl Lab {
    /// What the page shows as numbers, as JSON: `time_s`, `velocity_rad_s` (the A/D's),
    /// `true_velocity_rad_s`, `manual_torque_nm` (true T_o, hand plus auxiliary weight),
    /// `detected_torque_nm` (T̂_o, eq. 5), `motor_torque_nm` (K_t I), `depth_m`, `holding`,
    /// `status` (saturations and limits, empty when none applies), `cue` (what the physics does
    /// that a student would not expect, or how to start; empty when nothing), `weight_x`/`weight_y` (the
    /// weight's centre on the scene, CSS px), `px_per_m` and `drum_radius_m` (force at the
    /// hand = torque / r).
    pub fn readouts(&self) -> String {
        let s = self.lp.sample();
        let depth = self.lp.plant().depth_m();
        let (x, y) = self.camera.weight_centre(depth);
        serde_json::json!({
            "time_s": self.time_s(),
            "velocity_rad_s": s.omega_meas_rad_s,
            "true_velocity_rad_s": s.omega_rad_s,
            "manual_torque_nm": s.manual_torque_nm,
            "detected_torque_nm": s.detected_manual_torque_nm,
            "motor_torque_nm": s.motor_torque_nm,
            "depth_m": depth,
            "holding": self.grip != Grip::Free,
            "status": self.status(),
            "cue": self.cue(),
            "weight_x": x,
            "weight_y": y,
            "px_per_m": self.camera.px_per_m,
            "drum_radius_m": self.lp.params().winch.drum_radius_m,
        })
        .to_string()
    }

    /// Draws the winch; returns where the weight's centre is drawn, `[x, y]` in CSS px (the
    /// page marks it on the canvas for a test's pointer).
    pub fn draw_scene(&mut self, canvas: &JsValue, dpr: f64) -> Result<Vec<f64>, JsError> {
        let dpr = pixel_ratio(dpr)?;
        let canvas = &canvas_arg(canvas, "canvas")?;
        let (w, h) = css_size(canvas, dpr, "canvas")?;
        if self.camera.width_px != w || self.camera.height_px != h {
            let top = self.camera.top_m;
            self.camera = Camera {
                top_m: top,
                ..Camera::new(w, h)
            };
        }
        let p = self.lp.params().winch;
        let depth = self.lp.plant().depth_m();
        // The view holds still while the pointer holds the weight: the pointer's depth is read
        // through the camera, and a camera that followed would drag the anchor along with it.
        if !matches!(self.grip, Grip::Pointer { .. }) {
            self.camera.follow(depth, p.travel_m);
        }
        let s = self.lp.sample();
        let r = p.drum_radius_m;
        let state = SceneState {
            depth_m: depth,
            theta_rad: self.lp.plant().state().theta_rad,
            travel_m: p.travel_m,
            aux: p.aux_mass_kg > 0.0,
            manual_force_n: s.manual_torque_nm / r,
            detected_force_n: s.detected_manual_torque_nm / r,
            anchor_depth_m: match self.grip {
                Grip::Pointer { anchor_depth_m } => Some(anchor_depth_m),
                _ => None,
            },
            cue: self.cue(),
        };
        scene::draw(canvas, &self.camera, &state, dpr).map_err(js)?;
        let (x, y) = self.camera.weight_centre(depth);
        Ok(vec![x, y])
    }

    /// Draws the four live plots (velocity, acceleration, manual torque, motor torque); a null
    /// in place of a canvas skips that plot.
    pub fn draw_plots(
        &self,
        velocity: &JsValue,
        acceleration: &JsValue,
        manual: &JsValue,
        motor: &JsValue,
        dpr: f64,
    ) -> Result<(), JsError> {
        let dpr = pixel_ratio(dpr)?;
        // A plot the page does not show (the Intro hides three) is passed as null: skipped.
        let arg = |v: &JsValue, name: &str| -> Result<Option<HtmlCanvasElement>, JsError> {
            if v.is_null() || v.is_undefined() {
                Ok(None)
            } else {
                canvas_arg(v, name).map(Some)
            }
        };
        let velocity = &arg(velocity, "velocity")?;
        let acceleration = &arg(acceleration, "acceleration")?;
        let manual = &arg(manual, "manual")?;
        let motor = &arg(motor, "motor")?;
        for (canvas, chart) in [
            (velocity, self.velocity_chart()),
            (
                acceleration,
                self.simple_chart(
                    (&tr("chart.acceleration"), "θ̈ (rad/s²)"),
                    |s| s.accel_filtered_rad_s2,
                    2,
                    10.0,
                ),
            ),
            (manual, self.manual_chart()),
            (
                motor,
                self.simple_chart(
                    (&tr("chart.motor"), "T_m (mN·m)"),
                    |s| 1e3 * s.motor_torque_nm,
                    3,
                    1.0,
                ),
            ),
        ] {
            if let Some(canvas) = canvas {
                draw_chart(canvas, &chart, dpr)?;
            }
        }
        Ok(())
    }

    /// The active law and the detector as MathML with the live numbers.
    pub fn equations_mathml(&self) -> String {
        let (h, s) = (self.lp.hats(), self.lp.sample());
        format!(
            "{}{}",
            equations::law_mathml(&self.lp.params().law, h, s),
            equations::detector_mathml(h, s)
        )
    }
}

impl Lab {
    /// The plots' time axis: a preset's whole protocol from t = 0, or a rolling window in
    /// free play.
    pub(crate) fn window(&self) -> (f64, f64) {
        if let (Some(sc), Run::Protocol { .. } | Run::Done) = (&self.scenario, self.run) {
            return (0.0, sc.duration_s);
        }
        let t = self.time_s();
        ((t - PLOT_WINDOW_S).max(0.0), t.max(PLOT_WINDOW_S))
    }

    pub(crate) fn series(&self, label: &str, f: impl Fn(&Sample) -> f64, style: Style) -> Series {
        Series {
            label: label.into(),
            points: self.history.iter().map(|s| (s.t_s, f(s))).collect(),
            style,
        }
    }

    pub(crate) fn velocity_chart(&self) -> Chart {
        let mut series = vec![
            self.series(
                &tr("chart.recorded"),
                |s| s.omega_meas_rad_s,
                Style::Recorded(0),
            ),
            self.series(&tr("chart.true"), |s| s.omega_rad_s, Style::Truth(1)),
        ];
        if let Some(sc) = &self.scenario {
            let (t0, t1) = self.window();
            // Clipped to the data's range: no theory ahead of the record.
            let t_end = self.history.back().map_or(0.0, |s| s.t_s);
            let pts: Vec<(f64, f64)> = (0..=200)
                .map(|i| t0 + (t1 - t0) * f64::from(i) / 200.0)
                .filter(|t| *t <= t_end)
                .filter_map(|t| sc.theory_velocity(t).map(|v| (t, v)))
                .collect();
            series.push(Series {
                label: tr("chart.theory"),
                points: pts,
                style: Style::Theory,
            });
        }
        Chart {
            title: tr("chart.velocity"),
            x_label: "t (s)".into(),
            y_label: "θ̇ (rad/s)".into(),
            x_range: Some(self.window()),
            y_range: None,
            min_span: 2.0,
            series,
        }
    }

    /// The manual force at the hand (N at the cord: T_o / r), true and detected.
    pub(crate) fn manual_chart(&self) -> Chart {
        let r = self.lp.params().winch.drum_radius_m;
        Chart {
            title: tr("chart.force"),
            x_label: "t (s)".into(),
            y_label: tr("chart.force-axis"),
            x_range: Some(self.window()),
            y_range: None,
            min_span: 0.2,
            series: vec![
                self.series(
                    &tr("chart.true-force"),
                    |s| s.manual_torque_nm / r,
                    Style::Recorded(0),
                ),
                self.series(
                    &tr("chart.detected-force"),
                    |s| s.detected_manual_torque_nm / r,
                    Style::Recorded(2),
                ),
            ],
        }
    }

    pub(crate) fn simple_chart(
        &self,
        (title, y): (&str, &str),
        f: impl Fn(&Sample) -> f64,
        colour: usize,
        min_span: f64,
    ) -> Chart {
        Chart {
            title: title.into(),
            x_label: "t (s)".into(),
            y_label: y.into(),
            x_range: Some(self.window()),
            y_range: None,
            min_span,
            series: vec![self.series("", f, Style::Recorded(colour))],
        }
    }
}
