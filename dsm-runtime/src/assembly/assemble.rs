//! Assembly of the global dynamic stiffness matrix of a rotor (docs/theory.md sections 4 and 5).

use super::block_tridiagonal::{Block, BlockTridiagonal};
use super::distinct_elements::ElementCache;
use super::error::AssemblyError;
use super::lumped;
use crate::kernels;
use crate::model::{Rotor, SupportKind};
use num_complex::Complex64;

/// DOFs a node in the complex (isotropic) form: `(Z, Psi)`, `Z = X + iY`, `Psi = a + ib`.
pub const COMPLEX_DOFS: usize = 2;
/// DOFs a node in the real-plane (anisotropic) form: `(X, a, Y, b)`.
pub const PLANE_DOFS: usize = 4;

/// Which formulation a global matrix uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Form {
    /// The 4x4 complex element form, 2 complex DOFs `(Z, Psi)` a node, for isotropic bearings.
    /// At whirl `lambda` it holds forward whirl only (`lambda < 0`: backward whirl).
    Complex,
    /// The 8x8 real-plane element form (Eq. 31), 4 DOFs `(X, a, Y, b)` a node, any bearings.
    RealPlane,
}

impl Form {
    /// The form a rotor needs: complex when every bearing is isotropic, real-plane otherwise.
    pub fn for_rotor(rotor: &Rotor) -> Form {
        if rotor.is_isotropic() {
            Form::Complex
        } else {
            Form::RealPlane
        }
    }

    /// Degrees of freedom a node.
    pub fn dofs_per_node(self) -> usize {
        match self {
            Form::Complex => COMPLEX_DOFS,
            Form::RealPlane => PLANE_DOFS,
        }
    }
}

/// The 4x4 kernel orders its DOFs `(Z0, Psi0, Z1, Psi1)`; nodes use `(Z, Psi)`.
const COMPLEX_MAP: [(usize, usize); 4] = [(0, 0), (0, 1), (1, 0), (1, 1)];

/// A formulation with `N` DOFs a node: how elements, disks, bearings and supports enter it.
///
/// Implemented for `N = 2` (complex form) and `N = 4` (real-plane form), so assembly and the
/// solvers are monomorphised for each block size.
pub trait Formulation<const N: usize> {
    /// Node-local DOFs fixed by a pinned support (the displacements).
    const PINNED: &'static [usize];
}

/// Marker type of the complex form.
#[derive(Debug, Clone, Copy)]
pub struct ComplexForm;
/// Marker type of the real-plane form.
#[derive(Debug, Clone, Copy)]
pub struct PlaneForm;

impl Formulation<2> for ComplexForm {
    const PINNED: &'static [usize] = &[0];
}

impl Formulation<4> for PlaneForm {
    const PINNED: &'static [usize] = &[0, 2];
}

/// Adds an element matrix `k` (local DOFs through `map`) between nodes `e` and `e + 1`.
fn scatter<const N: usize, const M: usize>(
    a: &mut BlockTridiagonal<N>,
    e: usize,
    map: &[(usize, usize); M],
    entry: impl Fn(usize, usize) -> Complex64,
) {
    for (p, &(np, ip)) in map.iter().enumerate() {
        for (q, &(nq, iq)) in map.iter().enumerate() {
            let v = entry(p, q);
            let block: &mut Block<N> = match (np, nq) {
                (0, 0) => a.diag_mut(e),
                (1, 1) => a.diag_mut(e + 1),
                (0, _) => a.upper_mut(e),
                _ => a.lower_mut(e),
            };
            block[ip][iq] += v;
        }
    }
}

/// Assembles the complex-form (2 DOFs a node) matrix at whirl `lambda` [rad/s] and spin
/// `omega` [rad/s] into `a`, which must have `rotor.node_count()` nodes. Does not allocate.
///
/// The caller decides whether the complex form is valid (isotropic bearings): anisotropic
/// bearing terms are reduced to their isotropic part `k = kxx - i kxy`, `c = cxx - i cxy`, so
/// use [`Form::for_rotor`].
pub fn assemble_complex(
    rotor: &Rotor,
    lambda: f64,
    omega: f64,
    a: &mut BlockTridiagonal<2>,
) -> Result<(), AssemblyError> {
    check_args(rotor, lambda, omega, a.nodes())?;
    a.set_zero();
    for (e, el) in rotor.elements.iter().enumerate() {
        let k = el.forward(lambda, omega);
        if k.iter().flatten().any(|v| !v.is_finite()) {
            return Err(AssemblyError::NonFiniteElement {
                element: e,
                lambda,
                omega,
            });
        }
        scatter_complex(a, e, &k);
    }
    point_terms_complex(rotor, lambda, omega, a);
    Ok(())
}

