//! The stability lab (Sec. 4.4 made explorable): the linearised loop's α limit against a
//! separately coded model, the modes against their state matrix, the mismatch explorer's
//! physical stories, and the nonlinear α-β map against the linear boundary.
//!
//! The independent model is the loop's characteristic polynomial built from its transfer
//! functions (plant 1/(Js + F_b), the 2nd-order Butterworth H(s) = ωc²/(s² + √2 ωc s + ωc²),
//! the differentiator k s/(τs + 1)):
//!
//!   P(s) = (J s + F_b)(s² + √2 ωc s + ωc²)(τ s + 1) − κβF̂_b ωc² (τ s + 1) − κα Ĵ ωc² k s,
//!
//! whose imaginary-axis crossing is solved for α in closed form at each frequency, and whose
//! real crossing at β = 1 (P(s) = s Q(s)) is Q(0) = 0, linear in α.

use nalgebra::{Complex, DMatrix};
use paper_tests::{assert_rel, assert_within};
use power_assist::closed_loop::LoopParams;
use power_assist::experiments::Protocol;
use power_assist::plant::WinchParams;
use power_assist::sensors::SensorParams;
use power_assist::stability::{
    self, alpha_limit, map_cell, ringing_alpha, Behaviour, Crossing, HandImpedance, LinearLoop,
};
use power_assist::theory::{self, LinearMismatch};

/// Sec. 4.4: "hunting occurred at α = 0.9-0.95".
const PAPER_HUNTING_ALPHA: (f64, f64) = (0.9, 0.95);
/// Sec. 4.4: "a frequency of 0.7-1.3 Hz".
const PAPER_HUNTING_HZ: (f64, f64) = (0.7, 1.3);
/// Agreement asked of the independent model: 0.5 %.
const INDEPENDENT: f64 = 0.005;

fn fig9_loop(beta: f64) -> LinearLoop {
    LinearLoop {
        winch: WinchParams::with_aux_weight(),
        sensors: SensorParams::default(),
        alpha: 0.0,
        beta,
        mismatch: LinearMismatch::default(),
        hand: None,
    }
}

/// Polynomial product, coefficients lowest power first.
fn mul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

fn eval(p: &[f64], s: Complex<f64>) -> Complex<f64> {
    p.iter()
        .rev()
        .fold(Complex::new(0.0, 0.0), |acc, c| acc * s + c)
}

/// P0(s) (the characteristic polynomial without the α term) and the α term's coefficient c,
/// P(s) = P0(s) − α c s.
fn characteristic(l: &LinearLoop) -> (Vec<f64>, f64) {
    let w = &l.winch;
    let s = &l.sensors;
    let (j, fb) = (w.inertia_kg_m2(), w.viscous_nm_s_per_rad);
    let kappa = 1.0 + l.mismatch.actuator_gain;
    let j_hat = j * (1.0 + l.mismatch.inertia);
    let fb_hat = fb * (1.0 + l.mismatch.viscous);
    let wc = std::f64::consts::TAU * s.cutoff_hz;
    let (tau, k) = (s.differentiator_time_constant_s, s.differentiator_gain);
    // The filter's denominator B(s) and numerator ωc^order: one 2nd-order section, or two of
    // a 4th-order Butterworth (damping 2 cos(π/8), 2 cos(3π/8)).
    let section = |d: f64| vec![wc * wc, d * wc, 1.0];
    let (den, num) = if s.filter_order == 4 {
        let pi8 = std::f64::consts::PI / 8.0;
        (
            mul(&section(2.0 * pi8.cos()), &section(2.0 * (3.0 * pi8).cos())),
            wc.powi(4),
        )
    } else {
        (section(std::f64::consts::SQRT_2), wc * wc)
    };
    // (J s + F_b) B(s)(τ s + 1) − κβF̂_b N (τ s + 1) − κα Ĵ N k s.
    let mut p0 = mul(&mul(&[fb, j], &den), &[1.0, tau]);
    p0[0] -= kappa * l.beta * fb_hat * num;
    p0[1] -= kappa * l.beta * fb_hat * num * tau;
    (p0, kappa * j_hat * num * k)
}

