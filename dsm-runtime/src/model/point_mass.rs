//! Point masses: a lumped translational mass at a shaft node, possibly different in x and y.

use super::error::{positive, InvalidValue};

/// A point mass at a node: translational inertia only (no rotary inertia, no gyroscopic
/// term), `mass_x` on the `X` displacement and `mass_y` on `Y`. With `mass_x != mass_y` it
/// breaks the rotor's axial symmetry as an anisotropic bearing does, and the rotor is analysed
/// in the real-plane form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMass {
    /// The node it sits at.
    pub node: usize,
    /// Mass acting in `x` \[kg\].
    pub mass_x: f64,
    /// Mass acting in `y` \[kg\].
    pub mass_y: f64,
}

impl PointMass {
    /// A point mass of `mass` \[kg\] in both directions at node `node`.
    pub fn new(node: usize, mass: f64) -> Result<Self, InvalidValue> {
        positive("mass", mass)?;
        Ok(PointMass {
            node,
            mass_x: mass,
            mass_y: mass,
        })
    }

    /// A point mass of `mass_x` \[kg\] in `x` and `mass_y` \[kg\] in `y` at node `node`.
    pub fn anisotropic(node: usize, mass_x: f64, mass_y: f64) -> Result<Self, InvalidValue> {
        Ok(PointMass {
            node,
            mass_x: positive("mass_x", mass_x)?,
            mass_y: positive("mass_y", mass_y)?,
        })
    }

    /// Whether it is the same in `x` and `y` (keeps the complex form).
    pub fn is_isotropic(&self) -> bool {
        self.mass_x == self.mass_y
    }
}
