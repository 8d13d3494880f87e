//! The real-plane dynamic stiffness in forward/backward whirl coordinates.
//!
//! With `X = f + g`, `Y = -i f + i g` for every DOF pair `(X, Y)` and `(a, b)` of a node, i.e.
//! `q_plane = T q'` with `T = [[1, 1], [-i, i]]`, `T^-1 = 1/2 [[1, i], [1, -i]]`, the Eq. 31
//! element `[[Kxx, Kxy], [Kyx, Kyy]]` (`Kxx = Kyy = (Kf + Kb)/2`, `Kxy = -Kyx = i (Kf - Kb)/2`)
//! becomes `T^-1 K T = diag(Kf, Kb)`, and so do the (isotropic) disks. `f` is the forward
//! circular component `Zf = (X + iY)/2` and `g = conj(Zb)` the conjugate of the backward one.
//! A bearing `B = [[bxx, bxy], [byx, byy]]` on the translations becomes
//! `1/2 [[bxx + byy - i (bxy - byx), bxx - byy + i (bxy + byx)],
//!       [bxx - byy - i (bxy + byx), bxx + byy + i (bxy - byx)]]`:
//! only anisotropic bearings couple `f` and `g`, at their translational DOF. So the global
//! matrix `K' = T^-1 K T` is two block-tridiagonal chains with 2x2 blocks (`A_f` from `Kf`,
//! `A_b` from `Kb`; the element blocks between nodes are real) plus a coupling of rank at
//! most two an anisotropic bearing.

use super::assemble::is_fixed;
use super::distinct_elements::ElementCache;
use super::lumped;
use super::PlaneForm;
use crate::model::{Rotor, SupportKind};
use num_complex::Complex64;

/// A 2x2 complex block (`[row][col]`), DOFs `(translation, slope)` of one circular component.
pub type Block2 = [[Complex64; 2]; 2];
/// A 2x2 real block.
pub type RealBlock2 = [[f64; 2]; 2];

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// One circular component's block-tridiagonal matrix: complex diagonal blocks (bearing
/// damping) and real element blocks between nodes. Global DOF `2 node + local`.
#[derive(Debug, Clone, PartialEq)]
pub struct WhirlChain {
    pub(crate) diag: Vec<Block2>,
    /// Block (node `e`, node `e + 1`).
    pub(crate) upper: Vec<RealBlock2>,
    /// Block (node `e + 1`, node `e`).
    pub(crate) lower: Vec<RealBlock2>,
}

impl WhirlChain {
    fn zeros(nodes: usize) -> Self {
        let nodes = nodes.max(1);
        WhirlChain {
            diag: vec![[[ZERO; 2]; 2]; nodes],
            upper: vec![[[0.0; 2]; 2]; nodes - 1],
            lower: vec![[[0.0; 2]; 2]; nodes - 1],
        }
    }

    /// Number of nodes.
    pub fn nodes(&self) -> usize {
        self.diag.len()
    }

