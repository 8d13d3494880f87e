//! The unbalance response as a user reads it: the response at one speed ([`Response`]), a
//! reusable solver ([`Sweeper`]) and sweeps over many speeds ([`ResponseSweep`]), packaged
//! from the response analysis.

use super::interior::{response_in_element, InteriorError};
use super::node::NodeResponse;
use crate::analyses::response::{ResponseError, ResponseSolver};
use crate::assembly::Form;
use crate::model::Rotor;
#[cfg(feature = "parallel")]
use rayon::prelude::*;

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
    /// `||K q - F||_2 / (||K||_F ||q||_2 + ||F||_2)`. Either is at most [`MAX_BACKWARD_ERROR`](crate::MAX_BACKWARD_ERROR).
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
pub fn unbalance_response_with(
    rotor: &Rotor,
    speed: f64,
    form: Form,
) -> Result<Response, ResponseError> {
    Ok(Sweeper::with_form(rotor, form)?.solve(speed)?.clone())
}

/// A reusable unbalance-response solver for one rotor: all storage is allocated in
/// [`Sweeper::new`], and [`Sweeper::solve`] does no heap allocation, so sweeping many speeds
/// costs only arithmetic.
#[derive(Debug, Clone)]
pub struct Sweeper<'r> {
    solver: ResponseSolver<'r>,
    response: Response,
}

impl<'r> Sweeper<'r> {
    /// A solver for `rotor` in the form it needs ([`Form::for_rotor`]).
    pub fn new(rotor: &'r Rotor) -> Result<Self, ResponseError> {
        Self::with_form(rotor, Form::for_rotor(rotor))
    }

    /// A solver for `rotor` in `form`.
    pub fn with_form(rotor: &'r Rotor, form: Form) -> Result<Self, ResponseError> {
        Ok(Self::around(ResponseSolver::new(rotor, form)?))
    }

    /// Construction after validation; infallible.
    #[cfg(feature = "parallel")]
    fn build(rotor: &'r Rotor, form: Form) -> Self {
        Self::around(ResponseSolver::build(rotor, form))
    }

    /// The sweeper of `solver`, with a response at rest.
    fn around(solver: ResponseSolver<'r>) -> Self {
        let response = Response {
            speed: 0.0,
            residual: 0.0,
            backward_error: 0.0,
            form: solver.form(),
            nodes: (0..solver.rotor().node_count())
                .map(NodeResponse::zero)
                .collect(),
        };
        Sweeper { solver, response }
    }

    /// Drops the fast path, so that the real-plane form solves as before it (block LU,
    /// banded LU): the reference of the tests.
    #[cfg(test)]
    pub(crate) fn without_fast_path(self) -> Self {
        Self::around(self.solver.without_fast_path())
    }

    /// How many points the condensation onto the bearing nodes did not solve (the spiked
    /// chains took over): a diagnostic of the tests.
    #[cfg(test)]
    pub(crate) fn condensed_misses(&self) -> usize {
        self.solver.condensed_misses()
    }

    /// The rotor.
    pub fn rotor(&self) -> &'r Rotor {
        self.solver.rotor()
    }

    /// The formulation in use.
    pub fn form(&self) -> Form {
        self.response.form
    }

    /// How many points since construction the block LU could not solve to rounding level,
    /// so that the banded LU with refinement took over (a diagnostic of the solver path).
    pub fn fallback_points(&self) -> usize {
        self.solver.fallback_points()
    }

    /// How many points since construction the fast path did not accept (the circular
    /// (forward/backward) chains of the real-plane form, the forward chain of the complex
    /// form), so that the general block LU (and, if needed, the banded LU) took over (a
    /// diagnostic of the solver path).
    pub fn fast_path_misses(&self) -> usize {
        self.solver.fast_path_misses()
    }

    /// The response at spin `speed` [rad/s], computed into internal storage (no allocation).
    /// At `speed = 0` the unbalance force vanishes and the response is exactly zero.
    pub fn solve(&mut self, speed: f64) -> Result<&Response, ResponseError> {
        let (residual, backward_error) = self.solver.solve(speed, &mut self.response.nodes)?;
        self.response.speed = speed;
        self.response.residual = residual;
        self.response.backward_error = backward_error;
        Ok(&self.response)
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

    /// [`Self::allocate`] with the node storage written by rayon's threads: first touching
    /// fresh pages costs ~2 us a 4 KiB page (13.5 ms for 10000 points of Nelson-McVaugh, a
    /// fifth of the serial sweep), which done on one thread capped the 2-thread speed-up
    /// near 1.5x.
    #[cfg(feature = "parallel")]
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
    pub fn point(&self, i: usize) -> Result<SweepPoint<'_>, ResponseError> {
        if let Some(e) = &self.errors[i] {
            return Err(e.clone());
        }
        let nn = self.nodes_per_point;
        Ok(SweepPoint {
            speed: self.speeds[i],
            residual: self.residuals[i],
            nodes: &self.nodes[i * nn..(i + 1) * nn],
        })
    }

    /// All points in order.
    pub fn points(&self) -> impl Iterator<Item = Result<SweepPoint<'_>, ResponseError>> + '_ {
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

/// As [`sweep`], on rayon's thread pool (with the `parallel` feature; without it, on the
/// calling thread). Every point runs exactly the arithmetic of the serial sweep (each point is
/// assembled and factorised from scratch in its own workspace), so the results are
/// bit-identical to [`sweep`].
pub fn sweep_parallel(rotor: &Rotor, speeds: &[f64]) -> Result<ResponseSweep, ResponseError> {
    sweep_parallel_observed(rotor, speeds, &|_| {})
}

/// As [`sweep_parallel`], calling `done(n)` from the worker threads each time `n` more points
/// are finished (for a progress display). The results do not depend on `done`.
#[cfg(feature = "parallel")]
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

/// As [`sweep_parallel`], calling `done(n)` each time `n` more points are finished (for a
/// progress display). The results do not depend on `done`. Without the `parallel` feature the
/// points run in order on the calling thread, in the same chunks as on the thread pool.
#[cfg(not(feature = "parallel"))]
pub fn sweep_parallel_observed(
    rotor: &Rotor,
    speeds: &[f64],
    done: &(dyn Fn(usize) + Sync),
) -> Result<ResponseSweep, ResponseError> {
    let mut sw = Sweeper::new(rotor)?;
    let mut out = ResponseSweep::allocate(rotor, sw.form(), speeds);
    let nn = out.nodes_per_point;
    let ResponseSweep {
        speeds,
        residuals,
        nodes,
        errors,
        ..
    } = &mut out;
    for (((s, r), n), e) in speeds
        .chunks(CHUNK)
        .zip(residuals.chunks_mut(CHUNK))
        .zip(nodes.chunks_mut(CHUNK * nn))
        .zip(errors.chunks_mut(CHUNK))
    {
        sw.fill(s, r, n, e);
        done(s.len());
    }
    Ok(out)
}
