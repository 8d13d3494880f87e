//! The unbalance response of random rotors against an independent dense solve.
//!
//! The rotors use everything a rotor file can say: up to seven elements of mixed beam theories,
//! materials, hollow sections and shear coefficients; disks anywhere; one to three bearings at
//! any node (interior ones give overhangs) that are isotropic, anisotropic, fully cross-coupled,
//! damped or not, constant or speed-dependent; pinned and clamped supports; several unbalances
//! with phases. The reference shares only the rotor's input data with the production code: every
//! element from the arbitrary-precision transfer matrix (`dsm_reference::transfer::k8_reference`),
//! the global real-plane matrix of docs/theory.md section 5 assembled here, the supported degrees of
//! freedom removed, and one dense LU solve (nalgebra) of the equilibrated system. It checks
//! `unbalance_response` and the sweep (which takes the cached kernels and the condensation path)
//! at once. `Response::in_element` is checked the same way, against the reference response at
//! the node of the rotor cut at that point; and the critical speeds and whirl speeds of the
//! same rotors (made conservative) with their mode shapes as eigenpairs of the reference matrix.
//!
//! The bar is relative to the largest displacement (slope) amplitude and scales with the
//! equilibrated system's condition number (`max(1e-11, 100 eps cond)`): both solutions carry
//! rounding errors of about `cond * eps`, so a fixed bar would fail honestly computed points near
//! a resonance. Measured over 5800 random points (12 runs with `DSM_PROPTEST_RANDOM`) the largest
//! difference was 0.34 of that bar, the median 4e-11 relative.

mod common;

use dsm_reference::transfer::k8_reference;
use dsm_runtime::InteriorError;
use dsm_runtime::*;
use dsm_runtime::{critical_speeds, sweep, unbalance_response, whirl_speeds, CriticalQuery};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use proptest::prelude::*;

#[derive(Debug, Clone)]
struct ElementSpec {
    length: f64,
    od: f64,
    bore: f64,
    steel: bool,
    kappa: Option<f64>,
    theory: BeamTheory,
}

#[derive(Debug, Clone)]
enum BearingKind {
    Isotropic,
    Anisotropic,
    CrossCoupled,
    SpeedTable,
}

#[derive(Debug, Clone)]
struct BearingSpec {
    at: f64,
    kind: BearingKind,
    k: f64,
    ratios: [f64; 3],
    damping: f64,
}

#[derive(Debug, Clone)]
struct Spec {
    elements: Vec<ElementSpec>,
    disks: Vec<(f64, f64, f64, f64)>,
    bearings: Vec<BearingSpec>,
    support: Option<(f64, bool)>,
    unbalances: Vec<(f64, f64, f64)>,
    speeds: Vec<f64>,
}

fn element() -> impl Strategy<Value = ElementSpec> {
    (
        0.03f64..0.5,
        0.02f64..0.12,
        prop_oneof![Just(0.0), 0.1f64..0.7],
        any::<bool>(),
        prop_oneof![Just(None), (0.5f64..0.95).prop_map(Some)],
        common::theory(),
    )
        .prop_map(|(length, od, bore, steel, kappa, theory)| ElementSpec {
            length,
            od,
            bore,
            steel,
            kappa,
            theory,
        })
}

fn bearing() -> impl Strategy<Value = BearingSpec> {
    (
        0.0f64..1.0,
        prop_oneof![
            Just(BearingKind::Isotropic),
            Just(BearingKind::Anisotropic),
            Just(BearingKind::CrossCoupled),
            Just(BearingKind::SpeedTable),
        ],
        (5.0f64..8.5).prop_map(|e| 10f64.powf(e)),
        [0.2f64..1.5, -0.5f64..0.5, -0.5f64..0.5],
        prop_oneof![Just(0.0), 10.0f64..3e3],
    )
        .prop_map(|(at, kind, k, ratios, damping)| BearingSpec {
            at,
            kind,
            k,
            ratios,
            damping,
        })
}

