//! Test reference of the forward/backward solvers (`spiked_lu`, `segment_lu`): the real-plane
//! matrix, assembled independently (`assemble_plane`), densely factored by nalgebra.

use super::spiked_lu::{CircularRhs, CircularSolution};
use crate::assembly::BlockTridiagonal;
use nalgebra::{linalg::LU, DMatrix, DVector, Dyn};
use num_complex::Complex64;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// A load and a probe of unit-modulus entries for `n` nodes, with no repeating pattern.
pub(crate) fn test_rhs(n: usize) -> CircularRhs {
    let load = (0..2 * n)
        .map(|j| Complex64::new((j as f64 * 0.7).sin(), (j as f64 * 1.3).cos()))
        .collect();
    let pf = (0..2 * n)
        .map(|j| Complex64::from_polar(1.0, j as f64 * 2.1))
        .collect();
    let pb = (0..2 * n)
        .map(|j| Complex64::from_polar(1.0, 0.4 - j as f64 * 0.9))
        .collect();
    CircularRhs { load, pf, pb }
}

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

    /// [`Self::error`] of both solutions in `out`: the load's (its backward part zero) and
    /// the probe's.
    pub(crate) fn errors(&self, rhs: &CircularRhs, out: &CircularSolution) -> [(f64, f64); 2] {
        let zero = vec![ZERO; rhs.load.len()];
        [
            self.error((&rhs.load, &zero), (&out.qf, &out.qb)),
            self.error((&rhs.pf, &rhs.pb), (&out.zf, &out.zb)),
        ]
    }
}
