//! The response solver's first path for the real-plane form: the system in forward/backward
//! coordinates ([`SplitStiffness`]), solved by condensation onto the bearing nodes
//! ([`SegmentLu`]) or else by the spiked chains ([`SplitLu`]), accepted on the backward error of
//! the ORIGINAL plane system.

use super::response::{inf_norm_cabs1, norm, FAST_PATH_BACKWARD_ERROR};
use super::segment_lu::SegmentLu;
use super::split_lu::{ChainLu, SplitLu, SplitRhs, SplitSolution};
use super::unbalance::unbalance_loads_complex;
use crate::assembly::{ElementCache, SplitStiffness};
use crate::model::Rotor;
use crate::results::{NodeResponse, Orbit};
use num_complex::Complex64;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// Storage of the forward/backward path (allocated once a sweeper).
#[derive(Debug, Clone)]
pub(crate) struct SplitPath {
    k: SplitStiffness,
    /// Condensation onto the bearing nodes (real arithmetic between them), tried first
    /// (`None`: no bearings, or too many bearing nodes).
    condensed: Option<SegmentLu>,
    /// The spiked chains, when the condensation is not accepted or not available.
    lu: SplitLu,
    /// The load in forward/backward coordinates (`unbalance_loads_complex`, which is exactly
    /// the plane `F_X`) and the plane probe `p` as `T^-1 p`.
    rhs: SplitRhs,
    /// The response `(f, g)` and the probe's solution.
    sol: SplitSolution,
    /// The residual, flat `2 nodes` each.
    rf: Vec<Complex64>,
    rb: Vec<Complex64>,
    /// Points whose solve this path did not accept (the plane form took over).
    pub(crate) misses: usize,
    /// The unbalanced nodes, increasing, each once.
    loaded: Vec<usize>,
    /// Whether node `i` carries a bearing (elsewhere the diagonal blocks are real).
    bearing_at: Vec<bool>,
    /// Points the condensation did not solve to rounding level (the spiked chains took over).
    pub(crate) condensed_misses: usize,
}

