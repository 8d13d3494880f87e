//! The static deflection of a rotor under gravity (its own weight and its disks'), exact: each
//! uniform shaft element is the closed-form solution of the static Timoshenko beam under its
//! uniformly distributed weight, so its stiffness and its fixed-end forces are exact and the
//! field inside it (deflection, slope, shear force, bending moment) is a polynomial in the
//! axial position, with no mesh. The rotor is held by its bearings (their stiffness at one
//! spin speed) and rigid supports, statically indeterminate or not.
//!
//! One plane, section constants `EJ` [N m^2] and shear flexibility `c = 1/(kappa G A)` [1/N]
//! (0 without shear deformation), a load `q` [N/m] in the direction of the displacement `v`,
//! the bending slope `psi`, the bending moment `M = EJ psi'` and the shear force `V = dM/ds`
//! (`-Q` of docs/theory.md, which is `kappa G A (v' - psi)`):
//!
//! ```text
//! V(s)   = V0 + q s
//! M(s)   = M0 + V0 s + q s^2/2
//! psi(s) = psi0 + (M0 s + V0 s^2/2 + q s^3/6) / EJ
//! v(s)   = v0 + psi0 s + (M0 s^2/2 + V0 s^3/6 + q s^4/24) / EJ - c (V0 s + q s^2/2)
//! ```
//!
//! `V0`, `M0` follow from the element's end displacements: the end loads on the element in the
//! direction of its DOFs are `K d - F` with the textbook static Timoshenko stiffness `K` and
//! the exact fixed-end loads `F = q (l/2, l^2/12, l/2, -l^2/12)`, so `V0 = (K d - F)_0` and
//! `M0 = -(K d - F)_1`. Both planes are alike (`b = dy/ds`, docs/theory.md section 1) and
//! couple only through the bearings' cross stiffness.

use crate::assembly::{BlockTridiagonal, PLANE_DOFS};
use crate::kernels::SectionConstants;
use crate::linalg::band_lu::{BandLu, LuError};
use crate::model::{Rotor, RotorError, ShaftElement, SupportKind};
use num_complex::Complex64;

/// Why a static deflection could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StaticError {
    /// The rotor is inconsistent.
    #[error(transparent)]
    Rotor(#[from] RotorError),
    /// A gravity component is not a finite number.
    #[error("gravity {0} m/s^2 is not a finite number")]
    NonFiniteGravity(f64),
    /// The bearing speed is not a finite number.
    #[error("speed {0} rad/s is not a finite number")]
    NonFiniteSpeed(f64),
    /// The supports and bearings leave a rigid-body motion free (or a bearing stiffness
    /// cancels the shaft's): the rotor has no static equilibrium.
    #[error("the rotor is not held: its supports and bearings leave a rigid-body motion free near node {node} (give it two bearings or supports, or a clamped one)")]
    NotHeld {
        /// The node of the vanishing pivot.
        node: usize,
        /// The factorisation failure.
        source: LuError,
    },
    /// The solution failed its residual check or is not finite.
    #[error("the static solution fails its self-check: relative residual {residual:.1e} (stiffnesses too far apart to solve in double precision?)")]
    Unverified {
        /// `||K q - F|| / (||K|| ||q|| + ||F||)` [-].
        residual: f64,
    },
}

/// Largest accepted relative residual of the static solve [-].
const MAX_RESIDUAL: f64 = 1e-12;

/// The static Timoshenko element in one plane: the section constants it needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct StaticElement {
    /// Length `l` \[m\].
    pub l: f64,
    /// Bending stiffness `EJ` [N m^2].
    pub ej: f64,
    /// Shear flexibility `1/(kappa G A)` [1/N], 0 in theories without shear deformation.
    pub c: f64,
    /// Weight per unit length `rho A` [kg/m].
    pub rho_a: f64,
}

impl StaticElement {
    /// The element of shaft element `e`.
    pub fn of(e: &ShaftElement) -> Self {
        let SectionConstants {
            l,
            ej,
            rho_a,
            shear_c,
            ..
        } = e.section_constants();
        StaticElement {
            l,
            ej,
            c: if e.theory.has_shear() { shear_c } else { 0.0 },
            rho_a,
        }
    }

