//! Unbalance response against spin speed: major and minor semi-axes of the orbit at one node
//! (linear or logarithmic), the critical speeds marked, and the phase of `X` below.

use super::{draw_err, labels, padded_range, tick, PlotError};
use dsm_runtime::NodeResponse;
use plotters::prelude::*;

/// Colour of the major semi-axis curve.
pub const MAJOR: RGBColor = RGBColor(0x1f, 0x5f, 0xbf);
/// Colour of the minor semi-axis curve.
pub const MINOR: RGBColor = RGBColor(0xe0, 0x80, 0x10);
/// Colour of the phase curve.
pub const PHASE: RGBColor = RGBColor(0x60, 0x20, 0x90);
/// Colour of the critical speed markers.
pub const CRITICAL: RGBColor = RGBColor(0x90, 0x90, 0x90);

/// How the semi-axes are shown.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseStyle {
    /// Logarithmic semi-axis scale.
    pub log: bool,
    /// The semi-axes are divided by this \[m\] before plotting (1 for metres, 1e-3 for mm, the
    /// eccentricity for a/e).
    pub unit: f64,
    /// The label of the semi-axis axis, with its unit, e.g. `"semi-axis \[mm\]"`.
    pub label: String,
}

impl Default for ResponseStyle {
    fn default() -> Self {
        ResponseStyle {
            log: false,
            unit: 1.0,
            label: "orbit semi-axis [m]".into(),
        }
    }
}

/// Phase of `X` \[deg\], in (-180, 180].
fn phase_deg(n: &NodeResponse) -> f64 {
    n.x.arg().to_degrees()
}

/// Runs of consecutive points, broken at phase jumps over 180 deg so wrapping draws no
/// vertical stroke.
fn phase_runs(points: &[(f64, NodeResponse)]) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (w, n) in points {
        let p = phase_deg(n);
        if let Some(&(_, last)) = runs.last().and_then(|r| r.last()) {
            if (p - last).abs() > 180.0 {
                runs.push(Vec::new());
            }
        }
        runs.last_mut().map(|r| r.push((*w, p))).unwrap_or(());
    }
    runs.retain(|r| !r.is_empty());
    runs
}

