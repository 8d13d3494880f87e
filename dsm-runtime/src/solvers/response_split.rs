//! The response solver's first path for the real-plane form: the system in forward/backward
//! coordinates ([`SplitStiffness`], solved by [`SplitLu`]), accepted on the backward error of
//! the ORIGINAL plane system.

use super::response::{inf_norm_cabs1, norm, FAST_PATH_BACKWARD_ERROR};
use super::split_lu::{ChainLu, SplitLu};
use super::unbalance::unbalance_loads_complex;
use crate::assembly::{ElementCache, SplitStiffness};
use crate::model::Rotor;
use num_complex::Complex64;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// Storage of the forward/backward path (allocated once a sweeper).
#[derive(Debug, Clone)]
pub(crate) struct SplitPath {
    k: SplitStiffness,
    lu: SplitLu,
    /// The load in forward/backward coordinates: forward only (`unbalance_loads_complex`,
    /// which is exactly the plane `F_X`), the backward part vanishes.
    load: Vec<Complex64>,
    /// The response `(f, g)` and the probe's solution, flat `2 nodes` each.
    qf: Vec<Complex64>,
    qb: Vec<Complex64>,
    zf: Vec<Complex64>,
    zb: Vec<Complex64>,
    rf: Vec<Complex64>,
    rb: Vec<Complex64>,
    /// The plane probe `p` as `T^-1 p`.
    pf: Vec<Complex64>,
    pb: Vec<Complex64>,
    /// Points whose solve this path did not accept (the plane form took over).
    pub(crate) misses: usize,
}

/// What an accepted solve hands back: `||K||_inf` (`|re| + |im|`) of the plane matrix, the
/// the norms of the solutions, the relative residual and the backward error.
pub(crate) struct Accepted {
    pub(crate) k_norm: f64,
    /// `|re| + |im|` infinity norms of the plane response and probe solution.
    pub(crate) q_inf: f64,
    pub(crate) z_inf: f64,
    pub(crate) residual: f64,
    pub(crate) backward_error: f64,
}

impl SplitPath {
    /// `None` when the rotor has too many anisotropic bearings for the capacitance system.
    /// `probe` is the plane form's fixed condition probe (`4 nodes` entries).
    pub(crate) fn new(rotor: &Rotor, probe: &[Complex64]) -> Option<Self> {
        let k = SplitStiffness::new(rotor);
        let lu = SplitLu::new(&k)?;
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
        Some(SplitPath {
            k,
            lu,
            load: z.clone(),
            qf: z.clone(),
            qb: z.clone(),
            zf: z.clone(),
            zb: z.clone(),
            rf: z.clone(),
            rb: z,
            pf,
            pb,
            misses: 0,
        })
    }

    /// Computes the unbalance load at spin `speed` [rad/s] and returns the 2-norm and the
    /// `|re| + |im|` infinity norm of the PLANE load `(F_X, 0, -i F_X, 0)` a node: `sqrt(2)`
    /// times, and equal to, those of the forward load.
    pub(crate) fn load(&mut self, rotor: &Rotor, speed: f64) -> (f64, f64) {
        unbalance_loads_complex(rotor, speed, &mut self.load);
        (
            std::f64::consts::SQRT_2 * norm(&self.load),
            inf_norm_cabs1(&self.load),
        )
    }

    /// Solves at spin = whirl `speed` [rad/s] (after [`Self::load`] at the same speed) with
    /// `cache` evaluated in the plane form there,
    /// for the plane load with `f_norm = ||f||_2 > 0` and `f_inf` its `|re| + |im|` infinity
    /// norm. Writes the plane response `q`, the
    /// plane probe solution `z` and the plane residual `r` (`4 nodes` each). `None` when a
    /// pivot vanished or the backward error is not at rounding level (counted in `misses`).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn try_solve(
        &mut self,
        rotor: &Rotor,
        speed: f64,
        cache: &ElementCache,
        f_norm: f64,
        f_inf: f64,
        q: &mut [Complex64],
        z: &mut [Complex64],
        r: &mut [Complex64],
    ) -> Option<Accepted> {
        let accepted = self.solve_and_check(rotor, speed, cache, f_norm, f_inf, q, z, r);
        if accepted.is_none() {
            self.misses += 1;
        }
        accepted
    }

    #[allow(clippy::too_many_arguments)]
    fn solve_and_check(
        &mut self,
        rotor: &Rotor,
        speed: f64,
        cache: &ElementCache,
        f_norm: f64,
        f_inf: f64,
        q: &mut [Complex64],
        z: &mut [Complex64],
        r: &mut [Complex64],
    ) -> Option<Accepted> {
        self.k.assemble(rotor, speed, speed, cache);
        self.lu.factor(&self.k).ok()?;
        self.qf.copy_from_slice(&self.load);
        self.zf.copy_from_slice(&self.pf);
        self.zb.copy_from_slice(&self.pb);
        self.lu.solve_load_and_probe(
            &self.k,
            &mut self.qf,
            &mut self.qb,
            &mut self.zf,
            &mut self.zb,
        );
        let k_norm = self.k.forward_load_residual(
            &self.load,
            &self.qf,
            &self.qb,
            &mut self.rf,
            &mut self.rb,
        );
        // Back to the plane (`to_plane`): X = f + g, Y = -i f + i g = i (g - f). The residual mapped so is
        // `F - K q` of the assembled plane system up to the rounding of K's entries (K' is
        // assembled from the same `Kf`, `Kb` as K, so `T K' T^-1 = K + O(eps |K|)`), and
        // `T / sqrt(2)` is unitary: the acceptance below, in the plane norms of the other
        // paths, judges the ORIGINAL system.
        let (q_inf, _) = to_plane(&self.qf, &self.qb, q);
        let z_norms = to_plane(&self.zf, &self.zb, z);
        let r_norms = to_plane(&self.rf, &self.rb, r);
        accept(k_norm, q_inf, z_norms, r_norms, f_inf, f_norm, r)
    }

    /// The forward and backward circular components `(Zf, Zb)` of node `node`'s
    /// displacement from the last accepted solve.
    pub(crate) fn circular(&self, node: usize) -> (Complex64, Complex64) {
        (self.qf[2 * node], self.qb[2 * node].conj())
    }
}

