//! `dsm torsional`: torsional natural frequencies of the shaft train and their mode shapes.

use super::error::CliError;
use super::load::load_rotor;
use super::output::{Column, Format, JsonWriter, Style, Table};
use clap::{ArgGroup, Args};
use dsm_runtime::{torsional_modes, RodModesError, RodQuery, Rotor, TrainModes};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Most natural frequencies one query returns.
pub const MAX_TRAIN_MODES: usize = 1000;

/// Arguments of `dsm torsional`.
///
/// Every shaft element is an exact rod of twist (`G J`, `rho J`), disks add their polar
/// inertia `Ip`, `[[coupling]]` tables their torsional springs and hub inertias,
/// `[[torsional_support]]` tables hold the twist. A free train's rigid-body mode is the first,
/// at frequency 0 (`rigid_body`).
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("how_many").args(["count", "max"])))]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct TorsionalArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// The lowest N natural frequencies, the rigid-body mode included [default: 5].
    #[arg(long, value_name = "N")]
    pub count: Option<usize>,
    /// Every natural frequency up to W: rad/s, or with a unit (`3000rpm`, `50Hz`).
    #[arg(long, value_name = "W", value_parser = super::speed::parse_positive_speed, allow_negative_numbers = true)]
    pub max: Option<f64>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// CSV output, one row a natural frequency.
    #[arg(long)]
    pub csv: bool,
    /// Also draw the mode shapes as SVG: angle of twist and shaft torque along the train
    /// (with `--interference`: the interference diagram).
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Interference diagram: the natural frequencies against the excitation order lines
    /// `frequency = order x speed` over `--speeds`, and their crossings.
    #[arg(long, requires = "speeds")]
    pub interference: bool,
    /// Excitation orders of the interference diagram, comma-separated (`1,2,4.5`).
    #[arg(
        long,
        value_name = "K,..",
        value_delimiter = ',',
        default_value = "1,2",
        requires = "interference"
    )]
    pub orders: Vec<f64>,
    /// Spin speeds of the interference diagram or of the forced response, `START:STOP:COUNT`
    /// (`0:3000rpm:31`).
    #[arg(long, value_name = "A:B:N", value_parser = super::speed::parse_speeds)]
    pub speeds: Option<super::speed::SpeedRange>,
    /// Forced response: the damped steady response to the harmonic torque `AMPLITUDE cos(order
    /// speed t)` [N m] at node NODE over `--speeds`: twist at every node, shaft torque in every
    /// element and coupling (with `--svg`: twist and torque against speed).
    #[arg(long, value_name = "NODE:AMPLITUDE", value_parser = super::torsional_response::parse_torque, requires = "speeds", conflicts_with_all = ["interference", "count", "max"], allow_hyphen_values = true)]
    pub torque: Option<super::torsional_response::TorqueArg>,
    /// Forcing frequency over spin speed of `--torque` (2 for twice a revolution).
    #[arg(long, value_name = "K", default_value_t = 1.0, requires = "torque", value_parser = parse_order, allow_negative_numbers = true)]
    pub order: f64,
    /// With `--torque`: the twist of this node only (the torques are always every element's).
    #[arg(long, value_name = "NODE", requires = "torque")]
    pub node: Option<usize>,
}

/// A positive finite excitation order.
fn parse_order(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(k) if k.is_finite() && k > 0.0 => Ok(k),
        _ => Err(format!(
            "`{s}`: an excitation order must be a positive number"
        )),
    }
}

/// Runs `dsm torsional`, writing to `out`.
pub fn run(args: &TorsionalArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor(&args.rotor)?;
    execute(args, &rotor, out).map_err(|e| e.in_file(&args.rotor))
}

/// The library query of `--count` / `--max`.
fn query(count: Option<usize>, max: Option<f64>) -> Result<RodQuery, CliError> {
    match (count, max) {
        (_, Some(w)) => Ok(RodQuery::Below(w)),
        (Some(n), None) => Ok(RodQuery::Count(super::limits::count(
            "--count",
            n,
            MAX_TRAIN_MODES,
        )?)),
        (None, None) => Ok(RodQuery::Count(5)),
    }
}

