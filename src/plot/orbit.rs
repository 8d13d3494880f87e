//! The orbit of one node at one spin speed: the ellipse traced by `(Re(X e^{iΩt}),
//! Re(Y e^{iΩt}))`, its principal axes and its whirl direction.

use super::{draw_err, tick, PlotError};
use dsm_runtime::NodeResponse;
use plotters::prelude::*;

/// Colour of the ellipse.
pub const ELLIPSE: RGBColor = RGBColor(0x1f, 0x5f, 0xbf);
/// Colour of the principal axes.
pub const AXES: RGBColor = RGBColor(0x80, 0x80, 0x80);

/// `n` points of the orbit \[m\] over one revolution, starting at `Ωt = 0`.
pub fn ellipse_points(n: &NodeResponse, count: usize) -> Vec<(f64, f64)> {
    (0..=count)
        .map(|k| {
            let t = 2.0 * std::f64::consts::PI * k as f64 / count as f64;
            let e = num_complex::Complex64::from_polar(1.0, t);
            ((n.x * e).re, (n.y * e).re)
        })
        .collect()
}

/// The orbit plot; lengths are divided by `unit` \[m\] and labelled `unit_name`.
pub fn orbit_svg(
    title: &str,
    n: &NodeResponse,
    unit: f64,
    unit_name: &str,
) -> Result<String, PlotError> {
    let o = n.orbit();
    if !(o.major.is_finite() && o.minor.is_finite()) || o.major <= 0.0 {
        return Err(PlotError::NoData("the orbit is a point".into()));
    }
    let pts: Vec<(f64, f64)> = ellipse_points(n, 360)
        .into_iter()
        .map(|(x, y)| (x / unit, y / unit))
        .collect();
    let r = 1.15 * o.major / unit;
    let (c, s) = (o.angle.cos(), o.angle.sin());
    let (a, b) = (o.major / unit, o.minor / unit);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (700, 700)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d(-r..r, -r..r)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .x_desc(format!("X [{unit_name}]"))
            .y_desc(format!("Y [{unit_name}]"))
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .draw()
            .map_err(draw_err)?;
        chart
            .draw_series(LineSeries::new(pts.clone(), ELLIPSE.stroke_width(2)))
            .map_err(draw_err)?;
        chart
            .draw_series([
                PathElement::new(vec![(-a * c, -a * s), (a * c, a * s)], AXES.stroke_width(1)),
                PathElement::new(vec![(b * s, -b * c), (-b * s, b * c)], AXES.stroke_width(1)),
            ])
            .map_err(draw_err)?;
        // The whirl direction: an arrow head a few degrees ahead of the Ωt = 0 point.
        let (p0, p1) = (pts[0], pts[8]);
        let (dx, dy) = (p1.0 - p0.0, p1.1 - p0.1);
        let len = (dx * dx + dy * dy).sqrt().max(1e-300);
        let (ux, uy) = (dx / len, dy / len);
        let h = 0.06 * r;
        let head = vec![
            p1,
            (p1.0 - h * ux + 0.5 * h * uy, p1.1 - h * uy - 0.5 * h * ux),
            (p1.0 - h * ux - 0.5 * h * uy, p1.1 - h * uy + 0.5 * h * ux),
        ];
        chart
            .draw_series(std::iter::once(Polygon::new(head, ELLIPSE.filled())))
            .map_err(draw_err)?;
        chart
            .draw_series(std::iter::once(Circle::new(p0, 4, BLACK.filled())))
            .map_err(draw_err)?;
        chart
            .draw_series(std::iter::once(Text::new(
                format!(
                    "{} whirl, a = {}, b = {} {unit_name}; dot: Ωt = 0",
                    o.whirl.name(),
                    tick(&a),
                    tick(&b)
                ),
                (-0.95 * r, 0.95 * r),
                ("sans-serif", 14),
            )))
            .map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::super::svg_check::*;
    use super::*;
    use num_complex::Complex64;

    #[test]
    fn orbit_of_a_known_ellipse() {
        // X = 2, Y = i: x = 2 cos t, y = -sin t, an ellipse a = 2, b = 1 whirling backward.
        let n = NodeResponse::from_plane(
            0,
            Complex64::new(2.0, 0.0),
            Complex64::new(0.0, 0.0),
            Complex64::new(0.0, 1.0),
            Complex64::new(0.0, 0.0),
        );
        let pts = ellipse_points(&n, 360);
        let rmax = pts.iter().map(|p| p.0.hypot(p.1)).fold(0.0, f64::max);
        let rmin = pts
            .iter()
            .map(|p| p.0.hypot(p.1))
            .fold(f64::INFINITY, f64::min);
        approx::assert_relative_eq!(rmax, 2.0, epsilon = 1e-12);
        approx::assert_relative_eq!(rmin, 1.0, epsilon = 1e-4);
        let svg = orbit_svg("orbit", &n, 1.0, "m").unwrap();
        assert_well_formed(&svg);
        assert_eq!(polylines_with(&svg, "#1F5FBF"), 1);
        assert!(svg.contains("X [m]") && svg.contains("Y [m]"));
        assert!(svg.contains(n.orbit().whirl.name()));
        let ell = &polyline_points(&svg, "#1F5FBF")[0];
        assert_eq!(ell.len(), 361);
    }
}
