//! Root polishing inside a sign-change bracket: Brent's method (Brent 1973, `zeroin`).
//!
//! Why Brent: it never leaves the bracket, so on a continuous function with one simple zero in
//! `[a, b]` it converges to that zero whatever the interpolation does, falling back to
//! bisection when inverse quadratic interpolation or the secant step misbehaves; on smooth
//! functions it converges superlinearly (typically 8-12 evaluations to full precision).

/// Why a bracket could not be polished.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BracketError<E> {
    /// `f(a)` and `f(b)` have the same sign (or one is not a number).
    #[error("no sign change: f({a}) = {fa}, f({b}) = {fb}")]
    NoSignChange {
        /// Left end.
        a: f64,
        /// Right end.
        b: f64,
        /// Value at `a`.
        fa: f64,
        /// Value at `b`.
        fb: f64,
    },
    /// The function itself failed.
    #[error(transparent)]
    Function(E),
}

/// A zero of `f` in `[a, b]` found by Brent's method, with the final bracket.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Zero {
    /// The best estimate of the zero.
    pub x: f64,
    /// The final bracket `[lo, hi]` containing a sign change (or `x` where `f(x) = 0`).
    pub lo: f64,
    /// Upper end of the final bracket.
    pub hi: f64,
    /// Function evaluations used.
    pub evaluations: usize,
}

/// Finds a zero of `f` in `[a, b]` (`f(a) f(b) <= 0`) to within `rel_tol * |x| + abs_tol`
/// (rounded up to `4 eps |x|`, below which the bracket cannot shrink). At most `max_eval`
/// evaluations; on exhaustion the current best estimate is returned (still inside the
/// bracket).
pub fn brent<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    a: f64,
    b: f64,
    rel_tol: f64,
    abs_tol: f64,
    max_eval: usize,
) -> Result<Zero, BracketError<E>> {
    let fa = f(a).map_err(BracketError::Function)?;
    let fb = f(b).map_err(BracketError::Function)?;
    brent_from(f, (a, fa), (b, fb), rel_tol, abs_tol, max_eval)
}

/// As [`brent`], with `f(a)` and `f(b)` already known (they count as evaluations): for a
/// bracket found by evaluating `f`.
pub fn brent_from<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    (a, fa): (f64, f64),
    (b, fb): (f64, f64),
    rel_tol: f64,
    abs_tol: f64,
    max_eval: usize,
) -> Result<Zero, BracketError<E>> {
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (fa, fb);
    let mut evaluations = 2;
    if fa == 0.0 {
        return Ok(Zero {
            x: a,
            lo: a,
            hi: a,
            evaluations,
        });
    }
    if fb == 0.0 {
        return Ok(Zero {
            x: b,
            lo: b,
            hi: b,
            evaluations,
        });
    }
    if fa.is_nan() || fb.is_nan() || (fa > 0.0) == (fb > 0.0) {
        return Err(BracketError::NoSignChange { a, b, fa, fb });
    }
    // b: best estimate; a: previous b; c: the other end of the bracket [b, c].
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    loop {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * (rel_tol * b.abs() + abs_tol);
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 || evaluations >= max_eval {
            let (lo, hi) = if b < c { (b, c) } else { (c, b) };
            let (lo, hi) = if fb == 0.0 { (b, b) } else { (lo, hi) };
            return Ok(Zero {
                x: b,
                lo,
                hi,
                evaluations,
            });
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            // Interpolation: secant if a == c, inverse quadratic otherwise.
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b).map_err(BracketError::Function)?;
        evaluations += 1;
    }
}

