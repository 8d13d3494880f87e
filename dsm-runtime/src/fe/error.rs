//! Errors of the finite-element model.

use crate::model::RotorError;

/// Why a finite-element analysis cannot be done.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FeError {
    /// The rotor itself is inconsistent.
    #[error(transparent)]
    Rotor(#[from] RotorError),
    /// The mesh does not give one subdivision count per shaft element, or a count is zero.
    #[error("the mesh gives {given} subdivision counts for {elements} shaft elements (each count must be at least 1)")]
    Mesh {
        /// Counts given.
        given: usize,
        /// Shaft elements in the rotor.
        elements: usize,
    },
    /// The complex (4x4) form needs isotropic bearings.
    #[error("bearing at node {node} is anisotropic; use the real-plane form")]
    AnisotropicBearing {
        /// Rotor node of the bearing.
        node: usize,
    },
    /// An undamped conservative analysis met a bearing with cross-coupled (circulatory)
    /// stiffness, which has no symmetric eigenproblem.
    #[error("bearing at node {node} has non-symmetric stiffness (kxy != kyx); critical and whirl speeds of this analysis need symmetric stiffness")]
    NonSymmetricBearing {
        /// Rotor node of the bearing.
        node: usize,
    },
    /// Critical speeds with speed-dependent bearings are a nonlinear problem this model does
    /// not solve.
    #[error("bearing at node {node} has speed-dependent coefficients; critical speeds need constant ones")]
    SpeedDependentBearing {
        /// Rotor node of the bearing.
        node: usize,
    },
    /// The static stiffness is not positive definite: the rotor is not held against
    /// rigid-body motion.
    #[error("the static stiffness is not positive definite: the rotor is not supported against rigid-body motion")]
    Unsupported,
    /// The dynamic stiffness is singular at the requested speed (a resonance of an undamped
    /// system).
    #[error("the dynamic stiffness is singular at {speed} rad/s")]
    Singular {
        /// The speed [rad/s].
        speed: f64,
    },
    /// A speed that is not a finite number.
    #[error("speed {0} rad/s is not finite")]
    NonFiniteSpeed(f64),
    /// The eigenvalue iteration did not converge.
    #[error("the eigenvalue iteration did not converge")]
    NoConvergence,
}
