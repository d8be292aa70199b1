//! The internal sensors and the I/O of Sec. 2.4 and Sec. 4.1 (Fig. 6): tacho-generator,
//! analogue differentiator, A/D converter, the 10 Hz 2nd-order Butterworth low-pass, D/A
//! converter and the current-controlled servo amplifier.
//!
//! The analogue parts (tacho, differentiator) run at the plant's fine step; the converters
//! and the digital filter run once per control period.

pub use super::noise::Noise;
use crate::error::{check_positive, check_range, ParamError};
use crate::paper;
use crate::params;

/// Parameters of the whole sensor and actuator chain. `Default` is Sec. 4.1's rig.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorParams {
    /// Ideal sensors: no filter, no quantisation, no sensor saturation, exact θ̈ from the plant
    /// (the servo amplifier keeps its current limit; α must stay below J/Ĵ, see
    /// `LoopParams::validate`).
    pub ideal: bool,
    /// Low-pass cut-off (Sec. 4.1: 10 Hz).
    pub cutoff_hz: f64,
    /// Tacho-generator ripple amplitude as a fraction of the velocity (0 = none).
    pub tacho_ripple_fraction: f64,
    /// Ripple cycles per drum revolution (hardware assumption: 32, a commutator tacho).
    pub tacho_ripple_cycles_per_rev: f64,
    /// Standard deviation of the electrical noise on the velocity A/D channel.
    pub velocity_noise_rad_s: f64,
    /// Standard deviation of the electrical noise on the acceleration A/D channel.
    pub accel_noise_rad_s2: f64,
    /// Seed of the noise generator: the same seed gives the same run, native or wasm.
    pub noise_seed: u64,
    /// Time constant of the analogue differentiator's roll-off (hardware assumption: 1 ms,
    /// a bandwidth of 160 Hz, well above the 10 Hz filter).
    pub differentiator_time_constant_s: f64,
    /// Gain of the analogue differentiator relative to nominal (1 = exact; a documented
    /// mismatch knob for Fig. 9's hunting, docs/modelling.md).
    pub differentiator_gain: f64,
    /// A second, first-order roll-off of the differentiator ([`params::DIFF_ROLLOFF_HZ`];
    /// 0 = none, the default).
    pub differentiator_rolloff_hz: f64,
    /// Order of the Butterworth low-pass on every channel: 2 (Sec. 4.1) or 4
    /// ([`params::FILTER_ORDER`]).
    pub filter_order: u32,
    /// Computation delay in control periods ([`params::DELAY_SAMPLES`]; 0 = none).
    pub delay_samples: u32,
    /// A/D velocity range ±limit (Sec. 4.2: saturates at 66 rad/s).
    pub velocity_limit_rad_s: f64,
    /// A/D acceleration range ± (hardware assumption: 1000 rad/s², about 10× Fig. 7(d)'s rate).
    pub accel_limit_rad_s2: f64,
    /// A/D and D/A resolution (hardware assumption: 12 bits, typical of a PC9801 converter board).
    pub converter_bits: u32,
    /// D/A output range ±10 V (hardware assumption).
    pub dac_limit_v: f64,
    /// Offset of the D/A output, in steps of its resolution (LSB). A converter is trimmed to
    /// within ±½ LSB; the report runs ±½ to give a steady state that sits on one D/A level
    /// its quantisation band (default 0).
    pub dac_offset_lsb: f64,
    /// Peak current ripple of the PWM servo amplifier, as its current monitor sees it.
    ///
    /// Hardware assumption (Sec. 2.4: "it is necessary to cut high frequency when the current is
    /// controlled in a PWM method"): ΔI ≈ V_bus / (4 L f_pwm) ≈ 24 V / (4 · 2 mH · 20 kHz)
    /// = 0.15 A peak-to-peak, so 0.075 A peak. The motor itself averages it (its mechanical
    /// time constant is seconds), so only the monitor reading carries it.
    pub pwm_ripple_a: f64,
    /// PWM switching frequency (hardware assumption: 20 kHz, above hearing).
    pub pwm_frequency_hz: f64,
    /// Standard deviation of the switching noise on the current monitor.
    ///
    /// Hardware assumption: 0.05 A RMS (0.5 % of the 9.8 A range), spikes at the switching
    /// edges picked up by the monitor's shunt amplifier.
    pub current_noise_a: f64,
    /// Servo amplifier transconductance K_a (hardware assumption: 1 A/V, so 9.8 V gives 9.8 A).
    pub amplifier_gain_a_per_v: f64,
    /// Servo amplifier current limit (Table 1: peak current 9.8 A).
    pub current_limit_a: f64,
    /// Motor torque constant K_t (Table 1: 0.113 N m/A).
    pub torque_constant_nm_per_a: f64,
    /// Control (sampling) period (Sec. 4.1: about 0.26 ms).
    pub control_period_s: f64,
    /// Plant sub-steps per control period (the plant is integrated at this finer step).
    pub substeps: u32,
}

