//! Invariants of the generated kernels (proptest): symmetry, the Hermitian 8x8 matrix, the
//! unitary equivalence of Eq. 31, and continuity across every regime switch.
#![allow(clippy::needless_range_loop)]

use approx::assert_relative_eq;
use dsm_reference::transfer::condition_number;
use dsm_reference::ReferenceError;
use dsm_runtime::kernels::{self, generated, Complex64, Invariants, Regime, SectionConstants};
use dsm_runtime::BeamTheory;
use proptest::prelude::*;

fn theory() -> impl Strategy<Value = BeamTheory> {
    prop_oneof![
        Just(BeamTheory::EulerBernoulli),
        Just(BeamTheory::Shear),
        Just(BeamTheory::Rayleigh),
        Just(BeamTheory::Timoshenko)
    ]
}

/// A steel-like hollow section of random proportions.
fn section() -> impl Strategy<Value = SectionConstants> {
    (1e-3f64..2.0, 0.005f64..0.3, 0.0f64..0.9, 0.3f64..1.0).prop_map(|(l, od, ratio, kappa)| {
        let id = od * ratio;
        let (e, rho, g) = (2.1e11, 7800.0, 8.1e10);
        let a = std::f64::consts::PI * (od * od - id * id) / 4.0;
        let j = std::f64::consts::PI * (od.powi(4) - id.powi(4)) / 64.0;
        SectionConstants {
            l,
            ej: e * j,
            rho_a: rho * a,
            rho_j: rho * j,
            shear_c: 1.0 / (kappa * g * a),
        }
    })
}

fn norm4(k: &[[f64; 4]; 4]) -> f64 {
    k.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()))
}

