//! Converting a rotor saved by ROSS (the Python package `ross-rotordynamics`, 3.x TOML) into
//! a dsm rotor, exactly or not at all: whatever dsm cannot represent is an error naming the
//! ROSS table, key and value; what dsm does not need (axial coefficients, colours) is a
//! warning or ignored by name.

use dsm_runtime::{
    BeamTheory, Bearing, BearingCoefficients, BearingMass, BearingMassLaw, Disk, Extrapolation,
    Interpolation, Material, PointMass, Rotor, RotorParts, ShaftElement, SupportNode,
};
use toml::{Table, Value};

/// A ROSS file dsm cannot import exactly: one line, `FILE: TABLE: KEY = VALUE: why`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}: {table}: {key} = {value}: {reason}")]
pub struct RossImportError {
    /// The ROSS file.
    pub file: String,
    /// The ROSS table (element) name, e.g. `ShaftElement_Shaft Element 3`.
    pub table: String,
    /// The offending key.
    pub key: String,
    /// Its value as written.
    pub value: String,
    /// What is wrong.
    pub reason: String,
}

/// The imported rotor and the warnings about what it leaves out.
#[derive(Debug, Clone)]
pub struct Imported {
    /// The rotor.
    pub rotor: Rotor,
    /// One line each: what of the ROSS model is not in the rotor, and why that is harmless.
    pub warnings: Vec<String>,
}

/// Keys ROSS writes that do not change the mechanics (drawing, naming).
const COSMETIC: &[&str] = &["tag", "color", "scale_factor"];
const SHAFT_KEYS: &[&str] = &[
    "L",
    "idl",
    "odl",
    "idr",
    "odr",
    "n",
    "axial_force",
    "torque",
    "shear_effects",
    "rotary_inertia",
    "gyroscopic",
    "shear_method_calc",
    "alpha",
    "beta",
    "material",
];
const MATERIAL_KEYS: &[&str] = &[
    "name",
    "rho",
    "E",
    "G_s",
    "Poisson",
    "specific_heat",
    "thermal_conductivity",
];
const DISK_KEYS: &[&str] = &["n", "m", "Id", "Ip"];
const POINT_MASS_KEYS: &[&str] = &["n", "m", "mx", "my", "mz"];
const BEARING_KEYS: &[&str] = &[
    "n",
    "speed",
    "interpolation",
    "kxx",
    "kxy",
    "kyx",
    "kyy",
    "cxx",
    "cxy",
    "cyx",
    "cyy",
    "mxx",
    "mxy",
    "myx",
    "myy",
    "kzz",
    "czz",
    "mzz",
    "n_link",
    "frequency",
];
/// Keys a ROSS `SealElement` adds to a bearing's: information that does not change its
/// dynamics (the leakage flow).
const SEAL_KEYS: &[&str] = &["seal_leakage"];

fn shown(v: &Value) -> String {
    match v {
        Value::String(s) => format!("{s:?}"),
        Value::Table(_) => "{...}".to_string(),
        other => other.to_string(),
    }
}

/// One ROSS table being read, for error messages.
struct Cx<'a> {
    file: &'a str,
    table: &'a str,
    data: &'a Table,
}

impl<'a> Cx<'a> {
    fn err(&self, key: &str, value: &Value, reason: impl Into<String>) -> RossImportError {
        RossImportError {
            file: self.file.to_string(),
            table: self.table.to_string(),
            key: key.to_string(),
            value: shown(value),
            reason: reason.into(),
        }
    }

    fn missing(&self, key: &str) -> RossImportError {
        RossImportError {
            file: self.file.to_string(),
            table: self.table.to_string(),
            key: key.to_string(),
            value: "(missing)".to_string(),
            reason: "required by ROSS; the file is not a complete ROSS save".to_string(),
        }
    }

    fn check_keys(&self, allowed: &[&str], kind: &str) -> Result<(), RossImportError> {
        for (k, v) in self.data {
            if !allowed.contains(&k.as_str()) && !COSMETIC.contains(&k.as_str()) {
                return Err(self.err(
                    k,
                    v,
                    format!("unknown {kind} key: dsm cannot tell whether it changes the model"),
                ));
            }
        }
        Ok(())
    }

    fn number(&self, key: &str) -> Result<Option<f64>, RossImportError> {
        match self.data.get(key) {
            None => Ok(None),
            Some(v) => match v {
                Value::Float(x) if x.is_finite() => Ok(Some(*x)),
                Value::Integer(i) => Ok(Some(*i as f64)),
                Value::Float(_) => Err(self.err(key, v, "must be a finite number")),
                _ => Err(self.err(key, v, "expected a number")),
            },
        }
    }

    fn required(&self, key: &str) -> Result<f64, RossImportError> {
        self.number(key)?.ok_or_else(|| self.missing(key))
    }

