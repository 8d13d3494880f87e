//! Subdividing the elements whose clamped-clamped roots (the poles of their dynamic stiffness)
//! lie next to a root being polished.
//!
//! Why: within a relative distance `d` of an element pole the entries of the element matrix
//! are of size `1/d` times their regular part, which they carry only to `eps/d`, so a global
//! root next to a pole is found to `eps/d` at best (6e-11 for the 11th mode of a pinned shaft
//! whose 0.5 m element has a pole 1e-8 away). Subdividing the element in two is exact in the
//! dynamic stiffness method -- the same rotor with one more node -- and moves the element's
//! poles far away (a half element's roots are 2 to 4 times higher), so the polished root
//! regains full precision. Counts are unchanged by the subdivision.

use super::clamped_count::clamped_count;
use super::count::{Branch, BranchForm};
use crate::model::Rotor;

/// A rotor with extra nodes inside some elements, and where its original nodes went.
#[derive(Debug, Clone)]
pub(crate) struct Refined {
    /// The refined rotor (same physics).
    pub rotor: Rotor,
    /// `node_of[k]`: the refined node of original node `k`.
    pub node_of: Vec<usize>,
}

/// Splits at most this often a piece (each level halves).
const MAX_LEVELS: usize = 4;

/// Whether the piece has a pole in `[lo, hi]` of the branch parameter (or cannot tell).
fn pole_inside(
    theory: crate::model::BeamTheory,
    s: &crate::kernels::SectionConstants,
    axial: f64,
    branch: Branch,
    lo: f64,
    hi: f64,
) -> bool {
    let count = |p: f64| -> Option<usize> {
        let (lambda, omega) = branch.speeds(p);
        let mut n = clamped_count(theory, s, axial, lambda, omega).ok()?;
        if branch.form == BranchForm::Plane {
            n += clamped_count(theory, s, axial, -lambda, omega).ok()?;
        }
        Some(n)
    };
    match (count(lo), count(hi)) {
        (Some(a), Some(b)) => a != b,
        _ => true,
    }
}

/// The rotor with every element that has a pole in `[lo, hi]` subdivided (recursively, so that no
/// piece keeps one), or `None` when no element has.
pub(crate) fn subdivide_near_poles(
    rotor: &Rotor,
    branch: Branch,
    lo: f64,
    hi: f64,
) -> Option<Refined> {
    let mut pieces_of: Vec<usize> = Vec::with_capacity(rotor.elements.len());
    let mut any = false;
    for el in &rotor.elements {
        let mut s = el.section_constants();
        let mut n = 1usize;
        while n < (1 << MAX_LEVELS) && pole_inside(el.theory, &s, el.axial_force, branch, lo, hi) {
            s.l *= 0.5;
            n *= 2;
        }
        any |= n > 1;
        pieces_of.push(n);
    }
    if !any {
        return None;
    }
    let mut elements = Vec::new();
    let mut node_of = vec![0usize];
    for (el, &n) in rotor.elements.iter().zip(&pieces_of) {
        let piece = crate::model::ShaftElement {
            length: el.length / n as f64,
            ..*el
        };
        elements.extend(std::iter::repeat_n(piece, n));
        node_of.push(elements.len());
    }
    let mut r = rotor.clone();
    r.elements = elements;
    for d in &mut r.disks {
        d.node = node_of[d.node];
    }
    for b in &mut r.bearings {
        b.node = node_of[b.node];
    }
    for s in &mut r.supports {
        s.node = node_of[s.node];
    }
    for p in &mut r.point_masses {
        p.node = node_of[p.node];
    }
    for u in &mut r.unbalances {
        u.node = node_of[u.node];
    }
    Some(Refined { rotor: r, node_of })
}
