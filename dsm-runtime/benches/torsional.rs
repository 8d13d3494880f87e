//! Speed of the torsional natural frequencies: the first 10 of a 50-element stepped train
//! (five disks, a flexible coupling, free), with their exact mode shapes.
//!
//! Run: `cargo bench -p dsm-runtime --bench torsional`; figures in `BENCHMARKS.md`.

use criterion::{criterion_group, criterion_main, Criterion};
use dsm_runtime::{
    torsional_modes, BeamTheory, Coupling, Disk, Material, RodQuery, RotorParts, ShaftElement,
};
use std::hint::black_box;
use std::time::Duration;

fn train() -> dsm_runtime::Rotor {
    let steel = Material::with_poisson(2.1e11, 7850.0, 0.3).expect("steel");
    let elements = (0..50)
        .map(|i| {
            let od = 0.05 + 0.03 * ((i as f64) * 0.37).sin().abs();
            ShaftElement::new(0.05, od, 0.0, steel, None, BeamTheory::Timoshenko).expect("element")
        })
        .collect();
    let disks = [5, 15, 24, 38, 50]
        .iter()
        .map(|&n| Disk::new(n, 20.0, 0.2, 0.3 + 0.01 * n as f64).expect("disk"))
        .collect();
    RotorParts {
        name: "train-50".into(),
        description: None,
        elements,
        disks,
        bearings: vec![],
        supports: vec![],
        unbalances: vec![],
        couplings: vec![Coupling::new(30, 8.0e4, 0.0, [0.02, 0.02], [2.0, 2.0]).expect("coupling")],
        torsional_supports: vec![],
        thrust_bearings: vec![],
        point_masses: vec![],
        support_nodes: vec![],
    }
    .build()
    .expect("train")
}

fn torsional(c: &mut Criterion) {
    let r = train();
    let mut g = c.benchmark_group("torsional");
    g.measurement_time(Duration::from_secs(3));
    g.bench_function("train_50_first_10", |b| {
        b.iter(|| black_box(torsional_modes(&r, RodQuery::Count(10)).expect("modes")))
    });
    g.finish();
}

criterion_group!(benches, torsional);
criterion_main!(benches);
