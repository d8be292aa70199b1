//! Sec. 4.4's stability sweeps: velocity reversals, the visible-ringing and the
//! sustained-instability criteria, the α sweep (scan, then refine) and eq. (7)'s gain scan.

use super::metrics::{oscillation_amplitude_of, oscillation_frequency_of, VelocityRecord};
use super::{run_velocities, Protocol, Scenario, START_THETA_RAD};
use crate::assist::{AssistLaw, Compensation};
use crate::closed_loop::{Hand, LoopParams, Sample};
use crate::error::ParamError;
use crate::paper;
use crate::plant::WinchParams;

/// Times of the velocity reversals of a record: the turning points of the recorded velocity,
/// each counted once the velocity has come back from it by more than `hysteresis_rad_s` (the
/// first move away from the start only sets the direction). So a reversal is a turning point
/// followed by a swing back of at least the hysteresis.
pub fn reversals(samples: &[Sample], hysteresis_rad_s: f64) -> Vec<f64> {
    reversals_of(samples.points(), hysteresis_rad_s)
}

/// [`reversals`] of any (time, velocity) record: the linear model's step response counts its
/// reversals by the same rule.
pub fn reversals_of(
    record: impl IntoIterator<Item = (f64, f64)>,
    hysteresis_rad_s: f64,
) -> Vec<f64> {
    let mut points = record.into_iter();
    let Some(first) = points.next() else {
        return Vec::new();
    };
    let mut found = Reversals::new(first, hysteresis_rad_s);
    points.filter_map(|p| found.next(p)).collect()
}

/// [`reversals_of`] one point at a time: a reversal, once found, stays found, so a record's
/// first reversals are those of any longer record that begins with it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reversals {
    hysteresis_rad_s: f64,
    /// +1 rising (tracking a maximum), −1 falling (tracking a minimum), 0 not yet known.
    dir: f64,
    /// The extremum tracked, and when.
    ext: f64,
    t_ext: f64,
    /// The range seen before the direction is known.
    lo: f64,
    hi: f64,
}

impl Reversals {
    /// The count from the record's first point (t, θ̇).
    pub fn new((t0, v0): (f64, f64), hysteresis_rad_s: f64) -> Self {
        Self {
            hysteresis_rad_s,
            dir: 0.0,
            ext: v0,
            t_ext: t0,
            lo: v0,
            hi: v0,
        }
    }

    /// The next point; the time of the turning point it completes as a reversal, if it does.
    pub fn next(&mut self, (t, v): (f64, f64)) -> Option<f64> {
        let h = self.hysteresis_rad_s;
        if self.dir == 0.0 {
            self.lo = self.lo.min(v);
            self.hi = self.hi.max(v);
            if v - self.lo > h {
                (self.dir, self.ext, self.t_ext) = (1.0, v, t);
            } else if self.hi - v > h {
                (self.dir, self.ext, self.t_ext) = (-1.0, v, t);
            }
        } else if (v - self.ext) * self.dir > 0.0 {
            (self.ext, self.t_ext) = (v, t);
        } else if (self.ext - v) * self.dir > h {
            let at = self.t_ext;
            (self.dir, self.ext, self.t_ext) = (-self.dir, v, t);
            return Some(at);
        }
        None
    }
}

/// Frequency of a train of reversals: two reversals a period.
pub fn reversal_frequency(times: &[f64]) -> f64 {
    match (times.first(), times.last()) {
        (Some(a), Some(b)) if times.len() >= 2 && b > a => {
            (times.len() - 1) as f64 / (2.0 * (b - a))
        }
        _ => 0.0,
    }
}

/// Visible ringing (what the paper's records show as hunting): at least
/// [`RINGING_MIN_REVERSALS`] velocity reversals (see [`reversals`]) with swings back of more
/// than [`RINGING_MIN_SWING_RAD_S`] within the record. Returns the ringing frequency.
pub fn ringing(samples: &[Sample]) -> Option<f64> {
    ringing_of(samples)
}

