//! Errors of assembly and of the Hermitian factorisation.

use crate::model::RotorError;

/// Why a global matrix could not be assembled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AssemblyError {
    /// The whirl or spin speed is not a finite number.
    #[error("whirl speed {lambda} rad/s / spin {omega} rad/s is not finite")]
    NonFiniteSpeed {
        /// Whirl speed [rad/s].
        lambda: f64,
        /// Spin speed [rad/s].
        omega: f64,
    },
    /// An element matrix is infinite or undefined: the element sits on one of its own
    /// clamped-clamped natural frequencies (a pole, docs/theory.md section 7.4), or the kernel
    /// failed at this argument (e.g. the direct kernel at `lambda = 0`).
    #[error("element {element} has no finite dynamic stiffness at whirl {lambda} rad/s, spin {omega} rad/s (an element pole or a kernel failure)")]
    NonFiniteElement {
        /// The element index.
        element: usize,
        /// Whirl speed [rad/s].
        lambda: f64,
        /// Spin speed [rad/s].
        omega: f64,
    },
    /// The storage was made for another rotor.
    #[error("matrix has {got} nodes, the rotor {expected}")]
    SizeMismatch {
        /// Nodes of the rotor.
        expected: usize,
        /// Nodes of the matrix.
        got: usize,
    },
    /// The rotor is inconsistent.
    #[error(transparent)]
    Rotor(#[from] RotorError),
}
