//! `dsm separation`: the amplification factor and separation margin (API 617, API 684) of
//! every peak of the damped unbalance response at one node (the library's
//! `separation_margins`; definitions in its doc and docs/cli.md).

use super::error::CliError;
use super::load::load_rotor_with;
use super::output::{Cell, Column, Format, JsonWriter, Style, Table};
use super::speed::{parse_speed, parse_speeds, SpeedRange};
use clap::{ArgGroup, Args};
use dsm_runtime::{
    separation_margins_observed, AfSource, BeamTheory, OperatingRange, ResonancePeak,
    ResponseError, Rotor, SeparationAnalysis, SeparationError,
};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// The rule applied, as the output states it.
pub const RULE: &str = "API 617: no margin required below AF 2.5; otherwise below the operating \
range min(16, 17 (1 - 1/(AF - 1.5))) %, above it min(26, 10 + 17 (1 - 1/(AF - 1.5))) %; margin \
below 100 (MIN - Nc)/MIN, above 100 (Nc - MAX)/MAX, negative inside (against the nearer end); \
AF = Nc/(N2 - N1) from the half-power points, else 1/(2 zeta) of the damped eigenvalue";

/// The most speeds the sweep may hold (the curve is kept whole to find the peaks).
pub const MAX_SPEEDS: usize = 100_000;

/// Arguments of `dsm separation`.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct SeparationArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// The node whose response is examined.
    #[arg(long, value_name = "K")]
    pub node: usize,
    /// Evenly spaced spin speeds, both ends included (`10:3000:600`, `0:30000rpm:1001`); a few
    /// points in every half-power band.
    #[arg(long, visible_alias = "spins", value_name = "START:STOP:COUNT", value_parser = parse_speeds, allow_hyphen_values = true)]
    pub speeds: SpeedRange,
    /// The operating range: minimum operating speed and maximum continuous speed, within the
    /// sweep (`500:600`, `9000:11000rpm`).
    #[arg(long, value_name = "MIN:MAX", value_parser = parse_operating, allow_hyphen_values = true)]
    pub operating: (f64, f64),
    /// Override the beam theory of every element.
    #[arg(long, value_name = "THEORY")]
    pub beam: Option<BeamTheory>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// CSV output, one row a peak.
    #[arg(long)]
    pub csv: bool,
    /// Also write the Bode plot (amplitude and phase) and the polar plot of the node as SVG,
    /// with the peaks, half-power bands and the operating range marked.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// No progress bar (it is shown only on a terminal, and never with `--json`).
    #[arg(long)]
    pub quiet: bool,
}

/// `MIN:MAX` [rad/s], each a speed with an optional unit; a unit on one end only applies to
/// both.
pub fn parse_operating(s: &str) -> Result<(f64, f64), String> {
    let parts: Vec<&str> = s.split(':').collect();
    let [a, b] = parts.as_slice() else {
        return Err(format!("`{s}` is not MIN:MAX"));
    };
    let unit = |t: &str| {
        t.trim()
            .trim_start_matches(|c: char| c.is_ascii_digit() || ".eE+-".contains(c))
            .to_string()
    };
    let (ua, ub) = (unit(a), unit(b));
    let a = if ua.is_empty() && !ub.is_empty() {
        format!("{}{ub}", a.trim())
    } else {
        a.to_string()
    };
    let b = if ub.is_empty() && !ua.is_empty() {
        format!("{}{ua}", b.trim())
    } else {
        b.to_string()
    };
    let min = parse_speed(&a).map_err(|e| format!("MIN {e}"))?;
    let max = parse_speed(&b).map_err(|e| format!("MAX {e}"))?;
    if min <= 0.0 {
        return Err(format!("`{s}`: MIN must be above zero"));
    }
    if max < min {
        return Err(format!("`{s}` is reversed: MAX is below MIN"));
    }
    Ok((min, max))
}

/// Runs `dsm separation`, writing to `out`.
pub fn run(args: &SeparationArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor_with(&args.rotor, args.beam)?;
    execute(args, &rotor, out).map_err(|e| e.in_file(&args.rotor))
}

/// Input problems (and a question without an answer: an undamped rotor, a pole on the grid)
/// are exit code 2, numerical failures exit code 1.
fn separation_error(e: SeparationError) -> CliError {
    match &e {
        SeparationError::BadInput { .. }
        | SeparationError::Undamped
        | SeparationError::Response(
            ResponseError::Rotor(_)
            | ResponseError::NoUnbalance
            | ResponseError::Torque { .. }
            | ResponseError::Singular { .. }
            | ResponseError::NearlySingular { .. },
        ) => CliError::BadInput(e.to_string()),
        _ => CliError::Failed(e.to_string()),
    }
}

