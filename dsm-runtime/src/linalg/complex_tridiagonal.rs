//! Complex tridiagonal solves (a damped rod chain at one forcing frequency): Gaussian
//! elimination with partial pivoting, some DOFs held at zero.

use num_complex::Complex64;

/// The matrix is singular (a zero pivot) or the solution is not finite at this frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct SingularMatrix;

/// Solves `A x = b` for the complex tridiagonal `A` with diagonal `diag`, sub-diagonal `lower`
/// and super-diagonal `upper` (`lower[i]` is `A[i+1][i]`, `upper[i]` is `A[i][i+1]`), the
/// `fixed` DOFs held at zero (their rows and columns removed, their `x` 0).
pub(crate) fn solve(
    diag: &[Complex64],
    lower: &[Complex64],
    upper: &[Complex64],
    fixed: &[bool],
    b: &[Complex64],
) -> Result<Vec<Complex64>, SingularMatrix> {
    let n = diag.len();
    let zero = Complex64::new(0.0, 0.0);
    let mut d = diag.to_vec();
    let mut du = upper.to_vec();
    let mut dl = lower.to_vec();
    // The second super-diagonal created by row interchanges.
    let mut du2 = vec![zero; n];
    let mut x = b.to_vec();
    for i in 0..n {
        if fixed[i] {
            d[i] = Complex64::new(1.0, 0.0);
            x[i] = zero;
            if i > 0 {
                du[i - 1] = zero;
                dl[i - 1] = zero;
            }
            if i + 1 < n {
                du[i] = zero;
                dl[i] = zero;
            }
        }
    }
    for i in 0..n.saturating_sub(1) {
        if d[i].norm_sqr() >= dl[i].norm_sqr() {
            if d[i] == zero {
                return Err(SingularMatrix);
            }
            let f = dl[i] / d[i];
            d[i + 1] -= f * du[i];
            x[i + 1] = x[i + 1] - f * x[i];
        } else {
            // Interchange rows i and i + 1.
            let f = d[i] / dl[i];
            d[i] = dl[i];
            let t = d[i + 1];
            d[i + 1] = du[i] - f * t;
            if i + 2 < n {
                du2[i] = du[i + 1];
                du[i + 1] = -f * du2[i];
            }
            du[i] = t;
            x.swap(i, i + 1);
            x[i + 1] = x[i + 1] - f * x[i];
        }
    }
    if n == 0 {
        return Ok(x);
    }
    if d[n - 1] == zero {
        return Err(SingularMatrix);
    }
    x[n - 1] /= d[n - 1];
    if n > 1 {
        x[n - 2] = (x[n - 2] - du[n - 2] * x[n - 1]) / d[n - 2];
    }
    for i in (0..n.saturating_sub(2)).rev() {
        x[i] = (x[i] - du[i] * x[i + 1] - du2[i] * x[i + 2]) / d[i];
    }
    if x.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
        Ok(x)
    } else {
        Err(SingularMatrix)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    #[test]
    fn solves_against_the_dense_product() {
        // Small diagonal entries force interchanges.
        let diag = [
            c(1e-3, 0.1),
            c(-2.0, 0.5),
            c(0.0, 1e-4),
            c(3.0, -1.0),
            c(1.0, 0.0),
        ];
        let lower = [c(2.0, 1.0), c(-1.0, 0.3), c(4.0, 0.0), c(0.5, 0.5)];
        let upper = [c(1.5, -1.0), c(2.0, 0.0), c(-3.0, 0.2), c(1.0, 1.0)];
        let b = [
            c(1.0, 0.0),
            c(0.0, 1.0),
            c(2.0, -1.0),
            c(-1.0, 0.0),
            c(0.5, 0.5),
        ];
        for fixed in [[false; 5], [false, false, true, false, false]] {
            let x = solve(&diag, &lower, &upper, &fixed, &b).unwrap();
            for i in 0..5 {
                if fixed[i] {
                    assert_eq!(x[i], c(0.0, 0.0));
                    continue;
                }
                let mut r = diag[i] * x[i];
                if i > 0 && !fixed[i - 1] {
                    r += lower[i - 1] * x[i - 1];
                }
                if i + 1 < 5 && !fixed[i + 1] {
                    r += upper[i] * x[i + 1];
                }
                assert!((r - b[i]).norm() < 1e-13, "row {i}: {r} vs {}", b[i]);
            }
        }
        let singular = [c(1.0, 0.0), c(1.0, 0.0)];
        let one = [c(1.0, 0.0)];
        assert!(solve(&singular, &one, &one, &[false; 2], &singular).is_err());
    }
}
