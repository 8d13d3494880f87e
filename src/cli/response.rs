//! `dsm response`: the steady-state unbalance response at one or many spin speeds.
//!
//! A grid of speeds is solved in chunks: each chunk by the library's parallel sweep, its rows
//! written in order and then dropped, so memory does not grow with the number of speeds
//! (only `--svg` keeps the curve it draws, at most [`MAX_PLOT_SPEEDS`] speeds).

use super::error::CliError;
use super::output::{Column, Format, JsonWriter, Style, Table};
use super::speed::{parse_speed, parse_speeds, SpeedRange};
use clap::{ArgGroup, Args};
use dsm_runtime::results::NodeResponse;
use dsm_runtime::{sweep_parallel_observed, ResponseError, ResponseSweep};
use dsm_runtime::{BeamTheory, Rotor};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// The most speeds a `--svg` curve may hold (the plot keeps every point of the curve).
pub const MAX_PLOT_SPEEDS: usize = 100_000;

/// Arguments of `dsm response`.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("speed_choice").required(true).args(["speed", "speeds"])))]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct ResponseArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// One spin speed: rad/s, or with a unit (`1715.59`, `16383rpm`, `273Hz`).
    #[arg(long, visible_alias = "spin", value_name = "W", value_parser = parse_speed, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Evenly spaced spin speeds, both ends included (`10:4000:400`, `0:30000rpm:301`).
    #[arg(long, visible_alias = "spins", value_name = "START:STOP:COUNT", value_parser = parse_speeds, allow_hyphen_values = true)]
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
    /// Speed axis and critical-speed values of `--svg` in rpm (the output stays in rad/s).
    #[arg(long, requires = "svg")]
    pub rpm: bool,
    /// No progress bar (it is shown only on a terminal, and never with `--json`).
    #[arg(long)]
    pub quiet: bool,
    /// Also write the orbit of one node (as for `--svg`) at `--speed` as SVG.
    #[arg(long, value_name = "FILE", requires = "speed")]
    pub orbit_svg: Option<PathBuf>,
}

/// Runs `dsm response`, writing to `out`.
pub fn run(args: &ResponseArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = super::load::load_rotor(&args.rotor)?;
    execute(args, &rotor, out).map_err(|e| e.in_file(&args.rotor))
}

/// Speeds a chunk: enough for both threads of the parallel sweep, few enough that a chunk's
/// responses stay within a few MB whatever the rotor.
fn chunk_len(nodes: usize) -> usize {
    let bytes = std::mem::size_of::<NodeResponse>() * nodes.max(1);
    ((4 << 20) / bytes).clamp(256, 16_384)
}

/// The columns of the CSV output.
const CSV_COLUMNS: [Column; 11] = [
    Column::new("speed", "rad/s", 0, Style::Exact),
    Column::new("residual", "", 0, Style::Exact),
    Column::new("node", "", 0, Style::Exact),
    Column::new("x_re", "m", 0, Style::Exact),
    Column::new("x_im", "m", 0, Style::Exact),
    Column::new("y_re", "m", 0, Style::Exact),
    Column::new("y_im", "m", 0, Style::Exact),
    Column::new("a", "m", 0, Style::Exact),
    Column::new("b", "m", 0, Style::Exact),
    Column::new("angle", "deg", 0, Style::Exact),
    Column::new("whirl", "", 0, Style::Exact),
];

/// The columns of the text output.
const TEXT_COLUMNS: [Column; 7] = [
    Column::new("speed", "rad/s", 20, Style::Exact),
    Column::new("node", "", 4, Style::Exact),
    Column::new("a", "m", 12, Style::Sci(5)),
    Column::new("b", "m", 12, Style::Sci(5)),
    Column::new("angle", "deg", 8, Style::Fixed(2)),
    Column::new("whirl", "", 8, Style::Exact),
    Column::new("residual", "", 8, Style::Sci(1)),
];

