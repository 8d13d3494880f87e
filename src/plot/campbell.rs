//! Campbell diagram: whirl speeds against spin speed, forward and backward branches in
//! different colours, the 1X line (whirl = spin) and the critical speeds on it.

use super::{draw_err, labels, padded_range, tick, PlotError};
use dsm_runtime::CampbellDiagram;
use dsm_runtime::WhirlClass;
use plotters::prelude::*;

/// Colour of forward-whirl curves.
pub const FORWARD: RGBColor = RGBColor(0x1f, 0x5f, 0xbf);
/// Colour of backward-whirl curves.
pub const BACKWARD: RGBColor = RGBColor(0xc0, 0x30, 0x20);
/// Colour of mixed-whirl curves and of the branches of anisotropic rotors.
pub const MIXED: RGBColor = RGBColor(0x20, 0x90, 0x40);

/// One critical speed to mark on the 1X line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalMark {
    /// The critical speed [rad/s].
    pub speed: f64,
    /// Its whirl sense.
    pub whirl: WhirlClass,
}

fn colour(c: Option<WhirlClass>) -> RGBColor {
    match c {
        Some(WhirlClass::Forward) => FORWARD,
        Some(WhirlClass::Backward) => BACKWARD,
        _ => MIXED,
    }
}

/// One curve: its whirl class (`None`: any), count index, and runs of `(spin, whirl speed)`
/// [rad/s].
pub type Curve = (Option<WhirlClass>, usize, Vec<Vec<(f64, f64)>>);

/// One spin of a diagram as far as a plot needs it: the spin [rad/s] and its whirl speeds
/// `(class, index, speed [rad/s])`, without mode shapes (what a streamed diagram keeps).
pub type SpinRow = (f64, Vec<(WhirlClass, usize, f64)>);

/// The rows of a whole diagram.
pub fn rows(d: &CampbellDiagram) -> Vec<SpinRow> {
    d.spins
        .iter()
        .zip(&d.whirl)
        .map(|(&s, ws)| (s, ws.iter().map(|w| (w.whirl, w.index, w.speed)).collect()))
        .collect()
}

