//! Independent reference models, used to check the dynamic stiffness method against
//! methods that share none of its formulas.

pub mod fe;