    fn node(&self, key: &str) -> Result<usize, RossImportError> {
        match self.data.get(key) {
            None => Err(self.missing(key)),
            Some(v @ Value::Integer(i)) => {
                usize::try_from(*i).map_err(|_| self.err(key, v, "a node must not be negative"))
            }
            Some(v) => Err(self.err(key, v, "expected an integer node number")),
        }
    }

    fn flag(&self, key: &str, default: bool) -> Result<bool, RossImportError> {
        match self.data.get(key) {
            None => Ok(default),
            Some(Value::Boolean(b)) => Ok(*b),
            Some(v) => Err(self.err(key, v, "expected true or false")),
        }
    }

    /// A key that dsm supports only at zero.
    fn zero(&self, key: &str, why: &str) -> Result<(), RossImportError> {
        if let Some(x) = self.number(key)? {
            if x != 0.0 {
                return Err(self.err(key, &self.data[key], why.to_string()));
            }
        }
        Ok(())
    }

    /// A bearing coefficient: a number or an array of numbers (`None` if absent).
    fn column(&self, key: &str) -> Result<Option<Vec<f64>>, RossImportError> {
        let Some(v) = self.data.get(key) else {
            return Ok(None);
        };
        let one = |x: &Value| match x {
            Value::Float(f) if f.is_finite() => Ok(*f),
            Value::Integer(i) => Ok(*i as f64),
            _ => Err(self.err(key, v, "expected finite numbers")),
        };
        match v {
            Value::Array(a) => a.iter().map(one).collect::<Result<_, _>>().map(Some),
            x => Ok(Some(vec![one(x)?])),
        }
    }
}

