//! The undamped critical speed map (API 684): the forward synchronous critical speeds of the
//! rotor with every bearing replaced by one isotropic, undamped, uncoupled spring, over a
//! sweep of that spring's stiffness, and where the rotor's own bearing stiffnesses cross it.
//!
//! # Method
//! At each stiffness `k` the rotor's bearings become `kxx = kyy = k` (every other coefficient
//! zero; rigid supports stay), so the rotor is isotropic and its forward synchronous
//! critical speeds are the roots of the forward branch, found and certified by the same
//! Wittrick-Williams search as [`critical_speeds`](crate::critical_speeds) (so they are
//! those of `dsm critical --direction forward` on that rotor, to the bit).
//!
//! An intersection of mode `i` with the stiffness `k_b(omega)` of bearing `b` in direction
//! `d` (`kxx` or `kyy`) is a speed `omega` with `omega = omega_i(k_b(omega))`, where
//! `omega_i(k)` is the exact `i`-th forward critical speed at stiffness `k` (a fresh
//! certified search at each evaluation, not an interpolation of the map). For a constant
//! bearing it is `omega_i(k_b)` itself. For a speed-dependent one `g(omega) =
//! omega_i(k_b(omega)) - omega` is sampled at [`SAMPLES`] speeds spaced logarithmically over
//! the speeds of the map (and at the bearing table's own speeds inside it), and every sign
//! change between neighbouring samples is polished by Brent's method to 1e-12 relative. Two
//! intersections of one mode closer together than a sampling step can be missed.
//!
//! Only intersections on the map are reported: `k_b(omega)` inside the swept stiffness range.
//! Where the rotor has several bearings, every bearing's curve is read against the curves of
//! the map, on which all bearings have the same stiffness (the API 684 reading): exact for
//! equal bearings, an estimate otherwise.
//!
//! # Limits
//! - `k -> infinity`: the bearings become pinned supports, and the curves level off at the
//!   forward critical speeds of the rotor pinned at its bearing nodes.
//! - `k -> 0`: a rotor held by its bearings alone becomes free-free. Its rigid-body modes
//!   (bounce, and rocking where the rotor's diametral inertia exceeds its polar inertia)
//!   remain on the map as its lowest curves, falling like `sqrt(k)`; the curves above them
//!   level off at the free-free elastic forward critical speeds.

use super::critical::{synchronous_roots, CriticalError, CriticalQuery, Direction};
use crate::model::{BearingCoefficients, BearingLaw, Rotor};
use crate::roots::bracket::{brent_from, BracketError};
#[cfg(feature = "parallel")]
use rayon::prelude::*;

/// Speeds at which a speed-dependent bearing's intersections are bracketed.
pub const SAMPLES: usize = 64;

/// Why a critical speed map could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UcsError {
    /// A stiffness of the sweep that is not positive and finite.
    #[error(
        "stiffness {stiffness} N/m: a bearing stiffness of the map must be positive and finite"
    )]
    InvalidStiffness {
        /// The stiffness [N/m].
        stiffness: f64,
    },
    /// A sweep without stiffnesses, or a count of zero modes.
    #[error("invalid query: {0}")]
    InvalidQuery(String),
    /// A rotor without bearings has nothing to sweep.
    #[error("the rotor has no bearings: the critical speed map replaces the bearings by springs of the swept stiffness")]
    NoBearings,
    /// The critical-speed search failed at one stiffness.
    #[error("with bearings of {stiffness} N/m: {source}")]
    Critical {
        /// The stiffness [N/m].
        stiffness: f64,
        /// The cause.
        source: CriticalError,
    },
}

/// A bearing's direct stiffness direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum StiffnessDirection {
    /// `kxx`.
    Xx,
    /// `kyy`.
    Yy,
}

impl StiffnessDirection {
    /// `"xx"` or `"yy"`.
    pub fn name(self) -> &'static str {
        match self {
            StiffnessDirection::Xx => "xx",
            StiffnessDirection::Yy => "yy",
        }
    }

    /// This direct stiffness of `c` [N/m].
    pub fn of(self, c: &BearingCoefficients) -> f64 {
        match self {
            StiffnessDirection::Xx => c.kxx,
            StiffnessDirection::Yy => c.kyy,
        }
    }
}

/// `rotor` with every bearing replaced by an isotropic, undamped, uncoupled spring of
/// stiffness `k` [N/m].
pub fn on_isotropic_springs(rotor: &Rotor, k: f64) -> Rotor {
    let mut r = rotor.clone();
    for b in &mut r.bearings {
        b.law = BearingLaw::Constant(BearingCoefficients {
            kxx: k,
            kyy: k,
            ..BearingCoefficients::default()
        });
    }
    r
}