    /// Fills the chain with the element matrices `k(e)` (4x4, DOFs `(Z0, Psi0, Z1, Psi1)`).
    #[inline]
    fn fill<'a>(&mut self, k: impl Fn(usize) -> &'a [[f64; 4]; 4]) {
        let n = self.diag.len();
        let re = |v: f64| Complex64::new(v, 0.0);
        if n == 1 {
            self.diag[0] = [[ZERO; 2]; 2];
            return;
        }
        let k0 = k(0);
        self.diag[0] = [[re(k0[0][0]), re(k0[0][1])], [re(k0[1][0]), re(k0[1][1])]];
        for e in 0..n - 1 {
            let ke = k(e);
            self.upper[e] = [[ke[0][2], ke[0][3]], [ke[1][2], ke[1][3]]];
            self.lower[e] = [[ke[2][0], ke[2][1]], [ke[3][0], ke[3][1]]];
            let mut d = [[ke[2][2], ke[2][3]], [ke[3][2], ke[3][3]]];
            if e + 2 < n {
                let kn = k(e + 1);
                d[0][0] += kn[0][0];
                d[0][1] += kn[0][1];
                d[1][0] += kn[1][0];
                d[1][1] += kn[1][1];
            }
            self.diag[e + 1] = [[re(d[0][0]), re(d[0][1])], [re(d[1][0]), re(d[1][1])]];
        }
    }

    /// Makes `local` of `node` a prescribed (zero) DOF: identity row and column.
    fn eliminate_dof(&mut self, node: usize, local: usize) {
        let n = self.diag.len();
        for j in 0..2 {
            self.diag[node][local][j] = ZERO;
            self.diag[node][j][local] = ZERO;
        }
        if node + 1 < n {
            for j in 0..2 {
                self.upper[node][local][j] = 0.0;
                self.lower[node][j][local] = 0.0;
            }
        }
        if node > 0 {
            for j in 0..2 {
                self.lower[node - 1][local][j] = 0.0;
                self.upper[node - 1][j][local] = 0.0;
            }
        }
        self.diag[node][local][local] = Complex64::new(1.0, 0.0);
    }

    /// `y = A x` for this chain alone (flat vectors of length `2 nodes`).
    #[cfg(test)]
    fn mul_vec(&self, x: &[Complex64], y: &mut [Complex64]) {
        let n = self.diag.len();
        for i in 0..n {
            let d = &self.diag[i];
            let (x0, x1) = (x[2 * i], x[2 * i + 1]);
            let mut s0 = d[0][0] * x0 + d[0][1] * x1;
            let mut s1 = d[1][0] * x0 + d[1][1] * x1;
            if i + 1 < n {
                let u = &self.upper[i];
                let (a, b) = (x[2 * i + 2], x[2 * i + 3]);
                s0 += a * u[0][0] + b * u[0][1];
                s1 += a * u[1][0] + b * u[1][1];
            }
            if i > 0 {
                let l = &self.lower[i - 1];
                let (a, b) = (x[2 * i - 2], x[2 * i - 1]);
                s0 += a * l[0][0] + b * l[0][1];
                s1 += a * l[1][0] + b * l[1][1];
            }
            y[2 * i] = s0;
            y[2 * i + 1] = s1;
        }
    }
}

/// [`WhirlChain::fill`] of both chains at once from the forward and backward matrices of
/// `cache`, in one pass over the elements (each element's pair looked up once, the next one
/// carried on): the same entries.
#[inline]
fn fill_pair(f: &mut WhirlChain, b: &mut WhirlChain, cache: &ElementCache) {
    let n = f.diag.len();
    let re = |v: f64| Complex64::new(v, 0.0);
    let top_left = |k: &[[f64; 4]; 4]| [[k[0][0], k[0][1]], [k[1][0], k[1][1]]];
    let diag = |d: [[f64; 2]; 2]| [[re(d[0][0]), re(d[0][1])], [re(d[1][0]), re(d[1][1])]];
    if n == 1 {
        f.diag[0] = [[ZERO; 2]; 2];
        b.diag[0] = [[ZERO; 2]; 2];
        return;
    }
    let (mut kf, mut kb) = (cache.forward(0), cache.backward(0));
    f.diag[0] = diag(top_left(kf));
    b.diag[0] = diag(top_left(kb));
    let (fu, fl, fd) = (&mut f.upper, &mut f.lower, &mut f.diag[1..]);
    let (bu, bl, bd) = (&mut b.upper, &mut b.lower, &mut b.diag[1..]);
    let blocks = fu.iter_mut().zip(fl.iter_mut()).zip(fd.iter_mut());
    let blocks = blocks.zip(bu.iter_mut().zip(bl.iter_mut()).zip(bd.iter_mut()));
    for (e, (((fu, fl), fd), ((bu, bl), bd))) in blocks.enumerate() {
        let mut df = [[kf[2][2], kf[2][3]], [kf[3][2], kf[3][3]]];
        let mut db = [[kb[2][2], kb[2][3]], [kb[3][2], kb[3][3]]];
        *fu = [[kf[0][2], kf[0][3]], [kf[1][2], kf[1][3]]];
        *fl = [[kf[2][0], kf[2][1]], [kf[3][0], kf[3][1]]];
        *bu = [[kb[0][2], kb[0][3]], [kb[1][2], kb[1][3]]];
        *bl = [[kb[2][0], kb[2][1]], [kb[3][0], kb[3][1]]];
        if e + 2 < n {
            (kf, kb) = (cache.forward(e + 1), cache.backward(e + 1));
            let (nf, nb) = (top_left(kf), top_left(kb));
            for r in 0..2 {
                for c in 0..2 {
                    df[r][c] += nf[r][c];
                    db[r][c] += nb[r][c];
                }
            }
        }
        *fd = diag(df);
        *bd = diag(db);
    }
}

