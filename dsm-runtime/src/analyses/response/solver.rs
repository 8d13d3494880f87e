//! Steady-state synchronous unbalance response (docs/theory.md section 5): solve
//! `K(omega, omega) q = F(omega)` at whirl = spin, each point checked (condition estimate,
//! backward error) before it is handed on.

use super::accept::{Accepted, FAST_PATH_BACKWARD_ERROR};
use super::circular_path::{CircularPath, ForwardPath};
use super::nodes::{complex_nodes, plane_nodes, PlaneAmplitudes};
use crate::assembly::unbalance_loads::{unbalance_loads_complex, unbalance_loads_plane};
use crate::assembly::{
    assemble_complex_cached, assemble_complex_from_evaluated, assemble_plane_cached,
    assemble_plane_from_evaluated, is_fixed, AssemblyError, BlockTridiagonal, ComplexForm,
    ElementCache, Form, PlaneForm,
};
use crate::linalg::band_lu::{BandLu, LuError};
use crate::linalg::block_lu::BlockLu;
use crate::linalg::norms::{inf_norm_cabs1, norm};
use crate::model::{Rotor, RotorError};
use num_complex::Complex64;

/// Why an unbalance response could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ResponseError {
    /// The rotor is inconsistent.
    #[error(transparent)]
    Rotor(#[from] RotorError),
    /// The rotor has no unbalance, so there is nothing to respond to.
    #[error("the rotor has no unbalance")]
    NoUnbalance,
    /// A shaft element carries a torque, which the response does not assemble
    /// (docs/theory.md section 13).
    #[error("shaft element {element} has torque = {torque} N m: the unbalance response does not take shaft torque; use `dsm damped` or `dsm stability`, which do")]
    Torque {
        /// The element's index from the left end.
        element: usize,
        /// Its torque [N m].
        torque: f64,
    },
    /// The complex form was requested for a rotor with anisotropic bearings.
    #[error("the complex (isotropic) form cannot represent this rotor's anisotropic bearings")]
    FormNotApplicable,
    /// The speed is not a finite number.
    #[error("speed {0} rad/s is not a finite number")]
    NonFiniteSpeed(f64),
    /// The global matrix could not be assembled.
    #[error("at {speed} rad/s: {source}")]
    Assembly {
        /// Spin speed [rad/s].
        speed: f64,
        /// The cause.
        source: AssemblyError,
    },
    /// The dynamic stiffness matrix is singular: an undamped rotor at a critical speed.
    #[error("at {speed} rad/s the dynamic stiffness is singular (a critical speed of an undamped rotor?): {source}")]
    Singular {
        /// Spin speed [rad/s].
        speed: f64,
        /// The factorisation failure.
        source: LuError,
    },
    /// The dynamic stiffness is singular to working precision although every pivot passed:
    /// its condition estimate exceeds [`MAX_CONDITION`], so the response (unbounded, or not
    /// unique when the load does not excite the singular mode) cannot be trusted: an undamped
    /// rotor at a critical speed; also a rotor whose parts differ in stiffness by about 1e12
    /// or more (a short, thick shaft on very soft bearings), whose response f64 cannot certify.
    #[error("at {speed} rad/s the dynamic stiffness is singular to working precision (condition number ~{condition:.1e}): a critical speed of an undamped rotor, where the steady-state response is unbounded, or stiffnesses too far apart (~1e12) to certify the response in double precision")]
    NearlySingular {
        /// Spin speed [rad/s].
        speed: f64,
        /// The condition estimate [-].
        condition: f64,
    },
    /// The solve failed its own check: the backward error exceeds [`MAX_BACKWARD_ERROR`].
    #[error("at {speed} rad/s the solve fails its self-check: backward error {backward_error:.1e} (at most {MAX_BACKWARD_ERROR:.0e} accepted), residual {residual:.1e}")]
    Unverified {
        /// Spin speed [rad/s].
        speed: f64,
        /// Relative residual `||K q - F|| / ||F||` [-].
        residual: f64,
        /// Normwise backward error [-].
        backward_error: f64,
    },
    /// The solution overflowed.
    #[error("at {speed} rad/s the response is not finite")]
    NonFiniteSolution {
        /// Spin speed [rad/s].
        speed: f64,
    },
}