/// `dsm separation` on an already loaded rotor.
pub fn execute(args: &SeparationArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    let last = rotor.node_count() - 1;
    if args.node > last {
        return Err(CliError::BadInput(format!(
            "--node {}: out of range (the rotor has nodes 0 to {last})",
            args.node
        )));
    }
    let grid = args.speeds;
    if grid.count < 3 {
        return Err(CliError::BadInput(format!(
            "--speeds {}:{}:{}: a peak needs at least 3 speeds",
            grid.start, grid.stop, grid.count
        )));
    }
    if grid.count > MAX_SPEEDS {
        return Err(CliError::BadInput(format!(
            "--speeds: at most {MAX_SPEEDS} speeds (the grid has {})",
            grid.count
        )));
    }
    let (min, max) = args.operating;
    if min < grid.start || max > grid.stop {
        return Err(CliError::BadInput(format!(
            "--operating {min}:{max}: the operating range must lie within the sweep ({} to {} rad/s)",
            grid.start, grid.stop
        )));
    }
    if let Some(path) = &args.svg {
        super::svg::check_writable(path)?;
    }
    let progress =
        super::progress::Progress::new(grid.count, "separation", !(args.json || args.quiet));
    let speeds = grid.slice(0, grid.count);
    let analysis = separation_margins_observed(
        rotor,
        args.node,
        &speeds,
        OperatingRange { min, max },
        &|n| progress.inc(n),
    )
    .map_err(separation_error)?;
    progress.finish();
    resolution_warnings(&analysis);
    match Format::of(args.json, args.csv) {
        Format::Json => write_json(&analysis, out)?,
        format => write_table(&analysis, rotor, format, out)?,
    }
    if let Some(path) = &args.svg {
        write_svg(path, rotor, &analysis)?;
    }
    Ok(())
}

const COLUMNS: [Column; 11] = [
    Column::new("peak", "", 4, Style::Exact),
    Column::new("speed", "rad/s", 20, Style::Exact),
    Column::new("amplitude", "m", 12, Style::Sci(5)),
    Column::new("N1", "rad/s", 12, Style::Fixed(4)),
    Column::new("N2", "rad/s", 12, Style::Fixed(4)),
    Column::new("AF", "", 8, Style::Fixed(3)),
    Column::new("af_source", "", 10, Style::Exact),
    Column::new("placement", "", 9, Style::Exact),
    Column::new("required", "%", 8, Style::Fixed(2)),
    Column::new("margin", "%", 8, Style::Fixed(2)),
    Column::new("meets", "", 5, Style::Exact),
];

fn half_power_cell(n: Result<f64, dsm_runtime::NoHalfPower>) -> Cell {
    match n {
        Ok(n) => n.into(),
        Err(_) => "-".into(),
    }
}

fn write_table(
    s: &SeparationAnalysis,
    rotor: &Rotor,
    format: Format,
    out: &mut impl Write,
) -> Result<(), CliError> {
    if format == Format::Text {
        writeln!(
            out,
            "amplification factors and separation margins of {}, node {}: operating range {} to {}",
            rotor.name(),
            s.node,
            super::output::speed(s.operating.min),
            super::output::speed(s.operating.max)
        )?;
        writeln!(out, "rule: {RULE}")?;
    }
    let t = Table::new(&COLUMNS, format);
    t.header(out)?;
    for (i, p) in s.peaks.iter().enumerate() {
        t.row(
            out,
            &[
                (i + 1).into(),
                p.speed.into(),
                p.amplitude.into(),
                half_power_cell(p.lower),
                half_power_cell(p.upper),
                p.amplification_factor.into(),
                p.af_source.name().into(),
                p.placement.name().into(),
                p.required_margin_percent.into(),
                p.margin_percent.into(),
                (if p.meets { "yes" } else { "no" }).into(),
            ],
        )?;
    }
    if format == Format::Text {
        if s.peaks.is_empty() {
            writeln!(out, "no peak in the sweep")?;
        }
        for (i, p) in s.peaks.iter().enumerate() {
            if let Some(note) = missing_note(p) {
                writeln!(out, "peak {}: {note}", i + 1)?;
            }
        }
    }
    Ok(())
}

/// Why a peak's AF comes from its eigenvalue, in words.
pub fn missing_note(p: &ResonancePeak) -> Option<String> {
    if p.af_source != AfSource::Eigenvalue {
        return None;
    }
    let mut why = Vec::new();
    if let Err(e) = p.lower {
        why.push(format!("no lower half-power point ({})", e.describe()));
    }
    if let Err(e) = p.upper {
        why.push(format!("no upper half-power point ({})", e.describe()));
    }
    let lambda = p.eigenvalue.map_or(String::new(), |l| {
        format!(
            " lambda = {} + {} i rad/s,",
            super::output::number(l.re),
            super::output::number(l.im)
        )
    });
    Some(format!(
        "{}; AF = 1/(2 zeta) from the damped eigenvalue at spin Nc:{lambda} zeta = {:.6}",
        why.join(", "),
        0.5 / p.amplification_factor
    ))
}

