//! The damped torsional response of the shaft train to a harmonic torque at a node:
//! [`torsional_response`] (docs/theory.md section 11).

use crate::analyses::torsional_response::rod_response;
use crate::analyses::ResonanceError;
use crate::assembly::rod_chain::RodChain;
use crate::assembly::RodMotion;
use crate::kernels::rod;
use crate::model::Rotor;
use num_complex::Complex64;

/// A harmonic torque `amplitude cos(order speed t)` about the shaft axis at one node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorqueExcitation {
    /// The node it acts at (not a coupling node: which half it drives would be ambiguous).
    pub node: usize,
    /// Amplitude [N m], finite and not zero.
    pub amplitude: f64,
    /// Forcing frequency over spin speed [-], positive (1: once a revolution).
    pub order: f64,
}

/// Why a torsional response cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TorsionalResponseError {
    /// The excitation or the speeds make no sense for this rotor.
    #[error("{0}")]
    InvalidInput(String),
    /// An undamped resonance met exactly (or a free train forced at 0 rad/s).
    #[error(transparent)]
    Resonance(#[from] ResonanceError),
}

/// The steady response at one spin speed: complex amplitudes `X` of `Re(X e^{i w t})`, the
/// torque being `amplitude cos(w t)`, `w = order speed`.
#[derive(Debug, Clone, PartialEq)]
pub struct TorsionalResponsePoint {
    /// Spin speed [rad/s].
    pub speed: f64,
    /// Forcing frequency `order speed` [rad/s].
    pub frequency: f64,
    /// Angle of twist [rad] a node, `(left half, right half)` (equal but at couplings).
    pub twist: Vec<(Complex64, Complex64)>,
    /// Shaft torque [N m] of each element at its two ends `(start, end)`: `G J dtheta/dx`,
    /// positive where the twist grows along the train.
    pub element_torque: Vec<(Complex64, Complex64)>,
    /// Torque through each coupling [N m], by node: `(kt + i w ct) (theta_right -
    /// theta_left)`.
    pub coupling_torque: Vec<Complex64>,
}

/// The response over a speed sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct TorsionalResponse {
    /// The excitation.
    pub excitation: TorqueExcitation,
    /// One point a speed, in the order given.
    pub points: Vec<TorsionalResponsePoint>,
}

/// The steady torsional response of the train of `rotor` to `excitation` at every spin speed
/// of `speeds` [rad/s]: each shaft element an exact undamped rod of twist at the forcing
/// frequency, each coupling a spring `kt` and damper `ct`, each `[[torsional_support]]` its
/// spring and damper to ground (a rigid one holds the twist at zero), disks and hubs their
/// polar inertias. Exact: one complex tridiagonal solve a speed, no modal truncation.
pub fn torsional_response(
    rotor: &Rotor,
    excitation: &TorqueExcitation,
    speeds: &[f64],
) -> Result<TorsionalResponse, TorsionalResponseError> {
    let bad = |m: String| Err(TorsionalResponseError::InvalidInput(m));
    let e = excitation;
    if e.node >= rotor.node_count() {
        return bad(format!(
            "torque at node {}: the rotor has nodes 0 to {}",
            e.node,
            rotor.node_count() - 1
        ));
    }
    if rotor.couplings().iter().any(|c| c.node == e.node) {
        return bad(format!(
            "torque at node {}: a coupling sits there and which half the torque drives is ambiguous; apply it at a neighbouring node",
            e.node
        ));
    }
    if !(e.amplitude.is_finite() && e.amplitude != 0.0) {
        return bad(format!(
            "torque amplitude {}: it must be a finite non-zero number of N m",
            e.amplitude
        ));
    }
    if !(e.order.is_finite() && e.order > 0.0) {
        return bad(format!("order {}: it must be a positive number", e.order));
    }
    if let Some(s) = speeds.iter().find(|s| !(s.is_finite() && **s >= 0.0)) {
        return bad(format!(
            "speed {s}: speeds must be finite and not negative [rad/s]"
        ));
    }
    let chain = RodChain::new(rotor, RodMotion::Torsion);
    let dof = chain.node_dofs[e.node].0;
    let links: Vec<usize> = {
        let mut c: Vec<_> = rotor.couplings().iter().map(|c| c.node).collect();
        c.sort_unstable();
        c
    };
    let mut points = Vec::with_capacity(speeds.len());
    for &speed in speeds {
        let w = e.order * speed;
        let x = rod_response(&chain, dof, e.amplitude, w)?;
        let twist = chain.node_dofs.iter().map(|&(l, r)| (x[l], x[r])).collect();
        let element_torque = chain
            .sections
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let k = rod::k2_rod(s, w);
                let a = chain.element_dof(i);
                let (u0, u1) = (x[a], x[a + 1]);
                // End loads (-N(0), N(l)) = K (u0, u1).
                (-(u0 * k[0][0] + u1 * k[0][1]), u0 * k[1][0] + u1 * k[1][1])
            })
            .collect();
        let coupling_torque = links
            .iter()
            .map(|&node| {
                let c = rotor
                    .couplings()
                    .iter()
                    .find(|c| c.node == node)
                    .map_or((0.0, 0.0), |c| (c.stiffness, c.damping));
                let (l, r) = chain.node_dofs[node];
                Complex64::new(c.0, w * c.1) * (x[r] - x[l])
            })
            .collect();
        points.push(TorsionalResponsePoint {
            speed,
            frequency: w,
            twist,
            element_torque,
            coupling_torque,
        });
    }
    Ok(TorsionalResponse {
        excitation: *excitation,
        points,
    })
}
