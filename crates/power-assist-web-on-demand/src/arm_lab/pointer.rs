//! The hand on the arm: the pointer's springy link to any point of either link, the keys'
//! force at the tip, and the post.

use super::*;

#[wasm_bindgen]
impl ArmLab {
    /// Places the post just below the middle of link 1 at the current pose.
    pub fn place_post(&mut self) {
        let q = self.lp.plant().state().q;
        let l1 = self.arm().params().links[0].length_m;
        let mid = self.arm().point(&q, 0, 0.5 * l1);
        let normal = Vector2::new(q[0].sin(), -q[0].cos());
        self.post = Some((mid + normal * 0.06, 0.02));
    }

    /// Removes the post.
    pub fn remove_post(&mut self) {
        self.post = None;
    }

    /// Grabs (or drags) at a canvas position in CSS px. Returns whether a link was within
    /// reach: a grab far from every link is refused (false), a drag moves the anchor.
    pub fn grab_at(&mut self, x_px: f64, y_px: f64) -> Result<bool, JsError> {
        if !x_px.is_finite() || !y_px.is_finite() {
            return Err(js("x_px and y_px must be finite numbers"));
        }
        let w = self.to_world(x_px, y_px);
        if let Grip::Pointer {
            link, s_m, offset, ..
        } = self.grip
        {
            self.grip = Grip::Pointer {
                link,
                s_m,
                anchor: w - offset,
                offset,
            };
            return Ok(true);
        }
        let q = self.lp.plant().state().q;
        let pts = self.arm().joint_positions(&q);
        let mut best: Option<(f64, usize, f64)> = None;
        for l in 0..self.arm().joints() {
            let (a, b) = (self.px(pts[l]), self.px(pts[l + 1]));
            let (t, d) = hit::nearest_on_segment((x_px, y_px), a, b);
            if best.is_none_or(|(bd, ..)| d < bd) {
                best = Some((d, l, t));
            }
        }
        match best {
            Some((d, link, t)) if d <= hit::GRAB_RADIUS_PX => {
                let s_m = t * self.arm().params().links[link].length_m;
                let p = self.arm().point(&q, link, s_m);
                self.grip = Grip::Pointer {
                    link,
                    s_m,
                    anchor: p,
                    offset: w - p,
                };
                self.anchor_prev = None;
                Ok(true)
            }
            _ => Ok(false),
        }
    }

    /// Pushes the tip with the keyboard force (N) along (dx, dy), each −1, 0 or 1.
    pub fn push_key(&mut self, dx: f64, dy: f64, force_n: f64) -> Result<(), JsError> {
        if ![dx, dy].iter().all(|v| [-1.0, 0.0, 1.0].contains(v)) {
            return Err(js(format!(
                "dx and dy must each be -1, 0 or 1, got {}, {}",
                power_assist::error::number(dx),
                power_assist::error::number(dy)
            )));
        }
        power_assist::params::ARM_KEY_FORCE
            .check(force_n)
            .map_err(js)?;
        let f = force_n;
        self.grip = Grip::Key {
            force: Vector2::new(dx, dy) * f,
        };
        Ok(())
    }

    /// Lets go.
    pub fn release(&mut self) {
        self.grip = Grip::Free;
        self.anchor_prev = None;
        self.target_from = None;
        self.free_since_s = self.history.back().map_or(0.0, |s| s.t_s);
    }
}

impl ArmLab {
    /// The loads for the next `dt_s`, which ends at `fraction` of the frame: the hand
    /// (pointer spring or key force) and the post.
    pub(crate) fn loads(&mut self, dt_s: f64, fraction: f64) -> Vec<Load> {
        let mut loads = Vec::with_capacity(2);
        match self.grip {
            Grip::Free => {}
            Grip::Pointer {
                link, s_m, anchor, ..
            } => {
                let target = frame_target(self.target_from, anchor, fraction);
                let (anchor, v) = smooth_anchor(self.anchor_prev, target, dt_s);
                self.anchor_prev = Some((anchor, v));
                loads.push(Load::Spring {
                    link,
                    s_m,
                    anchor,
                    anchor_velocity: Vector2::new(v.x.clamp(-5.0, 5.0), v.y.clamp(-5.0, 5.0)),
                    stiffness_n_per_m: POINTER_STIFFNESS_N_PER_M,
                    damping_n_s_per_m: POINTER_DAMPING_N_S_PER_M,
                });
            }
            Grip::Key { force } => loads.push(Load::Force {
                link: 1,
                s_m: self.arm().params().links[1].length_m,
                force_n: force,
            }),
        }
        if let Some((centre, radius)) = self.post {
            loads.push(Load::Obstacle {
                centre,
                radius_m: radius,
                stiffness_n_per_m: 2.0e4,
                damping_n_s_per_m: 100.0,
            });
        }
        loads
    }

    pub(crate) fn to_world(&self, x_px: f64, y_px: f64) -> Vector2<f64> {
        let (k, ox, oy) = self.scale;
        Vector2::new((x_px - ox) / k, (oy - y_px) / k)
    }
}
