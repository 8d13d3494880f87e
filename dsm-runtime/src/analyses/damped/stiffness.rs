//! The global dynamic stiffness `K(lambda, omega)` for complex whirl `lambda`, always in the
//! real-plane form (DOFs `(X, a, Y, b)` a node), its banded LU, and the pole-free
//! characteristic function.
//!
//! Why the real-plane form for every rotor: it holds both senses of whirl and every bearing
//! (cross-coupled, anisotropic), and its eigenvalues come in pairs `(lambda, -conj lambda)`,
//! so the half plane `Re lambda > 0` holds every mode exactly once.
//!
//! # The pole-free function
//! `K` has poles where an element is at a clamped-clamped root (`det B_e = 0` for its transfer
//! matrix blocks). The element's node-to-node coupling block `K_e01` is `-(EJ/l^3) S B^-1 S`
//! in each whirl sense, so `det K_e01 = const / (det B_f det B_b)` with nonzero analytic
//! `det B`: it is never zero, and infinite exactly at the element's poles. Hence
//! `F(lambda) = det K(lambda) / prod_e det K_e01(lambda)` (docs/theory.md section 7.4,
//! `det K prod_e D_e` normalised) is analytic in `lambda` and vanishes exactly at the
//! eigenvalues, with their algebraic multiplicities. It is computed from the element
//! matrices alone, whatever the element function.

use super::element;
use super::error::DampedError;
use crate::assembly::lumped;
use crate::assembly::{
    add_translation_block, apply_supports, is_fixed, scatter_plane, Block, BlockTridiagonal,
    PlaneForm, PLANE_DOFS, PLANE_LEFT, PLANE_RIGHT,
};
use crate::kernels::{ElementMatrix8, SectionConstants};
use crate::linalg::band_lu::BandLu;
use crate::linalg::damped_block_factor::BlockFactor;
use crate::model::{BearingCoefficients, BearingMass, Rotor};
use num_complex::Complex64;

/// DOFs a node in the real-plane form.
pub(crate) const DOFS: usize = PLANE_DOFS;

/// `F(lambda)` as `phase * 10^log10_abs`, `|phase| = 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoleFree {
    /// `F / |F|` [-].
    pub phase: Complex64,
    /// `log10 |F|` [-] (in the units of `det K`; only differences carry meaning).
    pub log10_abs: f64,
}

/// The damped dynamic stiffness of one rotor at one spin, with storage reused for every
/// `lambda` (no allocation per point).
#[derive(Debug, Clone)]
pub struct DampedStiffness<'r> {
    rotor: &'r Rotor,
    spin: f64,
    sections: Vec<SectionConstants>,
    /// One element index per distinct (theory, section, torque).
    distinct: Vec<usize>,
    /// For each element, its entry in `distinct`.
    representative: Vec<usize>,
    /// The last matrices of the distinct elements.
    element_k: Vec<ElementMatrix8>,
    /// Their coupling-block determinants `(phase, log10 |det|)`.
    element_det: Vec<(Complex64, f64)>,
    bearings: Vec<(usize, BearingCoefficients, BearingMass)>,
    k: BlockTridiagonal<DOFS>,
    lu: BandLu,
    block: BlockFactor,
    /// Whether the last factorisation is the block LU (else the banded LU).
    block_active: bool,
    fixed: Vec<bool>,
    coupling: PoleFree,
    evaluations: usize,
}

impl<'r> DampedStiffness<'r> {
    /// Storage for `rotor` at spin `spin` [rad/s] (bearing coefficients taken at that spin).
    pub fn new(rotor: &'r Rotor, spin: f64) -> Result<Self, DampedError> {
        if !spin.is_finite() {
            return Err(DampedError::BadInput {
                what: "spin speed",
                value: spin,
            });
        }
        rotor.validate()?;
        let nodes = rotor.node_count();
        let fixed = (0..DOFS * nodes)
            .map(|g| is_fixed::<DOFS, PlaneForm>(rotor, g / DOFS, g % DOFS))
            .collect();
        let sections: Vec<SectionConstants> = rotor
            .elements
            .iter()
            .map(|e| e.section_constants())
            .collect();
        let mut distinct: Vec<usize> = Vec::new();
        let mut representative = Vec::with_capacity(sections.len());
        for (e, s) in sections.iter().enumerate() {
            let theory = rotor.elements[e].theory;
            let d = distinct
                .iter()
                .position(|&o| {
                    let (a, b) = (&rotor.elements[o], &rotor.elements[e]);
                    a.theory == theory
                        && sections[o] == *s
                        && a.axial_force.to_bits() == b.axial_force.to_bits()
                        && a.torque.to_bits() == b.torque.to_bits()
                })
                .unwrap_or_else(|| {
                    distinct.push(e);
                    distinct.len() - 1
                });
            representative.push(d);
        }
        let zero = Complex64::new(0.0, 0.0);
        Ok(DampedStiffness {
            rotor,
            spin,
            element_k: vec![[[zero; 8]; 8]; distinct.len()],
            element_det: vec![(Complex64::new(1.0, 0.0), 0.0); distinct.len()],
            distinct,
            representative,
            sections,
            bearings: rotor
                .bearings
                .iter()
                .filter(|b| b.support.is_none())
                .map(|b| (b.node, b.at(spin), b.mass_at(spin)))
                .collect(),
            k: BlockTridiagonal::zeros(nodes),
            lu: BandLu::new::<DOFS>(nodes),
            block: BlockFactor::new(nodes),
            block_active: false,
            fixed,
            coupling: PoleFree {
                phase: Complex64::new(1.0, 0.0),
                log10_abs: 0.0,
            },
            evaluations: 0,
        })
    }