/// The response plot of one node: `points` are `(spin speed [rad/s], response)` in speed
/// order, `criticals` [rad/s] are drawn as vertical lines with their value.
pub fn response_svg(
    title: &str,
    points: &[(f64, NodeResponse)],
    criticals: &[f64],
    style: &ResponseStyle,
) -> Result<String, PlotError> {
    let points: Vec<(f64, NodeResponse)> = points
        .iter()
        .filter(|(w, n)| {
            let o = n.orbit();
            w.is_finite() && o.major.is_finite() && o.minor.is_finite()
        })
        .cloned()
        .collect();
    if points.len() < 2 {
        return Err(PlotError::NoData("fewer than two solved speeds".into()));
    }
    let unit = style.unit;
    let (w0, w1) = padded_range(points.iter().map(|p| p.0), 0.0)
        .ok_or_else(|| PlotError::NoData("no speeds".into()))?;
    let (major, minor): (Vec<_>, Vec<_>) = points
        .iter()
        .map(|(w, n)| {
            let o = n.orbit();
            ((*w, o.major / unit), (*w, o.minor / unit))
        })
        .unzip();
    let ymax = major.iter().map(|p| p.1).fold(0.0f64, f64::max);
    if ymax <= 0.0 {
        return Err(PlotError::NoData(
            "the response is zero everywhere (no unbalance?)".into(),
        ));
    }
    let crit: Vec<f64> = criticals
        .iter()
        .copied()
        .filter(|c| *c >= w0 && *c <= w1)
        .collect();
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (900, 800)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let root = root.titled(title, ("sans-serif", 20)).map_err(draw_err)?;
        let (upper, lower) = root.split_vertically(520);
        if style.log {
            let positive = |v: f64| v > 0.0 && v.is_finite();
            let ymin = major
                .iter()
                .chain(&minor)
                .map(|p| p.1)
                .filter(|v| positive(*v))
                .fold(f64::INFINITY, f64::min)
                .max(ymax * 1e-8);
            let (lo, hi) = (ymin / 2.0, ymax * 2.0);
            let mut chart = ChartBuilder::on(&upper)
                .margin(15)
                .x_label_area_size(40)
                .y_label_area_size(80)
                .build_cartesian_2d(w0..w1, (lo..hi).log_scale())
                .map_err(draw_err)?;
            chart
                .configure_mesh()
                .x_desc("spin speed Ω [rad/s]")
                .y_desc(style.label.as_str())
                .x_label_formatter(&tick)
                .y_label_formatter(&tick)
                .draw()
                .map_err(draw_err)?;
            let clip = |v: &[(f64, f64)]| -> Vec<(f64, f64)> {
                v.iter().map(|&(w, a)| (w, a.max(lo))).collect()
            };
            semi_axes(&mut chart, clip(&major), clip(&minor))?;
            for &c in &crit {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![(c, lo), (c, hi)],
                        CRITICAL.stroke_width(1),
                    )))
                    .map_err(draw_err)?;
            }
            critical_labels(&mut chart, &crit, hi)?;
            legend(&mut chart)?;
        } else {
            let hi = ymax * 1.08;
            let mut chart = ChartBuilder::on(&upper)
                .margin(15)
                .x_label_area_size(40)
                .y_label_area_size(80)
                .build_cartesian_2d(w0..w1, 0.0..hi)
                .map_err(draw_err)?;
            chart
                .configure_mesh()
                .x_desc("spin speed Ω [rad/s]")
                .y_desc(style.label.as_str())
                .x_label_formatter(&tick)
                .y_label_formatter(&tick)
                .draw()
                .map_err(draw_err)?;
            semi_axes(&mut chart, major.clone(), minor.clone())?;
            for &c in &crit {
                chart_vline(&mut chart, c, 0.0, hi)?;
            }
            critical_labels(&mut chart, &crit, hi)?;
            legend(&mut chart)?;
        }
        let mut chart = ChartBuilder::on(&lower)
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(w0..w1, -180.0..180.0)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .x_desc("spin speed Ω [rad/s]")
            .y_desc("phase of X [deg]")
            .x_label_formatter(&tick)
            .y_labels(9)
            .draw()
            .map_err(draw_err)?;
        for run in phase_runs(&points) {
            chart
                .draw_series(LineSeries::new(run, PHASE.stroke_width(2)))
                .map_err(draw_err)?;
        }
        for &c in &crit {
            chart_vline(&mut chart, c, -180.0, 180.0)?;
        }
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}

fn chart_vline<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<
        'a,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    c: f64,
    lo: f64,
    hi: f64,
) -> Result<(), PlotError> {
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(c, lo), (c, hi)],
            CRITICAL.stroke_width(1),
        )))
        .map_err(draw_err)?;
    Ok(())
}

/// The value of each critical speed `crit` [rad/s] at the top `hi` of its line, crowded ones on
/// further rows.
fn critical_labels<'a, DB: DrawingBackend + 'a, CT: CoordTranslate<From = (f64, f64)>>(
    chart: &mut ChartContext<'a, DB, CT>,
    crit: &[f64],
    hi: f64,
) -> Result<(), PlotError> {
    let texts: Vec<String> = crit.iter().map(|c| format!("{c:.1} rad/s")).collect();
    let anchors: Vec<(i32, i32)> = crit
        .iter()
        .map(|&c| chart.as_coord_spec().translate(&(c, hi)))
        .collect();
    let offsets = labels::place(&anchors, &texts, 13, 4, 4, false, 8);
    for ((&c, text), off) in crit.iter().zip(texts).zip(offsets) {
        chart
            .draw_series(std::iter::once(
                EmptyElement::at((c, hi)) + Text::new(text, off, ("sans-serif", 13)),
            ))
            .map_err(draw_err)?;
    }
    Ok(())
}

