//! Speed of the unbalance response: per speed point for the Nelson-McVaugh rotor, per point
//! against the element count of a uniform shaft (the cost must grow linearly), and a serial
//! against a parallel sweep, and a dense-LU baseline (nalgebra) on the same global matrices.
//!
//! Run: `cargo bench -p dsm-runtime --bench response`; figures in `BENCHMARKS.md`.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use dsm_runtime::*;
use dsm_runtime::{sweep, sweep_parallel, Sweeper};
use std::hint::black_box;
use std::time::Duration;

fn rotor_file(name: &str) -> Rotor {
    let path = format!("{}/../rotors/{name}", env!("CARGO_MANIFEST_DIR"));
    Rotor::from_file(&path).expect("shipped rotor loads")
}

/// A uniform solid steel shaft of 1 m, d = 0.05 m, cut into `n` elements, on two anisotropic
/// bearings at the ends (8x8 form), with an unbalance at mid-span.
fn uniform_shaft(n: usize) -> Rotor {
    let steel = Material::with_poisson(2.1e11, 7800.0, 0.3).expect("steel");
    let el = ShaftElement::new(
        1.0 / n as f64,
        0.05,
        0.0,
        steel,
        None,
        BeamTheory::Timoshenko,
    )
    .expect("element");
    let c = BearingCoefficients {
        kxx: 1e7,
        kyy: 5e6,
        cxx: 1e3,
        cyy: 1e3,
        ..Default::default()
    };
    let bearings = vec![
        Bearing::constant(0, c).expect("bearing"),
        Bearing::constant(n, c).expect("bearing"),
    ];
    let unb = vec![Unbalance::new(n / 2, 1e-4, 0.0).expect("unbalance")];
    Rotor::new("uniform", vec![el; n], vec![], bearings, vec![], unb).expect("rotor")
}

fn nelson_mcvaugh(c: &mut Criterion) {
    let rotor = rotor_file("nelson-mcvaugh.toml");
    let mut sw = Sweeper::new(&rotor).expect("sweeper");
    let mut g = c.benchmark_group("response_nelson_mcvaugh");
    g.measurement_time(Duration::from_secs(3));
    let mut w = 100.0;
    g.bench_function("per_point", |b| {
        b.iter(|| {
            w = if w > 3000.0 { 100.0 } else { w + 0.37 };
            black_box(
                sw.solve(black_box(w)).expect("solves").nodes[4]
                    .orbit()
                    .major,
            )
        })
    });
    let speeds: Vec<f64> = (0..10_000).map(|i| 10.0 + 0.3 * i as f64).collect();
    g.sample_size(10);
    g.throughput(Throughput::Elements(speeds.len() as u64));
    g.bench_function("sweep_10000_serial", |b| {
        b.iter(|| black_box(sweep(&rotor, &speeds).expect("sweep")))
    });
    g.bench_function("sweep_10000_parallel", |b| {
        b.iter(|| black_box(sweep_parallel(&rotor, &speeds).expect("sweep")))
    });
    g.finish();
}

fn element_count(c: &mut Criterion) {
    let mut g = c.benchmark_group("response_uniform_shaft");
    g.measurement_time(Duration::from_secs(2));
    g.sample_size(20);
    for n in [2usize, 10, 100, 1000, 10000] {
        let rotor = uniform_shaft(n);
        let mut sw = Sweeper::new(&rotor).expect("sweeper");
        g.throughput(Throughput::Elements(n as u64));
        let mut w = 100.0;
        g.bench_with_input(BenchmarkId::new("elements", n), &n, |b, _| {
            b.iter(|| {
                w = if w > 3000.0 { 100.0 } else { w + 0.37 };
                black_box(sw.solve(black_box(w)).expect("solves").residual)
            })
        });
    }
    g.finish();
}

/// The baseline: the same uniform-shaft global matrices (8x8 form) at the same speeds,
/// assembled the same way, then solved by nalgebra's dense LU with partial pivoting instead of
/// dsm's block/banded solvers. The dense solve is cubic in the element count, so it stops at
/// 300 elements (1000 would take about a minute a point).
fn dense_baseline(c: &mut Criterion) {
    use dsm_runtime::{Form, GlobalMatrix};
    use nalgebra::{DMatrix, DVector};
    use num_complex::Complex64;
    let mut g = c.benchmark_group("response_uniform_shaft_dense_lu");
    g.measurement_time(Duration::from_secs(2));
    g.sample_size(10);
    for n in [10usize, 30, 100, 300] {
        let rotor = uniform_shaft(n);
        let mut k = GlobalMatrix::new(&rotor, Form::RealPlane);
        let dim = k.dim();
        let mut dense = DMatrix::<Complex64>::zeros(dim, dim);
        // Unit force on X of the unbalanced node, as the unbalance load at 1 rad/s.
        let mut f = DVector::<Complex64>::zeros(dim);
        f[4 * (n / 2)] = Complex64::new(1.0, 0.0);
        g.throughput(Throughput::Elements(n as u64));
        let mut w = 100.0;
        g.bench_with_input(BenchmarkId::new("elements", n), &n, |b, _| {
            b.iter(|| {
                w = if w > 3000.0 { 100.0 } else { w + 0.37 };
                k.assemble(&rotor, black_box(w), w).expect("assembles");
                for col in 0..dim {
                    for row in 0..dim {
                        dense[(row, col)] = k.get(row, col);
                    }
                }
                let q = dense.clone().lu().solve(&f).expect("nonsingular");
                black_box(q[0])
            })
        });
    }
    g.finish();
}

criterion_group!(benches, nelson_mcvaugh, element_count, dense_baseline);
criterion_main!(benches);
