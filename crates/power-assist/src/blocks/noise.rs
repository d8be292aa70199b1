//! The sensor chain's seeded Gaussian noise: SplitMix64 for the bits, Box-Muller for the
//! normal distribution. The same sequence on every platform for a seed.

/// A small seeded Gaussian generator (SplitMix64 + Box-Muller): the same on every platform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Noise {
    seed: u64,
    state: u64,
    spare: Option<f64>,
}

impl Noise {
    /// A generator with this seed.
    pub fn new(seed: u64) -> Self {
        Self {
            seed,
            state: seed,
            spare: None,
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

    /// A standard normal sample (Box-Muller: a pair from two uniforms, the second kept for
    /// the next call). Inlined into the sensor chain's sample: as a call it cost the loop
    /// a tenth of its time (issue 26).
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn gaussian(&mut self) -> f64 {
        if let Some(s) = self.spare.take() {
            return s;
        }
        let r = (-2.0 * self.uniform().ln()).sqrt();
        let phi = std::f64::consts::TAU * self.uniform();
        self.spare = Some(r * phi.sin());
        r * phi.cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
