//! A fixed workload for instruction-level profiling of the generated kernels
//! (`valgrind --tool=callgrind`, see BENCHMARKS.md): each kernel is called through a
//! non-inlined wrapper so its cost is attributed to one symbol and to the lines of the
//! generated source.
//!
//! Usage: `kernel_profile [calls]` (default 100000 calls per kernel) for the profiler,
//! `kernel_profile --hyperbolic [calls]` for the hyperbolic sync-forward kernel alone, or
//! `kernel_profile --time` for interleaved timings: the kernels are timed in alternating short
//! batches and the minimum batch time is kept, so the ratios stay meaningful on a loaded machine
//! where criterion's medians of kernel and baseline, taken minutes apart, are not comparable.

use dsm_runtime::kernels::{
    self, direct, generated, ElementMatrix4, ElementMatrix8, SectionConstants,
};
use dsm_runtime::{BeamTheory, Material, ShaftElement};
use std::hint::black_box;
use std::time::Instant;

fn section(l: f64, d: f64) -> SectionConstants {
    let steel = Material::with_poisson(2.06e11, 7800.0, 0.3).expect("valid steel");
    ShaftElement::new(l, d, 0.0, steel, None, BeamTheory::Timoshenko)
        .expect("valid element")
        .section_constants()
}

#[inline(never)]
fn sync_forward_timoshenko(s: &SectionConstants, omega: f64) -> ElementMatrix4 {
    kernels::k4_sync_forward(BeamTheory::Timoshenko, s, omega)
}

#[inline(never)]
fn direct_timoshenko(s: &SectionConstants, omega: f64) -> ElementMatrix4 {
    direct::k4_direct(BeamTheory::Timoshenko, s, omega, omega)
}

#[inline(never)]
fn k8_sync_timoshenko(s: &SectionConstants, omega: f64) -> ElementMatrix8 {
    kernels::k8_sync(BeamTheory::Timoshenko, s, omega)
}

#[inline(never)]
fn invariants_then_hyperbolic(s: &SectionConstants, omega: f64) -> ElementMatrix4 {
    generated::k4_timoshenko_hyperbolic(&generated::invariants_timoshenko_sync_forward(s, omega))
}

#[inline(never)]
fn sync_pair_timoshenko(s: &SectionConstants, omega: f64) -> (ElementMatrix4, ElementMatrix4) {
    kernels::k4_sync_pair(BeamTheory::Timoshenko, s, omega)
}

#[inline(never)]
fn k4_general_timoshenko(s: &SectionConstants, lambda: f64, omega: f64) -> ElementMatrix4 {
    kernels::k4(BeamTheory::Timoshenko, s, lambda, omega)
}

#[inline(never)]
fn k8_general_timoshenko(s: &SectionConstants, lambda: f64, omega: f64) -> ElementMatrix8 {
    kernels::k8(BeamTheory::Timoshenko, s, lambda, omega)
}

#[inline(never)]
fn clamped_timoshenko(s: &SectionConstants, lambda: f64, omega: f64) -> f64 {
    kernels::clamped_determinant(BeamTheory::Timoshenko, s, lambda, omega)
}

#[inline(never)]
fn sync_backward_timoshenko(s: &SectionConstants, omega: f64) -> ElementMatrix4 {
    kernels::k4_sync_backward(BeamTheory::Timoshenko, s, omega)
}

#[inline(never)]
fn k4_complex_timoshenko(
    s: &SectionConstants,
    lambda: kernels::Complex64,
    omega: f64,
) -> [[kernels::Complex64; 4]; 4] {
    kernels::k4_complex(BeamTheory::Timoshenko, s, lambda, omega)
}

#[inline(never)]
fn hyperbolic_only(p: &kernels::Invariants) -> ElementMatrix4 {
    generated::k4_timoshenko_hyperbolic(p)
}

#[inline(never)]
fn transfer_only(p: &kernels::Invariants) -> ElementMatrix4 {
    generated::k4_timoshenko_transfer(p)
}

