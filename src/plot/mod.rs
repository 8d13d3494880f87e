//! SVG plots (with `plotters`, text as SVG `<text>`, no system fonts needed), one file a kind.
//! Every plot is returned as an SVG document in a `String`; [`write_svg`] puts it in a file.

pub mod campbell;
pub mod damped_campbell;
pub mod damped_mode;
pub mod frf;
mod labels;
pub mod level1;
pub mod mode_shape;
pub mod modes;
pub mod orbit;
pub mod response;
pub mod rotor;
pub mod separation;
pub mod stability;
pub mod static_deflection;
pub mod torsional;
pub mod torsional_response;
pub mod ucs;

use plotters::chart::{ChartContext, SeriesAnno};
use plotters::coord::CoordTranslate;
use plotters::prelude::*;
use std::path::Path;

/// Why a plot could not be produced.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// Nothing finite to plot.
    #[error("nothing to plot: {0}")]
    NoData(String),
    /// The drawing library failed.
    #[error("cannot draw the plot: {0}")]
    Draw(String),
    /// The SVG file could not be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file \[path\].
        path: String,
        /// The operating-system error.
        source: std::io::Error,
    },
}

/// Maps a `plotters` error into [`PlotError::Draw`].
pub(crate) fn draw_err(e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// Writes an SVG document to `path`.
///
/// The figure is written whole to a temporary file beside `path` and renamed to `path` only
/// when complete, so that no partial or empty figure is ever left behind.
pub fn write_svg(path: &Path, svg: &str) -> Result<(), PlotError> {
    let error = |source| PlotError::Write {
        path: path.display().to_string(),
        source,
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "figure.svg".into());
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    if let Err(e) = std::fs::write(&tmp, svg).and_then(|()| std::fs::rename(&tmp, path)) {
        let _ = std::fs::remove_file(&tmp);
        return Err(error(e));
    }
    Ok(())
}

/// `(min, max)` of the finite values, widened so that the range is never empty.
pub(crate) fn padded_range(values: impl IntoIterator<Item = f64>, pad: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return None;
    }
    let span = hi - lo;
    let span = if span > 0.0 { span } else { lo.abs().max(1.0) };
    Some((lo - pad * span, hi + pad * span))
}

/// Axis tick labels with a few significant digits, whatever the magnitude.
pub(crate) fn tick(v: &f64) -> String {
    let a = v.abs();
    // Rounding leaves ticks such as -1.1e-16 where 0 is meant; no plotted quantity here is
    // that small.
    if a < 1e-13 {
        "0".into()
    } else if (1e-3..1e6).contains(&a) {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    } else {
        let s = format!("{v:.2e}");
        match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.')),
            None => s,
        }
    }
}

/// The unit of the speed axes of a figure: the numbers are computed in rad/s and only the
/// axis (ticks, label, critical-speed values) is shown in this unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SpeedUnit {
    /// \[rad/s\].
    #[default]
    RadPerSec,
    /// Revolutions a minute (`30/π` rpm a rad/s).
    Rpm,
}

impl SpeedUnit {
    /// `rpm` when `rpm`, else rad/s.
    pub fn rpm_if(rpm: bool) -> Self {
        if rpm {
            SpeedUnit::Rpm
        } else {
            SpeedUnit::RadPerSec
        }
    }

    /// A speed \[rad/s\] in this unit.
    pub fn of(self, w: f64) -> f64 {
        match self {
            SpeedUnit::RadPerSec => w,
            SpeedUnit::Rpm => w * 30.0 / std::f64::consts::PI,
        }
    }

    /// The unit's symbol.
    pub fn symbol(self) -> &'static str {
        match self {
            SpeedUnit::RadPerSec => "rad/s",
            SpeedUnit::Rpm => "rpm",
        }
    }

    /// A speed \[rad/s\] as a label in this unit (`934.6 rad/s`, `8925 rpm`).
    pub fn label(self, w: f64) -> String {
        match self {
            SpeedUnit::RadPerSec => format!("{w:.1} rad/s"),
            SpeedUnit::Rpm => format!("{:.0} rpm", self.of(w)),
        }
    }
}

/// The linear (or, in `y`, logarithmic) map of a chart's data coordinates to pixels, in
/// floating point: plotters rounds every coordinate to a whole pixel, which turns a steep or
/// slowly varying curve into a staircase. Calibrated on plotters' own map at two corners, so
/// the curves meet its axes and ticks.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Frame {
    x: (f64, f64),
    y: (f64, f64),
    px: (f64, f64),
    py: (f64, f64),
    log_y: bool,
}

