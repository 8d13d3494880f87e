//! Reading a rotor file: schema checks on the spanned tree, then the model constructors.

use super::tree::{self, Key, Node, Value};
use super::RotorFileError;
use lumped::Links;

mod lumped;
use crate::model::{
    BeamTheory, Bearing, BearingCoefficients, BearingLaw, BearingMass, BearingMassLaw, Coupling,
    Disk, Extrapolation, Interpolation, InvalidValue, JournalLoad, Material, Rotor, RotorError,
    ShaftElement, ShortJournal, Support, SupportKind, ThrustBearing, TorsionalSupport, Unbalance,
};

type Result<T> = std::result::Result<T, RotorFileError>;

const ROOT_KEYS: &[&str] = &[
    "name",
    "description",
    "beam",
    "materials",
    "shaft",
    "disk",
    "bearing",
    "support",
    "unbalance",
    "coupling",
    "torsional_support",
    "thrust",
    "point_mass",
    "support_node",
];
const MATERIAL_KEYS: &[&str] = &["E", "rho", "nu", "G"];
const SHAFT_KEYS: &[&str] = &[
    "length",
    "od",
    "id",
    "material",
    "kappa",
    "beam",
    "axial_force",
    "torque",
];
const DISK_KEYS: &[&str] = &["node", "mass", "Jd", "Ip"];
const BEARING_KEYS: &[&str] = &[
    "node",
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
    "support",
    "mxx",
    "mxy",
    "myx",
    "myy",
    "model",
    "diameter",
    "length",
    "clearance",
    "viscosity",
    "load",
];
/// The keys of a bearing model (`model = "short-journal"`).
const JOURNAL_KEYS: &[&str] = &["diameter", "length", "clearance", "viscosity", "load"];
/// Standard gravity for the weight a journal bearing carries when its load is not given
/// [m/s^2] (the rotor's weight acts in -y).
const GRAVITY: f64 = 9.81;
const SUPPORT_KEYS: &[&str] = &["node", "kind"];
const UNBALANCE_KEYS: &[&str] = &["node", "me", "phase"];
const COUPLING_KEYS: &[&str] = &[
    "node",
    "stiffness",
    "damping",
    "ip_left",
    "ip_right",
    "mass_left",
    "mass_right",
];
const TORSIONAL_SUPPORT_KEYS: &[&str] = &["node", "stiffness", "damping"];
const THRUST_KEYS: &[&str] = &["node", "stiffness", "damping"];
const BEAM_NAMES: &str = "euler-bernoulli, shear, rayleigh or timoshenko";

/// Reads the rotor in `text`; `file` names it in errors.
pub(super) fn read(text: &str, file: &str) -> Result<Rotor> {
    let cx = Cx { text, file };
    let root = tree::parse(text).map_err(|e| RotorFileError::Syntax {
        file: file.to_string(),
        line: e.span().map_or(1, |s| cx.line_at(s.start)),
        message: e
            .message()
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .collect::<Vec<_>>()
            .join("; "),
    })?;
    Reader { cx: &cx }.rotor(&root)
}

/// The source text and its name, for locating and quoting what is wrong.
struct Cx<'a> {
    text: &'a str,
    file: &'a str,
}

impl Cx<'_> {
    fn line_at(&self, offset: usize) -> usize {
        let end = offset.min(self.text.len());
        1 + self.text.as_bytes()[..end]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
    }

    fn line(&self, node: &Node) -> usize {
        start_of(node).map_or(1, |s| self.line_at(s))
    }

    /// The value as the user wrote it, on one line and cut to a readable length.
    fn shown(&self, node: &Node) -> String {
        let raw = node.span.as_ref().and_then(|s| self.text.get(s.clone()));
        let raw = match raw {
            Some(r) if !matches!(node.value, Value::Table(_)) => one_line(r),
            _ => render(&node.value),
        };
        const MAX: usize = 60;
        if raw.chars().count() > MAX {
            format!("{}...", raw.chars().take(MAX).collect::<String>())
        } else {
            raw
        }
    }

    fn wrong_type(&self, key: &str, node: &Node, expected: &'static str) -> RotorFileError {
        RotorFileError::WrongType {
            file: self.file.to_string(),
            line: self.line(node),
            key: key.to_string(),
            value: self.shown(node),
            expected,
            found: node.value.kind(),
        }
    }

    fn invalid(&self, key: &str, node: &Node, reason: impl Into<String>) -> RotorFileError {
        RotorFileError::Invalid {
            file: self.file.to_string(),
            line: self.line(node),
            key: key.to_string(),
            value: self.shown(node),
            reason: reason.into(),
        }
    }

    fn unknown_name(
        &self,
        key: &str,
        node: &Node,
        what: &'static str,
        expected: String,
    ) -> RotorFileError {
        RotorFileError::UnknownName {
            file: self.file.to_string(),
            line: self.line(node),
            key: key.to_string(),
            value: self.shown(node),
            what,
            expected,
        }
    }

    fn rotor_error(&self, key: &str, node: Option<&Node>, source: RotorError) -> RotorFileError {
        RotorFileError::Rotor {
            file: self.file.to_string(),
            line: node.map_or(1, |n| self.line(n)),
            key: key.to_string(),
            value: node.map(|n| self.shown(n)),
            source,
        }
    }
}

