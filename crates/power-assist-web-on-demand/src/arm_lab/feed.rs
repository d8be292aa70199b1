//! The arm's momentum observer for the Estimators panel, owned and fed inside the module: the
//! arm's loop keeps every control period's signals while it is on, and each frame's advance
//! steps the observer through them.

use super::*;
use crate::arm::{ArmArena, Design};

#[wasm_bindgen]
impl ArmLab {
    /// Switches the momentum observer on (from zero, on the detector's identified arm and the
    /// settings' K) or off (its curve and values gone). Refused by name if the arm cannot
    /// carry it; then nothing changes.
    pub fn set_observer(&mut self, on: bool) -> Result<(), JsError> {
        if !on {
            self.observer = None;
            self.tap = None;
            return Ok(());
        }
        if self.observer.is_none() {
            self.observer = Some(ArmArena::new(self.observer_design()).map_err(js)?);
            self.tap = Some(Vec::new());
        }
        Ok(())
    }

    /// The observer's live values per joint over the plots' window, in N·m, as JSON
    /// `{"joints": [{"joint", "eq6_rms_error", "momentum_rms_error", "true_now", "eq6_now",
    /// "momentum_now"}]}`; `{"joints": []}` while it is off.
    pub fn observer_live_json(&self) -> String {
        self.observer.as_ref().map_or_else(
            || serde_json::json!({ "joints": [] }).to_string(),
            ArmArena::live_json,
        )
    }
}

impl ArmLab {
    /// What the observer is built on: the detector's identified arm (eq. 6's hats), the
    /// control period and the gain K of the settings.
    pub(crate) fn observer_design(&self) -> Design {
        Design {
            arm: self.lp.hat_arm().params().clone(),
            period_s: self.lp.params().sensors.control_period_s,
            momentum_gain_per_s: self.settings.momentum_gain_per_s,
        }
    }

    /// Steps the observer through the periods since the last frame (following the settings'
    /// K first) and forgets what left the plots' window.
    pub(crate) fn feed_observer(&mut self) -> Result<(), String> {
        // Off, nothing to do: the design (a copy of the arm's description) is not made each
        // frame for nothing.
        if self.observer.is_none() {
            return Ok(());
        }
        let design = self.observer_design();
        let from_s = self.window().0;
        let rows = self.tap.as_mut().map(std::mem::take).unwrap_or_default();
        let Some(a) = self.observer.as_mut() else {
            return Ok(());
        };
        a.follow(&design)?;
        a.feed_rows(&rows, from_s)
    }

    /// The observer's curve for the joint plots, (t, r₁, r₂) triples; empty while it is off.
    pub(crate) fn observer_curve(&self) -> Vec<f64> {
        self.observer
            .as_ref()
            .map(ArmArena::curve)
            .unwrap_or_default()
    }
}