/// As [`assemble_complex`], with one kernel call a distinct element (`cache` made by
/// [`ElementCache::new`] for `rotor`). Does not allocate.
pub fn assemble_complex_cached(
    rotor: &Rotor,
    lambda: f64,
    omega: f64,
    cache: &mut ElementCache,
    a: &mut BlockTridiagonal<2>,
) -> Result<(), AssemblyError> {
    check_args(rotor, lambda, omega, a.nodes())?;
    check_cache(rotor, cache)?;
    cache.evaluate_complex(lambda, omega)?;
    a.set_zero();
    for e in 0..rotor.elements.len() {
        scatter_complex(a, e, cache.forward(e));
    }
    point_terms_complex(rotor, lambda, omega, a);
    Ok(())
}

fn scatter_complex(a: &mut BlockTridiagonal<2>, e: usize, k: &kernels::ElementMatrix4) {
    scatter(a, e, &COMPLEX_MAP, |p, q| Complex64::new(k[p][q], 0.0));
}

/// Disks, bearings and supports of the complex form.
fn point_terms_complex(rotor: &Rotor, lambda: f64, omega: f64, a: &mut BlockTridiagonal<2>) {
    let i = Complex64::i();
    for d in &rotor.disks {
        let b = a.diag_mut(d.node);
        b[0][0] += -d.mass * lambda * lambda;
        b[1][1] += -d.jd * lambda * lambda + d.ip * omega * lambda;
    }
    for br in &rotor.bearings {
        if br.support.is_some() {
            let m = lumped::bearing_matrix(rotor, br, Complex64::new(lambda, 0.0), omega);
            a.diag_mut(br.node)[0][0] += lumped::complex_value(&m);
            continue;
        }
        let c = br.at_whirl(omega, lambda);
        let k = Complex64::new(c.kxx, -c.kxy);
        let damp = Complex64::new(c.cxx, -c.cxy);
        a.diag_mut(br.node)[0][0] += k + i * lambda * damp;
    }
    for p in &rotor.point_masses {
        a.diag_mut(p.node)[0][0] += -p.mass_x * lambda * lambda;
    }
    apply_supports::<2, ComplexForm>(rotor, a);
}

/// As [`assemble_complex_cached`] with `cache` already evaluated in the complex form at
/// `(lambda, omega)` and the rotor already validated (the response solver's fallback after
/// its forward-chain path, which evaluated the same cache). Does not allocate.
pub(crate) fn assemble_complex_from_evaluated(
    rotor: &Rotor,
    lambda: f64,
    omega: f64,
    cache: &ElementCache,
    a: &mut BlockTridiagonal<2>,
) {
    a.set_zero();
    for e in 0..rotor.elements.len() {
        scatter_complex(a, e, cache.forward(e));
    }
    point_terms_complex(rotor, lambda, omega, a);
}

/// Assembles the real-plane (4 DOFs `(X, a, Y, b)` a node) matrix at whirl `lambda` [rad/s]
/// and spin `omega` [rad/s] into `a`, which must have `rotor.node_count()` nodes. Valid for
/// any bearings. Does not allocate.
pub fn assemble_plane(
    rotor: &Rotor,
    lambda: f64,
    omega: f64,
    a: &mut BlockTridiagonal<4>,
) -> Result<(), AssemblyError> {
    check_args(rotor, lambda, omega, a.nodes())?;
    a.set_zero();
    for (e, el) in rotor.elements.iter().enumerate() {
        let k = el.anisotropic(lambda, omega);
        if k.iter()
            .flatten()
            .any(|v| !(v.re.is_finite() && v.im.is_finite()))
        {
            return Err(AssemblyError::NonFiniteElement {
                element: e,
                lambda,
                omega,
            });
        }
        scatter_plane(a, e, &k);
    }
    point_terms_plane(rotor, lambda, omega, a);
    Ok(())
}

