//! Specialisation to a beam theory, with constant folding.
//!
//! Theories switch terms of the Timoshenko beam off (docs/theory.md section 2): no shear is
//! `c = 0` (so `sigma = 0`), no rotary inertia is `r = 0`. Substituting the zeros into the IR
//! folds them away; for Euler-Bernoulli `V = 0` as well, so `tau2 = -tau1` and `mu2 = mu1`.

use crate::ir::{Graph, Id};
use std::collections::HashMap;

/// The four beam theories, as the generator names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Theory {
    EulerBernoulli,
    Shear,
    Rayleigh,
    Timoshenko,
}

impl Theory {
    pub const ALL: [Theory; 4] = [
        Theory::EulerBernoulli,
        Theory::Shear,
        Theory::Rayleigh,
        Theory::Timoshenko,
    ];

    /// The identifier used in kernel names.
    pub fn ident(self) -> &'static str {
        match self {
            Theory::EulerBernoulli => "euler_bernoulli",
            Theory::Shear => "shear",
            Theory::Rayleigh => "rayleigh",
            Theory::Timoshenko => "timoshenko",
        }
    }

    /// The name of the theory's type (and of the run-time `BeamTheory` variant).
    pub fn type_name(self) -> &'static str {
        match self {
            Theory::EulerBernoulli => "EulerBernoulli",
            Theory::Shear => "Shear",
            Theory::Rayleigh => "Rayleigh",
            Theory::Timoshenko => "Timoshenko",
        }
    }

    /// Whether every real 4x4 matrix of the theory has the symmetric layout (six distinct
    /// entries, reciprocity and mirror symmetry bit for bit): the theories with shear, whose
    /// transfer regime uses `stiffness_from_transfer_symmetric` and whose closed regimes the
    /// shared-factor form (`plan::shared_factors`).
    pub fn symmetric_layout(self) -> bool {
        self.has_shear()
    }

    pub fn has_shear(self) -> bool {
        matches!(self, Theory::Shear | Theory::Timoshenko)
    }

    pub fn has_rotary_inertia(self) -> bool {
        matches!(self, Theory::Rayleigh | Theory::Timoshenko)
    }

    /// Whether `W < 0` can occur for real `lambda`: only when both `r` and `c` are present
    /// (`W = l^4 m (1 - r c)/EJ`).
    pub fn admits_negative_w(self) -> bool {
        self == Theory::Timoshenko
    }

    /// Whether `V = 0` identically.
    pub fn v_vanishes(self) -> bool {
        self == Theory::EulerBernoulli
    }
}

/// The substitutions that specialise the invariants (formula set `invariants`).
pub fn invariant_substitutions(g: &mut Graph, t: Theory) -> HashMap<String, Id> {
    let zero = g.constant(0.0);
    let mut s = HashMap::new();
    if !t.has_shear() {
        s.insert("shear_c".to_string(), zero);
    }
    if !t.has_rotary_inertia() {
        s.insert("rho_j".to_string(), zero);
    }
    s
}

/// The substitutions that specialise an element formula in the entire-function form or the
/// transfer form (symbols `sigma`, `c`, `r`, `tau2`).
pub fn element_substitutions(g: &mut Graph, t: Theory) -> HashMap<String, Id> {
    let zero = g.constant(0.0);
    let mut s = HashMap::new();
    if !t.has_shear() {
        s.insert("sigma".to_string(), zero);
        s.insert("c".to_string(), zero);
    }
    if !t.has_rotary_inertia() {
        s.insert("r".to_string(), zero);
    }
    if t.v_vanishes() {
        let t1 = g.sym(super::entire::TAU1);
        s.insert(super::entire::TAU2.to_string(), g.neg(t1));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formulas::FormulaSource;

    #[test]
    fn euler_bernoulli_invariants_fold_to_v_zero_and_no_sigma() {
        let src = FormulaSource::load().unwrap();
        let set = src.set("invariants").unwrap();
        let mut g = Graph::new();
        let out = set.evaluate_symbolic(&mut g).unwrap();
        let subst = invariant_substitutions(&mut g, Theory::EulerBernoulli);
        let v = g.substitute(out["v"].scalar().unwrap(), &subst);
        let sigma = g.substitute(out["sigma"].scalar().unwrap(), &subst);
        assert_eq!(g.const_value(v), Some(0.0));
        assert_eq!(g.const_value(sigma), Some(0.0));
        let w = g.substitute(out["w"].scalar().unwrap(), &subst);
        assert!(
            !g.depends_on(w, "rho_j") && !g.depends_on(w, "shear_c") && !g.depends_on(w, "omega")
        );
    }
}
