//! Mode shapes of damped whirl: nodal amplitudes from the null vector of `K(lambda)` and the
//! exact shape inside elements.

use super::element;
use super::error::DampedError;
use super::stiffness::{DampedStiffness, DOFS};
use crate::kernels::SectionConstants;
use crate::model::Rotor;
use crate::results::{InteriorError, NodeResponse, WhirlClass};
use crate::solvers::dense_block::solve_block;
use num_complex::Complex64;

/// Solves of the inverse iteration for a mode shape.
const INVERSE_ITERATIONS: usize = 3;

/// The mode shape of a damped eigenvalue `lambda` at spin `spin` [rad/s]:
/// `x = Re[X exp(i lambda t)]`, `y = Re[Y exp(i lambda t)]`, so each node traces an
/// elliptic orbit that shrinks (or grows) by `exp(-Im lambda t)`. Normalised so that the
/// largest orbit major semi-axis over the nodes is 1 and the largest nodal displacement
/// amplitude is real and positive; only ratios carry meaning.
#[derive(Debug, Clone, PartialEq)]
pub struct DampedMode {
    /// The eigenvalue [rad/s].
    pub lambda: Complex64,
    /// Spin speed [rad/s].
    pub spin: f64,
    /// The amplitudes and orbit of every node, by node index.
    pub nodes: Vec<NodeResponse>,
}

impl DampedMode {
    /// The null vector of `K(lambda)` by inverse iteration: one factorisation (the block LU
    /// where reliable), a few solves from a deterministic start with every free DOF excited.
    /// At a polished eigenvalue `K` is singular to working precision, so each solve
    /// amplifies the null-space component by about `1 / (eps cond)`.
    pub(crate) fn compute(k: &mut DampedStiffness, lambda: Complex64) -> Result<Self, DampedError> {
        k.factor_for_solves(lambda)?;
        let spin = k.spin();
        let mut seed = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64) / ((1u64 << 53) as f64) + 0.5
        };
        let mut v: Vec<Complex64> = (0..k.dim())
            .map(|i| {
                if k.is_fixed(i) {
                    Complex64::new(0.0, 0.0)
                } else {
                    Complex64::new(next(), next() - 1.0)
                }
            })
            .collect();
        for _ in 0..INVERSE_ITERATIONS {
            k.solve_in_place(&mut v);
            let big = v.iter().fold(0.0f64, |m, z| m.max(z.norm()));
            if !(big.is_finite() && big > 0.0) {
                return Err(DampedError::NonFinite { element: 0, lambda });
            }
            v.iter_mut().for_each(|z| *z /= big);
        }
        // Largest displacement amplitude real positive.
        let big = v
            .iter()
            .enumerate()
            .filter(|(i, _)| i % 2 == 0)
            .max_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))
            .map(|(_, z)| *z)
            .unwrap_or(Complex64::new(1.0, 0.0));
        if big.norm() > 0.0 {
            let p = big.conj() / big.norm();
            v.iter_mut().for_each(|z| *z *= p);
        }
        let mut nodes: Vec<NodeResponse> = v
            .chunks(DOFS)
            .enumerate()
            .map(|(n, q)| NodeResponse::from_plane(n, q[0], q[1], q[2], q[3]))
            .collect();
        let major = nodes.iter().fold(0.0f64, |m, n| m.max(n.orbit().major));
        if major > 0.0 {
            for n in nodes.iter_mut() {
                *n = NodeResponse::from_plane(
                    n.node,
                    n.x / major,
                    n.slope_x / major,
                    n.y / major,
                    n.slope_y / major,
                );
            }
        }
        Ok(DampedMode {
            lambda,
            spin,
            nodes,
        })
    }

    /// The forward-whirl fraction `sum |Zf|^2 / (sum |Zf|^2 + sum |Zb|^2)` over the nodes
    /// [-] (1 pure forward, 0 pure backward).
    pub fn forward_fraction(&self) -> f64 {
        let (f, b) = self.nodes.iter().fold((0.0, 0.0), |(f, b), n| {
            let o = n.orbit();
            (f + o.forward.norm_sqr(), b + o.backward.norm_sqr())
        });
        if f + b == 0.0 {
            0.5
        } else {
            f / (f + b)
        }
    }

    /// The class of [`Self::forward_fraction`], by the one rule of
    /// [`WhirlClass::of_fraction`].
    pub fn whirl(&self) -> WhirlClass {
        WhirlClass::of_fraction(self.forward_fraction())
    }

    /// The exact shape at distance `s` \[m\] from the left end of `element`: the element cut
    /// at `s` into two exact elements with both outer ends prescribed.
    pub fn in_element(
        &self,
        rotor: &Rotor,
        element: usize,
        s: f64,
    ) -> Result<NodeResponse, InteriorError> {
        let count = rotor.elements.len();
        let el = rotor
            .elements
            .get(element)
            .filter(|_| element + 1 < self.nodes.len())
            .ok_or(InteriorError::NoElement { element, count })?;
        if !(s >= 0.0 && s <= el.length) {
            return Err(InteriorError::OutsideElement {
                element,
                s,
                length: el.length,
            });
        }
        let (left, right) = (&self.nodes[element], &self.nodes[element + 1]);
        let at = |n: &NodeResponse| NodeResponse {
            node: element,
            ..*n
        };
        if s == 0.0 {
            return Ok(at(left));
        }
        if s == el.length {
            return Ok(at(right));
        }
        let sc = el.section_constants();
        let first = SectionConstants { l: s, ..sc };
        let second = SectionConstants {
            l: el.length - s,
            ..sc
        };
        const N0: [usize; 4] = [0, 1, 4, 5];
        const N1: [usize; 4] = [2, 3, 6, 7];
        let k1 = element::k8(el.theory, &first, self.lambda, self.spin);
        let k2 = element::k8(el.theory, &second, self.lambda, self.spin);
        let (q0, q1) = (left.plane_dofs(), right.plane_dofs());
        let mut a = [[Complex64::new(0.0, 0.0); 4]; 4];
        let mut b = [Complex64::new(0.0, 0.0); 4];
        for i in 0..4 {
            for j in 0..4 {
                a[i][j] = k1[N1[i]][N1[j]] + k2[N0[i]][N0[j]];
                b[i] -= k1[N1[i]][N0[j]] * q0[j] + k2[N0[i]][N1[j]] * q1[j];
            }
        }
        let q = solve_block(a, b)
            .filter(|q| q.iter().all(|z| z.re.is_finite() && z.im.is_finite()))
            .ok_or(InteriorError::Resonant {
                element,
                s,
                speed: self.lambda.re,
            })?;
        Ok(NodeResponse::from_plane(element, q[0], q[1], q[2], q[3]))
    }
}