/// The condensation's own acceptance, stricter than [`FAST_PATH_BACKWARD_ERROR`]: it
/// eliminates each segment between bearings from one end, without the bearings' support, so
/// near a resonance of a segment clamped at its bearing nodes its backward error grows (to
/// ~1e-15 where the chains along the whole shaft stay below ~4e-16); such points go to the
/// spiked chains, which keeps the split path's answers as good as before.
const CONDENSED_BACKWARD_ERROR: f64 = 2.0 * f64::EPSILON;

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
        let condensed = SegmentLu::new(rotor, &k);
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
            condensed,
            lu,
            rhs: SplitRhs {
                load: z.clone(),
                pf,
                pb,
            },
            sol: SplitSolution::new(n),
            rf: z.clone(),
            rb: z,
            misses: 0,
            loaded: {
                let mut at: Vec<usize> = rotor.unbalances.iter().map(|u| u.node).collect();
                at.sort_unstable();
                at.dedup();
                at
            },
            bearing_at: (0..n)
                .map(|i| rotor.bearings.iter().any(|b| b.node == i))
                .collect(),
            condensed_misses: 0,
        })
    }

    /// Computes the unbalance load at spin `speed` [rad/s] and returns the 2-norm and the
    /// `|re| + |im|` infinity norm of the PLANE load `(F_X, 0, -i F_X, 0)` a node: `sqrt(2)`
    /// times, and equal to, those of the forward load.
    /// Only the translations of the unbalanced nodes are loaded, so the norms are taken
    /// over those entries (the zeros elsewhere change neither).
    pub(crate) fn load(&mut self, rotor: &Rotor, speed: f64) -> (f64, f64) {
        unbalance_loads_complex(rotor, speed, &mut self.rhs.load);
        let entries = || self.loaded.iter().map(|&n| self.rhs.load[2 * n]);
        let (big, inf) = entries().fold((0.0f64, 0.0f64), |(m, i), z| {
            (
                m.max(z.re.abs()).max(z.im.abs()),
                i.max(z.re.abs() + z.im.abs()),
            )
        });
        let two_norm = if big == 0.0 || !big.is_finite() {
            big
        } else {
            let s = 1.0 / big;
            big * entries()
                .map(|z| (z.re * s).powi(2) + (z.im * s).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        (std::f64::consts::SQRT_2 * two_norm, inf)
    }

    /// Solves at spin = whirl `speed` [rad/s] (after [`Self::load`] at the same speed) with
    /// `cache` evaluated in the plane form there, for the plane load with `f_norm = ||f||_2 > 0`
    /// and `f_inf` its `|re| + |im|` infinity norm, and writes every node's response into
    /// `nodes`. `None` when a pivot vanished or the backward error is not at rounding level
    /// (counted in `misses`; `nodes` is then partly written and must be overwritten).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn try_solve(
        &mut self,
        rotor: &Rotor,
        speed: f64,
        cache: &ElementCache,
        f_norm: f64,
        f_inf: f64,
        nodes: &mut [NodeResponse],
    ) -> Option<Accepted> {
        self.k.assemble(rotor, speed, speed, cache);
        if let Some(c) = &mut self.condensed {
            if c.solve_load_and_probe(&self.k, &self.rhs, &mut self.sol)
                .is_ok()
            {
                if let Some(a) = self.accept(f_norm, f_inf, nodes, CONDENSED_BACKWARD_ERROR) {
                    return Some(a);
                }
            }
            self.condensed_misses += 1;
        }
        let accepted = match self.lu.factor(&self.k) {
            Ok(()) => {
                self.lu
                    .solve_load_and_probe(&self.k, &self.rhs, &mut self.sol);
                self.accept(f_norm, f_inf, nodes, FAST_PATH_BACKWARD_ERROR)
            }
            Err(_) => None,
        };
        count_miss(&mut self.misses, accepted)
    }

    /// The check of the solution in `qf`, `qb` (and the probe's in `zf`, `zb`), writing
    /// `nodes`: `None` when the backward error is not at rounding level.
    fn accept(
        &mut self,
        f_norm: f64,
        f_inf: f64,
        nodes: &mut [NodeResponse],
        bound: f64,
    ) -> Option<Accepted> {
        let pass = self.check_pass(nodes);
        // A NaN is not a maximum: it fails the checks through the sums.
        let z_inf = if pass.z_sum.is_finite() {
            pass.z_inf
        } else {
            f64::NAN
        };
        let scale = pass.k_norm * pass.q_inf + f_inf;
        // Every residual entry finite (a NaN makes the sum of squares NaN, an infinity the
        // maximum infinite; finite entries may still overflow the squares, handled below).
        if pass.r_sq.is_nan() || !pass.r_inf.is_finite() || pass.r_inf > bound * scale {
            return None;
        }
        // `T / sqrt(2)` is unitary: `||r_plane||_2^2 = 2 (||rf||^2 + ||rb||^2)`. The squares
        // summed unscaled are exact to rounding in the normal range; outside it, rescale.
        let r_norm = if (1e-280..1e280).contains(&pass.r_sq) {
            (2.0 * pass.r_sq).sqrt()
        } else {
            let (a, b) = (norm(&self.rf), norm(&self.rb));
            let m = a.max(b);
            if m == 0.0 {
                0.0
            } else {
                std::f64::consts::SQRT_2 * m * ((a / m).powi(2) + (b / m).powi(2)).sqrt()
            }
        };
        Some(Accepted {
            k_norm: pass.k_norm,
            q_inf: pass.q_inf,
            z_inf,
            residual: r_norm / f_norm,
            backward_error: pass.r_inf / scale,
        })
    }

    /// One pass over the nodes after the solves: the residual `(rf, rb) = (load, 0) - K' (qf,
    /// qb)` (kept in `rf`, `rb`), the norms the acceptance needs, all in the PLANE
    /// coordinates of the other paths (`X = f + g`, `Y = -i f + i g = i (g - f)`, likewise
    /// for the slopes: `|re| + |im|` infinity norms of `K`, `q`, `z`, `r`), and every node's
    /// response. The residual so mapped is `F - K q` of the assembled plane system up to the
    /// rounding of `K`'s entries (`K'` is assembled from the same `Kf`, `Kb` as `K`, so
    /// `T K' T^-1 = K + O(eps |K|)`): the acceptance judges the ORIGINAL system.
    fn check_pass(&mut self, nodes: &mut [NodeResponse]) -> CheckPass {
        let (f, b) = (&self.k.forward, &self.k.backward);
        let couplings = &self.k.couplings;
        let (qf, qb, zf, zb) = (&self.sol.qf, &self.sol.qb, &self.sol.zf, &self.sol.zb);
        let n = f.diag.len();
        let i_unit = Complex64::i();
        let mut next = 0;
        let mut out = CheckPass {
            k_norm: 0.0,
            q_inf: 0.0,
            z_inf: 0.0,
            z_sum: 0.0,
            r_inf: 0.0,
            r_sq: 0.0,
        };
        for i in 0..n {
            let (df, db) = (&f.diag[i], &b.diag[i]);
            let (x0, x1) = (qf[2 * i], qf[2 * i + 1]);
            let (g0, g1) = (qb[2 * i], qb[2 * i + 1]);
            // A plane entry pair is `(p + q)/2` and `+-i (p - q)/2` (module doc of
            // `whirl_split`); `|a + b| + |a - b| = 2 max(|a|, |b|)` for reals, so the pair's
            // `|re| + |im|` sum is `max(|p.re|, |q.re|) + max(|p.im|, |q.im|)`, exactly.
            let mut row = [0.0f64; 2];
            let (mut sf, mut sb);
            if self.bearing_at[i] {
                sf = [df[0][0] * x0 + df[0][1] * x1, df[1][0] * x0 + df[1][1] * x1];
                sb = [db[0][0] * g0 + db[0][1] * g1, db[1][0] * g0 + db[1][1] * g1];
                for r in 0..2 {
                    for c in 0..2 {
                        let (p, q) = (df[r][c], db[r][c]);
                        row[r] += p.re.abs().max(q.re.abs()) + p.im.abs().max(q.im.abs());
                    }
                }
            } else {
                // Off the bearing nodes the diagonal blocks are real (`SplitStiffness::
                // assemble`: element blocks, disks, supports).
                debug_assert!(df.iter().chain(db).flatten().all(|z| z.im == 0.0));
                let (df, db) = (
                    [[df[0][0].re, df[0][1].re], [df[1][0].re, df[1][1].re]],
                    [[db[0][0].re, db[0][1].re], [db[1][0].re, db[1][1].re]],
                );
                sf = [x0 * df[0][0] + x1 * df[0][1], x0 * df[1][0] + x1 * df[1][1]];
                sb = [g0 * db[0][0] + g1 * db[0][1], g0 * db[1][0] + g1 * db[1][1]];
                for r in 0..2 {
                    row[r] =
                        df[r][0].abs().max(db[r][0].abs()) + df[r][1].abs().max(db[r][1].abs());
                }
            }
            if i + 1 < n {
                let (uf, ub) = (&f.upper[i], &b.upper[i]);
                let (y0, y1) = (qf[2 * i + 2], qf[2 * i + 3]);
                let (h0, h1) = (qb[2 * i + 2], qb[2 * i + 3]);
                for r in 0..2 {
                    sf[r] += y0 * uf[r][0] + y1 * uf[r][1];
                    sb[r] += h0 * ub[r][0] + h1 * ub[r][1];
                    row[r] +=
                        uf[r][0].abs().max(ub[r][0].abs()) + uf[r][1].abs().max(ub[r][1].abs());
                }
            }
            if i > 0 {
                let (lf, lb) = (&f.lower[i - 1], &b.lower[i - 1]);
                let (y0, y1) = (qf[2 * i - 2], qf[2 * i - 1]);
                let (h0, h1) = (qb[2 * i - 2], qb[2 * i - 1]);
                for r in 0..2 {
                    sf[r] += y0 * lf[r][0] + y1 * lf[r][1];
                    sb[r] += h0 * lb[r][0] + h1 * lb[r][1];
                    row[r] +=
                        lf[r][0].abs().max(lb[r][0].abs()) + lf[r][1].abs().max(lb[r][1].abs());
                }
            }
            let mut rf = [
                self.rhs.load[2 * i] - sf[0],
                self.rhs.load[2 * i + 1] - sf[1],
            ];
            let mut rb = [-sb[0], -sb[1]];
            if next < couplings.len() && couplings[next].node == i {
                rf[0] -= couplings[next].fg * g0;
                rb[0] -= couplings[next].gf * x0;
                next += 1;
            }
            let m = row[0].max(row[1]);
            if m > out.k_norm {
                out.k_norm = m;
            }
            for d in 0..2 {
                out.r_sq += rf[d].norm_sqr() + rb[d].norm_sqr();
                let m = cabs1(rf[d] + rb[d]).max(cabs1(rb[d] - rf[d]));
                if m > out.r_inf {
                    out.r_inf = m;
                }
                let (u, v) = (zf[2 * i + d], zb[2 * i + d]);
                let (a, c) = (cabs1(u + v), cabs1(v - u));
                out.z_sum += a + c;
                let m = if a > c { a } else { c };
                if m > out.z_inf {
                    out.z_inf = m;
                }
            }
            self.rf[2 * i..2 * i + 2].copy_from_slice(&rf);
            self.rb[2 * i..2 * i + 2].copy_from_slice(&rb);
            let (x, sx) = (x0 + g0, x1 + g1);
            let (y, sy) = (i_unit * (g0 - x0), i_unit * (g1 - x1));
            let m = cabs1(x).max(cabs1(y)).max(cabs1(sx)).max(cabs1(sy));
            if m > out.q_inf {
                out.q_inf = m;
            }
            let out_node = &mut nodes[i];
            out_node.node = i;
            out_node.x = x;
            out_node.slope_x = sx;
            out_node.y = y;
            out_node.slope_y = sy;
            out_node.orbit = Orbit::from_circular(x0, g0.conj());
        }
        out.k_norm = out.k_norm.max(self.k.coupled_rows_norm());
        out
    }
}

/// What [`SplitPath::check_pass`] measures (plane coordinates, `|re| + |im|` entries): the
/// infinity norms of `K`, the response, the probe's solution (and the sum of its moduli, not
/// finite iff an entry is not), the residual's infinity norm and the sum of its squared moduli
/// in forward/backward coordinates.
struct CheckPass {
    k_norm: f64,
    q_inf: f64,
    z_inf: f64,
    z_sum: f64,
    r_inf: f64,
    r_sq: f64,
}

#[inline]
fn cabs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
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

/// Counts a point the first path did not accept, and hands the result on.
fn count_miss(misses: &mut usize, accepted: Option<Accepted>) -> Option<Accepted> {
    if accepted.is_none() {
        *misses += 1;
    }
    accepted
}

/// The forward chain's acceptance (the split path has its own check pass): `(max, sum)` of
/// the `|re| + |im|` moduli of the probe solution and of the residual `r`; accepted when the
/// normwise backward error `||r|| / (||K|| ||q|| + ||f||)` (infinity norms) is at rounding
/// level.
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
