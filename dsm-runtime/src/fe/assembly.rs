//! Assembly of the global finite-element matrices, in the complex (isotropic) form and in the
//! real-plane form, with rigid supports eliminated.

use super::element::NelsonElement;
use super::{FeError, Mesh};
use crate::model::{
    Bearing, BearingCoefficients, Disk, PointMass, Rotor, SupportKind, SupportNode, Unbalance,
};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// A rotor cut into Nelson finite elements.
#[derive(Debug, Clone)]
pub struct FeModel {
    /// The finite elements from the left end; finite element `i` joins FE nodes `i` and `i + 1`.
    pub elements: Vec<NelsonElement>,
    /// The FE node of every rotor node.
    pub rotor_nodes: Vec<usize>,
    /// Axial position of every FE node \[m\].
    pub positions: Vec<f64>,
    disks: Vec<(usize, Disk)>,
    bearings: Vec<(usize, Bearing)>,
    supports: Vec<(usize, SupportKind)>,
    unbalances: Vec<(usize, Unbalance)>,
    /// The torque's geometric stiffness of every finite element (`fe::torque_stiffness`,
    /// `i T` times a real antisymmetric matrix; zero without torque), in the real-plane form.
    torques: Vec<[[Complex64; 4]; 4]>,
    point_masses: Vec<(usize, PointMass)>,
    /// Support nodes: FE DOFs of their own after the shaft's (`x`, `y` only), numbered as
    /// extra FE nodes `node_count() + s` with only the displacement DOFs.
    support_nodes: Vec<SupportNode>,
}

/// The undamped-shaft matrices of the complex form, DOFs `(Z, Psi)` per FE node with supports
/// removed: the whirl matrix is
/// `K(lambda, omega) = K + K_b - lambda^2 M + lambda omega G + i lambda C_b`.
#[derive(Debug, Clone)]
pub struct ComplexForm {
    /// Full DOF index (`2 node + {0: Z, 1: Psi}`) of each kept DOF.
    pub dofs: Vec<usize>,
    /// Shaft static stiffness [N/m, N, N m].
    pub stiffness: DMatrix<f64>,
    /// Mass with rotary inertia (shaft and disks).
    pub mass: DMatrix<f64>,
    /// Gyroscopic matrix (shaft `2 rho J`, disks `Ip`), positive semi-definite.
    pub gyroscopic: DMatrix<f64>,
    /// Bearing stiffness `kxx - i kxy` on the Z DOFs [N/m].
    pub bearing_stiffness: DMatrix<Complex64>,
    /// Bearing damping `cxx - i cxy` on the Z DOFs [N s/m].
    pub bearing_damping: DMatrix<Complex64>,
}

/// The matrices of the real-plane form, DOFs `(X, a, Y, b)` per FE node with supports removed:
/// `K(lambda, omega) = K - lambda^2 M + i lambda (C + omega G)`, i.e. the time-domain
/// equations `M q'' + (C + omega G) q' + K q = F`.
#[derive(Debug, Clone)]
pub struct RealPlaneForm {
    /// Full DOF index (`4 node + {0: X, 1: a, 2: Y, 3: b}`) of each kept DOF.
    pub dofs: Vec<usize>,
    /// Shaft plus bearing stiffness [N/m, N, N m] (non-symmetric with cross-coupled bearings).
    pub stiffness: DMatrix<f64>,
    /// Mass with rotary inertia.
    pub mass: DMatrix<f64>,
    /// Skew-symmetric gyroscopic matrix: `+G_c` in the (x-plane, y-plane) block.
    pub gyroscopic: DMatrix<f64>,
    /// Bearing damping [N s/m].
    pub damping: DMatrix<f64>,
    /// The bearings' share of `stiffness` [N/m].
    pub bearing_stiffness: DMatrix<f64>,
}

