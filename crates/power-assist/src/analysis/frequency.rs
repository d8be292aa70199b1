//! The linearised loop's frequency response: what the hand feels, as the admittance
//! Y(s) = θ̇(s) / T_o(s) (the drum's velocity per torque of the hand at the drum), beside the
//! rig's own and the one eq. (16) aims at; and the loop gain with its gain and phase margins.
//!
//! The loop is [`LinearLoop`], the stability lab's: the same states, so the margins reach zero
//! where its poles cross into the right half-plane. Cut at the motor's torque
//! ([`LinearLoop::open_loop`]), the loop gain is L(s) = c (sI − A_o)⁻¹ b, and the felt
//! admittance is Y = P / (1 − L) with P the rig's own admittance: the assist is positive
//! feedback (the motor adds to the hand), so the critical point is L = +1, not −1.
//!
//! The margins, for this loop (docs/frequency-response.md says more):
//!
//! - **gain margin**: how much the whole law (α and β together) could be scaled before the loop
//!   hunts or runs away, −20 log₁₀ L at the frequencies where L is real and positive (the
//!   largest such L counts; at 0 Hz, L = κ β F̂_b / F_b). At β = 0 the loop gain is α times a
//!   fixed function, so α × 10^(GM/20) is the α limit. The same above 0 Hz only is the
//!   margin to hunting ([`Bode::hunting_margin`]): at β = 1 the drag is all cancelled, L(0) = 1,
//!   and the gain margin is 0 dB at 0 Hz whatever α is.
//! - **phase margin**: the smallest phase shift, lag or lead, that would put L on +1 at a
//!   frequency where |L| ≥ 1 (negative, minus the shift that would clear it, once L holds +1
//!   there), over the frequencies above 0 Hz (no phase shift moves the real L(0)). None where
//!   |L| stays below 1: no phase shift makes that loop hunt. For this loop |L| peaks at about
//!   0.99 α, so there is a phase margin only from α ≈ 1.01; and the shift that makes it hunt
//!   is a lead there, not a lag (more delay raises the α limit).
//! - **modulus margin**: min |1 − L|, how close L comes to +1, at every setting; 1 / it is the
//!   peak of the sensitivity |S| = |Y / P|, the most the loop amplifies what the hand feels.
//!
//! Sampling and quantisation are left out, as in the stability lab; a delay of N periods is its
//! first-order Padé approximant.

use nalgebra::{Complex, DMatrix, DVector};

use crate::stability::{LinearLoop, OpenLoop, StabilityError};

/// The Bode plots' frequencies, 0.01 to 100 Hz: the plant's corner (F_b / 2πJ = 0.35 Hz)
/// to well past the 10 Hz filters.
pub const BODE_RANGE_HZ: (f64, f64) = (0.01, 100.0);
/// Points per decade of the Bode plots.
pub const BODE_POINTS_PER_DECADE: usize = 40;
/// The margins are searched over a wider range (a crossing at 0.001 Hz or 1 kHz still counts)
/// on a finer grid, each crossing then refined by bisection.
pub const MARGIN_RANGE_HZ: (f64, f64) = (1e-3, 1e3);
/// Points per decade of the margins' search.
pub const MARGIN_POINTS_PER_DECADE: usize = 400;
/// Bisection steps refining a crossing (a factor 2⁻⁴⁰ of one grid step in frequency).
const BISECTIONS: usize = 40;

/// One frequency response: the magnitude in dB and the phase in degrees (continuous along the
/// frequencies, 0 at the first where that is possible) at each frequency.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Response {
    /// The frequencies (Hz).
    pub frequency_hz: Vec<f64>,
    /// 20 log₁₀ |H|.
    pub magnitude_db: Vec<f64>,
    /// arg H, unwrapped.
    pub phase_deg: Vec<f64>,
}

impl Response {
    fn of(frequencies: &[f64], values: &[Complex<f64>]) -> Self {
        let mut phase = Vec::with_capacity(values.len());
        let mut last: Option<f64> = None;
        for v in values {
            let mut p = v.arg().to_degrees();
            if let Some(q) = last {
                p += 360.0 * ((q - p) / 360.0).round();
            }
            phase.push(p);
            last = Some(p);
        }
        Self {
            frequency_hz: frequencies.to_vec(),
            magnitude_db: values.iter().map(|v| 20.0 * v.norm().log10()).collect(),
            phase_deg: phase,
        }
    }
}