fn max_diff4(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> f64 {
    let mut d: f64 = 0.0;
    for i in 0..4 {
        for j in 0..4 {
            d = d.max((a[i][j] - b[i][j]).abs());
        }
    }
    d
}

/// All regime kernels of a theory at the same invariants.
fn regime_kernel(t: BeamTheory, rg: Regime, p: &Invariants) -> [[f64; 4]; 4] {
    use generated::*;
    match (t, rg) {
        (BeamTheory::EulerBernoulli, Regime::Transfer) => k4_euler_bernoulli_transfer(p),
        (BeamTheory::EulerBernoulli, _) => k4_euler_bernoulli_hyperbolic(p),
        (BeamTheory::Shear, Regime::Transfer) => k4_shear_transfer(p),
        (BeamTheory::Shear, _) => k4_shear_hyperbolic(p),
        (BeamTheory::Rayleigh, Regime::Transfer) => k4_rayleigh_transfer(p),
        (BeamTheory::Rayleigh, _) => k4_rayleigh_hyperbolic(p),
        (BeamTheory::Timoshenko, Regime::Transfer) => k4_timoshenko_transfer(p),
        (BeamTheory::Timoshenko, Regime::Hyperbolic) => k4_timoshenko_hyperbolic(p),
        (BeamTheory::Timoshenko, Regime::Trigonometric) => k4_timoshenko_trigonometric(p),
    }
}

/// The whirl `lambda` at which `|V| + sqrt|V^2 + W|` equals `rho` for the given spin ratio.
fn lambda_at_radius(t: BeamTheory, s: &SectionConstants, ratio: f64, rho: f64) -> f64 {
    let f = |lam: f64| {
        let (p, _) = kernels::invariants(t, s, lam, lam * ratio);
        p.v.abs() + (p.v * p.v + p.w).abs().sqrt() - rho
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    while f(hi) < 0.0 {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    hi
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn forward_matrix_is_symmetric(t in theory(), s in section(), lam in -1e5f64..1e5, om in -1e4f64..1e4) {
        let k = kernels::k4(t, &s, lam, om);
        let n = norm4(&k);
        for i in 0..4 {
            for j in 0..4 {
                prop_assert!(k[i][j].is_finite());
                prop_assert!((k[i][j] - k[j][i]).abs() <= 1e-13 * n);
            }
        }
    }

    #[test]
    fn anisotropic_matrix_is_hermitian_and_unitarily_equivalent(t in theory(), s in section(), lam in -1e5f64..1e5, om in -1e4f64..1e4) {
        let k8 = kernels::k8(t, &s, lam, om);
        // The halves k8 combines: through the element-constant prologue, whose rounding differs
        // from the front-door k4's (by the kernels' own error, up to 1e-12 kappa/1e3 near a pole).
        let e = kernels::prologue(t, &s);
        let kf = kernels::k4_prepared(t, &e, lam, om);
        let kb = kernels::k4_prepared(t, &e, -lam, om);
        let n = norm4(&kf).max(norm4(&kb));
        for i in 0..8 {
            for j in 0..8 {
                prop_assert!((k8[i][j] - k8[j][i].conj()).norm() <= 1e-13 * n);
            }
        }
        // U K8 U* = diag(Kf, Kb) with U = (1/sqrt 2)[[I, iI], [I, -iI]].
        let i_ = Complex64::new(0.0, 1.0);
        let u = |r: usize, c: usize| -> Complex64 {
            let (br, bc) = (r / 4, c / 4);
            if r % 4 != c % 4 { return Complex64::new(0.0, 0.0); }
            let v = match (br, bc) { (0, 0) | (1, 0) => Complex64::new(1.0, 0.0), (0, 1) => i_, _ => -i_ };
            v / 2f64.sqrt()
        };
        for r in 0..8 {
            for c in 0..8 {
                let mut acc = Complex64::new(0.0, 0.0);
                for a in 0..8 {
                    for b in 0..8 {
                        acc += u(r, a) * k8[a][b] * u(c, b).conj();
                    }
                }
                let expected = match (r / 4, c / 4) {
                    (0, 0) => Complex64::new(kf[r % 4][c % 4], 0.0),
                    (1, 1) => Complex64::new(kb[r % 4][c % 4], 0.0),
                    _ => Complex64::new(0.0, 0.0),
                };
                prop_assert!((acc - expected).norm() <= 1e-12 * n, "({r},{c}) {acc} vs {expected}");
            }
        }
    }

    /// At the series radius both neighbouring regimes are exact: their difference is
    /// rounding only.
    #[test]
    fn transfer_and_closed_forms_agree_at_the_switch(t in theory(), s in section(), ratio in -3.0f64..3.0, rho in 3.0f64..5.0) {
        let lam = lambda_at_radius(t, &s, ratio, rho);
        let (p, _) = kernels::invariants(t, &s, lam, lam * ratio);
        let closed = if p.w >= 0.0 { Regime::Hyperbolic } else { Regime::Trigonometric };
        let a = regime_kernel(t, Regime::Transfer, &p);
        let b = regime_kernel(t, closed, &p);
        let n = norm4(&a);
        prop_assert!(max_diff4(&a, &b) <= 1e-12 * n, "{t} lam={lam} p={p:?}: {:e}", max_diff4(&a, &b) / n);
    }
}

/// Across W = 0 (the shear cut-off of the Timoshenko beam) the two closed forms meet.
#[test]
fn hyperbolic_and_trigonometric_forms_meet_at_w_zero() {
    let od: f64 = 0.2;
    let id: f64 = 0.05;
    let (e, rho, g, kappa) = (2.06e11, 7800.0, 7.923e10, 0.77);
    let a = std::f64::consts::PI * (od * od - id * id) / 4.0;
    let j = std::f64::consts::PI * (od.powi(4) - id.powi(4)) / 64.0;
    let s = SectionConstants {
        l: 0.3,
        ej: e * j,
        rho_a: rho * a,
        rho_j: rho * j,
        shear_c: 1.0 / (kappa * g * a),
    };
    for om in [0.0, 5000.0, -20000.0] {
        // 1 - r c = 0 with r = rho J (lam^2 - 2 om lam): the positive root in lam.
        let cc = s.rho_j * s.shear_c;
        let lam0 = (2.0 * om * cc + ((2.0 * om * cc).powi(2) + 4.0 * cc).sqrt()) / (2.0 * cc);
        let mut slope = None;
        for eps in [1e-3, 1e-6, 1e-9, 1e-12] {
            let lo = kernels::invariants(BeamTheory::Timoshenko, &s, lam0 * (1.0 - eps), om).0;
            let hi = kernels::invariants(BeamTheory::Timoshenko, &s, lam0 * (1.0 + eps), om).0;
            assert!(lo.w > 0.0 && hi.w < 0.0, "{lo:?} {hi:?}");
            for p in [lo, hi] {
                let h = generated::k4_timoshenko_hyperbolic(&p);
                let tr = generated::k4_timoshenko_trigonometric(&p);
                // Each form is exact on its own side; on the other side by analytic continuation
                // they must agree while |tau1| is tiny.
                let n = norm4(&h);
                assert!(
                    max_diff4(&h, &tr) <= 1e-12 * n || p.w.abs() > 1e-2,
                    "om={om} eps={eps}: {:e}",
                    max_diff4(&h, &tr) / n
                );
            }
            let kl = kernels::k4(BeamTheory::Timoshenko, &s, lam0 * (1.0 - eps), om);
            let kh = kernels::k4(BeamTheory::Timoshenko, &s, lam0 * (1.0 + eps), om);
            // Continuity: the jump across W = 0 shrinks linearly with the distance.
            let jump = max_diff4(&kl, &kh) / norm4(&kl);
            let s = *slope.get_or_insert(jump / eps);
            assert!(
                jump <= 2.0 * s * eps + 1e-12,
                "om={om} eps={eps}: jump {jump:e}, slope {s:e}"
            );
        }
    }
}

/// lambda -> 0: the static Timoshenko matrix, with Phi = 12 EJ c / l^2.
#[test]
fn static_limit_is_the_timoshenko_static_matrix() {
    let s = SectionConstants {
        l: 0.05,
        ej: 1.6e3,
        rho_a: 2.4,
        rho_j: 6e-5,
        shear_c: 1.0 / 4e7,
    };
    let (l, ej) = (s.l, s.ej);
    let phi = 12.0 * ej * s.shear_c / (l * l);
    let f = ej / (l.powi(3) * (1.0 + phi));
    let st = [
        [12.0, 6.0 * l, -12.0, 6.0 * l],
        [6.0 * l, (4.0 + phi) * l * l, -6.0 * l, (2.0 - phi) * l * l],
        [-12.0, -6.0 * l, 12.0, -6.0 * l],
        [6.0 * l, (2.0 - phi) * l * l, -6.0 * l, (4.0 + phi) * l * l],
    ];
    for lam in [0.0, 1e-300, 1e-12, 1e-6] {
        for om in [0.0, 1e3, -1e4] {
            let k = kernels::k4(BeamTheory::Timoshenko, &s, lam, om);
            for i in 0..4 {
                for j in 0..4 {
                    assert_relative_eq!(
                        k[i][j],
                        f * st[i][j],
                        max_relative = 1e-9,
                        epsilon = 1e-9 * f * 12.0
                    );
                }
            }
        }
    }
    let k = kernels::k4(BeamTheory::Timoshenko, &s, 0.0, 0.0);
    for i in 0..4 {
        for j in 0..4 {
            assert_relative_eq!(
                k[i][j],
                f * st[i][j],
                max_relative = 1e-14,
                epsilon = 1e-14 * f * 12.0
            );
        }
    }
}

/// The series coefficients `[ch0, ch1, sh0, sh1]` of every run-time variant of a theory.
fn series_variants(t: BeamTheory, v: f64, w: f64) -> [[f64; 4]; 4] {
    use generated::*;
    match t {
        BeamTheory::EulerBernoulli => [
            transfer_series_euler_bernoulli_0(v, w),
            transfer_series_euler_bernoulli_1(v, w),
            transfer_series_euler_bernoulli_2(v, w),
            transfer_series_euler_bernoulli_3(v, w),
        ],
        BeamTheory::Shear => [
            transfer_series_shear_0(v, w),
            transfer_series_shear_1(v, w),
            transfer_series_shear_2(v, w),
            transfer_series_shear_3(v, w),
        ],
        BeamTheory::Rayleigh => [
            transfer_series_rayleigh_0(v, w),
            transfer_series_rayleigh_1(v, w),
            transfer_series_rayleigh_2(v, w),
            transfer_series_rayleigh_3(v, w),
        ],
        BeamTheory::Timoshenko => [
            transfer_series_timoshenko_0(v, w),
            transfer_series_timoshenko_1(v, w),
            transfer_series_timoshenko_2(v, w),
            transfer_series_timoshenko_3(v, w),
        ],
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Every shorter series variant agrees with the full series (13/12 terms, radius 4) up to
    /// its own radius, to rounding: the run-time choice of the variant never changes a value
    /// beyond the last bits, and the kernels stay continuous at the variant radii.
    #[test]
    fn shorter_series_agree_with_the_full_series_within_their_radius(t in theory(), s in section(), ratio in -3.0f64..3.0, frac in 0.05f64..1.0, step in 0usize..3) {
        let rho = frac * generated::SERIES_STEPS[step];
        let lam = lambda_at_radius(t, &s, ratio, rho);
        let (p, _) = kernels::invariants(t, &s, lam, lam * ratio);
        prop_assume!(p.v.abs() + p.disc.sqrt() <= generated::SERIES_STEPS[step]);
        let all = series_variants(t, p.v, p.w);
        for c in 0..4 {
            let (short, full) = (all[step][c], all[3][c]);
            prop_assert!((short - full).abs() <= 1e-15 * full.abs(), "{t} rho={rho} variant {step} coefficient {c}: {short:e} vs {full:e}");
        }
    }

    /// The fused forward/backward pair is the two synchronous matrices.
    #[test]
    fn sync_pair_is_the_forward_and_the_backward_matrix(t in theory(), s in section(), om in -3e4f64..3e4) {
        let (kf, kb) = kernels::k4_sync_pair(t, &s, om);
        let f = kernels::k4_sync_forward(t, &s, om);
        let b = kernels::k4_sync_backward(t, &s, om);
        prop_assert!(max_diff4(&kf, &f) <= 1e-15 * norm4(&f), "{t} om={om}");
        prop_assert!(max_diff4(&kb, &b) <= 1e-15 * norm4(&b), "{t} om={om}");
    }

    /// The general pair is the two single prepared matrices bit for bit, in the transfer
    /// regime (two interleaved chains of the same straight-line kernel) and elsewhere: the
    /// response sweep uses the pair and must not depend on which way it was computed. With
    /// the element constants grouped into the prologue it equals the unprepared `k4` to
    /// rounding (bit for bit for the shear-rigid theories, whose arithmetic is unchanged).
    #[test]
    fn general_pair_is_the_two_single_matrices_bit_for_bit(t in theory(), s in section(), lam in -3e4f64..3e4, ratio in -3.0f64..3.0) {
        let om = lam * ratio;
        let (kf, kb) = kernels::k4_pair(t, &s, lam, om);
        let e = kernels::prologue(t, &s);
        let f = kernels::k4_prepared(t, &e, lam, om);
        let b = kernels::k4_prepared(t, &e, -lam, om);
        for i in 0..4 {
            for j in 0..4 {
                prop_assert_eq!(kf[i][j].to_bits(), f[i][j].to_bits(), "{} forward [{}][{}] lam={} om={}", t, i, j, lam, om);
                prop_assert_eq!(kb[i][j].to_bits(), b[i][j].to_bits(), "{} backward [{}][{}] lam={} om={}", t, i, j, lam, om);
            }
        }
        let (uf, ub) = (kernels::k4(t, &s, lam, om), kernels::k4(t, &s, -lam, om));
        if matches!(t, BeamTheory::EulerBernoulli | BeamTheory::Rayleigh) {
            prop_assert_eq!(kf, uf, "{} lam={} om={}", t, lam, om);
            prop_assert_eq!(kb, ub, "{} lam={} om={}", t, lam, om);
        } else {
            // Two f64 evaluations of the same K in different rounding orders: each within the
            // kernels' bar of `kernel_accuracy.rs`, 1e-12 relaxed to 1e-12 kappa / 1e3 near a pole.
            for (lm, p, u) in [(lam, &kf, &uf), (-lam, &kb, &ub)] {
                let d = max_diff4(p, u);
                let bar = if d <= 1e-12 * norm4(u) {
                    1e-12
                } else {
                    match condition_number(t, &s, lm, om) {
                        Ok(kappa) => 1e-12 * (kappa / 1e3).max(1.0),
                        Err(ReferenceError::Pole { .. }) => f64::INFINITY,
                        Err(e) => panic!("{e}"),
                    }
                };
                prop_assert!(d <= bar * norm4(u), "{} lam={} om={}: {:e} of the norm", t, lm, om, d / norm4(u));
            }
        }
    }
}
