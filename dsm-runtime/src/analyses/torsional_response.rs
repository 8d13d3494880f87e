//! The steady forced response of a damped rod chain to a harmonic load at one DOF
//! (docs/theory.md section 11): the rods are exact and undamped, evaluated at the real forcing
//! frequency; the couplings' and restraints' dampers add `i w c` to the dynamic stiffness, so
//! one complex tridiagonal solve a frequency gives the nodal response exactly.

use crate::assembly::rod_chain::RodChain;
use crate::kernels::rod;
use crate::linalg::complex_tridiagonal;
use num_complex::Complex64;

/// The dynamic stiffness of the chain has no inverse at this forcing frequency: an undamped
/// natural frequency met exactly, or the rigid-body mode of a free train at frequency 0.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("no steady response at {frequency} rad/s: the train resonates there without damping (a free train has no steady response at 0 rad/s)")]
pub struct ResonanceError {
    /// The forcing frequency [rad/s].
    pub frequency: f64,
}

/// The complex nodal response (one value a DOF) of `chain` to the unit-phase load
/// `amplitude` at DOF `dof`, at forcing frequency `w` [rad/s] >= 0: `Re(x e^{i w t})` under
/// the load `amplitude cos(w t)`. Where a rod sits exactly on a clamped-clamped pole (its `K`
/// infinite) the frequency is moved by a few ulps: the response is continuous there.
pub(crate) fn rod_response(
    chain: &RodChain,
    dof: usize,
    amplitude: f64,
    w: f64,
) -> Result<Vec<Complex64>, ResonanceError> {
    let n = chain.dofs();
    let mut b = vec![Complex64::new(0.0, 0.0); n];
    b[dof] = Complex64::new(amplitude, 0.0);
    for k in 0..8 {
        let wk = w * (1.0 + 1e-14 * f64::from((1u32 << k) - 1));
        let (diag, off) = dynamic_stiffness(chain, wk);
        if !diag.iter().chain(&off).all(|v| v.re.is_finite()) {
            continue;
        }
        return complex_tridiagonal::solve(&diag, &off, &off, &chain.fixed, &b)
            .map_err(|_| ResonanceError { frequency: w });
    }
    Err(ResonanceError { frequency: w })
}

/// The damped dynamic stiffness at the forcing frequency `w` [rad/s]: `(diag, off)`, complex
/// symmetric.
fn dynamic_stiffness(chain: &RodChain, w: f64) -> (Vec<Complex64>, Vec<Complex64>) {
    let n = chain.dofs();
    let w2 = w * w;
    let mut diag: Vec<Complex64> = (0..n)
        .map(|d| {
            Complex64::new(
                chain.ground[d] - w2 * chain.inertia[d],
                w * chain.ground_damping[d],
            )
        })
        .collect();
    let mut off = vec![Complex64::new(0.0, 0.0); n.saturating_sub(1)];
    for (e, s) in chain.sections.iter().enumerate() {
        let k = rod::k2_rod(s, w);
        let a = chain.element_dof(e);
        diag[a] += k[0][0];
        diag[a + 1] += k[1][1];
        off[a] += k[0][1];
    }
    for (&(a, k), &c) in chain.links.iter().zip(&chain.link_damping) {
        let z = Complex64::new(k, w * c);
        diag[a] += z;
        diag[a + 1] += z;
        off[a] -= z;
    }
    (diag, off)
}
