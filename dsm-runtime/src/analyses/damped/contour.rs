//! Rectangular contours in the complex whirl plane, Gauss-Kronrod panels on them, and the
//! argument principle (the winding number of the pole-free function along the contour).

use super::error::DampedError;
use super::stiffness::{DampedStiffness, PoleFree};
use num_complex::Complex64;
use std::f64::consts::PI;

/// An axis-parallel rectangle `[re_lo, re_hi] x [im_lo, im_hi]` of whirl `lambda` [rad/s],
/// traversed counter-clockwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rectangle {
    /// Smallest real part (damped frequency) [rad/s].
    pub re_lo: f64,
    /// Largest real part [rad/s].
    pub re_hi: f64,
    /// Smallest imaginary part (largest growth rate, negated) [1/s].
    pub im_lo: f64,
    /// Largest imaginary part (largest decay rate) [1/s].
    pub im_hi: f64,
}

impl Rectangle {
    /// The corners, counter-clockwise from `(re_lo, im_lo)`.
    pub fn corners(&self) -> [Complex64; 4] {
        [
            Complex64::new(self.re_lo, self.im_lo),
            Complex64::new(self.re_hi, self.im_lo),
            Complex64::new(self.re_hi, self.im_hi),
            Complex64::new(self.re_lo, self.im_hi),
        ]
    }

    /// The centre [rad/s].
    pub fn center(&self) -> Complex64 {
        Complex64::new(
            0.5 * (self.re_lo + self.re_hi),
            0.5 * (self.im_lo + self.im_hi),
        )
    }

    /// Half the diagonal [rad/s].
    pub fn radius(&self) -> f64 {
        0.5 * (self.re_hi - self.re_lo).hypot(self.im_hi - self.im_lo)
    }

    /// Whether `z` lies in the closed rectangle.
    pub fn contains(&self, z: Complex64) -> bool {
        z.re >= self.re_lo && z.re <= self.re_hi && z.im >= self.im_lo && z.im <= self.im_hi
    }

    /// Distance from `z` to the boundary [rad/s] (inside or outside).
    pub fn boundary_distance(&self, z: Complex64) -> f64 {
        if self.contains(z) {
            (z.re - self.re_lo)
                .min(self.re_hi - z.re)
                .min(z.im - self.im_lo)
                .min(self.im_hi - z.im)
        } else {
            let dx = (self.re_lo - z.re).max(z.re - self.re_hi).max(0.0);
            let dy = (self.im_lo - z.im).max(z.im - self.im_hi).max(0.0);
            dx.hypot(dy)
        }
    }

    /// The two halves at real part `re` [rad/s].
    pub fn split_at(&self, re: f64) -> (Rectangle, Rectangle) {
        (
            Rectangle { re_hi: re, ..*self },
            Rectangle { re_lo: re, ..*self },
        )
    }
}

/// Kronrod nodes on `[-1, 1]` (non-negative half, descending) of the 7-point Gauss / 15-point
/// Kronrod pair (QUADPACK `qk15`); the odd indices are the Gauss nodes.
pub(crate) const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights for [`XGK`].
pub(crate) const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss weights for `XGK[1], XGK[3], XGK[5], XGK[7]`.
pub(crate) const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// The 15 Kronrod abscissae on `[-1, 1]` ascending, with Kronrod and Gauss weights (zero for
/// non-Gauss nodes).
pub(crate) fn gk15() -> [(f64, f64, f64); 15] {
    let mut out = [(0.0, 0.0, 0.0); 15];
    for k in 0..8 {
        let wg = if k % 2 == 1 { WG[k / 2] } else { 0.0 };
        out[k] = (-XGK[k], WGK[k], wg);
        out[14 - k] = (XGK[k], WGK[k], wg);
    }
    out
}

/// Fewest phase samples an edge before adaptive refinement.
const MIN_PER_EDGE: usize = 16;

/// One point of the contour with the pole-free function there; `s` orders the points along
/// the contour (edge index plus the fraction along the edge).
#[derive(Debug, Clone, Copy)]
pub struct PhasePoint {
    /// Contour parameter in `[0, 4)`.
    pub s: f64,
    /// The point [rad/s].
    pub z: Complex64,
    /// `F(z)`.
    pub f: PoleFree,
}

/// The point at contour parameter `s` in `[0, 4]` of a polygon with `corners`.
pub fn point_at(corners: &[Complex64], s: f64) -> Complex64 {
    let n = corners.len();
    let e = (s.floor() as usize).min(n - 1);
    let t = s - e as f64;
    corners[e] + (corners[(e + 1) % n] - corners[e]) * t
}

