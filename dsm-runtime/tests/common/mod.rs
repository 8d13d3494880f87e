//! Functions shared by the property tests of `dsm-runtime`.

// Each test binary compiles this module for itself and uses part of it.
#![allow(dead_code)]

use dsm_runtime::{BeamTheory, Bearing, Disk, Material, ShaftElement, Support, SupportKind};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

/// The seed of the random-rotor property tests: fixed, so that CI is reproducible, unless
/// `DSM_PROPTEST_RANDOM` is set to explore new rotors (failures are kept in the
/// `.proptest-regressions` files).
pub fn rotor_seed() -> RngSeed {
    if std::env::var_os("DSM_PROPTEST_RANDOM").is_some() {
        RngSeed::Random
    } else {
        RngSeed::Fixed(0x0D5E_1996)
    }
}

/// Any of the four beam theories.
pub fn theory() -> impl Strategy<Value = BeamTheory> {
    prop_oneof![
        Just(BeamTheory::EulerBernoulli),
        Just(BeamTheory::Shear),
        Just(BeamTheory::Rayleigh),
        Just(BeamTheory::Timoshenko),
    ]
}

/// A deterministic generator (64-bit LCG) for random rotors drawn from a single seed, where
/// the rotor's shape (how many elements, what holds it) decides what is drawn next.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }

    /// Uniform in [a, b).
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }

    /// Log-uniform in [a, b), `0 < a < b`.
    pub fn log_range(&mut self, a: f64, b: f64) -> f64 {
        (a.ln() + (b.ln() - a.ln()) * self.unit()).exp()
    }

    /// Uniform in 0..n, `n >= 1`.
    pub fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n - 1)
    }
}

/// A random steel-to-aluminium shaft of 1 to `max_elements` uniform elements (any theory,
/// solid or hollow, 20-80 mm, 0.1-0.6 m each) with a rigid disk on about a third of its nodes,
/// drawn from `g` in a fixed order (so the rotors of a seed stay the same).
pub fn random_shaft(g: &mut Rng, max_elements: usize) -> (Vec<ShaftElement>, Vec<Disk>) {
    let mat = Material::with_poisson(
        g.range(1.6e11, 2.2e11),
        g.range(2700.0, 8000.0),
        g.range(0.25, 0.33),
    )
    .unwrap();
    let n_el = 1 + g.below(max_elements);
    let elements: Vec<ShaftElement> = (0..n_el)
        .map(|_| {
            let od = g.range(0.02, 0.08);
            let id = if g.unit() < 0.5 {
                0.0
            } else {
                od * g.range(0.2, 0.8)
            };
            let theory = BeamTheory::ALL[g.below(4)];
            ShaftElement::new(g.range(0.1, 0.6), od, id, mat, None, theory).unwrap()
        })
        .collect();
    let nodes = n_el + 1;
    let mut disks = Vec::new();
    for node in 0..nodes {
        if g.unit() < 0.35 {
            let m = g.range(0.5, 20.0);
            let r = g.range(0.03, 0.15);
            let jd = m * r * r / 4.0;
            disks.push(Disk::new(node, m, jd, 2.0 * jd * g.range(0.5, 1.0)).unwrap());
        }
    }
    (elements, disks)
}

/// What holds a random shaft of `nodes` nodes: a bearing at one random node and, at another,
/// a second bearing (7 in 10) or a pinned support, the bearings made by `bearing`; drawn from
/// `g` in a fixed order.
pub fn random_holders(
    g: &mut Rng,
    nodes: usize,
    bearing: impl Fn(&mut Rng, usize) -> Bearing,
) -> (Vec<Bearing>, Vec<Support>) {
    let a = g.below(nodes);
    let mut b = g.below(nodes - 1);
    if b >= a {
        b += 1;
    }
    let (mut bearings, mut supports) = (vec![bearing(g, a)], Vec::new());
    if g.unit() < 0.7 {
        bearings.push(bearing(g, b));
    } else {
        supports.push(Support {
            node: b,
            kind: SupportKind::Pinned,
        });
    }
    (bearings, supports)
}