/// Where a node starts; implicit tables have no span of their own, so their first key stands in.
fn start_of(node: &Node) -> Option<usize> {
    if let Some(s) = &node.span {
        return Some(s.start);
    }
    match &node.value {
        Value::Table(t) => t
            .first()
            .and_then(|(k, v)| k.span.as_ref().map(|s| s.start).or_else(|| start_of(v))),
        Value::Array(a) => a.first().and_then(start_of),
        _ => None,
    }
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn render(v: &Value) -> String {
    match v {
        Value::Str(s) => format!("{s:?}"),
        Value::Int(i) => i.to_string(),
        Value::Float(f) => f.to_string(),
        Value::Bool(b) => b.to_string(),
        Value::Datetime(d) => d.clone(),
        Value::Array(_) => "[...]".to_string(),
        Value::Table(_) => "{...}".to_string(),
    }
}

/// A key as it would be written in a dotted path: bare if it can be, quoted otherwise.
fn segment(name: &str) -> String {
    let bare = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if bare {
        name.to_string()
    } else {
        format!("{name:?}")
    }
}

fn as_number(node: &Node) -> Option<f64> {
    match node.value {
        Value::Int(i) => Some(i as f64),
        Value::Float(f) => Some(f),
        _ => None,
    }
}

/// A number read from the file, with where it came from.
struct Num<'a> {
    /// The key as the model's [`InvalidValue::field`] spells it.
    name: &'static str,
    key: String,
    node: &'a Node,
    value: f64,
}

/// One table of the file, checked for unknown keys.
struct Table<'a> {
    path: String,
    node: &'a Node,
    entries: &'a [(Key, Node)],
}

impl<'a> Table<'a> {
    fn key(&self, name: &str) -> String {
        if self.path.is_empty() {
            segment(name)
        } else {
            format!("{}.{}", self.path, segment(name))
        }
    }

    fn get(&self, name: &str) -> Option<&'a Node> {
        self.entries
            .iter()
            .find(|(k, _)| k.name == name)
            .map(|(_, v)| v)
    }

    fn missing(&self, cx: &Cx, name: &str, meaning: &'static str) -> RotorFileError {
        RotorFileError::MissingKey {
            file: cx.file.to_string(),
            line: cx.line(self.node),
            table: if self.path.is_empty() {
                "top level".to_string()
            } else {
                self.path.clone()
            },
            key: name.to_string(),
            meaning,
        }
    }
}

struct Reader<'a> {
    cx: &'a Cx<'a>,
}

