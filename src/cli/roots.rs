//! What the root-finding subcommands share: the query options and the error mapping.

use super::error::CliError;
use super::output::{mode_label, Column, Format, JsonWriter, Style, Table};
use clap::{ArgGroup, Args, ValueEnum};
use dsm_runtime::results::{ModeShape, WhirlClass};
use dsm_runtime::Rotor;
use dsm_runtime::{CriticalError, CriticalQuery, Direction};
use serde::Serialize;
use std::io::Write;
use std::path::Path;

/// How many roots: `--count N` (the lowest N) or `--max W` (all up to W rad/s).
#[derive(Debug, Clone, Copy, Args)]
#[command(group(ArgGroup::new("how_many").args(["count", "max"])))]
pub struct RootSelection {
    /// The lowest N roots [default: 10].
    #[arg(long, value_name = "N")]
    pub count: Option<usize>,
    /// Every root up to W: rad/s, or with a unit (`3000rpm`).
    #[arg(long, value_name = "W", value_parser = super::speed::parse_positive_speed, allow_negative_numbers = true)]
    pub max: Option<f64>,
    /// Which sense of whirl (forward/backward only for isotropic bearings).
    #[arg(long, value_enum, default_value_t = DirectionArg::Both)]
    pub direction: DirectionArg,
}

/// `--direction`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DirectionArg {
    /// Forward and backward whirl.
    Both,
    /// Forward whirl only.
    Forward,
    /// Backward whirl only.
    Backward,
}

impl RootSelection {
    /// The library query.
    pub fn query(&self) -> Result<CriticalQuery, CliError> {
        match (self.count, self.max) {
            (_, Some(w)) if !(w.is_finite() && w > 0.0) => Err(CliError::BadInput(format!(
                "--max {w} must be a positive speed in rad/s"
            ))),
            (_, Some(w)) => Ok(CriticalQuery::Below(w)),
            (Some(n), None) => Ok(CriticalQuery::First(super::limits::count(
                "--count",
                n,
                dsm_runtime::MAX_ROOTS,
            )?)),
            (None, None) => Ok(CriticalQuery::First(10)),
        }
    }

    /// The library direction.
    pub fn direction(&self) -> Direction {
        match self.direction {
            DirectionArg::Both => Direction::Both,
            DirectionArg::Forward => Direction::Forward,
            DirectionArg::Backward => Direction::Backward,
        }
    }
}

/// Input problems are exit code 2, numerical failures exit code 1.
pub fn cli_error(e: CriticalError) -> CliError {
    match e {
        CriticalError::Count { .. }
        | CriticalError::Mode { .. }
        | CriticalError::Unverified { .. } => CliError::Failed(e.to_string()),
        _ => CliError::BadInput(e.to_string()),
    }
}

/// One root of `dsm critical` or `dsm whirl`, as both print it.
pub struct RootRow<'a> {
    /// The count index within its branch (see [`super::output::mode_label`]).
    pub index: usize,
    /// The speed [rad/s].
    pub speed: f64,
    /// Its class.
    pub whirl: WhirlClass,
    /// Its forward-whirl fraction [-].
    pub forward_fraction: f64,
    /// Its mode shape.
    pub mode: &'a ModeShape,
}

/// One root in JSON.
#[derive(Serialize)]
struct JsonRoot {
    mode: String,
    index: usize,
    speed: f64,
    whirl: &'static str,
    forward_fraction: f64,
}

const COLUMNS: [Column; 5] = [
    Column::new("mode", "", 4, Style::Exact),
    Column::new("index", "", 5, Style::Exact),
    Column::new("speed", "rad/s", 22, Style::Exact),
    Column::new("whirl", "", 8, Style::Exact),
    Column::new("forward_fraction", "", 8, Style::Fixed(6)),
];

