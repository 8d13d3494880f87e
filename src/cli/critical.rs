//! `dsm critical`: undamped synchronous critical speeds, ascending.

use super::error::CliError;
use super::load::load_rotor_with;
use super::roots::{cli_error, RootSelection};
use clap::Args;
use dsm_runtime::{critical_speeds, CriticalSpeed};
use dsm_runtime::{BeamTheory, Rotor};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dsm critical`.
#[derive(Debug, Clone, Args)]
pub struct CriticalArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// How many, and which direction.
    #[command(flatten)]
    pub select: RootSelection,
    /// Override the beam theory of every element.
    #[arg(long, value_name = "THEORY")]
    pub beam: Option<BeamTheory>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct JsonCritical {
    index: usize,
    speed: f64,
    whirl: &'static str,
    forward_fraction: f64,
}

#[derive(Serialize)]
struct JsonOut {
    critical_speeds: Vec<JsonCritical>,
}

/// Runs `dsm critical`, writing to `out`.
pub fn run(args: &CriticalArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor_with(&args.rotor, args.beam)?;
    execute(args, &rotor, out)
}

/// `dsm critical` on an already loaded rotor.
pub fn execute(args: &CriticalArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    let speeds = critical_speeds(
        rotor,
        args.select.query()?.direction(args.select.direction()),
    )
    .map_err(cli_error)?;
    if args.json {
        write_json(&speeds, out)
    } else {
        writeln!(out, "undamped critical speeds of {} [rad/s]", rotor.name())?;
        writeln!(
            out,
            "index  {:>24}  {:>8}  {:>16}",
            "speed", "whirl", "forward fraction"
        )?;
        for c in &speeds {
            writeln!(
                out,
                "{:>5}  {:>24.17e}  {:>8}  {:>16.6}",
                c.index, c.speed, c.whirl, c.forward_fraction
            )?;
        }
        Ok(())
    }
}

fn write_json(speeds: &[CriticalSpeed], out: &mut impl Write) -> Result<(), CliError> {
    let critical_speeds = speeds
        .iter()
        .map(|c| JsonCritical {
            index: c.index,
            speed: c.speed,
            whirl: c.whirl.name(),
            forward_fraction: c.forward_fraction,
        })
        .collect();
    serde_json::to_writer(&mut *out, &JsonOut { critical_speeds })
        .map_err(|e| CliError::Failed(e.to_string()))?;
    writeln!(out)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(argv: &[&str]) -> Result<CriticalArgs, clap::Error> {
        crate::cli::test_support::parse(argv)
    }

    use crate::cli::test_support::fig4;

    #[test]
    fn json_lists_the_critical_speeds_ascending() {
        let args = parse(&[&fig4(), "--count", "5", "--direction", "forward", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let list = v["critical_speeds"].as_array().unwrap();
        assert_eq!(list.len(), 5);
        // Table 1, first forward critical speed (40-digit reference 69.829_723_137_777_3).
        assert!((list[0]["speed"].as_f64().unwrap() / 69.829_723_137_777_3 - 1.0).abs() < 1e-12);
        assert_eq!(list[0]["index"], 1);
        assert_eq!(list[0]["whirl"], "forward");
        assert_eq!(list[0]["forward_fraction"], 1.0);
        let s: Vec<f64> = list.iter().map(|c| c["speed"].as_f64().unwrap()).collect();
        assert!(s.windows(2).all(|w| w[0] < w[1]));
    }

    #[test]
    fn both_directions_and_a_maximum() {
        let args = parse(&[&fig4(), "--max", "1000", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let whirl: Vec<&str> = v["critical_speeds"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["whirl"].as_str().unwrap())
            .collect();
        // 46.6 (b), 69.8 (f), 205.5 (b), 934.6 (f), 936.9 (b).
        assert_eq!(
            whirl,
            ["backward", "forward", "backward", "forward", "backward"]
        );
        let args = parse(&[&fig4(), "--count", "3"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        assert_eq!(String::from_utf8(out).unwrap().lines().count(), 2 + 3);
    }

    #[test]
    fn bad_input_is_exit_code_2() {
        assert!(parse(&[&fig4(), "--count", "3", "--max", "100"]).is_err());
        assert!(parse(&[&fig4(), "--direction", "sideways"]).is_err());
        let e = run(&parse(&[&fig4(), "--max", "-5"]).unwrap(), &mut Vec::new()).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        let e = run(&parse(&["missing.toml"]).unwrap(), &mut Vec::new()).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(!e.to_string().contains('\n'));
    }
}
