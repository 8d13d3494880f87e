//! Element dynamic stiffness kernels.
//!
//! The kernels are generated at build time by `dsm-codegen` from the closed forms of the paper
//! (`dsm-codegen/formulas/raffa_vatta.rs`) into `OUT_DIR` and included in [`generated`]; the
//! same text is committed as `generated.rs` beside this file, for review (the compiled copy is
//! always the fresh one; `dsm-codegen/tests/committed.rs` fails while the two differ). This module is the typed front door:
//! [`k4`] and [`k8`] pick the kernel of a beam theory ([`k4_sync_pair`]: the synchronous
//! forward and backward matrices of one element together), [`k4_complex`] and [`k8_complex`] the
//! same for a complex whirl `lambda` (damped eigenvalues), [`direct`] is the naive
//! transcription the benchmarks compare against. [`prologue`] computes an element's constants
//! once; [`k4_pair_prepared`] is the per-speed part a sweep runs (the element cache).

pub mod direct;

use crate::model::BeamTheory;
pub use num_complex::Complex64;

/// A 4x4 real element matrix, DOFs `(Z0, Psi0, Z1, Psi1)`; entries in N/m, N, N m.
pub type ElementMatrix4 = [[f64; 4]; 4];
/// An 8x8 complex element matrix, DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`.
pub type ElementMatrix8 = [[Complex64; 8]; 8];
/// The element constants of one element for the general-whirl kernels ([`prologue`]).
pub use generated::ElementPrologue;

/// The section constants of a uniform element, all a kernel reads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionConstants {
    /// Length `l` \[m\].
    pub l: f64,
    /// Bending stiffness `E J` [N m^2].
    pub ej: f64,
    /// Mass per unit length `rho A` [kg/m].
    pub rho_a: f64,
    /// Diametral rotary inertia per unit length `rho J` [kg m].
    pub rho_j: f64,
    /// Shear flexibility `1/(kappa G A)` [1/N].
    pub shear_c: f64,
}

/// The invariants of one element at one `(lambda, omega)` (Eq. 6 and 10), the input of the
/// regime kernels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Invariants {
    /// Length `l` \[m\].
    pub l: f64,
    /// Bending stiffness `E J` [N m^2].
    pub ej: f64,
    /// `m = rho A lambda^2` [kg/(m s^2)].
    pub m: f64,
    /// `r = rho J (lambda^2 - 2 omega lambda)` [kg m/s^2].
    pub r: f64,
    /// `c = 1/(kappa G A)` [1/N] (0 without shear).
    pub c: f64,
    /// `V = (l^2/2)(m c + r/EJ)` [-].
    pub v: f64,
    /// `W = (l^4 m/EJ)(1 - r c)` [-].
    pub w: f64,
    /// `sigma = m c l^2` [-].
    pub sigma: f64,
    /// `V^2 + W` [-], computed as a sum of squares.
    pub disc: f64,
}

/// Which form of the element formulas a kernel uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    /// Small arguments: transfer matrix with generated series.
    Transfer,
    /// `W >= 0`: Eq. 17, exponentially scaled.
    Hyperbolic,
    /// `W < 0`: Eq. 17 with trigonometric functions of both roots.
    Trigonometric,
}

/// The invariants of one element at a complex whirl `lambda` and a real spin `omega`
/// (Eq. 6 and 10 continued analytically), the input of the complex regime kernels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComplexInvariants {
    /// Length `l` \[m\].
    pub l: f64,
    /// Bending stiffness `E J` [N m^2].
    pub ej: f64,
    /// `m = rho A lambda^2` [kg/(m s^2)].
    pub m: Complex64,
    /// `r = rho J (lambda^2 - 2 omega lambda)` [kg m/s^2].
    pub r: Complex64,
    /// `c = 1/(kappa G A)` [1/N] (0 without shear).
    pub c: f64,
    /// `V = (l^2/2)(m c + r/EJ)` [-].
    pub v: Complex64,
    /// `W = (l^4 m/EJ)(1 - r c)` [-].
    pub w: Complex64,
    /// `sigma = m c l^2` [-].
    pub sigma: Complex64,
    /// `V^2 + W` [-], computed as `(l^2/2)^2 (m c - r/EJ)^2 + l^4 m/EJ`.
    pub disc: Complex64,
}

