//! The damped Campbell diagram, as `dsm campbell` gives it on a rotor with damping or skew
//! coupling: the lowest modes tracked over spin by the library (`damped_campbell`), every
//! point with its damped natural frequency, logarithmic decrement and whirl, then the
//! damped critical speeds, the crossings of the modes with the order lines.
//!
//! The library tracks the modes over the whole grid in one call (a mode is matched from spin
//! to spin, so the grid is not cut into chunks) and reports no progress: the rows are
//! written when the diagram is done, and no progress bar is shown.

use super::damped::damped_error;
use super::error::CliError;
use super::orders::label;
use super::output::{Cell, Column, Format, JsonWriter, Style, Table};
use super::progress::Progress;
use crate::plot::damped_campbell::{CriticalMark, CurvePoint};
use dsm_runtime::{
    damped_campbell_observed, DampedCampbellQuery, DampedCriticalSpeed, DampedEigenvalue,
};
use dsm_runtime::{ResponsePeak, Rotor};
use serde::Serialize;
use std::io::Write;
use std::path::Path;

/// The columns of a point of the diagram.
const POINT_COLUMNS: [Column; 9] = [
    Column::new("spin", "rad/s", 16, Style::Exact),
    Column::new("mode", "", 4, Style::Exact),
    Column::new("speed", "rad/s", 20, Style::Exact),
    Column::new("log_decrement", "", 10, Style::Fixed(5)),
    Column::new("damping_ratio", "", 10, Style::Fixed(6)),
    Column::new("growth", "1/s", 12, Style::Sci(4)),
    Column::new("whirl", "", 8, Style::Exact),
    Column::new("forward_fraction", "", 8, Style::Fixed(6)),
    Column::new("stability", "", 9, Style::Exact),
];

/// The columns of a damped critical speed (and, for `dsm critical --damped`, the peak of the
/// unbalance response near it: [`PEAK_COLUMNS`]).
const CRITICAL_COLUMNS: [Column; 9] = [
    Column::new("order", "", 5, Style::Exact),
    Column::new("mode", "", 4, Style::Exact),
    Column::new("spin", "rad/s", 20, Style::Exact),
    Column::new("speed", "rad/s", 20, Style::Exact),
    Column::new("log_decrement", "", 10, Style::Fixed(5)),
    Column::new("damping_ratio", "", 10, Style::Fixed(6)),
    Column::new("whirl", "", 8, Style::Exact),
    Column::new("forward_fraction", "", 8, Style::Fixed(6)),
    Column::new("stability", "", 9, Style::Exact),
];

/// The columns of the unbalance-response peak beside a damped critical speed.
const PEAK_COLUMNS: [Column; 3] = [
    Column::new("response_peak", "rad/s", 18, Style::Fixed(4)),
    Column::new("peak_node", "", 4, Style::Exact),
    Column::new("peak_amplitude", "m", 12, Style::Sci(4)),
];

/// One damped eigenvalue of a tracked mode in JSON.
#[derive(Serialize)]
struct JsonModePoint {
    mode: usize,
    speed: f64,
    log_decrement: f64,
    damping_ratio: f64,
    growth: f64,
    whirl: &'static str,
    forward_fraction: f64,
    stability: &'static str,
    lambda: [f64; 2],
}

impl JsonModePoint {
    fn new(mode: usize, e: &DampedEigenvalue) -> Self {
        JsonModePoint {
            mode,
            speed: e.frequency(),
            log_decrement: e.log_decrement(),
            damping_ratio: e.damping_ratio(),
            growth: e.growth_rate(),
            whirl: e.mode.whirl().name(),
            forward_fraction: e.mode.forward_fraction(),
            stability: e.stability.name(),
            lambda: [e.lambda.re, e.lambda.im],
        }
    }
}

#[derive(Serialize)]
struct JsonPoint<'a> {
    spin: f64,
    modes: &'a [JsonModePoint],
}

#[derive(Serialize)]
struct JsonCurve {
    mode: usize,
    speeds: Vec<Option<f64>>,
    log_decrements: Vec<Option<f64>>,
}

#[derive(Serialize)]
struct JsonPeak {
    speed: f64,
    node: usize,
    amplitude: f64,
    step: f64,
}