impl RealPlaneForm {
    /// `K(lambda, omega)` for whirl `lambda` [rad/s] at spin `omega` [rad/s].
    pub fn dynamic_stiffness(&self, lambda: f64, omega: f64) -> DMatrix<Complex64> {
        let n = self.dofs.len();
        DMatrix::from_fn(n, n, |i, j| {
            Complex64::new(
                self.stiffness[(i, j)] - lambda * lambda * self.mass[(i, j)],
                lambda * (self.damping[(i, j)] + omega * self.gyroscopic[(i, j)]),
            )
        })
    }
}

impl ComplexForm {
    /// `K(lambda, omega)` for whirl `lambda` [rad/s] at spin `omega` [rad/s].
    pub fn dynamic_stiffness(&self, lambda: f64, omega: f64) -> DMatrix<Complex64> {
        let n = self.dofs.len();
        let i = Complex64::i();
        DMatrix::from_fn(n, n, |r, c| {
            Complex64::from(
                self.stiffness[(r, c)] - lambda * lambda * self.mass[(r, c)]
                    + lambda * omega * self.gyroscopic[(r, c)],
            ) + self.bearing_stiffness[(r, c)]
                + i * lambda * self.bearing_damping[(r, c)]
        })
    }
}

fn add4(target: &mut DMatrix<f64>, dofs: [usize; 4], m: &[[f64; 4]; 4], f: f64) {
    for (i, &p) in dofs.iter().enumerate() {
        for (j, &q) in dofs.iter().enumerate() {
            target[(p, q)] += f * m[i][j];
        }
    }
}

impl FeModel {
    /// Cuts `rotor` into finite elements as `mesh` says.
    pub fn new(rotor: &Rotor, mesh: &Mesh) -> Result<Self, FeError> {
        rotor.validate()?;
        let counts = mesh.counts(rotor.elements.len())?;
        let mut elements = Vec::new();
        let mut torques = Vec::new();
        let mut rotor_nodes = vec![0];
        let mut positions = vec![0.0];
        let mut s0 = 0.0;
        for (e, &n) in rotor.elements.iter().zip(&counts) {
            let mut sc = e.section_constants();
            sc.l = e.length / n as f64;
            let el = NelsonElement::new(e.theory, &sc).with_axial_force(e.axial_force);
            let kt = super::torque_stiffness(e.theory, &sc, e.torque);
            for k in 1..=n {
                elements.push(el);
                torques.push(kt);
                positions.push(s0 + e.length * k as f64 / n as f64);
            }
            s0 += e.length;
            rotor_nodes.push(elements.len());
        }
        let at = |node: usize| rotor_nodes[node];
        Ok(FeModel {
            disks: rotor.disks.iter().map(|d| (at(d.node), *d)).collect(),
            bearings: rotor
                .bearings
                .iter()
                .map(|b| (at(b.node), b.clone()))
                .collect(),
            supports: rotor
                .supports
                .iter()
                .map(|s| (at(s.node), s.kind))
                .collect(),
            unbalances: rotor.unbalances.iter().map(|u| (at(u.node), *u)).collect(),
            point_masses: rotor
                .point_masses
                .iter()
                .map(|p| (at(p.node), *p))
                .collect(),
            support_nodes: rotor.support_nodes.clone(),
            elements,
            rotor_nodes,
            positions,
            torques,
        })
    }

    /// Number of FE nodes.
    pub fn node_count(&self) -> usize {
        self.elements.len() + 1
    }

    /// Number of support nodes (their DOFs follow the shaft's).
    pub fn support_node_count(&self) -> usize {
        self.support_nodes.len()
    }

    /// Every lumped connection `(from, to, coefficients)` between FE "nodes" at spin `omega`:
    /// shaft FE nodes `< node_count()`, support node `s` as `node_count() + s`, ground `None`.
    fn links(&self, omega: f64) -> Vec<(usize, Option<usize>, BearingCoefficients)> {
        let base = self.node_count();
        self.bearings
            .iter()
            .map(|(node, b)| (*node, b.support.map(|s| base + s), b.at(omega)))
            .chain(
                self.support_nodes
                    .iter()
                    .enumerate()
                    .map(|(s, n)| (base + s, n.below.map(|t| base + t), n.at(omega))),
            )
            .collect()
    }

