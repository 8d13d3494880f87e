use dsm_runtime::kernels::{generated::*, invariants, SectionConstants};
use dsm_runtime::BeamTheory;
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let s = SectionConstants { l: a[0], ej: a[1], rho_a: a[2], rho_j: a[3], shear_c: a[4] };
    let (p, rg) = invariants(BeamTheory::Timoshenko, &s, a[5], a[6]);
    let t = k4_timoshenko_transfer(&p);
    let c = if p.w >= 0.0 { k4_timoshenko_hyperbolic(&p) } else { k4_timoshenko_trigonometric(&p) };
    println!("{} {} {} {} {} {:?}", p.m, p.r, p.v, p.w, p.sigma, rg);
    for i in 0..4 { for j in 0..4 { print!("{:e} ", t[i][j]); } }
    println!();
    for i in 0..4 { for j in 0..4 { print!("{:e} ", c[i][j]); } }
    println!();
}
