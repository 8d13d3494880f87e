//! Properties of the complex-`lambda` kernels (proptest): analyticity (finite-difference
//! Cauchy-Riemann), the symmetries that survive for complex `lambda` (complex symmetry, end
//! symmetry, Schwarz reflection, `Kb(lambda, omega) = Kf(-lambda, omega) = Kf(lambda, -omega)`),
//! the structure of Eq. 31 (`K8(-lambda) = K8^T`, `K8(conj lambda) = K8^H`, the forward and
//! backward matrices recovered from its blocks) and continuity across the regime switch.
#![allow(clippy::needless_range_loop)]

use dsm_runtime::kernels::{self, generated, Complex64, ComplexInvariants, SectionConstants};
use dsm_runtime::BeamTheory;
use proptest::prelude::*;

type M4 = [[Complex64; 4]; 4];
type M8 = [[Complex64; 8]; 8];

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

/// `|mu| ~ mu_target` at damping ratio `zeta` away from the real axis (where the element's
/// poles are), whirl sign `sign`, spin ratio `spin`: `(lambda, omega)`.
fn whirl(
    t: BeamTheory,
    s: &SectionConstants,
    mu_target: f64,
    zeta: f64,
    sign: f64,
    spin: f64,
) -> (Complex64, f64) {
    let dir = Complex64::new(sign * (1.0 - zeta * zeta).sqrt(), zeta);
    let mu = |x: f64| {
        let (p, _) = kernels::invariants_complex(t, s, dir * x, spin * x);
        (p.v.norm() + p.disc.norm().sqrt()).sqrt()
    };
    let (mut lo, mut hi) = (-30.0f64, 30.0f64);
    for _ in 0..120 {
        let mid = 0.5 * (lo + hi);
        if mu(10f64.powf(mid)) < mu_target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let x = 10f64.powf(0.5 * (lo + hi));
    (dir * x, spin * x)
}

fn zeta() -> impl Strategy<Value = f64> {
    prop_oneof![-0.5f64..-0.02, 0.02f64..0.5]
}

fn norm<const N: usize>(k: &[[Complex64; N]; N]) -> f64 {
    k.iter().flatten().fold(0.0f64, |m, x| m.max(x.norm()))
}

fn diff<const N: usize>(a: &[[Complex64; N]; N], b: &[[Complex64; N]; N]) -> f64 {
    let mut d: f64 = 0.0;
    for i in 0..N {
        for j in 0..N {
            d = d.max((a[i][j] - b[i][j]).norm());
        }
    }
    d
}

fn map<const N: usize>(
    k: &[[Complex64; N]; N],
    f: impl Fn(usize, usize) -> Complex64,
) -> [[Complex64; N]; N] {
    let _ = k;
    std::array::from_fn(|i| std::array::from_fn(|j| f(i, j)))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Cauchy-Riemann by central differences: `dK/dx = -i dK/dy` for `lambda = x + i y`. A
    /// conjugate, a modulus or a branch jump anywhere in the kernel breaks it at O(1).
    #[test]
    fn k4_complex_is_analytic(
        t in theory(), s in section(), mu in -1.0f64..2.5, z in zeta(),
        sign in prop_oneof![Just(1.0), Just(-1.0)], spin in 0.0f64..3.0,
    ) {
        let (lam, om) = whirl(t, &s, 10f64.powf(mu), z, sign, spin);
        let h = 1e-5 * lam.norm();
        let k = |l: Complex64| kernels::k4_complex(t, &s, l, om);
        let (kxp, kxm) = (k(lam + h), k(lam - h));
        let (kyp, kym) = (k(lam + Complex64::new(0.0, h)), k(lam - Complex64::new(0.0, h)));
        let mut mismatch: f64 = 0.0;
        let mut scale: f64 = 0.0;
        for i in 0..4 {
            for j in 0..4 {
                let dx = (kxp[i][j] - kxm[i][j]) / (2.0 * h);
                let dy = (kyp[i][j] - kym[i][j]) / (2.0 * h);
                mismatch = mismatch.max((dx + Complex64::i() * dy).norm());
                scale = scale.max(dx.norm() + dy.norm());
            }
        }
        // Below |mu| ~ 0.1 K is nearly static and the differences drown in rounding
        // (`4e-15 |K| / h`); above, a non-analytic kernel fails by O(scale).
        let noise = 4e-15 * norm(&k(lam)) / h;
        prop_assert!(mismatch <= 1e-4 * scale + noise, "{t} lambda {lam} omega {om}: {mismatch:e} vs {scale:e}");
        prop_assert!(scale > 1e2 * noise, "the derivative is visible above rounding: {t} lambda {lam} omega {om} mismatch {mismatch:e} scale {scale:e} noise {noise:e}");
    }

    /// Complex symmetric (not Hermitian), the same seen from either end, Schwarz reflection,
    /// and the two equivalent forms of the backward matrix.
    #[test]
    fn k4_complex_symmetries(
        t in theory(), s in section(), mu in -4.0f64..3.0, z in zeta(),
        sign in prop_oneof![Just(1.0), Just(-1.0)], spin in 0.0f64..5.0,
    ) {
        let (lam, om) = whirl(t, &s, 10f64.powf(mu), z, sign, spin);
        let k = kernels::k4_complex(t, &s, lam, om);
        let n = norm(&k);
        prop_assert!(n.is_finite() && n > 0.0);
        let kt = map(&k, |i, j| k[j][i]);
        prop_assert!(diff(&k, &kt) <= 1e-13 * n, "symmetric");
        prop_assert!((k[2][2] - k[0][0]).norm() <= 1e-13 * n);
        prop_assert!((k[3][3] - k[1][1]).norm() <= 1e-13 * n);
        prop_assert!((k[2][3] + k[0][1]).norm() <= 1e-13 * n);
        let kc = kernels::k4_complex(t, &s, lam.conj(), om);
        let conj = map(&k, |i, j| k[i][j].conj());
        prop_assert!(diff(&kc, &conj) <= 1e-14 * n, "reflection");
        let kb1 = kernels::k4_complex(t, &s, -lam, om);
        let kb2 = kernels::k4_complex(t, &s, lam, -om);
        prop_assert!(diff(&kb1, &kb2) <= 1e-14 * norm(&kb1), "backward forms");
    }

    /// Eq. 31 for complex lambda: `K8 = U* diag(Kf, Kb) U` with `Kb = Kf(-lambda)` (so
    /// `Kf = K11 - i K12`, `Kb = K11 + i K12`), `K8(-lambda) = K8^T`, `K8(conj lambda) = K8^H`.
    #[test]
    fn k8_complex_structure(
        t in theory(), s in section(), mu in -4.0f64..3.0, z in zeta(),
        sign in prop_oneof![Just(1.0), Just(-1.0)], spin in 0.0f64..5.0,
    ) {
        let (lam, om) = whirl(t, &s, 10f64.powf(mu), z, sign, spin);
        let k8: M8 = kernels::k8_complex(t, &s, lam, om);
        let n = norm(&k8);
        let kf: M4 = kernels::k4_complex(t, &s, lam, om);
        let kb: M4 = kernels::k4_complex(t, &s, -lam, om);
        let i = Complex64::i();
        let kf8 = map(&kf, |r, c| k8[r][c] - i * k8[r][c + 4]);
        let kb8 = map(&kb, |r, c| k8[r][c] + i * k8[r][c + 4]);
        prop_assert!(diff(&kf8, &kf) <= 1e-15 * n.max(norm(&kf)), "Kf from K8");
        prop_assert!(diff(&kb8, &kb) <= 1e-15 * n.max(norm(&kb)), "Kb from K8");
        for r in 0..4 {
            for c in 0..4 {
                prop_assert!(k8[r + 4][c + 4] == k8[r][c] && k8[r + 4][c] == -k8[r][c + 4]);
            }
        }
        let k8m = kernels::k8_complex(t, &s, -lam, om);
        let k8t = map(&k8, |r, c| k8[c][r]);
        prop_assert!(diff(&k8m, &k8t) <= 1e-13 * n, "K8(-lambda) = K8^T");
        let k8c = kernels::k8_complex(t, &s, lam.conj(), om);
        let k8h = map(&k8, |r, c| k8[c][r].conj());
        prop_assert!(diff(&k8c, &k8h) <= 1e-13 * n, "K8(conj lambda) = K8^H");
    }

    /// The two regimes agree where the dispatch switches between them (`|V| + sqrt|V^2 + W|
    /// = SERIES_RADIUS`), for any direction of lambda.
    #[test]
    fn complex_regimes_agree_at_the_switch(
        t in theory(), s in section(), z in -0.5f64..0.5,
        sign in prop_oneof![Just(1.0), Just(-1.0)], spin in 0.0f64..5.0, f in 0.9f64..1.1,
    ) {
        let (lam, om) = whirl(t, &s, generated::SERIES_RADIUS.sqrt() * f, z, sign, spin);
        let (p, _) = kernels::invariants_complex(t, &s, lam, om);
        let (a, b) = both_regimes(t, &p);
        prop_assert!(diff(&a, &b) <= 1e-12 * norm(&b), "{t} lambda {lam}: {:e}", diff(&a, &b) / norm(&b));
    }
}

fn both_regimes(t: BeamTheory, p: &ComplexInvariants) -> (M4, M4) {
    use generated::*;
    match t {
        BeamTheory::EulerBernoulli => (
            k4_euler_bernoulli_complex_transfer(p),
            k4_euler_bernoulli_complex_closed(p),
        ),
        BeamTheory::Shear => (k4_shear_complex_transfer(p), k4_shear_complex_closed(p)),
        BeamTheory::Rayleigh => (
            k4_rayleigh_complex_transfer(p),
            k4_rayleigh_complex_closed(p),
        ),
        BeamTheory::Timoshenko => (
            k4_timoshenko_complex_transfer(p),
            k4_timoshenko_complex_closed(p),
        ),
    }
}

/// The complex clamped-clamped determinant continues the real one (the real kernels scale by
/// `exp(-mu1)` only; the complex ones by `exp(-mu1 - nu2)` with `Re nu2 = 0` on the real axis)
/// and vanishes at the Euler-Bernoulli clamped-clamped root `mu = 4.7300407448627`.
#[test]
fn clamped_determinant_complex_continues_the_real_one() {
    let s = SectionConstants {
        l: 0.3,
        ej: 2.1e11 * std::f64::consts::PI * 0.02f64.powi(4) / 64.0,
        rho_a: 7800.0 * std::f64::consts::PI * 0.0001,
        rho_j: 7800.0 * std::f64::consts::PI * 0.02f64.powi(4) / 64.0,
        shear_c: 1.0 / (0.886 * 8.1e10 * std::f64::consts::PI * 0.0001),
    };
    for t in BeamTheory::ALL {
        for (lam, om) in [(0.5, 0.0), (300.0, 300.0), (4e3, 1e3), (-2e4, 5e3)] {
            let real = kernels::clamped_determinant(t, &s, lam, om);
            let (p, regime) = kernels::invariants(t, &s, lam, om);
            let d = kernels::clamped_determinant_complex(t, &s, Complex64::new(lam, 0.0), om);
            let full = d.value * d.exponent.exp();
            // Undo the real kernels' exp(-mu1) in their hyperbolic regime.
            let real_full = if regime == kernels::Regime::Hyperbolic {
                let tau1 = {
                    let root = p.disc.sqrt();
                    if p.v >= 0.0 {
                        p.w / (p.v + root)
                    } else {
                        root - p.v
                    }
                };
                real * tau1.sqrt().exp()
            } else {
                real
            };
            assert!(
                (full - real_full).norm() <= 1e-12 * real_full.abs(),
                "{t} {lam}: {full} vs {real_full}"
            );
        }
    }
    let mu: f64 = 4.730040744862704;
    let pole = mu * mu * (s.ej / s.rho_a).sqrt() / (s.l * s.l);
    let at = |x: f64| {
        let d = kernels::clamped_determinant_complex(
            BeamTheory::EulerBernoulli,
            &s,
            Complex64::new(x, 0.0),
            0.0,
        );
        d.value * d.exponent.exp()
    };
    let scale = at(0.9 * pole).norm();
    assert!(at(pole).norm() <= 1e-13 * scale, "{}", at(pole));
    assert!(at(pole * (1.0 - 1e-6)).re * at(pole * (1.0 + 1e-6)).re < 0.0);
}
