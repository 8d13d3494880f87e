//! Floor 7, results: every public result type and the entry points a user calls. Each entry
//! point runs an analysis and packages its raw answer into a result that knows its derived
//! quantities (node amplitudes, orbits (docs/theory.md section 6), mode shapes, whirl
//! classes, the exact field inside elements). Uses every floor below.

mod bearing_sweep;
mod campbell;
mod critical;
mod damped;
mod damped_campbell;
mod damped_orbits;
mod frf;
mod interior;
#[cfg(feature = "io")]
mod lateral;
mod level1;
mod mode_shape;
mod node;
mod orbit;
mod response;
mod response_peak;
mod separation;
mod stability;
mod static_deflection;
mod support_motion;
mod torsional;
mod torsional_response;
mod ucs;

pub use bearing_sweep::{bearing_at_speeds, BearingPoint, NoBearingAt};
pub use campbell::{campbell, campbell_observed, CampbellDiagram};
pub use critical::{critical_speeds, whirl_speeds, CriticalSpeed, WhirlSpeed};
pub use damped::{
    damped_eigenvalues, first_damped_eigenvalues, DampedEigenvalue, DampedMode, DampedSolution,
};
pub use damped_campbell::{
    damped_campbell, damped_campbell_observed, damped_critical_speeds, DampedCampbell,
    DampedCampbellQuery, DampedCriticalSpeed,
};
pub use damped_orbits::{DampedOrbits, OrbitStation, WhirlChange, STILL_ORBIT};
pub use frf::{frequency_response, FrfPoint, FrfQuery};
pub use interior::{field_in_element, response_in_element, InteriorError};
#[cfg(feature = "io")]
pub use lateral::{
    lateral_analysis, lateral_analysis_observed, lateral_sweeps, CaseResponse, LateralAnalysis,
    LateralError, LateralQuery, LEVEL1_POINTS, MODE_SHAPE_LIMIT, RESPONSE_LIMIT, RESPONSE_POINTS,
    UCS_DECADES, UCS_MODES, UCS_POINTS,
};
pub use level1::{
    anticipated_cross_coupling, cross_coupled_rotor, level1_screening, level1_screening_observed,
    Level1Point, Level1Query, Level1Reason, Level1Screening, Level1Verdict, LEVEL1_CHART_RATIO,
    LEVEL1_MIN_LOG_DECREMENT, LEVEL1_MIN_RATIO,
};
pub use mode_shape::{ModeShape, ShapePoint, WhirlClass};
pub use node::NodeResponse;
pub use orbit::{Orbit, Whirl};
pub use response::{
    sweep, sweep_parallel, sweep_parallel_observed, unbalance_response, unbalance_response_with,
    Response, ResponseSweep, SweepPoint, Sweeper,
};
pub use response_peak::{response_peak, ResponsePeak};
pub use separation::{
    api617_required_margin, separation_margins, separation_margins_observed, AfSource, NoHalfPower,
    OperatingRange, Placement, ResonancePeak, SeparationAnalysis, SeparationError,
};
pub use stability::{
    onset_speed, stability_map, DampedEigenvalueAt, Onset, OnsetSpeed, StabilityMap,
    StabilityPoint, StabilityVerdict, TrackedMode,
};
pub use static_deflection::{
    static_deflection, Reaction, ReactionKind, StaticDeflection, StaticNode, StaticQuery,
    StaticStation, STANDARD_GRAVITY,
};
pub use support_motion::{support_motions, SupportMotion};
pub use torsional::{
    axial_modes, torsional_modes, OrderCrossing, TrainMode, TrainModes, TrainStation, TRAIN_SAMPLES,
};
pub use torsional_response::{
    torsional_response, TorqueExcitation, TorsionalResponse, TorsionalResponseError,
    TorsionalResponsePoint,
};
pub use ucs::{
    undamped_critical_speed_map, undamped_critical_speed_map_observed, BearingCurve,
    UcsIntersection, UcsMap, UcsPoint, UcsQuery,
};