    /// The static stiffness [N/m, N, N m] on `(v0, psi0, v1, psi1)`.
    pub fn stiffness(&self) -> [[f64; 4]; 4] {
        let l = self.l;
        let phi = 12.0 * self.ej * self.c / (l * l);
        let f = self.ej / (l * l * l * (1.0 + phi));
        let (a, b) = (6.0 * l * f, l * l * f);
        [
            [12.0 * f, a, -12.0 * f, a],
            [a, (4.0 + phi) * b, -a, (2.0 - phi) * b],
            [-12.0 * f, -a, 12.0 * f, -a],
            [a, (2.0 - phi) * b, -a, (4.0 + phi) * b],
        ]
    }

    /// The fixed-end loads [N, N m] of the distributed load `q` [N/m]: the nodal loads that
    /// act on the DOFs `(v0, psi0, v1, psi1)` as the load does (exact for a uniform beam, with
    /// or without shear deformation).
    pub fn fixed_end_loads(&self, q: f64) -> [f64; 4] {
        let l = self.l;
        [
            q * l / 2.0,
            q * l * l / 12.0,
            q * l / 2.0,
            -q * l * l / 12.0,
        ]
    }

    /// The end loads on the element in the direction of its DOFs, `K d - F` [N, N m], for end
    /// displacements `d` [m, rad] under the load `q` [N/m].
    pub fn end_loads(&self, d: [f64; 4], q: f64) -> [f64; 4] {
        let k = self.stiffness();
        let f = self.fixed_end_loads(q);
        let mut out = [0.0; 4];
        for i in 0..4 {
            out[i] = k[i].iter().zip(&d).map(|(a, b)| a * b).sum::<f64>() - f[i];
        }
        out
    }

    /// The field at `s` \[m\] from the left end: deflection \[m\], bending slope \[rad\], shear
    /// force `V = dM/ds` \[N\] and bending moment `M = EJ psi'` [N m], for end displacements
    /// `d` [m, rad] under the load `q` [N/m].
    pub fn field(&self, d: [f64; 4], q: f64, s: f64) -> PlaneField {
        let f = self.end_loads(d, q);
        let (v0, psi0, shear0, moment0) = (d[0], d[1], f[0], -f[1]);
        let (s2, s3) = (s * s, s * s * s);
        PlaneField {
            deflection: v0
                + psi0 * s
                + (moment0 * s2 / 2.0 + shear0 * s3 / 6.0 + q * s2 * s2 / 24.0) / self.ej
                - self.c * (shear0 * s + q * s2 / 2.0),
            slope: psi0 + (moment0 * s + shear0 * s2 / 2.0 + q * s3 / 6.0) / self.ej,
            shear: shear0 + q * s,
            moment: moment0 + shear0 * s + q * s2 / 2.0,
        }
    }
}

/// The static field of one plane at a point of an element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PlaneField {
    /// Deflection \[m\].
    pub deflection: f64,
    /// Bending slope \[rad\].
    pub slope: f64,
    /// Shear force `dM/ds` \[N\].
    pub shear: f64,
    /// Bending moment `EJ psi'` [N m].
    pub moment: f64,
}

/// The raw static solution: node displacements `(X, a, Y, b)` [m, rad] and the reactions of
/// the bearings and rigid supports, each the force (and for a clamped support the moment) on
/// the shaft at its node in DOF order `(fx, ma, fy, mb)` [N, N m].
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct StaticSolution {
    pub nodes: Vec<[f64; 4]>,
    pub reactions: Vec<(usize, [f64; 4])>,
}

/// The external nodal weights `(Fx, Fy)` [N] at every node: the disks' (and any other lumped
/// mass's) weight `m g`. A lumped mass added to the model adds its weight here.
fn nodal_weights(rotor: &Rotor, g: [f64; 2]) -> Vec<[f64; 2]> {
    let mut w = vec![[0.0; 2]; rotor.node_count()];
    for d in rotor.disks() {
        w[d.node][0] += d.mass * g[0];
        w[d.node][1] += d.mass * g[1];
    }
    for p in rotor.point_masses() {
        w[p.node][0] += p.mass_x * g[0];
        w[p.node][1] += p.mass_y * g[1];
    }
    w
}

type Mat2 = [[f64; 2]; 2];

fn stiffness_of(c: &crate::model::BearingCoefficients) -> Mat2 {
    [[c.kxx, c.kxy], [c.kyx, c.kyy]]
}

