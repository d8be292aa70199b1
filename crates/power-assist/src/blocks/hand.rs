//! The operator's hand as a load on the weight or the arm's tip: a mass with a
//! spring-damper towards a target motion (Sec. 4.5's manual handling, the arm's guiding).

/// The operator's hand in Sec. 4.5's manual handling: a mass carried with the weight and a
/// spring-damper pulling it towards a target motion. The controller does not know the hand:
/// its Ĵ is the rig's identified inertia, so the hand's mass lowers the effective α.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandModel {
    /// Hand and forearm mass moving with the weight (assumption: 1.0 kg; human hand
    /// impedance studies, e.g. Tsuji et al. 1995, report endpoint inertia of 0.5-2 kg).
    pub mass_kg: f64,
    /// Arm endpoint stiffness (assumption: 300 N/m, mid-range of the 200-800 N/m reported for
    /// maintained posture in the same studies).
    pub stiffness_n_per_m: f64,
    /// Arm endpoint damping (assumption: 20 N s/m, mid-range of the 10-30 N s/m reported).
    pub damping_n_s_per_m: f64,
    /// Stroke of each move (0.2 m, keeping the speed under the A/D's 66 rad/s).
    pub stroke_m: f64,
    /// Duration of each move (1 s, minimum jerk).
    pub move_s: f64,
    /// Pause after each move: the operator holds the weight still at the end (2 s, long
    /// enough to see ringing on stopping at the filter mode's 1-1.5 Hz).
    pub hold_s: f64,
    /// Down-and-up cycles.
    pub cycles: u32,
}

/// The stated range of human hand impedance the handling results are shown over (the same
/// studies): mass, stiffness and damping, low and high.
pub const HAND_MASS_RANGE_KG: (f64, f64) = (0.5, 2.0);
/// Endpoint stiffness range.
pub const HAND_STIFFNESS_RANGE_N_PER_M: (f64, f64) = (200.0, 800.0);
/// Endpoint damping range.
pub const HAND_DAMPING_RANGE_N_S_PER_M: (f64, f64) = (10.0, 30.0);

impl Default for HandModel {
    fn default() -> Self {
        Self {
            mass_kg: 1.0,
            stiffness_n_per_m: 300.0,
            damping_n_s_per_m: 20.0,
            stroke_m: 0.2,
            move_s: 1.0,
            hold_s: 2.0,
            cycles: 2,
        }
    }
}

impl HandModel {
    /// Target depth offset and velocity at `t_s`: minimum-jerk moves down, hold, up, hold.
    pub fn target(&self, t_s: f64) -> (f64, f64) {
        let (p, v, _) = self.target_moving(t_s);
        (p, v)
    }

    /// [`HandModel::target`] and [`HandModel::moving`] from one remainder of the time: the
    /// same values to the bit (t mod (2 T) less T is t mod T there, exactly), a remainder less
    /// per control period of the handling runs.
    pub fn target_moving(&self, t_s: f64) -> (f64, f64, bool) {
        let cycle = 2.0 * (self.move_s + self.hold_s);
        let tc = remainder(t_s, cycle);
        let mj = |u: f64| {
            let u = u.clamp(0.0, 1.0);
            (
                10.0 * u.powi(3) - 15.0 * u.powi(4) + 6.0 * u.powi(5),
                (30.0 * u.powi(2) - 60.0 * u.powi(3) + 30.0 * u.powi(4)) / self.move_s,
            )
        };
        let half = self.move_s + self.hold_s;
        let (p, v, moving) = if tc < half {
            let (p, v) = mj(tc / self.move_s);
            (p, v, tc < self.move_s)
        } else {
            let (p, v) = mj((tc - half) / self.move_s);
            (1.0 - p, -v, tc - half < self.move_s)
        };
        (p * self.stroke_m, v * self.stroke_m, moving)
    }

    /// Whether the target is moving at `t_s` (inside a move, not a hold).
    pub fn moving(&self, t_s: f64) -> bool {
        self.target_moving(t_s).2
    }

    /// Total duration of the handling task.
    pub fn duration_s(&self) -> f64 {
        f64::from(self.cycles) * 2.0 * (self.move_s + self.hold_s)
    }
}

/// `t.rem_euclid(cycle)` to the bit, without the remainder's call (a loop over the bits,
/// a twentieth of a handling run) in the first two cycles: there it is t or t − cycle, which
/// is exact (Sterbenz: cycle ≤ t < 2 cycle).
fn remainder(t: f64, cycle: f64) -> f64 {
    if (0.0..cycle).contains(&t) {
        t
    } else if (cycle..2.0 * cycle).contains(&t) {
        t - cycle
    } else {
        t.rem_euclid(cycle)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_remainder_is_rem_euclid_to_the_bit() {
        let p = 2.6e-4;
        for cycle in [6.0, 4.0, 2.0 * (0.7 + 1.3), 2.0 * (0.35 + 1.05), 0.1] {
            for k in 0..100_000 {
                let t = f64::from(k) * p;
                assert_eq!(
                    remainder(t, cycle).to_bits(),
                    t.rem_euclid(cycle).to_bits(),
                    "{t} {cycle}"
                );
            }
            for t in [
                0.0,
                -0.0,
                cycle,
                2.0 * cycle,
                cycle.next_down(),
                (2.0 * cycle).next_down(),
                -1.0,
            ] {
                assert_eq!(
                    remainder(t, cycle).to_bits(),
                    t.rem_euclid(cycle).to_bits(),
                    "{t} {cycle}"
                );
            }
        }
    }

    #[test]
    fn one_remainder_gives_the_target_and_whether_it_moves() {
        // Every control period of three tasks, one with durations that are not round numbers.
        let odd = HandModel {
            move_s: 0.7,
            hold_s: 1.3,
            ..HandModel::default()
        };
        for hand in [HandModel::default(), odd] {
            let period = 2.6e-4;
            let steps = (hand.duration_s() / period).round() as usize;
            for k in 0..steps {
                let t = k as f64 * period;
                let (p, v, moving) = hand.target_moving(t);
                // Its definition: within a move of the half cycle.
                assert_eq!(
                    moving,
                    t.rem_euclid(hand.move_s + hand.hold_s) < hand.move_s,
                    "{t}"
                );
                assert_eq!((p, v), hand.target(t));
            }
        }
    }
}
