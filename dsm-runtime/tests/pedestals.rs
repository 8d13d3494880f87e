//! Point masses and bearings on support nodes (pedestals), against the finite-element model
//! with the same lumped DOFs assembled in full (no elimination) on a converged mesh, and a
//! pedestal of huge stiffness against the plain bearing.

use dsm_runtime::fe::{self, FeModel, Mesh};
use dsm_runtime::{
    critical_speeds, first_damped_eigenvalues, unbalance_response, whirl_speeds, BeamTheory,
    Bearing, BearingCoefficients, BearingLaw, CriticalQuery, Disk, Material, PointMass, Rotor,
    RotorParts, ShaftElement, SupportNode, Unbalance, DAMPED_FIRST_GUESS, DAMPED_SEARCH_LIMIT,
};

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

fn k(kxx: f64, kyy: f64, c: f64) -> BearingCoefficients {
    BearingCoefficients {
        kxx,
        kyy,
        cxx: c,
        cyy: c,
        ..Default::default()
    }
}

/// A 1 m shaft on two bearings, a disk and a point mass; the left bearing stands on a pedestal
/// that stands on a base (two levels); `aniso`: different masses and stiffnesses in x and y,
/// and an x/y-different point mass.
fn rotor(aniso: bool, damping: f64) -> Rotor {
    let steel = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
    let el = ShaftElement::new(0.2, 0.06, 0.0, steel, None, BeamTheory::Timoshenko).unwrap();
    let f = if aniso { 1.5 } else { 1.0 };
    let ped = SupportNode::new(
        "ped",
        40.0,
        40.0 * f,
        BearingLaw::Constant(k(8e7, 8e7 * f, 2.0 * damping)),
    )
    .unwrap()
    .on(1);
    let base = SupportNode::new(
        "base",
        200.0 * f,
        200.0,
        BearingLaw::Constant(k(4e8, 4e8 / f, 5.0 * damping)),
    )
    .unwrap();
    let masses = if aniso {
        vec![PointMass::anisotropic(3, 3.0, 6.0).unwrap()]
    } else {
        vec![PointMass::new(3, 5.0).unwrap()]
    };
    RotorParts {
        name: "pedestal".into(),
        description: None,
        elements: vec![el; 5],
        disks: vec![Disk::new(2, 20.0, 0.2, 0.4).unwrap()],
        bearings: vec![
            Bearing::constant(0, k(5e7, 5e7, damping)).unwrap().on(0),
            Bearing::constant(5, k(5e7, 5e7 * f, damping)).unwrap(),
        ],
        supports: vec![],
        unbalances: vec![Unbalance::new(2, 1e-4, 0.0).unwrap()],
        couplings: vec![],
        torsional_supports: vec![],
        thrust_bearings: vec![],
        point_masses: masses,
        support_nodes: vec![ped, base],
    }
    .build()
    .unwrap()
}

/// The FE model on `n` finite elements a rotor element.
fn fe_model(r: &Rotor, n: usize) -> FeModel {
    FeModel::new(r, &Mesh::Uniform(n)).unwrap()
}

/// The FE meshes of the Richardson limit: on this rotor the FE results converge like `h^2`
/// (measured: the error falls 4 times a halving), so `(4 f(h/2) - f(h)) / 3` removes the
/// leading error.
const COARSE: usize = 8;
const FINE: usize = 16;

fn richardson<T>(coarse: T, fine: T) -> T
where
    T: std::ops::Mul<f64, Output = T> + std::ops::Sub<Output = T>,
{
    fine * (4.0 / 3.0) - coarse * (1.0 / 3.0)
}

const TOP: f64 = 6000.0;

/// What the Richardson limit of the FE model is good to (its `h^4` remainder grows with the
/// frequency [rad/s]): 1e-7 below 2000 rad/s, 1e-6 above (measured 5e-9 and 2e-7).
fn tolerance(w: f64) -> f64 {
    if w < 2000.0 {
        1e-7
    } else {
        1e-6
    }
}

/// Every critical speed the converged FE model has below `TOP` is found, and no other, to
/// the FE model's discretisation error.
#[test]
fn critical_speeds_match_the_fe_model_with_the_support_dofs() {
    for aniso in [false, true] {
        let r = rotor(aniso, 0.0);
        assert_eq!(r.is_isotropic(), !aniso);
        let speeds = |n| -> Vec<f64> {
            fe::critical_speeds_real_plane(&fe_model(&r, n))
                .unwrap()
                .into_iter()
                .map(|c| c.speed)
                .filter(|&w| w < TOP)
                .collect()
        };
        let (c, f) = (speeds(COARSE), speeds(FINE));
        assert_eq!(c.len(), f.len());
        let fe: Vec<f64> = c.iter().zip(&f).map(|(&a, &b)| richardson(a, b)).collect();
        let mut dsm: Vec<f64> = critical_speeds(&r, CriticalQuery::Below(TOP))
            .unwrap()
            .into_iter()
            .map(|c| c.speed)
            .collect();
        dsm.sort_by(f64::total_cmp);
        assert_eq!(dsm.len(), fe.len(), "aniso {aniso}");
        assert!(dsm.len() >= 6, "the range holds the pedestal modes too");
        for (a, b) in dsm.iter().zip(&fe) {
            assert!(rel(*a, *b) < tolerance(*b), "aniso {aniso}: {a} vs FE {b}");
        }
    }
}

