//! Frequency response functions of a spinning rotor: the receptance `H = Q_out / F_in` between
//! two degrees of freedom for a harmonic load at a whirl frequency `lambda` that need not be the
//! spin (`lambda != omega`). Each point solves the exact real-plane system
//! `K(lambda, omega) q = e_in` (docs/theory.md sections 4 and 5: any bearings, their
//! coefficients taken at the spin) and reads `q` at the output DOF.

use crate::assembly::{assemble_plane_cached, AssemblyError, BlockTridiagonal, ElementCache};
use crate::linalg::band_lu::{BandLu, LuError};
use crate::linalg::norms::norm;
use crate::model::{Rotor, RotorError};
use num_complex::Complex64;

/// A degree of freedom of a node, as the real-plane form orders them `(X, a, Y, b)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dof {
    /// Displacement `x` \[m\] (force `Fx` \[N\]).
    X,
    /// Displacement `y` \[m\] (force `Fy` \[N\]).
    Y,
    /// Slope `a = dx/ds` \[rad\] (its conjugate moment [N m]).
    SlopeX,
    /// Slope `b = dy/ds` \[rad\] (its conjugate moment [N m]).
    SlopeY,
}

impl Dof {
    /// The index in the node's `(X, a, Y, b)`.
    pub fn local(self) -> usize {
        match self {
            Dof::X => 0,
            Dof::SlopeX => 1,
            Dof::Y => 2,
            Dof::SlopeY => 3,
        }
    }

    /// `x`, `y`, `rx` (slope a) or `ry` (slope b), as on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Dof::X => "x",
            Dof::Y => "y",
            Dof::SlopeX => "rx",
            Dof::SlopeY => "ry",
        }
    }
}

/// Why a frequency response could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrfError {
    /// The rotor is inconsistent.
    #[error(transparent)]
    Rotor(#[from] RotorError),
    /// A node beyond the last one.
    #[error("{what} node {node} is out of range (the rotor has nodes 0 to {last})")]
    NodeOutOfRange {
        /// `input` or `output`.
        what: &'static str,
        /// The node given.
        node: usize,
        /// The last node.
        last: usize,
    },
    /// The input DOF is held by a rigid support: no load there moves the rotor.
    #[error("input node {node} {dof} is held by a rigid support; load a free degree of freedom")]
    HeldInput {
        /// The node.
        node: usize,
        /// The DOF's name.
        dof: &'static str,
    },
    /// A frequency or the spin is negative or not finite.
    #[error("{what} {value} rad/s must be a finite number >= 0")]
    BadSpeed {
        /// `frequency` or `spin`.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// The global matrix could not be assembled.
    #[error("at {frequency} rad/s: {source}")]
    Assembly {
        /// Whirl frequency [rad/s].
        frequency: f64,
        /// The cause.
        source: AssemblyError,
    },
    /// The dynamic stiffness is singular: an undamped rotor excited at a whirl speed.
    #[error("at {frequency} rad/s the dynamic stiffness is singular (a whirl speed of an undamped rotor?): {source}")]
    Singular {
        /// Whirl frequency [rad/s].
        frequency: f64,
        /// The factorisation failure.
        source: LuError,
    },
    /// The solution is not finite or fails its residual check.
    #[error(
        "at {frequency} rad/s the solve fails its self-check (relative residual {residual:.1e})"
    )]
    Unverified {
        /// Whirl frequency [rad/s].
        frequency: f64,
        /// `||e - K q|| / (||K|| ||q|| + 1)` [-].
        residual: f64,
    },
}

/// Largest accepted backward error of a point [-].
const MAX_BACKWARD_ERROR: f64 = 1e-12;

/// The receptances `q / F` at every DOF of every node, for a unit load at `input` (node,
/// local DOF), at each whirl frequency of `frequencies` [rad/s] and spin `spin` [rad/s]:
/// `f(frequency index, full solution)` is called once a point.
pub(crate) fn receptances(
    rotor: &Rotor,
    spin: f64,
    input: (usize, Dof),
    frequencies: &[f64],
    mut f: impl FnMut(usize, &[Complex64]),
) -> Result<(), FrfError> {
    rotor.validate()?;
    let last = rotor.node_count() - 1;
    if input.0 > last {
        return Err(FrfError::NodeOutOfRange {
            what: "input",
            node: input.0,
            last,
        });
    }
    if !(spin.is_finite() && spin >= 0.0) {
        return Err(FrfError::BadSpeed {
            what: "spin",
            value: spin,
        });
    }
    let local = input.1.local();
    let held = rotor.supports().iter().any(|s| {
        s.node == input.0
            && (s.kind == crate::model::SupportKind::Clamped || local == 0 || local == 2)
    });
    if held {
        return Err(FrfError::HeldInput {
            node: input.0,
            dof: input.1.name(),
        });
    }
    let nodes = rotor.node_count();
    let mut cache = ElementCache::new(rotor);
    let mut k = BlockTridiagonal::<4>::zeros(nodes);
    let mut lu = BandLu::new::<4>(nodes);
    let zero = Complex64::new(0.0, 0.0);
    let mut e = vec![zero; 4 * nodes];
    e[4 * input.0 + local] = Complex64::new(1.0, 0.0);
    let mut q = vec![zero; 4 * nodes];
    let mut r = vec![zero; 4 * nodes];
    for (i, &lambda) in frequencies.iter().enumerate() {
        if !(lambda.is_finite() && lambda >= 0.0) {
            return Err(FrfError::BadSpeed {
                what: "frequency",
                value: lambda,
            });
        }
        assemble_plane_cached(rotor, lambda, spin, &mut cache, &mut k).map_err(|source| {
            FrfError::Assembly {
                frequency: lambda,
                source,
            }
        })?;
        lu.factor(&k).map_err(|source| FrfError::Singular {
            frequency: lambda,
            source,
        })?;
        q.copy_from_slice(&e);
        lu.solve_in_place(&mut q);
        for _ in 0..3 {
            k.residual_extended(&q, &e, &mut r);
            lu.solve_in_place(&mut r);
            q.iter_mut().zip(&r).for_each(|(a, b)| *a += b);
            if norm(&r) <= f64::EPSILON * norm(&q) {
                break;
            }
        }
        k.residual_extended(&q, &e, &mut r);
        let backward = norm(&r) / (k.frobenius_norm() * norm(&q) + 1.0);
        if backward.is_nan()
            || backward > MAX_BACKWARD_ERROR
            || q.iter().any(|z| !(z.re.is_finite() && z.im.is_finite()))
        {
            return Err(FrfError::Unverified {
                frequency: lambda,
                residual: backward,
            });
        }
        f(i, &q);
    }
    Ok(())
}
