//! The hand on a scene: a pointer pulls through a spring whose anchor follows the pointer
//! smoothly, the same on the winch and on the arm.

/// The pointer's spring: stiff enough to feel direct, soft enough to stay stable at α = 0.85.
pub const POINTER_STIFFNESS_N_PER_M: f64 = 300.0;
/// The pointer spring's damping.
pub const POINTER_DAMPING_N_S_PER_M: f64 = 20.0;
/// Time constant of the smoothing of the pointer's anchor.
pub const ANCHOR_SMOOTHING_S: f64 = 0.05;
/// The anchor is re-smoothed every slice of this length within a frame (2 ms, 8 periods).
pub const ANCHOR_SLICE_S: f64 = 0.002;
/// The pointer's anchor as the hand moves it: pointer events arrive unevenly and in whole
/// pixels, so the anchor follows the pointer through a first-order lag of
/// [`ANCHOR_SMOOTHING_S`], as a hand would, and each event does not kick the spring and its
/// damper. Takes the last (position, velocity) and returns the new ones.
pub fn smooth_anchor<V>(prev: Option<(V, V)>, target: V, dt_s: f64) -> (V, V)
where
    V: Copy
        + std::ops::Add<Output = V>
        + std::ops::Sub<Output = V>
        + std::ops::Mul<f64, Output = V>,
{
    match prev {
        Some((p, _)) if dt_s > 0.0 => {
            let pos = p + (target - p) * (1.0 - (-dt_s / ANCHOR_SMOOTHING_S).exp());
            (pos, (pos - p) * (1.0 / dt_s))
        }
        Some(p) => p,
        None => (target, target * 0.0),
    }
}

/// The pointer's target at `fraction` (0 to 1) of a frame: a straight line from the last
/// frame's target `from` to this frame's `to` (`to` itself on the frame a grip starts).
/// Pointer events move the target once a frame; a step there made the smoothed anchor's
/// velocity, and the damper's force with it, a 60 Hz sawtooth of 1 N peak to peak in a
/// steady 0.15 m/s pull, whose trough (0.03 N for a mean of 0.52 N) the readout showed.
/// The price is one frame of latency.
pub fn frame_target<V>(from: Option<V>, to: V, fraction: f64) -> V
where
    V: Copy
        + std::ops::Add<Output = V>
        + std::ops::Sub<Output = V>
        + std::ops::Mul<f64, Output = V>,
{
    from.map_or(to, |f| f + (to - f) * fraction.clamp(0.0, 1.0))
}