/// The f-g coupling of one node carrying anisotropic bearings (at its translational DOF).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WhirlCoupling {
    /// The node.
    pub node: usize,
    /// Entry (row `f`, column `g`) `(bxx - byy + i (bxy + byx))/2` \[N/m\].
    pub fg: Complex64,
    /// Entry (row `g`, column `f`) `(bxx - byy - i (bxy + byx))/2` \[N/m\].
    pub gf: Complex64,
}

/// The real-plane dynamic stiffness in forward/backward coordinates, `K' = T^-1 K T` (module
/// doc): the forward chain `A_f`, the backward chain `A_b` and the couplings of the nodes
/// with anisotropic bearings.
#[derive(Debug, Clone, PartialEq)]
pub struct CircularStiffness {
    /// `A_f`, from the forward element matrices `Kf`.
    pub(crate) forward: WhirlChain,
    /// `A_b`, from the backward element matrices `Kb`.
    pub(crate) backward: WhirlChain,
    /// One entry a node with anisotropic bearings whose translation is free, in increasing
    /// node order.
    pub(crate) couplings: Vec<WhirlCoupling>,
    /// The coupling slot of every bearing (`None`: isotropic, or on a fixed translation).
    slot_of_bearing: Vec<Option<usize>>,
    /// The coupling slot of every point mass (`None`: isotropic, or on a fixed translation).
    slot_of_point_mass: Vec<Option<usize>>,
}

impl CircularStiffness {
    /// Storage for `rotor` (allocates; the set of coupled nodes is fixed here, in increasing
    /// node order: the solver's elimination runs along the shaft).
    pub fn new(rotor: &Rotor) -> Self {
        let nodes = rotor.node_count();
        let coupled = |b: &crate::model::Bearing| {
            !rotor.bearing_is_isotropic(b) && !is_fixed::<4, PlaneForm>(rotor, b.node, 0)
        };
        let mass_coupled = |p: &crate::model::PointMass| {
            !p.is_isotropic() && !is_fixed::<4, PlaneForm>(rotor, p.node, 0)
        };
        let mut at: Vec<usize> = rotor
            .bearings
            .iter()
            .filter(|b| coupled(b))
            .map(|b| b.node)
            .chain(
                rotor
                    .point_masses
                    .iter()
                    .filter(|p| mass_coupled(p))
                    .map(|p| p.node),
            )
            .collect();
        at.sort_unstable();
        at.dedup();
        let couplings = at
            .iter()
            .map(|&node| WhirlCoupling {
                node,
                fg: ZERO,
                gf: ZERO,
            })
            .collect();
        let slot_of_bearing = rotor
            .bearings
            .iter()
            .map(|b| {
                if coupled(b) {
                    at.binary_search(&b.node).ok()
                } else {
                    None
                }
            })
            .collect();
        let slot_of_point_mass = rotor
            .point_masses
            .iter()
            .map(|p| {
                if mass_coupled(p) {
                    at.binary_search(&p.node).ok()
                } else {
                    None
                }
            })
            .collect();
        CircularStiffness {
            forward: WhirlChain::zeros(nodes),
            backward: WhirlChain::zeros(nodes),
            couplings,
            slot_of_bearing,
            slot_of_point_mass,
        }
    }

