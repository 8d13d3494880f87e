//! The static deflection under gravity (`dsm static --svg`): three panels sharing the axial
//! axis (deflection, shear force, bending moment, each in the x and y planes) over the
//! rotor's outline, dashed lines at the disks, bearings and supports.

use super::mode_shape::{X_PLANE, Y_PLANE};
use super::modes::draw_outline;
use super::rotor::{node_positions, BEARING, DISK, SUPPORT};
use super::{draw_err, tick, FineLines, Frame, PlotError, Symbol};
use dsm_runtime::{Rotor, StaticDeflection, StaticStation, SupportKind};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Colour of the dashed lines at the stations of disks, bearings and supports.
const STATION: RGBColor = RGBColor(0xa0, 0xa0, 0xa0);
/// Height of one panel [px].
const PANEL_H: u32 = 220;
/// Height of the outline panel [px].
const OUTLINE_H: u32 = 190;
/// Height of the title band [px].
const TITLE_H: u32 = 72;
/// Width of the figure [px].
const WIDTH: u32 = 900;

/// A length unit for the deflection axis, chosen from the largest deflection \[m\].
fn length_unit(max: f64) -> (&'static str, f64) {
    if max < 1e-3 {
        ("µm", 1e6)
    } else {
        ("mm", 1e3)
    }
}

