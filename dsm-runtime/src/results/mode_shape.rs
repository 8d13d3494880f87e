//! Mode shapes of undamped natural whirl: nodal amplitudes and the exact shape inside elements.

use super::interior::{field_in_element, InteriorError};
use super::node::NodeResponse;
use crate::assembly::Form;
use crate::model::Rotor;
use std::fmt;

/// The whirl direction of a mode by its forward-whirl energy fraction `f`
/// (`sum |Zf|^2 / (sum |Zf|^2 + sum |Zb|^2)` over the nodes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WhirlClass {
    /// `f > 0.6`.
    Forward,
    /// `f < 0.4`.
    Backward,
    /// `0.4 <= f <= 0.6`: nearly straight-line (anisotropic bearings).
    Mixed,
}

impl WhirlClass {
    /// The class of a forward-whirl energy fraction `f` [-].
    pub fn of_fraction(f: f64) -> WhirlClass {
        if f > 0.6 {
            WhirlClass::Forward
        } else if f < 0.4 {
            WhirlClass::Backward
        } else {
            WhirlClass::Mixed
        }
    }

    /// The class of one point's orbit by the same rule, its fraction being
    /// `|Zf|^2 / (|Zf|^2 + |Zb|^2)`; `None` for a point that does not move: a major semi-axis
    /// of at most `1e-12` times `scale`, the largest motion of the mode or response it
    /// belongs to (a pinned node is not "forward").
    pub fn of_orbit(orbit: &crate::results::Orbit, scale: f64) -> Option<WhirlClass> {
        let (f, b) = (orbit.forward.norm_sqr(), orbit.backward.norm_sqr());
        if orbit.major > 1e-12 * scale && f + b > 0.0 {
            Some(WhirlClass::of_fraction(f / (f + b)))
        } else {
            None
        }
    }

    /// `"forward"`, `"backward"` or `"mixed"`.
    pub fn name(self) -> &'static str {
        match self {
            WhirlClass::Forward => "forward",
            WhirlClass::Backward => "backward",
            WhirlClass::Mixed => "mixed",
        }
    }
}

impl fmt::Display for WhirlClass {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The mode shape of an undamped natural whirl at whirl speed `frequency` [rad/s] and spin
/// `spin` [rad/s], in real-plane amplitudes: `x = Re[X exp(i frequency t)]`,
/// `y = Re[Y exp(i frequency t)]` (so backward whirl has `|Zb| > |Zf|`). Normalised so that
/// the largest orbit major semi-axis over the nodes is 1 and the largest nodal displacement
/// amplitude is real and positive; the scale is arbitrary, only ratios carry meaning.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShape {
    /// Whirl speed `|lambda|` [rad/s] (the critical speed for synchronous modes).
    pub frequency: f64,
    /// Spin speed [rad/s].
    pub spin: f64,
    /// The amplitudes and orbit of every node, by node index.
    pub nodes: Vec<NodeResponse>,
}

/// A point of a mode shape along the shaft.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShapePoint {
    /// Axial position from the left end \[m\].
    pub position: f64,
    /// The element it lies in.
    pub element: usize,
    /// The amplitudes and orbit there.
    pub value: NodeResponse,
}

impl ModeShape {
    /// The forward-whirl energy fraction `sum |Zf|^2 / (sum |Zf|^2 + sum |Zb|^2)` over the
    /// nodes [-]; 1 for pure forward, 0 for pure backward whirl.
    pub fn forward_fraction(&self) -> f64 {
        let (f, b) = self.nodes.iter().fold((0.0, 0.0), |(f, b), n| {
            let o = n.orbit();
            (f + o.forward.norm_sqr(), b + o.backward.norm_sqr())
        });
        if f + b == 0.0 {
            // Only slopes move (nodal displacements all zero): judge by the slopes.
            let (f, b) = self.nodes.iter().fold((0.0, 0.0), |(f, b), n| {
                let o = super::orbit::Orbit::from_xy(n.slope_x, n.slope_y);
                (f + o.forward.norm_sqr(), b + o.backward.norm_sqr())
            });
            return if f + b == 0.0 { 0.5 } else { f / (f + b) };
        }
        f / (f + b)
    }

    /// The whirl class of [`Self::forward_fraction`].
    pub fn whirl(&self) -> WhirlClass {
        WhirlClass::of_fraction(self.forward_fraction())
    }

    /// The exact shape at distance `s` \[m\] from the left end of `element` (both planes).
    pub fn in_element(
        &self,
        rotor: &Rotor,
        element: usize,
        s: f64,
    ) -> Result<NodeResponse, InteriorError> {
        let count = rotor.elements.len();
        if element >= count || element + 1 >= self.nodes.len() {
            return Err(InteriorError::NoElement { element, count });
        }
        field_in_element(
            rotor,
            element,
            s,
            self.frequency,
            self.spin,
            Form::RealPlane,
            &self.nodes[element],
            &self.nodes[element + 1],
        )
    }

    /// The shape at `points_per_element + 1` evenly spaced points of every element (ends
    /// included; shared nodes appear once), from the left end.
    pub fn along(
        &self,
        rotor: &Rotor,
        points_per_element: usize,
    ) -> Result<Vec<ShapePoint>, InteriorError> {
        let n = points_per_element.max(1);
        let mut out = Vec::with_capacity(rotor.elements.len() * n + 1);
        let mut x0 = 0.0;
        for (e, el) in rotor.elements.iter().enumerate() {
            let first = if e == 0 { 0 } else { 1 };
            for k in first..=n {
                let s = if k == n {
                    el.length
                } else {
                    el.length * k as f64 / n as f64
                };
                let value = self.in_element(rotor, e, s)?;
                out.push(ShapePoint {
                    position: x0 + s,
                    element: e,
                    value,
                });
            }
            x0 += el.length;
        }
        Ok(out)
    }
}
