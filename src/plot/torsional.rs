//! Torsional and axial mode shapes (`dsm torsional --svg`, `dsm axial --svg`): one panel a
//! mode, stacked, sharing the axial axis: the angle of twist or axial displacement (largest 1)
//! and the shaft torque or axial force (scaled to its largest, printed in the caption per unit
//! of largest twist or displacement), dashed lines at the disks and couplings.

use super::{draw_err, tick, PlotError};
use dsm_runtime::{RodMotion, Rotor, TrainModes};
use plotters::prelude::*;

/// Height of one mode panel [px].
const PANEL_H: u32 = 230;
/// Height of the title band [px].
const TITLE_H: u32 = 44;
/// Width of the figure [px].
const WIDTH: u32 = 900;
/// The twist curve.
const TWIST: RGBColor = RGBColor(31, 119, 180);
/// The torque curve.
const TORQUE: RGBColor = RGBColor(214, 39, 40);

/// The figure of `modes` of `rotor` under `title`.
pub fn torsional_svg(title: &str, rotor: &Rotor, modes: &TrainModes) -> Result<String, PlotError> {
    if modes.modes.is_empty() {
        return Err(PlotError::NoData("no natural frequencies to draw".into()));
    }
    let xs = rotor.node_positions();
    let length = *xs.last().unwrap_or(&0.0);
    if !(length > 0.0 && length.is_finite()) {
        return Err(PlotError::NoData("the rotor has no shaft".into()));
    }
    if modes.modes.iter().any(|m| {
        m.stations
            .iter()
            .any(|s| !(s.displacement.is_finite() && s.load.is_finite()))
    }) {
        return Err(PlotError::NoData("a mode shape is not finite".into()));
    }
    let stations: Vec<f64> = rotor
        .disks()
        .iter()
        .map(|d| d.node)
        .chain(rotor.couplings().iter().map(|c| c.node))
        .filter_map(|n| xs.get(n).copied())
        .collect();
    let (x0, x1) = (-0.03 * length, 1.03 * length);
    let n = modes.modes.len() as u32;
    let height = TITLE_H + n * PANEL_H + 10;
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, rest) = root.split_vertically(TITLE_H);
        top.draw(&Text::new(title, (15, 8), ("sans-serif", 20).into_font()))
            .map_err(draw_err)?;
        // The legend in the title band, clear of every curve.
        let y = TITLE_H as i32 - 10;
        let axial = modes.motion == RodMotion::Axial;
        let (shape_name, load_name) = if axial {
            ("axial displacement / max", "axial force / max")
        } else {
            ("angle of twist / max", "shaft torque / max")
        };
        for (k, (name, colour)) in [(shape_name, TWIST), (load_name, TORQUE)]
            .into_iter()
            .enumerate()
        {
            let x = WIDTH as i32 - 560 + 205 * k as i32;
            top.draw(&PathElement::new(
                vec![(x, y), (x + 22, y)],
                colour.stroke_width(2),
            ))
            .map_err(draw_err)?;
            top.draw(&Text::new(
                name,
                (x + 27, y - 7),
                ("sans-serif", 13).into_font(),
            ))
            .map_err(draw_err)?;
        }
        // The dashed station lines.
        let x = WIDTH as i32 - 150;
        for dash in 0..3 {
            let x = x + 8 * dash;
            top.draw(&PathElement::new(
                vec![(x, y), (x + 4, y)],
                BLACK.mix(0.35).stroke_width(1),
            ))
            .map_err(draw_err)?;
        }
        top.draw(&Text::new(
            "disk, coupling",
            (x + 27, y - 7),
            ("sans-serif", 13).into_font(),
        ))
        .map_err(draw_err)?;
        let areas = rest.split_evenly((modes.modes.len(), 1));
        for (area, m) in areas.iter().zip(&modes.modes) {
            let tmax = m.stations.iter().fold(0.0f64, |b, s| b.max(s.load.abs()));
            let caption = if m.rigid_body {
                let what = if axial { "translation" } else { "rotation" };
                format!("mode {}: rigid-body {what}, 0 rad/s", m.index)
            } else if axial {
                format!(
                    "mode {}: {:.6} rad/s ({:.4} Hz), max force {:.4e} N per m of max displacement",
                    m.index,
                    m.frequency,
                    m.frequency / (2.0 * std::f64::consts::PI),
                    tmax
                )
            } else {
                format!(
                    "mode {}: {:.6} rad/s ({:.4} Hz), max torque {:.4e} N m per rad of max twist",
                    m.index,
                    m.frequency,
                    m.frequency / (2.0 * std::f64::consts::PI),
                    tmax
                )
            };
            let mut chart = ChartBuilder::on(area)
                .caption(&caption, ("sans-serif", 15))
                .margin_left(15)
                .margin_right(15)
                .margin_top(4)
                .margin_bottom(4)
                .x_label_area_size(32)
                .y_label_area_size(55)
                .build_cartesian_2d(x0..x1, -1.2..1.2)
                .map_err(draw_err)?;
            chart
                .configure_mesh()
                .disable_x_mesh()
                .light_line_style(WHITE.mix(0.0))
                .y_desc("shape [-]")
                .x_desc("axial position [m]")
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
                        BLACK.mix(0.35).stroke_width(1),
                    ))
                    .map_err(draw_err)?;
            }
            chart
                .draw_series([PathElement::new(
                    vec![(0.0, 0.0), (length, 0.0)],
                    BLACK.stroke_width(1),
                )])
                .map_err(draw_err)?;
            let scale = if tmax > 0.0 { 1.0 / tmax } else { 0.0 };
            chart
                .draw_series(LineSeries::new(
                    m.stations.iter().map(|s| (s.position, s.displacement)),
                    TWIST.stroke_width(2),
                ))
                .map_err(draw_err)?;
            chart
                .draw_series(LineSeries::new(
                    m.stations.iter().map(|s| (s.position, s.load * scale)),
                    TORQUE.stroke_width(2),
                ))
                .map_err(draw_err)?;
        }
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}

