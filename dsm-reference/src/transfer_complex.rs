//! The element dynamic stiffness at a complex whirl `lambda` (damped eigenvalues), from the
//! transfer matrix of the first-order field equations in arbitrary-precision complex
//! arithmetic: the complex counterpart of [`crate::transfer`], sharing no formula with the
//! closed forms of Eq. 17.
//!
//! The field equations (docs/theory.md section 2) hold for any complex `lambda` with
//! `z = Z exp(i lambda t)`: `Z' = Psi + c Q`, `Psi' = M/EJ`, `Q' = -m Z`, `M' = -Q - r Psi`
//! with the complex `m = rhoA lambda^2` and `r = rhoJ (lambda^2 - 2 omega lambda)`. The transfer
//! matrix `exp(H)` of the dimensionless system is entire in `lambda`, so this evaluation is the
//! analytic continuation by construction (no branch of any square root is ever chosen).
//! As in the real reference, `exp(H)` is a Taylor series after exact power-of-two balancing,
//! scaling and squaring, and the working precision grows with the exponential growth of the
//! blocks ([`working_precision_complex`]). Only the final `K` is rounded to f64.

use crate::transfer::{balanced_norm, balancing_exponents, check_inputs, to_big, to_f64, Big};
use crate::ReferenceError;
use dsm_runtime::kernels::SectionConstants;
use dsm_runtime::BeamTheory;
use num_complex::Complex64;

/// A complex number of two arbitrary-precision reals.
#[derive(Debug, Clone)]
pub(crate) struct Cbig {
    pub(crate) re: Big,
    pub(crate) im: Big,
}

impl Cbig {
    pub(crate) fn real(re: Big, zero: &Big) -> Self {
        Cbig {
            re,
            im: zero.clone(),
        }
    }
    pub(crate) fn add(&self, o: &Cbig) -> Cbig {
        Cbig {
            re: &self.re + &o.re,
            im: &self.im + &o.im,
        }
    }
    pub(crate) fn sub(&self, o: &Cbig) -> Cbig {
        Cbig {
            re: &self.re - &o.re,
            im: &self.im - &o.im,
        }
    }
    pub(crate) fn neg(&self) -> Cbig {
        Cbig {
            re: -self.re.clone(),
            im: -self.im.clone(),
        }
    }
    pub(crate) fn mul(&self, o: &Cbig) -> Cbig {
        Cbig {
            re: &self.re * &o.re - &self.im * &o.im,
            im: &self.re * &o.im + &self.im * &o.re,
        }
    }
    pub(crate) fn scale(&self, x: &Big) -> Cbig {
        Cbig {
            re: &self.re * x,
            im: &self.im * x,
        }
    }
    pub(crate) fn div(&self, o: &Cbig) -> Cbig {
        let den = &o.re * &o.re + &o.im * &o.im;
        Cbig {
            re: (&self.re * &o.re + &self.im * &o.im) / &den,
            im: (&self.im * &o.re - &self.re * &o.im) / &den,
        }
    }
    pub(crate) fn shift(&self, k: i64) -> Cbig {
        // `k` is bounded by the f64 exponent range, so the cast cannot truncate.
        Cbig {
            re: self.re.clone() << (k as isize),
            im: self.im.clone() << (k as isize),
        }
    }
    pub(crate) fn is_zero(&self) -> bool {
        self.re.repr().significand().is_zero() && self.im.repr().significand().is_zero()
    }
    pub(crate) fn to_c64(&self) -> Complex64 {
        Complex64::new(to_f64(&self.re), to_f64(&self.im))
    }
}

pub(crate) type Cmatrix4 = [[Cbig; 4]; 4];

fn mat_mul(a: &Cmatrix4, b: &Cmatrix4) -> Cmatrix4 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let mut acc = a[i][0].mul(&b[0][j]);
            for k in 1..4 {
                acc = acc.add(&a[i][k].mul(&b[k][j]));
            }
            acc
        })
    })
}

