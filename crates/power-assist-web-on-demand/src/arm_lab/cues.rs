//! The cues under the arm: a bump on the post and the swing after a release, each held
//! long enough to read ([`CUE_HOLD_S`]).

use super::*;
use power_assist_i18n::{text_key, tr};

/// A detected torque this far from the true one (N·m, at either joint) is worth a cue: the
/// detector's noise at rest is a few hundredths.
pub(crate) const ARM_SPIKE_NM: f64 = 0.5;

/// A cue stays this long (of the model's time) after its cause was last seen, while the
/// hand stays off the arm. Shown only while the cause lasts, a bump's cue was on screen for
/// about 0.35 s, and a ringing arm's swing cue came and went with each swing: no one can read
/// a sentence in that time, a screen reader announced it again each time, and on a phone each
/// of its two or three lines pushed what is below it (a lesson's result) up and down by
/// 42 px under the student's eyes.
pub(crate) const CUE_HOLD_S: f64 = 3.0;

/// The cue of a bump on the post (see [`ArmLab::cue_cause`]).
pub(crate) const BUMP_CUE: &str = text_key("cue.arm-bump");

/// The cue of the arm swinging on after a release (see [`ArmLab::cue_cause`]).
pub(crate) const SWING_CUE: &str = text_key("cue.arm-swing");

/// The cue of the arm pulled out straight under the virtual manipulator, its elbow swaying
/// (see [`ArmLab::straight_sway`]).
pub(crate) const STRAIGHT_CUE: &str = text_key("cue.arm-straight");

/// The arm counts as pulled out straight while its elbow stays within this of straight (rad):
/// |sin q₂| < 0.34, where the sway's stiffness is the hand's tension alone.
const STRAIGHT_Q2_RAD: f64 = 0.35;

#[wasm_bindgen]
impl ArmLab {
    /// Every cue the arm can show: the page keeps room for the longest from the start, so that
    /// a cue's first appearance moves nothing below it (a lesson's result on a phone).
    pub fn cue_texts() -> Vec<String> {
        [BUMP_CUE, SWING_CUE, STRAIGHT_CUE].map(tr).to_vec()
    }
}

impl ArmLab {
    /// The cue shown, in the page's language (empty for none).
    pub(crate) fn cue(&self) -> String {
        tr(self.cue_key())
    }

    /// The catalog key of the cue shown: its cause now, or the last one seen less than
    /// [`CUE_HOLD_S`] ago with the hand off the arm since; `""` for none.
    pub(crate) fn cue_key(&self) -> &'static str {
        let cause = self.cue_cause();
        if !cause.is_empty() || !matches!(self.grip, Grip::Free) {
            return cause;
        }
        let t = self.time_s();
        match self.held_cue {
            Some((cue, seen_s))
                if seen_s <= t && t - seen_s < CUE_HOLD_S && seen_s >= self.free_since_s =>
            {
                cue
            }
            _ => "",
        }
    }

    /// What the physics is doing that a student would not expect, or empty: with nobody's
    /// hand on the arm since at least the window's start (the last 0.3 s, from the release at
    /// most), a detected torque more than [`ARM_SPIKE_NM`] from the true one at either joint.
    /// Two cases, told apart by whether the post pushes in the window:
    /// - a bump: the post's push lasts about 55 ms (a contact spring of 800 N·m/rad against
    ///   0.27 kg·m²), and the detector sees it through the 10 Hz filter on θ̈ about 25 ms late
    ///   and a fifth lower (4.9 N·m at 0.994 s against the true 6.3 N·m at 0.968 s);
    /// - a swing after a release: the arm moves on, and M̂(θ̈_f − θ̈) reads as a torque no one
    ///   applies (−4.6 N·m 20 ms after a 20 N push is let go).
    pub(crate) fn cue_cause(&self) -> &'static str {
        if self.straight_sway() {
            return STRAIGHT_CUE;
        }
        let t = self.history.back().map_or(0.0, |s| s.t_s);
        // A release later than now is from before a reset, whose clock started again.
        let from = (t - 0.3).max(if self.free_since_s > t {
            0.0
        } else {
            self.free_since_s
        });
        let window = || self.history.iter().filter(move |s| s.t_s >= from);
        let off = window()
            .flat_map(|s| (0..2).map(move |j| (s.detected[j] - s.external[j]).abs()))
            .fold(0.0, f64::max);
        let post = window().any(|s| s.external[0].abs() + s.external[1].abs() > 0.05);
        match (matches!(self.grip, Grip::Free) && off > ARM_SPIKE_NM, post) {
            (false, _) => "",
            (true, true) => BUMP_CUE,
            (true, false) => SWING_CUE,
        }
    }
}

