//! The response solver's first path for the real-plane form: the system in forward/backward
//! coordinates ([`CircularStiffness`]), solved by condensation onto the bearing nodes
//! ([`SegmentLu`]) or else by the spiked chains ([`SpikedLu`]), accepted on the backward error of
//! the ORIGINAL plane system.

mod check;

use super::accept::{Accepted, FAST_PATH_BACKWARD_ERROR};
use super::nodes::PlaneAmplitudes;
use crate::assembly::unbalance_loads::UnbalanceLoads;
use crate::assembly::{CircularStiffness, ElementCache};
use crate::linalg::norms::norm;
use crate::linalg::segment_lu::SegmentLu;
use crate::linalg::spiked_lu::{ChainLu, CircularRhs, CircularSolution, SpikedLu};
use crate::model::Rotor;
use check::{lanes, max, plane_moduli, CircularCheck};
use num_complex::Complex64;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// Storage of the forward/backward path (allocated once a sweeper).
#[derive(Debug, Clone)]
pub(crate) struct CircularPath {
    k: CircularStiffness,
    /// Condensation onto the bearing nodes (real arithmetic between them), tried first
    /// (`None`: no bearings, or too many bearing nodes).
    condensed: Option<SegmentLu>,
    /// The spiked chains, when the condensation is not accepted or not available.
    lu: SpikedLu,
    /// The load in forward/backward coordinates (`unbalance_loads_complex`, which is exactly
    /// the plane `F_X`) and the plane probe `p` as `T^-1 p`.
    rhs: CircularRhs,
    /// The response `(f, g)` and the probe's solution.
    sol: CircularSolution,
    /// The self-check's view of `k`.
    check: CircularCheck,
    /// Points whose solve this path did not accept (the plane form took over).
    pub(crate) misses: usize,
    /// The unbalance loads, prepared.
    unbalance: UnbalanceLoads,
    /// Points the condensation did not solve to rounding level (the spiked chains took over).
    pub(crate) condensed_misses: usize,
}

/// The condensation's own acceptance, stricter than [`FAST_PATH_BACKWARD_ERROR`]: it
/// eliminates each segment between bearings from one end, without the bearings' support, so
/// near a resonance of a segment clamped at its bearing nodes its backward error grows (to
/// ~1e-15 where the chains along the whole shaft stay below ~4e-16); such points go to the
/// spiked chains, which keeps the circular path's answers as good as before.
const CONDENSED_BACKWARD_ERROR: f64 = 2.0 * f64::EPSILON;

impl CircularPath {
    /// `None` when the rotor has too many anisotropic bearings for the capacitance system.
    /// `probe` is the plane form's fixed condition probe (`4 nodes` entries); `cache` the
    /// element cache the solves will be given.
    pub(crate) fn new(rotor: &Rotor, probe: &[Complex64], cache: &ElementCache) -> Option<Self> {
        let k = CircularStiffness::new(rotor);
        let lu = SpikedLu::new(&k)?;
        let condensed = SegmentLu::new(rotor, &k);
        let check = CircularCheck::new(rotor, &k, cache);
        let n = rotor.node_count();
        let z = vec![ZERO; 2 * n];
        let (mut pf, mut pb) = (z.clone(), z.clone());
        let i = Complex64::i();
        for node in 0..n {
            for d in 0..2 {
                let (x, y) = (probe[4 * node + d], probe[4 * node + d + 2]);
                pf[2 * node + d] = (x + i * y) * 0.5;
                pb[2 * node + d] = (x - i * y) * 0.5;
            }
        }
        Some(CircularPath {
            k,
            condensed,
            lu,
            rhs: CircularRhs { load: z, pf, pb },
            sol: CircularSolution::new(n),
            check,
            misses: 0,
            unbalance: UnbalanceLoads::new(rotor),
            condensed_misses: 0,
        })
    }

    /// Computes the unbalance load at spin `speed` [rad/s] and returns the 2-norm and the
    /// `|re| + |im|` infinity norm of the PLANE load `(F_X, 0, -i F_X, 0)` a node: `sqrt(2)`
    /// times, and equal to, those of the forward load.
    /// Only the translations of the unbalanced nodes are loaded, so the norms are taken
    /// over those entries (the zeros elsewhere change neither).
    #[inline]
    pub(crate) fn load(&mut self, speed: f64) -> (f64, f64) {
        self.unbalance.write(speed, &mut self.rhs.load);
        let (two_norm, inf) = loaded_norms(&self.rhs.load, self.unbalance.loaded());
        (std::f64::consts::SQRT_2 * two_norm, inf)
    }

