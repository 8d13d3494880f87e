//! `dsm campbell`: whirl speeds over a grid of spin speeds, curves identified by count index;
//! on a rotor with damping or skew coupling the damped diagram (`super::damped_campbell`)
//! unless `--undamped`.
//!
//! The grid is solved in chunks (each by the library's parallel Campbell computation, the
//! chunks aligned with its own so the roots are the same), and the rows are written as each
//! chunk is done. Text and CSV keep nothing; `--json` (its `curves`) and `--svg` keep the
//! whirl speeds without mode shapes, at most [`MAX_KEPT_SPINS`] spins.

use super::error::CliError;
use super::load::load_rotor_with;
use super::output::{mode_label, Column, Format, JsonWriter, Style, Table};
use super::roots::cli_error;
use super::speed::{parse_speeds, SpeedRange};
use super::whirl::JsonWhirl;
use crate::plot::campbell::{curve_keys, curve_of, SpinRow};
use clap::{ArgGroup, Args};
use dsm_runtime::campbell_observed;
use dsm_runtime::{BeamTheory, Rotor};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// The most spins `--json` (its `curves`) and `--svg` may hold: they keep every whirl speed.
pub const MAX_KEPT_SPINS: usize = 100_000;

/// Spins a chunk: a multiple of the library's own chunk of 50, so the continuation runs
/// over the same spins as in one call.
const CHUNK: usize = 50 * 16;

/// Arguments of `dsm campbell`.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct CampbellArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// Evenly spaced spin speeds, both ends included (`0:3000:31`, `0:30000rpm:301`).
    #[arg(long, visible_alias = "spins", value_name = "START:STOP:COUNT", value_parser = parse_speeds, allow_hyphen_values = true)]
    pub speeds: SpeedRange,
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
    /// Also write the diagram as SVG, with the 1X line and the critical speeds (damped: the
    /// curves coloured by log decrement, the order lines, the damped critical speeds).
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// On a rotor with damping or skew coupling: the undamped diagram of its undamped
    /// problem (direct stiffnesses only) instead of the damped one.
    #[arg(long)]
    pub undamped: bool,
    /// The orders of the excitation lines of the damped diagram, comma-separated
    /// (`0.5,1,2`) [default: 1]; their crossings are the damped critical speeds.
    #[arg(long, value_name = "LIST", value_parser = super::orders::parse_orders, allow_hyphen_values = true, conflicts_with = "undamped")]
    pub orders: Option<super::orders::Orders>,
    /// Speed axes of `--svg` in rpm (the output stays in rad/s).
    #[arg(long, requires = "svg")]
    pub rpm: bool,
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

/// Runs `dsm campbell`, writing to `out`.
pub fn run(args: &CampbellArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor_with(&args.rotor, args.beam)?;
    execute(args, &rotor, out).map_err(|e| e.in_file(&args.rotor))
}

const COLUMNS: [Column; 6] = [
    Column::new("spin", "rad/s", 16, Style::Exact),
    Column::new("mode", "", 4, Style::Exact),
    Column::new("index", "", 5, Style::Exact),
    Column::new("whirl", "", 8, Style::Exact),
    Column::new("speed", "rad/s", 22, Style::Exact),
    Column::new("forward_fraction", "", 8, Style::Fixed(6)),
];

/// Where the rows go: a JSON document or text/CSV lines.
enum Sink<'w, W: Write> {
    Json(JsonWriter<'w, W>),
    Rows(&'w mut W),
}

/// The start of the output: the JSON document up to its `points`, or the title and header.
fn begin<'w, W: Write>(
    format: Format,
    rotor: &Rotor,
    grid: &SpeedRange,
    table: &Table,
    dropped: Option<&super::undamped::Dropped>,
    out: &'w mut W,
) -> Result<Sink<'w, W>, CliError> {
    Ok(match format {
        Format::Json => {
            let mut j = JsonWriter::object(out)?;
            j.units(&[("spin", "rad/s"), ("speed", "rad/s"), ("speeds", "rad/s")])?;
            if let Some(d) = dropped {
                j.field("note", &d.note())?;
            }
            j.begin_array("spins")?;
            for k in 0..grid.count {
                j.element(&grid.at(k))?;
            }
            j.end()?;
            j.begin_array("points")?;
            Sink::Json(j)
        }
        Format::Text => {
            writeln!(
                out,
                "Campbell diagram of {}: whirl speeds at each spin, lowest first",
                rotor.name()
            )?;
            if let Some(d) = dropped {
                d.write_text(format, out)?;
            }
            table.header(out)?;
            Sink::Rows(out)
        }
        Format::Csv => {
            if let Some(d) = dropped {
                d.write_text(format, out)?;
            }
            table.header(out)?;
            Sink::Rows(out)
        }
    })
}

