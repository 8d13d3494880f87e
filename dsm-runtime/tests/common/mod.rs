//! Functions shared by the property tests of `dsm-runtime`.

// Each test binary compiles this module for itself and uses part of it.
#![allow(dead_code)]

use dsm_runtime::BeamTheory;
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

/// The seed of the random-rotor property tests: fixed, so that CI is reproducible, unless
/// `DSM_PROPTEST_RANDOM` is set to explore new rotors (failures are kept in the
/// `.proptest-regressions` files).
pub fn rotor_seed() -> RngSeed {
    if std::env::var_os("DSM_PROPTEST_RANDOM").is_some() {
        RngSeed::Random
    } else {
        RngSeed::Fixed(0x0D5E_1996)
    }
}

/// Any of the four beam theories.
pub fn theory() -> impl Strategy<Value = BeamTheory> {
    prop_oneof![
        Just(BeamTheory::EulerBernoulli),
        Just(BeamTheory::Shear),
        Just(BeamTheory::Rayleigh),
        Just(BeamTheory::Timoshenko),
    ]
}

/// A deterministic generator (64-bit LCG) for random rotors drawn from a single seed, where
/// the rotor's shape (how many elements, what holds it) decides what is drawn next.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }

    /// Uniform in [a, b).
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }

    /// Log-uniform in [a, b), `0 < a < b`.
    pub fn log_range(&mut self, a: f64, b: f64) -> f64 {
        (a.ln() + (b.ln() - a.ln()) * self.unit()).exp()
    }

    /// Uniform in 0..n, `n >= 1`.
    pub fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n - 1)
    }
}