/// The smallest α > 0 at which P has a root on the imaginary axis, and its frequency: where
/// Re P0(jω) = 0, α = Im P0(jω) / (c ω). Scanned in ω on a fine log grid, then bisected.
fn independent_crossing(l: &LinearLoop) -> (f64, f64) {
    let (p0, c) = characteristic(l);
    let re = |w: f64| eval(&p0, Complex::new(0.0, w)).re;
    let mut best: Option<(f64, f64)> = None;
    let grid: Vec<f64> = (0..=20_000)
        .map(|i| 0.01 * 1e5_f64.powf(i as f64 / 20_000.0))
        .collect();
    for pair in grid.windows(2) {
        let (mut lo, mut hi) = (pair[0], pair[1]);
        if re(lo).signum() == re(hi).signum() {
            continue;
        }
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if re(mid).signum() == re(lo).signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let w = 0.5 * (lo + hi);
        let alpha = eval(&p0, Complex::new(0.0, w)).im / (c * w);
        if alpha > 0.0 && best.is_none_or(|(a, _)| alpha < a) {
            best = Some((alpha, w / std::f64::consts::TAU));
        }
    }
    best.expect("a crossing")
}

#[test]
fn the_paper_options_give_exactly_the_reports_state_matrix() {
    for (alpha, beta) in [(0.0, 0.0), (0.9, 0.0), (0.85, 0.5), (1.1, 1.2)] {
        let l = LinearLoop {
            alpha,
            ..fig9_loop(beta)
        };
        let old = theory::linear_system(&l.winch, &l.sensors, alpha, beta, &l.mismatch);
        let new = l.state_matrix();
        assert_eq!(new.shape(), (6, 6));
        assert!(
            new.iter().zip(old.iter()).all(|(a, b)| a == b),
            "α {alpha} β {beta}"
        );
    }
}

#[test]
fn the_alpha_limit_agrees_with_the_characteristic_polynomial() {
    for beta in [0.0, 0.5] {
        agrees_with_the_polynomial(&format!("β = {beta}"), &fig9_loop(beta));
    }
    // β = 1: no viscous drag is left, P(s) = s Q(s), and a real pole crosses the origin
    // where Q(0) = J ωc² + √2 F_b ωc − α Ĵ ωc² k = 0.
    let l = fig9_loop(1.0);
    let lim = alpha_limit(&l).unwrap().unwrap();
    let w = &l.winch;
    let wc = std::f64::consts::TAU * l.sensors.cutoff_hz;
    let j = w.inertia_kg_m2();
    let closed = (j * wc * wc + std::f64::consts::SQRT_2 * w.viscous_nm_s_per_rad * wc)
        / (j * wc * wc * l.sensors.differentiator_gain);
    assert_rel("α limit, β = 1", lim.alpha, closed, INDEPENDENT);
    assert_eq!(lim.frequency_hz, 0.0, "a real crossing");
    // Ĵ identified with the auxiliary weight on, applied without it (Sec. 4.4's damping runs).
    let aux = WinchParams::with_aux_weight().inertia_kg_m2();
    let plain = WinchParams::default();
    let heavier = LinearLoop {
        winch: plain,
        mismatch: LinearMismatch {
            inertia: aux / plain.inertia_kg_m2() - 1.0,
            ..LinearMismatch::default()
        },
        ..fig9_loop(0.0)
    };
    let lim = agrees_with_the_polynomial("Ĵ with the weight", &heavier);
    // A larger Ĵ compensates more than it says: the limit falls below 1. (This read the
    // 4th-order loop's limit below, which had shadowed it, until the test was split.)
    assert!(lim.alpha < 1.0, "{lim:?}");
    // A 4th-order Butterworth on both channels: the defect this guards against fed the first
    // section's output back instead of the cascade's (1.33 Hz where the cascade gives 1.12 Hz).
    for beta in [0.0, 0.5] {
        let l4 = LinearLoop {
            sensors: SensorParams {
                filter_order: 4,
                ..SensorParams::default()
            },
            ..fig9_loop(beta)
        };
        agrees_with_the_polynomial(&format!("4th order, β = {beta}"), &l4);
    }
}

/// The loop's α limit and frequency against the independent crossing of its characteristic
/// polynomial; the limit, for the caller's own checks.
fn agrees_with_the_polynomial(what: &str, l: &LinearLoop) -> Crossing {
    let lim = alpha_limit(l).unwrap().unwrap();
    let (alpha, f) = independent_crossing(l);
    assert_rel(&format!("α limit, {what}"), lim.alpha, alpha, INDEPENDENT);
    assert_rel(
        &format!("frequency, {what}"),
        lim.frequency_hz,
        f,
        INDEPENDENT,
    );
    lim
}

