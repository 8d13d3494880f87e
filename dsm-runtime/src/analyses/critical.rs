//! Undamped critical speeds and whirl speeds that never miss a root (docs/theory.md sections 7, 8).
//!
//! # Method
//! Each eigenproblem splits into branches ([`BranchForm`]): for isotropic bearings the complex
//! 4x4 form, forward (`lambda = +p`) and backward (`lambda = -p`) separately; otherwise the
//! Hermitian real-plane 8x8 form, which holds both senses of whirl. On each branch the
//! Wittrick-Williams count `J(p) = J0(p) + s(K(p))` ([`Counter::count`]) is the number of
//! roots in `(0, p)`: `s` is the Sylvester inertia of the banded global matrix and `J0` the
//! proven clamped-clamped count of the elements ([`clamped_count`](crate::roots::clamped_count)).
//! Bisection on `J` isolates every root in an interval holding exactly one; Brent's method on
//! the pole-free function `det K * prod_e D_e` ([`Counter::pole_free`]) polishes it to
//! full precision; `det K` comes from the pivots of the same block `LDL^H` as the count, so
//! Brent's final bracket is a count bracket, and unless it is within 1e-9 relative the count
//! is checked again 1e-9 relative below and above the result (a jump by exactly the
//! multiplicity). Campbell diagrams continue each root from the previous spins (see
//! `campbell`). Should the polishing fail, bisection on the count
//! alone is continued to machine precision, which is slower but equally certain.
//!
//! # What the count guarantees
//! - Constant bearing coefficients (and every whirl-speed problem, where the bearings are
//!   taken at the fixed spin): `J` is non-decreasing and exact, so every root in the range is
//!   found, each as often as its multiplicity, and none is invented by a pole.
//! - Speed-dependent bearings (synchronous problems): `J(p)` is exact for the rotor with
//!   its bearings frozen at speed `p`. Every speed where `J` jumps is reported, with
//!   multiplicity `|jump|`, but `J` need not be monotone any more: two critical speeds whose
//!   jumps cancel inside one bisection interval (`+1` then `-1`) can be missed. With bearing
//!   coefficients that vary slowly against the critical-speed spacing this does not happen.
//!
//! # Rigid-body modes
//! A rotor whose static stiffness is singular (free-free, a single pinned support, ...) has
//! rigid-body roots at zero speed. Rather than silently shifting the count, such rotors are
//! refused with [`CriticalError::RigidBodyModes`]; likewise a static stiffness that is not
//! positive definite (negative bearing stiffness), for which `J(0+) > 0`.
//!
//! Damping is ignored. Bearings with `kxy != kyx` are refused
//! ([`CriticalError::NonSymmetricBearing`]): their matrix is not Hermitian, so their critical
//! speeds are damped (complex) eigenvalues, which this module does not compute.

use crate::assembly::lumped;
use crate::assembly::{is_fixed, ComplexForm, PlaneForm};
use crate::linalg::band_lu::BandLu;
use crate::linalg::null_vector::null_vectors;
use crate::model::{BearingCoefficients, BearingLaw, Rotor, RotorError, SupportKind};
use crate::roots::bracket::{anderson_bjorck_from, brent, brent_from, BracketError};
use crate::roots::clamped_count::CountError;
use crate::roots::count::{Branch, BranchForm, Counter, Evaluation, Spin};
use crate::roots::refine::subdivide_near_poles;
use num_complex::Complex64;

/// Which roots to find.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CriticalQuery {
    /// The lowest `n` (fewer if the problem has fewer below [`MAX_SPEED`]).
    First(usize),
    /// Every root in `(0, w]`, `w` [rad/s].
    Below(f64),
    /// Every root in `(a, b]` [rad/s], `0 <= a < b`.
    Between(f64, f64),
}

/// Which senses of whirl to find.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Direction {
    /// Forward and backward (and, for anisotropic bearings, mixed) whirl.
    #[default]
    Both,
    /// Forward whirl only (isotropic rotors: `lambda = +omega`).
    Forward,
    /// Backward whirl only (isotropic rotors: `lambda = -omega`).
    Backward,
}

/// The speed [rad/s] above which [`CriticalQuery::First`] stops looking: far above any
/// rotor's operating range, and where the kernels are still exact.
pub const MAX_SPEED: f64 = 1e8;

/// The most roots one query may return (per branch): [`CriticalQuery::First`] above it, or a
/// range holding more roots, is an [`CriticalError::InvalidQuery`]. Far more than any rotor
/// model resolves physically, and it bounds the run time (each root costs a few dozen
/// factorisations).
pub const MAX_ROOTS: usize = 1000;

/// Why critical or whirl speeds could not be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CriticalError {
    /// The rotor is inconsistent.
    #[error(transparent)]
    Rotor(#[from] RotorError),
    /// A bearing with cross-coupled stiffness `kxy != kyx`.
    #[error("bearing at node {node} has kxy = {kxy} != kyx = {kyx} N/m: with non-symmetric stiffness the undamped matrix is not Hermitian, so the critical speeds are damped (complex) eigenvalues, which are not computed here")]
    NonSymmetricBearing {
        /// The bearing's node.
        node: usize,
        /// `kxy` [N/m].
        kxy: f64,
        /// `kyx` [N/m].
        kyx: f64,
    },
    /// A shaft element carries a torque: the undamped analyses do not assemble the torque
    /// element (docs/theory.md section 13).
    #[error("shaft element {element} has torque = {torque} N m: the undamped analyses (critical speeds, whirl speeds, undamped Campbell, modes, response) do not take shaft torque; use `dsm damped` or `dsm stability`, which do")]
    Torque {
        /// The element's index from the left end.
        element: usize,
        /// Its torque [N m].
        torque: f64,
    },
    /// A bearing whose mass coefficients are not symmetric positive semi-definite.
    #[error("bearing at node {node} has mass coefficients that are not symmetric positive semi-definite (mxy != myx, or a negative mass): the undamped count needs a mass the node could carry; use the damped analyses")]
    NonSymmetricBearingMass {
        /// The bearing's node.
        node: usize,
    },
    /// The rotor can move as a rigid body without elastic resistance.
    #[error("the rotor has {count} rigid-body mode(s) at zero speed (free-free or under-supported: it needs supports or bearings at two nodes, or one clamped support, in both planes); critical speeds are counted from a positive definite static stiffness")]
    RigidBodyModes {
        /// Number of independent rigid-body motions.
        count: usize,
    },
    /// The static stiffness has negative eigenvalues (negative bearing stiffness).
    #[error("the static stiffness of the rotor has {negative} negative eigenvalue(s) (negative bearing stiffness?): statically unstable, the count J(0+) is not zero")]
    StaticallyUnstable {
        /// Negative eigenvalues of `K(0)`.
        negative: usize,
    },
    /// The static stiffness with the axial forces of the elements is not positive definite:
    /// the rotor buckles under its compression (docs/theory.md section 12).
    #[error("the rotor buckles: its static stiffness with the axial forces has {negative} negative eigenvalue(s); the most compressed element is element {element} with axial_force = {axial_force} N ({percent:.1} % of its own clamped-clamped buckling load); reduce the compression or add supports")]
    Buckled {
        /// Negative eigenvalues of `K(0)`.
        negative: usize,
        /// The element with the largest compression relative to its own buckling load.
        element: usize,
        /// Its axial force \[N\] (negative: compression).
        axial_force: f64,
        /// Its compression in per cent of its clamped-clamped buckling load [%].
        percent: f64,
    },
    /// A query that makes no sense.
    #[error("invalid query: {0}")]
    InvalidQuery(String),
    /// A single sense of whirl was asked for a rotor whose bearings couple the two.
    #[error("the bearings are anisotropic, so forward and backward whirl are coupled: ask for both directions and read each root's whirl class")]
    CoupledDirections,
    /// The count could not be evaluated near a speed even after perturbation.
    #[error("the count failed near {speed} rad/s: {source}")]
    Count {
        /// The speed [rad/s].
        speed: f64,
        /// The cause.
        source: CountError,
    },
    /// A polished root failed its self-check: the global matrix is not clearly more singular
    /// there than next to it (see `root_check`), so the number is not reported.
    #[error("the root found at {speed} rad/s fails its self-check: smallest eigenvalue of the dynamic stiffness there is {ratio:.3} times that at its neighbours (below {max} expected: a root is a local minimum) and {relative:.1e} of the matrix norm (at most {floor:.0e} accepted)", max = crate::roots::root_check::MAX_RATIO, floor = crate::roots::root_check::MAX_RELATIVE_SIGMA)]
    Unverified {
        /// The rejected root [rad/s].
        speed: f64,
        /// `sigma(root) / sigma(neighbours)` [-].
        ratio: f64,
        /// `sigma(root) / ||K(root)||_F` [-].
        relative: f64,
    },
    /// The mode shape could not be computed.
    #[error("no mode shape at {speed} rad/s: {what}")]
    Mode {
        /// The root [rad/s].
        speed: f64,
        /// What failed.
        what: String,
    },
}

