//! Undamped whirl speeds at a fixed spin: `(K - l^2 M + l Omega G) v = 0`.

use super::assembly::FeModel;
use super::critical::{check_conservative, forward_fraction};
use super::pencil::{hermitian_pencil, noise_floor};
use super::FeError;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// The whirl speeds of an isotropic rotor at one spin.
#[derive(Debug, Clone, PartialEq)]
pub struct WhirlSpeeds {
    /// The spin `Omega` [rad/s].
    pub spin: f64,
    /// Forward whirl speeds `l > 0` [rad/s], ascending.
    pub forward: Vec<f64>,
    /// Backward whirl speeds `l < 0` [rad/s], by increasing `|l|` (so descending).
    pub backward: Vec<f64>,
}

/// A whirl speed of the real-plane model with the share of forward whirl in its mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClassifiedWhirlSpeed {
    /// Whirl speed `|l|` [rad/s].
    pub speed: f64,
    /// Share of forward whirl of the displacements, as in critical speeds.
    pub forward_fraction: f64,
}

/// The linearization `diag(K, M) z = l [[-Omega G', M], [M, 0]] z`, `z = (v, l v)`, solved as
/// a definite pencil for `mu = 1/l`, each root then re-evaluated as a Rayleigh quotient with
/// `K v = k_times(v)` from the element deformations (see `critical::refined`).
fn quadratic_roots(
    k: &DMatrix<Complex64>,
    m: &DMatrix<Complex64>,
    g_omega: &DMatrix<Complex64>,
    k_times: impl Fn(&DVector<Complex64>) -> DVector<Complex64>,
) -> Result<(Vec<f64>, DMatrix<Complex64>), FeError> {
    let n = k.nrows();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    let mut b = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, 0), (n, n)).copy_from(k);
    a.view_mut((n, n), (n, n)).copy_from(m);
    b.view_mut((0, 0), (n, n)).copy_from(&(-g_omega));
    b.view_mut((0, n), (n, n)).copy_from(m);
    b.view_mut((n, 0), (n, n)).copy_from(m);
    let eig = hermitian_pencil(&a, &b)?;
    let floor = noise_floor(&eig.values);
    let mut roots = Vec::new();
    let mut cols = Vec::new();
    for (c, &mu) in eig.values.iter().enumerate() {
        if mu.abs() > floor {
            let z = eig.vectors.column(c).into_owned();
            let (v, u) = (z.rows(0, n).into_owned(), z.rows(n, n).into_owned());
            let az = v.dotc(&k_times(&v)).re + u.dotc(&(m * &u)).re;
            let bz = z.dotc(&(&b * &z)).re;
            let refined = bz / az;
            // Keep the pencil's value if the quotient is unusable or changes the sign.
            let mu = if refined.is_finite() && refined * mu > 0.0 {
                refined
            } else {
                mu
            };
            roots.push(1.0 / mu);
            cols.push(c);
        }
    }
    let vectors = eig.vectors.select_columns(&cols).rows(0, n).into_owned();
    Ok((roots, vectors))
}

/// Forward and backward undamped whirl speeds at spin `spin` [rad/s] of a rotor with
/// isotropic bearings without cross-coupling (complex form; bearing damping is ignored).
pub fn whirl_speeds(model: &FeModel, spin: f64) -> Result<WhirlSpeeds, FeError> {
    if !spin.is_finite() {
        return Err(FeError::NonFiniteSpeed(spin));
    }
    check_conservative(model, false)?;
    let form = model.complex_form(spin)?;
    let kb = form.bearing_stiffness.map(|c| Complex64::new(c.re, 0.0));
    let k = form.stiffness.map(Complex64::from) + &kb;
    let k_times = |v: &DVector<Complex64>| &kb * v + model.shaft_forces(&form.dofs, 2, &[0], v);
    let g = form.gyroscopic.map(|g| Complex64::from(g * spin));
    let (roots, _) = quadratic_roots(&k, &form.mass.map(Complex64::from), &g, k_times)?;
    let mut forward: Vec<f64> = roots.iter().copied().filter(|&l| l > 0.0).collect();
    let mut backward: Vec<f64> = roots.iter().copied().filter(|&l| l < 0.0).collect();
    forward.sort_by(f64::total_cmp);
    backward.sort_by(|a, b| b.total_cmp(a));
    Ok(WhirlSpeeds {
        spin,
        forward,
        backward,
    })
}

/// Undamped whirl speeds at spin `spin` [rad/s] of a rotor with bearings of symmetric
/// stiffness (anisotropy allowed), from the real-plane form; every root appears once (the
/// real-plane roots come in pairs `+-l`), ascending, with its forward share.
pub fn whirl_speeds_real_plane(
    model: &FeModel,
    spin: f64,
) -> Result<Vec<ClassifiedWhirlSpeed>, FeError> {
    if !spin.is_finite() {
        return Err(FeError::NonFiniteSpeed(spin));
    }
    check_conservative(model, false)?;
    let form = model.real_plane_form(spin);
    let k = form.stiffness.map(Complex64::from);
    let m = form.mass.map(Complex64::from);
    let g = form.gyroscopic.map(|g| Complex64::new(0.0, g * spin));
    let kb = form.bearing_stiffness.map(Complex64::from);
    let k_times = |v: &DVector<Complex64>| &kb * v + model.shaft_forces(&form.dofs, 4, &[0, 2], v);
    let (roots, vectors) = quadratic_roots(&k, &m, &g, k_times)?;
    let mut out: Vec<ClassifiedWhirlSpeed> = roots
        .iter()
        .enumerate()
        .filter(|(_, &l)| l > 0.0)
        .map(|(c, &l)| ClassifiedWhirlSpeed {
            speed: l,
            forward_fraction: forward_fraction(
                model,
                &form.dofs,
                vectors.column(c).iter().copied(),
            ),
        })
        .collect();
    out.sort_by(|a, b| a.speed.total_cmp(&b.speed));
    Ok(out)
}
