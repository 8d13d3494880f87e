//! The command line as a whole: parsing an argument vector and running the subcommand it
//! names, in-process (so tests and the fuzzer drive exactly what `main` runs).

use super::error::{first_line, CliError};
use clap::{Parser, Subcommand};
use std::io::Write;

/// Exact rotordynamics by the dynamic stiffness method (Raffa & Vatta, 1996). SI units,
/// speeds in rad/s.
#[derive(Debug, Parser)]
#[command(name = "dsm", version, about, after_help = CONVENTIONS)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// The conventions every subcommand shares (docs/cli.md), at the end of `dsm --help`.
const CONVENTIONS: &str = "\
Conventions (docs/cli.md):
  Speeds      a number with an optional unit: 1715.59 (rad/s), 16383rpm, 273Hz; grids
              START:STOP:COUNT (0:30000rpm:301); at most 1e8 rad/s. Outputs give rad/s.
  Units       one per quantity in every format: rad/s, m, deg, 1/s; text and CSV headers
              say `name [unit]`, JSON documents carry a \"units\" object.
  Modes       a root is labelled by its count index within its branch: 1f, 2f, 1b, 2b on
              isotropic bearings (forward and backward branches), 1, 2, 3 on anisotropic
              ones; `dsm modes --critical 1f` takes the label `dsm critical` prints.
  Whirl       forward if the forward-whirl energy fraction is above 0.6, backward below
              0.4, mixed between; a point that does not move: none.
  Undamped    critical, whirl, modes and campbell --undamped on a rotor with bearing
              damping or skew coupling (kxy != kyx) solve its undamped problem (direct kxx,
              kyy only) and say in a note what was dropped; damped, stability, campbell and
              critical --damped solve the damped one.
  Figures     --svg never fails a data command: an annotation that cannot be computed is
              left out with a warning; a failed command leaves no file.
  Output      text, --csv or --json; sweeps stream their rows; a closed pipe ends quietly.
  Exit codes  0 done, 2 bad input, 1 a numerical failure of valid input.";

#[derive(Debug, Subcommand)]
enum Command {
    /// Reproduce the examples of Raffa & Vatta (1996): Table 1, Table 2, Figs. 6 and 8.
    Paper(super::paper::PaperArgs),
    /// Dynamic stiffness matrices of one uniform shaft element (JSON).
    Element(super::element::ElementArgs),
    /// Steady-state unbalance response at one or many spin speeds.
    Response(super::response::ResponseArgs),
    /// Amplification factors and API 617 separation margins of every peak of the damped
    /// unbalance response at one node.
    Separation(super::separation::SeparationArgs),
    /// Undamped synchronous critical speeds (certified: none missed), ascending; `--damped`:
    /// the damped critical speeds.
    Critical(super::critical::CriticalArgs),
    /// Undamped whirl speeds (natural frequencies) at one spin speed.
    Whirl(super::whirl::WhirlArgs),
    /// Damped whirl eigenvalues: damped frequencies, log decrements, whirl direction.
    Damped(super::damped::DampedArgs),
    /// Stability map: log decrements over spin speed and the onset speed of instability.
    Stability(super::stability::StabilityArgs),
    /// API 617 Level I stability screening: log decrement against cross-coupled stiffness.
    Level1(super::level1::Level1Args),
    /// The API 617 / API 684 lateral analysis report of a rotor and an analysis file: one
    /// self-contained HTML page, its JSON data and the figures as SVG.
    Report(super::report::ReportArgs),
    /// Campbell diagram: whirl speeds over a grid of spin speeds (damped: tracked modes with
    /// log decrements and the damped critical speeds).
    Campbell(super::campbell::CampbellArgs),
    /// Undamped critical speed map (API 684): forward critical speeds over bearing stiffness,
    /// and where the rotor's own bearing stiffnesses cross them.
    Ucs(super::ucs::UcsArgs),
    /// Mode shape of a critical speed or a whirl speed along the shaft, or of a damped
    /// eigenvalue as orbits (`--damped`).
    Modes(super::modes::ModesArgs),
    /// Torsional natural frequencies of the shaft train (certified: none missed) and their
    /// mode shapes.
    Torsional(super::torsional::TorsionalArgs),
    /// Axial natural frequencies of the shaft train on its thrust bearings (certified: none
    /// missed) and their mode shapes.
    Axial(super::axial::AxialArgs),
    /// A drawing of the rotor to scale (SVG): shaft, disks, bearings, supports.
    Draw(super::draw::DrawArgs),
    /// Convert a rotor saved by ROSS (TOML) into a dsm rotor file, on stdout.
    ImportRoss(super::import_ross::ImportRossArgs),
    /// Static deflection under gravity: node deflections, bearing and support reactions,
    /// shear force, bending moment and bending stress along the shaft.
    Static(super::static_deflection::StaticArgs),
    /// Frequency response function between two degrees of freedom of the spinning rotor
    /// (receptance, mobility or accelerance): table, JSON, Bode and Nyquist plots.
    Frf(super::frf::FrfArgs),
    /// The bearing at one node over spin speeds: stiffness, damping and mass coefficients,
    /// and a journal bearing's eccentricity ratio and attitude angle.
    Bearing(super::bearing::BearingArgs),
}

