//! What the Arm screen shows each frame: the readouts, the arm with its ellipses, post and
//! hand spring, and the joint plots.

use super::*;
use power_assist_i18n::{tr, trf};

/// The arm canvas's scale and where the base is drawn, `(px per m, x, y)` for a `w` × `h`
/// CSS px canvas: the base at the centre, so that the arm is on the canvas in every pose (at
/// 30 % of the height, an arm that swung up left the canvas).
pub(crate) fn layout(w: f64, h: f64) -> (f64, f64, f64) {
    (w.min(h) / VIEW_M, 0.5 * w, 0.5 * h)
}

/// The links as thick strokes and the joints as dots, through the canvas points `pts`.
pub(crate) fn draw_links(ctx: &CanvasRenderingContext2d, pts: &[(f64, f64)]) {
    ctx.set_line_cap("round");
    for (l, colour) in ["#3b5b7a", "#5a86b0"]
        .iter()
        .enumerate()
        .take(pts.len() - 1)
    {
        let (a, b) = (pts[l], pts[l + 1]);
        ctx.set_stroke_style_str(colour);
        ctx.set_line_width(14.0);
        ctx.begin_path();
        ctx.move_to(a.0, a.1);
        ctx.line_to(b.0, b.1);
        ctx.stroke();
    }
    ctx.set_fill_style_str("#222");
    for &(x, y) in &pts[..pts.len() - 1] {
        ctx.begin_path();
        let _ = ctx.arc(x, y, 6.0, 0.0, std::f64::consts::TAU);
        ctx.fill();
    }
}

#[wasm_bindgen]
impl ArmLab {
    /// What the page shows as numbers, as JSON: per joint the true external torque
    /// (`external`, Jᵀ F) and the detected T̂_oi (`detected`, eq. 6), `time_s`, `has_post`,
    /// and the tip's apparent mass in words (`apparent_mass`).
    pub fn readouts(&self) -> String {
        let s = self.lp.sample();
        let n = self.arm().joints();
        serde_json::json!({
            "time_s": self.time_s(),
            "external": s.external.as_slice()[..n].to_vec(),
            "detected": s.detected.as_slice()[..n].to_vec(),
            "has_post": self.post.is_some(),
            "apparent_mass": self.apparent_mass_text(),
            "cue": self.cue(),
        })
        .to_string()
    }

    /// Draws the arm, the post, the hand's spring and the apparent-mass ellipses; returns where
    /// the base, the middle of link 1 and the tip are drawn, `[base x, base y, link 1 x,
    /// link 1 y, tip x, tip y]` in CSS px (the page marks them on the canvas for a test's
    /// pointer).
    pub fn draw_scene(&mut self, canvas: &JsValue, dpr: f64) -> Result<Vec<f64>, JsError> {
        let dpr = pixel_ratio(dpr)?;
        let canvas = &canvas_arg(canvas, "canvas")?;
        let (w, h) = css_size(canvas, dpr, "canvas")?;
        self.scale = layout(w, h);
        let k = self.scale.0;
        let ctx = cleared(canvas, dpr, (w, h)).map_err(js)?;
        let q = self.lp.plant().state().q;
        let pts: Vec<(f64, f64)> = self
            .arm()
            .joint_positions(&q)
            .into_iter()
            .map(|p| self.px(p))
            .collect();
        let (base, tip) = (pts[0], pts[pts.len() - 1]);
        ctx.set_fill_style_str("#555");
        ctx.fill_rect(base.0 - 30.0, base.1 - 6.0, 60.0, 8.0);
        self.draw_ellipses(&ctx, tip, w);
        self.draw_post(&ctx);
        draw_links(&ctx, &pts);
        self.draw_hand_spring(&ctx, &q);
        ctx.set_fill_style_str("#333");
        ctx.set_font("14px sans-serif");
        // Wrapped to the canvas's width (a phone's, a translation's longer words), the last
        // line at the bottom.
        let legend = power_assist_web_common::wrap::wrap(&tr("arm.mass-legend"), |line| {
            ctx.measure_text(line).map_or(0.0, |m| m.width()) <= w - 16.0
        });
        let above = 17.0 * legend.len().saturating_sub(1) as f64;
        for (i, line) in legend.iter().enumerate() {
            let _ = ctx.fill_text(line, 8.0, h - 10.0 - above + 17.0 * i as f64);
        }
        // A scale: the lessons ask for drags in centimetres (a student could not tell 15 cm).
        let (x0, y0, bar) = (8.0, h - 34.0 - above, 0.1 * k);
        ctx.set_stroke_style_str("#333");
        ctx.set_line_width(2.0);
        ctx.begin_path();
        ctx.move_to(x0, y0 - 6.0);
        ctx.line_to(x0, y0);
        ctx.line_to(x0 + bar, y0);
        ctx.line_to(x0 + bar, y0 - 6.0);
        ctx.stroke();
        let _ = ctx.fill_text(&tr("arm.scale"), x0 + bar + 6.0, y0 + 4.0);
        let mid = self.px(self
            .arm()
            .point(&q, 0, 0.5 * self.arm().params().links[0].length_m));
        Ok(vec![base.0, base.1, mid.0, mid.1, tip.0, tip.1])
    }

