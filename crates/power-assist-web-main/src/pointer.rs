//! The hand on the weight: the pointer's springy link (a grab keeps its offset) and the
//! push keys, turned into the hand force of each slice.

use super::*;

#[wasm_bindgen]
impl Lab {
    /// The pointer at a canvas point (CSS px from the scene's top left): grabs the weight if
    /// it lands on it (or drags it, while held) and says whether it holds. The point grabbed
    /// keeps its offset from the cord's end, so grabbing does not pull.
    pub fn grab_at(&mut self, x_px: f64, y_px: f64) -> Result<bool, JsError> {
        if !x_px.is_finite() || !y_px.is_finite() {
            return Err(js("x_px and y_px must be finite numbers"));
        }
        let at = self.camera.depth_at(y_px);
        if !matches!(self.grip, Grip::Pointer { .. }) {
            let depth = self.lp.plant().depth_m();
            let (top, bottom) = self.camera.weight_span(depth);
            if !hit::grabs((x_px, y_px), top, bottom) {
                return Ok(false);
            }
            self.grab_offset_m = at - depth;
        }
        self.grip = Grip::Pointer {
            anchor_depth_m: at - self.grab_offset_m,
        };
        self.ever_held = true;
        Ok(true)
    }

    /// Pushes with the keyboard force: `direction` +1 down, −1 up.
    pub fn push_key(&mut self, direction: f64) -> Result<(), JsError> {
        if direction != 1.0 && direction != -1.0 {
            return Err(js(format!(
                "direction must be 1 (down) or -1 (up), got {}",
                power_assist::error::number(direction)
            )));
        }
        self.grip = Grip::Key {
            force_n: direction * self.settings.key_force_n,
        };
        self.ever_held = true;
        Ok(())
    }

    /// Lets go.
    pub fn release(&mut self) {
        self.grip = Grip::Free;
        self.anchor_prev = None;
        self.target_from = None;
    }
}

impl Lab {
    /// The hand for the next `dt_s`, which ends at `fraction` of the frame.
    pub(crate) fn hand(&mut self, dt_s: f64, fraction: f64) -> Hand {
        let r = self.lp.params().winch.drum_radius_m;
        match self.grip {
            Grip::Free => Hand::Free,
            Grip::Key { force_n } => Hand::Torque {
                torque_nm: force_n * r,
            },
            Grip::Pointer { anchor_depth_m } => {
                let target = frame_target(self.target_from, anchor_depth_m, fraction);
                let (pos, v) = smooth_anchor(self.anchor_prev, target, dt_s);
                self.anchor_prev = Some((pos, v));
                let anchor_depth_m = pos;
                Hand::Spring {
                    anchor_depth_m,
                    anchor_velocity_m_s: v.clamp(-5.0, 5.0),
                    stiffness_n_per_m: POINTER_STIFFNESS_N_PER_M,
                    damping_n_s_per_m: POINTER_DAMPING_N_S_PER_M,
                }
            }
        }
    }
}