/// The unit of every dimensioned JSON key.
const JSON_UNITS: [(&str, &str); 6] = [
    ("speed", "rad/s"),
    ("x", "m"),
    ("y", "m"),
    ("a", "m"),
    ("b", "m"),
    ("angle", "deg"),
];

/// The rows of the chosen format, written point by point.
enum Writer<'w, W: Write> {
    Table(Table, &'w mut W),
    Json(JsonWriter<'w, W>),
}

impl<'w, W: Write> Writer<'w, W> {
    fn begin(format: Format, rotor: &Rotor, out: &'w mut W) -> Result<Self, CliError> {
        Ok(match format {
            Format::Json => {
                let mut j = JsonWriter::object(out)?;
                j.units(&JSON_UNITS)?;
                j.begin_array("points")?;
                Writer::Json(j)
            }
            Format::Csv => {
                let t = Table::new(&CSV_COLUMNS, format);
                t.header(out)?;
                Writer::Table(t, out)
            }
            Format::Text => {
                let form = match dsm_runtime::Sweeper::new(rotor).ok().map(|s| s.form()) {
                    Some(dsm_runtime::Form::RealPlane) => " (real-plane 8x8 form)",
                    Some(dsm_runtime::Form::Complex) => " (complex 4x4 form)",
                    None => "",
                };
                writeln!(
                    out,
                    "unbalance response of {}{form}: a, b semi-axes of the orbit, angle of a from x",
                    rotor.name()
                )?;
                let t = Table::new(&TEXT_COLUMNS, format);
                t.header(out)?;
                Writer::Table(t, out)
            }
        })
    }

    fn point(
        &mut self,
        speed: f64,
        point: Result<(f64, &[NodeResponse]), &ResponseError>,
        nodes: &[usize],
    ) -> Result<(), CliError> {
        // The largest motion at this speed: a node far below it does not move.
        let scale = point.map_or(0.0, |(_, all)| {
            all.iter().map(|n| n.orbit().major).fold(0.0, f64::max)
        });
        match self {
            Writer::Json(j) => match point {
                Ok((residual, all)) => j.element(&JsonPoint {
                    speed,
                    residual: Some(residual),
                    error: None,
                    nodes: nodes.iter().map(|&k| json_node(&all[k], scale)).collect(),
                })?,
                Err(e) => j.element(&JsonPoint {
                    speed,
                    residual: None,
                    error: Some(e.to_string()),
                    nodes: vec![],
                })?,
            },
            Writer::Table(t, out) => {
                let csv = t.format() == Format::Csv;
                match point {
                    Ok((residual, all)) => {
                        for &k in nodes {
                            let n = &all[k];
                            let o = n.orbit();
                            let angle = o.angle.to_degrees();
                            let whirl = super::output::orbit_whirl(&o, scale);
                            if csv {
                                t.row(
                                    *out,
                                    &[
                                        speed.into(),
                                        residual.into(),
                                        k.into(),
                                        n.x.re.into(),
                                        n.x.im.into(),
                                        n.y.re.into(),
                                        n.y.im.into(),
                                        o.major.into(),
                                        o.minor.into(),
                                        angle.into(),
                                        whirl.into(),
                                    ],
                                )?;
                            } else {
                                t.row(
                                    *out,
                                    &[
                                        speed.into(),
                                        k.into(),
                                        o.major.into(),
                                        o.minor.into(),
                                        angle.into(),
                                        whirl.into(),
                                        residual.into(),
                                    ],
                                )?;
                            }
                        }
                    }
                    Err(e) if !csv => writeln!(out, "speed {}: {e}", super::output::speed(speed))?,
                    Err(_) => {}
                }
            }
        }
        Ok(())
    }

    fn finish(self) -> Result<(), CliError> {
        if let Writer::Json(j) = self {
            j.finish()?;
        }
        Ok(())
    }
}

/// What the plots keep of the sweep: the curve of every node they may draw.
struct PlotData {
    /// The nodes kept (the first `--node`, else every node).
    nodes: Vec<usize>,
    /// For each kept node, `(speed, response)` along the sweep.
    curves: Vec<Vec<(f64, NodeResponse)>>,
}

impl PlotData {
    /// The node drawn: the first `--node`, else the one with the largest major semi-axis.
    fn node(&self) -> (usize, &[(f64, NodeResponse)]) {
        let mut best = (0, f64::NEG_INFINITY);
        for (i, c) in self.curves.iter().enumerate() {
            for (_, n) in c {
                let major = n.orbit().major;
                if major > best.1 {
                    best = (i, major);
                }
            }
        }
        (self.nodes[best.0], &self.curves[best.0])
    }
}

/// `dsm response` on an already loaded rotor.
pub fn execute<W: Write>(args: &ResponseArgs, rotor: &Rotor, out: &mut W) -> Result<(), CliError> {
    let rotor = match args.beam {
        Some(t) => rotor.with_theory(t),
        None => rotor.clone(),
    };
    let grid = match (args.speed, args.speeds) {
        (Some(w), _) => SpeedRange {
            start: w,
            stop: w,
            count: 1,
        },
        (None, Some(r)) => r,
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
    if args.svg.is_some() && grid.count > MAX_PLOT_SPEEDS {
        return Err(CliError::BadInput(format!(
            "--svg draws at most {MAX_PLOT_SPEEDS} speeds (the grid has {}); \
             write the rows with --csv and plot them elsewhere",
            grid.count
        )));
    }
    if args.orbit_svg.is_some() && args.speed.is_none() {
        return Err(CliError::BadInput("--orbit-svg needs --speed W".into()));
    }
    for path in args.svg.iter().chain(&args.orbit_svg) {
        super::svg::check_writable(path)?;
    }
    let mut plot = (args.svg.is_some() || args.orbit_svg.is_some()).then(|| {
        let kept: Vec<usize> = match args.nodes.first() {
            Some(&k) => vec![k],
            None => nodes.clone(),
        };
        PlotData {
            curves: vec![Vec::new(); kept.len()],
            nodes: kept,
        }
    });
    let format = Format::of(args.json, args.csv);
    let progress =
        super::progress::Progress::new(grid.count, "response", !(args.json || args.quiet));
    // Nothing is written before the first chunk is solved: a rotor the solver refuses gets
    // its one error line and no output.
    let mut out = Some(out);
    let mut writer: Option<Writer<'_, W>> = None;
    let mut failures = Failures::default();
    let chunk = chunk_len(rotor.node_count());
    let mut from = 0;
    while from < grid.count {
        let speeds = grid.slice(from, from + chunk);
        from += speeds.len();
        let sweep: ResponseSweep = sweep_parallel_observed(&rotor, &speeds, &|n| progress.inc(n))
            .map_err(|e| CliError::BadInput(e.to_string()))?;
        if writer.is_none() {
            if let Some(out) = out.take() {
                writer = Some(Writer::begin(format, &rotor, out)?);
            }
        }
        let Some(writer) = writer.as_mut() else {
            break;
        };
        for (i, &w) in speeds.iter().enumerate() {
            let point = sweep.point(i).map(|p| (p.residual, p.nodes));
            writer.point(w, point.as_ref().map(|p| *p), &nodes)?;
            match &point {
                Ok((_, all)) => {
                    if let Some(plot) = &mut plot {
                        for (c, &k) in plot.curves.iter_mut().zip(&plot.nodes) {
                            c.push((w, all[k]));
                        }
                    }
                }
                Err(e) => failures.add(e),
            }
        }
    }
    progress.finish();
    if let Some(writer) = writer {
        writer.finish()?;
    }
    if let Some(plot) = &plot {
        write_plots(args, &rotor, plot)?;
    }
    failures.result(grid.count)
}

/// The `--json` document of `dsm response` for a sweep already solved (by the library's
/// `sweep` or `sweep_parallel`), the rows of `nodes`: what the Python package's
/// `UnbalanceResponse.to_json` writes, so that both are the one serialisation.
pub fn write_sweep_json<W: Write>(
    rotor: &Rotor,
    sweep: &ResponseSweep,
    nodes: &[usize],
    out: &mut W,
) -> Result<(), CliError> {
    let mut writer = Writer::begin(Format::Json, rotor, out)?;
    for (i, &w) in sweep.speeds.iter().enumerate() {
        let point = sweep.point(i).map(|p| (p.residual, p.nodes));
        writer.point(w, point.as_ref().map(|p| *p), nodes)?;
    }
    writer.finish()
}

/// The failed points of a sweep: how many, the first, whether all were poles.
#[derive(Default)]
struct Failures {
    count: usize,
    first: Option<String>,
    all_poles: bool,
}

impl Failures {
    fn add(&mut self, e: &ResponseError) {
        let pole = matches!(
            e,
            ResponseError::Singular { .. } | ResponseError::NearlySingular { .. }
        );
        if self.count == 0 {
            self.first = Some(e.to_string());
            self.all_poles = pole;
        } else {
            self.all_poles &= pole;
        }
        self.count += 1;
    }

    fn result(&self, len: usize) -> Result<(), CliError> {
        let Some(first) = &self.first else {
            return Ok(());
        };
        let message = format!("{} of {len} speeds failed; first: {first}", self.count);
        // Asking for the steady state at a pole of an undamped rotor is a question without
        // an answer (bad input); anything else is a numerical failure.
        if self.all_poles {
            Err(CliError::BadInput(message))
        } else {
            Err(CliError::Failed(message))
        }
    }
}

fn write_plots(args: &ResponseArgs, rotor: &Rotor, plot: &PlotData) -> Result<(), CliError> {
    let (node, points) = plot.node();
    if let Some(path) = &args.svg {
        let top = points.iter().map(|p| p.0).fold(0.0, f64::max);
        // Unbalance excites forward whirl only: on an isotropic rotor (whose critical
        // speeds are purely forward or backward) only the forward ones are marked.
        let isotropic = rotor.is_isotropic();
        let crit: Vec<f64> = super::svg::criticals_below(rotor, top)?
            .into_iter()
            .filter(|c| !isotropic || c.whirl == dsm_runtime::WhirlClass::Forward)
            .map(|c| c.speed)
            .collect();
        let largest = points
            .iter()
            .map(|p| p.1.orbit().major)
            .filter(|a| a.is_finite())
            .fold(0.0, f64::max);
        let (unit, name) = if largest < 1e-3 {
            (1e-6, "µm")
        } else if largest < 1.0 {
            (1e-3, "mm")
        } else {
            (1.0, "m")
        };
        let style = crate::plot::response::ResponseStyle {
            log: args.log,
            unit,
            label: format!("orbit semi-axis [{name}]"),
            speed: crate::plot::SpeedUnit::rpm_if(args.rpm),
            critical_legend: if isotropic {
                "forward critical speed".into()
            } else {
                "critical speed".into()
            },
        };
        let title = format!("Unbalance response of {}, node {node}", rotor.name());
        super::svg::save(
            path,
            crate::plot::response::response_svg(&title, points, &crit, &style),
        )?;
    }
    if let (Some(path), Some((w, n))) = (&args.orbit_svg, points.first()) {
        let title = format!(
            "Orbit of {}, node {node}, at {}",
            rotor.name(),
            super::output::speed(*w)
        );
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

fn json_node(n: &NodeResponse, scale: f64) -> JsonNode {
    let o = n.orbit();
    JsonNode {
        node: n.node,
        x: [n.x.re, n.x.im],
        y: [n.y.re, n.y.im],
        a: o.major,
        b: o.minor,
        angle: o.angle.to_degrees(),
        whirl: super::output::orbit_whirl(&o, scale),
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
        assert!(text.starts_with("speed [rad/s],residual,node,"));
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

    /// Streamed in chunks, the rows are the library's whole sweep to the last bit.
    #[test]
    fn streamed_rows_equal_the_whole_sweep() {
        let r = rotor();
        let n = 3 * chunk_len(r.node_count()) + 7;
        let spec = format!("10:900:{n}");
        let grid = parse_speeds(&spec).unwrap();
        let whole = dsm_runtime::sweep_parallel(&r, &grid.speeds()).unwrap();
        let args = parse(&["r.toml", "--speeds", &spec, "--node", "2", "--json"]).unwrap();
        let mut out = Vec::new();
        execute(&args, &r, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let points = v["points"].as_array().unwrap();
        assert_eq!(points.len(), n);
        let args = parse(&["r.toml", "--speeds", &spec, "--node", "2", "--csv"]).unwrap();
        let mut csv = Vec::new();
        execute(&args, &r, &mut csv).unwrap();
        let csv = String::from_utf8(csv).unwrap();
        let rows: Vec<&str> = csv.lines().skip(1).collect();
        assert_eq!(rows.len(), n);
        for (i, (p, row)) in points.iter().zip(&rows).enumerate() {
            let lib = whole.point(i).unwrap();
            let x = lib.nodes[2].x;
            let cells: Vec<&str> = row.split(',').collect();
            assert_eq!(cells[0].parse::<f64>().unwrap(), lib.speed);
            assert_eq!(cells[3].parse::<f64>().unwrap(), x.re, "row {i}");
            assert_eq!(cells[4].parse::<f64>().unwrap(), x.im, "row {i}");
            // serde_json's default parser may land one ulp off the printed shortest digits.
            let js = p["speed"].as_f64().unwrap();
            assert!(
                (js - lib.speed).abs() <= f64::EPSILON * lib.speed,
                "row {i}"
            );
            let jx = p["nodes"][0]["x"][0].as_f64().unwrap();
            assert!(
                (jx - x.re).abs() <= 2.0 * f64::EPSILON * x.re.abs(),
                "row {i}"
            );
        }
    }

    #[test]
    fn svg_in_rpm_marks_the_forward_critical_speeds_of_an_isotropic_rotor() {
        let dir = std::env::temp_dir().join(format!("dsm-response-rpm-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let rotor = crate::cli::test_support::fig4();
        let curve = dir.join("r.svg");
        let c = curve.display().to_string();
        let args = try_parse_from_for_test(&[
            &rotor,
            "--speeds",
            "10:300:200",
            "--svg",
            &c,
            "--rpm",
            "--json",
        ]);
        execute(
            &args,
            &super::super::load::load_rotor(&args.rotor).unwrap(),
            &mut Vec::new(),
        )
        .unwrap();
        let svg = std::fs::read_to_string(&curve).unwrap();
        let t = crate::plot::svg_check::texts(&svg);
        assert!(t.iter().any(|s| s == "spin speed Ω [rpm]"));
        // Table 1's first forward critical speed, 69.83 rad/s = 667 rpm, is marked; the
        // backward ones below 300 rad/s (46.6 and 205.5 rad/s) are not: unbalance does not
        // excite them on this isotropic rotor.
        assert!(t.iter().any(|s| s == "667 rpm"), "{t:?}");
        assert!(
            !t.iter().any(|s| s == "445 rpm" || s == "1962 rpm"),
            "{t:?}"
        );
        assert!(t.iter().any(|s| s == "forward critical speed"));
        // The amplitude in a unit chosen by magnitude (micrometres or millimetres here).
        assert!(t
            .iter()
            .any(|s| s == "orbit semi-axis [mm]" || s == "orbit semi-axis [µm]"));
        let _ = std::fs::remove_dir_all(&dir);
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
