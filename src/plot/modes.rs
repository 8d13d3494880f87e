//! Several mode shapes of one rotor in one figure (`dsm critical --svg`, `dsm whirl --svg`):
//! one panel a root, stacked, sharing the axial axis, with the rotor's outline under them
//! (shaft, disks, bearings, supports at their stations) so each shape reads against the
//! rotor.

use super::mode_shape::{real_shapes, X_PLANE, Y_PLANE};
use super::rotor::{drawn_disk, node_positions, BEARING, DISK, SHAFT, SUPPORT};
use super::{draw_err, tick, FineLines, Frame, PlotError, Symbol};
use dsm_runtime::results::ShapePoint;
use dsm_runtime::{Rotor, SupportKind};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Colour of the dashed lines at the stations of disks, bearings and supports.
const STATION: RGBColor = RGBColor(0xa0, 0xa0, 0xa0);

/// Height of one mode panel [px].
const PANEL_H: u32 = 230;
/// Height of the outline panel [px].
const OUTLINE_H: u32 = 190;
/// Height of the title band [px].
const TITLE_H: u32 = 72;
/// Width of the figure [px].
const WIDTH: u32 = 900;

/// One panel: its caption and the shape along the shaft ([`ModeShape::along`]).
///
/// [`ModeShape::along`]: dsm_runtime::results::ModeShape::along
pub struct Panel {
    /// The caption (index, class, speed).
    pub caption: String,
    /// The shape along the shaft.
    pub points: Vec<ShapePoint>,
}

