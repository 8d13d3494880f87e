//! `dsm whirl`: undamped whirl speeds (natural frequencies) at one spin speed.

use super::error::CliError;
use super::load::load_rotor_with;
use super::roots::{cli_error, RootSelection};
use clap::Args;
use dsm_runtime::{whirl_speeds, WhirlSpeed};
use dsm_runtime::{BeamTheory, Rotor};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dsm whirl`.
#[derive(Debug, Clone, Args)]
pub struct WhirlArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// Spin speed [rad/s].
    #[arg(long, value_name = "OMEGA", allow_negative_numbers = true)]
    pub spin: f64,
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

/// One whirl speed in JSON.
#[derive(Serialize)]
pub(crate) struct JsonWhirl {
    pub index: usize,
    pub speed: f64,
    pub whirl: &'static str,
}

impl From<&WhirlSpeed> for JsonWhirl {
    fn from(w: &WhirlSpeed) -> Self {
        JsonWhirl {
            index: w.index,
            speed: w.speed,
            whirl: w.whirl.name(),
        }
    }
}

#[derive(Serialize)]
struct JsonOut {
    spin: f64,
    whirl_speeds: Vec<JsonWhirl>,
}

/// Runs `dsm whirl`, writing to `out`.
pub fn run(args: &WhirlArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor_with(&args.rotor, args.beam)?;
    execute(args, &rotor, out)
}

/// `dsm whirl` on an already loaded rotor.
pub fn execute(args: &WhirlArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    super::limits::speed("--spin", args.spin)?;
    let ws = whirl_speeds(
        rotor,
        args.spin,
        args.select.query()?.direction(args.select.direction()),
    )
    .map_err(cli_error)?;
    if args.json {
        let o = JsonOut {
            spin: args.spin,
            whirl_speeds: ws.iter().map(JsonWhirl::from).collect(),
        };
        serde_json::to_writer(&mut *out, &o).map_err(|e| CliError::Failed(e.to_string()))?;
        writeln!(out)?;
    } else {
        writeln!(
            out,
            "undamped whirl speeds of {} at spin {} rad/s [rad/s]",
            rotor.name(),
            args.spin
        )?;
        writeln!(
            out,
            "index  {:>24}  {:>8}  {:>16}",
            "speed", "whirl", "forward fraction"
        )?;
        for w in &ws {
            writeln!(
                out,
                "{:>5}  {:>24.17e}  {:>8}  {:>16.6}",
                w.index, w.speed, w.whirl, w.forward_fraction
            )?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(argv: &[&str]) -> Result<WhirlArgs, clap::Error> {
        crate::cli::test_support::parse(argv)
    }

    use crate::cli::test_support::fig4;

    #[test]
    fn json_has_the_documented_shape() {
        let args = parse(&[&fig4(), "--spin", "500", "--count", "4", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(v["spin"], 500.0);
        let list = v["whirl_speeds"].as_array().unwrap();
        assert_eq!(list.len(), 4);
        // fig4_table1.json at spin 500: backward 12.80, 172.35; forward 116.82, 919.89.
        let got: Vec<(f64, &str, u64)> = list
            .iter()
            .map(|w| {
                (
                    w["speed"].as_f64().unwrap(),
                    w["whirl"].as_str().unwrap(),
                    w["index"].as_u64().unwrap(),
                )
            })
            .collect();
        let expect = [
            (12.804755391786056, "backward", 1),
            (116.81645799143864, "forward", 1),
            (172.3518324015429, "backward", 2),
            (919.8892498338287, "forward", 2),
        ];
        for (g, e) in got.iter().zip(expect) {
            assert!((g.0 / e.0 - 1.0).abs() < 1e-12, "{g:?} vs {e:?}");
            assert_eq!((g.1, g.2), (e.1, e.2));
        }
    }

    #[test]
    fn bad_input_is_exit_code_2() {
        assert!(parse(&[&fig4()]).is_err());
        assert!(parse(&[&fig4(), "--spin", "abc"]).is_err());
        let e = run(
            &parse(&[&fig4(), "--spin", "inf"]).unwrap(),
            &mut Vec::new(),
        )
        .unwrap_err();
        assert_eq!(e.exit_code(), 2);
    }
}
