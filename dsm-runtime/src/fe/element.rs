//! The Nelson (1980) finite rotor element: Timoshenko beam with interdependent (shear-dependent)
//! cubic interpolation, in docs/theory.md's complex notation.
//!
//! DOFs `(Z0, Psi0, Z1, Psi1)`, the same order and sign convention as the dynamic stiffness
//! kernels, so the element's whirl matrix is `K - lambda^2 M + lambda omega G`.

use crate::kernels::SectionConstants;
use crate::model::BeamTheory;

/// A 4x4 real element matrix on `(Z0, Psi0, Z1, Psi1)`.
pub type Matrix4 = [[f64; 4]; 4];

/// The matrices of one finite element, all symmetric.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NelsonElement {
    /// Length `l` \[m\].
    pub length: f64,
    /// Shear parameter `Phi = 12 E J / (kappa G A l^2)` [-] (0 without shear deformation).
    pub phi: f64,
    /// Static stiffness [N/m, N, N m].
    pub stiffness: Matrix4,
    /// Consistent translational mass from `rho A` [kg, kg m, kg m^2].
    pub translational_mass: Matrix4,
    /// Consistent diametral rotary inertia from `rho J` [kg, kg m, kg m^2] (zero in theories
    /// without rotary inertia).
    pub rotary_inertia: Matrix4,
    /// Gyroscopic matrix from the polar inertia `2 rho J` per unit length (zero in theories
    /// without rotary inertia); it enters the whirl matrix as `+lambda omega G`.
    pub gyroscopic: Matrix4,
    /// The axial force's share of `stiffness` [N/m, N, N m]: `P` times
    /// [`geometric_stiffness`] (zero without a force). Unlike the elastic part it does not
    /// annihilate a rigid rotation.
    pub geometric: Matrix4,
}

impl NelsonElement {
    /// The element of the uniform section `s` (its length `s.l` \[m\]) in beam theory `theory`.
    pub fn new(theory: BeamTheory, s: &SectionConstants) -> Self {
        let l = s.l;
        let phi = if theory.has_shear() {
            12.0 * s.ej * s.shear_c / (l * l)
        } else {
            0.0
        };
        let stiffness = static_stiffness(s.ej, l, phi);
        let translational_mass = translational_mass(s.rho_a, l, phi);
        let (rotary_inertia, gyroscopic) = if theory.has_rotary_inertia() {
            let r = rotary_inertia(s.rho_j, l, phi);
            (r, scaled(&r, 2.0))
        } else {
            ([[0.0; 4]; 4], [[0.0; 4]; 4])
        };
        NelsonElement {
            length: l,
            phi,
            stiffness,
            translational_mass,
            rotary_inertia,
            gyroscopic,
            geometric: [[0.0; 4]; 4],
        }
    }

    /// This element under the constant axial force `axial` \[N\] (tension positive): its
    /// stiffness plus the consistent geometric stiffness `axial` [`geometric_stiffness`]
    /// (docs/theory.md section 12: the force acts on the slope `z'`).
    pub fn with_axial_force(mut self, axial: f64) -> Self {
        if axial != 0.0 {
            let g = scaled(&geometric_stiffness(self.length, self.phi), axial);
            for ((row, r), out) in self.stiffness.iter_mut().zip(&g).zip(&mut self.geometric) {
                for ((x, y), o) in row.iter_mut().zip(r).zip(out.iter_mut()) {
                    *x += y;
                    *o += y;
                }
            }
        }
        self
    }

    /// The whole mass matrix, translational plus rotary [kg, kg m, kg m^2].
    pub fn mass(&self) -> Matrix4 {
        let mut m = self.translational_mass;
        for (row, r) in m.iter_mut().zip(&self.rotary_inertia) {
            for (x, y) in row.iter_mut().zip(r) {
                *x += y;
            }
        }
        m
    }
}

fn scaled(a: &Matrix4, f: f64) -> Matrix4 {
    let mut out = *a;
    for row in &mut out {
        for x in row {
            *x *= f;
        }
    }
    out
}

/// Fills the lower triangle from the upper one.
#[allow(clippy::needless_range_loop)] // (i, j) and (j, i) at once: indices read best
fn symmetric(mut a: Matrix4) -> Matrix4 {
    for i in 0..4 {
        for j in 0..i {
            a[i][j] = a[j][i];
        }
    }
    a
}

