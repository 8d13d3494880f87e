//! Results of a synchronous response: node amplitudes, orbits (THEORY.md section 6), and the
//! exact field inside elements.

mod interior;
mod node;
mod orbit;

pub use interior::{response_in_element, InteriorError};
pub use node::NodeResponse;
pub use orbit::{Orbit, Whirl};
