//! The response of one node (or one point of the shaft).

use super::orbit::Orbit;
use crate::analyses::response::PlaneAmplitudes;
use num_complex::Complex64;

/// Synchronous response of one point of the shaft: `x = Re[X exp(i omega t)]` etc.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeResponse {
    /// The node index (for an interior point: the element's left node).
    pub node: usize,
    /// Complex amplitude `X` of the displacement `x` \[m\].
    pub x: Complex64,
    /// Complex amplitude `Y` of the displacement `y` \[m\].
    pub y: Complex64,
    /// Complex amplitude of the slope `a = dx/ds` \[rad\].
    pub slope_x: Complex64,
    /// Complex amplitude of the slope `b = dy/ds` \[rad\].
    pub slope_y: Complex64,
}

impl NodeResponse {
    /// From the real-plane amplitudes `(X, a, Y, b)` [m, rad, m, rad].
    pub fn from_plane(
        node: usize,
        x: Complex64,
        slope_x: Complex64,
        y: Complex64,
        slope_y: Complex64,
    ) -> Self {
        NodeResponse {
            node,
            x,
            y,
            slope_x,
            slope_y,
        }
    }

    /// From the complex-form amplitudes `(Z, Psi)` of pure forward synchronous whirl
    /// `z = Z exp(i omega t)`: then `X = Z`, `Y = -i Z` (and likewise for the slopes).
    pub fn from_complex(node: usize, z: Complex64, psi: Complex64) -> Self {
        let mi = -Complex64::i();
        NodeResponse::from_plane(node, z, psi, mi * z, mi * psi)
    }

    /// A point at rest.
    pub fn zero(node: usize) -> Self {
        let z = Complex64::new(0.0, 0.0);
        NodeResponse::from_plane(node, z, z, z, z)
    }

    /// The orbit of the displacement ([`Orbit::from_xy`] of `x`, `y` \[m\]), computed when
    /// asked rather than stored: a response sweep writes every node of every point, while a
    /// Bode plot or a peak search reads a few nodes, and the orbit (two moduli and an
    /// `atan2`) cost about as much a node as the response's own check pass.
    pub fn orbit(&self) -> Orbit {
        Orbit::from_xy(self.x, self.y)
    }

    /// The amplitudes in real-plane node order `(X, a, Y, b)`.
    pub fn plane_dofs(&self) -> [Complex64; 4] {
        [self.x, self.slope_x, self.y, self.slope_y]
    }
}

impl PlaneAmplitudes for NodeResponse {
    #[inline]
    fn from_plane(
        node: usize,
        x: Complex64,
        slope_x: Complex64,
        y: Complex64,
        slope_y: Complex64,
    ) -> Self {
        NodeResponse::from_plane(node, x, slope_x, y, slope_y)
    }
}
