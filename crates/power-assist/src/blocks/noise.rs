//! The sensor chain's seeded Gaussian noise: SplitMix64 for the bits, Box-Muller for the
//! normal distribution. The same sequence on every platform for a seed.
//!
//! Most runs of the report and every cell of the α-β map share a seed, and so the same
//! samples: the first [`MEMO_BLOCKS`] blocks of each of up to [`MEMO_SEEDS`] seeds are kept
//! once drawn (up to 1 MB a seed), and a run that needs them copies them instead of drawing
//! them again. A kept block is the block drawing would make, bit for bit, so whether it was
//! kept, or which thread drew it first, changes no number.

use std::sync::Mutex;

/// Normal samples drawn at once (Box-Muller pairs, in the order the draws would make them).
const BLOCK: usize = 32;
/// Blocks kept per seed: the first 32 s of a monitor drawing one sample each 0.26 ms period.
pub const MEMO_BLOCKS: usize = 3_846;
/// Seeds whose blocks are kept: the report's ten gain-scan seeds, the page's, and room for the
/// tests' and a student's others.
pub const MEMO_SEEDS: usize = 32;
/// SplitMix64's increment: its state after n draws is the seed plus n of these.
const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

/// The kept blocks, per seed, in order from the first.
static MEMO: Mutex<Memo> = Mutex::new(Vec::new());

/// A small seeded Gaussian generator (SplitMix64 + Box-Muller): the same on every platform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Noise {
    seed: u64,
    state: u64,
    /// The samples drawn ahead, the next one to give, and the blocks drawn so far.
    block: [f64; BLOCK],
    next: usize,
    blocks: usize,
}

impl Noise {
    /// A generator with this seed.
    pub fn new(seed: u64) -> Self {
        Self {
            seed,
            state: seed,
            block: [0.0; BLOCK],
            next: BLOCK,
            blocks: 0,
        }
    }

    /// Restarts the sequence.
    pub fn reset(&mut self) {
        *self = Self::new(self.seed);
    }

    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(GOLDEN);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in (0, 1), never 0 or 1.
    fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// A standard normal sample (Box-Muller: a pair from two uniforms, the second given by
    /// the next call).
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn gaussian(&mut self) -> f64 {
        if self.next == BLOCK {
            self.refill();
        }
        let x = self.block[self.next];
        self.next += 1;
        x
    }

    /// The next [`BLOCK`] samples: the kept block if there is one, else drawn (and kept if
    /// it is the next of its seed's first [`MEMO_BLOCKS`]).
    #[inline(never)]
    fn refill(&mut self) {
        let k = self.blocks;
        (self.blocks, self.next) = (k + 1, 0);
        // Past the kept blocks the memo is not asked (nor locked) at all: a live run draws on.
        let memo = k < MEMO_BLOCKS;
        if memo {
            if let Some(kept) = kept_block(self.seed, k) {
                self.block = kept;
                // Each sample took one uniform: the state those draws would have left.
                self.state = self.state.wrapping_add((BLOCK as u64).wrapping_mul(GOLDEN));
                return;
            }
        }
        self.draw();
        if memo {
            keep_block(self.seed, k, &self.block);
        }
    }

    /// [`BLOCK`] samples, pair by pair as one call each would draw them. Drawn together, the
    /// pairs' logarithms, sines and cosines overlap one another instead of waiting in the
    /// period's chain (issue 26).
    fn draw(&mut self) {
        for k in (0..BLOCK).step_by(2) {
            let r = (-2.0 * self.uniform().ln()).sqrt();
            let phi = std::f64::consts::TAU * self.uniform();
            self.block[k] = r * phi.cos();
            self.block[k + 1] = r * phi.sin();
        }
    }
}

/// Block `k` of `seed`, if kept.
fn kept_block(seed: u64, k: usize) -> Option<[f64; BLOCK]> {
    kept_in(&*MEMO.lock().ok()?, seed, k)
}

/// Keeps block `k` of `seed` if it is the next one of that seed (and there is room).
fn keep_block(seed: u64, k: usize, block: &[f64; BLOCK]) {
    if let Ok(mut memo) = MEMO.lock() {
        keep_in(&mut memo, seed, k, block);
    }
}

type Memo = Vec<(u64, Vec<[f64; BLOCK]>)>;

fn kept_in(memo: &Memo, seed: u64, k: usize) -> Option<[f64; BLOCK]> {
    let (_, blocks) = memo.iter().find(|(s, _)| *s == seed)?;
    blocks.get(k).copied()
}