/// Preallocated storage for one formulation.
#[derive(Debug, Clone)]
struct Workspace<const N: usize> {
    k: BlockTridiagonal<N>,
    fast: BlockLu<N>,
    lu: BandLu,
    f: Vec<Complex64>,
    q: Vec<Complex64>,
    r: Vec<Complex64>,
    /// Points that needed the banded-LU fallback.
    fallbacks: usize,
    /// A fixed pseudo-random right-hand side (zero on rigidly supported DOFs) and its
    /// solution, for the condition estimate `||K|| ||K^-1 probe|| / ||probe||`.
    probe: Vec<Complex64>,
    probe_inf: f64,
    z: Vec<Complex64>,
}

impl<const N: usize> Workspace<N> {
    fn new(nodes: usize, fixed: impl Fn(usize) -> bool) -> Self {
        let z = vec![Complex64::new(0.0, 0.0); N * nodes];
        // Entries of modulus ~1 with scattered phases: a null vector of K is never orthogonal
        // to it in practice, so `K^-1 probe` grows like `1 / sigma_min` near a singularity.
        let mut seed = 0x2545_F491_4F6C_DD1Du64;
        let probe: Vec<Complex64> = (0..N * nodes)
            .map(|i| {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let phase = (seed >> 11) as f64 / (1u64 << 53) as f64 * std::f64::consts::TAU;
                if fixed(i) {
                    Complex64::new(0.0, 0.0)
                } else {
                    Complex64::from_polar(1.0, phase)
                }
            })
            .collect();
        Workspace {
            k: BlockTridiagonal::zeros(nodes),
            fast: BlockLu::new(nodes),
            lu: BandLu::new::<N>(nodes),
            f: z.clone(),
            q: z.clone(),
            r: z.clone(),
            fallbacks: 0,
            probe_inf: inf_norm_cabs1(&probe),
            probe,
            z,
        }
    }

    /// `||K||_inf ||K^-1 probe||_inf / ||probe||_inf` (with `|re| + |im|` entries), from the
    /// solved probe in `z`: a lower bound of the condition number within a factor ~2, and
    /// within a modest factor of it (the probe's component along the smallest singular
    /// vector is ~1 / sqrt(dofs)).
    fn condition_estimate(&self, k_norm: f64, z_inf: f64) -> f64 {
        if self.probe_inf == 0.0 {
            return 1.0;
        }
        k_norm * z_inf / self.probe_inf
    }

    /// Solves `K q = f` (with `k` and `f` filled; `fnorm = ||f||_2`) and returns the relative
    /// residual `||f - K q|| / ||f||` and the normwise backward error, after the checks: a
    /// condition estimate above [`MAX_CONDITION`] is [`ResponseError::NearlySingular`], a
    /// backward error above [`MAX_BACKWARD_ERROR`] is [`ResponseError::Unverified`].
    fn solve(&mut self, speed: f64, fnorm: f64) -> Result<(f64, f64), ResponseError> {
        if fnorm == 0.0 {
            self.q
                .iter_mut()
                .for_each(|z| *z = Complex64::new(0.0, 0.0));
            return Ok((0.0, 0.0));
        }
        // Both norms serve the fast path's acceptance and the condition estimate.
        let k_norm = self.k.inf_norm_cabs1();
        let f_inf = inf_norm_cabs1(&self.f);
        let solved = self.solve_unchecked(speed, fnorm, k_norm, f_inf)?;
        let (q_inf, z_inf) = (inf_norm_cabs1(&self.q), inf_norm_cabs1(&self.z));
        self.check(speed, k_norm, f_inf, q_inf, z_inf, solved)
    }

