//! The rotor's weight carried by its bearings and supports when all of them are rigid: the
//! static load of a journal bearing whose load is not given.
//!
//! Kept apart on purpose: a full static (gravity-sag) analysis with the bearings' own
//! stiffness can replace it. With rigid bearings the reactions do not depend on the bearing
//! coefficients, which is what a bearing model that computes its coefficients from its load
//! needs (no iteration).

use super::{Rotor, SupportKind};
use nalgebra::{DMatrix, DVector};

impl Rotor {
    /// The vertical reaction [N] (upward on the shaft positive) of each bearing, in the order
    /// of [`Rotor::bearings`], to the weight of the shaft (density times area, uniform along
    /// each element), the disks and the couplings' masses under gravity `gravity` [m/s^2] in
    /// `-y`, with every bearing node and pinned support held rigidly in `y` and clamped
    /// supports also in slope (statically indeterminate rotors included: exact Timoshenko
    /// or Euler-Bernoulli element statics, as each element's beam theory has shear or not).
    /// Bearings sharing a node share its reaction equally. `None` if the rigid supports do
    /// not hold the rotor (fewer than two held nodes and no clamp).
    pub fn rigid_support_reactions(&self, gravity: f64) -> Option<Vec<f64>> {
        let nodes = self.node_count();
        let n = 2 * nodes;
        let mut k = DMatrix::<f64>::zeros(n, n);
        let mut f = DVector::<f64>::zeros(n);
        for (e, el) in self.elements.iter().enumerate() {
            let l = el.length;
            let ei = el.material.e * el.second_moment();
            let phi = if el.theory.has_shear() {
                12.0 * ei / (el.kappa * el.material.g * el.area() * l * l)
            } else {
                0.0
            };
            let s = ei / (l.powi(3) * (1.0 + phi));
            let l2 = l * l;
            let ke = [
                [12.0, 6.0 * l, -12.0, 6.0 * l],
                [6.0 * l, (4.0 + phi) * l2, -6.0 * l, (2.0 - phi) * l2],
                [-12.0, -6.0 * l, 12.0, -6.0 * l],
                [6.0 * l, (2.0 - phi) * l2, -6.0 * l, (4.0 + phi) * l2],
            ];
            // Consistent (and exact) nodal loads of a uniform load, for either theory.
            let w = el.material.rho * el.area() * gravity;
            let fe = [-w * l / 2.0, -w * l2 / 12.0, -w * l / 2.0, w * l2 / 12.0];
            let dofs = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3];
            for i in 0..4 {
                f[dofs[i]] += fe[i];
                for j in 0..4 {
                    k[(dofs[i], dofs[j])] += s * ke[i][j];
                }
            }
        }
        for d in &self.disks {
            f[2 * d.node] -= d.mass * gravity;
        }
        for c in &self.couplings {
            f[2 * c.node] -= (c.mass_left + c.mass_right) * gravity;
        }
        let mut held = vec![false; n];
        for b in &self.bearings {
            held[2 * b.node] = true;
        }
        for s in &self.supports {
            held[2 * s.node] = true;
            if s.kind == SupportKind::Clamped {
                held[2 * s.node + 1] = true;
            }
        }
        let free: Vec<usize> = (0..n).filter(|&d| !held[d]).collect();
        let kff = k.select_rows(&free).select_columns(&free);
        let ff = DVector::from_iterator(free.len(), free.iter().map(|&d| f[d]));
        let u_free = if free.is_empty() {
            DVector::zeros(0)
        } else {
            let lu = kff.lu();
            // A rotor the rigid supports do not hold has a singular free stiffness.
            let scale = k.amax();
            let pivots = lu.u().diagonal();
            if pivots
                .iter()
                .any(|p| p.is_nan() || p.abs() <= 1e-12 * scale)
            {
                return None;
            }
            lu.solve(&ff)?
        };
        let mut u = DVector::<f64>::zeros(n);
        for (i, &d) in free.iter().enumerate() {
            u[d] = u_free[i];
        }
        let reaction = &k * &u - &f;
        let mut out = Vec::with_capacity(self.bearings.len());
        for b in &self.bearings {
            let sharing = self.bearings.iter().filter(|o| o.node == b.node).count();
            out.push(reaction[2 * b.node] / sharing as f64);
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use crate::model::{BeamTheory, Bearing, BearingCoefficients, Disk, Material, ShaftElement};
    use crate::model::{Rotor, Support};

    fn shaft(n: usize, theory: BeamTheory) -> Vec<ShaftElement> {
        let steel = Material::with_poisson(2.1e11, 7850.0, 0.3).unwrap();
        (0..n)
            .map(|_| ShaftElement::new(0.25, 0.05, 0.0, steel, None, theory).unwrap())
            .collect()
    }

    fn spring(node: usize) -> Bearing {
        let k = BearingCoefficients {
            kxx: 1e7,
            kyy: 1e7,
            ..Default::default()
        };
        Bearing::constant(node, k).unwrap()
    }

    #[test]
    fn two_bearings_share_by_the_lever_rule() {
        // Bearings at nodes 0 and 3 (0.75 m) of a 1 m shaft, a disk of 20 kg at 0.25 m.
        let els = shaft(4, BeamTheory::Timoshenko);
        let w = els[0].mass() / els[0].length * 9.81;
        let disk = Disk::new(1, 20.0, 0.1, 0.2).unwrap();
        let r = Rotor::new(
            "t",
            els,
            vec![disk],
            vec![spring(0), spring(3)],
            vec![],
            vec![],
        )
        .unwrap();
        let got = r.rigid_support_reactions(9.81).unwrap();
        // Moments about node 0 (the shaft's 1 m weight acts at 0.5 m, node 3 overhangs).
        let total = w * 1.0 + 20.0 * 9.81;
        let r3_exact = (w * 1.0 * 0.5 + 20.0 * 9.81 * 0.25) / 0.75;
        assert!(
            (got[1] - r3_exact).abs() < 1e-9 * total,
            "{got:?} vs {r3_exact}"
        );
        assert!((got[0] + got[1] - total).abs() < 1e-9 * total);
    }

    #[test]
    fn three_bearings_of_a_uniform_beam() {
        // Two equal spans, supports at both ends and the middle: 3/8, 10/8, 3/8 of w l
        // (Euler-Bernoulli; a continuous beam's classical result).
        let els = shaft(4, BeamTheory::EulerBernoulli);
        let w = els[0].mass() / els[0].length * 9.81;
        let r = Rotor::new(
            "t",
            els,
            vec![],
            vec![spring(0), spring(2), spring(4)],
            vec![],
            vec![],
        )
        .unwrap();
        let got = r.rigid_support_reactions(9.81).unwrap();
        let wl = w * 0.5;
        for (g, e) in got.iter().zip([3.0 / 8.0, 10.0 / 8.0, 3.0 / 8.0]) {
            assert!((g - e * wl).abs() < 1e-10 * wl, "{got:?}");
        }
    }

    #[test]
    fn an_unheld_rotor_has_no_reactions() {
        let r = Rotor::new(
            "t",
            shaft(2, BeamTheory::Timoshenko),
            vec![],
            vec![spring(1)],
            vec![],
            vec![],
        )
        .unwrap();
        assert_eq!(r.rigid_support_reactions(9.81), None);
        // A clamp holds it alone: the whole weight on the clamp, none on the bearing's node
        // when the bearing sits at the clamp.
        let clamped = Rotor::new(
            "t",
            shaft(2, BeamTheory::Timoshenko),
            vec![],
            vec![spring(2)],
            vec![Support {
                node: 0,
                kind: crate::model::SupportKind::Clamped,
            }],
            vec![],
        )
        .unwrap();
        assert!(clamped.rigid_support_reactions(9.81).is_some());
    }
}
