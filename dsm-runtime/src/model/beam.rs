//! Beam theories of a shaft element.

use std::fmt;
use std::str::FromStr;

/// Which terms of the rotating Timoshenko beam an element keeps (docs/theory.md section 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum BeamTheory {
    /// Bending only: no shear deformation, no rotary or gyroscopic inertia.
    EulerBernoulli,
    /// Shear deformation, no rotary or gyroscopic inertia.
    Shear,
    /// Rotary and gyroscopic inertia, no shear deformation.
    Rayleigh,
    /// Shear deformation, rotary and gyroscopic inertia.
    #[default]
    Timoshenko,
}

impl BeamTheory {
    /// All four theories, in order of increasing completeness.
    pub const ALL: [BeamTheory; 4] = [
        BeamTheory::EulerBernoulli,
        BeamTheory::Shear,
        BeamTheory::Rayleigh,
        BeamTheory::Timoshenko,
    ];

    /// The name used in rotor files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            BeamTheory::EulerBernoulli => "euler-bernoulli",
            BeamTheory::Shear => "shear",
            BeamTheory::Rayleigh => "rayleigh",
            BeamTheory::Timoshenko => "timoshenko",
        }
    }

    /// Whether shear deformation is modelled.
    pub fn has_shear(self) -> bool {
        matches!(self, BeamTheory::Shear | BeamTheory::Timoshenko)
    }

    /// Whether rotary and gyroscopic inertia are modelled.
    pub fn has_rotary_inertia(self) -> bool {
        matches!(self, BeamTheory::Rayleigh | BeamTheory::Timoshenko)
    }
}

impl fmt::Display for BeamTheory {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The error for a beam theory name that is not one of the four.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown beam theory `{0}` (expected euler-bernoulli, shear, rayleigh or timoshenko)")]
pub struct UnknownBeamTheory(pub String);

impl FromStr for BeamTheory {
    type Err = UnknownBeamTheory;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "euler-bernoulli" | "euler" | "eb" => Ok(BeamTheory::EulerBernoulli),
            "shear" => Ok(BeamTheory::Shear),
            "rayleigh" => Ok(BeamTheory::Rayleigh),
            "timoshenko" => Ok(BeamTheory::Timoshenko),
            other => Err(UnknownBeamTheory(other.to_string())),
        }
    }
}