    /// The rotor.
    pub fn rotor(&self) -> &'r Rotor {
        self.rotor
    }

    /// The spin speed [rad/s].
    pub fn spin(&self) -> f64 {
        self.spin
    }

    /// Number of global DOFs (4 a node, supported ones included as identity rows).
    pub fn dim(&self) -> usize {
        self.k.dim()
    }

    /// Whether global DOF `i` is fixed by a rigid support.
    pub fn is_fixed(&self, i: usize) -> bool {
        self.fixed[i]
    }

    /// Number of DOFs not fixed by supports.
    pub fn free_dofs(&self) -> usize {
        self.fixed.iter().filter(|f| !**f).count()
    }

    /// How many times `K` was assembled.
    pub fn evaluations(&self) -> usize {
        self.evaluations
    }

    /// The last assembled matrix.
    pub fn matrix(&self) -> &BlockTridiagonal<DOFS> {
        &self.k
    }

    /// Assembles `K(lambda, spin)` in place for complex whirl `lambda` [rad/s].
    pub fn assemble(&mut self, lambda: Complex64) -> Result<(), DampedError> {
        if !(lambda.re.is_finite() && lambda.im.is_finite()) {
            return Err(DampedError::BadInput {
                what: "whirl lambda",
                value: lambda.norm(),
            });
        }
        self.evaluations += 1;
        let omega = self.spin;
        let a = &mut self.k;
        a.set_zero();
        let mut phase = Complex64::new(1.0, 0.0);
        let mut log10_abs = 0.0;
        // Identical elements (same theory and section) share one evaluation.
        for (d, &e) in self.distinct.iter().enumerate() {
            let el = &self.rotor.elements[e];
            let k = element::k8(
                el.theory,
                &self.sections[e],
                el.axial_force,
                lambda,
                omega,
                el.torque,
            );
            if k.iter()
                .flatten()
                .any(|v| !(v.re.is_finite() && v.im.is_finite()))
            {
                return Err(DampedError::NonFinite { element: e, lambda });
            }
            let mut c: Block<4> = [[Complex64::new(0.0, 0.0); 4]; 4];
            for i in 0..4 {
                for j in 0..4 {
                    c[i][j] = k[PLANE_LEFT[i]][PLANE_RIGHT[j]];
                }
            }
            self.element_k[d] = k;
            self.element_det[d] = det4(c);
        }
        for (e, &d) in self.representative.iter().enumerate() {
            let (p, l) = self.element_det[d];
            phase *= p;
            log10_abs += l;
            scatter_plane(a, e, &self.element_k[d]);
        }
        // Support nodes are eliminated into their bearings: the eliminated pivots' determinant
        // multiplies `F` (it cancels the poles the elimination puts in `det K`).
        if !self.rotor.support_nodes.is_empty() {
            let p = lumped::support_pivots(self.rotor, lambda, omega, false);
            phase *= p.phase.conj();
            log10_abs -= p.log10;
        }
        self.coupling = PoleFree { phase, log10_abs };
        let i = Complex64::i();
        let l2 = lambda * lambda;
        for d in &self.rotor.disks {
            let b = a.diag_mut(d.node);
            let m = -d.mass * l2;
            let j = -d.jd * l2;
            let g = i * lambda * (d.ip * omega);
            b[0][0] += m;
            b[2][2] += m;
            b[1][1] += j;
            b[3][3] += j;
            b[1][3] += g;
            b[3][1] -= g;
        }
        for &(node, c, m) in &self.bearings {
            let b = a.diag_mut(node);
            b[0][0] += c.kxx + i * lambda * c.cxx - l2 * m.mxx;
            b[0][2] += c.kxy + i * lambda * c.cxy - l2 * m.mxy;
            b[2][0] += c.kyx + i * lambda * c.cyx - l2 * m.myx;
            b[2][2] += c.kyy + i * lambda * c.cyy - l2 * m.myy;
        }
        for br in self.rotor.bearings.iter().filter(|b| b.support.is_some()) {
            let m = lumped::bearing_matrix(self.rotor, br, lambda, omega);
            add_translation_block(a.diag_mut(br.node), &m);
        }
        for p in &self.rotor.point_masses {
            let b = a.diag_mut(p.node);
            b[0][0] += -p.mass_x * l2;
            b[2][2] += -p.mass_y * l2;
        }
        apply_supports::<DOFS, PlaneForm>(self.rotor, a);
        Ok(())
    }

    /// Assembles and factorises `K(lambda)`; returns the pole-free function `F(lambda)`.
    /// A numerically singular `K` (at an eigenvalue) is factorised anyway, for inverse
    /// iteration. The block LU is used where its elimination is reliable, else the banded
    /// LU with pivoting (see `block_factor`).
    pub fn factor(&mut self, lambda: Complex64) -> Result<PoleFree, DampedError> {
        self.assemble(lambda)?;
        let det = if self.block.factor(&self.k) {
            self.block_active = true;
            self.block.determinant()
        } else {
            None
        };
        let (p, l) = match det {
            Some(d) => d,
            None => {
                self.block_active = false;
                self.lu
                    .factor_nearly_singular(&self.k)
                    .map_err(|_| DampedError::NonFinite { element: 0, lambda })?;
                self.lu
                    .determinant()
                    .ok_or(DampedError::NonFinite { element: 0, lambda })?
            }
        };
        Ok(PoleFree {
            phase: p * self.coupling.phase.conj(),
            log10_abs: l - self.coupling.log10_abs,
        })
    }

    /// Assembles and factorises `K(lambda)` for solves only (no determinant): the block LU
    /// where reliable, else the banded LU; a singular `K` is factorised anyway, for inverse
    /// iteration.
    pub(crate) fn factor_for_solves(&mut self, lambda: Complex64) -> Result<(), DampedError> {
        self.assemble(lambda)?;
        self.block_active = self.block.factor(&self.k);
        if !self.block_active {
            self.lu
                .factor_nearly_singular(&self.k)
                .map_err(|_| DampedError::NonFinite { element: 0, lambda })?;
        }
        Ok(())
    }

    /// Solves `K x = b` in place with the last factorisation; fixed DOFs come out zero.
    pub fn solve_in_place(&self, b: &mut [Complex64]) {
        if self.block_active {
            self.block.solve_in_place(&self.k, b);
        } else {
            self.lu.solve_in_place(b);
        }
        for (z, f) in b.iter_mut().zip(&self.fixed) {
            if *f {
                *z = Complex64::new(0.0, 0.0);
            }
        }
    }
}