/// [`ringing`] of any [`VelocityRecord`].
pub fn ringing_of<R: VelocityRecord + ?Sized>(record: &R) -> Option<f64> {
    let r = reversals_of(record.points(), RINGING_MIN_SWING_RAD_S);
    (r.len() >= RINGING_MIN_REVERSALS).then(|| reversal_frequency(&r))
}

/// Visible ringing needs this many reversals: two whole cycles, more than one overshoot and
/// its rebound.
pub const RINGING_MIN_REVERSALS: usize = 4;
/// A reversal counts when the swing exceeds 2 rad/s (7 % of Fig. 7(a)'s 28 rad/s, 124 A/D
/// steps: a line width and more on a record of the paper's scale).
pub const RINGING_MIN_SWING_RAD_S: f64 = 2.0;

/// Sustained instability: in the last 4 s of an 8 s record, an oscillation of more than
/// [`HUNTING_MIN_AMPLITUDE_RAD_S`] that does not decay by more than 20 % from one 2 s window
/// to the next. Returns its frequency.
pub fn hunting(samples: &[Sample]) -> Option<f64> {
    hunting_of(samples)
}

/// [`hunting`] of any [`VelocityRecord`].
pub fn hunting_of<R: VelocityRecord + ?Sized>(record: &R) -> Option<f64> {
    let [a1, a2] = HUNTING_WINDOWS_S.map(|(t0, t1)| oscillation_amplitude_of(record, t0, t1));
    sustained(a1, a2)
        .then(|| oscillation_frequency_of(record, HUNTING_WINDOWS_S[0].0, HUNTING_WINDOWS_S[1].1))
}

/// The two 2 s windows [`hunting`] compares: the last 4 s of an 8 s record, in halves.
pub const HUNTING_WINDOWS_S: [(f64, f64); 2] = [(4.0, 6.0), (6.0, 8.0)];

/// [`hunting`]'s test of the oscillation's amplitudes in its two windows, the earlier and
/// the later: more than [`HUNTING_MIN_AMPLITUDE_RAD_S`], decayed by no more than 20 %.
pub fn sustained(earlier_rad_s: f64, later_rad_s: f64) -> bool {
    later_rad_s > HUNTING_MIN_AMPLITUDE_RAD_S && later_rad_s >= 0.8 * earlier_rad_s
}

/// Hunting must exceed 1 rad/s amplitude (3.5 % of Fig. 7(a)'s 28 rad/s, 30 A/D steps).
pub const HUNTING_MIN_AMPLITUDE_RAD_S: f64 = 1.0;
/// Length of each run of the α sweep.
pub const SWEEP_RUN_S: f64 = 8.0;
/// The α sweep's coarse grid: from 0.60 to 1.20 in steps of 0.02.
pub const SWEEP_GRID: (f64, f64, f64) = (0.60, 1.20, 0.02);
/// Around the linear loop's α limit the regimes change within a few thousandths (a hunting
/// band 0.005 wide at β = 0), so the sweep also scans this far on either side of it ...
pub const SWEEP_DENSE_HALF_WIDTH: f64 = 0.06;
/// ... on this finer grid, narrower than any band the model shows there.
pub const SWEEP_DENSE_STEP: f64 = 0.002;
/// Wherever two neighbouring points of the scan differ in [`Regime`], the sweep bisects
/// between them down to this resolution.
pub const SWEEP_RESOLUTION: f64 = 1e-3;
/// A weight at rest (recorded velocity within one 12-bit A/D step of 0.032 rad/s) over this
/// last part of the record is held by static friction.
pub const STICK_MIN_S: f64 = 1.0;

/// What an 8 s Fig. 9 record does at one α: the classes the sweep separates into bands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Regime {
    /// No visible ringing ([`ringing`] fails) and the weight still moves or settled.
    Settles,
    /// Visible ringing that dies out: [`ringing`] but not [`hunting`].
    Rings,
    /// Step protocol: the weight reversed (fewer times than ringing needs) and is at rest for
    /// the last [`STICK_MIN_S`] although the auxiliary weight pulls: static friction holds it
    /// (see [`sticks`]).
    Sticks,
    /// Sustained oscillation: [`hunting`].
    Hunts,
}

