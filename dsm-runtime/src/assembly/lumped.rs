//! Point masses and support nodes (pedestals) in the global matrix (docs/theory.md, "Point
//! masses and support nodes").
//!
//! A support node is lumped: its two DOFs `(x, y)` touch only the bearing above it and its
//! own connection below, so they are eliminated exactly, level by level from ground up (a
//! block `LDL^H` step on DOFs of their own). What remains at the shaft node is the bearing's
//! effective dynamic stiffness, a rational function of the whirl `lambda`, and the eliminated
//! pivots `E_k(lambda)`: their inertia belongs to the Wittrick-Williams `J0` and their
//! determinants to the pole-free root function, which is how the count and the determinant
//! searches stay exact with the support DOFs in the model.

use crate::model::{Bearing, BearingCoefficients, Rotor};
use num_complex::Complex64;

/// A 2x2 block on `(x, y)` [N/m].
pub(crate) type Mat2 = [[Complex64; 2]; 2];

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// `K + i lambda C` of one set of coefficients [N/m].
pub(crate) fn coefficient_matrix(c: &BearingCoefficients, lambda: Complex64) -> Mat2 {
    let i = Complex64::i();
    [
        [c.kxx + i * lambda * c.cxx, c.kxy + i * lambda * c.cxy],
        [c.kyx + i * lambda * c.cyx, c.kyy + i * lambda * c.cyy],
    ]
}

/// A bearing's own dynamic stiffness `K + i lambda C - lambda^2 M` [N/m] at spin `omega`
/// [rad/s], its mass coefficients included (acting on the relative motion across it).
fn bearing_link(b: &Bearing, lambda: Complex64, omega: f64) -> Mat2 {
    let mut z = coefficient_matrix(&b.at(omega), lambda);
    if b.has_mass() {
        let m = b.mass_at(omega);
        let l2 = lambda * lambda;
        z[0][0] -= l2 * m.mxx;
        z[0][1] -= l2 * m.mxy;
        z[1][0] -= l2 * m.myx;
        z[1][1] -= l2 * m.myy;
    }
    z
}

fn add(a: &Mat2, b: &Mat2) -> Mat2 {
    [
        [a[0][0] + b[0][0], a[0][1] + b[0][1]],
        [a[1][0] + b[1][0], a[1][1] + b[1][1]],
    ]
}

fn sub(a: &Mat2, b: &Mat2) -> Mat2 {
    [
        [a[0][0] - b[0][0], a[0][1] - b[0][1]],
        [a[1][0] - b[1][0], a[1][1] - b[1][1]],
    ]
}

fn mul(a: &Mat2, b: &Mat2) -> Mat2 {
    [
        [
            a[0][0] * b[0][0] + a[0][1] * b[1][0],
            a[0][0] * b[0][1] + a[0][1] * b[1][1],
        ],
        [
            a[1][0] * b[0][0] + a[1][1] * b[1][0],
            a[1][0] * b[0][1] + a[1][1] * b[1][1],
        ],
    ]
}

fn det(a: &Mat2) -> Complex64 {
    a[0][0] * a[1][1] - a[0][1] * a[1][0]
}

/// `a^-1 b` by Cramer's rule (2x2: exact to rounding, and no pivoting question).
fn solve(a: &Mat2, b: &Mat2) -> Mat2 {
    let d = det(a);
    let inv = [[a[1][1] / d, -a[0][1] / d], [-a[1][0] / d, a[0][0] / d]];
    mul(&inv, b)
}

fn solve_vec(a: &Mat2, v: [Complex64; 2]) -> [Complex64; 2] {
    let d = det(a);
    [
        (a[1][1] * v[0] - a[0][1] * v[1]) / d,
        (a[0][0] * v[1] - a[1][0] * v[0]) / d,
    ]
}

fn apply(a: &Mat2, v: [Complex64; 2]) -> [Complex64; 2] {
    [
        a[0][0] * v[0] + a[0][1] * v[1],
        a[1][0] * v[0] + a[1][1] * v[1],
    ]
}

