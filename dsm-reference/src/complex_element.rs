//! The element dynamic stiffness for COMPLEX whirl `lambda` (damped eigenvalues) from the
//! transfer matrix of the first-order field equations, in f64 complex arithmetic.
//!
//! It integrates docs/theory.md section 2 directly and shares no formula with the closed forms of
//! Eq. 17: with `m = rhoA lambda^2`, `r = rhoJ (lambda^2 - 2 omega lambda)`, `c = 1/(kappa G A)`
//! (now complex numbers) the dimensionless state `(Z, l Psi, Q l^3/EJ, M l^2/EJ)` over `s/l`
//! obeys `u' = H u`, `H = [[0,1,gamma,0],[0,0,0,1],[-beta,0,0,0],[0,-rho,-1,0]]`
//! (`beta = m l^4/EJ`, `gamma = c EJ/l^2`, `rho = r l^2/EJ`), and `T = exp(H) = [[A, B], [C, D]]`
//! gives the end loads `(-F0, F1) = [[B^-1 A, -B^-1], [C - D B^-1 A, D B^-1]] (u0, u1)`, as in
//! [`crate::transfer`]. Here `exp(H)` is a Taylor series after an exact power-of-two balancing
//! and scaling, then repeated squaring, in f64.
//!
//! # Accuracy limit
//! `T` grows like `exp(|Re mu1| + |Im mu2|)` (the largest exponent of the field) and extracting
//! `K` from its blocks cancels about that factor squared: the relative error of `K` is about
//! `1e-16 exp(2 mu)` with `mu = max |mu1|, |mu2|` (`~|beta|^(1/4)` for slender elements), i.e.
//! full precision to `mu ~ 1`, 1e-12 at `mu ~ 4`, 1e-8 at `mu ~ 9`. Near an element pole (a
//! clamped-clamped root, where `det B = 0`) the entries are large and carry the usual
//! `eps / distance` relative error. It is the stand-in for the generated complex kernels and
//! stays as their independent test reference.

use dsm_runtime::kernels::{ElementMatrix8, SectionConstants};
use dsm_runtime::BeamTheory;
use num_complex::Complex64;

/// A 4x4 complex matrix, row-major.
pub type ComplexMatrix4 = [[Complex64; 4]; 4];

const ZERO: Complex64 = Complex64::new(0.0, 0.0);
const ONE: Complex64 = Complex64::new(1.0, 0.0);

fn mul(a: &ComplexMatrix4, b: &ComplexMatrix4) -> ComplexMatrix4 {
    let mut out = [[ZERO; 4]; 4];
    for i in 0..4 {
        for k in 0..4 {
            let aik = a[i][k];
            if aik == ZERO {
                continue;
            }
            for j in 0..4 {
                out[i][j] += aik * b[k][j];
            }
        }
    }
    out
}

fn identity() -> ComplexMatrix4 {
    let mut m = [[ZERO; 4]; 4];
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = ONE;
    }
    m
}

/// Parlett-Reinsch balancing with radix 2 on the moduli: `D^-1 H D`, `D = diag(2^e)`.
fn balancing_exponents(h: &ComplexMatrix4) -> [i32; 4] {
    let mut a: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| h[i][j].norm()));
    let mut e = [0i32; 4];
    for _ in 0..100 {
        let mut converged = true;
        for i in 0..4 {
            let mut c: f64 = (0..4).filter(|&j| j != i).map(|j| a[j][i]).sum();
            let r: f64 = (0..4).filter(|&j| j != i).map(|j| a[i][j]).sum();
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let total = c + r;
            let mut f = 1.0;
            let mut k = 0i32;
            while c < r / 2.0 {
                c *= 4.0;
                f *= 2.0;
                k += 1;
            }
            while c > r * 2.0 {
                c /= 4.0;
                f /= 2.0;
                k -= 1;
            }
            if (c + r) / f < 0.95 * total {
                converged = false;
                e[i] += k;
                for row in a.iter_mut() {
                    row[i] *= f;
                }
                for x in a[i].iter_mut() {
                    *x /= f;
                }
            }
        }
        if converged {
            break;
        }
    }
    e
}