/// Which roots to find: a range ([`CriticalQuery`]) and the senses of whirl ([`Direction`]).
/// A [`CriticalQuery`] alone asks for both senses; [`CriticalQuery::direction`] narrows it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RootQuery {
    /// The range of roots.
    pub range: CriticalQuery,
    /// The senses of whirl.
    pub direction: Direction,
}

impl From<CriticalQuery> for RootQuery {
    fn from(range: CriticalQuery) -> Self {
        RootQuery {
            range,
            direction: Direction::Both,
        }
    }
}

impl CriticalQuery {
    /// The roots of this range in the senses of whirl `direction` only (a single sense for
    /// isotropic bearings only).
    pub fn direction(self, direction: Direction) -> RootQuery {
        RootQuery {
            range: self,
            direction,
        }
    }
}

/// The undamped synchronous critical speeds of `rotor` for `query`, ascending, each with the
/// null vector of its mode.
pub(crate) fn synchronous_roots(
    rotor: &Rotor,
    query: RootQuery,
) -> Result<Vec<Root>, CriticalError> {
    solve(rotor, Spin::Synchronous, query.range, query.direction)
}

/// The undamped whirl speeds of `rotor` at spin `spin` [rad/s] for `query`, ascending in
/// `|lambda|`, each with the null vector of its mode.
pub(crate) fn whirl_roots(
    rotor: &Rotor,
    spin: f64,
    query: RootQuery,
) -> Result<Vec<Root>, CriticalError> {
    check_spin(spin)?;
    solve(rotor, Spin::Fixed(spin), query.range, query.direction)
}

/// A spin speed must be a finite number.
fn check_spin(spin: f64) -> Result<(), CriticalError> {
    if !spin.is_finite() {
        return Err(CriticalError::InvalidQuery(format!(
            "spin {spin} rad/s is not finite"
        )));
    }
    Ok(())
}

/// A root of one branch, with the null vector of its mode: what the results floor makes a
/// critical or whirl speed of.
#[derive(Debug, Clone)]
pub(crate) struct Root {
    /// The count `J` just above the root, within its branch (the mode number).
    pub(crate) index: usize,
    /// The root `p` [rad/s]: the critical speed, or the whirl speed `|lambda|`.
    pub(crate) speed: f64,
    /// The spin speed [rad/s] at the root.
    pub(crate) spin: f64,
    /// The branch's matrix form, which says how `vector` reads.
    pub(crate) form: BranchForm,
    /// The null vector of `K` at the root, unscaled (DOFs of `form`: `(Z, Psi)` or
    /// `(X, a, Y, b)` a node), on the nodes of the rotor it was found on: the rotor's own,
    /// or, where its elements were subdivided next to element poles (see `refine`), the
    /// refined rotor's.
    pub(crate) vector: Vec<Complex64>,
    /// For a refined rotor, the refined node of each original node.
    pub(crate) node_of: Option<Vec<usize>>,
}

/// The rotor with all bearing damping removed, the problem the critical speeds belong to;
/// refuses bearings with `kxy != kyx` (their undamped matrix is not Hermitian).
pub fn undamped(rotor: &Rotor) -> Result<Rotor, CriticalError> {
    rotor.validate()?;
    if let Some((element, torque)) = rotor.torque_element() {
        return Err(CriticalError::Torque { element, torque });
    }
    let strip = |c: &BearingCoefficients, node: usize| {
        if c.kxy != c.kyx {
            return Err(CriticalError::NonSymmetricBearing {
                node,
                kxy: c.kxy,
                kyx: c.kyx,
            });
        }
        Ok(BearingCoefficients {
            cxx: 0.0,
            cxy: 0.0,
            cyx: 0.0,
            cyy: 0.0,
            ..*c
        })
    };
    let strip_law = |law: &BearingLaw, node: usize| -> Result<BearingLaw, CriticalError> {
        Ok(match law {
            BearingLaw::Constant(c) => BearingLaw::Constant(strip(c, node)?),
            BearingLaw::Table {
                speeds,
                coefficients,
                interpolation,
                extrapolation,
            } => BearingLaw::Table {
                speeds: speeds.clone(),
                coefficients: coefficients
                    .iter()
                    .map(|c| strip(c, node))
                    .collect::<Result<_, _>>()?,
                interpolation: *interpolation,
                extrapolation: *extrapolation,
            },
            BearingLaw::ShortJournal(j) => {
                // Cross-coupled at every loaded speed unless the caller dropped it.
                if !(j.zeroed[1] && j.zeroed[2]) {
                    let c = j.state(0.0).coefficients;
                    return Err(CriticalError::NonSymmetricBearing {
                        node,
                        kxy: c.kxy,
                        kyx: c.kyx,
                    });
                }
                let mut j = j.clone();
                for z in &mut j.zeroed[4..] {
                    *z = true;
                }
                BearingLaw::ShortJournal(j)
            }
        })
    };
    let mut r = rotor.clone();
    for b in &mut r.bearings {
        if !b.has_symmetric_positive_mass() {
            return Err(CriticalError::NonSymmetricBearingMass { node: b.node });
        }
        b.law = strip_law(&b.law, b.node)?;
    }
    // A support node's connection is reported at the node of the bearing it carries.
    for (i, b) in rotor.bearings.iter().enumerate() {
        for s in rotor.support_chain(i) {
            r.support_nodes[s].law = strip_law(&rotor.support_nodes[s].law, b.node)?;
        }
    }
    Ok(r)
}