/// The figure: `title`, the deflection, shear force and bending moment of `stations` (of
/// `sol`, ordered along the shaft), and the outline of `rotor`.
pub fn static_svg(
    title: &str,
    rotor: &Rotor,
    sol: &StaticDeflection,
    stations: &[StaticStation],
) -> Result<String, PlotError> {
    let xs = node_positions(rotor);
    let length = *xs.last().unwrap_or(&0.0);
    if length.is_nan() || length <= 0.0 || stations.len() < 2 {
        return Err(PlotError::NoData("the rotor has no shaft".into()));
    }
    if stations.iter().any(|s| {
        ![s.x, s.y, s.shear_x, s.shear_y, s.moment_x, s.moment_y]
            .iter()
            .all(|v| v.is_finite())
    }) {
        return Err(PlotError::NoData("the static field is not finite".into()));
    }
    let largest =
        |f: &dyn Fn(&StaticStation) -> f64| stations.iter().map(|s| f(s).abs()).fold(0.0, f64::max);
    let dmax = largest(&|s| s.x).max(largest(&|s| s.y));
    let (unit, factor) = length_unit(dmax);
    type Pick = fn(&StaticStation) -> (f64, f64);
    let panels: [(String, String, f64, Pick); 3] = [
        (
            format!(
                "deflection (largest {:.4} {unit})",
                sol.largest_deflection(1).map_or(dmax, |d| d.0.max(dmax)) * factor
            ),
            format!("deflection [{unit}]"),
            factor,
            |s| (s.x, s.y),
        ),
        (
            "shear force V = dM/ds".to_string(),
            "shear force [N]".to_string(),
            1.0,
            |s| (s.shear_x, s.shear_y),
        ),
        (
            format!(
                "bending moment M = EJ dψ/ds (largest stress {:.4} MPa)",
                stations.iter().map(|s| s.stress).fold(0.0, f64::max) / 1e6
            ),
            "bending moment [N m]".to_string(),
            1.0,
            |s| (s.moment_x, s.moment_y),
        ),
    ];
    let (x0, x1) = (-0.03 * length, 1.03 * length);
    let marks: Vec<f64> = rotor
        .disks()
        .iter()
        .map(|d| d.node)
        .chain(rotor.bearings().iter().map(|b| b.node))
        .chain(rotor.supports().iter().map(|s| s.node))
        .filter_map(|n| xs.get(n).copied())
        .collect();
    let height = TITLE_H + 3 * PANEL_H + OUTLINE_H;
    let mut fine = FineLines::default();
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, rest) = root.split_vertically(TITLE_H);
        top.draw(&Text::new(
            title.to_string(),
            (WIDTH as i32 / 2, 10),
            ("sans-serif", 20)
                .into_text_style(&top)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))
        .map_err(draw_err)?;
        let mut entries = vec![
            (Symbol::Line(2), "x plane".to_string(), X_PLANE),
            (Symbol::Dashed, "y plane".to_string(), Y_PLANE),
            (
                Symbol::Dashed,
                "station (disk, bearing, support)".to_string(),
                STATION,
            ),
        ];
        if !rotor.disks().is_empty() {
            entries.push((Symbol::Bar, "disk".into(), DISK));
        }
        if !rotor.bearings().is_empty() {
            entries.push((Symbol::Triangle, "bearing".into(), BEARING));
        }
        if rotor
            .supports()
            .iter()
            .any(|s| s.kind == SupportKind::Pinned)
        {
            entries.push((Symbol::Triangle, "pinned".into(), SUPPORT));
        }
        if rotor
            .supports()
            .iter()
            .any(|s| s.kind == SupportKind::Clamped)
        {
            entries.push((Symbol::Bar, "clamped".into(), SUPPORT));
        }
        let row_w = super::legend_row_width(&entries);
        super::draw_legend_row(
            &top,
            (((WIDTH as i32) - row_w).max(0) / 2, TITLE_H as i32 - 16),
            &entries,
        )?;
        let (plots, outline) = rest.split_vertically(3 * PANEL_H);
        let areas = plots.split_evenly((3, 1));
        for (area, (caption, desc, scale, pick)) in areas.iter().zip(&panels) {
            let pts: Vec<(f64, f64, f64)> = stations
                .iter()
                .map(|s| {
                    let (a, b) = pick(s);
                    (s.position, a * scale, b * scale)
                })
                .collect();
            let top_v = pts
                .iter()
                .map(|p| p.1.abs().max(p.2.abs()))
                .fold(0.0, f64::max);
            let lo = pts.iter().map(|p| p.1.min(p.2)).fold(0.0, f64::min);
            let hi = pts.iter().map(|p| p.1.max(p.2)).fold(0.0, f64::max);
            let pad = 0.1 * (hi - lo).max(top_v).max(f64::MIN_POSITIVE);
            let (y0, y1) = if hi - lo > 0.0 {
                (lo - pad, hi + pad)
            } else {
                (-1.0, 1.0)
            };
            let mut chart = ChartBuilder::on(area)
                .caption(caption, ("sans-serif", 16))
                .margin_left(15)
                .margin_right(15)
                .margin_top(4)
                .margin_bottom(4)
                .x_label_area_size(25)
                .y_label_area_size(55)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(draw_err)?;
            chart
                .configure_mesh()
                .disable_x_mesh()
                .light_line_style(WHITE.mix(0.0))
                .y_desc(desc.as_str())
                .x_label_formatter(&tick)
                .y_label_formatter(&tick)
                .y_labels(5)
                .draw()
                .map_err(draw_err)?;
            for &x in &marks {
                chart
                    .draw_series(DashedLineSeries::new(
                        [(x, y0), (x, y1)],
                        4,
                        4,
                        STATION.stroke_width(1),
                    ))
                    .map_err(draw_err)?;
            }
            chart
                .draw_series([PathElement::new(
                    vec![(0.0, 0.0), (length, 0.0)],
                    BLACK.stroke_width(1),
                )])
                .map_err(draw_err)?;
            let frame = Frame::of(&chart, (x0, x1), (y0, y1), false);
            let xline: Vec<(f64, f64)> = pts.iter().map(|p| (p.0, p.1)).collect();
            let yline: Vec<(f64, f64)> = pts.iter().map(|p| (p.0, p.2)).collect();
            fine.line(&mut chart, &frame, &xline, X_PLANE, 2)?;
            fine.dashed(&mut chart, &frame, &yline, Y_PLANE, 2)?;
        }
        draw_outline(&outline, rotor, &xs, (x0, x1))?;
        root.present().map_err(draw_err)?;
    }
    Ok(fine.finish(buf))
}

#[cfg(test)]
mod tests {
    use super::super::rotor::tests::shipped;
    use super::super::svg_check::*;
    use super::*;
    use dsm_runtime::{static_deflection, StaticQuery};

    #[test]
    fn three_panels_over_the_outline() {
        let rotor = shipped("raffa-vatta-fig4.toml");
        let sol = static_deflection(&rotor, &StaticQuery::default()).unwrap();
        let stations = sol.stations(10);
        let svg = static_svg("static", &rotor, &sol, &stations).unwrap();
        assert_well_formed(&svg);
        assert_eq!(
            polylines_with(&svg, "#1F5FBF"),
            3 + 1,
            "x plane: a panel each, legend"
        );
        let t = texts(&svg);
        for entry in [
            "x plane",
            "y plane",
            "disk",
            "pinned",
            "bending moment [N m]",
        ] {
            assert!(t.iter().any(|s| s == entry), "{entry}");
        }
        assert!(static_svg("static", &rotor, &sol, &stations[..1]).is_err());
    }
}
