//! The sensor chain's seeded Gaussian noise: SplitMix64 for the bits, Box-Muller for the
//! normal distribution. The same sequence on every platform for a seed.

/// Normal samples drawn at once (Box-Muller pairs, in the order the draws would make them).
const BLOCK: usize = 32;

/// A small seeded Gaussian generator (SplitMix64 + Box-Muller): the same on every platform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Noise {
    seed: u64,
    state: u64,
    /// The samples drawn ahead, and the next one to give.
    block: [f64; BLOCK],
    next: usize,
}

impl Noise {
    /// A generator with this seed.
    pub fn new(seed: u64) -> Self {
        Self {
            seed,
            state: seed,
            block: [0.0; BLOCK],
            next: BLOCK,
        }
    }

    /// Restarts the sequence.
    pub fn reset(&mut self) {
        *self = Self::new(self.seed);
    }

    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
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

    /// The next [`BLOCK`] samples, pair by pair as one call each would draw them. Drawn
    /// together, the pairs' logarithms, sines and cosines overlap one another instead of
    /// waiting in the period's chain (issue 26).
    #[inline(never)]
    fn refill(&mut self) {
        for k in (0..BLOCK).step_by(2) {
            let r = (-2.0 * self.uniform().ln()).sqrt();
            let phi = std::f64::consts::TAU * self.uniform();
            self.block[k] = r * phi.cos();
            self.block[k + 1] = r * phi.sin();
        }
        self.next = 0;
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
                assert_eq!(blocked.gaussian().to_bits(), x.to_bits(), "pair {k}, {which}");
            }
        }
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
