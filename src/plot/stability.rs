//! Stability map: logarithmic decrement of the first damped eigenvalues against spin speed,
//! the zero line (stability limit) and the onset speed.

use super::{draw_err, padded_range, tick, PlotError};
use plotters::prelude::*;

/// Colours of the modes by index, cycled.
const PALETTE: [RGBColor; 6] = [
    RGBColor(0x1f, 0x5f, 0xbf),
    RGBColor(0xc0, 0x30, 0x20),
    RGBColor(0x20, 0x90, 0x40),
    RGBColor(0x90, 0x40, 0xb0),
    RGBColor(0xd0, 0x80, 0x10),
    RGBColor(0x10, 0x90, 0xa0),
];

/// One spin of a map as far as the plot needs it: the spin [rad/s] and the logarithmic
/// decrements of its eigenvalues, ascending damped frequency (what a streamed map keeps).
pub type SpinRow = (f64, Vec<f64>);

/// The curves: for mode index `i` (ascending damped frequency at each spin), the points
/// `(spin, log decrement)` [rad/s, -].
pub fn curves_of(rows: &[SpinRow]) -> Vec<Vec<(f64, f64)>> {
    let n = rows.iter().map(|p| p.1.len()).max().unwrap_or(0);
    (0..n)
        .map(|i| {
            rows.iter()
                .filter_map(|p| p.1.get(i).map(|&d| (p.0, d)))
                .filter(|(_, d)| d.is_finite())
                .collect()
        })
        .collect()
}

/// The stability map as SVG, from the rows of a map and the onset speed [rad/s].
pub fn stability_svg_of(
    title: &str,
    rows: &[SpinRow],
    onset: Option<f64>,
) -> Result<String, PlotError> {
    let cs = curves_of(rows);
    let (s0, s1) = padded_range(rows.iter().map(|p| p.0), 0.0)
        .ok_or_else(|| PlotError::NoData("no spin speeds".into()))?;
    let (d0, d1) = padded_range(
        cs.iter().flatten().map(|p| p.1).chain(std::iter::once(0.0)),
        0.05,
    )
    .ok_or_else(|| PlotError::NoData("no eigenvalues".into()))?;
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (900, 650)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(75)
            .build_cartesian_2d(s0..s1, d0..d1)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .x_desc("spin speed Ω [rad/s]")
            .y_desc("logarithmic decrement [-]")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(draw_err)?;
        for (i, c) in cs.iter().enumerate() {
            let col = PALETTE[i % PALETTE.len()];
            chart
                .draw_series(LineSeries::new(c.iter().copied(), col.stroke_width(2)))
                .map_err(draw_err)?
                .label(format!("mode {}", i + 1))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2))
                });
            chart
                .draw_series(c.iter().map(|&p| Circle::new(p, 3, col.filled())))
                .map_err(draw_err)?;
        }
        chart
            .draw_series(DashedLineSeries::new(
                vec![(s0, 0.0), (s1, 0.0)],
                8,
                5,
                BLACK.stroke_width(1),
            ))
            .map_err(draw_err)?;
        if let Some(onset) = onset {
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((onset, 0.0))
                        + Circle::new((0, 0), 6, BLACK.filled())
                        + Text::new(
                            format!("onset {onset:.1} rad/s"),
                            (10, -18),
                            ("sans-serif", 14).into_font(),
                        ),
                ))
                .map_err(draw_err)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}
