//! Completeness of the certified root search: on random rotors (steps, hollow sections, all
//! four beam theories, disks, isotropic and symmetric anisotropic bearings, rigid supports)
//! the critical speeds and whirl speeds below a bound match, one to one, those of the
//! independent consistent finite-element model (`fe`, Nelson elements, shares no
//! formula with the dynamic stiffness kernels) refined until it has converged below that
//! bound: no root missed, none invented.
//!
//! The bound is chosen where the FE model has converged (12 and 6 finite elements per shaft
//! element agree to 1e-4) and in a gap between roots, so that a root cannot sit on the boundary.
//! On average about 5 critical speeds a rotor are compared (measured over the 200 cases; a few
//! rotors have no converged root in a clear gap and compare none).

mod common;

use common::Rng;

use dsm_runtime::fe::{self, FeModel, Mesh};
use dsm_runtime::CountError;
use dsm_runtime::*;
use dsm_runtime::{critical_speeds, whirl_speeds, CriticalError, CriticalQuery, CriticalSpeed};
use proptest::prelude::*;

/// A random supported rotor (never free: two bearings, two pinned supports, a clamped end, or
/// a pinned support and a bearing).
fn random_rotor(seed: u64) -> Rotor {
    let mut g = Rng(seed ^ 0x5DEE_CE66_D1CE_4E5B);
    for _ in 0..3 {
        g.unit();
    }
    let theory = BeamTheory::ALL[g.below(4)];
    let mat = Material::with_poisson(
        g.range(1.6e11, 2.2e11),
        g.range(2700.0, 8000.0),
        g.range(0.25, 0.33),
    )
    .unwrap();
    let n_el = 1 + g.below(4);
    let elements: Vec<ShaftElement> = (0..n_el)
        .map(|_| {
            let od = g.range(0.015, 0.08);
            let id = if g.unit() < 0.5 {
                0.0
            } else {
                od * g.range(0.2, 0.8)
            };
            ShaftElement::new(g.range(0.05, 0.6), od, id, mat, None, theory).unwrap()
        })
        .collect();
    let nodes = n_el + 1;
    let mut disks = Vec::new();
    for node in 0..nodes {
        if g.unit() < 0.35 {
            let m = g.range(0.5, 20.0);
            let r = g.range(0.03, 0.15);
            let jd = m * r * r / 4.0;
            disks.push(Disk::new(node, m, jd, 2.0 * jd * g.range(0.5, 1.0)).unwrap());
        }
    }
    let anisotropic = g.unit() < 0.5;
    let bearing = |g: &mut Rng, node: usize| {
        let kxx = g.log_range(1e5, 1e8);
        let c = if anisotropic {
            let kyy = kxx * g.range(0.2, 1.0);
            let kxy = g.range(-0.4, 0.4) * (kxx * kyy).sqrt();
            BearingCoefficients {
                kxx,
                kyy,
                kxy,
                kyx: kxy,
                cxx: 100.0,
                cyy: 50.0,
                ..Default::default()
            }
        } else {
            BearingCoefficients {
                kxx,
                kyy: kxx,
                cxx: 300.0,
                cyy: 300.0,
                ..Default::default()
            }
        };
        Bearing::constant(node, c).unwrap()
    };
    let two = |g: &mut Rng| {
        let a = g.below(nodes);
        let mut b = g.below(nodes - 1);
        if b >= a {
            b += 1;
        }
        (a, b)
    };
    let (mut bearings, mut supports) = (Vec::new(), Vec::new());
    match if nodes == 2 { g.below(3) } else { g.below(4) } {
        0 => {
            let (a, b) = two(&mut g);
            bearings.push(bearing(&mut g, a));
            bearings.push(bearing(&mut g, b));
        }
        1 => {
            let (a, b) = two(&mut g);
            supports.push(Support {
                node: a,
                kind: SupportKind::Pinned,
            });
            supports.push(Support {
                node: b,
                kind: SupportKind::Pinned,
            });
        }
        2 => {
            let end = if g.unit() < 0.5 { 0 } else { nodes - 1 };
            supports.push(Support {
                node: end,
                kind: SupportKind::Clamped,
            });
            if g.unit() < 0.5 {
                let other = if end == 0 {
                    1 + g.below(nodes - 1)
                } else {
                    g.below(nodes - 1)
                };
                bearings.push(bearing(&mut g, other));
            }
        }
        _ => {
            let (a, b) = two(&mut g);
            supports.push(Support {
                node: a,
                kind: SupportKind::Pinned,
            });
            bearings.push(bearing(&mut g, b));
        }
    }
    Rotor::new("random", elements, disks, bearings, supports, vec![]).unwrap()
}