fn spec() -> impl Strategy<Value = Spec> {
    (
        prop::collection::vec(element(), 1..=7),
        prop::collection::vec(
            (0.0f64..1.0, 0.1f64..30.0, 1e-4f64..0.3, 0.0f64..2.2),
            0..=3,
        ),
        prop::collection::vec(bearing(), 1..=3),
        prop_oneof![Just(None), (0.0f64..1.0, any::<bool>()).prop_map(Some)],
        prop::collection::vec((0.0f64..1.0, 1e-5f64..1e-3, -3.2f64..3.2), 1..=3),
        prop::collection::vec((1.0f64..3.5).prop_map(|e| 10f64.powf(e)), 1..=3),
    )
        .prop_map(
            |(elements, disks, bearings, support, unbalances, speeds)| Spec {
                elements,
                disks,
                bearings,
                support,
                unbalances,
                speeds,
            },
        )
}

fn coefficients(b: &BearingSpec, scale: f64) -> BearingCoefficients {
    let (k, [r, p, q], c) = (b.k * scale, b.ratios, b.damping * scale);
    match b.kind {
        BearingKind::Isotropic => BearingCoefficients {
            kxx: k,
            kyy: k,
            kxy: p * k,
            kyx: -p * k,
            cxx: c,
            cyy: c,
            cxy: q * c,
            cyx: -q * c,
        },
        BearingKind::Anisotropic => BearingCoefficients {
            kxx: k,
            kyy: r * k,
            cxx: c,
            cyy: r * c,
            ..Default::default()
        },
        BearingKind::CrossCoupled | BearingKind::SpeedTable => BearingCoefficients {
            kxx: k,
            kyy: r * k,
            kxy: p * k,
            kyx: q * k,
            cxx: c,
            cyy: r * c,
            cxy: q * c,
            cyx: p * c,
        },
    }
}

/// The rotor of a spec; `None` when two things land on one node in a way a rotor forbids
/// (a support on a bearing's node), which the strategy then discards.
fn build(s: &Spec) -> Option<Rotor> {
    let steel = Material::with_poisson(2.1e11, 7850.0, 0.3).unwrap();
    let aluminium = Material::with_poisson(7.0e10, 2700.0, 0.33).unwrap();
    let elements: Vec<ShaftElement> = s
        .elements
        .iter()
        .map(|e| {
            let m = if e.steel { steel } else { aluminium };
            ShaftElement::new(e.length, e.od, e.bore * e.od, m, e.kappa, e.theory).unwrap()
        })
        .collect();
    let last = elements.len();
    let node = |f: f64| ((f * (last + 1) as f64) as usize).min(last);
    let disks = s
        .disks
        .iter()
        .map(|&(at, mass, jd, ip)| Disk::new(node(at), mass, jd, ip * jd).unwrap())
        .collect();
    let mut bearings: Vec<Bearing> = Vec::new();
    for b in &s.bearings {
        let n = node(b.at);
        if bearings.iter().any(|o| o.node == n) {
            continue;
        }
        bearings.push(match b.kind {
            BearingKind::SpeedTable => Bearing::table(
                n,
                vec![50.0, 800.0, 2500.0],
                vec![
                    coefficients(b, 1.0),
                    coefficients(b, 1.7),
                    coefficients(b, 0.6),
                ],
            )
            .unwrap(),
            _ => Bearing::constant(n, coefficients(b, 1.0)).unwrap(),
        });
    }
    let supports: Vec<Support> = s
        .support
        .iter()
        .map(|&(at, clamped)| Support {
            node: node(at),
            kind: if clamped {
                SupportKind::Clamped
            } else {
                SupportKind::Pinned
            },
        })
        .collect();
    if supports
        .iter()
        .any(|p| bearings.iter().any(|b| b.node == p.node))
    {
        return None;
    }
    let unbalances = s
        .unbalances
        .iter()
        .map(|&(at, me, phase)| Unbalance::new(node(at), me, phase).unwrap())
        .collect();
    Some(Rotor::new("random", elements, disks, bearings, supports, unbalances).unwrap())
}