/// As [`brent_from`] by regula falsi with the Anderson-Bjorck correction: the value at an
/// end kept twice in a row is scaled by `1 - f(new) / f(replaced)` (by 1/2 where that is not
/// positive), which removes regula falsi's one-sided stall; every step is kept at least `tol`
/// inside the bracket, so a step landing within `tol` of the zero is followed by one across
/// it and the bracket closes to `2 tol`; a bisection whenever three steps have not halved the
/// bracket. For brackets already narrow around a simple zero (a secant step there is
/// accurate to rounding) this ends in two or three evaluations where Brent's stalls take
/// more.
pub fn anderson_bjorck_from<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    (a, fa): (f64, f64),
    (b, fb): (f64, f64),
    rel_tol: f64,
    abs_tol: f64,
    max_eval: usize,
) -> Result<Zero, BracketError<E>> {
    let (mut a, mut b, mut fa, mut fb) = if a <= b {
        (a, b, fa, fb)
    } else {
        (b, a, fb, fa)
    };
    let mut evaluations = 2;
    if fa == 0.0 || fb == 0.0 {
        let x = if fa == 0.0 { a } else { b };
        return Ok(Zero {
            x,
            lo: x,
            hi: x,
            evaluations,
        });
    }
    if fa.is_nan() || fb.is_nan() || (fa > 0.0) == (fb > 0.0) {
        return Err(BracketError::NoSignChange { a, b, fa, fb });
    }
    // Which end was replaced by the last step (false: `a`, true: `b`).
    let mut last_replaced: Option<bool> = None;
    let mut since_halving = (0usize, b - a);
    loop {
        let x = if fa.abs() < fb.abs() { a } else { b };
        let tol = 2.0 * f64::EPSILON * x.abs() + 0.5 * (rel_tol * x.abs() + abs_tol);
        if b - a <= 2.0 * tol || evaluations >= max_eval {
            return Ok(Zero {
                x,
                lo: a,
                hi: b,
                evaluations,
            });
        }
        let mut s = if since_halving.0 >= 3 {
            since_halving = (0, b - a);
            0.5 * (a + b)
        } else {
            b - fb * (b - a) / (fb - fa)
        };
        if !s.is_finite() {
            s = 0.5 * (a + b);
        }
        s = s.clamp(a + tol, b - tol);
        let fs = f(s).map_err(BracketError::Function)?;
        evaluations += 1;
        if fs == 0.0 {
            return Ok(Zero {
                x: s,
                lo: s,
                hi: s,
                evaluations,
            });
        }
        let replaces_b = (fs > 0.0) == (fb > 0.0);
        let (replaced, kept) = if replaces_b {
            (&mut fb, &mut fa)
        } else {
            (&mut fa, &mut fb)
        };
        if last_replaced == Some(replaces_b) {
            let m = 1.0 - fs / *replaced;
            *kept *= if m > 0.0 { m } else { 0.5 };
        }
        *replaced = fs;
        if replaces_b {
            b = s;
        } else {
            a = s;
        }
        last_replaced = Some(replaces_b);
        since_halving.0 += 1;
        if b - a <= 0.5 * since_halving.1 {
            since_halving = (0, b - a);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::convert::Infallible;

    fn ok(f: impl Fn(f64) -> f64) -> impl FnMut(f64) -> Result<f64, Infallible> {
        move |x| Ok(f(x))
    }

    #[test]
    fn finds_known_zeros_to_full_precision() {
        let z = brent(ok(|x| x * x - 2.0), 0.0, 2.0, 1e-15, 0.0, 100).unwrap();
        assert_relative_eq!(z.x, std::f64::consts::SQRT_2, max_relative = 4e-16);
        assert!(z.evaluations < 15, "{} evaluations", z.evaluations);
        let z = brent(ok(|x: f64| x.cos() - x), 0.0, 1.0, 1e-15, 0.0, 100).unwrap();
        assert_relative_eq!(z.x, 0.739_085_133_215_160_6, max_relative = 4e-16);
        // A zero of high multiplicity (odd): slow for interpolation, bisection rescues it.
        let z = brent(ok(|x: f64| (x - 1.0).powi(9)), 0.0, 3.0, 1e-14, 0.0, 500).unwrap();
        assert!((z.x - 1.0).abs() < 1e-1, "{}", z.x);
        assert!(z.lo <= 1.0 && 1.0 <= z.hi);
    }

    #[test]
    fn keeps_a_bracket_around_a_jump() {
        // Not continuous: Brent must still end on the sign change.
        let z = brent(
            ok(|x| if x < 0.3 { -1.0 } else { 2.0 }),
            0.0,
            1.0,
            1e-15,
            0.0,
            200,
        )
        .unwrap();
        assert!(z.lo <= 0.3 && 0.3 <= z.hi && z.hi - z.lo < 1e-15);
    }

    #[test]
    fn anderson_bjorck_finds_known_zeros_and_keeps_a_jump_bracketed() {
        let z = anderson_bjorck_from(
            ok(|x| x * x - 2.0),
            (0.0, -2.0),
            (2.0, 2.0),
            1e-15,
            0.0,
            100,
        )
        .unwrap();
        assert_relative_eq!(z.x, std::f64::consts::SQRT_2, max_relative = 1e-15);
        assert!(z.lo <= std::f64::consts::SQRT_2 && std::f64::consts::SQRT_2 <= z.hi);
        assert!(z.evaluations < 15, "{} evaluations", z.evaluations);
        let g = |x: f64| x.cos() - x;
        let root = 0.739_085_133_215_160_6;
        let z = anderson_bjorck_from(ok(g), (0.0, g(0.0)), (1.0, g(1.0)), 1e-15, 0.0, 100).unwrap();
        assert_relative_eq!(z.x, root, max_relative = 1e-15);
        // A narrow bracket around a simple zero closes in a few evaluations.
        let (a, b) = (root * (1.0 - 1e-6), root * (1.0 + 1e-6));
        let z = anderson_bjorck_from(ok(g), (a, g(a)), (b, g(b)), 1e-13, 0.0, 100).unwrap();
        assert!(z.evaluations <= 5, "{} evaluations", z.evaluations);
        // A sign change in the final bracket (possibly a point where `g` rounds to zero,
        // an ulp from the listed root).
        assert!(g(z.lo) * g(z.hi) <= 0.0 && z.hi - z.lo < 1e-13, "{z:?}");
        assert_relative_eq!(z.x, root, max_relative = 1e-13);
        let step = |x: f64| if x < 0.3 { -1.0 } else { 2.0 };
        let z = anderson_bjorck_from(ok(step), (0.0, -1.0), (1.0, 2.0), 1e-15, 0.0, 200).unwrap();
        assert!(z.lo <= 0.3 && 0.3 <= z.hi && z.hi - z.lo < 1e-15);
    }

    #[test]
    fn no_sign_change_is_an_error() {
        assert!(matches!(
            brent(ok(|x| x * x + 1.0), -1.0, 1.0, 1e-15, 0.0, 100),
            Err(BracketError::NoSignChange { .. })
        ));
    }
}
