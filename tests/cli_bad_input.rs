//! Bad input on the command line, by running the `dsm` binary: every class of bad input gets one
//! line on stderr naming what is wrong (for rotor files: file, line, key and value) and exit
//! code 2. Also: piped output carries no progress-bar bytes.

mod support;

use support::{dsm, scratch};

fn fig4() -> String {
    format!(
        "{}/rotors/raffa-vatta-fig4.toml",
        env!("CARGO_MANIFEST_DIR")
    )
}

/// The Fig. 4 rotor file with `from` replaced by `to`, written to a scratch file.
fn edited(name: &str, from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(fig4()).unwrap();
    assert!(text.contains(from), "`{from}` not in the Fig. 4 file");
    let path = scratch("cli-bad-input").join(format!("{name}.toml"));
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    path.display().to_string()
}

/// Exit code 2 and one `error: ...` line on stderr containing every one of `needles`; nothing
/// on stdout. Returns the line.
fn bad(args: &[&str], needles: &[&str]) -> String {
    let o = dsm(args);
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: not one line: {err}");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in: {err}");
    }
    assert!(o.stdout.is_empty(), "{args:?}: output despite the error");
    err
}

#[test]
fn rotor_file_mistakes_name_file_line_key_and_value() {
    let cases: &[(&str, &str, &str, &[&str])] = &[
        (
            "malformed",
            "od = 0.02       # outer",
            "od = = 0.02 #",
            &["malformed TOML", ":16:"],
        ),
        (
            "unknown-key",
            "od = 0.02       # outer",
            "odd = 0.02 #",
            &[":16:", "shaft[0].odd", "unknown key"],
        ),
        (
            "missing-key",
            "od = 0.02       # outer",
            "# no od",
            &["shaft[0]", "missing key `od`"],
        ),
        (
            "mistyped",
            "od = 0.02       # outer",
            "od = \"0.02\" #",
            &[":16:", "shaft[0].od", "\"0.02\""],
        ),
        (
            "negative-length",
            "length = 0.6",
            "length = -0.6",
            &[":15:", "shaft[0].length", "-0.6"],
        ),
        (
            "zero-od",
            "od = 0.02       # outer",
            "od = 0.0 #",
            &[":16:", "shaft[0].od"],
        ),
        (
            "nan-modulus",
            "E = 2.06e11",
            "E = nan",
            &[":9:", "materials.steel.E", "nan"],
        ),
        (
            "bore",
            "od = 0.02       # outer",
            "od = 0.02\nid = 0.02 #",
            &[":17:", "shaft[0].id", "0.02"],
        ),
        (
            "poisson",
            "nu = 0.3",
            "nu = 0.5",
            &[":11:", "materials.steel.nu", "0.5"],
        ),
        (
            "kappa",
            "od = 0.02       # outer",
            "od = 0.02\nkappa = 0.0 #",
            &["shaft[0].kappa", "0.0"],
        ),
        (
            "axial-nan",
            "od = 0.02       # outer",
            "od = 0.02\naxial_force = nan #",
            &[":17:", "shaft[0].axial_force", "nan", "finite"],
        ),
        (
            "axial-buckling",
            "od = 0.02       # outer",
            "od = 0.02\naxial_force = -1e6 #",
            &[":17:", "shaft[0].axial_force", "-1e6", "buckling load"],
        ),
        (
            "axial-type",
            "od = 0.02       # outer",
            "od = 0.02\naxial_force = \"10 kN\" #",
            &[
                ":17:",
                "shaft[0].axial_force",
                "\"10 kN\"",
                "expected a number",
            ],
        ),
        (
            "negative-mass",
            "mass = 15.4017",
            "mass = -15.4017",
            &[":34:", "disk[0].mass", "-15.4017"],
        ),
        (
            "inertia",
            "Ip = 0.48130",
            "Ip = inf",
            &["disk[0].Ip", "inf"],
        ),
        (
            "material",
            "material = \"steel\"\n\n[[shaft]]\nlength = 0.3",
            "material = \"steal\"\n\n[[shaft]]\nlength = 0.3",
            &["shaft[0].material", "\"steal\"", "unknown material"],
        ),
        (
            "theory",
            "beam = \"timoshenko\"",
            "beam = \"timoshenk\"",
            &[":6:", "beam", "unknown beam theory"],
        ),
        (
            "node",
            "[[disk]]\nnode = 2",
            "[[disk]]\nnode = 7",
            &["disk[0].node", "7", "out of range"],
        ),
    ];
    for (name, from, to, needles) in cases {
        let path = edited(name, from, to);
        let mut n = vec![path.as_str()];
        n.extend_from_slice(needles);
        bad(&["critical", &path, "--count", "1"], &n);
    }
}