/// What a link of stiffness `u` [N/m] to a node whose further support is the effective
/// stiffness `d` [N/m] and effective load `p` [N] (both seen at that node, its own weight `w`
/// [N] not yet in) adds at the near end: the stiffness `u - u (u + d)^-1 u` and the load
/// `u (u + d)^-1 (w + p)`, exactly (the node's static equilibrium solved for its displacement).
fn condense(u: &Mat2, d: &Mat2, w: [f64; 2], p: [f64; 2]) -> (Mat2, [f64; 2]) {
    let a = [
        [u[0][0] + d[0][0], u[0][1] + d[0][1]],
        [u[1][0] + d[1][0], u[1][1] + d[1][1]],
    ];
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    let inv = [
        [a[1][1] / det, -a[0][1] / det],
        [-a[1][0] / det, a[0][0] / det],
    ];
    // t = u a^-1
    let t = [
        [
            u[0][0] * inv[0][0] + u[0][1] * inv[1][0],
            u[0][0] * inv[0][1] + u[0][1] * inv[1][1],
        ],
        [
            u[1][0] * inv[0][0] + u[1][1] * inv[1][0],
            u[1][0] * inv[0][1] + u[1][1] * inv[1][1],
        ],
    ];
    let mut k = *u;
    for i in 0..2 {
        for j in 0..2 {
            k[i][j] -= t[i][0] * u[0][j] + t[i][1] * u[1][j];
        }
    }
    let f = [w[0] + p[0], w[1] + p[1]];
    (
        k,
        [
            t[0][0] * f[0] + t[0][1] * f[1],
            t[1][0] * f[0] + t[1][1] * f[1],
        ],
    )
}

/// Bearing `i` of `rotor` as the shaft node sees it in statics: its stiffness with the support
/// nodes under it eliminated [N/m], and the load [N] their weights put on the shaft node
/// through it (zero for a bearing on ground), at spin `speed` [rad/s] under gravity `g`.
fn bearing_as_seen(rotor: &Rotor, i: usize, g: [f64; 2], speed: f64) -> (Mat2, [f64; 2]) {
    let b = &rotor.bearings()[i];
    let chain = rotor.support_chain(i);
    let nodes = rotor.support_nodes();
    // From ground up: the effective support under each node of the chain.
    let mut below: Option<(Mat2, [f64; 2])> = None;
    for &s in chain.iter().rev() {
        let n = &nodes[s];
        let own = stiffness_of(&n.at(speed));
        let weight = [n.mass_x * g[0], n.mass_y * g[1]];
        below = Some(match below {
            None => (own, [0.0; 2]),
            Some((d, p)) => condense(&own, &d, [0.0; 2], p),
        });
        // `below` is now what node `s` stands on, seen at `s`; its weight joins at the next
        // link up.
        below = below.map(|(d, p)| (d, [p[0] + weight[0], p[1] + weight[1]]));
    }
    let kb = stiffness_of(&b.at(speed));
    match below {
        None => (kb, [0.0; 2]),
        Some((d, p)) => condense(&kb, &d, [0.0; 2], p),
    }
}

fn is_fixed(rotor: &Rotor, node: usize, local: usize) -> bool {
    rotor
        .supports()
        .iter()
        .any(|s| s.node == node && (s.kind == SupportKind::Clamped || local == 0 || local == 2))
}