/// Finite elements per shaft element of the fine FE mesh (the coarse one has half): dense
/// FE eigenproblems dominate the run time, the DSM search takes about 2 ms a rotor.
const FINE: usize = 12;

/// FE roots (critical speeds, or whirl speeds `|lambda|` at `spin`), ascending.
fn fe_roots(rotor: &Rotor, per_element: usize, spin: Option<f64>) -> Vec<f64> {
    let model = FeModel::new(rotor, &Mesh::Uniform(per_element)).unwrap();
    let mut v: Vec<f64> = match (rotor.is_isotropic(), spin) {
        (true, None) => {
            let mut v = fe::critical_speeds(&model, fe::Whirl::Forward).unwrap();
            v.extend(fe::critical_speeds(&model, fe::Whirl::Backward).unwrap());
            v
        }
        (false, None) => fe::critical_speeds_real_plane(&model)
            .unwrap()
            .iter()
            .map(|c| c.speed)
            .collect(),
        (true, Some(s)) => {
            let w = fe::whirl_speeds(&model, s).unwrap();
            w.forward
                .iter()
                .chain(&w.backward)
                .map(|x| x.abs())
                .collect()
        }
        (false, Some(s)) => fe::whirl_speeds_real_plane(&model, s)
            .unwrap()
            .iter()
            .map(|c| c.speed)
            .collect(),
    };
    v.sort_by(f64::total_cmp);
    v
}

/// Checks the DSM roots `dsm` (the lowest ones, ascending) against the FE model.
fn matches_fe(
    rotor: &Rotor,
    dsm: &[f64],
    spin: Option<f64>,
    what: &str,
) -> Result<usize, TestCaseError> {
    let fine = fe_roots(rotor, FINE, spin);
    let coarse = fe_roots(rotor, FINE / 2, spin);
    // Converged: the two meshes agree to 1e-4 on every root up to n.
    let mut n = 0;
    while n < dsm.len()
        && n < fine.len()
        && n < coarse.len()
        && ((fine[n] - coarse[n]) / fine[n]).abs() < 1e-4
    {
        n += 1;
    }
    // Largest m <= n with a clear gap after root m - 1 (DSM and FE): the bound goes there.
    let gap = 4e-3;
    let next = |m: usize| -> f64 {
        let d = dsm.get(m).copied().unwrap_or(f64::INFINITY);
        let f = fine.get(m).copied().unwrap_or(f64::INFINITY);
        d.min(f)
    };
    let m = (1..=n).rev().find(|&m| next(m) > dsm[m - 1] * (1.0 + gap));
    let Some(m) = m else {
        return Ok(0);
    };
    let bound = 0.5 * (dsm[m - 1] + next(m).min(dsm[m - 1] * 1.5));
    let fe_below = fine.iter().filter(|&&x| x < bound).count();
    let dsm_below = dsm.iter().filter(|&&x| x < bound).count();
    prop_assert_eq!(dsm_below, m);
    prop_assert_eq!(
        fe_below,
        m,
        "{}: FE has {} roots below {}, DSM {}: dsm {:?} fe {:?}",
        what,
        fe_below,
        bound,
        m,
        dsm,
        &fine[..fine.len().min(12)]
    );
    for k in 0..m {
        let tol = 2e-4_f64.max(4.0 * ((fine[k] - coarse[k]) / fine[k]).abs());
        let rel = ((dsm[k] - fine[k]) / fine[k]).abs();
        prop_assert!(
            rel < tol,
            "{}: root {} dsm {} fe {} (rel {:e})",
            what,
            k + 1,
            dsm[k],
            fine[k],
            rel
        );
    }
    Ok(m)
}

