//! `dsm modes`: the mode shape of a critical speed or of a whirl speed, along the shaft.

use super::error::CliError;
use super::load::load_rotor_with;
use super::roots::cli_error;
use clap::{ArgGroup, Args};
use dsm_runtime::{critical_speeds, whirl_speeds, CriticalQuery};
use dsm_runtime::{BeamTheory, Rotor};
use dsm_runtime::{ModeShape, NodeResponse, WhirlClass};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dsm modes`.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("which").required(true).args(["critical", "whirl"])))]
pub struct ModesArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// The I-th critical speed, counting from 1 in the ascending list of `dsm critical`.
    #[arg(long, value_name = "I")]
    pub critical: Option<usize>,
    /// Spin speed [rad/s] for `--whirl`.
    #[arg(
        long,
        value_name = "OMEGA",
        requires = "whirl",
        allow_negative_numbers = true
    )]
    pub spin: Option<f64>,
    /// The I-th whirl speed at `--spin`, counting from 1 in the ascending list of `dsm whirl`.
    #[arg(long, value_name = "I", requires = "spin")]
    pub whirl: Option<usize>,
    /// Points a shaft element (ends included).
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub points: usize,
    /// Override the beam theory of every element.
    #[arg(long, value_name = "THEORY")]
    pub beam: Option<BeamTheory>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// Also write the shape along the shaft as SVG.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

#[derive(Serialize)]
struct JsonPoint {
    position: f64,
    element: usize,
    x: [f64; 2],
    y: [f64; 2],
    slope_x: [f64; 2],
    slope_y: [f64; 2],
    a: f64,
    b: f64,
    whirl: &'static str,
}

#[derive(Serialize)]
struct JsonOut {
    speed: f64,
    spin: f64,
    index: usize,
    whirl: &'static str,
    forward_fraction: f64,
    points: Vec<JsonPoint>,
}

fn json_point(position: f64, element: usize, n: &NodeResponse) -> JsonPoint {
    let o = n.orbit();
    JsonPoint {
        position,
        element,
        x: [n.x.re, n.x.im],
        y: [n.y.re, n.y.im],
        slope_x: [n.slope_x.re, n.slope_x.im],
        slope_y: [n.slope_y.re, n.slope_y.im],
        a: o.major,
        b: o.minor,
        whirl: o.whirl.name(),
    }
}

/// Runs `dsm modes`, writing to `out`.
pub fn run(args: &ModesArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor_with(&args.rotor, args.beam)?;
    execute(args, &rotor, out)
}

/// `dsm modes` on an already loaded rotor.
pub fn execute(args: &ModesArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    let pick = |i: usize, flag: &str| {
        if i == 0 {
            Err(CliError::BadInput(format!("{flag} counts from 1")))
        } else {
            super::limits::count(flag, i, dsm_runtime::MAX_ROOTS)
        }
    };
    let points = super::limits::count("--points", args.points, super::limits::MAX_POINTS)?;
    let (index, class, fraction, mode): (usize, WhirlClass, f64, ModeShape) =
        match (args.critical, args.spin, args.whirl) {
            (Some(i), _, _) => {
                let i = pick(i, "--critical")?;
                let list = critical_speeds(rotor, CriticalQuery::First(i)).map_err(cli_error)?;
                let c = list.into_iter().nth(i - 1).ok_or_else(|| {
                    CliError::BadInput(format!("the rotor has fewer than {i} critical speeds"))
                })?;
                (c.index, c.whirl, c.forward_fraction, c.mode)
            }
            (None, Some(spin), Some(i)) => {
                let i = pick(i, "--whirl")?;
                super::limits::speed("--spin", spin)?;
                let list = whirl_speeds(rotor, spin, CriticalQuery::First(i)).map_err(cli_error)?;
                let w = list.into_iter().nth(i - 1).ok_or_else(|| {
                    CliError::BadInput(format!(
                        "the rotor has fewer than {i} whirl speeds at spin {spin} rad/s"
                    ))
                })?;
                (w.index, w.whirl, w.forward_fraction, w.mode)
            }
            _ => {
                return Err(CliError::BadInput(
                    "give --critical I, or --spin OMEGA with --whirl I".into(),
                ))
            }
        };
    let shape = mode
        .along(rotor, points)
        .map_err(|e| CliError::Failed(e.to_string()))?;
    if let Some(path) = &args.svg {
        let title = format!("{} mode {index} ({class} whirl)", rotor.name());
        super::svg::save(
            path,
            crate::plot::mode_shape::mode_shape_svg(&title, rotor, &mode, &shape),
        )?;
    }
    if args.json {
        let o = JsonOut {
            speed: mode.frequency,
            spin: mode.spin,
            index,
            whirl: class.name(),
            forward_fraction: fraction,
            points: shape
                .iter()
                .map(|p| json_point(p.position, p.element, &p.value))
                .collect(),
        };
        serde_json::to_writer(&mut *out, &o).map_err(|e| CliError::Failed(e.to_string()))?;
        writeln!(out)?;
    } else {
        writeln!(
            out,
            "mode of {} at {} rad/s (spin {} rad/s): index {index}, {class} whirl, forward fraction {fraction:.6}",
            rotor.name(), mode.frequency, mode.spin
        )?;
        writeln!(
            out,
            "{:>12}  {:>12}  {:>12}  whirl",
            "position [m]", "a", "b"
        )?;
        for p in &shape {
            let o = p.value.orbit();
            writeln!(
                out,
                "{:>12.6}  {:>12.5e}  {:>12.5e}  {}",
                p.position, o.major, o.minor, o.whirl
            )?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(argv: &[&str]) -> Result<ModesArgs, clap::Error> {
        crate::cli::test_support::parse(argv)
    }

    use crate::cli::test_support::fig4;

    #[test]
    fn json_shape_along_the_shaft() {
        let args = parse(&[&fig4(), "--critical", "2", "--points", "4", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        // Second in the merged list: the first forward critical speed, 69.83 rad/s.
        assert!((v["speed"].as_f64().unwrap() / 69.829_723_137_777_3 - 1.0).abs() < 1e-12);
        assert_eq!(v["whirl"], "forward");
        let pts = v["points"].as_array().unwrap();
        assert_eq!(pts.len(), 2 * 4 + 1);
        // Pinned at nodes 0 and 1 (positions 0 and 0.6 m): no displacement there.
        assert!(pts[0]["a"].as_f64().unwrap() < 1e-12);
        assert!(pts[4]["a"].as_f64().unwrap() < 1e-12);
        let top = pts
            .iter()
            .map(|p| p["a"].as_f64().unwrap())
            .fold(0.0, f64::max);
        assert!(
            (top - 1.0).abs() < 1e-12,
            "normalised to the free end: {top}"
        );
    }

    #[test]
    fn whirl_mode_and_bad_input() {
        let args = parse(&[&fig4(), "--spin", "500", "--whirl", "1"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        assert!(String::from_utf8(out).unwrap().contains("backward whirl"));
        assert!(parse(&[&fig4()]).is_err());
        assert!(parse(&[&fig4(), "--whirl", "1"]).is_err());
        assert!(parse(&[&fig4(), "--critical", "1", "--whirl", "1", "--spin", "0"]).is_err());
        let e = run(
            &parse(&[&fig4(), "--critical", "0"]).unwrap(),
            &mut Vec::new(),
        )
        .unwrap_err();
        assert_eq!(e.exit_code(), 2);
    }

    #[test]
    fn svg_of_the_shape() {
        let path = std::env::temp_dir().join(format!("dsm-modes-{}.svg", std::process::id()));
        let p = path.display().to_string();
        let args = parse(&[&fig4(), "--critical", "2", "--svg", &p]).unwrap();
        run(&args, &mut Vec::new()).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.contains("X plane") && svg.contains("axial position [m]"));
        assert!(svg.contains("69.8297"), "the whirl speed is in the caption");
        let _ = std::fs::remove_file(&path);
    }
}