/// Solves the static deflection of `rotor` under gravity `g = (gx, gy)` [m/s^2] with the
/// bearings' stiffness at spin `speed` [rad/s].
pub(crate) fn static_deflection(
    rotor: &Rotor,
    g: [f64; 2],
    speed: f64,
) -> Result<StaticSolution, StaticError> {
    rotor.validate()?;
    if let Some(&v) = g.iter().find(|v| !v.is_finite()) {
        return Err(StaticError::NonFiniteGravity(v));
    }
    if !speed.is_finite() {
        return Err(StaticError::NonFiniteSpeed(speed));
    }
    const N: usize = PLANE_DOFS;
    let nodes = rotor.node_count();
    let elements: Vec<StaticElement> = rotor.elements().iter().map(StaticElement::of).collect();
    let mut k = BlockTridiagonal::<N>::zeros(nodes);
    let mut f = vec![0.0; N * nodes];
    let weights = nodal_weights(rotor, g);
    for (n, w) in weights.iter().enumerate() {
        f[N * n] += w[0];
        f[N * n + 2] += w[1];
    }
    for (e, el) in elements.iter().enumerate() {
        let ke = el.stiffness();
        for plane in [0, 2] {
            let fe = el.fixed_end_loads(el.rho_a * g[plane / 2]);
            let idx = [
                (e, plane),
                (e, plane + 1),
                (e + 1, plane),
                (e + 1, plane + 1),
            ];
            for (i, &(ni, li)) in idx.iter().enumerate() {
                f[N * ni + li] += fe[i];
                for (j, &(nj, lj)) in idx.iter().enumerate() {
                    let v = Complex64::new(ke[i][j], 0.0);
                    if ni == nj {
                        k.diag_mut(ni)[li][lj] += v;
                    } else if nj == ni + 1 {
                        k.upper_mut(ni)[li][lj] += v;
                    } else {
                        k.lower_mut(nj)[li][lj] += v;
                    }
                }
            }
        }
    }
    // A bearing on support nodes acts on the shaft with their eliminated stiffness and passes
    // on their weight (exact: the support nodes' equilibrium is linear and solved in closed
    // form).
    let seen: Vec<(usize, Mat2, [f64; 2])> = (0..rotor.bearings().len())
        .map(|i| {
            let (k, p) = bearing_as_seen(rotor, i, g, speed);
            (rotor.bearings()[i].node, k, p)
        })
        .collect();
    for (node, _, p) in &seen {
        f[N * node] += p[0];
        f[N * node + 2] += p[1];
    }
    let bearing_stiffness: Vec<(usize, Mat2)> = seen.iter().map(|(n, k, _)| (*n, *k)).collect();
    for (node, kb) in &bearing_stiffness {
        let d = k.diag_mut(*node);
        for (i, row) in kb.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                d[2 * i][2 * j] += Complex64::new(*v, 0.0);
            }
        }
    }
    for n in 0..nodes {
        for local in 0..N {
            if is_fixed(rotor, n, local) {
                k.eliminate_dof(n, local);
                f[N * n + local] = 0.0;
            }
        }
    }
    // Jacobi scaling: translations and slopes differ in stiffness by l^2.
    let scale: Vec<f64> = (0..N * nodes)
        .map(|i| {
            let d = k.get(i, i).re.abs();
            if d > 0.0 && d.is_finite() {
                1.0 / d.sqrt()
            } else {
                1.0
            }
        })
        .collect();
    let mut ks = k.clone();
    ks.scale_symmetric(&scale);
    let mut lu = BandLu::new::<N>(nodes);
    lu.factor(&ks).map_err(|source| match source {
        LuError::Singular { dof, .. } => StaticError::NotHeld {
            node: dof / N,
            source,
        },
        LuError::NonFinite => StaticError::Unverified {
            residual: f64::INFINITY,
        },
    })?;
    let solve = |rhs: &[f64]| -> Vec<f64> {
        let mut b: Vec<Complex64> = rhs
            .iter()
            .zip(&scale)
            .map(|(r, s)| Complex64::new(r * s, 0.0))
            .collect();
        lu.solve_in_place(&mut b);
        b.iter().zip(&scale).map(|(x, s)| x.re * s).collect()
    };
    let residual_of = |q: &[f64]| -> Vec<f64> {
        let qc: Vec<Complex64> = q.iter().map(|&v| Complex64::new(v, 0.0)).collect();
        let mut kq = vec![Complex64::new(0.0, 0.0); qc.len()];
        k.mul_vec(&qc, &mut kq);
        f.iter().zip(&kq).map(|(a, b)| a - b.re).collect()
    };
    let mut q = solve(&f);
    for _ in 0..2 {
        let r = residual_of(&q);
        let dq = solve(&r);
        q.iter_mut().zip(&dq).for_each(|(a, b)| *a += b);
    }
    let inf = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let r = residual_of(&q);
    let k_norm = k.inf_norm_cabs1();
    let residual = inf(&r) / (k_norm * inf(&q) + inf(&f)).max(f64::MIN_POSITIVE);
    if residual.is_nan() || residual > MAX_RESIDUAL || q.iter().any(|v| !v.is_finite()) {
        return Err(StaticError::Unverified { residual });
    }

    // Reactions: a bearing pushes with -K_b q; a rigid support with what balances the node
    // (the elastic forces of the unreduced matrix minus the applied loads), bearings aside.
    let node_q = |n: usize| [q[N * n], q[N * n + 1], q[N * n + 2], q[N * n + 3]];
    let mut reactions = Vec::new();
    for (node, kb, p) in &seen {
        let d = node_q(*node);
        let fx = p[0] - (kb[0][0] * d[0] + kb[0][1] * d[2]);
        let fy = p[1] - (kb[1][0] * d[0] + kb[1][1] * d[2]);
        reactions.push((*node, [fx, 0.0, fy, 0.0]));
    }
    for s in rotor.supports() {
        let n = s.node;
        let mut load = [0.0; 4];
        for (local, out) in load.iter_mut().enumerate() {
            if !is_fixed(rotor, n, local) {
                continue;
            }
            // Elastic forces at this DOF from the element ends that meet at the node.
            let mut elastic = 0.0;
            let plane = if local < 2 { 0 } else { 2 };
            let k_local = local - plane;
            if n > 0 {
                let el = &elements[n - 1];
                let d = element_dofs(&q, n - 1, plane);
                elastic += el.end_loads(d, el.rho_a * g[plane / 2])[2 + k_local];
            }
            if n < elements.len() {
                let el = &elements[n];
                let d = element_dofs(&q, n, plane);
                elastic += el.end_loads(d, el.rho_a * g[plane / 2])[k_local];
            }
            let applied = if k_local == 0 {
                weights[n][plane / 2]
            } else {
                0.0
            };
            *out = elastic - applied;
        }
        reactions.push((n, load));
    }
    reactions.sort_by_key(|r| r.0);
    Ok(StaticSolution {
        nodes: (0..nodes).map(node_q).collect(),
        reactions,
    })
}

