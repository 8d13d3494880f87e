//! Floor 1, the model: what a rotor engineer draws, in SI units. Imports nothing of the
//! runtime.

#[cfg(feature = "io")]
mod analysis_file;
mod beam;
mod bearing;
mod bearing_coefficients;
mod compressor_stage;
mod coupling;
mod disk;
mod error;
mod interpolation;
mod journal;
mod material;
mod point_mass;
mod rigid_reactions;
mod rotor;
#[cfg(feature = "io")]
mod rotor_file;
mod shaft_element;
mod support;
mod support_node;
mod thrust_bearing;
mod unbalance;

#[cfg(feature = "io")]
pub use analysis_file::{AnalysisFile, AnalysisFileError, OperatingSpeeds, UnbalanceCase};
pub use beam::{BeamTheory, UnknownBeamTheory};
pub use bearing::{Bearing, BearingCoefficients, BearingLaw, BearingMass, BearingMassLaw};
pub use compressor_stage::{CompressorStage, CENTRIFUGAL_B};
pub use coupling::{Coupling, TorsionalSupport};
pub use disk::Disk;
pub use error::InvalidValue;
pub use interpolation::{Extrapolation, Interpolation, UnknownInterpolation};
pub use journal::{JournalLoad, JournalState, ShortJournal, MAX_ECCENTRICITY_RATIO};
pub use material::Material;
pub use point_mass::PointMass;
pub use rotor::{Rotor, RotorError, RotorParts};
#[cfg(feature = "io")]
pub use rotor_file::RotorFileError;
pub use shaft_element::{cowper_kappa, ShaftElement};
pub use support::{Support, SupportKind};
pub use support_node::SupportNode;
pub use thrust_bearing::ThrustBearing;
pub use unbalance::Unbalance;