impl Frame {
    /// The frame of `chart`, whose data ranges are `x` and `y` (logarithmic in `y` if `log_y`).
    pub(crate) fn of<'a, DB: DrawingBackend + 'a, CT: CoordTranslate<From = (f64, f64)>>(
        chart: &ChartContext<'a, DB, CT>,
        x: (f64, f64),
        y: (f64, f64),
        log_y: bool,
    ) -> Frame {
        let a = chart.as_coord_spec().translate(&(x.0, y.0));
        let b = chart.as_coord_spec().translate(&(x.1, y.1));
        Frame {
            x,
            y,
            px: (f64::from(a.0), f64::from(b.0)),
            py: (f64::from(a.1), f64::from(b.1)),
            log_y,
        }
    }

    /// The pixel position of the data point `p`.
    pub(crate) fn map(&self, p: (f64, f64)) -> (f64, f64) {
        let t = (p.0 - self.x.0) / (self.x.1 - self.x.0);
        let u = if self.log_y {
            (p.1.ln() - self.y.0.ln()) / (self.y.1.ln() - self.y.0.ln())
        } else {
            (p.1 - self.y.0) / (self.y.1 - self.y.0)
        };
        (
            self.px.0 + t * (self.px.1 - self.px.0),
            self.py.0 + u * (self.py.1 - self.py.0),
        )
    }

    /// The frame's box in pixels: left, top, right, bottom.
    pub(crate) fn bounds(&self) -> (f64, f64, f64, f64) {
        (
            self.px.0.min(self.px.1),
            self.py.0.min(self.py.1),
            self.px.0.max(self.px.1),
            self.py.0.max(self.py.1),
        )
    }
}

/// Curves with sub-pixel coordinates. Each curve is drawn through plotters as a placeholder
/// (a polyline in a colour of its own, so that plotters' legend and drawing order still
/// hold), and [`FineLines::finish`] replaces each placeholder with the real polyline: its
/// coordinates to 0.01 px, clipped to its frame.
#[derive(Debug, Default)]
pub(crate) struct FineLines {
    lines: Vec<String>,
}

impl FineLines {
    /// The placeholder colour of curve `k`: `#01xxxx`, a colour no figure uses.
    fn key(k: usize) -> RGBColor {
        RGBColor(0x01, (k >> 8) as u8, (k & 0xff) as u8)
    }

    /// Draws `points` (data coordinates of `frame`) in `colour`, `width` px wide; returns
    /// the series, for a legend entry.
    pub(crate) fn line<'a, 'b, DB: DrawingBackend + 'a, CT: CoordTranslate<From = (f64, f64)>>(
        &mut self,
        chart: &'b mut ChartContext<'a, DB, CT>,
        frame: &Frame,
        points: &[(f64, f64)],
        colour: RGBColor,
        width: u32,
    ) -> Result<&'b mut SeriesAnno<'a, DB>, PlotError> {
        self.styled(chart, frame, points, colour, width, "")
    }

    /// [`Self::line`] dashed (8 px dashes, 5 px gaps).
    pub(crate) fn dashed<'a, 'b, DB: DrawingBackend + 'a, CT: CoordTranslate<From = (f64, f64)>>(
        &mut self,
        chart: &'b mut ChartContext<'a, DB, CT>,
        frame: &Frame,
        points: &[(f64, f64)],
        colour: RGBColor,
        width: u32,
    ) -> Result<&'b mut SeriesAnno<'a, DB>, PlotError> {
        self.styled(
            chart,
            frame,
            points,
            colour,
            width,
            " stroke-dasharray=\"8,5\"",
        )
    }

    fn styled<'a, 'b, DB: DrawingBackend + 'a, CT: CoordTranslate<From = (f64, f64)>>(
        &mut self,
        chart: &'b mut ChartContext<'a, DB, CT>,
        frame: &Frame,
        points: &[(f64, f64)],
        colour: RGBColor,
        width: u32,
        extra: &str,
    ) -> Result<&'b mut SeriesAnno<'a, DB>, PlotError> {
        let k = self.lines.len();
        let (l, t, r, b) = frame.bounds();
        let coords: Vec<String> = points
            .iter()
            .map(|&p| frame.map(p))
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .map(|(x, y)| format!("{x:.2},{y:.2}"))
            .collect();
        self.lines.push(format!(
            "<clipPath id=\"dsm-fine-{k}\"><rect x=\"{l}\" y=\"{t}\" width=\"{}\" height=\"{}\"/>\
             </clipPath><polyline fill=\"none\" opacity=\"1\" stroke=\"#{:02X}{:02X}{:02X}\" \
             stroke-width=\"{width}\"{extra} stroke-linejoin=\"round\" clip-path=\"url(#dsm-fine-{k})\" \
             points=\"{}\"/>",
            r - l,
            b - t,
            colour.0,
            colour.1,
            colour.2,
            coords.join(" ")
        ));
        let start = points.first().copied().unwrap_or((frame.x.0, frame.y.0));
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![start, start],
                Self::key(k).stroke_width(1),
            )))
            .map_err(draw_err)
    }

    /// `svg` with every placeholder replaced by its curve.
    pub(crate) fn finish(self, svg: String) -> String {
        let mut svg = svg;
        for (k, line) in self.lines.iter().enumerate() {
            let c = Self::key(k);
            let tag = format!("stroke=\"#{:02X}{:02X}{:02X}\"", c.0, c.1, c.2);
            let Some(at) = svg.find(&tag) else { continue };
            let Some(open) = svg[..at].rfind("<polyline") else {
                continue;
            };
            let Some(close) = svg[at..].find("/>").map(|e| at + e + 2) else {
                continue;
            };
            svg.replace_range(open..close, line);
        }
        svg
    }
}