/// `dsm campbell` on an already loaded rotor.
pub fn execute<W: Write>(args: &CampbellArgs, rotor: &Rotor, out: &mut W) -> Result<(), CliError> {
    let grid = args.speeds;
    super::limits::count("--count", args.count, dsm_runtime::MAX_ROOTS)?;
    let keep = args.json || args.svg.is_some();
    if keep && grid.count > MAX_KEPT_SPINS {
        return Err(CliError::BadInput(format!(
            "--json and --svg hold at most {MAX_KEPT_SPINS} spins (the grid has {}); \
             stream the rows with --csv",
            grid.count
        )));
    }
    if let Some(path) = &args.svg {
        super::svg::check_writable(path)?;
    }
    let (undamped, dropped) = super::undamped::problem(rotor)?;
    if dropped.is_some() && !args.undamped {
        // The modes are tracked over the whole grid at once, which the library keeps.
        if grid.count > MAX_KEPT_SPINS {
            return Err(CliError::BadInput(format!(
                "the damped diagram holds at most {MAX_KEPT_SPINS} spins (the grid has {})",
                grid.count
            )));
        }
        let orders = args.orders.clone().unwrap_or_default();
        let progress =
            super::progress::Progress::new(grid.count, "campbell", !(args.json || args.quiet));
        return super::damped_campbell::execute(
            rotor,
            grid.slice(0, grid.count),
            args.count,
            &orders.0,
            Format::of(args.json, args.csv),
            args.svg.as_deref(),
            &progress,
            out,
        );
    }
    if args.orders.is_some() {
        return Err(CliError::BadInput(format!(
            "--orders: {} has neither damping nor skew coupling; its Campbell diagram is the \
             undamped one, with the 1X line only",
            rotor.name()
        )));
    }
    let rotor = &undamped;
    let isotropic = rotor.is_isotropic();
    let format = Format::of(args.json, args.csv);
    let table = Table::new(&COLUMNS, format);
    // Nothing is written before the first chunk is solved: a rotor the solver refuses
    // gets its one error line and no output.
    let mut out = Some(out);
    let mut sink: Option<Sink<'_, W>> = None;
    let progress =
        super::progress::Progress::new(grid.count, "campbell", !(args.json || args.quiet));
    let mut kept: Vec<SpinRow> = Vec::new();
    // The figure computes FIGURE_MARGIN modes more than asked, so that a curve that leaves
    // the lowest `--count` runs on to the edge of the frame; the data holds the lowest
    // `--count`.
    let margin = if args.svg.is_some() {
        crate::plot::campbell::FIGURE_MARGIN.min(dsm_runtime::MAX_ROOTS.saturating_sub(args.count))
    } else {
        0
    };
    let mut frame_top = 0.0f64;
    let mut from = 0;
    while from < grid.count {
        let spins = grid.slice(from, from + CHUNK);
        from += spins.len();
        let d = campbell_observed(rotor, &spins, args.count + margin, &|n| progress.inc(n))
            .map_err(cli_error)?;
        if sink.is_none() {
            if let Some(out) = out.take() {
                sink = Some(begin(format, rotor, &grid, &table, dropped.as_ref(), out)?);
            }
        }
        let Some(sink) = sink.as_mut() else {
            break;
        };
        for (&spin, all) in d.spins.iter().zip(&d.whirl) {
            let ws = &all[..all.len().min(args.count)];
            frame_top = ws.iter().map(|w| w.speed).fold(frame_top, f64::max);
            match sink {
                Sink::Json(j) => j.element(&JsonPoint {
                    spin,
                    whirl_speeds: ws.iter().map(|w| JsonWhirl::new(w, isotropic)).collect(),
                })?,
                Sink::Rows(out) => {
                    for w in ws {
                        table.row(
                            *out,
                            &[
                                spin.into(),
                                mode_label(w.index, w.whirl, isotropic).into(),
                                w.index.into(),
                                w.whirl.name().into(),
                                w.speed.into(),
                                w.forward_fraction.into(),
                            ],
                        )?;
                    }
                }
            }
            if keep {
                kept.push((
                    spin,
                    all.iter().map(|w| (w.whirl, w.index, w.speed)).collect(),
                ));
            }
        }
    }
    progress.finish();
    if let Some(Sink::Json(mut j)) = sink {
        j.end()?;
        // Anisotropic rotors have one branch: a curve is its index, whatever the class.
        j.begin_array("curves")?;
        let data: Vec<SpinRow> = kept
            .iter()
            .map(|(s, ws)| (*s, ws[..ws.len().min(args.count)].to_vec()))
            .collect();
        for (c, i) in curve_keys(&data, isotropic) {
            j.element(&JsonCurve {
                whirl: c.map_or("any", |c| c.name()),
                index: i,
                speeds: curve_of(&data, c, i),
            })?;
        }
        j.finish()?;
    }
    if let Some(path) = &args.svg {
        let top = grid.stop;
        let crit = super::svg::criticals_below(rotor, top)?;
        let title = format!("Campbell diagram: {}", rotor.name());
        super::svg::save(
            path,
            crate::plot::campbell::campbell_svg_styled(
                &title,
                &kept,
                isotropic,
                &crit,
                Some(frame_top).filter(|t| *t > 0.0),
                crate::plot::SpeedUnit::rpm_if(args.rpm),
            ),
        )?;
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

    /// Streamed in chunks, the diagram is the library's whole diagram to the last bit.
    #[test]
    fn streamed_rows_equal_the_whole_diagram() {
        let n = CHUNK + 61;
        let spec = format!("0:3000:{n}");
        let rotor = crate::cli::load::load_rotor(std::path::Path::new(&fig4())).unwrap();
        let grid = parse_speeds(&spec).unwrap();
        let whole = dsm_runtime::campbell(&rotor, &grid.speeds(), 3).unwrap();
        let args = parse(&[&fig4(), "--speeds", &spec, "--count", "3", "--csv"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        let rows: Vec<Vec<&str>> = text
            .lines()
            .skip(1)
            .map(|l| l.split(',').collect())
            .collect();
        assert_eq!(rows.len(), 3 * n);
        for (row, w) in rows.iter().zip(whole.whirl.iter().flatten()) {
            assert_eq!(row[0].parse::<f64>().unwrap(), w.spin);
            assert_eq!(row[4].parse::<f64>().unwrap(), w.speed);
            assert_eq!(row[2].parse::<usize>().unwrap(), w.index);
        }
        let args = parse(&[&fig4(), "--speeds", &spec, "--count", "3", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(v["points"].as_array().unwrap().len(), n);
        assert_eq!(v["units"]["speed"], "rad/s");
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