fn identity(zero: &Big) -> Cmatrix4 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let x = if i == j {
                zero.clone() + Big::ONE
            } else {
                zero.clone()
            };
            Cbig::real(x, zero)
        })
    })
}

/// `exp(x)` for `||x||_1 <= norm` by Taylor series and squarings (as in the real reference).
pub(crate) fn expm(x: &Cmatrix4, norm: f64, bits: usize, zero: &Big) -> Cmatrix4 {
    if norm == 0.0 {
        return identity(zero);
    }
    let j = (bits as f64).sqrt().ceil();
    let squarings = (norm.log2().ceil() + j).max(0.0) as i64;
    let scaled: Cmatrix4 =
        std::array::from_fn(|r| std::array::from_fn(|c| x[r][c].shift(-squarings)));
    let log2_norm = norm.log2() - squarings as f64;
    let mut sum = identity(zero);
    let mut term = identity(zero);
    let mut log2_term = 0.0;
    let mut k = 1u32;
    loop {
        let prod = mat_mul(&term, &scaled);
        let inv_k = (zero.clone() + Big::ONE) / (zero.clone() + Big::from(k));
        term = std::array::from_fn(|r| std::array::from_fn(|c| prod[r][c].scale(&inv_k)));
        for r in 0..4 {
            for c in 0..4 {
                sum[r][c] = sum[r][c].add(&term[r][c]);
            }
        }
        log2_term += log2_norm - f64::from(k).log2();
        if log2_term < -(bits as f64) - 8.0 || k > 10_000 {
            break;
        }
        k += 1;
    }
    for _ in 0..squarings {
        sum = mat_mul(&sum, &sum);
    }
    sum
}

