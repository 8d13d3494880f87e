//! A consistent Timoshenko finite-element model of a [`Rotor`](crate::model::Rotor): the
//! Nelson (1980) element with interdependent interpolation, dense `nalgebra` matrices.
//!
//! Two uses: the damped solver's predictor (`analyses::damped`) takes the eigenvalues of a
//! coarse FE model as the first guesses it polishes on the exact stiffness, and `dsm paper`
//! prints FE columns beside the exact values to show the mesh convergence of finite elements
//! towards the exact elements. It shares no formula with the dynamic stiffness kernels, so the
//! tests also use it as an independent check: the FE results converge to the exact ones as the
//! mesh is refined.
//! Conventions are docs/theory.md's: complex form `(Z, Psi)` per node with
//! `K(lambda, omega) = K - lambda^2 M + lambda omega G`, real-plane form `(X, a, Y, b)`.

mod assembly;
mod critical;
mod damped;
mod element;
mod error;
mod mesh;
mod pencil;
mod response;
mod static_deflection;
mod torque;
mod whirl;

pub use assembly::{ComplexForm, FeModel, RealPlaneForm};
pub use critical::{critical_speeds, critical_speeds_real_plane, ClassifiedCriticalSpeed, Whirl};
pub use damped::damped_eigenvalues;
pub use element::{shape_functions, Matrix4, NelsonElement};
pub use error::FeError;
pub use mesh::Mesh;
pub use response::{unbalance_response, unbalance_response_complex, NodeResponse};
pub use static_deflection::static_deflection;
pub use torque::torque_stiffness;
pub use whirl::{whirl_speeds, whirl_speeds_real_plane, ClassifiedWhirlSpeed, WhirlSpeeds};