/// A damped critical speed in JSON.
#[derive(Serialize)]
pub(crate) struct JsonCritical {
    order: f64,
    mode: usize,
    spin: f64,
    speed: f64,
    log_decrement: f64,
    damping_ratio: f64,
    growth: f64,
    whirl: &'static str,
    forward_fraction: f64,
    stability: &'static str,
    lambda: [f64; 2],
    /// Absent when the rotor has no unbalance; `null` when the response has no peak near.
    #[serde(skip_serializing_if = "Option::is_none")]
    response_peak: Option<Option<JsonPeak>>,
}

impl JsonCritical {
    pub(crate) fn new(c: &DampedCriticalSpeed, peak: Option<Option<ResponsePeak>>) -> Self {
        let e = &c.eigenvalue;
        JsonCritical {
            order: c.order,
            mode: c.mode + 1,
            spin: c.spin,
            speed: e.frequency(),
            log_decrement: c.log_decrement(),
            damping_ratio: c.damping_ratio(),
            growth: e.growth_rate(),
            whirl: c.whirl.name(),
            forward_fraction: c.forward_fraction,
            stability: e.stability.name(),
            lambda: [e.lambda.re, e.lambda.im],
            response_peak: peak.map(|p| {
                p.map(|p| JsonPeak {
                    speed: p.speed,
                    node: p.node,
                    amplitude: p.amplitude,
                    step: p.step,
                })
            }),
        }
    }
}

/// The units of every dimensioned key of the damped JSON documents.
pub(crate) const JSON_UNITS: [(&str, &str); 8] = [
    ("spin", "rad/s"),
    ("spins", "rad/s"),
    ("speed", "rad/s"),
    ("speeds", "rad/s"),
    ("growth", "1/s"),
    ("lambda", "rad/s"),
    ("amplitude", "m"),
    ("step", "rad/s"),
];

/// The table of damped critical speeds, with the response-peak columns when `peaks`.
pub(crate) fn critical_table(format: Format, peaks: bool) -> Table {
    let mut cols = CRITICAL_COLUMNS.to_vec();
    if peaks {
        cols.extend_from_slice(&PEAK_COLUMNS);
    }
    Table::new(&cols, format)
}

/// Writes one damped critical speed as a row of [`critical_table`] (`peak`: `None` without
/// the peak columns, `Some(None)` when the response has no peak near).
pub(crate) fn critical_row(
    table: &Table,
    out: &mut impl Write,
    c: &DampedCriticalSpeed,
    peak: Option<Option<ResponsePeak>>,
) -> Result<(), CliError> {
    let mut cells: Vec<Cell> = vec![
        label(c.order).into(),
        (c.mode + 1).into(),
        c.spin.into(),
        c.eigenvalue.frequency().into(),
        c.log_decrement().into(),
        c.damping_ratio().into(),
        c.whirl.name().into(),
        c.forward_fraction.into(),
        c.eigenvalue.stability.name().into(),
    ];
    match peak {
        None => {}
        Some(Some(p)) => cells.extend([p.speed.into(), p.node.into(), p.amplitude.into()]),
        Some(None) => cells.extend(["-".into(), "-".into(), "-".into()]),
    }
    table.row(out, &cells)?;
    Ok(())
}

