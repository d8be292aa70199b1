//! Issue 27's frequency response: `frequency::bode` against transfer functions written here
//! from the block equations (Fig. 5's chain: plant, tacho and differentiator, the 10 Hz
//! filters, the law, the delay), not from the stability lab's state matrix; and its margins
//! against the stability lab's α limit.

use power_assist::closed_loop::LoopParams;
use power_assist::frequency::{bode, margins, Bode, Response};
use power_assist::plant::WinchParams;
use power_assist::sensors::SensorParams;
use power_assist::stability::{alpha_limit, Complex, HandImpedance, LinearLoop};
use power_assist::theory::LinearMismatch;

/// The issue's tolerance for an independent model: 0.5 dB and 3°.
const ISSUE_DB: f64 = 0.5;
const ISSUE_DEG: f64 = 3.0;
/// Both sides are the same linear equations evaluated two ways (a complex solve of the state
/// space against products of block transfer functions): only rounding separates them, so
/// they must agree far inside the issue's tolerance. 1e-6 dB is a relative 1e-7.
const ROUNDING_DB: f64 = 1e-6;
const ROUNDING_DEG: f64 = 1e-5;
/// The issue asks the margins to reach zero within 0.5 % of the stability lab's α limit.
const LIMIT_REL: f64 = 0.005;

/// The loop as the block equations give it, at s.
struct Blocks {
    l: LinearLoop,
}

impl Blocks {
    fn plant_terms(&self) -> (f64, f64, f64, f64) {
        let w = &self.l.winch;
        let r = w.drum_radius_m;
        let (m, c, k) = self.l.hand.map_or((0.0, 0.0, 0.0), |h| {
            (h.mass_kg, h.damping_n_s_per_m, h.stiffness_n_per_m)
        });
        // J with the hand's mass, the drag with the hand's damping, the hand's spring, J alone.
        (
            w.inertia_kg_m2() + m * r * r,
            w.viscous_nm_s_per_rad + c * r * r,
            k * r * r,
            w.inertia_kg_m2(),
        )
    }

    /// The rig: J θ̈ + F_b θ̇ (+ the hand's c r² θ̇ + k r² θ) = T, as θ̇ / T.
    fn plant(&self, s: Complex<f64>) -> Complex<f64> {
        let (j, fb, k, _) = self.plant_terms();
        (s * j + fb + k / s).inv()
    }

    /// A Butterworth low-pass of order 2 or 4 at the cut-off, its poles' damping
    /// 2 sin((2i − 1)π / 2n), written out here (not the crate's constant).
    fn filter(&self, s: Complex<f64>) -> Complex<f64> {
        let n = self.l.sensors.filter_order;
        let wc = std::f64::consts::TAU * self.l.sensors.cutoff_hz;
        (1..=n / 2).fold(Complex::new(1.0, 0.0), |h, i| {
            let d = 2.0 * ((2 * i - 1) as f64 * std::f64::consts::PI / (2 * n) as f64).sin();
            h * (wc * wc) / (s * s + s * (d * wc) + wc * wc)
        })
    }

    /// The differentiator k s / (τ s + 1), with its optional first-order roll-off.
    fn differentiator(&self, s: Complex<f64>) -> Complex<f64> {
        let p = &self.l.sensors;
        let d = s * p.differentiator_gain / (s * p.differentiator_time_constant_s + 1.0);
        if p.differentiator_rolloff_hz > 0.0 {
            let wd = std::f64::consts::TAU * p.differentiator_rolloff_hz;
            d * wd / (s + wd)
        } else {
            d
        }
    }

    /// A delay of N periods, as its first-order Padé approximant (the stability lab's).
    fn delay(&self, s: Complex<f64>) -> Complex<f64> {
        let p = &self.l.sensors;
        let t = f64::from(p.delay_samples) * p.control_period_s;
        (-s * (t / 2.0) + 1.0) / (s * (t / 2.0) + 1.0)
    }