/// docs/theory.md section 7.1: the static Timoshenko stiffness, which the interdependent
/// interpolation reproduces exactly.
fn static_stiffness(ej: f64, l: f64, phi: f64) -> Matrix4 {
    let f = ej / (l * l * l * (1.0 + phi));
    let l2 = l * l;
    symmetric([
        [12.0 * f, 6.0 * l * f, -12.0 * f, 6.0 * l * f],
        [
            0.0,
            (4.0 + phi) * l2 * f,
            -6.0 * l * f,
            (2.0 - phi) * l2 * f,
        ],
        [0.0, 0.0, 12.0 * f, -6.0 * l * f],
        [0.0, 0.0, 0.0, (4.0 + phi) * l2 * f],
    ])
}

/// `rho A` times the integral of the displacement shape functions' products.
fn translational_mass(rho_a: f64, l: f64, phi: f64) -> Matrix4 {
    let p2 = phi * phi;
    let f = rho_a * l / ((1.0 + phi) * (1.0 + phi));
    let m11 = (70.0 * p2 + 147.0 * phi + 78.0) / 210.0;
    let m12 = l * (35.0 * p2 + 77.0 * phi + 44.0) / 840.0;
    let m13 = (35.0 * p2 + 63.0 * phi + 27.0) / 210.0;
    let m14 = -l * (35.0 * p2 + 63.0 * phi + 26.0) / 840.0;
    let m22 = l * l * (7.0 * p2 + 14.0 * phi + 8.0) / 840.0;
    let m24 = -l * l * (7.0 * p2 + 14.0 * phi + 6.0) / 840.0;
    symmetric(scaled(
        &[
            [m11, m12, m13, m14],
            [0.0, m22, -m14, m24],
            [0.0, 0.0, m11, -m12],
            [0.0, 0.0, 0.0, m22],
        ],
        f,
    ))
}

/// `rho J` times the integral of the rotation shape functions' products.
fn rotary_inertia(rho_j: f64, l: f64, phi: f64) -> Matrix4 {
    let f = rho_j / (l * (1.0 + phi) * (1.0 + phi));
    let a = 6.0 / 5.0;
    let b = l * (0.1 - 0.5 * phi);
    let c = l * l * (2.0 / 15.0 + phi / 6.0 + phi * phi / 3.0);
    let d = l * l * (-1.0 / 30.0 - phi / 6.0 + phi * phi / 6.0);
    symmetric(scaled(
        &[
            [a, b, -a, b],
            [0.0, c, -b, d],
            [0.0, 0.0, a, -b],
            [0.0, 0.0, 0.0, c],
        ],
        f,
    ))
}

/// The consistent geometric stiffness of a unit axial force [1/m, -, m]: `int N_i' N_j' ds`
/// over the element, `N` the displacement shape functions of [`shape_functions`] (so the
/// energy `1/2 P int z'^2`). Without shear (`phi = 0`) it is the textbook
/// `1/(30 l) [[36, 3l, -36, 3l], [3l, 4l^2, -3l, -l^2], ...]`; with shear the same integral of
/// the interdependent functions, by three-point Gauss-Legendre quadrature (exact: `N'` is
/// quadratic).
#[allow(clippy::needless_range_loop)] // (i, j) products of one vector: indices read best
pub fn geometric_stiffness(l: f64, phi: f64) -> Matrix4 {
    let d = 1.0 + phi;
    let slope = |x: f64| {
        [
            (-6.0 * x + 6.0 * x * x - phi) / (d * l),
            (1.0 - 4.0 * x + 3.0 * x * x + 0.5 * phi * (1.0 - 2.0 * x)) / d,
            (6.0 * x - 6.0 * x * x + phi) / (d * l),
            (-2.0 * x + 3.0 * x * x + 0.5 * phi * (2.0 * x - 1.0)) / d,
        ]
    };
    let a = 0.5 * (0.6f64).sqrt();
    let mut g = [[0.0; 4]; 4];
    for (x, w) in [
        (0.5 - a, 5.0 / 18.0),
        (0.5, 8.0 / 18.0),
        (0.5 + a, 5.0 / 18.0),
    ] {
        let n = slope(x);
        for i in 0..4 {
            for j in 0..4 {
                g[i][j] += w * l * n[i] * n[j];
            }
        }
    }
    g
}