#[derive(Serialize)]
struct JsonPeak {
    speed: f64,
    amplitude: f64,
    half_power: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    no_half_power: Option<String>,
    amplification_factor: f64,
    af_source: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    eigenvalue: Option<[f64; 2]>,
    placement: &'static str,
    required_margin_percent: f64,
    margin_percent: f64,
    meets: bool,
}

fn write_json(s: &SeparationAnalysis, out: &mut impl Write) -> Result<(), CliError> {
    let mut j = JsonWriter::object(out)?;
    j.units(&[
        ("speed", "rad/s"),
        ("amplitude", "m"),
        ("half_power", "rad/s"),
        ("eigenvalue", "rad/s"),
        ("operating", "rad/s"),
        ("required_margin_percent", "%"),
        ("margin_percent", "%"),
    ])?;
    j.field("node", &s.node)?;
    j.field("operating", &[s.operating.min, s.operating.max])?;
    j.field("rule", RULE)?;
    j.begin_array("peaks")?;
    for p in &s.peaks {
        j.element(&JsonPeak {
            speed: p.speed,
            amplitude: p.amplitude,
            half_power: p.half_power(),
            no_half_power: missing_note(p),
            amplification_factor: p.amplification_factor,
            af_source: p.af_source.name(),
            eigenvalue: p.eigenvalue.map(|l| [l.re, l.im]),
            placement: p.placement.name(),
            required_margin_percent: p.required_margin_percent,
            margin_percent: p.margin_percent,
            meets: p.meets,
        })?;
    }
    j.finish()?;
    Ok(())
}

/// The figure. The grid's curve is drawn with more points about each peak (49 across three
/// half-power bands, or three grid steps where there is no band) and the peak itself, so that
/// sharp peaks are drawn as they are, not as the grid cuts them.
fn write_svg(
    path: &std::path::Path,
    rotor: &Rotor,
    s: &SeparationAnalysis,
) -> Result<(), CliError> {
    let title = format!("Separation margins of {}, node {}", rotor.name(), s.node);
    super::svg::save(path, figure(&title, rotor, s))
}

/// The Bode and polar figure of a separation analysis of `rotor` (see [`write_svg`]).
pub fn figure(
    title: &str,
    rotor: &Rotor,
    s: &SeparationAnalysis,
) -> Result<String, crate::plot::PlotError> {
    let mut curve = s.curve.clone();
    let (start, stop) = (curve[0].0, curve[curve.len() - 1].0);
    let step = (stop - start) / (curve.len() - 1) as f64;
    let mut peaks = Vec::with_capacity(s.peaks.len());
    match dsm_runtime::Sweeper::new(rotor) {
        Ok(mut sweeper) => {
            for p in &s.peaks {
                let width = p.half_power().map_or(step, |[a, b]| b - a);
                let mut x = None;
                for k in -24..=24 {
                    let w = if k == 0 {
                        p.speed
                    } else {
                        p.speed + width * f64::from(k) / 8.0
                    };
                    if !(start..=stop).contains(&w) {
                        continue;
                    }
                    if let Ok(r) = sweeper.solve(w) {
                        let n = r.nodes[s.node];
                        if k == 0 {
                            x = Some(n.x);
                        }
                        curve.push((w, n));
                    }
                }
                peaks.push(crate::plot::separation::PeakMark {
                    speed: p.speed,
                    amplitude: p.amplitude,
                    band: p.half_power(),
                    amplification_factor: p.amplification_factor,
                    x,
                });
            }
        }
        Err(e) => eprintln!("warning: the peaks are not refined on the figure: {e}"),
    }
    curve.sort_by(|a, b| a.0.total_cmp(&b.0));
    curve.dedup_by(|a, b| a.0 == b.0);
    crate::plot::separation::separation_svg(
        title,
        &curve,
        &peaks,
        (s.operating.min, s.operating.max),
    )
}

