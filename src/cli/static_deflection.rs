//! `dsm static`: the static deflection of the rotor under gravity, the bearing and support
//! reactions, and the shear force, bending moment and bending stress along the shaft.

use super::error::CliError;
use super::load::load_rotor;
use super::output::{Column, Format, JsonWriter, Style, Table};
use clap::{ArgGroup, Args};
use dsm_runtime::{static_deflection, Rotor, StaticError, StaticQuery, STANDARD_GRAVITY};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Most stations a element `--stations` asks for.
pub const MAX_STATIONS: usize = 10_000;

/// Arguments of `dsm static`.
///
/// The shaft's own weight and the disks' weights, on the bearings (their stiffness
/// `kxx, kxy, kyx, kyy` at `--speed`, at rest by default) and rigid supports; exact in every
/// element, statically indeterminate rotors included.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct StaticArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// Gravity `GX,GY` [m/s^2] in the rotor's axes [default: 0,-9.81].
    #[arg(long, value_name = "GX,GY", value_parser = parse_gravity, allow_hyphen_values = true)]
    pub gravity: Option<[f64; 2]>,
    /// The spin speed at which the bearings' stiffness is taken: rad/s, or with a unit
    /// (`3000rpm`); 0, the bearing at rest, by default.
    #[arg(long, value_name = "W", value_parser = super::speed::parse_speed, default_value = "0", allow_negative_numbers = true)]
    pub speed: f64,
    /// Intervals a shaft element of the station table (both ends included, so N + 1 stations
    /// an element).
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub stations: usize,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// CSV output: the station table.
    #[arg(long)]
    pub csv: bool,
    /// Also draw the deflection, shear force and bending moment over a drawing of the rotor
    /// (SVG).
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

/// Parses `GX,GY` [m/s^2]: two finite numbers, not both zero.
pub fn parse_gravity(text: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let [gx, gy] = parts.as_slice() else {
        return Err("expected two numbers GX,GY in m/s^2 (e.g. 0,-9.81)".into());
    };
    let num = |s: &str| {
        s.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("`{s}` is not a finite number (GX,GY in m/s^2)"))
    };
    let g = [num(gx)?, num(gy)?];
    if g == [0.0, 0.0] {
        return Err("gravity 0,0 loads nothing".into());
    }
    Ok(g)
}

/// Runs `dsm static`, writing to `out`.
pub fn run(args: &StaticArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor(&args.rotor)?;
    execute(args, &rotor, out).map_err(|e| e.in_file(&args.rotor))
}

fn cli_error(e: StaticError) -> CliError {
    match e {
        StaticError::Rotor(_)
        | StaticError::NonFiniteGravity(_)
        | StaticError::NonFiniteSpeed(_)
        | StaticError::NotHeld { .. } => CliError::BadInput(e.to_string()),
        StaticError::Unverified { .. } => CliError::Failed(e.to_string()),
    }
}

#[derive(Serialize)]
struct JsonNode {
    node: usize,
    position: f64,
    x: f64,
    y: f64,
    slope_x: f64,
    slope_y: f64,
}

#[derive(Serialize)]
struct JsonReaction {
    node: usize,
    kind: &'static str,
    fx: f64,
    fy: f64,
    moment_x: f64,
    moment_y: f64,
}

#[derive(Serialize)]
struct JsonStation {
    element: usize,
    position: f64,
    x: f64,
    y: f64,
    slope_x: f64,
    slope_y: f64,
    shear_x: f64,
    shear_y: f64,
    moment_x: f64,
    moment_y: f64,
    moment: f64,
    stress: f64,
}

const NODE_COLUMNS: [Column; 6] = [
    Column::new("node", "", 4, Style::Exact),
    Column::new("position", "m", 10, Style::Fixed(5)),
    Column::new("x", "m", 13, Style::Sci(5)),
    Column::new("y", "m", 13, Style::Sci(5)),
    Column::new("slope_x", "rad", 13, Style::Sci(5)),
    Column::new("slope_y", "rad", 13, Style::Sci(5)),
];

const REACTION_COLUMNS: [Column; 6] = [
    Column::new("node", "", 4, Style::Exact),
    Column::new("kind", "", 8, Style::Exact),
    Column::new("fx", "N", 13, Style::Sci(5)),
    Column::new("fy", "N", 13, Style::Sci(5)),
    Column::new("moment_x", "N m", 13, Style::Sci(5)),
    Column::new("moment_y", "N m", 13, Style::Sci(5)),
];

const STATION_COLUMNS: [Column; 12] = [
    Column::new("element", "", 7, Style::Exact),
    Column::new("position", "m", 10, Style::Fixed(5)),
    Column::new("x", "m", 12, Style::Sci(4)),
    Column::new("y", "m", 12, Style::Sci(4)),
    Column::new("slope_x", "rad", 12, Style::Sci(4)),
    Column::new("slope_y", "rad", 12, Style::Sci(4)),
    Column::new("shear_x", "N", 12, Style::Sci(4)),
    Column::new("shear_y", "N", 12, Style::Sci(4)),
    Column::new("moment_x", "N m", 12, Style::Sci(4)),
    Column::new("moment_y", "N m", 12, Style::Sci(4)),
    Column::new("moment", "N m", 12, Style::Sci(4)),
    Column::new("stress", "Pa", 12, Style::Sci(4)),
];