#[inline(never)]
fn sin_cos_fused(x: f64) -> f64 {
    let (s, c) = x.sin_cos();
    s + c
}

#[inline(never)]
fn sin_cos_apart(x: f64) -> f64 {
    // black_box between the two keeps LLVM from fusing them into one sincos call, as happens
    // in the generated hyperbolic kernel.
    let s = x.sin();
    black_box(s) + black_box(x).cos()
}

#[inline(never)]
fn invariants_sync_forward(s: &SectionConstants, omega: f64) -> kernels::Invariants {
    generated::invariants_timoshenko_sync_forward(s, omega)
}

#[inline(never)]
fn trigonometric_only(p: &kernels::Invariants) -> ElementMatrix4 {
    generated::k4_timoshenko_trigonometric(p)
}

#[inline(never)]
fn transcendentals(a: f64, b: f64, c: f64, mu1: f64, mu2: f64) -> [f64; 6] {
    [
        a.sqrt(),
        b.sqrt(),
        c.sqrt(),
        (-mu1).exp_m1(),
        mu2.sin(),
        mu2.cos(),
    ]
}

/// The transcendental calls of the hyperbolic kernel in its own dependency order, from the
/// invariants (`sqrt(V^2 + W)` -> division -> two square roots -> `exp_m1`, `sincos`): the
/// latency floor of the kernel, where `transcendentals` is their throughput.
#[inline(never)]
fn transcendentals_chained(v: f64, w: f64) -> [f64; 6] {
    let t6 = (w + v * v).sqrt();
    let t14 = v + t6.copysign(v);
    let tau2 = -t14;
    let tau1 = w / t14;
    let mu2 = (-tau2).sqrt();
    let mu1 = tau1.sqrt();
    let (s, c) = mu2.sin_cos();
    [t6, mu2, mu1, (-mu1).exp_m1(), s, c]
}

#[inline(never)]
fn transcendentals_trig(a: f64, b: f64, c: f64, m1: f64, mu2: f64) -> [f64; 7] {
    [
        a.sqrt(),
        b.sqrt(),
        c.sqrt(),
        m1.sin(),
        m1.cos(),
        mu2.sin(),
        mu2.cos(),
    ]
}

/// A named case of the interleaved timer: call `i` of a batch returns a value to sink.
type Case<'a> = (&'static str, Box<dyn FnMut(usize) -> f64 + 'a>);

