//! The short (Ocvirk) plain journal bearing in closed form: from its geometry, the oil's
//! viscosity and the static load, the eccentricity ratio, attitude angle and the eight
//! stiffness and damping coefficients at each spin speed.
//!
//! Short-bearing theory (`L/D` small, the pressure-driven flow axial only, half-Sommerfeld
//! film on the converging half `0 < theta < pi`) gives the film forces on the journal along
//! (`F_r`) and ahead of (`F_t`, in the direction of rotation) the line of centres, with
//! `A = mu R L^3 / c^2` [N s], `eps = e / c` and `delta = 1 - eps^2`:
//!
//! ```text
//! F_r = -A [eps^2 (Omega - 2 psi_t) / delta^2 + pi (1 + 2 eps^2) eps_t / (2 delta^(5/2))]
//! F_t =  A [pi eps (Omega - 2 psi_t) / (4 delta^(3/2)) + 2 eps eps_t / delta^2]
//! ```
//!
//! (Childs, *Turbomachinery Rotordynamics*, 1993, section 3.4; Friswell et al., *Dynamics of
//! Rotating Machines*, 2010, section 5.5.1). At rest (`eps_t = psi_t = 0`) the load
//! `W = A Omega eps sqrt(16 eps^2 + pi^2 delta) / (4 delta^2)` rises monotonically from 0 at
//! `eps = 0` to infinity at `eps = 1`, so every positive load has exactly one eccentricity,
//! and the attitude angle is `tan phi = pi sqrt(delta) / (4 eps)`. Differentiating the forces
//! at the equilibrium gives the coefficients in the frame of the line of centres (`r` along
//! it, `t` ahead of it), written with `A Omega` rather than with `W` so that they stay finite
//! for a centred journal (`eps = 0`, no load):
//!
//! ```text
//! k_rr = A Omega 2 eps (1 + eps^2) / (c delta^3)     k_rt = A Omega pi / (4 c delta^(3/2))
//! k_tr = -A Omega pi (1 + 2 eps^2) / (4 c delta^(5/2))  k_tt = A Omega eps / (c delta^2)
//! c_rr = A pi (1 + 2 eps^2) / (2 c delta^(5/2))      c_rt = c_tr = -2 A eps / (c delta^2)
//! c_tt = A pi / (2 c delta^(3/2))
//! ```
//!
//! which are rotated into the rotor's `x-y` frame by the angle of the line of centres.

use super::bearing_coefficients::BearingCoefficients;
use super::error::{finite, positive, InvalidValue};
use std::f64::consts::PI;

/// The largest eccentricity ratio the model is evaluated at: below the spin speed at which
/// the journal would run at it (towards zero speed the film carries the load only as the
/// journal approaches the bearing wall, and the coefficients grow without bound), the
/// coefficients are held at their values there, so that every speed, zero included, has
/// finite coefficients. `dsm bearing` shows the eccentricity ratio stopping at this value.
pub const MAX_ECCENTRICITY_RATIO: f64 = 0.99;

/// Where a journal bearing's static load comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JournalLoad {
    /// Given with the bearing (a rotor file's `load`).
    Given,
    /// The bearing's reaction to the rotor's weight with every bearing and support rigid
    /// ([`Rotor::rigid_support_reactions`](super::Rotor::rigid_support_reactions)).
    RigidSupportReaction,
}

/// A short (Ocvirk) plain journal bearing.
#[derive(Debug, Clone, PartialEq)]
pub struct ShortJournal {
    /// Journal diameter [m].
    pub diameter: f64,
    /// Axial length of the film [m].
    pub length: f64,
    /// Radial clearance [m].
    pub clearance: f64,
    /// Dynamic viscosity of the oil [Pa s].
    pub viscosity: f64,
    /// The static force `(Wx, Wy)` [N] the shaft puts on the bearing (its weight share is
    /// `(0, -W)` under gravity in `-y`).
    pub load: [f64; 2],
    /// Where `load` came from.
    pub load_source: JournalLoad,
    /// Coefficients set to zero after evaluation, in the order of
    /// [`BearingCoefficients::NAMES`] (an analysis that drops damping or cross-coupling,
    /// as the undamped critical speeds do, sets them).
    pub zeroed: [bool; 8],
}

/// What a journal bearing is at one spin speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JournalState {
    /// Eccentricity ratio `e / c` [-], at most [`MAX_ECCENTRICITY_RATIO`].
    pub eccentricity_ratio: f64,
    /// Attitude angle between the load line and the line of centres [rad], in `[0, pi/2]`.
    pub attitude_angle: f64,
    /// Direction of the journal centre's static displacement from the bearing centre, from
    /// `+x` towards `+y` [rad].
    pub displacement_angle: f64,
    /// The eight coefficients in the rotor's frame [N/m], [N s/m].
    pub coefficients: BearingCoefficients,
}

/// The dimensionless load `W / (A Omega) = eps sqrt(16 eps^2 + pi^2 delta) / (4 delta^2)`.
fn load_function(eps: f64) -> f64 {
    let delta = (1.0 - eps) * (1.0 + eps);
    eps * (16.0 * eps * eps + PI * PI * delta).sqrt() / (4.0 * delta * delta)
}