/// `dsm static` on an already loaded rotor.
pub fn execute(args: &StaticArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    if let Some(path) = &args.svg {
        super::svg::check_writable(path)?;
    }
    let per_element = super::limits::count("--stations", args.stations, MAX_STATIONS)?;
    let query = StaticQuery {
        gravity: args.gravity.unwrap_or([0.0, -STANDARD_GRAVITY]),
        speed: args.speed,
    };
    let sol = static_deflection(rotor, &query).map_err(cli_error)?;
    let stations = sol.stations(per_element);
    if let Some(path) = &args.svg {
        let title = format!("Static deflection of {} under gravity", rotor.name());
        super::svg::save(
            path,
            crate::plot::static_deflection::static_svg(&title, rotor, &sol, &stations),
        )?;
    }
    let station_cells = |s: &dsm_runtime::StaticStation| {
        [
            s.element.into(),
            s.position.into(),
            s.x.into(),
            s.y.into(),
            s.slope_x.into(),
            s.slope_y.into(),
            s.shear_x.into(),
            s.shear_y.into(),
            s.moment_x.into(),
            s.moment_y.into(),
            s.moment.into(),
            s.stress.into(),
        ]
    };
    match Format::of(args.json, args.csv) {
        Format::Json => {
            let mut j = JsonWriter::object(out)?;
            j.units(&[
                ("position", "m"),
                ("x", "m"),
                ("y", "m"),
                ("slope_x", "rad"),
                ("slope_y", "rad"),
                ("fx", "N"),
                ("fy", "N"),
                ("shear_x", "N"),
                ("shear_y", "N"),
                ("moment_x", "N m"),
                ("moment_y", "N m"),
                ("moment", "N m"),
                ("stress", "Pa"),
                ("gravity", "m/s^2"),
                ("speed", "rad/s"),
            ])?;
            j.field("gravity", &query.gravity)?;
            j.field("speed", &query.speed)?;
            j.begin_array("nodes")?;
            for n in sol.nodes() {
                j.element(&JsonNode {
                    node: n.node,
                    position: n.position,
                    x: n.x,
                    y: n.y,
                    slope_x: n.slope_x,
                    slope_y: n.slope_y,
                })?;
            }
            j.end()?;
            j.begin_array("reactions")?;
            for r in sol.reactions() {
                j.element(&JsonReaction {
                    node: r.node,
                    kind: r.kind.name(),
                    fx: r.fx,
                    fy: r.fy,
                    moment_x: r.moment_x,
                    moment_y: r.moment_y,
                })?;
            }
            j.end()?;
            j.begin_array("stations")?;
            for s in &stations {
                j.element(&JsonStation {
                    element: s.element,
                    position: s.position,
                    x: s.x,
                    y: s.y,
                    slope_x: s.slope_x,
                    slope_y: s.slope_y,
                    shear_x: s.shear_x,
                    shear_y: s.shear_y,
                    moment_x: s.moment_x,
                    moment_y: s.moment_y,
                    moment: s.moment,
                    stress: s.stress,
                })?;
            }
            j.finish()?;
        }
        Format::Csv => {
            let t = Table::new(&STATION_COLUMNS, Format::Csv);
            t.header(out)?;
            for s in &stations {
                t.row(out, &station_cells(s))?;
            }
        }
        Format::Text => {
            writeln!(
                out,
                "static deflection of {} under gravity ({}, {}) m/s^2, bearings at {}",
                rotor.name(),
                super::output::number(query.gravity[0]),
                super::output::number(query.gravity[1]),
                super::output::speed(query.speed)
            )?;
            let t = Table::new(&NODE_COLUMNS, Format::Text);
            t.header(out)?;
            for n in sol.nodes() {
                t.row(
                    out,
                    &[
                        n.node.into(),
                        n.position.into(),
                        n.x.into(),
                        n.y.into(),
                        n.slope_x.into(),
                        n.slope_y.into(),
                    ],
                )?;
            }
            writeln!(out, "\nreactions (forces and moments on the shaft)")?;
            let t = Table::new(&REACTION_COLUMNS, Format::Text);
            t.header(out)?;
            for r in sol.reactions() {
                t.row(
                    out,
                    &[
                        r.node.into(),
                        r.kind.name().into(),
                        r.fx.into(),
                        r.fy.into(),
                        r.moment_x.into(),
                        r.moment_y.into(),
                    ],
                )?;
            }
            if let Some(s) = stations.iter().max_by(|a, b| a.stress.total_cmp(&b.stress)) {
                writeln!(
                    out,
                    "\nlargest bending stress {:.5e} Pa (moment {:.5e} N m) at {:.5} m, element {} ({} stations an element)",
                    s.stress, s.moment, s.position, s.element, per_element + 1
                )?;
            }
            if let Some((d, at)) = sol.largest_deflection(per_element) {
                writeln!(out, "largest deflection {d:.5e} m at {at:.5} m")?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gravity_is_two_finite_numbers() {
        assert_eq!(parse_gravity("0,-9.81").unwrap(), [0.0, -9.81]);
        assert_eq!(parse_gravity(" 1.5 , 2 ").unwrap(), [1.5, 2.0]);
        for bad in ["", "9.81", "1,2,3", "a,1", "nan,1", "inf,0", "0,0"] {
            assert!(parse_gravity(bad).is_err(), "{bad}");
        }
    }
}
