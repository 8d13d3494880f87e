//! A rotor: shaft elements in a line, with disks, bearings, supports and unbalances at nodes.

use super::{
    BeamTheory, Bearing, Coupling, Disk, PointMass, ShaftElement, Support, SupportNode,
    ThrustBearing, TorsionalSupport, Unbalance,
};

/// A rotor-bearing system, consistent by construction: it is built only by [`Rotor::new`],
/// [`RotorParts::build`] or from a rotor file, each of which checks it. Node 0 is the left
/// end; element `i` joins nodes `i` and `i + 1`. Its parts are read through accessors; to
/// change a rotor, take its [`Rotor::into_parts`], edit them and build again.
#[derive(Debug, Clone, PartialEq)]
pub struct Rotor {
    pub(crate) name: String,
    pub(crate) description: Option<String>,
    pub(crate) elements: Vec<ShaftElement>,
    pub(crate) disks: Vec<Disk>,
    pub(crate) bearings: Vec<Bearing>,
    pub(crate) supports: Vec<Support>,
    pub(crate) unbalances: Vec<Unbalance>,
    pub(crate) couplings: Vec<Coupling>,
    pub(crate) torsional_supports: Vec<TorsionalSupport>,
    pub(crate) thrust_bearings: Vec<ThrustBearing>,
    pub(crate) point_masses: Vec<PointMass>,
    pub(crate) support_nodes: Vec<SupportNode>,
}

/// The parts of a rotor, open for editing and not yet checked; [`RotorParts::build`] checks
/// them into a [`Rotor`].
#[derive(Debug, Clone, PartialEq)]
pub struct RotorParts {
    /// A short name.
    pub name: String,
    /// Free text.
    pub description: Option<String>,
    /// The shaft elements from the left end.
    pub elements: Vec<ShaftElement>,
    /// Rigid disks.
    pub disks: Vec<Disk>,
    /// Linear bearings.
    pub bearings: Vec<Bearing>,
    /// Rigid supports.
    pub supports: Vec<Support>,
    /// Unbalances.
    pub unbalances: Vec<Unbalance>,
    /// Flexible couplings in the train (torsional and axial analyses).
    pub couplings: Vec<Coupling>,
    /// Torsional restraints (torsional analyses).
    pub torsional_supports: Vec<TorsionalSupport>,
    /// Thrust bearings (axial analyses).
    pub thrust_bearings: Vec<ThrustBearing>,
    /// Point masses at shaft nodes.
    pub point_masses: Vec<PointMass>,
    /// Support nodes (pedestals) that bearings stand on.
    pub support_nodes: Vec<SupportNode>,
}

impl RotorParts {
    /// The rotor of these parts, checked for consistency ([`RotorError`]).
    pub fn build(self) -> Result<Rotor, RotorError> {
        let rotor = Rotor {
            name: self.name,
            description: self.description,
            elements: self.elements,
            disks: self.disks,
            bearings: self.bearings,
            supports: self.supports,
            unbalances: self.unbalances,
            couplings: self.couplings,
            torsional_supports: self.torsional_supports,
            thrust_bearings: self.thrust_bearings,
            point_masses: self.point_masses,
            support_nodes: self.support_nodes,
        };
        rotor.validate()?;
        Ok(rotor)
    }
}

