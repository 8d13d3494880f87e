//! Isotropic elastic shaft materials.

use super::error::{positive, InvalidValue};

/// An isotropic, linear elastic material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus `E` \[Pa\].
    pub e: f64,
    /// Density `rho` [kg/m^3].
    pub rho: f64,
    /// Shear modulus `G` \[Pa\].
    pub g: f64,
    /// Poisson's ratio `nu` [-], `E/(2G) - 1` when `G` was given.
    pub nu: f64,
}

impl Material {
    /// A material from Young's modulus `e` \[Pa\], density `rho` [kg/m^3] and Poisson's ratio
    /// `nu` [-], with `G = E / (2 (1 + nu))`.
    pub fn with_poisson(e: f64, rho: f64, nu: f64) -> Result<Self, InvalidValue> {
        let e = positive("E", e)?;
        let rho = positive("rho", rho)?;
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(InvalidValue::new("nu", nu, "must lie in (-1, 0.5)"));
        }
        Ok(Material {
            e,
            rho,
            g: e / (2.0 * (1.0 + nu)),
            nu,
        })
    }

    /// A material from Young's modulus `e` \[Pa\], density `rho` [kg/m^3] and shear modulus
    /// `g` \[Pa\]; the implied Poisson's ratio `E/(2G) - 1` must lie in (-1, 0.5).
    pub fn with_shear_modulus(e: f64, rho: f64, g: f64) -> Result<Self, InvalidValue> {
        let e = positive("E", e)?;
        let rho = positive("rho", rho)?;
        let g = positive("G", g)?;
        let nu = e / (2.0 * g) - 1.0;
        if !(nu > -1.0 && nu < 0.5) {
            return Err(InvalidValue::new(
                "G",
                g,
                "implies a Poisson's ratio E/(2G) - 1 outside (-1, 0.5)",
            ));
        }
        Ok(Material { e, rho, g, nu })
    }
}
