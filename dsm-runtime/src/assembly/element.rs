//! A shaft element as the kernels see it: its section constants and its exact element
//! matrices (docs/theory.md section 4).

use crate::kernels::{self, ElementMatrix4, ElementMatrix8, SectionConstants};
use crate::model::ShaftElement;

impl ShaftElement {
    /// The constants the kernels read: `EJ` [N m^2], `rho A` [kg/m], `rho J` [kg m],
    /// `1/(kappa G A)` [1/N] and `l` \[m\].
    pub fn section_constants(&self) -> SectionConstants {
        let a = self.area();
        let j = self.second_moment();
        SectionConstants {
            l: self.length,
            ej: self.material.e * j,
            rho_a: self.material.rho * a,
            rho_j: self.material.rho * j,
            shear_c: 1.0 / (self.kappa * self.material.g * a),
        }
    }

    /// The 4x4 forward dynamic stiffness `Kf(lambda, omega)` [N/m, N, N m] of the element for
    /// whirl frequency `lambda` [rad/s] and spin `omega` [rad/s], DOFs `(Z0, Psi0, Z1, Psi1)`,
    /// under its axial force (the plain kernel, bit for bit, without one).
    pub fn forward(&self, lambda: f64, omega: f64) -> ElementMatrix4 {
        kernels::k4_axial(
            self.theory,
            &self.section_constants(),
            lambda,
            omega,
            self.axial_force,
        )
    }

    /// The 4x4 backward dynamic stiffness `Kb(lambda, omega) = Kf(-lambda, omega)`.
    pub fn backward(&self, lambda: f64, omega: f64) -> ElementMatrix4 {
        kernels::k4_axial(
            self.theory,
            &self.section_constants(),
            -lambda,
            omega,
            self.axial_force,
        )
    }

    /// The 8x8 real-plane dynamic stiffness (Eq. 31), DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`.
    pub fn anisotropic(&self, lambda: f64, omega: f64) -> ElementMatrix8 {
        kernels::k8_axial(
            self.theory,
            &self.section_constants(),
            lambda,
            omega,
            self.axial_force,
        )
    }
}
