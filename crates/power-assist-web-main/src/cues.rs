//! The physics cues under the winch: what the student's run shows that a sentence can
//! explain (a wobbling force, a reading nobody makes, hunting), measured from the recent history.

use super::*;
use power_assist_i18n::{text_key, tr};

/// A hand force beyond this, either way, counts as a side of a wobble (noise and rounding
/// stay far below it: ±0.1 N with nobody touching).
const WOBBLE_N: f64 = 0.3;

/// A detected force beyond this on average with nobody touching is worth a cue (the
/// converters' noise averages to a few hundredths of a newton; a 50 % wrong F̂_c reads
/// about 0.5 N).
const GHOST_N: f64 = 0.3;

/// The wobble's cue: a 1 mm jump of the pointer's target gives at once 20 N·s/m × 1 mm over
/// the anchor's 50 ms smoothing, 0.4 N, falling to the spring's 300 N/m × 1 mm = 0.3 N.
const WOBBLE_CUE: &str = text_key("cue.wobble");

/// Ringing is called hunting only with this much inertia compensation and no hand on the
/// weight (a jerky drag rings too, for other reasons); Fig. 9's is at 0.85 and above.
const HUNTING_CUE_ALPHA: f64 = 0.8;

impl Lab {
    /// The cue for what the physics is doing that a student would not expect, or empty: the
    /// page shows it beside the weight and announces it.
    pub(crate) fn cue(&self) -> String {
        tr(self.cue_key())
    }

