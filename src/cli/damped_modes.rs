//! `dsm modes --damped`: the complex mode shape of one damped eigenvalue as the orbit
//! ellipse of every station along the shaft (semi-axes, major-axis angle, whirl direction)
//! and the positions where the whirl direction changes.

use super::damped::{damped_error, FIRST_GUESS, SEARCH_LIMIT};
use super::error::CliError;
use super::modes_args::ModesArgs;
use super::output::{number, speed, Column, Format, JsonWriter, Style, Table};
use dsm_runtime::results::{DampedOrbits, OrbitStation, Whirl};
use dsm_runtime::{first_damped_eigenvalues, DampedEigenvalue, Rotor};
use serde::Serialize;
use std::io::Write;

/// The most intervals an element in `--per-element` (as `--points`).
const MAX_PER_ELEMENT: usize = super::limits::MAX_POINTS;

/// A station whose major semi-axis is at most this does not move (a node of the mode shape, a
/// pinned node): its whirl is `none` (docs/cli.md, "Whirl: one rule").
const STILL: f64 = dsm_runtime::results::STILL_ORBIT;

/// The eigenvalue `--mode index` at `spin` [rad/s], numbered as `dsm damped` numbers them:
/// ascending damped frequency from 1. Asks for `index` eigenvalues (with multiplicity), then
/// for twice as many if multiple eigenvalues left fewer than `index` entries.
pub(crate) fn damped_eigenvalue(
    rotor: &Rotor,
    spin: f64,
    index: usize,
) -> Result<DampedEigenvalue, CliError> {
    let mut count = index;
    loop {
        let sol = first_damped_eigenvalues(rotor, spin, count, FIRST_GUESS, SEARCH_LIMIT)
            .map_err(damped_error)?;
        let found = sol.eigenvalues.len();
        if let Some(e) = sol.eigenvalues.into_iter().find(|e| e.index == index) {
            return Ok(e);
        }
        if count >= 2 * index {
            return Err(CliError::BadInput(format!(
                "--mode {index}: only {found} damped eigenvalues found at spin {} (searched up to {})",
                speed(spin),
                speed(SEARCH_LIMIT)
            )));
        }
        count = 2 * index;
    }
}

/// The whirl direction of a station: `forward` (`|Zf| > |Zb|`), `backward`, or `none` for a
/// station that does not move.
fn direction(s: &OrbitStation) -> &'static str {
    if s.orbit.major <= STILL {
        "none"
    } else {
        s.orbit.whirl.name()
    }
}

#[derive(Serialize)]
struct JsonStation {
    position: f64,
    element: usize,
    s: f64,
    x: [f64; 2],
    y: [f64; 2],
    a: f64,
    b: f64,
    angle: f64,
    whirl: &'static str,
}

#[derive(Serialize)]
struct JsonChange {
    position: f64,
    element: usize,
    from: &'static str,
    to: &'static str,
}

fn other(w: Whirl) -> Whirl {
    match w {
        Whirl::Forward => Whirl::Backward,
        Whirl::Backward => Whirl::Forward,
    }
}

const COLUMNS: [Column; 10] = [
    Column::new("position", "m", 10, Style::Fixed(6)),
    Column::new("element", "", 7, Style::Exact),
    Column::new("a", "-", 12, Style::Sci(5)),
    Column::new("b", "-", 12, Style::Sci(5)),
    Column::new("angle", "deg", 9, Style::Fixed(2)),
    Column::new("whirl", "", 8, Style::Exact),
    Column::new("x_re", "-", 13, Style::Sci(5)),
    Column::new("x_im", "-", 13, Style::Sci(5)),
    Column::new("y_re", "-", 13, Style::Sci(5)),
    Column::new("y_im", "-", 13, Style::Sci(5)),
];

/// The sentence saying which eigenvalue the shape belongs to.
fn eigenvalue_line(rotor: &Rotor, e: &DampedEigenvalue) -> String {
    format!(
        "damped mode {} of {} at spin {} (numbered by damped frequency as `dsm damped` numbers \
         them): lambda = {} {} {}i rad/s, damped frequency {}, log decrement {:.6}, {}, {} whirl \
         (forward fraction {:.6}), multiplicity {}",
        e.index,
        rotor.name(),
        speed(e.mode.spin),
        number(e.lambda.re),
        if e.lambda.im < 0.0 { "-" } else { "+" },
        number(e.lambda.im.abs()),
        speed(e.frequency()),
        e.log_decrement(),
        e.stability.name(),
        e.mode.whirl().name(),
        e.mode.forward_fraction(),
        e.multiplicity
    )
}

