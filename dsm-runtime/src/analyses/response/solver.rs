//! Steady-state synchronous unbalance response (docs/theory.md section 5): solve
//! `K(omega, omega) q = F(omega)` at whirl = spin.

use crate::linalg::band_lu::{BandLu, LuError};
use crate::linalg::block_lu::BlockLu;
use super::circular_path::{Accepted, ForwardPath, SplitPath};
use crate::assembly::unbalance_loads::{unbalance_loads_complex, unbalance_loads_plane};
use crate::assembly::{
    assemble_complex_cached, assemble_complex_from_evaluated, assemble_plane_cached,
    assemble_plane_from_evaluated, is_fixed, AssemblyError, BlockTridiagonal, ComplexForm,
    ElementCache, Form, PlaneForm,
};
use crate::model::{Rotor, RotorError};
use crate::results::{response_in_element, InteriorError, NodeResponse};
use num_complex::Complex64;
use rayon::prelude::*;

/// Why an unbalance response could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ResponseError {
    /// The rotor is inconsistent.
    #[error(transparent)]
    Rotor(#[from] RotorError),
    /// The rotor has no unbalance, so there is nothing to respond to.
    #[error("the rotor has no unbalance")]
    NoUnbalance,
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

/// The unbalance response at one spin speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// Spin speed `omega` [rad/s] (= whirl speed).
    pub speed: f64,
    /// Relative residual `||K q - F||_2 / ||F||_2` of the solve (0 when `F = 0`). It cannot be
    /// smaller than about `eps ||K|| ||q|| / ||F||`, the effect of rounding `q` to `f64`, which
    /// is large for rotors with short stiff elements (1e-10 for Nelson-McVaugh at 20000 rpm).
    pub residual: f64,
    /// Normwise backward error: how far, relative to the data, the solved system is from the
    /// assembled one (about `1e-17` when healthy). The direct solves (condensation, chains, block
    /// LU) measure it in the infinity norm with `|re| + |im|` entries,
    /// `||K q - F||_inf / (||K||_inf ||q||_inf + ||F||_inf)`, the norm their acceptance uses; the
    /// refined banded-LU fallback (see [`Sweeper::fallback_points`]) in the 2-norm,
    /// `||K q - F||_2 / (||K||_F ||q||_2 + ||F||_2)`. Either is at most [`MAX_BACKWARD_ERROR`].
    pub backward_error: f64,
    /// The formulation that was solved.
    pub form: Form,
    /// The response of every node, by node index.
    pub nodes: Vec<NodeResponse>,
}

impl Response {
    /// The exact response at distance `s` \[m\] from the left end of `element` (see
    /// [`response_in_element`]).
    pub fn in_element(
        &self,
        rotor: &Rotor,
        element: usize,
        s: f64,
    ) -> Result<NodeResponse, InteriorError> {
        let count = rotor.elements.len();
        if element >= count || element + 1 >= self.nodes.len() {
            return Err(InteriorError::NoElement { element, count });
        }
        response_in_element(
            rotor,
            element,
            s,
            self.speed,
            &self.nodes[element],
            &self.nodes[element + 1],
        )
    }
}

/// The unbalance response of `rotor` at spin `speed` [rad/s], in the form the rotor needs
/// (complex for isotropic bearings, real-plane otherwise). Allocates; for many speeds use a
/// [`Sweeper`] or [`sweep`].
pub fn unbalance_response(rotor: &Rotor, speed: f64) -> Result<Response, ResponseError> {
    Ok(Sweeper::new(rotor)?.solve(speed)?.clone())
}