/// A margin and the frequency it is read at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Margin {
    /// dB for the gain margin, degrees for the phase margin.
    pub value: f64,
    /// Where it is read (Hz; 0 for the gain margin at 0 Hz).
    pub frequency_hz: f64,
}

/// The frequency responses of one setting.
#[derive(Debug, Clone, PartialEq)]
pub struct Bode {
    /// What the hand feels, Y = θ̇ / T_o, in dB re 1 rad/(s·N·m).
    pub admittance: Response,
    /// The rig with the motor off (the same plant, with the hand if one holds it).
    pub rig: Response,
    /// What eq. (16) aims at with perfect sensors: 1 / ((J − κ α Ĵ) s + F_b − κ β F̂_b).
    /// `None` where that leaves neither inertia nor drag (no finite admittance).
    pub ideal: Option<Response>,
    /// The loop gain L (dimensionless) of the loop cut at the motor's torque; `None` when the
    /// law feeds nothing back (α = β = 0: L = 0, no finite dB).
    pub loop_gain: Option<Response>,
    /// The gain margin (dB); `None` if L is nowhere real and positive.
    pub gain_margin: Option<Margin>,
    /// The gain margin above 0 Hz only (dB): how far the law may be scaled before the loop
    /// hunts. At β = 1, L(0) = 1 and the gain margin is 0 dB at 0 Hz (no drag left: the
    /// weight coasts), while this one still reads the hunting.
    pub hunting_margin: Option<Margin>,
    /// The phase margin (degrees); `None` if |L| stays below 1 above 0 Hz.
    pub phase_margin: Option<Margin>,
    /// The modulus margin min |1 − L| over the frequencies (dimensionless): how close L comes to
    /// +1, defined at every setting. 1 / it is the peak of |S| = |Y / P|, how much the loop
    /// amplifies the rig's admittance at the worst frequency; `None` with the law off.
    pub modulus_margin: Option<Margin>,
}

/// c (sI − A)⁻¹ b at s = j 2π f (f = 0: −c A⁻¹ b); `None` if sI − A is singular there.
/// Gaussian elimination with partial pivoting, written out: a loop of at most 16 states, and
/// no complex-matrix code in the page's module.
pub fn transfer(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    c: &DVector<f64>,
    frequency_hz: f64,
) -> Option<Complex<f64>> {
    let n = a.nrows();
    let w = std::f64::consts::TAU * frequency_hz;
    // Row-major [sI − A | b].
    let mut m: Vec<Complex<f64>> = Vec::with_capacity(n * (n + 1));
    for i in 0..n {
        for k in 0..n {
            m.push(Complex::new(-a[(i, k)], if i == k { w } else { 0.0 }));
        }
        m.push(Complex::new(b[i], 0.0));
    }
    let at = |i: usize, k: usize| i * (n + 1) + k;
    for col in 0..n {
        let pivot =
            (col..n).max_by(|&p, &q| m[at(p, col)].norm().total_cmp(&m[at(q, col)].norm()))?;
        if m[at(pivot, col)].norm() == 0.0 {
            return None;
        }
        if pivot != col {
            for k in 0..=n {
                m.swap(at(pivot, k), at(col, k));
            }
        }
        let inv = m[at(col, col)].inv();
        for i in col + 1..n {
            let f = m[at(i, col)] * inv;
            if f.norm() == 0.0 {
                continue;
            }
            for k in col..=n {
                let v = m[at(col, k)];
                m[at(i, k)] -= f * v;
            }
        }
    }
    let mut x = vec![Complex::new(0.0, 0.0); n];
    for i in (0..n).rev() {
        let mut v = m[at(i, n)];
        for k in i + 1..n {
            v -= m[at(i, k)] * x[k];
        }
        x[i] = v / m[at(i, i)];
    }
    let y: Complex<f64> = c.iter().zip(&x).map(|(ck, xk)| xk * *ck).sum();
    (y.re.is_finite() && y.im.is_finite()).then_some(y)
}

