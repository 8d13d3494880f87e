//! Writing a rotor file that reads back to the same rotor.

use crate::model::{
    cowper_kappa, BeamTheory, BearingLaw, BearingMassLaw, Extrapolation, Interpolation,
    JournalLoad, Material, Rotor, SupportKind,
};
use std::fmt::Write;

/// A float in TOML syntax; Rust's shortest round-trip forms (`{:?}`, `{:e}`) are valid TOML
/// for finite values.
fn num(x: f64) -> String {
    if x.is_nan() {
        "nan".to_string()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.to_string()
    } else if x != 0.0 && !(1e-3..1e5).contains(&x.abs()) {
        // Moduli and small inertias read better as 2.07e11 than 207000000000.0.
        format!("{x:e}")
    } else {
        format!("{x:?}")
    }
}

fn string(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}

fn array(xs: impl Iterator<Item = f64>) -> String {
    format!("[{}]", xs.map(num).collect::<Vec<_>>().join(", "))
}

/// The theory most elements use, so that per-element overrides are rare.
fn common_theory(rotor: &Rotor) -> BeamTheory {
    let count = |t: BeamTheory| rotor.elements.iter().filter(|e| e.theory == t).count();
    let mut best = rotor
        .elements
        .first()
        .map_or(BeamTheory::default(), |e| e.theory);
    for t in BeamTheory::ALL {
        if count(t) > count(best) {
            best = t;
        }
    }
    best
}

pub(super) fn write(rotor: &Rotor) -> String {
    // `write!` into a String cannot fail; the results are ignored for that reason.
    let mut out = String::new();
    let _ = writeln!(out, "name = {}", string(&rotor.name));
    if let Some(d) = &rotor.description {
        let _ = writeln!(out, "description = {}", string(d));
    }
    let theory = common_theory(rotor);
    let _ = writeln!(out, "beam = {}", string(theory.name()));

    let mut materials: Vec<Material> = Vec::new();
    for e in &rotor.elements {
        if !materials.contains(&e.material) {
            materials.push(e.material);
        }
    }
    for (i, m) in materials.iter().enumerate() {
        let _ = writeln!(out, "\n[materials.material{}]", i + 1);
        let _ = writeln!(out, "E = {}", num(m.e));
        let _ = writeln!(out, "rho = {}", num(m.rho));
        // Whichever of nu and G reproduces the stored pair exactly.
        if Material::with_poisson(m.e, m.rho, m.nu).as_ref() == Ok(m) {
            let _ = writeln!(out, "nu = {}", num(m.nu));
        } else {
            let _ = writeln!(out, "G = {}", num(m.g));
        }
    }

    for e in &rotor.elements {
        let _ = writeln!(out, "\n[[shaft]]");
        let _ = writeln!(out, "length = {}", num(e.length));
        let _ = writeln!(out, "od = {}", num(e.od));
        if e.id != 0.0 {
            let _ = writeln!(out, "id = {}", num(e.id));
        }
        let m = materials
            .iter()
            .position(|m| *m == e.material)
            .map_or(0, |i| i + 1);
        let _ = writeln!(out, "material = \"material{m}\"");
        if e.kappa.to_bits() != cowper_kappa(e.material.nu, e.id / e.od).to_bits() {
            let _ = writeln!(out, "kappa = {}", num(e.kappa));
        }
        if e.theory != theory {
            let _ = writeln!(out, "beam = {}", string(e.theory.name()));
        }
        if e.axial_force != 0.0 {
            let _ = writeln!(out, "axial_force = {}", num(e.axial_force));
        }
        if e.torque != 0.0 {
            let _ = writeln!(out, "torque = {}", num(e.torque));
        }
    }

    for d in &rotor.disks {
        let _ = writeln!(out, "\n[[disk]]");
        let _ = writeln!(out, "node = {}", d.node);
        let _ = writeln!(out, "mass = {}", num(d.mass));
        let _ = writeln!(out, "Jd = {}", num(d.jd));
        let _ = writeln!(out, "Ip = {}", num(d.ip));
    }

    for b in &rotor.bearings {
        let _ = writeln!(out, "\n[[bearing]]");
        let _ = writeln!(out, "node = {}", b.node);
        write_law(&mut out, &b.law);
        let mass_names = crate::model::BearingMass::NAMES;
        match &b.mass {
            BearingMassLaw::None => {}
            BearingMassLaw::Constant(m) => {
                for (name, v) in mass_names.iter().zip(m.to_array()) {
                    if v != 0.0 {
                        let _ = writeln!(out, "{name} = {}", num(v));
                    }
                }
            }
            BearingMassLaw::Table(t) => {
                for (k, name) in mass_names.iter().enumerate() {
                    let col = t.iter().map(|m| m.to_array()[k]);
                    if col.clone().any(|v| v != 0.0) {
                        let _ = writeln!(out, "{name} = {}", array(col));
                    }
                }
            }
        }
        if let Some(s) = b.support {
            let _ = writeln!(out, "support = {}", string(&rotor.support_nodes[s].name));
        }
    }

    for s in &rotor.support_nodes {
        let _ = writeln!(out, "\n[[support_node]]");
        let _ = writeln!(out, "name = {}", string(&s.name));
        if s.mass_x == s.mass_y {
            let _ = writeln!(out, "mass = {}", num(s.mass_x));
        } else {
            let _ = writeln!(
                out,
                "mass_x = {}\nmass_y = {}",
                num(s.mass_x),
                num(s.mass_y)
            );
        }
        write_law(&mut out, &s.law);
        if let Some(t) = s.below {
            let _ = writeln!(out, "support = {}", string(&rotor.support_nodes[t].name));
        }
    }

    for p in &rotor.point_masses {
        let _ = writeln!(out, "\n[[point_mass]]\nnode = {}", p.node);
        if p.mass_x == p.mass_y {
            let _ = writeln!(out, "mass = {}", num(p.mass_x));
        } else {
            let _ = writeln!(
                out,
                "mass_x = {}\nmass_y = {}",
                num(p.mass_x),
                num(p.mass_y)
            );
        }
    }

    for s in &rotor.supports {
        let kind = match s.kind {
            SupportKind::Pinned => "pinned",
            SupportKind::Clamped => "clamped",
        };
        let _ = writeln!(out, "\n[[support]]\nnode = {}\nkind = \"{kind}\"", s.node);
    }

    for u in &rotor.unbalances {
        let _ = writeln!(
            out,
            "\n[[unbalance]]\nnode = {}\nme = {}",
            u.node,
            num(u.me)
        );
        if u.phase != 0.0 {
            let _ = writeln!(out, "phase = {}", num(u.phase));
        }
    }

    for c in &rotor.couplings {
        let _ = writeln!(out, "\n[[coupling]]\nnode = {}", c.node);
        let _ = writeln!(out, "stiffness = {}", num(c.stiffness));
        for (name, v) in [
            ("damping", c.damping),
            ("ip_left", c.ip_left),
            ("ip_right", c.ip_right),
            ("mass_left", c.mass_left),
            ("mass_right", c.mass_right),
        ] {
            if v != 0.0 {
                let _ = writeln!(out, "{name} = {}", num(v));
            }
        }
    }

    for s in &rotor.torsional_supports {
        let _ = writeln!(out, "\n[[torsional_support]]\nnode = {}", s.node);
        if let Some(k) = s.stiffness {
            let _ = writeln!(out, "stiffness = {}", num(k));
        }
        if s.damping != 0.0 {
            let _ = writeln!(out, "damping = {}", num(s.damping));
        }
    }

    for b in &rotor.thrust_bearings {
        let _ = writeln!(out, "\n[[thrust]]\nnode = {}", b.node);
        if let Some(k) = b.stiffness {
            let _ = writeln!(out, "stiffness = {}", num(k));
        }
        if b.damping != 0.0 {
            let _ = writeln!(out, "damping = {}", num(b.damping));
        }
    }
    out
}

