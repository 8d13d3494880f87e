//! Critical speeds of a thin shaft on bearings far stiffer than itself (1e10-1e14 N/m on a
//! 10 mm shaft: the usual stand-in for rigid supports) against the 40-digit evaluation of
//! `bench/reference/critical_mp.py`. Before the count's matrices were equilibrated, rounding
//! of order `eps * k` swamped the shaft's stiffness: relative errors 2e-10, 8e-9 and 1.1e-5 at
//! 1e10, 1e12 and 1e14 N/m. Now about 1e-14 at every stiffness.

use dsm_runtime::*;
use dsm_runtime::{critical_speeds, CriticalQuery};

/// A 1 m steel shaft of 10 mm in four equal Timoshenko elements, bearings of stiffness `k`
/// [N/m] at both ends.
fn thin_shaft(k: f64) -> Rotor {
    let steel = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
    let el = ShaftElement::new(0.25, 0.01, 0.0, steel, None, BeamTheory::Timoshenko).unwrap();
    let c = BearingCoefficients {
        kxx: k,
        kyy: k,
        ..Default::default()
    };
    Rotor::new(
        "thin shaft",
        vec![el; 4],
        vec![],
        vec![
            Bearing::constant(0, c).unwrap(),
            Bearing::constant(4, c).unwrap(),
        ],
        vec![],
        vec![],
    )
    .unwrap()
}

#[test]
// The references are quoted to all the digits they were computed to.
#[allow(clippy::excessive_precision)]
fn thin_shaft_on_very_stiff_bearings_to_the_40_digit_evaluation() {
    // critical_mp.py, first four roots (backward and forward whirl of the first two modes).
    let cases: [(f64, [f64; 4]); 3] = [
        (
            1e10,
            [
                128.003710273693141049426687897,
                128.019496372756691671670141935,
                511.733897151827664534877054767,
                511.986061840859561718077696965,
            ],
        ),
        (
            1e12,
            [
                128.003736045059489793857838286,
                128.019522160018278211090142004,
                511.7343085881232591746214105,
                511.986474291864161772280135026,
            ],
        ),
        (
            1e14,
            [
                128.003736302773207217121979395,
                128.019522417890948104130742471,
                511.734312702486783253957027785,
                511.986478416374792647873313778,
            ],
        ),
    ];
    for (k, reference) in cases {
        let found = critical_speeds(&thin_shaft(k), CriticalQuery::First(4)).unwrap();
        assert_eq!(found.len(), 4);
        for (c, r) in found.iter().zip(reference) {
            let rel = ((c.speed - r) / r).abs();
            assert!(rel < 1e-12, "k = {k:e}: {} vs {r}: {rel:e}", c.speed);
        }
    }
}
