//! `dsm critical --damped`: the damped critical speeds, the spins where a tracked mode's
//! damped natural frequency equals an order times the spin (the library's
//! `damped_critical_speeds`, root bracketing on the tracked branch), each with its log
//! decrement, damping ratio and whirl, and beside it the peak of the unbalance response near
//! it (`response_peak`) as a cross-check: the unbalance turns with the shaft, so only the
//! 1X crossings are checked, each against the largest orbit of any node within
//! [`PEAK_WINDOW`] of it, a peak nearer another 1X critical speed left to that one.
//!
//! The modes are tracked over [`STEPS`] equal intervals of spin from 0 to: `--max W`; or,
//! for `--count N` (default 10), 1.5 times the N-th undamped critical speed of the rotor's
//! undamped problem divided by the lowest order, the first N crossings of each order kept.
//! The modes tracked are every undamped whirl speed below 1.25 times the highest order line
//! at the top spin, counted at spin 0 and at the top spin (the larger).

use super::critical_args::CriticalArgs;
use super::damped::damped_error;
use super::damped_campbell::{critical_row, critical_table, JsonCritical, JSON_UNITS};
use super::error::CliError;
use super::orders::label;
use super::output::{speed, Format, JsonWriter};
use super::roots::{cli_error, DirectionArg};
use dsm_runtime::{
    critical_speeds, damped_critical_speeds, response_peak, whirl_speeds, CriticalQuery,
    DampedCampbellQuery, DampedCriticalSpeed, ResponsePeak, Rotor, WhirlClass,
};
use serde::Serialize;
use std::io::Write;

/// Equal intervals of spin the modes are tracked over: fine enough that a mode crosses an
/// order line at most once between grid spins.
pub const STEPS: usize = 200;
/// The tracking range above the N-th undamped critical speed (`--count N`).
pub const RANGE_FACTOR: f64 = 1.5;
/// Half-width of the window searched for the response peak, relative to the critical speed.
pub const PEAK_WINDOW: f64 = 0.05;
/// Speeds of the window.
pub const PEAK_POINTS: usize = 201;

#[derive(Serialize)]
struct JsonRange {
    from: f64,
    to: f64,
    spins: usize,
    modes: usize,
}