    /// The bearings, each with its FE node.
    pub fn bearings(&self) -> &[(usize, Bearing)] {
        &self.bearings
    }

    /// The disks' masses \[kg\], each with its FE node.
    pub fn disk_masses(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.disks.iter().map(|(n, d)| (*n, d.mass))
    }

    /// The unbalances, each with its FE node.
    pub fn unbalances(&self) -> &[(usize, Unbalance)] {
        &self.unbalances
    }

    /// Whether the displacement (or, with `slope`, the slope) of `node` is held by a rigid support.
    fn is_fixed(&self, node: usize, slope: bool) -> bool {
        self.supports
            .iter()
            .any(|&(n, kind)| n == node && (!slope || kind == SupportKind::Clamped))
    }

    /// The rotor node of an FE node, for error messages.
    fn rotor_node(&self, fe_node: usize) -> usize {
        self.rotor_nodes
            .iter()
            .position(|&n| n == fe_node)
            .unwrap_or(fe_node)
    }

    /// The complex form with bearings evaluated at spin `omega` [rad/s]; every bearing must be
    /// isotropic (`kxx = kyy`, `kxy = -kyx`, likewise damping).
    pub fn complex_form(&self, omega: f64) -> Result<ComplexForm, FeError> {
        let shaft = 2 * self.node_count();
        let n = shaft + 2 * self.support_nodes.len();
        let (mut k, mut m, mut g) = (
            DMatrix::zeros(n, n),
            DMatrix::zeros(n, n),
            DMatrix::zeros(n, n),
        );
        for (e, el) in self.elements.iter().enumerate() {
            let dofs = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3];
            add4(&mut k, dofs, &el.stiffness, 1.0);
            add4(&mut m, dofs, &el.mass(), 1.0);
            add4(&mut g, dofs, &el.gyroscopic, 1.0);
        }
        for &(node, d) in &self.disks {
            m[(2 * node, 2 * node)] += d.mass;
            m[(2 * node + 1, 2 * node + 1)] += d.jd;
            g[(2 * node + 1, 2 * node + 1)] += d.ip;
        }
        for &(node, p) in &self.point_masses {
            if !p.is_isotropic() {
                return Err(FeError::AnisotropicBearing {
                    node: self.rotor_node(node),
                });
            }
            m[(2 * node, 2 * node)] += p.mass_x;
        }
        for (s, sn) in self.support_nodes.iter().enumerate() {
            if sn.mass_x != sn.mass_y {
                return Err(FeError::AnisotropicBearing { node: usize::MAX });
            }
            let d = shaft + 2 * s;
            m[(d, d)] += sn.mass_x;
        }
        for (node, b) in &self.bearings {
            let bm = b.mass_at(omega);
            if bm.is_zero() {
                continue;
            }
            // The complex form's mass is real and isotropic (a skew mass mxy = -myx has no
            // place); a bearing mass under a support node is left to the real-plane form.
            if bm.mxy != 0.0 || bm.myx != 0.0 || bm.mxx != bm.myy || b.support.is_some() {
                return Err(FeError::AnisotropicBearing {
                    node: self.rotor_node(*node),
                });
            }
            m[(2 * node, 2 * node)] += bm.mxx;
        }
        let mut kb = DMatrix::zeros(n, n);
        let mut cb = DMatrix::zeros(n, n);
        for (from, to, c) in self.links(omega) {
            if !c.is_isotropic() {
                return Err(FeError::AnisotropicBearing {
                    node: self.rotor_node(from),
                });
            }
            let (k, cv) = (Complex64::new(c.kxx, -c.kxy), Complex64::new(c.cxx, -c.cxy));
            let (p, q) = (2 * from, to.map(|t| 2 * t));
            kb[(p, p)] += k;
            cb[(p, p)] += cv;
            if let Some(q) = q {
                kb[(q, q)] += k;
                cb[(q, q)] += cv;
                kb[(p, q)] -= k;
                cb[(p, q)] -= cv;
                kb[(q, p)] -= k;
                cb[(q, p)] -= cv;
            }
        }
        let dofs: Vec<usize> = (0..n)
            .filter(|&d| {
                if d >= shaft {
                    d % 2 == 0
                } else {
                    !self.is_fixed(d / 2, d % 2 == 1)
                }
            })
            .collect();
        Ok(ComplexForm {
            stiffness: k.select_rows(&dofs).select_columns(&dofs),
            mass: m.select_rows(&dofs).select_columns(&dofs),
            gyroscopic: g.select_rows(&dofs).select_columns(&dofs),
            bearing_stiffness: kb.select_rows(&dofs).select_columns(&dofs),
            bearing_damping: cb.select_rows(&dofs).select_columns(&dofs),
            dofs,
        })
    }

    /// The real-plane form with bearings evaluated at spin `omega` [rad/s].
    pub fn real_plane_form(&self, omega: f64) -> RealPlaneForm {
        let shaft = 4 * self.node_count();
        let n = shaft + 4 * self.support_nodes.len();
        let (mut k, mut m, mut g) = (
            DMatrix::zeros(n, n),
            DMatrix::zeros(n, n),
            DMatrix::zeros(n, n),
        );
        for (e, el) in self.elements.iter().enumerate() {
            let x = [4 * e, 4 * e + 1, 4 * e + 4, 4 * e + 5];
            let y = x.map(|d| d + 2);
            let mass = el.mass();
            for plane in [x, y] {
                add4(&mut k, plane, &el.stiffness, 1.0);
                add4(&mut m, plane, &mass, 1.0);
            }
            // The torque `Kf = i A`, `Kb = -i A` (reversed torque) through Eq. 31:
            // `K_XY = -A`, `K_YX = A` (docs/theory.md section 13).
            let kt = &self.torques[e];
            for i in 0..4 {
                for j in 0..4 {
                    g[(x[i], y[j])] += el.gyroscopic[i][j];
                    g[(y[i], x[j])] -= el.gyroscopic[i][j];
                    k[(x[i], y[j])] -= kt[i][j].im;
                    k[(y[i], x[j])] += kt[i][j].im;
                }
            }
        }
        for &(node, d) in &self.disks {
            let b = 4 * node;
            m[(b, b)] += d.mass;
            m[(b + 2, b + 2)] += d.mass;
            m[(b + 1, b + 1)] += d.jd;
            m[(b + 3, b + 3)] += d.jd;
            g[(b + 1, b + 3)] += d.ip;
            g[(b + 3, b + 1)] -= d.ip;
        }
        for &(node, p) in &self.point_masses {
            m[(4 * node, 4 * node)] += p.mass_x;
            m[(4 * node + 2, 4 * node + 2)] += p.mass_y;
        }
        for (s, sn) in self.support_nodes.iter().enumerate() {
            let d = shaft + 4 * s;
            m[(d, d)] += sn.mass_x;
            m[(d + 2, d + 2)] += sn.mass_y;
        }
        let mut c = DMatrix::zeros(n, n);
        let mut kb = DMatrix::zeros(n, n);
        // Bearing mass coefficients act on the relative motion of the shaft node and what the
        // bearing stands on, as its stiffness does.
        let base = self.node_count();
        for (node, b) in &self.bearings {
            let bm = b.mass_at(omega);
            let entries = [
                (0, 0, bm.mxx),
                (0, 2, bm.mxy),
                (2, 0, bm.myx),
                (2, 2, bm.myy),
            ];
            let mut put = |a: usize, b: usize, sign: f64| {
                for &(i, j, mv) in &entries {
                    m[(a + i, b + j)] += sign * mv;
                }
            };
            put(4 * node, 4 * node, 1.0);
            if let Some(s) = b.support {
                let t = 4 * (base + s);
                put(t, t, 1.0);
                put(4 * node, t, -1.0);
                put(t, 4 * node, -1.0);
            }
        }
        for (from, to, co) in self.links(omega) {
            let entries = [
                (0, 0, co.kxx, co.cxx),
                (0, 2, co.kxy, co.cxy),
                (2, 0, co.kyx, co.cyx),
                (2, 2, co.kyy, co.cyy),
            ];
            // `+K` on (from, from) and (to, to), `-K` between them: the coefficients act on
            // the relative motion.
            let mut put = |a: usize, b: usize, sign: f64| {
                for &(i, j, kv, cv) in &entries {
                    k[(a + i, b + j)] += sign * kv;
                    kb[(a + i, b + j)] += sign * kv;
                    c[(a + i, b + j)] += sign * cv;
                }
            };
            put(4 * from, 4 * from, 1.0);
            if let Some(t) = to {
                put(4 * t, 4 * t, 1.0);
                put(4 * from, 4 * t, -1.0);
                put(4 * t, 4 * from, -1.0);
            }
        }
        let dofs: Vec<usize> = (0..n)
            .filter(|&d| {
                if d >= shaft {
                    d % 2 == 0
                } else {
                    !self.is_fixed(d / 4, d % 2 == 1)
                }
            })
            .collect();
        RealPlaneForm {
            stiffness: k.select_rows(&dofs).select_columns(&dofs),
            mass: m.select_rows(&dofs).select_columns(&dofs),
            gyroscopic: g.select_rows(&dofs).select_columns(&dofs),
            damping: c.select_rows(&dofs).select_columns(&dofs),
            bearing_stiffness: kb.select_rows(&dofs).select_columns(&dofs),
            dofs,
        }
    }
}