    /// Solves at spin = whirl `speed` [rad/s] (after [`Self::load`] at the same speed) with
    /// `cache` evaluated in the plane form there, for the plane load with `f_norm = ||f||_2 > 0`
    /// and `f_inf` its `|re| + |im|` infinity norm, and writes every node's response into
    /// `nodes`. `None` when a pivot vanished or the backward error is not at rounding level
    /// (counted in `misses`; `nodes` is then partly written and must be overwritten).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(crate) fn try_solve<T: PlaneAmplitudes>(
        &mut self,
        rotor: &Rotor,
        speed: f64,
        cache: &ElementCache,
        f_norm: f64,
        f_inf: f64,
        nodes: &mut [T],
    ) -> Option<Accepted> {
        self.k.assemble(rotor, speed, speed, cache);
        if let Some(c) = &mut self.condensed {
            if c.solve_load_and_probe(&self.k, &self.rhs, &mut self.sol)
                .is_ok()
            {
                if let Some(a) = self.accept(cache, f_norm, f_inf, nodes, CONDENSED_BACKWARD_ERROR)
                {
                    return Some(a);
                }
            }
            self.condensed_misses += 1;
        }
        let accepted = match self.lu.factor(&self.k) {
            Ok(()) => {
                self.lu
                    .solve_load_and_probe(&self.k, &self.rhs, &mut self.sol);
                self.accept(cache, f_norm, f_inf, nodes, FAST_PATH_BACKWARD_ERROR)
            }
            Err(_) => None,
        };
        count_miss(&mut self.misses, accepted)
    }

    /// The check of the solution in `sol` (response and probe): `None` when the backward
    /// error is not at rounding level; otherwise every node's response is written to
    /// `nodes`. All norms are those of the PLANE system of the other paths (module doc of
    /// `check`), and the residual so mapped is `F - K q` of the assembled plane system up to
    /// the rounding of `K`'s entries (`K'` is assembled from the same `Kf`, `Kb` as `K`, so
    /// `T K' T^-1 = K + O(eps |K|)`): the acceptance judges the ORIGINAL system.
    fn accept<T: PlaneAmplitudes>(
        &mut self,
        cache: &ElementCache,
        f_norm: f64,
        f_inf: f64,
        nodes: &mut [T],
        bound: f64,
    ) -> Option<Accepted> {
        let (qf, qb, zf, zb) = (&self.sol.qf, &self.sol.qb, &self.sol.zf, &self.sol.zb);
        let load = &self.rhs.load;
        self.check.prepare(cache);
        let k_norm = self.check.plane_inf_norm(&self.k);
        // A NaN in `q` makes the residual NaN, which fails below.
        let (q_inf, z_inf, z_sum) = write_nodes(qf, qb, zf, zb, nodes);
        let scale = k_norm * q_inf + f_inf;
        let (r_inf, r_sq) = self.check.residual_norms(&self.k, load, qf, qb);
        // Every residual entry finite (a NaN makes the sum of squares NaN, an infinity the
        // maximum infinite; finite entries may still overflow the squares, handled below).
        if r_sq.is_nan() || !r_inf.is_finite() || r_inf > bound * scale {
            return None;
        }
        // The squares summed unscaled are exact to rounding in the normal range; outside it,
        // rescale.
        let r_norm = std::f64::consts::SQRT_2
            * if (1e-280..1e280).contains(&r_sq) {
                r_sq.sqrt()
            } else {
                self.check.residual_norm(&self.k, load, qf, qb)
            };
        // A NaN is not a maximum: it fails the condition check through the sum.
        let z_inf = if z_sum.is_finite() { z_inf } else { f64::NAN };
        Some(Accepted {
            k_norm,
            q_inf,
            z_inf,
            residual: r_norm / f_norm,
            backward_error: r_inf / scale,
        })
    }
}

