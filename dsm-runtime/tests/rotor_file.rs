//! Rotor files: the shipped examples load with the right data, every kind of mistake is
//! reported on one line with file, line, key and value, and no input makes the loader panic. Needs the `io` feature.
#![cfg(feature = "io")]

use approx::assert_relative_eq;
use dsm_runtime::{
    BeamTheory, Bearing, BearingCoefficients, BearingLaw, Disk, Material, Rotor, RotorError,
    RotorFileError, ShaftElement, Support, SupportKind, Unbalance,
};
use proptest::prelude::*;

fn rotors_dir() -> String {
    format!("{}/../rotors", env!("CARGO_MANIFEST_DIR"))
}

fn example(name: &str) -> Rotor {
    let path = format!("{}/{name}.toml", rotors_dir());
    Rotor::from_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

const EXAMPLES: [&str; 5] = [
    "raffa-vatta-fig4",
    "nelson-mcvaugh-rayleigh",
    "nelson-mcvaugh",
    "kikuchi-three-disk",
    "motor-pump-train",
];

// ---------------------------------------------------------------- the examples

#[test]
fn raffa_vatta_fig4_loads() {
    let r = example("raffa-vatta-fig4");
    assert_eq!(r.name(), "raffa-vatta-fig4");
    assert_eq!(r.elements().len(), 2);
    assert_eq!(r.node_count(), 3);
    let e = &r.elements()[0];
    assert_eq!(e.theory, BeamTheory::Timoshenko);
    assert_eq!((e.length, e.od, e.id), (0.6, 0.02, 0.0));
    assert_eq!(r.elements()[1].length, 0.3);
    assert_eq!(e.material.e, 2.06e11);
    assert_eq!(e.material.rho, 7800.0);
    assert_relative_eq!(e.material.g, 2.06e11 / 2.6, max_relative = 1e-15);
    // Cowper's solid-circle value 6 (1 + nu) / (7 + 6 nu).
    assert_relative_eq!(e.kappa, 7.8 / 8.8, max_relative = 1e-15);
    assert_eq!(r.supports().len(), 2);
    assert_eq!(
        (r.supports()[0].node, r.supports()[0].kind),
        (0, SupportKind::Pinned)
    );
    assert_eq!(
        (r.supports()[1].node, r.supports()[1].kind),
        (1, SupportKind::Pinned)
    );
    assert!(r.bearings().is_empty());
    assert_eq!(r.disks().len(), 1);
    let d = r.disks()[0];
    assert_eq!((d.node, d.mass, d.jd, d.ip), (2, 15.4017, 0.24065, 0.48130));
    assert_eq!(r.unbalances().len(), 1);
    assert_eq!(
        (
            r.unbalances()[0].node,
            r.unbalances()[0].me,
            r.unbalances()[0].phase
        ),
        (2, 1.0e-4, 0.0)
    );
    assert_relative_eq!(r.node_positions()[2], 0.9, max_relative = 1e-15);
}

#[test]
fn nelson_mcvaugh_loads() {
    for (name, theory) in [
        ("nelson-mcvaugh", BeamTheory::Timoshenko),
        ("nelson-mcvaugh-rayleigh", BeamTheory::Rayleigh),
    ] {
        let r = example(name);
        assert_eq!(r.elements().len(), 18, "{name}");
        assert!(r.elements().iter().all(|e| e.theory == theory), "{name}");
        let total: f64 = r.elements().iter().map(|e| e.length).sum();
        assert_relative_eq!(total, 0.3581, max_relative = 1e-12);
        assert_eq!((r.elements()[6].od, r.elements()[6].id), (0.066, 0.0304));
        assert_eq!((r.elements()[17].od, r.elements()[17].id), (0.0406, 0.0304));
        assert_eq!(r.elements()[0].material.e, 2.078e11);
        assert_eq!(r.disks().len(), 1);
        assert_eq!((r.disks()[0].node, r.disks()[0].mass), (4, 1.401));
        assert_eq!(r.bearings().len(), 2);
        assert_eq!(r.bearings()[0].node, 10);
        assert_eq!(r.bearings()[1].node, 14);
        let BearingLaw::Constant(c) = r.bearings()[1].law else {
            panic!("constant bearing")
        };
        assert_eq!(
            (c.kxx, c.kxy, c.kyx, c.kyy),
            (3.503e7, -0.876e7, -0.876e7, 3.503e7)
        );
        assert_eq!((c.cxx, c.cxy, c.cyx, c.cyy), (1.752e3, 0.0, 0.0, 1.752e3));
        assert!(!r.is_isotropic());
        assert!(r.supports().is_empty());
        assert_eq!(
            (r.unbalances()[0].node, r.unbalances()[0].me),
            (4, 1.401e-4)
        );
    }
}

#[test]
fn kikuchi_three_disk_loads() {
    let r = example("kikuchi-three-disk");
    assert_eq!(r.elements().len(), 6);
    assert!(r.elements().iter().all(|e| e.kappa == 0.680272108843537));
    assert_relative_eq!(r.node_positions()[6], 1.062, max_relative = 1e-12);
    assert_eq!(
        r.disks().iter().map(|d| d.node).collect::<Vec<_>>(),
        [2, 3, 4]
    );
    assert!(r
        .disks()
        .iter()
        .all(|d| (d.mass, d.jd, d.ip) == (13.47, 0.0511, 0.102)));
    assert_eq!(
        r.bearings().iter().map(|b| b.node).collect::<Vec<_>>(),
        [1, 5]
    );
    let c = r.bearings()[0].at(100.0);
    assert_eq!(
        (c.kxx, c.kyy, c.kxy, c.cxx, c.cyy),
        (1.0e7, 5.0e6, 0.0, 2.0e3, 2.0e3)
    );
    assert_eq!((r.unbalances().len(), r.unbalances()[0].me), (1, 1.347e-4));
}

#[test]
fn examples_round_trip_through_the_writer() {
    for name in EXAMPLES {
        let r = example(name);
        let text = r.to_toml_string();
        let back =
            Rotor::from_toml_str(&text, "written.toml").unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(back, r, "{name}:\n{text}");
        // Writing is deterministic, so a second round trip gives the same text.
        assert_eq!(back.to_toml_string(), text);
    }
}

#[test]
fn writer_round_trips_shear_modulus_tables_overrides_and_phase() {
    let text = r#"
name = "odd one"
description = "G instead of nu; a \"quoted\" word\nsecond line, Lagerung über Öl"
beam = "euler-bernoulli"
[materials."my steel"]
E = 2.0e11
rho = 7850
G = 7.7e10
[[shaft]]
length = 0.3
od = 0.04
id = 0.01
material = "my steel"
kappa = 0.8
beam = "shear"
[[shaft]]
length = 0.2
od = 0.03
material = "my steel"
[[bearing]]
node = 0
speeds = [0.0, 100.0, 200.0]
kxx = [1e7, 2e7, 3e7]
cyx = [-1.0, 0.0, 1.0]
[[support]]
node = 2
kind = "clamped"
[[unbalance]]
node = 1
me = 2e-5
phase = 1.5707963267948966
"#;
    let r = Rotor::from_toml_str(text, "odd.toml").unwrap_or_else(|e| panic!("{e}"));
    assert_relative_eq!(
        r.elements()[0].material.nu,
        2.0e11 / (2.0 * 7.7e10) - 1.0,
        max_relative = 1e-15
    );
    assert_eq!(r.elements()[0].theory, BeamTheory::Shear);
    assert_eq!(r.elements()[1].theory, BeamTheory::EulerBernoulli);
    assert_eq!(
        r.description(),
        Some("G instead of nu; a \"quoted\" word\nsecond line, Lagerung über Öl")
    );
    let c = r.bearings()[0].at(150.0);
    assert_relative_eq!(c.kxx, 2.5e7, max_relative = 1e-15);
    assert_relative_eq!(c.cyx, 0.5, max_relative = 1e-15);
    assert_eq!(r.supports()[0].kind, SupportKind::Clamped);
    let back =
        Rotor::from_toml_str(&r.to_toml_string(), "w.toml").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back, r);
}

