//! Where a response solve writes its answer: every node's real-plane amplitudes, into a type
//! the caller chooses (the public node response of `results`), with no copy in between.

use num_complex::Complex64;

/// A node's response as a solve writes it: built from its real-plane amplitudes
/// `(X, a, Y, b)` [m, rad, m, rad].
pub(crate) trait PlaneAmplitudes {
    /// The node `node` with amplitudes `X`, `a = dX/ds`, `Y`, `b = dY/ds`.
    fn from_plane(
        node: usize,
        x: Complex64,
        slope_x: Complex64,
        y: Complex64,
        slope_y: Complex64,
    ) -> Self;
}

/// Node results from the complex-form solution `q` (`(Z, Psi)` a node) of pure forward
/// synchronous whirl `z = Z exp(i omega t)`: `X = Z`, `Y = -i Z` (likewise for the slopes).
#[inline]
pub(crate) fn complex_nodes<T: PlaneAmplitudes>(q: &[Complex64], nodes: &mut [T]) {
    let mi = -Complex64::i();
    for (n, out) in nodes.iter_mut().enumerate() {
        let (z, psi) = (q[2 * n], q[2 * n + 1]);
        *out = T::from_plane(n, z, psi, mi * z, mi * psi);
    }
}

/// Node results from the plane-form solution `q` (`(X, a, Y, b)` a node).
#[inline]
pub(crate) fn plane_nodes<T: PlaneAmplitudes>(q: &[Complex64], nodes: &mut [T]) {
    for (n, (out, q)) in nodes.iter_mut().zip(q.chunks_exact(4)).enumerate() {
        *out = T::from_plane(n, q[0], q[1], q[2], q[3]);
    }
}