/// Which form of the element formulas a complex-`lambda` kernel uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ComplexRegime {
    /// Small arguments (`|V| + sqrt|V^2 + W| <= SERIES_RADIUS`): transfer matrix with series.
    Transfer,
    /// Elsewhere: Eq. 17 in entire-function form, scaled by `exp(-mu1)` and `exp(-nu2)`.
    Closed,
}

/// A clamped-clamped determinant with its exponential scale factor removed: the normalised
/// determinant `det(B) EJ^2/l^4` [-] is `value * exp(exponent)`.
///
/// `exponent` is `mu1 + nu2` (principal square roots of the two roots `tau1, tau2`) in the
/// closed regime and 0 in the transfer regime. The product is entire in `lambda` (its zeros
/// are the clamped-clamped roots); `value` alone has the same zeros but jumps where the
/// principal roots do and where the regime switches, so an argument principle must track
/// `arg(value) + Im(exponent)` (or the product, where it does not overflow), not `arg(value)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScaledDeterminant {
    /// The scaled normalised determinant [-].
    pub value: Complex64,
    /// The natural logarithm of the removed factor [-].
    pub exponent: Complex64,
}

/// A uniform rod of axial stretch or torsional twist, all a rod kernel reads: for axial
/// motion `stiffness = E A` [N] and `inertia = rho A` [kg/m]; for torsion `stiffness = G J`
/// [N m^2] and `inertia = rho J` [kg m] (`J` the polar second moment of the section).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RodSection {
    /// Length `l` \[m\].
    pub l: f64,
    /// `E A` [N] or `G J` [N m^2].
    pub stiffness: f64,
    /// `rho A` [kg/m] or `rho J` [kg m].
    pub inertia: f64,
}

/// The invariants of one rod at one frequency, the input of the rod regime kernels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RodInvariants {
    /// Length `l` \[m\].
    pub l: f64,
    /// `E A` [N] or `G J` [N m^2].
    pub k: f64,
    /// `m = inertia lambda^2` [N/m^2] or [N].
    pub m: f64,
    /// `tau = -(beta l)^2` [-], `beta = lambda sqrt(inertia / k)`.
    pub tau: f64,
}

/// The generated rod kernels (axial and torsional, from `dsm-codegen/formulas/rod.rs`; see the
/// header of the included file): [`rod::k2_rod`], [`rod::clamped_determinant_rod`],
/// [`rod::t2_rod`].
#[allow(missing_docs)]
pub mod rod {
    use super::{RodInvariants, RodSection};
    include!(concat!(env!("OUT_DIR"), "/rod.rs"));
}

/// The generated torque kernels (the shaft element under a constant torque, from
/// `dsm-codegen/formulas/torque.rs`; see the header of the included file):
/// [`torque::k4_torque`], [`torque::k4_torque_complex`], [`torque::k8_torque`],
/// [`torque::k8_torque_complex`].
// The numerical route of the torque kernels indexes small fixed-size matrices.
#[allow(missing_docs, clippy::needless_range_loop)]
pub mod torque {
    use super::generated::anisotropic_complex;
    #[allow(unused_imports)]
    use super::generated::complex_sqrt;
    use super::{BeamTheory, Complex64, SectionConstants};
    include!(concat!(env!("OUT_DIR"), "/torque.rs"));
}

