//! `dsm modes`: the mode shape of a critical speed or of a whirl speed, along the shaft; with
//! `--damped`, that of a damped eigenvalue as orbits ([`super::damped_modes`]).

use super::error::CliError;
pub use super::figure_points::figure_points;
use super::load::load_rotor_with;
pub use super::modes_args::ModesArgs;
use super::output::{mode_label, orbit_whirl, Column, Format, JsonWriter, Style, Table};
use super::roots::{cli_error, ModePick};
use dsm_runtime::results::{ModeShape, NodeResponse, WhirlClass};
use dsm_runtime::Rotor;
use dsm_runtime::{critical_speeds, whirl_speeds};
use serde::Serialize;
use std::io::Write;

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

fn json_point(position: f64, element: usize, n: &NodeResponse, scale: f64) -> JsonPoint {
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
        whirl: orbit_whirl(&o, scale),
    }
}

/// Runs `dsm modes`, writing to `out`.
pub fn run(args: &ModesArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor_with(&args.rotor, args.beam)?;
    execute(args, &rotor, out).map_err(|e| e.in_file(&args.rotor))
}

const COLUMNS: [Column; 5] = [
    Column::new("position", "m", 12, Style::Fixed(6)),
    Column::new("element", "", 7, Style::Exact),
    Column::new("a", "-", 12, Style::Sci(5)),
    Column::new("b", "-", 12, Style::Sci(5)),
    Column::new("whirl", "", 8, Style::Exact),
];

/// The mode `pick` among the roots `(index, class, forward fraction, mode)` found.
fn find(
    list: Vec<(usize, WhirlClass, f64, ModeShape)>,
    pick: ModePick,
    what: &str,
) -> Result<(usize, WhirlClass, f64, ModeShape), CliError> {
    list.into_iter().find(|r| r.0 == pick.index).ok_or_else(|| {
        CliError::BadInput(format!("the rotor has no {what} with index {}", pick.index))
    })
}

/// `dsm modes` on an already loaded rotor.
pub fn execute(args: &ModesArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    if args.damped {
        return super::damped_modes::execute(args, rotor, out);
    }
    let points = super::limits::count("--points", args.points, super::limits::MAX_POINTS)?;
    let (rotor, dropped) = super::undamped::problem(rotor)?;
    let rotor = &rotor;
    let (index, class, fraction, mode) = match (args.critical, args.spin, args.whirl) {
        (Some(pick), _, _) => {
            let (q, d) = pick.query(rotor, "--critical")?;
            let list = critical_speeds(rotor, q.direction(d)).map_err(cli_error)?;
            let list = list
                .into_iter()
                .map(|c| (c.index, c.whirl, c.forward_fraction, c.mode))
                .collect();
            find(list, pick, "critical speed")?
        }
        (None, Some(spin), Some(pick)) => {
            let (q, d) = pick.query(rotor, "--whirl")?;
            let list = whirl_speeds(rotor, spin, q.direction(d)).map_err(cli_error)?;
            let list = list
                .into_iter()
                .map(|w| (w.index, w.whirl, w.forward_fraction, w.mode))
                .collect();
            find(
                list,
                pick,
                &format!("whirl speed at spin {}", super::output::speed(spin)),
            )?
        }
        _ => {
            return Err(CliError::BadInput(
                "give --critical MODE, or --spin OMEGA with --whirl MODE".into(),
            ))
        }
    };
    let label = mode_label(index, class, rotor.is_isotropic());
    let shape = mode
        .along(rotor, points)
        .map_err(|e| CliError::Failed(e.to_string()))?;
    let scale = shape
        .iter()
        .map(|p| p.value.orbit().major)
        .fold(0.0, f64::max);
    if let Some(path) = &args.svg {
        let title = format!("{} mode {label} ({class} whirl)", rotor.name());
        // The figure has enough points to be smooth, whatever `--points` the data has.
        let fine = mode
            .along(rotor, figure_points(rotor, points))
            .map_err(|e| CliError::Failed(e.to_string()))?;
        super::svg::save(
            path,
            crate::plot::mode_shape::mode_shape_svg(
                &title,
                rotor,
                &mode,
                &fine,
                crate::plot::SpeedUnit::rpm_if(args.rpm),
            ),
        )?;
    }
    match Format::of(args.json, args.csv) {
        Format::Json => {
            let mut j = JsonWriter::object(out)?;
            j.units(&[
                ("speed", "rad/s"),
                ("spin", "rad/s"),
                ("position", "m"),
                ("x", "-"),
                ("y", "-"),
                ("slope_x", "1/m"),
                ("slope_y", "1/m"),
                ("a", "-"),
                ("b", "-"),
            ])?;
            if let Some(d) = &dropped {
                j.field("note", &d.note())?;
            }
            j.field("speed", &mode.frequency)?;
            j.field("spin", &mode.spin)?;
            j.field("mode", &label)?;
            j.field("index", &index)?;
            j.field("whirl", class.name())?;
            j.field("forward_fraction", &fraction)?;
            j.begin_array("points")?;
            for p in &shape {
                j.element(&json_point(p.position, p.element, &p.value, scale))?;
            }
            if !rotor.support_nodes().is_empty() {
                j.end()?;
                j.field("supports", &json_supports(rotor, &mode, scale))?;
            }
            j.finish()?;
        }
        format => {
            if format == Format::Text {
                writeln!(
                    out,
                    "mode {label} of {} at {} (spin {}): {class} whirl, forward fraction {fraction:.6}; \
                     a, b semi-axes normalised to the largest motion",
                    rotor.name(),
                    super::output::speed(mode.frequency),
                    super::output::speed(mode.spin)
                )?;
            }
            if let Some(d) = &dropped {
                d.write_text(format, out)?;
            }
            let t = Table::new(&COLUMNS, format);
            t.header(out)?;
            let supports = json_supports(rotor, &mode, scale);
            for p in &shape {
                let o = p.value.orbit();
                t.row(
                    out,
                    &[
                        p.position.into(),
                        p.element.into(),
                        o.major.into(),
                        o.minor.into(),
                        orbit_whirl(&o, scale).into(),
                    ],
                )?;
            }
            if format == Format::Text {
                for s in &supports {
                    writeln!(
                        out,
                        "support node {} (under the bearing at node {}): a = {:.5e}, b = {:.5e}, {}",
                        s.name, s.bearing_node, s.a, s.b, s.whirl
                    )?;
                }
            }
        }
    }
    Ok(())
}