/// As [`unbalance_response`], in a chosen form (the real-plane form is valid for every rotor;
/// the complex form only for isotropic bearings).
pub fn unbalance_response_in(
    rotor: &Rotor,
    speed: f64,
    form: Form,
) -> Result<Response, ResponseError> {
    Ok(Sweeper::with_form(rotor, form)?.solve(speed)?.clone())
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

/// Largest normwise backward error (in units of the data) the block LU may leave; above it
/// the banded LU with refinement takes over. A backward-stable solve gives a few `eps`.
pub(super) const FAST_PATH_BACKWARD_ERROR: f64 = 64.0 * f64::EPSILON;

pub(super) fn inf_norm_cabs1(v: &[Complex64]) -> f64 {
    v.iter().fold(0.0f64, |m, z| m.max(z.re.abs() + z.im.abs()))
}

pub(super) fn norm(v: &[Complex64]) -> f64 {
    // Scaled by the largest component against overflow of the squares for huge amplitudes
    // (no `hypot` a entry: this runs several times a point).
    let m = v
        .iter()
        .fold(0.0f64, |m, z| m.max(z.re.abs()).max(z.im.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    let inv = 1.0 / m;
    m * v
        .iter()
        .map(|z| {
            let (re, im) = (z.re * inv, z.im * inv);
            re * re + im * im
        })
        .sum::<f64>()
        .sqrt()
}

#[derive(Debug, Clone)]
enum Engine {
    /// The complex workspace (fallbacks and their storage) and the forward-chain path tried
    /// first (`None` only in the tests' reference sweepers).
    Complex(Box<Workspace<2>>, Option<Box<ForwardPath>>),
    /// The plane workspace (fallbacks and their storage) and the forward/backward path
    /// tried first (`None`: too many anisotropic bearings for it).
    Plane(Box<Workspace<4>>, Option<Box<SplitPath>>),
}

/// A reusable unbalance-response solver for one rotor: all storage is allocated in
/// [`Sweeper::new`], and [`Sweeper::solve`] does no heap allocation, so sweeping many speeds
/// costs only arithmetic.
#[derive(Debug, Clone)]
pub struct Sweeper<'r> {
    rotor: &'r Rotor,
    elements: ElementCache,
    engine: Engine,
    response: Response,
}

impl<'r> Sweeper<'r> {
    /// A solver for `rotor` in the form it needs ([`Form::for_rotor`]).
    pub fn new(rotor: &'r Rotor) -> Result<Self, ResponseError> {
        Self::with_form(rotor, Form::for_rotor(rotor))
    }

    /// A solver for `rotor` in `form`.
    pub fn with_form(rotor: &'r Rotor, form: Form) -> Result<Self, ResponseError> {
        rotor.validate()?;
        if rotor.unbalances.is_empty() {
            return Err(ResponseError::NoUnbalance);
        }
        if form == Form::Complex && !rotor.is_isotropic() {
            return Err(ResponseError::FormNotApplicable);
        }
        Ok(Self::build(rotor, form))
    }

    /// Construction after validation; infallible.
    fn build(rotor: &'r Rotor, form: Form) -> Self {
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
                let split = SplitPath::new(rotor, &w.probe, &elements).map(Box::new);
                Engine::Plane(Box::new(w), split)
            }
        };
        let response = Response {
            speed: 0.0,
            residual: 0.0,
            backward_error: 0.0,
            form,
            nodes: (0..nodes).map(NodeResponse::zero).collect(),
        };
        Sweeper {
            rotor,
            elements,
            engine,
            response,
        }
    }

    /// Drops the forward/backward path, so that the real-plane form solves as before it
    /// (block LU, banded LU): the reference of the tests.
    #[cfg(test)]
    pub(crate) fn without_split_path(mut self) -> Self {
        match &mut self.engine {
            Engine::Plane(_, split) => *split = None,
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
    pub fn rotor(&self) -> &'r Rotor {
        self.rotor
    }

    /// The formulation in use.
    pub fn form(&self) -> Form {
        self.response.form
    }

    /// How many points since construction the block LU could not solve to rounding level,
    /// so that the banded LU with refinement took over (a diagnostic of the solver path).
    pub fn fallback_points(&self) -> usize {
        match &self.engine {
            Engine::Complex(w, _) => w.fallbacks,
            Engine::Plane(w, _) => w.fallbacks,
        }
    }

    /// How many points since construction the first path did not accept (the forward/backward
    /// chains of the real-plane form, the forward chain of the complex form), so that the
    /// general block LU (and, if needed, the banded LU) took over (a diagnostic of the solver
    /// path).
    pub fn split_misses(&self) -> usize {
        match &self.engine {
            Engine::Plane(_, Some(s)) => s.misses,
            Engine::Complex(_, Some(s)) => s.misses,
            _ => 0,
        }
    }

    /// The response at spin `speed` [rad/s], computed into internal storage (no allocation).
    /// At `speed = 0` the unbalance force vanishes and the response is exactly zero.
    pub fn solve(&mut self, speed: f64) -> Result<&Response, ResponseError> {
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
                        complex_nodes(&w.q, &mut self.response.nodes);
                        return Ok(self.finish(speed, res));
                    }
                    assemble_complex_from_evaluated(rotor, speed, speed, &self.elements, &mut w.k);
                }
                let res = w.solve(speed, fnorm)?;
                complex_nodes(&w.q, &mut self.response.nodes);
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
                complex_nodes(&w.q, &mut self.response.nodes);
                res
            }
            Engine::Plane(w, Some(split)) => {
                let (fnorm, f_inf) = split.load(speed);
                if fnorm > 0.0 {
                    // The rotor was validated at construction and cannot have changed.
                    self.elements
                        .evaluate_plane(speed, speed)
                        .map_err(assembly)?;
                    if let Some(a) = split.try_solve(
                        rotor,
                        speed,
                        &self.elements,
                        fnorm,
                        f_inf,
                        &mut self.response.nodes,
                    ) {
                        let res = w.check_accepted(speed, f_inf, &a)?;
                        return Ok(self.finish(speed, res));
                    }
                    assemble_plane_from_evaluated(rotor, speed, speed, &self.elements, &mut w.k);
                }
                // The plane form as before (block LU, banded LU), with its own load vector.
                unbalance_loads_plane(rotor, speed, &mut w.f);
                let res = w.solve(speed, norm(&w.f))?;
                plane_nodes(&w.q, &mut self.response.nodes);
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
                plane_nodes(&w.q, &mut self.response.nodes);
                res
            }
        };
        Ok(self.finish(speed, (residual, backward_error)))
    }

    /// Stamps the solved point (nodes already written) with its speed and check figures.
    fn finish(&mut self, speed: f64, (residual, backward_error): (f64, f64)) -> &Response {
        self.response.speed = speed;
        self.response.residual = residual;
        self.response.backward_error = backward_error;
        &self.response
    }

    /// Computes every speed of `out` into `out` (no allocation).
    fn fill(
        &mut self,
        speeds: &[f64],
        residuals: &mut [f64],
        nodes: &mut [NodeResponse],
        errors: &mut [Option<ResponseError>],
    ) {
        let nn = self.response.nodes.len();
        for (i, &w) in speeds.iter().enumerate() {
            let slot = &mut nodes[i * nn..(i + 1) * nn];
            match self.solve(w) {
                Ok(r) => {
                    residuals[i] = r.residual;
                    slot.copy_from_slice(&r.nodes);
                    errors[i] = None;
                }
                Err(e) => {
                    residuals[i] = f64::NAN;
                    for (n, s) in slot.iter_mut().enumerate() {
                        *s = NodeResponse::zero(n);
                    }
                    errors[i] = Some(e);
                }
            }
        }
    }
}