/// The coefficient keys of a bearing or a support node's connection.
fn write_law(out: &mut String, law: &BearingLaw) {
    let names = crate::model::BearingCoefficients::NAMES;
    match law {
        BearingLaw::Constant(c) => {
            for (name, v) in names.iter().zip(c.to_array()) {
                if v != 0.0 {
                    let _ = writeln!(out, "{name} = {}", num(v));
                }
            }
        }
        BearingLaw::Table {
            speeds,
            coefficients,
            interpolation,
            extrapolation,
        } => {
            let _ = writeln!(out, "speeds = {}", array(speeds.iter().copied()));
            if *interpolation != Interpolation::default() {
                let _ = writeln!(out, "interpolation = \"{interpolation}\"");
            }
            if *extrapolation != Extrapolation::default() {
                let _ = writeln!(out, "extrapolation = \"{extrapolation}\"");
            }
            for (k, name) in names.iter().enumerate() {
                let col = coefficients.iter().map(|c| c.to_array()[k]);
                if col.clone().any(|v| v != 0.0) {
                    let _ = writeln!(out, "{name} = {}", array(col));
                }
            }
        }
        BearingLaw::ShortJournal(j) => {
            let _ = writeln!(out, "model = \"short-journal\"");
            let _ = writeln!(out, "diameter = {}", num(j.diameter));
            let _ = writeln!(out, "length = {}", num(j.length));
            let _ = writeln!(out, "clearance = {}", num(j.clearance));
            let _ = writeln!(out, "viscosity = {}", num(j.viscosity));
            // A load from the rotor's weight is recomputed when the file is read.
            if j.load_source == JournalLoad::Given {
                let _ = writeln!(out, "load = {}", num(-j.load[1]));
            }
        }
    }
}
