//! How finely a mode-shape figure samples the shaft (`dsm modes`, `critical --svg`,
//! `whirl --svg`, `report`).

use dsm_runtime::Rotor;

/// Points a shaft element for a mode-shape figure: at least `points`, and at least 300 along
/// the shaft, so that the drawn shape is smooth.
pub fn figure_points(rotor: &Rotor, points: usize) -> usize {
    points.max(300_usize.div_ceil(rotor.elements().len().max(1)))
}