/// Node results from the complex-form solution `q` (`(Z, Psi)` a node).
fn complex_nodes(q: &[Complex64], nodes: &mut [NodeResponse]) {
    for (n, out) in nodes.iter_mut().enumerate() {
        *out = NodeResponse::from_complex(n, q[2 * n], q[2 * n + 1]);
    }
}

/// Node results from the plane-form solution `q` (`(X, a, Y, b)` a node).
fn plane_nodes(q: &[Complex64], nodes: &mut [NodeResponse]) {
    for (n, (out, q)) in nodes.iter_mut().zip(q.chunks_exact(4)).enumerate() {
        *out = NodeResponse::from_plane(n, q[0], q[1], q[2], q[3]);
    }
}

/// Responses at many speeds, stored flat (point-major) so a sweep allocates once.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseSweep {
    /// Spin speeds [rad/s].
    pub speeds: Vec<f64>,
    /// Relative residual of every point; meaningless where the point failed, so it is only
    /// handed out through [`ResponseSweep::point`].
    residuals: Vec<f64>,
    /// The formulation.
    pub form: Form,
    nodes_per_point: usize,
    nodes: Vec<NodeResponse>,
    errors: Vec<Option<ResponseError>>,
}

/// One point of a [`ResponseSweep`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepPoint<'a> {
    /// Spin speed [rad/s].
    pub speed: f64,
    /// Relative residual.
    pub residual: f64,
    /// The response of every node.
    pub nodes: &'a [NodeResponse],
}

impl ResponseSweep {
    fn allocate(rotor: &Rotor, form: Form, speeds: &[f64]) -> Self {
        let nn = rotor.node_count();
        let n = speeds.len();
        ResponseSweep {
            speeds: speeds.to_vec(),
            residuals: vec![0.0; n],
            form,
            nodes_per_point: nn,
            nodes: (0..n * nn).map(|k| NodeResponse::zero(k % nn)).collect(),
            errors: vec![None; n],
        }
    }