/// The Wittrick-Williams count at a fixed spin finds every whirl speed the FE model finds below
/// `TOP`: the support DOFs' eigenvalues enter `J0`, or roots would be missing.
#[test]
fn whirl_count_finds_every_fe_root() {
    for aniso in [false, true] {
        let r = rotor(aniso, 0.0);
        let spin = 500.0;
        let speeds = |n| -> Vec<f64> {
            fe::whirl_speeds_real_plane(&fe_model(&r, n), spin)
                .unwrap()
                .into_iter()
                .map(|w| w.speed)
                .filter(|&w| w < TOP)
                .collect()
        };
        let (c, f) = (speeds(COARSE), speeds(FINE));
        assert_eq!(c.len(), f.len());
        let fe: Vec<f64> = c.iter().zip(&f).map(|(&a, &b)| richardson(a, b)).collect();
        let mut dsm: Vec<f64> = whirl_speeds(&r, spin, CriticalQuery::Below(TOP))
            .unwrap()
            .into_iter()
            .map(|w| w.speed)
            .collect();
        dsm.sort_by(f64::total_cmp);
        assert_eq!(dsm.len(), fe.len(), "aniso {aniso}: {dsm:?} vs {fe:?}");
        for (a, b) in dsm.iter().zip(&fe) {
            assert!(rel(*a, *b) < tolerance(*b), "aniso {aniso}: {a} vs FE {b}");
        }
    }
}

/// The unbalance response, damped pedestals, x/y-different point mass: shaft nodes and
/// support nodes against the FE model's solve with every DOF.
#[test]
fn unbalance_response_matches_the_fe_model() {
    for aniso in [false, true] {
        let r = rotor(aniso, 3e3);
        let (coarse, fine) = (fe_model(&r, COARSE), fe_model(&r, FINE));
        for speed in [200.0, 900.0, 1500.0] {
            let d = unbalance_response(&r, speed).unwrap();
            let fc = fe::unbalance_response(&coarse, speed).unwrap();
            let ff = fe::unbalance_response(&fine, speed).unwrap();
            let scale = d
                .nodes
                .iter()
                .map(|n| n.x.norm().max(n.y.norm()))
                .fold(0.0, f64::max);
            for ((a, c), f) in d.nodes.iter().zip(&fc).zip(&ff) {
                let (bx, by) = (richardson(c.x, f.x), richardson(c.y, f.y));
                let e = (a.x - bx).norm().max((a.y - by).norm()) / scale;
                assert!(
                    e < tolerance(speed),
                    "aniso {aniso} at {speed}: node {} off by {e:e}",
                    a.node
                );
            }
        }
    }
}

/// The support nodes' motion in the response solves their own equations: the pedestal's
/// force balance `-w^2 M u_p + Z_b (u_p - u_shaft) + Z_p (u_p - u_base) = 0`.
#[test]
fn support_motion_balances_the_pedestal() {
    let r = rotor(true, 3e3);
    let speed = 900.0;
    let d = unbalance_response(&r, speed).unwrap();
    let s = d.supports(&r);
    assert_eq!(s.len(), 2);
    assert_eq!((s[0].name.as_str(), s[1].name.as_str()), ("ped", "base"));
    let i = dsm_runtime::Complex64::i();
    let z = |c: BearingCoefficients| {
        [
            [c.kxx + i * speed * c.cxx, c.kxy + i * speed * c.cxy],
            [c.kyx + i * speed * c.cyx, c.kyy + i * speed * c.cyy],
        ]
    };
    let zb = z(r.bearings()[0].at(speed));
    let zp = z(r.support_nodes()[0].at(speed));
    let zg = z(r.support_nodes()[1].at(speed));
    let shaft = [d.nodes[0].x, d.nodes[0].y];
    let up = [s[0].x, s[0].y];
    let ub = [s[1].x, s[1].y];
    let m = [r.support_nodes()[0].mass_x, r.support_nodes()[0].mass_y];
    let mb = [r.support_nodes()[1].mass_x, r.support_nodes()[1].mass_y];
    for row in 0..2 {
        let mut f = -speed * speed * m[row] * up[row];
        let mut g = -speed * speed * mb[row] * ub[row];
        for c in 0..2 {
            f += zb[row][c] * (up[c] - shaft[c]) + zp[row][c] * (up[c] - ub[c]);
            g += zp[row][c] * (ub[c] - up[c]) + zg[row][c] * ub[c];
        }
        let scale = zb[0][0].norm() * shaft[0].norm();
        assert!(
            f.norm() < 1e-9 * scale && g.norm() < 1e-9 * scale,
            "{f} {g}"
        );
    }
}

