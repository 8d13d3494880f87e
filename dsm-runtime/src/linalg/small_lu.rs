//! LU with partial pivoting of the leading `size x size` part of a fixed-capacity dense complex
//! matrix, factorised once and applied to several right-hand sides: the small systems the
//! response's circular-coordinate solvers end with (the bearing nodes' condensed system, the
//! capacitance system). `#[inline(always)]`, so a call with a constant `size` compiles to
//! fixed loops.

// Index loops mirror the elimination formulas.
#![allow(clippy::needless_range_loop)]

use num_complex::Complex64;

/// A pivot (of a small system, a chain block or a capacitance system) that vanished to
/// working precision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ZeroPivot;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

#[inline]
fn cabs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// Factorises the leading `size x size` part of `a` in place (unit lower multipliers below the
/// diagonal, the upper factor above it and the INVERSE pivots on it, so that each solve
/// multiplies instead of dividing; rows exchanged as recorded in `perm`); a pivot whose
/// `|re| + |im|` is at most `tiny` or not finite is an error.
#[inline(always)]
pub(crate) fn factor<const N: usize>(
    a: &mut [[Complex64; N]; N],
    perm: &mut [usize; N],
    size: usize,
    tiny: f64,
) -> Result<(), ZeroPivot> {
    for j in 0..size {
        perm[j] = j;
    }
    for j in 0..size {
        let mut p = j;
        let mut best = cabs1(a[j][j]);
        for r in j + 1..size {
            let v = cabs1(a[r][j]);
            if v > best {
                p = r;
                best = v;
            }
        }
        if !best.is_finite() || best <= tiny {
            return Err(ZeroPivot);
        }
        if p != j {
            a.swap(j, p);
            perm.swap(j, p);
        }
        let inv = Complex64::new(1.0, 0.0) / a[j][j];
        a[j][j] = inv;
        for r in j + 1..size {
            let l = a[r][j] * inv;
            a[r][j] = l;
            if l != ZERO {
                for c in j + 1..size {
                    let u = a[j][c];
                    a[r][c] -= l * u;
                }
            }
        }
    }
    Ok(())
}

/// `a^-1 rhs` (first `size` entries) with the factors of [`factor`].
#[inline(always)]
pub(crate) fn solve<const N: usize>(
    a: &[[Complex64; N]; N],
    perm: &[usize; N],
    rhs: &[Complex64; N],
    size: usize,
) -> [Complex64; N] {
    let mut s = [ZERO; N];
    for r in 0..size {
        let mut acc = rhs[perm[r]];
        for c in 0..r {
            acc -= a[r][c] * s[c];
        }
        s[r] = acc;
    }
    for r in (0..size).rev() {
        let mut acc = s[r];
        for c in r + 1..size {
            acc -= a[r][c] * s[c];
        }
        s[r] = acc * a[r][r];
    }
    s
}

/// `a^-1 rhs[k]` (first `size` entries) for two right-hand sides at once with the factors of
/// [`factor`]: the same operations as two [`solve`]s, each factor entry loaded once.
#[inline(always)]
pub(crate) fn solve2<const N: usize>(
    a: &[[Complex64; N]; N],
    perm: &[usize; N],
    rhs: [&[Complex64; N]; 2],
    size: usize,
) -> [[Complex64; N]; 2] {
    let mut s = [[ZERO; N]; 2];
    for r in 0..size {
        let mut acc = [rhs[0][perm[r]], rhs[1][perm[r]]];
        for c in 0..r {
            let l = a[r][c];
            acc[0] -= l * s[0][c];
            acc[1] -= l * s[1][c];
        }
        s[0][r] = acc[0];
        s[1][r] = acc[1];
    }
    for r in (0..size).rev() {
        let mut acc = [s[0][r], s[1][r]];
        for c in r + 1..size {
            let u = a[r][c];
            acc[0] -= u * s[0][c];
            acc[1] -= u * s[1][c];
        }
        s[0][r] = acc[0] * a[r][r];
        s[1][r] = acc[1] * a[r][r];
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_the_leading_part_with_a_row_exchange() {
        let c = |r: f64, i: f64| Complex64::new(r, i);
        // Capacity 4, used 3; the unused row and column hold garbage that must not matter.
        let mut a = [[c(9.0, 9.0); 4]; 4];
        let m = [
            [c(0.0, 0.0), c(2.0, 1.0), c(1.0, 0.0)],
            [c(1.0, -1.0), c(0.0, 0.0), c(3.0, 0.0)],
            [c(2.0, 0.0), c(1.0, 0.0), c(0.0, 2.0)],
        ];
        for i in 0..3 {
            a[i][..3].copy_from_slice(&m[i]);
        }
        let x = [c(1.0, 2.0), c(-0.5, 0.0), c(0.25, -1.0)];
        let mut b = [c(7.0, 7.0); 4];
        for i in 0..3 {
            b[i] = (0..3).map(|j| m[i][j] * x[j]).sum();
        }
        let mut perm = [0; 4];
        factor(&mut a, &mut perm, 3, 0.0).unwrap();
        let y = solve(&a, &perm, &b, 3);
        for k in 0..3 {
            assert!((y[k] - x[k]).norm() < 1e-14, "{k}: {} vs {}", y[k], x[k]);
        }
        // Two right-hand sides at once: the second the first times (1 - 2i).
        let b2 = b.map(|v| v * c(1.0, -2.0));
        let [y0, y1] = solve2(&a, &perm, [&b, &b2], 3);
        for k in 0..3 {
            assert!((y0[k] - x[k]).norm() < 1e-14, "{k}: {} vs {}", y0[k], x[k]);
            let x1 = x[k] * c(1.0, -2.0);
            assert!((y1[k] - x1).norm() < 1e-13, "{k}: {} vs {x1}", y1[k]);
        }
        let mut singular = [[c(1.0, 0.0), c(2.0, 0.0)], [c(2.0, 0.0), c(4.0, 0.0)]];
        assert!(factor(&mut singular, &mut [0; 2], 2, 0.0).is_err());
        let mut small = [[c(1e-40, 0.0)]];
        assert!(factor(&mut small, &mut [0; 1], 1, 1e-30).is_err());
    }
}