/// `dsm critical --damped` on `rotor`, whose undamped problem is `undamped`.
pub fn execute(
    args: &CriticalArgs,
    rotor: &Rotor,
    undamped: &Rotor,
    out: &mut impl Write,
) -> Result<(), CliError> {
    let orders = args.orders.clone().unwrap_or_default().0;
    let (lo_order, hi_order) = (orders[0], orders[orders.len() - 1]);
    let (top, first) = match args.select.query()? {
        CriticalQuery::Below(w) => (w, None),
        CriticalQuery::First(n) => {
            let c = critical_speeds(undamped, CriticalQuery::First(n)).map_err(cli_error)?;
            let Some(last) = c.last() else {
                return Err(CliError::Failed(format!(
                    "{} has no undamped critical speed to set the range by; give --max",
                    rotor.name()
                )));
            };
            (RANGE_FACTOR * last.speed / lo_order, Some(n))
        }
        CriticalQuery::Between(_, w) => (w, None),
    };
    let top = top.min(dsm_runtime::MAX_SPEED);
    let line_top = 1.25 * hi_order * top;
    let count_below = |spin: f64| -> Result<usize, CliError> {
        Ok(whirl_speeds(undamped, spin, CriticalQuery::Below(line_top))
            .map_err(cli_error)?
            .len())
    };
    let modes = count_below(0.0)?
        .max(count_below(top)?)
        .clamp(1, dsm_runtime::MAX_ROOTS);
    let spins = DampedCampbellQuery::spins_between(0.0, top, STEPS);
    let query = DampedCampbellQuery::new(spins.clone(), modes).orders(&orders);
    let all = damped_critical_speeds(rotor, &query).map_err(damped_error)?;
    let wanted = |c: &DampedCriticalSpeed| match args.select.direction {
        DirectionArg::Both => true,
        DirectionArg::Forward => c.whirl == WhirlClass::Forward,
        DirectionArg::Backward => c.whirl == WhirlClass::Backward,
    };
    let mut found: Vec<&DampedCriticalSpeed> = Vec::new();
    for &o in &orders {
        let of_order = all.iter().filter(|c| c.order == o && wanted(c));
        match first {
            Some(n) => found.extend(of_order.take(n)),
            None => found.extend(of_order),
        }
    }
    found.sort_by(|a, b| a.spin.total_cmp(&b.spin));
    // The cross-check: a figure-like annotation, so a response that cannot be solved leaves
    // the peak out with a warning, never the command failed.
    let with_peaks = !rotor.unbalances().is_empty();
    // The unbalance turns with the shaft: only order-1 crossings are checked, each against
    // the peak nearest it (a peak near two of them is listed beside the nearer only).
    let synchronous: Vec<f64> = found
        .iter()
        .filter(|c| c.order == 1.0)
        .map(|c| c.spin)
        .collect();
    let peaks: Vec<Option<Option<ResponsePeak>>> = found
        .iter()
        .map(|c| {
            if !with_peaks {
                return None;
            }
            if c.order != 1.0 {
                return Some(None);
            }
            let (a, b) = ((1.0 - PEAK_WINDOW) * c.spin, (1.0 + PEAK_WINDOW) * c.spin);
            let peak = match response_peak(rotor, a, b, PEAK_POINTS) {
                Ok(p) => p,
                Err(e) => {
                    eprintln!("warning: no response peak beside {}: {e}", speed(c.spin));
                    None
                }
            };
            Some(peak.filter(|p| {
                let d = (p.speed - c.spin).abs();
                synchronous.iter().all(|&s| (p.speed - s).abs() >= d)
            }))
        })
        .collect();
    let no_unbalance = format!(
        "{} has no unbalance: no response peaks to cross-check",
        rotor.name()
    );
    let lines: Vec<String> = orders.iter().map(|&o| label(o)).collect();
    let format = Format::of(args.json, args.csv);
    match format {
        Format::Json => {
            let mut j = JsonWriter::object(out)?;
            j.units(&JSON_UNITS)?;
            if !with_peaks {
                j.field("note", &no_unbalance)?;
            }
            j.field("orders", &orders)?;
            j.field(
                "range",
                &JsonRange {
                    from: 0.0,
                    to: top,
                    spins: spins.len(),
                    modes,
                },
            )?;
            j.begin_array("critical_speeds")?;
            for (c, p) in found.iter().zip(&peaks) {
                j.element(&JsonCritical::new(c, *p))?;
            }
            j.end()?;
            j.finish()?;
        }
        Format::Text | Format::Csv => {
            let text = format == Format::Text;
            let mut say = |line: String| -> Result<(), CliError> {
                if text {
                    writeln!(out, "{line}")?;
                } else {
                    eprintln!("{line}");
                }
                Ok(())
            };
            if text {
                say(format!(
                    "damped critical speeds of {}: spins where a tracked mode's damped natural \
                     frequency crosses the line{} {} (speed = order x spin)",
                    rotor.name(),
                    if lines.len() == 1 { "" } else { "s" },
                    lines.join(", ")
                ))?;
                say(format!(
                    "range: the lowest {modes} modes tracked over {} spins from 0 to {}",
                    spins.len(),
                    speed(top)
                ))?;
            }
            if with_peaks {
                if text {
                    say(format!(
                        "response_peak: beside each 1X critical speed, the unbalance response's \
                         largest orbit within {:.0} % of it, at the node of the largest orbit \
                         (grid step {:.2} %); - where it does not peak inside or peaks nearer \
                         another 1X critical speed",
                        100.0 * PEAK_WINDOW,
                        200.0 * PEAK_WINDOW / (PEAK_POINTS - 1) as f64
                    ))?;
                }
            } else {
                say(format!("note: {no_unbalance}"))?;
            }
            let t = critical_table(format, with_peaks);
            t.header(out)?;
            for (c, p) in found.iter().zip(&peaks) {
                critical_row(&t, out, c, *p)?;
            }
        }
    }
    Ok(())
}
