//! The exact response at a point inside a shaft element.
//!
//! Inside an element the field is the element's own exact solution, fixed by its two end
//! displacements. Splitting the element at `s` into `[0, s]` and `[s, l]` (same section) and
//! prescribing both ends, the middle node is the only unknown of a 3-node system:
//! `(K1_mm + K2_mm) q_s = -K1_m0 q_0 - K2_m1 q_1`. This is exact by construction (no shape
//! functions), because each piece is again an exact dynamic stiffness element.

use super::node::NodeResponse;
use crate::assembly::Form;
use crate::kernels::{self, SectionConstants};
use crate::linalg::dense_block::solve_block;
use crate::model::Rotor;
use num_complex::Complex64;

/// Why the response inside an element could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InteriorError {
    /// No such element.
    #[error("element {element} does not exist (the rotor has {count} elements)")]
    NoElement {
        /// The element asked for.
        element: usize,
        /// How many there are.
        count: usize,
    },
    /// The position is outside the element.
    #[error("position {s} m is outside element {element} of length {length} m")]
    OutsideElement {
        /// The element.
        element: usize,
        /// The position from its left end \[m\].
        s: f64,
        /// Its length \[m\].
        length: f64,
    },
    /// The end responses given do not belong to this element's nodes.
    #[error("end responses are for nodes {left} and {right}, element {element} joins {element} and {}", element + 1)]
    WrongNodes {
        /// The element.
        element: usize,
        /// Node of the left response.
        left: usize,
        /// Node of the right response.
        right: usize,
    },
    /// A piece of the split element is at one of its clamped-clamped natural frequencies, or
    /// the element itself is (then the ends do not determine the interior).
    #[error("element {element} cannot be split at {s} m at {speed} rad/s: a clamped-clamped resonance of a piece")]
    Resonant {
        /// The element.
        element: usize,
        /// The position \[m\].
        s: f64,
        /// The whirl speed [rad/s] (the spin speed for a synchronous response).
        speed: f64,
    },
}

/// The synchronous response at distance `s` \[m\] from the left end of `element`, at spin
/// `speed` [rad/s], from the responses of the element's end nodes (`left`, `right`, e.g. from
/// [`crate::analyses::Response::nodes`]). Uses the complex form for isotropic rotors and the
/// real-plane form otherwise, like the unbalance response.
pub fn response_in_element(
    rotor: &Rotor,
    element: usize,
    s: f64,
    speed: f64,
    left: &NodeResponse,
    right: &NodeResponse,
) -> Result<NodeResponse, InteriorError> {
    field_in_element(
        rotor,
        element,
        s,
        speed,
        speed,
        Form::for_rotor(rotor),
        left,
        right,
    )
}

/// The exact harmonic field at distance `s` \[m\] from the left end of `element` for whirl
/// speed `lambda` [rad/s] at spin `omega` [rad/s], from the amplitudes of the element's end
/// nodes, in `form`. The complex form needs pure forward motion at `lambda` (`Y = -i X`);
/// the real-plane form (`x = Re[X exp(i lambda t)]`, ...) holds any motion, so use it for
/// mode shapes of backward or mixed whirl.
#[allow(clippy::too_many_arguments)]
pub fn field_in_element(
    rotor: &Rotor,
    element: usize,
    s: f64,
    lambda: f64,
    omega: f64,
    form: Form,
    left: &NodeResponse,
    right: &NodeResponse,
) -> Result<NodeResponse, InteriorError> {
    let count = rotor.elements.len();
    let el = rotor
        .elements
        .get(element)
        .ok_or(InteriorError::NoElement { element, count })?;
    if left.node != element || right.node != element + 1 {
        return Err(InteriorError::WrongNodes {
            element,
            left: left.node,
            right: right.node,
        });
    }
    if !(s >= 0.0 && s <= el.length) {
        return Err(InteriorError::OutsideElement {
            element,
            s,
            length: el.length,
        });
    }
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
    let resonant = InteriorError::Resonant {
        element,
        s,
        speed: lambda,
    };
    match form {
        Form::Complex => {
            let k1 = kernels::k4_axial(el.theory, &first, lambda, omega, el.axial_force);
            let k2 = kernels::k4_axial(el.theory, &second, lambda, omega, el.axial_force);
            let q0 = [left.x, left.slope_x];
            let q1 = [right.x, right.slope_x];
            let mut a = [[Complex64::new(0.0, 0.0); 2]; 2];
            let mut b = [Complex64::new(0.0, 0.0); 2];
            for i in 0..2 {
                for j in 0..2 {
                    a[i][j] = Complex64::new(k1[2 + i][2 + j] + k2[i][j], 0.0);
                    b[i] -= k1[2 + i][j] * q0[j] + k2[i][2 + j] * q1[j];
                }
            }
            let q = solve_block(a, b).filter(finite).ok_or(resonant)?;
            Ok(NodeResponse::from_complex(element, q[0], q[1]))
        }
        Form::RealPlane => {
            // 8x8 order (X0, a0, X1, a1, Y0, b0, Y1, b1): node 0 -> 0,1,4,5; node 1 -> 2,3,6,7.
            const N0: [usize; 4] = [0, 1, 4, 5];
            const N1: [usize; 4] = [2, 3, 6, 7];
            let k1 = kernels::k8_axial(el.theory, &first, lambda, omega, el.axial_force);
            let k2 = kernels::k8_axial(el.theory, &second, lambda, omega, el.axial_force);
            let q0 = left.plane_dofs();
            let q1 = right.plane_dofs();
            let mut a = [[Complex64::new(0.0, 0.0); 4]; 4];
            let mut b = [Complex64::new(0.0, 0.0); 4];
            for i in 0..4 {
                for j in 0..4 {
                    a[i][j] = k1[N1[i]][N1[j]] + k2[N0[i]][N0[j]];
                    b[i] -= k1[N1[i]][N0[j]] * q0[j] + k2[N0[i]][N1[j]] * q1[j];
                }
            }
            let q = solve_block(a, b).filter(finite).ok_or(resonant)?;
            Ok(NodeResponse::from_plane(element, q[0], q[1], q[2], q[3]))
        }
    }
}

fn finite<const N: usize>(q: &[Complex64; N]) -> bool {
    q.iter().all(|z| z.re.is_finite() && z.im.is_finite())
}
