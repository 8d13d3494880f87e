//! The Wittrick-Williams count `J(p) = J0(p) + s(K(p))` and the pole-free root function of one
//! branch of an eigenproblem (docs/theory.md section 8).
//!
//! A branch is a one-parameter family of global matrices in one formulation, parametrised by
//! `p > 0` [rad/s]: the whirl speed is `lambda = sign p` and the spin `omega` is either `p`
//! (synchronous critical speeds) or fixed (whirl speeds at one spin). `J(p)` is the number of
//! roots of the branch in `(0, p)`.

use super::clamped_count::{clamped_count, CountError};
use crate::assembly::lumped;
use crate::assembly::{
    assemble_complex_cached, assemble_plane_cached, BlockTridiagonal, ElementCache,
};
use crate::kernels;
use crate::linalg::band_lu::BandLu;
use crate::linalg::{LdlFactors, LdlSummary};
use crate::model::Rotor;
use num_complex::Complex64;

/// How the spin speed follows the branch parameter `p`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spin {
    /// Synchronous: spin `omega = p` [rad/s].
    Synchronous,
    /// Fixed spin `omega` [rad/s].
    Fixed(f64),
}

/// Which formulation, and which sense of whirl in the complex form.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BranchForm {
    /// Complex 4x4 form, `lambda = +p`: forward whirl (isotropic rotors).
    ComplexForward,
    /// Complex 4x4 form, `lambda = -p`: backward whirl (isotropic rotors).
    ComplexBackward,
    /// Real-plane 8x8 form, `lambda = +p`: forward and backward whirl together.
    Plane,
}

/// A branch: the form and the spin law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Branch {
    /// Formulation and whirl sense.
    pub form: BranchForm,
    /// Spin law.
    pub spin: Spin,
}

impl Branch {
    /// `(lambda, omega)` [rad/s] at parameter `p` [rad/s].
    pub fn speeds(&self, p: f64) -> (f64, f64) {
        let omega = match self.spin {
            Spin::Synchronous => p,
            Spin::Fixed(w) => w,
        };
        match self.form {
            BranchForm::ComplexBackward => (-p, omega),
            _ => (p, omega),
        }
    }
}

#[derive(Debug, Clone)]
enum Storage {
    Complex(BlockTridiagonal<2>, LdlFactors<2>),
    Plane(BlockTridiagonal<4>, LdlFactors<4>),
}

/// The count and the pole-free root function at one speed, from one block `LDL^H`
/// ([`Counter::evaluate`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// The Wittrick-Williams count `J(p)` (as [`Counter::count`]); `None` where that finds
    /// the matrix singular to working precision.
    pub count: Option<usize>,
    /// The clamped-clamped count `J0(p)` ([`Counter::clamped`]) where [`Self::count`] is
    /// defined.
    pub clamped: Option<usize>,
    /// Sign of the pole-free function `det K(p) * prod_e D_e(p)`.
    pub sign: f64,
    /// `log10` of its modulus.
    pub log10: f64,
}

/// Count and root function of one branch of one (undamped, Hermitian) rotor; reuses its
/// storage for every evaluation.
#[derive(Debug, Clone)]
pub struct Counter<'r> {
    rotor: &'r Rotor,
    branch: Branch,
    /// Equal elements share one kernel call, one clamped count and one clamped determinant.
    elements: ElementCache,
    k: Storage,
    lu: BandLu,
    /// The speed [rad/s] whose matrix `k` holds, and whose `LDL^H` factors are kept.
    assembled_at: Option<f64>,
    factored_at: Option<f64>,
    /// Matrices and factors kept for later solves at their speeds (the self-check's
    /// neighbours, evaluated while polishing): `(assembled_at, factored_at, storage)`.
    stash: Vec<(Option<f64>, Option<f64>, Storage)>,
    /// The matrix and factors assembled before the current ones `(assembled_at, factored_at,
    /// storage)`: a polisher's final bracket is usually its last two evaluations, so the
    /// root (one end) is still assembled and factorised for its self-check. Swapped, never
    /// copied.
    previous: (Option<f64>, Option<f64>, Storage),
    /// `(lo, hi, J0)`: an interval of a fixed-spin branch on which `J0` is known
    /// ([`Self::hold_clamped`]).
    clamped_known: Option<(f64, f64, usize)>,
    /// The fixed equilibration `S` of every global DOF: every assembled matrix is held as
    /// `S K S`. Without it a bearing far stiffer than the shaft (1e12-1e14 N/m, a common
    /// stand-in for a rigid support) dominates the norm the factorisations are backward
    /// stable in, and rounding of order `eps * k` swamps the shaft's own stiffness: the roots
    /// of a 10 mm shaft on 1e14 N/m bearings came out 1e-5 wrong. `S` is congruence by a
    /// positive diagonal, so the counts (Sylvester) and the roots are unchanged; vectors
    /// solved for are `S^-1 q` ([`Self::unscale`]).
    scale: Vec<f64>,
}