/// `exp(H)` by balancing, scaling to norm below 1/2, Taylor to rounding level, squaring.
pub fn expm4(h: &ComplexMatrix4) -> ComplexMatrix4 {
    let e = balancing_exponents(h);
    let mut b = [[ZERO; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            b[i][j] = h[i][j] * 2f64.powi(e[j] - e[i]);
        }
    }
    let norm = (0..4)
        .map(|j| (0..4).map(|i| b[i][j].norm()).sum::<f64>())
        .fold(0.0, f64::max);
    let squarings = if norm > 0.5 {
        (norm / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let scale = 2f64.powi(-squarings);
    for row in b.iter_mut() {
        for x in row.iter_mut() {
            *x *= scale;
        }
    }
    let mut sum = identity();
    let mut term = identity();
    for k in 1..40 {
        term = mul(&term, &b);
        let inv = 1.0 / f64::from(k);
        let mut tn = 0.0f64;
        for i in 0..4 {
            for j in 0..4 {
                term[i][j] *= inv;
                sum[i][j] += term[i][j];
                tn = tn.max(term[i][j].norm());
            }
        }
        if tn < 1e-18 {
            break;
        }
    }
    for _ in 0..squarings {
        sum = mul(&sum, &sum);
    }
    let mut out = [[ZERO; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            out[i][j] = sum[i][j] * 2f64.powi(e[i] - e[j]);
        }
    }
    out
}

fn inv2(m: [[Complex64; 2]; 2]) -> Option<[[Complex64; 2]; 2]> {
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    if det == ZERO || !(det.re.is_finite() && det.im.is_finite()) {
        return None;
    }
    let d = ONE / det;
    Some([[m[1][1] * d, -m[0][1] * d], [-m[1][0] * d, m[0][0] * d]])
}

fn mul2(a: [[Complex64; 2]; 2], b: [[Complex64; 2]; 2]) -> [[Complex64; 2]; 2] {
    std::array::from_fn(|i| std::array::from_fn(|j| a[i][0] * b[0][j] + a[i][1] * b[1][j]))
}

type M2 = [[Complex64; 2]; 2];

/// `(cosh sqrt(M), sinh sqrt(M) / sqrt(M))` of a 2x2 matrix `M`: Taylor series after scaling
/// `M` by `4^-j` to norm below 1/4, then `j` doublings `c <- 2 c^2 - I`, `s <- s c` (both are
/// functions of `M`, so they commute).
fn cosh_sinhc(m: M2) -> (M2, M2) {
    let norm = m.iter().flatten().map(|z| z.norm()).sum::<f64>();
    let j = if norm > 0.25 {
        ((norm / 0.25).log2() / 2.0).ceil() as i32
    } else {
        0
    };
    let f = 4f64.powi(-j);
    let ms: M2 = std::array::from_fn(|r| std::array::from_fn(|c| m[r][c] * f));
    let id: M2 = [[ONE, ZERO], [ZERO, ONE]];
    let (mut c, mut s) = (id, id);
    let mut pw = id;
    // Terms M^k/(2k)! and M^k/(2k+1)!; with |M| <= 1/4 twelve terms reach 1e-30.
    let mut fc = 1.0;
    let mut fs = 1.0;
    for k in 1..12 {
        pw = mul2(pw, ms);
        let kk = k as f64;
        fc /= (2.0 * kk - 1.0) * (2.0 * kk);
        fs /= (2.0 * kk) * (2.0 * kk + 1.0);
        for r in 0..2 {
            for q in 0..2 {
                c[r][q] += pw[r][q] * fc;
                s[r][q] += pw[r][q] * fs;
            }
        }
    }
    for _ in 0..j {
        let c2 = mul2(c, c);
        s = mul2(s, c);
        c = std::array::from_fn(|r| std::array::from_fn(|q| c2[r][q] * 2.0 - id[r][q]));
    }
    (c, s)
}

/// The transfer matrix `exp(H)` over one element, state order `(z, p, q, n)`.
///
/// Why not a 4x4 exponential: `H` couples `(z, n)` only with `(p, q)`, `H = [[0, X], [Y, 0]]`
/// in that grouping with `X = [[1, gamma], [-rho, -1]]`, `Y = [[0, 1], [-beta, 0]]`, so
/// `exp(H) = [[c(XY), s(XY) X], [s(YX) Y, c(YX)]]` with `c = cosh sqrt`, `s = sinh sqrt / sqrt`:
/// two 2x2 matrix functions instead of a 4x4 exponential (cheaper, and the same rounding).
fn transfer(beta: Complex64, gamma: Complex64, rho: Complex64) -> ComplexMatrix4 {
    let x: M2 = [[ONE, gamma], [-rho, -ONE]];
    let y: M2 = [[ZERO, ONE], [-beta, ZERO]];
    let (c1, s1) = cosh_sinhc(mul2(x, y));
    let (c2, s2) = cosh_sinhc(mul2(y, x));
    let t12 = mul2(s1, x);
    let t21 = mul2(s2, y);
    // Grouped index -> state index: g1 = (z, n) = (0, 3), g2 = (p, q) = (1, 2).
    const G1: [usize; 2] = [0, 3];
    const G2: [usize; 2] = [1, 2];
    let mut t = [[ZERO; 4]; 4];
    for a in 0..2 {
        for b in 0..2 {
            t[G1[a]][G1[b]] = c1[a][b];
            t[G1[a]][G2[b]] = t12[a][b];
            t[G2[a]][G1[b]] = t21[a][b];
            t[G2[a]][G2[b]] = c2[a][b];
        }
    }
    t
}

/// The forward element matrix `Kf(lambda, omega)` [N/m, N, N m by entry], DOFs
/// `(Z0, Psi0, Z1, Psi1)`, for complex whirl `lambda` [rad/s] (motion `exp(i lambda t)`) at
/// spin `omega` [rad/s], in docs/theory.md's sign convention. Entries are non-finite exactly at an
/// element pole (clamped-clamped root); see the module doc for the accuracy.
pub fn k4_complex_reference(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> ComplexMatrix4 {
    let m = s.rho_a * lambda * lambda;
    let r = if theory.has_rotary_inertia() {
        s.rho_j * lambda * (lambda - 2.0 * omega)
    } else {
        ZERO
    };
    let c = if theory.has_shear() { s.shear_c } else { 0.0 };
    let l = s.l;
    let l2 = l * l;
    let beta = m * (l2 * l2 / s.ej);
    let gamma = Complex64::new(c * s.ej / l2, 0.0);
    let rho = r * (l2 / s.ej);
    let t = transfer(beta, gamma, rho);
    let blk = |r0: usize, c0: usize| -> [[Complex64; 2]; 2] {
        [
            [t[r0][c0], t[r0][c0 + 1]],
            [t[r0 + 1][c0], t[r0 + 1][c0 + 1]],
        ]
    };
    let (a, b, cc, d) = (blk(0, 0), blk(0, 2), blk(2, 0), blk(2, 2));
    let nan = Complex64::new(f64::NAN, f64::NAN);
    let Some(bi) = inv2(b) else {
        return [[nan; 4]; 4];
    };
    let bia = mul2(bi, a);
    let dbi = mul2(d, bi);
    let dbia = mul2(d, bia);
    let mut kd = [[ZERO; 4]; 4];
    for i in 0..2 {
        for j in 0..2 {
            kd[i][j] = bia[i][j];
            kd[i][j + 2] = -bi[i][j];
            kd[i + 2][j] = cc[i][j] - dbia[i][j];
            kd[i + 2][j + 2] = dbi[i][j];
        }
    }
    let sc = [1.0, l, 1.0, l];
    let f = s.ej / (l2 * l);
    std::array::from_fn(|i| std::array::from_fn(|j| kd[i][j] * (f * sc[i] * sc[j])))
}

/// The 8x8 real-plane matrix of Eq. 31 for complex whirl `lambda` [rad/s] at spin `omega`
/// [rad/s], DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`: `K11 = K22 = (Kf + Kb)/2`,
/// `K12 = -K21 = (i/2)(Kf - Kb)` with `Kb = Kf(-lambda)` (analytic continuation, not the
/// conjugate; docs/theory.md section 4).
pub fn k8_complex_reference(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> ElementMatrix8 {
    let kf = k4_complex_reference(theory, s, lambda, omega);
    let kb = k4_complex_reference(theory, s, -lambda, omega);
    let i = Complex64::i();
    let mut k = [[ZERO; 8]; 8];
    for p in 0..4 {
        for q in 0..4 {
            let sum = (kf[p][q] + kb[p][q]) * 0.5;
            let diff = (kf[p][q] - kb[p][q]) * 0.5;
            k[p][q] = sum;
            k[p + 4][q + 4] = sum;
            k[p][q + 4] = i * diff;
            k[p + 4][q] = -i * diff;
        }
    }
    k
}

#[cfg(test)]
mod tests {
    use super::*;
    use dsm_runtime::kernels;

    fn section() -> SectionConstants {
        // d = 0.04 m steel, 0.2 m long (the Kikuchi rotor's element).
        let a = std::f64::consts::PI * 0.04f64.powi(2) / 4.0;
        let j = std::f64::consts::PI * 0.04f64.powi(4) / 64.0;
        let g = 2.07e11 / 2.6;
        SectionConstants {
            l: 0.2,
            ej: 2.07e11 * j,
            rho_a: 7750.0 * a,
            rho_j: 7750.0 * j,
            shear_c: 1.0 / (0.68 * g * a),
        }
    }

    #[test]
    fn grouped_transfer_matrix_equals_the_4x4_exponential() {
        let c = |a: f64, b: f64| Complex64::new(a, b);
        for &(beta, gamma, rho) in &[
            (c(1.5, 0.3), c(0.01, 0.0), c(-0.02, 0.01)),
            (c(-40.0, 5.0), c(0.2, 0.0), c(0.5, -0.3)),
            (c(300.0, -80.0), c(0.0, 0.0), c(3.0, 1.0)),
        ] {
            let h = [
                [ZERO, ONE, gamma, ZERO],
                [ZERO, ZERO, ZERO, ONE],
                [-beta, ZERO, ZERO, ZERO],
                [ZERO, -rho, -ONE, ZERO],
            ];
            let (a, b) = (expm4(&h), transfer(beta, gamma, rho));
            let scale = a.iter().flatten().fold(0.0f64, |m, z| m.max(z.norm()));
            for i in 0..4 {
                for j in 0..4 {
                    let e = (a[i][j] - b[i][j]).norm() / scale;
                    assert!(e < 1e-13 * beta.norm().max(1.0), "{beta} ({i},{j}): {e:e}");
                }
            }
        }
    }

    #[test]
    fn real_lambda_matches_the_generated_kernels() {
        let s = section();
        for theory in BeamTheory::ALL {
            for &(lam, om) in &[(0.0, 0.0), (250.0, 0.0), (-900.0, 1000.0), (3000.0, 2500.0)] {
                let k = k4_complex_reference(theory, &s, Complex64::new(lam, 0.0), om);
                let g = kernels::k4(theory, &s, lam, om);
                let scale = g.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
                for i in 0..4 {
                    for j in 0..4 {
                        let e = (k[i][j] - g[i][j]).norm() / scale;
                        assert!(e < 1e-13, "{theory} {lam} {om} ({i},{j}): {e:e}");
                    }
                }
            }
        }
    }

    #[test]
    fn eight_by_eight_is_hermitian_only_for_real_lambda() {
        let s = section();
        let t = BeamTheory::Timoshenko;
        let k = k8_complex_reference(t, &s, Complex64::new(700.0, 0.0), 1000.0);
        let g = kernels::k8(t, &s, 700.0, 1000.0);
        for i in 0..8 {
            for j in 0..8 {
                assert!((k[i][j] - g[i][j]).norm() < 1e-12 * g[0][0].norm());
            }
        }
        let k = k8_complex_reference(t, &s, Complex64::new(700.0, 40.0), 1000.0);
        assert!((k[0][1] - k[1][0].conj()).norm() > 1e-6 * k[0][0].norm());
        // Reciprocity survives complex lambda: the 8x8 matrix is complex symmetric up to the
        // gyroscopic antisymmetry, K(lambda)^T = K(lambda) with omega -> -omega.
        let kt = k8_complex_reference(t, &s, Complex64::new(700.0, 40.0), -1000.0);
        for i in 0..8 {
            for j in 0..8 {
                assert!((k[i][j] - kt[j][i]).norm() < 1e-10 * k[0][0].norm());
            }
        }
    }
}
