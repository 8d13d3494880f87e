//! Interpolation of a bearing's speed table: piecewise linear or PCHIP inside the table,
//! held or extrapolated linearly outside it.

use std::fmt;
use std::str::FromStr;

/// How a speed table is interpolated between its speeds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Interpolation {
    /// Straight lines between neighbouring speeds.
    #[default]
    Linear,
    /// Shape-preserving piecewise cubic Hermite (Fritsch & Butland's slopes, as SciPy's
    /// `PchipInterpolator` and therefore ROSS compute them): passes through the table, does
    /// not overshoot it; two speeds give a straight line.
    Pchip,
}

/// What a speed table gives outside its speeds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Extrapolation {
    /// The first (last) coefficients below (above) the table.
    #[default]
    Hold,
    /// A straight line continuing the interpolant's slope at the end of the table (ROSS's
    /// behaviour, for `linear` and `pchip` alike).
    Linear,
}

impl Interpolation {
    /// The name used in rotor files.
    pub fn name(self) -> &'static str {
        match self {
            Interpolation::Linear => "linear",
            Interpolation::Pchip => "pchip",
        }
    }
}

impl Extrapolation {
    /// The name used in rotor files.
    pub fn name(self) -> &'static str {
        match self {
            Extrapolation::Hold => "hold",
            Extrapolation::Linear => "linear",
        }
    }
}

impl fmt::Display for Interpolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl fmt::Display for Extrapolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The error for an interpolation or extrapolation name that is not known.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown name `{0}`")]
pub struct UnknownInterpolation(pub String);

impl FromStr for Interpolation {
    type Err = UnknownInterpolation;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "linear" => Ok(Interpolation::Linear),
            "pchip" => Ok(Interpolation::Pchip),
            other => Err(UnknownInterpolation(other.to_string())),
        }
    }
}

impl FromStr for Extrapolation {
    type Err = UnknownInterpolation;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "hold" => Ok(Extrapolation::Hold),
            "linear" => Ok(Extrapolation::Linear),
            other => Err(UnknownInterpolation(other.to_string())),
        }
    }
}