/// `n_per_decade` log-spaced frequencies from `lo` to `hi` (both included).
pub fn log_frequencies((lo, hi): (f64, f64), n_per_decade: usize) -> Vec<f64> {
    let decades = (hi / lo).log10();
    let n = (decades * n_per_decade as f64).round().max(1.0) as usize;
    (0..=n)
        .map(|k| lo * 10f64.powf(decades * k as f64 / n as f64))
        .collect()
}

/// The loop gain L at `frequency_hz`.
fn loop_gain(o: &OpenLoop, frequency_hz: f64) -> Option<Complex<f64>> {
    transfer(&o.state_matrix, &o.input, &o.output, frequency_hz)
}

/// The frequency responses and margins of `l` on [`BODE_RANGE_HZ`]. Refuses bad parameters
/// by name; a loop singular at a plotted frequency (a pole on the imaginary axis there) is
/// [`StabilityError::Singular`].
pub fn bode(l: &LinearLoop) -> Result<Bode, StabilityError> {
    l.validate()?;
    let f = log_frequencies(BODE_RANGE_HZ, BODE_POINTS_PER_DECADE);
    let a = l.state_matrix();
    let b = l.input_vector();
    let o = l.open_loop();
    let mut omega = DVector::<f64>::zeros(a.nrows());
    omega[0] = 1.0;
    let at = |m: &DMatrix<f64>, c: &DVector<f64>| -> Result<Vec<Complex<f64>>, StabilityError> {
        f.iter()
            .map(|&x| transfer(m, &b, c, x).ok_or(StabilityError::Singular))
            .collect()
    };
    let admittance = at(&a, &omega)?;
    let rig = at(&o.state_matrix, &omega)?;
    let gains = at(&o.state_matrix, &o.output)?;
    let m = margins_of(&o);
    Ok(Bode {
        admittance: Response::of(&f, &admittance),
        rig: Response::of(&f, &rig),
        ideal: ideal(l, &f).map(|v| Response::of(&f, &v)),
        loop_gain: gains
            .iter()
            .all(|v| v.norm() > 0.0)
            .then(|| Response::of(&f, &gains)),
        gain_margin: m.gain_margin,
        hunting_margin: m.hunting_margin,
        phase_margin: m.phase_margin,
        modulus_margin: m.modulus_margin,
    })
}

/// The loop gain's four margins, as [`Bode`] has them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Margins {
    /// [`Bode::gain_margin`].
    pub gain_margin: Option<Margin>,
    /// [`Bode::hunting_margin`].
    pub hunting_margin: Option<Margin>,
    /// [`Bode::phase_margin`].
    pub phase_margin: Option<Margin>,
    /// [`Bode::modulus_margin`].
    pub modulus_margin: Option<Margin>,
}

/// The margins of `l` alone, without the plotted responses: for a reader of the numbers (the
/// loop-gain lesson's observation, asked every 30 frames). Refuses bad parameters by name.
pub fn margins(l: &LinearLoop) -> Result<Margins, StabilityError> {
    l.validate()?;
    Ok(margins_of(&l.open_loop()))
}

fn margins_of(o: &OpenLoop) -> Margins {
    let sweep = sweep(o);
    let (gain_margin, hunting_margin) = gain_margins(o, &sweep);
    Margins {
        gain_margin,
        hunting_margin,
        phase_margin: phase_margin(o, &sweep),
        modulus_margin: modulus_margin(o, &sweep),
    }
}

/// The admittance eq. (16) aims at with perfect sensors (the hand's impedance, if any, added),
/// at each frequency; `None` where it is infinite at some frequency.
fn ideal(l: &LinearLoop, f: &[f64]) -> Option<Vec<Complex<f64>>> {
    let r = l.winch.drum_radius_m;
    let j_rig = l.winch.inertia_kg_m2();
    let (mass, c_hand, k_hand) = l.hand.map_or((0.0, 0.0, 0.0), |h| {
        (
            h.mass_kg * r * r,
            h.damping_n_s_per_m * r * r,
            h.stiffness_n_per_m * r * r,
        )
    });
    let kappa = 1.0 + l.mismatch.actuator_gain;
    let fb = l.winch.viscous_nm_s_per_rad;
    let felt_j = j_rig + mass - kappa * l.alpha * j_rig * (1.0 + l.mismatch.inertia);
    let felt_fb = fb + c_hand - kappa * l.beta * fb * (1.0 + l.mismatch.viscous);
    f.iter()
        .map(|&x| {
            let s = Complex::new(0.0, std::f64::consts::TAU * x);
            let z = s * felt_j + felt_fb + k_hand / s;
            (z.norm() > 1e-12 * (j_rig * s.norm() + fb)).then(|| z.inv())
        })
        .collect()
}