/// Converts the text of a ROSS rotor file (`file` names it in messages).
pub fn import(text: &str, file: &str) -> Result<Imported, RossImportError> {
    let top_err = |key: &str, value: String, reason: &str| RossImportError {
        file: file.to_string(),
        table: "top level".to_string(),
        key: key.to_string(),
        value,
        reason: reason.to_string(),
    };
    let doc: Table = text
        .parse()
        .map_err(|e: toml::de::Error| top_err("(file)", String::new(), e.message()))?;
    let mut warnings = Vec::new();

    match doc.get("ross_version") {
        Some(Value::String(v)) if v.starts_with("3.") => {}
        Some(v) => warnings.push(format!(
            "{file}: ross_version = {}: written by a ROSS other than 3.x; the keys are read as ROSS 3.1 writes them",
            shown(v)
        )),
        None => warnings.push(format!(
            "{file}: no ross_version: the keys are read as ROSS 3.1 writes them"
        )),
    }

    let mut shafts: Vec<(String, &Table)> = Vec::new();
    let mut disks: Vec<(String, &Table)> = Vec::new();
    let mut bearings: Vec<(String, &Table)> = Vec::new();
    match doc.get("rotor_type") {
        // ROSS 3.2 names the class of the saved rotor; 3.1 does not.
        None => {}
        Some(Value::String(s)) if s == "Rotor" => {}
        Some(v) => return Err(top_err(
            "rotor_type",
            shown(v),
            "only a single-shaft Rotor has a dsm equivalent (multi-shaft and geared rotors do not)",
        )),
    }
    let mut point_masses: Vec<(String, &Table)> = Vec::new();
    for (name, value) in &doc {
        if name == "ross_version" || name == "rotor_type" {
            continue;
        }
        let Value::Table(t) = value else {
            return Err(top_err(name, shown(value), "unknown top-level key"));
        };
        if name == "parameters" {
            let cx = Cx {
                file,
                table: name,
                data: t,
            };
            cx.check_keys(&["default_damping_ratio", "alpha", "beta"], "parameters")?;
            let why = "proportional damping is not modelled by dsm; remove it in ROSS and model damping in the bearings";
            cx.zero("default_damping_ratio", why)?;
            cx.zero("alpha", why)?;
            cx.zero("beta", why)?;
            continue;
        }
        let kind = name.split('_').next().unwrap_or("");
        match kind {
            "ShaftElement" => shafts.push((name.clone(), t)),
            "DiskElement" => disks.push((name.clone(), t)),
            "BearingElement" => bearings.push((name.clone(), t)),
            "PointMass" => point_masses.push((name.clone(), t)),
            // A seal is a bearing to the rotor: its coefficients are all that act.
            "SealElement" => bearings.push((name.clone(), t)),
            _ => {
                return Err(top_err(
                    name,
                    "{...}".to_string(),
                    &format!("element kind {kind} has no dsm equivalent (dsm models uniform shaft elements, rigid disks, point masses and linear bearings on ground or on support nodes)"),
                ))
            }
        }
    }
    // TOML tables are unordered for the parser; ROSS writes them in model order, and the node
    // numbers below are what matter.
    let elements = shaft_elements(file, &shafts, &mut warnings)?;
    let nodes = elements.len();
    let mut rotor_disks = Vec::new();
    for (name, t) in &disks {
        let cx = Cx {
            file,
            table: name,
            data: t,
        };
        cx.check_keys(DISK_KEYS, "disk")?;
        let n = cx.node("n")?;
        check_node(&cx, n, nodes)?;
        let (m, id, ip) = (cx.required("m")?, cx.required("Id")?, cx.required("Ip")?);
        let d = Disk::new(n, m, id, ip).map_err(|e| {
            let key = match e.field {
                "mass" => "m",
                "Jd" => "Id",
                other => other,
            };
            cx.err(key, m_value(t, key), e.reason)
        })?;
        rotor_disks.push(d);
    }
    // ROSS numbers support nodes after the shaft's (`n > nodes`): a bearing with `n_link` joins
    // its node to one, a PointMass there is its mass, and the bearing at that node is its
    // connection further down.
    let mut masses: Vec<(usize, f64, f64, String)> = Vec::new();
    for (name, t) in &point_masses {
        let cx = Cx {
            file,
            table: name,
            data: t,
        };
        cx.check_keys(POINT_MASS_KEYS, "point mass")?;
        let n = cx.node("n")?;
        let (mx, my) = match (cx.number("mx")?, cx.number("my")?, cx.number("m")?) {
            (Some(x), Some(y), _) => (x, y),
            (None, None, Some(m)) => (m, m),
            (Some(_), None, _) => return Err(cx.missing("my")),
            (None, _, _) => {
                return Err(cx.missing(if cx.data.contains_key("my") {
                    "mx"
                } else {
                    "m"
                }))
            }
        };
        for (key, v) in [("mx", mx), ("my", my)] {
            if v <= 0.0 {
                let key = if t.contains_key(key) { key } else { "m" };
                return Err(cx.err(key, m_value(t, key), "a point mass must be positive"));
            }
        }
        if cx.number("mz")?.is_some_and(|z| z != mx && z != 0.0) {
            warnings.push(format!(
                "{file}: {name}: mz = {}: the axial mass is left out (dsm models lateral motion only)",
                shown(&t["mz"])
            ));
        }
        if masses.iter().any(|m| m.0 == n) {
            return Err(cx.err(
                "n",
                &t["n"],
                "a second PointMass on this node; give one PointMass a node",
            ));
        }
        masses.push((n, mx, my, name.clone()));
    }
    let mut read = Vec::new();
    for (name, t) in &bearings {
        read.push(bearing(file, name, t, &mut warnings)?);
    }
    // Support nodes: every node beyond the shaft's that a bearing stands on or links to.
    let mut support_of: Vec<usize> = Vec::new();
    for r in &read {
        for n in [Some(r.node), r.link].into_iter().flatten() {
            if n > nodes && !support_of.contains(&n) {
                support_of.push(n);
            }
        }
    }
    support_of.sort_unstable();
    let index_of = |n: usize| support_of.iter().position(|&s| s == n);
    let mut support_nodes: Vec<Option<SupportNode>> = vec![None; support_of.len()];
    let mut rotor_bearings = Vec::new();
    let mut rotor_masses = Vec::new();
    for r in read {
        let cx = Cx {
            file,
            table: &r.name,
            data: r.table,
        };
        if let Some(l) = r.link {
            if l <= nodes {
                return Err(cx.err(
                    "n_link",
                    &r.table["n_link"],
                    "a bearing between two shaft nodes has no dsm equivalent (dsm links a shaft node to a support node)",
                ));
            }
        }
        if r.node <= nodes {
            let mut b = r.bearing;
            b.support = r.link.and_then(index_of);
            // ROSS adds a bearing's mass coefficients as it adds its stiffness (on the relative
            // motion across a link); dsm's bearing mass coefficients act the same way.
            rotor_bearings.push(b);
            continue;
        }
        let Some(s) = index_of(r.node) else { continue };
        if r.bearing.has_mass() {
            return Err(cx.err(
                "mxx",
                m_value(r.table, "mxx"),
                "mass coefficients of a support node's bearing: put the mass in the support node's PointMass",
            ));
        }
        let Some((_, mx, my, _)) = masses.iter().find(|m| m.0 == r.node) else {
            return Err(cx.err(
                "n",
                &r.table["n"],
                "a support node without a PointMass: dsm's support nodes have mass (add a PointMass at this node)",
            ));
        };
        if support_nodes[s].is_some() {
            return Err(cx.err(
                "n",
                &r.table["n"],
                "a second bearing under this support node; dsm connects a support node down by one bearing",
            ));
        }
        let mut node = SupportNode::new(format!("node{}", r.node), *mx, *my, r.bearing.law.clone())
            .map_err(|e| cx.err(e.field, m_value(r.table, e.field), e.reason))?;
        node.below = r.link.and_then(index_of);
        support_nodes[s] = Some(node);
    }
    for (n, mx, my, name) in &masses {
        if *n <= nodes {
            rotor_masses.push(PointMass {
                node: *n,
                mass_x: *mx,
                mass_y: *my,
            });
        } else if index_of(*n).is_none() {
            let t = point_masses.iter().find(|p| &p.0 == name).map(|p| p.1);
            return Err(RossImportError {
                file: file.to_string(),
                table: name.clone(),
                key: "n".to_string(),
                value: t.map_or(String::new(), |t| shown(&t["n"])),
                reason: format!(
                    "node {n} is beyond the shaft (nodes 0 to {nodes}) and no bearing links to it"
                ),
            });
        }
    }
    let mut nodes_under = Vec::new();
    for (s, n) in support_nodes.into_iter().enumerate() {
        match n {
            Some(n) => nodes_under.push(n),
            None => {
                return Err(top_err(
                    "(rotor)",
                    String::new(),
                    &format!(
                        "support node {} has no bearing to ground or to a further support node",
                        support_of[s]
                    ),
                ))
            }
        }
    }
    let stem = std::path::Path::new(file)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("ross-rotor")
        .to_string();
    let rotor = RotorParts {
        name: stem,
        description: Some(format!(
            "imported from the ROSS file {file} by dsm import-ross"
        )),
        elements,
        disks: rotor_disks,
        bearings: rotor_bearings,
        supports: vec![],
        unbalances: vec![],
        couplings: vec![],
        torsional_supports: vec![],
        thrust_bearings: vec![],
        point_masses: rotor_masses,
        support_nodes: nodes_under,
    }
    .build()
    .map_err(|e| top_err("(rotor)", String::new(), &e.to_string()))?;
    Ok(Imported { rotor, warnings })
}

