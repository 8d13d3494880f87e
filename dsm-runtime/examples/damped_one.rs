use dsm_runtime::solvers::damped::{damped_eigenvalues, DampedRegion};
use dsm_runtime::Rotor;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let rotor = Rotor::from_file(&a[1]).unwrap();
    let spin: f64 = a[2].parse().unwrap();
    let w: f64 = a[3].parse().unwrap();
    let t = std::time::Instant::now();
    let s = damped_eigenvalues(&rotor, spin, &DampedRegion::up_to(w)).unwrap();
    println!("evaluations {} found {} in {:?} elements {}", s.evaluations, s.eigenvalues.len(), t.elapsed(), rotor.elements.len());
}