/// The damped Campbell diagram of `rotor` over `spins` [rad/s]: the lowest `count` modes
/// tracked, crossed with the lines of `orders`, written in `format`, and drawn to `svg`;
/// `progress` advances as the spins are solved.
#[allow(clippy::too_many_arguments)]
pub fn execute<W: Write>(
    rotor: &Rotor,
    spins: Vec<f64>,
    count: usize,
    orders: &[f64],
    format: Format,
    svg: Option<&Path>,
    progress: &Progress,
    out: &mut W,
) -> Result<(), CliError> {
    let query = DampedCampbellQuery::new(spins, count).orders(orders);
    let d = damped_campbell_observed(rotor, &query, &|n| progress.inc(n)).map_err(damped_error)?;
    progress.finish();
    // The tracked points at each spin: (mode number from 1, eigenvalue), by frequency.
    let mut at: Vec<Vec<(usize, &DampedEigenvalue)>> = vec![Vec::new(); d.spins.len()];
    for (m, mode) in d.modes.iter().enumerate() {
        for p in &mode.points {
            if let Some(i) = d.spins.iter().position(|&s| s == p.spin) {
                at[i].push((m + 1, &p.eigenvalue));
            }
        }
    }
    for row in &mut at {
        row.sort_by(|a, b| a.1.frequency().total_cmp(&b.1.frequency()));
    }
    let lines: Vec<String> = orders.iter().map(|&o| label(o)).collect();
    match format {
        Format::Json => {
            let mut j = JsonWriter::object(out)?;
            j.units(&JSON_UNITS)?;
            j.field("diagram", "damped")?;
            j.field("modes", &count)?;
            j.field("orders", orders)?;
            j.field("spins", &d.spins)?;
            j.begin_array("points")?;
            for (&spin, row) in d.spins.iter().zip(&at) {
                let modes: Vec<JsonModePoint> =
                    row.iter().map(|(m, e)| JsonModePoint::new(*m, e)).collect();
                j.element(&JsonPoint {
                    spin,
                    modes: &modes,
                })?;
            }
            j.end()?;
            j.begin_array("curves")?;
            for (m, mode) in d.modes.iter().enumerate() {
                let value = |f: &dyn Fn(&DampedEigenvalue) -> f64| -> Vec<Option<f64>> {
                    d.spins
                        .iter()
                        .map(|&s| {
                            mode.points
                                .iter()
                                .find(|p| p.spin == s)
                                .map(|p| f(&p.eigenvalue))
                        })
                        .collect()
                };
                j.element(&JsonCurve {
                    mode: m + 1,
                    speeds: value(&|e| e.frequency()),
                    log_decrements: value(&|e| e.log_decrement()),
                })?;
            }
            j.end()?;
            j.begin_array("critical_speeds")?;
            for c in &d.critical_speeds {
                j.element(&JsonCritical::new(c, None))?;
            }
            j.end()?;
            j.finish()?;
        }
        Format::Text | Format::Csv => {
            if format == Format::Text {
                writeln!(
                    out,
                    "damped Campbell diagram of {}: the lowest {count} modes tracked over spin \
                     (speed: damped natural frequency Re lambda, motion exp(i lambda t)); \
                     log decrement below 0 is unstable",
                    rotor.name()
                )?;
            }
            let t = Table::new(&POINT_COLUMNS, format);
            t.header(out)?;
            for (&spin, row) in d.spins.iter().zip(&at) {
                for (m, e) in row {
                    t.row(
                        out,
                        &[
                            spin.into(),
                            (*m).into(),
                            e.frequency().into(),
                            e.log_decrement().into(),
                            e.damping_ratio().into(),
                            e.growth_rate().into(),
                            e.mode.whirl().name().into(),
                            e.mode.forward_fraction().into(),
                            e.stability.name().into(),
                        ],
                    )?;
                }
            }
            // CSV stays one table: the crossings are `dsm critical --damped --csv`.
            if format == Format::Text {
                writeln!(out)?;
                if d.critical_speeds.is_empty() {
                    writeln!(
                        out,
                        "damped critical speeds: no tracked mode crosses the line{} {} in the range",
                        if lines.len() == 1 { "" } else { "s" },
                        lines.join(", ")
                    )?;
                } else {
                    writeln!(
                        out,
                        "damped critical speeds: the spins where a tracked mode's damped natural \
                         frequency crosses the line{} {} (speed = order x spin)",
                        if lines.len() == 1 { "" } else { "s" },
                        lines.join(", ")
                    )?;
                    let t = critical_table(format, false);
                    t.header(out)?;
                    for c in &d.critical_speeds {
                        critical_row(&t, out, c, None)?;
                    }
                }
            }
        }
    }
    if let Some(path) = svg {
        let curves: Vec<Vec<CurvePoint>> = d
            .modes
            .iter()
            .map(|m| {
                m.points
                    .iter()
                    .map(|p| CurvePoint {
                        spin: p.spin,
                        speed: p.eigenvalue.frequency(),
                        log_decrement: p.eigenvalue.log_decrement(),
                        whirl: p.eigenvalue.mode.whirl(),
                    })
                    .collect()
            })
            .collect();
        // The frame holds the lowest `count` at every spin; modes followed above them run on
        // to its edge.
        let top = at
            .iter()
            .flat_map(|row| row.iter())
            .filter(|(_, e)| e.index <= count)
            .map(|(_, e)| e.frequency())
            .fold(0.0f64, f64::max);
        let marks: Vec<CriticalMark> = d
            .critical_speeds
            .iter()
            .map(|c| CriticalMark {
                spin: c.spin,
                speed: c.eigenvalue.frequency(),
                order: c.order,
                whirl: c.whirl,
            })
            .collect();
        let title = format!("Damped Campbell diagram: {}", rotor.name());
        super::svg::save(
            path,
            crate::plot::damped_campbell::damped_campbell_svg(&title, &curves, orders, &marks, top),
        )?;
    }
    Ok(())
}