/// The end displacements `(v0, psi0, v1, psi1)` of element `e` in `plane` (0: x, 2: y) from
/// the global solution `q` of `(X, a, Y, b)` a node.
pub(crate) fn element_dofs(q: &[f64], e: usize, plane: usize) -> [f64; 4] {
    let n = PLANE_DOFS;
    [
        q[n * e + plane],
        q[n * e + plane + 1],
        q[n * (e + 1) + plane],
        q[n * (e + 1) + plane + 1],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn element() -> StaticElement {
        StaticElement {
            l: 0.7,
            ej: 3.2e4,
            c: 2.0e-8,
            rho_a: 2.4,
        }
    }

    #[test]
    fn the_field_reproduces_the_end_displacements_and_loads() {
        let el = element();
        let d = [1e-4, -3e-4, -2e-4, 5e-4];
        let q = -23.0;
        let f = el.end_loads(d, q);
        let at0 = el.field(d, q, 0.0);
        let at1 = el.field(d, q, el.l);
        let tol = 1e-12;
        assert!((at1.deflection - d[2]).abs() < tol * 1e-3, "{at1:?}");
        assert!((at1.slope - d[3]).abs() < tol * 1e-3, "{at1:?}");
        assert!((at0.deflection - d[0]).abs() < tol * 1e-3);
        // At the right end the element is loaded by Q(l) = -V(l) and M(l).
        assert!(
            (at1.shear + f[2]).abs() < tol * f[2].abs().max(1.0),
            "{at1:?} {f:?}"
        );
        assert!(
            (at1.moment - f[3]).abs() < tol * f[3].abs().max(1.0),
            "{at1:?} {f:?}"
        );
    }

    #[test]
    fn the_field_solves_the_timoshenko_equations() {
        // v' = psi - c V and EJ psi' = M, by central differences of the polynomial field.
        let el = element();
        let (d, q) = ([2e-4, 1e-4, -1e-4, 3e-4], 17.0);
        let (s, h) = (0.31, 1e-5);
        let (a, b, m) = (
            el.field(d, q, s - h),
            el.field(d, q, s + h),
            el.field(d, q, s),
        );
        let dv = (b.deflection - a.deflection) / (2.0 * h);
        let dpsi = (b.slope - a.slope) / (2.0 * h);
        assert!((dv - (m.slope - el.c * m.shear)).abs() < 1e-9, "{dv}");
        assert!((el.ej * dpsi - m.moment).abs() < 1e-6 * m.moment.abs().max(1.0));
        assert!(((b.moment - a.moment) / (2.0 * h) - m.shear).abs() < 1e-6);
        assert!(((b.shear - a.shear) / (2.0 * h) - q).abs() < 1e-6);
    }
}