impl Regime {
    /// Its name in the JSON and the docs.
    pub fn name(self) -> &'static str {
        match self {
            Self::Settles => "settles",
            Self::Rings => "rings",
            Self::Sticks => "sticks",
            Self::Hunts => "hunts",
        }
    }
}

/// The velocity turned (one [`reversals`] of more than [`RINGING_MIN_SWING_RAD_S`]) and the
/// recorded velocity stayed within one A/D step of zero over the last [`STICK_MIN_S`]. In the
/// step protocol just above the linear limit this is a trap: the first swing back takes the
/// weight to a stop; the Coulomb compensation's direction, taken from the filtered velocity,
/// has turned to raising by then (the filter undershoots past the rest band, or the weight
/// swings up first), and at rest −F̂_c cancels the auxiliary weight's pull, so nothing is left
/// to overcome static friction.
pub fn sticks(samples: &[Sample]) -> bool {
    sticks_of(samples)
}

/// [`sticks`] of any [`VelocityRecord`].
pub fn sticks_of<R: VelocityRecord + ?Sized>(record: &R) -> bool {
    let Some(end) = record.end_s() else {
        return false;
    };
    let still = record
        .points()
        .filter(|(t, _)| *t >= end - STICK_MIN_S)
        .all(|(_, v)| v.abs() < 2.0 * paper::AD_VELOCITY_LIMIT_RAD_S / 4096.0);
    end >= STICK_MIN_S
        && still
        && !reversals_of(record.points(), RINGING_MIN_SWING_RAD_S).is_empty()
}

/// Classifies a record of this protocol: hunts, else rings, else sticks (the step protocol
/// only: in the damping protocol nothing drives the weight, and at rest is where it settles),
/// else settles; with the frequency of the oscillation for the two that have one.
pub fn regime(samples: &[Sample], protocol: Protocol) -> (Regime, Option<f64>) {
    regime_of(samples, protocol)
}

/// [`regime`] of any [`VelocityRecord`].
pub fn regime_of<R: VelocityRecord + ?Sized>(
    record: &R,
    protocol: Protocol,
) -> (Regime, Option<f64>) {
    if let Some(f) = hunting_of(record) {
        (Regime::Hunts, Some(f))
    } else if let Some(f) = ringing_of(record) {
        (Regime::Rings, Some(f))
    } else if protocol == Protocol::Step && sticks_of(record) {
        (Regime::Sticks, None)
    } else {
        (Regime::Settles, None)
    }
}

/// A run of neighbouring α with one regime.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// The regime.
    pub regime: Regime,
    /// Its first α (to [`SWEEP_RESOLUTION`] where the regime below differs).
    pub from_alpha: f64,
    /// Its last α.
    pub to_alpha: f64,
    /// The oscillation's frequency at `from_alpha`, for ringing and hunting.
    pub frequency_hz: Option<f64>,
}

/// The onset of one criterion found by the sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Onset {
    /// Smallest α (to [`SWEEP_RESOLUTION`]) that meets the criterion.
    pub alpha: f64,
    /// Frequency of the oscillation there.
    pub frequency_hz: f64,
}

/// What one sweep found: its bands over the whole grid, in order of α, and the onsets read
/// from them.
#[derive(Debug, Clone, PartialEq)]
pub struct Onsets {
    /// Every band, from the grid's first α to its last.
    pub bands: Vec<Band>,
    /// Visible ringing: the first band that meets [`ringing`] (rings or hunts).
    pub ringing: Option<Onset>,
    /// Sustained instability: the first band that hunts.
    pub hunting: Option<Onset>,
    /// The first band, after that, where the weight reverses and sticks: (first α, last α).
    pub stick_band: Option<(f64, f64)>,
    /// The hunting band after the stick band.
    pub hunting_again: Option<Onset>,
}

