//! `dsm axial`: axial natural frequencies of the shaft train and their mode shapes.

use super::error::CliError;
use super::load::load_rotor;
use super::output::{Column, Format, JsonWriter, Style, Table};
use clap::{ArgGroup, Args};
use dsm_runtime::{axial_modes, RodModesError, RodQuery, Rotor, TrainMode, TrainModes};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dsm axial`.
///
/// Every shaft element is an exact rod of stretch (`E A`, `rho A`), disks and coupling hubs add
/// their masses (couplings are axially rigid), `[[thrust]]` tables hold the train axially
/// (springs or rigid). A train without a thrust bearing has a rigid-body mode, the first, at
/// frequency 0 (`rigid_body`).
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("how_many").args(["count", "max"])))]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct AxialArgs {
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
    /// Also draw the mode shapes as SVG: axial displacement and axial force along the train.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

/// Runs `dsm axial`, writing to `out`.
pub fn run(args: &AxialArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor(&args.rotor)?;
    execute(args, &rotor, out).map_err(|e| e.in_file(&args.rotor))
}

fn query(count: Option<usize>, max: Option<f64>) -> Result<RodQuery, CliError> {
    match (count, max) {
        (_, Some(w)) => Ok(RodQuery::Below(w)),
        (Some(n), None) => Ok(RodQuery::Count(super::limits::count(
            "--count",
            n,
            super::torsional::MAX_TRAIN_MODES,
        )?)),
        (None, None) => Ok(RodQuery::Count(5)),
    }
}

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
    max_force: f64,
}

const COLUMNS: [Column; 4] = [
    Column::new("index", "", 5, Style::Exact),
    Column::new("frequency", "rad/s", 22, Style::Exact),
    Column::new("rigid_body", "", 10, Style::Exact),
    Column::new("max_force", "N/m", 12, Style::Sci(4)),
];

/// The largest axial force of a mode scaled to a largest displacement of 1 [N/m].
fn max_force(m: &TrainMode) -> f64 {
    m.stations.iter().fold(0.0f64, |b, s| b.max(s.load.abs()))
}

/// `dsm axial` on an already loaded rotor.
pub fn execute(args: &AxialArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    if let Some(path) = &args.svg {
        super::svg::check_writable(path)?;
    }
    let q = query(args.count, args.max)?;
    let modes = axial_modes(rotor, q).map_err(cli_error)?;
    if let Some(path) = &args.svg {
        let title = format!("Axial modes of {}", rotor.name());
        super::svg::save(
            path,
            crate::plot::torsional::torsional_svg(&title, rotor, &modes),
        )?;
    }
    write(Format::of(args.json, args.csv), rotor, &modes, out)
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
            j.units(&[("frequency", "rad/s"), ("max_force", "N/m")])?;
            j.begin_array("natural_frequencies")?;
            for m in &modes.modes {
                j.element(&JsonFrequency {
                    index: m.index,
                    frequency: m.frequency,
                    rigid_body: m.rigid_body,
                    max_force: max_force(m),
                })?;
            }
            j.finish()?;
        }
        Format::Text | Format::Csv => {
            if format == Format::Text {
                writeln!(out, "axial natural frequencies of {}", rotor.name())?;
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
                        max_force(m).into(),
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

    fn parse(argv: &[&str]) -> Result<AxialArgs, clap::Error> {
        crate::cli::test_support::parse(argv)
    }

    #[test]
    fn bad_flags_are_refused() {
        assert!(parse(&["r.toml", "--count", "3", "--max", "100"]).is_err());
        assert!(parse(&["r.toml", "--max", "-5"]).is_err());
        assert!(parse(&["r.toml", "--json", "--csv"]).is_err());
        assert!(query(Some(0), None).is_err());
        assert_eq!(query(None, None).unwrap(), RodQuery::Count(5));
    }
}
