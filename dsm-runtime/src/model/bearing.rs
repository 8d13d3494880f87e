//! Linear bearings: stiffness and damping between the shaft and ground.

pub use super::bearing_coefficients::BearingCoefficients;
use super::error::{finite, InvalidValue};
use super::interpolation::{interpolate_with, Extrapolation, Interpolation};
use super::journal::{JournalState, ShortJournal};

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
    /// A short (Ocvirk) plain journal bearing, evaluated in closed form at each speed.
    ShortJournal(ShortJournal),
}

/// Bearing mass coefficients `m_pq` [kg], `p, q` in `{x, y}`: the bearing adds
/// `K - lambda^2 M + i lambda C` at whirl `lambda` [rad/s] (the force on the shaft is
/// `-(K q + C q_t + M q_tt)`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BearingMass {
    /// `mxx` [kg].
    pub mxx: f64,
    /// `mxy` [kg].
    pub mxy: f64,
    /// `myx` [kg].
    pub myx: f64,
    /// `myy` [kg].
    pub myy: f64,
}

impl BearingMass {
    /// The names of the four coefficients, as in rotor files.
    pub const NAMES: [&'static str; 4] = ["mxx", "mxy", "myx", "myy"];

    /// The coefficients in the order of [`Self::NAMES`].
    pub fn to_array(&self) -> [f64; 4] {
        [self.mxx, self.mxy, self.myx, self.myy]
    }

    /// Coefficients from an array in the order of [`Self::NAMES`].
    pub fn from_array(a: [f64; 4]) -> Self {
        let [mxx, mxy, myx, myy] = a;
        BearingMass { mxx, mxy, myx, myy }
    }

    /// All four zero.
    pub fn is_zero(&self) -> bool {
        self.to_array().iter().all(|&v| v == 0.0)
    }

    /// Symmetric (`mxy = myx`) and positive semi-definite: a mass the shaft node could carry,
    /// which keeps the Wittrick-Williams count (docs/theory.md).
    pub fn is_symmetric_positive(&self) -> bool {
        self.mxy == self.myx
            && self.mxx >= 0.0
            && self.myy >= 0.0
            && self.mxx * self.myy >= self.mxy * self.mxy
    }
}

/// How a bearing's mass coefficients depend on the spin speed.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum BearingMassLaw {
    /// No mass coefficients.
    #[default]
    None,
    /// The same at every speed.
    Constant(BearingMass),
    /// One set per speed of the bearing's speed table ([`BearingLaw::Table`]), interpolated
    /// and extrapolated as its stiffness and damping are.
    Table(Vec<BearingMass>),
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
    /// Its mass coefficients (whirl-frequency dependence `-lambda^2 M`).
    pub mass: BearingMassLaw,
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
            BearingLaw::ShortJournal(j) => j.state(omega).coefficients,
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
            mass: BearingMassLaw::None,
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
            mass: BearingMassLaw::None,
        })
    }

    /// The same bearing connecting the shaft to support node `support` (an index in
    /// [`crate::Rotor::support_nodes`]) instead of ground.
    pub fn on(mut self, support: usize) -> Self {
        self.support = Some(support);
        self
    }

    /// A short journal bearing at `node`.
    pub fn short_journal(node: usize, journal: ShortJournal) -> Self {
        Bearing {
            node,
            law: BearingLaw::ShortJournal(journal),
            support: None,
            mass: BearingMassLaw::None,
        }
    }

    /// The same bearing with mass coefficients `mass` (a [`BearingMassLaw::Table`] needs a
    /// speed table of the same length); every coefficient finite.
    pub fn with_mass(mut self, mass: BearingMassLaw) -> Result<Self, InvalidValue> {
        let sets: &[BearingMass] = match &mass {
            BearingMassLaw::None => &[],
            BearingMassLaw::Constant(m) => std::slice::from_ref(m),
            BearingMassLaw::Table(t) => {
                let n = match &self.law {
                    BearingLaw::Table { speeds, .. } => speeds.len(),
                    _ => 0,
                };
                if t.len() != n {
                    return Err(InvalidValue::new(
                        "mxx",
                        t.len() as f64,
                        "a table of mass coefficients needs a speed table of the same length",
                    ));
                }
                t
            }
        };
        for m in sets {
            for (name, v) in BearingMass::NAMES.iter().zip(m.to_array()) {
                finite(name, v)?;
            }
        }
        self.mass = mass;
        Ok(self)
    }

    /// The mass coefficients at spin `omega` [rad/s] (zero if it has none).
    pub fn mass_at(&self, omega: f64) -> BearingMass {
        match (&self.mass, &self.law) {
            (BearingMassLaw::None, _) => BearingMass::default(),
            (BearingMassLaw::Constant(m), _) => *m,
            (
                BearingMassLaw::Table(t),
                BearingLaw::Table {
                    speeds,
                    interpolation,
                    extrapolation,
                    ..
                },
            ) => {
                let mut out = [0.0; 4];
                for (k, o) in out.iter_mut().enumerate() {
                    let column = |j: usize| t[j].to_array()[k];
                    *o = interpolate_with(speeds, column, omega, *interpolation, *extrapolation);
                }
                BearingMass::from_array(out)
            }
            // `with_mass` admits a mass table only beside a speed table.
            (BearingMassLaw::Table(t), _) => t.first().copied().unwrap_or_default(),
        }
    }

    /// The coefficients at spin `omega` [rad/s] and real whirl `lambda` [rad/s], the mass
    /// folded into the stiffness: `k_pq - lambda^2 m_pq` (exactly [`Bearing::at`] for a
    /// bearing without mass coefficients).
    #[inline]
    pub fn at_whirl(&self, omega: f64, lambda: f64) -> BearingCoefficients {
        let mut c = self.at(omega);
        if !matches!(self.mass, BearingMassLaw::None) {
            let m = self.mass_at(omega);
            let l2 = lambda * lambda;
            c.kxx -= l2 * m.mxx;
            c.kxy -= l2 * m.mxy;
            c.kyx -= l2 * m.myx;
            c.kyy -= l2 * m.myy;
        }
        c
    }

    /// Whether it has mass coefficients that are not all zero.
    pub fn has_mass(&self) -> bool {
        match &self.mass {
            BearingMassLaw::None => false,
            BearingMassLaw::Constant(m) => !m.is_zero(),
            BearingMassLaw::Table(t) => t.iter().any(|m| !m.is_zero()),
        }
    }

    /// Whether its mass coefficients are symmetric and positive semi-definite at every speed
    /// (true without any).
    pub fn has_symmetric_positive_mass(&self) -> bool {
        match &self.mass {
            BearingMassLaw::None => true,
            BearingMassLaw::Constant(m) => m.is_symmetric_positive(),
            BearingMassLaw::Table(t) => t.iter().all(|m| m.is_symmetric_positive()),
        }
    }

    /// The journal bearing's state at spin `omega` [rad/s] (`None` for a bearing given by
    /// its coefficients).
    pub fn journal_state(&self, omega: f64) -> Option<JournalState> {
        match &self.law {
            BearingLaw::ShortJournal(j) => Some(j.state(omega)),
            _ => None,
        }
    }

    /// The coefficients at spin speed `omega` [rad/s].
    pub fn at(&self, omega: f64) -> BearingCoefficients {
        self.law.at(omega)
    }

    /// Whether the coefficients (mass coefficients included) are isotropic at every speed.
    pub fn is_isotropic(&self) -> bool {
        let mass = |m: &BearingMass| m.mxx == m.myy && m.mxy == -m.myx;
        let mass_isotropic = match &self.mass {
            BearingMassLaw::None => true,
            BearingMassLaw::Constant(m) => mass(m),
            BearingMassLaw::Table(t) => t.iter().all(mass),
        };
        mass_isotropic
            && match &self.law {
                BearingLaw::Constant(c) => c.is_isotropic(),
                BearingLaw::Table { coefficients, .. } => {
                    coefficients.iter().all(|c| c.is_isotropic())
                }
                // Loaded, it is anisotropic; a centred journal would be isotropic, but the
                // model is taken as it is at most speeds.
                BearingLaw::ShortJournal(_) => false,
            }
    }

    /// Whether the stiffness is symmetric at every speed.
    pub fn has_symmetric_stiffness(&self) -> bool {
        match &self.law {
            BearingLaw::Constant(c) => c.has_symmetric_stiffness(),
            BearingLaw::Table { coefficients, .. } => {
                coefficients.iter().all(|c| c.has_symmetric_stiffness())
            }
            BearingLaw::ShortJournal(j) => j.zeroed[1] && j.zeroed[2],
        }
    }

    /// Whether the coefficients depend on speed.
    pub fn is_speed_dependent(&self) -> bool {
        matches!(
            self.law,
            BearingLaw::Table { .. } | BearingLaw::ShortJournal(_)
        )
    }
}
