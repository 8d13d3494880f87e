//! Frequency response functions between two degrees of freedom of a spinning rotor
//! ([`frequency_response`]): receptance, mobility and accelerance.

use crate::analyses::frf::{receptances, Dof, FrfError};
use crate::model::Rotor;
use num_complex::Complex64;

/// What to compute: the spin, where the harmonic load goes in and where the motion is read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrfQuery {
    /// Spin speed `omega` [rad/s] (the bearings' coefficients are taken there).
    pub spin: f64,
    /// The loaded node and DOF (a force for `x`, `y`, a moment for the slopes).
    pub input: (usize, Dof),
    /// The observed node and DOF.
    pub output: (usize, Dof),
}

/// One point of a frequency response function.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrfPoint {
    /// Excitation (whirl) frequency `lambda` [rad/s].
    pub frequency: f64,
    /// Receptance `H = Q_out / F_in` [m/N] (rad/N, m/(N m) or rad/(N m) for slopes): the
    /// output is `Re[H F e^{i lambda t}]` for an input `Re[F e^{i lambda t}]`.
    pub receptance: Complex64,
}

impl FrfPoint {
    /// Mobility `i lambda H` [m/(N s)].
    pub fn mobility(&self) -> Complex64 {
        Complex64::new(0.0, self.frequency) * self.receptance
    }

    /// Accelerance `-lambda^2 H` [m/(N s^2)].
    pub fn accelerance(&self) -> Complex64 {
        -self.frequency * self.frequency * self.receptance
    }
}

/// The receptance between `query.input` and `query.output` at every excitation frequency of
/// `frequencies` [rad/s] (each `>= 0`) with the rotor spinning at `query.spin` [rad/s]. Exact
/// (dynamic stiffness elements, no mesh), any bearings; a point at a whirl speed of an
/// undamped rotor is [`FrfError::Singular`].
pub fn frequency_response(
    rotor: &Rotor,
    query: &FrfQuery,
    frequencies: &[f64],
) -> Result<Vec<FrfPoint>, FrfError> {
    let last = rotor.node_count().saturating_sub(1);
    if query.output.0 > last {
        return Err(FrfError::NodeOutOfRange {
            what: "output",
            node: query.output.0,
            last,
        });
    }
    let at = 4 * query.output.0 + query.output.1.local();
    let mut out = Vec::with_capacity(frequencies.len());
    receptances(rotor, query.spin, query.input, frequencies, |i, q| {
        out.push(FrfPoint {
            frequency: frequencies[i],
            receptance: q[at],
        })
    })?;
    Ok(out)
}