impl Default for SensorParams {
    fn default() -> Self {
        Self {
            ideal: false,
            cutoff_hz: paper::FILTER_CUTOFF_HZ,
            tacho_ripple_fraction: 0.0,
            tacho_ripple_cycles_per_rev: 32.0,
            velocity_noise_rad_s: 0.0,
            accel_noise_rad_s2: 0.0,
            noise_seed: 1,
            differentiator_time_constant_s: 1.0e-3,
            differentiator_gain: 1.0,
            differentiator_rolloff_hz: 0.0,
            filter_order: 2,
            delay_samples: 0,
            velocity_limit_rad_s: paper::AD_VELOCITY_LIMIT_RAD_S,
            accel_limit_rad_s2: 1000.0,
            converter_bits: 12,
            dac_limit_v: 10.0,
            dac_offset_lsb: 0.0,
            pwm_ripple_a: 0.075,
            pwm_frequency_hz: 20.0e3,
            current_noise_a: 0.05,
            amplifier_gain_a_per_v: 1.0,
            current_limit_a: paper::PEAK_CURRENT_A,
            torque_constant_nm_per_a: paper::TORQUE_CONSTANT_NM_PER_A,
            control_period_s: paper::CONTROL_PERIOD_S,
            substeps: 4,
        }
    }
}

impl SensorParams {
    /// The low-pass's delay at low frequency, the sum of its sections' d / ω_c (a section
    /// ω_c² / (s² + d ω_c s + ω_c²) delays a slow signal by d / ω_c): 22.5 ms for Sec. 4.1's
    /// 10 Hz 2nd-order Butterworth, 41.6 ms for the 4th-order one; 0 with ideal sensors.
    pub fn filter_delay_s(&self) -> f64 {
        if self.ideal {
            return 0.0;
        }
        let d: f64 = if self.filter_order == 4 {
            BUTTERWORTH4_DAMPING.iter().sum()
        } else {
            std::f64::consts::SQRT_2
        };
        d / (std::f64::consts::TAU * self.cutoff_hz)
    }

    /// Ideal sensors, everything else as `Default`.
    pub fn ideal() -> Self {
        Self {
            ideal: true,
            ..Self::default()
        }
    }

    /// Validates every field once.
    #[expect(
        clippy::too_many_lines,
        reason = "a table: one range check per field, in the struct's order"
    )]
    pub fn validate(&self) -> Result<(), ParamError> {
        params::CUTOFF_HZ.check(self.cutoff_hz)?;
        params::TACHO_RIPPLE.check(self.tacho_ripple_fraction)?;
        check_range(
            "tacho_ripple_cycles_per_rev",
            self.tacho_ripple_cycles_per_rev,
            1.0,
            1000.0,
        )?;
        params::VELOCITY_NOISE.check(self.velocity_noise_rad_s)?;
        params::ACCEL_NOISE.check(self.accel_noise_rad_s2)?;
        check_range(
            "differentiator_time_constant_s",
            self.differentiator_time_constant_s,
            1e-5,
            0.1,
        )?;
        check_range("differentiator_gain", self.differentiator_gain, 0.5, 1.5)?;
        params::DIFF_ROLLOFF_HZ.check(self.differentiator_rolloff_hz)?;
        if self.differentiator_rolloff_hz > 0.0 && self.differentiator_rolloff_hz < 1.0 {
            return Err(ParamError::Choice {
                name: params::DIFF_ROLLOFF_HZ.name,
                valid: "0 (none) or in [1, 50] Hz",
                got: self.differentiator_rolloff_hz,
            });
        }
        if self.filter_order != 2 && self.filter_order != 4 {
            return Err(ParamError::Choice {
                name: params::FILTER_ORDER.name,
                valid: "2 or 4",
                got: f64::from(self.filter_order),
            });
        }
        params::DELAY_SAMPLES.check(f64::from(self.delay_samples))?;
        check_positive("velocity_limit_rad_s", self.velocity_limit_rad_s)?;
        check_positive("accel_limit_rad_s2", self.accel_limit_rad_s2)?;
        if !(4..=24).contains(&self.converter_bits) {
            return Err(ParamError::OutOfRange {
                name: "converter_bits",
                min: 4.0,
                max: 24.0,
                got: f64::from(self.converter_bits),
            });
        }
        check_positive("dac_limit_v", self.dac_limit_v)?;
        check_range("dac_offset_lsb", self.dac_offset_lsb, -0.5, 0.5)?;
        check_range("pwm_ripple_a", self.pwm_ripple_a, 0.0, 2.0)?;
        check_range("pwm_frequency_hz", self.pwm_frequency_hz, 1.0e3, 200.0e3)?;
        check_range("current_noise_a", self.current_noise_a, 0.0, 1.0)?;
        check_range(
            "amplifier_gain_a_per_v",
            self.amplifier_gain_a_per_v,
            0.01,
            100.0,
        )?;
        check_range("current_limit_a", self.current_limit_a, 0.01, 100.0)?;
        check_range(
            "torque_constant_nm_per_a",
            self.torque_constant_nm_per_a,
            1e-3,
            10.0,
        )?;
        check_range("control_period_s", self.control_period_s, 1e-5, 0.01)?;
        if !(1..=64).contains(&self.substeps) {
            return Err(ParamError::OutOfRange {
                name: "substeps",
                min: 1.0,
                max: 64.0,
                got: f64::from(self.substeps),
            });
        }
        if 2.0 * self.cutoff_hz * self.control_period_s >= 0.5 {
            return Err(ParamError::Inconsistent {
                rule: "cutoff_hz must stay below a quarter of the sampling rate",
            });
        }
        Ok(())
    }
}

/// Tacho-generator: a voltage proportional to θ̇ (scaled here to rad/s), with optional ripple.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tacho {
    ripple_fraction: f64,
    cycles_per_rad: f64,
}

impl Tacho {
    /// A tacho with the chain's ripple settings.
    pub fn new(p: &SensorParams) -> Self {
        Self {
            ripple_fraction: p.tacho_ripple_fraction,
            cycles_per_rad: p.tacho_ripple_cycles_per_rev / std::f64::consts::TAU,
        }
    }