#[test]
fn rotors_that_make_no_sense_as_a_whole() {
    let text = std::fs::read_to_string(fig4()).unwrap();
    // No elements.
    let start = text.find("[[shaft]]").unwrap();
    let end = text.find("[[support]]").unwrap();
    let path = scratch("cli-bad-input").join("no-elements.toml");
    let no_shaft =
        format!("{}{}", &text[..start], &text[end..]).replace("node = 1\n", "node = 0\n");
    std::fs::write(&path, no_shaft).unwrap();
    let p = path.display().to_string();
    bad(&["critical", &p], &[&p, "no shaft elements"]);
    // A bearing on a supported node.
    let p = edited(
        "support-and-bearing",
        "[[disk]]",
        "[[bearing]]\nnode = 1\nkxx = 1e6\nkyy = 1e6\n\n[[disk]]",
    );
    bad(
        &["critical", &p],
        &[&p, "node 1", "both a rigid support and a bearing"],
    );
    // Bearing speed tables: unsorted, of unequal length.
    let table = |speeds: &str, kxx: &str| {
        format!("[[bearing]]\nnode = 2\nspeeds = {speeds}\nkxx = {kxx}\nkyy = {kxx}\n\n[[disk]]")
    };
    let p = edited(
        "unsorted",
        "[[disk]]",
        &table("[0.0, 200.0, 100.0]", "[1e6, 1e6, 1e6]"),
    );
    bad(&["critical", &p], &[&p, "bearing[0].speeds", "ascending"]);
    let p = edited(
        "unequal",
        "[[disk]]",
        &table("[0.0, 100.0]", "[1e6, 1e6, 1e6]"),
    );
    bad(&["critical", &p], &[&p, "bearing[0].kxx"]);
    // Every element below its own buckling load, the span between the supports past the
    // Euler load pi^2 EJ/L^2 = 4.4e4 N: the rotor buckles, named with the force.
    let p = edited(
        "buckled",
        "od = 0.02       # outer",
        "od = 0.02\naxial_force = -6e4 #",
    );
    for cmd in [
        vec!["critical", p.as_str()],
        vec!["whirl", p.as_str(), "--spin", "100"],
        vec!["campbell", p.as_str(), "--speeds", "0:100:2"],
        vec!["modes", p.as_str(), "--critical", "1f"],
    ] {
        bad(
            &cmd,
            &[
                &p,
                "the rotor buckles",
                "element 0",
                "axial_force = -60000 N",
            ],
        );
    }
    // A free-free rotor asked for critical speeds: rigid-body modes at zero, with the count.
    let free = text.replace("[[support]]\nnode = 0\nkind = \"pinned\"\n", "");
    let free = free.replace("[[support]]\nnode = 1\nkind = \"pinned\"\n", "");
    let path = scratch("cli-bad-input").join("free-free.toml");
    std::fs::write(&path, free).unwrap();
    let p = path.display().to_string();
    for cmd in ["critical", "whirl", "campbell", "modes"] {
        let extra: &[&str] = match cmd {
            "whirl" => &["--spin", "100"],
            "campbell" => &["--spins", "0:100:3"],
            "modes" => &["--critical", "1f"],
            _ => &[],
        };
        let mut args = vec![cmd, p.as_str()];
        args.extend_from_slice(extra);
        bad(&args, &["4 rigid-body mode(s) at zero speed"]);
    }
    // A missing file.
    bad(
        &["critical", "/nonexistent/rotor.toml"],
        &["/nonexistent/rotor.toml", "cannot read"],
    );
}