/// Smallest singular value of (A − λI), relative to the norm of A.
fn residual(a: &DMatrix<f64>, lambda: Complex<f64>) -> f64 {
    let n = a.nrows();
    let m = DMatrix::<Complex<f64>>::from_fn(n, n, |i, j| {
        Complex::new(a[(i, j)], 0.0)
            - if i == j {
                lambda
            } else {
                Complex::new(0.0, 0.0)
            }
    });
    m.singular_values().min() / a.norm()
}

#[test]
fn every_mode_is_an_eigenvalue_of_the_stated_matrix() {
    let hand = HandImpedance {
        mass_kg: 1.0,
        stiffness_n_per_m: 300.0,
        damping_n_s_per_m: 20.0,
    };
    let options = [
        SensorParams::default(),
        SensorParams {
            filter_order: 4,
            differentiator_rolloff_hz: 15.0,
            delay_samples: 4,
            ..SensorParams::default()
        },
    ];
    for sensors in options {
        for h in [None, Some(hand)] {
            for alpha in [0.3, 0.92, 1.05] {
                let l = LinearLoop {
                    sensors,
                    hand: h,
                    alpha,
                    ..fig9_loop(0.5)
                };
                let a = l.state_matrix();
                let poles = l.poles().unwrap();
                assert_eq!(poles.len(), a.nrows());
                for p in &poles {
                    let r = residual(&a, *p);
                    assert!(r < 1e-10, "pole {p} of {:?}: residual {r}", l.state_names());
                }
            }
        }
    }
}

#[test]
fn the_linear_loop_rings_where_the_paper_hunted_and_the_nonlinear_sweep_rings() {
    // The linear step response, counted by the report's ringing rule, rings from 0.921 at
    // β = 0 and 0.948 at β = 0.5: inside the paper's 0.9-0.95, and near the nonlinear
    // sweep's onset by the same rule (0.922 and 0.943): within 0.002 at β = 0, within 0.006
    // at β = 0.5, where the nonlinear onset is not sharp (0.943-0.947 ring, 0.948 does not).
    for (beta, within) in [(0.0, 0.002), (0.5, 0.006)] {
        let r = ringing_alpha(&fig9_loop(beta), Protocol::Step)
            .unwrap()
            .unwrap();
        assert_within(
            "linear ringing α",
            r.alpha,
            PAPER_HUNTING_ALPHA.0,
            PAPER_HUNTING_ALPHA.1,
        );
        let nonlinear = power_assist::experiments::ringing_onset_by(
            Protocol::Step,
            beta,
            &power_assist::closed_loop::LoopParams::default(),
            power_assist::experiments::RINGING_MIN_SWING_RAD_S,
            power_assist::experiments::RINGING_MIN_REVERSALS,
        )
        .unwrap()
        .unwrap();
        assert!(
            (r.alpha - nonlinear).abs() < within,
            "β {beta}: {r:?} vs {nonlinear}"
        );
    }
    // The dominant mode's damping falls as α rises (what the page's pole plot shows).
    let z: Vec<f64> = [0.5, 0.8, 0.9, 0.95]
        .iter()
        .map(|&a| {
            fig9_loop(0.0)
                .at_alpha(a)
                .dominant_oscillation()
                .unwrap()
                .unwrap()
                .damping_ratio
        })
        .collect();
    assert!(z.windows(2).all(|p| p[1] < p[0]), "{z:?}");
}