/// What makes a rotor inconsistent as a whole.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RotorError {
    /// The rotor has no shaft element.
    #[error("the rotor has no shaft elements")]
    NoElements,
    /// A node index beyond the last node.
    #[error("{what} node {node} is out of range (the rotor has nodes 0 to {last})")]
    NodeOutOfRange {
        /// `disk`, `bearing`, `support`, `unbalance`, `coupling`, `torsional support` or
        /// `thrust bearing`.
        what: &'static str,
        /// The node given.
        node: usize,
        /// The last node.
        last: usize,
    },
    /// A rigid support and a bearing on one node.
    #[error("node {node} has both a rigid support and a bearing; a bearing on a rigid support has no effect, remove one")]
    SupportAndBearing {
        /// The node.
        node: usize,
    },
    /// Two rigid supports on one node.
    #[error("node {node} has more than one rigid support")]
    DuplicateSupport {
        /// The node.
        node: usize,
    },
    /// A coupling at an end node, where there is no shaft on one side.
    #[error("a coupling joins two shafts: node {node} is an end of the train, put it at an interior node")]
    CouplingAtEnd {
        /// The node.
        node: usize,
    },
    /// Two couplings at one node.
    #[error("node {node} has more than one coupling")]
    DuplicateCoupling {
        /// The node.
        node: usize,
    },
    /// A bearing or support node refers to a support node that does not exist.
    #[error("{what} refers to support node {index}, but the rotor has {count} support node(s)")]
    UnknownSupportNode {
        /// `bearing at node N` or `support node NAME`.
        what: String,
        /// The index given.
        index: usize,
        /// The number of support nodes.
        count: usize,
    },
    /// A support node that no bearing and no other support node stands on.
    #[error("support node `{name}` is never connected: no bearing and no other support node stands on it (add support = \"{name}\" to a bearing, or remove it)")]
    SupportNodeUnused {
        /// Its name.
        name: String,
    },
    /// A support node carried by more than one bearing or support node.
    #[error("support node `{name}` carries more than one bearing or support node; each support node carries exactly one (give each bearing its own pedestal)")]
    SupportNodeShared {
        /// Its name.
        name: String,
    },
    /// A support node standing, through others, on itself.
    #[error("support node `{name}` stands on itself through its `support` chain")]
    SupportNodeCycle {
        /// Its name.
        name: String,
    },
    /// Two support nodes of one name.
    #[error("two support nodes are named `{name}`")]
    DuplicateSupportName {
        /// The name.
        name: String,
    },
    /// A point mass at a node that a rigid support holds.
    #[error("node {node} has a point mass and a rigid support; a mass on a rigid support has no effect, remove one")]
    PointMassOnSupport {
        /// The node.
        node: usize,
    },
    /// A torsional support at a coupling node (which half it holds is ambiguous) or two at one
    /// node.
    #[error("node {node} has a coupling or another torsional support; hold the twist at a neighbouring node")]
    TorsionalSupportConflict {
        /// The node.
        node: usize,
    },
}

impl Rotor {
    /// A rotor from its parts, checked for consistency.
    pub fn new(
        name: impl Into<String>,
        elements: Vec<ShaftElement>,
        disks: Vec<Disk>,
        bearings: Vec<Bearing>,
        supports: Vec<Support>,
        unbalances: Vec<Unbalance>,
    ) -> Result<Self, RotorError> {
        RotorParts {
            name: name.into(),
            description: None,
            elements,
            disks,
            bearings,
            supports,
            unbalances,
            couplings: Vec::new(),
            torsional_supports: Vec::new(),
            thrust_bearings: Vec::new(),
            point_masses: Vec::new(),
            support_nodes: Vec::new(),
        }
        .build()
    }

    /// The parts of the rotor, to edit and [`RotorParts::build`] again.
    pub fn into_parts(self) -> RotorParts {
        RotorParts {
            name: self.name,
            description: self.description,
            elements: self.elements,
            disks: self.disks,
            bearings: self.bearings,
            supports: self.supports,
            unbalances: self.unbalances,
            couplings: self.couplings,
            torsional_supports: self.torsional_supports,
            thrust_bearings: self.thrust_bearings,
            point_masses: self.point_masses,
            support_nodes: self.support_nodes,
        }
    }

    /// The same rotor with the free text `description`.
    pub fn with_description(mut self, description: Option<String>) -> Self {
        self.description = description;
        self
    }

    /// A short name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Free text.
    pub fn description(&self) -> Option<&str> {
        self.description.as_deref()
    }

    /// The shaft elements from the left end.
    pub fn elements(&self) -> &[ShaftElement] {
        &self.elements
    }

    /// Rigid disks.
    pub fn disks(&self) -> &[Disk] {
        &self.disks
    }

    /// Linear bearings.
    pub fn bearings(&self) -> &[Bearing] {
        &self.bearings
    }

    /// Rigid supports.
    pub fn supports(&self) -> &[Support] {
        &self.supports
    }