// ---------------------------------------------------------------- mistakes

const BASE: &str = r#"name = "t"

[materials.steel]
E = 2.1e11
rho = 7800.0
nu = 0.3

[[shaft]]
length = 0.5
od = 0.05
material = "steel"

[[shaft]]
length = 0.5
od = 0.05
material = "steel"

[[bearing]]
node = 0
kxx = 1e7
kyy = 1e7

[[support]]
node = 2
kind = "pinned"
"#;

/// `BASE` with `from` replaced by `to` (which must occur once).
fn edit(from: &str, to: &str) -> String {
    assert_eq!(
        BASE.matches(from).count(),
        1,
        "{from:?} must occur once in BASE"
    );
    BASE.replacen(from, to, 1)
}

fn error(text: &str) -> RotorFileError {
    match Rotor::from_toml_str(text, "t.toml") {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e,
    }
}

fn message(text: &str) -> String {
    let e = error(text);
    let m = e.to_string();
    assert!(!m.contains('\n'), "not one line: {m}");
    m
}

#[test]
fn base_is_valid() {
    let r = Rotor::from_toml_str(BASE, "t.toml").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.elements().len(), 2);
}

#[test]
fn malformed_toml_names_its_line() {
    let e = error(&edit(
        "od = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
        "od = 0.05\nmaterial = \"steel\n\n[[bearing]]",
    ));
    assert!(matches!(e, RotorFileError::Syntax { line: 16, .. }), "{e}");
    // The wording after "malformed TOML:" is the toml crate's; these pin what docs/rotor-file.md shows.
    assert_eq!(
        e.to_string(),
        "t.toml:16: malformed TOML: invalid basic string"
    );
    assert_eq!(
        message(&edit("rho = 7800.0", "rho = = 7800.0")),
        "t.toml:5: malformed TOML: invalid string; expected `\"`, `'`"
    );
    assert_eq!(
        message(&edit("nu = 0.3", "nu = 0.3\nnu = 0.3")),
        "t.toml:7: malformed TOML: duplicate key `nu` in table `materials.steel`"
    );
}

