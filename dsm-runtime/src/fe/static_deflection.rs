//! Static deflection under gravity of the finite-element model: `K q = F` with the consistent
//! load vector `F = M r`, `r` the rigid translation of every node by the gravity vector (the
//! work-equivalent loads of the distributed weight and the disks' weights: the displacement
//! shape functions of a rigid translation sum to 1 and the rotation ones to 0, so `M r` is
//! `integral rho A g N ds` plus `m g` at the disks).

use super::assembly::FeModel;
use super::FeError;
use nalgebra::{DMatrix, DVector};

/// The static displacements `(X, a, Y, b)` [m, rad] of every FE node under gravity
/// `g = (gx, gy)` [m/s^2], the bearings' stiffness taken at spin `speed` [rad/s].
pub fn static_deflection(
    model: &FeModel,
    g: [f64; 2],
    speed: f64,
) -> Result<Vec<[f64; 4]>, FeError> {
    if !speed.is_finite() {
        return Err(FeError::NonFiniteSpeed(speed));
    }
    let form = model.real_plane_form(speed);
    let nodes = model.node_count();
    // The full (unreduced) load: supported DOFs take their share of M r too, then drop out.
    let mut full = vec![0.0; 4 * nodes];
    for (e, el) in model.elements.iter().enumerate() {
        let m = el.translational_mass;
        for (plane, gp) in [(0usize, g[0]), (2, g[1])] {
            let idx = [
                4 * e + plane,
                4 * e + plane + 1,
                4 * e + 4 + plane,
                4 * e + 5 + plane,
            ];
            for i in 0..4 {
                full[idx[i]] += gp * (m[i][0] + m[i][2]);
            }
        }
    }
    for (node, mass) in model.disk_masses() {
        full[4 * node] += mass * g[0];
        full[4 * node + 2] += mass * g[1];
    }
    let n = form.dofs.len();
    let f = DVector::from_iterator(n, form.dofs.iter().map(|&d| full[d]));
    // Jacobi scaling before pivoting, as the response solve does.
    let s: Vec<f64> = (0..n)
        .map(|i| 1.0 / form.stiffness[(i, i)].abs().max(f64::MIN_POSITIVE).sqrt())
        .collect();
    let ks = DMatrix::from_fn(n, n, |i, j| form.stiffness[(i, j)] * s[i] * s[j]);
    let fs = DVector::from_fn(n, |i, _| f[i] * s[i]);
    let y = ks.lu().solve(&fs).ok_or(FeError::Singular { speed })?;
    let mut q = vec![[0.0; 4]; nodes];
    for (k, &d) in form.dofs.iter().enumerate() {
        q[d / 4][d % 4] = y[k] * s[k];
    }
    if q.iter().flatten().any(|v| !v.is_finite()) {
        return Err(FeError::Singular { speed });
    }
    Ok(q)
}
