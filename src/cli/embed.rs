//! The analysis subcommands run on a rotor already in memory, their `--json` document
//! returned: how the Python package (`dsm-python/`) gets the command line's JSON without a
//! second serialisation. The flags are the command line's (same parsers, same checks, same
//! one-line errors); the rotor file argument is replaced by the rotor held.

use super::error::CliError;
use clap::{Parser, Subcommand};
use dsm_runtime::{AnalysisFile, Rotor};
use std::path::Path;

#[derive(Debug, Parser)]
#[command(name = "dsm")]
struct Embedded {
    #[command(subcommand)]
    command: Analysis,
}

#[derive(Debug, Subcommand)]
enum Analysis {
    Critical(super::critical::CriticalArgs),
    Whirl(super::whirl::WhirlArgs),
    Campbell(super::campbell::CampbellArgs),
    Modes(super::modes::ModesArgs),
    Damped(super::damped::DampedArgs),
    Stability(super::stability::StabilityArgs),
    Ucs(super::ucs::UcsArgs),
    Separation(super::separation::SeparationArgs),
    Level1(super::level1::Level1Args),
    Torsional(super::torsional::TorsionalArgs),
    Response(super::response::ResponseArgs),
    Static(super::static_deflection::StaticArgs),
    Frf(super::frf::FrfArgs),
    Axial(super::axial::AxialArgs),
    Bearing(super::bearing::BearingArgs),
}

/// Runs the subcommand `command` with the flags `flags` (no rotor file, no `--json`: the
/// rotor is `rotor`, the output JSON) and returns its JSON document. `file` names the rotor
/// in error messages as the command line names its file (`FILE: what is wrong`).
pub fn json(
    rotor: &Rotor,
    file: &Path,
    command: &str,
    flags: &[String],
) -> Result<Vec<u8>, CliError> {
    let name = file.display().to_string();
    let argv = ["dsm", command, &name]
        .into_iter()
        .map(String::from)
        .chain(flags.iter().cloned())
        .chain(["--json".to_string()]);
    let parsed = Embedded::try_parse_from(argv)
        .map_err(|e| CliError::BadInput(super::app::parse_error(&e)))?;
    let mut out = Vec::new();
    match &parsed.command {
        Analysis::Critical(a) => super::critical::execute(a, rotor, &mut out),
        Analysis::Whirl(a) => super::whirl::execute(a, rotor, &mut out),
        Analysis::Campbell(a) => super::campbell::execute(a, rotor, &mut out),
        Analysis::Modes(a) => super::modes::execute(a, rotor, &mut out),
        Analysis::Damped(a) => super::damped::execute(a, rotor, &mut out),
        Analysis::Stability(a) => super::stability::execute(a, rotor, &mut out),
        Analysis::Ucs(a) => super::ucs::execute(a, rotor, &mut out),
        Analysis::Separation(a) => super::separation::execute(a, rotor, &mut out),
        Analysis::Level1(a) => {
            let analysis = match &a.analysis {
                Some(p) => Some(
                    AnalysisFile::from_file(p).map_err(|e| CliError::BadInput(e.to_string()))?,
                ),
                None => None,
            };
            super::level1::execute(a, rotor, analysis.as_ref(), &mut out)
        }
        Analysis::Torsional(a) => super::torsional::execute(a, rotor, &mut out),
        Analysis::Response(a) => super::response::execute(a, rotor, &mut out),
        Analysis::Static(a) => super::static_deflection::execute(a, rotor, &mut out),
        Analysis::Frf(a) => super::frf::execute(a, rotor, &mut out),
        Analysis::Axial(a) => super::axial::execute(a, rotor, &mut out),
        Analysis::Bearing(a) => super::bearing::execute(a, rotor, &mut out),
    }
    .map_err(|e| e.in_file(file))?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_json_of_the_command_line_on_a_rotor_in_memory() {
        let file = crate::cli::test_support::fig4();
        let rotor = Rotor::from_file(&file).unwrap();
        let flags: Vec<String> = ["--count", "3", "--direction", "forward"]
            .map(String::from)
            .to_vec();
        let got = json(&rotor, Path::new(&file), "critical", &flags).unwrap();
        let mut want = Vec::new();
        crate::cli::app::run(
            [
                "dsm",
                "critical",
                &file,
                "--count",
                "3",
                "--direction",
                "forward",
                "--json",
            ],
            &mut want,
        )
        .unwrap();
        assert_eq!(got, want);
        let e = json(
            &rotor,
            Path::new("r.toml"),
            "critical",
            &["--max".into(), "-5".into()],
        )
        .unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("--max"), "{e}");
        let e = json(&rotor, Path::new("r.toml"), "draw", &[]).unwrap_err();
        assert_eq!(e.exit_code(), 2);
    }
}
