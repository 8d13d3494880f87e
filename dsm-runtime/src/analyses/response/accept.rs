//! The acceptance of a fast-path solve, and what an accepted solve hands back.

/// Largest normwise backward error (in units of the data) the block LU may leave; above it
/// the banded LU with refinement takes over. A backward-stable solve gives a few `eps`.
pub(crate) const FAST_PATH_BACKWARD_ERROR: f64 = 64.0 * f64::EPSILON;

/// What an accepted solve hands back: `||K||_inf` (`|re| + |im|`) of the plane matrix, the
/// the norms of the solutions, the relative residual and the backward error.
pub(crate) struct Accepted {
    pub(crate) k_norm: f64,
    /// `|re| + |im|` infinity norms of the plane response and probe solution.
    pub(crate) q_inf: f64,
    pub(crate) z_inf: f64,
    pub(crate) residual: f64,
    pub(crate) backward_error: f64,
}