    /// The checks on a solve (`k_norm`, `f_inf`, `q_inf`, `z_inf` the `|re| + |im|` infinity
    /// norms of `K`, `f`, the response and the probe's solution; `(residual,
    /// backward_error)` of the solve).
    fn check(
        &self,
        speed: f64,
        k_norm: f64,
        f_inf: f64,
        q_inf: f64,
        z_inf: f64,
        (residual, backward_error): (f64, f64),
    ) -> Result<(f64, f64), ResponseError> {
        if f_inf > 0.0 {
            // Both the probe's and the load's amplification: the load's alone misses a
            // singular K whose null vector the load happens not to excite (the response
            // is then not unique, its mode component set by rounding).
            let condition = self
                .condition_estimate(k_norm, z_inf)
                .max(k_norm * q_inf / f_inf);
            // NaN fails too.
            if condition.is_nan() || condition > MAX_CONDITION {
                return Err(ResponseError::NearlySingular { speed, condition });
            }
        }
        if backward_error.is_nan() || backward_error > MAX_BACKWARD_ERROR {
            return Err(ResponseError::Unverified {
                speed,
                residual,
                backward_error,
            });
        }
        Ok((residual, backward_error))
    }

    /// [`Self::check`] of a solve the first path accepted.
    fn check_accepted(
        &self,
        speed: f64,
        f_inf: f64,
        a: &Accepted,
    ) -> Result<(f64, f64), ResponseError> {
        let solved = (a.residual, a.backward_error);
        self.check(speed, a.k_norm, f_inf, a.q_inf, a.z_inf, solved)
    }

    /// The solve itself (`f != 0`; `k_norm`, `f_inf` the `|re| + |im|` infinity norms of `K`
    /// and `f`).
    ///
    /// Fast path: block LU, accepted when its backward error (computed in f64, in the
    /// `|re| + |im|` infinity norm) is at rounding level, which makes the answer as good as
    /// any backward-stable solve of the assembled f64 matrix. Otherwise: banded LU with
    /// partial pivoting and iterative refinement with residuals in double-double arithmetic
    /// (see `BlockTridiagonal::residual_extended`).
    fn solve_unchecked(
        &mut self,
        speed: f64,
        fnorm: f64,
        k_norm: f64,
        f_inf: f64,
    ) -> Result<(f64, f64), ResponseError> {
        self.q.copy_from_slice(&self.f);
        self.z.copy_from_slice(&self.probe);
        if self
            .fast
            .solve_with_probe(&self.k, &mut self.q, &mut self.z)
            .is_ok()
        {
            self.k.mul_vec(&self.q, &mut self.r);
            for (r, f) in self.r.iter_mut().zip(&self.f) {
                *r = *f - *r;
            }
            let rn = inf_norm_cabs1(&self.r);
            let scale = k_norm * inf_norm_cabs1(&self.q) + f_inf;
            if rn.is_finite() && rn <= FAST_PATH_BACKWARD_ERROR * scale {
                let rnorm = norm(&self.r);
                return Ok((rnorm / fnorm, rn / scale));
            }
        }
        self.fallbacks += 1;
        self.lu
            .factor(&self.k)
            .map_err(|source| ResponseError::Singular { speed, source })?;
        self.q.copy_from_slice(&self.f);
        self.lu.solve_in_place(&mut self.q);
        self.z.copy_from_slice(&self.probe);
        self.lu.solve_in_place(&mut self.z);
        for _ in 0..MAX_REFINEMENTS {
            self.k.residual_extended(&self.q, &self.f, &mut self.r);
            self.lu.solve_in_place(&mut self.r);
            for (q, d) in self.q.iter_mut().zip(&self.r) {
                *q += *d;
            }
            let (dn, qn) = (norm(&self.r), norm(&self.q));
            if dn.is_nan() || dn <= f64::EPSILON * qn {
                break;
            }
        }
        if !self.q.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
            return Err(ResponseError::NonFiniteSolution { speed });
        }
        self.k.residual_extended(&self.q, &self.f, &mut self.r);
        let rnorm = norm(&self.r);
        Ok((
            rnorm / fnorm,
            rnorm / (self.k.frobenius_norm() * norm(&self.q) + fnorm),
        ))
    }
}

/// The largest condition estimate (`||K|| ||K^-1 v|| / ||v||` for the load and a fixed
/// pseudo-random probe `v`, inf-norms) for which a response is returned: beyond it
/// (`eps * 1e12 ~ 2e-4`) fewer than four digits are certain, and a polished critical speed of
/// an undamped rotor (estimate ~1e14 to 1e16) is reported as
/// [`ResponseError::NearlySingular`] instead of a number.
pub const MAX_CONDITION: f64 = 1e12;