/// `det` of a 4x4 complex matrix as `(phase, log10 |det|)` by Gaussian elimination with
/// partial pivoting (by `|re| + |im|`, as LAPACK, no `hypot` a candidate). An exactly
/// singular block (never the case for a coupling block) gives `log10 = -inf`.
// Index loops mirror the elimination formulas.
#[allow(clippy::needless_range_loop)]
fn det4(mut a: Block<4>) -> (Complex64, f64) {
    let cabs1 = |z: Complex64| z.re.abs() + z.im.abs();
    let mut det = Complex64::new(1.0, 0.0);
    for k in 0..4 {
        let mut p = k;
        let mut best = cabs1(a[k][k]);
        for r in k + 1..4 {
            let v = cabs1(a[r][k]);
            if v > best {
                best = v;
                p = r;
            }
        }
        if p != k {
            a.swap(p, k);
            det = -det;
        }
        let piv = a[k][k];
        if best == 0.0 {
            return (det, f64::NEG_INFINITY);
        }
        // Each pivot scaled to about one before multiplying, so the product of four stays in
        // range whatever the units.
        det *= piv / best;
        let inv = Complex64::new(1.0, 0.0) / piv;
        for i in k + 1..4 {
            let f = a[i][k] * inv;
            for j in k + 1..4 {
                let v = a[k][j];
                a[i][j] -= f * v;
            }
        }
    }
    let mag: f64 = (0..4).map(|k| cabs1(a[k][k])).product();
    let r = det.norm();
    let log10 = if mag.is_finite() && mag > 0.0 {
        (mag * r).log10()
    } else {
        // Pivots so large or small that their product leaves the range: one logarithm each.
        (0..4).map(|k| cabs1(a[k][k]).log10()).sum::<f64>() + r.log10()
    };
    (det / r, log10)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn det4_of_a_known_matrix() {
        let c = |x: f64, y: f64| Complex64::new(x, y);
        let a = [
            [c(2.0, 0.0), c(1.0, 0.0), c(0.0, 0.0), c(0.0, 0.0)],
            [c(1.0, 0.0), c(3.0, 0.0), c(0.0, 0.0), c(0.0, 0.0)],
            [c(0.0, 0.0), c(0.0, 0.0), c(0.0, 1.0), c(0.0, 0.0)],
            [c(0.0, 0.0), c(0.0, 0.0), c(0.0, 0.0), c(-4.0, 0.0)],
        ];
        // det = 5 * i * (-4) = -20 i.
        let (p, l) = det4(a);
        assert!((p - c(0.0, -1.0)).norm() < 1e-15);
        assert!((l - 20f64.log10()).abs() < 1e-15);
    }
}