    /// Output at angle θ and velocity θ̇ (memoryless, so no state and no `step`).
    pub fn output(&self, theta_rad: f64, omega_rad_s: f64) -> f64 {
        if self.ripple_fraction == 0.0 {
            return omega_rad_s;
        }
        let phase = std::f64::consts::TAU * self.cycles_per_rad * theta_rad;
        omega_rad_s * (1.0 + self.ripple_fraction * phase.sin())
    }
}

/// Analogue differentiator of Sec. 4.1: s·k / (τ s + 1), fed by the tacho.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Differentiator {
    time_constant_s: f64,
    gain: f64,
    lagged: f64,
    last_input: f64,
    /// (dt, e^(−dt/τ)) of the last step: the fine step is constant, so the exponential is cached.
    decay_cache: (f64, f64),
    /// The bits of a lag that the cached decay maps onto itself at rest (x d rounds back to
    /// x), or `u64::MAX` for none known yet (see [`Differentiator::hold`]).
    rest_fixed_bits: u64,
    /// The optional second roll-off: its time constant (0 = none), its output and its
    /// cached decay over the fine step.
    rolloff_s: f64,
    rolled: f64,
    rolloff_decay: f64,
}

impl Differentiator {
    /// A differentiator with the chain's time constant and gain.
    pub fn new(p: &SensorParams) -> Self {
        Self {
            time_constant_s: p.differentiator_time_constant_s,
            gain: p.differentiator_gain,
            lagged: 0.0,
            last_input: 0.0,
            decay_cache: (0.0, 1.0),
            rest_fixed_bits: u64::MAX,
            rolloff_s: if p.differentiator_rolloff_hz > 0.0 {
                1.0 / (std::f64::consts::TAU * p.differentiator_rolloff_hz)
            } else {
                0.0
            },
            rolled: 0.0,
            rolloff_decay: 1.0,
        }
    }

    /// Sets the internal state as if the input had been `input` for ever.
    pub fn reset_to(&mut self, input: f64) {
        self.lagged = input;
        self.last_input = input;
        self.rolled = 0.0;
    }

    /// Advances by `dt_s` with the input moving linearly from the last one to `input` (exact
    /// for a ramp, so a constant slope comes out at exactly k × slope); returns k (u − x) / τ.
    pub fn step(&mut self, input: f64, dt_s: f64) -> f64 {
        self.advance(input, dt_s);
        self.output(input)
    }

    /// `steps` steps of `dt_s` with the input held at `input` (the weight at rest): as many
    /// [`Differentiator::step`]s, without the output each computes.
    pub fn hold(&mut self, input: f64, dt_s: f64, steps: u32) {
        let zero = |x: f64| x.to_bits() == 0;
        if zero(input) && zero(self.last_input) && self.rolloff_s == 0.0 && dt_s > 0.0 {
            // At rest with no ripple the input is +0 and so was the last: then each step's
            // x ← u − (0 + (u − x − 0) d) is x ← x d exactly (the signs of −x and of its
            // product with d are each other's), and +0 where that product is a zero. One
            // multiplication a step instead of four operations in a chain.
            let decay = self.decay(dt_s);
            // The lag does not decay to +0: about 0.7 s into a rest it is a few units of the
            // smallest subnormal, k 2^−1074 with k ≤ 7, which x d (d = 0.94 for the 1 ms
            // differentiator's 65 µs sub-step) rounds back to itself. From there every step
            // gives the same bits, so a lag once seen to map onto itself skips its steps: 9 in
            // 10 of a map cell's periods at rest, and each subnormal product is slow.
            if self.lagged.to_bits() == self.rest_fixed_bits {
                return;
            }
            for _ in 0..steps {
                let x = self.lagged * decay;
                let x = if x == 0.0 { 0.0 } else { x };
                if x.to_bits() == self.lagged.to_bits() {
                    self.rest_fixed_bits = x.to_bits();
                    return;
                }
                self.lagged = x;
            }
            return;
        }
        for _ in 0..steps {
            self.advance(input, dt_s);
        }
    }

    /// e^(−h/τ) over a fine step of `dt_s`, from the cache.
    fn decay(&mut self, dt_s: f64) -> f64 {
        if self.decay_cache.0 != dt_s {
            self.cache_decay(dt_s);
        }
        self.decay_cache.1
    }

    /// The decays over a new fine step. Out of line and cold: inlined, the wasm build
    /// computed the exponential on every step and kept it only on a change (the intrinsic may
    /// be speculated), about 8 % of a map cell's time in the stability lab's workers.
    #[cold]
    #[inline(never)]
    fn cache_decay(&mut self, dt_s: f64) {
        self.decay_cache = (dt_s, (-dt_s / self.time_constant_s).exp());
        // A fixed point of the old decay need not be one of the new.
        self.rest_fixed_bits = u64::MAX;
        if self.rolloff_s > 0.0 {
            self.rolloff_decay = (-dt_s / self.rolloff_s).exp();
        }
    }

    /// [`Differentiator::step`]'s advance of the state.
    #[inline]
    fn advance(&mut self, input: f64, dt_s: f64) {
        if dt_s > 0.0 {
            let tau = self.time_constant_s;
            // A held input (the weight at rest) skips the division: 0 / h × τ is that zero,
            // its sign included, so the result is the same to the bit.
            let du = input - self.last_input;
            let slope_tau = if du == 0.0 { du } else { du / dt_s * tau };
            let decay = self.decay(dt_s);
            // e = u − x obeys e' = du/dt − e/τ: e(h) = s τ + (e(0) − s τ) e^(−h/τ).
            let e0 = self.last_input - self.lagged;
            self.lagged = input - (slope_tau + (e0 - slope_tau) * decay);
            if self.rolloff_s > 0.0 {
                // The roll-off follows the first stage's output, held over the fine step (its
                // time constant is 100 times the step or more).
                let d = self.unrolled(input);
                self.rolled = d + (self.rolled - d) * self.rolloff_decay;
            }
        }
        self.last_input = input;
    }

