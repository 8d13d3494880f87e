use dsm_runtime::solvers::damped::contour::{winding_number, Rectangle};
use dsm_runtime::solvers::damped::{damped_eigenvalues, stability_map, DampedRegion, DampedStiffness};
use dsm_runtime::{Bearing, BearingCoefficients, Rotor};
fn main() {
    let mut rotor = Rotor::from_file("/work/shared/rotors/kikuchi-three-disk.toml").unwrap();
    let at = |q: f64| BearingCoefficients { kxx: 1.0e7, kyy: 1.0e7, kxy: q, kyx: -q, cxx: 500.0, cyy: 500.0, ..Default::default() };
    rotor.bearings = [1, 5].iter().map(|&n| Bearing::table(n, vec![0.0, 4000.0], vec![at(0.0), at(1.0e6)]).unwrap()).collect();
    for spin in [0.0, 3000.0] {
        let region = DampedRegion::up_to(1500.0);
        let sol = damped_eigenvalues(&rotor, spin, &region).unwrap();
        let mut k = DampedStiffness::new(&rotor, spin).unwrap();
        let rect = Rectangle { re_lo: region.min_frequency, re_hi: region.max_frequency, im_lo: -region.max_growth, im_hi: region.max_decay };
        let m = winding_number(&mut k, &rect.corners(), Vec::new());
        println!("spin {spin}: {:?} m {:?}", sol.eigenvalues.iter().map(|e| (e.lambda, e.multiplicity)).collect::<Vec<_>>(), m);
    }
    let spins: Vec<f64> = (0..=8).map(|i| 500.0 * i as f64).collect();
    let t = std::time::Instant::now();
    let map = stability_map(&rotor, &spins, 4).unwrap();
    println!("{:?} in {:?}", map.onset, t.elapsed());
    for p in &map.points { println!("{} {:?}", p.spin, p.eigenvalues.iter().map(|e| e.log_decrement()).collect::<Vec<_>>()); }
}
#[allow(dead_code)]
fn timing() {}