#[test]
#[expect(
    clippy::too_many_lines,
    reason = "a table: one mismatch per case, each with the story it checks"
)]
fn each_mismatch_moves_the_limit_or_the_frequency_as_its_story_says() {
    let base = fig9_loop(0.0);
    let nominal = alpha_limit(&base).unwrap().unwrap();
    let with = |sensors: SensorParams| {
        alpha_limit(&LinearLoop { sensors, ..base })
            .unwrap()
            .unwrap()
    };
    // A 10-15 Hz roll-off of the differentiator adds phase lag at the mode: the hunting
    // frequency falls from 1.51 Hz into the paper's 0.7-1.3 Hz.
    for f in [10.0, 15.0] {
        let c = with(SensorParams {
            differentiator_rolloff_hz: f,
            ..SensorParams::default()
        });
        assert_within(
            "hunting frequency with a roll-off",
            c.frequency_hz,
            PAPER_HUNTING_HZ.0,
            PAPER_HUNTING_HZ.1,
        );
        let r = ringing_alpha(
            &LinearLoop {
                sensors: SensorParams {
                    differentiator_rolloff_hz: f,
                    ..SensorParams::default()
                },
                ..base
            },
            Protocol::Step,
        )
        .unwrap()
        .unwrap();
        assert_within(
            "ringing α with a roll-off",
            r.alpha,
            PAPER_HUNTING_ALPHA.0,
            PAPER_HUNTING_ALPHA.1,
        );
    }
    // A 4th-order filter lags more at 1.5 Hz: the frequency falls.
    let fourth = with(SensorParams {
        filter_order: 4,
        ..SensorParams::default()
    });
    assert!(
        fourth.frequency_hz < nominal.frequency_hz - 0.1,
        "{fourth:?}"
    );
    // A lower cut-off lowers the mode's frequency with it.
    let slow = with(SensorParams {
        cutoff_hz: 5.0,
        ..SensorParams::default()
    });
    assert!(slow.frequency_hz < nominal.frequency_hz - 0.3, "{slow:?}");
    // One sample of computation delay (0.26 ms) is nothing at 1.5 Hz: under 0.1 % of the limit.
    let one = with(SensorParams {
        delay_samples: 1,
        ..SensorParams::default()
    });
    assert!(
        (one.alpha - nominal.alpha).abs() < 1e-3 * nominal.alpha,
        "{one:?}"
    );
    // K̂_t K̂_a 10 % low: the motor gives 11 % more than asked, the limit falls by about that.
    let hot = alpha_limit(&LinearLoop {
        mismatch: LinearMismatch {
            actuator_gain: 1.0 / 0.9 - 1.0,
            ..LinearMismatch::default()
        },
        ..base
    })
    .unwrap()
    .unwrap();
    assert_rel(
        "limit with K̂t 10 % low",
        hot.alpha,
        nominal.alpha * 0.9,
        0.02,
    );
    // A hand holding the weight adds mass Ĵ does not know and damping: α = 0.85 is far from
    // ringing (why it "felt fine by hand"), and the limit moves far above 1.
    let hand = LinearLoop {
        hand: Some(HandImpedance {
            mass_kg: 1.0,
            stiffness_n_per_m: 300.0,
            damping_n_s_per_m: 20.0,
        }),
        ..base
    };
    assert!(ringing_alpha(&hand, Protocol::Step).unwrap().unwrap().alpha > 1.1);
    assert!(alpha_limit(&hand).unwrap().unwrap().alpha > 1.3);
}

/// The margin in α around the linear boundary within which the nonlinear map may disagree:
/// the nonlinear onset of sustained hunting is 1.051 against the linear 1.026 at β = 0 (the
/// Coulomb band and the D/A's steps hold a small oscillation until it grows past them), so
/// 0.05 covers it.
const MAP_MARGIN: f64 = 0.05;

#[test]
fn the_nonlinear_map_agrees_with_the_linear_boundary_away_from_it() {
    let base = LoopParams::default();
    let mut checked = 0;
    for beta in [0.0, 0.3, 0.6, 0.9, 1.2] {
        // The map releases the weight at 60 rad/s without the auxiliary weight.
        let lin = LinearLoop {
            winch: WinchParams::default(),
            ..fig9_loop(beta)
        };
        let limit = alpha_limit(&lin).unwrap().unwrap().alpha;
        for alpha in [0.2, 0.5, 0.8, 0.9, 0.95, 1.0, 1.1] {
            let b = map_cell(&base, alpha, beta).unwrap();
            let wild = matches!(b, Behaviour::Hunts | Behaviour::RunsAway);
            if alpha < limit - MAP_MARGIN {
                assert!(!wild, "α {alpha} β {beta} below the limit {limit}: {b:?}");
                checked += 1;
            } else if alpha > limit + MAP_MARGIN {
                assert!(wild, "α {alpha} β {beta} above the limit {limit}: {b:?}");
                checked += 1;
            }
        }
    }
    assert!(checked >= 30, "{checked} cells away from the boundary");
    // β = 1 is left out above, and explained: with no drag left the linear loop keeps a pole
    // at the origin (marginal: the weight keeps any speed, Fig. 8's β = 1 record), and the
    // nonlinear run keeps its 60 rad/s, which the map calls stable (it neither rings nor grows).
    assert_eq!(map_cell(&base, 0.2, 1.0).unwrap(), Behaviour::Stable);
    assert!(fig9_loop(1.0).at_alpha(0.2).poles().unwrap()[0].re.abs() < 1e-6);
}