fn check_node(cx: &Cx, n: usize, elements: usize) -> Result<(), RossImportError> {
    if n > elements {
        return Err(cx.err(
            "n",
            &cx.data["n"],
            format!("node {n} is beyond the shaft (nodes 0 to {elements})"),
        ));
    }
    Ok(())
}

fn shaft_elements(
    file: &str,
    shafts: &[(String, &Table)],
    warnings: &mut Vec<String>,
) -> Result<Vec<ShaftElement>, RossImportError> {
    // ROSS numbers its elements by `n` and sorts them by it; the TOML tables carry no order.
    let mut numbered = Vec::new();
    for (name, t) in shafts {
        let cx = Cx {
            file,
            table: name,
            data: t,
        };
        numbered.push((cx.node("n")?, name, *t));
    }
    numbered.sort_by_key(|(n, _, _)| *n);
    let mut out = Vec::new();
    for (i, (n, name, t)) in numbered.into_iter().enumerate() {
        let cx = Cx {
            file,
            table: name,
            data: t,
        };
        cx.check_keys(SHAFT_KEYS, "shaft element")?;
        if n != i {
            let what = if n < i {
                "a second shaft element at node"
            } else {
                "a gap before node"
            };
            return Err(cx.err(
                "n",
                &t["n"],
                format!("{what} {n}: dsm needs shaft elements n = 0, 1, 2, ... in a line, element i joining nodes i and i+1 (expected n = {i})"),
            ));
        }
        let l = cx.required("L")?;
        let odl = cx.required("odl")?;
        let idl = cx.number("idl")?.unwrap_or(0.0);
        let odr = cx.number("odr")?.unwrap_or(odl);
        let idr = cx.number("idr")?.unwrap_or(idl);
        let taper =
            "tapered element: dsm models uniform elements only; split it into uniform elements";
        if odr != odl {
            return Err(cx.err("odr", &t["odr"], format!("{taper} (odl = {odl})")));
        }
        if idr != idl {
            return Err(cx.err("idr", &t["idr"], format!("{taper} (idl = {idl})")));
        }
        // ROSS's axial force on the element [N], tension positive as in its geometric
        // stiffness; dsm's exact element carries it (docs/theory.md section 12).
        let axial_force = cx.number("axial_force")?.unwrap_or(0.0);
        let torque = cx.number("torque")?.unwrap_or(0.0);
        let damping = "proportional damping is not modelled by dsm";
        cx.zero("alpha", damping)?;
        cx.zero("beta", damping)?;
        let shear = cx.flag("shear_effects", true)?;
        let rotary = cx.flag("rotary_inertia", true)?;
        let gyro = cx.flag("gyroscopic", true)?;
        if rotary != gyro {
            let v = &t["gyroscopic"];
            return Err(cx.err(
                "gyroscopic",
                v,
                format!("with rotary_inertia = {rotary}: dsm's beam theories keep rotary and gyroscopic inertia together"),
            ));
        }
        let theory = match (shear, rotary) {
            (true, true) => BeamTheory::Timoshenko,
            (false, true) => BeamTheory::Rayleigh,
            (true, false) => BeamTheory::Shear,
            (false, false) => BeamTheory::EulerBernoulli,
        };
        let material = material(file, name, t)?;
        // ROSS's shear coefficient (ross/shaft_element.py, ShaftElement.__init__), r = id/od.
        let r = idl / odl;
        let (r2, nu) = (r * r, material.nu);
        let r12 = (1.0 + r2) * (1.0 + r2);
        let kappa = match t.get("shear_method_calc") {
            None => None,
            Some(Value::String(s)) if s == "cowper" => None,
            Some(Value::String(s)) if s == "hutchinson" => Some(
                6.0 * r12 * (1.0 + nu)
                    / (r12 * (7.0 + 12.0 * nu + 4.0 * nu * nu)
                        + 4.0 * r2 * (5.0 + 6.0 * nu + 2.0 * nu * nu)),
            ),
            Some(v) => {
                return Err(cx.err(
                    "shear_method_calc",
                    v,
                    "unknown shear coefficient method (ROSS knows cowper and hutchinson)",
                ))
            }
        };
        // Cowper's kappa is dsm's default, with the same formula and Poisson's ratio E/(2G) - 1.
        let el = ShaftElement::new(l, odl, idl, material, kappa, theory).map_err(|e| {
            let key = match e.field {
                "length" => "L",
                "od" => "odl",
                "id" => "idl",
                other => other,
            };
            cx.err(key, m_value(t, key), e.reason)
        })?;
        let el = el
            .with_axial_force(axial_force)
            .map_err(|e| cx.err("axial_force", m_value(t, "axial_force"), e.reason))?
            .with_torque(torque)
            .map_err(|e| cx.err("torque", m_value(t, "torque"), e.reason))?;
        if torque != 0.0 && out.iter().all(|e: &ShaftElement| e.torque == 0.0) {
            warnings.push(format!(
                "{file}: {name}: torque = {torque}: dsm applies the torque semi-tangentially where it enters or leaves the shaft (docs/theory.md section 13; ROSS's element applies it as an axial end torque: the two differ by (i T/2) on the end slopes); only `dsm damped` and `dsm stability` take shaft torque"
            ));
        }
        out.push(el);
    }
    if out.is_empty() {
        return Err(RossImportError {
            file: file.to_string(),
            table: "top level".to_string(),
            key: "ShaftElement_*".to_string(),
            value: "(none)".to_string(),
            reason: "the rotor has no shaft elements".to_string(),
        });
    }
    Ok(out)
}