#[test]
fn unknown_keys_anywhere() {
    assert_eq!(
        message(&edit("name = \"t\"", "name = \"t\"\nspeed = 3")),
        "t.toml:2: speed = 3: unknown key (expected one of: name, description, beam, materials, shaft, disk, bearing, support, unbalance, coupling, torsional_support, thrust, point_mass, support_node)"
    );
    assert_eq!(
        message(&edit("rho = 7800.0", "rho = 7800.0\nrh0 = 1")),
        "t.toml:6: materials.steel.rh0 = 1: unknown key (expected one of: E, rho, nu, G; did you mean `rho`?)"
    );
    assert_eq!(
        message(&edit("length = 0.5\nod = 0.05\nmaterial = \"steel\"\n\n[[bearing]]", "length = 0.5\nOD = 0.05\nmaterial = \"steel\"\n\n[[bearing]]")),
        "t.toml:15: shaft[1].OD = 0.05: unknown key (expected one of: length, od, id, material, kappa, beam, axial_force, torque; did you mean `od`?)"
    );
    assert_eq!(
        message(&edit("kyy = 1e7", "kyy = 1e7\nkzz = 1e7")),
        "t.toml:22: bearing[0].kzz = 1e7: unknown key (expected one of: node, speeds, interpolation, extrapolation, kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy, support, mxx, mxy, myx, myy, model, diameter, length, clearance, viscosity, load)"
    );
    assert_eq!(
        message(&edit(
            "kind = \"pinned\"",
            "kind = \"pinned\"\nstiffness = 1e9"
        )),
        "t.toml:26: support[0].stiffness = 1e9: unknown key (expected one of: node, kind)"
    );
}

#[test]
fn missing_required_keys() {
    assert_eq!(
        message(&edit("name = \"t\"\n", "")),
        "t.toml:1: top level: missing key `name` (a short name for the rotor)"
    );
    assert_eq!(
        message(&edit(
            "length = 0.5\nod = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            "length = 0.5\nmaterial = \"steel\"\n\n[[bearing]]"
        )),
        "t.toml:13: shaft[1]: missing key `od` (outer diameter [m])"
    );
    assert_eq!(
        message(&edit("E = 2.1e11\n", "")),
        "t.toml:3: materials.steel: missing key `E` (Young's modulus [Pa])"
    );
    assert_eq!(
        message(&edit("node = 2\n", "")),
        "t.toml:23: support[0]: missing key `node` (node index, 0 = left end)"
    );
    assert_eq!(
        message(&format!(
            "{BASE}\n[[disk]]\nnode = 1\nmass = 3.0\nJd = 0.1\n"
        )),
        "t.toml:27: disk[0]: missing key `Ip` (polar mass moment of inertia [kg m^2])"
    );
    assert_eq!(
        message(&format!("{BASE}\n[[unbalance]]\nnode = 1\n")),
        "t.toml:27: unbalance[0]: missing key `me` (mass times eccentricity [kg m])"
    );
}

#[test]
fn mistyped_values() {
    assert_eq!(
        message(&edit(
            "od = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            "od = \"0.05\"\nmaterial = \"steel\"\n\n[[bearing]]"
        )),
        "t.toml:15: shaft[1].od = \"0.05\": expected a number, found a string"
    );
    assert_eq!(
        message(&edit(
            "material = \"steel\"\n\n[[bearing]]",
            "material = 1\n\n[[bearing]]"
        )),
        "t.toml:16: shaft[1].material = 1: expected a string, found an integer"
    );
    assert_eq!(
        message(&edit("node = 0", "node = 0.0")),
        "t.toml:19: bearing[0].node = 0.0: expected an integer (a node index), found a float"
    );
    assert_eq!(
        message(&edit("name = \"t\"", "name = 5")),
        "t.toml:1: name = 5: expected a string, found an integer"
    );
    assert_eq!(
        message(&edit("kxx = 1e7", "kxx = true")),
        "t.toml:20: bearing[0].kxx = true: expected a number, found a boolean"
    );
    assert_eq!(
        message("name = \"t\"\nshaft = 3\n"),
        "t.toml:2: shaft = 3: expected an array of tables ([[shaft]]), found an integer"
    );
    assert_eq!(
        message(&edit("rho = 7800.0", "rho = 1979-05-27")),
        "t.toml:5: materials.steel.rho = 1979-05-27: expected a number, found a date-time"
    );
    assert_eq!(
        message("name = \"t\"\nmaterials = 1\n"),
        "t.toml:2: materials = 1: expected a table of materials ([materials.NAME]), found an integer"
    );
    assert_eq!(
        message(&edit("node = 0", "node = -1")),
        "t.toml:19: bearing[0].node = -1: a node index must not be negative"
    );
}