/// The interdependent shape functions at `xi = s/l` in `[0, 1]`: displacement `N` [m/m, m/rad]
/// and rotation `P` [rad/m, rad/rad], so `Z(s) = N q`, `Psi(s) = P q`. They solve the static
/// Timoshenko equations exactly, which is what makes the stiffness exact.
pub fn shape_functions(l: f64, phi: f64, xi: f64) -> ([f64; 4], [f64; 4]) {
    let (x, x2, x3) = (xi, xi * xi, xi * xi * xi);
    let d = 1.0 + phi;
    let n = [
        (1.0 - 3.0 * x2 + 2.0 * x3 + phi * (1.0 - x)) / d,
        l * (x - 2.0 * x2 + x3 + 0.5 * phi * (x - x2)) / d,
        (3.0 * x2 - 2.0 * x3 + phi * x) / d,
        l * (-x2 + x3 + 0.5 * phi * (x2 - x)) / d,
    ];
    let p = [
        6.0 * (x2 - x) / (d * l),
        (1.0 - 4.0 * x + 3.0 * x2 + phi * (1.0 - x)) / d,
        6.0 * (x - x2) / (d * l),
        (-2.0 * x + 3.0 * x2 + phi * x) / d,
    ];
    (n, p)
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // entry-by-entry matrix comparisons
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Four-point Gauss-Legendre on [0, 1]: exact for the degree-6 products used here.
    fn gauss4() -> [(f64, f64); 4] {
        let a = (3.0 / 7.0 - 2.0 / 7.0 * (6.0_f64 / 5.0).sqrt()).sqrt();
        let b = (3.0 / 7.0 + 2.0 / 7.0 * (6.0_f64 / 5.0).sqrt()).sqrt();
        let wa = (18.0 + 30.0_f64.sqrt()) / 36.0;
        let wb = (18.0 - 30.0_f64.sqrt()) / 36.0;
        [
            (0.5 - a / 2.0, wa / 2.0),
            (0.5 + a / 2.0, wa / 2.0),
            (0.5 - b / 2.0, wb / 2.0),
            (0.5 + b / 2.0, wb / 2.0),
        ]
    }

    fn section() -> SectionConstants {
        // A short, thick steel element, where shear matters (Phi ~ 0.5).
        let (e, rho, nu, d, l) = (2.06e11, 7800.0, 0.3, 0.05, 0.06);
        let a = std::f64::consts::PI * d * d / 4.0;
        let j = std::f64::consts::PI * d.powi(4) / 64.0;
        let g = e / (2.0 * (1.0 + nu));
        let kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
        SectionConstants {
            l,
            ej: e * j,
            rho_a: rho * a,
            rho_j: rho * j,
            shear_c: 1.0 / (kappa * g * a),
        }
    }

    #[test]
    fn matrices_are_the_integrals_of_the_shape_functions() {
        let s = section();
        let el = NelsonElement::new(BeamTheory::Timoshenko, &s);
        assert!(el.phi > 0.3);
        let (l, phi) = (s.l, el.phi);
        let h = 1e-6;
        let (mut k, mut mt, mut mr) = ([[0.0; 4]; 4], [[0.0; 4]; 4], [[0.0; 4]; 4]);
        for (xi, w) in gauss4() {
            let (n, p) = shape_functions(l, phi, xi);
            // Derivatives by central differences of the (polynomial) shape functions: exact
            // up to rounding for quadratics (P'), and N' - P is constant.
            let (np, pp) = shape_functions(l, phi, xi + h);
            let (nm, pm) = shape_functions(l, phi, xi - h);
            for i in 0..4 {
                for j in 0..4 {
                    let dpi = (pp[i] - pm[i]) / (2.0 * h * l);
                    let dpj = (pp[j] - pm[j]) / (2.0 * h * l);
                    let gi = (np[i] - nm[i]) / (2.0 * h * l) - p[i];
                    let gj = (np[j] - nm[j]) / (2.0 * h * l) - p[j];
                    k[i][j] += w * l * (s.ej * dpi * dpj + gi * gj / s.shear_c);
                    mt[i][j] += w * l * s.rho_a * n[i] * n[j];
                    mr[i][j] += w * l * s.rho_j * p[i] * p[j];
                }
            }
        }
        for i in 0..4 {
            for j in 0..4 {
                let scale = el.stiffness[i][i].abs().sqrt() * el.stiffness[j][j].abs().sqrt();
                assert!(
                    (k[i][j] - el.stiffness[i][j]).abs() < 1e-6 * scale,
                    "K[{i}][{j}]"
                );
                let scale = el.translational_mass[i][i].sqrt() * el.translational_mass[j][j].sqrt();
                assert!(
                    (mt[i][j] - el.translational_mass[i][j]).abs() < 1e-13 * scale,
                    "Mt[{i}][{j}]"
                );
                let scale = el.rotary_inertia[i][i].sqrt() * el.rotary_inertia[j][j].sqrt();
                assert!(
                    (mr[i][j] - el.rotary_inertia[i][j]).abs() < 1e-13 * scale,
                    "Mr[{i}][{j}]"
                );
                assert_relative_eq!(el.gyroscopic[i][j], 2.0 * el.rotary_inertia[i][j]);
            }
        }
    }

    #[test]
    fn euler_bernoulli_limit_is_the_textbook_consistent_element() {
        let s = section();
        let el = NelsonElement::new(BeamTheory::EulerBernoulli, &s);
        let l = s.l;
        let m420 = [
            [156.0, 22.0 * l, 54.0, -13.0 * l],
            [22.0 * l, 4.0 * l * l, 13.0 * l, -3.0 * l * l],
            [54.0, 13.0 * l, 156.0, -22.0 * l],
            [-13.0 * l, -3.0 * l * l, -22.0 * l, 4.0 * l * l],
        ];
        let kb = [
            [12.0, 6.0 * l, -12.0, 6.0 * l],
            [6.0 * l, 4.0 * l * l, -6.0 * l, 2.0 * l * l],
            [-12.0, -6.0 * l, 12.0, -6.0 * l],
            [6.0 * l, 2.0 * l * l, -6.0 * l, 4.0 * l * l],
        ];
        for i in 0..4 {
            for j in 0..4 {
                assert_relative_eq!(
                    el.translational_mass[i][j],
                    s.rho_a * l / 420.0 * m420[i][j],
                    max_relative = 1e-14
                );
                assert_relative_eq!(
                    el.stiffness[i][j],
                    s.ej / l.powi(3) * kb[i][j],
                    max_relative = 1e-14
                );
                assert_eq!(el.rotary_inertia[i][j], 0.0);
                assert_eq!(el.gyroscopic[i][j], 0.0);
            }
        }
        // Rayleigh adds the textbook rotary inertia rho J / (30 l) [36, 3l, ...].
        let r = NelsonElement::new(BeamTheory::Rayleigh, &s);
        let m30 = [
            [36.0, 3.0 * l, -36.0, 3.0 * l],
            [3.0 * l, 4.0 * l * l, -3.0 * l, -l * l],
            [-36.0, -3.0 * l, 36.0, -3.0 * l],
            [3.0 * l, -l * l, -3.0 * l, 4.0 * l * l],
        ];
        for i in 0..4 {
            for j in 0..4 {
                assert_relative_eq!(
                    r.rotary_inertia[i][j],
                    s.rho_j / (30.0 * l) * m30[i][j],
                    max_relative = 1e-14
                );
            }
        }
    }

    #[test]
    fn geometric_stiffness_is_the_textbook_matrix_and_the_slope_integral() {
        let l: f64 = 0.3;
        let m30 = [
            [36.0, 3.0 * l, -36.0, 3.0 * l],
            [3.0 * l, 4.0 * l * l, -3.0 * l, -l * l],
            [-36.0, -3.0 * l, 36.0, -3.0 * l],
            [3.0 * l, -l * l, -3.0 * l, 4.0 * l * l],
        ];
        let g = geometric_stiffness(l, 0.0);
        for i in 0..4 {
            for j in 0..4 {
                assert!((g[i][j] - m30[i][j] / (30.0 * l)).abs() < 1e-14 * (1.0 + g[i][j].abs()));
            }
        }
        // With shear: the integral of the differenced shape functions (4-point rule).
        let phi = 0.7;
        let g = geometric_stiffness(l, phi);
        let h = 1e-6;
        let mut want = [[0.0; 4]; 4];
        for (xi, w) in gauss4() {
            let (np, _) = shape_functions(l, phi, xi + h);
            let (nm, _) = shape_functions(l, phi, xi - h);
            let d: Vec<f64> = (0..4).map(|i| (np[i] - nm[i]) / (2.0 * h * l)).collect();
            for i in 0..4 {
                for j in 0..4 {
                    want[i][j] += w * l * d[i] * d[j];
                }
            }
        }
        for i in 0..4 {
            for j in 0..4 {
                assert!(
                    (g[i][j] - want[i][j]).abs() < 1e-8 * (1.0 + want[i][j].abs()),
                    "{i} {j}"
                );
            }
        }
        // A rigid translation has no slope: no geometric stiffness.
        for row in g {
            assert!((row[0] + row[2]).abs() < 1e-12 * row[0].abs());
        }
    }

    #[test]
    fn rigid_translation_carries_the_element_mass() {
        let s = section();
        for theory in BeamTheory::ALL {
            let el = NelsonElement::new(theory, &s);
            let m = el.translational_mass;
            let total: f64 = [0, 2].iter().flat_map(|&i| [0, 2].map(|j| m[i][j])).sum();
            assert_relative_eq!(total, s.rho_a * s.l, max_relative = 1e-14);
        }
    }
}