/// The pivot `E = up + G - lambda^2 M` of support node `s` carried through `up`, with
/// everything below it eliminated, `visit`ed for every node of the chain from the bottom up;
/// returns `up - up E^-1 up`, what the chain from `s` down adds at the node above.
fn condense(
    rotor: &Rotor,
    s: usize,
    up: &Mat2,
    lambda: Complex64,
    omega: f64,
    visit: &mut impl FnMut(usize, &Mat2),
) -> Mat2 {
    let node = &rotor.support_nodes[s];
    let link = coefficient_matrix(&node.at(omega), lambda);
    let ground = match node.below {
        None => link,
        Some(t) => condense(rotor, t, &link, lambda, omega, visit),
    };
    let l2 = lambda * lambda;
    let mut e = add(up, &ground);
    e[0][0] -= l2 * node.mass_x;
    e[1][1] -= l2 * node.mass_y;
    visit(s, &e);
    sub(up, &mul(up, &solve(&e, up)))
}

/// The dynamic stiffness [N/m] bearing `b` puts on its shaft node's `(x, y)` at whirl
/// `lambda` [rad/s] and spin `omega` [rad/s], its support nodes eliminated exactly; `visit`
/// gets every eliminated pivot `E_k`.
pub(crate) fn bearing_matrix_visit(
    rotor: &Rotor,
    b: &Bearing,
    lambda: Complex64,
    omega: f64,
    visit: &mut impl FnMut(usize, &Mat2),
) -> Mat2 {
    let zb = bearing_link(b, lambda, omega);
    match b.support {
        None => zb,
        Some(s) => condense(rotor, s, &zb, lambda, omega, visit),
    }
}

/// As [`bearing_matrix_visit`] without the pivots.
pub(crate) fn bearing_matrix(rotor: &Rotor, b: &Bearing, lambda: Complex64, omega: f64) -> Mat2 {
    bearing_matrix_visit(rotor, b, lambda, omega, &mut |_, _| {})
}

/// The complex-form (forward whirl, `(1, -i)` eigenvector) value of an isotropic block:
/// `m_xx - i m_xy`.
pub(crate) fn complex_value(m: &Mat2) -> Complex64 {
    m[0][0] - Complex64::i() * m[0][1]
}

/// What the eliminated support DOFs contribute at one real whirl speed of an undamped rotor:
/// their negative eigenvalues (the Sturm count of the support block with the shaft held) and
/// the sign and `log10 |.|` of its determinant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SupportPivots {
    /// Negative eigenvalues of the eliminated support block.
    pub negative: usize,
    /// The phase of its determinant (`+-1` where it is real).
    pub phase: Complex64,
    /// `log10` of its modulus.
    pub log10: f64,
    /// Whether a pivot was exactly singular (a support resonance with the shaft held).
    pub singular: bool,
}

/// The pivots of every support node of `rotor` at whirl `lambda` [rad/s] and spin `omega`
/// [rad/s]; `complex_form`: the count of the complex form (one complex DOF a support node,
/// forward whirl at `lambda`), else of the real-plane form (two DOFs). The negative count is
/// meaningful for Hermitian pivots (undamped, symmetric stiffness) at real `lambda`.
pub(crate) fn support_pivots(
    rotor: &Rotor,
    lambda: Complex64,
    omega: f64,
    complex_form: bool,
) -> SupportPivots {
    let mut out = SupportPivots {
        negative: 0,
        phase: Complex64::new(1.0, 0.0),
        log10: 0.0,
        singular: false,
    };
    for b in rotor.bearings.iter().filter(|b| b.support.is_some()) {
        bearing_matrix_visit(rotor, b, lambda, omega, &mut |_, e| {
            let (d, negative) = if complex_form {
                let v = complex_value(e);
                (v, usize::from(v.re < 0.0))
            } else {
                // Hermitian 2x2: eigenvalue signs from the determinant and the diagonal.
                let d = det(e);
                let n = if d.re < 0.0 {
                    1
                } else if e[0][0].re < 0.0 {
                    2
                } else {
                    0
                };
                (d, n)
            };
            out.negative += negative;
            let m = d.norm();
            if m == 0.0 || !m.is_finite() {
                out.singular = true;
            } else {
                out.phase *= d / m;
                out.log10 += m.log10();
            }
        });
    }
    out
}