impl FeModel {
    /// The shaft's elastic forces `K_shaft q` on the kept DOFs `dofs` (full indices
    /// `per_node * node + k`, displacement at `k = plane`, slope at `plane + 1`), computed from
    /// each element's deformation (`Z1 - Z0 - l Psi0`, `Psi1 - Psi0`) rather than from the
    /// assembled matrix. Short, thick elements have stiffness many orders above the rotor's,
    /// and the assembled matrix's rounding would not annihilate their rigid-body motion; this
    /// residual does, which lets iterative refinement reach the FE model's true solution.
    pub(crate) fn shaft_forces(
        &self,
        dofs: &[usize],
        per_node: usize,
        planes: &[usize],
        q: &nalgebra::DVector<Complex64>,
    ) -> nalgebra::DVector<Complex64> {
        let total = per_node * self.node_count();
        let mut full = vec![Complex64::new(0.0, 0.0); total];
        // Support-node DOFs (beyond the shaft's) carry no shaft force.
        for (&d, &v) in dofs.iter().zip(q.iter()) {
            if d < total {
                full[d] = v;
            }
        }
        let mut f = vec![Complex64::new(0.0, 0.0); total];
        for (e, el) in self.elements.iter().enumerate() {
            for &p in planes {
                let idx = [
                    per_node * e + p,
                    per_node * e + p + 1,
                    per_node * (e + 1) + p,
                    per_node * (e + 1) + p + 1,
                ];
                let d1 = full[idx[2]] - full[idx[0]] - full[idx[1]] * el.length;
                let d2 = full[idx[3]] - full[idx[1]];
                // The geometric stiffness of an axial force resists a rigid rotation (slope
                // `Psi0`): its share of the rigid motion is added back (a rigid translation it
                // annihilates, like the elastic part).
                let g = &el.geometric;
                for (i, &r) in idx.iter().enumerate() {
                    let rotation = g[i][1] + el.length * g[i][2] + g[i][3];
                    f[r] +=
                        d1 * el.stiffness[i][2] + d2 * el.stiffness[i][3] + full[idx[1]] * rotation;
                }
            }
        }
        nalgebra::DVector::from_iterator(
            dofs.len(),
            dofs.iter()
                .map(|&d| f.get(d).copied().unwrap_or(Complex64::new(0.0, 0.0))),
        )
    }
}