/// As [`assemble_plane`], with one kernel call a distinct element (`cache` made by
/// [`ElementCache::new`] for `rotor`). Does not allocate.
pub fn assemble_plane_cached(
    rotor: &Rotor,
    lambda: f64,
    omega: f64,
    cache: &mut ElementCache,
    a: &mut BlockTridiagonal<4>,
) -> Result<(), AssemblyError> {
    check_args(rotor, lambda, omega, a.nodes())?;
    check_cache(rotor, cache)?;
    cache.evaluate_plane(lambda, omega)?;
    a.set_zero();
    for e in 0..rotor.elements.len() {
        scatter_plane_halves(a, e, cache.forward(e), cache.backward(e));
    }
    point_terms_plane(rotor, lambda, omega, a);
    Ok(())
}

/// As [`assemble_plane_cached`] with `cache` already evaluated in the real-plane form at
/// `(lambda, omega)` and the rotor already validated (the response solver's fallback after
/// its forward/backward path, which evaluated the same cache). Does not allocate.
pub(crate) fn assemble_plane_from_evaluated(
    rotor: &Rotor,
    lambda: f64,
    omega: f64,
    cache: &ElementCache,
    a: &mut BlockTridiagonal<4>,
) {
    a.set_zero();
    for e in 0..rotor.elements.len() {
        scatter_plane_halves(a, e, cache.forward(e), cache.backward(e));
    }
    point_terms_plane(rotor, lambda, omega, a);
}

/// The 8x8 kernel orders its DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`; nodes use `(X, a, Y, b)`:
/// the kernel rows of node-local DOFs 0..4 at the element's left and right node (direct
/// indices, so the scatter has no per-entry branch).
pub(crate) const PLANE_LEFT: [usize; 4] = [0, 1, 4, 5];
pub(crate) const PLANE_RIGHT: [usize; 4] = [2, 3, 6, 7];

/// Adds the 8x8 element matrix `k` of element `e` (real or complex whirl) to the plane form.
pub(crate) fn scatter_plane(a: &mut BlockTridiagonal<4>, e: usize, k: &kernels::ElementMatrix8) {
    let (l, r) = (PLANE_LEFT, PLANE_RIGHT);
    let d0 = a.diag_mut(e);
    for i in 0..4 {
        for j in 0..4 {
            d0[i][j] += k[l[i]][l[j]];
        }
    }
    let d1 = a.diag_mut(e + 1);
    for i in 0..4 {
        for j in 0..4 {
            d1[i][j] += k[r[i]][r[j]];
        }
    }
    let u = a.upper_mut(e);
    for i in 0..4 {
        for j in 0..4 {
            u[i][j] += k[l[i]][r[j]];
        }
    }
    let lo = a.lower_mut(e);
    for i in 0..4 {
        for j in 0..4 {
            lo[i][j] += k[r[i]][l[j]];
        }
    }
}

/// Adds the Eq. 31 matrix of element `e` straight from its forward and backward 4x4 halves
/// (what [`kernels::k8`] builds): between node-local DOFs `(X, a)` and `(Y, b)` of the
/// element's ends, `K_XX = K_YY = (Kf + Kb)/2` and `K_XY = -K_YX = i (Kf - Kb)/2`, with the same
/// roundings as the kernel so the sums are bit-identical to scattering `k8`.
fn scatter_plane_halves(
    a: &mut BlockTridiagonal<4>,
    e: usize,
    kf: &kernels::ElementMatrix4,
    kb: &kernels::ElementMatrix4,
) {
    // (row end, column end) of the four node blocks, as the kernel's 4x4 index offsets.
    let add = |block: &mut Block<4>, r0: usize, c0: usize| {
        for i in 0..2 {
            for j in 0..2 {
                let (f, b) = (kf[r0 + i][c0 + j], kb[r0 + i][c0 + j]);
                let sum = 0.5 * (f + b);
                let dif = 0.5 * (f + -b);
                block[i][j] += Complex64::new(sum, 0.0);
                block[i + 2][j + 2] += Complex64::new(sum, 0.0);
                block[i][j + 2] += Complex64::new(0.0, dif);
                block[i + 2][j] += Complex64::new(0.0, -dif);
            }
        }
    };
    add(a.diag_mut(e), 0, 0);
    add(a.diag_mut(e + 1), 2, 2);
    add(a.upper_mut(e), 0, 2);
    add(a.lower_mut(e), 2, 0);
}