    /// Number of nodes.
    pub fn nodes(&self) -> usize {
        self.forward.nodes()
    }

    /// Number of coupled nodes (anisotropic bearings on free translations).
    pub fn coupled_nodes(&self) -> usize {
        self.couplings.len()
    }

    /// Assembles `K'` at whirl `lambda` [rad/s] and spin `omega` [rad/s] from `cache`, which
    /// must have been evaluated in the real-plane form at the same speeds
    /// (`ElementCache::evaluate_plane`) for the rotor this storage was made for (validated by
    /// the caller). Off the bearing nodes the diagonal blocks come out exactly real (element
    /// blocks, disks, supports): the response solver relies on it. Does not allocate.
    #[inline]
    pub(crate) fn assemble(
        &mut self,
        rotor: &Rotor,
        lambda: f64,
        omega: f64,
        cache: &ElementCache,
    ) {
        fill_pair(&mut self.forward, &mut self.backward, cache);
        let i = Complex64::i();
        for d in &rotor.disks {
            let m = -d.mass * lambda * lambda;
            let j = -d.jd * lambda * lambda;
            let g = d.ip * omega * lambda;
            let (f, b) = (
                &mut self.forward.diag[d.node],
                &mut self.backward.diag[d.node],
            );
            f[0][0] += m;
            b[0][0] += m;
            f[1][1] += j + g;
            b[1][1] += j - g;
        }
        for c in &mut self.couplings {
            c.fg = ZERO;
            c.gf = ZERO;
        }
        let mut add = |node: usize, slot: Option<usize>, m: [[Complex64; 2]; 2]| {
            let [[bxx, bxy], [byx, byy]] = m;
            let (sum, skew) = (bxx + byy, i * (bxy - byx));
            self.forward.diag[node][0][0] += 0.5 * (sum - skew);
            self.backward.diag[node][0][0] += 0.5 * (sum + skew);
            if let Some(s) = slot {
                let (dif, sym) = (bxx - byy, i * (bxy + byx));
                self.couplings[s].fg += 0.5 * (dif + sym);
                self.couplings[s].gf += 0.5 * (dif - sym);
            }
        };
        for (br, slot) in rotor.bearings.iter().zip(&self.slot_of_bearing) {
            if br.support.is_some() {
                let m = lumped::bearing_matrix(rotor, br, Complex64::new(lambda, 0.0), omega);
                add(br.node, *slot, m);
                continue;
            }
            let c = br.at_whirl(omega, lambda);
            let bxx = Complex64::new(c.kxx, lambda * c.cxx);
            let bxy = Complex64::new(c.kxy, lambda * c.cxy);
            let byx = Complex64::new(c.kyx, lambda * c.cyx);
            let byy = Complex64::new(c.kyy, lambda * c.cyy);
            add(br.node, *slot, [[bxx, bxy], [byx, byy]]);
        }
        for (p, slot) in rotor.point_masses.iter().zip(&self.slot_of_point_mass) {
            let m = lumped::point_mass_matrix(p.mass_x, p.mass_y, Complex64::new(lambda, 0.0));
            add(p.node, *slot, m);
        }
        // A pinned support fixes X and Y, i.e. f and g of the translation; a clamp all four.
        for s in &rotor.supports {
            let locals: &[usize] = match s.kind {
                SupportKind::Pinned => &[0],
                SupportKind::Clamped => &[0, 1],
            };
            for &l in locals {
                self.forward.eliminate_dof(s.node, l);
                self.backward.eliminate_dof(s.node, l);
            }
        }
    }