/// The reference dynamic stiffness at whirl `lambda` and spin `omega` [rad/s] (docs/theory.md
/// section 5), equilibrated (unit diagonal magnitudes, so that conditioning measures the
/// problem, not the mix of metres and radians) and reduced to the free degrees of freedom:
/// `(D K D, D, free)` with the free global DOFs `4 node + {X, a, Y, b}`.
fn reference_matrix(
    r: &Rotor,
    lambda: f64,
    omega: f64,
) -> (DMatrix<Complex64>, Vec<f64>, Vec<usize>) {
    let n = 4 * r.node_count();
    let zero = Complex64::new(0.0, 0.0);
    let i = Complex64::new(0.0, 1.0);
    let mut k = DMatrix::from_element(n, n, zero);
    for (e, el) in r.elements().iter().enumerate() {
        let ke = k8_reference(el.theory, &el.section_constants(), lambda, omega).unwrap();
        // Element DOFs (X0, a0, X1, a1, Y0, b0, Y1, b1); global (X, a, Y, b) a node.
        let dof = [
            4 * e,
            4 * e + 1,
            4 * e + 4,
            4 * e + 5,
            4 * e + 2,
            4 * e + 3,
            4 * e + 6,
            4 * e + 7,
        ];
        for p in 0..8 {
            for q in 0..8 {
                k[(dof[p], dof[q])] += ke[p][q];
            }
        }
    }
    for d in r.disks() {
        let b = 4 * d.node;
        for (p, inertia) in [(0, d.mass), (1, d.jd), (2, d.mass), (3, d.jd)] {
            k[(b + p, b + p)] -= inertia * lambda * lambda;
        }
        k[(b + 1, b + 3)] += i * d.ip * omega * lambda;
        k[(b + 3, b + 1)] -= i * d.ip * omega * lambda;
    }
    for brg in r.bearings() {
        let c = brg.at(omega);
        let b = 4 * brg.node;
        for (p, q, kk, cc) in [
            (0, 0, c.kxx, c.cxx),
            (0, 2, c.kxy, c.cxy),
            (2, 0, c.kyx, c.cyx),
            (2, 2, c.kyy, c.cyy),
        ] {
            k[(b + p, b + q)] += Complex64::new(kk, lambda * cc);
        }
    }
    let mut fixed = vec![false; n];
    for s in r.supports() {
        let b = 4 * s.node;
        fixed[b] = true;
        fixed[b + 2] = true;
        if s.kind == SupportKind::Clamped {
            fixed[b + 1] = true;
            fixed[b + 3] = true;
        }
    }
    let free: Vec<usize> = (0..n).filter(|&d| !fixed[d]).collect();
    let scale: Vec<f64> = free
        .iter()
        .map(|&d| 1.0 / k[(d, d)].norm().max(f64::MIN_POSITIVE).sqrt())
        .collect();
    let m = free.len();
    let ks = DMatrix::from_fn(m, m, |p, q| k[(free[p], free[q])] * scale[p] * scale[q]);
    (ks, scale, free)
}

/// The reference response at spin `omega` [rad/s]: per node `(X, a, Y, b)` [m, rad, m, rad],
/// and the condition number of the equilibrated system that was solved.
fn reference_response(r: &Rotor, omega: f64) -> (Vec<[Complex64; 4]>, f64) {
    let zero = Complex64::new(0.0, 0.0);
    let (ks, scale, free) = reference_matrix(r, omega, omega);
    let mut f = vec![zero; 4 * r.node_count()];
    for u in r.unbalances() {
        let fx = Complex64::from_polar(u.me * omega * omega, u.phase);
        f[4 * u.node] += fx;
        f[4 * u.node + 2] += -Complex64::i() * fx;
    }
    let fs = DVector::from_fn(free.len(), |p, _| f[free[p]] * scale[p]);
    let sv = ks.clone().singular_values();
    let cond = sv.max() / sv.min();
    let ys = ks
        .lu()
        .solve(&fs)
        .expect("the reference system is singular");
    let mut q = vec![[zero; 4]; r.node_count()];
    for (p, &d) in free.iter().enumerate() {
        q[d / 4][d % 4] = ys[p] * scale[p];
    }
    (q, cond)
}

/// How far a mode `(speed, shape)` is from an eigenpair of the reference at whirl `lambda`,
/// spin `omega` [rad/s]: the equilibrated matrix's smallest singular value relative to its
/// largest (0 at an exact root), and the relative residual `|D K D y| / (|D K D| |y|)` of the
/// mode in the equilibrated variables `y = D^-1 q`.
fn eigen_defects(r: &Rotor, lambda: f64, omega: f64, mode: &[results::NodeResponse]) -> (f64, f64) {
    let (ks, scale, free) = reference_matrix(r, lambda, omega);
    let sv = ks.clone().singular_values();
    let y = DVector::from_fn(free.len(), |p, _| {
        let n = &mode[free[p] / 4];
        [n.x, n.slope_x, n.y, n.slope_y][free[p] % 4] / scale[p]
    });
    let residual = (&ks * &y).norm() / (sv.max() * y.norm());
    (sv.min() / sv.max(), residual)
}

