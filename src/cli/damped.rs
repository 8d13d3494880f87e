//! `dsm damped`: damped whirl eigenvalues (damped natural frequencies, logarithmic
//! decrements, whirl direction) at one spin speed.

use super::error::CliError;
use super::load::load_rotor_with;
use super::output::{Column, Format, JsonWriter, Style, Table};
use clap::{ArgGroup, Args};
use dsm_runtime::{
    damped_eigenvalues, first_damped_eigenvalues, DampedEigenvalue, DampedError, DampedRegion,
    DampedSolution,
};
use dsm_runtime::{BeamTheory, Rotor};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Where the doubling search for the first `--count` eigenvalues starts [rad/s].
pub(crate) const FIRST_GUESS: f64 = 1000.0;
/// Where it gives up [rad/s].
pub(crate) const SEARCH_LIMIT: f64 = 1e7;

/// Arguments of `dsm damped`.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("how_many").args(["count", "max_frequency"])))]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct DampedArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// Spin speed: rad/s, or with a unit (`500`, `4775rpm`, `80Hz`).
    #[arg(long, visible_alias = "speed", value_name = "OMEGA", value_parser = super::speed::parse_speed, allow_negative_numbers = true)]
    pub spin: f64,
    /// The lowest N eigenvalues by damped frequency [default: 6].
    #[arg(long, value_name = "N")]
    pub count: Option<usize>,
    /// Every eigenvalue with damped frequency up to F: rad/s, or with a unit (damping ratio
    /// above -0.5).
    #[arg(
        long,
        visible_alias = "max",
        value_name = "F",
        value_parser = super::speed::parse_positive_speed,
        allow_negative_numbers = true
    )]
    pub max_frequency: Option<f64>,
    /// Override the beam theory of every element.
    #[arg(long, value_name = "THEORY")]
    pub beam: Option<BeamTheory>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// CSV output, one row an eigenvalue.
    #[arg(long)]
    pub csv: bool,
}

/// One eigenvalue in JSON (`lambda` in the convention `exp(i lambda t)`).
#[derive(Serialize)]
pub(crate) struct JsonEigenvalue {
    pub index: usize,
    pub frequency: f64,
    pub growth: f64,
    pub damping_ratio: f64,
    pub log_dec: f64,
    pub whirl: &'static str,
    pub forward_fraction: f64,
    pub multiplicity: usize,
    pub lambda: [f64; 2],
    pub stability: &'static str,
    pub growth_accuracy: f64,
}

impl From<&DampedEigenvalue> for JsonEigenvalue {
    fn from(e: &DampedEigenvalue) -> Self {
        JsonEigenvalue {
            index: e.index,
            frequency: e.frequency(),
            growth: e.growth_rate(),
            damping_ratio: e.damping_ratio(),
            log_dec: e.log_decrement(),
            whirl: e.mode.whirl().name(),
            forward_fraction: e.mode.forward_fraction(),
            multiplicity: e.multiplicity,
            lambda: [e.lambda.re, e.lambda.im],
            stability: e.stability.name(),
            growth_accuracy: e.accuracy,
        }
    }
}

/// Input problems are exit code 2, numerical failures exit code 1.
pub(crate) fn damped_error(e: DampedError) -> CliError {
    match e {
        DampedError::BadInput { .. } | DampedError::Rotor(_) => CliError::BadInput(e.to_string()),
        _ => CliError::Failed(e.to_string()),
    }
}

/// Runs `dsm damped`, writing to `out`.
pub fn run(args: &DampedArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor_with(&args.rotor, args.beam)?;
    execute(args, &rotor, out).map_err(|e| e.in_file(&args.rotor))
}