    /// Assembles the forward chain alone at whirl `lambda` [rad/s] and spin `omega` [rad/s]
    /// from `cache` evaluated in the COMPLEX form there (forward matrices only): for a rotor
    /// with isotropic bearings this is exactly the complex-form matrix (DOFs `(Z, Psi)`), since
    /// an isotropic bearing's forward entry is `(kxx - i kxy) + i lambda (cxx - i cxy)`.
    /// Does not allocate.
    #[inline]
    pub(crate) fn assemble_forward(
        &mut self,
        rotor: &Rotor,
        lambda: f64,
        omega: f64,
        cache: &ElementCache,
    ) {
        self.forward.fill(|e| cache.forward(e));
        let i = Complex64::i();
        for d in &rotor.disks {
            let f = &mut self.forward.diag[d.node];
            f[0][0] += -d.mass * lambda * lambda;
            f[1][1] += -d.jd * lambda * lambda + d.ip * omega * lambda;
        }
        for br in &rotor.bearings {
            if br.support.is_some() {
                let m = lumped::bearing_matrix(rotor, br, Complex64::new(lambda, 0.0), omega);
                self.forward.diag[br.node][0][0] +=
                    0.5 * ((m[0][0] + m[1][1]) - i * (m[0][1] - m[1][0]));
                continue;
            }
            let c = br.at_whirl(omega, lambda);
            let bxx = Complex64::new(c.kxx, lambda * c.cxx);
            let bxy = Complex64::new(c.kxy, lambda * c.cxy);
            let byx = Complex64::new(c.kyx, lambda * c.cyx);
            let byy = Complex64::new(c.kyy, lambda * c.cyy);
            self.forward.diag[br.node][0][0] += 0.5 * ((bxx + byy) - i * (bxy - byx));
        }
        for p in &rotor.point_masses {
            self.forward.diag[p.node][0][0] += -0.5 * (p.mass_x + p.mass_y) * lambda * lambda;
        }
        for s in &rotor.supports {
            let locals: &[usize] = match s.kind {
                SupportKind::Pinned => &[0],
                SupportKind::Clamped => &[0, 1],
            };
            for &l in locals {
                self.forward.eliminate_dof(s.node, l);
            }
        }
    }

    /// The forward chain's residual `r = load - A_f q` and, in the same pass, its own
    /// `||A_f||_inf` with `|re| + |im|` entries (returned): the complex form's norm.
    #[inline]
    pub(crate) fn forward_residual(
        &self,
        load: &[Complex64],
        q: &[Complex64],
        r: &mut [Complex64],
    ) -> f64 {
        let f = &self.forward;
        let n = f.diag.len();
        let mut best = 0.0f64;
        for i in 0..n {
            let d = &f.diag[i];
            let (x0, x1) = (q[2 * i], q[2 * i + 1]);
            let mut s = [d[0][0] * x0 + d[0][1] * x1, d[1][0] * x0 + d[1][1] * x1];
            let mut row = [0.0f64; 2];
            for (rr, dr) in row.iter_mut().zip(d) {
                *rr = dr[0].re.abs() + dr[0].im.abs() + dr[1].re.abs() + dr[1].im.abs();
            }
            if i + 1 < n {
                let u = &f.upper[i];
                let (x0, x1) = (q[2 * i + 2], q[2 * i + 3]);
                for r in 0..2 {
                    s[r] += x0 * u[r][0] + x1 * u[r][1];
                    row[r] += u[r][0].abs() + u[r][1].abs();
                }
            }
            if i > 0 {
                let l = &f.lower[i - 1];
                let (x0, x1) = (q[2 * i - 2], q[2 * i - 1]);
                for r in 0..2 {
                    s[r] += x0 * l[r][0] + x1 * l[r][1];
                    row[r] += l[r][0].abs() + l[r][1].abs();
                }
            }
            r[2 * i] = load[2 * i] - s[0];
            r[2 * i + 1] = load[2 * i + 1] - s[1];
            let m = row[0].max(row[1]);
            if m > best {
                best = m;
            }
        }
        best
    }

