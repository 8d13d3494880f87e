//! Thrust bearings: the axial restraints of the shaft train.

use super::error::{non_negative, positive, InvalidValue};

/// A thrust bearing at a node: an axial spring and damper from the shaft to ground, or a rigid
/// axial restraint (the axial displacement held at zero). Only the axial analyses see it; the
/// axial natural frequencies are undamped, so its damping is carried for the record and for
/// damped axial analyses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThrustBearing {
    /// The node it holds.
    pub node: usize,
    /// Axial stiffness to ground [N/m]; `None` for a rigid axial restraint.
    pub stiffness: Option<f64>,
    /// Axial damping [N s/m], >= 0 (0 for a rigid restraint).
    pub damping: f64,
}

impl ThrustBearing {
    /// A thrust bearing at `node`: rigid for `stiffness = None`, else a spring of `stiffness`
    /// [N/m] > 0 with a damper of `damping` [N s/m] >= 0 in parallel. A damper on a rigid
    /// restraint does nothing and is refused.
    pub fn new(node: usize, stiffness: Option<f64>, damping: f64) -> Result<Self, InvalidValue> {
        let stiffness = stiffness.map(|k| positive("stiffness", k)).transpose()?;
        let damping = non_negative("damping", damping)?;
        if stiffness.is_none() && damping > 0.0 {
            return Err(InvalidValue::new(
                "damping",
                damping,
                "a rigid thrust bearing (no stiffness) cannot have damping; give its stiffness",
            ));
        }
        Ok(ThrustBearing {
            node,
            stiffness,
            damping,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_values_are_refused() {
        assert!(ThrustBearing::new(0, Some(0.0), 0.0).is_err());
        assert!(ThrustBearing::new(0, Some(f64::NAN), 0.0).is_err());
        assert!(ThrustBearing::new(0, Some(1e8), -1.0).is_err());
        assert_eq!(
            ThrustBearing::new(0, None, 5.0).unwrap_err().field,
            "damping"
        );
        assert!(ThrustBearing::new(0, None, 0.0).is_ok());
        assert!(ThrustBearing::new(0, Some(1e8), 1e3).is_ok());
    }
}
