//! Rough timing of the unbalance response per speed point (the benchmarks are the reference).
use dsm_runtime::Rotor;
use dsm_runtime::Sweeper;
fn main() {
    let path = std::env::args().nth(1).unwrap();
    let r = Rotor::from_file(&path).unwrap();
    let mut s = Sweeper::new(&r).unwrap();
    // Optional point count (small under callgrind).
    let n: usize = std::env::args()
        .nth(2)
        .and_then(|a| a.parse().ok())
        .unwrap_or(20000);
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    for i in 0..n {
        let w = 10.0 + 3000.0 * i as f64 / n as f64;
        let nodes = &s.solve(w).unwrap().nodes;
        // Node 4 (Nelson-McVaugh's disk), or the last node of a shorter rotor.
        acc += nodes[4.min(nodes.len() - 1)].orbit().major;
    }
    let dt = t.elapsed().as_secs_f64() / n as f64;
    println!("{:.2} us per point ({acc:e})", dt * 1e6);
}
