//! Specialisation to the whirl: synchronous forward (`lambda = omega`), synchronous backward
//! (`lambda = -omega`, the Appendix's backward variants) or general `(lambda, omega)`.
//! Substitution folds `r = rho J (lambda^2 - 2 omega lambda)` to `-rho J omega^2` and
//! `3 rho J omega^2`.

use crate::ir::{Graph, Id};
use std::collections::HashMap;

/// The whirl a kernel is specialised to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Whirl {
    /// `lambda = omega`: inputs `omega` only.
    SynchronousForward,
    /// `lambda = -omega`: inputs `omega` only.
    SynchronousBackward,
    /// Inputs `lambda` and `omega`.
    General,
}

impl Whirl {
    pub const ALL: [Whirl; 3] = [
        Whirl::SynchronousForward,
        Whirl::SynchronousBackward,
        Whirl::General,
    ];

    pub fn ident(self) -> &'static str {
        match self {
            Whirl::SynchronousForward => "sync_forward",
            Whirl::SynchronousBackward => "sync_backward",
            Whirl::General => "general",
        }
    }
}

/// The substitutions of `lambda` for `w`.
pub fn substitutions(g: &mut Graph, w: Whirl) -> HashMap<String, Id> {
    let omega = g.sym("omega");
    let mut s = HashMap::new();
    match w {
        Whirl::SynchronousForward => {
            s.insert("lambda".to_string(), omega);
        }
        Whirl::SynchronousBackward => {
            s.insert("lambda".to_string(), g.neg(omega));
        }
        Whirl::General => {}
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formulas::FormulaSource;

    #[test]
    fn synchronous_backward_folds_r_to_three_rho_j_omega_squared() {
        let src = FormulaSource::load().unwrap();
        let set = src.set("invariants").unwrap();
        let mut g = Graph::new();
        let out = set.evaluate_symbolic(&mut g).unwrap();
        let s = substitutions(&mut g, Whirl::SynchronousBackward);
        let r = g.substitute(out["r"].scalar().unwrap(), &s);
        let (rho_j, omega) = (g.sym("rho_j"), g.sym("omega"));
        let o2 = g.pow(omega, 2);
        let three = g.constant(3.0);
        let expected = g.mul(&[three, rho_j, o2]);
        assert_eq!(r, expected);
    }
}