/// Number of rigid-body motions `x = A + B s` (both planes) that no support or bearing resists
/// at spin `omega`.
fn rigid_body_modes(rotor: &Rotor, omega: f64) -> usize {
    let length: f64 = rotor.elements.iter().map(|e| e.length).sum();
    let pos = rotor.node_positions();
    // Unknowns (Ax, Ay, Bx L, By L): dimensionless columns.
    let mut rows: Vec<[f64; 4]> = Vec::new();
    for s in &rotor.supports {
        let t = pos[s.node] / length;
        rows.push([1.0, 0.0, t, 0.0]);
        rows.push([0.0, 1.0, 0.0, t]);
        if s.kind == SupportKind::Clamped {
            rows.push([0.0, 0.0, 1.0, 0.0]);
            rows.push([0.0, 0.0, 0.0, 1.0]);
        }
    }
    for b in &rotor.bearings {
        let c = b.at(omega);
        let t = pos[b.node] / length;
        let m = if b.support.is_some() {
            // The static stiffness of the bearing in series with its support nodes.
            let z = lumped::bearing_matrix(rotor, b, Complex64::new(0.0, 0.0), omega);
            nalgebra::Matrix2::new(z[0][0].re, z[0][1].re, z[0][1].re, z[1][1].re)
        } else {
            nalgebra::Matrix2::new(c.kxx, c.kxy, c.kxy, c.kyy)
        };
        let e = m.symmetric_eigen();
        let top = e.eigenvalues.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        for i in 0..2 {
            if e.eigenvalues[i].abs() > 1e-12 * top {
                let v = e.eigenvectors.column(i);
                rows.push([v[0], v[1], v[0] * t, v[1] * t]);
            }
        }
    }
    if rows.is_empty() {
        return 4;
    }
    let a = nalgebra::DMatrix::from_fn(rows.len(), 4, |i, j| rows[i][j]);
    let sv = a.svd(false, false).singular_values;
    let top = sv.iter().fold(0.0f64, |m, x| m.max(*x));
    4 - sv.iter().filter(|&&x| x > 1e-10 * top).count()
}

/// The branches of a problem for this rotor and direction.
fn branches(rotor: &Rotor, spin: Spin, direction: Direction) -> Result<Vec<Branch>, CriticalError> {
    let forms = if rotor.is_isotropic() {
        match direction {
            Direction::Both => vec![BranchForm::ComplexForward, BranchForm::ComplexBackward],
            Direction::Forward => vec![BranchForm::ComplexForward],
            Direction::Backward => vec![BranchForm::ComplexBackward],
        }
    } else {
        match direction {
            Direction::Both => vec![BranchForm::Plane],
            _ => return Err(CriticalError::CoupledDirections),
        }
    };
    Ok(forms
        .into_iter()
        .map(|form| Branch { form, spin })
        .collect())
}

fn check_query(q: CriticalQuery) -> Result<(), CriticalError> {
    let bad = |m: String| Err(CriticalError::InvalidQuery(m));
    match q {
        CriticalQuery::First(0) => bad("a count of 0 roots: ask for at least one".into()),
        CriticalQuery::First(n) if n > MAX_ROOTS => bad(format!(
            "a count of {n} roots is more than the {MAX_ROOTS} one query may return"
        )),
        CriticalQuery::First(_) => Ok(()),
        CriticalQuery::Below(w) if !(w.is_finite() && w > 0.0) => bad(format!(
            "the upper speed {w} rad/s must be a positive finite number"
        )),
        CriticalQuery::Below(w) | CriticalQuery::Between(_, w) if w > MAX_SPEED => bad(format!(
            "the upper speed {w:e} rad/s is above the {MAX_SPEED:e} rad/s this solver covers"
        )),
        CriticalQuery::Between(a, b) if !(a.is_finite() && b.is_finite() && a >= 0.0 && b > a) => {
            bad(format!(
                "the speed range ({a}, {b}] rad/s must satisfy 0 <= a < b, both finite"
            ))
        }
        _ => Ok(()),
    }
}

/// All roots of the problem, merged over branches and sorted by speed.
fn solve(
    rotor: &Rotor,
    spin: Spin,
    query: CriticalQuery,
    direction: Direction,
) -> Result<Vec<Root>, CriticalError> {
    solve_guided(rotor, spin, query, direction, None).map(|(all, _)| all)
}

/// A predicted root of one branch (for continuation over a parameter, as along a Campbell
/// diagram): the expected speed and the expected size of its error [rad/s].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Guess {
    /// Predicted root [rad/s].
    pub speed: f64,
    /// Expected error of the prediction [rad/s], positive.
    pub spread: f64,
}

/// The whirl speeds of `rotor` at `spin` (as [`whirl_roots`] with
/// [`CriticalQuery::First`]`(n)`), using `guesses[branch][k]` (the predicted `k+1`-th root of
/// each branch) when given: see [`continued_roots`]. Also returns the roots of each branch
/// by index, for the next prediction. The result is the one the plain search certifies; only
/// the work differs.
pub(crate) fn whirl_roots_guided(
    rotor: &Rotor,
    spin: f64,
    n: usize,
    direction: Direction,
    guesses: Option<&[Vec<Guess>]>,
) -> Result<(Vec<Root>, Vec<Vec<f64>>), CriticalError> {
    check_spin(spin)?;
    solve_guided(
        rotor,
        Spin::Fixed(spin),
        CriticalQuery::First(n),
        direction,
        guesses,
    )
}

/// [`CriticalError::Buckled`] naming the most compressed element (relative to its own
/// buckling load) when some element is in compression, else `None`. `J0(0) = 0` for every
/// element (a compression at or above an element's clamped-clamped buckling load is refused
/// when the element is made), so `J(0) = s(K(0))` and a negative count at rest is buckling.
fn buckled(rotor: &Rotor, negative: usize) -> Option<CriticalError> {
    rotor
        .elements
        .iter()
        .enumerate()
        .filter(|(_, el)| el.axial_force < 0.0)
        .map(|(e, el)| (e, el.axial_force, -el.axial_force / el.buckling_load()))
        .max_by(|a, b| a.2.total_cmp(&b.2))
        .map(|(element, axial_force, ratio)| CriticalError::Buckled {
            negative,
            element,
            axial_force,
            percent: 100.0 * ratio,
        })
}