    /// [`Self::allocate`] with the node storage written by rayon's threads: on this VM first
    /// touching fresh pages costs ~2 us a 4 KiB page (13.5 ms for 10000 points of
    /// Nelson-McVaugh, a fifth of the serial sweep), which done on one thread capped the
    /// 2-thread speed-up near 1.5x.
    fn allocate_parallel(rotor: &Rotor, form: Form, speeds: &[f64]) -> Self {
        let nn = rotor.node_count();
        let n = speeds.len();
        let mut nodes = Vec::with_capacity(n * nn);
        (0..n * nn)
            .into_par_iter()
            .with_min_len(CHUNK * nn)
            .map(|k| NodeResponse::zero(k % nn))
            .collect_into_vec(&mut nodes);
        ResponseSweep {
            speeds: speeds.to_vec(),
            residuals: vec![0.0; n],
            form,
            nodes_per_point: nn,
            nodes,
            errors: vec![None; n],
        }
    }

    /// Number of speeds.
    pub fn len(&self) -> usize {
        self.speeds.len()
    }

    /// Whether there are no speeds.
    pub fn is_empty(&self) -> bool {
        self.speeds.is_empty()
    }

    /// Point `i`, or the error that point met.
    pub fn point(&self, i: usize) -> Result<SweepPoint<'_>, &ResponseError> {
        if let Some(e) = &self.errors[i] {
            return Err(e);
        }
        let nn = self.nodes_per_point;
        Ok(SweepPoint {
            speed: self.speeds[i],
            residual: self.residuals[i],
            nodes: &self.nodes[i * nn..(i + 1) * nn],
        })
    }

    /// All points in order.
    pub fn points(&self) -> impl Iterator<Item = Result<SweepPoint<'_>, &ResponseError>> + '_ {
        (0..self.len()).map(move |i| self.point(i))
    }

    /// The largest residual over the successful points (0 if none).
    pub fn max_residual(&self) -> f64 {
        self.residuals
            .iter()
            .filter(|r| !r.is_nan())
            .fold(0.0, |m, &r| m.max(r))
    }
}

/// Unbalance responses at every speed in `speeds` [rad/s], serially. Errors of single points
/// (e.g. an undamped rotor exactly at a critical speed) are kept per point.
pub fn sweep(rotor: &Rotor, speeds: &[f64]) -> Result<ResponseSweep, ResponseError> {
    let mut sw = Sweeper::new(rotor)?;
    let mut out = ResponseSweep::allocate(rotor, sw.form(), speeds);
    sw.fill(
        &out.speeds.clone(),
        &mut out.residuals,
        &mut out.nodes,
        &mut out.errors,
    );
    Ok(out)
}

/// Points a parallel task takes at once: enough to amortise one [`Sweeper`] a task.
const CHUNK: usize = 16;

/// As [`sweep`], on rayon's thread pool. Every point runs exactly the arithmetic of the serial
/// sweep (each point is assembled and factorised from scratch in its own workspace), so the
/// results are bit-identical to [`sweep`].
pub fn sweep_parallel(rotor: &Rotor, speeds: &[f64]) -> Result<ResponseSweep, ResponseError> {
    sweep_parallel_observed(rotor, speeds, &|_| {})
}

/// As [`sweep_parallel`], calling `done(n)` from the worker threads each time `n` more points
/// are finished (for a progress display). The results do not depend on `done`.
pub fn sweep_parallel_observed(
    rotor: &Rotor,
    speeds: &[f64],
    done: &(dyn Fn(usize) + Sync),
) -> Result<ResponseSweep, ResponseError> {
    let form = Sweeper::new(rotor)?.form();
    let mut out = ResponseSweep::allocate_parallel(rotor, form, speeds);
    let nn = out.nodes_per_point;
    let ResponseSweep {
        speeds,
        residuals,
        nodes,
        errors,
        ..
    } = &mut out;
    speeds
        .par_chunks(CHUNK)
        .zip(residuals.par_chunks_mut(CHUNK))
        .zip(nodes.par_chunks_mut(CHUNK * nn))
        .zip(errors.par_chunks_mut(CHUNK))
        .for_each_init(
            || Sweeper::build(rotor, form),
            |sw, (((s, r), n), e)| {
                sw.fill(s, r, n, e);
                done(s.len());
            },
        );
    Ok(out)
}