    /// Draws the per-joint plots: true external torque and detected T̂_oi.
    pub fn draw_plots(&self, joint1: &JsValue, joint2: &JsValue, dpr: f64) -> Result<(), JsError> {
        let dpr = pixel_ratio(dpr)?;
        let joint1 = &canvas_arg(joint1, "joint1")?;
        let joint2 = &canvas_arg(joint2, "joint2")?;
        let window = self.window();
        let curve = self.observer_curve();
        for (i, canvas) in [joint1, joint2].into_iter().enumerate() {
            let observer = Series {
                label: tr("chart.observer"),
                points: curve.chunks_exact(3).map(|p| (p[0], p[1 + i])).collect(),
                style: Style::Truth(1),
            };
            let series = |label: &str, det: bool, colour: usize| Series {
                label: label.into(),
                points: self
                    .history
                    .iter()
                    .map(|s| (s.t_s, if det { s.detected[i] } else { s.external[i] }))
                    .collect(),
                style: Style::Recorded(colour),
            };
            let chart = Chart {
                title: trf!("chart.joint", [("joint", &(i + 1))]),
                x_label: "t (s)".into(),
                y_label: tr("chart.torque-axis"),
                x_range: Some(window),
                y_range: None,
                min_span: 0.01,
                series: [
                    series(&tr("chart.true-jt"), false, 0),
                    series(&tr("chart.detected-to"), true, 2),
                ]
                .into_iter()
                .chain((!observer.points.is_empty()).then_some(observer))
                .collect(),
            };
            draw_chart(canvas, &chart, dpr)?;
        }
        Ok(())
    }

    /// The plots' time axis `[from_s, to_s]`.
    pub fn plot_window(&self) -> Vec<f64> {
        let (a, b) = self.window();
        vec![a, b]
    }
}

impl ArmLab {
    /// The plots' time axis: the last [`WINDOW_S`].
    pub(crate) fn window(&self) -> (f64, f64) {
        let t = self.lp.time_s();
        ((t - WINDOW_S).max(0.0), t.max(WINDOW_S))
    }

    /// The tip's apparent mass, real and assisted, as a sentence.
    pub(crate) fn apparent_mass_text(&self) -> String {
        let (real, virt) = self.apparent_masses();
        let f = |m: ApparentMass| match m {
            ApparentMass::Ellipse {
                major_kg, minor_kg, ..
            } => {
                let kg = |m: f64| {
                    if m > 100.0 {
                        tr("arm.over-100")
                    } else {
                        trf!("arm.kg", [("kg", &power_assist_plot::sig3(m))])
                    }
                };
                trf!(
                    "arm.mass-range",
                    [("major", &kg(major_kg)), ("minor", &kg(minor_kg))]
                )
            }
            ApparentMass::Singular => tr("arm.singular"),
        };
        trf!(
            "arm.apparent-mass",
            [("real", &f(real)), ("assisted", &f(virt))]
        )
    }

    /// A point of the arm's plane on the canvas (CSS px).
    pub(crate) fn px(&self, p: Vector2<f64>) -> (f64, f64) {
        let (k, ox, oy) = self.scale;
        (ox + k * p.x, oy - k * p.y)
    }

    /// Apparent-mass ellipses at the tip: real (grey) and assisted (green), 0.1 m per kg.
    pub(crate) fn draw_ellipses(
        &self,
        ctx: &CanvasRenderingContext2d,
        tip: (f64, f64),
        width_px: f64,
    ) {
        let k = self.scale.0;
        let (real, virt) = self.apparent_masses();
        for (m, colour) in [(real, "rgba(90,90,90,0.8)"), (virt, "rgba(0,158,115,0.9)")] {
            if let ApparentMass::Ellipse {
                major_kg,
                minor_kg,
                angle_rad,
            } = m
            {
                ctx.set_stroke_style_str(colour);
                ctx.set_line_width(2.0);
                ctx.begin_path();
                let _ = ctx.ellipse(
                    tip.0,
                    tip.1,
                    (0.1 * k * major_kg).min(0.4 * width_px),
                    (0.1 * k * minor_kg).max(1.0),
                    -angle_rad,
                    0.0,
                    std::f64::consts::TAU,
                );
                ctx.stroke();
            }
        }
    }

    /// The post, where one is placed.
    pub(crate) fn draw_post(&self, ctx: &CanvasRenderingContext2d) {
        if let Some((c, r)) = self.post {
            let (cx, cy) = self.px(c);
            ctx.set_fill_style_str("#a0522d");
            ctx.begin_path();
            let _ = ctx.arc(cx, cy, r * self.scale.0, 0.0, std::f64::consts::TAU);
            ctx.fill();
        }
    }

    /// The hand's spring from the point grabbed to the pointer's smoothed anchor.
    pub(crate) fn draw_hand_spring(&self, ctx: &CanvasRenderingContext2d, q: &JointVector) {
        if let Grip::Pointer {
            link, s_m, anchor, ..
        } = self.grip
        {
            let shown = self.anchor_prev.map_or(anchor, |a| a.0);
            let (a, b) = (self.px(self.arm().point(q, link, s_m)), self.px(shown));
            ctx.set_stroke_style_str("#d55e00");
            ctx.set_line_width(2.0);
            ctx.begin_path();
            ctx.move_to(a.0, a.1);
            ctx.line_to(b.0, b.1);
            ctx.stroke();
            ctx.begin_path();
            let _ = ctx.arc(b.0, b.1, 6.0, 0.0, std::f64::consts::TAU);
            ctx.stroke();
        }
    }

    pub(crate) fn apparent_masses(&self) -> (ApparentMass, ApparentMass) {
        let q: JointVector = self.lp.plant().state().q;
        let zero = JointVector::zeros();
        let m = self.arm().dynamics(&q, &zero).mass_matrix;
        let alpha = match self.lp.params().law {
            ArmLaw::Virtual(v) => v.alpha,
            _ => [0.0; MAX_LINKS],
        };
        let keep: Vec<f64> = alpha.iter().map(|a| 1.0 - a).collect();
        let mv = self
            .arm()
            .with_scaled_links(&keep)
            .dynamics(&q, &zero)
            .mass_matrix;
        (
            self.arm().apparent_mass(&q, &m),
            self.arm().apparent_mass(&q, &mv),
        )
    }
}