/// The eccentricity ratio in `[0, eps_max]` whose [`load_function`] is `s`
/// (`0 <= s <= load_function(eps_max)`): bisection to the last bit, as the function is
/// increasing.
fn eccentricity_for(s: f64, eps_max: f64) -> f64 {
    let (mut lo, mut hi) = (0.0f64, eps_max);
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return if (load_function(hi) - s).abs() < (s - load_function(lo)).abs() {
                hi
            } else {
                lo
            };
        }
        if load_function(mid) < s {
            lo = mid;
        } else {
            hi = mid;
        }
    }
}

impl ShortJournal {
    /// A short journal bearing: `diameter`, `length`, radial `clearance` [m] (less than the
    /// radius), `viscosity` [Pa s] positive, `load` [N] the static force on the bearing.
    pub fn new(
        diameter: f64,
        length: f64,
        clearance: f64,
        viscosity: f64,
        load: [f64; 2],
        load_source: JournalLoad,
    ) -> Result<Self, InvalidValue> {
        positive("diameter", diameter)?;
        positive("length", length)?;
        positive("clearance", clearance)?;
        positive("viscosity", viscosity)?;
        if clearance >= 0.5 * diameter {
            return Err(InvalidValue::new(
                "clearance",
                clearance,
                "the radial clearance must be smaller than the journal radius",
            ));
        }
        finite("load", load[0])?;
        finite("load", load[1])?;
        Ok(ShortJournal {
            diameter,
            length,
            clearance,
            viscosity,
            load,
            load_source,
            zeroed: [false; 8],
        })
    }

    /// `A = mu R L^3 / c^2` [N s].
    fn film_constant(&self) -> f64 {
        self.viscosity * 0.5 * self.diameter * self.length.powi(3) / (self.clearance.powi(2))
    }

    /// The bearing at spin `omega` [rad/s] (negative: spinning the other way, the mirror
    /// image).
    pub fn state(&self, omega: f64) -> JournalState {
        let mut s = if omega < 0.0 {
            // Mirror x -> -x: the spin reverses; solve the mirrored bearing, mirror back.
            let mirrored = ShortJournal {
                load: [-self.load[0], self.load[1]],
                ..self.clone()
            };
            let mut s = mirrored.state_forward(-omega);
            let c = &mut s.coefficients;
            c.kxy = -c.kxy;
            c.kyx = -c.kyx;
            c.cxy = -c.cxy;
            c.cyx = -c.cyx;
            s.displacement_angle = PI - s.displacement_angle;
            s
        } else {
            self.state_forward(omega)
        };
        let mut a = s.coefficients.to_array();
        for (v, z) in a.iter_mut().zip(self.zeroed) {
            if z {
                *v = 0.0;
            }
        }
        s.coefficients = BearingCoefficients::from_array(a);
        s
    }

    fn state_forward(&self, omega: f64) -> JournalState {
        let a = self.film_constant();
        let c = self.clearance;
        let w = self.load[0].hypot(self.load[1]);
        // The spin the film acts at: held at the speed of the largest eccentricity below it.
        let top = load_function(MAX_ECCENTRICITY_RATIO);
        let (eps, a_omega) = if w > a * omega * top {
            (MAX_ECCENTRICITY_RATIO, w / top)
        } else if w == 0.0 {
            (0.0, a * omega)
        } else {
            (
                eccentricity_for(w / (a * omega), MAX_ECCENTRICITY_RATIO),
                a * omega,
            )
        };
        let e2 = eps * eps;
        let delta = (1.0 - eps) * (1.0 + eps);
        let sd = delta.sqrt();
        let attitude = (PI * sd).atan2(4.0 * eps);
        let k_rr = a_omega * 2.0 * eps * (1.0 + e2) / (c * delta.powi(3));
        let k_rt = a_omega * PI / (4.0 * c * delta * sd);
        let k_tr = -a_omega * PI * (1.0 + 2.0 * e2) / (4.0 * c * delta * delta * sd);
        let k_tt = a_omega * eps / (c * delta * delta);
        let c_rr = a * PI * (1.0 + 2.0 * e2) / (2.0 * c * delta * delta * sd);
        let c_rt = -2.0 * a * eps / (c * delta * delta);
        let c_tt = a * PI / (2.0 * c * delta * sd);
        // The journal moves along the load, turned by the attitude angle with the rotation.
        let load_angle = if w == 0.0 {
            -0.5 * PI
        } else {
            self.load[1].atan2(self.load[0])
        };
        let psi = load_angle + attitude;
        let (sn, cs) = psi.sin_cos();
        // T = [e_r e_t]; K_xy = T K_rt T^T.
        let rotate = |m: [[f64; 2]; 2]| {
            let t = [[cs, -sn], [sn, cs]];
            let mut out = [[0.0; 2]; 2];
            for (i, row) in out.iter_mut().enumerate() {
                for (j, o) in row.iter_mut().enumerate() {
                    for p in 0..2 {
                        for q in 0..2 {
                            *o += t[i][p] * m[p][q] * t[j][q];
                        }
                    }
                }
            }
            out
        };
        let k = rotate([[k_rr, k_rt], [k_tr, k_tt]]);
        let d = rotate([[c_rr, c_rt], [c_rt, c_tt]]);
        JournalState {
            eccentricity_ratio: eps,
            attitude_angle: attitude,
            displacement_angle: psi,
            coefficients: BearingCoefficients {
                kxx: k[0][0],
                kxy: k[0][1],
                kyx: k[1][0],
                kyy: k[1][1],
                cxx: d[0][0],
                cxy: d[0][1],
                cyx: d[1][0],
                cyy: d[1][1],
            },
        }
    }
}

#[cfg(test)]
#[path = "journal_tests.rs"]
mod tests;
