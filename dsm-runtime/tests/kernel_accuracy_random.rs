//! Every public element kernel on random elements and speeds against the arbitrary-precision
//! transfer-matrix reference (`dsm_reference::transfer`): random materials, lengths from 1 mm to
//! 5 m, diameters from 5 mm to 0.6 m, bores up to 95 % of the diameter, given or Cowper shear
//! coefficients, all four beam theories, spins from 1e-2 to 1e5 rad/s of either sign, whirls
//! synchronous forward and backward, general and zero.
//!
//! `kernel_accuracy.rs` walks the regimes of docs/theory.md section 7 on two sections on purpose;
//! this file draws the elements a user might bring instead. The bar is the same: norm-wise
//! `max|dK| / max|K| <= 1e-12`, relaxed in proportion to the reference's condition number above
//! 1e3, and only finiteness within about 1e-6 of an element pole (condition above 1e6).

mod common;

use dsm_reference::transfer::{condition_number, k4_reference, k8_reference};
use dsm_reference::ReferenceError;
use dsm_runtime::kernels::{self, ElementMatrix4, ElementMatrix8};
use dsm_runtime::{Material, ShaftElement};
use proptest::prelude::*;

const STRICT: f64 = 1e-12;
const KAPPA_STRICT: f64 = 1e3;
const KAPPA_POLE: f64 = 1e6;

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.log10()..hi.log10()).prop_map(|e| 10f64.powf(e))
}

fn element() -> impl Strategy<Value = ShaftElement> {
    (
        (5e10f64..4e11, 1000f64..20000.0, 0.2f64..0.45),
        log_uniform(1e-3, 5.0),
        log_uniform(5e-3, 0.6),
        prop_oneof![Just(0.0), 0.05f64..0.95],
        prop_oneof![Just(None), (0.3f64..1.0).prop_map(Some)],
        common::theory(),
    )
        .prop_map(|((e, rho, nu), l, od, bore, kappa, t)| {
            let m = Material::with_poisson(e, rho, nu).unwrap();
            ShaftElement::new(l, od, bore * od, m, kappa, t).unwrap()
        })
}

/// Spin [rad/s] and whirl as a multiple of it (1 and -1 synchronous, 0 static whirl).
fn speeds() -> impl Strategy<Value = (f64, f64)> {
    (
        log_uniform(1e-2, 1e5),
        any::<bool>(),
        prop_oneof![Just(1.0), Just(-1.0), Just(0.0), -3.0f64..3.0],
    )
        .prop_map(|(w, negative, ratio)| (if negative { -w } else { w }, ratio))
}

fn max_abs<const N: usize>(m: &[[f64; N]; N]) -> f64 {
    m.iter().flatten().fold(0.0, |a, x| a.max(x.abs()))
}

fn normwise4(k: &ElementMatrix4, r: &ElementMatrix4) -> f64 {
    let mut d = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            d[i][j] = k[i][j] - r[i][j];
        }
    }
    max_abs(&d) / max_abs(r)
}

fn normwise8(k: &ElementMatrix8, r: &ElementMatrix8) -> f64 {
    let (mut d, mut n) = (0.0f64, 0.0f64);
    for i in 0..8 {
        for j in 0..8 {
            d = d.max((k[i][j] - r[i][j]).norm());
            n = n.max(r[i][j].norm());
        }
    }
    d / n
}

/// The tolerance at `(lambda, omega)`, `None` near a pole (finiteness only).
fn tolerance(el: &ShaftElement, lambda: f64, omega: f64) -> Option<f64> {
    match condition_number(el.theory, &el.section_constants(), lambda, omega) {
        Ok(k) if k <= KAPPA_POLE => Some(STRICT * (k / KAPPA_STRICT).max(1.0)),
        Ok(_) | Err(ReferenceError::Pole { .. }) => None,
        Err(e) => panic!("{e}"),
    }
}

/// The reference `Kf(lambda, omega)`, `None` at a pole.
fn reference4(el: &ShaftElement, lambda: f64, omega: f64) -> Option<ElementMatrix4> {
    match k4_reference(el.theory, &el.section_constants(), lambda, omega) {
        Ok(k) => Some(k),
        Err(ReferenceError::Pole { .. }) => None,
        Err(e) => panic!("{e}"),
    }
}

fn check4(
    what: &str,
    el: &ShaftElement,
    lambda: f64,
    omega: f64,
    k: &ElementMatrix4,
) -> Result<(), TestCaseError> {
    prop_assert!(
        k.iter().flatten().all(|x| x.is_finite()),
        "{what}: not finite at lambda {lambda}, omega {omega}, {el:?}"
    );
    let Some(r) = reference4(el, lambda, omega) else {
        return Ok(());
    };
    let err = normwise4(k, &r);
    if err > STRICT {
        if let Some(tol) = tolerance(el, lambda, omega) {
            prop_assert!(
                err <= tol,
                "{what}: error {err:e} > {tol:e} at lambda {lambda}, omega {omega}, {el:?}"
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 400,
        rng_seed: common::rotor_seed(),
        ..ProptestConfig::default()
    })]

    #[test]
    fn every_kernel_matches_the_reference_on_random_elements(
        el in element(),
        (omega, ratio) in speeds(),
    ) {
        let s = el.section_constants();
        let t = el.theory;
        let lambda = ratio * omega;
        check4("k4", &el, lambda, omega, &kernels::k4(t, &s, lambda, omega))?;
        let (kf, kb) = kernels::k4_pair(t, &s, lambda, omega);
        check4("k4_pair forward", &el, lambda, omega, &kf)?;
        check4("k4_pair backward", &el, -lambda, omega, &kb)?;
        let e = kernels::prologue(t, &s);
        check4("k4_prepared", &el, lambda, omega, &kernels::k4_prepared(t, &e, lambda, omega))?;
        check4("k4_sync_forward", &el, omega, omega, &kernels::k4_sync_forward(t, &s, omega))?;
        check4("k4_sync_backward", &el, -omega, omega, &kernels::k4_sync_backward(t, &s, omega))?;
        let (sf, sb) = kernels::k4_sync_pair(t, &s, omega);
        check4("k4_sync_pair forward", &el, omega, omega, &sf)?;
        check4("k4_sync_pair backward", &el, -omega, omega, &sb)?;

        for (what, lam, k) in [
            ("k8", lambda, kernels::k8(t, &s, lambda, omega)),
            ("k8_sync", omega, kernels::k8_sync(t, &s, omega)),
        ] {
            prop_assert!(
                k.iter().flatten().all(|x| x.re.is_finite() && x.im.is_finite()),
                "{what}: not finite at lambda {lam}, omega {omega}, {el:?}"
            );
            let r = match k8_reference(t, &s, lam, omega) {
                Ok(r) => r,
                Err(ReferenceError::Pole { .. }) => continue,
                Err(e) => panic!("{e}"),
            };
            let err = normwise8(&k, &r);
            if err > STRICT {
                // Eq. 31 mixes Kf(lambda) and Kf(-lambda): the worse-conditioned one decides.
                if let (Some(a), Some(b)) =
                    (tolerance(&el, lam, omega), tolerance(&el, -lam, omega))
                {
                    let tol = a.max(b);
                    prop_assert!(
                        err <= tol,
                        "{what}: error {err:e} > {tol:e} at lambda {lam}, omega {omega}, {el:?}"
                    );
                }
            }
        }
    }
}