/// `dsm damped` on an already loaded rotor.
pub fn execute(args: &DampedArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    let sol: DampedSolution = match (args.max_frequency, args.count) {
        (Some(f), _) => damped_eigenvalues(rotor, args.spin, &DampedRegion::up_to(f)),
        (None, Some(0)) => return Err(CliError::BadInput("--count must be at least 1".into())),
        (None, n) => {
            first_damped_eigenvalues(rotor, args.spin, n.unwrap_or(6), FIRST_GUESS, SEARCH_LIMIT)
        }
    }
    .map_err(damped_error)?;
    let format = Format::of(args.json, args.csv);
    if format == Format::Json {
        let mut j = JsonWriter::object(out)?;
        j.units(&[
            ("spin", "rad/s"),
            ("frequency", "rad/s"),
            ("growth", "1/s"),
            ("growth_accuracy", "1/s"),
            ("lambda", "rad/s"),
        ])?;
        j.field("spin", &args.spin)?;
        j.begin_array("eigenvalues")?;
        for e in &sol.eigenvalues {
            j.element(&JsonEigenvalue::from(e))?;
        }
        j.finish()?;
        return Ok(());
    }
    if format == Format::Text {
        writeln!(
            out,
            "damped whirl eigenvalues of {} at spin {} (lambda: motion exp(i lambda t), growth = -Im lambda)",
            rotor.name(),
            super::output::speed(args.spin)
        )?;
    }
    let t = Table::new(&COLUMNS, format);
    t.header(out)?;
    for e in &sol.eigenvalues {
        t.row(
            out,
            &[
                e.index.into(),
                e.frequency().into(),
                e.growth_rate().into(),
                e.damping_ratio().into(),
                e.log_decrement().into(),
                e.mode.whirl().name().into(),
                e.multiplicity.into(),
                e.stability.name().into(),
            ],
        )?;
    }
    Ok(())
}

const COLUMNS: [Column; 8] = [
    Column::new("index", "", 5, Style::Exact),
    Column::new("frequency", "rad/s", 22, Style::Exact),
    Column::new("growth", "1/s", 13, Style::Sci(6)),
    Column::new("damping_ratio", "", 9, Style::Fixed(6)),
    Column::new("log_dec", "", 9, Style::Fixed(6)),
    Column::new("whirl", "", 8, Style::Exact),
    Column::new("multiplicity", "", 5, Style::Exact),
    Column::new("stability", "", 9, Style::Exact),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(argv: &[&str]) -> Result<DampedArgs, clap::Error> {
        crate::cli::test_support::parse(argv)
    }

    fn kikuchi() -> String {
        format!(
            "{}/rotors/kikuchi-three-disk.toml",
            env!("CARGO_MANIFEST_DIR")
        )
    }

    #[test]
    fn json_has_the_documented_shape_and_the_reference_values() {
        let args = parse(&[&kikuchi(), "--spin", "1000", "--count", "3", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(v["spin"], 1000.0);
        let list = v["eigenvalues"].as_array().unwrap();
        assert_eq!(list.len(), 3);
        // kikuchi_fig6.json, damped_whirl at spin 1000.
        let expect = [
            (230.12898688558158, 1.9401853218824356),
            (265.34887604868567, 2.1973865744743923),
            (689.0558317085922, 55.801202279714516),
        ];
        for (i, (e, x)) in list.iter().zip(expect).enumerate() {
            assert_eq!(e["index"].as_u64(), Some(i as u64 + 1));
            let (re, im) = (
                e["lambda"][0].as_f64().unwrap(),
                e["lambda"][1].as_f64().unwrap(),
            );
            assert!((re / x.0 - 1.0).abs() < 1e-9 && (im / x.1 - 1.0).abs() < 1e-8);
            assert_eq!(e["frequency"].as_f64(), Some(re));
            assert_eq!(e["growth"].as_f64(), Some(-im));
            let ld = e["log_dec"].as_f64().unwrap();
            assert!((ld - 2.0 * std::f64::consts::PI * im / re).abs() < 1e-12);
            assert!(matches!(e["whirl"].as_str(), Some("forward" | "backward")));
            assert!(e["damping_ratio"].as_f64().unwrap() > 0.0);
        }
    }

    #[test]
    fn bad_input_is_exit_code_2() {
        assert!(parse(&[&kikuchi()]).is_err());
        assert!(parse(&[&kikuchi(), "--spin", "1", "--count", "2", "--max", "9"]).is_err());
        // Speeds are checked where they are parsed (exit code 2 from the command line).
        assert!(parse(&[&kikuchi(), "--spin", "inf"]).is_err());
        assert!(parse(&[&kikuchi(), "--spin", "0", "--max", "-5"]).is_err());
        assert!(parse(&[&kikuchi(), "--spin", "1e9"]).is_err());
        let e = run(
            &parse(&[&kikuchi(), "--spin", "0", "--count", "0"]).unwrap(),
            &mut Vec::new(),
        )
        .unwrap_err();
        assert_eq!(e.exit_code(), 2);
    }
}