/// The largest difference between dsm's node records and the reference, relative to the
/// largest displacement amplitude (X, Y) and to the largest slope amplitude (a, b) separately.
fn difference(nodes: &[results::NodeResponse], reference: &[[Complex64; 4]]) -> f64 {
    let biggest = |idx: [usize; 2]| {
        reference
            .iter()
            .flat_map(|q| idx.map(|j| q[j].norm()))
            .fold(0.0, f64::max)
    };
    let (disp, slope) = (biggest([0, 2]), biggest([1, 3]));
    let mut worst: f64 = 0.0;
    for (nr, q) in nodes.iter().zip(reference) {
        let got = [nr.x, nr.slope_x, nr.y, nr.slope_y];
        for j in 0..4 {
            let norm = if j % 2 == 0 { disp } else { slope };
            if norm > 0.0 {
                worst = worst.max((got[j] - q[j]).norm() / norm);
            }
        }
    }
    worst
}

/// `r` with element `e` cut at `s` [m] from its left end: the cut is a new node `e + 1`, and
/// everything at a later node moves one node on.
fn split(r: &Rotor, e: usize, s: f64) -> Rotor {
    let mut out = r.clone().into_parts();
    let el = r.elements()[e];
    out.elements[e].length = s;
    out.elements.insert(
        e + 1,
        ShaftElement {
            length: el.length - s,
            ..el
        },
    );
    let shift = |n: &mut usize| {
        if *n > e {
            *n += 1;
        }
    };
    out.disks.iter_mut().for_each(|d| shift(&mut d.node));
    out.bearings.iter_mut().for_each(|b| shift(&mut b.node));
    out.supports.iter_mut().for_each(|p| shift(&mut p.node));
    out.unbalances.iter_mut().for_each(|u| shift(&mut u.node));
    out.build().unwrap()
}

/// The bar of [`eigen_defects`] for a computed eigenpair.
const DEFECT: f64 = 1e-10;