impl<'r> Counter<'r> {
    /// Storage for `rotor` (undamped, symmetric bearing stiffness) on `branch`.
    pub fn new(rotor: &'r Rotor, branch: Branch) -> Self {
        let n = rotor.node_count();
        let (k, lu) = match branch.form {
            BranchForm::Plane => (
                Storage::Plane(BlockTridiagonal::zeros(n), LdlFactors::new(n)),
                BandLu::new::<4>(n),
            ),
            _ => (
                Storage::Complex(BlockTridiagonal::zeros(n), LdlFactors::new(n)),
                BandLu::new::<2>(n),
            ),
        };
        let previous = (None, None, k.clone());
        let mut counter = Counter {
            rotor,
            branch,
            elements: ElementCache::new(rotor),
            k,
            lu,
            assembled_at: None,
            factored_at: None,
            stash: Vec::new(),
            previous,
            clamped_known: None,
            scale: Vec::new(),
        };
        counter.scale = counter.static_scale();
        counter
    }

    /// `S = 1/sqrt|K_ii(0)|` from the diagonal of the static matrix (whirl 0 at the branch's
    /// spin at `p = 0`): shaft and bearing stiffness, positive on every free DOF; 1 where it
    /// is not (supported DOFs hold 1 already, and a failed assembly leaves `S = I`).
    fn static_scale(&mut self) -> Vec<f64> {
        let (lambda, omega) = self.branch.speeds(0.0);
        match &mut self.k {
            Storage::Complex(a, _) => {
                let ok = assemble_complex_cached(self.rotor, lambda, omega, &mut self.elements, a);
                equilibration(a, ok.is_ok())
            }
            Storage::Plane(a, _) => {
                let ok = assemble_plane_cached(self.rotor, lambda, omega, &mut self.elements, a);
                equilibration(a, ok.is_ok())
            }
        }
    }

    /// `q = S v`: the physical vector of a vector `v` solved for with the held `S K S`.
    pub(crate) fn unscale(&self, v: &[Complex64]) -> Vec<Complex64> {
        v.iter().zip(&self.scale).map(|(z, s)| z * s).collect()
    }

    /// Keeps the current matrix and factors (when both are at the same speed) for later
    /// [`Self::solve_near`] and [`Self::residual`] calls at exactly that speed.
    pub(crate) fn stash_current(&mut self) {
        if let (Some(a), Some(f)) = (self.assembled_at, self.factored_at) {
            if a == f {
                self.stash.push((Some(a), Some(f), self.k.clone()));
            }
        }
    }

    /// Takes `J0 = j0` on `[lo, hi]` in [`Self::evaluate`] from now on (until
    /// [`Self::release_clamped`]), given `J0(lo) = J0(hi) = j0`: on a fixed-spin branch `J0`
    /// counts the clamped-clamped roots below `p` at fixed bearings and spin, so it is
    /// non-decreasing and therefore constant in between. Ignored on synchronous branches
    /// (where the spin moves with `p`).
    pub(crate) fn hold_clamped(&mut self, lo: f64, hi: f64, j0: usize) {
        if matches!(self.branch.spin, Spin::Fixed(_)) && lo <= hi {
            self.clamped_known = Some((lo, hi, j0));
        }
    }

    /// Computes `J0` again at every evaluation.
    pub(crate) fn release_clamped(&mut self) {
        self.clamped_known = None;
    }

    /// Forgets the kept matrices.
    pub(crate) fn clear_stash(&mut self) {
        self.stash.clear();
    }

    /// Makes the kept matrix and factors at exactly `p` current, if there are any (the
    /// current ones take their place in the stash).
    fn restore(&mut self, p: f64) {
        if self.assembled_at == Some(p) && self.factored_at == Some(p) {
            return;
        }
        if self.previous.0 == Some(p) && self.previous.1 == Some(p) {
            self.swap_previous();
            return;
        }
        if let Some(e) = self
            .stash
            .iter_mut()
            .find(|e| e.0 == Some(p) && e.1 == Some(p))
        {
            std::mem::swap(&mut self.k, &mut e.2);
            std::mem::swap(&mut self.assembled_at, &mut e.0);
            std::mem::swap(&mut self.factored_at, &mut e.1);
        }
    }

