//! Uniform shaft elements: the exact rotating beam between two nodes.

use super::beam::BeamTheory;
use super::error::{finite, non_negative, positive, InvalidValue};
use super::material::Material;
use std::f64::consts::PI;

/// Why an element cannot carry both an axial force and a torque: the element under both
/// together is not generated (docs/theory.md section 13).
const BOTH_LOADS: &str = "an element carries either an axial force or a torque, not both (the combined element is not modelled); split the element";

/// A uniform (hollow) circular shaft segment, described exactly by the rotating beam of its
/// [`BeamTheory`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShaftElement {
    /// Length `l` \[m\].
    pub length: f64,
    /// Outer diameter \[m\].
    pub od: f64,
    /// Inner diameter \[m\] (0 for a solid shaft).
    pub id: f64,
    /// The material.
    pub material: Material,
    /// Transverse shear coefficient `kappa` [-] (the paper's `1/chi`).
    pub kappa: f64,
    /// Constant torque `T` [N m] carried by the element (the twisting moment `G J dtheta/ds`;
    /// docs/theory.md section 13), 0 by default.
    pub torque: f64,
    /// The beam theory.
    pub theory: BeamTheory,
    /// Constant axial force `P` \[N\] in the element, tension positive (0 by default); it acts
    /// on the slope of the deflection (docs/theory.md section 12). Set it with
    /// [`ShaftElement::with_axial_force`], which checks it.
    pub axial_force: f64,
}

/// Cowper's shear coefficient of a hollow circle (docs/theory.md section 1), for Poisson's ratio
/// `nu` [-] and diameter ratio `m = id/od` [-].
pub fn cowper_kappa(nu: f64, m: f64) -> f64 {
    let m2 = m * m;
    let p = (1.0 + m2) * (1.0 + m2);
    6.0 * (1.0 + nu) * p / ((7.0 + 6.0 * nu) * p + (20.0 + 12.0 * nu) * m2)
}

impl ShaftElement {
    /// A shaft element of length `length` \[m\], outer and inner diameters `od`, `id` \[m\],
    /// with the shear coefficient `kappa` [-] (Cowper's when `None`).
    pub fn new(
        length: f64,
        od: f64,
        id: f64,
        material: Material,
        kappa: Option<f64>,
        theory: BeamTheory,
    ) -> Result<Self, InvalidValue> {
        let length = positive("length", length)?;
        let od = positive("od", od)?;
        let id = non_negative("id", id)?;
        if id >= od {
            return Err(InvalidValue::new("id", id, "must be smaller than od"));
        }
        let kappa = match kappa {
            Some(k) => positive("kappa", k)?,
            None => cowper_kappa(material.nu, id / od),
        };
        Ok(ShaftElement {
            length,
            od,
            id,
            torque: 0.0,
            material,
            kappa,
            theory,
            axial_force: 0.0,
        })
    }

    /// This element under the constant axial force `axial_force` \[N\] (tension positive).
    ///
    /// A compression must stay below [`ShaftElement::buckling_load`]: an element compressed to
    /// its own clamped-clamped buckling load makes every rotor containing it buckle (clamping
    /// its ends only adds constraints; docs/theory.md section 12), so such a force is refused
    /// here rather than reported later as a buckled rotor.
    pub fn with_axial_force(self, axial_force: f64) -> Result<Self, InvalidValue> {
        let p = finite("axial_force", axial_force)?;
        if p != 0.0 && self.torque != 0.0 {
            return Err(InvalidValue::new("axial_force", p, BOTH_LOADS));
        }
        if -p >= self.buckling_load() {
            return Err(InvalidValue::new(
                "axial_force",
                p,
                "a compression must stay below the element's clamped-clamped buckling load 4 pi^2 EJ/l^2 (with shear: Engesser's 4 pi^2 EJ/(l^2 + 4 pi^2 EJ/(kappa G A))); at or above it the rotor buckles",
            ));
        }
        Ok(ShaftElement {
            axial_force: p,
            ..self
        })
    }

    /// The clamped-clamped buckling load \[N\] of the element alone, the compression at which
    /// its static stiffness with both ends clamped stops being positive definite:
    /// `P_E = 4 pi^2 EJ/l^2`, and for the theories with shear, where the force acts on the
    /// total slope, Engesser's `P_E/(1 + P_E/(kappa G A))`.
    pub fn buckling_load(&self) -> f64 {
        let ej = self.material.e * self.second_moment();
        let pe = 4.0 * PI * PI * ej / (self.length * self.length);
        if self.theory.has_shear() {
            pe / (1.0 + pe / (self.kappa * self.material.g * self.area()))
        } else {
            pe
        }
    }

    /// The element carrying the constant torque `torque` [N m] (any finite value; the sign
    /// is the twisting moment's, docs/theory.md section 13).
    pub fn with_torque(self, torque: f64) -> Result<Self, InvalidValue> {
        if !torque.is_finite() {
            return Err(InvalidValue::new(
                "torque",
                torque,
                "must be a finite number [N m]",
            ));
        }
        if torque != 0.0 && self.axial_force != 0.0 {
            return Err(InvalidValue::new("torque", torque, BOTH_LOADS));
        }
        Ok(ShaftElement { torque, ..self })
    }

    /// Cross-section area `A` [m^2].
    pub fn area(&self) -> f64 {
        PI * (self.od * self.od - self.id * self.id) / 4.0
    }

    /// Diametral second moment of area `J` [m^4].
    pub fn second_moment(&self) -> f64 {
        PI * (self.od.powi(4) - self.id.powi(4)) / 64.0
    }

    /// Mass `rho A l` \[kg\].
    pub fn mass(&self) -> f64 {
        self.material.rho * self.area() * self.length
    }
}