/// The generated kernels (see the header of the included file).
#[allow(missing_docs)]
pub mod generated {
    use super::{
        BeamTheory, Complex64, ComplexInvariants, ComplexRegime, Invariants, Regime,
        ScaledDeterminant, SectionConstants,
    };
    include!(concat!(env!("OUT_DIR"), "/generated.rs"));
}

pub(crate) use generated::with_theory;
pub use generated::Theory;

/// The synchronous pair of theory `T` (see [`k4_sync_pair`]).
#[inline(always)]
fn sync_pair<T: Theory>(s: &SectionConstants, omega: f64) -> (ElementMatrix4, ElementMatrix4) {
    sync_pair_prepared::<T>(&T::prologue(s), omega)
}

/// The synchronous forward matrix of theory `T` (see [`k4_sync_forward`]).
#[inline]
fn sync_forward<T: Theory>(s: &SectionConstants, omega: f64) -> ElementMatrix4 {
    let e = T::prologue(s);
    T::k4_prepared(&e, &T::invariants_sync_forward_prepared(&e, omega))
}

/// The synchronous 8x8 matrix of theory `T` (see [`k8_sync`]): the synchronous pair through
/// Eq. 31.
#[inline]
fn sync_k8<T: Theory>(s: &SectionConstants, omega: f64) -> ElementMatrix8 {
    let (kf, kb) = sync_pair::<T>(s, omega);
    generated::anisotropic(&kf, &kb)
}

/// The synchronous prepared pair of theory `T` (see [`k4_sync_pair_prepared`]).
#[inline(always)]
fn sync_pair_prepared<T: Theory>(
    e: &ElementPrologue,
    omega: f64,
) -> (ElementMatrix4, ElementMatrix4) {
    let (mut kf, mut kb) = ([[0.0; 4]; 4], [[0.0; 4]; 4]);
    T::k4_sync_pair_prepared_into(e, omega, &mut kf, &mut kb);
    (kf, kb)
}

/// [`k4_sync_pair`] of the element whose [`prologue`] is `e` (the same theory), at spin
/// `omega` [rad/s]: the pair the element cache evaluates at `lambda = omega` (the unbalance
/// response, the synchronous critical speeds), equal to [`k4_sync_pair`] to rounding (the
/// element constants are grouped differently).
#[inline]
pub fn k4_sync_pair_prepared(
    theory: BeamTheory,
    e: &ElementPrologue,
    omega: f64,
) -> (ElementMatrix4, ElementMatrix4) {
    with_theory!(theory, T => sync_pair_prepared::<T>(e, omega))
}

/// The forward 4x4 matrix `Kf(lambda, omega)` for whirl `lambda` [rad/s] at spin `omega` [rad/s].
#[inline]
pub fn k4(theory: BeamTheory, s: &SectionConstants, lambda: f64, omega: f64) -> ElementMatrix4 {
    with_theory!(theory, T => T::k4_general(s, lambda, omega))
}

/// The synchronous forward matrix `Kf(omega, omega)` at spin `omega` [rad/s] (through the
/// element [`prologue`]: the first matrix of [`k4_sync_pair`], bit for bit).
#[inline]
pub fn k4_sync_forward(theory: BeamTheory, s: &SectionConstants, omega: f64) -> ElementMatrix4 {
    with_theory!(theory, T => sync_forward::<T>(s, omega))
}

/// The synchronous backward matrix `Kf(-omega, omega)` at spin `omega` [rad/s] (the second
/// matrix of [`k4_sync_pair`], bit for bit).
#[inline]
pub fn k4_sync_backward(theory: BeamTheory, s: &SectionConstants, omega: f64) -> ElementMatrix4 {
    with_theory!(theory, T => {
        let e = T::prologue(s);
        T::k4_prepared(&e, &T::invariants_sync_backward_prepared(&e, omega))
    })
}