/// Writes the roots: text (the `title` line, the note of what was `dropped` from the rotor,
/// then the table), CSV or JSON (the note and `fields` first, then the list under `key`).
pub fn write_roots(
    format: Format,
    rotor: &Rotor,
    (title, dropped): (&str, Option<&super::undamped::Dropped>),
    fields: &[(&str, f64)],
    key: &str,
    rows: &[RootRow<'_>],
    out: &mut impl Write,
) -> Result<(), CliError> {
    let two = rotor.is_isotropic();
    match format {
        Format::Json => {
            let mut j = JsonWriter::object(out)?;
            let mut units = vec![("speed", "rad/s")];
            units.extend(fields.iter().map(|(k, _)| (*k, "rad/s")));
            j.units(&units)?;
            if let Some(d) = dropped {
                j.field("note", &d.note())?;
            }
            for (k, v) in fields {
                j.field(k, v)?;
            }
            j.begin_array(key)?;
            for r in rows {
                j.element(&JsonRoot {
                    mode: mode_label(r.index, r.whirl, two),
                    index: r.index,
                    speed: r.speed,
                    whirl: r.whirl.name(),
                    forward_fraction: r.forward_fraction,
                })?;
            }
            j.finish()?;
        }
        Format::Text | Format::Csv => {
            if format == Format::Text {
                writeln!(out, "{title}")?;
            }
            if let Some(d) = dropped {
                d.write_text(format, out)?;
            }
            let t = Table::new(&COLUMNS, format);
            t.header(out)?;
            for r in rows {
                t.row(
                    out,
                    &[
                        mode_label(r.index, r.whirl, two).into(),
                        r.index.into(),
                        r.speed.into(),
                        r.whirl.name().into(),
                        r.forward_fraction.into(),
                    ],
                )?;
            }
        }
    }
    Ok(())
}

/// Draws the mode shapes of `rows` to `path`: one panel a root, the rotor's outline under
/// them.
pub fn draw_roots(
    path: &Path,
    rotor: &Rotor,
    title: &str,
    rows: &[RootRow<'_>],
    unit: crate::plot::SpeedUnit,
) -> Result<(), CliError> {
    let two = rotor.is_isotropic();
    let panels = rows
        .iter()
        .map(|r| {
            let points = r
                .mode
                .along(rotor, super::figure_points::figure_points(rotor, 16))
                .map_err(|e| CliError::Failed(e.to_string()))?;
            let spin = if r.mode.spin == r.speed {
                String::new()
            } else {
                format!(" (spin {})", unit.label(r.mode.spin))
            };
            let caption = format!(
                "mode {}: {} whirl at {}{spin}, forward fraction {:.3}",
                mode_label(r.index, r.whirl, two),
                r.whirl.name(),
                unit.label(r.speed),
                r.forward_fraction
            );
            Ok(crate::plot::modes::Panel { caption, points })
        })
        .collect::<Result<Vec<_>, CliError>>()?;
    super::svg::save(path, crate::plot::modes::modes_svg(title, rotor, &panels))
}

/// A mode picked on the command line: `3f`, `3b` (the third forward or backward root of a
/// rotor whose roots come in two branches) or `3` (the third root of a rotor of one branch),
/// the label `dsm critical` and `dsm whirl` print.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModePick {
    /// The count index within its branch, from 1.
    pub index: usize,
    /// The branch, if given.
    pub branch: Option<WhirlClass>,
}

/// Parses `3f`, `3b` or `3`.
pub fn parse_mode(s: &str) -> Result<ModePick, String> {
    let t = s.trim();
    let (num, branch) = match t.chars().last() {
        Some('f' | 'F') => (&t[..t.len() - 1], Some(WhirlClass::Forward)),
        Some('b' | 'B') => (&t[..t.len() - 1], Some(WhirlClass::Backward)),
        _ => (t, None),
    };
    let index: usize = num
        .parse()
        .map_err(|_| format!("`{s}` is not a mode label such as 1f, 2b or 3"))?;
    if index == 0 {
        return Err(format!("`{s}`: modes count from 1"));
    }
    Ok(ModePick { index, branch })
}

impl ModePick {
    /// The library query and direction that find this mode of `rotor`, checked against the
    /// rotor's branches (`flag` names the option in messages).
    pub fn query(&self, rotor: &Rotor, flag: &str) -> Result<(CriticalQuery, Direction), CliError> {
        let n = super::limits::count(flag, self.index, dsm_runtime::MAX_ROOTS)?;
        let two = rotor.is_isotropic();
        let direction = match (two, self.branch) {
            (true, Some(WhirlClass::Forward)) => Direction::Forward,
            (true, Some(WhirlClass::Backward)) => Direction::Backward,
            (true, _) => {
                return Err(CliError::BadInput(format!(
                    "{flag} {n}: this rotor's roots come in a forward and a backward branch; \
                     give {n}f or {n}b (the labels of `dsm critical`)"
                )))
            }
            (false, None) => Direction::Both,
            (false, Some(_)) => {
                return Err(CliError::BadInput(format!(
                    "{flag}: this rotor (anisotropic bearings) has one branch of roots; \
                     give the index alone, {n}"
                )))
            }
        };
        Ok((CriticalQuery::First(n), direction))
    }
}