/// A value the parsers of [`super::speed`] and friends refused, as `--flag VALUE: why`; any
/// other parse failure as clap words it, on one line.
pub(super) fn parse_error(e: &clap::Error) -> String {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    let context = |kind| match e.get(kind) {
        Some(ContextValue::String(s)) => Some(s.clone()),
        _ => None,
    };
    if e.kind() == ErrorKind::ValueValidation {
        if let (Some(arg), Some(value)) = (
            context(ContextKind::InvalidArg),
            context(ContextKind::InvalidValue),
        ) {
            let flag = arg.split_whitespace().next().unwrap_or(&arg);
            let why = std::error::Error::source(e).map_or_else(String::new, |s| s.to_string());
            return first_line(&format!("{flag} {value}: {why}"));
        }
    }
    first_line(&e.to_string())
}

/// Parses `argv` (program name first) and runs the subcommand, writing its output to `out`.
/// `--help` and `--version` write clap's text to `out` and succeed; every other parse failure
/// is bad input (exit code 2) on one line.
pub fn run<I, T>(argv: I, out: &mut impl Write) -> Result<(), CliError>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(argv) {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            write!(out, "{}", e.render())?;
            return Ok(());
        }
        Err(e) => return Err(CliError::BadInput(parse_error(&e))),
    };
    match &cli.command {
        Command::Paper(args) => super::paper::run(args, out),
        Command::Element(args) => super::element::run(args, out),
        Command::Response(args) => super::response::run(args, out),
        Command::Separation(args) => super::separation::run(args, out),
        Command::Critical(args) => super::critical::run(args, out),
        Command::Whirl(args) => super::whirl::run(args, out),
        Command::Campbell(args) => super::campbell::run(args, out),
        Command::Ucs(args) => super::ucs::run(args, out),
        Command::Modes(args) => super::modes::run(args, out),
        Command::Damped(args) => super::damped::run(args, out),
        Command::Stability(args) => super::stability::run(args, out),
        Command::Level1(args) => super::level1::run(args, out),
        Command::Report(args) => super::report::run(args, out),
        Command::Torsional(args) => super::torsional::run(args, out),
        Command::Axial(args) => super::axial::run(args, out),
        Command::Draw(args) => super::draw::run(args, out),
        Command::ImportRoss(args) => super::import_ross::run(args, out),
        Command::Static(args) => super::static_deflection::run(args, out),
        Command::Frf(args) => super::frf::run(args, out),
        Command::Bearing(args) => super::bearing::run(args, out),
    }
}