/// The largest normwise backward error of an accepted solve. A healthy solve gives ~1e-17;
/// anything near this bound means the factorisation broke down
/// ([`ResponseError::Unverified`]).
pub const MAX_BACKWARD_ERROR: f64 = 1e-12;

/// Refinement steps at most; each gains about `-log10(eps * cond)` digits, so three suffice
/// whenever `cond < 1e10` and the loop stops as soon as the correction is below rounding.
const MAX_REFINEMENTS: usize = 3;

#[derive(Debug, Clone)]
enum Engine {
    /// The complex workspace (fallbacks and their storage) and the forward-chain path tried
    /// first (`None` only in the tests' reference sweepers).
    Complex(Box<Workspace<2>>, Option<Box<ForwardPath>>),
    /// The plane workspace (fallbacks and their storage) and the forward/backward path
    /// tried first (`None`: too many anisotropic bearings for it).
    Plane(Box<Workspace<4>>, Option<Box<CircularPath>>),
}

/// The unbalance-response solver of one rotor: all storage is allocated at construction, and
/// [`ResponseSolver::solve`] does no heap allocation, so solving many speeds costs only
/// arithmetic.
#[derive(Debug, Clone)]
pub(crate) struct ResponseSolver<'r> {
    rotor: &'r Rotor,
    elements: ElementCache,
    engine: Engine,
}

impl<'r> ResponseSolver<'r> {
    /// A solver for `rotor` in `form`, after the rotor's checks.
    pub(crate) fn new(rotor: &'r Rotor, form: Form) -> Result<Self, ResponseError> {
        rotor.validate()?;
        if let Some((element, torque)) = rotor.torque_element() {
            return Err(ResponseError::Torque { element, torque });
        }
        if rotor.unbalances.is_empty() {
            return Err(ResponseError::NoUnbalance);
        }
        if form == Form::Complex && !rotor.is_isotropic() {
            return Err(ResponseError::FormNotApplicable);
        }
        Ok(Self::build(rotor, form))
    }

    /// Construction after validation; infallible.
    pub(crate) fn build(rotor: &'r Rotor, form: Form) -> Self {
        let nodes = rotor.node_count();
        let elements = ElementCache::new(rotor);
        let engine = match form {
            Form::Complex => Engine::Complex(
                Box::new(Workspace::new(nodes, |i| {
                    is_fixed::<2, ComplexForm>(rotor, i / 2, i % 2)
                })),
                Some(Box::new(ForwardPath::new(rotor))),
            ),
            Form::RealPlane => {
                let w = Workspace::new(nodes, |i| is_fixed::<4, PlaneForm>(rotor, i / 4, i % 4));
                let split = CircularPath::new(rotor, &w.probe, &elements).map(Box::new);
                Engine::Plane(Box::new(w), split)
            }
        };
        ResponseSolver {
            rotor,
            elements,
            engine,
        }
    }

    /// Drops the fast path, so that the real-plane form solves as before it (block LU,
    /// banded LU): the reference of the tests.
    #[cfg(test)]
    pub(crate) fn without_fast_path(mut self) -> Self {
        match &mut self.engine {
            Engine::Plane(_, fast) => *fast = None,
            Engine::Complex(_, chain) => *chain = None,
        }
        self
    }

    /// How many points the condensation onto the bearing nodes did not solve (the spiked
    /// chains took over): a diagnostic of the tests.
    #[cfg(test)]
    pub(crate) fn condensed_misses(&self) -> usize {
        match &self.engine {
            Engine::Plane(_, Some(s)) => s.condensed_misses,
            _ => 0,
        }
    }