/// The interference diagram: the natural frequencies (horizontal lines, `mode i` at the right
/// edge), the order lines `order x speed` (`kX` at their upper end) and the crossings
/// (circles), over the speed range `(lo, hi)` [rad/s].
pub fn interference_svg(
    title: &str,
    modes: &TrainModes,
    orders: &[f64],
    (lo, hi): (f64, f64),
    crossings: &[dsm_runtime::OrderCrossing],
) -> Result<String, PlotError> {
    let elastic: Vec<&dsm_runtime::TrainMode> =
        modes.modes.iter().filter(|m| !m.rigid_body).collect();
    let has_span = hi > lo;
    if elastic.is_empty() || !has_span || orders.is_empty() {
        return Err(PlotError::NoData(
            "no elastic natural frequency or an empty speed range".into(),
        ));
    }
    let kmax = orders.iter().fold(0.0f64, |m, k| m.max(*k));
    let fmax = elastic
        .iter()
        .map(|m| m.frequency)
        .fold(kmax * hi, f64::max)
        * 1.08;
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (WIDTH, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, area) = root.split_vertically(TITLE_H);
        top.draw(&Text::new(title, (15, 8), ("sans-serif", 20).into_font()))
            .map_err(draw_err)?;
        // The legend in the title band.
        let y = TITLE_H as i32 - 10;
        let x = WIDTH as i32 - 430;
        top.draw(&PathElement::new(
            vec![(x, y), (x + 22, y)],
            TWIST.stroke_width(2),
        ))
        .map_err(draw_err)?;
        top.draw(&Text::new(
            "natural frequency",
            (x + 27, y - 7),
            ("sans-serif", 13).into_font(),
        ))
        .map_err(draw_err)?;
        let x = x + 150;
        top.draw(&PathElement::new(
            vec![(x, y), (x + 22, y)],
            BLACK.stroke_width(1),
        ))
        .map_err(draw_err)?;
        top.draw(&Text::new(
            "order line",
            (x + 27, y - 7),
            ("sans-serif", 13).into_font(),
        ))
        .map_err(draw_err)?;
        let x = x + 110;
        top.draw(&Circle::new((x + 11, y), 5, TORQUE.stroke_width(2)))
            .map_err(draw_err)?;
        top.draw(&Text::new(
            "crossing",
            (x + 27, y - 7),
            ("sans-serif", 13).into_font(),
        ))
        .map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&area)
            .margin_left(15)
            .margin_right(70)
            .margin_top(10)
            .margin_bottom(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(lo..hi, 0.0..fmax)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .light_line_style(WHITE.mix(0.0))
            .x_desc("spin speed [rad/s]")
            .y_desc("frequency [rad/s]")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .draw()
            .map_err(draw_err)?;
        for m in &elastic {
            if m.frequency > fmax {
                continue;
            }
            chart
                .draw_series(LineSeries::new(
                    [(lo, m.frequency), (hi, m.frequency)],
                    TWIST.stroke_width(2),
                ))
                .map_err(draw_err)?;
            // The label just right of the plot area, clear of every line.
            let (px, py) = chart.backend_coord(&(hi, m.frequency));
            root.draw(&Text::new(
                format!("mode {}", m.index),
                (px + 6, py - 7),
                ("sans-serif", 12).into_font(),
            ))
            .map_err(draw_err)?;
        }
        for &k in orders {
            // The line to where it leaves the plot, labelled there.
            let end = if k * hi <= fmax { hi } else { fmax / k };
            chart
                .draw_series(LineSeries::new(
                    [(lo, k * lo), (end, k * end)],
                    BLACK.stroke_width(1),
                ))
                .map_err(draw_err)?;
            let (px, py) = chart.backend_coord(&(end, k * end));
            let label = if k.fract() == 0.0 {
                format!("{k:.0}X")
            } else {
                format!("{k}X")
            };
            root.draw(&Text::new(
                label,
                (px - 36, py + 8),
                ("sans-serif", 13).into_font(),
            ))
            .map_err(draw_err)?;
        }
        chart
            .draw_series(
                crossings
                    .iter()
                    .map(|c| Circle::new((c.speed, c.frequency), 5, TORQUE.stroke_width(2))),
            )
            .map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}