    /// Eq. (16)'s torque per velocity: κ (α Ĵ · filtered derivative + β F̂_b · filtered), delayed.
    fn law(&self, s: Complex<f64>) -> Complex<f64> {
        let l = &self.l;
        let (_, _, _, j_rig) = self.plant_terms();
        let kappa = 1.0 + l.mismatch.actuator_gain;
        let j_hat = j_rig * (1.0 + l.mismatch.inertia);
        let fb_hat = l.winch.viscous_nm_s_per_rad * (1.0 + l.mismatch.viscous);
        let f = self.filter(s);
        (f * self.differentiator(s) * (l.alpha * j_hat) + f * (l.beta * fb_hat))
            * kappa
            * self.delay(s)
    }

    fn loop_gain(&self, s: Complex<f64>) -> Complex<f64> {
        self.law(s) * self.plant(s)
    }

    /// The felt admittance: θ̇ = P (T_o + law θ̇), positive feedback.
    fn admittance(&self, s: Complex<f64>) -> Complex<f64> {
        self.plant(s) / (-self.loop_gain(s) + 1.0)
    }

    /// With perfect sensors: J − κ α Ĵ and F_b − κ β F̂_b.
    fn ideal(&self, s: Complex<f64>) -> Complex<f64> {
        let l = &self.l;
        let (j, fb, k, j_rig) = self.plant_terms();
        let kappa = 1.0 + l.mismatch.actuator_gain;
        let felt_j = j - kappa * l.alpha * j_rig * (1.0 + l.mismatch.inertia);
        let felt_fb =
            fb - kappa * l.beta * l.winch.viscous_nm_s_per_rad * (1.0 + l.mismatch.viscous);
        (s * felt_j + felt_fb + k / s).inv()
    }
}

/// Three settings: the paper's chain at Sec. 4.5's free handling; a 4th-order 8 Hz filter
/// with a 30 Hz roll-off, a 3-period delay and wrong hats; a hand holding the weight.
fn settings() -> Vec<(&'static str, LinearLoop)> {
    let paper = LinearLoop::of(&LoopParams::default(), 0.85, 0.8);
    let sensors = SensorParams {
        cutoff_hz: 8.0,
        filter_order: 4,
        differentiator_rolloff_hz: 30.0,
        delay_samples: 3,
        ..SensorParams::default()
    };
    let chain = LinearLoop {
        sensors,
        alpha: 0.9,
        beta: 0.5,
        mismatch: LinearMismatch {
            inertia: 0.1,
            viscous: -0.2,
            actuator_gain: 0.05,
        },
        ..paper
    };
    let hand = LinearLoop {
        alpha: 0.7,
        beta: 0.3,
        hand: Some(HandImpedance {
            mass_kg: 1.0,
            stiffness_n_per_m: 200.0,
            damping_n_s_per_m: 10.0,
        }),
        ..paper
    };
    vec![("paper", paper), ("chain", chain), ("hand", hand)]
}

/// The largest |dB| and |°| differences of `r` from `h` at r's frequencies (the phase compared
/// modulo 360°, the Bode's being unwrapped).
fn worst(r: &Response, h: impl Fn(Complex<f64>) -> Complex<f64>) -> (f64, f64) {
    let mut out = (0.0_f64, 0.0_f64);
    for (k, f) in r.frequency_hz.iter().enumerate() {
        let v = h(Complex::new(0.0, std::f64::consts::TAU * f));
        let db = 20.0 * v.norm().log10();
        let deg = v.arg().to_degrees();
        let d = (r.phase_deg[k] - deg).rem_euclid(360.0);
        out.0 = out.0.max((r.magnitude_db[k] - db).abs());
        out.1 = out.1.max(d.min(360.0 - d));
    }
    out
}

fn check(name: &str, what: &str, r: &Response, h: impl Fn(Complex<f64>) -> Complex<f64>) {
    let (db, deg) = worst(r, h);
    assert!(
        db < ISSUE_DB && deg < ISSUE_DEG,
        "{name} {what}: {db} dB, {deg}°"
    );
    assert!(
        db < ROUNDING_DB && deg < ROUNDING_DEG,
        "{name} {what}: {db} dB, {deg}° (rounding alone separates the two)"
    );
}

