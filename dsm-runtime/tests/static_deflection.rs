//! The static deflection under gravity against closed forms (a uniform Timoshenko beam on two
//! supports, a cantilever) and against the finite-element model with its consistent load
//! vector (a statically indeterminate rotor on three cross-coupled bearings with disks).

use dsm_runtime::fe::{self, FeModel, Mesh};
use dsm_runtime::{
    static_deflection, BeamTheory, Bearing, BearingCoefficients, Disk, Material, Rotor,
    ShaftElement, StaticError, StaticQuery, Support, SupportKind,
};

fn steel() -> Material {
    Material::with_poisson(2.1e11, 7850.0, 0.3).unwrap()
}

fn shaft(lengths: &[f64], od: f64, theory: BeamTheory) -> Vec<ShaftElement> {
    lengths
        .iter()
        .map(|&l| ShaftElement::new(l, od, 0.0, steel(), None, theory).unwrap())
        .collect()
}

fn pinned(node: usize) -> Support {
    Support {
        node,
        kind: SupportKind::Pinned,
    }
}

#[test]
fn uniform_shaft_on_two_supports_matches_the_timoshenko_closed_form() {
    // A short, thick shaft, so that shear deflection is a visible share (~4 %).
    let lengths = [0.13, 0.21, 0.07, 0.19];
    let od = 0.12;
    for theory in [BeamTheory::Timoshenko, BeamTheory::EulerBernoulli] {
        let els = shaft(&lengths, od, theory);
        let e = els[0];
        let big_l: f64 = lengths.iter().sum();
        let rotor = Rotor::new(
            "beam",
            els,
            vec![],
            vec![],
            vec![pinned(0), pinned(4)],
            vec![],
        )
        .unwrap();
        let q = StaticQuery::default();
        let sol = static_deflection(&rotor, &q).unwrap();
        let w = e.material.rho * e.area() * 9.81;
        let ei = e.material.e * e.second_moment();
        let kga = if theory.has_shear() {
            e.kappa * e.material.g * e.area()
        } else {
            f64::INFINITY
        };
        let exact = |x: f64| {
            -(w * x * (big_l.powi(3) - 2.0 * big_l * x * x + x.powi(3)) / (24.0 * ei)
                + w * x * (big_l - x) / (2.0 * kga))
        };
        let ymax = exact(big_l / 2.0).abs();
        let stations = sol.stations(7);
        assert_eq!(stations.len(), 4 * 8);
        for s in &stations {
            let x = s.position;
            assert!(
                (s.y - exact(x)).abs() <= 1e-12 * ymax,
                "{theory}: y({x}) = {} against {}",
                s.y,
                exact(x)
            );
            assert_eq!(s.x, 0.0);
            let m = w * x * (big_l - x) / 2.0;
            assert!(
                (s.moment_y - m).abs() <= 1e-12 * w * big_l * big_l,
                "M({x})"
            );
            let v = w * (big_l / 2.0 - x);
            assert!((s.shear_y - v).abs() <= 1e-12 * w * big_l, "V({x})");
            let stress = m * (od / 2.0) / e.second_moment();
            let top = w * big_l * big_l / 8.0 * (od / 2.0) / e.second_moment();
            assert!((s.stress - stress).abs() <= 1e-12 * top, "stress({x})");
        }
        for n in sol.nodes() {
            assert!((n.y - exact(n.position)).abs() <= 1e-12 * ymax);
        }
        let r = sol.reactions();
        assert_eq!(r.len(), 2);
        for reaction in r {
            assert!(
                (reaction.fy - w * big_l / 2.0).abs() <= 1e-12 * w * big_l,
                "{reaction:?}"
            );
            assert!(reaction.fx.abs() <= 1e-12 * w * big_l);
        }
    }
}

#[test]
fn cantilever_tip_deflection_and_root_reaction() {
    let lengths = [0.3, 0.5, 0.2];
    let od = 0.05;
    let els = shaft(&lengths, od, BeamTheory::Timoshenko);
    let e = els[0];
    let big_l: f64 = 1.0;
    let rotor = Rotor::new(
        "cantilever",
        els,
        vec![],
        vec![],
        vec![Support {
            node: 0,
            kind: SupportKind::Clamped,
        }],
        vec![],
    )
    .unwrap();
    // Gravity in +x this time.
    let q = StaticQuery {
        gravity: [9.81, 0.0],
        speed: 0.0,
    };
    let sol = static_deflection(&rotor, &q).unwrap();
    let w = e.material.rho * e.area() * 9.81;
    let ei = e.material.e * e.second_moment();
    let kga = e.kappa * e.material.g * e.area();
    let tip = w * big_l.powi(4) / (8.0 * ei) + w * big_l * big_l / (2.0 * kga);
    let got = sol.nodes()[3].x;
    assert!((got - tip).abs() <= 1e-12 * tip, "{got} against {tip}");
    assert_eq!(sol.nodes()[3].y, 0.0);
    let r = sol.reactions()[0];
    assert!((r.fx + w * big_l).abs() <= 1e-12 * w * big_l, "{r:?}");
    // The wall holds the moment w L^2 / 2; M_x(0) = EJ da/ds = w L^2 / 2 (concave to +x).
    assert!((r.moment_x.abs() - w * big_l * big_l / 2.0).abs() <= 1e-12 * w * big_l);
    let root = sol.at(0, 0.0).unwrap();
    assert!((root.moment_x - w * big_l * big_l / 2.0).abs() <= 1e-12 * w * big_l);
}

