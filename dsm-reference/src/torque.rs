//! The element dynamic stiffness under a constant torque `T` [N m] (semi-tangential end
//! moments, docs/theory.md section 13), from the transfer matrix of the first-order field
//! equations with the torque in arbitrary-precision complex arithmetic: it shares no formula
//! with the generated torque kernels (which build the element from the four roots of the
//! quartic characteristic polynomial).
//!
//! In the state `(Z, Psi, Q, Ms)`, `Ms = EJ Psi' - (i/2) T Psi` the semi-tangential moment,
//! dimensionless over `s/l` as in docs/theory.md section 2, with `theta = T l/(2 EJ)`:
//!
//! ```text
//! H_d = [[0, 1, gamma, 0], [0, i theta, 0, 1], [-beta, 0, 0, 0], [0, -(rho + theta^2), -1, i theta]]
//! ```
//!
//! and `K` follows from `exp(H_d)` exactly as for the plain element (the same block
//! extraction, end loads `(-Q(0), -Ms(0), Q(l), Ms(l))`). At `T = 0` this is
//! [`crate::transfer_complex::k4_reference_complex`]'s system matrix.

use crate::transfer::{balanced_norm, balancing_exponents, to_big, Big};
use crate::transfer_complex::{
    check_complex, expm, round_matrix, to_cbig, working_precision_complex, Cbig, Cmatrix4,
};
use crate::ReferenceError;
use dsm_runtime::kernels::SectionConstants;
use dsm_runtime::BeamTheory;
use num_complex::Complex64;

/// `K` (SI units) at the complex whirl `lambda` under the torque `torque`, unrounded.
fn k4_big_torque(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: &Cbig,
    omega: &Big,
    torque: f64,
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
    let theta = to_big("torque", torque, bits)? * &l / (&ej * Big::from(2));
    let z = || Cbig::real(zero.clone(), &zero);
    let re = |x: &Big| Cbig::real(x.clone(), &zero);
    let i_theta = Cbig {
        re: zero.clone(),
        im: theta.clone(),
    };
    let h: Cmatrix4 = [
        [z(), re(&one), re(&gamma), z()],
        [z(), i_theta.clone(), z(), re(&one)],
        [beta.neg(), z(), z(), z()],
        [
            z(),
            rho.add(&re(&(&theta * &theta))).neg(),
            re(&-one.clone()),
            i_theta,
        ],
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

/// The working precision [bits] under the torque: the plain element's (which grows with the
/// exponential growth of its fundamental solutions) plus what the torque can add to that
/// growth (`8.7 (|theta| + sqrt|theta|)` bits, `theta = T l/(2 EJ)`: the roots move by at
/// most about `2 |theta| + 2 sqrt|theta|`) and 16 bits of margin.
fn precision_torque(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
    torque: f64,
) -> Result<usize, ReferenceError> {
    check_complex(s, lambda, omega)?;
    if !torque.is_finite() {
        return Err(ReferenceError::NonFinite {
            field: "torque",
            value: torque,
        });
    }
    let theta = (torque * s.l / (2.0 * s.ej)).abs();
    let extra = (8.7 * (theta + theta.sqrt())).ceil() as usize + 16;
    Ok((working_precision_complex(theory, s, lambda, omega)? + extra).max(64))
}

/// The forward element dynamic stiffness `Kf(lambda, omega)` [N/m, N, N m by entry] under the
/// torque `torque` [N m] (docs/theory.md section 13), DOFs `(Z0, Psi0, Z1, Psi1)`, end loads
/// `(-Q(0), -Ms(0), Q(l), Ms(l))` with the semi-tangential moment `Ms = EJ Psi' - (i/2) T Psi`,
/// for a complex whirl `lambda` [rad/s] at a real spin `omega` [rad/s], correctly computed to
/// f64 from the f64 inputs. Hermitian for real `lambda`.
pub fn k4_reference_torque(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
    torque: f64,
) -> Result<[[Complex64; 4]; 4], ReferenceError> {
    let bits = precision_torque(theory, s, lambda, omega, torque)?;
    let lam = to_cbig(lambda, bits)?;
    let om = to_big("omega", omega, bits)?;
    round_matrix(&k4_big_torque(theory, s, &lam, &om, torque, bits)?, lambda)
}

/// The Eq. 31 8x8 element matrix (DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`) under the torque
/// `torque` [N m] at a complex whirl `lambda` [rad/s] and real spin `omega` [rad/s]: from
/// `Kf = K(lambda, T)` and the backward `Kb = K(-lambda, -T)` (the mirror image `y -> -y`
/// reverses the torque as it reverses the spin), combined before rounding.
pub fn k8_reference_torque(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
    torque: f64,
) -> Result<[[Complex64; 8]; 8], ReferenceError> {
    let bits = precision_torque(theory, s, lambda, omega, torque)?
        .max(precision_torque(theory, s, -lambda, omega, torque)?);
    let lam = to_cbig(lambda, bits)?;
    let om = to_big("omega", omega, bits)?;
    let kf = k4_big_torque(theory, s, &lam, &om, torque, bits)?;
    let kb = k4_big_torque(theory, s, &lam.neg(), &om, -torque, bits)?;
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

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // entry-by-entry matrix checks
mod tests {
    use super::*;
    use crate::transfer_complex::k4_reference_complex;
    use dsm_runtime::{Material, ShaftElement};

    fn section(theory: BeamTheory) -> SectionConstants {
        let steel = Material::with_poisson(206e9, 7800.0, 0.3).expect("steel");
        ShaftElement::new(0.3, 0.05, 0.0, steel, None, theory)
            .expect("element")
            .section_constants()
    }

    /// Without torque the system matrix is the plain one: the same numbers.
    #[test]
    fn zero_torque_is_the_plain_reference() {
        for t in BeamTheory::ALL {
            let s = section(t);
            let lam = Complex64::new(900.0, -40.0);
            let a = k4_reference_torque(t, &s, lam, 500.0, 0.0).expect("torque");
            let b = k4_reference_complex(t, &s, lam, 500.0).expect("plain");
            for i in 0..4 {
                for j in 0..4 {
                    let d = (a[i][j] - b[i][j]).norm();
                    assert!(d <= 1e-15 * b[i][j].norm().max(1.0), "{t:?} {i}{j}");
                }
            }
        }
    }

    /// The semi-tangential element is Hermitian for real `lambda`, and the torque changes it.
    #[test]
    fn hermitian_for_real_lambda() {
        for t in BeamTheory::ALL {
            let s = section(t);
            let torque = 0.3 * s.ej / s.l;
            let k = k4_reference_torque(t, &s, Complex64::new(700.0, 0.0), 300.0, torque)
                .expect("torque");
            let kmax = k.iter().flatten().fold(0.0f64, |m, x| m.max(x.norm()));
            let mut im_max = 0.0f64;
            for i in 0..4 {
                for j in 0..4 {
                    assert!(
                        (k[i][j] - k[j][i].conj()).norm() <= 1e-14 * kmax,
                        "{t:?} {i}{j}"
                    );
                    im_max = im_max.max(k[i][j].im.abs());
                }
            }
            assert!(im_max > 1e-3 * kmax, "{t:?}: the torque left K real");
        }
    }
}
