//! Beyn's contour-integral method (Beyn 2012, "An integral method for solving nonlinear
//! eigenvalue problems") on the banded damped dynamic stiffness.
//!
//! For a rectangle holding `m` eigenvalues (semisimple) and a block `V` of `L >= m` random
//! vectors, the moments `A_p = (1/2 pi i) oint zeta^p K(lambda)^-1 V d lambda` (`p = 0, 1`,
//! `zeta = (lambda - c)/rho` centred and scaled) are `A_0 = X Y^H V`, `A_1 = X Z Y^H V` with
//! the eigenvector matrix `X`, so `A_0 = U S W^H` has rank `m` and
//! `U_m^H A_1 W_m S_m^-1` has the eigenvalues `zeta_i`. The integrals are adaptive
//! Gauss-Kronrod (7/15) panels along the edges, refined where the Gauss and Kronrod sums
//! differ, so eigenvalues close to the contour cost extra panels, not accuracy. The phase of
//! the pole-free function at every node is returned for the argument principle.

use super::contour::{gk15, pole_free_at, PhasePoint, Rectangle};
use super::error::DampedError;
use super::predict::ITERATIONS_PER_ORDER;
use super::stiffness::DampedStiffness;
use nalgebra::DMatrix;
use num_complex::Complex64;

/// The result of the contour integration of one rectangle.
pub struct Moments {
    /// `A_0` (`n x L`).
    pub a0: DMatrix<Complex64>,
    /// `A_1` (`n x L`).
    pub a1: DMatrix<Complex64>,
    /// The pole-free function at every quadrature node, for the argument principle.
    pub phases: Vec<PhasePoint>,
}

struct Panel {
    edge: usize,
    t0: f64,
    t1: f64,
    k: [DMatrix<Complex64>; 2],
    err: f64,
}

/// A deterministic random block of `l` vectors, zero on fixed DOFs.
pub fn random_block(k: &DampedStiffness, l: usize, seed: u64) -> DMatrix<Complex64> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15).wrapping_add(1);
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let n = k.dim();
    DMatrix::from_fn(n, l, |i, _| {
        if k.is_fixed(i) {
            Complex64::new(0.0, 0.0)
        } else {
            Complex64::new(next(), next())
        }
    })
}

#[allow(clippy::too_many_arguments)]
fn eval_panel(
    k: &mut DampedStiffness,
    rect: &Rectangle,
    v: &DMatrix<Complex64>,
    edge: usize,
    t0: f64,
    t1: f64,
    phases: &mut Vec<PhasePoint>,
    work: &mut Vec<Complex64>,
) -> Result<Panel, DampedError> {
    let corners = rect.corners();
    let (c, rho) = (rect.center(), rect.radius());
    let (za, zb) = (corners[edge], corners[(edge + 1) % 4]);
    let (n, l) = (v.nrows(), v.ncols());
    let mut kk = DMatrix::zeros(n, l);
    let mut k1 = DMatrix::zeros(n, l);
    let mut g = DMatrix::zeros(n, l);
    let half = 0.5 * (t1 - t0);
    let dzdt = zb - za;
    // 1/(2 pi i) d lambda = dzdt dt / (2 pi i)
    let factor = dzdt * half / Complex64::new(0.0, 2.0 * std::f64::consts::PI);
    for (x, wk, wg) in gk15() {
        let t = t0 + half * (1.0 + x);
        let z = za + dzdt * t;
        let f = pole_free_at(k, z)?;
        phases.push(PhasePoint {
            s: edge as f64 + t,
            z,
            f,
        });
        let zeta = (z - c) / rho;
        for j in 0..l {
            work.clear();
            work.extend(v.column(j).iter());
            k.solve_in_place(work);
            for (i, &x) in work.iter().enumerate() {
                let y = x * factor;
                kk[(i, j)] += y * wk;
                k1[(i, j)] += y * zeta * wk;
                if wg != 0.0 {
                    g[(i, j)] += y * wg;
                }
            }
        }
    }
    let err = (&kk - &g).norm();
    Ok(Panel {
        edge,
        t0,
        t1,
        k: [kk, k1],
        err,
    })
}

