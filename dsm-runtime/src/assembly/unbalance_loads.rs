//! The synchronous unbalance load vector (docs/theory.md section 5).

use crate::assembly::{is_fixed, ComplexForm, PlaneForm};
use crate::model::Rotor;
use num_complex::Complex64;

/// Complex-form loads at spin `omega` [rad/s]: `F_Z = me omega^2 exp(i phi)` \[N\] on each
/// unbalanced node. Since `f_x + i f_y = me omega^2 exp(i (omega t + phi))`, this is the
/// forward-whirl load `F_Z exp(i omega t)`. It is the real-plane pair of
/// [`unbalance_loads_plane`] seen through `Zf = (X + iY)/2`: `(F_X + i F_Y)/2 = F_X = F_Z`, and
/// the backward part `conj(F_X - i F_Y)/2` vanishes, so an isotropic rotor answers with pure
/// forward whirl `X = Z`, `Y = -i Z`.
/// Rigidly supported DOFs get zero (their displacement is prescribed). Does not allocate.
pub fn unbalance_loads_complex(rotor: &Rotor, omega: f64, f: &mut [Complex64]) {
    f.iter_mut().for_each(|z| *z = Complex64::new(0.0, 0.0));
    for u in &rotor.unbalances {
        if !is_fixed::<2, ComplexForm>(rotor, u.node, 0) {
            f[2 * u.node] += Complex64::from_polar(u.me * omega * omega, u.phase);
        }
    }
}

/// [`unbalance_loads_complex`] prepared for many speeds: the unbalanced nodes (increasing,
/// each once) and, for every unbalance on a node that is not rigidly supported, its node,
/// `me` \[kg m\] and `exp(i phi)`, so a speed costs `me omega^2` times that (the same
/// products as `Complex64::from_polar`, so the same bits) instead of a `sin`/`cos` each.
#[derive(Debug, Clone)]
pub(crate) struct UnbalanceLoads {
    loaded: Vec<usize>,
    terms: Vec<(usize, f64, Complex64)>,
}

impl UnbalanceLoads {
    /// For `rotor` (allocates).
    pub(crate) fn new(rotor: &Rotor) -> Self {
        let mut loaded: Vec<usize> = rotor.unbalances.iter().map(|u| u.node).collect();
        loaded.sort_unstable();
        loaded.dedup();
        let terms = rotor
            .unbalances
            .iter()
            .filter(|u| !is_fixed::<2, ComplexForm>(rotor, u.node, 0))
            .map(|u| (u.node, u.me, Complex64::new(u.phase.cos(), u.phase.sin())))
            .collect();
        UnbalanceLoads { loaded, terms }
    }

    /// The unbalanced nodes, increasing, each once.
    pub(crate) fn loaded(&self) -> &[usize] {
        &self.loaded
    }

    /// As [`unbalance_loads_complex`] at spin `omega` [rad/s], rewriting only the
    /// translations of the unbalanced nodes: `f` must be zero elsewhere, as an earlier call
    /// leaves it. The same sums in the same order, so the same bits; the untouched zeros of a
    /// long shaft cost nothing.
    pub(crate) fn write(&self, omega: f64, f: &mut [Complex64]) {
        for &n in &self.loaded {
            f[2 * n] = Complex64::new(0.0, 0.0);
        }
        for &(node, me, unit) in &self.terms {
            let r = me * omega * omega;
            f[2 * node] += Complex64::new(r * unit.re, r * unit.im);
        }
    }
}

/// Real-plane loads at spin `omega` [rad/s]: `F_X = me omega^2 exp(i phi)`,
/// `F_Y = -i me omega^2 exp(i phi)` \[N\], i.e. `f_x = me omega^2 cos(omega t + phi)`,
/// `f_y = me omega^2 sin(omega t + phi)`. Does not allocate.
pub fn unbalance_loads_plane(rotor: &Rotor, omega: f64, f: &mut [Complex64]) {
    f.iter_mut().for_each(|z| *z = Complex64::new(0.0, 0.0));
    for u in &rotor.unbalances {
        let fx = Complex64::from_polar(u.me * omega * omega, u.phase);
        if !is_fixed::<4, PlaneForm>(rotor, u.node, 0) {
            f[4 * u.node] += fx;
        }
        if !is_fixed::<4, PlaneForm>(rotor, u.node, 2) {
            f[4 * u.node + 2] += -Complex64::i() * fx;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::*;

    #[test]
    fn plane_loads_are_the_rotating_force() {
        let m = Material::with_poisson(2e11, 7800.0, 0.3).unwrap();
        let el = ShaftElement::new(0.5, 0.05, 0.0, m, None, BeamTheory::Timoshenko).unwrap();
        let unb = vec![Unbalance::new(1, 2e-3, 0.7).unwrap()];
        let r = Rotor::new("u", vec![el], vec![], vec![], vec![], unb).unwrap();
        let w = 100.0;
        let mut f = vec![Complex64::new(0.0, 0.0); 8];
        unbalance_loads_plane(&r, w, &mut f);
        for k in 0..16 {
            let t = k as f64 * 0.01;
            let e = Complex64::from_polar(1.0, w * t);
            let fx = (f[4] * e).re;
            let fy = (f[6] * e).re;
            let expect = 2e-3 * w * w;
            assert!((fx - expect * (w * t + 0.7).cos()).abs() < 1e-9 * expect);
            assert!((fy - expect * (w * t + 0.7).sin()).abs() < 1e-9 * expect);
        }
        let mut fc = vec![Complex64::new(0.0, 0.0); 4];
        unbalance_loads_complex(&r, w, &mut fc);
        let (mut at, prepared) = (vec![Complex64::new(0.0, 0.0); 4], UnbalanceLoads::new(&r));
        for _ in 0..2 {
            prepared.write(w, &mut at);
            assert_eq!(at, fc);
        }
        // f_x + i f_y = F_Z exp(i omega t).
        assert!((fc[2] - (f[4] + Complex64::i() * f[6]) * 0.5).norm() < 1e-12 * fc[2].norm());
    }
}
