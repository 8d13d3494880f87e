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

/// The phase of `X` \[deg\] against speed, unwrapped (each step between neighbouring speeds
/// taken as the one in (-270, 90] deg) and started in (-180, 180]: one run,
/// no vertical strokes. (A list of runs, for callers that draw each as a curve.)
fn phase_runs(points: &[(f64, NodeResponse)]) -> Vec<Vec<(f64, f64)>> {
    let mut run: Vec<(f64, f64)> = Vec::with_capacity(points.len());
    for (w, n) in points {
        let mut p = phase_deg(n);
        if let Some(&(_, last)) = run.last() {
            // The step taken into (-270, 90]: a half-turn flip (an undamped rotor through a
            // critical speed) is a lag, as the phase of a response falls through resonance.
            let d = (p - last + 270.0).rem_euclid(360.0) - 270.0;
            p = last + d;
        }
        run.push((*w, p));
    }
    vec![run]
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
                .label_style(("sans-serif", 14))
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
                .label_style(("sans-serif", 14))
                .draw()
                .map_err(draw_err)?;
            semi_axes(&mut chart, major.clone(), minor.clone())?;
            for &c in &crit {
                chart_vline(&mut chart, c, 0.0, hi)?;
            }
            critical_labels(&mut chart, &crit, hi)?;
            legend(&mut chart)?;
        }
        // The phase in quarter turns (90 deg), so that the ticks fall on multiples of 90 deg.
        let runs: Vec<Vec<(f64, f64)>> = phase_runs(&points)
            .into_iter()
            .map(|r| r.into_iter().map(|(w, p)| (w, p / 90.0)).collect())
            .collect();
        let (q0, q1) = runs
            .iter()
            .flatten()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| {
                (a.0.min(p.1), a.1.max(p.1))
            });
        let (q0, q1) = ((q0 - 0.25).floor(), (q1 + 0.25).ceil());
        let quarters = (q1 - q0).round() as usize;
        let mut chart = ChartBuilder::on(&lower)
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(w0..w1, q0..q1)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .x_desc("spin speed Ω [rad/s]")
            .y_desc("phase of X [deg]")
            .x_label_formatter(&tick)
            .y_labels(quarters.min(8) + 1)
            .y_label_formatter(&|q: &f64| format!("{:.0}", q * 90.0))
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(draw_err)?;
        for run in runs {
            chart
                .draw_series(LineSeries::new(run, PHASE.stroke_width(2)))
                .map_err(draw_err)?;
        }
        for &c in &crit {
            chart_vline(&mut chart, c, q0, q1)?;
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
    // A label that would run past the right edge of the frame is written to the left of its
    // line instead: nothing is clipped.
    let right = chart.plotting_area().get_pixel_range().0.end;
    let shifts: Vec<i32> = crit
        .iter()
        .zip(&texts)
        .map(|(&c, t)| {
            let x = chart.as_coord_spec().translate(&(c, hi)).0;
            if x + 4 + labels::text_width(t, 13) > right {
                -(labels::text_width(t, 13) + 8)
            } else {
                0
            }
        })
        .collect();
    let anchors: Vec<(i32, i32)> = crit
        .iter()
        .zip(&shifts)
        .map(|(&c, s)| {
            let (x, y) = chart.as_coord_spec().translate(&(c, hi));
            (x + s, y)
        })
        .collect();
    let offsets = labels::place(&anchors, &texts, 13, 4, 4, false, 8);
    for (((&c, text), off), s) in crit.iter().zip(texts).zip(offsets).zip(shifts) {
        chart
            .draw_series(std::iter::once(
                EmptyElement::at((c, hi)) + Text::new(text, (off.0 + s, off.1), ("sans-serif", 13)),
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
        .position(SeriesLabelPosition::MiddleRight)
        .label_font(("sans-serif", 14))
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
    fn the_phase_is_unwrapped_in_one_run() {
        let pts = kikuchi_points();
        let runs = phase_runs(&pts);
        assert_eq!(runs.len(), 1);
        assert_eq!(runs[0].len(), pts.len());
        assert!(runs[0][0].1 > -180.0 && runs[0][0].1 <= 180.0);
        for w in runs[0].windows(2) {
            let d = w[1].1 - w[0].1;
            assert!(d > -270.0 && d <= 90.0, "{d}");
        }
        // Each point is the wrapped phase plus whole turns.
        for ((_, p), (_, n)) in runs[0].iter().zip(&pts) {
            let turns = (p - phase_deg(n)) / 360.0;
            assert!((turns - turns.round()).abs() < 1e-9);
        }
    }

    #[test]
    fn too_few_points_is_an_error() {
        let pts = kikuchi_points();
        assert!(response_svg("x", &pts[..1], &[], &ResponseStyle::default()).is_err());
    }
}
