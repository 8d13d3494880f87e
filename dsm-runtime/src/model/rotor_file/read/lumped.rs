//! Reading `[[point_mass]]` and `[[support_node]]` tables and the `support = "NAME"` links of
//! bearings and support nodes.

use super::{Num, Reader, Result, Table};
use crate::model::rotor_file::tree::Node;
use crate::model::{PointMass, Rotor, RotorError, SupportNode};

const POINT_MASS_KEYS: &[&str] = &["node", "mass", "mass_x", "mass_y"];
const SUPPORT_NODE_KEYS: &[&str] = &[
    "name",
    "mass",
    "mass_x",
    "mass_y",
    "support",
    "speeds",
    "interpolation",
    "extrapolation",
    "kxx",
    "kxy",
    "kyx",
    "kyy",
    "cxx",
    "cxy",
    "cyx",
    "cyy",
];

/// The key and value of each table's `node`.
pub(super) type NodeKeys<'n> = Vec<(String, &'n Node)>;

/// Where each support node and its `support` key are in the file.
pub(super) struct SupportKeys<'n> {
    name: String,
    name_key: String,
    name_node: &'n Node,
    below: Option<(String, &'n Node)>,
}

/// Where the links were written, to name the key of a [`RotorError`] about them.
pub(super) struct Links<'a, 'n> {
    pub(super) bearings: &'a [Option<(String, &'n Node)>],
    pub(super) support_nodes: &'a [SupportKeys<'n>],
    pub(super) point_masses: &'a [(String, &'n Node)],
}

impl<'n> Links<'_, 'n> {
    /// The key and value an error about support nodes or point masses is about.
    pub(super) fn locate(&self, rotor: &Rotor, err: &RotorError) -> (String, Option<&'n Node>) {
        let by_name = |name: &str| self.support_nodes.iter().position(|s| s.name == name);
        let name_of = |i: Option<usize>| match i.and_then(|i| self.support_nodes.get(i)) {
            Some(s) => (s.name_key.clone(), Some(s.name_node)),
            None => ("support_node".to_string(), None),
        };
        match err {
            RotorError::SupportNodeUnused { name } => name_of(by_name(name)),
            RotorError::DuplicateSupportName { name } => {
                let second = self
                    .support_nodes
                    .iter()
                    .enumerate()
                    .filter(|(_, s)| &s.name == name)
                    .nth(1)
                    .map(|(i, _)| i);
                name_of(second)
            }
            RotorError::SupportNodeCycle { name } => {
                match by_name(name).and_then(|i| self.support_nodes[i].below.as_ref()) {
                    Some((k, n)) => (k.clone(), Some(*n)),
                    None => name_of(by_name(name)),
                }
            }
            RotorError::SupportNodeShared { name } => {
                // The second `support` key naming it.
                let target = by_name(name);
                let mut seen = 0;
                let keys = self.bearings.iter().flatten().map(|(k, n)| (k, *n)).chain(
                    self.support_nodes
                        .iter()
                        .filter_map(|s| s.below.as_ref().map(|(k, n)| (k, *n))),
                );
                let values: Vec<Option<usize>> = rotor
                    .bearings
                    .iter()
                    .filter_map(|b| b.support.map(Some))
                    .chain(rotor.support_nodes.iter().filter_map(|s| s.below.map(Some)))
                    .collect();
                for ((k, n), v) in keys.zip(values) {
                    if v == target {
                        seen += 1;
                        if seen == 2 {
                            return (k.clone(), Some(n));
                        }
                    }
                }
                name_of(target)
            }
            RotorError::PointMassOnSupport { node } => {
                let i = rotor.point_masses.iter().position(|p| p.node == *node);
                match i.and_then(|i| self.point_masses.get(i)) {
                    Some((k, n)) => (k.clone(), Some(*n)),
                    None => ("point_mass".to_string(), None),
                }
            }
            _ => ("support_node".to_string(), None),
        }
    }
}

