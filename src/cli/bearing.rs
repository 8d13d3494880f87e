//! `dsm bearing`: what the rotor's bearing at one node is at each spin speed (its speed
//! table interpolated, its model evaluated), so that what goes into an analysis can be read.

use super::error::CliError;
use super::load::load_rotor;
use super::output::{Column, Format, JsonWriter, Style, Table};
use super::speed::{parse_speeds, SpeedRange};
use clap::{ArgGroup, Args};
use dsm_runtime::{bearing_at_speeds, BearingPoint, Rotor};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dsm bearing`.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct BearingArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// The node of the bearing (several bearings at one node are summed).
    #[arg(long, value_name = "K")]
    pub node: usize,
    /// Spin speeds `START:STOP:COUNT` (`0:3000rpm:31`).
    #[arg(long, value_name = "START:STOP:COUNT", value_parser = parse_speeds, allow_hyphen_values = true)]
    pub speeds: SpeedRange,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// CSV output, one row a speed.
    #[arg(long)]
    pub csv: bool,
}

/// Runs `dsm bearing`, writing to `out`.
pub fn run(args: &BearingArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor(&args.rotor)?;
    execute(args, &rotor, out).map_err(|e| e.in_file(&args.rotor))
}

#[derive(Serialize)]
struct JsonPoint {
    speed: f64,
    k: [[f64; 2]; 2],
    c: [[f64; 2]; 2],
    m: [[f64; 2]; 2],
    eccentricity_ratio: Option<f64>,
    attitude_angle: Option<f64>,
}

impl From<&BearingPoint> for JsonPoint {
    fn from(p: &BearingPoint) -> Self {
        let (c, m) = (&p.coefficients, &p.mass);
        JsonPoint {
            speed: p.speed,
            k: [[c.kxx, c.kxy], [c.kyx, c.kyy]],
            c: [[c.cxx, c.cxy], [c.cyx, c.cyy]],
            m: [[m.mxx, m.mxy], [m.myx, m.myy]],
            eccentricity_ratio: p.eccentricity_ratio,
            attitude_angle: p.attitude_angle,
        }
    }
}

const COLUMNS: [Column; 15] = [
    Column::new("speed", "rad/s", 22, Style::Exact),
    Column::new("kxx", "N/m", 12, Style::Sci(4)),
    Column::new("kxy", "N/m", 12, Style::Sci(4)),
    Column::new("kyx", "N/m", 12, Style::Sci(4)),
    Column::new("kyy", "N/m", 12, Style::Sci(4)),
    Column::new("cxx", "N s/m", 12, Style::Sci(4)),
    Column::new("cxy", "N s/m", 12, Style::Sci(4)),
    Column::new("cyx", "N s/m", 12, Style::Sci(4)),
    Column::new("cyy", "N s/m", 12, Style::Sci(4)),
    Column::new("mxx", "kg", 12, Style::Sci(4)),
    Column::new("mxy", "kg", 12, Style::Sci(4)),
    Column::new("myx", "kg", 12, Style::Sci(4)),
    Column::new("myy", "kg", 12, Style::Sci(4)),
    Column::new("eccentricity_ratio", "", 18, Style::Exact),
    Column::new("attitude_angle", "rad", 20, Style::Exact),
];

/// `dsm bearing` on an already loaded rotor.
pub fn execute(args: &BearingArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    let speeds = args.speeds.slice(0, args.speeds.count);
    let points = bearing_at_speeds(rotor, args.node, &speeds)
        .map_err(|e| CliError::BadInput(format!("--node {}: {e}", args.node)))?;
    match Format::of(args.json, args.csv) {
        Format::Json => {
            let mut j = JsonWriter::object(out)?;
            j.units(&[
                ("speed", "rad/s"),
                ("k", "N/m"),
                ("c", "N s/m"),
                ("m", "kg"),
                ("eccentricity_ratio", "1"),
                ("attitude_angle", "rad"),
            ])?;
            j.field("node", &args.node)?;
            j.begin_array("points")?;
            for p in &points {
                j.element(&JsonPoint::from(p))?;
            }
            j.finish()?;
        }
        format => {
            let t = Table::new(&COLUMNS, format);
            t.header(out)?;
            let blank = || "-".into();
            for p in &points {
                let (c, m) = (&p.coefficients, &p.mass);
                t.row(
                    out,
                    &[
                        p.speed.into(),
                        c.kxx.into(),
                        c.kxy.into(),
                        c.kyx.into(),
                        c.kyy.into(),
                        c.cxx.into(),
                        c.cxy.into(),
                        c.cyx.into(),
                        c.cyy.into(),
                        m.mxx.into(),
                        m.mxy.into(),
                        m.myx.into(),
                        m.myy.into(),
                        p.eccentricity_ratio.map_or_else(blank, Into::into),
                        p.attitude_angle.map_or_else(blank, Into::into),
                    ],
                )?;
            }
        }
    }
    Ok(())
}
