//! Vector norms of the solves' checks.

use num_complex::Complex64;

/// The infinity norm of `v` with `|re| + |im|` entries.
#[inline]
pub(crate) fn inf_norm_cabs1(v: &[Complex64]) -> f64 {
    v.iter().fold(0.0f64, |m, z| m.max(z.re.abs() + z.im.abs()))
}

/// The 2-norm of `v`.
#[inline]
pub(crate) fn norm(v: &[Complex64]) -> f64 {
    // Scaled by the largest component against overflow of the squares for huge amplitudes
    // (no `hypot` a entry: this runs several times a point).
    let m = v
        .iter()
        .fold(0.0f64, |m, z| m.max(z.re.abs()).max(z.im.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    let inv = 1.0 / m;
    m * v
        .iter()
        .map(|z| {
            let (re, im) = (z.re * inv, z.im * inv);
            re * re + im * im
        })
        .sum::<f64>()
        .sqrt()
}
