//! Steady unbalance response at one spin speed (docs/theory.md sections 5 and 6).

use super::assembly::FeModel;
use super::FeError;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// The steady harmonic motion of one node: `x = Re[X e^{i omega t}]`, `y = Re[Y e^{i omega t}]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeResponse {
    /// `X` \[m\].
    pub x: Complex64,
    /// `Y` \[m\].
    pub y: Complex64,
}

impl NodeResponse {
    /// Forward component `Zf = (X + i Y)/2` \[m\].
    pub fn forward(&self) -> Complex64 {
        (self.x + Complex64::i() * self.y) / 2.0
    }

    /// Backward component `Zb = conj(X - i Y)/2` \[m\].
    pub fn backward(&self) -> Complex64 {
        ((self.x - Complex64::i() * self.y) / 2.0).conj()
    }

    /// Major semi-axis of the orbit `|Zf| + |Zb|` \[m\].
    pub fn semi_major(&self) -> f64 {
        self.forward().norm() + self.backward().norm()
    }

    /// Minor semi-axis of the orbit `| |Zf| - |Zb| |` \[m\].
    pub fn semi_minor(&self) -> f64 {
        (self.forward().norm() - self.backward().norm()).abs()
    }

    /// Whether the orbit is travelled against the spin (`|Zf| < |Zb|`).
    pub fn is_backward(&self) -> bool {
        self.forward().norm() < self.backward().norm()
    }
}

fn check_speed(spin: f64) -> Result<(), FeError> {
    if spin.is_finite() {
        Ok(())
    } else {
        Err(FeError::NonFiniteSpeed(spin))
    }
}

/// Solves `K q = f` by LU with iterative refinement, `rest_times(q) + shaft(q)` being an
/// accurate evaluation of `K q` (see `FeModel::shaft_forces`); a singular or non-finite
/// solution is a resonance.
fn solve(
    k: DMatrix<Complex64>,
    f: DVector<Complex64>,
    spin: f64,
    residual: impl Fn(&DVector<Complex64>) -> DVector<Complex64>,
) -> Result<DVector<Complex64>, FeError> {
    let singular = FeError::Singular { speed: spin };
    let n = k.nrows();
    // Jacobi scaling before pivoting: translations and slopes differ in stiffness by l^2.
    let d: Vec<f64> = (0..n)
        .map(|i| 1.0 / k[(i, i)].norm().max(f64::MIN_POSITIVE).sqrt())
        .collect();
    let ks = DMatrix::from_fn(n, n, |i, j| k[(i, j)] * (d[i] * d[j]));
    let lu = ks.lu();
    let step = |r: &DVector<Complex64>| -> Option<DVector<Complex64>> {
        let rs = DVector::from_fn(n, |i, _| r[i] * d[i]);
        lu.solve(&rs)
            .map(|y| DVector::from_fn(n, |i, _| y[i] * d[i]))
    };
    let mut q = step(&f).ok_or(singular.clone())?;
    for _ in 0..8 {
        let r = &f - residual(&q);
        let dq = step(&r).ok_or(singular.clone())?;
        q += &dq;
        if dq.norm() <= 1e-15 * q.norm() {
            break;
        }
    }
    if q.iter().all(|c| c.re.is_finite() && c.im.is_finite()) {
        Ok(q)
    } else {
        Err(singular)
    }
}

/// The unbalance response at spin `spin` [rad/s] of every rotor node, from the real-plane form
/// (any bearings): `F_X = me omega^2 e^{i phi}`, `F_Y = -i me omega^2 e^{i phi}`.
pub fn unbalance_response(model: &FeModel, spin: f64) -> Result<Vec<NodeResponse>, FeError> {
    check_speed(spin)?;
    let form = model.real_plane_form(spin);
    let pos = |full: usize| form.dofs.iter().position(|&d| d == full);
    let mut f = DVector::zeros(form.dofs.len());
    for (node, u) in model.unbalances() {
        let fx = Complex64::from_polar(u.me * spin * spin, u.phase);
        if let Some(p) = pos(4 * node) {
            f[p] += fx;
        }
        if let Some(p) = pos(4 * node + 2) {
            f[p] += -Complex64::i() * fx;
        }
    }
    let rest = {
        let n = form.dofs.len();
        DMatrix::from_fn(n, n, |i, j| {
            Complex64::new(
                form.bearing_stiffness[(i, j)] - spin * spin * form.mass[(i, j)],
                spin * (form.damping[(i, j)] + spin * form.gyroscopic[(i, j)]),
            )
        })
    };
    let residual =
        |q: &DVector<Complex64>| &rest * q + model.shaft_forces(&form.dofs, 4, &[0, 2], q);
    let q = solve(form.dynamic_stiffness(spin, spin), f, spin, residual)?;
    let at = |full: usize| pos(full).map_or(Complex64::new(0.0, 0.0), |p| q[p]);
    Ok(model
        .rotor_nodes
        .iter()
        .map(|&n| NodeResponse {
            x: at(4 * n),
            y: at(4 * n + 2),
        })
        .collect())
}

/// The unbalance response at spin `spin` [rad/s] of every rotor node, from the complex form
/// (isotropic bearings only): `Kf(omega, omega) Zf = me omega^2 e^{i phi}`, `Zb = 0`, so
/// `X = Zf`, `Y = -i Zf`.
pub fn unbalance_response_complex(
    model: &FeModel,
    spin: f64,
) -> Result<Vec<NodeResponse>, FeError> {
    check_speed(spin)?;
    let form = model.complex_form(spin)?;
    let pos = |full: usize| form.dofs.iter().position(|&d| d == full);
    let mut f = DVector::zeros(form.dofs.len());
    for (node, u) in model.unbalances() {
        if let Some(p) = pos(2 * node) {
            f[p] += Complex64::from_polar(u.me * spin * spin, u.phase);
        }
    }
    let rest = {
        let mut k = form.dynamic_stiffness(spin, spin);
        k -= form.stiffness.map(Complex64::from);
        k
    };
    let residual = |q: &DVector<Complex64>| &rest * q + model.shaft_forces(&form.dofs, 2, &[0], q);
    let q = solve(form.dynamic_stiffness(spin, spin), f, spin, residual)?;
    Ok(model
        .rotor_nodes
        .iter()
        .map(|&n| {
            let zf = pos(2 * n).map_or(Complex64::new(0.0, 0.0), |p| q[p]);
            NodeResponse {
                x: zf,
                y: -Complex64::i() * zf,
            }
        })
        .collect())
}
