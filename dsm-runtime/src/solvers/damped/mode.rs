//! Mode shapes of damped whirl: nodal amplitudes from the null vector of `K(lambda)` and the
//! exact shape inside elements.

use super::element;
use super::error::DampedError;
use super::stiffness::{DampedStiffness, DOFS};
use crate::kernels::SectionConstants;
use crate::model::Rotor;
use crate::results::{InteriorError, NodeResponse, WhirlClass};
use crate::solvers::dense_block::solve_block;
use crate::solvers::null_vector::null_vectors;
use num_complex::Complex64;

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
    /// The null vector of `K(lambda)` (one banded LU, inverse iteration).
    pub(crate) fn compute(k: &mut DampedStiffness, lambda: Complex64) -> Result<Self, DampedError> {
        k.assemble(lambda)?;
        let spin = k.spin();
        let (kk, lu, fixed) = k.parts();
        let v = null_vectors(kk, lu, 1, |i| fixed[i])
            .map_err(|_| DampedError::NonFinite { element: 0, lambda })?;
        let mut v = v.into_iter().next().unwrap_or_default();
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
        let major = nodes.iter().fold(0.0f64, |m, n| m.max(n.orbit.major));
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
            (
                f + n.orbit.forward.norm_sqr(),
                b + n.orbit.backward.norm_sqr(),
            )
        });
        if f + b == 0.0 {
            0.5
        } else {
            f / (f + b)
        }
    }

    /// Forward when the forward fraction is at least one half, backward otherwise.
    pub fn whirl(&self) -> WhirlClass {
        if self.forward_fraction() >= 0.5 {
            WhirlClass::Forward
        } else {
            WhirlClass::Backward
        }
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