impl<'a> Reader<'a> {
    /// `mass` [kg] for both directions, or `mass_x` and `mass_y`; each finite and positive.
    fn masses(&self, t: &Table) -> Result<(f64, f64)> {
        let mass = self.number(t, "mass")?;
        let mx = self.number(t, "mass_x")?;
        let my = self.number(t, "mass_y")?;
        let positive = |n: &Num| {
            if !n.value.is_finite() {
                Err(self.cx.invalid(&n.key, n.node, "must be a finite number"))
            } else if n.value <= 0.0 {
                Err(self.cx.invalid(&n.key, n.node, "must be positive"))
            } else {
                Ok(n.value)
            }
        };
        match (&mass, &mx, &my) {
            (Some(m), None, None) => positive(m).map(|v| (v, v)),
            (None, Some(x), Some(y)) => Ok((positive(x)?, positive(y)?)),
            (Some(_), Some(n), _) | (Some(_), None, Some(n)) => Err(self.cx.invalid(
                &n.key,
                n.node,
                "give either mass (both directions) or mass_x and mass_y, not both",
            )),
            (None, Some(_), None) => Err(t.missing(self.cx, "mass_y", "mass in y [kg]")),
            (None, None, Some(_)) => Err(t.missing(self.cx, "mass_x", "mass in x [kg]")),
            (None, None, None) => Err(t.missing(
                self.cx,
                "mass",
                "mass [kg] (or mass_x and mass_y if they differ)",
            )),
        }
    }

    pub(super) fn point_masses<'n>(
        &self,
        root: &Table<'n>,
    ) -> Result<(Vec<PointMass>, NodeKeys<'n>)> {
        let mut out = Vec::new();
        let mut nodes = Vec::new();
        for t in self.array_of_tables(root, "point_mass", POINT_MASS_KEYS)? {
            let (node, at) = self.node_index(&t)?;
            let (mx, my) = self.masses(&t)?;
            out.push(PointMass {
                node,
                mass_x: mx,
                mass_y: my,
            });
            nodes.push((t.key("node"), at));
        }
        Ok((out, nodes))
    }

    /// The support nodes, their `support` links resolved by name.
    pub(super) fn support_nodes<'n>(
        &self,
        root: &Table<'n>,
    ) -> Result<(Vec<SupportNode>, Vec<SupportKeys<'n>>)> {
        let tables = self.array_of_tables(root, "support_node", SUPPORT_NODE_KEYS)?;
        let mut keys = Vec::new();
        for t in &tables {
            let (name, node) =
                self.required_string(t, "name", "the name bearings refer to it by")?;
            keys.push(SupportKeys {
                name: name.to_string(),
                name_key: t.key("name"),
                name_node: node,
                below: None,
            });
        }
        let mut out = Vec::new();
        for (i, t) in tables.iter().enumerate() {
            let (mx, my) = self.masses(t)?;
            let law = self.bearing_at(t, 0)?.law;
            let mut s = SupportNode {
                name: keys[i].name.clone(),
                mass_x: mx,
                mass_y: my,
                law,
                below: None,
            };
            if let Some((j, node)) = self.support_link(t, &keys)? {
                s.below = Some(j);
                keys[i].below = Some((t.key("support"), node));
            }
            out.push(s);
        }
        Ok((out, keys))
    }

    /// The support node a table's `support = "NAME"` names, if the key is there.
    pub(super) fn support_link<'n>(
        &self,
        t: &Table<'n>,
        keys: &[SupportKeys],
    ) -> Result<Option<(usize, &'n Node)>> {
        let Some((name, node)) = self.string(t, "support")? else {
            return Ok(None);
        };
        match keys.iter().position(|k| k.name == name) {
            Some(j) => Ok(Some((j, node))),
            None => {
                let names: Vec<String> = keys.iter().map(|k| format!("{:?}", k.name)).collect();
                Err(self.cx.unknown_name(
                    &t.key("support"),
                    node,
                    "support node",
                    if names.is_empty() {
                        "the name of a [[support_node]]; the file has none".to_string()
                    } else {
                        names.join(", ")
                    },
                ))
            }
        }
    }
}
