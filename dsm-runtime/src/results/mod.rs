//! Results: node amplitudes, orbits (docs/theory.md section 6), the exact field inside elements,
//! and mode shapes.

mod interior;
mod mode_shape;
mod node;
mod orbit;

pub use interior::{field_in_element, response_in_element, InteriorError};
pub use mode_shape::{ModeShape, ShapePoint, WhirlClass};
pub use node::NodeResponse;
pub use orbit::{Orbit, Whirl};
