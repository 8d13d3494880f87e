//! Damped eigenvalues as a user reads them: each eigenvalue of the damped analysis with its
//! normalised mode shape, damping ratio, logarithmic decrement and whirl class.

use super::interior::InteriorError;
use super::mode_shape::WhirlClass;
use super::node::NodeResponse;
use crate::analyses::damped::element::k8 as damped_k8;
use crate::analyses::damped::{
    eigenvalues_in, first_eigenvalues, log_decrement, DampedError, DampedRegion, Eigenvalue,
    Eigenvalues, Stability,
};
use crate::assembly::PLANE_DOFS;
use crate::kernels::SectionConstants;
use crate::linalg::dense_block::solve_block;
use crate::model::Rotor;
use num_complex::Complex64;

/// One damped eigenvalue (complex whirl speed) with its mode.
#[derive(Debug, Clone, PartialEq)]
pub struct DampedEigenvalue {
    /// Position in ascending damped frequency, from 1.
    pub index: usize,
    /// `lambda` [rad/s], motion `exp(i lambda t)`: `Re` the damped frequency, `Im > 0` decay.
    pub lambda: Complex64,
    /// Algebraic multiplicity (argument principle around it); 2 for the double modes of an
    /// isotropic rotor at rest.
    pub multiplicity: usize,
    /// The mode shape (for a multiple eigenvalue: one vector of its eigenspace).
    pub mode: DampedMode,
    /// Certified bound on the error of the growth rate [1/s]: the half-side of the smallest
    /// square about `lambda` in which the argument principle finds exactly `multiplicity`
    /// eigenvalues (infinite if none was certified); 0 for a conservative rotor, whose
    /// eigenvalues are real by structure.
    pub accuracy: f64,
    /// `Stable` or `Unstable` only if that square lies wholly on one side of the real axis,
    /// else `Marginal` (docs/damped.md, "Stability verdict").
    pub stability: Stability,
}

impl DampedEigenvalue {
    /// Damped natural frequency `Re lambda` [rad/s].
    pub fn frequency(&self) -> f64 {
        self.lambda.re
    }

    /// Growth rate `-Im lambda` [1/s]: positive is unstable.
    pub fn growth_rate(&self) -> f64 {
        // `0 - x`, not `-x`: a real eigenvalue grows at +0, never "-0".
        0.0 - self.lambda.im
    }

    /// Damping ratio `Im lambda / |lambda|` [-]: negative is unstable.
    pub fn damping_ratio(&self) -> f64 {
        self.lambda.im / self.lambda.norm()
    }

    /// Logarithmic decrement `2 pi Im lambda / Re lambda` [-]: the log of the ratio of two
    /// successive amplitude peaks; negative is unstable (API 684).
    pub fn log_decrement(&self) -> f64 {
        log_decrement(self.lambda)
    }

    /// Whether the mode certainly decays ([`Stability::Stable`]).
    pub fn is_stable(&self) -> bool {
        self.stability == Stability::Stable
    }

    /// Whether the mode certainly grows ([`Stability::Unstable`]).
    pub fn is_unstable(&self) -> bool {
        self.stability == Stability::Unstable
    }

    /// Whether the growth rate is within its accuracy of zero ([`Stability::Marginal`]).
    pub fn is_marginal(&self) -> bool {
        self.stability == Stability::Marginal
    }
}

/// The damped eigenvalues of a rotor at one spin in one region.
#[derive(Debug, Clone, PartialEq)]
pub struct DampedSolution {
    /// Spin speed [rad/s].
    pub spin: f64,
    /// The region searched.
    pub region: DampedRegion,
    /// Every eigenvalue in the region, ascending in damped frequency.
    pub eigenvalues: Vec<DampedEigenvalue>,
    /// The argument-principle count over the (slightly enlarged) searched rectangles, equal to
    /// the sum of the multiplicities found there.
    pub counted: usize,
    /// Global matrix evaluations of the search and the mode vectors.
    pub evaluations: usize,
    /// Global matrix evaluations of the certifying squares of the stability verdicts.
    pub verdict_evaluations: usize,
    /// Whether the rotor is conservative at this spin ([`Rotor::is_conservative_at`]): the
    /// eigenvalues are then the real whirl speeds, found on the real axis.
    pub conservative: bool,
}