    /// A whole control period of sub-steps at once (`crate::winch::period`): the input moved
    /// from the last one to `input_end` along the plant's exponential, Δ₀ (the plant's
    /// `delta0`) from where it ends, and `lag_decay`, `lag_gain` are the period map's. Without
    /// a roll-off only ([`SensorChain::follows_by_period`]).
    pub fn advance_period(&mut self, input_end: f64, delta0: f64, lag_decay: f64, lag_gain: f64) {
        let e0 = self.last_input - self.lagged;
        self.lagged = input_end - (lag_decay * e0 + lag_gain * delta0);
        self.last_input = input_end;
    }

    fn unrolled(&self, input: f64) -> f64 {
        self.gain * (input - self.lagged) / self.time_constant_s
    }

    /// Output for `input` without advancing time (with a roll-off: its state, which moves
    /// only as time advances).
    pub fn output(&self, input: f64) -> f64 {
        if self.rolloff_s > 0.0 {
            self.rolled
        } else {
            self.unrolled(input)
        }
    }
}

/// Converter (A/D or D/A): saturates at ±limit, then rounds to the nearest of 2^bits levels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Converter {
    limit: f64,
    lsb: f64,
    inv_lsb: f64,
}

/// 1.5 × 2^52: adding and subtracting it rounds an f64 below 2^51 to the nearest integer
/// (ties to even) without a libm call.
const ROUNDING_MAGIC: f64 = 6_755_399_441_055_744.0;

impl Converter {
    /// A converter spanning ±`limit` with `bits` bits (validated: 4 to 24).
    pub fn new(limit: f64, bits: u32) -> Self {
        let lsb = 2.0 * limit / f64::from(1u32 << bits.min(31));
        Self {
            limit,
            lsb,
            inv_lsb: 1.0 / lsb,
        }
    }

    /// One step of the converter's resolution (0 for an ideal converter).
    pub fn lsb(&self) -> f64 {
        self.lsb
    }

    /// An ideal converter: no saturation, no quantisation.
    pub fn ideal() -> Self {
        Self {
            limit: f64::INFINITY,
            lsb: 0.0,
            inv_lsb: 0.0,
        }
    }

    /// The converted value. NaN converts to 0.
    pub fn convert(&self, x: f64) -> f64 {
        if x.is_nan() {
            return 0.0;
        }
        let clamped = x.clamp(-self.limit, self.limit);
        if self.lsb > 0.0 {
            // |clamped / lsb| ≤ 2^(bits−1) ≤ 2^23, far below the 2^51 the trick needs.
            ((clamped * self.inv_lsb + ROUNDING_MAGIC) - ROUNDING_MAGIC) * self.lsb
        } else {
            clamped
        }
    }

    /// Whether `x` is at or beyond the saturation limit.
    pub fn saturates(&self, x: f64) -> bool {
        x.abs() >= self.limit
    }
}

/// 2nd-order Butterworth low-pass (Sec. 4.1), discretised by Tustin without prewarping,
/// in transposed direct form II.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowPass {
    b: [f64; 3],
    a: [f64; 2],
    s: [f64; 2],
    bypass: bool,
}

impl LowPass {
    /// A filter with cut-off `cutoff_hz` sampled every `period_s`; `bypass` passes the input.
    pub fn new(cutoff_hz: f64, period_s: f64, bypass: bool) -> Self {
        Self::section(cutoff_hz, period_s, std::f64::consts::SQRT_2, bypass)
    }

    /// One 2nd-order section s² + d ω_c s + ω_c² (d = 1/Q; √2 is the 2nd-order Butterworth).
    pub fn section(cutoff_hz: f64, period_s: f64, damping: f64, bypass: bool) -> Self {
        let wc = std::f64::consts::TAU * cutoff_hz;
        let c = 2.0 / period_s;
        let k = damping * wc * c;
        let a0 = c * c + k + wc * wc;
        let b0 = wc * wc / a0;
        Self {
            b: [b0, 2.0 * b0, b0],
            a: [
                (2.0 * wc * wc - 2.0 * c * c) / a0,
                (c * c - k + wc * wc) / a0,
            ],
            s: [0.0; 2],
            bypass,
        }
    }

    /// Sets the state as if the input had been `input` for ever (output = input).
    pub fn reset_to(&mut self, input: f64) {
        self.s = [(1.0 - self.b[0]) * input, (self.b[2] - self.a[1]) * input];
    }

    /// Advances one sample.
    pub fn step(&mut self, input: f64) -> f64 {
        if self.bypass {
            return input;
        }
        let y = self.b[0] * input + self.s[0];
        self.s[0] = self.b[1] * input - self.a[0] * y + self.s[1];
        self.s[1] = self.b[2] * input - self.a[1] * y;
        y
    }
}

/// The damping factors d = 1/Q of a 4th-order Butterworth's two sections: 2 cos(π/8) and
/// 2 cos(3π/8).
pub const BUTTERWORTH4_DAMPING: [f64; 2] = [1.847_759_065_022_573_5, 0.765_366_864_730_179_6];