impl Onsets {
    fn from_bands(bands: Vec<Band>) -> Self {
        let onset = |b: &Band| {
            b.frequency_hz.map(|f| Onset {
                alpha: b.from_alpha,
                frequency_hz: f,
            })
        };
        let ringing = bands
            .iter()
            .find(|b| matches!(b.regime, Regime::Rings | Regime::Hunts))
            .and_then(onset);
        let first_hunt = bands.iter().position(|b| b.regime == Regime::Hunts);
        let stick =
            first_hunt.and_then(|h| (h..bands.len()).find(|&i| bands[i].regime == Regime::Sticks));
        let hunting_again = stick.and_then(|s| {
            bands[s..]
                .iter()
                .find(|b| b.regime == Regime::Hunts)
                .and_then(onset)
        });
        Self {
            ringing,
            hunting: first_hunt.and_then(|h| onset(&bands[h])),
            stick_band: stick.map(|s| (bands[s].from_alpha, bands[s].to_alpha)),
            hunting_again,
            bands,
        }
    }
}

/// The α sweep of Sec. 4.4 for one protocol (Fig. 9's step or damping), this β (γ = δ = 1)
/// and these base parameters (sensors, hats, torque source). The regimes are not monotonic in
/// α (the weight can reverse and stick between hunting bands), so every α of [`SWEEP_GRID`]
/// and of the dense grid around `linear_limit` (± [`SWEEP_DENSE_HALF_WIDTH`] on
/// [`SWEEP_DENSE_STEP`]) is classified by [`regime`], and every pair of neighbours that differ
/// is bisected to [`SWEEP_RESOLUTION`]. The runs go on up to `threads` threads (1 on the
/// page); the result does not depend on the count.
pub fn alpha_sweep(
    protocol: Protocol,
    beta: f64,
    base: &LoopParams,
    linear_limit: Option<f64>,
    threads: usize,
) -> Result<Onsets, ParamError> {
    let sweep = Sweep {
        protocol,
        beta,
        base,
        threads,
    };
    let mut grid = grid_points(SWEEP_GRID);
    if let Some(l) = linear_limit {
        let (lo, hi) = (l - SWEEP_DENSE_HALF_WIDTH, l + SWEEP_DENSE_HALF_WIDTH);
        let k0 = (lo / SWEEP_DENSE_STEP).ceil();
        let k1 = (hi / SWEEP_DENSE_STEP).floor();
        grid.extend(
            (k0 as i64..=k1 as i64)
                .map(|k| snap(k as f64 * SWEEP_DENSE_STEP))
                .filter(|a| (SWEEP_GRID.0..=SWEEP_GRID.1).contains(a)),
        );
    }
    grid.sort_by(f64::total_cmp);
    grid.dedup();
    Ok(Onsets::from_bands(sweep.bands(grid)?))
}

/// The points lo, lo + step, … hi of a grid, each to 1e-9.
fn grid_points((lo, hi, step): (f64, f64, f64)) -> Vec<f64> {
    let n = ((hi - lo) / step).round() as usize;
    (0..=n)
        .map(|k| snap((lo + step * k as f64).min(hi)))
        .collect()
}

/// α to 1e-9, so that points of two grids that are the same number are one point.
fn snap(alpha: f64) -> f64 {
    (alpha * 1e9).round() / 1e9
}

/// One α sweep's set-up: the protocol, β and the base parameters every run shares.
struct Sweep<'a> {
    protocol: Protocol,
    beta: f64,
    base: &'a LoopParams,
    threads: usize,
}

/// One classified α.
type Point = (f64, Regime, Option<f64>);