#[test]
fn the_bode_plots_agree_with_the_block_equations() {
    for (name, l) in settings() {
        let b: Bode = bode(&l).unwrap();
        let blocks = Blocks { l };
        check(name, "admittance", &b.admittance, |s| blocks.admittance(s));
        check(name, "rig", &b.rig, |s| blocks.plant(s));
        check(name, "ideal", b.ideal.as_ref().unwrap(), |s| {
            blocks.ideal(s)
        });
        check(name, "loop gain", b.loop_gain.as_ref().unwrap(), |s| {
            blocks.loop_gain(s)
        });
        assert_eq!(
            b.admittance.frequency_hz.len(),
            161,
            "{name}: 0.01-100 Hz, 40 a decade"
        );
        // The margins alone (the lesson's observation) are the Bode plots' own.
        let m = margins(&blocks.l).unwrap();
        assert_eq!(
            (
                m.gain_margin,
                m.hunting_margin,
                m.phase_margin,
                m.modulus_margin
            ),
            (
                b.gain_margin,
                b.hunting_margin,
                b.phase_margin,
                b.modulus_margin
            ),
            "{name}"
        );
    }
}

/// The margins at `alpha` times the α limit.
fn margins_at(l: &LinearLoop, alpha: f64) -> (f64, f64) {
    let b = bode(&l.at_alpha(alpha)).unwrap();
    (
        b.gain_margin.unwrap().value,
        b.phase_margin.map_or(f64::INFINITY, |m| m.value),
    )
}

#[test]
fn both_margins_reach_zero_at_the_stability_labs_alpha_limit() {
    for (name, l) in settings() {
        let limit = alpha_limit(&l).unwrap().unwrap().alpha;
        let (gm_below, pm_below) = margins_at(&l, limit * (1.0 - LIMIT_REL));
        let (gm_above, pm_above) = margins_at(&l, limit * (1.0 + LIMIT_REL));
        assert!(
            gm_below > 0.0 && gm_above < 0.0,
            "{name}: GM {gm_below} dB, {gm_above} dB about α = {limit}"
        );
        assert!(
            pm_below > 0.0 && pm_above < 0.0,
            "{name}: PM {pm_below}°, {pm_above}° about α = {limit}"
        );
    }
}

/// At β = 0 the loop gain is α times a fixed function: the gain margin, as a factor, is how
/// far α may still go. The paper's chain: α = 0.85 has 1.64 dB, 10^(1.64/20) × 0.85 = 1.026.
#[test]
fn at_beta_zero_the_gain_margin_is_the_factor_to_the_alpha_limit() {
    let l = LinearLoop::of(&LoopParams::default(), 0.85, 0.0);
    let limit = alpha_limit(&l).unwrap().unwrap();
    let gm = bode(&l).unwrap().gain_margin.unwrap();
    let reached = l.alpha * 10f64.powf(gm.value / 20.0);
    assert!(
        (reached / limit.alpha - 1.0).abs() < 1e-5,
        "{reached} against {}",
        limit.alpha
    );
    // Read where the hunting starts: the crossing pole's frequency.
    assert!(
        (gm.frequency_hz / limit.frequency_hz - 1.0).abs() < 1e-3,
        "{} Hz against {} Hz",
        gm.frequency_hz,
        limit.frequency_hz
    );
    // Below α ≈ 1 the loop gain stays below 1 at every frequency: no phase margin to read.
    assert_eq!(bode(&l).unwrap().phase_margin, None);
}

/// The gain margin is a margin on the whole loop gain, the actuator's κ = K_t K_a / (K̂_t K̂_a)
/// (an independent check found it so): an actuator that much stronger than the hats believe
/// puts the loop at its α limit at β > 0 too, where the margin is not the factor to α.
#[test]
fn the_gain_margin_is_the_actuators_margin() {
    for (name, l) in settings() {
        let gm = bode(&l).unwrap().gain_margin.unwrap().value;
        let stronger = LinearLoop {
            mismatch: LinearMismatch {
                actuator_gain: (1.0 + l.mismatch.actuator_gain) * 10f64.powf(gm / 20.0) - 1.0,
                ..l.mismatch
            },
            ..l
        };
        let limit = alpha_limit(&stronger).unwrap().unwrap().alpha;
        assert!(
            (limit / l.alpha - 1.0).abs() < 1e-4,
            "{name}: α limit {limit} against α = {}",
            l.alpha
        );
    }
}