    /// Unbalances.
    pub fn unbalances(&self) -> &[Unbalance] {
        &self.unbalances
    }

    /// Flexible couplings in the train.
    pub fn couplings(&self) -> &[Coupling] {
        &self.couplings
    }

    /// Torsional restraints.
    pub fn torsional_supports(&self) -> &[TorsionalSupport] {
        &self.torsional_supports
    }

    /// Thrust bearings (axial restraints).
    pub fn thrust_bearings(&self) -> &[ThrustBearing] {
        &self.thrust_bearings
    }

    /// Point masses at shaft nodes.
    pub fn point_masses(&self) -> &[PointMass] {
        &self.point_masses
    }

    /// Support nodes (pedestals) that bearings stand on.
    pub fn support_nodes(&self) -> &[SupportNode] {
        &self.support_nodes
    }

    /// The support nodes under bearing `bearing` (an index in [`Self::bearings`]), from the
    /// one the bearing stands on down to the one on ground (empty for a bearing on ground).
    pub fn support_chain(&self, bearing: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut at = self.bearings[bearing].support;
        while let Some(s) = at {
            out.push(s);
            at = self.support_nodes[s].below;
        }
        out
    }

    /// Number of nodes (`elements + 1`).
    pub fn node_count(&self) -> usize {
        self.elements.len() + 1
    }

    /// Checks node indices and the combinations of parts at nodes (every construction path
    /// does).
    /// The first shaft element carrying a torque, and its torque [N m].
    pub fn torque_element(&self) -> Option<(usize, f64)> {
        self.elements
            .iter()
            .enumerate()
            .find(|(_, e)| e.torque != 0.0)
            .map(|(i, e)| (i, e.torque))
    }

    pub(crate) fn validate(&self) -> Result<(), RotorError> {
        if self.elements.is_empty() {
            return Err(RotorError::NoElements);
        }
        let last = self.elements.len();
        let check = |what, node| {
            if node > last {
                Err(RotorError::NodeOutOfRange { what, node, last })
            } else {
                Ok(())
            }
        };
        self.disks.iter().try_for_each(|d| check("disk", d.node))?;
        self.bearings
            .iter()
            .try_for_each(|b| check("bearing", b.node))?;
        self.supports
            .iter()
            .try_for_each(|s| check("support", s.node))?;
        self.unbalances
            .iter()
            .try_for_each(|u| check("unbalance", u.node))?;
        self.couplings
            .iter()
            .try_for_each(|c| check("coupling", c.node))?;
        self.torsional_supports
            .iter()
            .try_for_each(|s| check("torsional support", s.node))?;
        self.thrust_bearings
            .iter()
            .try_for_each(|s| check("thrust bearing", s.node))?;
        for (i, c) in self.couplings.iter().enumerate() {
            if c.node == 0 || c.node == last {
                return Err(RotorError::CouplingAtEnd { node: c.node });
            }
            if self.couplings[..i].iter().any(|d| d.node == c.node) {
                return Err(RotorError::DuplicateCoupling { node: c.node });
            }
        }
        for (i, s) in self.torsional_supports.iter().enumerate() {
            if self.couplings.iter().any(|c| c.node == s.node)
                || self.torsional_supports[..i]
                    .iter()
                    .any(|t| t.node == s.node)
            {
                return Err(RotorError::TorsionalSupportConflict { node: s.node });
            }
        }
        self.point_masses
            .iter()
            .try_for_each(|p| check("point mass", p.node))?;
        self.validate_support_nodes()?;
        for (i, s) in self.supports.iter().enumerate() {
            if self.point_masses.iter().any(|p| p.node == s.node) {
                return Err(RotorError::PointMassOnSupport { node: s.node });
            }
            if self.supports[..i].iter().any(|t| t.node == s.node) {
                return Err(RotorError::DuplicateSupport { node: s.node });
            }
            if self.bearings.iter().any(|b| b.node == s.node) {
                return Err(RotorError::SupportAndBearing { node: s.node });
            }
        }
        Ok(())
    }