impl<'a> Reader<'a> {
    fn table<'n>(
        &self,
        path: String,
        node: &'n Node,
        allowed: &[&str],
        expected: &'static str,
    ) -> Result<Table<'n>> {
        let Value::Table(entries) = &node.value else {
            return Err(self.cx.wrong_type(&path, node, expected));
        };
        let table = Table {
            path,
            node,
            entries,
        };
        for (k, v) in entries {
            if !allowed.contains(&k.name.as_str()) {
                let line = k
                    .span
                    .as_ref()
                    .map_or_else(|| self.cx.line(v), |s| self.cx.line_at(s.start));
                return Err(RotorFileError::UnknownKey {
                    file: self.cx.file.to_string(),
                    line,
                    key: table.key(&k.name),
                    value: self.cx.shown(v),
                    expected: match nearest(&k.name, allowed) {
                        Some(near) => format!("{}; did you mean `{near}`?", allowed.join(", ")),
                        None => allowed.join(", "),
                    },
                });
            }
        }
        Ok(table)
    }

    /// The tables of an array of tables such as `[[shaft]]`.
    fn array_of_tables<'n>(
        &self,
        parent: &Table<'n>,
        name: &str,
        allowed: &[&str],
    ) -> Result<Vec<Table<'n>>> {
        let Some(node) = parent.get(name) else {
            return Ok(Vec::new());
        };
        let expected = match name {
            "shaft" => "an array of tables ([[shaft]])",
            "disk" => "an array of tables ([[disk]])",
            "bearing" => "an array of tables ([[bearing]])",
            "support" => "an array of tables ([[support]])",
            "coupling" => "an array of tables ([[coupling]])",
            "torsional_support" => "an array of tables ([[torsional_support]])",
            "thrust" => "an array of tables ([[thrust]])",
            "point_mass" => "an array of tables ([[point_mass]])",
            "support_node" => "an array of tables ([[support_node]])",
            _ => "an array of tables ([[unbalance]])",
        };
        let Value::Array(items) = &node.value else {
            return Err(self.cx.wrong_type(&parent.key(name), node, expected));
        };
        items
            .iter()
            .enumerate()
            .map(|(i, item)| self.table(format!("{name}[{i}]"), item, allowed, "a table"))
            .collect()
    }

    fn number<'n>(&self, t: &Table<'n>, name: &'static str) -> Result<Option<Num<'n>>> {
        let Some(node) = t.get(name) else {
            return Ok(None);
        };
        let key = t.key(name);
        let value = as_number(node).ok_or_else(|| self.cx.wrong_type(&key, node, "a number"))?;
        Ok(Some(Num {
            name,
            key,
            node,
            value,
        }))
    }

    fn required_number<'n>(
        &self,
        t: &Table<'n>,
        name: &'static str,
        meaning: &'static str,
    ) -> Result<Num<'n>> {
        self.number(t, name)?
            .ok_or_else(|| t.missing(self.cx, name, meaning))
    }

    fn string<'n>(&self, t: &Table<'n>, name: &str) -> Result<Option<(&'n str, &'n Node)>> {
        let Some(node) = t.get(name) else {
            return Ok(None);
        };
        match &node.value {
            Value::Str(s) => Ok(Some((s.as_str(), node))),
            _ => Err(self.cx.wrong_type(&t.key(name), node, "a string")),
        }
    }

    fn required_string<'n>(
        &self,
        t: &Table<'n>,
        name: &str,
        meaning: &'static str,
    ) -> Result<(&'n str, &'n Node)> {
        self.string(t, name)?
            .ok_or_else(|| t.missing(self.cx, name, meaning))
    }

    /// A node index: an integer from 0 (its upper bound is checked with the whole rotor).
    fn node_index<'n>(&self, t: &Table<'n>) -> Result<(usize, &'n Node)> {
        let node = t
            .get("node")
            .ok_or_else(|| t.missing(self.cx, "node", "node index, 0 = left end"))?;
        let key = t.key("node");
        match node.value {
            Value::Int(i) => usize::try_from(i).map(|n| (n, node)).map_err(|_| {
                self.cx
                    .invalid(&key, node, "a node index must not be negative")
            }),
            _ => Err(self.cx.wrong_type(&key, node, "an integer (a node index)")),
        }
    }

    /// Maps a model constructor's complaint to the key it is about.
    fn model_error(&self, t: &Table, err: InvalidValue, nums: &[&Num]) -> RotorFileError {
        match nums.iter().find(|n| n.name == err.field) {
            Some(n) => self.cx.invalid(&n.key, n.node, err.reason),
            // A defaulted value cannot be out of range on its own, but say so if it is.
            None => RotorFileError::Invalid {
                file: self.cx.file.to_string(),
                line: self.cx.line(t.node),
                key: t.key(err.field),
                value: err.value.to_string(),
                reason: err.reason.to_string(),
            },
        }
    }

    fn beam(&self, t: &Table) -> Result<Option<BeamTheory>> {
        let Some((s, node)) = self.string(t, "beam")? else {
            return Ok(None);
        };
        s.parse().map(Some).map_err(|_| {
            self.cx
                .unknown_name(&t.key("beam"), node, "beam theory", BEAM_NAMES.to_string())
        })
    }

    fn rotor(&self, root_node: &Node) -> Result<Rotor> {
        let root = self.table(String::new(), root_node, ROOT_KEYS, "a table")?;
        let (name, _) = self.required_string(&root, "name", "a short name for the rotor")?;
        let description = self
            .string(&root, "description")?
            .map(|(s, _)| s.to_string());
        let theory = self.beam(&root)?.unwrap_or_default();
        let materials = self.materials(&root)?;

        let mut elements = Vec::new();
        for t in self.array_of_tables(&root, "shaft", SHAFT_KEYS)? {
            elements.push(self.shaft(&t, &materials, theory)?);
        }
        let mut disks = Vec::new();
        let mut disk_nodes = Vec::new();
        for t in self.array_of_tables(&root, "disk", DISK_KEYS)? {
            let (node, at) = self.node_index(&t)?;
            let mass = self.required_number(&t, "mass", "mass [kg]")?;
            let jd = self.required_number(&t, "Jd", "diametral mass moment of inertia [kg m^2]")?;
            let ip = self.required_number(&t, "Ip", "polar mass moment of inertia [kg m^2]")?;
            let d = Disk::new(node, mass.value, jd.value, ip.value)
                .map_err(|e| self.model_error(&t, e, &[&mass, &jd, &ip]))?;
            disks.push(d);
            disk_nodes.push((t.key("node"), at));
        }
        let (support_nodes_list, support_keys) = self.support_nodes(&root)?;
        let mut bearings = Vec::new();
        let mut bearing_nodes = Vec::new();
        let mut bearing_support_keys = Vec::new();
        let mut weighed_journals = Vec::new();
        for (i, t) in self
            .array_of_tables(&root, "bearing", BEARING_KEYS)?
            .into_iter()
            .enumerate()
        {
            let (b, at) = match t.get("model") {
                Some(_) => self.journal_bearing(&t)?,
                None => self.bearing(&t)?,
            };
            let mut b = self.bearing_mass(&t, b)?;
            if let BearingLaw::ShortJournal(j) = &b.law {
                if j.load_source == JournalLoad::RigidSupportReaction {
                    weighed_journals.push((i, t.get("model").unwrap_or(t.node)));
                }
            }
            if let Some(link) = self.support_link(&t, &support_keys)? {
                b.support = Some(link.0);
                bearing_support_keys.push(Some((t.key("support"), link.1)));
            } else {
                bearing_support_keys.push(None);
            }
            bearings.push(b);
            bearing_nodes.push((t.key("node"), at));
        }
        let (point_masses, point_mass_nodes) = self.point_masses(&root)?;
        let mut supports = Vec::new();
        let mut support_nodes = Vec::new();
        for t in self.array_of_tables(&root, "support", SUPPORT_KEYS)? {
            let (node, at) = self.node_index(&t)?;
            let (kind, kind_node) = self.required_string(&t, "kind", "pinned or clamped")?;
            let kind = match kind {
                "pinned" => SupportKind::Pinned,
                "clamped" => SupportKind::Clamped,
                _ => {
                    return Err(self.cx.unknown_name(
                        &t.key("kind"),
                        kind_node,
                        "support kind",
                        "pinned or clamped".to_string(),
                    ))
                }
            };
            supports.push(Support { node, kind });
            support_nodes.push((t.key("node"), at));
        }
        let mut unbalances = Vec::new();
        let mut unbalance_nodes = Vec::new();
        for t in self.array_of_tables(&root, "unbalance", UNBALANCE_KEYS)? {
            let (node, at) = self.node_index(&t)?;
            let me = self.required_number(&t, "me", "mass times eccentricity [kg m]")?;
            let phase = self.number(&t, "phase")?;
            let u = Unbalance::new(node, me.value, phase.as_ref().map_or(0.0, |p| p.value));
            let nums: Vec<&Num> = std::iter::once(&me).chain(phase.as_ref()).collect();
            unbalances.push(u.map_err(|e| self.model_error(&t, e, &nums))?);
            unbalance_nodes.push((t.key("node"), at));
        }
        let mut couplings = Vec::new();
        let mut coupling_nodes = Vec::new();
        for t in self.array_of_tables(&root, "coupling", COUPLING_KEYS)? {
            let (node, at) = self.node_index(&t)?;
            let k = self.required_number(&t, "stiffness", "torsional stiffness [N m/rad]")?;
            let opt = [
                self.number(&t, "damping")?,
                self.number(&t, "ip_left")?,
                self.number(&t, "ip_right")?,
                self.number(&t, "mass_left")?,
                self.number(&t, "mass_right")?,
            ];
            let v = |i: usize| opt[i].as_ref().map_or(0.0, |n| n.value);
            let c = Coupling::new(node, k.value, v(0), [v(1), v(2)], [v(3), v(4)]);
            let nums: Vec<&Num> = std::iter::once(&k).chain(opt.iter().flatten()).collect();
            couplings.push(c.map_err(|e| self.model_error(&t, e, &nums))?);
            coupling_nodes.push((t.key("node"), at));
        }
        let mut torsional_supports = Vec::new();
        let mut torsional_nodes = Vec::new();
        for t in self.array_of_tables(&root, "torsional_support", TORSIONAL_SUPPORT_KEYS)? {
            let (node, at) = self.node_index(&t)?;
            let k = self.number(&t, "stiffness")?;
            let c = self.number(&t, "damping")?;
            let s = TorsionalSupport::new(node, k.as_ref().map(|n| n.value))
                .and_then(|s| s.with_damping(c.as_ref().map_or(0.0, |n| n.value)));
            let nums: Vec<&Num> = k.iter().chain(c.iter()).collect();
            torsional_supports.push(s.map_err(|e| self.model_error(&t, e, &nums))?);
            torsional_nodes.push((t.key("node"), at));
        }
        let mut thrust_bearings = Vec::new();
        let mut thrust_nodes = Vec::new();
        for t in self.array_of_tables(&root, "thrust", THRUST_KEYS)? {
            let (node, at) = self.node_index(&t)?;
            let k = self.number(&t, "stiffness")?;
            let c = self.number(&t, "damping")?;
            let b = ThrustBearing::new(
                node,
                k.as_ref().map(|n| n.value),
                c.as_ref().map_or(0.0, |n| n.value),
            );
            let nums: Vec<&Num> = k.iter().chain(c.iter()).collect();
            thrust_bearings.push(b.map_err(|e| self.model_error(&t, e, &nums))?);
            thrust_nodes.push((t.key("node"), at));
        }

        let rotor = Rotor {
            name: name.to_string(),
            description,
            elements,
            disks,
            bearings,
            supports,
            unbalances,
            couplings,
            torsional_supports,
            thrust_bearings,
            point_masses,
            support_nodes: support_nodes_list,
        };
        let links = Links {
            bearings: &bearing_support_keys,
            support_nodes: &support_keys,
            point_masses: &point_mass_nodes,
        };
        rotor.validate().map_err(|err| {
            let (key, at) = match &err {
                RotorError::NoElements => ("shaft".to_string(), root.get("shaft")),
                RotorError::NodeOutOfRange { what, node, .. } => {
                    let list = match *what {
                        "disk" => &disk_nodes,
                        "bearing" => &bearing_nodes,
                        "support" => &support_nodes,
                        "coupling" => &coupling_nodes,
                        "torsional support" => &torsional_nodes,
                        "thrust bearing" => &thrust_nodes,
                        "point mass" => &point_mass_nodes,
                        _ => &unbalance_nodes,
                    };
                    let nodes: Vec<usize> = match *what {
                        "disk" => rotor.disks.iter().map(|d| d.node).collect(),
                        "bearing" => rotor.bearings.iter().map(|b| b.node).collect(),
                        "support" => rotor.supports.iter().map(|s| s.node).collect(),
                        "coupling" => rotor.couplings.iter().map(|c| c.node).collect(),
                        "torsional support" => {
                            rotor.torsional_supports.iter().map(|s| s.node).collect()
                        }
                        "thrust bearing" => rotor.thrust_bearings.iter().map(|s| s.node).collect(),
                        "point mass" => rotor.point_masses.iter().map(|p| p.node).collect(),
                        _ => rotor.unbalances.iter().map(|u| u.node).collect(),
                    };
                    pick(list, nodes.iter().position(|n| n == node))
                }
                RotorError::DuplicateSupport { node } => {
                    let nodes: Vec<usize> = rotor.supports.iter().map(|s| s.node).collect();
                    let second =
                        (0..nodes.len()).find(|&j| nodes[j] == *node && nodes[..j].contains(node));
                    pick(&support_nodes, second)
                }
                RotorError::SupportAndBearing { node } => pick(
                    &support_nodes,
                    rotor.supports.iter().position(|s| s.node == *node),
                ),
                RotorError::CouplingAtEnd { node } => pick(
                    &coupling_nodes,
                    rotor.couplings.iter().position(|c| c.node == *node),
                ),
                RotorError::DuplicateCoupling { node } => {
                    let nodes: Vec<usize> = rotor.couplings.iter().map(|c| c.node).collect();
                    let second =
                        (0..nodes.len()).find(|&j| nodes[j] == *node && nodes[..j].contains(node));
                    pick(&coupling_nodes, second)
                }
                RotorError::TorsionalSupportConflict { node } => {
                    let nodes: Vec<usize> =
                        rotor.torsional_supports.iter().map(|s| s.node).collect();
                    let at_coupling = rotor.couplings.iter().any(|c| c.node == *node);
                    let j = (0..nodes.len())
                        .find(|&j| nodes[j] == *node && (at_coupling || nodes[..j].contains(node)));
                    pick(&torsional_nodes, j)
                }
                other => links.locate(&rotor, other),
            };
            self.cx.rotor_error(&key, at, err.clone())
        })?;
        let mut rotor = rotor;
        if let Some(&(first, model)) = weighed_journals.first() {
            let reactions = rotor.rigid_support_reactions(GRAVITY).ok_or_else(|| {
                self.cx.invalid(
                    &format!("bearing[{first}].model"),
                    model,
                    "no load given, and the rotor's weight has no rigid-support reactions (the bearings and supports do not hold it): give load = [N]",
                )
            })?;
            for &(i, _) in &weighed_journals {
                if let BearingLaw::ShortJournal(j) = &mut rotor.bearings[i].law {
                    j.load = [0.0, -reactions[i]];
                }
            }
        }
        Ok(rotor)
    }

    /// A bearing model: `model = "short-journal"` with its geometry and oil.
    fn journal_bearing<'n>(&self, t: &Table<'n>) -> Result<(Bearing, &'n Node)> {
        let (node, at) = self.node_index(t)?;
        let (model, model_node) = self.required_string(t, "model", "short-journal")?;
        if model != "short-journal" {
            return Err(self.cx.unknown_name(
                &t.key("model"),
                model_node,
                "bearing model",
                "short-journal".to_string(),
            ));
        }
        let given: Vec<&str> = BearingCoefficients::NAMES
            .iter()
            .copied()
            .chain(["speeds", "interpolation", "extrapolation"])
            .collect();
        if let Some(name) = given.iter().find(|n| t.get(n).is_some()) {
            return Err(self.cx.invalid(
                &t.key(name),
                t.get(name).unwrap_or(t.node),
                "a bearing model computes its stiffness and damping: remove it, or remove model",
            ));
        }
        let diameter = self.required_number(t, "diameter", "journal diameter [m]")?;
        let length = self.required_number(t, "length", "bearing length [m]")?;
        let clearance = self.required_number(t, "clearance", "radial clearance [m]")?;
        let viscosity = self.required_number(t, "viscosity", "oil dynamic viscosity [Pa s]")?;
        let load = self.number(t, "load")?;
        if let Some(l) = &load {
            if !(l.value.is_finite() && l.value > 0.0) {
                return Err(self.cx.invalid(
                    &l.key,
                    l.node,
                    "no eccentricity carries a load that is not positive: give the weight the bearing carries [N], which acts in -y (omit it to take the rotor's weight on rigid supports)",
                ));
            }
        }
        let (w, source) = match &load {
            Some(l) => (l.value, JournalLoad::Given),
            None => (0.0, JournalLoad::RigidSupportReaction),
        };
        let nums: Vec<&Num> = [&diameter, &length, &clearance, &viscosity]
            .into_iter()
            .chain(load.as_ref())
            .collect();
        let j = ShortJournal::new(
            diameter.value,
            length.value,
            clearance.value,
            viscosity.value,
            [0.0, -w],
            source,
        )
        .map_err(|e| self.model_error(t, e, &nums))?;
        Ok((Bearing::short_journal(node, j), at))
    }

    /// The mass coefficients `mxx, mxy, myx, myy` [kg] of a bearing: numbers, or arrays of
    /// one value per speed of its speed table.
    fn bearing_mass(&self, t: &Table, b: Bearing) -> Result<Bearing> {
        let names = BearingMass::NAMES;
        let present: Vec<&str> = names
            .iter()
            .copied()
            .filter(|n| t.get(n).is_some())
            .collect();
        let Some(&first) = present.first() else {
            return Ok(b);
        };
        let table_len = match &b.law {
            BearingLaw::Table { speeds, .. } => Some(speeds.len()),
            _ => None,
        };
        let mass = match table_len {
            None => {
                let mut m = [0.0; 4];
                let mut nums = Vec::new();
                for (i, name) in names.iter().enumerate() {
                    if let Some(n) = t.get(name) {
                        if matches!(n.value, Value::Array(_)) {
                            return Err(self.cx.invalid(
                                &t.key(name),
                                n,
                                "an array of values needs a speed table: add speeds = [...] [rad/s]",
                            ));
                        }
                    }
                    if let Some(num) = self.number(t, name)? {
                        m[i] = num.value;
                        nums.push(num);
                    }
                }
                let refs: Vec<&Num> = nums.iter().collect();
                return b
                    .with_mass(BearingMassLaw::Constant(BearingMass::from_array(m)))
                    .map_err(|e| self.model_error(t, e, &refs));
            }
            Some(n) => {
                let mut sets = vec![[0.0; 4]; n];
                for (i, name) in names.iter().enumerate() {
                    let Some(cn) = t.get(name) else { continue };
                    let key = t.key(name);
                    if as_number(cn).is_some() {
                        return Err(self.cx.invalid(
                            &key,
                            cn,
                            format!("a single value in a bearing with a speed table: give {n} values, one per speed"),
                        ));
                    }
                    let col = self.number_array(t, name, cn)?;
                    if col.len() != n {
                        return Err(self.cx.invalid(
                            &key,
                            cn,
                            format!("{} values, but speeds has {n}", col.len()),
                        ));
                    }
                    for (j, (v, item)) in col.iter().enumerate() {
                        if !v.is_finite() {
                            return Err(self.cx.invalid(
                                &format!("{key}[{j}]"),
                                item,
                                "must be a finite number",
                            ));
                        }
                        sets[j][i] = *v;
                    }
                }
                BearingMassLaw::Table(sets.into_iter().map(BearingMass::from_array).collect())
            }
        };
        b.with_mass(mass).map_err(|e| {
            let n = t.get(first).unwrap_or(t.node);
            self.cx.invalid(&t.key(first), n, e.reason)
        })
    }

    fn materials(&self, root: &Table) -> Result<Vec<(String, Material)>> {
        let Some(node) = root.get("materials") else {
            return Ok(Vec::new());
        };
        // Every key of `materials` is a material name, so only its type is checked here.
        let Value::Table(entries) = &node.value else {
            return Err(self.cx.wrong_type(
                "materials",
                node,
                "a table of materials ([materials.NAME])",
            ));
        };
        let mut out = Vec::new();
        for (k, v) in entries {
            let t = self.table(
                format!("materials.{}", segment(&k.name)),
                v,
                MATERIAL_KEYS,
                "a table ([materials.NAME])",
            )?;
            let e = self.required_number(&t, "E", "Young's modulus [Pa]")?;
            let rho = self.required_number(&t, "rho", "density [kg/m^3]")?;
            let nu = self.number(&t, "nu")?;
            let g = self.number(&t, "G")?;
            let m = match (&nu, &g) {
                (Some(nu), None) => Material::with_poisson(e.value, rho.value, nu.value)
                    .map_err(|err| self.model_error(&t, err, &[&e, &rho, nu]))?,
                (None, Some(g)) => Material::with_shear_modulus(e.value, rho.value, g.value)
                    .map_err(|err| self.model_error(&t, err, &[&e, &rho, g]))?,
                (Some(_), Some(g)) => {
                    return Err(self
                        .cx
                        .invalid(&g.key, g.node, "give either nu or G, not both"))
                }
                (None, None) => {
                    return Err(t.missing(
                        self.cx,
                        "nu",
                        "Poisson's ratio [-]; or give the shear modulus G [Pa]",
                    ))
                }
            };
            out.push((k.name.clone(), m));
        }
        Ok(out)
    }

    fn shaft(
        &self,
        t: &Table,
        materials: &[(String, Material)],
        theory: BeamTheory,
    ) -> Result<ShaftElement> {
        let length = self.required_number(t, "length", "element length [m]")?;
        let od = self.required_number(t, "od", "outer diameter [m]")?;
        let id = self.number(t, "id")?;
        let kappa = self.number(t, "kappa")?;
        let (mat_name, mat_node) =
            self.required_string(t, "material", "name of a [materials.NAME] table")?;
        let theory = self.beam(t)?.unwrap_or(theory);
        let material = materials
            .iter()
            .find(|(n, _)| n == mat_name)
            .map(|(_, m)| *m)
            .ok_or_else(|| {
                let known: Vec<String> = materials.iter().map(|(n, _)| segment(n)).collect();
                let expected = if known.is_empty() {
                    "a [materials.NAME] table; the file defines none".to_string()
                } else {
                    format!("one of: {}", known.join(", "))
                };
                self.cx
                    .unknown_name(&t.key("material"), mat_node, "material", expected)
            })?;
        let el = ShaftElement::new(
            length.value,
            od.value,
            id.as_ref().map_or(0.0, |n| n.value),
            material,
            kappa.as_ref().map(|n| n.value),
            theory,
        );
        let axial = self.number(t, "axial_force")?;
        let torque = self.number(t, "torque")?;
        let el = el.and_then(|e| match &torque {
            Some(n) => e.with_torque(n.value),
            None => Ok(e),
        });
        let nums: Vec<&Num> = [&length, &od]
            .into_iter()
            .chain(id.as_ref())
            .chain(kappa.as_ref())
            .chain(axial.as_ref())
            .chain(torque.as_ref())
            .collect();
        let el = el.map_err(|e| self.model_error(t, e, &nums))?;
        match &axial {
            Some(p) => el
                .with_axial_force(p.value)
                .map_err(|e| self.model_error(t, e, &nums)),
            None => Ok(el),
        }
    }

    fn bearing<'n>(&self, t: &Table<'n>) -> Result<(Bearing, &'n Node)> {
        let (node, at) = self.node_index(t)?;
        if let Some(name) = JOURNAL_KEYS.iter().find(|n| t.get(n).is_some()) {
            return Err(self.cx.invalid(
                &t.key(name),
                t.get(name).unwrap_or(t.node),
                "a key of a bearing model: add model = \"short-journal\"",
            ));
        }
        Ok((self.bearing_at(t, node)?, at))
    }

    /// The coefficients of a bearing-like table (a bearing, or a support node's connection),
    /// for node `node`.
    fn bearing_at(&self, t: &Table, node: usize) -> Result<Bearing> {
        let names = BearingCoefficients::NAMES;
        let Some(speeds_node) = t.get("speeds") else {
            for name in ["interpolation", "extrapolation"] {
                if let Some(n) = t.get(name) {
                    return Err(self.cx.invalid(
                        &t.key(name),
                        n,
                        "only a speed table is interpolated: add speeds = [...] [rad/s] or remove it",
                    ));
                }
            }
            let mut c = [0.0; 8];
            let mut nums = Vec::new();
            for (i, name) in names.iter().enumerate() {
                if let Some(n) = t.get(name) {
                    if matches!(n.value, Value::Array(_)) {
                        return Err(self.cx.invalid(
                            &t.key(name),
                            n,
                            "an array of values needs a speed table: add speeds = [...] [rad/s]",
                        ));
                    }
                }
                if let Some(num) = self.number(t, name)? {
                    c[i] = num.value;
                    nums.push(num);
                }
            }
            let refs: Vec<&Num> = nums.iter().collect();
            let b = Bearing::constant(node, BearingCoefficients::from_array(c))
                .map_err(|e| self.model_error(t, e, &refs))?;
            return Ok(b);
        };
        let speeds = self.number_array(t, "speeds", speeds_node)?;
        let n = speeds.len();
        let mut columns: Vec<(&'static str, Vec<(f64, &Node)>)> = Vec::new();
        for name in names {
            let Some(cn) = t.get(name) else { continue };
            let key = t.key(name);
            if as_number(cn).is_some() {
                return Err(self.cx.invalid(
                    &key,
                    cn,
                    format!("a single value in a bearing with a speed table: give {n} values, one per speed"),
                ));
            }
            let col = self.number_array(t, name, cn)?;
            if col.len() != n {
                return Err(self.cx.invalid(
                    &key,
                    cn,
                    format!("{} values, but speeds has {n}", col.len()),
                ));
            }
            columns.push((name, col));
        }
        let coefficients: Vec<BearingCoefficients> = (0..n)
            .map(|j| {
                let mut c = [0.0; 8];
                for (name, col) in &columns {
                    if let Some(i) = names.iter().position(|m| m == name) {
                        c[i] = col[j].0;
                    }
                }
                BearingCoefficients::from_array(c)
            })
            .collect();
        let speed_values: Vec<f64> = speeds.iter().map(|s| s.0).collect();
        let interpolation = match self.string(t, "interpolation")? {
            None => Interpolation::default(),
            Some((s, n)) => s.parse().map_err(|_| {
                self.cx.unknown_name(
                    &t.key("interpolation"),
                    n,
                    "interpolation",
                    "linear or pchip".to_string(),
                )
            })?,
        };
        let extrapolation = match self.string(t, "extrapolation")? {
            None => Extrapolation::default(),
            Some((s, n)) => s.parse().map_err(|_| {
                self.cx.unknown_name(
                    &t.key("extrapolation"),
                    n,
                    "extrapolation",
                    "hold or linear".to_string(),
                )
            })?,
        };
        let b = Bearing::table_with(
            node,
            speed_values,
            coefficients,
            interpolation,
            extrapolation,
        )
        .map_err(|e| {
            let (key, column, whole) = if e.field == "speeds" {
                (t.key("speeds"), &speeds, speeds_node)
            } else {
                match columns.iter().find(|(name, _)| *name == e.field) {
                    Some((name, col)) => (t.key(name), col, t.get(name).unwrap_or(speeds_node)),
                    None => (t.key("speeds"), &speeds, speeds_node),
                }
            };
            match offending(column, e.value) {
                Some(j) => self
                    .cx
                    .invalid(&format!("{key}[{j}]"), column[j].1, e.reason),
                None => self.cx.invalid(&key, whole, e.reason),
            }
        })?;
        Ok(b)
    }

    fn number_array<'n>(
        &self,
        t: &Table<'n>,
        name: &str,
        node: &'n Node,
    ) -> Result<Vec<(f64, &'n Node)>> {
        let key = t.key(name);
        let Value::Array(items) = &node.value else {
            return Err(self.cx.wrong_type(&key, node, "an array of numbers"));
        };
        items
            .iter()
            .enumerate()
            .map(|(j, item)| {
                as_number(item)
                    .map(|v| (v, item))
                    .ok_or_else(|| self.cx.wrong_type(&format!("{key}[{j}]"), item, "a number"))
            })
            .collect()
    }
}

