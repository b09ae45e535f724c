//! Counter-based noise: each value is a hash of (seed, ray, sample index, stream), so it does
//! not depend on how often, or in which order, outputs are read.

use crate::math::rng::{mix64, unit_interval};

fn hash(seed: u64, ray: u64, sample: u64, stream: u64) -> u64 {
    let a = mix64(seed ^ 0x243f_6a88_85a3_08d3);
    let b = mix64(a ^ ray.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ stream.wrapping_mul(0xd1b5_4a32_d192_ed03));
    mix64(b ^ sample)
}

/// A uniform sample in [0, 1) for (seed, ray, sample, stream).
pub fn uniform(seed: u64, ray: u64, sample: u64, stream: u64) -> f64 {
    unit_interval(hash(seed, ray, sample, stream))
}

/// A standard normal sample for (seed, ray, sample), by Box-Muller on two hashed uniforms.
pub fn gaussian(seed: u64, ray: u64, sample: u64) -> f64 {
    let u1 = 1.0 - uniform(seed, ray, sample, 0); // in (0, 1]: the logarithm stays finite
    let u2 = uniform(seed, ray, sample, 1);
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gaussian_has_unit_moments_and_is_repeatable() {
        let n = 100_000;
        let samples: Vec<f64> = (0..n).map(|k| gaussian(42, 3, k)).collect();
        let mean = samples.iter().sum::<f64>() / n as f64;
        let var = samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        // 3 standard errors: 3/sqrt(n) for the mean, 3 sqrt(2/n) for the variance
        assert!(mean.abs() < 3.0 / (n as f64).sqrt(), "{mean}");
        assert!((var - 1.0).abs() < 3.0 * (2.0 / n as f64).sqrt(), "{var}");
        assert_eq!(gaussian(42, 3, 17).to_bits(), gaussian(42, 3, 17).to_bits());
        assert_ne!(gaussian(42, 3, 17), gaussian(43, 3, 17));
        assert_ne!(gaussian(42, 3, 17), gaussian(42, 4, 17));
    }
}
