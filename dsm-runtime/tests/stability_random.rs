//! The stability verdict on random rotors against the converged state-space finite-element
//! model (`fe::damped_eigenvalues`): wherever the FE model's own accuracy decides
//! the sign of a growth rate (`|Im lambda|` above twice the difference of two meshes), the
//! verdict of the dynamic stiffness method must not contradict it; and no conservative
//! rotor ever has an `Unstable` eigenvalue.
//!
//! 200 rotors from a fixed seed: one to three elements of random theory and section, disks,
//! two bearings (or a bearing and a pinned support) that are isotropic and damped,
//! anisotropic and damped, skew (`kxy`, `kyx`, `cxy`, `cyx` of random size and sign, damping
//! from 1e-2 to 3e3 N s/m), circulatory without damping (`kxy = -kyx`), or conservative
//! (symmetric stiffness, no damping), at a random spin.

mod common;

use common::Rng;
use dsm_runtime::fe::{damped_eigenvalues as fe_damped, FeModel, Mesh};
use dsm_runtime::*;
use num_complex::Complex64;

/// A random rotor, a spin [rad/s] and whether it is conservative by construction.
fn random_rotor(seed: u64) -> (Rotor, f64, bool) {
    let mut g = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0x2545_F491_4F6C_DD1D);
    for _ in 0..3 {
        g.unit();
    }
    let (elements, disks) = common::random_shaft(&mut g, 3);
    let nodes = elements.len() + 1;
    let kind = g.below(5);
    let bearing = |g: &mut Rng, node: usize| {
        let k = g.log_range(1e5, 1e8);
        let c = g.log_range(1e-2, 3e3);
        let coefficients = match kind {
            0 => BearingCoefficients {
                kxx: k,
                kyy: k,
                cxx: c,
                cyy: c,
                ..Default::default()
            },
            1 => BearingCoefficients {
                kxx: k,
                kyy: k * g.range(0.2, 1.0),
                cxx: c,
                cyy: c * g.range(0.3, 1.0),
                ..Default::default()
            },
            2 => BearingCoefficients {
                kxx: k,
                kyy: k * g.range(0.3, 1.0),
                kxy: k * g.range(-0.5, 0.5) * g.unit(),
                kyx: k * g.range(-0.5, 0.5) * g.unit(),
                cxx: c,
                cyy: c * g.range(0.3, 1.0),
                cxy: c * g.range(-0.2, 0.2),
                cyx: c * g.range(-0.2, 0.2),
            },
            3 => {
                let q = k * g.range(-0.3, 0.3);
                BearingCoefficients {
                    kxx: k,
                    kyy: k,
                    kxy: q,
                    kyx: -q,
                    ..Default::default()
                }
            }
            _ => {
                let q = k * g.range(-0.3, 0.3);
                BearingCoefficients {
                    kxx: k,
                    kyy: k * g.range(0.3, 1.0),
                    kxy: q,
                    kyx: q,
                    ..Default::default()
                }
            }
        };
        Bearing::constant(node, coefficients).unwrap()
    };
    let (bearings, supports) = common::random_holders(&mut g, nodes, bearing);
    let spin = if g.unit() < 0.2 {
        0.0
    } else {
        g.range(0.0, 3000.0)
    };
    let rotor = Rotor::new("random", elements, disks, bearings, supports, vec![]).unwrap();
    (rotor, spin, kind == 4)
}

fn nearest(set: &[Complex64], z: Complex64) -> (Complex64, f64) {
    set.iter()
        .map(|&w| (w, (w - z).norm()))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((Complex64::new(f64::NAN, f64::NAN), f64::INFINITY))
}

#[test]
fn verdict_agrees_with_the_fe_model_on_random_rotors() {
    let (mut decided, mut agreed, mut undecided, mut failed, mut conservative) = (0, 0, 0, 0, 0);
    let mut unstable = 0;
    for seed in 0..200u64 {
        let (rotor, spin, by_construction) = random_rotor(seed);
        assert_eq!(
            rotor.is_conservative_at(spin),
            by_construction,
            "seed {seed}"
        );
        let sol = match first_damped_eigenvalues(
            &rotor,
            spin,
            4,
            DAMPED_FIRST_GUESS,
            DAMPED_SEARCH_LIMIT,
        ) {
            Ok(s) => s,
            Err(e) => {
                // The documented limit of double precision (DampedError::Incomplete).
                println!("seed {seed}: {e}");
                failed += 1;
                continue;
            }
        };
        if by_construction {
            conservative += 1;
            for e in &sol.eigenvalues {
                assert_ne!(
                    e.stability,
                    Stability::Unstable,
                    "seed {seed}: {}",
                    e.lambda
                );
                assert_eq!(e.growth_rate(), 0.0);
            }
        }
        let fine = fe_damped(&FeModel::new(&rotor, &Mesh::Uniform(8)).unwrap(), spin).unwrap();
        let coarse = fe_damped(&FeModel::new(&rotor, &Mesh::Uniform(4)).unwrap(), spin).unwrap();
        for e in &sol.eigenvalues {
            let (f, dist) = nearest(&fine, e.lambda);
            let error = 2.0 * nearest(&coarse, f).1 + 1e-9 * f.norm();
            // The FE model has converged to this eigenvalue and decides its sign.
            if dist > 1e-3 * f.norm() || f.im.abs() <= error {
                continue;
            }
            decided += 1;
            let fe_says = if f.im > 0.0 {
                Stability::Stable
            } else {
                Stability::Unstable
            };
            match e.stability {
                Stability::Marginal => undecided += 1,
                s => {
                    assert_eq!(
                        s, fe_says,
                        "seed {seed} spin {spin}: {} (accuracy {:e}) vs FE {f} (error {error:e})",
                        e.lambda, e.accuracy
                    );
                    agreed += 1;
                    if s == Stability::Unstable {
                        unstable += 1;
                    }
                }
            }
        }
    }
    println!(
        "{decided} eigenvalues decided by FE: {agreed} agree ({unstable} unstable), {undecided} marginal; {conservative} conservative rotors; {failed} searches failed"
    );
    assert!(failed <= 10);
    assert!(unstable > 0);
    assert!(undecided * 20 <= decided);
}
