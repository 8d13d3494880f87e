//! The static deflection of a rotor under gravity ([`static_deflection`]): node deflections
//! and slopes, bearing and support reactions, and the exact shear force, bending moment and
//! bending stress anywhere along the shaft.

use crate::analyses::static_deflection::{self as analysis, element_dofs, StaticElement};
use crate::analyses::StaticError;
use crate::model::Rotor;

/// Standard gravity [m/s^2].
pub const STANDARD_GRAVITY: f64 = 9.81;

/// What to solve: the gravity vector and the speed the bearings are taken at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticQuery {
    /// Gravity `(gx, gy)` [m/s^2] in the rotor's axes.
    pub gravity: [f64; 2],
    /// The spin speed [rad/s] at which the bearings' stiffness `kxx, kxy, kyx, kyy` is taken
    /// (a speed table is interpolated there): 0, the bearing at rest, by default.
    pub speed: f64,
}

impl Default for StaticQuery {
    /// `g = 9.81 m/s^2` in `-y`, bearings at rest.
    fn default() -> Self {
        StaticQuery {
            gravity: [0.0, -STANDARD_GRAVITY],
            speed: 0.0,
        }
    }
}

/// The static displacement of one node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticNode {
    /// The node index.
    pub node: usize,
    /// Axial position \[m\].
    pub position: f64,
    /// Deflection `x` \[m\].
    pub x: f64,
    /// Deflection `y` \[m\].
    pub y: f64,
    /// Bending slope `a` (`dx/ds` without shear) \[rad\].
    pub slope_x: f64,
    /// Bending slope `b` (`dy/ds` without shear) \[rad\].
    pub slope_y: f64,
}

/// What holds the shaft at a node.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReactionKind {
    /// A bearing: the force is `-K q` of its stiffness at the query's speed.
    Bearing,
    /// A pinned rigid support.
    Pinned,
    /// A clamped rigid support (it also takes moments).
    Clamped,
}

impl ReactionKind {
    /// `bearing`, `pinned` or `clamped`.
    pub fn name(self) -> &'static str {
        match self {
            ReactionKind::Bearing => "bearing",
            ReactionKind::Pinned => "pinned",
            ReactionKind::Clamped => "clamped",
        }
    }
}

/// The force (and moment) a bearing or a rigid support exerts on the shaft.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reaction {
    /// The node.
    pub node: usize,
    /// Bearing, pinned or clamped.
    pub kind: ReactionKind,
    /// Force in `x` on the shaft \[N\].
    pub fx: f64,
    /// Force in `y` on the shaft \[N\].
    pub fy: f64,
    /// Moment on the shaft conjugate to the slope `a` [N m] (clamped supports; else 0).
    pub moment_x: f64,
    /// Moment on the shaft conjugate to the slope `b` [N m] (clamped supports; else 0).
    pub moment_y: f64,
}

/// The static field at one point of the shaft.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticStation {
    /// The element the point lies in.
    pub element: usize,
    /// Axial position \[m\] from the left end of the rotor.
    pub position: f64,
    /// Deflection `x` \[m\].
    pub x: f64,
    /// Deflection `y` \[m\].
    pub y: f64,
    /// Bending slope `a` \[rad\].
    pub slope_x: f64,
    /// Bending slope `b` \[rad\].
    pub slope_y: f64,
    /// Shear force of the x-plane `V_x = dM_x/ds` \[N\]: the resultant in `x` of the forces on
    /// the shaft to the left of the point.
    pub shear_x: f64,
    /// Shear force of the y-plane `V_y = dM_y/ds` \[N\].
    pub shear_y: f64,
    /// Bending moment of the x-plane `M_x = EJ da/ds` [N m] (positive where `x` is concave
    /// towards `+x`: a shaft sagging in `-y` has `M_y > 0` between two supports).
    pub moment_x: f64,
    /// Bending moment of the y-plane `M_y = EJ db/ds` [N m].
    pub moment_y: f64,
    /// Resultant bending moment `sqrt(M_x^2 + M_y^2)` [N m].
    pub moment: f64,
    /// Bending stress at the outer fibre `M c / J`, `c = od/2` \[Pa\] (the largest over the
    /// section, on the side the resultant moment stretches).
    pub stress: f64,
}

/// The static deflection of a rotor under gravity: what [`static_deflection`] returns.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticDeflection {
    nodes: Vec<StaticNode>,
    reactions: Vec<Reaction>,
    elements: Vec<(StaticElement, f64, f64)>,
    solution: Vec<f64>,
    gravity: [f64; 2],
    speed: f64,
}