#[test]
fn non_positive_or_non_finite_sizes_and_moduli() {
    let cases = [
        (
            "length = 0.5\nod = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            "length = 0.0\nod = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            "t.toml:14: shaft[1].length = 0.0: must be positive",
        ),
        (
            "od = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            "od = -0.02\nmaterial = \"steel\"\n\n[[bearing]]",
            "t.toml:15: shaft[1].od = -0.02: must be positive",
        ),
        (
            "od = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            "od = nan\nmaterial = \"steel\"\n\n[[bearing]]",
            "t.toml:15: shaft[1].od = nan: must be a finite number",
        ),
        (
            "length = 0.5\nod = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            "length = inf\nod = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            "t.toml:14: shaft[1].length = inf: must be a finite number",
        ),
        (
            "E = 2.1e11",
            "E = -2.1e11",
            "t.toml:4: materials.steel.E = -2.1e11: must be positive",
        ),
        (
            "rho = 7800.0",
            "rho = 0",
            "t.toml:5: materials.steel.rho = 0: must be positive",
        ),
        (
            "rho = 7800.0",
            "rho = +inf",
            "t.toml:5: materials.steel.rho = +inf: must be a finite number",
        ),
        (
            "nu = 0.3",
            "G = -8e10",
            "t.toml:6: materials.steel.G = -8e10: must be positive",
        ),
    ];
    for (from, to, want) in cases {
        assert_eq!(message(&edit(from, to)), want);
    }
}

#[test]
fn bore_not_smaller_than_outer_diameter() {
    assert_eq!(
        message(&edit(
            "od = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            "od = 0.05\nid = 0.05\nmaterial = \"steel\"\n\n[[bearing]]"
        )),
        "t.toml:16: shaft[1].id = 0.05: must be smaller than od"
    );
    assert_eq!(
        message(&edit(
            "od = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            "od = 0.05\nid = -0.01\nmaterial = \"steel\"\n\n[[bearing]]"
        )),
        "t.toml:16: shaft[1].id = -0.01: must not be negative"
    );
}

#[test]
fn negative_or_non_finite_mass_and_inertia() {
    let disk = |m: &str, jd: &str, ip: &str| {
        format!("{BASE}\n[[disk]]\nnode = 1\nmass = {m}\nJd = {jd}\nIp = {ip}\n")
    };
    assert_eq!(
        message(&disk("-1.0", "0.1", "0.2")),
        "t.toml:29: disk[0].mass = -1.0: must not be negative"
    );
    assert_eq!(
        message(&disk("1.0", "nan", "0.2")),
        "t.toml:30: disk[0].Jd = nan: must be a finite number"
    );
    assert_eq!(
        message(&disk("1.0", "0.1", "-inf")),
        "t.toml:31: disk[0].Ip = -inf: must be a finite number"
    );
    let unb = |me: &str, phase: &str| {
        format!("{BASE}\n[[unbalance]]\nnode = 1\nme = {me}\nphase = {phase}\n")
    };
    assert_eq!(
        message(&unb("-1e-4", "0")),
        "t.toml:29: unbalance[0].me = -1e-4: must not be negative"
    );
    assert_eq!(
        message(&unb("1e-4", "nan")),
        "t.toml:30: unbalance[0].phase = nan: must be a finite number"
    );
}

#[test]
fn poisson_ratio_out_of_range() {
    assert_eq!(
        message(&edit("nu = 0.3", "nu = 0.5")),
        "t.toml:6: materials.steel.nu = 0.5: must lie in (-1, 0.5)"
    );
    assert_eq!(
        message(&edit("nu = 0.3", "nu = -1")),
        "t.toml:6: materials.steel.nu = -1: must lie in (-1, 0.5)"
    );
    assert_eq!(
        message(&edit("nu = 0.3", "G = 2e10")),
        "t.toml:6: materials.steel.G = 2e10: implies a Poisson's ratio E/(2G) - 1 outside (-1, 0.5)"
    );
}

#[test]
fn shear_coefficient_not_positive() {
    assert_eq!(
        message(&edit(
            "od = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            "od = 0.05\nkappa = 0\nmaterial = \"steel\"\n\n[[bearing]]"
        )),
        "t.toml:16: shaft[1].kappa = 0: must be positive"
    );
}

