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
//! `kernel_profile --families` times every kernel family the sweeps use the same way, each next
//! to its own transcendental calls chained from its invariants, and prints the ratios (the
//! interleaved twin of the criterion group `vs_calls` in `benches/kernels.rs`), each front door
//! also next to the same calls from its own inputs `(s, lambda, omega)` (the generated
//! invariants inlined ahead of the calls in one function, as the front door has them), and the
//! hyperbolic Rayleigh and Timoshenko kernels once more from their invariants (the calls' own
//! starting point: what the front door adds is then the invariants and the regime choice), each
//! 8x8 of Eq. 31 next to its two 4x4 halves alone, and the Eq. 31 combination alone;
//! `kernel_profile --families <case> <n>` runs one of those cases `n` times, for callgrind.

use dsm_runtime::kernels::Theory;
use dsm_runtime::kernels::{
    self, direct, generated, ElementMatrix4, ElementMatrix8, SectionConstants,
};
use dsm_runtime::{BeamTheory, Material, ShaftElement};
use std::hint::black_box;
use std::time::Instant;

/// The synchronous forward invariants as the element cache computes them (through the element
/// prologue: the generated synchronous invariants are prepared only).
fn sync_forward<T: Theory>(s: &SectionConstants, omega: f64) -> kernels::Invariants {
    T::invariants_sync_forward_prepared(&T::prologue(s), omega)
}

/// The synchronous backward invariants (see [`sync_forward`]).
fn sync_backward<T: Theory>(s: &SectionConstants, omega: f64) -> kernels::Invariants {
    T::invariants_sync_backward_prepared(&T::prologue(s), omega)
}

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
    generated::k4_timoshenko_hyperbolic(&sync_forward::<generated::Timoshenko>(s, omega))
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
    sync_forward::<generated::Timoshenko>(s, omega)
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

