//! Speed of point masses and support nodes: the unbalance response a point of
//! `rotors/pedestal-rotor.toml` (a pedestal on a base plate under one bearing, an x/y-different
//! point mass) against the same rotor with its bearings on ground and no point mass.
//!
//! Run: `cargo bench -p dsm-runtime --bench pedestals`; figures in `BENCHMARKS.md`.

use criterion::{criterion_group, criterion_main, Criterion};
use dsm_runtime::*;
use std::hint::black_box;
use std::time::Duration;

fn rotor_file(name: &str) -> Rotor {
    let path = format!("{}/../rotors/{name}", env!("CARGO_MANIFEST_DIR"));
    Rotor::from_file(&path).expect("shipped rotor loads")
}

/// The same shaft, disk and bearings, on ground, without the point mass.
fn plain(r: &Rotor) -> Rotor {
    let mut p = r.clone().into_parts();
    p.point_masses.clear();
    p.support_nodes.clear();
    for b in &mut p.bearings {
        b.support = None;
    }
    p.build().expect("plain rotor")
}

fn response(c: &mut Criterion) {
    let full = rotor_file("pedestal-rotor.toml");
    let plain = plain(&full);
    let mut p = full.clone().into_parts();
    p.point_masses.clear();
    let pedestals = p.build().expect("rotor");
    let mut g = c.benchmark_group("response_pedestals");
    g.measurement_time(Duration::from_secs(3));
    for (name, rotor) in [
        ("plain", &plain),
        ("pedestals", &pedestals),
        ("pedestals_point_mass", &full),
    ] {
        let mut sw = Sweeper::new(rotor).expect("sweeper");
        let mut w = 100.0;
        g.bench_function(name, |b| {
            b.iter(|| {
                w = if w > 3000.0 { 100.0 } else { w + 0.37 };
                black_box(
                    sw.solve(black_box(w)).expect("solves").nodes[2]
                        .orbit()
                        .major,
                )
            })
        });
    }
    g.finish();
}

criterion_group!(benches, response);
criterion_main!(benches);
