//! The first N damped eigenvalues of a rotor at one spin, repeated, for profiling
//! (`valgrind --tool=callgrind`):
//! `cargo run --release -p dsm-runtime --example damped_profile -- ROTOR.toml SPIN N REPEAT [MAX]`
//! (with `MAX`: every eigenvalue below `MAX` rad/s instead of the first `N`).

use dsm_runtime::Rotor;
use dsm_runtime::{damped_eigenvalues, first_damped_eigenvalues, DampedRegion};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let file = args
        .get(1)
        .map(String::as_str)
        .unwrap_or("rotors/nelson-mcvaugh.toml");
    let spin: f64 = args
        .get(2)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(2000.0);
    let count: usize = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(8);
    let repeat: usize = args.get(4).map(|s| s.parse()).transpose()?.unwrap_or(1);
    let max: Option<f64> = args.get(5).map(|s| s.parse()).transpose()?;
    let rotor = Rotor::from_file(file)?;
    let start = std::time::Instant::now();
    let mut last = None;
    for _ in 0..repeat {
        last = Some(match max {
            Some(m) => damped_eigenvalues(&rotor, spin, &DampedRegion::up_to(m))?,
            None => first_damped_eigenvalues(&rotor, spin, count, 1000.0, 1e7)?,
        });
    }
    let elapsed = start.elapsed().as_secs_f64() / repeat.max(1) as f64;
    if let Some(sol) = last {
        println!(
            "{} eigenvalues, counted {}, {} evaluations of K, {:.3} ms a call",
            sol.eigenvalues.len(),
            sol.counted,
            sol.evaluations,
            1e3 * elapsed
        );
        for e in &sol.eigenvalues {
            println!(
                "{:>3} {:>22.15e} {:>22.15e} x{} {:>8.4} {}",
                e.index,
                e.lambda.re,
                e.lambda.im,
                e.multiplicity,
                e.log_decrement(),
                e.mode.whirl().name()
            );
        }
    }
    Ok(())
}
