//! Linear bearings: stiffness and damping between the shaft and ground.

use super::error::{finite, InvalidValue};
use super::interpolation::{interpolate_with, Extrapolation, Interpolation};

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

/// How a bearing's coefficients depend on the spin speed.
#[derive(Debug, Clone, PartialEq)]
pub enum BearingLaw {
    /// The same coefficients at every speed.
    Constant(BearingCoefficients),
    /// A table over spin speed [rad/s], ascending, interpolated between its speeds and held
    /// or extrapolated outside them.
    Table {
        /// Spin speeds [rad/s], strictly ascending.
        speeds: Vec<f64>,
        /// The coefficients at each speed.
        coefficients: Vec<BearingCoefficients>,
        /// Between the speeds.
        interpolation: Interpolation,
        /// Outside the speeds.
        extrapolation: Extrapolation,
    },
}

/// A linear bearing at a node.
#[derive(Debug, Clone, PartialEq)]
pub struct Bearing {
    /// The node it supports.
    pub node: usize,
    /// Its coefficients as a function of spin speed.
    pub law: BearingLaw,
    /// The support node (index in [`crate::Rotor::support_nodes`]) it connects the shaft
    /// to; `None`: ground.
    pub support: Option<usize>,
}

impl BearingLaw {
    /// The coefficients at spin speed `omega` [rad/s].
    pub fn at(&self, omega: f64) -> BearingCoefficients {
        match self {
            BearingLaw::Constant(c) => *c,
            BearingLaw::Table {
                speeds,
                coefficients,
                interpolation,
                extrapolation,
            } => {
                let mut out = [0.0; 8];
                for (k, o) in out.iter_mut().enumerate() {
                    let column = |j: usize| coefficients[j].to_array()[k];
                    *o = interpolate_with(speeds, column, omega, *interpolation, *extrapolation);
                }
                BearingCoefficients::from_array(out)
            }
        }
    }
}

impl Bearing {
    /// A bearing with speed-independent coefficients.
    pub fn constant(node: usize, c: BearingCoefficients) -> Result<Self, InvalidValue> {
        for (name, v) in BearingCoefficients::NAMES.iter().zip(c.to_array()) {
            finite(name, v)?;
        }
        Ok(Bearing {
            node,
            law: BearingLaw::Constant(c),
            support: None,
        })
    }

    /// A bearing with a speed table: `speeds` [rad/s] strictly ascending, one set of
    /// coefficients a speed; linearly interpolated and held constant outside the table.
    pub fn table(
        node: usize,
        speeds: Vec<f64>,
        coefficients: Vec<BearingCoefficients>,
    ) -> Result<Self, InvalidValue> {
        Self::table_with(
            node,
            speeds,
            coefficients,
            Interpolation::Linear,
            Extrapolation::Hold,
        )
    }

    /// A bearing with a speed table as [`Bearing::table`], with the given interpolation
    /// between the speeds [rad/s] and extrapolation outside them.
    pub fn table_with(
        node: usize,
        speeds: Vec<f64>,
        coefficients: Vec<BearingCoefficients>,
        interpolation: Interpolation,
        extrapolation: Extrapolation,
    ) -> Result<Self, InvalidValue> {
        if speeds.is_empty() {
            return Err(InvalidValue::new(
                "speeds",
                f64::NAN,
                "the speed table is empty",
            ));
        }
        if speeds.len() != coefficients.len() {
            return Err(InvalidValue::new(
                "speeds",
                speeds.len() as f64,
                "the speed table and the coefficient tables differ in length",
            ));
        }
        // Finiteness first: a NaN would otherwise be reported as out of order.
        for &s in &speeds {
            finite("speeds", s)?;
        }
        for w in speeds.windows(2) {
            if w[1] <= w[0] {
                return Err(InvalidValue::new(
                    "speeds",
                    w[1],
                    "speeds must be strictly ascending",
                ));
            }
        }
        for c in &coefficients {
            for (name, v) in BearingCoefficients::NAMES.iter().zip(c.to_array()) {
                finite(name, v)?;
            }
        }
        Ok(Bearing {
            node,
            law: BearingLaw::Table {
                speeds,
                coefficients,
                interpolation,
                extrapolation,
            },
            support: None,
        })
    }

    /// The same bearing connecting the shaft to support node `support` (an index in
    /// [`crate::Rotor::support_nodes`]) instead of ground.
    pub fn on(mut self, support: usize) -> Self {
        self.support = Some(support);
        self
    }

    /// The coefficients at spin speed `omega` [rad/s].
    pub fn at(&self, omega: f64) -> BearingCoefficients {
        self.law.at(omega)
    }

    /// Whether the coefficients are isotropic at every speed.
    pub fn is_isotropic(&self) -> bool {
        match &self.law {
            BearingLaw::Constant(c) => c.is_isotropic(),
            BearingLaw::Table { coefficients, .. } => coefficients.iter().all(|c| c.is_isotropic()),
        }
    }

    /// Whether the stiffness is symmetric at every speed.
    pub fn has_symmetric_stiffness(&self) -> bool {
        match &self.law {
            BearingLaw::Constant(c) => c.has_symmetric_stiffness(),
            BearingLaw::Table { coefficients, .. } => {
                coefficients.iter().all(|c| c.has_symmetric_stiffness())
            }
        }
    }

    /// Whether the coefficients depend on speed.
    pub fn is_speed_dependent(&self) -> bool {
        matches!(self.law, BearingLaw::Table { .. })
    }
}