/// The symbol of a legend entry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Symbol {
    /// A solid line `width` px wide.
    Line(u32),
    /// A dashed line.
    Dashed,
    /// A filled circle.
    Dot,
    /// A filled triangle, apex up.
    Triangle,
    /// A filled square.
    Square,
    /// A filled rectangle taller than wide (a disk, seen edge-on).
    Bar,
}

/// Height \[px\] of one legend row.
pub(crate) const LEGEND_ROW: i32 = 20;
/// Font size \[px\] of legend text.
pub(crate) const LEGEND_FONT: i32 = 14;

/// Width \[px\] of the legend of `entries`.
pub(crate) fn legend_width(entries: &[(Symbol, String, RGBColor)]) -> i32 {
    entries
        .iter()
        .map(|e| labels::text_width(&e.1, LEGEND_FONT))
        .max()
        .unwrap_or(0)
        + 48
}

/// One legend entry: the symbol from `x + 8` to `x + 32`, the text from `x + 40`, centred
/// on the row `cy` \[px\].
fn draw_legend_entry<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    (x, cy): (i32, i32),
    (sym, text, col): &(Symbol, String, RGBColor),
) -> Result<(), PlotError> {
    let (sx, ex) = (x + 8, x + 32);
    let mid = (sx + ex) / 2;
    match sym {
        Symbol::Line(width) => area.draw(&PathElement::new(
            vec![(sx, cy), (ex, cy)],
            col.stroke_width(*width),
        )),
        Symbol::Dashed => {
            for s in [sx, sx + 10, sx + 20] {
                area.draw(&PathElement::new(
                    vec![(s, cy), (s + 5, cy)],
                    col.stroke_width(1),
                ))
                .map_err(draw_err)?;
            }
            Ok(())
        }
        Symbol::Dot => area.draw(&Circle::new((mid, cy), 5, col.filled())),
        Symbol::Triangle => area.draw(&Polygon::new(
            vec![(mid, cy - 6), (mid - 6, cy + 5), (mid + 6, cy + 5)],
            col.filled(),
        )),
        Symbol::Square => area.draw(&Rectangle::new(
            [(mid - 5, cy - 5), (mid + 5, cy + 5)],
            col.filled(),
        )),
        Symbol::Bar => area.draw(&Rectangle::new(
            [(mid - 3, cy - 8), (mid + 3, cy + 8)],
            col.filled(),
        )),
    }
    .map_err(draw_err)?;
    area.draw(&Text::new(
        text.clone(),
        (x + 40, cy - LEGEND_FONT / 2 - 1),
        ("sans-serif", LEGEND_FONT).into_font(),
    ))
    .map_err(draw_err)
}

/// Draws a boxed legend with its top-left corner at `(x, y)` \[px\] of `area`, one row an
/// entry: the symbol, then the text. The callers put it outside their frames, where no curve
/// runs.
pub(crate) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    (x, y): (i32, i32),
    entries: &[(Symbol, String, RGBColor)],
) -> Result<(), PlotError> {
    if entries.is_empty() {
        return Ok(());
    }
    let w = legend_width(entries);
    let h = LEGEND_ROW * entries.len() as i32 + 8;
    area.draw(&Rectangle::new([(x, y), (x + w, y + h)], WHITE.filled()))
        .map_err(draw_err)?;
    area.draw(&Rectangle::new(
        [(x, y), (x + w, y + h)],
        BLACK.stroke_width(1),
    ))
    .map_err(draw_err)?;
    for (k, e) in entries.iter().enumerate() {
        let cy = y + 4 + LEGEND_ROW * k as i32 + LEGEND_ROW / 2;
        draw_legend_entry(area, (x, cy), e)?;
    }
    Ok(())
}