/// As [`solve`], with optional guesses for a [`CriticalQuery::First`] query; also returns the
/// root speeds of each branch (in count order).
fn solve_guided(
    rotor: &Rotor,
    spin: Spin,
    query: CriticalQuery,
    direction: Direction,
    guesses: Option<&[Vec<Guess>]>,
) -> Result<(Vec<Root>, Vec<Vec<f64>>), CriticalError> {
    check_query(query)?;
    let rotor = undamped(rotor)?;
    let static_spin = match spin {
        Spin::Synchronous => 0.0,
        Spin::Fixed(w) => w,
    };
    let rigid = rigid_body_modes(&rotor, static_spin);
    if rigid > 0 {
        return Err(CriticalError::RigidBodyModes { count: rigid });
    }
    let mut all = Vec::new();
    let mut per_branch = Vec::new();
    for (b, branch) in branches(&rotor, spin, direction)?.into_iter().enumerate() {
        let mut counter = Counter::new(&rotor, branch);
        let negative = match counter.negative_eigenvalues(0.0) {
            Ok(n) => n,
            // Singular at rest: exactly at a buckling load, or a rigid-body motion.
            Err(_) => match buckled(&rotor, 1) {
                Some(e) => return Err(e),
                None => return Err(CriticalError::RigidBodyModes { count: 1 }),
            },
        };
        if negative > 0 {
            return Err(
                buckled(&rotor, negative).unwrap_or(CriticalError::StaticallyUnstable { negative })
            );
        }
        let guess = guesses.and_then(|g| g.get(b));
        let continued = match (query, guess, spin) {
            (CriticalQuery::First(n), Some(g), Spin::Fixed(_)) if g.len() == n => {
                continued_roots(&mut counter, g)
            }
            _ => None,
        };
        let roots = match continued {
            Some(r) => r,
            None => branch_roots(&mut counter, query)?,
        };
        per_branch.push(roots.iter().map(|r| r.speed).collect());
        all.extend(roots);
    }
    all.sort_by(|a, b| a.speed.total_cmp(&b.speed).then(a.index.cmp(&b.index)));
    if let CriticalQuery::First(n) = query {
        all.truncate(n);
    }
    Ok((all, per_branch))
}

/// The first `guesses.len()` roots of a fixed-spin branch (whose count is non-decreasing)
/// from predictions, or `None` to fall back to the full search.
///
/// For the `k`-th root, a bracket `(a, b]` with `J(a) = k - 1` and `J(b) = k` exactly is
/// sought around the prediction, above the previous root's bracket: by [`close_bracket`]
/// (`g (1 -+ 4e-10)`, a bracket that certifies its root to 1e-9 on its own) where the
/// prediction has converged, else by [`prediction_pair`] (`g (1 -+ 1e-6)`), else by
/// evaluations stepping out by its spread (times 4 each step); each evaluation is one block
/// `LDL^H` giving the count and the pole-free function, and [`polish_by_count`] polishes
/// inside (Anderson-Bjorck, to 1e-13). The
/// brackets together certify the set as the bisection search does: `J` is non-decreasing,
/// so `J(b_k) = k = J(a_{k+1})` leaves no other root between them and `J(a_1) = 0` none
/// below. Any surprise (a count off by more than one, a multiple root, an element pole next
/// to the root, a root failing its self-check) gives `None`: the full search then decides,
/// and reports any error.
fn continued_roots(c: &mut Counter, guesses: &[Guess]) -> Option<Vec<Root>> {
    let n = guesses.len();
    let mut brackets: Vec<((f64, Evaluation), (f64, Evaluation))> = Vec::with_capacity(n);
    // How each bracket was found (which polishing it gets).
    let mut kinds = Vec::with_capacity(n);
    c.clear_stash();
    for (i, g) in guesses.iter().enumerate() {
        let floor = brackets.last().map(|&(_, hi)| hi);
        if let Some(close) = close_bracket(c, i + 1, *g, floor) {
            brackets.push(close);
            kinds.push(BracketKind::Close);
            continue;
        }
        match prediction_pair(c, i + 1, *g, floor) {
            Some(pair) => {
                brackets.push(pair);
                kinds.push(BracketKind::Pair);
            }
            None => {
                brackets.push(bracket_near(c, i + 1, *g, floor)?);
                kinds.push(BracketKind::Stepped);
            }
        }
    }
    let mut out = Vec::with_capacity(n);
    for (i, &(lo, hi)) in brackets.iter().enumerate() {
        let widened = (lo.0 * (1.0 - POLE_MARGIN), hi.0 * (1.0 + POLE_MARGIN));
        if subdivide_near_poles(c.rotor(), c.branch(), widened.0, widened.1).is_some() {
            return None;
        }
        let bracket = Interval {
            a: lo.0,
            ca: i,
            b: hi.0,
            cb: i + 1,
        };
        let pair = match kinds[i] {
            BracketKind::Close => Ok((lo, hi, (lo.0, hi.0))),
            BracketKind::Pair => Ok((lo, hi, (lo.0, hi.0))),
            BracketKind::Stepped => tight_pair(c, lo, hi, i),
        };
        let (x, given) = match pair {
            Ok((a, b, pair)) => (
                polish_by_count(
                    c,
                    a,
                    b,
                    bracket,
                    CONTINUATION_TOLERANCE,
                    Polisher::AndersonBjorck,
                )?,
                Some(pair),
            ),
            Err((a, b)) => (
                polish_by_count(c, a, b, bracket, CONTINUATION_TOLERANCE, Polisher::Brent)?,
                None,
            ),
        };
        // Checked right away, while the polisher's last factorisation (next to the root)
        // is still there; against the widest interval known to hold this root alone.
        let iso = Interval {
            a: if i == 0 { 0.0 } else { brackets[i - 1].1 .0 },
            ca: i,
            b: brackets.get(i + 1).map_or(hi.0, |b| b.0 .0),
            cb: i + 1,
        };
        let vector = self_check(c, x, iso, given).ok()?;
        let modes = modes_at_root(c, x, 1, vector).ok()?;
        push_roots(&mut out, c.branch(), i + 1, Some(n), x, modes, None);
    }
    c.clear_stash();
    (out.len() == n).then_some(out)
}

/// How [`continued_roots`] found a root's count bracket.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum BracketKind {
    /// [`close_bracket`]: around an accurate prediction, usually `<= 1e-9` relative wide.
    Close,
    /// [`prediction_pair`]: the pair `g (1 -+ TIGHT_STEP)`, kept as the self-check's
    /// neighbours.
    Pair,
    /// [`bracket_near`]: stepped out from a poor prediction; [`tight_pair`] narrows it.
    Stepped,
}

/// The largest relative spread of a prediction for which [`close_bracket`] is tried: the
/// high-order extrapolation has converged to about its rounding level (on Nelson-McVaugh,
/// sixth-order predictions are within 1.5e-10 relative of the roots; their spreads are of
/// the same order, no bound).
const CLOSE_SPREAD: f64 = 1e-8;

/// Relative half-width of the first pair [`close_bracket`] evaluates: twice the 1e-9 within
/// which a count bracket certifies its root on its own (no `verify` counts).
const CLOSE_STEP: f64 = 4e-10;