/// The low-pass of one channel: the 2nd-order Butterworth of Sec. 4.1, or a 4th-order one as
/// two sections in cascade.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Filter {
    sections: [LowPass; 2],
    fourth_order: bool,
}

impl Filter {
    /// The filter of `p` (order, cut-off, period; ideal sensors bypass it).
    pub fn new(p: &SensorParams) -> Self {
        if p.filter_order == 4 {
            let sec = |d: f64| LowPass::section(p.cutoff_hz, p.control_period_s, d, p.ideal);
            Self {
                sections: [sec(BUTTERWORTH4_DAMPING[0]), sec(BUTTERWORTH4_DAMPING[1])],
                fourth_order: true,
            }
        } else {
            let lp = LowPass::new(p.cutoff_hz, p.control_period_s, p.ideal);
            Self {
                sections: [lp, lp],
                fourth_order: false,
            }
        }
    }

    /// Sets the state as if the input had been `input` for ever.
    pub fn reset_to(&mut self, input: f64) {
        for s in &mut self.sections {
            s.reset_to(input);
        }
    }

    /// Advances one sample.
    pub fn step(&mut self, input: f64) -> f64 {
        let y = self.sections[0].step(input);
        if self.fourth_order {
            self.sections[1].step(y)
        } else {
            y
        }
    }
}

/// Current-controlled servo amplifier (Sec. 2.4, eq. 10): I = K_a V_in, limited to ±I_peak.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoAmplifier {
    gain_a_per_v: f64,
    limit_a: f64,
}

impl ServoAmplifier {
    /// An amplifier of transconductance `gain_a_per_v` limited at ±`limit_a` (infinite: none).
    pub fn new(gain_a_per_v: f64, limit_a: f64) -> Self {
        Self {
            gain_a_per_v,
            limit_a,
        }
    }

    /// Output current for input voltage `v_in` (saturates at the current limit).
    pub fn current_a(&self, v_in: f64) -> f64 {
        (self.gain_a_per_v * v_in).clamp(-self.limit_a, self.limit_a)
    }
}

/// The motor and amplifier limit one chain drives: the winch's from [`SensorParams`], each
/// arm joint's from its link.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuator {
    /// Motor torque constant K_t.
    pub torque_constant_nm_per_a: f64,
    /// Servo amplifier current limit.
    pub current_limit_a: f64,
}

impl Actuator {
    /// The winch's motor and amplifier (Table 1).
    pub fn of(p: &SensorParams) -> Self {
        Self {
            torque_constant_nm_per_a: p.torque_constant_nm_per_a,
            current_limit_a: p.current_limit_a,
        }
    }
}

/// What the A/D converters deliver at one sample, before the low-pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Readings {
    /// The tacho's output (rad/s), before the converter.
    pub tacho_v: f64,
    /// Velocity through its A/D.
    pub omega_ad: f64,
    /// The differentiator's acceleration through its A/D.
    pub accel_ad: f64,
    /// The current monitor through its A/D.
    pub current_ad: f64,
}

/// What the computer uses after the 10 Hz low-pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Filtered {
    /// Filtered θ̇.
    pub omega_rad_s: f64,
    /// Filtered θ̈.
    pub accel_rad_s2: f64,
    /// Filtered motor torque T̂_m.
    pub motor_torque_nm: f64,
}

/// The current monitor's A/D spans the amplifier's limit with 2 % to spare (hardware
/// assumption: a reading at the limit must not saturate).
pub const CURRENT_AD_RANGE: f64 = 1.02;

/// One joint's sensor and actuator chain, a stage per block of Fig. 5: tacho → analogue
/// differentiator → A/D converters (with their noise) → the 10 Hz low-pass on every channel
/// the computer uses; on the way out the D/A (with its offset) → the current-controlled servo
/// amplifier, whose PWM current monitor is read back through its own A/D. The winch has one;
/// the arm one per joint. Every field of [`SensorParams`] is honoured here, except the motor
/// and current limit, which come from the [`Actuator`].
#[derive(Debug, Clone)]
pub struct SensorChain {
    ideal: bool,
    tacho: Tacho,
    differentiator: Differentiator,
    velocity_ad: Converter,
    accel_ad: Converter,
    current_ad: Converter,
    dac: Converter,
    dac_offset_v: f64,
    velocity_filter: Filter,
    accel_filter: Filter,
    torque_filter: Filter,
    monitor: CurrentMonitor,
    amplifier: ServoAmplifier,
    noise: Noise,
    velocity_noise_rad_s: f64,
    accel_noise_rad_s2: f64,
}

impl SensorChain {
    /// The chain of `p` driving `actuator`; `channel` numbers the joint (0 for the winch) so
    /// that each joint draws its own noise.
    pub fn new(p: &SensorParams, actuator: Actuator, channel: u64) -> Self {
        let conv = |limit: f64| {
            if p.ideal {
                Converter::ideal()
            } else {
                Converter::new(limit, p.converter_bits)
            }
        };
        let dac = conv(p.dac_limit_v);
        let lp = || Filter::new(p);
        let seeded = SensorParams {
            noise_seed: p.noise_seed.wrapping_add(channel),
            ..*p
        };
        // Ideal sensors: no saturation of a sensor. The amplifier is the actuator, not a
        // sensor: it keeps its current limit, so that no setting drives the motor beyond the
        // rig's peak torque.
        let limit = actuator.current_limit_a;
        Self {
            ideal: p.ideal,
            tacho: Tacho::new(p),
            differentiator: Differentiator::new(p),
            velocity_ad: conv(p.velocity_limit_rad_s),
            accel_ad: conv(p.accel_limit_rad_s2),
            current_ad: conv(actuator.current_limit_a * CURRENT_AD_RANGE),
            dac_offset_v: p.dac_offset_lsb * dac.lsb(),
            dac,
            velocity_filter: lp(),
            accel_filter: lp(),
            torque_filter: lp(),
            monitor: CurrentMonitor::new(&seeded),
            amplifier: ServoAmplifier::new(p.amplifier_gain_a_per_v, limit),
            noise: Noise::new(seeded.noise_seed),
            velocity_noise_rad_s: p.velocity_noise_rad_s,
            accel_noise_rad_s2: p.accel_noise_rad_s2,
        }
    }