    /// Exchanges the current matrix and factors with the previous ones.
    fn swap_previous(&mut self) {
        std::mem::swap(&mut self.k, &mut self.previous.2);
        std::mem::swap(&mut self.assembled_at, &mut self.previous.0);
        std::mem::swap(&mut self.factored_at, &mut self.previous.1);
    }

    /// The branch.
    pub fn branch(&self) -> Branch {
        self.branch
    }

    /// The rotor.
    pub fn rotor(&self) -> &'r Rotor {
        self.rotor
    }

    fn assemble(&mut self, p: f64) -> Result<(), CountError> {
        if self.assembled_at == Some(p) {
            return Ok(());
        }
        // Keep the current matrix as the previous one (or take the previous one back when
        // it is at `p`), assembling into the older buffer.
        self.swap_previous();
        if self.assembled_at == Some(p) {
            return Ok(());
        }
        self.assembled_at = None;
        self.factored_at = None;
        let (lambda, omega) = self.branch.speeds(p);
        let scale = &self.scale;
        let r = match &mut self.k {
            Storage::Complex(a, _) => {
                assemble_complex_cached(self.rotor, lambda, omega, &mut self.elements, a)
                    .map(|()| a.scale_symmetric(scale))
            }
            Storage::Plane(a, _) => {
                assemble_plane_cached(self.rotor, lambda, omega, &mut self.elements, a)
                    .map(|()| a.scale_symmetric(scale))
            }
        };
        if r.is_ok() {
            self.assembled_at = Some(p);
        }
        r.map_err(|e| CountError::Degenerate {
            lambda,
            omega,
            what: e.to_string(),
        })
    }

    /// `J0(p)`: clamped-clamped element roots below `p`, summed over the elements (in the
    /// real-plane form each element has forward and backward clamped roots).
    pub fn clamped(&self, p: f64) -> Result<usize, CountError> {
        let (lambda, omega) = self.branch.speeds(p);
        let mut j0 = 0;
        for (theory, s, axial, equal) in self.elements.distinct_with_axial_force() {
            let mut n = clamped_count(theory, s, axial, lambda, omega)?;
            if self.branch.form == BranchForm::Plane {
                n += clamped_count(theory, s, axial, -lambda, omega)?;
            }
            j0 += equal * n;
        }
        if !self.rotor.support_nodes.is_empty() {
            // The support DOFs, eliminated into their bearings, count with the shaft held.
            let p = self.support_pivots(lambda, omega)?;
            j0 += p.negative;
        }
        Ok(j0)
    }

    /// The eliminated support-node pivots at `(lambda, omega)` [rad/s]; an error exactly on a
    /// support resonance with the shaft held.
    fn support_pivots(&self, lambda: f64, omega: f64) -> Result<lumped::SupportPivots, CountError> {
        let p = lumped::support_pivots(
            self.rotor,
            Complex64::new(lambda, 0.0),
            omega,
            self.branch.form != BranchForm::Plane,
        );
        if p.singular {
            return Err(CountError::Degenerate {
                lambda,
                omega,
                what: "exactly on a support-node resonance".into(),
            });
        }
        Ok(p)
    }

    /// `s(K(p))`: negative eigenvalues of the global matrix (supports eliminated).
    pub fn negative_eigenvalues(&mut self, p: f64) -> Result<usize, CountError> {
        self.assemble(p)?;
        let (lambda, omega) = self.branch.speeds(p);
        let inertia = match &self.k {
            Storage::Complex(a, _) => a.inertia(),
            Storage::Plane(a, _) => a.inertia(),
        }
        .map_err(|e| CountError::Degenerate {
            lambda,
            omega,
            what: e.to_string(),
        })?;
        if inertia.zero > 0 {
            return Err(CountError::Degenerate {
                lambda,
                omega,
                what: "the global matrix is singular".into(),
            });
        }
        Ok(inertia.negative)
    }

    /// The Wittrick-Williams count `J(p) = J0(p) + s(K(p))`: the number of roots of the branch
    /// in `(0, p)` [rad/s].
    pub fn count(&mut self, p: f64) -> Result<usize, CountError> {
        Ok(self.clamped(p)? + self.negative_eigenvalues(p)?)
    }

    /// The pole-free root function `det K(p) * prod_e D_e(p)` as `(sign, log10 |value|)`, where
    /// `D_e` are the normalised clamped determinants ([`kernels::clamped_determinant`]): the
    /// poles of `det K` at element clamped-clamped roots cancel, so its real zeros are exactly
    /// the roots of the branch. A factorisation that finds the matrix singular gives
    /// `(0, -inf)`.
    pub fn pole_free(&mut self, p: f64) -> Result<(f64, f64), CountError> {
        self.assemble(p)?;
        let (lambda, omega) = self.branch.speeds(p);
        let factored = match &self.k {
            Storage::Complex(a, _) => self.lu.factor(a),
            Storage::Plane(a, _) => self.lu.factor(a),
        };
        let (mut sign, mut log) = match factored {
            Ok(()) => match self.lu.determinant() {
                Some((phase, log)) => (phase.re.signum(), log),
                None => {
                    return Err(CountError::Degenerate {
                        lambda,
                        omega,
                        what: "no determinant".into(),
                    })
                }
            },
            Err(crate::linalg::LuError::Singular { .. }) => return Ok((0.0, f64::NEG_INFINITY)),
            Err(e) => {
                return Err(CountError::Degenerate {
                    lambda,
                    omega,
                    what: e.to_string(),
                })
            }
        };
        let (dsign, dlog) = self.clamped_product(lambda, omega)?;
        sign *= dsign;
        log += dlog;
        Ok((sign, log))
    }

    /// `prod_e D_e` over the elements as `(sign, log10 |value|)`; an error exactly on an
    /// element pole (`D_e = 0`).
    fn clamped_product(&self, lambda: f64, omega: f64) -> Result<(f64, f64), CountError> {
        let (mut sign, mut log) = (1.0, 0.0);
        for (theory, s, axial, equal) in self.elements.distinct_with_axial_force() {
            let mut d = kernels::clamped_determinant_axial(theory, s, lambda, omega, axial);
            if self.branch.form == BranchForm::Plane {
                d *= kernels::clamped_determinant_axial(theory, s, -lambda, omega, axial);
            }
            if !d.is_finite() {
                return Err(CountError::Degenerate {
                    lambda,
                    omega,
                    what: "clamped determinant not finite".into(),
                });
            }
            if d == 0.0 {
                // An element root: det K is infinite there, the product is finite but not
                // available from these factors; a neighbouring point is.
                return Err(CountError::Degenerate {
                    lambda,
                    omega,
                    what: "exactly on an element pole".into(),
                });
            }
            if equal % 2 == 1 {
                sign *= d.signum();
            }
            log += equal as f64 * d.abs().log10();
        }
        if !self.rotor.support_nodes.is_empty() {
            let p = self.support_pivots(lambda, omega)?;
            sign *= p.phase.re.signum();
            log += p.log10;
        }
        Ok((sign, log))
    }

    /// The count `J(p)` and the pole-free function at `p` from one block `LDL^H` of `K(p)`
    /// (the count exactly as [`Self::count`]: the same factorisation; `det K` is the product
    /// of its pivots). The count is `None` where [`Self::count`] finds `K(p)` singular to
    /// working precision (next to a root), where the function is still evaluated. The
    /// factors are kept for the solves of the self-check (`solve_near`). Errors: a breakdown
    /// of the factorisation before the last node, a failed assembly, exactly on an element
    /// pole.
    pub fn evaluate(&mut self, p: f64) -> Result<Evaluation, CountError> {
        self.assemble(p)?;
        let (lambda, omega) = self.branch.speeds(p);
        let summary: Result<LdlSummary, _> = match &mut self.k {
            Storage::Complex(a, f) => a.ldl_into(f),
            Storage::Plane(a, f) => a.ldl_into(f),
        };
        let summary = summary.map_err(|e| CountError::Degenerate {
            lambda,
            omega,
            what: e.to_string(),
        })?;
        self.factored_at = Some(p);
        let clamped = if summary.inertia.zero > 0 {
            None
        } else {
            Some(match self.clamped_known {
                Some((lo, hi, j0)) if lo <= p && p <= hi => j0,
                _ => self.clamped(p)?,
            })
        };
        let count = clamped.map(|j0| j0 + summary.inertia.negative);
        let (dsign, dlog) = self.clamped_product(lambda, omega)?;
        Ok(Evaluation {
            count,
            clamped,
            sign: summary.det_sign * dsign,
            log10: summary.det_log10 + dlog,
        })
    }

    /// Solves `K(p) x = b` in place with the block `LDL^H` (factorising unless the last
    /// evaluation was at `p`, or near it: see `rel`); fixed DOFs come out zero. `None` if `K(p)` cannot be
    /// factorised or a solve overflows. For inverse iteration: no pivoting between nodes.
    /// Factors of the last evaluation are used when it was within `rel` relative of `p`
    /// (inverse iteration with a shift that close converges to the same vector; its
    /// residual is then taken with `K(p)` itself).
    pub(crate) fn solve_near(&mut self, p: f64, rel: f64, b: &mut [Complex64]) -> Option<()> {
        self.restore(p);
        let close = self
            .factored_at
            .is_some_and(|q| (q - p).abs() <= rel * p.abs());
        if !close && self.factored_at != Some(p) {
            self.evaluate(p).ok()?;
        }
        match &mut self.k {
            Storage::Complex(a, f) => f.solve_in_place(a, b),
            Storage::Plane(a, f) => f.solve_in_place(a, b),
        }
    }

    /// `(||K(p) v||_2 over the free DOFs (`fixed[i]` false), ||K(p)||_F)`; the norm only
    /// when `with_norm` (else 0).
    pub(crate) fn residual(
        &mut self,
        p: f64,
        v: &[Complex64],
        fixed: &[bool],
        with_norm: bool,
    ) -> Result<(f64, f64), CountError> {
        self.restore(p);
        self.assemble(p)?;
        let mut r = vec![Complex64::new(0.0, 0.0); v.len()];
        let norm = match &self.k {
            Storage::Complex(a, _) => {
                a.mul_vec(v, &mut r);
                if with_norm {
                    frobenius_norm(a)
                } else {
                    0.0
                }
            }
            Storage::Plane(a, _) => {
                a.mul_vec(v, &mut r);
                if with_norm {
                    frobenius_norm(a)
                } else {
                    0.0
                }
            }
        };
        let res = r
            .iter()
            .zip(fixed)
            .filter(|(_, &f)| !f)
            .map(|(z, _)| z.norm_sqr())
            .sum::<f64>()
            .sqrt();
        Ok((res, norm))
    }

    /// The assembled matrix at `p` (for mode shapes).
    pub(crate) fn matrix_complex(
        &mut self,
        p: f64,
    ) -> Result<Option<&BlockTridiagonal<2>>, CountError> {
        self.assemble(p)?;
        Ok(match &self.k {
            Storage::Complex(a, _) => Some(a),
            Storage::Plane(..) => None,
        })
    }

    /// The assembled real-plane matrix at `p` (for mode shapes).
    pub(crate) fn matrix_plane(
        &mut self,
        p: f64,
    ) -> Result<Option<&BlockTridiagonal<4>>, CountError> {
        self.assemble(p)?;
        Ok(match &self.k {
            Storage::Plane(a, _) => Some(a),
            Storage::Complex(..) => None,
        })
    }
}