fn material(file: &str, element: &str, t: &Table) -> Result<Material, RossImportError> {
    let table = format!("{element}.material");
    let Some(Value::Table(m)) = t.get("material") else {
        return Err(Cx {
            file,
            table: element,
            data: t,
        }
        .missing("material"));
    };
    let cx = Cx {
        file,
        table: &table,
        data: m,
    };
    cx.check_keys(MATERIAL_KEYS, "material")?;
    let rho = cx.required("rho")?;
    let (e, g, nu) = (cx.number("E")?, cx.number("G_s")?, cx.number("Poisson")?);
    // ROSS derives the third of E, G_s, Poisson from the other two and saves all it has.
    let made = match (e, g, nu) {
        (Some(e), Some(g), _) => Material::with_shear_modulus(e, rho, g),
        (Some(e), None, Some(nu)) => Material::with_poisson(e, rho, nu),
        (None, Some(g), Some(nu)) => Material::with_shear_modulus(g * 2.0 * (1.0 + nu), rho, g),
        _ => return Err(cx.missing("E")),
    };
    made.map_err(|err| {
        let key = match err.field {
            "G" => "G_s",
            "nu" => "Poisson",
            other => other,
        };
        cx.err(key, m_value(m, key), err.reason)
    })
}

/// The value of `key` in `t`, or an empty string for a value the model computed.
fn m_value<'t>(t: &'t Table, key: &str) -> &'t Value {
    static NONE: std::sync::OnceLock<Value> = std::sync::OnceLock::new();
    t.get(key)
        .unwrap_or_else(|| NONE.get_or_init(|| Value::String(String::new())))
}

/// A ROSS bearing as read: its dsm bearing (coefficients and mass coefficients at its node)
/// and the node it links to (`n_link`).
struct RossBearing<'t> {
    name: String,
    table: &'t Table,
    node: usize,
    link: Option<usize>,
    bearing: Bearing,
}