/// The damped eigenvalues (pole-free function with the support pivots) against the FE
/// state-space eigenvalues.
#[test]
fn damped_eigenvalues_match_the_fe_model() {
    for aniso in [false, true] {
        let r = rotor(aniso, 3e3);
        let spin = 400.0;
        let fc = fe::damped_eigenvalues(&fe_model(&r, COARSE), spin).unwrap();
        let ff = fe::damped_eigenvalues(&fe_model(&r, FINE), spin).unwrap();
        let fe: Vec<_> = fc
            .iter()
            .zip(&ff)
            .map(|(&a, &b)| richardson(a, b))
            .collect();
        let d =
            first_damped_eigenvalues(&r, spin, 6, DAMPED_FIRST_GUESS, DAMPED_SEARCH_LIMIT).unwrap();
        let mut seen = 0;
        for e in &d.eigenvalues {
            for _ in 0..e.multiplicity {
                let f = fe[seen];
                let err = (e.lambda - f).norm() / f.norm();
                assert!(err < 1e-7, "aniso {aniso}: {} vs FE {f}", e.lambda);
                seen += 1;
            }
        }
        assert!(seen >= 6);
    }
}

/// A pedestal of huge stiffness to ground is the plain bearing: same critical speeds and
/// response to the series-stiffness difference `k_b / k_p`.
#[test]
fn a_rigid_pedestal_is_the_plain_bearing() {
    let steel = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
    let el = ShaftElement::new(0.25, 0.05, 0.0, steel, None, BeamTheory::Timoshenko).unwrap();
    let parts = |pedestal: bool| {
        RotorParts {
            name: "r".into(),
            description: None,
            elements: vec![el; 4],
            disks: vec![Disk::new(2, 15.0, 0.1, 0.2).unwrap()],
            bearings: vec![
                if pedestal {
                    Bearing::constant(0, k(3e7, 3e7, 0.0)).unwrap().on(0)
                } else {
                    Bearing::constant(0, k(3e7, 3e7, 0.0)).unwrap()
                },
                Bearing::constant(4, k(3e7, 3e7, 0.0)).unwrap(),
            ],
            supports: vec![],
            unbalances: vec![Unbalance::new(2, 1e-4, 0.0).unwrap()],
            couplings: vec![],
            torsional_supports: vec![],
            thrust_bearings: vec![],
            point_masses: vec![],
            support_nodes: if pedestal {
                vec![
                    SupportNode::new("p", 50.0, 50.0, BearingLaw::Constant(k(3e16, 3e16, 0.0)))
                        .unwrap(),
                ]
            } else {
                vec![]
            },
        }
        .build()
        .unwrap()
    };
    let (a, b) = (parts(true), parts(false));
    let ca = critical_speeds(&a, CriticalQuery::Below(5000.0)).unwrap();
    let cb = critical_speeds(&b, CriticalQuery::Below(5000.0)).unwrap();
    assert_eq!(ca.len(), cb.len());
    assert!(ca.len() >= 4);
    for (x, y) in ca.iter().zip(&cb) {
        assert!(rel(x.speed, y.speed) < 1e-8, "{} vs {}", x.speed, y.speed);
    }
    for speed in [300.0, 1500.0] {
        let (ra, rb) = (
            unbalance_response(&a, speed).unwrap(),
            unbalance_response(&b, speed).unwrap(),
        );
        for (x, y) in ra.nodes.iter().zip(&rb.nodes) {
            assert!(
                (x.x - y.x).norm() < 1e-8 * y.x.norm().max(1e-12),
                "{} vs {}",
                x.x,
                y.x
            );
        }
    }
}

/// A point mass is a disk without inertias: the same rotor either way.
#[test]
fn an_isotropic_point_mass_is_a_disk_without_inertia() {
    let base = rotor(false, 0.0);
    let mut parts = base.clone().into_parts();
    let p = parts.point_masses.remove(0);
    parts
        .disks
        .push(Disk::new(p.node, p.mass_x, 0.0, 0.0).unwrap());
    let disk = parts.build().unwrap();
    let a = critical_speeds(&base, CriticalQuery::First(6)).unwrap();
    let b = critical_speeds(&disk, CriticalQuery::First(6)).unwrap();
    for (x, y) in a.iter().zip(&b) {
        assert!(rel(x.speed, y.speed) < 1e-13, "{} vs {}", x.speed, y.speed);
    }
}

/// Support nodes and point masses survive the rotor file both ways.
#[cfg(feature = "io")]
#[test]
fn rotor_file_round_trip() {
    for aniso in [false, true] {
        let r = rotor(aniso, 3e3);
        let text = r.to_toml_string();
        let back = Rotor::from_toml_str(&text, "x.toml").unwrap();
        assert_eq!(back, r, "{text}");
    }
}