/// Every node's response from the circular parts `(f, g)` of the solution: `X = f + g`,
/// `Y = i (g - f)` (likewise for the slopes; the orbit is the reader's, on demand); in the
/// same pass the plane norms of the solution and of the probe's `(zf,
/// zb)`: `(q_inf, z_inf, z_sum)`, the `|re| + |im|` infinity norms and the probe's sum of
/// moduli (as `check::plane_max_and_sum`, with which the tests compare).
fn write_nodes<T: PlaneAmplitudes>(
    qf: &[Complex64],
    qb: &[Complex64],
    zf: &[Complex64],
    zb: &[Complex64],
    nodes: &mut [T],
) -> (f64, f64, f64) {
    // Lane-wise maxima and sums (module `check`), reduced at the end.
    let (mut q_inf, mut z_inf, mut z_sum) = ([0.0f64; 4], [0.0f64; 4], [0.0f64; 4]);
    let values = qf.chunks_exact(2).zip(qb.chunks_exact(2));
    let probe = zf.chunks_exact(2).zip(zb.chunks_exact(2));
    for (node, ((out, (x, g)), (u, v))) in nodes.iter_mut().zip(values).zip(probe).enumerate() {
        let (m, p) = (
            plane_moduli(lanes(x), lanes(g)),
            plane_moduli(lanes(u), lanes(v)),
        );
        for j in 0..4 {
            q_inf[j] = max(q_inf[j], m[j]);
            z_inf[j] = max(z_inf[j], p[j]);
            z_sum[j] += p[j];
        }
        let (dif, dif_slope) = (g[0] - x[0], g[1] - x[1]);
        // `i (g - f)` without multiplying by the zero real part of `i`: the same number for
        // finite entries, up to the sign of a zero (a non-finite one fails the check).
        *out = T::from_plane(
            node,
            x[0] + g[0],
            x[1] + g[1],
            Complex64::new(-dif.im, dif.re),
            Complex64::new(-dif_slope.im, dif_slope.re),
        );
    }
    let largest = |v: [f64; 4]| max(max(v[0], v[1]), max(v[2], v[3]));
    (
        largest(q_inf),
        largest(z_inf),
        (z_sum[0] + z_sum[1]) + (z_sum[2] + z_sum[3]),
    )
}

/// The complex form's (isotropic bearings) first path: its matrix IS the forward chain of
/// [`CircularStiffness`] (real element blocks between nodes), solved by the chain block LU; the
/// general complex 2x2 block LU and the banded LU stay as fallbacks.
#[derive(Debug, Clone)]
pub(crate) struct ForwardPath {
    k: CircularStiffness,
    lu: ChainLu,
    /// The complex-form load (`(Z, Psi)` a node) and residual.
    load: Vec<Complex64>,
    /// The unbalance loads, prepared.
    unbalance: UnbalanceLoads,
    r: Vec<Complex64>,
    /// Points whose solve this path did not accept.
    pub(crate) misses: usize,
}

impl ForwardPath {
    /// For a rotor with isotropic bearings only.
    pub(crate) fn new(rotor: &Rotor) -> Self {
        let k = CircularStiffness::new(rotor);
        let n = rotor.node_count();
        ForwardPath {
            lu: ChainLu::new(k.nodes()),
            k,
            load: vec![ZERO; 2 * n],
            unbalance: UnbalanceLoads::new(rotor),
            r: vec![ZERO; 2 * n],
            misses: 0,
        }
    }

    /// The complex-form load at spin `speed` [rad/s], with its 2-norm and `|re| + |im|`
    /// infinity norm.
    #[inline]
    pub(crate) fn load(&mut self, speed: f64) -> (&[Complex64], f64, f64) {
        self.unbalance.write(speed, &mut self.load);
        let (n2, ni) = loaded_norms(&self.load, self.unbalance.loaded());
        (&self.load, n2, ni)
    }

    /// Solves the complex form at spin = whirl `speed` [rad/s] (after [`Self::load`]) with
    /// `cache` evaluated in the complex form there: `q` gets the response, `z` the probe's
    /// solution (`probe` in, `2 nodes` entries each). `None` (counted) when a pivot vanished
    /// or the backward error is not at rounding level.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(crate) fn try_solve(
        &mut self,
        rotor: &Rotor,
        speed: f64,
        cache: &ElementCache,
        f_norm: f64,
        f_inf: f64,
        probe: &[Complex64],
        q: &mut [Complex64],
        z: &mut [Complex64],
    ) -> Option<Accepted> {
        self.k.assemble_forward(rotor, speed, speed, cache);
        if self.lu.factor(&self.k.forward).is_err() {
            return count_miss(&mut self.misses, None);
        }
        q.copy_from_slice(&self.load);
        z.copy_from_slice(probe);
        self.lu.solve2(&self.k.forward, q, z);
        let k_norm = self.k.forward_residual(&self.load, q, &mut self.r);
        let (q_inf, _) = max_and_sum(q);
        let z_norms = max_and_sum(z);
        let r_norms = max_and_sum(&self.r);
        let accepted = accept(k_norm, q_inf, z_norms, r_norms, f_inf, f_norm, &self.r);
        count_miss(&mut self.misses, accepted)
    }
}