fn semi_axes<'a, DB: DrawingBackend + 'a, CT: CoordTranslate<From = (f64, f64)>>(
    chart: &mut ChartContext<'a, DB, CT>,
    major: Vec<(f64, f64)>,
    minor: Vec<(f64, f64)>,
) -> Result<(), PlotError> {
    chart
        .draw_series(LineSeries::new(major, MAJOR.stroke_width(2)))
        .map_err(draw_err)?
        .label("major semi-axis a")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], MAJOR.stroke_width(2)));
    chart
        .draw_series(LineSeries::new(minor, MINOR.stroke_width(2)))
        .map_err(draw_err)?
        .label("minor semi-axis b")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], MINOR.stroke_width(2)));
    Ok(())
}

fn legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate<From = (f64, f64)>>(
    chart: &mut ChartContext<'a, DB, CT>,
) -> Result<(), PlotError> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(draw_err)
}

#[cfg(test)]
mod tests {
    use super::super::svg_check::*;
    use super::*;
    use dsm_runtime::Rotor;
    use dsm_runtime::Sweeper;

    fn hex(c: RGBColor) -> String {
        format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
    }

    fn kikuchi_points() -> Vec<(f64, NodeResponse)> {
        let rotor = Rotor::from_file(format!(
            "{}/rotors/kikuchi-three-disk.toml",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap();
        let mut sw = Sweeper::new(&rotor).unwrap();
        (1..=120)
            .map(|i| {
                let w = 25.0 * i as f64;
                (w, sw.solve(w).unwrap().nodes[2])
            })
            .collect()
    }

    #[test]
    fn response_has_both_semi_axes_and_the_phase() {
        let pts = kikuchi_points();
        for log in [false, true] {
            let style = ResponseStyle {
                log,
                unit: 1e-3,
                label: "semi-axis [mm]".into(),
            };
            let svg = response_svg("Fig. 6", &pts, &[300.0, 900.0], &style).unwrap();
            assert_well_formed(&svg);
            // One curve each plus the legend sample.
            assert_eq!(polylines_with(&svg, &hex(MAJOR)), 2);
            assert_eq!(polylines_with(&svg, &hex(MINOR)), 2);
            assert_eq!(polylines_with(&svg, &hex(PHASE)), phase_runs(&pts).len());
            assert_eq!(polylines_with(&svg, &hex(CRITICAL)), 4);
            assert!(svg.contains("semi-axis [mm]") && svg.contains("phase of X [deg]"));
            assert!(svg.contains("300.0 rad/s") && svg.contains("900.0 rad/s"));
            let major = &polyline_points(&svg, &hex(MAJOR))[0];
            assert_eq!(major.len(), pts.len());
            // Speed increases left to right across the canvas.
            assert!(major.windows(2).all(|p| p[1].0 >= p[0].0));
            assert!(major
                .iter()
                .all(|p| (0.0..=900.0).contains(&p.0) && (0.0..=800.0).contains(&p.1)));
        }
    }

    /// Kikuchi's thirteen critical speeds below 3200 rad/s, three of them within 170 rad/s.
    const KIKUCHI_CRITICALS: [f64; 13] = [
        238.790, 257.797, 697.302, 876.801, 1122.014, 1488.818, 1676.065, 2054.671, 2373.973,
        2478.228, 2542.675, 3123.778, 3191.840,
    ];

    #[test]
    fn crowded_critical_labels_do_not_overlap() {
        let pts = kikuchi_points();
        for log in [false, true] {
            let style = ResponseStyle {
                log,
                ..ResponseStyle::default()
            };
            let svg = response_svg("crowded", &pts, &KIKUCHI_CRITICALS, &style).unwrap();
            let boxes = super::super::labels::tests::text_boxes(&svg, " rad/s");
            // Every critical inside the sweep (25..3000 rad/s) is labelled, none overprinted.
            assert_eq!(boxes.len(), 11, "{boxes:?}");
            super::super::labels::tests::assert_no_overlap(&boxes);
        }
    }

    #[test]
    fn too_few_points_is_an_error() {
        let pts = kikuchi_points();
        assert!(response_svg("x", &pts[..1], &[], &ResponseStyle::default()).is_err());
    }
}
