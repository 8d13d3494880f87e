//! Unbalance excitation.

use super::error::{finite, non_negative, InvalidValue};

/// A rotating unbalance at a node: the force `me omega^2` turns with the shaft.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unbalance {
    /// The node it acts at.
    pub node: usize,
    /// Mass times eccentricity `me` [kg m].
    pub me: f64,
    /// Angular position at `t = 0` \[rad\].
    pub phase: f64,
}

impl Unbalance {
    /// An unbalance `me` [kg m] at angle `phase` \[rad\] on node `node`.
    pub fn new(node: usize, me: f64, phase: f64) -> Result<Self, InvalidValue> {
        Ok(Unbalance {
            node,
            me: non_negative("me", me)?,
            phase: finite("phase", phase)?,
        })
    }
}