/// Bisects `g` (a sign change between `lo` and `hi`) to the crossing's frequency.
fn bisect(mut lo: f64, mut hi: f64, g: impl Fn(f64) -> Option<f64>) -> Option<f64> {
    let below = g(lo)? < 0.0;
    for _ in 0..BISECTIONS {
        let mid = (lo * hi).sqrt();
        if (g(mid)? < 0.0) == below {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some((lo * hi).sqrt())
}

/// L on [`MARGIN_RANGE_HZ`]'s grid, evaluated once for every margin: (frequency, L).
fn sweep(o: &OpenLoop) -> Vec<(f64, Complex<f64>)> {
    log_frequencies(MARGIN_RANGE_HZ, MARGIN_POINTS_PER_DECADE)
        .into_iter()
        .filter_map(|x| loop_gain(o, x).map(|v| (x, v)))
        .collect()
}

/// The frequencies of the sweep where `g(L)` changes sign, refined.
fn crossings(o: &OpenLoop, sweep: &[(f64, Complex<f64>)], g: fn(Complex<f64>) -> f64) -> Vec<f64> {
    sweep
        .windows(2)
        .filter(|w| (g(w[0].1) < 0.0) != (g(w[1].1) < 0.0))
        .filter_map(|w| bisect(w[0].0, w[1].0, |x| loop_gain(o, x).map(g)))
        .collect()
}

/// The gain margins: −20 log₁₀ of the largest real, positive L, 0 Hz included (the first), and
/// above 0 Hz only (the second: the margin to hunting, where L turns real through the
/// sensors' lag).
fn gain_margins(o: &OpenLoop, sweep: &[(f64, Complex<f64>)]) -> (Option<Margin>, Option<Margin>) {
    let swings: Vec<(f64, f64)> = crossings(o, sweep, |v| v.im)
        .into_iter()
        .filter_map(|x| loop_gain(o, x).map(|v| (v.re, x)))
        .collect();
    let largest = |c: &mut dyn Iterator<Item = (f64, f64)>| {
        c.filter(|(re, _)| *re > 1e-12)
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(re, x)| Margin {
                value: -20.0 * re.log10(),
                frequency_hz: x,
            })
    };
    let dc = loop_gain(o, 0.0).map(|v| (v.re, 0.0));
    (
        largest(&mut swings.iter().copied().chain(dc)),
        largest(&mut swings.iter().copied()),
    )
}

/// The phase margin: over each stretch of frequencies where |L| ≥ 1, the smallest phase shift,
/// lag or lead, that would bring L onto +1 there; negative, minus the smallest shift that
/// would clear it, where a stretch already holds +1 (the loop hunts). The smallest counts;
/// `None` where |L| stays below 1 (no shift of phase makes such a loop hunt).
fn phase_margin(o: &OpenLoop, sweep: &[(f64, Complex<f64>)]) -> Option<Margin> {
    let mut best: Option<Margin> = None;
    // (frequency, |L|, unwrapped phase) along the grid. A stretch that reaches 0 Hz is left
    // out: L(0) is real, no phase shift moves it, and whether it passes +1 is the gain
    // margin's to say (β > 1 runs away; at β = 1 the weight coasts).
    let mut points: Vec<(f64, f64, f64)> = Vec::with_capacity(sweep.len());
    let mut last: Option<f64> = None;
    for &(x, v) in sweep {
        let mut p = v.arg().to_degrees();
        if let Some(q) = last {
            p += 360.0 * ((q - p) / 360.0).round();
        }
        last = Some(p);
        points.push((x, v.norm(), p));
    }
    let mut k = 0;
    while k < points.len() {
        if points[k].1 < 1.0 {
            k += 1;
            continue;
        }
        // One stretch with |L| ≥ 1: the phases it covers, its ends refined to |L| = 1.
        let start = k;
        while k < points.len() && points[k].1 >= 1.0 {
            k += 1;
        }
        if start == 0 {
            continue;
        }
        let mut span: Vec<(f64, f64)> = points[start..k].iter().map(|p| (p.2, p.0)).collect();
        let unity = |x: f64| loop_gain(o, x).map(|v| v.norm() - 1.0);
        let mut edge = |a: usize, b: usize| {
            let (pa, pb) = (points[a], points[b]);
            if let Some(x) = bisect(pa.0, pb.0, unity) {
                if let Some(v) = loop_gain(o, x) {
                    let near = if pa.1 >= 1.0 { pa.2 } else { pb.2 };
                    let mut p = v.arg().to_degrees();
                    p += 360.0 * ((near - p) / 360.0).round();
                    span.push((p, x));
                }
            }
        };
        edge(start - 1, start);
        if k < points.len() {
            edge(k - 1, k);
        }
        let m = stretch_margin(&span);
        if best.is_none_or(|b| m.value < b.value) {
            best = Some(m);
        }
    }
    best
}

/// The margin of one stretch, from the (unwrapped phase, frequency) points it covers: the
/// distance of its phases from the nearest multiple of 360° outside them, or minus the
/// distance to clear the multiple inside them (−180° if they span a whole turn).
fn stretch_margin(span: &[(f64, f64)]) -> Margin {
    let lo = span.iter().copied().min_by(|a, b| a.0.total_cmp(&b.0));
    let hi = span.iter().copied().max_by(|a, b| a.0.total_cmp(&b.0));
    let (Some(lo), Some(hi)) = (lo, hi) else {
        return Margin {
            value: -180.0,
            frequency_hz: 0.0,
        };
    };
    let turn_above = 360.0 * (lo.0 / 360.0).ceil();
    if hi.0 - lo.0 >= 360.0 {
        return Margin {
            value: -180.0,
            frequency_hz: lo.1,
        };
    }
    if turn_above <= hi.0 {
        // +1 inside the stretch: the smaller shift that takes it out.
        let (to_lo, to_hi) = (turn_above - lo.0, hi.0 - turn_above);
        return if to_lo <= to_hi {
            Margin {
                value: -to_lo,
                frequency_hz: lo.1,
            }
        } else {
            Margin {
                value: -to_hi,
                frequency_hz: hi.1,
            }
        };
    }
    let (below, above) = (lo.0 - (turn_above - 360.0), turn_above - hi.0);
    if below <= above {
        Margin {
            value: below,
            frequency_hz: lo.1,
        }
    } else {
        Margin {
            value: above,
            frequency_hz: hi.1,
        }
    }
}

/// The modulus margin: the least |1 − L| over [`MARGIN_RANGE_HZ`] and 0 Hz, refined around the
/// grid's least by golden-section search.
fn modulus_margin(o: &OpenLoop, sweep: &[(f64, Complex<f64>)]) -> Option<Margin> {
    let distance = |x: f64| loop_gain(o, x).map(|v| (Complex::new(1.0, 0.0) - v).norm());
    if loop_gain(o, 1.0).is_none_or(|v| v.norm() == 0.0) {
        return None;
    }
    let (k, d) = sweep
        .iter()
        .enumerate()
        .map(|(k, (_, v))| (k, (Complex::new(1.0, 0.0) - v).norm()))
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    let grid: Vec<f64> = sweep.iter().map(|p| p.0).collect();
    let mut best = Margin {
        value: d,
        frequency_hz: grid[k],
    };
    if let (Some(&lo), Some(&hi)) = (grid.get(k.saturating_sub(1)), grid.get(k + 1)) {
        // Golden-section search in log frequency between the neighbours.
        let (mut a, mut b) = (lo.ln(), hi.ln());
        let g = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..BISECTIONS {
            let (c, e) = (b - g * (b - a), a + g * (b - a));
            match (distance(c.exp()), distance(e.exp())) {
                (Some(dc), Some(de)) if dc < de => b = e,
                (Some(_), Some(_)) => a = c,
                _ => break,
            }
        }
        let x = (0.5 * (a + b)).exp();
        if let Some(d) = distance(x).filter(|d| *d < best.value) {
            best = Margin {
                value: d,
                frequency_hz: x,
            };
        }
    }
    if let Some(d) = distance(0.0).filter(|d| *d < best.value) {
        best = Margin {
            value: d,
            frequency_hz: 0.0,
        };
    }
    Some(best)
}