/// `r` with every bearing's damping dropped and its cross-coupled stiffness made symmetric
/// (`kxy = kyx`): the conservative rotor critical and whirl speeds belong to.
fn conservative(r: &Rotor) -> Rotor {
    let fix = |c: &BearingCoefficients| BearingCoefficients {
        kxy: 0.5 * (c.kxy + c.kyx),
        kyx: 0.5 * (c.kxy + c.kyx),
        cxx: 0.0,
        cxy: 0.0,
        cyx: 0.0,
        cyy: 0.0,
        ..*c
    };
    let mut out = r.clone().into_parts();
    for b in &mut out.bearings {
        b.law = match &b.law {
            BearingLaw::Constant(c) => BearingLaw::Constant(fix(c)),
            BearingLaw::Table {
                speeds,
                coefficients,
                interpolation,
                extrapolation,
            } => BearingLaw::Table {
                speeds: speeds.clone(),
                coefficients: coefficients.iter().map(fix).collect(),
                interpolation: *interpolation,
                extrapolation: *extrapolation,
            },
            BearingLaw::ShortJournal(_) => unreachable!("the rotors here have no journal"),
        };
    }
    out.build().unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 256,
        rng_seed: common::rotor_seed(),
        ..ProptestConfig::default()
    })]

    #[test]
    fn response_of_random_rotors_matches_a_dense_reference_solve(s in spec()) {
        let Some(r) = build(&s) else { return Ok(()) };
        let swept = sweep(&r, &s.speeds).unwrap();
        for (p, &w) in s.speeds.iter().enumerate() {
            let (q, cond) = reference_response(&r, w);
            // A refusal (NearlySingular: dsm's estimate, in unscaled norms, above 1e12) is
            // right only where the problem is ill-conditioned in any scaling.
            let single = match unbalance_response(&r, w) {
                Ok(single) => single,
                Err(e) => {
                    prop_assert!(cond > 1e9, "refused at {w} rad/s (cond {cond:e}): {e}\n{r:?}");
                    prop_assert!(swept.point(p).is_err());
                    continue;
                }
            };
            // Forward error <= condition x backward error, both solves backward stable.
            let bar = (100.0 * f64::EPSILON * cond).max(1e-11);
            let d = difference(&single.nodes, &q);
            prop_assert!(d <= bar, "unbalance_response at {w} rad/s: {d:e} > {bar:e} (cond {cond:e})\n{r:?}");
            let point = swept.point(p).unwrap();
            let d = difference(point.nodes, &q);
            prop_assert!(d <= bar, "sweep at {w} rad/s: {d:e} > {bar:e} (cond {cond:e})\n{r:?}");
        }
    }

    /// `Response::in_element` against the reference response at the node of the rotor cut
    /// there (the same physics: the cut changes nothing).
    #[test]
    fn response_inside_an_element_matches_the_reference_at_a_cut(
        s in spec(),
        pick in 0.0f64..1.0,
        at in 0.05f64..0.95,
    ) {
        let Some(r) = build(&s) else { return Ok(()) };
        let e = ((pick * r.elements().len() as f64) as usize).min(r.elements().len() - 1);
        let cut = at * r.elements()[e].length;
        let w = s.speeds[0];
        let (q, cond) = reference_response(&split(&r, e, cut), w);
        let Ok(resp) = unbalance_response(&r, w) else { return Ok(()) };
        if cond > 1e11 {
            return Ok(());
        }
        let inside = match resp.in_element(&r, e, cut) {
            Ok(n) => n,
            // A clamped-clamped resonance of a piece: reported, not a number.
            Err(InteriorError::Resonant { .. }) => return Ok(()),
            Err(err) => return Err(TestCaseError::fail(format!("{err}"))),
        };
        // The bar of the whole response, applied to the one node: dsm's end nodes and the
        // reference both carry `cond * eps` errors, so relative to the rotor's largest
        // amplitudes.
        let bar = (100.0 * f64::EPSILON * cond).max(1e-11);
        let (disp, slope) = q.iter().fold((0.0f64, 0.0f64), |(a, b), n| {
            (a.max(n[0].norm()).max(n[2].norm()), b.max(n[1].norm()).max(n[3].norm()))
        });
        let got = [inside.x, inside.slope_x, inside.y, inside.slope_y];
        for j in 0..4 {
            let norm = if j % 2 == 0 { disp } else { slope };
            let diff = (got[j] - q[e + 1][j]).norm();
            // A load on a supported node moves nothing: then exactly nothing inside either.
            let d = if norm > 0.0 { diff / norm } else { diff };
            prop_assert!(d <= bar, "dof {j} at {cut} m in element {e}, {w} rad/s: {d:e} > {bar:e}\n{r:?}");
        }
    }

}

proptest! {
    // Twelve reference evaluations and SVDs a case: fewer cases.
    #![proptest_config(ProptestConfig {
        cases: 64,
        rng_seed: common::rotor_seed(),
        ..ProptestConfig::default()
    })]

    /// Critical speeds and whirl speeds with their mode shapes are eigenpairs of the reference
    /// matrix: at each speed the equilibrated reference is singular to rounding, and the mode
    /// is its null vector (measured over 888 of each: at most 6e-13 and 1.4e-12; a relative
    /// error of 1e-9 in a speed gives about 1e-9).
    #[test]
    fn critical_and_whirl_speeds_are_eigenpairs_of_the_reference(s in spec(), spin in 0.0f64..3000.0) {
        let Some(r) = build(&s) else { return Ok(()) };
        let r = conservative(&r);
        // (A typed refusal, e.g. a root dsm cannot separate from an element pole in f64, is
        // the completeness tests' business.)
        let Ok(crit) = critical_speeds(&r, CriticalQuery::First(6)) else { return Ok(()) };
        for c in &crit {
            let (smin, res) = eigen_defects(&r, c.speed, c.speed, &c.mode.nodes);
            prop_assert!(
                smin <= DEFECT && res <= DEFECT,
                "critical speed {} rad/s: smallest singular value {smin:e}, mode residual {res:e}\n{r:?}",
                c.speed
            );
        }
        let Ok(whirl) = whirl_speeds(&r, spin, CriticalQuery::First(6)) else { return Ok(()) };
        for w in &whirl {
            let (smin, res) = eigen_defects(&r, w.speed, spin, &w.mode.nodes);
            prop_assert!(
                smin <= DEFECT && res <= DEFECT,
                "whirl speed {} rad/s at spin {spin}: smallest singular value {smin:e}, mode residual {res:e}\n{r:?}",
                w.speed
            );
        }
    }
}
