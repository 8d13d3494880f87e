//! `dsm stability`: the first damped eigenvalues over a range of spin speeds, the onset
//! speed of instability, and an SVG of logarithmic decrement against spin speed.

use super::damped::{damped_error, JsonEigenvalue};
use super::error::CliError;
use super::load::load_rotor_with;
use super::response::{parse_speeds, SpeedRange};
use super::svg::{check_writable, save};
use clap::Args;
use dsm_runtime::{stability_map, StabilityMap};
use dsm_runtime::{BeamTheory, Rotor};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dsm stability`.
#[derive(Debug, Clone, Args)]
pub struct StabilityArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// Evenly spaced spin speeds [rad/s], both ends included.
    #[arg(long, value_name = "START:STOP:COUNT", value_parser = parse_speeds)]
    pub spins: SpeedRange,
    /// Eigenvalues a spin, lowest damped frequency first.
    #[arg(long, visible_alias = "count", value_name = "N", default_value_t = 4)]
    pub modes: usize,
    /// Override the beam theory of every element.
    #[arg(long, value_name = "THEORY")]
    pub beam: Option<BeamTheory>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// Also write logarithmic decrement against spin speed as SVG.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

#[derive(Serialize)]
struct JsonPoint {
    spin: f64,
    eigenvalues: Vec<JsonEigenvalue>,
}

#[derive(Serialize)]
struct JsonOnset {
    spin: f64,
    frequency: f64,
    lambda: [f64; 2],
}

#[derive(Serialize)]
struct JsonOut {
    spins: Vec<f64>,
    points: Vec<JsonPoint>,
    onset: Option<JsonOnset>,
}

/// Runs `dsm stability`, writing to `out`.
pub fn run(args: &StabilityArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor_with(&args.rotor, args.beam)?;
    execute(args, &rotor, out)
}

/// `dsm stability` on an already loaded rotor.
pub fn execute(args: &StabilityArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    if args.modes == 0 {
        return Err(CliError::BadInput("--modes must be at least 1".into()));
    }
    if let Some(p) = &args.svg {
        check_writable(p)?;
    }
    let spins = args.spins.speeds();
    let map = stability_map(rotor, &spins, args.modes).map_err(damped_error)?;
    if let Some(p) = &args.svg {
        let title = format!("{}: stability map", rotor.name());
        save(p, crate::plot::stability::stability_svg(&title, &map))?;
    }
    if args.json {
        let o = JsonOut {
            spins: spins.clone(),
            points: map
                .points
                .iter()
                .map(|p| JsonPoint {
                    spin: p.spin,
                    eigenvalues: p.eigenvalues.iter().map(JsonEigenvalue::from).collect(),
                })
                .collect(),
            onset: map.onset.map(|o| JsonOnset {
                spin: o.spin,
                frequency: o.lambda.re,
                lambda: [o.lambda.re, o.lambda.im],
            }),
        };
        serde_json::to_writer(&mut *out, &o).map_err(|e| CliError::Failed(e.to_string()))?;
        writeln!(out)?;
    } else {
        text(rotor, &map, out)?;
    }
    Ok(())
}

fn text(rotor: &Rotor, map: &StabilityMap, out: &mut impl Write) -> Result<(), CliError> {
    writeln!(
        out,
        "stability map of {}: damped frequency [rad/s] / logarithmic decrement of the first {} eigenvalues",
        rotor.name(), map.modes
    )?;
    for p in &map.points {
        write!(out, "spin {:>12.4}:", p.spin)?;
        for e in &p.eigenvalues {
            write!(
                out,
                "  {:>10.3} / {:>9.5}",
                e.frequency(),
                e.log_decrement()
            )?;
        }
        writeln!(out)?;
    }
    match map.onset {
        Some(o) => writeln!(
            out,
            "onset of instability at spin {:.12e} rad/s (whirl frequency {:.9e} rad/s)",
            o.spin, o.lambda.re
        )?,
        None => writeln!(out, "no onset of instability in the range")?,
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(argv: &[&str]) -> Result<StabilityArgs, clap::Error> {
        crate::cli::test_support::parse(argv)
    }

    fn kikuchi() -> String {
        format!(
            "{}/rotors/kikuchi-three-disk.toml",
            env!("CARGO_MANIFEST_DIR")
        )
    }

    #[test]
    fn json_and_svg_of_a_stable_rotor() {
        let dir = std::env::temp_dir().join(format!("dsm-stability-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let svg = dir.join("map.svg");
        let svg_s = svg.display().to_string();
        let args = parse(&[
            &kikuchi(),
            "--spins",
            "0:2500:3",
            "--modes",
            "2",
            "--json",
            "--svg",
            &svg_s,
        ])
        .unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let pts = v["points"].as_array().unwrap();
        assert_eq!(pts.len(), 3);
        // kikuchi_fig6.json at spin 2500: 205.964..., 283.204...
        let e = &pts[2]["eigenvalues"];
        assert!((e[0]["frequency"].as_f64().unwrap() / 205.9641291406738 - 1.0).abs() < 1e-9);
        assert!((e[1]["frequency"].as_f64().unwrap() / 283.20463493443276 - 1.0).abs() < 1e-9);
        // Every mode of the reference decays: no onset.
        assert!(v["onset"].is_null());
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(text.trim().starts_with("<svg") && text.contains("logarithmic decrement"));
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn onset_of_the_cross_coupled_example() {
        let file = format!(
            "{}/rotors/kikuchi-cross-coupled.toml",
            env!("CARGO_MANIFEST_DIR")
        );
        let args = parse(&[&file, "--spins", "0:1000:5", "--modes", "2", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        // dsm-runtime/tests/damped_whirl.rs checks this rotor's onset against FE bisection.
        let spin = v["onset"]["spin"].as_f64().unwrap();
        assert!((spin - 532.9).abs() < 0.1, "{spin}");
        let lam = v["onset"]["lambda"].as_array().unwrap();
        assert!(lam[1].as_f64().unwrap().abs() < 1e-9 * lam[0].as_f64().unwrap());
    }

    #[test]
    fn bad_input_is_exit_code_2() {
        assert!(parse(&[&kikuchi(), "--spins", "0:1"]).is_err());
        let e = run(
            &parse(&[&kikuchi(), "--spins", "0:100:2", "--modes", "0"]).unwrap(),
            &mut Vec::new(),
        )
        .unwrap_err();
        assert_eq!(e.exit_code(), 2);
        let e = run(
            &parse(&[
                &kikuchi(),
                "--spins",
                "0:100:2",
                "--svg",
                "/nonexistent/dir/x.svg",
            ])
            .unwrap(),
            &mut Vec::new(),
        )
        .unwrap_err();
        assert_eq!(e.exit_code(), 2);
    }
}
