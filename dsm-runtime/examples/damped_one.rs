use dsm_runtime::solvers::damped::{damped_eigenvalues, DampedRegion};
use dsm_runtime::Rotor;
fn main() {
    let rotor = Rotor::from_file("/work/shared/rotors/kikuchi-three-disk.toml").unwrap();
    let s = damped_eigenvalues(&rotor, 1000.0, &DampedRegion::up_to(1600.0)).unwrap();
    println!("evaluations {}", s.evaluations);
}
