//! `dsm response`: the steady-state unbalance response at one or many spin speeds.

use super::error::CliError;
use clap::{ArgGroup, Args};
use dsm_runtime::NodeResponse;
use dsm_runtime::{sweep_parallel_observed, ResponseError, ResponseSweep};
use dsm_runtime::{BeamTheory, Rotor};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dsm response`.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("speed_choice").required(true).args(["speed", "speeds"])))]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct ResponseArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// One spin speed [rad/s].
    #[arg(long, value_name = "W", allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Evenly spaced spin speeds [rad/s], both ends included.
    #[arg(long, value_name = "START:STOP:COUNT", value_parser = parse_speeds, allow_hyphen_values = true)]
    pub speeds: Option<SpeedRange>,
    /// Report only these nodes (repeatable; default: every node).
    #[arg(long = "node", value_name = "K")]
    pub nodes: Vec<usize>,
    /// Override the beam theory of every element (euler-bernoulli, shear, rayleigh, timoshenko).
    #[arg(long, value_name = "THEORY")]
    pub beam: Option<BeamTheory>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// CSV output, one row a speed and node.
    #[arg(long)]
    pub csv: bool,
    /// Also write the response curve of one node (the first `--node`, else the node with the
    /// largest response) as SVG: semi-axes, critical speeds, phase of X.
    #[arg(long, value_name = "FILE", requires = "speeds")]
    pub svg: Option<PathBuf>,
    /// Logarithmic semi-axis scale in `--svg`.
    #[arg(long, requires = "svg")]
    pub log: bool,
    /// No progress bar (it is shown only on a terminal, and never with `--json`).
    #[arg(long)]
    pub quiet: bool,
    /// Also write the orbit of one node (as for `--svg`) at `--speed` as SVG.
    #[arg(long, value_name = "FILE", requires = "speed")]
    pub orbit_svg: Option<PathBuf>,
}

/// `START:STOP:COUNT`: `COUNT` speeds [rad/s] from `START` to `STOP` inclusive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedRange {
    /// First speed [rad/s].
    pub start: f64,
    /// Last speed [rad/s].
    pub stop: f64,
    /// Number of speeds (at least 1).
    pub count: usize,
}

impl SpeedRange {
    /// The speeds [rad/s].
    pub fn speeds(&self) -> Vec<f64> {
        if self.count == 1 {
            return vec![self.start];
        }
        let step = (self.stop - self.start) / (self.count - 1) as f64;
        (0..self.count)
            .map(|k| {
                if k + 1 == self.count {
                    self.stop
                } else {
                    self.start + step * k as f64
                }
            })
            .collect()
    }
}

pub(crate) fn parse_speeds(s: &str) -> Result<SpeedRange, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let [a, b, c] = parts.as_slice() else {
        return Err(format!("`{s}` is not START:STOP:COUNT"));
    };
    let num = |t: &str, what: &str| -> Result<f64, String> {
        let v: f64 = t
            .trim()
            .parse()
            .map_err(|_| format!("{what} `{t}` is not a number"))?;
        if !v.is_finite() {
            Err(format!("{what} `{t}` is not finite"))
        } else if v < 0.0 {
            Err(format!(
                "{what} `{t}` is negative: speeds are positive rad/s"
            ))
        } else {
            Ok(v)
        }
    };
    let count: usize = c
        .trim()
        .parse()
        .map_err(|_| format!("COUNT `{c}` is not a whole number"))?;
    let count = super::limits::count("COUNT", count, super::limits::MAX_SPEEDS)
        .map_err(|e| e.to_string())?;
    let (start, stop) = (num(a, "START")?, num(b, "STOP")?);
    if stop < start {
        return Err(format!(
            "`{s}` is reversed: STOP {stop} is below START {start}"
        ));
    }
    if stop == start && count > 1 {
        return Err(format!(
            "`{s}` is empty: START = STOP with COUNT {count} (use COUNT 1 for one speed)"
        ));
    }
    Ok(SpeedRange { start, stop, count })
}

/// Runs `dsm response`, writing to `out`.
pub fn run(args: &ResponseArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = super::load::load_rotor(&args.rotor)?;
    execute(args, &rotor, out)
}

/// `dsm response` on an already loaded rotor.
pub fn execute(args: &ResponseArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = match args.beam {
        Some(t) => rotor.with_theory(t),
        None => rotor.clone(),
    };
    let speeds = match (args.speed, args.speeds) {
        (Some(w), _) => vec![super::limits::speed("--speed", w)?],
        (None, Some(r)) => r.speeds(),
        (None, None) => return Err(CliError::BadInput("give --speed or --speeds".into())),
    };
    let last = rotor.node_count() - 1;
    if let Some(&k) = args.nodes.iter().find(|&&k| k > last) {
        return Err(CliError::BadInput(format!(
            "--node {k} is out of range (the rotor has nodes 0 to {last})"
        )));
    }
    let nodes: Vec<usize> = if args.nodes.is_empty() {
        (0..=last).collect()
    } else {
        args.nodes.clone()
    };
    if args.svg.is_some() && args.speeds.is_none() {
        return Err(CliError::BadInput(
            "--svg needs --speeds START:STOP:COUNT".into(),
        ));
    }
    if args.orbit_svg.is_some() && args.speed.is_none() {
        return Err(CliError::BadInput("--orbit-svg needs --speed W".into()));
    }
    for path in args.svg.iter().chain(&args.orbit_svg) {
        super::svg::check_writable(path)?;
    }
    let progress =
        super::progress::Progress::new(speeds.len(), "response", !(args.json || args.quiet));
    let sweep = sweep_parallel_observed(&rotor, &speeds, &|n| progress.inc(n));
    progress.finish();
    let sweep = sweep.map_err(|e| CliError::BadInput(e.to_string()))?;
    write_plots(args, &rotor, &sweep)?;
    if args.json {
        write_json(&sweep, &nodes, out)?;
    } else if args.csv {
        write_csv(&sweep, &nodes, out)?;
    } else {
        write_text(&rotor, &sweep, &nodes, out)?;
    }
    let failed: Vec<ResponseError> = sweep.points().filter_map(|p| p.err()).collect();
    match failed.first() {
        None => Ok(()),
        Some(first) => {
            let message = format!(
                "{} of {} speeds failed; first: {first}",
                failed.len(),
                sweep.len()
            );
            // Asking for the steady state at a pole of an undamped rotor is a question
            // without an answer (bad input); anything else is a numerical failure.
            if failed.iter().all(|e| {
                matches!(
                    e,
                    ResponseError::Singular { .. } | ResponseError::NearlySingular { .. }
                )
            }) {
                Err(CliError::BadInput(message))
            } else {
                Err(CliError::Failed(message))
            }
        }
    }
}

/// The node plotted: the first `--node`, else the one with the largest major semi-axis.
fn plotted_node(args: &ResponseArgs, sweep: &ResponseSweep) -> usize {
    if let Some(&k) = args.nodes.first() {
        return k;
    }
    let mut best = (0, f64::NEG_INFINITY);
    for p in sweep.points().flatten() {
        for n in p.nodes {
            let major = n.orbit().major;
            if major > best.1 {
                best = (n.node, major);
            }
        }
    }
    best.0
}

fn write_plots(args: &ResponseArgs, rotor: &Rotor, sweep: &ResponseSweep) -> Result<(), CliError> {
    if args.svg.is_none() && args.orbit_svg.is_none() {
        return Ok(());
    }
    let node = plotted_node(args, sweep);
    let points: Vec<(f64, NodeResponse)> = sweep
        .points()
        .flatten()
        .map(|p| (p.speed, p.nodes[node]))
        .collect();
    if let Some(path) = &args.svg {
        let top = points.iter().map(|p| p.0).fold(0.0, f64::max);
        let crit: Vec<f64> = super::svg::criticals_below(rotor, top)?
            .into_iter()
            .map(|c| c.speed)
            .collect();
        let style = crate::plot::response::ResponseStyle {
            log: args.log,
            ..Default::default()
        };
        let title = format!("Unbalance response of {}, node {node}", rotor.name());
        super::svg::save(
            path,
            crate::plot::response::response_svg(&title, &points, &crit, &style),
        )?;
    }
    if let (Some(path), Some((w, n))) = (&args.orbit_svg, points.first()) {
        let title = format!("Orbit of {}, node {node}, at {w} rad/s", rotor.name());
        super::svg::save(path, crate::plot::orbit::orbit_svg(&title, n, 1.0, "m"))?;
    }
    Ok(())
}

#[derive(Serialize)]
struct JsonNode {
    node: usize,
    x: [f64; 2],
    y: [f64; 2],
    a: f64,
    b: f64,
    angle: f64,
    whirl: &'static str,
}

#[derive(Serialize)]
struct JsonPoint {
    speed: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    residual: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
    nodes: Vec<JsonNode>,
}

#[derive(Serialize)]
struct JsonOut {
    points: Vec<JsonPoint>,
}

fn json_node(n: &NodeResponse) -> JsonNode {
    let o = n.orbit();
    JsonNode {
        node: n.node,
        x: [n.x.re, n.x.im],
        y: [n.y.re, n.y.im],
        a: o.major,
        b: o.minor,
        angle: o.angle,
        whirl: o.whirl.name(),
    }
}

fn write_json(
    sweep: &ResponseSweep,
    nodes: &[usize],
    out: &mut impl Write,
) -> Result<(), CliError> {
    let points = (0..sweep.len())
        .map(|i| match sweep.point(i) {
            Ok(p) => JsonPoint {
                speed: p.speed,
                residual: Some(p.residual),
                error: None,
                nodes: nodes.iter().map(|&k| json_node(&p.nodes[k])).collect(),
            },
            Err(e) => JsonPoint {
                speed: sweep.speeds[i],
                residual: None,
                error: Some(e.to_string()),
                nodes: vec![],
            },
        })
        .collect();
    serde_json::to_writer(&mut *out, &JsonOut { points })
        .map_err(|e| CliError::Failed(e.to_string()))?;
    writeln!(out)?;
    Ok(())
}

fn write_csv(sweep: &ResponseSweep, nodes: &[usize], out: &mut impl Write) -> Result<(), CliError> {
    writeln!(
        out,
        "speed,residual,node,x_re,x_im,y_re,y_im,a,b,angle,whirl"
    )?;
    for i in 0..sweep.len() {
        if let Ok(p) = sweep.point(i) {
            for &k in nodes {
                let n = &p.nodes[k];
                let o = n.orbit();
                writeln!(
                    out,
                    "{:e},{:e},{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{}",
                    p.speed,
                    p.residual,
                    k,
                    n.x.re,
                    n.x.im,
                    n.y.re,
                    n.y.im,
                    o.major,
                    o.minor,
                    o.angle,
                    o.whirl
                )?;
            }
        }
    }
    Ok(())
}

fn write_text(
    rotor: &Rotor,
    sweep: &ResponseSweep,
    nodes: &[usize],
    out: &mut impl Write,
) -> Result<(), CliError> {
    writeln!(
        out,
        "unbalance response of {} ({} form); a, b semi-axes [m], angle [deg]",
        rotor.name(),
        form_name(sweep)
    )?;
    for i in 0..sweep.len() {
        match sweep.point(i) {
            Ok(p) => {
                writeln!(out, "speed {} rad/s (residual {:.1e})", p.speed, p.residual)?;
                writeln!(out, "  node            a            b    angle  whirl")?;
                for &k in nodes {
                    let o = p.nodes[k].orbit();
                    writeln!(
                        out,
                        "  {k:>4} {:>12.5e} {:>12.5e} {:>8.2}  {}",
                        o.major,
                        o.minor,
                        o.angle.to_degrees(),
                        o.whirl
                    )?;
                }
            }
            Err(e) => writeln!(out, "speed {} rad/s: {e}", sweep.speeds[i])?,
        }
    }
    Ok(())
}

fn form_name(sweep: &ResponseSweep) -> &'static str {
    match sweep.form {
        dsm_runtime::Form::Complex => "complex 4x4",
        dsm_runtime::Form::RealPlane => "real-plane 8x8",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dsm_runtime::*;

    fn parse(argv: &[&str]) -> Result<ResponseArgs, clap::Error> {
        crate::cli::test_support::parse(argv)
    }

    fn rotor() -> Rotor {
        let m = Material::with_poisson(2.06e11, 7800.0, 0.3).unwrap();
        let els = vec![
            ShaftElement::new(0.6, 0.02, 0.0, m, None, BeamTheory::Timoshenko).unwrap(),
            ShaftElement::new(0.3, 0.02, 0.0, m, None, BeamTheory::Timoshenko).unwrap(),
        ];
        let b = BearingCoefficients {
            kxx: 1e6,
            kyy: 5e5,
            cxx: 50.0,
            cyy: 50.0,
            ..Default::default()
        };
        Rotor::new(
            "test",
            els,
            vec![Disk::new(2, 15.4017, 0.24065, 0.48130).unwrap()],
            vec![
                Bearing::constant(0, b).unwrap(),
                Bearing::constant(1, b).unwrap(),
            ],
            vec![],
            vec![Unbalance::new(2, 1e-4, 0.0).unwrap()],
        )
        .unwrap()
    }

    #[test]
    fn json_has_the_documented_shape() {
        let args = parse(&["r.toml", "--speeds", "100:300:3", "--node", "2", "--json"]).unwrap();
        let mut out = Vec::new();
        execute(&args, &rotor(), &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let points = v["points"].as_array().unwrap();
        assert_eq!(points.len(), 3);
        assert_eq!(points[1]["speed"], 200.0);
        assert!(points[1]["residual"].as_f64().unwrap() < 1e-10);
        let n = &points[2]["nodes"][0];
        assert_eq!(n["node"], 2);
        assert_eq!(n["x"].as_array().unwrap().len(), 2);
        assert!(n["a"].as_f64().unwrap() >= n["b"].as_f64().unwrap());
        assert!(n["whirl"] == "forward" || n["whirl"] == "backward");
        // Same numbers as the library.
        let lib = dsm_runtime::unbalance_response(&rotor(), 300.0).unwrap();
        // To the last bit but one: serde_json's default float parser (no `float_roundtrip`)
        // may round the printed shortest representation back to a neighbouring double.
        let (json_a, lib_a) = (n["a"].as_f64().unwrap(), lib.nodes[2].orbit().major);
        assert!(
            (json_a - lib_a).abs() <= 2.0 * f64::EPSILON * lib_a,
            "{json_a} vs {lib_a}"
        );
    }

    #[test]
    fn csv_and_text_outputs() {
        let args = parse(&["r.toml", "--speed", "250", "--csv", "--beam", "rayleigh"]).unwrap();
        assert_eq!(args.beam, Some(BeamTheory::Rayleigh));
        let mut out = Vec::new();
        execute(&args, &rotor(), &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert_eq!(text.lines().count(), 1 + 3);
        assert!(text.starts_with("speed,residual,node,"));
        let args = parse(&["r.toml", "--speed", "250"]).unwrap();
        let mut out = Vec::new();
        execute(&args, &rotor(), &mut out).unwrap();
        assert!(String::from_utf8(out).unwrap().contains("whirl"));
    }

    #[test]
    fn bad_input_is_exit_code_2() {
        assert!(parse(&["r.toml"]).is_err());
        assert!(parse(&["r.toml", "--speed", "1", "--speeds", "1:2:3"]).is_err());
        assert!(parse(&["r.toml", "--speeds", "1:2"]).is_err());
        assert!(parse(&["r.toml", "--speeds", "1:2:0"]).is_err());
        assert!(parse(&["r.toml", "--speed", "1", "--beam", "bernoulli"]).is_err());
        assert!(parse(&["r.toml", "--speed", "1", "--json", "--csv"]).is_err());
        let args = parse(&["r.toml", "--speed", "1", "--node", "9"]).unwrap();
        let e = execute(&args, &rotor(), &mut Vec::new()).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(!e.to_string().contains('\n'));
        let args = parse(&["missing.toml", "--speed", "1"]).unwrap();
        assert_eq!(run(&args, &mut Vec::new()).unwrap_err().exit_code(), 2);
    }

    /// End to end from the shipped rotor file: Table 2's Rayleigh value at 20000 rpm.
    #[test]
    fn reads_the_shipped_rotor_file() {
        let path = format!(
            "{}/rotors/nelson-mcvaugh-rayleigh.toml",
            env!("CARGO_MANIFEST_DIR")
        );
        let w = (20000.0 * std::f64::consts::PI / 30.0).to_string();
        let args = parse(&[&path, "--speed", &w, "--node", "4", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let a = v["points"][0]["nodes"][0]["a"].as_f64().unwrap();
        // Paper: a/e = 2.03855 (e = 1e-4 m).
        assert!((a / 1e-4 - 2.03855).abs() < 5e-6, "a/e = {}", a / 1e-4);
    }

    #[test]
    fn speed_ranges_include_both_ends() {
        let r = parse_speeds("10:20:3").unwrap();
        assert_eq!(r.speeds(), vec![10.0, 15.0, 20.0]);
        assert_eq!(parse_speeds("5:5:1").unwrap().speeds(), vec![5.0]);
        assert!(parse_speeds("a:2:3").is_err());
        assert!(parse_speeds("1:inf:3").is_err());
    }

    #[test]
    fn svg_of_the_response_and_the_orbit() {
        let dir = std::env::temp_dir().join(format!("dsm-response-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let rotor = format!(
            "{}/rotors/kikuchi-three-disk.toml",
            env!("CARGO_MANIFEST_DIR")
        );
        let curve = dir.join("r.svg");
        let orbit = dir.join("o.svg");
        let c = curve.display().to_string();
        let o = orbit.display().to_string();
        let args = try_parse_from_for_test(&[
            &rotor,
            "--speeds",
            "10:1000:50",
            "--node",
            "2",
            "--svg",
            &c,
            "--log",
            "--json",
        ]);
        execute(
            &args,
            &super::super::load::load_rotor(&args.rotor).unwrap(),
            &mut Vec::new(),
        )
        .unwrap();
        let svg = std::fs::read_to_string(&curve).unwrap();
        assert!(svg.contains("phase of X [deg]"));
        assert!(svg.trim_end().ends_with("</svg>"));
        let args =
            try_parse_from_for_test(&[&rotor, "--speed", "300", "--node", "2", "--orbit-svg", &o]);
        execute(
            &args,
            &super::super::load::load_rotor(&args.rotor).unwrap(),
            &mut Vec::new(),
        )
        .unwrap();
        assert!(std::fs::read_to_string(&orbit).unwrap().contains("X [m]"));
        let args = try_parse_from_for_test(&[&rotor, "--speed", "5", "--svg", &c]);
        let e = execute(
            &args,
            &super::super::load::load_rotor(&args.rotor).unwrap(),
            &mut Vec::new(),
        )
        .unwrap_err();
        assert_eq!(e.exit_code(), 2);
        let bad = dir.join("missing/r.svg").display().to_string();
        let args = try_parse_from_for_test(&[&rotor, "--speeds", "10:1000:5", "--svg", &bad]);
        let e = execute(
            &args,
            &super::super::load::load_rotor(&args.rotor).unwrap(),
            &mut Vec::new(),
        )
        .unwrap_err();
        assert_eq!(e.exit_code(), 2);
        let _ = std::fs::remove_dir_all(&dir);
    }

    fn try_parse_from_for_test(argv: &[&str]) -> ResponseArgs {
        use clap::Parser;
        #[derive(Parser)]
        struct Wrap {
            #[command(flatten)]
            args: ResponseArgs,
        }
        Wrap::try_parse_from(std::iter::once("dsm-response").chain(argv.iter().copied()))
            .unwrap()
            .args
    }
}
