//! Damped whirl eigenvalues from the real-plane state space.

use super::assembly::FeModel;
use super::FeError;
use nalgebra::DMatrix;
use num_complex::Complex64;

/// The damped whirl eigenvalues `lambda` [rad/s] at spin `spin` [rad/s] (any bearings): the
/// roots of `det K(lambda, spin) = 0` with motion `e^{i lambda t}`, so `Re lambda` is the
/// damped whirl frequency and `Im lambda > 0` the decay rate. Roots come in pairs
/// `(lambda, -conj lambda)`; those with `Re lambda >= 0` are returned, by ascending `Re lambda`.
///
/// The state matrix is inverted (`[[-K^-1 D, -K^-1 M], [I, 0]]`, eigenvalues `1/(i lambda)`)
/// so that the low modes are the large, accurately computed eigenvalues.
pub fn damped_eigenvalues(model: &FeModel, spin: f64) -> Result<Vec<Complex64>, FeError> {
    if !spin.is_finite() {
        return Err(FeError::NonFiniteSpeed(spin));
    }
    let form = model.real_plane_form(spin);
    let n = form.dofs.len();
    let d = &form.damping + &form.gyroscopic * spin;
    let lu = form.stiffness.clone().lu();
    let kd = lu.solve(&d).ok_or(FeError::Unsupported)?;
    let km = lu.solve(&form.mass).ok_or(FeError::Unsupported)?;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, 0), (n, n)).copy_from(&(-kd));
    a.view_mut((0, n), (n, n)).copy_from(&(-km));
    a.view_mut((n, 0), (n, n)).fill_with_identity();
    if a.iter().any(|v| !v.is_finite()) {
        return Err(FeError::Unsupported);
    }
    // Bounded iterations: nalgebra's `complex_eigenvalues` has none and can hang.
    let nu = nalgebra::Schur::try_new(a, f64::EPSILON, 100 * 2 * n)
        .ok_or(FeError::NoConvergence)?
        .complex_eigenvalues();
    let max = nu.iter().fold(0.0_f64, |m, v| m.max(v.norm()));
    let floor = 64.0 * f64::EPSILON * (2 * n) as f64 * max;
    let mut out: Vec<Complex64> = nu
        .iter()
        .filter(|v| v.norm() > floor)
        .map(|v| -Complex64::i() / v)
        .filter(|l| l.re >= 0.0)
        .collect();
    out.sort_by(|a, b| a.re.total_cmp(&b.re));
    Ok(out)
}
