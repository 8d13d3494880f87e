//! `atan2` for the orbit's major-axis angle, about three times cheaper than the C library's
//! (which spends most of its time on the checks of a correctly rounded result), within 2 ulp
//! of it (`tests`: at most 1 ulp seen over a million points of every quadrant and ratio).
//!
//! The algorithm and coefficients are those of fdlibm's `s_atan.c` and `e_atan2.c` (Sun
//! Microsystems, 1993: "Permission to use, copy, modify, and distribute this software is
//! freely granted, provided that this notice is preserved."): `atan(t)`, `t = |y/x|`, is
//! reduced to `|t'| < 7/16` by one of four argument shifts and evaluated by a degree-22
//! polynomial in `t'^2`, with an error below 1 ulp; the rounding of `y/x` adds at most half an
//! ulp (`atan` does not amplify relative errors: `t atan'(t) / atan(t) <= 1`), and the
//! reflections to the other quadrants a half.

// The coefficients as fdlibm publishes them (21 digits, more than an f64 holds).
#![allow(clippy::excessive_precision)]

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

const ATAN_HI: [f64; 4] = [
    4.636_476_090_008_060_935_15e-1,
    FRAC_PI_4,
    9.827_937_232_473_290_540_82e-1,
    FRAC_PI_2,
];
const ATAN_LO: [f64; 4] = [
    2.269_877_745_296_168_709_24e-17,
    3.061_616_997_868_383_017_93e-17,
    1.390_331_103_123_099_845_16e-17,
    6.123_233_995_736_766_035_87e-17,
];
const AT: [f64; 11] = [
    3.333_333_333_333_293_180_27e-1,
    -1.999_999_999_987_648_324_76e-1,
    1.428_571_427_250_346_637_11e-1,
    -1.111_111_040_546_235_578_80e-1,
    9.090_887_133_436_506_561_96e-2,
    -7.691_876_205_044_829_994_95e-2,
    6.661_073_137_387_531_206_69e-2,
    -5.833_570_133_790_573_486_45e-2,
    4.976_877_994_615_932_360_17e-2,
    -3.653_157_274_421_691_552_70e-2,
    1.628_582_011_536_578_236_23e-2,
];
/// `pi - PI` (the part of `pi` below `PI`'s last bit).
const PI_LO: f64 = 1.224_646_799_147_353_207_2e-16;

/// `atan2(y, x)` [rad] in `[-pi, pi]`, with the C library's signs of zero and its values on
/// the axes; non-finite arguments go to the C library.
#[inline(always)]
pub(super) fn atan2(y: f64, x: f64) -> f64 {
    if !(y.is_finite() && x.is_finite()) {
        return libm_atan2(y, x);
    }
    if y == 0.0 {
        // +-0 on the positive axis (and for x = +0), +-pi on the negative one.
        return if x.is_sign_negative() {
            PI.copysign(y)
        } else {
            y
        };
    }
    if x == 0.0 {
        return FRAC_PI_2.copysign(y);
    }
    let z = atan_of_ratio(y.abs() / x.abs());
    let z = if x < 0.0 { PI - (z - PI_LO) } else { z };
    z.copysign(y)
}

/// The C library's `atan2`, out of the way of the inlined fast path.
#[cold]
#[inline(never)]
fn libm_atan2(y: f64, x: f64) -> f64 {
    y.atan2(x)
}

/// `atan(t)` for `t >= 0` (possibly infinite, when `y / x` overflows).
#[inline(always)]
fn atan_of_ratio(t: f64) -> f64 {
    if t >= 7.378_697_629_483_820_6e19 {
        // 2^66 and beyond: pi/2 to the last bit.
        return ATAN_HI[3] + ATAN_LO[3];
    }
    let (id, x) = if t < 0.4375 {
        if t < 7.450_580_596_923_828e-9 {
            // 2^-27: atan(t) = t to the last bit.
            return t;
        }
        (None, t)
    } else if t < 0.6875 {
        (Some(0), (2.0 * t - 1.0) / (2.0 + t))
    } else if t < 1.1875 {
        (Some(1), (t - 1.0) / (t + 1.0))
    } else if t < 2.4375 {
        (Some(2), (t - 1.5) / (1.0 + 1.5 * t))
    } else {
        (Some(3), -1.0 / t)
    };
    let z = x * x;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    match id {
        None => x - x * (s1 + s2),
        Some(k) => ATAN_HI[k] - ((x * (s1 + s2) - ATAN_LO[k]) - x),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place (same sign assumed).
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} vs {b}");
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    #[test]
    fn within_two_ulp_of_the_c_library_everywhere() {
        let mut seed = 0x9E37_79B9_7F4A_7C15u64;
        let mut uniform = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut worst = 0;
        for k in 0..1_000_000 {
            // Moduli over many decades (ratios from 1e-30 to 1e30), every quadrant; a
            // quarter of the points with ratios within 1e-3 of the reduction boundaries.
            let (mut y, mut x) = if k % 4 == 0 {
                let edges = [0.4375, 0.6875, 1.1875, 2.4375, 1.0];
                let t = edges[k / 4 % 5] * (1.0 + 2e-3 * (uniform() - 0.5));
                (t, 1.0)
            } else {
                let m = 10f64.powf(30.0 * (uniform() - 0.5));
                (m * uniform(), uniform())
            };
            if uniform() < 0.5 {
                y = -y;
            }
            if uniform() < 0.5 {
                x = -x;
            }
            if uniform() < 0.5 {
                (y, x) = (x, y);
            }
            let s = 10f64.powi((k % 61) as i32 - 30);
            let (y, x) = (y * s, x * s);
            let u = ulps(atan2(y, x), y.atan2(x));
            assert!(
                u <= 2,
                "atan2({y:e}, {x:e}): {} vs {}",
                atan2(y, x),
                y.atan2(x)
            );
            worst = worst.max(u);
        }
        assert!(worst <= 1, "worst {worst} ulp");
    }

    #[test]
    fn axes_zeros_and_extremes_as_the_c_library() {
        let big = f64::MAX;
        let tiny = f64::MIN_POSITIVE * f64::EPSILON;
        let cases = [
            (0.0, 1.0),
            (-0.0, 1.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (0.0, 0.0),
            (-0.0, -0.0),
            (1.0, 0.0),
            (-1.0, -0.0),
            (big, tiny),
            (tiny, big),
            (-tiny, -big),
            (big, -big),
            (3.0, f64::INFINITY),
            (f64::NEG_INFINITY, -2.0),
            (f64::NAN, 1.0),
        ];
        for (y, x) in cases {
            let (got, want) = (atan2(y, x), y.atan2(x));
            if want.is_nan() {
                assert!(got.is_nan());
            } else {
                assert!(ulps(got, want) <= 1, "atan2({y:e}, {x:e}): {got} vs {want}");
            }
        }
    }
}
