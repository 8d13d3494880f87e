//! Support nodes (pedestals, bearing housings, foundation masses): lumped masses between a
//! bearing and ground.

use super::bearing::{Bearing, BearingCoefficients, BearingLaw};
use super::error::{positive, InvalidValue};

/// A support node: a lumped mass with two translational DOFs (`x`, `y`), carried by exactly
/// one bearing ([`Bearing::support`]) or by exactly one support node above it, and connected
/// by its own springs and dampers ([`SupportNode::law`]) to ground or to the support node
/// [`SupportNode::below`]. Its dynamic stiffness is `K - lambda^2 M + i lambda C`, exact at
/// every whirl `lambda`; the assembly eliminates its DOFs exactly (docs/theory.md, section
/// "Point masses and support nodes").
#[derive(Debug, Clone, PartialEq)]
pub struct SupportNode {
    /// The name bearings and other support nodes refer to it by.
    pub name: String,
    /// Mass acting in `x` \[kg\].
    pub mass_x: f64,
    /// Mass acting in `y` \[kg\].
    pub mass_y: f64,
    /// Its connection downwards, stiffness [N/m] and damping [N s/m] between its motion and
    /// the motion of [`Self::below`] (ground when `None`), as a function of spin speed.
    pub law: BearingLaw,
    /// The index (in [`crate::Rotor::support_nodes`]) of the support node it stands on;
    /// `None`: ground.
    pub below: Option<usize>,
}

impl SupportNode {
    /// A support node `name` of mass `mass_x`, `mass_y` \[kg\] on springs and dampers `law`
    /// to ground (or, with [`Self::on`], to another support node).
    pub fn new(
        name: impl Into<String>,
        mass_x: f64,
        mass_y: f64,
        law: BearingLaw,
    ) -> Result<Self, InvalidValue> {
        positive("mass_x", mass_x)?;
        positive("mass_y", mass_y)?;
        // The law's values are checked as a bearing's are.
        let checked = match law {
            BearingLaw::Constant(c) => Bearing::constant(0, c)?.law,
            BearingLaw::Table {
                speeds,
                coefficients,
                interpolation,
                extrapolation,
            } => Bearing::table_with(0, speeds, coefficients, interpolation, extrapolation)?.law,
            // A fluid film under a pedestal is not a support's connection; the reader offers
            // only coefficients here.
            BearingLaw::ShortJournal(_) => {
                return Err(InvalidValue::new(
                    "model",
                    f64::NAN,
                    "a support node connects by coefficients, not by a bearing model",
                ))
            }
        };
        Ok(SupportNode {
            name: name.into(),
            mass_x,
            mass_y,
            law: checked,
            below: None,
        })
    }

    /// The same support node standing on support node `below` instead of ground.
    pub fn on(mut self, below: usize) -> Self {
        self.below = Some(below);
        self
    }

    /// Its connection's coefficients at spin `omega` [rad/s].
    pub fn at(&self, omega: f64) -> BearingCoefficients {
        self.law.at(omega)
    }

    /// Whether it keeps the 4x4 complex form at every speed: equal masses and isotropic
    /// coefficients.
    pub fn is_isotropic(&self) -> bool {
        self.mass_x == self.mass_y
            && match &self.law {
                BearingLaw::Constant(c) => c.is_isotropic(),
                BearingLaw::Table { coefficients, .. } => {
                    coefficients.iter().all(|c| c.is_isotropic())
                }
                BearingLaw::ShortJournal(_) => false,
            }
    }
}