/// The figure: `title`, one panel a mode (X and Y planes normalised to 1, dashed lines at
/// the stations of disks, bearings and supports), and the outline of `rotor` at the bottom.
pub fn modes_svg(title: &str, rotor: &Rotor, panels: &[Panel]) -> Result<String, PlotError> {
    if panels.is_empty() {
        return Err(PlotError::NoData("no roots to draw".into()));
    }
    let xs = node_positions(rotor);
    let length = *xs.last().unwrap_or(&0.0);
    if length.is_nan() || length <= 0.0 {
        return Err(PlotError::NoData("the rotor has no shaft".into()));
    }
    let shapes: Vec<Vec<(f64, f64, f64)>> = panels.iter().map(|p| real_shapes(&p.points)).collect();
    if shapes.iter().any(|s| {
        s.len() < 2
            || s.iter()
                .any(|p| !(p.0.is_finite() && p.1.is_finite() && p.2.is_finite()))
    }) {
        return Err(PlotError::NoData(
            "a mode shape has fewer than two finite points".into(),
        ));
    }
    let (x0, x1) = (-0.03 * length, 1.03 * length);
    let stations: Vec<f64> = rotor
        .disks()
        .iter()
        .map(|d| d.node)
        .chain(rotor.bearings().iter().map(|b| b.node))
        .chain(rotor.supports().iter().map(|s| s.node))
        .filter_map(|n| xs.get(n).copied())
        .collect();
    let n = panels.len() as u32;
    let height = TITLE_H + n * PANEL_H + OUTLINE_H;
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
        // The legend in the title band, under the title, clear of every curve.
        let mut entries = vec![
            (Symbol::Line(2), "X plane".to_string(), X_PLANE),
            (Symbol::Dashed, "Y plane".to_string(), Y_PLANE),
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
        let (modes, outline) = rest.split_vertically(n * PANEL_H);
        let areas = modes.split_evenly((panels.len(), 1));
        for ((area, panel), shape) in areas.iter().zip(panels).zip(&shapes) {
            let mut chart = ChartBuilder::on(area)
                .caption(&panel.caption, ("sans-serif", 16))
                .margin_left(15)
                .margin_right(15)
                .margin_top(4)
                .margin_bottom(4)
                .x_label_area_size(25)
                .y_label_area_size(55)
                .build_cartesian_2d(x0..x1, -1.2..1.2)
                .map_err(draw_err)?;
            chart
                .configure_mesh()
                .disable_x_mesh()
                .light_line_style(WHITE.mix(0.0))
                .y_desc("shape [-]")
                .x_label_formatter(&tick)
                .y_label_formatter(&tick)
                .y_labels(5)
                .draw()
                .map_err(draw_err)?;
            for &x in &stations {
                chart
                    .draw_series(DashedLineSeries::new(
                        [(x, -1.2), (x, 1.2)],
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
            // Y dashed over X: on a circular whirl the two planes have one shape.
            let frame = Frame::of(&chart, (x0, x1), (-1.2, 1.2), false);
            let xs_: Vec<(f64, f64)> = shape.iter().map(|p| (p.0, p.1)).collect();
            let ys_: Vec<(f64, f64)> = shape.iter().map(|p| (p.0, p.2)).collect();
            fine.line(&mut chart, &frame, &xs_, X_PLANE, 2)?;
            fine.dashed(&mut chart, &frame, &ys_, Y_PLANE, 2)?;
        }
        draw_outline(&outline, rotor, &xs, (x0, x1))?;
        root.present().map_err(draw_err)?;
    }
    Ok(fine.finish(buf))
}

/// The rotor's outline under the panels: the shaft's radius profile (radial scale
/// exaggerated to fill the band), disks, bearings and supports.
pub(crate) fn draw_outline<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    rotor: &Rotor,
    xs: &[f64],
    (x0, x1): (f64, f64),
) -> Result<(), PlotError> {
    let length = xs.last().copied().unwrap_or(1.0);
    let shaft_r = rotor
        .elements()
        .iter()
        .map(|e| e.od / 2.0)
        .fold(0.0, f64::max);
    let disks: Vec<(f64, f64, f64)> = rotor
        .disks()
        .iter()
        .map(|d| {
            let x = xs.get(d.node).copied().unwrap_or(0.0);
            let (r, h) = drawn_disk(rotor, d);
            (x, r, h.max(0.004 * length))
        })
        .collect();
    let tallest = disks.iter().map(|d| d.1).fold(shaft_r, f64::max);
    let half = 1.45 * tallest.max(f64::MIN_POSITIVE);
    let mut chart = ChartBuilder::on(area)
        .margin_left(15)
        .margin_right(15)
        .margin_top(8)
        .margin_bottom(8)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(x0..x1, -half..half)
        .map_err(draw_err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("axial position [m]")
        .y_desc("radius [m]")
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .y_labels(3)
        .draw()
        .map_err(draw_err)?;
    for (e, el) in rotor.elements().iter().enumerate() {
        let (a, b) = (xs[e], xs[e + 1]);
        let r = el.od / 2.0;
        chart
            .draw_series([
                Rectangle::new([(a, -r), (b, r)], SHAFT.filled()),
                Rectangle::new([(a, -r), (b, r)], BLACK.stroke_width(1)),
            ])
            .map_err(draw_err)?;
    }
    for &(x, r, h) in &disks {
        chart
            .draw_series([Rectangle::new(
                [(x - h / 2.0, -r), (x + h / 2.0, r)],
                DISK.filled(),
            )])
            .map_err(draw_err)?;
    }
    let tri_w = 0.015 * length;
    let base = -half * 0.98;
    let tip = -shaft_r.max(0.05 * half);
    let triangle = |x: f64| vec![(x, tip), (x - tri_w, base), (x + tri_w, base)];
    for b in rotor.bearings() {
        let x = xs.get(b.node).copied().unwrap_or(0.0);
        chart
            .draw_series([Polygon::new(triangle(x), BEARING.filled())])
            .map_err(draw_err)?;
    }
    for s in rotor.supports() {
        let x = xs.get(s.node).copied().unwrap_or(0.0);
        let shape = match s.kind {
            SupportKind::Pinned => triangle(x),
            SupportKind::Clamped => vec![
                (x - tri_w / 3.0, tip),
                (x + tri_w / 3.0, tip),
                (x + tri_w / 3.0, base),
                (x - tri_w / 3.0, base),
            ],
        };
        chart
            .draw_series([Polygon::new(shape, SUPPORT.filled())])
            .map_err(draw_err)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::rotor::tests::shipped;
    use super::super::svg_check::*;
    use super::*;
    use dsm_runtime::{critical_speeds, CriticalQuery};

    #[test]
    fn one_panel_a_root_and_the_outline() {
        let rotor = shipped("raffa-vatta-fig4.toml");
        let panels: Vec<Panel> = critical_speeds(&rotor, CriticalQuery::First(3))
            .unwrap()
            .into_iter()
            .map(|c| Panel {
                caption: format!("{} rad/s", c.speed),
                points: c.mode.along(&rotor, 10).unwrap(),
            })
            .collect();
        let svg = modes_svg("critical speeds", &rotor, &panels).unwrap();
        assert_well_formed(&svg);
        assert_eq!(
            polylines_with(&svg, "#1F5FBF"),
            3 + 1,
            "X plane: a panel each, legend"
        );
        // The disks and the legend's disk.
        assert_eq!(
            svg.matches("fill=\"#4682B4\"").count(),
            rotor.disks().len() + 1
        );
        let t = texts(&svg);
        for entry in ["X plane", "Y plane", "disk", "pinned"] {
            assert!(t.iter().any(|s| s == entry), "legend {entry}");
        }
        assert_sub_pixel(&svg, "#1F5FBF");
        assert!(svg.contains("axial position [m]") && svg.contains("radius [m]"));
        assert!(modes_svg("none", &rotor, &[]).is_err());
    }
}
