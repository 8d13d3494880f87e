//! The shaft train as a chain of exact rods (docs/theory.md section 11): the torsional twist or
//! the axial stretch of every shaft element, the disks' and hubs' lumped inertias, the
//! couplings' springs and the restraints to ground. One DOF a node, two at a coupling node (its
//! halves, torsion only), in train order, so the dynamic stiffness is symmetric tridiagonal.

use crate::kernels::{rod, RodSection};
use crate::model::Rotor;

/// Which rod motion of the train.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RodMotion {
    /// Twist about the shaft axis: `G J`, `rho J`, disks' and hubs' `Ip`, couplings' springs.
    Torsion,
    /// Stretch along the axis: `E A`, `rho A`, disks' and hubs' masses; couplings axially rigid;
    /// thrust bearings the restraints.
    Axial,
}

/// The chain of one motion of a rotor, ready to assemble at any frequency.
#[derive(Debug, Clone)]
pub(crate) struct RodChain {
    /// One rod per shaft element.
    pub(crate) sections: Vec<RodSection>,
    /// Per node: the DOF of its left half and of its right half (equal but at couplings).
    pub(crate) node_dofs: Vec<(usize, usize)>,
    /// Axial position of every node [m].
    pub(crate) positions: Vec<f64>,
    /// Lumped inertia a DOF [kg m^2 or kg].
    pub(crate) inertia: Vec<f64>,
    /// Spring to ground a DOF [N m/rad or N/m].
    pub(crate) ground: Vec<f64>,
    /// DOFs held at zero.
    pub(crate) fixed: Vec<bool>,
    /// Couplings: the DOF of the left half (the right half is the next) and the stiffness.
    pub(crate) links: Vec<(usize, f64)>,
    /// Damping of each of `links` [N m s/rad] (the forced response; the natural frequencies
    /// are undamped).
    pub(crate) link_damping: Vec<f64>,
    /// Damper to ground a DOF [N m s/rad or N s/m] (the forced response).
    pub(crate) ground_damping: Vec<f64>,
}

impl RodChain {
    /// The chain of `motion` of `rotor`.
    pub(crate) fn new(rotor: &Rotor, motion: RodMotion) -> Self {
        let n_nodes = rotor.node_count();
        let coupling_at = |i: usize| rotor.couplings().iter().find(|c| c.node == i);
        let mut node_dofs = Vec::with_capacity(n_nodes);
        let mut d = 0;
        for i in 0..n_nodes {
            if motion == RodMotion::Torsion && coupling_at(i).is_some() {
                node_dofs.push((d, d + 1));
                d += 2;
            } else {
                node_dofs.push((d, d));
                d += 1;
            }
        }
        let dofs = d;
        let mut inertia = vec![0.0; dofs];
        let mut ground = vec![0.0; dofs];
        let mut fixed = vec![false; dofs];
        let mut links = Vec::new();
        let mut link_damping = Vec::new();
        let mut ground_damping = vec![0.0; dofs];
        for disk in rotor.disks() {
            let (l, _) = node_dofs[disk.node];
            inertia[l] += match motion {
                RodMotion::Torsion => disk.ip,
                RodMotion::Axial => disk.mass,
            };
        }
        for c in rotor.couplings() {
            let (l, r) = node_dofs[c.node];
            match motion {
                RodMotion::Torsion => {
                    inertia[l] += c.ip_left;
                    inertia[r] += c.ip_right;
                    links.push((l, c.stiffness));
                    link_damping.push(c.damping);
                }
                RodMotion::Axial => inertia[l] += c.mass_left + c.mass_right,
            }
        }
        let restraints: Vec<(usize, Option<f64>, f64)> = match motion {
            RodMotion::Torsion => rotor
                .torsional_supports()
                .iter()
                .map(|s| (s.node, s.stiffness, s.damping))
                .collect(),
            RodMotion::Axial => rotor
                .thrust_bearings()
                .iter()
                .map(|b| (b.node, b.stiffness, b.damping))
                .collect(),
        };
        for (node, stiffness, damping) in restraints {
            let (l, _) = node_dofs[node];
            match stiffness {
                Some(k) => ground[l] += k,
                None => fixed[l] = true,
            }
            ground_damping[l] += damping;
        }
        let sections = rotor
            .elements()
            .iter()
            .map(|e| {
                let (stiffness, inertia) = match motion {
                    // The polar second moment is twice the diametral one.
                    RodMotion::Torsion => {
                        let jp = 2.0 * e.second_moment();
                        (e.material.g * jp, e.material.rho * jp)
                    }
                    RodMotion::Axial => (e.material.e * e.area(), e.material.rho * e.area()),
                };
                RodSection {
                    l: e.length,
                    stiffness,
                    inertia,
                }
            })
            .collect();
        RodChain {
            sections,
            node_dofs,
            positions: rotor.node_positions(),
            inertia,
            ground,
            fixed,
            links,
            link_damping,
            ground_damping,
        }
    }