    /// The rotor.
    pub(crate) fn rotor(&self) -> &'r Rotor {
        self.rotor
    }

    /// The formulation in use.
    pub(crate) fn form(&self) -> Form {
        match self.engine {
            Engine::Complex(..) => Form::Complex,
            Engine::Plane(..) => Form::RealPlane,
        }
    }

    /// Points since construction that needed the banded LU with refinement.
    pub(crate) fn fallback_points(&self) -> usize {
        match &self.engine {
            Engine::Complex(w, _) => w.fallbacks,
            Engine::Plane(w, _) => w.fallbacks,
        }
    }

    /// Points since construction that the fast path did not accept.
    pub(crate) fn fast_path_misses(&self) -> usize {
        match &self.engine {
            Engine::Plane(_, Some(s)) => s.misses,
            Engine::Complex(_, Some(s)) => s.misses,
            _ => 0,
        }
    }

    /// Solves at spin `speed` [rad/s] and writes every node's amplitudes into `nodes` (no
    /// allocation); returns the relative residual and the backward error of the solve. At
    /// `speed = 0` the unbalance force vanishes and the response is exactly zero.
    // Inlined into its one caller, `results::Sweeper::solve`, so a point costs what it cost
    // when the two were one function (callgrind instruction counts).
    #[inline(always)]
    pub(crate) fn solve<T: PlaneAmplitudes>(
        &mut self,
        speed: f64,
        nodes: &mut [T],
    ) -> Result<(f64, f64), ResponseError> {
        if !speed.is_finite() {
            return Err(ResponseError::NonFiniteSpeed(speed));
        }
        let rotor = self.rotor;
        let assembly = |source| ResponseError::Assembly { speed, source };
        let (residual, backward_error) = match &mut self.engine {
            Engine::Complex(w, Some(chain)) => {
                let (load, fnorm, f_inf) = chain.load(speed);
                w.f.copy_from_slice(load);
                if fnorm > 0.0 {
                    self.elements
                        .evaluate_complex(speed, speed)
                        .map_err(assembly)?;
                    if let Some(a) = chain.try_solve(
                        rotor,
                        speed,
                        &self.elements,
                        fnorm,
                        f_inf,
                        &w.probe,
                        &mut w.q,
                        &mut w.z,
                    ) {
                        let res = w.check_accepted(speed, f_inf, &a)?;
                        complex_nodes(&w.q, nodes);
                        return Ok(res);
                    }
                    assemble_complex_from_evaluated(rotor, speed, speed, &self.elements, &mut w.k);
                }
                let res = w.solve(speed, fnorm)?;
                complex_nodes(&w.q, nodes);
                res
            }
            Engine::Complex(w, None) => {
                unbalance_loads_complex(rotor, speed, &mut w.f);
                let fnorm = norm(&w.f);
                if fnorm > 0.0 {
                    assemble_complex_cached(rotor, speed, speed, &mut self.elements, &mut w.k)
                        .map_err(assembly)?;
                }
                let res = w.solve(speed, fnorm)?;
                complex_nodes(&w.q, nodes);
                res
            }
            Engine::Plane(w, Some(split)) => {
                let (fnorm, f_inf) = split.load(speed);
                if fnorm > 0.0 {
                    // The rotor was validated at construction and cannot have changed.
                    self.elements
                        .evaluate_plane(speed, speed)
                        .map_err(assembly)?;
                    if let Some(a) =
                        split.try_solve(rotor, speed, &self.elements, fnorm, f_inf, nodes)
                    {
                        let res = w.check_accepted(speed, f_inf, &a)?;
                        return Ok(res);
                    }
                    assemble_plane_from_evaluated(rotor, speed, speed, &self.elements, &mut w.k);
                }
                // The plane form as before (block LU, banded LU), with its own load vector.
                unbalance_loads_plane(rotor, speed, &mut w.f);
                let res = w.solve(speed, norm(&w.f))?;
                plane_nodes(&w.q, nodes);
                res
            }
            Engine::Plane(w, None) => {
                unbalance_loads_plane(rotor, speed, &mut w.f);
                let fnorm = norm(&w.f);
                if fnorm > 0.0 {
                    assemble_plane_cached(rotor, speed, speed, &mut self.elements, &mut w.k)
                        .map_err(assembly)?;
                }
                let res = w.solve(speed, fnorm)?;
                plane_nodes(&w.q, nodes);
                res
            }
        };
        Ok((residual, backward_error))
    }
}