/// Evaluates `F` with one retry a hair away when `z` is exactly at an element pole.
pub fn pole_free_at(k: &mut DampedStiffness, z: Complex64) -> Result<PoleFree, DampedError> {
    match k.factor(z) {
        Err(DampedError::NonFinite { .. }) => k.factor(z * (1.0 + 1e-13)),
        r => r,
    }
}

/// The winding number of `F` along the closed polygon `corners` (counter-clockwise), i.e.
/// the number of eigenvalues inside with multiplicity, from the phase of `F` at `points`
/// (sorted by `s`, corners included or not) refined adaptively: wherever the phase turns by
/// more than `pi/4` or `|F|` by more than a factor 10 between neighbours, the midpoint is
/// added. Every phase step is then far below `pi`, so the unwrapped phase is the true one
/// unless a zero lies within the refinement limit of the contour: then
/// [`DampedError::OnContour`].
pub fn winding_number(
    k: &mut DampedStiffness,
    corners: &[Complex64],
    points: Vec<PhasePoint>,
) -> Result<usize, DampedError> {
    winding_number_sampled(k, corners, points, MIN_PER_EDGE)
}

/// [`winding_number`] with a floor of `min_per_edge` samples an edge (0: the `points` given
/// are dense already, e.g. quadrature nodes).
pub(crate) fn winding_number_sampled(
    k: &mut DampedStiffness,
    corners: &[Complex64],
    points: Vec<PhasePoint>,
    min_per_edge: usize,
) -> Result<usize, DampedError> {
    let w = winding_number_deflated(k, corners, points, min_per_edge, &[])?;
    usize::try_from(w).map_err(|_| DampedError::OnContour { near: corners[0] })
}

/// `F / prod_j (lambda - z_j)` at a sampled point.
fn deflate_point(p: &mut PhasePoint, zeros: &[Complex64]) {
    for &r in zeros {
        let d = p.z - r;
        let a = d.norm();
        p.f.phase *= d.conj() / a;
        p.f.log10_abs -= a.log10();
    }
}

/// The winding number of `G = F / prod_j (lambda - z_j)` along the polygon: the zeros of `F`
/// inside minus the `z_j` inside. With the `z_j` known eigenvalues, `G` has no zero there,
/// so its phase turns slowly near them and the refinement (the same rules as
/// [`winding_number`], applied to `G`) only spends points near the zeros not yet known.
/// Negative if some `z_j` inside is not a zero of `F`. No `z_j` may lie on the polygon.
pub(crate) fn winding_number_deflated(
    k: &mut DampedStiffness,
    corners: &[Complex64],
    mut points: Vec<PhasePoint>,
    min_per_edge: usize,
    zeros: &[Complex64],
) -> Result<i64, DampedError> {
    let at = |k: &mut DampedStiffness, s: f64, z: Complex64| -> Result<PhasePoint, DampedError> {
        let mut p = PhasePoint {
            s,
            z,
            f: pole_free_at(k, z)?,
        };
        deflate_point(&mut p, zeros);
        Ok(p)
    };
    for p in points.iter_mut() {
        deflate_point(p, zeros);
    }
    let n = corners.len();
    let perimeter: f64 = (0..n)
        .map(|e| (corners[(e + 1) % n] - corners[e]).norm())
        .sum();
    let scale = corners.iter().fold(0.0f64, |m, z| m.max(z.norm()));
    // A floor of MIN_PER_EDGE points an edge, so that no edge is judged from its ends alone.
    for e in 0..n {
        let have = points
            .iter()
            .filter(|p| p.s >= e as f64 && p.s < (e + 1) as f64)
            .count();
        if have >= min_per_edge {
            continue;
        }
        for j in 0..min_per_edge {
            let s = e as f64 + j as f64 / min_per_edge as f64;
            points.push(at(k, s, point_at(corners, s))?);
        }
    }
    for (e, &c) in corners.iter().enumerate() {
        if !points.iter().any(|p| p.s == e as f64) {
            points.push(at(k, e as f64, c)?);
        }
    }
    points.sort_by(|a, b| a.s.total_cmp(&b.s));
    // Close the loop with the first point again at s + n.
    let first = points[0];
    points.push(PhasePoint {
        s: first.s + n as f64,
        ..first
    });
    let min_step = 1e-13 * scale.max(perimeter);
    let mut total = 0.0;
    let mut stack: Vec<(PhasePoint, PhasePoint, usize)> = Vec::new();
    for w in points.windows(2).rev() {
        stack.push((w[0], w[1], 0));
    }
    let mut evaluations = 0usize;
    while let Some((a, b, depth)) = stack.pop() {
        let turn = (b.f.phase * a.f.phase.conj()).arg();
        let jump = (b.f.log10_abs - a.f.log10_abs).abs();
        let needs = turn.abs() > PI / 4.0 || jump > 1.0;
        if needs && (b.z - a.z).norm() > min_step && depth < 60 && evaluations < 20_000 {
            let s = 0.5 * (a.s + b.s);
            let m = at(k, s, point_at(corners, s % n as f64))?;
            evaluations += 1;
            stack.push((m, b, depth + 1));
            stack.push((a, m, depth + 1));
            continue;
        }
        if turn.abs() > 0.75 * PI {
            return Err(DampedError::OnContour { near: a.z });
        }
        total += turn;
    }
    let w = total / (2.0 * PI);
    let r = w.round();
    if (w - r).abs() > 1e-6 {
        return Err(DampedError::OnContour { near: corners[0] });
    }
    Ok(r as i64)
}