/// The lowest `n` forward synchronous critical speeds [rad/s] of `rotor` on isotropic
/// springs of `k` [N/m] (fewer if it has fewer below [`MAX_SPEED`](super::MAX_SPEED)).
pub(crate) fn forward_speeds(rotor: &Rotor, k: f64, n: usize) -> Result<Vec<f64>, UcsError> {
    if !(k.is_finite() && k > 0.0) {
        return Err(UcsError::InvalidStiffness { stiffness: k });
    }
    let sprung = on_isotropic_springs(rotor, k);
    synchronous_roots(
        &sprung,
        CriticalQuery::First(n).direction(Direction::Forward),
    )
    .map(|roots| roots.into_iter().map(|r| r.speed).collect())
    .map_err(|source| UcsError::Critical {
        stiffness: k,
        source,
    })
}

/// Checks a sweep: stiffnesses positive and finite, at least one, at least one mode.
pub(crate) fn check(rotor: &Rotor, stiffnesses: &[f64], n: usize) -> Result<(), UcsError> {
    if rotor.bearings.is_empty() {
        return Err(UcsError::NoBearings);
    }
    if stiffnesses.is_empty() {
        return Err(UcsError::InvalidQuery(
            "a critical speed map needs at least one stiffness".into(),
        ));
    }
    if n == 0 {
        return Err(UcsError::InvalidQuery(
            "a count of 0 modes: ask for at least one".into(),
        ));
    }
    if let Some(&k) = stiffnesses.iter().find(|k| !(k.is_finite() && **k > 0.0)) {
        return Err(UcsError::InvalidStiffness { stiffness: k });
    }
    Ok(())
}

/// The forward critical speeds at every stiffness of the sweep (in parallel where the
/// `parallel` feature is on; the same numbers either way), calling `done(1)` as each is done.
pub(crate) fn map_speeds(
    rotor: &Rotor,
    stiffnesses: &[f64],
    n: usize,
    done: &(dyn Fn(usize) + Sync),
) -> Result<Vec<Vec<f64>>, UcsError> {
    let one = |&k: &f64| {
        let w = forward_speeds(rotor, k, n);
        done(1);
        w
    };
    #[cfg(feature = "parallel")]
    let all = stiffnesses.par_iter().map(one).collect();
    #[cfg(not(feature = "parallel"))]
    let all = stiffnesses.iter().map(one).collect();
    all
}

/// One crossing of a mode curve by a bearing's stiffness curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Crossing {
    /// The mode, from 1.
    pub mode: usize,
    /// The bearing's node.
    pub node: usize,
    /// Which direct stiffness.
    pub direction: StiffnessDirection,
    /// The speed [rad/s].
    pub speed: f64,
    /// The bearing's stiffness there [N/m].
    pub stiffness: f64,
}

/// The stiffness of one bearing in one direction, as a function of speed, with what makes
/// two of them the same function.
#[derive(Debug, Clone, PartialEq)]
enum Profile {
    Constant(f64),
    Table {
        speeds: Vec<f64>,
        values: Vec<f64>,
        law: BearingLaw,
    },
}

/// A crossing of one stiffness function: `(mode, speed [rad/s], stiffness [N/m])`.
type ModeCrossing = (usize, f64, f64);

fn profile(law: &BearingLaw, d: StiffnessDirection) -> Profile {
    match law {
        BearingLaw::Constant(c) => Profile::Constant(d.of(c)),
        BearingLaw::Table {
            speeds,
            coefficients,
            interpolation,
            extrapolation,
        } => Profile::Table {
            speeds: speeds.clone(),
            values: coefficients.iter().map(|c| d.of(c)).collect(),
            // Only the interpolation and extrapolation matter: a law with one coefficient.
            law: BearingLaw::Table {
                speeds: Vec::new(),
                coefficients: Vec::new(),
                interpolation: *interpolation,
                extrapolation: *extrapolation,
            },
        },
        // A model: sampled over the map's speeds like a table without table speeds.
        BearingLaw::ShortJournal(_) => Profile::Table {
            speeds: Vec::new(),
            values: Vec::new(),
            law: law.clone(),
        },
    }
}