/// The synchronous forward and backward matrices `(Kf(omega, omega), Kf(-omega, omega))` at
/// spin `omega` [rad/s], equal to `(k4_sync_forward(..), k4_sync_backward(..))`: computed
/// together, the element constants are shared and, where both whirls are in the transfer
/// regime, the two independent chains are interleaved. Bit for bit
/// [`k4_sync_pair_prepared`] of the element's [`prologue`], the pair the element cache
/// evaluates.
#[inline]
pub fn k4_sync_pair(
    theory: BeamTheory,
    s: &SectionConstants,
    omega: f64,
) -> (ElementMatrix4, ElementMatrix4) {
    with_theory!(theory, T => sync_pair::<T>(s, omega))
}

/// The forward and backward matrices `(Kf(lambda, omega), Kf(-lambda, omega))` at whirl
/// `lambda` [rad/s] and spin `omega` [rad/s], the two halves of [`k8`] computed as `k8` computes
/// them (one fused call: shared element constants, interleaved chains in the transfer regime;
/// through the element [`prologue`], so equal to two [`k4`] calls to rounding, and bit for bit
/// to two [`k4_prepared`] calls).
#[inline]
pub fn k4_pair(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: f64,
    omega: f64,
) -> (ElementMatrix4, ElementMatrix4) {
    with_theory!(theory, T => T::k4_pair_prepared(&T::prologue(s), lambda, omega))
}

/// The element constants of `s` that the general-whirl kernels need at every speed (`1/EJ`,
/// `l^2/EJ`, ...: the generated `prologue_<theory>`), computed once per element; see
/// [`k4_pair_prepared`].
#[inline]
pub fn prologue(theory: BeamTheory, s: &SectionConstants) -> ElementPrologue {
    with_theory!(theory, T => T::prologue(s))
}

/// [`k4_pair`] of the element whose [`prologue`] is `e` (the same theory), at whirl `lambda`
/// [rad/s] and spin `omega` [rad/s]: bit for bit `k4_pair(theory, s, lambda, omega)`, without
/// recomputing the element constants.
#[inline]
pub fn k4_pair_prepared(
    theory: BeamTheory,
    e: &ElementPrologue,
    lambda: f64,
    omega: f64,
) -> (ElementMatrix4, ElementMatrix4) {
    with_theory!(theory, T => T::k4_pair_prepared(e, lambda, omega))
}

/// The forward 4x4 matrix `Kf(lambda, omega)` of the element whose [`prologue`] is `e` (the
/// same theory), at whirl `lambda` [rad/s] and spin `omega` [rad/s]: bit for bit the first
/// matrix of [`k4_pair_prepared`]; equal to [`k4`] to rounding (the element constants are
/// grouped differently).
#[inline]
pub fn k4_prepared(
    theory: BeamTheory,
    e: &ElementPrologue,
    lambda: f64,
    omega: f64,
) -> ElementMatrix4 {
    with_theory!(theory, T => T::k4_prepared(e, &T::invariants_prepared(e, lambda, omega)))
}

/// [`k4_sync_forward`] with the theory resolved once: a plain function whose body is the
/// theory's generated kernel. A caller that holds the theory only at run time and calls many
/// times (a benchmark, a sweep of its own) keeps this pointer; through the front door with a
/// run-time theory LLVM may keep the dispatch out of line everywhere in the binary (+17
/// instructions a call measured in `kernel_profile`).
pub fn k4_sync_forward_of(theory: BeamTheory) -> fn(&SectionConstants, f64) -> ElementMatrix4 {
    with_theory!(theory, T => sync_forward::<T> as fn(&SectionConstants, f64) -> ElementMatrix4)
}

/// [`k4`] with the theory resolved once (see [`k4_sync_forward_of`]); arguments `(s, lambda,
/// omega)` [rad/s].
pub fn k4_of(theory: BeamTheory) -> fn(&SectionConstants, f64, f64) -> ElementMatrix4 {
    with_theory!(theory, T => T::k4_general as fn(&SectionConstants, f64, f64) -> ElementMatrix4)
}