/// Maps a library error: a query that asks for nothing is bad input, the rest a failure.
fn cli_error(e: RodModesError) -> CliError {
    match e {
        RodModesError::InvalidQuery(_) | RodModesError::TooFew { .. } => {
            CliError::BadInput(e.to_string())
        }
        RodModesError::Count(_) => CliError::Failed(e.to_string()),
    }
}

#[derive(Serialize)]
struct JsonFrequency {
    index: usize,
    frequency: f64,
    rigid_body: bool,
    max_torque: f64,
}

const COLUMNS: [Column; 4] = [
    Column::new("index", "", 5, Style::Exact),
    Column::new("frequency", "rad/s", 22, Style::Exact),
    Column::new("rigid_body", "", 10, Style::Exact),
    Column::new("max_torque", "N m/rad", 12, Style::Sci(4)),
];

/// The largest shaft torque of a mode scaled to a largest twist of 1 [N m/rad].
fn max_torque(m: &dsm_runtime::TrainMode) -> f64 {
    m.stations.iter().fold(0.0f64, |b, s| b.max(s.load.abs()))
}

/// `dsm torsional` on an already loaded rotor.
pub fn execute(args: &TorsionalArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    if let Some(path) = &args.svg {
        super::svg::check_writable(path)?;
    }
    if let (true, Some(range)) = (args.interference, args.speeds) {
        return interference(args, rotor, range, out);
    }
    if let (Some(torque), Some(range)) = (args.torque, args.speeds) {
        return super::torsional_response::execute(
            rotor,
            torque,
            args.order,
            range,
            args.node,
            Format::of(args.json, args.csv),
            args.svg.as_deref(),
            out,
        );
    }
    if args.speeds.is_some() {
        return Err(CliError::BadInput(
            "--speeds: give --interference or --torque NODE:AMPLITUDE with it".into(),
        ));
    }
    let q = query(args.count, args.max)?;
    let modes = torsional_modes(rotor, q).map_err(cli_error)?;
    if let Some(path) = &args.svg {
        let title = format!("Torsional modes of {}", rotor.name());
        super::svg::save(
            path,
            crate::plot::torsional::torsional_svg(&title, rotor, &modes),
        )?;
    }
    write(Format::of(args.json, args.csv), rotor, &modes, out)
}

#[derive(Serialize)]
struct JsonCrossing {
    order: f64,
    mode: usize,
    speed: f64,
    frequency: f64,
}

const CROSSING_COLUMNS: [Column; 4] = [
    Column::new("order", "", 6, Style::Exact),
    Column::new("mode", "", 5, Style::Exact),
    Column::new("speed", "rad/s", 22, Style::Exact),
    Column::new("frequency", "rad/s", 22, Style::Exact),
];