#[test]
fn ranges_empty_reversed_negative_or_too_large() {
    let f = fig4();
    for spec in [
        "300:100:5",
        "100:100:5",
        "-10:100:5",
        "0:nan:5",
        "0:100:0",
        "0:1e9:5",
        "0:100",
        "a:b:c",
    ] {
        bad(&["response", &f, "--speeds", spec], &[spec]);
        bad(&["campbell", &f, "--spins", spec], &[spec]);
    }
    bad(&["response", &f, "--speeds", "300:100:5"], &["reversed"]);
    bad(&["response", &f, "--speeds", "100:100:5"], &["empty"]);
    bad(
        &["response", &f, "--speed", "-5"],
        &["--speed -5", "negative"],
    );
    bad(&["response", &f, "--speed", "inf"], &["--speed inf"]);
    bad(&["whirl", &f, "--spin", "-5"], &["--spin -5"]);
    bad(&["whirl", &f, "--spin", "NaN"], &["--spin NaN"]);
    bad(
        &["modes", &f, "--whirl", "1", "--spin", "-1"],
        &["--spin -1"],
    );
    bad(&["critical", &f, "--max", "-5"], &["-5"]);
    bad(&["critical", &f, "--max", "1e300"], &["1e300"]);
}

#[test]
fn counts_zero_or_absurdly_large() {
    let f = fig4();
    bad(&["critical", &f, "--count", "0"], &["--count 0"]);
    bad(
        &["critical", &f, "--count", "1001"],
        &["--count 1001", "1000"],
    );
    bad(
        &["critical", &f, "--count", "99999999999999999999999"],
        &["99999999999999999999999"],
    );
    bad(
        &["whirl", &f, "--spin", "10", "--count", "0"],
        &["--count 0"],
    );
    bad(
        &["campbell", &f, "--spins", "0:10:2", "--count", "0"],
        &["--count 0"],
    );
    bad(
        &["campbell", &f, "--spins", "0:10:2", "--count", "5000"],
        &["--count 5000"],
    );
    bad(&["modes", &f, "--critical", "0"], &["--critical"]);
    bad(&["modes", &f, "--critical", "5000"], &["--critical 5000"]);
    bad(
        &["modes", &f, "--critical", "1", "--points", "0"],
        &["--points 0"],
    );
    bad(
        &["modes", &f, "--critical", "1", "--points", "100000"],
        &["--points 100000"],
    );
    bad(
        &["response", &f, "--speed", "10", "--node", "3"],
        &["--node 3", "out of range"],
    );
    bad(&["critical", &f, "--count", "-1"], &["-1"]);
}

#[test]
fn undamped_rotor_driven_exactly_at_a_critical_speed() {
    let f = fig4();
    let o = dsm(&[
        "critical",
        &f,
        "--count",
        "2",
        "--direction",
        "forward",
        "--json",
    ]);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for c in v["critical_speeds"].as_array().unwrap() {
        let w = c["speed"].as_f64().unwrap();
        let ws = format!("{w}");
        let o = dsm(&["response", &f, "--speed", &ws, "--json"]);
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(&ws) && err.contains("singular"), "{err}");
        // The JSON names the failed point instead of giving a number.
        let out: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert!(out["points"][0]["error"]
            .as_str()
            .unwrap()
            .contains("singular"));
        assert!(out["points"][0]["nodes"].as_array().unwrap().is_empty());
    }
}

#[test]
fn unknown_subcommands_and_flags() {
    bad(&["frobnicate"], &["frobnicate"]);
    bad(&["critical", &fig4(), "--cuont", "3"], &["--cuont"]);
    bad(&["response", &fig4()], &["required"]);
    let o = dsm(&["--help"]);
    assert!(o.status.success() && String::from_utf8(o.stdout).unwrap().contains("critical"));
}

/// No progress bar on a pipe: stderr stays empty and no carriage return or escape sequence
/// reaches either stream, for the long-running commands with and without `--json`.
#[test]
fn piped_output_has_no_progress_bar_bytes() {
    let f = fig4();
    for args in [
        vec![
            "response",
            f.as_str(),
            "--speeds",
            "10:2000:400",
            "--node",
            "2",
        ],
        vec![
            "response",
            f.as_str(),
            "--speeds",
            "10:2000:400",
            "--node",
            "2",
            "--json",
        ],
        vec![
            "campbell",
            f.as_str(),
            "--spins",
            "0:3000:40",
            "--count",
            "3",
        ],
        vec![
            "campbell",
            f.as_str(),
            "--spins",
            "0:3000:40",
            "--count",
            "3",
            "--quiet",
        ],
    ] {
        let o = dsm(&args);
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(
            o.stderr.is_empty(),
            "{args:?}: stderr {:?}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(
            !o.stdout.iter().any(|&b| b == b'\r' || b == 0x1b),
            "{args:?}: control bytes on stdout"
        );
    }
}