/// Interleaved minimum-of-batches timing [ns per call] of each named closure.
fn interleaved(cases: &mut [Case<'_>]) -> Vec<f64> {
    const BATCH: usize = 2000;
    const ROUNDS: usize = 300;
    let mut best = vec![f64::INFINITY; cases.len()];
    let mut sink = 0.0;
    for _ in 0..ROUNDS {
        for (k, (_, f)) in cases.iter_mut().enumerate() {
            let t = Instant::now();
            for i in 0..BATCH {
                sink += f(i);
            }
            let ns = t.elapsed().as_nanos() as f64 / BATCH as f64;
            best[k] = best[k].min(ns);
        }
    }
    black_box(sink);
    best
}

fn time_all() {
    let fig4 = section(0.3, 0.02);
    let nelson = section(0.0127, 0.0406);
    let (p_hyp, _) = kernels::invariants(BeamTheory::Timoshenko, &fig4, 3000.0, 3000.0);
    let (p_tr, _) = kernels::invariants(BeamTheory::Timoshenko, &nelson, 2000.0, 2000.0);
    let (p_trig, _) = kernels::invariants(BeamTheory::Timoshenko, &fig4, 1.0e6, 0.0);
    let roots = |p: &kernels::Invariants| {
        let a = p.w + p.v * p.v;
        let t14 = p.v + a.sqrt().copysign(p.v);
        let (tau1, tau2) = if p.v >= 0.0 {
            (p.w / t14, -t14)
        } else {
            (-t14, p.w / t14)
        };
        (a, tau1, tau2)
    };
    let (a, tau1, tau2) = roots(&p_hyp);
    let (mu1, mu2) = (tau1.sqrt(), (-tau2).sqrt());
    let (at, tau1t, tau2t) = roots(&p_trig);
    let (m1t, mu2t) = ((-tau1t).sqrt(), (-tau2t).sqrt());
    let drift = |i: usize| (i % 7) as f64 * 1e-3;
    // A sweep point evaluates many independent kernels: 32 different hyperbolic elements and
    // speeds in one loop (throughput, consecutive calls overlap), and the same with each
    // call's speed depending on the previous result (latency); one figure per element.
    let batch: Vec<(SectionConstants, f64)> = (0..32)
        .map(|i| {
            (
                section(0.25 + 0.005 * i as f64, 0.02),
                2600.0 + 25.0 * i as f64,
            )
        })
        .collect();
    let batch_inv: Vec<kernels::Invariants> = batch
        .iter()
        .map(|(s, w)| kernels::invariants(BeamTheory::Timoshenko, s, *w, *w).0)
        .collect();
    let per = batch.len() as f64;
    let mut cases: Vec<Case<'_>> = vec![
        (
            "k4_sync_forward timoshenko fig4 3000 rad/s (hyperbolic)",
            Box::new(|i| {
                sync_forward_timoshenko(black_box(&fig4), black_box(3000.0 + drift(i)))[0][0]
            }),
        ),
        (
            "k4_direct timoshenko fig4 3000 rad/s",
            Box::new(|i| direct_timoshenko(black_box(&fig4), black_box(3000.0 + drift(i)))[0][0]),
        ),
        (
            "k4_timoshenko_hyperbolic alone",
            Box::new(|_| hyperbolic_only(black_box(&p_hyp))[0][0]),
        ),
        (
            "transcendentals 3 sqrt + exp_m1 + sin + cos",
            Box::new(|_| {
                transcendentals(
                    black_box(a),
                    black_box(-tau2),
                    black_box(tau1),
                    black_box(mu1),
                    black_box(mu2),
                )[5]
            }),
        ),
        (
            "transcendentals chained as in the kernel (from V, W)",
            Box::new(|i| {
                transcendentals_chained(
                    black_box(p_hyp.v),
                    black_box(p_hyp.w * (1.0 + drift(i) * 1e-9)),
                )[5]
            }),
        ),
        (
            "k4_sync_forward timoshenko fig4 500 rad/s (transfer)",
            Box::new(|i| {
                sync_forward_timoshenko(black_box(&fig4), black_box(500.0 + drift(i)))[0][0]
            }),
        ),
        (
            "k4_direct timoshenko fig4 500 rad/s",
            Box::new(|i| direct_timoshenko(black_box(&fig4), black_box(500.0 + drift(i)))[0][0]),
        ),
        (
            "k4_sync_forward timoshenko nelson 2000 rad/s (transfer)",
            Box::new(|i| {
                sync_forward_timoshenko(black_box(&nelson), black_box(2000.0 + drift(i)))[0][0]
            }),
        ),
        (
            "k4_direct timoshenko nelson 2000 rad/s",
            Box::new(|i| direct_timoshenko(black_box(&nelson), black_box(2000.0 + drift(i)))[0][0]),
        ),
        (
            "k4_timoshenko_transfer alone (nelson)",
            Box::new(|_| transfer_only(black_box(&p_tr))[0][0]),
        ),
        (
            "k4_timoshenko_trigonometric alone (fig4, lambda 1e6)",
            Box::new(|_| trigonometric_only(black_box(&p_trig))[0][0]),
        ),
        (
            "transcendentals 3 sqrt + 2 sin + 2 cos",
            Box::new(|_| {
                transcendentals_trig(
                    black_box(at),
                    black_box(-tau2t),
                    black_box(-tau1t),
                    black_box(m1t),
                    black_box(mu2t),
                )[6]
            }),
        ),
        (
            "sin + cos fused (sincos)",
            Box::new(|_| sin_cos_fused(black_box(mu2))),
        ),
        (
            "sin + cos apart (two calls)",
            Box::new(|_| sin_cos_apart(black_box(mu2))),
        ),
        (
            "invariants_timoshenko_sync_forward",
            Box::new(|i| invariants_sync_forward(black_box(&fig4), black_box(3000.0 + drift(i))).w),
        ),
        (
            "invariants + k4_timoshenko_hyperbolic, no dispatch (fig4 3000 rad/s)",
            Box::new(|i| {
                invariants_then_hyperbolic(black_box(&fig4), black_box(3000.0 + drift(i)))[0][0]
            }),
        ),
        (
            "k4_timoshenko_hyperbolic alone, drifting invariants",
            Box::new(|i| {
                let mut p = p_hyp;
                p.m *= 1.0 + drift(i) * 1e-9;
                hyperbolic_only(black_box(&p))[0][0]
            }),
        ),
        (
            "k4_sync_pair timoshenko fig4 3000 rad/s",
            Box::new(|i| {
                sync_pair_timoshenko(black_box(&fig4), black_box(3000.0 + drift(i))).1[0][0]
            }),
        ),
        (
            "k4_sync_pair timoshenko nelson 2000 rad/s",
            Box::new(|i| {
                sync_pair_timoshenko(black_box(&nelson), black_box(2000.0 + drift(i))).1[0][0]
            }),
        ),
        (
            "k4_sync_backward timoshenko nelson 2000 rad/s",
            Box::new(|i| {
                kernels::k4_sync_backward(
                    BeamTheory::Timoshenko,
                    black_box(&nelson),
                    black_box(2000.0 + drift(i)),
                )[0][0]
            }),
        ),
        (
            "k8_sync timoshenko fig4 3000 rad/s",
            Box::new(|i| {
                k8_sync_timoshenko(black_box(&fig4), black_box(3000.0 + drift(i)))[0][0].re
            }),
        ),
        (
            "k8_sync timoshenko fig4 500 rad/s",
            Box::new(|i| {
                k8_sync_timoshenko(black_box(&fig4), black_box(500.0 + drift(i)))[0][0].re
            }),
        ),
        (
            "k8_sync timoshenko nelson 2000 rad/s",
            Box::new(|i| {
                k8_sync_timoshenko(black_box(&nelson), black_box(2000.0 + drift(i)))[0][0].re
            }),
        ),
    ];
    cases.extend([
        (
            "batch of 32 hyperbolic k4_sync_forward, independent (per element)",
            Box::new(|i: usize| {
                let mut acc = 0.0;
                for (s, w) in black_box(&batch) {
                    acc += sync_forward_timoshenko(s, w + drift(i))[0][0];
                }
                acc
            }) as Box<dyn FnMut(usize) -> f64>,
        ),
        (
            "batch of 32 hyperbolic transcendental sets chained from (V, W), independent",
            Box::new(|i: usize| {
                let mut acc = 0.0;
                for p in black_box(&batch_inv) {
                    acc += transcendentals_chained(p.v, p.w * (1.0 + drift(i) * 1e-9))[5];
                }
                acc
            }),
        ),
        (
            "batch of 32 hyperbolic k4_sync_forward, dependent (latency)",
            Box::new(|i: usize| {
                let mut carry = drift(i);
                for (s, w) in black_box(&batch) {
                    carry = 0.0 * sync_forward_timoshenko(s, w + carry)[0][0];
                }
                carry
            }),
        ),
        (
            "batch of 32 hyperbolic transcendental sets chained, dependent (latency)",
            Box::new(|i: usize| {
                let mut carry = drift(i) * 1e-9;
                for p in black_box(&batch_inv) {
                    carry = 0.0 * transcendentals_chained(p.v, p.w * (1.0 + carry))[5];
                }
                carry
            }),
        ),
    ]);
    let best = interleaved(&mut cases);
    for ((name, _), ns) in cases.iter().zip(best) {
        // The batch cases are timed per batch; printed per element.
        let ns = if name.starts_with("batch of 32") {
            ns / per
        } else {
            ns
        };
        println!("{ns:8.1} ns  {name}");
    }
}

