//! Rigid disks.

use super::error::{non_negative, InvalidValue};

/// A rigid disk at a node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disk {
    /// The node it sits at.
    pub node: usize,
    /// Mass `M` \[kg\].
    pub mass: f64,
    /// Diametral mass moment of inertia `Jd` [kg m^2].
    pub jd: f64,
    /// Polar mass moment of inertia `Ip` [kg m^2].
    pub ip: f64,
}

impl Disk {
    /// A disk of mass `mass` \[kg\] and inertias `jd`, `ip` [kg m^2] at node `node`.
    pub fn new(node: usize, mass: f64, jd: f64, ip: f64) -> Result<Self, InvalidValue> {
        Ok(Disk {
            node,
            mass: non_negative("mass", mass)?,
            jd: non_negative("Jd", jd)?,
            ip: non_negative("Ip", ip)?,
        })
    }
}