/// The modulus margin min |1 − L| and its peak sensitivity 1 / it = max |Y / P| at Fig. 9's
/// α = 0.85 and 0.92 (β = 0): 0.171 and 0.103, 15.3 dB and 19.7 dB (an independent model
/// found the same); the admittance's own ratio to the rig's agrees at that frequency.
#[test]
fn the_modulus_margin_is_the_peak_amplification_of_the_rig() {
    // Fig. 9's rig, with the 0.1 kg auxiliary weight (the CLI's default, which the
    // independent model used).
    let fig9 = LoopParams {
        winch: WinchParams::with_aux_weight(),
        ..LoopParams::default()
    };
    for (alpha, expected) in [(0.85, 0.171), (0.92, 0.103)] {
        let b = bode(&LinearLoop::of(&fig9, alpha, 0.0)).unwrap();
        let m = b.modulus_margin.unwrap();
        assert!(
            (m.value - expected).abs() < 5e-4,
            "α = {alpha}: {}",
            m.value
        );
        // On the plotted grid, |Y/P| never exceeds 1/min|1 − L| and comes within 0.1 dB of it.
        let peak = (0..b.admittance.magnitude_db.len())
            .map(|k| b.admittance.magnitude_db[k] - b.rig.magnitude_db[k])
            .fold(f64::NEG_INFINITY, f64::max);
        let bound = -20.0 * m.value.log10();
        assert!(
            peak <= bound + 1e-9 && peak > bound - 0.1,
            "α = {alpha}: {peak} dB, bound {bound} dB"
        );
    }
}

/// The rig with the motor off is 1/(J s + F_b): its corner F_b/(2π J) and its level 1/F_b; the
/// ideal law at α = 0.5 halves the inertia, so 6.02 dB more at high frequency.
#[test]
fn the_rig_and_the_ideal_law_are_the_textbook_first_orders() {
    let l = LinearLoop::of(&LoopParams::default(), 0.5, 0.0);
    let b = bode(&l).unwrap();
    let w = WinchParams::default();
    let first = b.rig.magnitude_db[0];
    let dc = -20.0 * w.viscous_nm_s_per_rad.log10();
    let corner = w.viscous_nm_s_per_rad / (std::f64::consts::TAU * w.inertia_kg_m2());
    let f0 = b.rig.frequency_hz[0];
    assert!((first - (dc - 10.0 * (1.0 + (f0 / corner).powi(2)).log10())).abs() < 1e-9);
    let last = b.rig.magnitude_db.len() - 1;
    let lift = b.ideal.as_ref().unwrap().magnitude_db[last] - b.rig.magnitude_db[last];
    assert!((lift - 20.0 * 2f64.log10()).abs() < 0.01, "{lift} dB");
    // With the law off there is no loop gain.
    let off = bode(&LinearLoop::of(&LoopParams::default(), 0.0, 0.0)).unwrap();
    assert!(off.loop_gain.is_none() && off.gain_margin.is_none() && off.phase_margin.is_none());
}

/// A loop that runs away (β = 1.2) has L(0) = 1.2: its gain margin is −20 log₁₀ 1.2 at 0 Hz,
/// and no phase margin is read from that stretch (no phase shift moves a real L(0)).
#[test]
fn a_runaway_is_the_gain_margins_at_zero_hertz() {
    let b = bode(&LinearLoop::of(&LoopParams::default(), 0.5, 1.2)).unwrap();
    let gm = b.gain_margin.unwrap();
    assert!(
        gm.frequency_hz == 0.0 && (gm.value + 20.0 * 1.2f64.log10()).abs() < 1e-9,
        "{gm:?}"
    );
    assert_eq!(b.phase_margin, None);
}

#[test]
fn bad_settings_are_refused_by_name() {
    let l = LinearLoop::of(&LoopParams::default(), 2.5, 0.0);
    let e = bode(&l).unwrap_err().to_string();
    assert!(e.contains("alpha") && e.contains('2'), "{e}");
}