impl DampedSolution {
    /// The solution of the damped analysis, every mode normalised.
    pub(crate) fn from_eigenvalues(raw: Eigenvalues) -> Self {
        let spin = raw.spin;
        DampedSolution {
            spin,
            region: raw.region,
            eigenvalues: raw
                .eigenvalues
                .into_iter()
                .map(|e| DampedEigenvalue::from_eigenvalue(e, spin))
                .collect(),
            counted: raw.counted,
            evaluations: raw.evaluations,
            verdict_evaluations: raw.verdict_evaluations,
            conservative: raw.conservative,
        }
    }
}

impl DampedEigenvalue {
    /// The eigenvalue `e` of the damped analysis at spin `spin` [rad/s], its mode normalised.
    pub(crate) fn from_eigenvalue(e: Eigenvalue, spin: f64) -> Self {
        DampedEigenvalue {
            index: e.index,
            lambda: e.lambda,
            multiplicity: e.multiplicity,
            mode: DampedMode::from_vector(e.lambda, spin, &e.vector),
            accuracy: e.accuracy,
            stability: e.stability,
        }
    }
}

/// Every damped eigenvalue (complex whirl speed) of `rotor` at spin `spin` [rad/s] in
/// `region`, each polished to about 1e-12 relative, with multiplicity and mode shape.
///
/// What is guaranteed (see `docs/damped.md`): the argument-principle count of the pole-free
/// characteristic function over a rectangle slightly larger than `region` equals the sum of
/// the multiplicities of the polished eigenvalues found in it, or an error is returned
/// ([`DampedError::Incomplete`], [`DampedError::OnContour`]).
pub fn damped_eigenvalues(
    rotor: &Rotor,
    spin: f64,
    region: &DampedRegion,
) -> Result<DampedSolution, DampedError> {
    eigenvalues_in(rotor, spin, region).map(DampedSolution::from_eigenvalues)
}

/// The first `count` damped eigenvalues by ascending damped frequency at spin `spin`
/// [rad/s], above `first_guess / 1000` [rad/s]. Fast path: the rectangle up to `top`
/// [rad/s], halfway between the `count`-th eigenvalue and the next predicted one, with the
/// decay and growth band of [`DampedRegion::up_to`]`(top)`, certified by the argument
/// principle. Fallback: frequency strips `(f_(k-1), f_k]` with `f_k = 2^k first_guess`
/// [rad/s] (at most up to `limit` [rad/s]), each with the band of `up_to(f_k)`, until they
/// hold `count` eigenvalues (with multiplicity), the frequencies below each strip searched
/// with its band too. `region` in the result is `up_to` of the last top: the region searched
/// whole and counted.
pub fn first_damped_eigenvalues(
    rotor: &Rotor,
    spin: f64,
    count: usize,
    first_guess: f64,
    limit: f64,
) -> Result<DampedSolution, DampedError> {
    first_eigenvalues(rotor, spin, count, first_guess, limit).map(DampedSolution::from_eigenvalues)
}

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
    /// The mode of eigenvalue `lambda` [rad/s] at spin `spin` [rad/s] from its null vector
    /// `v` (`(X, a, Y, b)` a node, largest displacement real and positive), scaled so that
    /// the largest orbit major semi-axis is 1.
    fn from_vector(lambda: Complex64, spin: f64, v: &[Complex64]) -> Self {
        let mut nodes: Vec<NodeResponse> = v
            .chunks(PLANE_DOFS)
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
        DampedMode {
            lambda,
            spin,
            nodes,
        }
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
        let k1 = damped_k8(
            el.theory,
            &first,
            el.axial_force,
            self.lambda,
            self.spin,
            el.torque,
        );
        let k2 = damped_k8(
            el.theory,
            &second,
            el.axial_force,
            self.lambda,
            self.spin,
            el.torque,
        );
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
