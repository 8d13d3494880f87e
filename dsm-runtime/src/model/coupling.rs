//! Flexible couplings in the shaft train.

use super::error::{non_negative, positive, InvalidValue};

/// A flexible coupling at an interior node: the train is cut there into the end of the
/// element on the left and the start of the element on the right, joined by a torsional spring
/// and damper; each half carries its hub's lumped polar inertia and mass.
///
/// The torsional and axial analyses see the coupling (axially it is rigid: the two halves move
/// together); the lateral analyses do not: they treat the shaft as continuous through the node
/// and leave the hub masses out (give a `[[disk]]` for the lateral hub mass, without `Ip`, where
/// it matters).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coupling {
    /// The node it sits at (not an end node).
    pub node: usize,
    /// Torsional stiffness `kt` [N m/rad], > 0.
    pub stiffness: f64,
    /// Torsional damping `ct` [N m s/rad], >= 0 (the natural frequencies are undamped).
    pub damping: f64,
    /// Polar mass moment of inertia of the left hub [kg m^2].
    pub ip_left: f64,
    /// Polar mass moment of inertia of the right hub [kg m^2].
    pub ip_right: f64,
    /// Mass of the left hub \[kg\] (axial analyses).
    pub mass_left: f64,
    /// Mass of the right hub \[kg\] (axial analyses).
    pub mass_right: f64,
}

impl Coupling {
    /// A coupling at `node` of torsional stiffness `stiffness` [N m/rad] and damping `damping`
    /// [N m s/rad], with hub inertias `ip_left`, `ip_right` [kg m^2] and hub masses
    /// `mass_left`, `mass_right` \[kg\].
    pub fn new(
        node: usize,
        stiffness: f64,
        damping: f64,
        [ip_left, ip_right]: [f64; 2],
        [mass_left, mass_right]: [f64; 2],
    ) -> Result<Self, InvalidValue> {
        Ok(Coupling {
            node,
            stiffness: positive("stiffness", stiffness)?,
            damping: non_negative("damping", damping)?,
            ip_left: non_negative("ip_left", ip_left)?,
            ip_right: non_negative("ip_right", ip_right)?,
            mass_left: non_negative("mass_left", mass_left)?,
            mass_right: non_negative("mass_right", mass_right)?,
        })
    }
}

/// A torsional restraint of the shaft's twist at a node: rigid (the twist held at zero, as by a
/// locked brake or a test clamp), or a spring to ground. Lateral analyses ignore it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorsionalSupport {
    /// The node it holds (not a coupling node).
    pub node: usize,
    /// Stiffness to ground [N m/rad]; `None` for a rigid restraint.
    pub stiffness: Option<f64>,
    /// Damping to ground [N m s/rad], >= 0, in parallel with the spring (0 for a rigid
    /// restraint); the natural frequencies are undamped, the forced response uses it.
    pub damping: f64,
}

impl TorsionalSupport {
    /// A restraint at `node`: rigid for `None`, else a spring of `stiffness` [N m/rad] > 0.
    pub fn new(node: usize, stiffness: Option<f64>) -> Result<Self, InvalidValue> {
        Ok(TorsionalSupport {
            node,
            stiffness: stiffness.map(|k| positive("stiffness", k)).transpose()?,
            damping: 0.0,
        })
    }

    /// The same restraint with a damper of `damping` [N m s/rad] >= 0 in parallel with its
    /// spring; a damper on a rigid restraint does nothing and is refused.
    pub fn with_damping(self, damping: f64) -> Result<Self, InvalidValue> {
        let damping = non_negative("damping", damping)?;
        if self.stiffness.is_none() && damping > 0.0 {
            return Err(InvalidValue::new(
                "damping",
                damping,
                "a rigid torsional support (no stiffness) cannot have damping; give its stiffness",
            ));
        }
        Ok(TorsionalSupport { damping, ..self })
    }
}
