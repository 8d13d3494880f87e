//! `dsm-runtime`: exact rotordynamics by the dynamic stiffness method (Raffa & Vatta, 1996).
//!
//! # Use
//! Build a [`Rotor`] ([`Rotor::new`], [`RotorParts::build`] or `Rotor::from_file`; every
//! path checks it), call an entry point, read the result it returns. Units are SI; speeds,
//! whirl frequencies and eigenvalues are in rad/s.
//! - Unbalance response: [`unbalance_response`], [`Sweeper`] (many speeds, no allocation a
//!   point), [`sweep`], [`sweep_parallel`] -> [`Response`], [`ResponseSweep`].
//! - Undamped critical and whirl speeds, certified by the Wittrick-Williams count:
//!   [`critical_speeds`], [`whirl_speeds`], [`campbell`] -> [`CriticalSpeed`],
//!   [`WhirlSpeed`], [`CampbellDiagram`], each root with its [`ModeShape`].
//! - Undamped critical speed map (API 684): [`undamped_critical_speed_map`] for a
//!   [`UcsQuery`] -> [`UcsMap`]: forward critical speeds over a sweep of isotropic bearing
//!   stiffness, the bearings' own stiffness curves and their [`UcsIntersection`]s.
//! - Damped whirl: [`damped_eigenvalues`], [`first_damped_eigenvalues`], [`stability_map`],
//!   [`onset_speed`] -> [`DampedSolution`], [`StabilityMap`], [`OnsetSpeed`]; every eigenvalue
//!   with a certified growth accuracy and a [`Stability`], every map a
//!   [`StabilityVerdict`] over [`TrackedMode`]s; the search defaults are the constants
//!   [`DAMPED_FIRST_GUESS`], [`DAMPED_SEARCH_LIMIT`], [`DAMPED_PAD`], [`TRACK_MARGIN`].
//! - Damped Campbell diagrams and damped critical speeds: [`damped_campbell`]
//!   ([`damped_campbell_observed`] with a progress callback),
//!   [`damped_critical_speeds`] for a [`DampedCampbellQuery`] -> [`DampedCampbell`],
//!   [`DampedCriticalSpeed`]; damped mode shapes as orbits: [`DampedMode::orbits`].
//! - Amplification factors and separation margins (API 617, API 684) of every peak of the
//!   damped unbalance response: [`separation_margins`] -> [`SeparationAnalysis`] of
//!   [`ResonancePeak`]s.
//! - API 617 Level I stability screening: [`level1_screening`] for a [`Level1Query`] ->
//!   [`Level1Screening`] (log decrement against cross-coupled stiffness, `Q0`, the
//!   [`Level1Verdict`]); the anticipated cross-coupling [`anticipated_cross_coupling`] of
//!   [`CompressorStage`]s; analysis files (`io`): [`AnalysisFile`].
//!
//! Everything a user names is re-exported here, [`Complex64`] included.
//!
//! # Names
//! One rule for the variants of an entry point:
//! - the plain name does the common case (`unbalance_response`, `critical_speeds`);
//! - `_with` takes how to compute it, the matrix [`Form`], as one more argument
//!   (`unbalance_response_with`, `Sweeper::with_form`);
//! - which roots to find is the query argument, never the name: a [`CriticalQuery`] (a range),
//!   narrowed to one sense of whirl by [`CriticalQuery::direction`] (a [`RootQuery`]);
//! - `_parallel` runs on rayon's thread pool with the serial answer, `_observed` also calls a
//!   progress callback, `first_` asks for the lowest `n`.
//!
//! # Layout
//! The runtime reads bottom-up: a module imports only from its own floor or lower, and no two
//! files import each other.
//! 1. [`model`]: what the engineer draws (rotor, shaft elements, materials, beam theories,
//!    disks, bearings, supports, unbalances, the rotor file).
//! 2. [`kernels`]: the generated exact element matrices.
//! 3. `assembly`: the block-tridiagonal global matrix, the element tables, the matrix forms
//!    (complex, real-plane and circular), the unbalance loads.
//! 4. `linalg`: every hand-written factorisation and solve, `LDL^H` inertia, null vectors.
//! 5. `roots`: bracketing, the Wittrick-Williams count, clamped-clamped counts, root checks,
//!    subdivision next to element poles.
//! 6. [`analyses`]: the computations; they return crate-internal raw answers (roots with
//!    their null vectors, DOF solutions, eigenvalues).
//! 7. [`results`]: every public result type and the entry points, which run an analysis and
//!    package its answer into a result that knows its derived quantities (mode shapes,
//!    orbits, whirl classes, node amplitudes).
//!
//!
//! Beside the floors, [`fe`] is a consistent Timoshenko finite-element model of the same rotors
//! (it uses only the model): the damped analysis uses a coarse one to predict eigenvalues, and
//! it shows how finite elements converge to the exact elements as the mesh is refined. The
//! arbitrary-precision references the tests certify against are the workspace crate
//! `dsm-reference`, a dev-dependency only.
//!
//! # Cargo features
//! Both are on by default; a library user who needs neither builds with
//! `default-features = false` and keeps every analysis.
//! - `parallel` (rayon): [`sweep_parallel`] and [`campbell()`] spread their points over
//!   rayon's thread pool. Without it they run on the calling thread, with the same results to
//!   the bit.
//! - `io` (serde, toml): rotor files (`docs/rotor-file.md`): `Rotor::from_file`,
//!   `Rotor::from_toml_str`, `Rotor::to_toml_string` and `RotorFileError`; analysis files (`docs/analysis.md`):
//!   `AnalysisFile::from_file` and `AnalysisFileError`. Without it, rotors
//!   are built in code ([`Rotor::new`], [`RotorParts::build`]).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod analyses;
pub(crate) mod assembly;
pub mod fe;
pub mod kernels;
pub(crate) mod linalg;
pub mod model;
pub mod results;
pub(crate) mod roots;

pub use analyses::damped::{
    DampedError, DampedRegion, Stability, CERTIFY_FLOOR, CERTIFY_START, DAMPED_FIRST_GUESS,
    DAMPED_PAD, DAMPED_RETRY_PADS, DAMPED_SEARCH_LIMIT, TRACK_MARGIN,
};
pub use analyses::ucs::{StiffnessDirection, UcsError};
pub use analyses::StaticError;
pub use analyses::{
    undamped, CriticalError, CriticalQuery, Direction, Level1Error, RootQuery, MAX_ROOTS, MAX_SPEED,
};
pub use analyses::{Dof, FrfError};
pub use analyses::{ResonanceError, RodModesError, RodQuery, ROD_MAX_FREQUENCY};
pub use analyses::{ResponseError, MAX_BACKWARD_ERROR, MAX_CONDITION};
pub use assembly::{AssemblyError, BlockTridiagonal, Form, GlobalMatrix, RodMotion};
pub use linalg::{Inertia, InertiaError, LdlSummary, LuError};
pub use model::*;
pub use num_complex::Complex64;
pub use results::*;
pub use roots::clamped_count::CountError;

/// The workspace README, compiled so that its Rust example is a doctest (it reads a rotor
/// file, so it needs the `io` feature).
#[cfg(feature = "io")]
#[doc = include_str!("../../README.md")]
#[allow(dead_code)]
mod readme {}