impl ArmLab {
    /// The arm held by the hand and pulled out straight under the virtual manipulator, its
    /// elbow swaying: over the last 0.5 s the elbow stays within [`STRAIGHT_Q2_RAD`] of
    /// straight, swings more than 0.1 rad and turns back at least twice. The mechanism, which an
    /// independent model found (docs/arm.md): held straight with tension T, the elbow's
    /// sideways mode has the stiffness T (1/l₁ + 1/l₂) alone, the hand's damper barely reaches
    /// it, and the inertia compensation through the 10 Hz filter is a negative damper that
    /// needs c/k > √2 α / ((1 − α) ω_c) = 52.5 ms to be outweighed: it sways at 3-5 Hz.
    /// Plain guiding, with no inertia compensation, settles straight.
    pub(crate) fn straight_sway(&self) -> bool {
        if matches!(self.grip, Grip::Free) || self.settings.law != "virtual" {
            return false;
        }
        let t = self.history.back().map_or(0.0, |s| s.t_s);
        let q2: Vec<(f64, f64)> = self
            .history
            .iter()
            .filter(|s| s.t_s >= t - 0.5)
            .map(|s| (s.q[1], s.qd[1]))
            .collect();
        if q2.len() < 20 || q2.iter().any(|(q, _)| q.abs() >= STRAIGHT_Q2_RAD) {
            return false;
        }
        let (lo, hi) = q2
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (q, _)| {
                (lo.min(*q), hi.max(*q))
            });
        let turns = q2
            .windows(2)
            .filter(|w| w[0].1.signum() != w[1].1.signum() && w[1].1.abs() > 0.05)
            .count();
        hi - lo > 0.1 && turns >= 2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Link 1 falling onto the post with nobody touching: the detector overshoots at the
    /// bump and the cue says why; guiding untouched never shows it.
    #[test]
    fn a_bump_is_cued_and_rest_is_not() {
        let mut lab = ArmLab::build().unwrap();
        lab.load_preset_id("collision").map_err(|_| ()).unwrap();
        let mut bumped = 0;
        for _ in 0..90 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            bumped += usize::from(lab.cue().starts_with("a bump"));
        }
        assert!(bumped > 0, "no frame of the fall showed the cue");
        // The cue stays to be read, and goes once the arm rests on the post.
        lab.advance(1.0).map_err(|_| ()).unwrap();
        assert!(
            lab.cue().starts_with("a bump"),
            "gone a second after the bump"
        );
        for _ in 0..3 {
            lab.advance(1.0).map_err(|_| ()).unwrap();
        }
        assert_eq!(lab.cue(), "", "resting on the post, the detector agrees");
        let mut lab = ArmLab::build().unwrap();
        lab.load_preset_id("guiding").map_err(|_| ()).unwrap();
        for _ in 0..180 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            assert_eq!(lab.cue(), "");
        }
        // A 20 N push held 0.5 s and let go: the arm swings on, and the detector reads a
        // torque no one applies (the physicist's model: -4.6 N·m 20 ms after the release).
        // While the push is on, and in the window's samples from before the release, no cue.
        lab.push_key(1.0, 0.0, 20.0).map_err(|_| ()).unwrap();
        for _ in 0..30 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            assert_eq!(lab.cue(), "", "a hand is on the arm");
        }
        lab.release();
        let mut swung = 0;
        for _ in 0..30 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            swung += usize::from(lab.cue().starts_with("the arm swings on"));
        }
        assert!(
            swung > 0,
            "no frame after the release showed the swing's cue"
        );
    }

    /// The defect: the cue was shown only while its cause lasted. After a drag let go, the
    /// virtual manipulator's light arm rings, and the swing's cue came and went with it:
    /// unreadable, announced again each time, and on a phone each appearance pushed the
    /// lesson's result 42 px down. Shown, it stays until the arm has been quiet for
    /// CUE_HOLD_S, and a hand on the arm takes it away at once.
    #[test]
    fn a_cue_stays_to_be_read() {
        for preset in ["guiding", "guiding-virtual"] {
            let mut lab = ArmLab::build().unwrap();
            lab.load_preset_id(preset).map_err(|_| ()).unwrap();
            lab.push_key(1.0, 0.0, 20.0).map_err(|_| ()).unwrap();
            lab.advance(0.5).map_err(|_| ()).unwrap();
            lab.release();
            let shown: Vec<bool> = (0..240)
                .map(|_| {
                    lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
                    !lab.cue().is_empty()
                })
                .collect();
            let first = shown.iter().position(|&s| s).expect("the swing is cued");
            let last = shown.iter().rposition(|&s| s).unwrap();
            assert!(
                shown[first..=last].iter().all(|&s| s),
                "{preset}: the cue went and came back: {shown:?}"
            );
            assert!(
                (last - first) as f64 / 60.0 >= CUE_HOLD_S - 0.05,
                "{preset}: shown {} frames",
                last - first + 1
            );
        }
        let mut lab = ArmLab::build().unwrap();
        lab.load_preset_id("guiding").map_err(|_| ()).unwrap();
        lab.push_key(1.0, 0.0, 20.0).map_err(|_| ()).unwrap();
        lab.advance(0.5).map_err(|_| ()).unwrap();
        lab.release();
        lab.advance(0.1).map_err(|_| ()).unwrap();
        assert!(!lab.cue().is_empty());
        lab.push_key(1.0, 0.0, 1.0).map_err(|_| ()).unwrap();
        assert_eq!(lab.cue(), "", "a hand on the arm again takes the cue away");
    }
}