/// The winding number of `F` around a small square of half-side `r` [rad/s] centred at `z`:
/// the algebraic multiplicity of an eigenvalue there (0 for a spurious one).
pub fn multiplicity(k: &mut DampedStiffness, z: Complex64, r: f64) -> Result<usize, DampedError> {
    let corners = [
        z + Complex64::new(-r, -r),
        z + Complex64::new(r, -r),
        z + Complex64::new(r, r),
        z + Complex64::new(-r, r),
    ];
    let mut pts = Vec::with_capacity(8);
    for e in 0..4 {
        for t in [0.0, 0.5] {
            let s = e as f64 + t;
            let p = point_at(&corners, s);
            pts.push(PhasePoint {
                s,
                z: p,
                f: pole_free_at(k, p)?,
            });
        }
    }
    // The zeros other than the one at the centre are at least 3 r away: the phase turns
    // slowly along the square, and the refinement adds points where it does not.
    winding_number_sampled(k, &corners, pts, 2)
}

/// Whether the winding number of `F` around the square of half-side `r` [rad/s] centred at
/// the polished eigenvalue `z` is `mult`: the winding of `G = F / (lambda - z)^mult`, which
/// is the zeros of `F` inside minus `mult`, is zero. With the eigenvalue divided out the
/// phase of `G` hardly turns along the square (the true zero lies within the polishing
/// accuracy of `z`, a fraction of `r`), so the four corners suffice where [`multiplicity`]
/// needs eight points and refinements; the refinement rules of [`winding_number`] still
/// add points wherever the phase of `G` turns by more than `pi/4` or `|G|` changes tenfold
/// (another zero inside, or the eigenvalue outside the square).
pub(crate) fn holds_multiplicity(
    k: &mut DampedStiffness,
    z: Complex64,
    r: f64,
    mult: usize,
) -> Result<bool, DampedError> {
    let corners = [
        z + Complex64::new(-r, -r),
        z + Complex64::new(r, -r),
        z + Complex64::new(r, r),
        z + Complex64::new(-r, r),
    ];
    let zeros = vec![z; mult];
    Ok(winding_number_deflated(k, &corners, Vec::new(), 1, &zeros)? == 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_kronrod_integrates_polynomials_exactly() {
        let nodes = gk15();
        for p in 0..=22 {
            let exact = if p % 2 == 0 {
                2.0 / (p as f64 + 1.0)
            } else {
                0.0
            };
            let k: f64 = nodes.iter().map(|&(x, w, _)| w * x.powi(p)).sum();
            assert!((k - exact).abs() < 1e-14, "Kronrod degree {p}: {k}");
            if p <= 13 {
                let g: f64 = nodes.iter().map(|&(x, _, w)| w * x.powi(p)).sum();
                assert!((g - exact).abs() < 1e-14, "Gauss degree {p}: {g}");
            }
        }
    }

    #[test]
    fn rectangle_geometry() {
        let r = Rectangle {
            re_lo: 0.0,
            re_hi: 4.0,
            im_lo: -1.0,
            im_hi: 1.0,
        };
        assert!(r.contains(Complex64::new(2.0, 0.5)));
        assert!((r.boundary_distance(Complex64::new(2.0, 0.5)) - 0.5).abs() < 1e-15);
        assert!((r.boundary_distance(Complex64::new(7.0, 5.0)) - 5.0).abs() < 1e-15);
        assert_eq!(point_at(&r.corners(), 1.5), Complex64::new(4.0, 0.0));
    }
}
