//! Helpers shared by the property tests of `dsm-runtime`.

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