/// NumPy's `sign`: 0 for 0, so a flat segment zeroes the PCHIP slope like SciPy does.
fn sign(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// SciPy's one-sided three-point end slope, limited to keep the end monotone.
fn end_slope(h0: f64, h1: f64, m0: f64, m1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if sign(d) != sign(m0) {
        0.0
    } else if sign(m0) != sign(m1) && d.abs() > 3.0 * m0.abs() {
        3.0 * m0
    } else {
        d
    }
}

/// The PCHIP slope `dy/dx` at table point `k` of the column `y(0..n)` tabulated at `x`
/// (strictly ascending, at least 2 points); only the neighbouring secants are read, so a
/// lookup allocates nothing.
fn pchip_slope(x: &[f64], y: &impl Fn(usize) -> f64, k: usize) -> f64 {
    let n = x.len();
    let h = |j: usize| x[j + 1] - x[j];
    let m = |j: usize| (y(j + 1) - y(j)) / h(j);
    if n == 2 {
        return m(0);
    }
    if k == 0 {
        return end_slope(h(0), h(1), m(0), m(1));
    }
    if k == n - 1 {
        return end_slope(h(n - 2), h(n - 3), m(n - 2), m(n - 3));
    }
    let (ml, mr) = (m(k - 1), m(k));
    if sign(ml) != sign(mr) || ml == 0.0 || mr == 0.0 {
        return 0.0;
    }
    // Weighted harmonic mean of the neighbouring secants (Fritsch & Butland).
    let w1 = 2.0 * h(k) + h(k - 1);
    let w2 = h(k) + 2.0 * h(k - 1);
    (w1 + w2) / (w1 / ml + w2 / mr)
}

/// The value at `s` [rad/s] of the column `y(0..n)` tabulated at the speeds `x` (strictly
/// ascending, non-empty).
pub(crate) fn interpolate_with(
    x: &[f64],
    y: impl Fn(usize) -> f64,
    s: f64,
    interpolation: Interpolation,
    extrapolation: Extrapolation,
) -> f64 {
    let n = x.len();
    if n == 1 {
        return y(0);
    }
    let slope = |k: usize| match interpolation {
        Interpolation::Pchip => pchip_slope(x, &y, k),
        Interpolation::Linear if k == 0 => (y(1) - y(0)) / (x[1] - x[0]),
        Interpolation::Linear => (y(n - 1) - y(n - 2)) / (x[n - 1] - x[n - 2]),
    };
    if s <= x[0] {
        return match extrapolation {
            Extrapolation::Hold => y(0),
            Extrapolation::Linear => y(0) + (s - x[0]) * slope(0),
        };
    }
    if s >= x[n - 1] {
        return match extrapolation {
            Extrapolation::Hold => y(n - 1),
            Extrapolation::Linear => y(n - 1) + (s - x[n - 1]) * slope(n - 1),
        };
    }
    let i = x.partition_point(|&v| v <= s) - 1;
    let h = x[i + 1] - x[i];
    let t = (s - x[i]) / h;
    match interpolation {
        Interpolation::Linear => y(i) + t * (y(i + 1) - y(i)),
        Interpolation::Pchip => {
            // Cubic Hermite basis on [x_i, x_{i+1}].
            let (d0, d1) = (pchip_slope(x, &y, i), pchip_slope(x, &y, i + 1));
            let t2 = t * t;
            let t3 = t2 * t;
            let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
            let h10 = t3 - 2.0 * t2 + t;
            let h01 = -2.0 * t3 + 3.0 * t2;
            let h11 = t3 - t2;
            h00 * y(i) + h10 * h * d0 + h01 * y(i + 1) + h11 * h * d1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn interpolate(x: &[f64], y: &[f64], s: f64, i: Interpolation, e: Extrapolation) -> f64 {
        interpolate_with(x, |k| y[k], s, i, e)
    }

    // Reference values computed with SciPy's `PchipInterpolator`, the interpolant ROSS uses.
    const X: [f64; 4] = [0.0, 1.0, 3.0, 4.0];
    const Y: [f64; 4] = [0.0, 2.0, 3.0, 7.0];

    #[test]
    fn pchip_passes_through_the_table() {
        for (x, y) in X.iter().zip(Y) {
            let v = interpolate(&X, &Y, *x, Interpolation::Pchip, Extrapolation::Hold);
            assert_relative_eq!(v, y, max_relative = 1e-15);
        }
    }

    #[test]
    fn pchip_matches_scipy() {
        // scipy.interpolate.PchipInterpolator(X, Y)([0.5, 2.0, 3.5]); its derivative is 2.5 at
        // x = 0 and 5.1666... at x = 4, which the linear extrapolation continues.
        let expect = [
            (0.5, 1.2053571428571428),
            (2.0, 2.471042471042471),
            (3.5, 4.475788288288288),
            (-1.0, -2.5),
            (5.0, 12.166666666666668),
        ];
        for (s, v) in expect {
            let got = interpolate(&X, &Y, s, Interpolation::Pchip, Extrapolation::Linear);
            assert_relative_eq!(got, v, max_relative = 1e-14);
        }
        // A table with a maximum: zero slope there, no overshoot (scipy: 0.6875, 1.0, 0.6875).
        let (x, y) = ([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 1.0, 0.0]);
        for (s, v) in [(0.5, 0.6875), (1.5, 1.0), (2.5, 0.6875)] {
            let got = interpolate(&x, &y, s, Interpolation::Pchip, Extrapolation::Hold);
            assert_relative_eq!(got, v, max_relative = 1e-14);
        }
    }

    #[test]
    fn linear_extrapolation_continues_the_end_slope() {
        let lin = interpolate(&X, &Y, 5.0, Interpolation::Linear, Extrapolation::Linear);
        assert_relative_eq!(lin, 11.0, max_relative = 1e-15);
        let held = interpolate(&X, &Y, 5.0, Interpolation::Linear, Extrapolation::Hold);
        assert_relative_eq!(held, 7.0, max_relative = 1e-15);
        let below = interpolate(&X, &Y, -1.0, Interpolation::Linear, Extrapolation::Linear);
        assert_relative_eq!(below, -2.0, max_relative = 1e-15);
    }

    #[test]
    fn pchip_on_a_straight_line_is_the_line() {
        let x = [0.0, 250.0, 500.0, 750.0, 1000.0];
        let y = [1e7, 2e7, 3e7, 4e7, 5e7];
        for s in [-100.0, 10.0, 333.0, 999.0, 1200.0] {
            let v = interpolate(&x, &y, s, Interpolation::Pchip, Extrapolation::Linear);
            assert_relative_eq!(v, 1e7 + s * 4e4, max_relative = 1e-14);
        }
    }

    #[test]
    fn names_round_trip() {
        for i in [Interpolation::Linear, Interpolation::Pchip] {
            assert_eq!(i.name().parse::<Interpolation>(), Ok(i));
        }
        for e in [Extrapolation::Hold, Extrapolation::Linear] {
            assert_eq!(e.name().parse::<Extrapolation>(), Ok(e));
        }
        assert!("cubic".parse::<Interpolation>().is_err());
    }
}
