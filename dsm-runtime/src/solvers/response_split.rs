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
/// relative residual and the backward error.
pub(crate) struct Accepted {
    pub(crate) k_norm: f64,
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

    /// Solves at spin = whirl `speed` [rad/s] with `cache` evaluated in the plane form there,
    /// for the plane load `f` (`f_norm = ||f||_2 > 0`). Writes the plane response `q`, the
    /// plane probe solution `z` and the plane residual `r` (`4 nodes` each). `None` when a
    /// pivot vanished or the backward error is not at rounding level (counted in `misses`).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn try_solve(
        &mut self,
        rotor: &Rotor,
        speed: f64,
        cache: &ElementCache,
        f: &[Complex64],
        f_norm: f64,
        q: &mut [Complex64],
        z: &mut [Complex64],
        r: &mut [Complex64],
    ) -> Option<Accepted> {
        let accepted = self.solve_and_check(rotor, speed, cache, f, f_norm, q, z, r);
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
        f: &[Complex64],
        f_norm: f64,
        q: &mut [Complex64],
        z: &mut [Complex64],
        r: &mut [Complex64],
    ) -> Option<Accepted> {
        self.k.assemble(rotor, speed, speed, cache);
        self.lu.factor(&self.k).ok()?;
        unbalance_loads_complex(rotor, speed, &mut self.load);
        self.qf.copy_from_slice(&self.load);
        self.lu.solve(&self.k, &mut self.qf, &mut self.qb, true);
        self.zf.copy_from_slice(&self.pf);
        self.zb.copy_from_slice(&self.pb);
        self.lu.solve(&self.k, &mut self.zf, &mut self.zb, false);
        self.k
            .mul_vec(&self.qf, &self.qb, &mut self.rf, &mut self.rb);
        // Back to the plane: X = f + g, Y = -i f + i g = i (g - f). The residual mapped so is
        // `F - K q` of the assembled plane system up to the rounding of K's entries (K' is
        // assembled from the same `Kf`, `Kb` as K, so `T K' T^-1 = K + O(eps |K|)`), and
        // `T / sqrt(2)` is unitary: the acceptance below, in the plane norms of the other
        // paths, judges the ORIGINAL system.
        let i = Complex64::i();
        for node in 0..self.k.nodes() {
            for d in 0..2 {
                let (a, b) = (2 * node + d, 4 * node + d);
                let (qf, qb) = (self.qf[a], self.qb[a]);
                q[b] = qf + qb;
                q[b + 2] = i * (qb - qf);
                let (zf, zb) = (self.zf[a], self.zb[a]);
                z[b] = zf + zb;
                z[b + 2] = i * (zb - zf);
                let (rf, rb) = (self.load[a] - self.rf[a], -self.rb[a]);
                r[b] = rf + rb;
                r[b + 2] = i * (rb - rf);
            }
        }
        let k_norm = self.k.plane_inf_norm_cabs1();
        let rn = inf_norm_cabs1(r);
        let scale = k_norm * inf_norm_cabs1(q) + inf_norm_cabs1(f);
        if rn.is_finite() && rn <= FAST_PATH_BACKWARD_ERROR * scale {
            Some(Accepted {
                k_norm,
                residual: norm(r) / f_norm,
                backward_error: rn / scale,
            })
        } else {
            None
        }
    }

    /// The forward and backward circular components `(Zf, Zb)` of node `node`'s
    /// displacement from the last accepted solve.
    pub(crate) fn circular(&self, node: usize) -> (Complex64, Complex64) {
        (self.qf[2 * node], self.qb[2 * node].conj())
    }
}