/// The key and node of entry `i` of a list of node keys.
fn pick<'n>(list: &[(String, &'n Node)], i: Option<usize>) -> (String, Option<&'n Node>) {
    match i.and_then(|i| list.get(i)) {
        Some((k, n)) => (k.clone(), Some(n)),
        None => ("node".to_string(), None),
    }
}

/// Which entry of a table column an [`InvalidValue`] is about: the first one with that value
/// that is non-finite or breaks the ascending order, else the first one with that value.
fn offending(column: &[(f64, &Node)], value: f64) -> Option<usize> {
    let same = |v: f64| v.to_bits() == value.to_bits() || (v.is_nan() && value.is_nan());
    let candidates: Vec<usize> = (0..column.len()).filter(|&j| same(column[j].0)).collect();
    candidates
        .iter()
        .copied()
        .find(|&j| !column[j].0.is_finite() || (j > 0 && column[j].0 <= column[j - 1].0))
        .or_else(|| candidates.first().copied())
}

/// The allowed name nearest to a misspelt `name` (`disc` -> `disk`), if one is within a third
/// of its length in edits (at least one edit), ignoring case.
fn nearest<'s>(name: &str, allowed: &[&'s str]) -> Option<&'s str> {
    let lower = name.to_ascii_lowercase();
    let limit = (name.chars().count() / 3).max(1);
    allowed
        .iter()
        .map(|a| (edit_distance(&lower, &a.to_ascii_lowercase()), *a))
        .filter(|&(d, _)| d <= limit)
        .min_by_key(|&(d, _)| d)
        .map(|(_, a)| a)
}

/// Levenshtein distance of `a` and `b` (in characters).
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diag = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let next = (row[j + 1] + 1)
                .min(row[j] + 1)
                .min(diag + usize::from(ca != cb));
            diag = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod nearest_tests {
    use super::*;

    #[test]
    fn a_misspelt_name_finds_its_neighbour() {
        assert_eq!(nearest("disc", &["shaft", "disk", "bearing"]), Some("disk"));
        assert_eq!(nearest("odd", &["od", "id", "length"]), Some("od"));
        assert_eq!(nearest("Lenght", &["od", "length"]), Some("length"));
        assert_eq!(nearest("colour", &["od", "id", "length"]), None);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }
}