    /// Restarts at rest or at a steady velocity: the noise sequences restart, the analogue
    /// differentiator and the filters settle at the present readings. Returns the tacho's output.
    pub fn reset(&mut self, theta_rad: f64, omega_rad_s: f64, measured_torque_nm: f64) -> f64 {
        self.noise.reset();
        self.monitor.reset();
        let v = self.tacho.output(theta_rad, omega_rad_s);
        self.differentiator.reset_to(v);
        self.velocity_filter.reset_to(v);
        self.accel_filter.reset_to(0.0);
        self.torque_filter.reset_to(measured_torque_nm);
        v
    }

    /// Samples the internal sensors at time `t_s` (Sec. 4.1): each channel with its noise
    /// through its converter. Ideal sensors read the plant exactly (`exact_accel_rad_s2`, the
    /// current as commanded).
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn sample(
        &mut self,
        theta_rad: f64,
        omega_rad_s: f64,
        exact_accel_rad_s2: f64,
        current_a: f64,
        t_s: f64,
    ) -> Readings {
        let tacho_v = self.tacho.output(theta_rad, omega_rad_s);
        if self.ideal {
            return Readings {
                tacho_v,
                omega_ad: omega_rad_s,
                accel_ad: exact_accel_rad_s2,
                current_ad: current_a,
            };
        }
        let (vn, an) = if self.velocity_noise_rad_s > 0.0 || self.accel_noise_rad_s2 > 0.0 {
            (
                self.velocity_noise_rad_s * self.noise.gaussian(),
                self.accel_noise_rad_s2 * self.noise.gaussian(),
            )
        } else {
            (0.0, 0.0)
        };
        let monitor = self.monitor.read(current_a, t_s);
        Readings {
            tacho_v,
            omega_ad: self.velocity_ad.convert(tacho_v + vn),
            accel_ad: self
                .accel_ad
                .convert(self.differentiator.output(tacho_v) + an),
            current_ad: self.current_ad.convert(monitor),
        }
    }

    /// The 10 Hz low-pass on the velocity, the acceleration and the motor torque
    /// (`motor_torque_nm`: K̂_t times the monitored current, or K̂_t K̂_a V_in).
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn filter(&mut self, r: &Readings, motor_torque_nm: f64) -> Filtered {
        Filtered {
            omega_rad_s: self.velocity_filter.step(r.omega_ad),
            accel_rad_s2: self.accel_filter.step(r.accel_ad),
            motor_torque_nm: self.torque_filter.step(motor_torque_nm),
        }
    }

    /// The amplifier input for a digital command of `digital_v` through the D/A plus an
    /// analogue offset of `offset_v` (Sec. 4.1's gravity), and the current it drives. No state.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn output(&self, digital_v: f64, offset_v: f64) -> (f64, f64) {
        let v_in = self.dac.convert(digital_v) + self.dac_offset_v + offset_v;
        (v_in, self.amplifier.current_a(v_in))
    }

    /// The analogue differentiator follows the tacho over a plant sub-step of `dt_s`.
    pub fn follow(&mut self, theta_rad: f64, omega_rad_s: f64, dt_s: f64) {
        let v = self.tacho.output(theta_rad, omega_rad_s);
        self.differentiator.step(v, dt_s);
    }

    /// The analogue differentiator over `steps` sub-steps of `dt_s` with the weight held at
    /// (θ, θ̇): the same steps as [`SensorChain::follow`] each time, in one loop.
    pub fn hold(&mut self, theta_rad: f64, omega_rad_s: f64, dt_s: f64, steps: u32) {
        let v = self.tacho.output(theta_rad, omega_rad_s);
        self.differentiator.hold(v, dt_s, steps);
    }

    /// Whether the differentiator may follow a whole period at once
    /// ([`Differentiator::advance_period`]): its input is the velocity itself (no tacho
    /// ripple) and it has no roll-off.
    pub fn follows_by_period(&self) -> bool {
        self.tacho.ripple_fraction == 0.0 && self.differentiator.rolloff_s == 0.0
    }

    /// The differentiator over a whole period of sliding (see
    /// [`SensorChain::follows_by_period`]): the velocity ended at `omega_end`, Δ₀ `delta0`.
    pub fn follow_period(&mut self, omega_end: f64, delta0: f64, lag_decay: f64, lag_gain: f64) {
        self.differentiator
            .advance_period(omega_end, delta0, lag_decay, lag_gain);
    }

    /// The velocity A/D converts `x` without saturating it.
    pub fn converts_velocity(&self, x: f64) -> f64 {
        self.velocity_ad.convert(x)
    }

    /// Whether the velocity A/D saturates at this tacho output.
    pub fn velocity_saturated(&self, tacho_v: f64) -> bool {
        !self.ideal && self.velocity_ad.saturates(tacho_v)
    }
}

