//! Critical speeds and whirl speeds as a user reads them: each root of the critical-speed
//! analysis with its normalised mode shape, forward fraction and whirl class.

use super::mode_shape::{ModeShape, WhirlClass};
use super::node::NodeResponse;
use crate::analyses::critical::{synchronous_roots, whirl_roots, CriticalError, Root, RootQuery};
use crate::model::Rotor;
use crate::roots::count::BranchForm;
use num_complex::Complex64;

/// An undamped synchronous critical speed: a root of the count with its mode shape.
#[derive(Debug, Clone, PartialEq)]
pub struct CriticalSpeed {
    /// The count `J` just above this speed: the mode number within its branch (isotropic
    /// rotors: the k-th forward or the k-th backward critical speed; anisotropic bearings:
    /// the k-th critical speed of either sense). A root of multiplicity `m` appears `m` times
    /// with consecutive indices.
    pub index: usize,
    /// The critical speed `omega` [rad/s].
    pub speed: f64,
    /// Forward, backward or mixed whirl, by [`Self::forward_fraction`].
    pub whirl: WhirlClass,
    /// Forward-whirl energy fraction of the mode [-] (1: pure forward, 0: pure backward).
    pub forward_fraction: f64,
    /// The mode shape (whirl frequency = spin = the critical speed).
    pub mode: ModeShape,
}

/// An undamped natural whirl speed at a fixed spin.
#[derive(Debug, Clone, PartialEq)]
pub struct WhirlSpeed {
    /// The count `J` just above this whirl speed, within its branch (as for
    /// [`CriticalSpeed::index`]).
    pub index: usize,
    /// The whirl speed `|lambda|` [rad/s].
    pub speed: f64,
    /// The spin speed `omega` [rad/s].
    pub spin: f64,
    /// Forward, backward or mixed whirl.
    pub whirl: WhirlClass,
    /// Forward-whirl energy fraction of the mode [-].
    pub forward_fraction: f64,
    /// The mode shape.
    pub mode: ModeShape,
}

/// The undamped synchronous critical speeds of `rotor` for `query` (a [`CriticalQuery`] asks
/// for forward and backward whirl; [`CriticalQuery::direction`] narrows it to one sense,
/// isotropic bearings only), ascending.
///
/// [`CriticalQuery`]: crate::CriticalQuery
/// [`CriticalQuery::direction`]: crate::CriticalQuery::direction
pub fn critical_speeds(
    rotor: &Rotor,
    query: impl Into<RootQuery>,
) -> Result<Vec<CriticalSpeed>, CriticalError> {
    Ok(synchronous_roots(rotor, query.into())?
        .into_iter()
        .map(|r| {
            let (forward_fraction, mode) = mode_of(&r);
            CriticalSpeed {
                index: r.index,
                speed: r.speed,
                whirl: WhirlClass::of_fraction(forward_fraction),
                forward_fraction,
                mode,
            }
        })
        .collect())
}

/// The undamped whirl speeds (natural frequencies) of `rotor` at spin `spin` [rad/s] for
/// `query` (as for [`critical_speeds`]), forward (`lambda > 0`) and backward
/// (`lambda < 0`), ascending in `|lambda|`.
pub fn whirl_speeds(
    rotor: &Rotor,
    spin: f64,
    query: impl Into<RootQuery>,
) -> Result<Vec<WhirlSpeed>, CriticalError> {
    Ok(whirl_roots(rotor, spin, query.into())?
        .into_iter()
        .map(whirl_speed)
        .collect())
}

/// The whirl speed of a root of a fixed-spin branch.
pub(crate) fn whirl_speed(r: Root) -> WhirlSpeed {
    let (forward_fraction, mode) = mode_of(&r);
    WhirlSpeed {
        index: r.index,
        speed: r.speed,
        spin: r.spin,
        whirl: WhirlClass::of_fraction(forward_fraction),
        forward_fraction,
        mode,
    }
}

/// The forward fraction and the normalised mode shape of a root (normalised over the nodes
/// it was found on, then restricted to the rotor's own).
fn mode_of(r: &Root) -> (f64, ModeShape) {
    let mut mode = to_mode(r.form, r.speed, r.spin, &r.vector);
    if let Some(node_of) = &r.node_of {
        mode.nodes = node_of
            .iter()
            .enumerate()
            .map(|(k, &n)| NodeResponse {
                node: k,
                ..mode.nodes[n]
            })
            .collect();
    }
    let fraction = match r.form {
        BranchForm::ComplexForward => 1.0,
        BranchForm::ComplexBackward => 0.0,
        BranchForm::Plane => mode.forward_fraction(),
    };
    (fraction, mode)
}

/// Real-plane node amplitudes at whirl frequency `p` from a branch's null vector, normalised.
fn to_mode(form: BranchForm, p: f64, spin: f64, v: &[Complex64]) -> ModeShape {
    let i = Complex64::i();
    let mut nodes: Vec<NodeResponse> = match form {
        BranchForm::Plane => v
            .chunks(4)
            .enumerate()
            .map(|(n, q)| NodeResponse::from_plane(n, q[0], q[1], q[2], q[3]))
            .collect(),
        // z = Z exp(i p t): X = Z, Y = -i Z.
        BranchForm::ComplexForward => v
            .chunks(2)
            .enumerate()
            .map(|(n, q)| NodeResponse::from_complex(n, q[0], q[1]))
            .collect(),
        // z = Z exp(-i p t) = conj(conj Z exp(i p t)): X = conj Z, Y = i conj Z.
        BranchForm::ComplexBackward => v
            .chunks(2)
            .enumerate()
            .map(|(n, q)| {
                let (z, psi) = (q[0].conj(), q[1].conj());
                NodeResponse::from_plane(n, z, psi, i * z, i * psi)
            })
            .collect(),
    };
    normalise(&mut nodes);
    ModeShape {
        frequency: p,
        spin,
        nodes,
    }
}

/// Scales so the largest major semi-axis is 1 and the largest displacement amplitude is real
/// and positive.
fn normalise(nodes: &mut [NodeResponse]) {
    let mut big = Complex64::new(0.0, 0.0);
    let mut major = 0.0f64;
    for n in nodes.iter() {
        for z in [n.x, n.y] {
            if z.norm() > big.norm() {
                big = z;
            }
        }
        major = major.max(n.orbit().major);
    }
    if major == 0.0 || big.norm() == 0.0 {
        // A mode without nodal displacement (slopes only): scale by the slopes.
        for n in nodes.iter() {
            for z in [n.slope_x, n.slope_y] {
                if z.norm() > big.norm() {
                    big = z;
                }
            }
        }
        if big.norm() == 0.0 {
            return;
        }
        major = big.norm();
    }
    let factor = (big.conj() / big.norm()) / major;
    for n in nodes.iter_mut() {
        *n = NodeResponse::from_plane(
            n.node,
            n.x * factor,
            n.slope_x * factor,
            n.y * factor,
            n.slope_y * factor,
        );
    }
}