#[test]
fn axial_force_is_read_and_bad_values_are_named() {
    let with = |p: &str| {
        edit(
            "od = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
            &format!("od = 0.05\naxial_force = {p}\nmaterial = \"steel\"\n\n[[bearing]]"),
        )
    };
    let r = Rotor::from_toml_str(&with("-2.5e4"), "t.toml").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.elements()[1].axial_force, -2.5e4);
    assert_eq!(r.elements()[0].axial_force, 0.0);
    // Written back, read again: the same rotor.
    let again =
        Rotor::from_toml_str(&r.to_toml_string(), "u.toml").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(again.elements()[1].axial_force, -2.5e4);
    assert_eq!(
        message(&with("nan")),
        "t.toml:16: shaft[1].axial_force = nan: must be a finite number"
    );
    assert_eq!(
        message(&with("-inf")),
        "t.toml:16: shaft[1].axial_force = -inf: must be a finite number"
    );
    // The element's clamped-clamped buckling load is 4 pi^2 EJ/l^2 = 4.0e7 N here (Timoshenko
    // by Engesser: a little less).
    assert_eq!(
        message(&with("-1e9")),
        "t.toml:16: shaft[1].axial_force = -1e9: a compression must stay below the element's clamped-clamped buckling load 4 pi^2 EJ/l^2 (with shear: Engesser's 4 pi^2 EJ/(l^2 + 4 pi^2 EJ/(kappa G A))); at or above it the rotor buckles"
    );
    assert_eq!(
        message(&with("\"big\"")),
        "t.toml:16: shaft[1].axial_force = \"big\": expected a number, found a string"
    );
}

#[test]
fn both_or_neither_of_nu_and_g() {
    assert_eq!(
        message(&edit("nu = 0.3", "nu = 0.3\nG = 8e10")),
        "t.toml:7: materials.steel.G = 8e10: give either nu or G, not both"
    );
    assert_eq!(
        message(&edit("nu = 0.3\n", "")),
        "t.toml:3: materials.steel: missing key `nu` (Poisson's ratio [-]; or give the shear modulus G [Pa])"
    );
}

#[test]
fn unknown_material_beam_theory_and_support_kind() {
    assert_eq!(
        message(&edit(
            "material = \"steel\"\n\n[[bearing]]",
            "material = \"stee1\"\n\n[[bearing]]"
        )),
        "t.toml:16: shaft[1].material = \"stee1\": unknown material (expected one of: steel)"
    );
    assert_eq!(
        message(&edit("name = \"t\"", "name = \"t\"\nbeam = \"bernoulli\"")),
        "t.toml:2: beam = \"bernoulli\": unknown beam theory (expected euler-bernoulli, shear, rayleigh or timoshenko)"
    );
    assert_eq!(
        message(&edit("material = \"steel\"\n\n[[bearing]]", "material = \"steel\"\nbeam = \"Timoshenko\"\n\n[[bearing]]")),
        "t.toml:17: shaft[1].beam = \"Timoshenko\": unknown beam theory (expected euler-bernoulli, shear, rayleigh or timoshenko)"
    );
    assert_eq!(
        message(&edit("kind = \"pinned\"", "kind = \"fixed\"")),
        "t.toml:25: support[0].kind = \"fixed\": unknown support kind (expected pinned or clamped)"
    );
}

#[test]
fn node_indices_out_of_range() {
    let e = error(&edit("node = 2\nkind", "node = 3\nkind"));
    assert!(
        matches!(
            &e,
            RotorFileError::Rotor {
                source: RotorError::NodeOutOfRange {
                    node: 3,
                    last: 2,
                    ..
                },
                ..
            }
        ),
        "{e}"
    );
    assert_eq!(e.to_string(), "t.toml:24: support[0].node = 3: support node 3 is out of range (the rotor has nodes 0 to 2)");
    assert_eq!(
        message(&format!("{BASE}\n[[unbalance]]\nnode = 1\nme = 1e-4\n[[unbalance]]\nnode = 7\nme = 1e-4\n")),
        "t.toml:31: unbalance[1].node = 7: unbalance node 7 is out of range (the rotor has nodes 0 to 2)"
    );
}

#[test]
fn support_and_bearing_on_one_node_and_duplicate_supports() {
    assert_eq!(
        message(&edit("node = 2\nkind", "node = 0\nkind")),
        "t.toml:24: support[0].node = 0: node 0 has both a rigid support and a bearing; a bearing on a rigid support has no effect, remove one"
    );
    assert_eq!(
        message(&format!(
            "{BASE}\n[[support]]\nnode = 2\nkind = \"clamped\"\n"
        )),
        "t.toml:28: support[1].node = 2: node 2 has more than one rigid support"
    );
}