    /// `(yf, yb) = K' (xf, xb)` (flat vectors of length `2 nodes` each).
    #[cfg(test)]
    pub(crate) fn mul_vec(
        &self,
        xf: &[Complex64],
        xb: &[Complex64],
        yf: &mut [Complex64],
        yb: &mut [Complex64],
    ) {
        self.forward.mul_vec(xf, yf);
        self.backward.mul_vec(xb, yb);
        for c in &self.couplings {
            yf[2 * c.node] += c.fg * xb[2 * c.node];
            yb[2 * c.node] += c.gf * xf[2 * c.node];
        }
    }

    /// The plane rows of the coupled translations (the bearing's `fg`, `gf` enter them), for
    /// the infinity norm; no smaller than the uncoupled sums of the same rows.
    pub(crate) fn coupled_rows_norm(&self) -> f64 {
        let cabs1 = |z: Complex64| z.re.abs() + z.im.abs();
        let (f, b) = (&self.forward, &self.backward);
        let n = f.diag.len();
        let mut best = 0.0f64;
        for c in &self.couplings {
            let i = c.node;
            let (a, bb) = (f.diag[i][0][0], b.diag[i][0][0]);
            let mut off = 0.0;
            for col in 0..2 {
                if i + 1 < n {
                    off += f.upper[i][0][col].abs().max(b.upper[i][0][col].abs());
                }
                if i > 0 {
                    off += f.lower[i - 1][0][col]
                        .abs()
                        .max(b.lower[i - 1][0][col].abs());
                }
            }
            let (a1, b1) = (f.diag[i][0][1], b.diag[i][0][1]);
            off += 0.5 * (cabs1(a1 + b1) + cabs1(a1 - b1));
            let (sum, dif) = (a + bb, a - bb);
            let (p, m) = (c.fg + c.gf, c.gf - c.fg);
            let row_x = 0.5 * (cabs1(sum + p) + cabs1(dif + m));
            let row_y = 0.5 * (cabs1(dif - m) + cabs1(sum - p));
            best = best.max(off + row_x).max(off + row_y);
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assembly::{assemble_plane, BlockTridiagonal};
    use crate::kernels;
    use crate::model::*;

    fn t_inv(x: Complex64, y: Complex64) -> (Complex64, Complex64) {
        let i = Complex64::i();
        ((x + i * y) * 0.5, (x - i * y) * 0.5)
    }

    /// `T^-1 K8 T = diag(Kf, Kb)` for the generated Eq. 31 kernel, entry by entry.
    #[test]
    fn the_eq31_element_splits_into_forward_and_backward() {
        let m = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
        let el = ShaftElement::new(0.3, 0.05, 0.01, m, None, BeamTheory::Timoshenko).unwrap();
        let (lambda, omega) = (900.0, 700.0);
        let k8 = kernels::k8(el.theory, &el.section_constants(), lambda, omega);
        let kf = el.forward(lambda, omega);
        let kb = el.backward(lambda, omega);
        let i = Complex64::i();
        // Kernel DOFs (X0, a0, X1, a1, Y0, b0, Y1, b1): X-like p and its Y partner p + 4.
        for c in 0..4 {
            // Column of K8 T for unit f at c: X = 1, Y = -i; for unit g: X = 1, Y = i.
            for (unit_y, half) in [(-i, &kf), (i, &kb)] {
                for r in 0..4 {
                    let kx = k8[r][c] + k8[r][c + 4] * unit_y;
                    let ky = k8[r + 4][c] + k8[r + 4][c + 4] * unit_y;
                    let (f, g) = t_inv(kx, ky);
                    let (want_f, want_g) = if unit_y == -i {
                        (half[r][c], 0.0)
                    } else {
                        (0.0, half[r][c])
                    };
                    let tol = 1e-14 * (1.0 + kf[r][c].abs().max(kb[r][c].abs()));
                    assert!((f - want_f).norm() < tol, "{r} {c}: {f} vs {want_f}");
                    assert!((g - want_g).norm() < tol, "{r} {c}: {g} vs {want_g}");
                }
            }
        }
    }

    fn anisotropic_rotor() -> Rotor {
        let m = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
        let el = |l| ShaftElement::new(l, 0.05, 0.0, m, None, BeamTheory::Timoshenko).unwrap();
        let c = BearingCoefficients {
            kxx: 1e7,
            kxy: -2e6,
            kyx: 3e6,
            kyy: 5e6,
            cxx: 1e3,
            cxy: 40.0,
            cyx: -70.0,
            cyy: 2e3,
        };
        let iso = BearingCoefficients {
            kxx: 2e7,
            kyy: 2e7,
            cxx: 10.0,
            cyy: 10.0,
            ..Default::default()
        };
        Rotor::new(
            "split",
            vec![el(0.2), el(0.3), el(0.2), el(0.25)],
            vec![Disk::new(2, 5.0, 0.02, 0.04).unwrap()],
            vec![
                Bearing::constant(1, c).unwrap(),
                Bearing::constant(1, iso).unwrap(),
                Bearing::constant(4, c).unwrap(),
            ],
            vec![Support {
                node: 0,
                kind: SupportKind::Pinned,
            }],
            vec![],
        )
        .unwrap()
    }

    /// Both chains filled in one pass are the chains filled one by one.
    #[test]
    fn pair_fill_is_the_single_fill() {
        let rotor = anisotropic_rotor();
        let mut cache = ElementCache::new(&rotor);
        cache.evaluate_plane(800.0, 600.0).unwrap();
        let n = rotor.node_count();
        let (mut f, mut b) = (WhirlChain::zeros(n), WhirlChain::zeros(n));
        fill_pair(&mut f, &mut b, &cache);
        let (mut f1, mut b1) = (WhirlChain::zeros(n), WhirlChain::zeros(n));
        f1.fill(|e| cache.forward(e));
        b1.fill(|e| cache.backward(e));
        assert_eq!((f, b), (f1, b1));
    }

    /// `T K' T^-1` is the assembled plane matrix.
    #[test]
    fn circular_matrix_is_the_plane_matrix_in_circular_coordinates() {
        let rotor = anisotropic_rotor();
        let (lambda, omega) = (1300.0, 1300.0);
        let mut cache = ElementCache::new(&rotor);
        cache.evaluate_plane(lambda, omega).unwrap();
        let mut s = CircularStiffness::new(&rotor);
        assert_eq!(s.coupled_nodes(), 2);
        s.assemble(&rotor, lambda, omega, &cache);
        let n = rotor.node_count();
        let mut k = BlockTridiagonal::<4>::zeros(n);
        assemble_plane(&rotor, lambda, omega, &mut k).unwrap();
        let i = Complex64::i();
        // Every unit vector of the plane, mapped through T^-1, K', T.
        let mut worst = 0.0f64;
        for col in 0..4 * n {
            let mut e = vec![ZERO; 4 * n];
            e[col] = Complex64::new(1.0, 0.0);
            let (mut xf, mut xb) = (vec![ZERO; 2 * n], vec![ZERO; 2 * n]);
            for node in 0..n {
                for d in 0..2 {
                    let (f, g) = t_inv(e[4 * node + d], e[4 * node + d + 2]);
                    xf[2 * node + d] = f;
                    xb[2 * node + d] = g;
                }
            }
            let (mut yf, mut yb) = (vec![ZERO; 2 * n], vec![ZERO; 2 * n]);
            s.mul_vec(&xf, &xb, &mut yf, &mut yb);
            let mut want = vec![ZERO; 4 * n];
            k.mul_vec(&e, &mut want);
            for node in 0..n {
                for d in 0..2 {
                    let (f, g) = (yf[2 * node + d], yb[2 * node + d]);
                    let (x, y) = (f + g, -i * f + i * g);
                    worst = worst
                        .max((x - want[4 * node + d]).norm())
                        .max((y - want[4 * node + d + 2]).norm());
                }
            }
        }
        let scale = k.inf_norm_cabs1();
        assert!(worst < 1e-14 * scale, "{worst:e} vs {scale:e}");
    }
}
