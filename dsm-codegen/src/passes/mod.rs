//! The passes, in pipeline order: [`theory`] and [`whirl`] specialisation, [`entire`]
//! function form, [`scaling`] (large arguments), [`series`] (small arguments), [`factor`]
//! (common factors out of sums), [`speed_polynomial`] (synchronous invariants by powers of
//! the speed), [`prologue`] (element constants out of the per-point
//! kernels), [`cse`].

pub mod cse;
pub mod entire;
pub mod factor;
pub mod prologue;
pub mod scaling;
pub mod series;
pub mod speed_polynomial;
pub mod theory;
pub mod whirl;