/// [`k8_sync`] with the theory resolved once (see [`k4_sync_forward_of`]).
pub fn k8_sync_of(theory: BeamTheory) -> fn(&SectionConstants, f64) -> ElementMatrix8 {
    with_theory!(theory, T => sync_k8::<T> as fn(&SectionConstants, f64) -> ElementMatrix8)
}

/// [`k4_sync_pair`] with the theory resolved once (see [`k4_sync_forward_of`]): the two halves
/// of [`k8_sync`] at spin `omega` [rad/s].
pub fn k4_sync_pair_of(
    theory: BeamTheory,
) -> fn(&SectionConstants, f64) -> (ElementMatrix4, ElementMatrix4) {
    with_theory!(theory, T => sync_pair::<T> as fn(&SectionConstants, f64) -> (ElementMatrix4, ElementMatrix4))
}

/// [`k4_sync_pair_prepared`] with the theory resolved once (see [`k4_sync_forward_of`]): the
/// element cache's pair at spin `omega` [rad/s].
pub fn k4_sync_pair_prepared_of(
    theory: BeamTheory,
) -> fn(&ElementPrologue, f64) -> (ElementMatrix4, ElementMatrix4) {
    with_theory!(theory, T => sync_pair_prepared::<T> as fn(&ElementPrologue, f64) -> (ElementMatrix4, ElementMatrix4))
}

/// The 8x8 real-plane matrix of Eq. 31 at whirl `lambda` [rad/s] and spin `omega` [rad/s].
///
/// It is [`k4_pair`] and the combination into 64 complex entries; writing that 1 KiB result
/// is 15-20 % of its time (BENCHMARKS.md, "The 8x8 of Eq. 31"), so code that only scatters the
/// element into a larger matrix is faster with the two halves.
#[inline]
pub fn k8(theory: BeamTheory, s: &SectionConstants, lambda: f64, omega: f64) -> ElementMatrix8 {
    with_theory!(theory, T => T::k8_general(s, lambda, omega))
}

/// The synchronous 8x8 matrix (`lambda = omega`) at spin `omega` [rad/s].
#[inline]
pub fn k8_sync(theory: BeamTheory, s: &SectionConstants, omega: f64) -> ElementMatrix8 {
    with_theory!(theory, T => sync_k8::<T>(s, omega))
}

/// The normalised clamped-clamped determinant `det(B) EJ^2/l^4` of the element at
/// `(lambda, omega)` [rad/s] (times the positive factor `exp(-mu1)` in the hyperbolic
/// regime): zero exactly at the element's clamped-clamped roots, never infinite.
#[inline]
pub fn clamped_determinant(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: f64,
    omega: f64,
) -> f64 {
    with_theory!(theory, T => T::clamped_determinant(&T::invariants(s, lambda, omega)))
}

/// The invariants of an element at `(lambda, omega)` [rad/s] and the regime they select.
pub fn invariants(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: f64,
    omega: f64,
) -> (Invariants, Regime) {
    let p = with_theory!(theory, T => T::invariants(s, lambda, omega));
    (p, generated::regime(&p))
}