/// Widening factor of [`close_bracket`]'s steps after a miss.
const CLOSE_WIDENING: f64 = 8.0;

/// A count bracket `(a, b]` with `J(a) = k - 1`, `J(b) = k` (counts defined) around a
/// prediction `g` whose spread is below [`CLOSE_SPREAD`]: first `g (1 -+ CLOSE_STEP)`, so an
/// accurate prediction is bracketed and certified to 1e-9 by two evaluations; where one side
/// misses, that side steps out by [`CLOSE_WIDENING`] each time (the other end is kept), down
/// to `floor` (a point with `J = k - 1`). `None` on any surprise (a count off by more than one,
/// not monotone, a failed evaluation): the callers' wider searches decide.
fn close_bracket(
    c: &mut Counter,
    k: usize,
    g: Guess,
    floor: Option<(f64, Evaluation)>,
) -> Option<CountBracket> {
    const STEPS: usize = 8;
    if g.spread > CLOSE_SPREAD * g.speed {
        return None;
    }
    let floor_speed = floor.map_or(0.0, |f| f.0);
    let mut step = CLOSE_STEP * g.speed;
    let (a, b) = (g.speed - step, g.speed + step);
    if a <= floor_speed {
        return None;
    }
    let (mut lo, mut hi) = (None, None);
    place_end(c, k, a, &mut lo, &mut hi)?;
    if lo.is_some() {
        place_end(c, k, b, &mut lo, &mut hi)?;
    }
    for _ in 0..STEPS {
        let q = match (lo, hi) {
            (Some(l), Some(h)) => return (l.0 < h.0).then_some((l, h)),
            (None, Some(_)) => {
                step *= CLOSE_WIDENING;
                let q = g.speed - step;
                if q <= floor_speed {
                    return floor.and_then(|f| hi.map(|h| (f, h)));
                }
                q
            }
            (Some(_), None) => {
                step *= CLOSE_WIDENING;
                g.speed + step
            }
            (None, None) => return None,
        };
        place_end(c, k, q, &mut lo, &mut hi)?;
    }
    None
}

/// Evaluates `q` as an end of a count bracket of root `k`: `lo` when `J(q) = k - 1`, `hi`
/// when `J(q) = k`. `None` when the evaluation fails, the count is undefined, or it is off by
/// more than one root (the prediction is poor).
fn place_end(
    c: &mut Counter,
    k: usize,
    q: f64,
    lo: &mut Option<(f64, Evaluation)>,
    hi: &mut Option<(f64, Evaluation)>,
) -> Option<()> {
    let e = c.evaluate(q).ok()?;
    match e.count? {
        n if n + 1 == k => *lo = Some((q, e)),
        n if n == k => *hi = Some((q, e)),
        _ => return None,
    }
    Some(())
}

/// The largest relative spread of a prediction for which [`prediction_pair`] is tried (the
/// spread, the quadratic-minus-linear difference, overestimates the error many times: on
/// Nelson-McVaugh 1e-6, 4e-6, 1e-5, 1e-4 gave 1.049, 1.017, 0.978, 0.965 G instructions).
const PAIR_SPREAD: f64 = 1e-4;

/// The pair `g (1 -+ TIGHT_STEP)` around the prediction of root `k`, evaluated and kept in
/// the counter's stash, when its counts are `k - 1` and `k` (so it brackets root `k` alone
/// and can serve as the self-check's neighbours), above `floor`; `None` otherwise (the
/// evaluations stay in the stash, unused).
fn prediction_pair(
    c: &mut Counter,
    k: usize,
    g: Guess,
    floor: Option<(f64, Evaluation)>,
) -> Option<CountBracket> {
    if g.spread > PAIR_SPREAD * g.speed {
        return None;
    }
    let (a, b) = (g.speed * (1.0 - TIGHT_STEP), g.speed * (1.0 + TIGHT_STEP));
    if floor.is_some_and(|f| a <= f.0) {
        return None;
    }
    let ea = c.evaluate(a).ok()?;
    if ea.count? + 1 != k {
        return None;
    }
    c.stash_current();
    let eb = c.evaluate(b).ok()?;
    if eb.count? != k {
        return None;
    }
    c.stash_current();
    Some(((a, ea), (b, eb)))
}

/// A count bracket `(lo, hi]` of one root (evaluated ends) and the self-check's neighbours
/// `(below, above)` whose matrices and factors are in the counter's stash.
type TightPair = ((f64, Evaluation), (f64, Evaluation), (f64, f64));

/// Relative half-width of the evaluated pairs that bracket a root and are its self-check's
/// neighbours.
const TIGHT_STEP: f64 = 1e-6;

/// A count bracket `(lo, hi]` with its evaluated ends.
type CountBracket = ((f64, Evaluation), (f64, Evaluation));

/// Evaluates the pair `x1 (1 -+ TIGHT_STEP)` around the secant estimate `x1` of the root in
/// the count bracket `(lo, hi]` (counts `below` and `below + 1`) and keeps their
/// factorisations in the counter's stash: when their counts show the root between them, they
/// narrow the bracket for the polisher and, within `2 TIGHT_STEP` of the root, are the
/// self-check's neighbours at no further factorisation (the pair may reach outside the
/// bracket: its counts still isolate the root). A few rounds; `Err` with the narrowest
/// bracket found otherwise (its evaluations stay in the stash, unused). Every evaluation must agree with the
/// bracket's counts and signs.
fn tight_pair(
    c: &mut Counter,
    lo: (f64, Evaluation),
    hi: (f64, Evaluation),
    below: usize,
) -> Result<TightPair, CountBracket> {
    const ROUNDS: usize = 3;
    let (mut lo, mut hi) = (lo, hi);
    let (sign_lo, sign_hi) = (lo.1.sign, hi.1.sign);
    if sign_lo * sign_hi >= 0.0 {
        return Err((lo, hi));
    }
    for _ in 0..ROUNDS {
        let reference = lo.1.log10.max(hi.1.log10);
        let value =
            |e: &Evaluation| e.sign * 10f64.powf((e.log10 - reference).clamp(-300.0, 300.0));
        let (fa, fb) = (value(&lo.1), value(&hi.1));
        let (a, b) = (lo.0, hi.0);
        let mut x1 = b - fb * (b - a) / (fb - fa);
        if !(x1 >= a && x1 <= b) {
            x1 = 0.5 * (a + b);
        }
        let pair = [x1 * (1.0 - TIGHT_STEP), x1 * (1.0 + TIGHT_STEP)];
        let mut sides = [None, None];
        for (k, &p) in pair.iter().enumerate() {
            let Ok(e) = c.evaluate(p) else {
                return Err((lo, hi));
            };
            match e.count {
                Some(n) if n == below && e.sign == sign_lo => {
                    if p > lo.0 {
                        lo = (p, e);
                    }
                    sides[k] = Some(false);
                }
                Some(n) if n == below + 1 && e.sign == sign_hi => {
                    if p < hi.0 {
                        hi = (p, e);
                    }
                    sides[k] = Some(true);
                }
                _ => {
                    return Err((lo, hi));
                }
            }
            c.stash_current();
        }
        if sides == [Some(false), Some(true)] {
            return Ok((lo, hi, (pair[0], pair[1])));
        }
    }
    Err((lo, hi))
}

