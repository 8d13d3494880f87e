//! Frequency response functions: reciprocity where the theory has it (and its failure with
//! gyroscopics and skew coupling), peaks at the whirl speeds, the synchronous receptances
//! against the unbalance response, and the finite-element model's FRF converging to them.

use dsm_runtime::fe::{FeModel, Mesh};
use dsm_runtime::{
    frequency_response, unbalance_response, whirl_speeds, BeamTheory, Bearing, BearingCoefficients,
    Complex64, CriticalQuery, Disk, Dof, FrfError, FrfQuery, Material, Rotor, ShaftElement,
    Support, SupportKind, Unbalance,
};

fn rotor(bearings: [BearingCoefficients; 2], theory: BeamTheory) -> Rotor {
    let m = Material::with_poisson(2.1e11, 7850.0, 0.3).unwrap();
    let el = |l, od| ShaftElement::new(l, od, 0.0, m, None, theory).unwrap();
    Rotor::new(
        "frf",
        vec![el(0.2, 0.05), el(0.35, 0.06), el(0.3, 0.06), el(0.15, 0.04)],
        vec![
            Disk::new(2, 18.0, 0.12, 0.22).unwrap(),
            Disk::new(4, 6.0, 0.03, 0.05).unwrap(),
        ],
        vec![
            Bearing::constant(0, bearings[0]).unwrap(),
            Bearing::constant(3, bearings[1]).unwrap(),
        ],
        vec![],
        vec![Unbalance::new(2, 1e-4, 0.3).unwrap()],
    )
    .unwrap()
}

fn coefficients(kxy: f64, kyx: f64, damping: f64) -> BearingCoefficients {
    BearingCoefficients {
        kxx: 3e7,
        kxy,
        kyx,
        kyy: 5e7,
        cxx: damping,
        cxy: 0.1 * damping,
        cyx: 0.1 * damping,
        cyy: 1.5 * damping,
    }
}

fn h(r: &Rotor, spin: f64, input: (usize, Dof), output: (usize, Dof), f: &[f64]) -> Vec<Complex64> {
    let q = FrfQuery {
        spin,
        input,
        output,
    };
    frequency_response(r, &q, f)
        .unwrap()
        .iter()
        .map(|p| p.receptance)
        .collect()
}

fn rel(a: Complex64, b: Complex64) -> f64 {
    (a - b).norm() / a.norm().max(b.norm())
}

const PAIRS: [((usize, Dof), (usize, Dof)); 4] = [
    ((1, Dof::X), (4, Dof::Y)),
    ((2, Dof::Y), (4, Dof::SlopeX)),
    ((0, Dof::X), (2, Dof::X)),
    ((4, Dof::SlopeY), (1, Dof::Y)),
];

#[test]
fn reciprocity_holds_on_a_symmetric_rotor_at_rest_and_fails_with_gyroscopics_or_skew_coupling() {
    let freqs = [50.0, 400.0, 1300.0, 2900.0];
    let symmetric = rotor([coefficients(4e6, 4e6, 2e3); 2], BeamTheory::Timoshenko);
    for (a, b) in PAIRS {
        let hab = h(&symmetric, 0.0, a, b, &freqs);
        let hba = h(&symmetric, 0.0, b, a, &freqs);
        for (x, y) in hab.iter().zip(&hba) {
            assert!(rel(*x, *y) < 1e-10, "{a:?} {b:?}: {x} against {y}");
        }
    }
    // Spinning: the gyroscopic matrix is skew, K(lambda, omega)^T = K(lambda, -omega), so
    // cross-plane receptances are no longer reciprocal.
    let (a, b) = PAIRS[0];
    let spun = h(&symmetric, 2000.0, a, b, &freqs);
    let back = h(&symmetric, 2000.0, b, a, &freqs);
    assert!(spun.iter().zip(&back).any(|(x, y)| rel(*x, *y) > 1e-3));
    // Skew coupling kxy = -kyx (circulatory) breaks it at rest too.
    let skew = rotor([coefficients(4e6, -4e6, 2e3); 2], BeamTheory::Timoshenko);
    let hab = h(&skew, 0.0, a, b, &freqs);
    let hba = h(&skew, 0.0, b, a, &freqs);
    assert!(hab.iter().zip(&hba).any(|(x, y)| rel(*x, *y) > 1e-2));
}