/// The forward 4x4 matrix `Kf(lambda, omega)` [N/m, N, N m by entry], DOFs
/// `(Z0, Psi0, Z1, Psi1)` (`Z = X + i Y`), continued analytically to a complex whirl `lambda`
/// [rad/s] (convention `exp(i lambda t)`: `Im lambda > 0` decays) at a real spin `omega` [rad/s].
///
/// The backward matrix is `Kb(lambda, omega) = k4_complex(theory, s, -lambda, omega)`
/// (equivalently `k4_complex(theory, s, lambda, -omega)`): docs/theory.md section 4, the analytic
/// continuation, never a complex conjugate. The matrix is complex symmetric (not Hermitian)
/// and `k4_complex(.., conj(lambda), ..) = conj(k4_complex(.., lambda, ..))`; on the real axis
/// it equals [`k4`] to rounding.
///
/// Accuracy (`tests/kernel_accuracy_complex.rs`): norm-wise `max|dK|/max|K| <= 1e-12` against
/// the arbitrary-precision complex transfer matrix for `|mu|` 1e-6..1e3, damping ratios
/// -0.5..0.5, spin 0..30 `|lambda|`, relaxed by the condition number near clamped-clamped
/// roots. Known limit: at a double root `tau1 = tau2` of the characteristic quadratic
/// (`V^2 + W = 0`, which happens only off the real axis, for a non-spinning shaft at
/// `lambda = +-i sqrt(4 rhoA / (EJ (rhoA c - rhoJ/EJ)^2))`, damping ratio 1, around the
/// shear cut-off) the closed form is 0/0: within relative distance `d` of such a point about
/// `log10(1/d)` digits are lost (measured 1e-13 at `d = 1e-4`, 1e-9 at `d = 1e-8`).
#[inline]
pub fn k4_complex(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> [[Complex64; 4]; 4] {
    with_theory!(theory, T => T::k4_complex(&T::invariants_complex(s, lambda, omega)))
}

/// The 8x8 real-plane matrix of Eq. 31 [N/m, N, N m by entry], DOFs
/// `(X0, a0, X1, a1, Y0, b0, Y1, b1)`, at a complex whirl `lambda` [rad/s] and a real spin
/// `omega` [rad/s]: `K11 = K22 = (Kf + Kb)/2`, `K12 = -K21 = (i/2)(Kf - Kb)` with
/// `Kf = k4_complex(lambda)` and `Kb = k4_complex(-lambda)`.
///
/// On the real axis it equals [`k8`] (Hermitian); for complex `lambda`
/// `k8_complex(-lambda) = k8_complex(lambda)^T` and `k8_complex(conj lambda) = k8_complex(lambda)^H`.
#[inline]
pub fn k8_complex(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> ElementMatrix8 {
    with_theory!(theory, T => T::k8_general_complex(s, lambda, omega))
}

/// The normalised clamped-clamped determinant `det(B) EJ^2/l^4` [-] of the element at a
/// complex whirl `lambda` [rad/s] and real spin `omega` [rad/s], as `value * exp(exponent)`
/// (see [`ScaledDeterminant`]): zero exactly at the element's (complex) clamped-clamped
/// roots, never infinite, never overflowing.
#[inline]
pub fn clamped_determinant_complex(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> ScaledDeterminant {
    with_theory!(theory, T => {
        T::clamped_determinant_complex(&T::invariants_complex(s, lambda, omega))
    })
}

/// The invariants of an element at a complex whirl `lambda` [rad/s] and real spin `omega`
/// [rad/s], and the regime they select.
pub fn invariants_complex(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
) -> (ComplexInvariants, ComplexRegime) {
    let p = with_theory!(theory, T => T::invariants_complex(s, lambda, omega));
    (p, generated::regime_complex(&p))
}

/// The forward 4x4 matrix `Kf(lambda, omega)` of an element under the constant axial force
/// `axial` \[N\] (tension positive; docs/theory.md section 12), whirl `lambda` [rad/s], spin
/// `omega` [rad/s]: the generated axial-force kernel where `axial != 0`, and [`k4`] itself,
/// bit for bit, where `axial == 0`.
#[inline]
pub fn k4_axial(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: f64,
    omega: f64,
    axial: f64,
) -> ElementMatrix4 {
    if axial == 0.0 {
        return k4(theory, s, lambda, omega);
    }
    match theory {
        BeamTheory::EulerBernoulli => {
            generated::k4_euler_bernoulli_axial_general(s, lambda, omega, axial)
        }
        BeamTheory::Shear => generated::k4_shear_axial_general(s, lambda, omega, axial),
        BeamTheory::Rayleigh => generated::k4_rayleigh_axial_general(s, lambda, omega, axial),
        BeamTheory::Timoshenko => generated::k4_timoshenko_axial_general(s, lambda, omega, axial),
    }
}

/// The forward and backward pair `(Kf(lambda), Kf(-lambda))` under the axial force `axial`
/// \[N\] (see [`k4_axial`]); [`k4_pair`] bit for bit where `axial == 0`.
#[inline]
pub fn k4_pair_axial(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: f64,
    omega: f64,
    axial: f64,
) -> (ElementMatrix4, ElementMatrix4) {
    if axial == 0.0 {
        return k4_pair(theory, s, lambda, omega);
    }
    (
        k4_axial(theory, s, lambda, omega, axial),
        k4_axial(theory, s, -lambda, omega, axial),
    )
}

/// The Eq. 31 8x8 matrix under the axial force `axial` \[N\] (see [`k4_axial`]); [`k8`] bit for
/// bit where `axial == 0`.
#[inline]
pub fn k8_axial(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: f64,
    omega: f64,
    axial: f64,
) -> ElementMatrix8 {
    if axial == 0.0 {
        return k8(theory, s, lambda, omega);
    }
    let (kf, kb) = k4_pair_axial(theory, s, lambda, omega, axial);
    generated::anisotropic(&kf, &kb)
}

/// The normalised clamped-clamped determinant under the axial force `axial` \[N\] (a positive
/// multiple of `det B`, the same zeros; see [`clamped_determinant`], which it is where
/// `axial == 0`).
#[inline]
pub fn clamped_determinant_axial(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: f64,
    omega: f64,
    axial: f64,
) -> f64 {
    if axial == 0.0 {
        return clamped_determinant(theory, s, lambda, omega);
    }
    match theory {
        BeamTheory::EulerBernoulli => {
            generated::clamped_determinant_euler_bernoulli_axial(s, lambda, omega, axial)
        }
        BeamTheory::Shear => generated::clamped_determinant_shear_axial(s, lambda, omega, axial),
        BeamTheory::Rayleigh => {
            generated::clamped_determinant_rayleigh_axial(s, lambda, omega, axial)
        }
        BeamTheory::Timoshenko => {
            generated::clamped_determinant_timoshenko_axial(s, lambda, omega, axial)
        }
    }
}

/// The 8x8 matrix of [`k8_complex`] (complex whirl `lambda` [rad/s], real spin `omega`
/// [rad/s]) under the axial force `axial` \[N\]; [`k8_complex`] bit for bit where
/// `axial == 0`.
#[inline]
pub fn k8_complex_axial(
    theory: BeamTheory,
    s: &SectionConstants,
    lambda: Complex64,
    omega: f64,
    axial: f64,
) -> ElementMatrix8 {
    if axial == 0.0 {
        return k8_complex(theory, s, lambda, omega);
    }
    match theory {
        BeamTheory::EulerBernoulli => {
            generated::k8_euler_bernoulli_axial_general_complex(s, lambda, omega, axial)
        }
        BeamTheory::Shear => generated::k8_shear_axial_general_complex(s, lambda, omega, axial),
        BeamTheory::Rayleigh => {
            generated::k8_rayleigh_axial_general_complex(s, lambda, omega, axial)
        }
        BeamTheory::Timoshenko => {
            generated::k8_timoshenko_axial_general_complex(s, lambda, omega, axial)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The generated theory types are the run-time theories, with the same facts.
    #[test]
    fn theory_types_match_the_beam_theories() {
        for theory in BeamTheory::ALL {
            with_theory!(theory, T => {
                assert_eq!(T::THEORY, theory);
                assert_eq!(T::NAME, theory.name());
                assert_eq!(T::HAS_SHEAR, theory.has_shear());
                assert_eq!(T::HAS_ROTARY_INERTIA, theory.has_rotary_inertia());
            });
        }
    }
}