pub(crate) fn check_complex(
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> Result<(), ReferenceError> {
    if !lambda.im.is_finite() {
        return Err(ReferenceError::NonFinite {
            field: "lambda",
            value: lambda.im,
        });
    }
    check_inputs(s, lambda.re, omega)
}

/// f64 estimates `(beta, gamma, rho)` of the dimensionless coefficients.
fn dimensionless_f64(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> (Complex64, f64, Complex64) {
    let m = s.rho_a * lambda * lambda;
    let r = if theory.has_rotary_inertia() {
        s.rho_j * lambda * (lambda - 2.0 * omega)
    } else {
        Complex64::new(0.0, 0.0)
    };
    let c = if theory.has_shear() { s.shear_c } else { 0.0 };
    let l2 = s.l * s.l;
    (m * l2 * l2 / s.ej, c * s.ej / l2, r * l2 / s.ej)
}

fn magnitudes(beta: Complex64, gamma: f64, rho: Complex64) -> [[f64; 4]; 4] {
    [
        [0.0, 1.0, gamma, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [-beta.norm(), 0.0, 0.0, 0.0],
        [0.0, -rho.norm(), -1.0, 0.0],
    ]
}

/// The exponential growth rate of the transfer matrix, `Re sqrt(tau1) + Re sqrt(tau2)` with
/// `tau` the roots of `t^2 + 2 V t - W = 0` (f64 estimate, an upper bound of the growth of
/// the fundamental solutions `exp(+-sqrt(tau) s/l)`).
fn growth(beta: Complex64, gamma: f64, rho: Complex64) -> f64 {
    // In the dimensionless variables V = (beta gamma + rho)/2, W = beta (1 - rho gamma).
    let v = 0.5 * (beta * gamma + rho);
    let w = beta * (1.0 - rho * gamma);
    let root = (v * v + w).sqrt();
    let (t1, t2) = (root - v, -v - root);
    t1.sqrt().re.abs() + t2.sqrt().re.abs()
}

/// The working precision \[bits\] of [`k4_reference_complex`] at this point: as in the real
/// reference, `96 + 4.35 g + 4 log2(2 + |H|)` with `g` the growth rate of both roots.
pub fn working_precision_complex(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> Result<usize, ReferenceError> {
    check_complex(s, lambda, omega)?;
    let (beta, gamma, rho) = dimensionless_f64(theory, s, lambda, omega);
    let h = magnitudes(beta, gamma, rho);
    let norm = balanced_norm(&h, &balancing_exponents(&h));
    let g = growth(beta, gamma, rho);
    let bits = 96.0 + (4.35 * g).ceil() + 4.0 * (2.0 + norm).log2().ceil();
    Ok(bits as usize)
}

/// `K` (SI units) at the complex whirl `lambda` in `bits` of precision, unrounded.
fn k4_big(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: &Cbig,
    omega: &Big,
    bits: usize,
) -> Result<Cmatrix4, ReferenceError> {
    k4_big_axial(theory, s, lambda, omega, 0.0, bits)
}

/// [`k4_big`] under the axial force `axial` [N] (tension positive): the system matrix of
/// docs/theory.md section 12 (`a = 1/(1 + gamma pi)`, `pi = P l^2/EJ`), the plain one at
/// `axial = 0` exactly.
fn k4_big_axial(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: &Cbig,
    omega: &Big,
    axial: f64,
    bits: usize,
) -> Result<Cmatrix4, ReferenceError> {
    let zero = to_big("zero", 0.0, bits)?;
    let one = zero.clone() + Big::ONE;
    let l = to_big("l", s.l, bits)?;
    let ej = to_big("ej", s.ej, bits)?;
    let rho_a = to_big("rho_a", s.rho_a, bits)?;
    let rho_j = if theory.has_rotary_inertia() {
        to_big("rho_j", s.rho_j, bits)?
    } else {
        zero.clone()
    };
    let c = if theory.has_shear() {
        to_big("shear_c", s.shear_c, bits)?
    } else {
        zero.clone()
    };
    let lam2 = lambda.mul(lambda);
    let m = lam2.scale(&rho_a);
    let two_omega = omega * Big::from(2);
    let r = lam2.sub(&lambda.scale(&two_omega)).scale(&rho_j);
    let l2 = &l * &l;
    let beta = m.scale(&(&l2 * &l2 / &ej));
    let gamma = &c * &ej / &l2;
    let rho = r.scale(&(&l2 / &ej));
    let z = || Cbig::real(zero.clone(), &zero);
    let re = |x: &Big| Cbig::real(x.clone(), &zero);
    let pi = to_big("axial", axial, bits)? * &l2 / &ej;
    let a = &one / &(&one + &gamma * &pi);
    let h: Cmatrix4 = [
        [z(), re(&a), re(&(&a * &gamma)), z()],
        [z(), z(), z(), re(&one)],
        [beta.neg(), z(), z(), z()],
        [z(), re(&(&a * &pi)).sub(&rho), re(&-a.clone()), z()],
    ];
    let hf: [[f64; 4]; 4] = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let x = h[i][j].to_c64();
            x.re.abs() + x.im.abs()
        })
    });
    let e = balancing_exponents(&hf);
    let hb: Cmatrix4 = std::array::from_fn(|i| std::array::from_fn(|j| h[i][j].shift(e[j] - e[i])));
    let tb = expm(&hb, balanced_norm(&hf, &e), bits, &zero);
    let t: Cmatrix4 = std::array::from_fn(|i| std::array::from_fn(|j| tb[i][j].shift(e[i] - e[j])));
    let blk = |r0: usize, c0: usize| -> [[Cbig; 2]; 2] {
        std::array::from_fn(|i| std::array::from_fn(|j| t[r0 + i][c0 + j].clone()))
    };
    let (a, b, cc, d) = (blk(0, 0), blk(0, 2), blk(2, 0), blk(2, 2));
    let det = b[0][0].mul(&b[1][1]).sub(&b[0][1].mul(&b[1][0]));
    if det.is_zero() {
        let lam = lambda.to_c64();
        return Err(ReferenceError::ComplexPole {
            re: lam.re,
            im: lam.im,
        });
    }
    let binv = [
        [b[1][1].div(&det), b[0][1].div(&det).neg()],
        [b[1][0].div(&det).neg(), b[0][0].div(&det)],
    ];
    let mul2 = |x: &[[Cbig; 2]; 2], y: &[[Cbig; 2]; 2]| -> [[Cbig; 2]; 2] {
        std::array::from_fn(|i| {
            std::array::from_fn(|j| x[i][0].mul(&y[0][j]).add(&x[i][1].mul(&y[1][j])))
        })
    };
    let binv_a = mul2(&binv, &a);
    let d_binv_a = mul2(&d, &binv_a);
    let d_binv = mul2(&d, &binv);
    let scale_l = [one.clone(), l.clone(), one.clone(), l.clone()];
    let ej_l3 = &ej / &(&l2 * &l);
    Ok(std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let (bi, bj) = (i % 2, j % 2);
            let kd = match (i < 2, j < 2) {
                (true, true) => binv_a[bi][bj].clone(),
                (true, false) => binv[bi][bj].neg(),
                (false, true) => cc[bi][bj].sub(&d_binv_a[bi][bj]),
                (false, false) => d_binv[bi][bj].clone(),
            };
            kd.scale(&(&ej_l3 * &scale_l[i] * &scale_l[j]))
        })
    }))
}