#[test]
fn synchronous_receptances_give_the_unbalance_response() {
    // An unbalance me at phase phi is F_X = me w^2 e^{i phi}, F_Y = -i F_X at lambda = omega.
    let r = rotor([coefficients(4e6, -1e6, 3e3); 2], BeamTheory::Timoshenko);
    for spin in [300.0, 1500.0, 4000.0] {
        let resp = unbalance_response(&r, spin).unwrap();
        let u = r.unbalances()[0];
        let fx = Complex64::from_polar(u.me * spin * spin, u.phase);
        let fy = -Complex64::i() * fx;
        for out in [(1, Dof::X), (4, Dof::Y), (2, Dof::SlopeX)] {
            let hx = h(&r, spin, (u.node, Dof::X), out, &[spin])[0];
            let hy = h(&r, spin, (u.node, Dof::Y), out, &[spin])[0];
            let n = resp.nodes[out.0];
            let expected = match out.1 {
                Dof::X => n.x,
                Dof::Y => n.y,
                Dof::SlopeX => n.slope_x,
                Dof::SlopeY => n.slope_y,
            };
            let got = hx * fx + hy * fy;
            assert!(
                rel(got, expected) < 1e-9,
                "{spin} {out:?}: {got} against {expected}"
            );
        }
    }
}

#[test]
fn the_receptance_peaks_at_the_whirl_speeds() {
    // Undamped, symmetric bearings, spinning: the FRF is singular at every whirl speed.
    let r = rotor([coefficients(4e6, 4e6, 0.0); 2], BeamTheory::Timoshenko);
    let spin = 1200.0;
    let whirls = whirl_speeds(&r, spin, CriticalQuery::Below(3000.0)).unwrap();
    assert!(whirls.len() >= 3, "{}", whirls.len());
    let input = (4, Dof::X);
    for w in &whirls {
        let near = h(
            &r,
            spin,
            input,
            input,
            &[w.speed * (1.0 - 1e-7), w.speed * (1.0 + 1e-7)],
        );
        let off = h(&r, spin, input, input, &[w.speed * 0.97, w.speed * 1.03]);
        let top = near[0].norm().min(near[1].norm());
        let side = off[0].norm().max(off[1].norm());
        // A resonance the input excites: at 1e-7 from it the receptance is ~1e5 higher.
        assert!(
            top > 1e3 * side,
            "whirl {}: {top:e} against {side:e}",
            w.speed
        );
    }
}

#[test]
fn the_finite_element_frf_converges_to_the_exact_one() {
    let r = rotor([coefficients(4e6, -1e6, 3e3); 2], BeamTheory::Timoshenko);
    let spin = 1500.0;
    let (input, output) = ((2, Dof::X), (4, Dof::Y));
    let freqs = [200.0, 900.0, 2500.0];
    let exact = h(&r, spin, input, output, &freqs);
    let mut last = f64::INFINITY;
    for cut in [2usize, 4, 8, 16] {
        let model = FeModel::new(&r, &Mesh::Uniform(cut)).unwrap();
        let form = model.real_plane_form(spin);
        let pos = |node: usize, dof: Dof| {
            let full = 4 * model.rotor_nodes[node] + dof.local();
            form.dofs.iter().position(|&d| d == full).unwrap()
        };
        let mut worst = 0.0f64;
        for (lambda, x) in freqs.iter().zip(&exact) {
            let k = form.dynamic_stiffness(*lambda, spin);
            let mut e = nalgebra::DVector::zeros(form.dofs.len());
            e[pos(input.0, input.1)] = Complex64::new(1.0, 0.0);
            let q = k.lu().solve(&e).unwrap();
            worst = worst.max(rel(q[pos(output.0, output.1)], *x));
        }
        assert!(worst < last, "mesh {cut}: {worst:e} not below {last:e}");
        last = worst;
    }
    assert!(last < 1e-4, "{last:e}");
}

#[test]
fn bad_queries_are_errors() {
    let r = rotor([coefficients(0.0, 0.0, 1e3); 2], BeamTheory::Timoshenko);
    let q = |input, output, spin| FrfQuery {
        spin,
        input,
        output,
    };
    assert!(matches!(
        frequency_response(&r, &q((9, Dof::X), (0, Dof::X), 0.0), &[1.0]),
        Err(FrfError::NodeOutOfRange { .. })
    ));
    assert!(matches!(
        frequency_response(&r, &q((0, Dof::X), (9, Dof::X), 0.0), &[1.0]),
        Err(FrfError::NodeOutOfRange { .. })
    ));
    assert!(frequency_response(&r, &q((0, Dof::X), (1, Dof::X), f64::NAN), &[1.0]).is_err());
    assert!(frequency_response(&r, &q((0, Dof::X), (1, Dof::X), 0.0), &[-1.0]).is_err());
    let mut parts = r.clone().into_parts();
    parts.bearings.remove(0);
    parts.supports.push(Support {
        node: 0,
        kind: SupportKind::Pinned,
    });
    let held = parts.build().unwrap();
    assert!(matches!(
        frequency_response(&held, &q((0, Dof::Y), (1, Dof::X), 0.0), &[1.0]),
        Err(FrfError::HeldInput { .. })
    ));
}