fn main() {
    if std::env::args().nth(1).as_deref() == Some("--time") {
        time_all();
        return;
    }
    let hyperbolic = std::env::args().nth(1).as_deref() == Some("--hyperbolic");
    let n: usize = std::env::args()
        .nth(if hyperbolic { 2 } else { 1 })
        .and_then(|a| a.parse().ok())
        .unwrap_or(100_000);
    let fig4 = section(0.3, 0.02);
    let nelson = section(0.0127, 0.0406);
    if hyperbolic {
        // Only the target of issue 6: the hyperbolic sync-forward front door and its
        // transcendental calls, so callgrind's per-call counts need no subtraction.
        let mut acc = 0.0;
        for i in 0..n {
            let w = 3000.0 + (i % 7) as f64 * 1e-3;
            acc += sync_forward_timoshenko(black_box(&fig4), black_box(w))[0][0];
            let (p, _) = kernels::invariants(BeamTheory::Timoshenko, &fig4, w, w);
            acc += transcendentals_chained(black_box(p.v), black_box(p.w))[5];
        }
        println!("{acc}");
        return;
    }
    let (p_hyp, _) = kernels::invariants(BeamTheory::Timoshenko, &fig4, 3000.0, 3000.0);
    let (p_tr, _) = kernels::invariants(BeamTheory::Timoshenko, &nelson, 2000.0, 2000.0);
    let mut acc = 0.0;
    for i in 0..n {
        // A small drift of the speed so nothing is loop-invariant.
        let w = 3000.0 + (i % 7) as f64 * 1e-3;
        acc += sync_forward_timoshenko(black_box(&fig4), black_box(w))[0][0];
        acc += direct_timoshenko(black_box(&fig4), black_box(w))[0][0];
        acc += k8_sync_timoshenko(black_box(&fig4), black_box(w))[0][0].re;
        acc += hyperbolic_only(black_box(&p_hyp))[0][0];
        acc += transfer_only(black_box(&p_tr))[0][0];
        // The same kernels at the transfer points (Nelson-McVaugh at running speed, Fig. 4
        // at 500 rad/s), the trigonometric point, the backward whirl and the determinant.
        let wn = 2000.0 + (i % 7) as f64 * 1e-3;
        let w5 = 500.0 + (i % 7) as f64 * 1e-3;
        acc += sync_forward_timoshenko(black_box(&nelson), black_box(wn))[0][0];
        acc += sync_forward_timoshenko(black_box(&fig4), black_box(w5))[0][0];
        acc += sync_backward_timoshenko(black_box(&fig4), black_box(w))[0][0];
        acc += sync_backward_timoshenko(black_box(&nelson), black_box(wn))[0][0];
        acc += k8_sync_timoshenko(black_box(&nelson), black_box(wn))[0][0].re;
        acc += k8_sync_timoshenko(black_box(&fig4), black_box(w5))[0][0].re;
        acc += sync_pair_timoshenko(black_box(&fig4), black_box(w)).1[0][0];
        acc += sync_pair_timoshenko(black_box(&nelson), black_box(wn)).1[0][0];
        acc += k4_general_timoshenko(black_box(&fig4), black_box(1.0e6 + w), black_box(0.0))[0][0];
        acc += k8_general_timoshenko(black_box(&fig4), black_box(w), black_box(2.0 * w))[0][0].re;
        acc += clamped_timoshenko(black_box(&fig4), black_box(w), black_box(w));
        acc += clamped_timoshenko(black_box(&nelson), black_box(wn), black_box(wn));
        acc += k4_complex_timoshenko(
            black_box(&fig4),
            black_box(kernels::Complex64::new(w, 0.05 * w)),
            black_box(w),
        )[0][0]
            .re;
        acc += transcendentals(
            black_box(110.0),
            black_box(10.0),
            black_box(10.5),
            black_box(3.2),
            black_box(3.1),
        )[5];
    }
    println!("{acc}");
}
