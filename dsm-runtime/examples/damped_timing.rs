use dsm_runtime::solvers::damped::{damped_eigenvalues, DampedRegion, DampedStiffness};
use dsm_runtime::Rotor;
use num_complex::Complex64;
fn main() {
    let rotor = Rotor::from_file("/work/shared/rotors/kikuchi-three-disk.toml").unwrap();
    let mut k = DampedStiffness::new(&rotor, 1000.0).unwrap();
    let sc = rotor.elements[1].section_constants();
    let t = std::time::Instant::now();
    let mut acc = Complex64::new(0.0, 0.0);
    for i in 0..10000 { acc += dsm_runtime::solvers::damped::element::k8(rotor.elements[1].theory, &sc, Complex64::new(300.0 + i as f64 * 0.1, 20.0), 1000.0)[0][0]; }
    println!("k8 {:?} {acc}", t.elapsed() / 10000);
    let t = std::time::Instant::now();
    for i in 0..10000 { acc += dsm_runtime::kernels::k8(rotor.elements[1].theory, &sc, 300.0 + i as f64 * 0.1, 1000.0)[0][0]; }
    println!("generated real k8 {:?} {acc}", t.elapsed() / 10000);
    let t = std::time::Instant::now();
    for i in 0..1000 { k.assemble(Complex64::new(300.0 + i as f64, 20.0)).unwrap(); }
    println!("assemble {:?}", t.elapsed() / 1000);
    let t = std::time::Instant::now();
    for i in 0..1000 { k.factor(Complex64::new(300.0 + i as f64, 20.0)).unwrap(); }
    println!("factor {:?}", t.elapsed() / 1000);
    let t = std::time::Instant::now();
    let n = 20;
    let mut ev = 0;
    for _ in 0..n { ev = damped_eigenvalues(&rotor, 1000.0, &DampedRegion::up_to(1600.0)).unwrap().evaluations; }
    println!("solve {:?} evaluations {ev}", t.elapsed() / n);
}
#[allow(dead_code)]
fn element_timing() {}