#[test]
fn a_rotor_without_elements() {
    assert_eq!(
        message("name = \"empty\"\n[materials.steel]\nE = 2e11\nrho = 7800\nnu = 0.3\n"),
        "t.toml:1: shaft: the rotor has no shaft elements"
    );
    assert_eq!(
        message("name = \"empty\"\nshaft = []\n"),
        "t.toml:2: shaft = []: the rotor has no shaft elements"
    );
}

#[test]
fn non_finite_bearing_coefficients() {
    assert_eq!(
        message(&edit("kxx = 1e7", "kxx = nan")),
        "t.toml:20: bearing[0].kxx = nan: must be a finite number"
    );
    assert_eq!(
        message(&edit(
            "kxx = 1e7\nkyy = 1e7",
            "speeds = [0, 100]\nkxx = [1e7, inf]"
        )),
        "t.toml:21: bearing[0].kxx[1] = inf: must be a finite number"
    );
}

#[test]
fn bad_speed_tables() {
    let table = |rows: &str| edit("kxx = 1e7\nkyy = 1e7", rows);
    assert_eq!(
        message(&table("speeds = [0, 100, 200]\nkxx = [1e7, 2e7]")),
        "t.toml:21: bearing[0].kxx = [1e7, 2e7]: 2 values, but speeds has 3"
    );
    assert_eq!(
        message(&table("speeds = [0, 200, 100]\nkxx = [1e7, 2e7, 3e7]")),
        "t.toml:20: bearing[0].speeds[2] = 100: speeds must be strictly ascending"
    );
    assert_eq!(
        message(&table("speeds = [0, 100, 100]\nkxx = [1e7, 2e7, 3e7]")),
        "t.toml:20: bearing[0].speeds[2] = 100: speeds must be strictly ascending"
    );
    assert_eq!(
        message(&table("speeds = [0, 100]\nkxx = [1e7, 2e7]\nkyy = 1e7")),
        "t.toml:22: bearing[0].kyy = 1e7: a single value in a bearing with a speed table: give 2 values, one per speed"
    );
    assert_eq!(
        message(&table("kxx = [1e7, 2e7]")),
        "t.toml:20: bearing[0].kxx = [1e7, 2e7]: an array of values needs a speed table: add speeds = [...] [rad/s]"
    );
    assert_eq!(
        message(&table("speeds = []")),
        "t.toml:20: bearing[0].speeds = []: the speed table is empty"
    );
    assert_eq!(
        message(&table("speeds = [0, nan]\nkxx = [1e7, 2e7]")),
        "t.toml:20: bearing[0].speeds[1] = nan: must be a finite number"
    );
    assert_eq!(
        message(&table("speeds = [0, \"fast\"]\nkxx = [1e7, 2e7]")),
        "t.toml:20: bearing[0].speeds[1] = \"fast\": expected a number, found a string"
    );
}

#[test]
fn bad_interpolation_keys() {
    let table = |rows: &str| edit("kxx = 1e7\nkyy = 1e7", rows);
    assert_eq!(
        message(&table("speeds = [0, 100]\ninterpolation = \"cubic\"\nkxx = [1e7, 2e7]")),
        "t.toml:21: bearing[0].interpolation = \"cubic\": unknown interpolation (expected linear or pchip)"
    );
    assert_eq!(
        message(&table("speeds = [0, 100]\nextrapolation = \"constant\"\nkxx = [1e7, 2e7]")),
        "t.toml:21: bearing[0].extrapolation = \"constant\": unknown extrapolation (expected hold or linear)"
    );
    assert_eq!(
        message(&table("kxx = 1e7\ninterpolation = \"pchip\"")),
        "t.toml:21: bearing[0].interpolation = \"pchip\": only a speed table is interpolated: add speeds = [...] [rad/s] or remove it"
    );
}

#[test]
fn pchip_table_with_linear_extrapolation_reads_and_round_trips() {
    let text = edit(
        "kxx = 1e7\nkyy = 1e7",
        "speeds = [0.0, 1.0, 3.0, 4.0]\ninterpolation = \"pchip\"\nextrapolation = \"linear\"\nkxx = [0.0, 2.0, 3.0, 7.0]",
    );
    let r = Rotor::from_toml_str(&text, "t.toml").unwrap_or_else(|e| panic!("{e}"));
    // SciPy: PchipInterpolator([0, 1, 3, 4], [0, 2, 3, 7])(2.0) and its end slope 5.1666...
    assert_relative_eq!(
        r.bearings()[0].at(2.0).kxx,
        2.471042471042471,
        max_relative = 1e-14
    );
    assert_relative_eq!(
        r.bearings()[0].at(5.0).kxx,
        12.166666666666668,
        max_relative = 1e-14
    );
    let back =
        Rotor::from_toml_str(&r.to_toml_string(), "w.toml").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back, r);
}

