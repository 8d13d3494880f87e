//! The motion of the support nodes (pedestals) in a mode shape or an unbalance response.

use super::mode_shape::ModeShape;
use super::node::NodeResponse;
use super::orbit::Orbit;
use super::response::Response;
use crate::assembly::lumped;
use crate::model::Rotor;
use num_complex::Complex64;

/// The motion of one support node: real-plane amplitudes, `x = Re[X exp(i lambda t)]`.
#[derive(Debug, Clone, PartialEq)]
pub struct SupportMotion {
    /// Its index in [`Rotor::support_nodes`].
    pub support: usize,
    /// Its name.
    pub name: String,
    /// The shaft node of the bearing it carries (directly or through other support nodes).
    pub bearing_node: usize,
    /// Complex amplitude `X` \[m\] (or the mode's normalised units).
    pub x: Complex64,
    /// Complex amplitude `Y` \[m\] (or the mode's normalised units).
    pub y: Complex64,
}

impl SupportMotion {
    /// Its orbit.
    pub fn orbit(&self) -> Orbit {
        Orbit::from_xy(self.x, self.y)
    }
}

/// The motion of every support node of `rotor` given the shaft nodes' motion `nodes` at
/// whirl `lambda` [rad/s] and spin `spin` [rad/s]: each from the rows of its own DOFs (exact,
/// the same elimination the assembly does). Ordered by bearing, then from the top down.
pub fn support_motions(
    rotor: &Rotor,
    nodes: &[NodeResponse],
    lambda: f64,
    spin: f64,
) -> Vec<SupportMotion> {
    let mut out = Vec::new();
    for b in rotor.bearings().iter().filter(|b| b.support.is_some()) {
        let Some(n) = nodes.get(b.node) else { continue };
        let shaft = [n.x, n.y];
        for (s, [x, y]) in
            lumped::support_motion(rotor, b, Complex64::new(lambda, 0.0), spin, shaft)
        {
            out.push(SupportMotion {
                support: s,
                name: rotor.support_nodes()[s].name.clone(),
                bearing_node: b.node,
                x,
                y,
            });
        }
    }
    out
}

impl ModeShape {
    /// The motion of the rotor's support nodes in this mode, in the mode's normalisation.
    pub fn supports(&self, rotor: &Rotor) -> Vec<SupportMotion> {
        support_motions(rotor, &self.nodes, self.frequency, self.spin)
    }
}

impl Response {
    /// The motion of the rotor's support nodes in this response [m].
    pub fn supports(&self, rotor: &Rotor) -> Vec<SupportMotion> {
        support_motions(rotor, &self.nodes, self.speed, self.speed)
    }
}