/// A seed's blocks are kept from its first, in order, for at most [`MEMO_SEEDS`] seeds and
/// [`MEMO_BLOCKS`] blocks each.
fn keep_in(memo: &mut Memo, seed: u64, k: usize, block: &[f64; BLOCK]) {
    if k >= MEMO_BLOCKS {
        return;
    }
    let at = match memo.iter().position(|(s, _)| *s == seed) {
        Some(at) => at,
        None if memo.len() < MEMO_SEEDS && k == 0 => {
            memo.push((seed, Vec::new()));
            memo.len() - 1
        }
        None => return,
    };
    let blocks = &mut memo[at].1;
    if blocks.len() == k {
        blocks.push(*block);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Drawn in blocks, the samples are to the bit Box-Muller's pairs one call at a time: r
    /// cos φ then r sin φ from each two uniforms, across the blocks' ends.
    #[test]
    fn blocks_are_the_pairs_drawn_one_at_a_time() {
        let mut blocked = Noise::new(11);
        let mut uniforms = Noise::new(11);
        for k in 0..5 * BLOCK / 2 {
            let r = (-2.0 * uniforms.uniform().ln()).sqrt();
            let phi = std::f64::consts::TAU * uniforms.uniform();
            for (which, x) in [("cos", r * phi.cos()), ("sin", r * phi.sin())] {
                assert_eq!(
                    blocked.gaussian().to_bits(),
                    x.to_bits(),
                    "pair {k}, {which}"
                );
            }
        }
    }

    /// A run of a seed already drawn reads the kept blocks, and its state after them is the
    /// one drawing would have left: past the kept blocks it draws the same samples, to the
    /// bit, as the run that drew them all.
    #[test]
    fn kept_blocks_are_the_blocks_drawing_makes() {
        // A seed no other test draws.
        let seed = 0x5EED_0026;
        let n = MEMO_BLOCKS * BLOCK + 3 * BLOCK;
        let mut first = Noise::new(seed);
        let drawn: Vec<u64> = (0..n).map(|_| first.gaussian().to_bits()).collect();
        assert!(
            kept_block(seed, MEMO_BLOCKS - 1).is_some(),
            "kept: fewer than {MEMO_SEEDS} seeds drawn in this test run"
        );
        assert!(
            kept_block(seed, MEMO_BLOCKS).is_none(),
            "only the first blocks"
        );
        let mut again = Noise::new(seed);
        let read: Vec<u64> = (0..n).map(|_| again.gaussian().to_bits()).collect();
        assert_eq!(read, drawn);
        assert_eq!(again, first);
    }

    /// Blocks are kept in order from a seed's first, for at most [`MEMO_SEEDS`] seeds.
    #[test]
    fn the_memo_keeps_blocks_in_order_and_seeds_up_to_its_room() {
        let mut memo = Memo::new();
        let b = |x: f64| [x; BLOCK];
        keep_in(&mut memo, 7, 1, &b(1.0));
        assert_eq!(
            kept_in(&memo, 7, 1),
            None,
            "a seed starts at its first block"
        );
        keep_in(&mut memo, 7, 0, &b(0.0));
        keep_in(&mut memo, 7, 2, &b(2.0));
        keep_in(&mut memo, 7, 1, &b(1.0));
        assert_eq!(kept_in(&memo, 7, 0), Some(b(0.0)));
        assert_eq!(kept_in(&memo, 7, 1), Some(b(1.0)));
        assert_eq!(kept_in(&memo, 7, 2), None, "not kept out of order");
        keep_in(&mut memo, 7, 1, &b(9.0));
        assert_eq!(kept_in(&memo, 7, 1), Some(b(1.0)), "a kept block stays");
        for seed in 100..100 + MEMO_SEEDS as u64 {
            keep_in(&mut memo, seed, 0, &b(3.0));
        }
        assert_eq!(memo.len(), MEMO_SEEDS);
        assert_eq!(kept_in(&memo, 100 + MEMO_SEEDS as u64 - 2, 0), Some(b(3.0)));
        assert_eq!(
            kept_in(&memo, 100 + MEMO_SEEDS as u64 - 1, 0),
            None,
            "no room"
        );
    }

    #[test]
    fn noise_is_seeded_and_standard() {
        let mut n = Noise::new(7);
        let xs: Vec<f64> = (0..20_000).map(|_| n.gaussian()).collect();
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64;
        assert!(mean.abs() < 0.03 && (var - 1.0).abs() < 0.05);
        n.reset();
        assert_eq!(n.gaussian(), xs[0]);
    }
}
