//! The damped torsional response (`dsm torsional --torque ... --svg`): three panels against
//! spin speed sharing the speed axis: the twist amplitude at the probe node (log axis), its
//! phase (a lag in (-360, 0] deg), and the
//! largest shaft torque amplitude along the train (element ends and couplings).

use super::{draw_err, tick, PlotError};
use dsm_runtime::TorsionalResponse;
use plotters::prelude::*;

const WIDTH: u32 = 900;
const TITLE_H: u32 = 44;
const PANEL_H: u32 = 260;
const TWIST: RGBColor = RGBColor(31, 119, 180);
const PHASE: RGBColor = RGBColor(44, 160, 44);
const TORQUE: RGBColor = RGBColor(214, 39, 40);

/// One linear panel: axis label, caption, points, colour, `(y0, y1)`.
type Panel<'a> = (&'a str, String, &'a [(f64, f64)], RGBColor, (f64, f64));

/// The figure of `resp` under `title`, the twist and phase of node `probe`.
pub fn torsional_response_svg(
    title: &str,
    resp: &TorsionalResponse,
    probe: usize,
) -> Result<String, PlotError> {
    if resp.points.len() < 2 {
        return Err(PlotError::NoData(
            "a response curve needs at least 2 speeds".into(),
        ));
    }
    let speeds: Vec<f64> = resp.points.iter().map(|p| p.speed).collect();
    let (lo, hi) = (
        speeds[0].min(speeds[speeds.len() - 1]),
        speeds[0].max(speeds[speeds.len() - 1]),
    );
    if hi <= lo || hi.is_nan() || lo.is_nan() {
        return Err(PlotError::NoData("an empty speed range".into()));
    }
    let twist: Vec<(f64, f64)> = resp
        .points
        .iter()
        .filter_map(|p| p.twist.get(probe).map(|t| (p.speed, t.0.norm())))
        .collect();
    let phase: Vec<(f64, f64)> = resp
        .points
        .iter()
        .filter_map(|p| {
            p.twist.get(probe).map(|t| {
                // Shown as a lag in (-360, 0]: a free train's -180 in the middle, not at an edge.
                let a = t.0.arg().to_degrees();
                (p.speed, if a > 0.0 { a - 360.0 } else { a })
            })
        })
        .collect();
    let torque: Vec<(f64, f64)> = resp
        .points
        .iter()
        .map(|p| {
            let m = p
                .element_torque
                .iter()
                .flat_map(|t| [t.0.norm(), t.1.norm()])
                .chain(p.coupling_torque.iter().map(|z| z.norm()))
                .fold(0.0f64, f64::max);
            (p.speed, m)
        })
        .collect();
    if twist.len() != speeds.len()
        || twist
            .iter()
            .chain(&torque)
            .chain(&phase)
            .any(|&(_, v)| !v.is_finite())
    {
        return Err(PlotError::NoData("the response is not finite".into()));
    }
    let top_of = |v: &[(f64, f64)]| v.iter().fold(0.0f64, |m, p| m.max(p.1)) * 1.08;
    let (tmax, qmax) = (top_of(&twist), top_of(&torque));
    if !(tmax > 0.0 && qmax > 0.0) {
        return Err(PlotError::NoData("the response is zero".into()));
    }
    let mut buf = String::new();
    {
        let height = TITLE_H + 3 * PANEL_H + 10;
        let root = SVGBackend::with_string(&mut buf, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, rest) = root.split_vertically(TITLE_H);
        top.draw(&Text::new(title, (15, 8), ("sans-serif", 18).into_font()))
            .map_err(draw_err)?;
        let areas = rest.split_evenly((3, 1));
        // The twist on a log axis: a free train's rigid-body 1/w^2 would flatten the peaks.
        let tmin = twist
            .iter()
            .fold(f64::INFINITY, |m, p| m.min(p.1))
            .max(tmax * 1e-12)
            * 0.8;
        let mut chart = ChartBuilder::on(&areas[0])
            .caption(
                format!("angle of twist at node {probe}"),
                ("sans-serif", 15),
            )
            .margin_left(15)
            .margin_right(25)
            .margin_top(4)
            .margin_bottom(4)
            .x_label_area_size(36)
            .y_label_area_size(70)
            .build_cartesian_2d(lo..hi, (tmin..tmax * 1.2).log_scale())
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .light_line_style(WHITE.mix(0.0))
            .x_desc("spin speed [rad/s]")
            .y_desc("twist [rad]")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .draw()
            .map_err(draw_err)?;
        chart
            .draw_series(LineSeries::new(
                twist.iter().copied(),
                TWIST.stroke_width(2),
            ))
            .map_err(draw_err)?;
        let panels: [Panel; 2] = [
            (
                "phase [deg]",
                format!("phase of the twist at node {probe} to the torque"),
                &phase,
                PHASE,
                (-360.0, 0.0),
            ),
            (
                "torque [N m]",
                "largest shaft torque along the train (elements and couplings)".into(),
                &torque,
                TORQUE,
                (0.0, qmax),
            ),
        ];
        for (area, (ylabel, caption, data, colour, (y0, y1))) in areas[1..].iter().zip(panels) {
            let mut chart = ChartBuilder::on(area)
                .caption(&caption, ("sans-serif", 15))
                .margin_left(15)
                .margin_right(25)
                .margin_top(4)
                .margin_bottom(4)
                .x_label_area_size(36)
                .y_label_area_size(70)
                .build_cartesian_2d(lo..hi, y0..y1)
                .map_err(draw_err)?;
            let mut mesh = chart.configure_mesh();
            mesh.light_line_style(WHITE.mix(0.0))
                .x_desc("spin speed [rad/s]")
                .y_desc(ylabel)
                .x_label_formatter(&tick)
                .y_label_formatter(&tick);
            if colour == PHASE {
                mesh.y_labels(9)
                    .y_label_formatter(&|v: &f64| format!("{v:.0}"));
            }
            mesh.draw().map_err(draw_err)?;
            if colour == PHASE {
                // No line across a wrap of the phase from -180 to 180 deg.
                let mut run: Vec<(f64, f64)> = Vec::new();
                for &p in data {
                    if run.last().is_some_and(|q| (p.1 - q.1).abs() > 180.0) {
                        chart
                            .draw_series(LineSeries::new(run.drain(..), colour.stroke_width(2)))
                            .map_err(draw_err)?;
                    }
                    run.push(p);
                }
                chart
                    .draw_series(LineSeries::new(run, colour.stroke_width(2)))
                    .map_err(draw_err)?;
            } else {
                chart
                    .draw_series(LineSeries::new(
                        data.iter().copied(),
                        colour.stroke_width(2),
                    ))
                    .map_err(draw_err)?;
            }
        }
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}
