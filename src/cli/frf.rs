//! `dsm frf`: the frequency response function between two degrees of freedom of the spinning
//! rotor (receptance, or mobility or accelerance), over a grid of excitation frequencies.

use super::error::CliError;
use super::load::load_rotor;
use super::output::{Column, Format, JsonWriter, Style, Table};
use clap::{ArgGroup, Args};
use dsm_runtime::{frequency_response, Complex64, Dof, FrfError, FrfQuery, Rotor};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dsm frf`.
///
/// A harmonic load `Re[F e^{i lambda t}]` at the input DOF (a force for `x`, `y`, a moment for
/// the slopes `rx`, `ry`) with the rotor spinning at `--spin`; the output DOF moves as
/// `Re[H F e^{i lambda t}]`. Exact (dynamic stiffness), any bearings (their coefficients at
/// the spin).
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
#[command(group(ArgGroup::new("quantity").args(["mobility", "accelerance"])))]
pub struct FrfArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// Spin speed: rad/s, or with a unit (`3000rpm`).
    #[arg(long, value_name = "W", value_parser = super::speed::parse_speed, allow_negative_numbers = true)]
    pub spin: f64,
    /// The loaded degree of freedom `NODE:DIR`, DIR one of x, y, rx (slope dx/ds), ry (dy/ds).
    #[arg(long, value_name = "NODE:DIR", value_parser = parse_dof, allow_hyphen_values = true)]
    pub input: (usize, Dof),
    /// The observed degree of freedom `NODE:DIR`.
    #[arg(long, value_name = "NODE:DIR", value_parser = parse_dof, allow_hyphen_values = true)]
    pub output: (usize, Dof),
    /// Excitation frequencies `START:STOP:COUNT` (rad/s, or with a unit: `0:100Hz:501`).
    #[arg(long, value_name = "A:B:N", value_parser = super::speed::parse_speeds)]
    pub frequencies: super::speed::SpeedRange,
    /// Mobility `i lambda H` [m/(N s)] instead of the receptance.
    #[arg(long)]
    pub mobility: bool,
    /// Accelerance `-lambda^2 H` [m/(N s^2)] instead of the receptance.
    #[arg(long)]
    pub accelerance: bool,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// CSV output.
    #[arg(long)]
    pub csv: bool,
    /// Also draw the Bode diagram (magnitude, log scale, and phase) and the Nyquist plot (SVG).
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

/// Parses `NODE:DIR`.
pub fn parse_dof(text: &str) -> Result<(usize, Dof), String> {
    let Some((node, dir)) = text.split_once(':') else {
        return Err("expected NODE:DIR, DIR one of x, y, rx, ry (e.g. 3:x)".into());
    };
    let node = node
        .trim()
        .parse::<usize>()
        .map_err(|_| format!("`{node}` is not a node index (0 = left end)"))?;
    let dof = match dir.trim() {
        "x" => Dof::X,
        "y" => Dof::Y,
        "rx" => Dof::SlopeX,
        "ry" => Dof::SlopeY,
        other => return Err(format!("`{other}` is not a direction (x, y, rx or ry)")),
    };
    Ok((node, dof))
}

/// Runs `dsm frf`, writing to `out`.
pub fn run(args: &FrfArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor(&args.rotor)?;
    execute(args, &rotor, out).map_err(|e| e.in_file(&args.rotor))
}

fn cli_error(e: FrfError) -> CliError {
    match e {
        FrfError::Rotor(_)
        | FrfError::NodeOutOfRange { .. }
        | FrfError::HeldInput { .. }
        | FrfError::BadSpeed { .. } => CliError::BadInput(e.to_string()),
        _ => CliError::Failed(e.to_string()),
    }
}

/// Which function of the receptance is printed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// `H` [m/N].
    Receptance,
    /// `i lambda H` [m/(N s)].
    Mobility,
    /// `-lambda^2 H` [m/(N s^2)].
    Accelerance,
}

impl Quantity {
    /// The name.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Receptance => "receptance",
            Quantity::Mobility => "mobility",
            Quantity::Accelerance => "accelerance",
        }
    }

    /// The unit of a force input and a displacement output.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Receptance => "m/N",
            Quantity::Mobility => "m/(N s)",
            Quantity::Accelerance => "m/(N s^2)",
        }
    }
}

#[derive(Serialize)]
struct JsonPoint {
    frequency: f64,
    h: [f64; 2],
    magnitude: f64,
    phase: f64,
}

const COLUMNS: [Column; 5] = [
    Column::new("frequency", "rad/s", 20, Style::Exact),
    Column::new("re", "", 14, Style::Sci(6)),
    Column::new("im", "", 14, Style::Sci(6)),
    Column::new("magnitude", "", 14, Style::Sci(6)),
    Column::new("phase", "deg", 10, Style::Fixed(3)),
];

/// `dsm frf` on an already loaded rotor.
pub fn execute(args: &FrfArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    if let Some(path) = &args.svg {
        super::svg::check_writable(path)?;
    }
    let quantity = if args.mobility {
        Quantity::Mobility
    } else if args.accelerance {
        Quantity::Accelerance
    } else {
        Quantity::Receptance
    };
    let query = FrfQuery {
        spin: args.spin,
        input: args.input,
        output: args.output,
    };
    let freqs = args.frequencies.slice(0, args.frequencies.count);
    let points = frequency_response(rotor, &query, &freqs).map_err(cli_error)?;
    let values: Vec<(f64, Complex64)> = points
        .iter()
        .map(|p| {
            let h = match quantity {
                Quantity::Receptance => p.receptance,
                Quantity::Mobility => p.mobility(),
                Quantity::Accelerance => p.accelerance(),
            };
            (p.frequency, h)
        })
        .collect();
    let label = |(n, d): (usize, Dof)| format!("{n}:{}", d.name());
    if let Some(path) = &args.svg {
        let title = format!(
            "{} {} -> {} of {} at spin {}",
            quantity.name(),
            label(args.input),
            label(args.output),
            rotor.name(),
            super::output::speed(args.spin)
        );
        super::svg::save(
            path,
            crate::plot::frf::frf_svg(&title, quantity.name(), quantity.unit(), &values),
        )?;
    }
    let unit = quantity.unit();
    match Format::of(args.json, args.csv) {
        Format::Json => {
            let mut j = JsonWriter::object(out)?;
            j.units(&[
                ("frequency", "rad/s"),
                ("spin", "rad/s"),
                ("h", unit),
                ("magnitude", unit),
                ("phase", "deg"),
            ])?;
            j.field("quantity", quantity.name())?;
            j.field("spin", &args.spin)?;
            j.field("input", &label(args.input))?;
            j.field("output", &label(args.output))?;
            j.begin_array("points")?;
            for (f, h) in &values {
                j.element(&JsonPoint {
                    frequency: *f,
                    h: [h.re, h.im],
                    magnitude: h.norm(),
                    phase: h.arg().to_degrees(),
                })?;
            }
            j.finish()?;
        }
        format => {
            if format == Format::Text {
                writeln!(
                    out,
                    "{} {} -> {} of {} at spin {} (re, im, magnitude in {unit} for a force in and a displacement out)",
                    quantity.name(),
                    label(args.input),
                    label(args.output),
                    rotor.name(),
                    super::output::speed(args.spin)
                )?;
            }
            let t = Table::new(&COLUMNS, format);
            t.header(out)?;
            for (f, h) in &values {
                t.row(
                    out,
                    &[
                        (*f).into(),
                        h.re.into(),
                        h.im.into(),
                        h.norm().into(),
                        h.arg().to_degrees().into(),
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

    #[test]
    fn dofs_parse() {
        assert_eq!(parse_dof("3:x").unwrap(), (3, Dof::X));
        assert_eq!(parse_dof("0:ry").unwrap(), (0, Dof::SlopeY));
        for bad in ["3", "x:3", "-1:x", "2:z", "2:"] {
            assert!(parse_dof(bad).is_err(), "{bad}");
        }
    }
}