#[derive(Serialize)]
struct JsonSupport {
    name: String,
    bearing_node: usize,
    x: [f64; 2],
    y: [f64; 2],
    a: f64,
    b: f64,
    whirl: &'static str,
}

/// The support nodes' motion in the mode, in the mode's normalisation (`scale`: the largest
/// orbit along the shaft).
fn json_supports(rotor: &Rotor, mode: &ModeShape, scale: f64) -> Vec<JsonSupport> {
    mode.supports(rotor)
        .into_iter()
        .map(|s| {
            let o = s.orbit();
            JsonSupport {
                name: s.name,
                bearing_node: s.bearing_node,
                x: [s.x.re, s.x.im],
                y: [s.y.re, s.y.im],
                a: o.major,
                b: o.minor,
                whirl: orbit_whirl(&o, scale),
            }
        })
        .collect()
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
        let args = parse(&[&fig4(), "--critical", "1f", "--points", "4", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        // The first forward critical speed, 69.83 rad/s (second in the ascending list).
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
        let args = parse(&[&fig4(), "--spin", "500", "--whirl", "1b"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        assert!(String::from_utf8(out).unwrap().contains("backward whirl"));
        assert!(parse(&[&fig4()]).is_err());
        assert!(parse(&[&fig4(), "--whirl", "1"]).is_err());
        assert!(parse(&[&fig4(), "--critical", "1", "--whirl", "1", "--spin", "0"]).is_err());
        assert!(parse(&[&fig4(), "--critical", "0"]).is_err());
        // On isotropic bearings the roots come in two branches: the label names one.
        let e = run(
            &parse(&[&fig4(), "--critical", "2"]).unwrap(),
            &mut Vec::new(),
        )
        .unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("2f or 2b"), "{e}");
    }

    /// One index rule: the label `dsm critical` prints picks the same root in `dsm modes`,
    /// and the title says that label.
    #[test]
    fn the_label_of_critical_picks_the_same_mode() {
        for (label, speed) in [("1b", 46.6), ("1f", 69.83), ("2b", 205.5)] {
            let args = parse(&[&fig4(), "--critical", label, "--json"]).unwrap();
            let mut out = Vec::new();
            run(&args, &mut out).unwrap();
            let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
            assert_eq!(v["mode"], label);
            let got = v["speed"].as_f64().unwrap();
            assert!((got / speed - 1.0).abs() < 2e-3, "{label}: {got}");
        }
        let args = parse(&[&fig4(), "--spin", "1000", "--whirl", "2f"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        assert!(String::from_utf8(out).unwrap().starts_with("mode 2f of"));
    }

    #[test]
    fn svg_of_the_shape() {
        let path = std::env::temp_dir().join(format!("dsm-modes-{}.svg", std::process::id()));
        let p = path.display().to_string();
        let args = parse(&[&fig4(), "--critical", "1f", "--svg", &p]).unwrap();
        run(&args, &mut Vec::new()).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.contains("X plane") && svg.contains("axial position [m]"));
        assert!(svg.contains("69.8297"), "the whirl speed is in the caption");
        let _ = std::fs::remove_file(&path);
    }
}