    /// Number of DOFs.
    pub(crate) fn dofs(&self) -> usize {
        self.inertia.len()
    }

    /// The left DOF of element `e` (its right DOF is the next).
    pub(crate) fn element_dof(&self, e: usize) -> usize {
        self.node_dofs[e].1
    }

    /// Whether the chain has a rigid-body mode (nothing holds it to ground).
    pub(crate) fn has_rigid_mode(&self) -> bool {
        !self.fixed.iter().any(|&f| f) && self.ground.iter().all(|&k| k == 0.0)
    }

    /// The dynamic stiffness at `lambda` [rad/s] into `diag` (length `dofs`) and `off`
    /// (`off[d]` couples `d` and `d + 1`); returns the product of the elements' normalised
    /// clamped determinants `prod sin(beta l)/(beta l)` as `(mantissa, exponent of 2)`.
    pub(crate) fn assemble(&self, lambda: f64, diag: &mut [f64], off: &mut [f64]) -> (f64, i64) {
        let w2 = lambda * lambda;
        for ((x, k), i) in diag.iter_mut().zip(&self.ground).zip(&self.inertia) {
            *x = k - w2 * i;
        }
        off.iter_mut().for_each(|x| *x = 0.0);
        let mut det = (1.0, 0i64);
        for (e, s) in self.sections.iter().enumerate() {
            let k = rod::k2_rod(s, lambda);
            let a = self.element_dof(e);
            diag[a] += k[0][0];
            diag[a + 1] += k[1][1];
            off[a] += k[0][1];
            det = scaled_mul(det, rod::clamped_determinant_rod(s, lambda));
        }
        for &(a, k) in &self.links {
            diag[a] += k;
            diag[a + 1] += k;
            off[a] -= k;
        }
        det
    }
}

/// `m 2^e` times `x`, renormalised so that the mantissa stays in `[0.5, 1)` in magnitude.
pub(crate) fn scaled_mul((m, e): (f64, i64), x: f64) -> (f64, i64) {
    let (xm, xe) = frexp(x);
    let (pm, pe) = frexp(m * xm);
    (pm, e + xe + pe)
}

/// `x = m 2^e` with `0.5 <= |m| < 1` (`(x, 0)` for zero and non-finite `x`).
pub(crate) fn frexp(x: f64) -> (f64, i64) {
    if x == 0.0 || !x.is_finite() {
        return (x, 0);
    }
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i64;
    if exp == 0 {
        // Subnormal: scale into the normal range first.
        let (m, e) = frexp(x * 2f64.powi(64));
        return (m, e - 64);
    }
    let m = f64::from_bits((bits & !(0x7ff << 52)) | (1022 << 52));
    (m, exp - 1022)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frexp_splits_exactly() {
        for x in [1.0, -3.5, 1e-310, 6.02e23, -1e300, 0.75] {
            let (m, e) = frexp(x);
            assert!((0.5..1.0).contains(&m.abs()), "{x}");
            assert_eq!(
                m * 2f64.powi(e as i32 / 2) * 2f64.powi(e as i32 - e as i32 / 2),
                x
            );
        }
        // 1e300 * 1e300 * -1e-5: beyond the f64 range on the way, not in the scaled form.
        let (m, e) = scaled_mul(scaled_mul(scaled_mul((1.0, 0), 1e300), 1e300), -1e-5);
        assert!(m < 0.0);
        let log2 = e as f64 + m.abs().log2();
        assert!((log2 - 595.0 * 10f64.log2()).abs() < 1e-9, "{log2}");
    }
}