fn change_line(c: &dsm_runtime::results::WhirlChange) -> String {
    format!(
        "whirl change: {} -> {} at {} m (element {})",
        other(c.to).name(),
        c.to.name(),
        number(c.position),
        c.element
    )
}

/// `dsm modes --damped` on an already loaded rotor.
pub fn execute(args: &ModesArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    let (Some(spin), Some(index)) = (args.spin, args.mode) else {
        return Err(CliError::BadInput(
            "--damped needs --spin OMEGA and --mode I".into(),
        ));
    };
    let index = super::limits::count("--mode", index, dsm_runtime::MAX_ROOTS)?;
    let per = super::limits::count("--per-element", args.per_element, MAX_PER_ELEMENT)?;
    if let Some(p) = &args.svg {
        super::svg::check_writable(p)?;
    }
    let e = damped_eigenvalue(rotor, spin, index)?;
    let orbits: DampedOrbits = e
        .mode
        .orbits(rotor, per)
        .map_err(|err| CliError::Failed(err.to_string()))?;
    if let Some(path) = &args.svg {
        let title = format!(
            "{}: damped mode {} at spin {}",
            rotor.name(),
            e.index,
            speed(spin)
        );
        let caption = format!(
            "λ = {:.6} {} {:.6}i rad/s, log decrement {:.4}, {}, {} whirl",
            e.lambda.re,
            if e.lambda.im < 0.0 { "-" } else { "+" },
            e.lambda.im.abs(),
            e.log_decrement(),
            e.stability.name(),
            e.mode.whirl().name()
        );
        super::svg::save(
            path,
            crate::plot::damped_mode::damped_mode_svg(&title, &caption, &orbits),
        )?;
    }
    let format = Format::of(args.json, args.csv);
    if format == Format::Json {
        let mut j = JsonWriter::object(out)?;
        j.units(&[
            ("spin", "rad/s"),
            ("frequency", "rad/s"),
            ("growth", "1/s"),
            ("lambda", "rad/s"),
            ("position", "m"),
            ("s", "m"),
            ("x", "-"),
            ("y", "-"),
            ("a", "-"),
            ("b", "-"),
            ("angle", "deg"),
        ])?;
        j.field("spin", &spin)?;
        j.field("eigenvalue", &super::damped::JsonEigenvalue::from(&e))?;
        j.begin_array("stations")?;
        for s in &orbits.stations {
            let (x, y) = s.orbit.amplitudes();
            j.element(&JsonStation {
                position: s.position,
                element: s.element,
                s: s.s,
                x: [x.re, x.im],
                y: [y.re, y.im],
                a: s.orbit.major,
                b: s.orbit.minor,
                angle: s.orbit.angle.to_degrees(),
                whirl: direction(s),
            })?;
        }
        j.end()?;
        j.begin_array("whirl_changes")?;
        for c in &orbits.whirl_changes {
            j.element(&JsonChange {
                position: c.position,
                element: c.element,
                from: other(c.to).name(),
                to: c.to.name(),
            })?;
        }
        j.end()?;
        j.finish()?;
        return Ok(());
    }
    if format == Format::Text {
        writeln!(out, "{}", eigenvalue_line(rotor, &e))?;
        writeln!(
            out,
            "orbits x = Re[X exp(i lambda t)], y = Re[Y exp(i lambda t)]; a, b semi-axes \
             normalised to the largest nodal a; angle of the major axis from x towards y"
        )?;
    } else {
        eprintln!("{}", eigenvalue_line(rotor, &e));
    }
    let t = Table::new(&COLUMNS, format);
    t.header(out)?;
    for s in &orbits.stations {
        let (x, y) = s.orbit.amplitudes();
        t.row(
            out,
            &[
                s.position.into(),
                s.element.into(),
                s.orbit.major.into(),
                s.orbit.minor.into(),
                s.orbit.angle.to_degrees().into(),
                direction(s).into(),
                x.re.into(),
                x.im.into(),
                y.re.into(),
                y.im.into(),
            ],
        )?;
    }
    if orbits.whirl_changes.is_empty() && format == Format::Text {
        writeln!(out, "whirl direction: no change along the shaft")?;
    }
    for c in &orbits.whirl_changes {
        match format {
            Format::Text => writeln!(out, "{}", change_line(c))?,
            _ => eprintln!("{}", change_line(c)),
        }
    }
    Ok(())
}