/// `dsm torsional --interference`: every natural frequency an order line can reach over the
/// speed range (or those of `--count` / `--max`), and the crossings.
fn interference(
    args: &TorsionalArgs,
    rotor: &Rotor,
    range: super::speed::SpeedRange,
    out: &mut impl Write,
) -> Result<(), CliError> {
    if let Some(k) = args.orders.iter().find(|k| !(k.is_finite() && **k > 0.0)) {
        return Err(CliError::BadInput(format!(
            "--orders {k}: an excitation order must be a positive number"
        )));
    }
    let (lo, hi) = (range.start.min(range.stop), range.start.max(range.stop));
    let top = args.orders.iter().fold(0.0f64, |m, k| m.max(*k)) * hi;
    let q = match (args.count, args.max) {
        (None, None) if top > 0.0 => RodQuery::Below(top),
        (count, max) => query(count, max)?,
    };
    let modes = torsional_modes(rotor, q).map_err(cli_error)?;
    let crossings = modes.order_crossings(&args.orders, lo, hi);
    if let Some(path) = &args.svg {
        let title = format!("Torsional interference diagram of {}", rotor.name());
        super::svg::save(
            path,
            crate::plot::torsional::interference_svg(
                &title,
                &modes,
                &args.orders,
                (lo, hi),
                &crossings,
            ),
        )?;
    }
    match Format::of(args.json, args.csv) {
        Format::Json => {
            let mut j = JsonWriter::object(out)?;
            j.units(&[
                ("frequency", "rad/s"),
                ("speed", "rad/s"),
                ("max_torque", "N m/rad"),
            ])?;
            j.field("orders", &args.orders)?;
            j.field("speed_range", &[lo, hi])?;
            j.begin_array("natural_frequencies")?;
            for m in &modes.modes {
                j.element(&JsonFrequency {
                    index: m.index,
                    frequency: m.frequency,
                    rigid_body: m.rigid_body,
                    max_torque: max_torque(m),
                })?;
            }
            j.end()?;
            j.begin_array("crossings")?;
            for c in &crossings {
                j.element(&JsonCrossing {
                    order: c.order,
                    mode: c.mode,
                    speed: c.speed,
                    frequency: c.frequency,
                })?;
            }
            j.finish()?;
        }
        format => {
            write(format, rotor, &modes, out)?;
            if format == Format::Text {
                writeln!(out, "\norder crossings from {lo} to {hi} rad/s")?;
            } else {
                writeln!(out)?;
            }
            let t = Table::new(&CROSSING_COLUMNS, format);
            t.header(out)?;
            for c in &crossings {
                t.row(
                    out,
                    &[
                        c.order.into(),
                        c.mode.into(),
                        c.speed.into(),
                        c.frequency.into(),
                    ],
                )?;
            }
        }
    }
    Ok(())
}

fn write(
    format: Format,
    rotor: &Rotor,
    modes: &TrainModes,
    out: &mut impl Write,
) -> Result<(), CliError> {
    match format {
        Format::Json => {
            let mut j = JsonWriter::object(out)?;
            j.units(&[("frequency", "rad/s"), ("max_torque", "N m/rad")])?;
            j.begin_array("natural_frequencies")?;
            for m in &modes.modes {
                j.element(&JsonFrequency {
                    index: m.index,
                    frequency: m.frequency,
                    rigid_body: m.rigid_body,
                    max_torque: max_torque(m),
                })?;
            }
            j.finish()?;
        }
        Format::Text | Format::Csv => {
            if format == Format::Text {
                writeln!(out, "torsional natural frequencies of {}", rotor.name())?;
            }
            let t = Table::new(&COLUMNS, format);
            t.header(out)?;
            for m in &modes.modes {
                t.row(
                    out,
                    &[
                        m.index.into(),
                        m.frequency.into(),
                        (if m.rigid_body { "true" } else { "false" }).into(),
                        max_torque(m).into(),
                    ],
                )?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(argv: &[&str]) -> Result<TorsionalArgs, clap::Error> {
        crate::cli::test_support::parse(argv)
    }

    #[test]
    fn bad_flags_are_refused() {
        assert!(parse(&["r.toml", "--count", "3", "--max", "100"]).is_err());
        assert!(parse(&["r.toml", "--max", "-5"]).is_err());
        assert!(parse(&["r.toml", "--json", "--csv"]).is_err());
        assert!(query(Some(0), None).is_err());
        assert_eq!(query(None, None).unwrap(), RodQuery::Count(5));
        assert!(parse(&["r.toml", "--torque", "2:100"]).is_err());
        assert!(
            parse(&["r.toml", "--torque", "2:100", "--speeds", "1:10:3", "--count", "2"]).is_err()
        );
        assert!(parse(&["r.toml", "--order", "2"]).is_err());
        assert!(
            parse(&["r.toml", "--torque", "2:1", "--speeds", "1:10:3", "--order", "0"]).is_err()
        );
        let a = parse(&[
            "r.toml", "--torque", "2:-100", "--speeds", "1:10:3", "--order", "2",
        ])
        .unwrap();
        assert_eq!(a.torque.unwrap().amplitude, -100.0);
        assert_eq!(a.order, 2.0);
    }
}
