//! The residual `b - A x` in double-double arithmetic, for iterative refinement.
//!
//! Stiff short elements next to soft long ones make a dynamic stiffness matrix ill-conditioned
//! (entries from 1e13 down to 1e3 in one rotor), so a double-precision LU solution carries
//! only `eps * cond` relative accuracy. Refining with a residual computed in about 106-bit
//! arithmetic (error-free `TwoSum`/`TwoProduct` via fused multiply-add) recovers the solution
//! of the double-precision system to working accuracy while the LU stays in `f64`.

use crate::assembly::BlockTridiagonal;
use num_complex::Complex64;

/// A double-double accumulator (`hi + lo`, unevaluated).
#[derive(Clone, Copy, Default)]
struct Dd {
    hi: f64,
    lo: f64,
}

impl Dd {
    #[inline]
    fn add(&mut self, a: f64) {
        let s = self.hi + a;
        let bb = s - self.hi;
        let err = (self.hi - (s - bb)) + (a - bb);
        self.hi = s;
        self.lo += err;
    }

    /// Adds the exact product `a b`.
    #[inline]
    fn add_prod(&mut self, a: f64, b: f64) {
        let p = a * b;
        self.add(p);
        self.lo += product_error(a, b, p);
    }

    fn value(self) -> f64 {
        self.hi + self.lo
    }
}

/// The exact rounding error `a b - fl(a b)`. With hardware FMA one fused multiply-add;
/// without it (the x86-64 baseline) Dekker's splitting, because the software `fma` of libm is
/// ~50 times slower. Both are exact (for `|a|, |b| < 1e290`), so the result is the same bits.
#[inline]
fn product_error(a: f64, b: f64, p: f64) -> f64 {
    if cfg!(target_feature = "fma") {
        a.mul_add(b, -p)
    } else {
        const SPLIT: f64 = 134_217_729.0; // 2^27 + 1
        let split = |x: f64| {
            let c = SPLIT * x;
            let hi = c - (c - x);
            (hi, x - hi)
        };
        let (ah, al) = split(a);
        let (bh, bl) = split(b);
        ((ah * bh - p) + ah * bl + al * bh) + al * bl
    }
}

impl<const N: usize> BlockTridiagonal<N> {
    /// `r = b - A x`, each entry accumulated in double-double and rounded once. Slices of
    /// length [`Self::dim`]. Does not allocate.
    pub fn residual_extended(&self, x: &[Complex64], b: &[Complex64], r: &mut [Complex64]) {
        let nodes = self.nodes();
        for n in 0..nodes {
            for i in 0..N {
                let row = N * n + i;
                let (mut re, mut im) = (Dd::default(), Dd::default());
                re.add(b[row].re);
                im.add(b[row].im);
                let mut acc = |a: Complex64, v: Complex64| {
                    re.add_prod(-a.re, v.re);
                    re.add_prod(a.im, v.im);
                    im.add_prod(-a.re, v.im);
                    im.add_prod(-a.im, v.re);
                };
                for j in 0..N {
                    acc(self.diag(n)[i][j], x[N * n + j]);
                }
                if n + 1 < nodes {
                    for j in 0..N {
                        acc(self.upper(n)[i][j], x[N * (n + 1) + j]);
                    }
                }
                if n > 0 {
                    for j in 0..N {
                        acc(self.lower(n - 1)[i][j], x[N * (n - 1) + j]);
                    }
                }
                r[row] = Complex64::new(re.value(), im.value());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn product_error_is_exact() {
        let (a, b) = (1.0 + 2f64.powi(-30), 1.0 - 2f64.powi(-29));
        let p = a * b;
        // a b = 1 - 2^-30 - 2^-59 exactly; fl(a b) = 1 - 2^-30 rounds away the 2^-59.
        assert_eq!(p, 1.0 - 2f64.powi(-30));
        assert_eq!(product_error(a, b, p), -(2f64.powi(-59)));
        assert_eq!(product_error(a, b, p), a.mul_add(b, -p));
    }

    #[test]
    fn recovers_a_residual_lost_to_cancellation_in_f64() {
        // Row (1e16, 1) times x = (1, 1): b = 1e16 + 1 is not representable; with b = 1e16 the
        // exact residual is -1, which plain f64 evaluation (1e16 + 1 - 1e16) loses.
        let mut a = BlockTridiagonal::<2>::zeros(1);
        a.diag_mut(0)[0][0] = Complex64::new(1e16, 0.0);
        a.diag_mut(0)[0][1] = Complex64::new(1.0, 0.0);
        a.diag_mut(0)[1][1] = Complex64::new(1.0, 0.0);
        let x = [Complex64::new(1.0, 0.0); 2];
        let b = [Complex64::new(1e16, 0.0), Complex64::new(1.0, 0.0)];
        let mut r = [Complex64::new(0.0, 0.0); 2];
        a.residual_extended(&x, &b, &mut r);
        assert_eq!(r[0], Complex64::new(-1.0, 0.0));
        assert_eq!(r[1], Complex64::new(0.0, 0.0));
        let plain = b[0].re - (1e16 * 1.0 + 1.0 * 1.0);
        assert_ne!(plain, -1.0);
    }
}