/// The moments of `rect` with the block `v`, refined until the estimated relative error of
/// `A_0` is below `tol` (or `max_panels` panels).
pub fn moments(
    k: &mut DampedStiffness,
    rect: &Rectangle,
    v: &DMatrix<Complex64>,
    tol: f64,
    max_panels: usize,
) -> Result<Moments, DampedError> {
    let mut phases = Vec::new();
    let mut work = Vec::with_capacity(v.nrows());
    let mut panels = Vec::new();
    // Start with panels no longer than half the longest edge.
    let corners = rect.corners();
    let longest = (0..4)
        .map(|e| (corners[(e + 1) % 4] - corners[e]).norm())
        .fold(0.0, f64::max);
    for e in 0..4 {
        let len = (corners[(e + 1) % 4] - corners[e]).norm();
        let count = ((2.0 * len / longest).ceil() as usize).max(1);
        for p in 0..count {
            let (t0, t1) = (p as f64 / count as f64, (p + 1) as f64 / count as f64);
            panels.push(eval_panel(k, rect, v, e, t0, t1, &mut phases, &mut work)?);
        }
    }
    loop {
        let mut total = DMatrix::zeros(v.nrows(), v.ncols());
        for p in &panels {
            total += &p.k[0];
        }
        let err: f64 = panels.iter().map(|p| p.err).sum();
        // Relative to the panels' own sizes: the total vanishes for an empty rectangle.
        let norm: f64 = panels.iter().map(|p| p.k[0].norm()).sum();
        if err <= tol * norm || panels.len() >= max_panels {
            let mut a1 = DMatrix::zeros(v.nrows(), v.ncols());
            for p in &panels {
                a1 += &p.k[1];
            }
            return Ok(Moments {
                a0: total,
                a1,
                phases,
            });
        }
        // Split every panel carrying more than its share of the error.
        let share = tol * norm / panels.len() as f64;
        let mut next = Vec::with_capacity(2 * panels.len());
        for p in panels {
            if p.err > share && next.len() + 2 <= 2 * max_panels {
                let m = 0.5 * (p.t0 + p.t1);
                next.push(eval_panel(
                    k,
                    rect,
                    v,
                    p.edge,
                    p.t0,
                    m,
                    &mut phases,
                    &mut work,
                )?);
                next.push(eval_panel(
                    k,
                    rect,
                    v,
                    p.edge,
                    m,
                    p.t1,
                    &mut phases,
                    &mut work,
                )?);
            } else {
                next.push(p);
            }
        }
        panels = next;
    }
}

/// Eigenvalue estimates `lambda` [rad/s] from the moments, taking the `m` largest singular
/// values of `A_0` (`m` from the argument principle).
pub fn estimates(mom: &Moments, rect: &Rectangle, m: usize) -> Vec<Complex64> {
    if m == 0 {
        return Vec::new();
    }
    // Bounded iterations (nalgebra's `svd` and `Schur::new` have none and can hang on badly
    // scaled input); no estimates is then the answer, and the caller reports the shortfall.
    let order_a0 = mom.a0.nrows().max(mom.a0.ncols());
    let Some(svd) = nalgebra::SVD::try_new(
        mom.a0.clone(),
        true,
        true,
        f64::EPSILON,
        ITERATIONS_PER_ORDER * order_a0,
    ) else {
        return Vec::new();
    };
    let (Some(u), Some(vt)) = (svd.u.as_ref(), svd.v_t.as_ref()) else {
        return Vec::new();
    };
    let mut order: Vec<usize> = (0..svd.singular_values.len()).collect();
    order.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let m = m.min(order.len());
    let sel = &order[..m];
    let um = DMatrix::from_fn(u.nrows(), m, |i, j| u[(i, sel[j])]);
    let wm = DMatrix::from_fn(vt.ncols(), m, |i, j| vt[(sel[j], i)].conj());
    let mut b = um.adjoint() * &mom.a1 * wm;
    for j in 0..m {
        let s = svd.singular_values[sel[j]];
        if s > 0.0 {
            for i in 0..m {
                b[(i, j)] /= s;
            }
        }
    }
    let (c, rho) = (rect.center(), rect.radius());
    let Some(schur) = nalgebra::Schur::try_new(b, f64::EPSILON, ITERATIONS_PER_ORDER * m) else {
        return Vec::new();
    };
    let (_, t) = schur.unpack();
    (0..m).map(|i| c + t[(i, i)] * rho).collect()
}
