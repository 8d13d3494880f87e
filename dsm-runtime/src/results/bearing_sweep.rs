//! What a rotor's bearing at one node is at each of a list of spin speeds: its speed table
//! interpolated, or its model evaluated (`dsm bearing`).

use crate::model::{BearingCoefficients, BearingMass, Rotor};

/// A bearing's coefficients at one spin speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BearingPoint {
    /// The spin speed [rad/s].
    pub speed: f64,
    /// Stiffness [N/m] and damping [N s/m] (the sum of every bearing at the node).
    pub coefficients: BearingCoefficients,
    /// Mass coefficients [kg] (summed likewise).
    pub mass: BearingMass,
    /// A journal bearing's eccentricity ratio [-] (the first journal bearing at the node).
    pub eccentricity_ratio: Option<f64>,
    /// A journal bearing's attitude angle [rad].
    pub attitude_angle: Option<f64>,
}

/// The node has no bearing.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("node {node} has no bearing (bearings at nodes {at})")]
pub struct NoBearingAt {
    /// The node asked for.
    pub node: usize,
    /// The nodes that have one, comma-separated (`none` if none).
    pub at: String,
}

/// The bearing at `node` of `rotor` at each speed of `speeds` [rad/s].
pub fn bearing_at_speeds(
    rotor: &Rotor,
    node: usize,
    speeds: &[f64],
) -> Result<Vec<BearingPoint>, NoBearingAt> {
    let here: Vec<_> = rotor.bearings().iter().filter(|b| b.node == node).collect();
    if here.is_empty() {
        let mut at: Vec<usize> = rotor.bearings().iter().map(|b| b.node).collect();
        at.sort_unstable();
        at.dedup();
        let at = if at.is_empty() {
            "none".to_string()
        } else {
            at.iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        };
        return Err(NoBearingAt { node, at });
    }
    Ok(speeds
        .iter()
        .map(|&w| {
            let mut k = [0.0; 8];
            let mut m = [0.0; 4];
            let mut state = None;
            for b in &here {
                for (s, v) in k.iter_mut().zip(b.at(w).to_array()) {
                    *s += v;
                }
                for (s, v) in m.iter_mut().zip(b.mass_at(w).to_array()) {
                    *s += v;
                }
                state = state.or_else(|| b.journal_state(w));
            }
            BearingPoint {
                speed: w,
                coefficients: BearingCoefficients::from_array(k),
                mass: BearingMass::from_array(m),
                eccentricity_ratio: state.map(|s| s.eccentricity_ratio),
                attitude_angle: state.map(|s| s.attitude_angle),
            }
        })
        .collect())
}