fn bearing<'t>(
    file: &str,
    name: &str,
    t: &'t Table,
    warnings: &mut Vec<String>,
) -> Result<RossBearing<'t>, RossImportError> {
    let cx = Cx {
        file,
        table: name,
        data: t,
    };
    let seal = name.starts_with("SealElement");
    let allowed: Vec<&str> = BEARING_KEYS
        .iter()
        .chain(if seal { SEAL_KEYS } else { &[] })
        .copied()
        .collect();
    cx.check_keys(&allowed, if seal { "seal" } else { "bearing" })?;
    let n = cx.node("n")?;
    let link = match t.get("n_link") {
        None => None,
        Some(_) => Some(cx.node("n_link")?),
    };

    // ROSS evaluates a table over `frequency` (`speed` in the files ROSS 3.1 and 3.2 write) at
    // the spin speed in every analysis: a dsm speed table.
    let table_key = match (t.get("speed"), t.get("frequency")) {
        (Some(_), Some(v)) => {
            return Err(cx.err(
                "frequency",
                v,
                "both speed and frequency tables: ROSS writes one of them",
            ))
        }
        (None, Some(_)) => "frequency",
        _ => "speed",
    };
    let speeds = cx.column(table_key)?;
    let len = speeds.as_ref().map_or(1, Vec::len);
    let col = |key: &str, fallback: Option<&str>| -> Result<Vec<f64>, RossImportError> {
        let c = match cx.column(key)? {
            Some(c) => c,
            None => match fallback {
                Some(f) => cx.column(f)?.unwrap_or_else(|| vec![0.0]),
                None => vec![0.0],
            },
        };
        if c.len() == len {
            Ok(c)
        } else if c.len() == 1 {
            Ok(vec![c[0]; len])
        } else {
            let what = if speeds.is_some() {
                format!("{} values, but speed has {len}", c.len())
            } else {
                format!("{} values without a speed table", c.len())
            };
            Err(cx.err(key, &t[key], what))
        }
    };
    let mut mass_columns = Vec::new();
    for (key, fallback) in [
        ("mxx", None),
        ("mxy", None),
        ("myx", None),
        ("myy", Some("mxx")),
    ] {
        mass_columns.push(col(key, fallback)?);
    }
    let has_mass = mass_columns.iter().flatten().any(|&v| v != 0.0);
    for key in ["kzz", "czz", "mzz"] {
        if col(key, None)?.iter().any(|&v| v != 0.0) {
            warnings.push(format!(
                "{file}: {name}: {key} = {}: axial coefficients are left out (dsm models lateral motion only, which they do not couple to)",
                shown(&t[key])
            ));
        }
    }
    let order = [
        ("kxx", None),
        ("kxy", None),
        ("kyx", None),
        ("kyy", Some("kxx")),
        ("cxx", None),
        ("cxy", None),
        ("cyx", None),
        ("cyy", Some("cxx")),
    ];
    let mut columns = Vec::new();
    for (key, fallback) in order {
        columns.push(col(key, fallback)?);
    }
    let coefficients = |j: usize| {
        let mut a = [0.0; 8];
        for (k, c) in columns.iter().enumerate() {
            a[k] = c[j];
        }
        BearingCoefficients::from_array(a)
    };
    let interpolation = match t.get("interpolation") {
        // ROSS's default.
        None => Interpolation::Pchip,
        Some(Value::String(s)) if s == "pchip" => Interpolation::Pchip,
        Some(Value::String(s)) if s == "linear" => Interpolation::Linear,
        Some(v) => {
            return Err(cx.err(
                "interpolation",
                v,
                "unknown interpolation (ROSS knows pchip and linear)",
            ))
        }
    };
    let table = speeds.is_some();
    let result = match speeds {
        None => Bearing::constant(n, coefficients(0)),
        Some(s) => Bearing::table_with(
            n,
            s,
            (0..len).map(coefficients).collect(),
            interpolation,
            // ROSS continues the end slope outside the table (ross/bearing_seal_element.py,
            // _AxisInterpolator).
            Extrapolation::Linear,
        ),
    };
    let bearing = result.map_err(|e| {
        let key = if e.field == "speeds" {
            table_key
        } else {
            e.field
        };
        cx.err(key, m_value(t, key), e.reason)
    })?;
    let bearing = if has_mass {
        let set = |j: usize| BearingMass::from_array([0, 1, 2, 3].map(|k| mass_columns[k][j]));
        let mass = if table {
            BearingMassLaw::Table((0..len).map(set).collect())
        } else {
            BearingMassLaw::Constant(set(0))
        };
        bearing
            .with_mass(mass)
            .map_err(|e| cx.err(e.field, m_value(t, e.field), e.reason))?
    } else {
        bearing
    };
    Ok(RossBearing {
        name: name.to_string(),
        table: t,
        node: n,
        link,
        bearing,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SHAFT: &str = r##"
ross_version = "3.1.0"
[parameters]
default_damping_ratio = 0.0
alpha = 0.0
beta = 0.0

["ShaftElement_Shaft Element 0"]
L = 0.25
idl = 0.0
odl = 0.05
idr = 0.0
odr = 0.05
n = 0
axial_force = 0
torque = 0
shear_effects = true
rotary_inertia = true
gyroscopic = true
shear_method_calc = "cowper"
tag = "Shaft Element 0"
alpha = 0.0
beta = 0.0

["ShaftElement_Shaft Element 0".material]
name = "Steel"
rho = 7810.0
E = 211000000000.0
G_s = 81200000000.0
color = "#525252"
"##;

    fn with(old: &str, new: &str) -> String {
        assert!(SHAFT.contains(old));
        SHAFT.replacen(old, new, 1)
    }

    fn message(text: &str) -> String {
        import(text, "r.toml").unwrap_err().to_string()
    }

    #[test]
    fn a_uniform_element_imports_with_cowper_kappa() {
        let r = import(SHAFT, "r.toml").unwrap().rotor;
        let e = &r.elements()[0];
        assert_eq!(e.theory, BeamTheory::Timoshenko);
        assert_eq!((e.length, e.od, e.id), (0.25, 0.05, 0.0));
        assert_eq!(e.material.g, 8.12e10);
        // Cowper for a solid section: 6(1+nu)/(7+6nu), nu = E/(2G) - 1.
        let nu = 2.11e11 / (2.0 * 8.12e10) - 1.0;
        approx::assert_relative_eq!(
            e.kappa,
            6.0 * (1.0 + nu) / (7.0 + 6.0 * nu),
            max_relative = 1e-15
        );
    }

    #[test]
    fn hutchinson_kappa_is_ross_formula() {
        let r = import(&with("\"cowper\"", "\"hutchinson\""), "r.toml")
            .unwrap()
            .rotor;
        let nu: f64 = 2.11e11 / (2.0 * 8.12e10) - 1.0;
        let k = 6.0 * (1.0 + nu) / (7.0 + 12.0 * nu + 4.0 * nu * nu);
        approx::assert_relative_eq!(r.elements()[0].kappa, k, max_relative = 1e-15);
    }

    #[test]
    fn the_axial_force_is_read() {
        let r = import(&with("axial_force = 0", "axial_force = -1500.0"), "r.toml")
            .expect("imports")
            .rotor;
        assert_eq!(r.elements()[0].axial_force, -1500.0);
    }

    #[test]
    fn shaft_torque_is_imported_with_a_warning() {
        let imported = import(&with("torque = 0", "torque = 5.0"), "r.toml").expect("import");
        assert_eq!(imported.rotor.elements()[0].torque, 5.0);
        assert!(
            imported.warnings.iter().any(|w| w.contains("torque = 5")),
            "{:?}",
            imported.warnings
        );
        let m = message(&with("torque = 0", "torque = nan"));
        assert!(m.contains("torque = nan"), "{m}");
    }

    #[test]
    fn a_tapered_element_is_an_error_naming_it() {
        assert_eq!(
            message(&with("odr = 0.05", "odr = 0.04")),
            "r.toml: ShaftElement_Shaft Element 0: odr = 0.04: tapered element: dsm models uniform elements only; split it into uniform elements (odl = 0.05)"
        );
    }

    #[test]
    fn unrepresentable_keys_are_errors() {
        for (old, new, key) in [
            ("axial_force = 0", "axial_force = -1e12", "axial_force = -1"),
            (
                "beta = 0.0\n\n[\"Shaft",
                "beta = 1e-4\n\n[\"Shaft",
                "beta = 0.0001",
            ),
            (
                "gyroscopic = true",
                "gyroscopic = false",
                "gyroscopic = false",
            ),
            ("n = 0", "n = 1", "n = 1: a gap before node 1"),
            (
                "tag = \"Shaft Element 0\"",
                "tag = \"x\"\nfoo = 1",
                "foo = 1",
            ),
        ] {
            let m = message(&with(old, new));
            assert!(m.contains(key), "{m}");
        }
        let m = message(&SHAFT.replace(
            "default_damping_ratio = 0.0",
            "default_damping_ratio = 0.01",
        ));
        assert!(
            m.contains("parameters: default_damping_ratio = 0.01"),
            "{m}"
        );
        let m = message(&format!("{SHAFT}\n[\"MagneticBearingElement_0\"]\nn = 0\n"));
        assert!(
            m.contains("MagneticBearingElement_0")
                && m.contains("element kind MagneticBearingElement"),
            "{m}"
        );
    }

    #[test]
    fn beam_flags_select_the_theory() {
        let r = |t: &str| import(t, "r.toml").unwrap().rotor.elements()[0].theory;
        assert_eq!(
            r(&with("shear_effects = true", "shear_effects = false")),
            BeamTheory::Rayleigh
        );
        let no_inertia = with("rotary_inertia = true", "rotary_inertia = false")
            .replace("gyroscopic = true", "gyroscopic = false");
        assert_eq!(r(&no_inertia), BeamTheory::Shear);
    }

    fn bearing(body: &str) -> Result<Imported, RossImportError> {
        let text = format!(
            "{SHAFT}\n[\"BearingElement_Bearing 0\"]\nn = 1\ntag = \"Bearing 0\"\n{body}\n"
        );
        import(&text, "r.toml")
    }

    #[test]
    fn seals_are_bearings() {
        let text = format!(
            "{SHAFT}\n[\"SealElement_Seal 0\"]\nn = 1\ntag = \"Seal 0\"\nkxx = [1e6, 2e6]\nkxy = [3e5, 4e5]\ncxx = [10.0, 20.0]\nmxx = [0.1, 0.1]\nfrequency = [0.0, 100.0]\nseal_leakage = 0.01\n"
        );
        let b = import(&text, "seal.toml").unwrap();
        let br = &b.rotor.bearings()[0];
        assert_eq!(br.node, 1);
        approx::assert_relative_eq!(br.at(100.0).kxy, 4e5, max_relative = 1e-15);
        assert_eq!(br.mass_at(0.0).myy, 0.1);
        // A bearing knows no leakage.
        let e = bearing("kxx = [1e6,]\ncxx = [0.0,]\nseal_leakage = 0.01").unwrap_err();
        assert!(e.to_string().contains("seal_leakage"), "{e}");
    }

    #[test]
    fn bearings_constant_and_tabulated() {
        let b = bearing("kxx = [1e6,]\ncxx = [10.0,]\nkzz = [0.0,]").unwrap();
        let c = b.rotor.bearings()[0].at(123.0);
        // kyy and cyy default to kxx and cxx, as in ROSS.
        assert_eq!((c.kxx, c.kyy, c.cxx, c.cyy), (1e6, 1e6, 10.0, 10.0));
        assert!(b.warnings.is_empty());
        let b = bearing("kxx = [1e6, 3e6]\ncxx = [0.0, 0.0]\nspeed = [0.0, 100.0]").unwrap();
        // ROSS extrapolates linearly beyond the table.
        approx::assert_relative_eq!(
            b.rotor.bearings()[0].at(200.0).kxx,
            5e6,
            max_relative = 1e-15
        );
        let w = bearing("kxx = [1e6,]\ncxx = [0.0,]\nkzz = [5e5,]")
            .unwrap()
            .warnings;
        assert_eq!(w.len(), 1);
        assert!(w[0].contains("kzz = [500000.0]"), "{w:?}");
        // Mass coefficients come over; myy defaults to mxx, as in ROSS.
        let b = bearing("kxx = [1e6,]\ncxx = [0.0,]\nmxx = [2.0,]\nmxy = [0.5,]").unwrap();
        let m = b.rotor.bearings()[0].mass_at(10.0);
        assert_eq!((m.mxx, m.mxy, m.myx, m.myy), (2.0, 0.5, 0.0, 2.0));
        // A table over `frequency` is a speed table, with its mass coefficients.
        let b = bearing(
            "kxx = [1e6, 3e6]\ncxx = [0.0, 0.0]\nmxx = [1.0, 3.0]\nfrequency = [0.0, 100.0]\ninterpolation = \"linear\"",
        )
        .unwrap();
        let br = &b.rotor.bearings()[0];
        assert_eq!(br.at(50.0).kxx, 2e6);
        assert_eq!(br.mass_at(50.0).mxx, 2.0);
        let e = bearing("kxx = [1e6,]\ncxx = [0.0,]\nspeed = [0.0,]\nfrequency = [0.0,]")
            .unwrap_err()
            .to_string();
        assert!(e.contains("frequency"), "{e}");
        let e = bearing("kxx = [1e6, 2e6]\ncxx = [0.0,]\nspeed = [0.0, 1.0, 2.0]")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("kxx = [1000000.0, 2000000.0]: 2 values, but speed has 3"),
            "{e}"
        );
        // A link to a node nothing holds up.
        let e = bearing("kxx = [1e6,]\ncxx = [0.0,]\nn_link = 3")
            .unwrap_err()
            .to_string();
        assert!(e.contains("support node 3 has no bearing to ground"), "{e}");
        // A link between two shaft nodes.
        let e = bearing("kxx = [1e6,]\ncxx = [0.0,]\nn_link = 0")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("n_link = 0: a bearing between two shaft nodes"),
            "{e}"
        );
    }
}