/// The servo amplifier's current monitor (Sec. 2.4): the motor current plus the PWM ripple,
/// seen at the sampling instants (asynchronous to the PWM, so the ripple aliases), and the
/// switching noise. The amplifier input V_in carries neither, which is why eq. (13) uses it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurrentMonitor {
    ripple_a: f64,
    noise_a: f64,
    noise: Noise,
    ripple: RippleRotor,
}

/// The ripple's phase from one sample to the next by a rotation: (cos, sin) of the phase
/// times (cos δ, sin δ) of its advance over a control period, δ = 2π fract(f_PWM T), instead
/// of a sine per sample. A sample that is not one period after the last (the first, one after
/// a reset or a reconfiguration) and every [`RIPPLE_REANCHOR`]-th sample take the sine and
/// cosine directly, which bounds the rotation's rounding drift to about 1e-14.
#[derive(Debug, Clone, Copy, PartialEq)]
struct RippleRotor {
    pwm_frequency_hz: f64,
    period_s: f64,
    advance: (f64, f64),
    phase: (f64, f64),
    last_t_s: f64,
    since_anchor: u32,
}

/// Samples between two direct evaluations of the ripple's phase.
const RIPPLE_REANCHOR: u32 = 64;

impl RippleRotor {
    fn new(pwm_frequency_hz: f64, period_s: f64) -> Self {
        let d = std::f64::consts::TAU * fract(pwm_frequency_hz * period_s);
        Self {
            pwm_frequency_hz,
            period_s,
            advance: (d.cos(), d.sin()),
            phase: (1.0, 0.0),
            last_t_s: f64::NAN,
            since_anchor: 0,
        }
    }

    /// sin(2π fract(f t)) at the sample time `t_s`.
    fn sine(&mut self, t_s: f64) -> f64 {
        let next = (t_s - self.last_t_s - self.period_s).abs() < 1e-6 * self.period_s;
        if next && self.since_anchor < RIPPLE_REANCHOR {
            let ((c, s), (ca, sa)) = (self.phase, self.advance);
            self.phase = (c * ca - s * sa, s * ca + c * sa);
            self.since_anchor += 1;
        } else {
            let a = std::f64::consts::TAU * fract(self.pwm_frequency_hz * t_s);
            self.phase = (a.cos(), a.sin());
            self.since_anchor = 0;
        }
        self.last_t_s = t_s;
        self.phase.1
    }
}

/// Seed offset of the current monitor's noise stream, so that switching the monitor's noise on
/// or off leaves the velocity and acceleration noise sequences as they were.
const CURRENT_NOISE_STREAM: u64 = 0x5EED_C0DE_0000_0001;

impl CurrentMonitor {
    /// A monitor with the chain's ripple and noise; none for ideal sensors.
    pub fn new(p: &SensorParams) -> Self {
        let (ripple_a, noise_a) = if p.ideal {
            (0.0, 0.0)
        } else {
            (p.pwm_ripple_a, p.current_noise_a)
        };
        Self {
            ripple_a,
            noise_a,
            noise: Noise::new(p.noise_seed ^ CURRENT_NOISE_STREAM),
            ripple: RippleRotor::new(p.pwm_frequency_hz, p.control_period_s),
        }
    }

    /// Restarts the noise sequence (and the ripple's phase at the next sample's time).
    pub fn reset(&mut self) {
        self.noise.reset();
        self.ripple.last_t_s = f64::NAN;
    }

    /// The monitor's reading of `current_a` at time `t_s`.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn read(&mut self, current_a: f64, t_s: f64) -> f64 {
        let mut i = current_a;
        if self.ripple_a > 0.0 {
            // The PWM triangle's phase at the sample; a sine of the same peak stands for it.
            i += self.ripple_a * self.ripple.sine(t_s);
        }
        if self.noise_a > 0.0 {
            i += self.noise_a * self.noise.gaussian();
        }
        i
    }
}

/// 2^52: from here on every f64 is an integer.
const TWO_POW_52: f64 = 4_503_599_627_370_496.0;

