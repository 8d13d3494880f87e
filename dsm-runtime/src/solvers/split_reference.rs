//! Test reference of the forward/backward solvers (`split_lu`, `segment_lu`): the real-plane
//! matrix, assembled independently (`assemble_plane`), densely factored by nalgebra.

use crate::assembly::BlockTridiagonal;
use nalgebra::{linalg::LU, DMatrix, DVector, Dyn};
use num_complex::Complex64;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// Dense LU of the plane matrix `K` of `n` nodes (4 DOFs a node).
pub(crate) struct DensePlane {
    lu: LU<Complex64, Dyn, Dyn>,
    n: usize,
}

impl DensePlane {
    pub(crate) fn new(plane: &BlockTridiagonal<4>, n: usize) -> Self {
        let dim = 4 * n;
        let mut dense = DMatrix::<Complex64>::zeros(dim, dim);
        let (mut e, mut col) = (vec![ZERO; dim], vec![ZERO; dim]);
        for c in 0..dim {
            e.fill(ZERO);
            e[c] = Complex64::new(1.0, 0.0);
            plane.mul_vec(&e, &mut col);
            for (row, v) in col.iter().enumerate() {
                dense[(row, c)] = *v;
            }
        }
        DensePlane { lu: dense.lu(), n }
    }

    /// The plane vector `T x'` of circular parts `(f, g)`: `X = f + g`, `Y = i (g - f)`.
    fn to_plane(&self, f: &[Complex64], g: &[Complex64]) -> DVector<Complex64> {
        let i = Complex64::i();
        let mut v = DVector::<Complex64>::zeros(4 * self.n);
        for node in 0..self.n {
            for d in 0..2 {
                let (a, b) = (f[2 * node + d], g[2 * node + d]);
                v[4 * node + d] = a + b;
                v[4 * node + d + 2] = -i * a + i * b;
            }
        }
        v
    }

    /// `(max |x - x_ref|, max |x_ref|)` in the plane for the solution `(xf, xb)` of the
    /// right-hand side `(rf, rb)`: `K T x' = T r'` is `K' x' = r'`.
    pub(crate) fn error(
        &self,
        (rf, rb): (&[Complex64], &[Complex64]),
        (xf, xb): (&[Complex64], &[Complex64]),
    ) -> (f64, f64) {
        let want = self
            .lu
            .solve(&self.to_plane(rf, rb))
            .expect("reference plane matrix is regular");
        let got = self.to_plane(xf, xb);
        let scale = want.iter().fold(0.0f64, |m, v| m.max(v.norm()));
        let err = (&got - &want).iter().fold(0.0f64, |m, v| m.max(v.norm()));
        (err, scale)
    }
}