impl Sweep<'_> {
    /// The (t, recorded θ̇) record at this α (γ = δ = 1).
    fn run_at(&self, alpha: f64) -> Result<Vec<(f64, f64)>, ParamError> {
        let sc = Scenario::variable(
            "sweep",
            "α sweep",
            self.protocol,
            Compensation::new(alpha, self.beta, 1.0, 1.0),
            SWEEP_RUN_S,
        );
        let params = LoopParams {
            sensors: self.base.sensors,
            hat_errors: self.base.hat_errors,
            torque_source: self.base.torque_source,
            ..sc.params
        };
        run_velocities(params, Hand::Free, SWEEP_RUN_S)
    }

    /// Each α classified, in order, on up to `threads` threads.
    fn classify(&self, alphas: &[f64]) -> Result<Vec<Point>, ParamError> {
        let one = |a: f64| {
            self.run_at(a)
                .map(|s| regime_of(s.as_slice(), self.protocol))
                .map(|(r, f)| (a, r, f))
        };
        crate::parallel::map(alphas, self.threads, |&a| one(a))
            .into_iter()
            .collect()
    }

    /// The grid classified, then every change of regime between neighbours bisected to
    /// [`SWEEP_RESOLUTION`], merged into bands.
    fn bands(&self, grid: Vec<f64>) -> Result<Vec<Band>, ParamError> {
        let mut points = self.classify(&grid)?;
        loop {
            let mids: Vec<f64> = points
                .windows(2)
                .filter(|w| w[0].1 != w[1].1 && w[1].0 - w[0].0 > SWEEP_RESOLUTION + 1e-9)
                .map(|w| snap(0.5 * (w[0].0 + w[1].0)))
                .collect();
            if mids.is_empty() {
                break;
            }
            points.extend(self.classify(&mids)?);
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        let mut bands: Vec<Band> = Vec::new();
        for (alpha, regime, frequency_hz) in points {
            match bands.last_mut() {
                Some(b) if b.regime == regime => b.to_alpha = alpha,
                _ => bands.push(Band {
                    regime,
                    from_alpha: alpha,
                    to_alpha: alpha,
                    frequency_hz,
                }),
            }
        }
        Ok(bands)
    }
}

/// The grid of the eq. (7) gain scan: G from 1.5 to 50 in steps of 0.5.
pub const GAIN_GRID: (f64, f64, f64) = (1.5, 50.0, 0.5);

/// Which constant-gain law a gain scan runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GainForm {
    /// Eq. (7), current detection (Fig. 3): the measured current is fed back through (G − 1).
    Current,
    /// Eq. (13), voltage command (Fig. 4): no measured current in the loop.
    Voltage,
}

/// What a gain scan found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GainScan {
    /// The G just below the first that rings; `None` if the grid's first G rings, the grid's
    /// end if none does.
    pub max_quiet_gain: Option<f64>,
    /// The ringing frequency at the first G that rings.
    pub ringing_frequency_hz: Option<f64>,
}

/// The constant-gain law of this form (eq. 7 or 13) run on the damping protocol of Sec. 4.3
/// (60 rad/s, no auxiliary weight, 3 s) at each G of [`GAIN_GRID`], judged by [`ringing`].
pub fn gain_scan(base: &LoopParams, form: GainForm) -> Result<GainScan, ParamError> {
    let (lo, hi, step) = GAIN_GRID;
    let n = ((hi - lo) / step).round() as usize;
    let mut last_quiet = None;
    for k in 0..=n {
        let gain = (lo + step * k as f64).min(hi);
        let params = LoopParams {
            winch: WinchParams::default(),
            law: match form {
                GainForm::Current => AssistLaw::GainCurrent { gain },
                GainForm::Voltage => AssistLaw::GainVoltage { gain },
            },
            initial_theta_rad: START_THETA_RAD,
            initial_omega_rad_s: paper::FIG8_INITIAL_VELOCITY_RAD_S,
            ..*base
        };
        if let Some(f) = ringing_of(run_velocities(params, Hand::Free, 3.0)?.as_slice()) {
            return Ok(GainScan {
                max_quiet_gain: last_quiet,
                ringing_frequency_hz: Some(f),
            });
        }
        last_quiet = Some(gain);
    }
    Ok(GainScan {
        max_quiet_gain: last_quiet,
        ringing_frequency_hz: None,
    })
}

/// The largest constant gain G of eq. (7) (current detection, Fig. 3) that runs without
/// visible ringing ([`gain_scan`] with [`GainForm::Current`]).
pub fn max_stable_gain(base: &LoopParams) -> Result<Option<f64>, ParamError> {
    Ok(gain_scan(base, GainForm::Current)?.max_quiet_gain)
}

/// The visible-ringing onset under another criterion: the smallest α (to
/// [`SWEEP_RESOLUTION`]) whose record has at least `reversals` reversals with swings back of
/// more than `swing_rad_s`, scanned up [`SWEEP_GRID`] and bisected between the first grid point
/// that meets it and the one below. `None` if none by the grid's end.
pub fn ringing_onset_by(
    protocol: Protocol,
    beta: f64,
    base: &LoopParams,
    swing_rad_s: f64,
    reversals_needed: usize,
) -> Result<Option<f64>, ParamError> {
    let found = ringing_onsets_by(protocol, beta, base, &[(swing_rad_s, reversals_needed)], 1)?;
    Ok(found[0])
}