pub(crate) fn to_cbig(lambda: Complex64, bits: usize) -> Result<Cbig, ReferenceError> {
    Ok(Cbig {
        re: to_big("lambda", lambda.re, bits)?,
        im: to_big("lambda", lambda.im, bits)?,
    })
}

pub(crate) fn round_matrix<const N: usize>(
    k: &[[Cbig; N]; N],
    lambda: Complex64,
) -> Result<[[Complex64; N]; N], ReferenceError> {
    let out: [[Complex64; N]; N] =
        std::array::from_fn(|i| std::array::from_fn(|j| k[i][j].to_c64()));
    if out
        .iter()
        .flatten()
        .all(|x| x.re.is_finite() && x.im.is_finite())
    {
        Ok(out)
    } else {
        Err(ReferenceError::ComplexPole {
            re: lambda.re,
            im: lambda.im,
        })
    }
}

/// The forward element dynamic stiffness `Kf(lambda, omega)` [N/m, N, N m by entry], DOFs
/// `(Z0, Psi0, Z1, Psi1)`, for a complex whirl `lambda` [rad/s] at a real spin `omega` [rad/s],
/// correctly computed to f64 from the f64 inputs (at [`working_precision_complex`]).
pub fn k4_reference_complex(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> Result<[[Complex64; 4]; 4], ReferenceError> {
    let bits = working_precision_complex(theory, s, lambda, omega)?;
    k4_reference_complex_with_precision(theory, s, lambda, omega, bits)
}

/// [`k4_reference_complex`] at a given working precision `bits` (at least 64).
pub fn k4_reference_complex_with_precision(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
    bits: usize,
) -> Result<[[Complex64; 4]; 4], ReferenceError> {
    check_complex(s, lambda, omega)?;
    let bits = bits.max(64);
    let lam = to_cbig(lambda, bits)?;
    let om = to_big("omega", omega, bits)?;
    round_matrix(&k4_big(theory, s, &lam, &om, bits)?, lambda)
}

/// [`k4_reference_complex`] under the axial force `axial` [N] (tension positive, on the slope;
/// docs/theory.md section 12), end loads `(-V0, -M0, V1, M1)`. The working precision is the
/// plain one's plus what the force can add to the growth of both roots
/// (`8.7 sqrt(|pi|)` bits, `pi = P l^2/EJ`) and 16 bits of margin.
pub fn k4_reference_complex_axial(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
    axial: f64,
) -> Result<[[Complex64; 4]; 4], ReferenceError> {
    check_complex(s, lambda, omega)?;
    if !axial.is_finite() {
        return Err(ReferenceError::NonFinite {
            field: "axial",
            value: axial,
        });
    }
    let extra = (8.7 * (axial.abs() * s.l * s.l / s.ej).sqrt()).ceil() as usize + 16;
    let bits = (working_precision_complex(theory, s, lambda, omega)? + extra).max(64);
    let lam = to_cbig(lambda, bits)?;
    let om = to_big("omega", omega, bits)?;
    round_matrix(&k4_big_axial(theory, s, &lam, &om, axial, bits)?, lambda)
}

/// The Eq. 31 8x8 element matrix (DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`) at a complex whirl
/// `lambda` [rad/s] and real spin `omega` [rad/s], from `Kf = K(lambda)` and the analytic
/// continuation `Kb = K(-lambda)`, combined before rounding.
pub fn k8_reference_complex(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> Result<[[Complex64; 8]; 8], ReferenceError> {
    let bits = working_precision_complex(theory, s, lambda, omega)?
        .max(working_precision_complex(theory, s, -lambda, omega)?);
    let lam = to_cbig(lambda, bits)?;
    let om = to_big("omega", omega, bits)?;
    let kf = k4_big(theory, s, &lam, &om, bits)?;
    let kb = k4_big(theory, s, &lam.neg(), &om, bits)?;
    let half = to_big("half", 0.5, bits)?;
    let k: [[Cbig; 8]; 8] = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let (a, b) = (&kf[i % 4][j % 4], &kb[i % 4][j % 4]);
            match (i < 4, j < 4) {
                (true, true) | (false, false) => a.add(b).scale(&half),
                // (i/2)(Kf - Kb) above, -(i/2)(Kf - Kb) below.
                (true, false) => {
                    let d = a.sub(b).scale(&half);
                    Cbig {
                        re: -d.im,
                        im: d.re,
                    }
                }
                (false, true) => {
                    let d = a.sub(b).scale(&half);
                    Cbig {
                        re: d.im,
                        im: -d.re,
                    }
                }
            }
        })
    });
    round_matrix(&k, lambda)
}