/// Every intersection of the `n` mode curves with the direct stiffnesses `kxx`, `kyy` of
/// every bearing of `rotor`, on the map `[k_lo, k_hi]` [N/m] whose speeds span
/// `[w_lo, w_hi]` [rad/s] (see the module documentation), by mode, then bearing, then
/// direction.
pub(crate) fn crossings(
    rotor: &Rotor,
    n: usize,
    (k_lo, k_hi): (f64, f64),
    (w_lo, w_hi): (f64, f64),
) -> Result<Vec<Crossing>, UcsError> {
    let on_map = |k: f64| k >= k_lo && k <= k_hi;
    // Equal stiffness functions (both directions of an isotropic bearing, equal bearings)
    // are solved once.
    let mut solved: Vec<(Profile, Vec<ModeCrossing>)> = Vec::new();
    let mut out = Vec::new();
    for b in &rotor.bearings {
        for d in [StiffnessDirection::Xx, StiffnessDirection::Yy] {
            let p = profile(&b.law, d);
            let found = match solved.iter().find(|(q, _)| *q == p) {
                Some((_, f)) => f.clone(),
                None => {
                    let f = match &p {
                        Profile::Constant(k) if on_map(*k) => forward_speeds(rotor, *k, n)?
                            .into_iter()
                            .enumerate()
                            .map(|(i, w)| (i + 1, w, *k))
                            .collect(),
                        Profile::Constant(_) => Vec::new(),
                        Profile::Table { speeds, .. } => {
                            let k_of = |w: f64| d.of(&b.at(w));
                            table_crossings(rotor, n, &k_of, speeds, on_map, (w_lo, w_hi))?
                        }
                    };
                    solved.push((p, f.clone()));
                    f
                }
            };
            out.extend(found.into_iter().map(|(mode, speed, stiffness)| Crossing {
                mode,
                node: b.node,
                direction: d,
                speed,
                stiffness,
            }));
        }
    }
    out.sort_by_key(|c| c.mode);
    Ok(out)
}

/// The crossings `(mode, speed, stiffness)` of a speed-dependent stiffness `k_of(omega)`
/// [N/m] with the mode curves: sampled, then polished by Brent.
fn table_crossings(
    rotor: &Rotor,
    n: usize,
    k_of: &dyn Fn(f64) -> f64,
    table: &[f64],
    on_map: impl Fn(f64) -> bool,
    (w_lo, w_hi): (f64, f64),
) -> Result<Vec<ModeCrossing>, UcsError> {
    if !(w_lo > 0.0 && w_hi >= w_lo) {
        return Ok(Vec::new());
    }
    let ratio = w_hi / w_lo;
    let mut ws: Vec<f64> = (0..SAMPLES)
        .map(|j| w_lo * ratio.powf(j as f64 / (SAMPLES - 1) as f64))
        .chain(table.iter().copied().filter(|w| *w > w_lo && *w < w_hi))
        .collect();
    ws.sort_by(f64::total_cmp);
    ws.dedup();
    // At each sample on the map: the stiffness there and every mode's critical speed.
    let mut samples: Vec<(f64, Option<Vec<f64>>)> = Vec::with_capacity(ws.len());
    for &w in &ws {
        let k = k_of(w);
        let speeds = if on_map(k) {
            Some(forward_speeds(rotor, k, n)?)
        } else {
            None
        };
        samples.push((w, speeds));
    }
    let mut out = Vec::new();
    if let Some((w, Some(s))) = samples.last() {
        for (i, x) in s.iter().enumerate() {
            if x == w {
                out.push((i + 1, *w, k_of(*w)));
            }
        }
    }
    for pair in samples.windows(2) {
        let [(wa, Some(sa)), (wb, Some(sb))] = pair else {
            continue;
        };
        for mode in 1..=n.min(sa.len()).min(sb.len()) {
            let (ga, gb) = (sa[mode - 1] - wa, sb[mode - 1] - wb);
            if ga == 0.0 {
                out.push((mode, *wa, k_of(*wa)));
                continue;
            }
            if ga.signum() == gb.signum() || gb == 0.0 {
                continue; // gb == 0 is the next pair's ga
            }
            let g = |w: f64| -> Result<f64, UcsError> {
                let s = forward_speeds(rotor, k_of(w), mode)?;
                s.get(mode - 1)
                    .map(|x| x - w)
                    .ok_or(UcsError::InvalidQuery(format!(
                        "mode {mode} above the search range at {w} rad/s"
                    )))
            };
            match brent_from(g, (*wa, ga), (*wb, gb), 1e-12, 0.0, 100) {
                Ok(z) => out.push((mode, z.x, k_of(z.x))),
                Err(BracketError::Function(e)) => return Err(e),
                // Unreachable with a sign change; no crossing is invented.
                Err(_) => {}
            }
        }
    }
    Ok(out)
}