/// The static deflection of `rotor` under `query.gravity` [m/s^2]: its own weight and its
/// disks', on its bearings (their stiffness at `query.speed` [rad/s]) and rigid supports.
/// Exact in every element (closed-form static Timoshenko beam under its distributed weight),
/// statically indeterminate rotors included.
pub fn static_deflection(
    rotor: &Rotor,
    query: &StaticQuery,
) -> Result<StaticDeflection, StaticError> {
    let sol = analysis::static_deflection(rotor, query.gravity, query.speed)?;
    let positions = rotor.node_positions();
    let nodes = sol
        .nodes
        .iter()
        .enumerate()
        .map(|(node, q)| StaticNode {
            node,
            position: positions[node],
            x: q[0],
            slope_x: q[1],
            y: q[2],
            slope_y: q[3],
        })
        .collect();
    let kind_at = |node: usize| {
        rotor
            .supports()
            .iter()
            .find(|s| s.node == node)
            .map_or(ReactionKind::Bearing, |s| match s.kind {
                crate::model::SupportKind::Pinned => ReactionKind::Pinned,
                crate::model::SupportKind::Clamped => ReactionKind::Clamped,
            })
    };
    let reactions = sol
        .reactions
        .iter()
        .map(|&(node, r)| Reaction {
            node,
            kind: kind_at(node),
            fx: r[0],
            moment_x: r[1],
            fy: r[2],
            moment_y: r[3],
        })
        .collect();
    let elements = rotor
        .elements()
        .iter()
        .zip(&positions)
        .map(|(e, &s0)| (StaticElement::of(e), s0, e.od / 2.0 / e.second_moment()))
        .collect();
    Ok(StaticDeflection {
        nodes,
        reactions,
        elements,
        solution: sol.nodes.iter().flatten().copied().collect(),
        gravity: query.gravity,
        speed: query.speed,
    })
}

impl StaticDeflection {
    /// Every node's displacement, from the left end.
    pub fn nodes(&self) -> &[StaticNode] {
        &self.nodes
    }

    /// The reactions of the bearings and rigid supports, by node.
    pub fn reactions(&self) -> &[Reaction] {
        &self.reactions
    }

    /// Gravity [m/s^2] the rotor was solved under.
    pub fn gravity(&self) -> [f64; 2] {
        self.gravity
    }

    /// The speed [rad/s] the bearings were taken at.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// The exact field at `s` \[m\] from the left end of `element` (`0 <= s <= l`), or `None`
    /// for an element or position out of range.
    pub fn at(&self, element: usize, s: f64) -> Option<StaticStation> {
        let &(el, s0, c_over_j) = self.elements.get(element)?;
        // A position computed as `l k / n` may miss the end by a rounding.
        let slack = 1e-12 * el.l;
        if !(s >= -slack && s <= el.l + slack) {
            return None;
        }
        let s = s.clamp(0.0, el.l);
        let x = el.field(
            element_dofs(&self.solution, element, 0),
            el.rho_a * self.gravity[0],
            s,
        );
        let y = el.field(
            element_dofs(&self.solution, element, 2),
            el.rho_a * self.gravity[1],
            s,
        );
        let moment = x.moment.hypot(y.moment);
        Some(StaticStation {
            element,
            position: s0 + s,
            x: x.deflection,
            y: y.deflection,
            slope_x: x.slope,
            slope_y: y.slope,
            shear_x: x.shear,
            shear_y: y.shear,
            moment_x: x.moment,
            moment_y: y.moment,
            moment,
            stress: moment * c_over_j,
        })
    }

    /// The field at `per_element + 1` equally spaced stations in every element, both ends
    /// included (a node between two elements appears twice, once in each: the shear force
    /// jumps there by the node's load, and the stress by a change of section).
    pub fn stations(&self, per_element: usize) -> Vec<StaticStation> {
        let n = per_element.max(1);
        let mut out = Vec::with_capacity(self.elements.len() * (n + 1));
        for (e, (el, _, _)) in self.elements.iter().enumerate() {
            for k in 0..=n {
                let s = if k == n {
                    el.l
                } else {
                    el.l * k as f64 / n as f64
                };
                out.extend(self.at(e, s));
            }
        }
        out
    }

    /// The largest deflection magnitude `sqrt(x^2 + y^2)` over the stations of
    /// [`Self::stations`] with `per_element` intervals, and where it is \[m\].
    pub fn largest_deflection(&self, per_element: usize) -> Option<(f64, f64)> {
        self.stations(per_element)
            .iter()
            .map(|s| (s.x.hypot(s.y), s.position))
            .fold(None, |best: Option<(f64, f64)>, p| match best {
                Some(b) if b.0 >= p.0 => Some(b),
                _ => Some(p),
            })
    }
}
