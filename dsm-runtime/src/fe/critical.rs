//! Undamped synchronous critical speeds: `K v = w^2 M_eff v`.

use super::assembly::FeModel;
use super::pencil::{hermitian_pencil, noise_floor};
use super::FeError;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// Forward (`lambda = omega`) or backward (`lambda = -omega`) synchronous whirl.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Whirl {
    /// The shaft whirls with its spin.
    Forward,
    /// The shaft whirls against its spin.
    Backward,
}

/// A critical speed of the real-plane model with the share of forward whirl in its mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClassifiedCriticalSpeed {
    /// The critical speed [rad/s].
    pub speed: f64,
    /// `sum |Zf|^2 / sum (|Zf|^2 + |Zb|^2)` over the displacements of the mode at the rotor
    /// nodes (docs/theory.md section 6), so that it does not depend on the mesh: above 1/2 the mode
    /// whirls mostly forward.
    pub forward_fraction: f64,
}

/// Bearings must be constant (critical speeds of speed-dependent bearings are a nonlinear
/// problem) and, for a conservative symmetric problem, have `kxy = kyx`.
pub(crate) fn check_conservative(model: &FeModel, need_constant: bool) -> Result<(), FeError> {
    for (node, b) in model.bearings() {
        let node = model
            .rotor_nodes
            .iter()
            .position(|n| n == node)
            .unwrap_or(*node);
        if need_constant && b.is_speed_dependent() {
            return Err(FeError::SpeedDependentBearing { node });
        }
        if !b.has_symmetric_stiffness() {
            return Err(FeError::NonSymmetricBearing { node });
        }
    }
    Ok(())
}

/// The forward or backward critical speeds [rad/s], ascending, of a rotor with isotropic,
/// constant, non-cross-coupled bearings (complex form; bearing damping is ignored).
/// `M_eff = M - G` (forward) or `M + G` (backward) may be indefinite: directions where it is
/// not positive have no critical speed.
pub fn critical_speeds(model: &FeModel, whirl: Whirl) -> Result<Vec<f64>, FeError> {
    check_conservative(model, true)?;
    let form = model.complex_form(0.0)?;
    let k = &form.stiffness + form.bearing_stiffness.map(|c| c.re);
    let sign = match whirl {
        Whirl::Forward => -1.0,
        Whirl::Backward => 1.0,
    };
    let m_eff = &form.mass + &form.gyroscopic * sign;
    let eig = hermitian_pencil(&k, &m_eff)?;
    let floor = noise_floor(&eig.values);
    let kb = form.bearing_stiffness.map(|c| Complex64::new(c.re, 0.0));
    let m_eff = m_eff.map(Complex64::from);
    let mut w = Vec::new();
    for (col, &beta) in eig.values.iter().enumerate() {
        if beta > floor {
            let z = eig.vectors.column(col).map(Complex64::from);
            let kz = &kb * &z + model.shaft_forces(&form.dofs, 2, &[0], &z);
            w.push(1.0 / refined(beta, &z, &kz, &m_eff).sqrt());
        }
    }
    w.sort_by(f64::total_cmp);
    Ok(w)
}

/// All critical speeds [rad/s], ascending, of a rotor with constant bearings of symmetric
/// stiffness (`kxy = kyx`, anisotropy allowed), from the Hermitian real-plane problem
/// `K v = w^2 (M - i G) v`; forward and backward whirl come out together, classified by
/// [`ClassifiedCriticalSpeed::forward_fraction`].
pub fn critical_speeds_real_plane(
    model: &FeModel,
) -> Result<Vec<ClassifiedCriticalSpeed>, FeError> {
    check_conservative(model, true)?;
    let form = model.real_plane_form(0.0);
    let n = form.dofs.len();
    let k = form.stiffness.map(Complex64::from);
    let m_eff = DMatrix::from_fn(n, n, |i, j| {
        Complex64::new(form.mass[(i, j)], -form.gyroscopic[(i, j)])
    });
    let eig = hermitian_pencil(&k, &m_eff)?;
    let floor = noise_floor(&eig.values);
    let mut out = Vec::new();
    let kb = form.bearing_stiffness.map(Complex64::from);
    for (col, &beta) in eig.values.iter().enumerate() {
        if beta > floor {
            let v = eig.vectors.column(col);
            let z = v.into_owned();
            let kz = &kb * &z + model.shaft_forces(&form.dofs, 4, &[0, 2], &z);
            out.push(ClassifiedCriticalSpeed {
                speed: 1.0 / refined(beta, &z, &kz, &m_eff).sqrt(),
                forward_fraction: forward_fraction(model, &form.dofs, v.iter().copied()),
            });
        }
    }
    out.sort_by(|a, b| a.speed.total_cmp(&b.speed));
    Ok(out)
}

/// The Rayleigh quotient `z* M_eff z / z* K z` with `K z` from the element deformations (see
/// `FeModel::shaft_forces`): the assembled stiffness of very short, thick elements carries
/// rounding far above the rotor's own stiffness, and the quotient, second order in the error
/// of `z`, removes it. Falls back to the pencil's `beta` if the quotient is not usable.
fn refined(
    beta: f64,
    z: &DVector<Complex64>,
    kz: &DVector<Complex64>,
    m_eff: &DMatrix<Complex64>,
) -> f64 {
    let num = z.dotc(&(m_eff * z)).re;
    let den = z.dotc(kz).re;
    let q = num / den;
    if q.is_finite() && q > 0.0 {
        q
    } else {
        beta
    }
}

/// The forward share of a real-plane mode (DOFs `4 node + {X, a, Y, b}`), over the
/// displacements at the rotor nodes.
pub(crate) fn forward_fraction(
    model: &FeModel,
    dofs: &[usize],
    v: impl Iterator<Item = Complex64>,
) -> f64 {
    // Clamped nodes have no DOFs left, so size by the rotor's nodes too (their motion is zero).
    let nodes = dofs
        .iter()
        .map(|d| d / 4 + 1)
        .chain(model.rotor_nodes.iter().map(|n| n + 1))
        .max()
        .unwrap_or(0);
    let mut x = vec![Complex64::new(0.0, 0.0); nodes];
    let mut y = x.clone();
    for (&d, c) in dofs.iter().zip(v) {
        match d % 4 {
            0 => x[d / 4] = c,
            2 => y[d / 4] = c,
            _ => {}
        }
    }
    let i = Complex64::i();
    let (mut f, mut b) = (0.0, 0.0);
    for &node in &model.rotor_nodes {
        let (x, y) = (x[node], y[node]);
        f += ((x + i * y) / 2.0).norm_sqr();
        b += ((x - i * y) / 2.0).norm_sqr();
    }
    if f + b > 0.0 {
        f / (f + b)
    } else {
        0.5
    }
}