/// The critical speeds, or `None` where dsm reports (as a typed error, never a number) that it
/// cannot separate a root from an element's clamped-clamped pole in double precision: high
/// modes of a clamped Euler-Bernoulli element converge exponentially to its clamped-clamped
/// poles. The error must then name a speed where the converged FE model has a root.
fn criticals_or_pole_clash(
    rotor: &Rotor,
    r: Result<Vec<CriticalSpeed>, CriticalError>,
) -> Result<Option<Vec<f64>>, TestCaseError> {
    match r {
        Ok(v) => Ok(Some(v.iter().map(|c| c.speed).collect())),
        Err(CriticalError::Count {
            speed,
            source: CountError::Degenerate { .. },
        }) => {
            let fine = fe_roots(rotor, FINE, None);
            let coarse = fe_roots(rotor, FINE / 2, None);
            // Within the FE model's own discretisation error (fine vs coarse mesh, as in
            // `matches_fe`): these are high modes.
            prop_assert!(
                fine.iter().zip(&coarse).any(|(f, c)| {
                    let tol = 1e-4_f64.max(4.0 * ((f - c) / f).abs());
                    ((f - speed) / f).abs() < tol
                }),
                "degenerate count at {} rad/s with no FE root there: {:?}",
                speed,
                fine
            );
            Ok(None)
        }
        Err(e) => Err(TestCaseError::fail(format!("{e}"))),
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 200,
        rng_seed: common::rotor_seed(),
        ..ProptestConfig::default()
    })]

    #[test]
    fn critical_and_whirl_speeds_match_a_converged_fe_model(seed in any::<u64>()) {
        let rotor = random_rotor(seed);
        let Some(crit) = criticals_or_pole_clash(&rotor, critical_speeds(&rotor, CriticalQuery::First(10)))? else {
            return Ok(());
        };
        prop_assert!(crit.windows(2).all(|p| p[0] <= p[1]));
        matches_fe(&rotor, &crit, None, "critical")?;
        // Whirl speeds at a random spin on every fourth rotor (the FE quadratic eigenproblem
        // is the slow part).
        if seed % 4 == 0 {
            let spin = (seed % 1000) as f64 * 3.0;
            let ws: Vec<f64> = whirl_speeds(&rotor, spin, CriticalQuery::First(10)).unwrap().iter().map(|w| w.speed).collect();
            matches_fe(&rotor, &ws, Some(spin), "whirl")?;
        }
    }
}

/// Regression: a cantilever whose root the bisection met within the inertia's zero band
/// (the count was undecidable at 32 nearby points with fixed steps; geometric steps escape).
#[test]
fn a_root_on_a_bisection_point_is_found() {
    let rotor = random_rotor(10589408537405984848);
    let crit = critical_speeds(&rotor, CriticalQuery::First(10)).unwrap();
    assert!(!crit.is_empty());
    assert!(crit.windows(2).all(|p| p[0].speed <= p[1].speed));
}

/// A clamped Euler-Bernoulli element with a bearing at its free end: its 9th to 12th roots
/// lie within ~1e-6 of the element's clamped-clamped poles near 2.02e6 and 3.02e6 rad/s
/// (clamped-free and clamped-clamped frequencies converge exponentially). Found by the
/// proptest above; until the count's matrices were equilibrated (`Counter`'s fixed diagonal
/// scaling) the inertia could not resolve them in f64 and dsm reported a typed count error.
/// Now all twelve are found and agree with the 40-digit evaluation of
/// `bench/reference/critical_mp.py` (measured: 2.2e-13 up to the 8th, 3.5e-12 next to the
/// pole, 8.8e-11 for the 11th).
#[test]
// The references are quoted to all the digits they were computed to.
#[allow(clippy::excessive_precision)]
fn roots_next_to_an_element_pole_are_resolved() {
    let rotor = random_rotor(3108519673037066343);
    let reference = [
        35622.8139517716732452812692921,
        35663.4222188934364683564386555,
        223063.420546896293404897091853,
        223069.911100149438205429204719,
        624572.481719944470772236475095,
        624574.79961826091981310482831,
        1223910.34059306152211064304496,
        1223911.52341818884963867175485,
        2023210.5852870122139554190387,
        2023211.30081508620899369039473,
        3022325.85194713398558193422133,
        3022326.33093605965152482899109,
    ];
    let found = critical_speeds(&rotor, CriticalQuery::First(12)).unwrap();
    assert_eq!(found.len(), 12);
    for (c, r) in found.iter().zip(reference) {
        let rel = ((c.speed - r) / r).abs();
        assert!(rel < 2e-10, "{} vs {r}: {rel:e}", c.speed);
    }
}
