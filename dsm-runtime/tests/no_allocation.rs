//! A `Sweeper` does no heap allocation per speed point after set-up: in the 4x4 complex form
//! and the 8x8 real-plane form, on the forward/backward path of the real-plane form, on the
//! block-LU fast path and on the banded-LU fallback.
//!
//! A counting global allocator (this test binary only) counts the allocations of the current
//! thread, so the test harness's own threads do not disturb the count.

// A global allocator is an `unsafe impl` by definition; it only forwards to `System`.
#![allow(unsafe_code)]

use dsm_runtime::Form;
use dsm_runtime::Sweeper;
use dsm_runtime::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn bump() {
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        bump();
        System.alloc(layout)
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        bump();
        System.alloc_zeroed(layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        bump();
        System.realloc(ptr, layout, new_size)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

/// A 0.5 m element (d = 0.05 m) then three shorter ones, bearings at nodes 1 and 4, an
/// unbalance at node 2: node 0 carries only the first element, so its diagonal block is the
/// element's end block `K00`, which is singular at the element's cantilever frequencies.
fn rotor(kxx: f64, kyy: f64) -> Rotor {
    let steel = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
    let el = |l| ShaftElement::new(l, 0.05, 0.0, steel, None, BeamTheory::Timoshenko).unwrap();
    let c = BearingCoefficients {
        kxx,
        kyy,
        cxx: 50.0,
        cyy: 50.0,
        ..Default::default()
    };
    Rotor::new(
        "overhung",
        vec![el(0.5), el(0.2), el(0.2), el(0.2)],
        vec![],
        vec![
            Bearing::constant(1, c).unwrap(),
            Bearing::constant(4, c).unwrap(),
        ],
        vec![],
        vec![Unbalance::new(2, 1e-4, 0.0).unwrap()],
    )
    .unwrap()
}

/// A speed [rad/s] where `det K00` of the rotor's first element (forward whirl, synchronous)
/// changes sign, found by bisection to the last bit: there the block LU's first pivot block
/// is singular to working precision and the banded LU must take over.
fn singular_first_block(r: &Rotor) -> f64 {
    let det = |w: f64| {
        let k = r.elements()[0].forward(w, w);
        k[0][0] * k[1][1] - k[0][1] * k[1][0]
    };
    let (mut lo, mut hi) = (100.0, 3000.0);
    assert!(
        det(lo).signum() != det(hi).signum(),
        "a cantilever root in range"
    );
    while hi - lo > 2.0 * f64::EPSILON * hi {
        let mid = 0.5 * (lo + hi);
        if det(mid).signum() == det(lo).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

fn check(r: &Rotor, form_expected: Form) {
    let before = allocations();
    let mut sw = Sweeper::new(r).unwrap();
    assert!(
        allocations() > before,
        "the counter sees the set-up's allocations"
    );
    assert_eq!(sw.form(), form_expected);
    let hard = singular_first_block(r);
    // Warm-up point: lazily initialised state outside the sweeper (none expected) is set up.
    sw.solve(500.0).unwrap();
    let misses_before = sw.fast_path_misses();
    let before = allocations();
    let mut acc = 0.0;
    for i in 0..500 {
        let w = 10.0 + 7.3 * i as f64;
        acc += sw.solve(w).unwrap().nodes[2].orbit().major;
    }
    let fast = allocations() - before;
    // The first path of either form (forward/backward chains) took every point.
    assert_eq!(
        sw.fast_path_misses(),
        misses_before,
        "points off the forward/backward path"
    );
    let fallbacks_before = sw.fallback_points();
    let before = allocations();
    for k in 0..5 {
        let w = hard * (1.0 + k as f64 * f64::EPSILON);
        let res = sw.solve(w).unwrap();
        assert!(res.backward_error < 1e-14, "{}", res.backward_error);
        acc += res.nodes[2].orbit().major;
    }
    let slow = allocations() - before;
    assert!(acc.is_finite());
    assert_eq!(fast, 0, "allocations on the fast path ({form_expected:?})");
    assert!(
        sw.fallback_points() > fallbacks_before,
        "the singular first block reached the fallback ({form_expected:?})"
    );
    assert_eq!(
        slow, 0,
        "allocations on the fallback path ({form_expected:?})"
    );
}

#[test]
fn a_sweep_does_not_allocate_per_point() {
    check(&rotor(1e7, 1e7), Form::Complex);
    check(&rotor(1e7, 4e6), Form::RealPlane);
}