/// A statically indeterminate rotor: three bearings (one cross-coupled, one anisotropic),
/// three disks, stepped shaft, gravity off-axis.
fn three_bearing_rotor() -> Rotor {
    let m = steel();
    let el = |l, od| ShaftElement::new(l, od, 0.0, m, None, BeamTheory::Timoshenko).unwrap();
    let els = vec![
        el(0.12, 0.06),
        el(0.25, 0.08),
        el(0.30, 0.08),
        el(0.18, 0.07),
        el(0.22, 0.07),
        el(0.10, 0.05),
    ];
    let b = |node, kxx, kxy, kyx, kyy| {
        Bearing::constant(
            node,
            BearingCoefficients {
                kxx,
                kxy,
                kyx,
                kyy,
                cxx: 1e3,
                ..Default::default()
            },
        )
        .unwrap()
    };
    Rotor::new(
        "three bearings",
        els,
        vec![
            Disk::new(2, 25.0, 0.3, 0.55).unwrap(),
            Disk::new(4, 12.0, 0.1, 0.18).unwrap(),
            Disk::new(6, 4.0, 0.01, 0.02).unwrap(),
        ],
        vec![
            b(0, 2e8, 0.0, 0.0, 3e8),
            b(3, 5e8, 1e8, -1e8, 5e8),
            b(5, 1e8, 2e7, 3e7, 2e8),
        ],
        vec![],
        vec![],
    )
    .unwrap()
}

#[test]
fn three_bearing_rotor_agrees_with_the_finite_element_model() {
    let rotor = three_bearing_rotor();
    let q = StaticQuery {
        gravity: [1.3, -9.7],
        speed: 0.0,
    };
    let sol = static_deflection(&rotor, &q).unwrap();
    let scale = sol
        .nodes()
        .iter()
        .map(|n| n.x.hypot(n.y))
        .fold(0.0, f64::max);
    assert!(scale > 1e-6, "the rotor sags visibly: {scale}");
    for cut in [1usize, 2, 5, 10] {
        let model = FeModel::new(&rotor, &Mesh::Uniform(cut)).unwrap();
        let fe_q = fe::static_deflection(&model, q.gravity, q.speed).unwrap();
        // The Nelson element is exact in statics at its nodes, so every FE node (interior ones
        // included) carries the exact deflection: the stations at the FE nodes must agree.
        let mut worst = 0.0f64;
        for (e, el) in rotor.elements().iter().enumerate() {
            for k in 0..=cut {
                let s = el.length * k as f64 / cut as f64;
                let st = sol.at(e, s).unwrap();
                let fe_node = model.rotor_nodes[e] + k;
                let d = fe_q[fe_node];
                worst = worst
                    .max((st.x - d[0]).abs())
                    .max((st.y - d[2]).abs())
                    .max((st.slope_x - d[1]).abs() * el.length)
                    .max((st.slope_y - d[3]).abs() * el.length);
            }
        }
        assert!(worst <= 1e-10 * scale, "mesh {cut}: {worst:e} of {scale:e}");
    }
    // Equilibrium: the reactions carry the whole weight.
    let mass: f64 = rotor.elements().iter().map(|e| e.mass()).sum::<f64>()
        + rotor.disks().iter().map(|d| d.mass).sum::<f64>();
    let (fx, fy) = sol
        .reactions()
        .iter()
        .fold((0.0, 0.0), |(a, b), r| (a + r.fx, b + r.fy));
    assert!(
        (fx + mass * q.gravity[0]).abs() <= 1e-10 * mass * 9.8,
        "{fx}"
    );
    assert!(
        (fy + mass * q.gravity[1]).abs() <= 1e-10 * mass * 9.8,
        "{fy}"
    );
}