/// Disks, bearings and supports of the real-plane form.
fn point_terms_plane(rotor: &Rotor, lambda: f64, omega: f64, a: &mut BlockTridiagonal<4>) {
    let i = Complex64::i();
    for d in &rotor.disks {
        let b = a.diag_mut(d.node);
        let m = Complex64::new(-d.mass * lambda * lambda, 0.0);
        let j = Complex64::new(-d.jd * lambda * lambda, 0.0);
        let g = i * (d.ip * omega * lambda);
        b[0][0] += m;
        b[2][2] += m;
        b[1][1] += j;
        b[3][3] += j;
        b[1][3] += g;
        b[3][1] -= g;
    }
    for br in &rotor.bearings {
        if br.support.is_some() {
            let m = lumped::bearing_matrix(rotor, br, Complex64::new(lambda, 0.0), omega);
            add_translation_block(a.diag_mut(br.node), &m);
            continue;
        }
        let c = br.at_whirl(omega, lambda);
        let b = a.diag_mut(br.node);
        b[0][0] += c.kxx + i * lambda * c.cxx;
        b[0][2] += c.kxy + i * lambda * c.cxy;
        b[2][0] += c.kyx + i * lambda * c.cyx;
        b[2][2] += c.kyy + i * lambda * c.cyy;
    }
    for p in &rotor.point_masses {
        let b = a.diag_mut(p.node);
        b[0][0] += -p.mass_x * lambda * lambda;
        b[2][2] += -p.mass_y * lambda * lambda;
    }
    apply_supports::<4, PlaneForm>(rotor, a);
}

/// Adds a 2x2 block on `(x, y)` to the translations `(X, Y)` = local DOFs 0 and 2 of a
/// real-plane node block.
pub(crate) fn add_translation_block(b: &mut Block<4>, m: &lumped::Mat2) {
    b[0][0] += m[0][0];
    b[0][2] += m[0][1];
    b[2][0] += m[1][0];
    b[2][2] += m[1][1];
}

fn check_cache(rotor: &Rotor, cache: &ElementCache) -> Result<(), AssemblyError> {
    if cache.element_count() != rotor.elements.len() {
        return Err(AssemblyError::SizeMismatch {
            expected: rotor.node_count(),
            got: cache.element_count() + 1,
        });
    }
    Ok(())
}

fn check_args(rotor: &Rotor, lambda: f64, omega: f64, nodes: usize) -> Result<(), AssemblyError> {
    if !lambda.is_finite() || !omega.is_finite() {
        return Err(AssemblyError::NonFiniteSpeed { lambda, omega });
    }
    if nodes != rotor.node_count() {
        return Err(AssemblyError::SizeMismatch {
            expected: rotor.node_count(),
            got: nodes,
        });
    }
    rotor.validate().map_err(AssemblyError::Rotor)
}

/// Replaces the rows and columns of every rigidly supported DOF by the identity.
pub(crate) fn apply_supports<const N: usize, F: Formulation<N>>(
    rotor: &Rotor,
    a: &mut BlockTridiagonal<N>,
) {
    for s in &rotor.supports {
        match s.kind {
            SupportKind::Pinned => {
                for &d in F::PINNED {
                    a.eliminate_dof(s.node, d);
                }
            }
            SupportKind::Clamped => {
                for d in 0..N {
                    a.eliminate_dof(s.node, d);
                }
            }
        }
    }
}

/// Whether node-local DOF `local` of `node` is fixed by a rigid support in formulation `F`.
pub fn is_fixed<const N: usize, F: Formulation<N>>(
    rotor: &Rotor,
    node: usize,
    local: usize,
) -> bool {
    rotor.supports.iter().any(|s| {
        s.node == node
            && match s.kind {
                SupportKind::Pinned => F::PINNED.contains(&local),
                SupportKind::Clamped => true,
            }
    })
}
