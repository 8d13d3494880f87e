//! The response solver's first path for the real-plane form: the system in forward/backward
//! coordinates ([`SplitStiffness`], solved by [`SplitLu`]), accepted on the backward error of
//! the ORIGINAL plane system.

use super::response::{inf_norm_cabs1, norm, FAST_PATH_BACKWARD_ERROR};
use super::split_lu::SplitLu;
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
        // Back to the plane: X = f + g, Y = -i f + i g = i (g - f). The residual mapped so is
        // `F - K q` of the assembled plane system up to the rounding of K's entries (K' is
        // assembled from the same `Kf`, `Kb` as K, so `T K' T^-1 = K + O(eps |K|)`), and
        // `T / sqrt(2)` is unitary: the acceptance below, in the plane norms of the other
        // paths, judges the ORIGINAL system.
        let i = Complex64::i();
        let cabs1 = |z: Complex64| z.re.abs() + z.im.abs();
        let (mut q_inf, mut z_inf, mut r_inf, mut r_sq) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for node in 0..self.k.nodes() {
            for d in 0..2 {
                let (a, b) = (2 * node + d, 4 * node + d);
                let (qf, qb) = (self.qf[a], self.qb[a]);
                let (x, y) = (qf + qb, i * (qb - qf));
                q[b] = x;
                q[b + 2] = y;
                q_inf = q_inf.max(cabs1(x)).max(cabs1(y));
                let (zf, zb) = (self.zf[a], self.zb[a]);
                let (x, y) = (zf + zb, i * (zb - zf));
                z[b] = x;
                z[b + 2] = y;
                z_inf = z_inf.max(cabs1(x)).max(cabs1(y));
                let (rf, rb) = (self.rf[a], self.rb[a]);
                let (x, y) = (rf + rb, i * (rb - rf));
                r[b] = x;
                r[b + 2] = y;
                r_inf = r_inf.max(cabs1(x)).max(cabs1(y));
                r_sq += x.norm_sqr() + y.norm_sqr();
            }
        }
        let scale = k_norm * q_inf + f_inf;
        if !(r_inf.is_finite() && r_inf <= FAST_PATH_BACKWARD_ERROR * scale) {
            return None;
        }
        // The unscaled sum of squares unless it left the safe range.
        let r_norm = if (1e-290..1e290).contains(&r_sq) {
            r_sq.sqrt()
        } else {
            norm(r)
        };
        Some(Accepted {
            k_norm,
            q_inf,
            z_inf,
            residual: r_norm / f_norm,
            backward_error: r_inf / scale,
        })
    }

    /// The forward and backward circular components `(Zf, Zb)` of node `node`'s
    /// displacement from the last accepted solve.
    pub(crate) fn circular(&self, node: usize) -> (Complex64, Complex64) {
        (self.qf[2 * node], self.qb[2 * node].conj())
    }
}