#[test]
fn the_finite_element_moment_converges_to_the_exact_one() {
    // Inside a finite element the FE moment is EJ P'(s) q, linear in s; the exact one is
    // quadratic. Its error at an element's midpoint falls like h^2.
    let rotor = three_bearing_rotor();
    let q = StaticQuery::default();
    let sol = static_deflection(&rotor, &q).unwrap();
    let e = 1;
    let el = rotor.elements()[e];
    let exact = sol.at(e, el.length / 2.0).unwrap().moment_y;
    let mut errors = Vec::new();
    for cut in [1usize, 3, 9] {
        let model = FeModel::new(&rotor, &Mesh::Uniform(cut)).unwrap();
        let fq = fe::static_deflection(&model, q.gravity, q.speed).unwrap();
        // The FE element containing the midpoint (cut odd: its own midpoint).
        let k = cut / 2;
        let fe_el = model.elements[model.rotor_nodes[e] + k];
        let n0 = model.rotor_nodes[e] + k;
        let d = [fq[n0][2], fq[n0][3], fq[n0 + 1][2], fq[n0 + 1][3]];
        let h = 1e-6;
        let (_, p0) = fe::shape_functions(fe_el.length, fe_el.phi, 0.5 - h);
        let (_, p1) = fe::shape_functions(fe_el.length, fe_el.phi, 0.5 + h);
        let dpsi: f64 =
            (0..4).map(|i| (p1[i] - p0[i]) * d[i]).sum::<f64>() / (2.0 * h * fe_el.length);
        let ej = el.material.e * el.second_moment();
        errors.push((ej * dpsi - exact).abs() / exact.abs());
    }
    assert!(errors[2] < errors[1] && errors[1] < errors[0], "{errors:?}");
    assert!(errors[2] < 2e-3, "{errors:?}");
}

#[test]
fn a_rotor_that_is_not_held_is_an_error() {
    let els = shaft(&[0.4, 0.4], 0.05, BeamTheory::Timoshenko);
    let rotor = Rotor::new("free", els.clone(), vec![], vec![], vec![pinned(1)], vec![]).unwrap();
    let e = static_deflection(&rotor, &StaticQuery::default()).unwrap_err();
    assert!(matches!(e, StaticError::NotHeld { .. }), "{e}");
    let rotor = Rotor::new("free", els, vec![], vec![], vec![], vec![]).unwrap();
    assert!(static_deflection(&rotor, &StaticQuery::default()).is_err());
    let q = StaticQuery {
        gravity: [f64::NAN, 0.0],
        speed: 0.0,
    };
    let held = Rotor::new(
        "held",
        shaft(&[0.4], 0.05, BeamTheory::Timoshenko),
        vec![],
        vec![],
        vec![pinned(0), pinned(1)],
        vec![],
    )
    .unwrap();
    assert!(matches!(
        static_deflection(&held, &q),
        Err(StaticError::NonFiniteGravity(_))
    ));
}

/// A symmetric shaft on two bearings, each standing on a two-level pedestal (masses and springs
/// in series to ground), with point masses: the shaft carries half its weight (and a point
/// mass's) at each bearing, and the bearing node sinks by each link's load over its stiffness,
/// every pedestal's weight included, in closed form.
#[test]
fn pedestals_in_series_carry_their_weight_in_closed_form() {
    use dsm_runtime::{PointMass, RotorParts, SupportNode};
    let els = shaft(&[0.3, 0.4, 0.3], 0.08, BeamTheory::Timoshenko);
    let e = els[0];
    let shaft_weight = e.material.rho * e.area() * 1.0 * 9.81;
    let (kb, kp, kf) = (3.0e7, 8.0e7, 2.0e8);
    let (mp, mf) = (40.0, 250.0);
    let iso = |k: f64| BearingCoefficients {
        kxx: k,
        kyy: k,
        ..BearingCoefficients::default()
    };
    let law = |k: f64| Bearing::constant(0, iso(k)).unwrap().law;
    let mut nodes = Vec::new();
    for side in ["left", "right"] {
        nodes.push(SupportNode::new(format!("ped-{side}"), mp, mp, law(kp)).unwrap());
        nodes.push(SupportNode::new(format!("base-{side}"), mf, mf, law(kf)).unwrap());
    }
    nodes[0] = nodes[0].clone().on(1);
    nodes[2] = nodes[2].clone().on(3);
    let point = 12.0;
    let rotor = RotorParts {
        name: "pedestals".into(),
        description: None,
        elements: els,
        disks: vec![],
        bearings: vec![
            Bearing::constant(0, iso(kb)).unwrap().on(0),
            Bearing::constant(3, iso(kb)).unwrap().on(2),
        ],
        supports: vec![],
        unbalances: vec![],
        couplings: vec![],
        torsional_supports: vec![],
        thrust_bearings: vec![],
        point_masses: vec![
            PointMass::new(1, point).unwrap(),
            PointMass::new(2, point).unwrap(),
        ],
        support_nodes: nodes,
    }
    .build()
    .unwrap();
    let sol = static_deflection(&rotor, &StaticQuery::default()).unwrap();
    let half = shaft_weight / 2.0 + point * 9.81;
    // Bearing, pedestal and base links in series, each carrying what is above it.
    let sink = half / kb + (half + mp * 9.81) / kp + (half + (mp + mf) * 9.81) / kf;
    for node in [0, 3] {
        let y = sol.nodes()[node].y;
        assert!(
            (y + sink).abs() <= 1e-12 * sink,
            "node {node}: y = {y} against {}",
            -sink
        );
        assert_eq!(sol.nodes()[node].x, 0.0);
    }
    for r in sol.reactions() {
        assert!(
            (r.fy - half).abs() <= 1e-12 * half,
            "reaction at {}: {} against {half}",
            r.node,
            r.fy
        );
    }
}
