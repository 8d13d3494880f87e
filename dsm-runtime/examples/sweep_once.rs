//! Probe: one 10000-point sweep of a rotor file, serial or parallel (`par`), for perf stat.
use dsm_runtime::Rotor;
use dsm_runtime::{sweep, sweep_parallel};
fn main() {
    let mut a = std::env::args().skip(1);
    let r = Rotor::from_file(a.next().unwrap()).unwrap();
    let par = a.next().as_deref() == Some("par");
    let reps: usize = a.next().and_then(|s| s.parse().ok()).unwrap_or(1);
    let speeds: Vec<f64> = (0..10_000).map(|i| 10.0 + 0.3 * i as f64).collect();
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    for _ in 0..reps {
        let s = if par {
            sweep_parallel(&r, &speeds)
        } else {
            sweep(&r, &speeds)
        }
        .unwrap();
        acc += s.max_residual();
    }
    println!(
        "{:.2} ms a sweep ({acc:e})",
        t.elapsed().as_secs_f64() * 1e3 / reps as f64
    );
}
