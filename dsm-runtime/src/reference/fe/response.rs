//! Steady unbalance response at one spin speed (THEORY.md sections 5 and 6).

use super::assembly::FeModel;
use super::FeError;
use nalgebra::DVector;
use num_complex::Complex64;

/// The steady harmonic motion of one node: `x = Re[X e^{i omega t}]`, `y = Re[Y e^{i omega t}]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeResponse {
    /// `X` [m].
    pub x: Complex64,
    /// `Y` [m].
    pub y: Complex64,
}

impl NodeResponse {
    /// Forward component `Zf = (X + i Y)/2` [m].
    pub fn forward(&self) -> Complex64 {
        (self.x + Complex64::i() * self.y) / 2.0
    }

    /// Backward component `Zb = conj(X - i Y)/2` [m].
    pub fn backward(&self) -> Complex64 {
        ((self.x - Complex64::i() * self.y) / 2.0).conj()
    }

    /// Major semi-axis of the orbit `|Zf| + |Zb|` [m].
    pub fn semi_major(&self) -> f64 {
        self.forward().norm() + self.backward().norm()
    }

    /// Minor semi-axis of the orbit `| |Zf| - |Zb| |` [m].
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

/// Solves the dense complex system; a singular or non-finite solution is a resonance.
fn solve(k: nalgebra::DMatrix<Complex64>, f: DVector<Complex64>, spin: f64) -> Result<DVector<Complex64>, FeError> {
    let q = k.lu().solve(&f).ok_or(FeError::Singular { speed: spin })?;
    if q.iter().all(|c| c.re.is_finite() && c.im.is_finite()) {
        Ok(q)
    } else {
        Err(FeError::Singular { speed: spin })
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
    let q = solve(form.dynamic_stiffness(spin, spin), f, spin)?;
    let at = |full: usize| pos(full).map_or(Complex64::new(0.0, 0.0), |p| q[p]);
    Ok(model.rotor_nodes.iter().map(|&n| NodeResponse { x: at(4 * n), y: at(4 * n + 2) }).collect())
}

/// The unbalance response at spin `spin` [rad/s] of every rotor node, from the complex form
/// (isotropic bearings only): `Kf(omega, omega) Zf = me omega^2 e^{i phi}`, `Zb = 0`, so
/// `X = Zf`, `Y = -i Zf`.
pub fn unbalance_response_complex(model: &FeModel, spin: f64) -> Result<Vec<NodeResponse>, FeError> {
    check_speed(spin)?;
    let form = model.complex_form(spin)?;
    let pos = |full: usize| form.dofs.iter().position(|&d| d == full);
    let mut f = DVector::zeros(form.dofs.len());
    for (node, u) in model.unbalances() {
        if let Some(p) = pos(2 * node) {
            f[p] += Complex64::from_polar(u.me * spin * spin, u.phase);
        }
    }
    let q = solve(form.dynamic_stiffness(spin, spin), f, spin)?;
    Ok(model
        .rotor_nodes
        .iter()
        .map(|&n| {
            let zf = pos(2 * n).map_or(Complex64::new(0.0, 0.0), |p| q[p]);
            NodeResponse { x: zf, y: -Complex64::i() * zf }
        })
        .collect())
}
