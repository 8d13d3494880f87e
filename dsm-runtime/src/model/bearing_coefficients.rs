//! Bearing coefficients at one speed: the stiffness and damping a bearing (or a support
//! node's connection, or a bearing model at one speed) puts between two motions.

/// Bearing coefficients at one speed: stiffness `k_pq` [N/m] and damping `c_pq` [N s/m],
/// `p, q` in `{x, y}`. The force on the shaft is `-(K q + C q_t)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BearingCoefficients {
    /// `kxx` [N/m].
    pub kxx: f64,
    /// `kxy` [N/m].
    pub kxy: f64,
    /// `kyx` [N/m].
    pub kyx: f64,
    /// `kyy` [N/m].
    pub kyy: f64,
    /// `cxx` [N s/m].
    pub cxx: f64,
    /// `cxy` [N s/m].
    pub cxy: f64,
    /// `cyx` [N s/m].
    pub cyx: f64,
    /// `cyy` [N s/m].
    pub cyy: f64,
}

impl BearingCoefficients {
    /// The names of the eight coefficients, as in rotor files.
    pub const NAMES: [&'static str; 8] = ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"];

    /// The coefficients in the order of [`Self::NAMES`].
    pub fn to_array(&self) -> [f64; 8] {
        [
            self.kxx, self.kxy, self.kyx, self.kyy, self.cxx, self.cxy, self.cyx, self.cyy,
        ]
    }

    /// Coefficients from an array in the order of [`Self::NAMES`].
    pub fn from_array(a: [f64; 8]) -> Self {
        let [kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy] = a;
        BearingCoefficients {
            kxx,
            kxy,
            kyx,
            kyy,
            cxx,
            cxy,
            cyx,
            cyy,
        }
    }

    /// Isotropic in the sense that keeps the 4x4 complex form (docs/theory.md section 5):
    /// `kxx = kyy`, `kxy = -kyx`, and likewise for damping.
    pub fn is_isotropic(&self) -> bool {
        self.kxx == self.kyy
            && self.kxy == -self.kyx
            && self.cxx == self.cyy
            && self.cxy == -self.cyx
    }

    /// Whether the stiffness matrix is symmetric (`kxy = kyx`).
    pub fn has_symmetric_stiffness(&self) -> bool {
        self.kxy == self.kyx
    }
}
