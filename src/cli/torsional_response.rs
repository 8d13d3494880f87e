//! `dsm torsional --torque NODE:AMPLITUDE --speeds A:B:N`: the damped steady torsional response
//! of the train to a harmonic torque at a node: twist at the nodes, torque in the shaft
//! elements and couplings.

use super::error::CliError;
use super::output::{Column, Format, JsonWriter, Style, Table};
use super::speed::SpeedRange;
use dsm_runtime::{
    torsional_response, Rotor, TorqueExcitation, TorsionalResponse, TorsionalResponseError,
};
use num_complex::Complex64;
use serde::Serialize;
use std::io::Write;

/// `NODE:AMPLITUDE` of `--torque`: the node and the torque amplitude [N m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorqueArg {
    /// The node.
    pub node: usize,
    /// Amplitude [N m].
    pub amplitude: f64,
}

/// Parses `NODE:AMPLITUDE` (`3:150`, `3:1.5e3`).
pub fn parse_torque(s: &str) -> Result<TorqueArg, String> {
    let Some((n, a)) = s.split_once(':') else {
        return Err(format!(
            "`{s}` is not NODE:AMPLITUDE (a node and a torque in N m)"
        ));
    };
    let node = n
        .trim()
        .parse()
        .map_err(|_| format!("NODE `{n}` is not a node index"))?;
    let amplitude: f64 = a
        .trim()
        .parse()
        .map_err(|_| format!("AMPLITUDE `{a}` is not a number of N m"))?;
    if !(amplitude.is_finite() && amplitude != 0.0) {
        return Err(format!(
            "AMPLITUDE `{a}` must be a finite non-zero number of N m"
        ));
    }
    Ok(TorqueArg { node, amplitude })
}

/// Amplitude and phase [deg] of `z`.
fn polar(z: Complex64) -> (f64, f64) {
    (z.norm(), z.arg().to_degrees())
}

const TWIST_COLUMNS: [Column; 6] = [
    Column::new("speed", "rad/s", 22, Style::Exact),
    Column::new("frequency", "rad/s", 22, Style::Exact),
    Column::new("node", "", 5, Style::Exact),
    Column::new("side", "", 5, Style::Exact),
    Column::new("twist", "rad", 12, Style::Sci(6)),
    Column::new("phase", "deg", 9, Style::Fixed(3)),
];

const TORQUE_COLUMNS: [Column; 6] = [
    Column::new("speed", "rad/s", 22, Style::Exact),
    Column::new("element", "", 7, Style::Exact),
    Column::new("torque_start", "N m", 12, Style::Sci(6)),
    Column::new("phase_start", "deg", 11, Style::Fixed(3)),
    Column::new("torque_end", "N m", 12, Style::Sci(6)),
    Column::new("phase_end", "deg", 9, Style::Fixed(3)),
];

const COUPLING_COLUMNS: [Column; 4] = [
    Column::new("speed", "rad/s", 22, Style::Exact),
    Column::new("node", "", 5, Style::Exact),
    Column::new("torque", "N m", 12, Style::Sci(6)),
    Column::new("phase", "deg", 9, Style::Fixed(3)),
];

#[derive(Serialize)]
struct JsonTwist {
    node: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    side: Option<&'static str>,
    twist: f64,
    phase: f64,
}

#[derive(Serialize)]
struct JsonElement {
    element: usize,
    torque_start: f64,
    phase_start: f64,
    torque_end: f64,
    phase_end: f64,
}

#[derive(Serialize)]
struct JsonCoupling {
    node: usize,
    torque: f64,
    phase: f64,
}

#[derive(Serialize)]
struct JsonPoint {
    speed: f64,
    frequency: f64,
    nodes: Vec<JsonTwist>,
    elements: Vec<JsonElement>,
    couplings: Vec<JsonCoupling>,
}

/// The twist rows of one point: `(node, side, value)`, a coupling node's halves as two rows.
fn twists(
    rotor: &Rotor,
    twist: &[(Complex64, Complex64)],
    only: Option<usize>,
) -> Vec<(usize, Option<&'static str>, Complex64)> {
    let mut rows = Vec::new();
    for (node, &(l, r)) in twist.iter().enumerate() {
        if only.is_some_and(|n| n != node) {
            continue;
        }
        if rotor.couplings().iter().any(|c| c.node == node) {
            rows.push((node, Some("left"), l));
            rows.push((node, Some("right"), r));
        } else {
            rows.push((node, None, l));
        }
    }
    rows
}

fn coupling_nodes(rotor: &Rotor) -> Vec<usize> {
    let mut c: Vec<usize> = rotor.couplings().iter().map(|c| c.node).collect();
    c.sort_unstable();
    c
}