#[test]
fn a_missing_file_names_its_path() {
    let path = format!("{}/no-such-rotor.toml", rotors_dir());
    let e = Rotor::from_file(&path).unwrap_err();
    assert!(matches!(e, RotorFileError::Io { .. }));
    let m = e.to_string();
    assert!(
        m.starts_with(&format!("{path}: cannot read the rotor file: ")),
        "{m}"
    );
}

#[test]
fn errors_expose_line_and_key() {
    let e = error(&edit(
        "od = 0.05\nmaterial = \"steel\"\n\n[[bearing]]",
        "od = -0.02\nmaterial = \"steel\"\n\n[[bearing]]",
    ));
    assert_eq!(e.line(), Some(15));
    assert_eq!(e.key(), Some("shaft[1].od"));
}

// ---------------------------------------------------------------- no panics

fn mutate(text: &str, ops: &[(u8, usize, String)]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for (op, at, s) in ops {
        let n = chars.len();
        let i = if n == 0 { 0 } else { at % (n + 1) };
        match op % 5 {
            0 => {
                chars.drain(i..(i + 1 + at % 7).min(n));
            }
            1 => {
                chars.splice(i..i, s.chars());
            }
            2 => {
                // Replace the token at i with s, the way a careless edit would.
                let end = (i..n).find(|&j| chars[j].is_whitespace()).unwrap_or(n);
                chars.splice(i..end, s.chars());
            }
            3 => {
                // Duplicate a line.
                let start = chars[..i]
                    .iter()
                    .rposition(|&c| c == '\n')
                    .map_or(0, |p| p + 1);
                let end = (i..n).find(|&j| chars[j] == '\n').map_or(n, |j| j + 1);
                let line: Vec<char> = chars[start..end].to_vec();
                chars.splice(start..start, line);
            }
            _ => {
                let end = (i..n).find(|&j| chars[j].is_whitespace()).unwrap_or(n);
                let num = [
                    "-1",
                    "0",
                    "nan",
                    "inf",
                    "1e308",
                    "-0.0",
                    "99",
                    "9223372036854775807",
                    "[]",
                    "[1,2]",
                    "\"x\"",
                ];
                chars.splice(i..end, num[at % num.len()].chars());
            }
        }
    }
    chars.into_iter().collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,300}") {
        let _ = Rotor::from_toml_str(&text, "fuzz.toml");
    }

    #[test]
    fn toml_shaped_text_never_panics(text in "([a-z\\[\\]\\.=\" \n0-9-]|name|shaft|node|speeds|kxx|\\[\\[bearing\\]\\]){0,80}") {
        let _ = Rotor::from_toml_str(&text, "fuzz.toml");
    }

    #[test]
    fn mutated_examples_never_panic(
        which in 0usize..EXAMPLES.len(),
        ops in prop::collection::vec((any::<u8>(), any::<usize>(), "\\PC{0,6}"), 1..6),
    ) {
        let path = format!("{}/{}.toml", rotors_dir(), EXAMPLES[which]);
        let text = std::fs::read_to_string(path).unwrap();
        let mutated = mutate(&text, &ops);
        if let Err(e) = Rotor::from_toml_str(&mutated, "fuzz.toml") {
            let m = e.to_string();
            prop_assert!(!m.contains('\n'), "{}", m);
            prop_assert!(m.starts_with("fuzz.toml:"), "{}", m);
        } else if let Ok(r) = Rotor::from_toml_str(&mutated, "fuzz.toml") {
            // Whatever loads also writes and reads back the same.
            let back = Rotor::from_toml_str(&r.to_toml_string(), "w.toml");
            prop_assert_eq!(back.ok(), Some(r));
        }
    }
}

fn finite_positive() -> impl Strategy<Value = f64> {
    prop::num::f64::POSITIVE.prop_filter("finite", |x| x.is_finite())
}

fn finite_any() -> impl Strategy<Value = f64> {
    prop::num::f64::ANY.prop_filter("finite", |x| x.is_finite())
}

prop_compose! {
    fn material()(e in finite_positive(), rho in finite_positive(), nu in -0.999f64..0.499,
                  by_g in any::<bool>()) -> Material {
        let m = Material::with_poisson(e, rho, nu).unwrap();
        if by_g { Material::with_shear_modulus(e, rho, m.g).unwrap_or(m) } else { m }
    }
}

prop_compose! {
    fn element(materials: Vec<Material>)(
        length in finite_positive(), od in finite_positive(), ratio in 0.0f64..0.999,
        which in 0usize..materials.len(), kappa in prop::option::of(finite_positive()),
        theory in 0usize..4,
    ) -> ShaftElement {
        ShaftElement::new(length, od, od * ratio, materials[which], kappa, BeamTheory::ALL[theory]).unwrap()
    }
}