/// Brent's relative tolerance when polishing continued roots: the Campbell diagram's roots
/// are not compared with references listed to 1e-15, and below ~1e-13 many roots of stiff
/// rotors are inside the rounding noise of the determinant, where Brent only bisects.
const CONTINUATION_TOLERANCE: f64 = 1e-13;

/// Steps from the prediction `g` of root `k` out to a bracket `(a, b]` with `J(a) = k - 1`
/// and `J(b) = k` (evaluated: count defined), above `floor` (a point with `J = k - 1`).
fn bracket_near(
    c: &mut Counter,
    k: usize,
    g: Guess,
    floor: Option<(f64, Evaluation)>,
) -> Option<((f64, Evaluation), (f64, Evaluation))> {
    const STEPS: usize = 8;
    let floor_speed = floor.map_or(0.0, |f| f.0);
    let mut step = g.spread.max(1e-10 * g.speed);
    let mut q = if g.speed > floor_speed {
        g.speed
    } else {
        floor_speed + step
    };
    let (mut lo, mut hi) = (None, None);
    for _ in 0..STEPS {
        place_end(c, k, q, &mut lo, &mut hi)?;
        q = match (lo, hi) {
            (Some(a), Some(b)) => return (a.0 < b.0).then_some((a, b)),
            (None, Some(_)) => {
                let down = q - step;
                if down > floor_speed {
                    down
                } else if let Some(f) = floor {
                    return hi.map(|b| (f, b));
                } else {
                    0.5 * q
                }
            }
            (Some(_), None) => q + step,
            (None, None) => return None,
        };
        step *= 4.0;
    }
    None
}

/// The count at `p`, moving `p` slightly inside `(lo, hi)` when the count is degenerate there
/// (a sub-problem is singular exactly at `p`): first by a fraction of the interval, then by a
/// few ulps, so that the steps never round away in a narrow interval.
fn count_near(c: &mut Counter, p: f64, lo: f64, hi: f64) -> Result<(f64, usize), CriticalError> {
    let mut last = None;
    let ulp = 4.0 * f64::EPSILON * p.abs().max(f64::MIN_POSITIVE);
    for k in 0..46 {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        let j = (k + 1) / 2;
        // Geometric steps: next to a root the smallest eigenvalue is below the inertia's
        // zero threshold over a band whose width depends on the matrix scale, so fixed small
        // steps can all stay inside it. Next to an element pole (entries ~1/(p - pole)) that
        // band can fill a quarter of a narrow bisection interval, hence steps up to ~0.4 of it.
        let step = 2f64.powi(j - 1);
        let candidates = [p + sign * (hi - lo) * 1e-7 * step, p + sign * ulp * step];
        let q = if k == 0 {
            p
        } else {
            match candidates.into_iter().find(|&q| q > lo && q < hi && q != p) {
                Some(q) => q,
                None => continue,
            }
        };
        match c.count(q) {
            Ok(n) => return Ok((q, n)),
            Err(e) => last = Some(e),
        }
    }
    Err(CriticalError::Count {
        speed: p,
        source: last.unwrap_or(CountError::Degenerate {
            lambda: p,
            omega: p,
            what: "no representable speed left inside the interval".into(),
        }),
    })
}

/// An interval `(a, b]` with the counts at both ends.
#[derive(Debug, Clone, Copy)]
struct Interval {
    a: f64,
    ca: usize,
    b: f64,
    cb: usize,
}

/// The roots of one branch for `query`, ascending.
fn branch_roots(c: &mut Counter, query: CriticalQuery) -> Result<Vec<Root>, CriticalError> {
    let (start, wanted) = match query {
        CriticalQuery::First(n) => {
            if n == 0 {
                return Ok(vec![]);
            }
            let mut hi = 1.0;
            let mut ch = count_near(c, hi, 0.5, 2.0)?;
            while ch.1 < n && hi < MAX_SPEED {
                hi = (hi * 2.0).min(MAX_SPEED);
                ch = count_near(c, hi, hi * 0.75, hi * 1.5)?;
            }
            (
                Interval {
                    a: 0.0,
                    ca: 0,
                    b: ch.0,
                    cb: ch.1,
                },
                Some(n),
            )
        }
        CriticalQuery::Below(w) => {
            let cb = count_at_end(c, w)?;
            (
                Interval {
                    a: 0.0,
                    ca: 0,
                    b: w,
                    cb,
                },
                None,
            )
        }
        CriticalQuery::Between(a, b) => {
            let ca = if a == 0.0 { 0 } else { count_at_end(c, a)? };
            let cb = count_at_end(c, b)?;
            (Interval { a, ca, b, cb }, None)
        }
    };
    if wanted.is_none() && start.ca.abs_diff(start.cb) > MAX_ROOTS {
        return Err(CriticalError::InvalidQuery(format!(
            "the range ({}, {}] rad/s holds {} roots of one branch, more than the {MAX_ROOTS} one query may return",
            start.a,
            start.b,
            start.ca.abs_diff(start.cb)
        )));
    }
    let mut singles = Vec::new();
    let mut stack = vec![start];
    while let Some(iv) = stack.pop() {
        if iv.ca == iv.cb {
            continue;
        }
        if let Some(n) = wanted {
            if iv.ca.min(iv.cb) >= n {
                continue;
            }
        }
        let jump = iv.ca.abs_diff(iv.cb);
        let width_limit = 4.0 * f64::EPSILON * iv.b.abs().max(f64::MIN_POSITIVE);
        if jump == 1 || iv.b - iv.a <= width_limit {
            singles.push(iv);
            continue;
        }
        // Geometric splitting while the interval spans decades, so low roots are not starved.
        let m = if iv.a > 0.0 && iv.b > 4.0 * iv.a {
            (iv.a * iv.b).sqrt()
        } else if iv.a == 0.0 && iv.b > 1.0 {
            iv.b / 8.0
        } else {
            0.5 * (iv.a + iv.b)
        };
        let (m, cm) = count_near(c, m, iv.a, iv.b)?;
        stack.push(Interval {
            a: m,
            ca: cm,
            b: iv.b,
            cb: iv.cb,
        });
        stack.push(Interval {
            a: iv.a,
            ca: iv.ca,
            b: m,
            cb: cm,
        });
    }
    singles.sort_by(|x, y| x.a.total_cmp(&y.a));
    let mut out = Vec::new();
    for iv in singles {
        let multiplicity = iv.ca.abs_diff(iv.cb);
        let first = iv.ca.min(iv.cb) + 1;
        let iv = narrow(c, iv)?;
        // Polish on a rotor without element poles next to the root (see `refine`).
        let widened = (iv.a * (1.0 - POLE_MARGIN), iv.b * (1.0 + POLE_MARGIN));
        let (speed, modes, node_of) =
            match subdivide_near_poles(c.rotor(), c.branch(), widened.0, widened.1) {
                Some(refined) => {
                    let mut rc = Counter::new(&refined.rotor, c.branch());
                    let speed = polish_certified(&mut rc, iv)?;
                    let vector = self_check(&mut rc, speed, iv, None)?;
                    let modes = modes_at_root(&mut rc, speed, multiplicity, vector)?;
                    (speed, modes, Some(refined.node_of))
                }
                None => {
                    let speed = polish_certified(c, iv)?;
                    let vector = self_check(c, speed, iv, None)?;
                    (speed, modes_at_root(c, speed, multiplicity, vector)?, None)
                }
            };
        push_roots(&mut out, c.branch(), first, wanted, speed, modes, node_of);
    }
    Ok(out)
}

