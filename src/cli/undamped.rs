//! The undamped problem of a rotor with damped or skew-coupled bearings, as `dsm critical`,
//! `modes`, `whirl` and `campbell` solve it: the direct stiffnesses `kxx`, `kyy` (and a
//! symmetric `kxy = kyx`, which keeps the problem conservative) with every damping
//! coefficient dropped, and on a rotor with any skew coupling (`kxy != kyx`) the
//! cross-coupled stiffnesses `kxy`, `kyx` dropped as well.

use super::error::CliError;
use super::output::Format;
use dsm_runtime::{BearingCoefficients, BearingLaw, Rotor};
use std::io::Write;

/// What was dropped from the rotor, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct Dropped {
    /// Bearing damping `cxx`, `cxy`, `cyx`, `cyy` was dropped.
    pub damping: bool,
    /// Cross-coupled stiffness `kxy`, `kyx` was dropped (some bearing had `kxy != kyx`).
    pub cross_coupling: bool,
    /// The nodes of the bearings changed, ascending.
    pub nodes: Vec<usize>,
}

impl Dropped {
    /// The note the commands print (text: after `note: `; JSON: the `"note"` field).
    pub fn note(&self) -> String {
        let what = match (self.damping, self.cross_coupling) {
            (true, true) => {
                "bearing damping (cxx, cxy, cyx, cyy) and cross-coupled stiffness (kxy, kyx)"
            }
            (true, false) => "bearing damping (cxx, cxy, cyx, cyy)",
            _ => "cross-coupled stiffness (kxy, kyx)",
        };
        let nodes: Vec<String> = self.nodes.iter().map(|n| n.to_string()).collect();
        format!(
            "the undamped problem: {what} dropped at the bearing{} at node{} {}; \
             `dsm damped` and `dsm stability` solve the damped problem",
            if self.nodes.len() == 1 { "" } else { "s" },
            if self.nodes.len() == 1 { "" } else { "s" },
            nodes.join(", ")
        )
    }

    /// The note as the text line (stdout), a JSON field (written by the caller) or, for CSV,
    /// a line on stderr, so that the CSV stays a table.
    pub fn write_text(&self, format: Format, out: &mut impl Write) -> Result<(), CliError> {
        match format {
            Format::Text => writeln!(out, "note: {}", self.note())?,
            Format::Csv => eprintln!("note: {}", self.note()),
            Format::Json => {}
        }
        Ok(())
    }
}

fn skew(c: &BearingCoefficients) -> bool {
    c.kxy != c.kyx
}

fn damped(c: &BearingCoefficients) -> bool {
    c.cxx != 0.0 || c.cxy != 0.0 || c.cyx != 0.0 || c.cyy != 0.0
}

fn all(law: &BearingLaw) -> std::borrow::Cow<'_, [BearingCoefficients]> {
    match law {
        BearingLaw::Constant(c) => std::borrow::Cow::Borrowed(std::slice::from_ref(c)),
        BearingLaw::Table { coefficients, .. } => std::borrow::Cow::Borrowed(coefficients),
        // Damped and cross-coupled at every speed: one speed says so.
        BearingLaw::ShortJournal(j) => std::borrow::Cow::Owned(vec![j.state(0.0).coefficients]),
    }
}

/// The undamped problem of `rotor` and what was dropped from it (`None`: nothing, the rotor
/// is its own undamped problem).
pub fn problem(rotor: &Rotor) -> Result<(Rotor, Option<Dropped>), CliError> {
    let any_skew = rotor
        .bearings()
        .iter()
        .map(|b| &b.law)
        .chain(rotor.support_nodes().iter().map(|s| &s.law))
        .any(|law| all(law).iter().any(skew));
    let mut dropped = Dropped {
        damping: false,
        cross_coupling: false,
        nodes: Vec::new(),
    };
    let mut parts = rotor.clone().into_parts();
    // Support nodes under a bearing are reported at that bearing's node.
    let mut laws: Vec<(usize, &mut BearingLaw)> = Vec::new();
    let mut under = vec![usize::MAX; parts.support_nodes.len()];
    for (i, b) in rotor.bearings().iter().enumerate() {
        for s in rotor.support_chain(i) {
            under[s] = b.node;
        }
    }
    for b in &mut parts.bearings {
        laws.push((b.node, &mut b.law));
    }
    for (s, n) in parts.support_nodes.iter_mut().enumerate() {
        laws.push((under[s], &mut n.law));
    }
    for (node, law) in laws {
        let changed_damping = all(law).iter().any(damped);
        let changed_coupling = any_skew && all(law).iter().any(|c| c.kxy != 0.0 || c.kyx != 0.0);
        if !(changed_damping || changed_coupling) {
            continue;
        }
        dropped.damping |= changed_damping;
        dropped.cross_coupling |= changed_coupling;
        dropped.nodes.push(node);
        let strip = |c: &BearingCoefficients| BearingCoefficients {
            cxx: 0.0,
            cxy: 0.0,
            cyx: 0.0,
            cyy: 0.0,
            kxy: if any_skew { 0.0 } else { c.kxy },
            kyx: if any_skew { 0.0 } else { c.kyx },
            ..*c
        };
        match law {
            BearingLaw::Constant(c) => *c = strip(c),
            BearingLaw::Table { coefficients, .. } => {
                for c in coefficients.iter_mut() {
                    *c = strip(c);
                }
            }
            BearingLaw::ShortJournal(j) => {
                for z in &mut j.zeroed[4..] {
                    *z = true;
                }
                if any_skew {
                    j.zeroed[1] = true;
                    j.zeroed[2] = true;
                }
            }
        }
    }
    if dropped.nodes.is_empty() {
        return Ok((rotor.clone(), None));
    }
    dropped.nodes.sort_unstable();
    dropped.nodes.dedup();
    let r = parts
        .build()
        .map_err(|e| CliError::Failed(format!("the undamped problem: {e}")))?;
    Ok((r, Some(dropped)))
}