/// [`ringing_onset_by`] for several criteria (swing, reversals) at once, on up to `threads`
/// threads: each α is run once and its reversals counted for every swing, and the criteria
/// scan and bisect together, each through exactly the α it would alone (so each onset is the
/// one [`ringing_onset_by`] finds; a test compares them).
pub fn ringing_onsets_by(
    protocol: Protocol,
    beta: f64,
    base: &LoopParams,
    criteria: &[(f64, usize)],
    threads: usize,
) -> Result<Vec<Option<f64>>, ParamError> {
    let sweep = Sweep {
        protocol,
        beta,
        base,
        threads,
    };
    let mut memo = ReversalMemo::default();
    let meets = |counts: &[usize], c: usize| counts[c] >= criteria[c].1;
    // The grid upward, `threads` points a round, until every criterion has met it (or the end).
    let grid = grid_points(SWEEP_GRID);
    let mut first: Vec<Option<usize>> = vec![None; criteria.len()];
    let mut k = 0;
    while k < grid.len() && first.iter().any(Option::is_none) {
        let round = &grid[k..(k + threads.max(1)).min(grid.len())];
        memo.fill(&sweep, criteria, round)?;
        for (j, &alpha) in round.iter().enumerate() {
            for (c, f) in first.iter_mut().enumerate() {
                if f.is_none() && meets(memo.counts(alpha), c) {
                    *f = Some(k + j);
                }
            }
        }
        k += round.len();
    }
    // Each criterion's bracket, bisected in rounds: the midpoints of one round run together.
    let mut brackets: Vec<Option<(f64, f64)>> = first
        .iter()
        .map(|f| f.map(|k| (if k > 0 { grid[k - 1] } else { grid[k] }, grid[k])))
        .collect();
    loop {
        let open = |b: &(f64, f64)| b.1 - b.0 > SWEEP_RESOLUTION + 1e-9;
        let mids: Vec<f64> = brackets
            .iter()
            .flatten()
            .filter(|b| open(b))
            .map(|b| snap(0.5 * (b.0 + b.1)))
            .collect();
        if mids.is_empty() {
            break;
        }
        memo.fill(&sweep, criteria, &mids)?;
        for (c, b) in brackets.iter_mut().enumerate() {
            if let Some((bottom, top)) = b.as_mut().filter(|b| open(b)) {
                let mid = snap(0.5 * (*bottom + *top));
                if meets(memo.counts(mid), c) {
                    *top = mid;
                } else {
                    *bottom = mid;
                }
            }
        }
    }
    Ok(brackets.iter().map(|b| b.map(|(_, top)| top)).collect())
}

/// The reversal counts of each α run so far, one per criterion's swing.
#[derive(Default)]
struct ReversalMemo {
    counts: std::collections::HashMap<u64, Vec<usize>>,
}

impl ReversalMemo {
    /// Runs every α of `alphas` not yet run (in parallel) and counts its reversals.
    fn fill(
        &mut self,
        sweep: &Sweep<'_>,
        criteria: &[(f64, usize)],
        alphas: &[f64],
    ) -> Result<(), ParamError> {
        let mut todo: Vec<f64> = alphas
            .iter()
            .copied()
            .filter(|a| !self.counts.contains_key(&a.to_bits()))
            .collect();
        todo.sort_by(f64::total_cmp);
        todo.dedup();
        let counted = crate::parallel::map(&todo, sweep.threads, |&a| {
            let record = sweep.run_at(a)?;
            Ok(criteria
                .iter()
                .map(|&(swing, _)| reversals_of(record.iter().copied(), swing).len())
                .collect::<Vec<usize>>())
        });
        for (a, c) in todo.into_iter().zip(counted) {
            self.counts.insert(a.to_bits(), c?);
        }
        Ok(())
    }

    fn counts(&self, alpha: f64) -> &[usize] {
        &self.counts[&alpha.to_bits()]
    }
}