/// The motion `(x, y)` [m] of every support node under bearing `b` for the shaft node's
/// motion `shaft` at whirl `lambda` [rad/s] and spin `omega` [rad/s], from the top down:
/// `(support node index, [x, y])`.
pub(crate) fn support_motion(
    rotor: &Rotor,
    b: &Bearing,
    lambda: Complex64,
    omega: f64,
    shaft: [Complex64; 2],
) -> Vec<(usize, [Complex64; 2])> {
    let mut pivots: Vec<(usize, Mat2)> = Vec::new();
    bearing_matrix_visit(rotor, b, lambda, omega, &mut |s, e| pivots.push((s, *e)));
    // Visited bottom-up; walk down from the bearing.
    pivots.reverse();
    let mut up = bearing_link(b, lambda, omega);
    let mut above = shaft;
    let mut out = Vec::with_capacity(pivots.len());
    for (s, e) in pivots {
        let u = solve_vec(&e, apply(&up, above));
        out.push((s, u));
        up = coefficient_matrix(&rotor.support_nodes[s].at(omega), lambda);
        above = u;
    }
    out
}

/// The block a point mass adds: `-lambda^2 diag(m_x, m_y)` [N/m].
pub(crate) fn point_mass_matrix(mass_x: f64, mass_y: f64, lambda: Complex64) -> Mat2 {
    let l2 = lambda * lambda;
    [[-l2 * mass_x, ZERO], [ZERO, -l2 * mass_y]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{BearingLaw, ShaftElement, SupportNode};

    fn coefficients(k: f64, c: f64) -> BearingCoefficients {
        BearingCoefficients {
            kxx: k,
            kyy: 1.5 * k,
            kxy: 0.1 * k,
            kyx: 0.1 * k,
            cxx: c,
            cyy: c,
            ..Default::default()
        }
    }

    fn rotor(levels: usize) -> Rotor {
        let el = ShaftElement::new(
            0.2,
            0.05,
            0.0,
            crate::model::Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap(),
            None,
            crate::model::BeamTheory::Timoshenko,
        )
        .unwrap();
        let mut supports = Vec::new();
        for k in 0..levels {
            let s = SupportNode::new(
                format!("s{k}"),
                20.0 + k as f64,
                30.0,
                BearingLaw::Constant(coefficients(3e7 * (k + 1) as f64, 50.0)),
            )
            .unwrap();
            supports.push(if k + 1 < levels { s.on(k + 1) } else { s });
        }
        let b = Bearing::constant(0, coefficients(1e8, 100.0))
            .unwrap()
            .on(0);
        let b2 = Bearing::constant(2, coefficients(1e8, 100.0)).unwrap();
        crate::model::RotorParts {
            name: "t".into(),
            description: None,
            elements: vec![el; 2],
            disks: vec![],
            bearings: vec![b, b2],
            supports: vec![],
            unbalances: vec![],
            couplings: vec![],
            torsional_supports: vec![],
            thrust_bearings: vec![],
            point_masses: vec![],
            support_nodes: supports,
        }
        .build()
        .unwrap()
    }

    /// The condensed block against the dense elimination of the whole chain: shaft node held
    /// at a unit motion, the support DOFs solved from their own rows.
    #[test]
    fn condensation_is_the_dense_schur_complement() {
        let r = rotor(3);
        let lambda = Complex64::new(310.0, -4.0);
        let omega = 200.0;
        let z = bearing_matrix(&r, &r.bearings[0], lambda, omega);
        // Dense: DOFs (shaft x, y, s0 x, y, s1 x, y, s2 x, y).
        let n = 8;
        let mut a = nalgebra::DMatrix::<Complex64>::zeros(n, n);
        let mut link = |p: usize, q: Option<usize>, m: &Mat2| {
            for i in 0..2 {
                for j in 0..2 {
                    a[(2 * p + i, 2 * p + j)] += m[i][j];
                    if let Some(q) = q {
                        a[(2 * q + i, 2 * q + j)] += m[i][j];
                        a[(2 * p + i, 2 * q + j)] -= m[i][j];
                        a[(2 * q + i, 2 * p + j)] -= m[i][j];
                    }
                }
            }
        };
        link(
            0,
            Some(1),
            &coefficient_matrix(&r.bearings[0].at(omega), lambda),
        );
        for k in 0..3 {
            let s = &r.support_nodes[k];
            link(
                1 + k,
                s.below.map(|b| b + 1),
                &coefficient_matrix(&s.at(omega), lambda),
            );
        }
        for k in 0..3 {
            let s = &r.support_nodes[k];
            a[(2 + 2 * k, 2 + 2 * k)] -= lambda * lambda * s.mass_x;
            a[(3 + 2 * k, 3 + 2 * k)] -= lambda * lambda * s.mass_y;
        }
        let ass = a.view((0, 0), (2, 2)).into_owned();
        let asb = a.view((0, 2), (2, 6)).into_owned();
        let abs = a.view((2, 0), (6, 2)).into_owned();
        let abb = a.view((2, 2), (6, 6)).into_owned();
        let schur = &ass - &asb * abb.clone().lu().solve(&abs).unwrap();
        for i in 0..2 {
            for j in 0..2 {
                let e = (schur[(i, j)] - z[i][j]).norm() / schur[(0, 0)].norm();
                assert!(e < 1e-12, "({i},{j}): {} vs {}", schur[(i, j)], z[i][j]);
            }
        }
        // The pivots' determinant is that of the support block.
        let p = support_pivots(&r, lambda, omega, false);
        let d = abb.determinant();
        assert!((d.norm().log10() - p.log10).abs() < 1e-12);
        assert!((d / d.norm() - p.phase).norm() < 1e-10);
        // The support motions solve the support rows for the shaft motion (1, 0.5i).
        let shaft = [Complex64::new(1.0, 0.0), Complex64::new(0.0, 0.5)];
        let u = support_motion(&r, &r.bearings[0], lambda, omega, shaft);
        let mut full = nalgebra::DVector::<Complex64>::zeros(8);
        full[0] = shaft[0];
        full[1] = shaft[1];
        for (s, v) in &u {
            full[2 + 2 * s] = v[0];
            full[3 + 2 * s] = v[1];
        }
        let r_rows = (&a * &full).rows(2, 6).norm();
        assert!(r_rows < 1e-9 * a.norm(), "{r_rows}");
    }

    /// The negative count of the pivots is the inertia of the (Hermitian) support block.
    #[test]
    fn pivot_count_is_the_inertia_of_the_support_block() {
        let mut r = rotor(2);
        for s in &mut r.support_nodes {
            let BearingLaw::Constant(c) = &mut s.law else {
                unreachable!()
            };
            c.cxx = 0.0;
            c.cyy = 0.0;
        }
        let BearingLaw::Constant(c) = &mut r.bearings[0].law else {
            unreachable!()
        };
        c.cxx = 0.0;
        c.cyy = 0.0;
        let (mut last, mut seen) = (0, 0);
        for step in 1..400 {
            let lambda = step as f64 * 20.0;
            let p = support_pivots(&r, Complex64::new(lambda, 0.0), 0.0, false);
            // Dense support block (shaft held) eigenvalues.
            let mut a = nalgebra::DMatrix::<f64>::zeros(4, 4);
            let kb = r.bearings[0].at(0.0);
            let (s0, s1) = (&r.support_nodes[0], &r.support_nodes[1]);
            let (l0, l1) = (s0.at(0.0), s1.at(0.0));
            let m = |c: &BearingCoefficients| nalgebra::Matrix2::new(c.kxx, c.kxy, c.kyx, c.kyy);
            let (b, k0, k1) = (m(&kb), m(&l0), m(&l1));
            a.view_mut((0, 0), (2, 2)).copy_from(&(b + k0));
            a.view_mut((2, 2), (2, 2)).copy_from(&(k0 + k1));
            a.view_mut((0, 2), (2, 2)).copy_from(&(-k0));
            a.view_mut((2, 0), (2, 2)).copy_from(&(-k0));
            for (d, mass) in [s0.mass_x, s0.mass_y, s1.mass_x, s1.mass_y]
                .iter()
                .enumerate()
            {
                a[(d, d)] -= lambda * lambda * mass;
            }
            let neg = a
                .symmetric_eigen()
                .eigenvalues
                .iter()
                .filter(|&&v| v < 0.0)
                .count();
            assert_eq!(p.negative, neg, "at {lambda}");
            assert!(p.negative >= last);
            last = p.negative;
            seen = seen.max(neg);
        }
        assert_eq!(seen, 4, "the sweep passes every support resonance");
    }
}
