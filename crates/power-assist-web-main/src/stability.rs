//! The stability lab's numbers on the page (the dominant mode, the α limit, the ringing α)
//! and the lessons that observe them. Its drawings (the s-plane and the α-β map) are the
//! on-demand module's (`StabilityDrawing`), loaded when the lab first comes on screen; both
//! read the loop through [`power_assist_web_common::linear`].

use power_assist::experiments::Protocol;
use power_assist::stability::{alpha_limit, ringing_alpha_on, MAP_SCAN};
use power_assist_i18n::{tr, trf};
use power_assist_web_common::lessons::fixed;
use power_assist_web_common::linear::linear_of;
use wasm_bindgen::prelude::*;

use crate::{js, Lab};

#[wasm_bindgen]
impl Lab {
    /// The linear picture's numbers as JSON: `{"ok": true, "alpha", "beta", "dominant":
    /// {"frequency_hz", "damping_ratio", "real_per_s"} | null, "state" (`settles`, `rings`,
    /// `hunts`, `runs away`), "overshoot" (the step response's, a fraction), "alpha_limit",
    /// "limit_frequency_hz", "ringing_alpha", "ringing_frequency_hz", "states"}`, or
    /// `{"ok": false, "note"}` when it does not apply.
    pub fn stability_json(&self) -> Result<String, JsError> {
        let l = match linear_of(&self.settings) {
            Ok(l) => l,
            Err(note) => return Ok(serde_json::json!({"ok": false, "note": note}).to_string()),
        };
        let dominant = Some(l.dominant().map_err(js)?);
        let limit = alpha_limit(&l).map_err(js)?;
        let ringing = ringing_alpha_on(&l, Protocol::Step, MAP_SCAN).map_err(js)?;
        Ok(serde_json::json!({
            "ok": true,
            "alpha": l.alpha,
            "beta": l.beta,
            "dominant": dominant.map(|m| serde_json::json!({"frequency_hz": m.frequency_hz, "damping_ratio": m.damping_ratio, "real_per_s": m.real_per_s})),
            "state": l.state().map_err(js)?,
            "overshoot": l.step_overshoot().map_err(js)?,
            "alpha_limit": limit.map(|c| c.alpha),
            "limit_frequency_hz": limit.map(|c| c.frequency_hz),
            "ringing_alpha": ringing.map(|c| c.alpha),
            "ringing_frequency_hz": ringing.map(|c| c.frequency_hz),
            "states": l.state_names().len(),
        })
        .to_string())
    }

    /// Records, for the loop-gain lesson, what the on-demand module read of the margins of the
    /// settings of `revision` (a [`Lab::settings_revision`]; a sentence of at most 600
    /// characters). Refused otherwise.
    pub fn note_margins(&mut self, revision: u32, observation: &JsValue) -> Result<(), JsError> {
        let observation = power_assist_web_common::text_arg(observation, "observation")?;
        if observation.is_empty() || observation.chars().count() > 600 {
            return Err(js("observation must be 1 to 600 characters"));
        }
        self.margins_seen = Some((revision, observation));
        Ok(())
    }

    /// The Ĵ error of an inertia identified with the 0.1 kg auxiliary weight hung, applied to
    /// the rig without it (the report's damping test): J_with / J_without − 1.
    pub fn jhat_error_with_aux_weight() -> f64 {
        use power_assist::plant::WinchParams;
        WinchParams::with_aux_weight().inertia_kg_m2() / WinchParams::default().inertia_kg_m2()
            - 1.0
    }
}

impl Lab {
    /// The root-locus lesson: done once α has reached `alpha` under eq. (16).
    pub(crate) fn observe_locus(&self, alpha: f64) -> (bool, String) {
        let Ok(l) = linear_of(&self.settings) else {
            return (false, tr("obs.use-eq16"));
        };
        let zeta = |a: f64| l.at_alpha(a).dominant().map_or(1.0, |m| m.damping_ratio);
        let text = match l.dominant() {
            Ok(m) if m.frequency_hz > 0.0 => trf!(
                "obs.locus-swings",
                [
                    ("alpha", &format!("{:.2}", l.alpha)),
                    ("hz", &format!("{:.2}", m.frequency_hz)),
                    ("zeta", &fixed(m.damping_ratio, 2)),
                    ("zeta_half", &fixed(zeta(0.5), 2)),
                    (
                        "swing",
                        &if zeta(0.5) >= 1.0 {
                            tr("obs.no-swing")
                        } else {
                            tr("obs.a-swing")
                        },
                    ),
                ],
            ),
            _ => trf!("obs.locus-still", [("alpha", &format!("{:.2}", l.alpha))]),
        };
        let done = l.alpha >= alpha - 1e-9;
        // Not yet: what is missing ("Not yet" alone left a student at 0.91 guessing).
        let text = if done {
            text
        } else {
            trf!(
                "obs.raise-alpha",
                [("text", &text), ("alpha", &format!("{alpha:.2}"))],
            )
        };
        (done, text)
    }

    /// The loop-gain lesson: done once α has reached `alpha` under eq. (16) and the on-demand
    /// module has read the margins of these very settings (its `margin_observation`, which
    /// the page notes with [`Lab::note_margins`]: the frequency response is the on-demand
    /// module's, 8 KB the first load does not carry).
    pub(crate) fn observe_margin(&self, alpha: f64) -> (bool, String) {
        let Ok(l) = linear_of(&self.settings) else {
            return (false, tr("obs.use-eq16"));
        };
        match &self.margins_seen {
            Some((revision, text)) if *revision == self.revision => {
                (l.alpha >= alpha - 1e-9, text.clone())
            }
            _ => (false, tr("obs.margin-wait")),
        }
    }

    /// The mismatch lesson: done once the loop rings (the report's rule on the linear step
    /// response) at a frequency inside [lo, hi].
    pub(crate) fn observe_band(&self, lo_hz: f64, hi_hz: f64) -> (bool, String) {
        let Ok(l) = linear_of(&self.settings) else {
            return (false, tr("obs.use-eq16"));
        };
        let rings = l.rings(Protocol::Step).unwrap_or(false);
        match l.dominant_oscillation().ok().flatten() {
            Some(m) => {
                let inside = (lo_hz..=hi_hz).contains(&m.frequency_hz);
                let rolloff = if self.settings.rolloff_hz > 0.0 {
                    format!("{:.0} Hz", self.settings.rolloff_hz)
                } else {
                    tr("obs.rolloff-none")
                };
                let text = trf!(
                    "obs.band",
                    [
                        ("alpha", &format!("{:.2}", l.alpha)),
                        ("rolloff", &rolloff),
                        (
                            "does",
                            &if rings {
                                tr("obs.rings")
                            } else {
                                tr("obs.settles")
                            }
                        ),
                        ("hz", &format!("{:.2}", m.frequency_hz)),
                        ("zeta", &fixed(m.damping_ratio, 2)),
                        ("lo", &lo_hz),
                        ("hi", &hi_hz),
                    ],
                );
                (rings && inside, text)
            }
            None => (false, tr("obs.no-pair")),
        }
    }
}