#[test]
fn separation_operating_range_outside_the_sweep_or_reversed() {
    let k = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/rotors/kikuchi-three-disk.toml"
    );
    let run = |op: &str, needles: &[&str]| {
        bad(
            &[
                "separation",
                k,
                "--node",
                "2",
                "--speeds",
                "50:1500:30",
                "--operating",
                op,
            ],
            needles,
        )
    };
    run("40:600", &["--operating 40:600", "within the sweep"]);
    run("500:2000", &["--operating 500:2000", "within the sweep"]);
    run("600:500", &["--operating 600:500", "reversed"]);
    run("0:500", &["--operating 0:500"]);
    // An undamped rotor has no amplification factor.
    bad(
        &[
            "separation",
            &fig4(),
            "--node",
            "2",
            "--speeds",
            "10:100:30",
            "--operating",
            "50:60",
        ],
        &["no damping"],
    );
}

#[test]
fn point_masses_and_support_nodes_mistakes() {
    let bearing = |support: &str| {
        format!("[[bearing]]\nnode = 2\nkxx = 1e6\nkyy = 1e6\nsupport = \"{support}\"\n\n")
    };
    let pedestal = |name: &str, rest: &str| {
        format!("[[support_node]]\nname = \"{name}\"\nkxx = 1e7\nkyy = 1e7\n{rest}\n\n")
    };
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        (
            "point-mass-negative",
            "[[point_mass]]\nnode = 2\nmass = -1.0\n\n".to_string(),
            vec!["point_mass[0].mass = -1.0", "must be positive"],
        ),
        (
            "point-mass-x-zero",
            "[[point_mass]]\nnode = 2\nmass_x = 0.0\nmass_y = 2.0\n\n".to_string(),
            vec!["point_mass[0].mass_x = 0.0", "must be positive"],
        ),
        (
            "point-mass-both",
            "[[point_mass]]\nnode = 2\nmass = 1.0\nmass_x = 2.0\nmass_y = 2.0\n\n".to_string(),
            vec!["point_mass[0].mass_x = 2.0", "either mass"],
        ),
        (
            "point-mass-on-support",
            "[[point_mass]]\nnode = 0\nmass = 1.0\n\n".to_string(),
            vec!["point_mass[0].node = 0", "point mass and a rigid support"],
        ),
        (
            "pedestal-mass-zero",
            format!("{}{}", bearing("p"), pedestal("p", "mass = 0.0")),
            vec!["support_node[0].mass = 0.0", "must be positive"],
        ),
        (
            "pedestal-never-connected",
            pedestal("p", "mass = 10.0"),
            vec!["support_node[0].name = \"p\"", "never connected"],
        ),
        (
            "pedestal-unknown-name",
            format!("{}{}", bearing("q"), pedestal("p", "mass = 10.0")),
            vec![
                "bearing[0].support = \"q\"",
                "unknown support node",
                "\"p\"",
            ],
        ),
        (
            "pedestal-loop",
            format!(
                "{}{}{}",
                bearing("p"),
                pedestal("p", "mass = 10.0\nsupport = \"r\""),
                pedestal("r", "mass = 10.0\nsupport = \"p\"")
            ),
            vec!["support_node[0].support = \"r\"", "stands on itself"],
        ),
        (
            "pedestal-shared",
            format!(
                "{}{}{}",
                bearing("p"),
                bearing("p"),
                pedestal("p", "mass = 10.0")
            ),
            vec!["bearing[1].support = \"p\"", "more than one"],
        ),
        (
            "pedestal-missing-mass",
            format!("{}{}", bearing("p"), pedestal("p", "")),
            vec!["support_node[0]", "missing key `mass`"],
        ),
    ];
    for (name, insert, needles) in cases {
        let p = edited(name, "[[disk]]", &format!("{insert}[[disk]]"));
        let mut all = vec![p.as_str()];
        all.extend(needles.iter());
        bad(&["critical", &p], &all);
    }
}