/// `x.fract()` bit for bit, without the call to `trunc` that x86-64's baseline instruction set
/// (no SSE4.1 rounding) makes of it: for 0 < x < 2^52 adding 2^52 rounds to the nearest
/// integer, one less where that rounded up. Other x (zeros, whose sign `f64::fract` sets, among
/// them) go to `f64::fract`.
pub(crate) fn fract(x: f64) -> f64 {
    if x > 0.0 && x < TWO_POW_52 {
        let r = (x + TWO_POW_52) - TWO_POW_52;
        x - if r > x { r - 1.0 } else { r }
    } else {
        x.fract()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn butterworth_has_unit_dc_gain_and_minus_3db_at_cutoff() {
        let period = paper::CONTROL_PERIOD_S;
        let mut f = LowPass::new(10.0, period, false);
        let mut y = 0.0;
        for _ in 0..20_000 {
            y = f.step(1.0);
        }
        assert!((y - 1.0).abs() < 1e-9);
        let mut f = LowPass::new(10.0, period, false);
        let mut peak: f64 = 0.0;
        for k in 0..60_000 {
            let t = k as f64 * period;
            let y = f.step((std::f64::consts::TAU * 10.0 * t).sin());
            if t > 3.0 {
                peak = peak.max(y.abs());
            }
        }
        // Tustin without prewarping shifts the cut-off by (π fc T)²/3 ≈ 0.002 %: negligible.
        assert!(
            (peak - std::f64::consts::FRAC_1_SQRT_2).abs() < 2e-3,
            "{peak}"
        );
    }

    #[test]
    fn reset_to_gives_steady_state() {
        let mut f = LowPass::new(10.0, 2.6e-4, false);
        f.reset_to(60.0);
        assert!((f.step(60.0) - 60.0).abs() < 1e-9);
    }

    #[test]
    fn converter_saturates_and_quantises() {
        let c = Converter::new(66.0, 12);
        assert_eq!(c.convert(100.0), 66.0);
        assert!((c.convert(1.0) - 1.0).abs() <= 66.0 / 4096.0);
        assert_eq!(c.convert(f64::NAN), 0.0);
    }

    #[test]
    fn a_held_input_steps_as_the_ramp_formula_to_the_bit() {
        // The step skips the slope's division for an input that did not move; the ramp
        // formula with that zero slope gives the same bits, the zeros' signs included.
        let p = SensorParams::default();
        let (h, tau) = (6.5e-5, p.differentiator_time_constant_s);
        let decay = (-h / tau).exp();
        for (start, held) in [
            (3.0, 3.0),
            (0.0, 0.0),
            (-0.0, -0.0),
            (0.0, -0.0),
            (-2.5, -2.5),
        ] {
            let mut d = Differentiator::new(&p);
            d.reset_to(start);
            d.step(held + 1.0, h);
            let (mut lagged, mut last) = (d.lagged, d.last_input);
            for _ in 0..5 {
                d.step(held, h);
                let slope_tau = (held - last) / h * tau;
                lagged = held - (slope_tau + (last - lagged - slope_tau) * decay);
                last = held;
                assert_eq!(d.lagged.to_bits(), lagged.to_bits(), "{start} {held}");
            }
        }
    }

    #[test]
    fn a_hold_at_rest_is_its_steps_to_the_bit() {
        // The weight at rest: the input +0 after a motion, so the lag decays; from lags of
        // both signs, zeros of both signs, and lags so small their products underflow.
        let p = SensorParams::default();
        let h = 6.5e-5;
        // The smallest subnormal and the lags x d rounds back to itself (k 2^−1074, k ≤ 7 for
        // d = 0.94) or not (k = 8).
        let tiny = f64::from_bits(1);
        for lag in [
            3.0,
            -2.0,
            1e-300,
            -1e-310,
            tiny,
            7.0 * tiny,
            -8.0 * tiny,
            0.0,
            -0.0,
        ] {
            let mut held = Differentiator::new(&p);
            held.reset_to(0.0);
            held.lagged = lag;
            let mut stepped = held;
            // Warm the decay cache in one of the two only: the hold must fill its own.
            stepped.step(0.0, h);
            stepped = Differentiator {
                lagged: lag,
                ..stepped
            };
            // 12,000 steps take a lag of 3 to where it maps onto itself; then another step
            // length, whose decay that lag need not survive.
            for (n, dt) in [
                (1, h),
                (4, h),
                (400, h),
                (12_000, h),
                (4, h),
                (400, 2e-4),
                (4, h),
            ] {
                held.hold(0.0, dt, n);
                for _ in 0..n {
                    stepped.step(0.0, dt);
                }
                assert_eq!(
                    held.lagged.to_bits(),
                    stepped.lagged.to_bits(),
                    "{lag} after {n} of {dt}"
                );
                // Alike but for the fixed point the hold has found (a cache of the decay).
                let known = Differentiator {
                    rest_fixed_bits: held.rest_fixed_bits,
                    ..stepped
                };
                assert_eq!(held, known);
            }
            if lag.abs() > tiny {
                assert!(held.lagged.abs() <= 7.0 * tiny, "{lag}: {}", held.lagged);
            }
        }
    }

    #[test]
    fn differentiator_tracks_a_ramp() {
        let p = SensorParams::default();
        let mut d = Differentiator::new(&p);
        let mut a = 0.0;
        for k in 1..=1000 {
            a = d.step(50.0 * k as f64 * 1e-4, 1e-4);
        }
        assert!((a - 50.0).abs() < 1e-6, "{a}");
    }

    #[test]
    fn the_ripple_by_rotation_is_its_sine() {
        let p = SensorParams::default();
        let mut r = RippleRotor::new(p.pwm_frequency_hz, p.control_period_s);
        let direct = |t: f64| (std::f64::consts::TAU * fract(p.pwm_frequency_hz * t)).sin();
        // 20 s of samples, then a jump (a reconfiguration) and another run. The direct form
        // rounds f t (4e5 cycles at 20 s) to an ulp of its own, 2π ε f t in the phase; the
        // rotation adds about 1e-14 at most.
        for k in (0..77_000).chain(90_000..91_000) {
            let t = k as f64 * p.control_period_s;
            let rounding = std::f64::consts::TAU * f64::EPSILON * p.pwm_frequency_hz * t;
            let e = (r.sine(t) - direct(t)).abs();
            assert!(e <= 2.0 * rounding + 1e-13, "{t}: {e}");
        }
    }

    #[test]
    fn fract_is_f64_fract_bit_for_bit() {
        let mut noise = Noise::new(7);
        let edges = [
            0.0,
            0.5,
            1.5,
            2.5,
            1.0 - f64::EPSILON,
            3.0,
            1e15 + 0.5,
            TWO_POW_52 - 0.5,
        ];
        let random = (0..10_000).map(|k| {
            let u = noise.gaussian().abs();
            u * 10f64.powi(k % 16)
        });
        for x in edges.into_iter().chain(random) {
            for x in [x, -x, TWO_POW_52 + x, f64::NAN, f64::INFINITY] {
                assert_eq!(fract(x).to_bits(), x.fract().to_bits(), "{x}");
            }
        }
    }
}
