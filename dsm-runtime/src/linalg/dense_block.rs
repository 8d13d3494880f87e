//! Gaussian elimination with partial pivoting for one small dense block.
// Index loops mirror the matrix formulas; iterator chains would obscure them.
#![allow(clippy::needless_range_loop)]

use crate::assembly::Block;
use num_complex::Complex64;

/// Solves `a x = b` for one `N x N` block; `None` if a pivot vanishes to working precision
/// (`|pivot| <= N eps max|a_ij|`). Does not allocate.
pub fn solve_block<const N: usize>(
    mut a: Block<N>,
    mut b: [Complex64; N],
) -> Option<[Complex64; N]> {
    let scale = a.iter().flatten().fold(0.0f64, |m, z| m.max(z.norm()));
    if !scale.is_finite() || scale == 0.0 {
        return None;
    }
    let tiny = (N as f64) * f64::EPSILON * scale;
    for k in 0..N {
        let p = (k..N).max_by(|&i, &j| a[i][k].norm().total_cmp(&a[j][k].norm()))?;
        if a[p][k].norm().is_nan() || a[p][k].norm() <= tiny {
            return None;
        }
        a.swap(k, p);
        b.swap(k, p);
        for r in k + 1..N {
            let l = a[r][k] / a[k][k];
            for j in k..N {
                let u = a[k][j];
                a[r][j] -= l * u;
            }
            let bk = b[k];
            b[r] -= l * bk;
        }
    }
    for k in (0..N).rev() {
        let mut s = b[k];
        for j in k + 1..N {
            s -= a[k][j] * b[j];
        }
        b[k] = s / a[k][k];
    }
    Some(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_system_needing_a_row_swap() {
        let c = |r: f64, i: f64| Complex64::new(r, i);
        let a = [
            [c(0.0, 0.0), c(2.0, 1.0), c(1.0, 0.0)],
            [c(1.0, -1.0), c(0.0, 0.0), c(3.0, 0.0)],
            [c(2.0, 0.0), c(1.0, 0.0), c(0.0, 2.0)],
        ];
        let x = [c(1.0, 2.0), c(-0.5, 0.0), c(0.25, -1.0)];
        let mut b = [c(0.0, 0.0); 3];
        for i in 0..3 {
            for j in 0..3 {
                b[i] += a[i][j] * x[j];
            }
        }
        let y = solve_block(a, b).unwrap();
        for k in 0..3 {
            assert!((y[k] - x[k]).norm() < 1e-14);
        }
        let singular = [[c(1.0, 0.0), c(2.0, 0.0)], [c(2.0, 0.0), c(4.0, 0.0)]];
        assert!(solve_block(singular, [c(1.0, 0.0); 2]).is_none());
    }
}