/// A peak whose half-power band is narrower than two grid steps was found, but one as sharp
/// between two grid points could be missed: say so.
fn resolution_warnings(s: &SeparationAnalysis) {
    let n = s.curve.len();
    if n < 2 {
        return;
    }
    let step = (s.curve[n - 1].0 - s.curve[0].0) / (n - 1) as f64;
    for (i, p) in s.peaks.iter().enumerate() {
        if let Some([a, b]) = p.half_power() {
            if b - a < 2.0 * step {
                eprintln!(
                    "warning: peak {} at {}: its half-power band ({:.4} rad/s) is narrower than two grid steps ({:.4} rad/s); a peak as sharp between grid points would be missed: refine --speeds",
                    i + 1,
                    super::output::speed(p.speed),
                    b - a,
                    2.0 * step
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(argv: &[&str]) -> Result<SeparationArgs, clap::Error> {
        crate::cli::test_support::parse(argv)
    }

    fn kikuchi() -> String {
        format!(
            "{}/rotors/kikuchi-three-disk.toml",
            env!("CARGO_MANIFEST_DIR")
        )
    }

    #[test]
    fn operating_ranges_parse_with_units() {
        assert_eq!(parse_operating("500:600").unwrap(), (500.0, 600.0));
        let pi = std::f64::consts::PI;
        let (a, b) = parse_operating("300:600rpm").unwrap();
        assert!((a - 10.0 * pi).abs() < 1e-12 && (b - 20.0 * pi).abs() < 1e-12);
        assert!(parse_operating("600:500").is_err());
        assert!(parse_operating("0:500").is_err());
        assert!(parse_operating("500").is_err());
        assert!(parse_operating("a:5").is_err());
    }

    #[test]
    fn json_has_the_documented_shape_and_the_library_numbers() {
        let kikuchi = kikuchi();
        let argv = [
            kikuchi.as_str(),
            "--node",
            "2",
            "--speeds",
            "50:1500:300",
            "--operating",
            "500:600",
            "--json",
        ];
        let args = parse(&argv).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let peaks = v["peaks"].as_array().unwrap();
        let rotor = Rotor::from_file(&kikuchi).unwrap();
        let grid = parse_speeds("50:1500:300").unwrap();
        let lib = dsm_runtime::separation_margins(
            &rotor,
            2,
            &grid.slice(0, grid.count),
            OperatingRange {
                min: 500.0,
                max: 600.0,
            },
        )
        .unwrap();
        assert_eq!(peaks.len(), lib.peaks.len());
        assert!(!peaks.is_empty());
        for (j, p) in peaks.iter().zip(&lib.peaks) {
            let close = |a: &serde_json::Value, b: f64| {
                (a.as_f64().unwrap() - b).abs() <= 2.0 * f64::EPSILON * b.abs()
            };
            assert!(close(&j["speed"], p.speed));
            assert!(close(&j["amplitude"], p.amplitude));
            assert!(close(&j["amplification_factor"], p.amplification_factor));
            assert!(close(&j["margin_percent"], p.margin_percent));
            assert!(close(
                &j["required_margin_percent"],
                p.required_margin_percent
            ));
            assert_eq!(j["meets"], p.meets);
            assert_eq!(j["af_source"], p.af_source.name());
            match p.half_power() {
                Some([a, b]) => {
                    assert!(close(&j["half_power"][0], a) && close(&j["half_power"][1], b))
                }
                None => assert!(j["half_power"].is_null()),
            }
        }
        assert_eq!(v["units"]["speed"], "rad/s");
        assert!(v["rule"].as_str().unwrap().contains("API 617"));
    }

    #[test]
    fn text_states_the_rule_and_svg_is_written() {
        let kikuchi = kikuchi();
        let dir = std::env::temp_dir().join(format!("dsm-separation-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let svg = dir.join("s.svg");
        let s = svg.display().to_string();
        let argv = [
            kikuchi.as_str(),
            "--node",
            "2",
            "--speeds",
            "50:1500:300",
            "--operating",
            "500:600",
            "--svg",
            &s,
        ];
        let args = parse(&argv).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(text.contains("rule: API 617"), "{text}");
        assert!(text.contains("AF"));
        let figure = std::fs::read_to_string(&svg).unwrap();
        assert!(figure.contains("phase of X [deg]") && figure.contains("operating range"));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_operating_range_outside_the_sweep_is_bad_input() {
        let kikuchi = kikuchi();
        for op in ["40:600", "500:2000"] {
            let argv = [
                kikuchi.as_str(),
                "--node",
                "2",
                "--speeds",
                "50:1500:30",
                "--operating",
                op,
            ];
            let args = parse(&argv).unwrap();
            let e = run(&args, &mut Vec::new()).unwrap_err();
            assert_eq!(e.exit_code(), 2);
            let m = e.to_string();
            assert!(m.contains("--operating") && !m.contains('\n'), "{m}");
        }
        let argv = [
            kikuchi.as_str(),
            "--node",
            "9",
            "--speeds",
            "50:1500:30",
            "--operating",
            "500:600",
        ];
        let args = parse(&argv).unwrap();
        assert_eq!(run(&args, &mut Vec::new()).unwrap_err().exit_code(), 2);
    }
}