/// Appends the roots `first, first + 1, ...` at `speed` with their null vectors (up to
/// `wanted`).
fn push_roots(
    out: &mut Vec<Root>,
    branch: Branch,
    first: usize,
    wanted: Option<usize>,
    speed: f64,
    vectors: Vec<Vec<Complex64>>,
    node_of: Option<Vec<usize>>,
) {
    let (_, spin) = branch.speeds(speed);
    for (k, vector) in vectors.into_iter().enumerate() {
        let index = first + k;
        if wanted.is_some_and(|n| index > n) {
            break;
        }
        out.push(Root {
            index,
            speed,
            spin,
            form: branch.form,
            vector,
            node_of: node_of.clone(),
        });
    }
}

/// The unscaled null vectors at a root: the self-check's for a simple root, else inverse
/// iteration with the banded LU.
fn modes_at_root(
    c: &mut Counter,
    speed: f64,
    multiplicity: usize,
    vector: Option<Vec<Complex64>>,
) -> Result<Vec<Vec<Complex64>>, CriticalError> {
    match vector {
        Some(v) if multiplicity == 1 => Ok(vec![c.unscale(&v)]),
        _ => mode_shapes(c, speed, multiplicity),
    }
}

/// Polishes the root in `iv` by [`polish_by_count`], or, where that cannot certify its
/// result, by [`polish`].
fn polish_certified(c: &mut Counter, iv: Interval) -> Result<f64, CriticalError> {
    if iv.a > 0.0 {
        if let (Ok(ea), Ok(eb)) = (c.evaluate(iv.a), c.evaluate(iv.b)) {
            if ea.count == Some(iv.ca) && eb.count == Some(iv.cb) {
                if let Some(x) =
                    polish_by_count(c, (iv.a, ea), (iv.b, eb), iv, 1e-15, Polisher::Brent)
                {
                    return Ok(x);
                }
            }
        }
    }
    polish(c, iv)
}

/// Brent on the pole-free function from the block `LDL^H` (which gives the count at the
/// same time) in the bracket `(a, b]` whose ends have the counts `J(a) < J(b)`.
///
/// Every evaluation whose count is defined must agree with the bracket: count `J(a)` with the
/// sign at `a`, or `J(b)` with the sign at `b` (anything else fails); those give the
/// narrowest count bracket `(A, B]` seen. The root is reported as the end of Brent's final
/// sign bracket on the side of `b` (a few ulps from the sign change), and accepted when it
/// lies in `[A, B]` and `B - A <= 1e-9 B` (the count jumps by `J(b) - J(a)` within 1e-9
/// relative of it), or when the counts `1e-9` relative below and above it (clipped to the
/// isolating interval `iso`) show that jump. `None` otherwise.
fn polish_by_count(
    c: &mut Counter,
    (a, ea): (f64, Evaluation),
    (b, eb): (f64, Evaluation),
    iso: Interval,
    rel_tol: f64,
    polisher: Polisher,
) -> Option<f64> {
    let (ca, cb) = (ea.count?, eb.count?);
    if ca == cb || a >= b || ea.sign * eb.sign >= 0.0 {
        return None;
    }
    let (mut lo_cert, mut hi_cert) = (a, b);
    let reference = ea.log10.max(eb.log10);
    let value = |e: &Evaluation| e.sign * 10f64.powf((e.log10 - reference).clamp(-300.0, 300.0));
    let (fa, fb) = (value(&ea), value(&eb));
    // Equal clamped counts at the ends hold in between (fixed spin): computed once.
    if let (Some(ja), Some(jb)) = (ea.clamped, eb.clamped) {
        if ja == jb {
            c.hold_clamped(a, b, ja);
        }
    }
    let mut f = |p: f64| -> Result<f64, ()> {
        let e = c.evaluate(p).map_err(|_| ())?;
        match e.count {
            Some(n) if n == ca && e.sign == ea.sign => lo_cert = lo_cert.max(p),
            Some(n) if n == cb && e.sign == eb.sign => hi_cert = hi_cert.min(p),
            Some(_) => return Err(()),
            None => {}
        }
        Ok(value(&e))
    };
    let z = match polisher {
        Polisher::Brent => brent_from(&mut f, (a, fa), (b, fb), rel_tol, 0.0, 100),
        Polisher::AndersonBjorck => {
            anderson_bjorck_from(&mut f, (a, fa), (b, fb), rel_tol, 0.0, 100)
        }
    };
    c.release_clamped();
    let z = z.ok()?;
    // Brent's final bracket [lo, hi] keeps the sign of `a` at `lo`.
    let x = z.hi;
    if !(x > a && x <= b) {
        return None;
    }
    if x >= lo_cert && x <= hi_cert && hi_cert - lo_cert <= 1e-9 * hi_cert {
        return Some(x);
    }
    verify(c, iso, x).then_some(x)
}

/// The bracketing method of [`polish_by_count`]: Brent for wide brackets (the full search),
/// Anderson-Bjorck for the continuation's narrow pairs, where Brent stalls one-sided.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Polisher {
    Brent,
    AndersonBjorck,
}

/// The polished root `speed` passes the check of [`root_check`](crate::roots::root_check), or is an
/// error; the check's null vector at the root, when it has one.
fn self_check(
    c: &mut Counter,
    speed: f64,
    iv: Interval,
    given: Option<(f64, f64)>,
) -> Result<Option<Vec<Complex64>>, CriticalError> {
    let checked = crate::roots::root_check::check_root_with(
        c,
        speed,
        (iv.a, iv.ca),
        (iv.b, iv.cb),
        given,
        crate::roots::root_check::Neighbours::IfNeeded,
    )
    .map_err(|what| CriticalError::Mode { speed, what })?;
    if checked.check.passes() {
        Ok(checked.vector)
    } else {
        Err(CriticalError::Unverified {
            speed,
            // A failing check always measured its neighbours.
            ratio: checked.check.ratio.unwrap_or(f64::INFINITY),
            relative: checked.check.relative,
        })
    }
}

/// The count at a query end point: exactly there, or just below when degenerate (a root
/// exactly at the end point then still counts as inside `(a, b]`, not as outside).
fn count_at_end(c: &mut Counter, w: f64) -> Result<usize, CriticalError> {
    match c.count(w) {
        Ok(n) => Ok(n),
        Err(_) => {
            // The end point sits on a root: the root belongs to (., w], so count just above.
            let (_, n) = count_near(c, w * (1.0 + 1e-13), w, w * (1.0 + 1e-9))?;
            Ok(n)
        }
    }
}