/// Runs the response sweep and writes it.
#[allow(clippy::too_many_arguments)]
pub fn execute(
    rotor: &Rotor,
    torque: TorqueArg,
    order: f64,
    range: SpeedRange,
    only: Option<usize>,
    format: Format,
    svg: Option<&std::path::Path>,
    out: &mut impl Write,
) -> Result<(), CliError> {
    if let Some(n) = only {
        if n >= rotor.node_count() {
            return Err(CliError::BadInput(format!(
                "--node {n}: the rotor has nodes 0 to {}",
                rotor.node_count() - 1
            )));
        }
    }
    let speeds = range.slice(0, range.count);
    let excitation = TorqueExcitation {
        node: torque.node,
        amplitude: torque.amplitude,
        order,
    };
    let resp = torsional_response(rotor, &excitation, &speeds).map_err(|e| match e {
        TorsionalResponseError::InvalidInput(m) => CliError::BadInput(format!("--torque: {m}")),
        e @ TorsionalResponseError::Resonance(_) => CliError::BadInput(e.to_string()),
    })?;
    if let Some(path) = svg {
        let probe = only.unwrap_or(torque.node);
        let title = format!(
            "Torsional response of {} to {} N m at node {} (order {order})",
            rotor.name(),
            torque.amplitude,
            torque.node
        );
        super::svg::save(
            path,
            crate::plot::torsional_response::torsional_response_svg(&title, &resp, probe),
        )?;
    }
    write(rotor, &resp, only, format, out)
}

fn write(
    rotor: &Rotor,
    resp: &TorsionalResponse,
    only: Option<usize>,
    format: Format,
    out: &mut impl Write,
) -> Result<(), CliError> {
    let links = coupling_nodes(rotor);
    match format {
        Format::Json => {
            let mut j = JsonWriter::object(out)?;
            j.units(&[
                ("speed", "rad/s"),
                ("frequency", "rad/s"),
                ("amplitude", "N m"),
                ("twist", "rad"),
                ("phase", "deg"),
                ("torque", "N m"),
            ])?;
            j.field(
                "excitation",
                &serde_json::json!({
                    "node": resp.excitation.node,
                    "amplitude": resp.excitation.amplitude,
                    "order": resp.excitation.order,
                }),
            )?;
            j.begin_array("points")?;
            for p in &resp.points {
                let nodes = twists(rotor, &p.twist, only)
                    .into_iter()
                    .map(|(node, side, z)| {
                        let (twist, phase) = polar(z);
                        JsonTwist {
                            node,
                            side,
                            twist,
                            phase,
                        }
                    })
                    .collect();
                let elements = p
                    .element_torque
                    .iter()
                    .enumerate()
                    .map(|(element, &(a, b))| {
                        let ((ta, pa), (tb, pb)) = (polar(a), polar(b));
                        JsonElement {
                            element,
                            torque_start: ta,
                            phase_start: pa,
                            torque_end: tb,
                            phase_end: pb,
                        }
                    })
                    .collect();
                let couplings = links
                    .iter()
                    .zip(&p.coupling_torque)
                    .map(|(&node, &z)| {
                        let (torque, phase) = polar(z);
                        JsonCoupling {
                            node,
                            torque,
                            phase,
                        }
                    })
                    .collect();
                j.element(&JsonPoint {
                    speed: p.speed,
                    frequency: p.frequency,
                    nodes,
                    elements,
                    couplings,
                })?;
            }
            j.finish()?;
        }
        Format::Text | Format::Csv => {
            if format == Format::Text {
                writeln!(
                    out,
                    "torsional response of {} to {} N m at node {} (order {}): angle of twist",
                    rotor.name(),
                    resp.excitation.amplitude,
                    resp.excitation.node,
                    resp.excitation.order
                )?;
            }
            let t = Table::new(&TWIST_COLUMNS, format);
            t.header(out)?;
            for p in &resp.points {
                for (node, side, z) in twists(rotor, &p.twist, only) {
                    let (a, ph) = polar(z);
                    t.row(
                        out,
                        &[
                            p.speed.into(),
                            p.frequency.into(),
                            node.into(),
                            side.unwrap_or("").into(),
                            a.into(),
                            ph.into(),
                        ],
                    )?;
                }
            }
            writeln!(out)?;
            if format == Format::Text {
                writeln!(out, "shaft torque at the element ends")?;
            }
            let t = Table::new(&TORQUE_COLUMNS, format);
            t.header(out)?;
            for p in &resp.points {
                for (e, &(a, b)) in p.element_torque.iter().enumerate() {
                    let ((ta, pa), (tb, pb)) = (polar(a), polar(b));
                    t.row(
                        out,
                        &[
                            p.speed.into(),
                            e.into(),
                            ta.into(),
                            pa.into(),
                            tb.into(),
                            pb.into(),
                        ],
                    )?;
                }
            }
            if !links.is_empty() {
                writeln!(out)?;
                if format == Format::Text {
                    writeln!(out, "torque through the couplings")?;
                }
                let t = Table::new(&COUPLING_COLUMNS, format);
                t.header(out)?;
                for p in &resp.points {
                    for (&node, &z) in links.iter().zip(&p.coupling_torque) {
                        let (a, ph) = polar(z);
                        t.row(out, &[p.speed.into(), node.into(), a.into(), ph.into()])?;
                    }
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn torque_arguments_parse_or_say_why() {
        assert_eq!(
            parse_torque("3:150").unwrap(),
            TorqueArg {
                node: 3,
                amplitude: 150.0
            }
        );
        assert!(parse_torque("3").unwrap_err().contains("NODE:AMPLITUDE"));
        assert!(parse_torque("x:1").unwrap_err().contains("NODE"));
        assert!(parse_torque("1:0").unwrap_err().contains("non-zero"));
        assert!(parse_torque("1:nan").unwrap_err().contains("finite"));
        assert!(parse_torque("1:abc").unwrap_err().contains("AMPLITUDE"));
    }
}