/// `1/sqrt|a_ii|` of every DOF of `a` (1 where that is not a positive finite number, or for
/// all DOFs when `a` did not assemble).
fn equilibration<const N: usize>(a: &BlockTridiagonal<N>, assembled: bool) -> Vec<f64> {
    (0..a.dim())
        .map(|i| {
            let d = if assembled { a.get(i, i).re.abs() } else { 1.0 };
            let s = 1.0 / d.sqrt();
            if d > 0.0 && s.is_finite() && s > 0.0 {
                s
            } else {
                1.0
            }
        })
        .collect()
}

/// `||a||_F` as [`BlockTridiagonal::frobenius_norm`], from unscaled squares where they can
/// neither overflow nor underflow (the scaled form takes a `hypot` per entry for its
/// largest entry, a third of a root's self-check).
fn frobenius_norm<const N: usize>(a: &BlockTridiagonal<N>) -> f64 {
    let mut sum = 0.0f64;
    for k in 0..a.nodes() {
        let mut blocks = [Some(a.diag(k)), None, None];
        if k + 1 < a.nodes() {
            blocks[1] = Some(a.upper(k));
            blocks[2] = Some(a.lower(k));
        }
        for b in blocks.into_iter().flatten() {
            sum += b.iter().flatten().map(|z| z.norm_sqr()).sum::<f64>();
        }
    }
    // Squares of entries between ~1e-140 and ~1e140: no overflow, no loss to underflow.
    if sum.is_finite() && sum > 1e-280 && sum < 1e280 {
        sum.sqrt()
    } else {
        a.frobenius_norm()
    }
}
