//! `dsm campbell`: whirl speeds over a grid of spin speeds, curves identified by count index.

use super::error::CliError;
use super::load::load_rotor_with;
use super::response::{parse_speeds, SpeedRange};
use super::roots::cli_error;
use super::whirl::JsonWhirl;
use clap::{ArgGroup, Args};
use dsm_runtime::WhirlClass;
use dsm_runtime::{campbell_observed, CampbellDiagram};
use dsm_runtime::{BeamTheory, Rotor};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dsm campbell`.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct CampbellArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// Evenly spaced spin speeds [rad/s], both ends included.
    #[arg(long, value_name = "START:STOP:COUNT", value_parser = parse_speeds, allow_hyphen_values = true)]
    pub spins: SpeedRange,
    /// Whirl speeds a spin (forward and backward together, lowest first).
    #[arg(long, value_name = "N", default_value_t = 8)]
    pub count: usize,
    /// Override the beam theory of every element.
    #[arg(long, value_name = "THEORY")]
    pub beam: Option<BeamTheory>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// CSV output, one row a spin and whirl speed.
    #[arg(long)]
    pub csv: bool,
    /// No progress bar (it is shown only on a terminal, and never with `--json`).
    #[arg(long)]
    pub quiet: bool,
    /// Also write the diagram as SVG, with the 1X line and the critical speeds.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

#[derive(Serialize)]
struct JsonPoint {
    spin: f64,
    whirl_speeds: Vec<JsonWhirl>,
}

#[derive(Serialize)]
struct JsonCurve {
    whirl: &'static str,
    index: usize,
    speeds: Vec<Option<f64>>,
}

#[derive(Serialize)]
struct JsonOut {
    spins: Vec<f64>,
    points: Vec<JsonPoint>,
    curves: Vec<JsonCurve>,
}

/// Runs `dsm campbell`, writing to `out`.
pub fn run(args: &CampbellArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor_with(&args.rotor, args.beam)?;
    execute(args, &rotor, out)
}

/// The curves `(whirl class, index)` present anywhere in the diagram, ordered.
fn curve_keys(d: &CampbellDiagram) -> Vec<(WhirlClass, usize)> {
    let mut keys: Vec<(WhirlClass, usize)> = Vec::new();
    for ws in &d.whirl {
        for w in ws {
            if !keys.contains(&(w.whirl, w.index)) {
                keys.push((w.whirl, w.index));
            }
        }
    }
    keys.sort_by_key(|&(c, i)| (c.name(), i));
    keys
}

/// `dsm campbell` on an already loaded rotor.
pub fn execute(args: &CampbellArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    let spins = args.spins.speeds();
    super::limits::count("--count", args.count, dsm_runtime::MAX_ROOTS)?;
    if let Some(path) = &args.svg {
        super::svg::check_writable(path)?;
    }
    let progress =
        super::progress::Progress::new(spins.len(), "campbell", !(args.json || args.quiet));
    let d = campbell_observed(rotor, &spins, args.count, &|n| progress.inc(n));
    progress.finish();
    let d = d.map_err(cli_error)?;
    if let Some(path) = &args.svg {
        let top = spins.iter().copied().fold(0.0, f64::max);
        let crit = super::svg::criticals_below(rotor, top)?;
        let title = format!("Campbell diagram: {}", rotor.name());
        super::svg::save(
            path,
            crate::plot::campbell::campbell_svg(&title, &d, rotor.is_isotropic(), &crit),
        )?;
    }
    if args.json {
        let points = d
            .spins
            .iter()
            .zip(&d.whirl)
            .map(|(&spin, ws)| JsonPoint {
                spin,
                whirl_speeds: ws.iter().map(JsonWhirl::from).collect(),
            })
            .collect();
        // Anisotropic rotors have one branch: a curve is its index, whatever the class.
        let isotropic = rotor.is_isotropic();
        let curves = if isotropic {
            curve_keys(&d)
                .into_iter()
                .map(|(c, i)| JsonCurve {
                    whirl: c.name(),
                    index: i,
                    speeds: d.curve(Some(c), i),
                })
                .collect()
        } else {
            let mut idx: Vec<usize> = d.whirl.iter().flatten().map(|w| w.index).collect();
            idx.sort_unstable();
            idx.dedup();
            idx.into_iter()
                .map(|i| JsonCurve {
                    whirl: "any",
                    index: i,
                    speeds: d.curve(None, i),
                })
                .collect()
        };
        serde_json::to_writer(
            &mut *out,
            &JsonOut {
                spins: d.spins.clone(),
                points,
                curves,
            },
        )
        .map_err(|e| CliError::Failed(e.to_string()))?;
        writeln!(out)?;
    } else if args.csv {
        writeln!(out, "spin,index,whirl,speed,forward_fraction")?;
        for (spin, ws) in d.spins.iter().zip(&d.whirl) {
            for w in ws {
                writeln!(
                    out,
                    "{:e},{},{},{:e},{:e}",
                    spin, w.index, w.whirl, w.speed, w.forward_fraction
                )?;
            }
        }
    } else {
        writeln!(
            out,
            "Campbell diagram of {}: whirl speeds [rad/s] (index/whirl)",
            rotor.name()
        )?;
        for (spin, ws) in d.spins.iter().zip(&d.whirl) {
            write!(out, "spin {spin:>12.4}:")?;
            for w in ws {
                write!(
                    out,
                    "  {:.6e} ({}{})",
                    w.speed,
                    w.index,
                    &w.whirl.name()[..1]
                )?;
            }
            writeln!(out)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(argv: &[&str]) -> Result<CampbellArgs, clap::Error> {
        crate::cli::test_support::parse(argv)
    }

    use crate::cli::test_support::fig4;

    #[test]
    fn json_curves_follow_the_count_index() {
        let args = parse(&[&fig4(), "--spins", "0:3000:7", "--count", "4", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(v["spins"].as_array().unwrap().len(), 7);
        let curves = v["curves"].as_array().unwrap();
        let f1 = curves
            .iter()
            .find(|c| c["whirl"] == "forward" && c["index"] == 1)
            .unwrap();
        let s = f1["speeds"].as_array().unwrap();
        // fig4_table1.json: first forward whirl speed 55.46 at spin 0, 116.82 at 500, 138.42 at 3000.
        assert!((s[0].as_f64().unwrap() / 55.46349506893993 - 1.0).abs() < 1e-12);
        assert!((s[1].as_f64().unwrap() / 116.81645799143864 - 1.0).abs() < 1e-12);
        assert!((s[6].as_f64().unwrap() / 138.42008613011177 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn csv_rows_and_bad_input() {
        let args = parse(&[&fig4(), "--spins", "0:100:2", "--count", "3", "--csv"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        assert_eq!(String::from_utf8(out).unwrap().lines().count(), 1 + 2 * 3);
        assert!(parse(&[&fig4(), "--spins", "0:100"]).is_err());
        assert!(parse(&[&fig4(), "--spins", "0:100:2", "--json", "--csv"]).is_err());
    }

    #[test]
    fn svg_next_to_the_text_output() {
        let path = std::env::temp_dir().join(format!("dsm-campbell-{}.svg", std::process::id()));
        let p = path.display().to_string();
        let args = parse(&[&fig4(), "--spins", "0:1000:5", "--count", "4", "--svg", &p]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        assert!(String::from_utf8(out)
            .unwrap()
            .starts_with("Campbell diagram of"));
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.contains("whirl speed ω [rad/s]") && svg.contains("1X (ω = Ω)"));
        // The first forward critical speed of the Fig. 4 rotor (Table 1: 69.8 rad/s) is marked.
        assert!(svg.contains("69.8 rad/s (f)"));
        let _ = std::fs::remove_file(&path);
        let bad = parse(&[
            &fig4(),
            "--spins",
            "0:1000:5",
            "--svg",
            "/nonexistent-dir/c.svg",
        ])
        .unwrap();
        assert_eq!(run(&bad, &mut Vec::new()).unwrap_err().exit_code(), 2);
    }
}