prop_compose! {
    fn coefficients()(c in prop::array::uniform8(finite_any())) -> BearingCoefficients {
        BearingCoefficients::from_array(c)
    }
}

prop_compose! {
    fn rotor()(materials in prop::collection::vec(material(), 1..3))(
        elements in prop::collection::vec(element(materials), 1..5),
        masses in prop::collection::vec((finite_positive(), finite_positive(), finite_positive()), 0..3),
        constant in coefficients(),
        table in prop::collection::vec((finite_any(), coefficients()), 1..4),
        unbalances in prop::collection::vec((finite_positive(), finite_any()), 0..3),
        clamped in any::<bool>(),
    ) -> Rotor {
        let n = elements.len();
        let disks = masses.iter().enumerate()
            .map(|(i, &(m, jd, ip))| Disk::new(i.min(n), m, jd, ip).unwrap()).collect();
        let mut speeds: Vec<f64> = table.iter().map(|t| t.0).collect();
        speeds.sort_by(f64::total_cmp);
        speeds.dedup();
        let coefficients = table.iter().take(speeds.len()).map(|t| t.1).collect();
        let bearings = vec![
            Bearing::constant(0, constant).unwrap(),
            Bearing::table(n, speeds, coefficients).unwrap(),
        ];
        let kind = if clamped { SupportKind::Clamped } else { SupportKind::Pinned };
        let supports = if n > 1 { vec![Support { node: 1, kind }] } else { Vec::new() };
        let unbalances = unbalances.iter().enumerate()
            .map(|(i, &(me, phase))| Unbalance::new(i.min(n), me, phase).unwrap()).collect();
        Rotor::new("random", elements, disks, bearings, supports, unbalances)
            .unwrap()
            .with_description(Some("generated\n\"rotor\"".to_string()))
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// Any valid rotor, with awkward floats anywhere, is written and read back exactly.
    #[test]
    fn writer_round_trips_any_valid_rotor(r in rotor()) {
        let text = r.to_toml_string();
        let back = Rotor::from_toml_str(&text, "w.toml");
        prop_assert!(back.is_ok(), "{}\n{}", back.unwrap_err(), text);
        prop_assert_eq!(back.unwrap(), r, "{}", text);
    }
}

/// Couplings and torsional supports: read, written back, and their mistakes named by key.
#[test]
fn couplings_and_torsional_supports() {
    let text = format!(
        "{BASE}\n[[coupling]]\nnode = 1\nstiffness = 5e4\nip_left = 0.01\nmass_right = 2.0\n\n\
         [[torsional_support]]\nnode = 0\n\n[[torsional_support]]\nnode = 2\nstiffness = 1e6\n"
    );
    let r = Rotor::from_toml_str(&text, "t.toml").unwrap_or_else(|e| panic!("{e}"));
    let c = r.couplings()[0];
    assert_eq!(
        (c.node, c.stiffness, c.damping, c.ip_left, c.ip_right),
        (1, 5e4, 0.0, 0.01, 0.0)
    );
    assert_eq!(c.mass_right, 2.0);
    assert_eq!(r.torsional_supports()[0].stiffness, None);
    assert_eq!(r.torsional_supports()[1].stiffness, Some(1e6));
    let back = Rotor::from_toml_str(&r.to_toml_string(), "w.toml").unwrap();
    assert_eq!(back, r);
    for (from, to, needles) in [
        (
            "stiffness = 5e4",
            "stiffness = 0",
            &["t.toml:", "coupling[0].stiffness = 0", "must be positive"][..],
        ),
        (
            "stiffness = 5e4",
            "stiffness = -1",
            &["coupling[0].stiffness = -1"][..],
        ),
        (
            "ip_left = 0.01",
            "ip_left = -0.01",
            &["coupling[0].ip_left = -0.01", "must not be negative"][..],
        ),
        (
            "node = 1\nstiffness",
            "node = 2\nstiffness",
            &["coupling[0].node = 2", "end of the train"][..],
        ),
        (
            "stiffness = 1e6",
            "stiffness = 0.0",
            &["torsional_support[1].stiffness = 0.0"][..],
        ),
        (
            "[[torsional_support]]\nnode = 0",
            "[[torsional_support]]\nnode = 1",
            &["torsional_support[0].node = 1", "coupling"][..],
        ),
        (
            "ip_left",
            "ip_lft",
            &["coupling[0].ip_lft", "did you mean `ip_left`"][..],
        ),
    ] {
        assert_eq!(text.matches(from).count(), 1, "{from}");
        let m = message(&text.replacen(from, to, 1));
        for n in needles {
            assert!(m.contains(n), "`{n}` not in: {m}");
        }
    }
}