/// Elements with a clamped-clamped root within this relative distance of a root are subdivided
/// before polishing it (see `refine`): the root is then found to about `eps / POLE_MARGIN`.
const POLE_MARGIN: f64 = 1e-2;

/// Narrows a single-root interval by the count to 1e-3 relative, so the root function varies
/// over few decades inside it and element poles nearby are easy to spot.
fn narrow(c: &mut Counter, iv: Interval) -> Result<Interval, CriticalError> {
    let mut iv = iv;
    while iv.ca.abs_diff(iv.cb) == 1 && iv.b - iv.a > 1e-3 * iv.b {
        let m = if iv.a > 0.0 && iv.b > 4.0 * iv.a {
            (iv.a * iv.b).sqrt()
        } else {
            0.5 * (iv.a + iv.b)
        };
        let (m, cm) = count_near(c, m, iv.a, iv.b)?;
        if cm == iv.ca {
            iv.a = m;
        } else {
            iv.b = m;
        }
    }
    Ok(iv)
}

/// Polishes the root in `iv` (exactly one root, or a cluster narrower than rounding).
fn polish(c: &mut Counter, iv: Interval) -> Result<f64, CriticalError> {
    let jump = iv.ca.abs_diff(iv.cb);
    let mut iv = iv;
    // Narrow by the count first, so the root function varies over few decades.
    while jump == 1 && iv.b - iv.a > 1e-3 * iv.b {
        let m = if iv.a > 0.0 && iv.b > 4.0 * iv.a {
            (iv.a * iv.b).sqrt()
        } else {
            0.5 * (iv.a + iv.b)
        };
        let (m, cm) = count_near(c, m, iv.a, iv.b)?;
        if cm == iv.ca {
            iv.a = m;
        } else {
            iv.b = m;
        }
    }
    if jump % 2 == 1 {
        if let Some(x) = brent_polish(c, iv) {
            if verify(c, iv, x) {
                return Ok(x);
            }
        }
    }
    // Even multiplicity (no sign change) or a failed polish: bisection on the count alone.
    while iv.b - iv.a > 2.0 * f64::EPSILON * iv.b {
        let m = 0.5 * (iv.a + iv.b);
        if m <= iv.a || m >= iv.b {
            break;
        }
        // Within a few ulps of the root the count may be undecidable: then the interval is
        // as narrow as the arithmetic allows.
        let Ok((m, cm)) = count_near(c, m, iv.a, iv.b) else {
            break;
        };
        if cm == iv.ca {
            iv.a = m;
        } else {
            iv.b = m;
        }
    }
    Ok(0.5 * (iv.a + iv.b))
}

/// Brent on the scaled pole-free function; `None` if it cannot be evaluated or has no sign
/// change on the bracket.
fn brent_polish(c: &mut Counter, iv: Interval) -> Option<f64> {
    let lo = iv.a.max(f64::MIN_POSITIVE);
    let reference = pole_free_near(c, lo).ok()?.1;
    let mut f = |p: f64| -> Result<f64, CountError> {
        let (sign, log) = pole_free_near(c, p)?;
        if sign == 0.0 {
            return Ok(0.0);
        }
        Ok(sign * 10f64.powf((log - reference).clamp(-300.0, 300.0)))
    };
    match brent(&mut f, lo, iv.b, 1e-15, 0.0, 200) {
        Ok(z) => Some(z.x),
        Err(BracketError::NoSignChange { .. }) | Err(BracketError::Function(_)) => None,
    }
}

/// The pole-free function at `p`, nudged by a few ulps when `p` is exactly degenerate.
fn pole_free_near(c: &mut Counter, p: f64) -> Result<(f64, f64), CountError> {
    let mut last = None;
    for k in 0..6 {
        let q = p * (1.0 + 4.0 * f64::EPSILON * k as f64);
        match c.pole_free(q) {
            Ok(v) => return Ok(v),
            Err(e) => last = Some(e),
        }
    }
    Err(last.expect("attempted"))
}

/// The count jumps by the expected amount across `x`, 1e-9 relative each side (clipped to the
/// isolating interval, which holds no other root).
fn verify(c: &mut Counter, iv: Interval, x: f64) -> bool {
    if !(x >= iv.a && x <= iv.b) {
        return false;
    }
    let below = (x * (1.0 - 1e-9)).max(iv.a);
    let above = (x * (1.0 + 1e-9)).min(iv.b);
    let cb = if below == iv.a {
        Some(iv.ca)
    } else {
        c.count(below).ok()
    };
    let ca = if above == iv.b {
        Some(iv.cb)
    } else {
        c.count(above).ok()
    };
    cb == Some(iv.ca) && ca == Some(iv.cb)
}

/// `m` orthonormal null vectors (unscaled) of the branch at the root `p`.
fn mode_shapes(c: &mut Counter, p: f64, m: usize) -> Result<Vec<Vec<Complex64>>, CriticalError> {
    let branch = c.branch();
    let rotor = c.rotor();
    let nodes = rotor.node_count();
    let mut last = String::new();
    for k in 0..10 {
        // A polished root is singular to working precision and the LU refuses pivots below
        // `dofs * eps * max|K|`: step off by 1e-14, 4e-14, ... relative until it factorises.
        // The null vector moves by about the step times the condition of the eigenvector.
        let q = if k == 0 {
            p
        } else {
            p * (1.0 + 1e-14 * 4f64.powi(k - 1))
        };
        let vectors: Result<Vec<Vec<Complex64>>, String> = match branch.form {
            BranchForm::Plane => {
                let mut lu = BandLu::new::<4>(nodes);
                let k = c.matrix_plane(q).map_err(|e| CriticalError::Mode {
                    speed: p,
                    what: e.to_string(),
                })?;
                match k {
                    Some(k) => null_vectors(k, &mut lu, m, |i| {
                        is_fixed::<4, PlaneForm>(rotor, i / 4, i % 4)
                    })
                    .map_err(|e| e.to_string()),
                    None => Err("internal: no real-plane matrix".into()),
                }
            }
            _ => {
                let mut lu = BandLu::new::<2>(nodes);
                let k = c.matrix_complex(q).map_err(|e| CriticalError::Mode {
                    speed: p,
                    what: e.to_string(),
                })?;
                match k {
                    Some(k) => null_vectors(k, &mut lu, m, |i| {
                        is_fixed::<2, ComplexForm>(rotor, i / 2, i % 2)
                    })
                    .map_err(|e| e.to_string()),
                    None => Err("internal: no complex matrix".into()),
                }
            }
        };
        match vectors {
            Ok(vs) => {
                return Ok(vs.into_iter().map(|v| c.unscale(&v)).collect());
            }
            Err(e) => last = e,
        }
    }
    Err(CriticalError::Mode {
        speed: p,
        what: last,
    })
}