    /// Every support node is carried by exactly one bearing or support node, names are
    /// unique, indices exist and no chain loops.
    fn validate_support_nodes(&self) -> Result<(), RotorError> {
        let count = self.support_nodes.len();
        let mut carried = vec![0usize; count];
        let refs = self
            .bearings
            .iter()
            .map(|b| (format!("bearing at node {}", b.node), b.support))
            .chain(
                self.support_nodes
                    .iter()
                    .map(|s| (format!("support node {}", s.name), s.below)),
            );
        for (what, to) in refs {
            if let Some(index) = to {
                if index >= count {
                    return Err(RotorError::UnknownSupportNode { what, index, count });
                }
                carried[index] += 1;
            }
        }
        for (i, s) in self.support_nodes.iter().enumerate() {
            if self.support_nodes[..i].iter().any(|t| t.name == s.name) {
                return Err(RotorError::DuplicateSupportName {
                    name: s.name.clone(),
                });
            }
            // A chain longer than the number of support nodes loops.
            let mut at = s.below;
            for _ in 0..=count {
                match at {
                    Some(j) if j == i => {
                        return Err(RotorError::SupportNodeCycle {
                            name: s.name.clone(),
                        })
                    }
                    Some(j) => at = self.support_nodes[j].below,
                    None => break,
                }
            }
        }
        for (s, &n) in self.support_nodes.iter().zip(&carried) {
            if n == 0 {
                return Err(RotorError::SupportNodeUnused {
                    name: s.name.clone(),
                });
            }
            if n > 1 {
                return Err(RotorError::SupportNodeShared {
                    name: s.name.clone(),
                });
            }
        }
        Ok(())
    }

    /// Whether bearing `b` of this rotor, with the support nodes under it, keeps the 4x4
    /// complex form at every speed.
    pub fn bearing_is_isotropic(&self, b: &Bearing) -> bool {
        let mut at = b.support;
        let mut iso = b.is_isotropic();
        while let (true, Some(s)) = (iso, at) {
            let Some(node) = self.support_nodes.get(s) else {
                break;
            };
            iso = node.is_isotropic();
            at = node.below;
        }
        iso
    }

    /// Whether every bearing (with its support nodes) and every point mass keeps the 4x4
    /// complex form at every speed.
    pub fn is_isotropic(&self) -> bool {
        self.bearings.iter().all(|b| self.bearing_is_isotropic(b))
            && self.point_masses.iter().all(|p| p.is_isotropic())
    }

    /// Whether the rotor is conservative at spin `spin` [rad/s]: no bearing damping at all
    /// there, every bearing stiffness symmetric (`kxy = kyx`) and positive semi-definite
    /// (`kxx, kyy >= 0`, `kxx kyy >= kxy^2`), every bearing mass symmetric and positive
    /// semi-definite. The shaft and disks have no damping, so the
    /// whirl is then a conservative gyroscopic system with real eigenvalues.
    pub fn is_conservative_at(&self, spin: f64) -> bool {
        if !self
            .bearings
            .iter()
            .all(|b| b.has_symmetric_positive_mass())
        {
            return false;
        }
        let laws = self
            .bearings
            .iter()
            .map(|b| &b.law)
            .chain(self.support_nodes.iter().map(|s| &s.law));
        laws.into_iter().all(|law| {
            let c = law.at(spin);
            c.cxx == 0.0
                && c.cxy == 0.0
                && c.cyx == 0.0
                && c.cyy == 0.0
                && c.kxy == c.kyx
                && c.kxx >= 0.0
                && c.kyy >= 0.0
                && c.kxx * c.kyy >= c.kxy * c.kxy
        })
    }

    /// The same rotor with every element switched to `theory`.
    pub fn with_theory(&self, theory: BeamTheory) -> Rotor {
        let mut r = self.clone();
        for e in &mut r.elements {
            e.theory = theory;
        }
        r
    }

    /// Axial position of every node \[m\], from the left end.
    pub fn node_positions(&self) -> Vec<f64> {
        let mut s = Vec::with_capacity(self.node_count());
        let mut x = 0.0;
        s.push(x);
        for e in &self.elements {
            x += e.length;
            s.push(x);
        }
        s
    }
}