/// Draws the legend `entries` in one row starting at `(x, y)` \[px\] (the row's vertical
/// middle), unboxed, for a band outside the frames; returns the row's width \[px\].
pub(crate) fn draw_legend_row<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    (x, y): (i32, i32),
    entries: &[(Symbol, String, RGBColor)],
) -> Result<i32, PlotError> {
    let mut at = x;
    for e in entries {
        // One boxed entry drawn borderless: its box is the background's colour.
        let w = labels::text_width(&e.1, LEGEND_FONT) + 48;
        draw_legend_entry(area, (at, y), e)?;
        at += w;
    }
    Ok(at - x)
}

/// The width \[px\] of [`draw_legend_row`] of `entries`.
pub(crate) fn legend_row_width(entries: &[(Symbol, String, RGBColor)]) -> i32 {
    entries
        .iter()
        .map(|e| labels::text_width(&e.1, LEGEND_FONT) + 48)
        .sum()
}

#[cfg(test)]
pub(crate) mod svg_check {
    //! Structural checks of the SVG documents (no pixel snapshots).

    /// The document is one `<svg ...>...</svg>` element whose tags balance.
    pub fn assert_well_formed(svg: &str) {
        let t = svg.trim();
        assert!(t.starts_with("<svg"), "does not start with <svg");
        assert!(t.ends_with("</svg>"), "does not end with </svg>");
        let mut stack: Vec<String> = Vec::new();
        let mut rest = t;
        while let Some(i) = rest.find('<') {
            let after = &rest[i + 1..];
            let j = after.find('>').expect("unterminated tag");
            let tag = &after[..j];
            if let Some(name) = tag.strip_prefix('/') {
                assert_eq!(
                    stack.pop().as_deref(),
                    Some(name.trim()),
                    "unbalanced </{name}>"
                );
            } else if !tag.ends_with('/') && !tag.starts_with('?') && !tag.starts_with('!') {
                let name = tag.split_whitespace().next().unwrap_or("").to_string();
                stack.push(name);
            }
            rest = &after[j + 1..];
        }
        assert!(stack.is_empty(), "unclosed elements {stack:?}");
    }

    /// The contents of the `<text>` elements, trimmed.
    pub fn texts(svg: &str) -> Vec<String> {
        svg.split("<text")
            .skip(1)
            .filter_map(|p| {
                let s = p.find('>')? + 1;
                let e = p.find("</text>")?;
                Some(p[s..e].trim().to_string())
            })
            .collect()
    }

    /// Number of `<polyline` elements drawn with this stroke colour (`#RRGGBB`).
    pub fn polylines_with(svg: &str, colour: &str) -> usize {
        svg.split("<polyline")
            .skip(1)
            .filter(|p| {
                let end = p.find("/>").unwrap_or(p.len());
                p[..end].contains(&format!("stroke=\"{colour}\""))
            })
            .count()
    }

    /// The curves in `colour` are drawn with sub-pixel coordinates: most of their
    /// coordinates (three quarters at least) are not whole pixels (plotters would round
    /// every one).
    pub fn assert_sub_pixel(svg: &str, colour: &str) {
        let pts: Vec<(f64, f64)> = polyline_points(svg, colour)
            .into_iter()
            .filter(|l| l.len() > 2)
            .flatten()
            .collect();
        assert!(!pts.is_empty(), "no curve in {colour}");
        let whole = pts
            .iter()
            .filter(|p| p.0.fract() == 0.0 && p.1.fract() == 0.0)
            .count();
        assert!(
            whole * 4 < pts.len(),
            "{whole} of {} points on whole pixels",
            pts.len()
        );
    }

    /// All `points="..."` coordinate pairs of the polylines with this colour.
    pub fn polyline_points(svg: &str, colour: &str) -> Vec<Vec<(f64, f64)>> {
        svg.split("<polyline")
            .skip(1)
            .filter_map(|p| {
                let end = p.find("/>").unwrap_or(p.len());
                let el = &p[..end];
                if !el.contains(&format!("stroke=\"{colour}\"")) {
                    return None;
                }
                let s = el.find("points=\"")? + 8;
                let e = s + el[s..].find('"')?;
                Some(
                    el[s..e]
                        .split_whitespace()
                        .filter_map(|xy| {
                            let (x, y) = xy.split_once(',')?;
                            Some((x.parse().ok()?, y.parse().ok()?))
                        })
                        .collect(),
                )
            })
            .collect()
    }
}
