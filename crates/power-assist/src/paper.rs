//! The paper's numbers, each once, with the section, table or figure it comes from.
//!
//! Sec. 4.1 and Table 1 describe the 1-DOF direct-drive winch; Sec. 4.2-4.5 report the
//! rates that the tests and the `reproduce` report compare against. The paper's text lost
//! dots in recovery (docs/equations.md): the velocity and acceleration names below use
//! the corrected reading (eq. 24 is a rate θ̈, eq. 25 a velocity θ̇).

/// Sec. 4.1: winch drum radius r.
pub const DRUM_RADIUS_M: f64 = 1.0e-2;
/// Sec. 4.1: main weight M, "equivalent to the mass of the arm".
pub const MAIN_MASS_KG: f64 = 1.0;
/// Sec. 4.2: auxiliary weight m, whose gravity is the step manual force.
pub const AUX_MASS_KG: f64 = 0.1;
/// Table 1: peak torque T_p.
pub const PEAK_TORQUE_NM: f64 = 1.11;
/// Table 1: peak current I_p.
pub const PEAK_CURRENT_A: f64 = 9.8;
/// Table 1: torque sensitivity K_t.
pub const TORQUE_CONSTANT_NM_PER_A: f64 = 0.113;
/// Sec. 4.1: "secondary Butterworth filter, 10 Hz".
pub const FILTER_CUTOFF_HZ: f64 = 10.0;
/// Sec. 4.2: "The A/D converter is saturated by the tacho-generator output at 66 rad/s".
pub const AD_VELOCITY_LIMIT_RAD_S: f64 = 66.0;
/// Sec. 4.1: "The sampling interval was approximately 0.26 ms".
pub const CONTROL_PERIOD_S: f64 = 0.26e-3;
/// Sec. 2.4: brush friction "consumes approximately 7-8% of the motor rated torque".
pub const BRUSH_FRICTION_FRACTION: (f64, f64) = (0.07, 0.08);
/// Standard gravity; the paper does not state g.
pub const STANDARD_GRAVITY_M_S2: f64 = 9.81;

/// Fig. 7(a), Sec. 4.2: initial rate θ̈(t=0) with α = β = 0, γ = δ = 1.
pub const FIG7A_INITIAL_RATE_RAD_S2: f64 = 61.0;
/// Fig. 7(a), Sec. 4.2: convergent velocity θ̇(t→∞) with α = β = 0, γ = δ = 1.
pub const FIG7A_FINAL_VELOCITY_RAD_S: f64 = 28.0;
/// Fig. 7(b), Sec. 4.2: initial rate with α = 0, β = 0.5, γ = δ = 1.
pub const FIG7B_INITIAL_RATE_RAD_S2: f64 = 61.0;
/// Fig. 7(b), Sec. 4.2: convergent velocity with α = 0, β = 0.5, γ = δ = 1.
pub const FIG7B_FINAL_VELOCITY_RAD_S: f64 = 58.0;
/// Fig. 7(c), Sec. 4.2: constant acceleration with α = 0, β = γ = δ = 1.
pub const FIG7C_RATE_RAD_S2: f64 = 58.0;
/// Fig. 7(c), Sec. 4.2: the recorded velocity saturates at the A/D limit.
pub const FIG7C_SATURATION_VELOCITY_RAD_S: f64 = AD_VELOCITY_LIMIT_RAD_S;
/// Fig. 7(d), Sec. 4.2: initial rate with α = 0.5, β = γ = δ = 1.
pub const FIG7D_INITIAL_RATE_RAD_S2: f64 = 107.0;
/// Sec. 4.3: the weight first falls at this constant velocity, then assistance starts.
pub const FIG8_INITIAL_VELOCITY_RAD_S: f64 = 60.0;
/// Sec. 4.4: with β = 1 "the angular velocity does not attenuate": the change is zero.
pub const FIG8_BETA1_VELOCITY_CHANGE_RAD_S: f64 = 0.0;
/// Sec. 4.4: "Even when α is changed within the range ~0 to 0.8, the same result".
pub const FIG8_BETA1_ALPHA_MAX: f64 = 0.8;
/// Sec. 4.2: with only gravity compensated the weight does not move.
pub const GRAVITY_ONLY_FINAL_VELOCITY_RAD_S: f64 = 0.0;
/// Fig. 9(a), (b): α with "a very large overshoot".
pub const FIG9_ALPHA_OVERSHOOT: f64 = 0.85;
/// Fig. 9(c), (d): α with oscillation.
pub const FIG9_ALPHA_HUNTING: f64 = 0.92;
/// Sec. 4.4: "The limit value at which the oscillation takes place is α = 0.9-0.95".
pub const HUNTING_ALPHA_RANGE: (f64, f64) = (0.90, 0.95);
/// Sec. 4.4: "the oscillating frequency is 0.7-1.3 Hz".
pub const HUNTING_FREQUENCY_RANGE_HZ: (f64, f64) = (0.7, 1.3);
/// Sec. 4.5: stable manual handling "up to α = 0.85".
pub const HANDLING_ALPHA: f64 = 0.85;
/// Sec. 4.5: "the main weight can be easily stopped, with β = 0.8".
pub const HANDLING_BETA: f64 = 0.8;

/// Midpoint of a reported range, the value a table shows in the "paper" column.
pub fn midpoint(range: (f64, f64)) -> f64 {
    0.5 * (range.0 + range.1)
}
