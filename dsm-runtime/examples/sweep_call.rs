//! Probe: the time of one short `sweep_parallel` call (set-up included), for comparing a call
//! through the Python package with the library (`bench/python/python_overhead.py`).
use dsm_runtime::{sweep_parallel, Rotor};
fn main() {
    let mut a = std::env::args().skip(1);
    let r = Rotor::from_file(a.next().unwrap()).unwrap();
    let points: usize = a.next().and_then(|s| s.parse().ok()).unwrap_or(1);
    let reps: usize = a.next().and_then(|s| s.parse().ok()).unwrap_or(2000);
    let speeds: Vec<f64> = (0..points).map(|i| 1000.0 + 0.3 * i as f64).collect();
    let mut acc = 0.0;
    let t = std::time::Instant::now();
    for _ in 0..reps {
        acc += sweep_parallel(&r, &speeds).unwrap().max_residual();
    }
    println!(
        "{:.2} us a call ({acc:e})",
        t.elapsed().as_secs_f64() * 1e6 / reps as f64
    );
}
