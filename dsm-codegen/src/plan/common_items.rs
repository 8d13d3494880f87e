//! The items every kernel of a scalar type shares: for real `lambda` the fused multiply-add,
//! the series radii and the regime dispatch; for complex `lambda` the regime dispatch and the
//! complex elementary functions the emitter calls.

use super::regime::Scalar;
use super::transfer::{SERIES_RADIUS, SERIES_STEPS};
use crate::emit::expr::float;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// The shared items of `scalar`'s kernels.
pub(crate) fn shared_items(scalar: Scalar) -> TokenStream {
    match scalar {
        Scalar::Real => real_items(),
        Scalar::Complex => complex_items(),
    }
}

fn real_items() -> TokenStream {
    let rho_lit = float(SERIES_RADIUS);
    let n_steps = Literal::usize_unsuffixed(SERIES_STEPS.len());
    let steps = SERIES_STEPS.iter().map(|&r| float(r));
    quote! {
        /// `a * b + c`: one fused multiply-add (one rounding) where the target has FMA, the
        /// two operations elsewhere (libm's software `fma` would cost a call).
        #[inline(always)]
        fn fma(a: f64, b: f64, c: f64) -> f64 {
            #[cfg(target_feature = "fma")]
            {
                a.mul_add(b, c)
            }
            #[cfg(not(target_feature = "fma"))]
            {
                a * b + c
            }
        }

        /// Radius of the small-argument regime: `|V| + sqrt|V^2 + W|` bounds `|tau1|, |tau2|`.
        pub const SERIES_RADIUS: f64 = #rho_lit;
        /// Radii of the series variants of the real transfer regime, smallest first
        /// (`transfer_series_<theory>_<i>` is exact to 1e-19 up to `SERIES_STEPS[i]`).
        pub const SERIES_STEPS: [f64; #n_steps] = [#(#steps),*];

        /// The regime of the element formulas at the invariants `p`: the single dispatch
        /// outside the straight-line kernels.
        #[inline(always)]
        pub fn regime(p: &Invariants) -> Regime {
            let rho = p.v.abs() + p.disc.sqrt();
            if rho <= SERIES_RADIUS {
                Regime::Transfer
            } else if p.w >= 0.0 {
                Regime::Hyperbolic
            } else {
                Regime::Trigonometric
            }
        }
    }
}

fn complex_items() -> TokenStream {
    quote! {
        /// The regime of the complex-`lambda` element formulas at the invariants `p`: the
        /// single dispatch outside the straight-line kernels (`|V| + sqrt|V^2 + W|` bounds
        /// `|tau1|, |tau2|`).
        #[inline]
        pub fn regime_complex(p: &ComplexInvariants) -> ComplexRegime {
            if complex_abs(p.v) + complex_abs(p.disc).sqrt() <= SERIES_RADIUS {
                ComplexRegime::Transfer
            } else {
                ComplexRegime::Closed
            }
        }

        /// `|z|` as `sqrt(re^2 + im^2)` (within an ulp of `hypot`, a third of its cost), with
        /// `hypot` only where the sum of squares overflows or loses precision to underflow.
        #[inline]
        pub fn complex_abs(z: Complex64) -> f64 {
            let n2 = z.re * z.re + z.im * z.im;
            if (1e-280..f64::INFINITY).contains(&n2) {
                n2.sqrt()
            } else {
                z.re.hypot(z.im)
            }
        }

        /// The principal square root (`Re >= 0`), by the half-angle formulas: one modulus,
        /// one `sqrt`, one division, no cancellation.
        #[inline]
        pub fn complex_sqrt(z: Complex64) -> Complex64 {
            if z.re == 0.0 && z.im == 0.0 {
                return Complex64::new(0.0, z.im);
            }
            let t = (0.5 * (z.re.abs() + complex_abs(z))).sqrt();
            if z.re >= 0.0 {
                Complex64::new(t, z.im / (2.0 * t))
            } else {
                Complex64::new(z.im.abs() / (2.0 * t), t.copysign(z.im))
            }
        }

        /// `exp(z) - 1` without cancellation at small `|z|`: with `e = exp_m1(x)` and
        /// `(s, c) = sin_cos(y/2)`, `Re = e - 2 s^2 (1 + e)`, `Im = 2 s c (1 + e)`.
        #[inline]
        pub fn complex_exp_m1(z: Complex64) -> Complex64 {
            let e = z.re.exp_m1();
            let (s, c) = (0.5 * z.im).sin_cos();
            let g = 1.0 + e;
            Complex64::new(e - 2.0 * s * s * g, 2.0 * s * c * g)
        }
    }
}
