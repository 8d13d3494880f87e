//! A frequency response function (`dsm frf --svg`): the Bode diagram (magnitude on a log
//! scale, phase) over the excitation frequency, and the Nyquist plot (imaginary against real
//! part) beside it.

use super::{draw_err, tick, PlotError};
use num_complex::Complex64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The curve colour.
const CURVE: RGBColor = RGBColor(0x1f, 0x5f, 0xbf);
/// Width of the figure [px].
const WIDTH: u32 = 1100;
/// Height of the figure [px].
const HEIGHT: u32 = 620;
/// Height of the title band [px].
const TITLE_H: u32 = 44;

/// A tick in scientific notation, `0` for what is zero to within rounding of `reach`.
fn sci(v: f64, reach: f64) -> String {
    if v.abs() <= 1e-9 * reach {
        "0".to_string()
    } else {
        format!("{v:.1e}")
    }
}

/// The figure of `points` (frequency [rad/s], value) of the quantity `name` in `unit`.
pub fn frf_svg(
    title: &str,
    name: &str,
    unit: &str,
    points: &[(f64, Complex64)],
) -> Result<String, PlotError> {
    let finite: Vec<(f64, Complex64)> = points
        .iter()
        .copied()
        .filter(|(f, h)| f.is_finite() && h.re.is_finite() && h.im.is_finite())
        .collect();
    let positive: Vec<f64> = finite
        .iter()
        .map(|p| p.1.norm())
        .filter(|m| *m > 0.0)
        .collect();
    if finite.len() < 2 || positive.is_empty() {
        return Err(PlotError::NoData(
            "fewer than two finite, non-zero points".into(),
        ));
    }
    let (f0, f1) = (finite[0].0, finite[finite.len() - 1].0);
    let (f0, f1) = if f1 > f0 {
        (f0, f1)
    } else {
        (f0 - 1.0, f0 + 1.0)
    };
    let mlo = positive.iter().copied().fold(f64::INFINITY, f64::min);
    let mhi = positive.iter().copied().fold(0.0, f64::max);
    let (mlo, mhi) = if mhi > mlo {
        (mlo / 1.5, mhi * 1.5)
    } else {
        (mlo / 10.0, mhi * 10.0)
    };
    let reach = finite
        .iter()
        .map(|p| p.1.re.abs().max(p.1.im.abs()))
        .fold(0.0, f64::max)
        * 1.1;
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, rest) = root.split_vertically(TITLE_H);
        top.draw(&Text::new(
            title.to_string(),
            (WIDTH as i32 / 2, 12),
            ("sans-serif", 19)
                .into_text_style(&top)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))
        .map_err(draw_err)?;
        let (bode, nyquist) = rest.split_horizontally(620);
        let (mag_area, phase_area) = bode.split_vertically(330);
        let mut mag = ChartBuilder::on(&mag_area)
            .caption("magnitude", ("sans-serif", 15))
            .margin(10)
            .x_label_area_size(25)
            .y_label_area_size(75)
            .build_cartesian_2d(f0..f1, (mlo..mhi).log_scale())
            .map_err(draw_err)?;
        mag.configure_mesh()
            .disable_x_mesh()
            .y_desc(format!("|{name}| [{unit}]"))
            .x_label_formatter(&tick)
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .draw()
            .map_err(draw_err)?;
        mag.draw_series(LineSeries::new(
            finite
                .iter()
                .filter(|p| p.1.norm() > 0.0)
                .map(|p| (p.0, p.1.norm())),
            CURVE.stroke_width(2),
        ))
        .map_err(draw_err)?;
        let mut phase = ChartBuilder::on(&phase_area)
            .caption("phase", ("sans-serif", 15))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(75)
            .build_cartesian_2d(f0..f1, -180.0..180.0)
            .map_err(draw_err)?;
        phase
            .configure_mesh()
            .disable_x_mesh()
            .y_desc("phase [deg]")
            .x_desc("excitation frequency [rad/s]")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .y_labels(5)
            .draw()
            .map_err(draw_err)?;
        // The phase is drawn as points: it jumps by 360 deg where it wraps.
        phase
            .draw_series(
                finite
                    .iter()
                    .map(|p| Circle::new((p.0, p.1.arg().to_degrees()), 2, CURVE.filled())),
            )
            .map_err(draw_err)?;
        let mut ny = ChartBuilder::on(&nyquist)
            .caption("Nyquist", ("sans-serif", 15))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(75)
            .build_cartesian_2d(-reach..reach, -reach..reach)
            .map_err(draw_err)?;
        ny.configure_mesh()
            .x_desc(format!("Re {name} [{unit}]"))
            .y_desc(format!("Im {name} [{unit}]"))
            .x_label_formatter(&|v| sci(*v, reach))
            .y_label_formatter(&|v| sci(*v, reach))
            .x_labels(5)
            .y_labels(7)
            .draw()
            .map_err(draw_err)?;
        ny.draw_series(LineSeries::new(
            finite.iter().map(|p| (p.1.re, p.1.im)),
            CURVE.stroke_width(2),
        ))
        .map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}