/// The relative condition number of `Kf` at this point: the largest of
/// `|K(x (1 + d)) - K(x)|_max / (h |K(x)|_max)` over `x = lambda` with `d = +-h, +-i h`,
/// `x = omega, l` with `d = +-h`, `h = 2^-24`, in high precision (as the real reference's
/// `condition_number`, with the complex directions of `lambda` added).
pub fn condition_number_complex(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> Result<f64, ReferenceError> {
    let bits = working_precision_complex(theory, s, lambda, omega)? + 64;
    let lam = to_cbig(lambda, bits)?;
    let om = to_big("omega", omega, bits)?;
    let k0 = k4_big(theory, s, &lam, &om, bits)?;
    let kmax = k0
        .iter()
        .flatten()
        .fold(0.0f64, |a, x| a.max(x.to_c64().norm()));
    let h = 2f64.powi(-24);
    let rel_change = |k: &Cmatrix4, step: f64| -> f64 {
        let mut worst = 0.0f64;
        for i in 0..4 {
            for j in 0..4 {
                worst = worst.max(k[i][j].sub(&k0[i][j]).to_c64().norm());
            }
        }
        worst / (step * kmax)
    };
    let mut cond = 0.0f64;
    if lambda.norm() != 0.0 {
        for step in [
            Complex64::new(1.0 + h, 0.0),
            Complex64::new(1.0 - h, 0.0),
            Complex64::new(1.0, h),
            Complex64::new(1.0, -h),
        ] {
            let ls = lam.mul(&to_cbig(step, bits)?);
            cond = cond.max(rel_change(&k4_big(theory, s, &ls, &om, bits)?, h));
        }
    }
    if omega != 0.0 {
        for step in [1.0 + h, 1.0 - h] {
            let os = &om * &to_big("step", step, bits)?;
            cond = cond.max(rel_change(&k4_big(theory, s, &lam, &os, bits)?, h));
        }
    }
    for sign in [1.0, -1.0] {
        let shifted = SectionConstants {
            l: s.l * (1.0 + sign * h),
            ..*s
        };
        let dl = ((shifted.l - s.l) / s.l).abs();
        if dl > 0.0 {
            cond = cond.max(rel_change(&k4_big(theory, &shifted, &lam, &om, bits)?, dl));
        }
    }
    Ok(cond)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::transfer::{k4_reference, k8_reference};

    fn solid(l: f64) -> SectionConstants {
        let (e, rho, nu, kappa) = (206e9, 7800.0, 0.3, 0.8863636363636364);
        let g = e / (2.0 * (1.0 + nu));
        let d: f64 = 0.02;
        let a = std::f64::consts::PI * d * d / 4.0;
        let j = std::f64::consts::PI * d.powi(4) / 64.0;
        SectionConstants {
            l,
            ej: e * j,
            rho_a: rho * a,
            rho_j: rho * j,
            shear_c: 1.0 / (kappa * g * a),
        }
    }

    fn normwise<const N: usize>(a: &[[Complex64; N]; N], b: &[[Complex64; N]; N]) -> f64 {
        let (mut d, mut n) = (0.0f64, 0.0f64);
        for i in 0..N {
            for j in 0..N {
                d = d.max((a[i][j] - b[i][j]).norm());
                n = n.max(b[i][j].norm());
            }
        }
        d / n
    }

    /// On the real axis the complex reference is the real one (independent code paths:
    /// complex arithmetic with zero imaginary parts against real arithmetic).
    #[test]
    fn equals_the_real_reference_on_the_real_axis() {
        for theory in BeamTheory::ALL {
            for (l, lam, om) in [(0.3, 500.0, 500.0), (0.3, -7e4, 2e4), (2.0, 2e5, 1e5)] {
                let s = solid(l);
                let kr = k4_reference(theory, &s, lam, om).unwrap();
                let kc = k4_reference_complex(theory, &s, Complex64::new(lam, 0.0), om).unwrap();
                let kr: [[Complex64; 4]; 4] =
                    std::array::from_fn(|i| std::array::from_fn(|j| Complex64::new(kr[i][j], 0.0)));
                assert!(normwise(&kc, &kr) <= 2.3e-16, "{theory} {l} {lam}");
                let k8r = k8_reference(theory, &s, lam, om).unwrap();
                let k8c = k8_reference_complex(theory, &s, Complex64::new(lam, 0.0), om).unwrap();
                assert!(normwise(&k8c, &k8r) <= 2.3e-16, "{theory} {l} {lam}");
            }
        }
    }

    /// Schwarz reflection: the field equations have real coefficients, so
    /// `K(conj lambda) = conj K(lambda)`; and K stays complex symmetric.
    #[test]
    fn reflection_and_symmetry() {
        let s = solid(0.7);
        let lam = Complex64::new(3e3, 900.0);
        let k = k4_reference_complex(BeamTheory::Timoshenko, &s, lam, 1e3).unwrap();
        let kc = k4_reference_complex(BeamTheory::Timoshenko, &s, lam.conj(), 1e3).unwrap();
        let conj: [[Complex64; 4]; 4] =
            std::array::from_fn(|i| std::array::from_fn(|j| k[i][j].conj()));
        assert!(normwise(&kc, &conj) <= 2.3e-16);
        let t: [[Complex64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| k[j][i]));
        assert!(normwise(&k, &t) <= 4e-16);
    }

    /// 256 more bits do not change the rounded result: the precision rule holds for complex
    /// points with growth from both roots.
    #[test]
    fn precision_is_sufficient() {
        let cases = [
            (BeamTheory::Timoshenko, 2.0, Complex64::new(2e5, 1e5), 1e5),
            (
                BeamTheory::EulerBernoulli,
                0.6,
                Complex64::new(2e4, -1e4),
                0.0,
            ),
            (BeamTheory::Rayleigh, 0.3, Complex64::new(-1e4, 5e3), 3000.0),
            (BeamTheory::Shear, 1.0, Complex64::new(1e3, 1e3), 0.0),
        ];
        for (theory, l, lam, om) in cases {
            let s = solid(l);
            let bits = working_precision_complex(theory, &s, lam, om).unwrap();
            let k = k4_reference_complex(theory, &s, lam, om).unwrap();
            let more =
                k4_reference_complex_with_precision(theory, &s, lam, om, bits + 256).unwrap();
            assert!(normwise(&k, &more) <= 2.3e-16, "{theory} {l} {lam}");
        }
    }
}