/// The 2-norm and the `|re| + |im|` infinity norm of a load that is zero except on the
/// translations of the nodes `loaded` (the zeros elsewhere change neither), the 2-norm scaled
/// against overflow and underflow of the squares.
#[inline]
fn loaded_norms(load: &[Complex64], loaded: &[usize]) -> (f64, f64) {
    let entries = || loaded.iter().map(|&n| load[2 * n]);
    let (big, inf) = entries().fold((0.0f64, 0.0f64), |(m, i), z| {
        (
            m.max(z.re.abs()).max(z.im.abs()),
            i.max(z.re.abs() + z.im.abs()),
        )
    });
    if big == 0.0 || !big.is_finite() {
        return (big, inf);
    }
    let s = 1.0 / big;
    let sum: f64 = entries()
        .map(|z| (z.re * s).powi(2) + (z.im * s).powi(2))
        .sum();
    (big * sum.sqrt(), inf)
}

/// Counts a point the first path did not accept, and hands the result on.
#[inline]
fn count_miss(misses: &mut usize, accepted: Option<Accepted>) -> Option<Accepted> {
    if accepted.is_none() {
        *misses += 1;
    }
    accepted
}

/// The forward chain's acceptance (the circular path has its own check pass): `(max, sum)` of
/// the `|re| + |im|` moduli of the probe solution and of the residual `r`; accepted when the
/// normwise backward error `||r|| / (||K|| ||q|| + ||f||)` (infinity norms) is at rounding
/// level.
#[inline]
fn accept(
    k_norm: f64,
    q_inf: f64,
    (z_inf, z_sum): (f64, f64),
    (r_inf, r_sum): (f64, f64),
    f_inf: f64,
    f_norm: f64,
    r: &[Complex64],
) -> Option<Accepted> {
    // A NaN is not a maximum: it fails the checks through the sums.
    let z_inf = if z_sum.is_finite() { z_inf } else { f64::NAN };
    let scale = k_norm * q_inf + f_inf;
    if !(r_sum.is_finite() && r_inf <= FAST_PATH_BACKWARD_ERROR * scale) {
        return None;
    }
    Some(Accepted {
        k_norm,
        q_inf,
        z_inf,
        residual: norm(r) / f_norm,
        backward_error: r_inf / scale,
    })
}

/// The `|re| + |im|` infinity norm of `v` and the sum of those moduli.
#[inline]
fn max_and_sum(v: &[Complex64]) -> (f64, f64) {
    let (mut max, mut sum) = (0.0f64, 0.0f64);
    for z in v {
        let a = z.re.abs() + z.im.abs();
        sum += a;
        if a > max {
            max = a;
        }
    }
    (max, sum)
}

#[cfg(test)]
mod tests {
    use super::check::plane_max_and_sum;
    use super::*;
    use crate::results::NodeResponse;

    /// The fused output pass against the plane vectors it stands for: the norms of
    /// `plane_max_and_sum`, and the node results of the plane amplitudes.
    #[test]
    fn node_output_and_its_norms_are_those_of_the_plane_vectors() {
        let n = 7;
        let wave = |a: f64, b: f64| -> Vec<Complex64> {
            (0..2 * n)
                .map(|j| Complex64::new((a * j as f64).sin(), (b * j as f64 + 0.3).cos()))
                .collect()
        };
        let (qf, qb, zf, zb) = (
            wave(0.7, 1.1),
            wave(-0.4, 2.3),
            wave(1.3, 0.1),
            wave(2.9, -0.8),
        );
        let mut nodes: Vec<NodeResponse> = (0..n).map(NodeResponse::zero).collect();
        let (q_inf, z_inf, z_sum) = write_nodes(&qf, &qb, &zf, &zb, &mut nodes);
        assert_eq!(q_inf, plane_max_and_sum(&qf, &qb).0);
        let (want_inf, want_sum) = plane_max_and_sum(&zf, &zb);
        assert_eq!(z_inf, want_inf);
        // Summed in another order.
        approx::assert_relative_eq!(z_sum, want_sum, max_relative = 1e-15);
        let i = Complex64::i();
        for (k, out) in nodes.iter().enumerate() {
            let (f, g) = (&qf[2 * k..2 * k + 2], &qb[2 * k..2 * k + 2]);
            let plane = [
                f[0] + g[0],
                f[1] + g[1],
                i * (g[0] - f[0]),
                i * (g[1] - f[1]),
            ];
            let want = NodeResponse::from_plane(k, plane[0], plane[1], plane[2], plane[3]);
            assert_eq!(out.node, k);
            assert_eq!(*out, want);
        }
    }
}