/// The transcendental calls of the kernel of `theory` in `regime`, from its invariants,
/// chained as the generated kernel chains them (the same functions as the criterion group
/// `vs_calls`): transfer, the dispatch's `sqrt(V^2 + W)` alone; Euler-Bernoulli hyperbolic,
/// `sqrt(W)`, its `sqrt`, `sincos`, `exp_m1`; hyperbolic with `V`, `sqrt(V^2 + W)`, the stable
/// roots, two `sqrt`, `exp_m1(-mu1)`, `sincos(mu2)`; trigonometric, two `sqrt`, two `sincos`.
#[inline(always)]
fn calls_of(theory: BeamTheory, regime: kernels::Regime, v: f64, w: f64, disc: f64) -> [f64; 7] {
    use kernels::Regime;
    let roots = || {
        let root = disc.sqrt();
        let t = v + root.copysign(v);
        let (tau1, tau2) = if v >= 0.0 { (w / t, -t) } else { (-t, w / t) };
        (root, tau1, tau2)
    };
    match (regime, theory) {
        (Regime::Transfer, _) => [disc.sqrt(), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        (Regime::Hyperbolic, BeamTheory::EulerBernoulli) => {
            let tau = w.sqrt();
            let mu = tau.sqrt();
            let (s, c) = mu.sin_cos();
            [tau, mu, s, c, (-mu).exp_m1(), 0.0, 0.0]
        }
        (Regime::Hyperbolic, _) => {
            let (root, tau1, tau2) = roots();
            let (mu1, mu2) = (tau1.sqrt(), (-tau2).sqrt());
            let (s, c) = mu2.sin_cos();
            [root, mu1, mu2, (-mu1).exp_m1(), s, c, 0.0]
        }
        (Regime::Trigonometric, _) => {
            let (root, tau1, tau2) = roots();
            let (m1, mu2) = ((-tau1).sqrt(), (-tau2).sqrt());
            let (s1, c1) = m1.sin_cos();
            let (s2, c2) = mu2.sin_cos();
            [root, m1, mu2, s1, c1, s2, c2]
        }
    }
}

/// `calls_of` specialised to one theory and regime, not inlined (one symbol for callgrind, no
/// run-time match on the kind in the measured calls), the invariants `(V, W, V^2 + W)` passed
/// in registers as the kernels' `(s, omega)` are.
type CallsOf = fn(f64, f64, f64) -> [f64; 7];

/// The chained calls at the invariants `p`, `W` drifted by the relative `dw` (nothing
/// loop-invariant).
#[inline(always)]
fn call_at(c: CallsOf, p: &kernels::Invariants, dw: f64) -> [f64; 7] {
    c(
        black_box(p.v),
        black_box(p.w * (1.0 + dw)),
        black_box(p.disc),
    )
}

fn calls_chained_of(theory: BeamTheory, regime: kernels::Regime) -> CallsOf {
    use kernels::Regime::{Hyperbolic, Transfer, Trigonometric};
    #[inline(never)]
    fn transfer(v: f64, w: f64, disc: f64) -> [f64; 7] {
        calls_of(BeamTheory::Timoshenko, Transfer, v, w, disc)
    }
    #[inline(never)]
    fn hyperbolic_euler_bernoulli(v: f64, w: f64, disc: f64) -> [f64; 7] {
        calls_of(BeamTheory::EulerBernoulli, Hyperbolic, v, w, disc)
    }
    #[inline(never)]
    fn hyperbolic(v: f64, w: f64, disc: f64) -> [f64; 7] {
        calls_of(BeamTheory::Timoshenko, Hyperbolic, v, w, disc)
    }
    #[inline(never)]
    fn trigonometric(v: f64, w: f64, disc: f64) -> [f64; 7] {
        calls_of(BeamTheory::Timoshenko, Trigonometric, v, w, disc)
    }
    match (regime, theory) {
        (Transfer, _) => transfer,
        (Hyperbolic, BeamTheory::EulerBernoulli) => hyperbolic_euler_bernoulli,
        (Hyperbolic, _) => hyperbolic,
        (Trigonometric, _) => trigonometric,
    }
}

/// The chained calls of `theory` in `regime` from the front door's own inputs `(s, lambda,
/// omega)`: the generated invariants (the synchronous forward ones, `lambda` taken as `omega`,
/// if `sync`) inlined ahead of the calls in one function, as the front door has them ahead of
/// its regime kernel.
type CallsFromInputs = fn(&SectionConstants, f64, f64) -> [f64; 7];

fn calls_from_inputs_of(
    theory: BeamTheory,
    regime: kernels::Regime,
    sync: bool,
) -> CallsFromInputs {
    use kernels::Regime::{Hyperbolic, Transfer, Trigonometric};
    macro_rules! chained {
        ($inv:expr, $theory:expr, $regime:expr) => {{
            #[inline(never)]
            fn f(s: &SectionConstants, l: f64, w: f64) -> [f64; 7] {
                #[allow(clippy::redundant_closure_call)]
                let p: kernels::Invariants = ($inv)(s, l, w);
                calls_of($theory, $regime, p.v, p.w, p.disc)
            }
            f as CallsFromInputs
        }};
    }
    use BeamTheory::{EulerBernoulli, Rayleigh, Timoshenko};
    match (theory, regime, sync) {
        (EulerBernoulli, Hyperbolic, true) => chained!(
            |s, l, _| sync_forward::<generated::EulerBernoulli>(s, l),
            EulerBernoulli,
            Hyperbolic
        ),
        (Rayleigh, Hyperbolic, true) => chained!(
            |s, l, _| sync_forward::<generated::Rayleigh>(s, l),
            Rayleigh,
            Hyperbolic
        ),
        (Timoshenko, Hyperbolic, true) => chained!(
            |s, l, _| sync_forward::<generated::Timoshenko>(s, l),
            Timoshenko,
            Hyperbolic
        ),
        (Timoshenko, Hyperbolic, false) => chained!(
            generated::invariants_timoshenko_general,
            Timoshenko,
            Hyperbolic
        ),
        (Timoshenko, Trigonometric, false) => chained!(
            generated::invariants_timoshenko_general,
            Timoshenko,
            Trigonometric
        ),
        (EulerBernoulli, _, true) => chained!(
            |s, l, _| sync_forward::<generated::EulerBernoulli>(s, l),
            EulerBernoulli,
            Transfer
        ),
        (Rayleigh, _, true) => chained!(
            |s, l, _| sync_forward::<generated::Rayleigh>(s, l),
            Rayleigh,
            Transfer
        ),
        (_, _, true) => chained!(
            |s, l, _| sync_forward::<generated::Timoshenko>(s, l),
            Timoshenko,
            Transfer
        ),
        _ => unreachable!("no such front-door case in `time_families`"),
    }
}

/// Both synchronous whirls' chained calls of `theory` (both in `regime`) from `(s, omega)`, the
/// forward and backward invariants inlined ahead of them in one function, as `k8_sync` has them.
type PairCallsFromInputs = fn(&SectionConstants, f64) -> ([f64; 7], [f64; 7]);

fn pair_calls_from_inputs_of(theory: BeamTheory, regime: kernels::Regime) -> PairCallsFromInputs {
    use kernels::Regime::{Hyperbolic, Transfer};
    macro_rules! both {
        ($fwd:path, $bwd:path, $theory:expr, $regime:expr) => {{
            #[inline(never)]
            fn f(s: &SectionConstants, w: f64) -> ([f64; 7], [f64; 7]) {
                let (pf, pb) = ($fwd(s, w), $bwd(s, w));
                (
                    calls_of($theory, $regime, pf.v, pf.w, pf.disc),
                    calls_of($theory, $regime, pb.v, pb.w, pb.disc),
                )
            }
            f as PairCallsFromInputs
        }};
    }
    match (theory, regime) {
        (BeamTheory::Timoshenko, Hyperbolic) => both!(
            sync_forward::<generated::Timoshenko>,
            sync_backward::<generated::Timoshenko>,
            BeamTheory::Timoshenko,
            Hyperbolic
        ),
        (BeamTheory::Timoshenko, Transfer) => both!(
            sync_forward::<generated::Timoshenko>,
            sync_backward::<generated::Timoshenko>,
            BeamTheory::Timoshenko,
            Transfer
        ),
        (BeamTheory::EulerBernoulli, Hyperbolic) => both!(
            sync_forward::<generated::EulerBernoulli>,
            sync_backward::<generated::EulerBernoulli>,
            BeamTheory::EulerBernoulli,
            Hyperbolic
        ),
        _ => unreachable!("no such k8 case in `time_families`"),
    }
}

/// The harness of a calls case without the calls (its instructions are the overhead to
/// subtract from the callgrind counts of `--families <case> <n>`).
#[inline(never)]
fn no_calls_of(v: f64, w: f64, disc: f64) -> [f64; 7] {
    [w, v, disc, 0.0, 0.0, 0.0, 0.0]
}

// The front doors of one theory as fn pointers (`kernels::k4_sync_forward_of` and its
// siblings): through `kernels::k4_sync_forward(theory, ..)` with a run-time theory, LLVM would
// stop inlining that front door everywhere in this binary, `sync_forward_timoshenko` included
// (+17 instructions a call there).
/// `--families`: every kernel family the sweeps use, interleaved with its chained calls;
/// with `count = Some((case, n))` only case number `case` (0-based, in the printed order), `n`
/// times, for callgrind (instructions a call = difference of two `n`, divided).
fn time_families(count: Option<(usize, usize)>) {
    use kernels::Regime::{Hyperbolic, Transfer, Trigonometric};
    use BeamTheory::{EulerBernoulli, Rayleigh, Timoshenko};
    let sec = |theory, l, d| {
        let steel = Material::with_poisson(2.06e11, 7800.0, 0.3).expect("valid steel");
        ShaftElement::new(l, d, 0.0, steel, None, theory)
            .expect("valid element")
            .section_constants()
    };
    let inv = |theory, s: &SectionConstants, lambda, omega, regime| {
        let (p, picked) = kernels::invariants(theory, s, lambda, omega);
        assert_eq!(picked, regime, "{theory:?} at ({lambda}, {omega}) rad/s");
        p
    };
    let drift = |i: usize| (i % 7) as f64 * 1e-3;
    let mut cases: Vec<Case<'_>> = Vec::new();
    // 4x4 families: (name, theory, l, d, lambda, omega, regime); lambda == omega is the
    // synchronous front door, otherwise the general whirl.
    let k4_points = [
        (
            "k4 euler_bernoulli hyperbolic (fig4 3000)",
            EulerBernoulli,
            0.3,
            0.02,
            3000.0,
            3000.0,
            Hyperbolic,
        ),
        (
            "k4 euler_bernoulli transfer (nelson 2000)",
            EulerBernoulli,
            0.0127,
            0.0406,
            2000.0,
            2000.0,
            Transfer,
        ),
        (
            "k4 rayleigh hyperbolic (fig4 3000)",
            Rayleigh,
            0.3,
            0.02,
            3000.0,
            3000.0,
            Hyperbolic,
        ),
        (
            "k4 rayleigh transfer (nelson 2000)",
            Rayleigh,
            0.0127,
            0.0406,
            2000.0,
            2000.0,
            Transfer,
        ),
        (
            "k4 timoshenko hyperbolic (fig4 3000)",
            Timoshenko,
            0.3,
            0.02,
            3000.0,
            3000.0,
            Hyperbolic,
        ),
        (
            "k4 timoshenko transfer (nelson 2000)",
            Timoshenko,
            0.0127,
            0.0406,
            2000.0,
            2000.0,
            Transfer,
        ),
        (
            "k4 timoshenko transfer (fig4 500)",
            Timoshenko,
            0.3,
            0.02,
            500.0,
            500.0,
            Transfer,
        ),
        (
            "k4 timoshenko hyperbolic general (fig4 3000, 1000)",
            Timoshenko,
            0.3,
            0.02,
            3000.0,
            1000.0,
            Hyperbolic,
        ),
        (
            "k4 timoshenko trigonometric (fig4 1e6, 0)",
            Timoshenko,
            0.3,
            0.02,
            1.0e6,
            0.0,
            Trigonometric,
        ),
    ];
    for (name, theory, l, d, lambda, omega, regime) in k4_points {
        let s = sec(theory, l, d);
        let p = inv(theory, &s, lambda, omega, regime);
        let (sync, general) = (kernels::k4_sync_forward_of(theory), kernels::k4_of(theory));
        cases.push((
            name,
            Box::new(move |i| {
                if lambda == omega {
                    sync(black_box(&s), black_box(omega + drift(i)))[0][0]
                } else {
                    general(
                        black_box(&s),
                        black_box(lambda + drift(i)),
                        black_box(omega),
                    )[0][0]
                }
            }),
        ));
        let c = calls_chained_of(theory, regime);
        cases.push((
            "  its calls",
            Box::new(move |i| call_at(c, &p, drift(i) * 1e-9)[6]),
        ));
        // The same calls from the front door's own inputs: the generated invariants of
        // `(s, omega)` first (what the front door adds to its regime kernel), then the calls.
        let from_inputs = calls_from_inputs_of(theory, regime, lambda == omega);
        cases.push((
            "  its calls from (s, omega), invariants first",
            Box::new(move |i| {
                from_inputs(
                    black_box(&s),
                    black_box(lambda + drift(i) * 1e-9),
                    black_box(omega),
                )[6]
            }),
        ));
    }
    let k8_points = [
        (
            "k8_sync timoshenko hyperbolic (fig4 3000)",
            Timoshenko,
            0.3,
            0.02,
            3000.0,
            Hyperbolic,
            Hyperbolic,
        ),
        (
            "k8_sync timoshenko transfer (nelson 2000)",
            Timoshenko,
            0.0127,
            0.0406,
            2000.0,
            Transfer,
            Transfer,
        ),
        (
            "k8_sync euler_bernoulli hyperbolic (fig4 3000)",
            EulerBernoulli,
            0.3,
            0.02,
            3000.0,
            Hyperbolic,
            Hyperbolic,
        ),
    ];
    for (name, theory, l, d, omega, rf, rb) in k8_points {
        let s = sec(theory, l, d);
        let (pf, pb) = (
            inv(theory, &s, omega, omega, rf),
            inv(theory, &s, -omega, omega, rb),
        );
        let k8 = kernels::k8_sync_of(theory);
        cases.push((
            name,
            Box::new(move |i| k8(black_box(&s), black_box(omega + drift(i)))[0][0].re),
        ));
        let (cf, cb) = (calls_chained_of(theory, rf), calls_chained_of(theory, rb));
        cases.push((
            "  its calls (both whirls)",
            Box::new(move |i| {
                call_at(cf, &pf, drift(i) * 1e-9)[6] + call_at(cb, &pb, drift(i) * 1e-9)[6]
            }),
        ));
        let both = pair_calls_from_inputs_of(theory, rf);
        cases.push((
            "  its calls from (s, omega), both whirls",
            Box::new(move |i| {
                let (f, b) = both(black_box(&s), black_box(omega + drift(i) * 1e-9));
                f[6] + b[6]
            }),
        ));
        // The 8x8 less its Eq. 31 combination: what the 1 KiB result adds to the arithmetic.
        let pair = kernels::k4_sync_pair_of(theory);
        cases.push((
            "  its two 4x4 halves alone (k4_sync_pair)",
            Box::new(move |i| pair(black_box(&s), black_box(omega + drift(i))).1[0][0]),
        ));
    }
    // The Eq. 31 combination alone, from two ready 4x4 halves: 64 complex entries stored into
    // the caller's 1 KiB result (its cost depends on that buffer's alignment, BENCHMARKS.md).
    let s = sec(Timoshenko, 0.3, 0.02);
    let (kf, kb) = kernels::k4_sync_pair(Timoshenko, &s, 3000.0);
    #[inline(never)]
    fn combination(kf: &ElementMatrix4, kb: &ElementMatrix4) -> ElementMatrix8 {
        generated::anisotropic(kf, kb)
    }
    cases.push((
        "anisotropic (Eq. 31 combination) alone, from both halves",
        Box::new(move |i| {
            let mut f = kf;
            f[0][0] += drift(i);
            combination(black_box(&f), black_box(&kb))[0][0].re
        }),
    ));
    // The prepared pair of the response's element cache: one hyperbolic element, and the
    // 18 elements of Nelson-McVaugh at 2000 rad/s (transfer, both whirls) per element.
    let s = sec(Timoshenko, 0.3, 0.02);
    let e = kernels::prologue(Timoshenko, &s);
    let (pf, pb) = (
        inv(Timoshenko, &s, 3000.0, 3000.0, Hyperbolic),
        inv(Timoshenko, &s, -3000.0, 3000.0, Hyperbolic),
    );
    let pair = kernels::k4_sync_pair_prepared_of(Timoshenko);
    cases.push((
        "k4_pair_prepared timoshenko hyperbolic (fig4 3000)",
        Box::new(move |i| pair(black_box(&e), black_box(3000.0 + drift(i))).1[0][0]),
    ));
    let c = calls_chained_of(Timoshenko, Hyperbolic);
    cases.push((
        "  its calls (both whirls)",
        Box::new(move |i| {
            call_at(c, &pf, drift(i) * 1e-9)[6] + call_at(c, &pb, drift(i) * 1e-9)[6]
        }),
    ));
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../rotors/nelson-mcvaugh.toml");
    let rotor = dsm_runtime::Rotor::from_file(path).expect("the Nelson-McVaugh rotor file");
    let nelson: Vec<(_, kernels::ElementPrologue)> = rotor
        .elements()
        .iter()
        .map(|el| {
            (
                kernels::k4_sync_pair_prepared_of(el.theory),
                kernels::prologue(el.theory, &el.section_constants()),
            )
        })
        .collect();
    let nelson_inv: Vec<(CallsOf, kernels::Invariants)> = rotor
        .elements()
        .iter()
        .flat_map(|el| {
            let (s, c) = (
                el.section_constants(),
                calls_chained_of(el.theory, Transfer),
            );
            [
                (c, inv(el.theory, &s, 2000.0, 2000.0, Transfer)),
                (c, inv(el.theory, &s, -2000.0, 2000.0, Transfer)),
            ]
        })
        .collect();
    let per = nelson.len() as f64;
    cases.push((
        "k4_pair_prepared nelson x18 (2000), per element",
        Box::new(move |i| {
            let mut acc = 0.0;
            for (pair, e) in black_box(&nelson) {
                acc += pair(e, 2000.0 + drift(i)).1[0][0];
            }
            acc / per
        }),
    ));
    cases.push((
        "  its calls (both whirls), x18, per element",
        Box::new(move |i| {
            let mut acc = 0.0;
            for (c, p) in black_box(&nelson_inv) {
                acc += c(p.v, p.w * (1.0 + drift(i) * 1e-9), p.disc)[0];
            }
            acc / per
        }),
    ));
    // The hyperbolic kernels alone, from their invariants (the calls' own starting point): the
    // front door's extra is then the invariants and the regime choice.
    type RegimeKernel = fn(&kernels::Invariants) -> ElementMatrix4;
    let from_invariants: [(&str, BeamTheory, RegimeKernel); 2] = [
        (
            "k4 rayleigh hyperbolic from its invariants (fig4 3000)",
            Rayleigh,
            |p| generated::k4_rayleigh_hyperbolic(p),
        ),
        (
            "k4 timoshenko hyperbolic from its invariants (fig4 3000)",
            Timoshenko,
            |p| generated::k4_timoshenko_hyperbolic(p),
        ),
    ];
    for (name, theory, kernel) in from_invariants {
        let p = inv(theory, &sec(theory, 0.3, 0.02), 3000.0, 3000.0, Hyperbolic);
        cases.push((
            name,
            Box::new(move |i| {
                let mut q = p;
                q.w *= 1.0 + drift(i) * 1e-9;
                kernel(black_box(&q))[0][0]
            }),
        ));
        let c = calls_chained_of(theory, Hyperbolic);
        cases.push((
            "  its calls",
            Box::new(move |i| call_at(c, &p, drift(i) * 1e-9)[6]),
        ));
    }
    // The 8x8 of Eq. 31 from both whirls' invariants: two regime kernels and the combination.
    #[inline(never)]
    fn k8_from(pf: &kernels::Invariants, pb: &kernels::Invariants) -> ElementMatrix8 {
        generated::anisotropic(
            &generated::k4_timoshenko_hyperbolic(pf),
            &generated::k4_timoshenko_hyperbolic(pb),
        )
    }
    let s = sec(Timoshenko, 0.3, 0.02);
    let (pf, pb) = (
        inv(Timoshenko, &s, 3000.0, 3000.0, Hyperbolic),
        inv(Timoshenko, &s, -3000.0, 3000.0, Hyperbolic),
    );
    cases.push((
        "k8 timoshenko hyperbolic from its invariants (fig4 3000)",
        Box::new(move |i| {
            let (mut f, mut b) = (pf, pb);
            f.w *= 1.0 + drift(i) * 1e-9;
            b.w *= 1.0 + drift(i) * 1e-9;
            k8_from(black_box(&f), black_box(&b))[0][0].re
        }),
    ));
    let c = calls_chained_of(Timoshenko, Hyperbolic);
    cases.push((
        "  its calls (both whirls)",
        Box::new(move |i| {
            call_at(c, &pf, drift(i) * 1e-9)[6] + call_at(c, &pb, drift(i) * 1e-9)[6]
        }),
    ));
    let p = inv(
        Timoshenko,
        &sec(Timoshenko, 0.3, 0.02),
        3000.0,
        3000.0,
        Hyperbolic,
    );
    cases.push((
        "harness overhead of a calls case (no calls)",
        Box::new(move |i| call_at(black_box(no_calls_of), &p, drift(i) * 1e-9)[0]),
    ));
    if let Some((case, n)) = count {
        let f = &mut cases[case].1;
        let mut sink = 0.0;
        for i in 0..n {
            sink += f(i);
        }
        println!("{}: {sink}", cases[case].0);
        return;
    }
    let best = interleaved(&mut cases);
    let mut kernel_ns = f64::NAN;
    for ((name, _), ns) in cases.iter().zip(best) {
        let ns = if name.contains("x18") { ns / per } else { ns };
        if name.starts_with("  ") {
            println!("{ns:8.1} ns  {name:<52} ratio {:5.2}x", kernel_ns / ns);
        } else {
            kernel_ns = ns;
            println!("{ns:8.1} ns  {name}");
        }
    }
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
    if std::env::args().nth(1).as_deref() == Some("--families") {
        let arg = |k: usize| std::env::args().nth(k).and_then(|a| a.parse().ok());
        time_families(arg(2).zip(arg(3)));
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
        // Only the kernel target's case: the hyperbolic sync-forward front door and its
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