/// Writes the plane vector `(X, a, Y, b)` a node of the circular pair `(f, g)` (`X = f + g`,
/// `Y = -i f + i g = i (g - f)`, likewise for the slopes) into `out` and returns its
/// `|re| + |im|` infinity norm and the sum of those moduli (not finite iff an entry is not).
fn to_plane(f: &[Complex64], g: &[Complex64], out: &mut [Complex64]) -> (f64, f64) {
    let i = Complex64::i();
    let (mut max, mut sum) = (0.0f64, 0.0f64);
    let pairs = f.chunks_exact(2).zip(g.chunks_exact(2));
    for ((f, g), o) in pairs.zip(out.chunks_exact_mut(4)) {
        for d in 0..2 {
            let (x, y) = (f[d] + g[d], i * (g[d] - f[d]));
            o[d] = x;
            o[d + 2] = y;
            let (a, b) = (x.re.abs() + x.im.abs(), y.re.abs() + y.im.abs());
            sum += a + b;
            let m = if a > b { a } else { b };
            if m > max {
                max = m;
            }
        }
    }
    (max, sum)
}

/// The complex form's (isotropic bearings) first path: its matrix IS the forward chain of
/// [`SplitStiffness`] (real element blocks between nodes), solved by the chain block LU; the
/// general complex 2x2 block LU and the banded LU stay as fallbacks.
#[derive(Debug, Clone)]
pub(crate) struct ForwardPath {
    k: SplitStiffness,
    lu: ChainLu,
    /// The complex-form load (`(Z, Psi)` a node) and residual.
    load: Vec<Complex64>,
    r: Vec<Complex64>,
    /// Points whose solve this path did not accept.
    pub(crate) misses: usize,
}

impl ForwardPath {
    /// For a rotor with isotropic bearings only.
    pub(crate) fn new(rotor: &Rotor) -> Self {
        let k = SplitStiffness::new(rotor);
        let n = rotor.node_count();
        ForwardPath {
            lu: ChainLu::new(k.nodes()),
            k,
            load: vec![ZERO; 2 * n],
            r: vec![ZERO; 2 * n],
            misses: 0,
        }
    }

    /// The complex-form load at spin `speed` [rad/s], with its 2-norm and `|re| + |im|`
    /// infinity norm.
    pub(crate) fn load(&mut self, rotor: &Rotor, speed: f64) -> (&[Complex64], f64, f64) {
        unbalance_loads_complex(rotor, speed, &mut self.load);
        let (n2, ni) = (norm(&self.load), inf_norm_cabs1(&self.load));
        (&self.load, n2, ni)
    }

    /// Solves the complex form at spin = whirl `speed` [rad/s] (after [`Self::load`]) with
    /// `cache` evaluated in the complex form there: `q` gets the response, `z` the probe's
    /// solution (`probe` in, `2 nodes` entries each). `None` (counted) when a pivot vanished
    /// or the backward error is not at rounding level.
    #[allow(clippy::too_many_arguments)]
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
        let accepted = self.solve_and_check(rotor, speed, cache, f_norm, f_inf, probe, q, z);
        if accepted.is_none() {
            self.misses += 1;
        }
        accepted
    }

    #[allow(clippy::too_many_arguments)]
    fn solve_and_check(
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
        self.lu.factor(&self.k.forward).ok()?;
        q.copy_from_slice(&self.load);
        z.copy_from_slice(probe);
        self.lu.solve2(&self.k.forward, q, z);
        let k_norm = self.k.forward_residual(&self.load, q, &mut self.r);
        let (q_inf, _) = max_and_sum(q);
        let z_norms = max_and_sum(z);
        let r_norms = max_and_sum(&self.r);
        accept(k_norm, q_inf, z_norms, r_norms, f_inf, f_norm, &self.r)
    }
}

/// The fast path's acceptance, shared by both chains' solves: `(max, sum)` of the `|re| + |im|`
/// moduli of the probe solution and of the residual `r`; accepted when the normwise backward
/// error `||r|| / (||K|| ||q|| + ||f||)` (infinity norms) is at rounding level.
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
