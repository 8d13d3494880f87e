//! Speed of the static deflection under gravity: a 100-element stepped rotor on three
//! cross-coupled bearings with five disks (statically indeterminate), and its field at 11
//! stations an element.
//!
//! Run: `cargo bench -p dsm-runtime --bench static_deflection`; figures in `BENCHMARKS.md`.

use criterion::{criterion_group, criterion_main, Criterion};
use dsm_runtime::{
    static_deflection, BeamTheory, Bearing, BearingCoefficients, Disk, Material, Rotor,
    ShaftElement, StaticQuery,
};
use std::hint::black_box;
use std::time::Duration;

fn rotor() -> Rotor {
    let steel = Material::with_poisson(2.1e11, 7850.0, 0.3).expect("steel");
    let elements = (0..100)
        .map(|i| {
            let od = 0.05 + 0.03 * ((i as f64) * 0.37).sin().abs();
            ShaftElement::new(0.03, od, 0.0, steel, None, BeamTheory::Timoshenko).expect("element")
        })
        .collect();
    let disks = [10, 30, 50, 70, 95]
        .iter()
        .map(|&n| Disk::new(n, 20.0, 0.2, 0.3).expect("disk"))
        .collect();
    let bearing = |node| {
        let c = BearingCoefficients {
            kxx: 2e8,
            kxy: 3e7,
            kyx: -3e7,
            kyy: 3e8,
            ..Default::default()
        };
        Bearing::constant(node, c).expect("bearing")
    };
    Rotor::new(
        "static-100",
        elements,
        disks,
        vec![bearing(5), bearing(60), bearing(100)],
        vec![],
        vec![],
    )
    .expect("rotor")
}

fn bench(c: &mut Criterion) {
    let r = rotor();
    let q = StaticQuery::default();
    let mut g = c.benchmark_group("static_deflection");
    g.measurement_time(Duration::from_secs(3));
    g.bench_function("rotor_100_elements", |b| {
        b.iter(|| black_box(static_deflection(&r, &q).expect("static")))
    });
    g.bench_function("rotor_100_elements_with_stations", |b| {
        b.iter(|| black_box(static_deflection(&r, &q).expect("static").stations(10)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