/// The curve keys `(class, index)` of `rows`, ordered (class `None` when not `isotropic`).
pub fn curve_keys(rows: &[SpinRow], isotropic: bool) -> Vec<(Option<WhirlClass>, usize)> {
    let mut keys: Vec<(Option<WhirlClass>, usize)> = Vec::new();
    for (c, i, _) in rows.iter().flat_map(|r| &r.1) {
        let k = (if isotropic { Some(*c) } else { None }, *i);
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    keys.sort_by_key(|&(c, i)| (c.map(WhirlClass::name), i));
    keys
}

/// One curve of `rows`: at each spin, the speed of class `c` (any if `None`) and index `i`.
pub fn curve_of(rows: &[SpinRow], c: Option<WhirlClass>, i: usize) -> Vec<Option<f64>> {
    rows.iter()
        .map(|(_, ws)| {
            ws.iter()
                .find(|w| w.1 == i && c.is_none_or(|c| c == w.0))
                .map(|w| w.2)
        })
        .collect()
}

/// The curves of the diagram: `(class, index, runs of (spin, whirl speed))`, a run broken
/// wherever the curve was not computed. `None` class: anisotropic, one branch by index.
#[cfg(test)]
pub fn curves(d: &CampbellDiagram, isotropic: bool) -> Vec<Curve> {
    curves_of(&rows(d), isotropic)
}

/// [`curves`] of the rows of a diagram.
pub fn curves_of(rows: &[SpinRow], isotropic: bool) -> Vec<Curve> {
    curve_keys(rows, isotropic)
        .into_iter()
        .map(|(c, i)| {
            let mut runs = vec![Vec::new()];
            for ((spin, _), v) in rows.iter().zip(curve_of(rows, c, i)) {
                let spin = *spin;
                match v {
                    Some(v) if v.is_finite() => {
                        runs.last_mut().map(|r| r.push((spin, v))).unwrap_or(())
                    }
                    _ => runs.push(Vec::new()),
                }
            }
            runs.retain(|r| !r.is_empty());
            (c, i, runs)
        })
        .collect()
}

/// The Campbell diagram as SVG: every curve of `d` (one polyline a curve and run), the 1X
/// line, and `criticals` [rad/s] marked and labelled where they fall inside the plot.
pub fn campbell_svg(
    title: &str,
    d: &CampbellDiagram,
    isotropic: bool,
    criticals: &[CriticalMark],
) -> Result<String, PlotError> {
    campbell_svg_of(title, &rows(d), isotropic, criticals)
}

/// [`campbell_svg`] of the rows of a diagram.
pub fn campbell_svg_of(
    title: &str,
    rows: &[SpinRow],
    isotropic: bool,
    criticals: &[CriticalMark],
) -> Result<String, PlotError> {
    campbell_svg_framed(title, rows, isotropic, criticals, None)
}

/// The parts of `run` below `top`, each cut where the curve crosses `top` (the crossing
/// interpolated), so that a curve runs on to the edge of the frame instead of stopping short.
fn clip_run(run: &[(f64, f64)], top: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (k, &p) in run.iter().enumerate() {
        let inside = p.1 <= top;
        if k > 0 {
            let q = run[k - 1];
            if (q.1 <= top) != inside {
                let t = (top - q.1) / (p.1 - q.1);
                let cut = (q.0 + t * (p.0 - q.0), top);
                if inside {
                    out.push(vec![cut]);
                } else if let Some(r) = out.last_mut() {
                    r.push(cut);
                }
            }
        }
        if inside {
            if let Some(r) = out.last_mut() {
                r.push(p);
            }
        }
    }
    out.retain(|r| r.len() > 1);
    out
}

/// [`campbell_svg_of`] with the frame's top at `frame_top` \[rad/s\] (5 % above it): the
/// rows may hold more modes than the frame shows (a margin above the lowest N, so that a curve
/// leaving the lowest N still runs to the edge); curves are cut at the frame. `None`: the
/// frame holds every curve.
pub fn campbell_svg_framed(
    title: &str,
    rows: &[SpinRow],
    isotropic: bool,
    criticals: &[CriticalMark],
    frame_top: Option<f64>,
) -> Result<String, PlotError> {
    let cs = curves_of(rows, isotropic);
    let (s0, s1) = padded_range(rows.iter().map(|r| r.0), 0.0)
        .ok_or_else(|| PlotError::NoData("no spin speeds".into()))?;
    let top = frame_top.unwrap_or_else(|| {
        cs.iter()
            .flat_map(|c| c.2.iter().flatten().map(|p| p.1))
            .fold(f64::NEG_INFINITY, f64::max)
    });
    if !top.is_finite() || top <= 0.0 {
        return Err(PlotError::NoData("no whirl speeds".into()));
    }
    let top = top * 1.05;
    let cs: Vec<Curve> = cs
        .into_iter()
        .map(|(c, i, runs)| {
            let runs: Vec<Vec<(f64, f64)>> = runs.iter().flat_map(|r| clip_run(r, top)).collect();
            (c, i, runs)
        })
        .filter(|c| !c.2.is_empty())
        .collect();
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (900, 650)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(75)
            .build_cartesian_2d(s0..s1, 0.0..top)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .x_desc("spin speed Ω [rad/s]")
            .y_desc("whirl speed ω [rad/s]")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(draw_err)?;
        let mut legend_done: Vec<Option<WhirlClass>> = Vec::new();
        for (c, _i, runs) in &cs {
            let col = colour(*c);
            for run in runs {
                let s = chart
                    .draw_series(LineSeries::new(run.iter().copied(), col.stroke_width(2)))
                    .map_err(draw_err)?;
                if !legend_done.contains(c) {
                    legend_done.push(*c);
                    let name = match c {
                        Some(k) => format!("{} whirl", k.name()),
                        None => "whirl speed".into(),
                    };
                    s.label(name).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2))
                    });
                }
            }
        }
        let x_end = s1.min(top);
        chart
            .draw_series(DashedLineSeries::new(
                vec![(s0.max(0.0), s0.max(0.0)), (x_end, x_end)],
                8,
                5,
                BLACK.stroke_width(1),
            ))
            .map_err(draw_err)?
            .label("1X (ω = Ω)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
        let shown: Vec<&CriticalMark> = criticals
            .iter()
            .filter(|m| m.speed >= s0 && m.speed <= s1 && m.speed <= top)
            .collect();
        let texts: Vec<String> = shown
            .iter()
            .map(|m| format!("{:.1} rad/s ({})", m.speed, &m.whirl.name()[..1]))
            .collect();
        let anchors: Vec<(i32, i32)> = shown
            .iter()
            .map(|m| chart.backend_coord(&(m.speed, m.speed)))
            .collect();
        let offsets = labels::place(&anchors, &texts, 13, 10, -6, true, 12);
        for ((m, text), off) in shown.iter().zip(texts).zip(offsets) {
            let col = colour(Some(m.whirl));
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((m.speed, m.speed))
                        + Circle::new((0, 0), 5, col.filled())
                        + Text::new(text, off, ("sans-serif", 13).into_font().color(&col)),
                ))
                .map_err(draw_err)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::super::svg_check::*;
    use super::*;

    #[test]
    fn a_curve_is_cut_at_the_frame_not_dropped() {
        let run = [(0.0, 1.0), (1.0, 3.0), (2.0, 1.0), (3.0, 0.5)];
        let parts = clip_run(&run, 2.0);
        assert_eq!(parts.len(), 2);
        assert_eq!(parts[0], vec![(0.0, 1.0), (0.5, 2.0)]);
        assert_eq!(parts[1], vec![(1.5, 2.0), (2.0, 1.0), (3.0, 0.5)]);
        assert!(clip_run(&[(0.0, 3.0), (1.0, 4.0)], 2.0).is_empty());
    }
    use dsm_runtime::Rotor;
    use dsm_runtime::{campbell, critical_speeds, CriticalQuery};

    fn fig4() -> Rotor {
        Rotor::from_file(format!(
            "{}/rotors/raffa-vatta-fig4.toml",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap()
    }

    #[test]
    fn campbell_has_one_polyline_a_curve_and_the_criticals() {
        let rotor = fig4();
        let d = campbell(&rotor, &[0.0, 500.0, 1000.0, 1500.0, 2000.0], 4).unwrap();
        let crit: Vec<CriticalMark> = critical_speeds(&rotor, CriticalQuery::Below(2000.0))
            .unwrap()
            .into_iter()
            .map(|c| CriticalMark {
                speed: c.speed,
                whirl: c.whirl,
            })
            .collect();
        assert!(!crit.is_empty());
        let svg = campbell_svg("Fig. 4", &d, true, &crit).unwrap();
        assert_well_formed(&svg);
        let cs = curves(&d, true);
        let hex = |c: RGBColor| format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2);
        let n_fw = cs
            .iter()
            .filter(|c| c.0 == Some(WhirlClass::Forward))
            .map(|c| c.2.len())
            .sum::<usize>();
        let n_bw = cs
            .iter()
            .filter(|c| c.0 == Some(WhirlClass::Backward))
            .map(|c| c.2.len())
            .sum::<usize>();
        assert!(n_fw >= 1 && n_bw >= 1);
        // One polyline a curve run, plus one legend sample a class.
        assert_eq!(polylines_with(&svg, &hex(FORWARD)), n_fw + 1);
        assert_eq!(polylines_with(&svg, &hex(BACKWARD)), n_bw + 1);
        assert!(svg.contains("spin speed Ω [rad/s]"));
        assert!(svg.contains("whirl speed ω [rad/s]"));
        for c in &crit {
            assert!(
                svg.contains(&format!("{:.1} rad/s", c.speed)),
                "critical {} not labelled",
                c.speed
            );
        }
        // Every curve point lies inside the 900x650 canvas.
        for line in polyline_points(&svg, &hex(FORWARD)) {
            for (x, y) in line {
                assert!((0.0..=900.0).contains(&x) && (0.0..=650.0).contains(&y));
            }
        }
    }

    #[test]
    fn crowded_critical_labels_do_not_overlap() {
        let rotor = Rotor::from_file(format!(
            "{}/rotors/kikuchi-three-disk.toml",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap();
        let spins: Vec<f64> = (0..=12).map(|i| 275.0 * i as f64).collect();
        let d = campbell(&rotor, &spins, 14).unwrap();
        let crit: Vec<CriticalMark> = critical_speeds(&rotor, CriticalQuery::Below(3300.0))
            .unwrap()
            .into_iter()
            .map(|c| CriticalMark {
                speed: c.speed,
                whirl: c.whirl,
            })
            .collect();
        let svg = campbell_svg("crowded", &d, false, &crit).unwrap();
        let boxes = super::super::labels::tests::text_boxes(&svg, "rad/s (");
        assert!(boxes.len() >= 10, "{boxes:?}");
        super::super::labels::tests::assert_no_overlap(&boxes);
    }

    #[test]
    fn empty_diagram_is_an_error() {
        let d = CampbellDiagram {
            spins: vec![],
            whirl: vec![],
        };
        assert!(matches!(
            campbell_svg("x", &d, true, &[]),
            Err(PlotError::NoData(_))
        ));
    }
}