    /// The key of [`Lab::cue`]'s text in the catalogs, or `""` for none.
    pub(crate) fn cue_key(&self) -> &'static str {
        let s = self.lp.sample();
        let p = self.lp.params();
        let hand_n = self.hand_n(s);
        let moving = s.omega_meas_rad_s.abs() > 0.5;
        let (alpha, beta) = match p.law {
            power_assist::assist::AssistLaw::Variable(c) => (c.alpha, c.beta),
            _ => (0.0, 0.0),
        };
        if s.velocity_saturated {
            text_key("cue.velocity-saturated")
        } else if s.current_saturated {
            text_key("cue.current-saturated")
        } else if self.lp.contact() == power_assist::plant::Contact::AtFloor {
            // The floor holds the weight, and the detector's model has no floor: it reads the
            // floor's push as a hand (-8.6 N with nobody touching, motor off).
            text_key("cue.floor")
        } else if alpha >= HUNTING_CUE_ALPHA && self.grip == Grip::Free && self.hunting_now() {
            text_key("cue.hunting")
        } else if beta >= 1.0 && moving {
            text_key("cue.runaway")
        } else if s.at_rest && hand_n.abs() > 0.05 && s.detected_manual_torque_nm == 0.0 {
            text_key("cue.blind-spot")
        } else if matches!(self.grip, Grip::Pointer { .. }) && self.wobbling(hand_n) {
            WOBBLE_CUE
        } else if self.grip == Grip::Free && self.ghost_reading() {
            text_key("cue.ghost")
        } else if self.run == Run::Free
            && (self.recording.is_empty() || (self.grip == Grip::Free && !self.ever_held))
        {
            text_key("cue.invite")
        } else {
            ""
        }
    }

    /// The hand's force changed sign at least twice in the last second of a drag (each time
    /// beyond [`WOBBLE_N`]): the spring between the pointer and the weight turns the pointer's
    /// uneven steps into force. `hand_n` is the force now, which the history may not hold yet.
    pub(crate) fn wobbling(&self, hand_n: f64) -> bool {
        let forces = self.recent(1.0).map(|s| self.hand_n(s)).chain([hand_n]);
        let mut side = 0.0_f64;
        let mut flips = 0;
        for f in forces.filter(|f| f.abs() > WOBBLE_N) {
            if side != 0.0 && f.signum() != side {
                flips += 1;
            }
            side = f.signum();
        }
        flips >= 2
    }

    /// Nobody has touched the weight for the last half second, yet the detector read more
    /// than [`GHOST_N`] on average: the error of eq. 5's model (a wrong hat; a floor is cued
    /// before this) reads as a hand.
    pub(crate) fn ghost_reading(&self) -> bool {
        let p = self.lp.params();
        let (r, aux) = (p.winch.drum_radius_m, p.winch.aux_weight_torque_nm());
        let (mut n, mut sum, mut touched) = (0.0, 0.0, false);
        for s in self.recent(0.5) {
            touched |= self.hand_n(s).abs() > 0.05;
            // The detector sees the auxiliary weight's pull as the paper's operator: taken out,
            // as `hand_n` takes it out of the true force (Fig. 7(a)'s 0.98 N, the weight's own
            // pull read right, was cued as a ghost).
            sum += (s.detected_manual_torque_nm - aux) / r;
            n += 1.0;
        }
        !touched && n >= 10.0 && (sum / n).abs() > GHOST_N
    }

    /// The recorded velocity reverses at least 4 times by more than 2 rad/s in the last 2 s:
    /// the Fig. 9 criterion of visible ringing.
    pub(crate) fn hunting_now(&self) -> bool {
        let tail: Vec<Sample> = self.recent(2.0).copied().collect();
        ex::ringing(&tail).is_some()
    }

    /// The plots' history over the last `seconds` of the run: what the cues read.
    pub(crate) fn recent(&self, seconds: f64) -> impl Iterator<Item = &Sample> + '_ {
        let from = self.time_s() - seconds;
        self.history.iter().filter(move |s| s.t_s >= from)
    }

    /// A sample's force at the hand (N, the auxiliary weight's pull taken out).
    pub(crate) fn hand_n(&self, s: &Sample) -> f64 {
        let p = self.lp.params();
        (s.manual_torque_nm - p.winch.aux_weight_torque_nm()) / p.winch.drum_radius_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tests::pull_down;

    /// The cues that explain what a student saw without a reason: a force that wobbles and
    /// flips sign in a pull (this one: its number), and a detected force with nobody touching.
    #[test]
    fn a_pointer_jump_of_1_mm_is_about_0_4_n() {
        // The wobble's number: the weight held by static friction, the pointer's target
        // jumps 1 mm; the hand's force rises by about 0.4 N (the damper through the
        // anchor's smoothing), then settles at the spring's 0.3 N.
        assert!(tr(WOBBLE_CUE).contains("about 0.4 N"));
        // (γ = 0: the Coulomb compensation would help the weight break away.)
        let held = Settings {
            gamma: 0.0,
            ..Settings::default()
        };
        let mut lab = Lab::build(held).unwrap();
        let start = lab.lp.plant().depth_m();
        let r = lab.lp.params().winch.drum_radius_m;
        lab.grip = Grip::Pointer {
            anchor_depth_m: start,
        };
        lab.advance(0.5).map_err(|_| ()).unwrap();
        let before = lab.lp.sample().manual_torque_nm / r;
        lab.grip = Grip::Pointer {
            anchor_depth_m: start + 1e-3,
        };
        let mut peak = 0.0_f64;
        for _ in 0..30 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            peak = peak.max(lab.lp.sample().manual_torque_nm / r - before);
        }
        let settled = lab.lp.sample().manual_torque_nm / r - before;
        assert!(lab.lp.sample().at_rest, "static friction holds the weight");
        assert!((0.3..0.5).contains(&peak), "{peak}");
        assert!(
            (settled - POINTER_STIFFNESS_N_PER_M * 1e-3).abs() < 0.02,
            "{settled}"
        );
    }

    /// The wobble's cue shows in an uneven drag, not in a smooth one.
    #[test]
    fn an_uneven_drag_wobbles_and_a_smooth_one_does_not() {
        // A pointer drawn down at 0.2 m/s with ±5 mm of unevenness each frame (a real
        // mouse's steps): the hand's force flips sign, and the cue says why.
        let mut lab = Lab::build(Settings::default()).unwrap();
        let start = lab.lp.plant().depth_m();
        let mut seed = 12_345_u64;
        let mut wobbled = 0;
        for k in 0..120_u32 {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let uneven = ((seed >> 33) as f64 / 2_f64.powi(31) - 0.5) * 0.01;
            lab.grip = Grip::Pointer {
                anchor_depth_m: start + 0.2 * f64::from(k) / 60.0 + uneven,
            };
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            wobbled += usize::from(lab.cue_key() == WOBBLE_CUE);
        }
        assert!(wobbled > 30, "{wobbled} of 120 frames");
        // The same pull, smooth: no wobble (the force rises and settles, never flips).
        let mut lab = Lab::build(Settings::default()).unwrap();
        let mut cues = Vec::new();
        let start = lab.lp.plant().depth_m();
        for k in 0..120_u32 {
            lab.grip = Grip::Pointer {
                anchor_depth_m: start + 0.2 * f64::from(k) / 60.0,
            };
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            cues.push(lab.cue_key());
        }
        assert!(!cues.contains(&WOBBLE_CUE), "{cues:?}");
    }

    /// A detected force with nobody touching: on the floor, and with a wrong F̂_c.
    #[test]
    fn a_reading_nobody_makes_is_cued() {
        // The motor off, the weight let fall to the floor: the floor holds it, the detector
        // has no floor in its model and reads the weight's 9.81 N less the 1.18 N static
        // friction may carry (at rest it reports the least hand that fits), -8.63 N, with
        // nobody touching; the cue says so.
        let s = Settings {
            law: "off".into(),
            ..Settings::default()
        };
        let mut lab = Lab::build(s).unwrap();
        for _ in 0..(15 * 60) {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
        }
        assert_eq!(lab.lp.contact(), power_assist::plant::Contact::AtFloor);
        let r = lab.lp.params().winch.drum_radius_m;
        let detected_n = lab.lp.sample().detected_manual_torque_nm / r;
        assert!(
            (detected_n + 8.63).abs() < 0.4,
            "{detected_n}: the current monitor's noise is ±0.13 N"
        );
        assert!(
            lab.cue().contains("takes the floor's push for a hand"),
            "{}",
            lab.cue()
        );
        // A wrong F̂_c (the wrong-hats lesson) with nobody touching after a push: the
        // weight moves under the wrong γ and the detector reads a force no hand makes.
        let mut lab = Lab::build(Settings::default()).unwrap();
        lab.start_lesson_text("wrong-hats").unwrap();
        pull_down(&mut lab, 0.2, 30);
        lab.release();
        let mut ghost = 0;
        let mut ghost_n = 0.0;
        for _ in 0..120 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            ghost += usize::from(lab.cue().starts_with("nobody is touching it"));
            let r = lab.lp.params().winch.drum_radius_m;
            // (F̂_c − F_c) / r: the law's extra push is what the detector reads.
            ghost_n = lab.lp.sample().detected_manual_torque_nm / r;
        }
        assert!(ghost > 30, "{ghost} of 120 frames: {}", lab.cue());
        assert!((ghost_n - 0.49).abs() < 0.25, "{ghost_n}");
    }

    /// The defect: the ghost cue compared the detected force, the auxiliary weight's pull in
    /// it, with nobody's hand, and a Fig. 7(a) run (0.98 N detected: the 0.1 kg weight, read
    /// right) said "nobody is touching it: the detector takes its model's error for a hand".
    #[test]
    fn the_auxiliary_weight_read_right_is_no_ghost() {
        let mut lab = Lab::build(Settings::preset("fig7a").unwrap()).unwrap();
        for _ in 0..120 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            assert!(
                !lab.cue().starts_with("nobody is touching it"),
                "{}",
                lab.cue()
            );
        }
    }
}