#[test]
fn bad_input_is_refused_by_name_and_never_reported_as_nan() {
    let msg = |l: LinearLoop| l.poles().unwrap_err().to_string();
    assert!(msg(LinearLoop {
        alpha: 2.5,
        ..fig9_loop(0.0)
    })
    .contains("alpha"));
    assert!(msg(fig9_loop(1.5)).starts_with("beta must be in [0, 1.2]"));
    assert!(msg(LinearLoop {
        alpha: f64::NAN,
        ..fig9_loop(0.0)
    })
    .contains("alpha"));
    let bad_hand = LinearLoop {
        hand: Some(HandImpedance {
            mass_kg: 5.0,
            stiffness_n_per_m: 300.0,
            damping_n_s_per_m: 20.0,
        }),
        ..fig9_loop(0.0)
    };
    assert!(msg(bad_hand).contains("hand_mass_kg"));
    let bad_order = LinearLoop {
        sensors: SensorParams {
            filter_order: 3,
            ..SensorParams::default()
        },
        ..fig9_loop(0.0)
    };
    assert!(msg(bad_order).contains("filter_order"));
    let e = map_cell(&LoopParams::default(), 1.2, 0.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("alpha must be in [0, 1.1]"), "{e}");
    assert!(stability::root_locus(&fig9_loop(0.0), 50)
        .unwrap()
        .iter()
        .all(|(_, p)| p.iter().all(|z| z.re.is_finite() && z.im.is_finite())));
}

#[test]
fn the_nonlinear_loop_honours_the_explorers_roll_off_order_and_delay() {
    use power_assist::assist::Compensation;
    use power_assist::experiments::{self as ex, Scenario};
    let run = |sensors: SensorParams| {
        let sc = Scenario::variable(
            "t",
            "t",
            Protocol::Step,
            Compensation::new(0.95, 0.0, 1.0, 1.0),
            8.0,
        );
        let p = LoopParams {
            sensors,
            ..sc.params
        };
        ex::run(p, power_assist::closed_loop::Hand::Free, 8.0).unwrap()
    };
    let nominal = ex::ringing(&run(SensorParams::default())).expect("rings at 0.95");
    let rolled = ex::ringing(&run(SensorParams {
        differentiator_rolloff_hz: 15.0,
        ..SensorParams::default()
    }))
    .expect("rings with a roll-off");
    // The nonlinear run's ringing moves with the linear mode: from about 1.5 Hz into the
    // paper's range.
    assert!(nominal > 1.3, "{nominal}");
    assert_within(
        "ringing with a 15 Hz roll-off",
        rolled,
        PAPER_HUNTING_HZ.0,
        PAPER_HUNTING_HZ.1,
    );
    let fourth = run(SensorParams {
        filter_order: 4,
        ..SensorParams::default()
    });
    let delayed = run(SensorParams {
        delay_samples: 40,
        ..SensorParams::default()
    });
    let base = run(SensorParams::default());
    let differs = |r: &[power_assist::closed_loop::Sample]| {
        r.iter()
            .zip(&base)
            .any(|(a, b)| (a.omega_rad_s - b.omega_rad_s).abs() > 0.1)
    };
    assert!(differs(&fourth) && differs(&delayed));
}

/// The stability lab's word for a loop that settles by the ringing criterion but swings past
/// its final speed: the linear step response's overshoot, against the full run's. At Fig.
/// 9(c)'s α = 0.92 the full run overshoots by 44.8 % (the report's `fig9c.overshoot`); the
/// lab beside it said "settles", which the student's own plot contradicted.
#[test]
fn the_linear_overshoot_tells_the_swing_the_ringing_word_leaves_out() {
    let at = |alpha: f64| fig9_loop(0.0).at_alpha(alpha).step_overshoot().unwrap();
    let full_run = 0.448; // reproduce's fig9c.overshoot (0.448, band 0.448..0.452)
                          // The linear loop leaves out the converters and Coulomb's switching: within a quarter.
    assert_rel("overshoot at α = 0.92", at(0.92), full_run, 0.25);
    assert!(at(0.0) < 0.05, "no compensation, no swing: {}", at(0.0));
    assert!(at(0.5) < at(0.92), "{} then {}", at(0.5), at(0.92));
}
