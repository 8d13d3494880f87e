//! The command line as one shell, by running the `dsm` binary: speeds with units and one
//! cap, a closed pipe ends quietly, misspelt names get a suggestion, solver errors name the
//! file, implausible sizes get a warning, and one label names a mode in every command.

mod support;

use std::io::Read;
use std::process::{Command, Output, Stdio};
use support::{dsm, json_of, scratch};

/// Writes `text` to `name` in the scratch directory; its path.
fn scratch_file(name: &str, text: &str) -> String {
    let path = scratch("cli-shell").join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

fn rotor(name: &str) -> String {
    format!("{}/rotors/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn error_line(o: &Output) -> String {
    let err = String::from_utf8(o.stderr.clone()).unwrap();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    err
}

#[test]
fn speeds_in_rpm_and_hz_are_the_same_run() {
    let f = rotor("raffa-vatta-fig4.toml");
    let rad = json_of(&dsm(&[
        "whirl",
        &f,
        "--spin",
        "314.1592653589793",
        "--count",
        "3",
        "--json",
    ]));
    let rpm = json_of(&dsm(&[
        "whirl", &f, "--spin", "3000rpm", "--count", "3", "--json",
    ]));
    let hz = json_of(&dsm(&[
        "whirl", &f, "--spin", "50Hz", "--count", "3", "--json",
    ]));
    assert_eq!(rpm["units"]["spin"], "rad/s");
    for v in [&rpm, &hz] {
        let (a, b) = (v["spin"].as_f64().unwrap(), rad["spin"].as_f64().unwrap());
        assert!((a / b - 1.0).abs() < 1e-15, "{a} vs {b}");
    }
    let r = json_of(&dsm(&[
        "response",
        &f,
        "--speeds",
        "0:30000rpm:3",
        "--node",
        "2",
        "--json",
    ]));
    let last = r["points"][2]["speed"].as_f64().unwrap();
    assert!(
        (last - 1000.0 * std::f64::consts::PI).abs() < 1e-9,
        "{last}"
    );
    assert_eq!(r["units"]["speed"], "rad/s");
    assert_eq!(r["units"]["angle"], "deg");
    let csv = dsm(&[
        "response", &f, "--speed", "100rad/s", "--node", "2", "--csv",
    ]);
    let text = String::from_utf8(csv.stdout).unwrap();
    assert!(
        text.starts_with("speed [rad/s],residual,node,x_re [m]"),
        "{text}"
    );
    assert!(text.contains("angle [deg]"));
}

#[test]
fn one_speed_cap_everywhere() {
    let f = rotor("raffa-vatta-fig4.toml");
    for args in [
        vec!["response", f.as_str(), "--speed", "1e9"],
        vec!["response", f.as_str(), "--speed", "1e300"],
        vec!["response", f.as_str(), "--speeds", "0:1e9:3"],
        vec!["whirl", f.as_str(), "--spin", "1e12"],
        vec!["damped", f.as_str(), "--spin", "2e8"],
        vec!["critical", f.as_str(), "--max", "1e10rpm"],
        vec!["campbell", f.as_str(), "--speeds", "0:1e9:3"],
        vec!["modes", f.as_str(), "--spin", "1e9", "--whirl", "1f"],
    ] {
        let err = error_line(&dsm(&args));
        assert!(err.contains("1e8 rad/s"), "{args:?}: {err}");
        assert!(err.len() < 200, "{args:?}: no 300-digit numbers: {err}");
        assert_eq!(
            err.matches("1e300").count().min(1),
            usize::from(args.contains(&"1e300"))
        );
    }
    let err = error_line(&dsm(&["whirl", &f, "--spin", "5 furlongs"]));
    assert!(err.contains("unknown unit"), "{err}");
}

/// `dsm ... | head`: the reader closes the pipe; dsm stops with exit 0 and says nothing.
#[test]
fn a_closed_pipe_ends_quietly() {
    let f = rotor("nelson-mcvaugh.toml");
    for args in [
        vec![
            "response",
            f.as_str(),
            "--speeds",
            "10:4000:200000",
            "--node",
            "4",
            "--csv",
        ],
        vec![
            "response",
            f.as_str(),
            "--speeds",
            "10:4000:200000",
            "--node",
            "4",
            "--json",
        ],
        vec![
            "response",
            f.as_str(),
            "--speeds",
            "10:4000:200000",
            "--node",
            "4",
        ],
        vec![
            "campbell",
            f.as_str(),
            "--speeds",
            "0:3000:3000",
            "--count",
            "2",
        ],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_dsm"))
            .args(&args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut stdout = child.stdout.take().unwrap();
        let mut first = [0u8; 256];
        stdout.read_exact(&mut first).unwrap();
        drop(stdout);
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{args:?}");
        assert!(
            o.stderr.is_empty(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
}

#[test]
fn a_misspelt_table_or_key_gets_a_suggestion() {
    let text = std::fs::read_to_string(rotor("raffa-vatta-fig4.toml")).unwrap();
    let p = scratch_file("disc.toml", &text.replace("[[disk]]", "[[disc]]"));
    let err = error_line(&dsm(&["critical", &p]));
    assert!(
        err.contains(&p) && err.contains("did you mean `disk`?"),
        "{err}"
    );
    let p = scratch_file(
        "lenght.toml",
        &text.replacen("length = 0.6", "lenght = 0.6", 1),
    );
    let err = error_line(&dsm(&["critical", &p]));
    assert!(err.contains("did you mean `length`?"), "{err}");
}

#[test]
fn solver_errors_name_the_file() {
    let p = scratch_file("free.toml", &free_fig4());
    let err = error_line(&dsm(&["whirl", &p, "--spin", "100"]));
    assert!(err.starts_with(&format!("error: {p}: ")), "{err}");
    let err = error_line(&dsm(&["critical", &p, "--count", "2"]));
    assert!(err.starts_with(&format!("error: {p}: ")), "{err}");
}

/// The Fig. 4 rotor without its supports: free-free, no whirl speeds to count from zero.
fn free_fig4() -> String {
    let text = std::fs::read_to_string(rotor("raffa-vatta-fig4.toml")).unwrap();
    text.replace("[[support]]\nnode = 0\nkind = \"pinned\"\n", "")
        .replace("[[support]]\nnode = 1\nkind = \"pinned\"\n", "")
}

/// The Kikuchi rotor with its bearings' damping and cross-coupling deleted from the file:
/// the undamped problem written out by hand.
fn kikuchi_direct_only() -> String {
    let text = std::fs::read_to_string(rotor("kikuchi-cross-coupled.toml")).unwrap();
    text.lines()
        .filter(|l| {
            !["kxy", "kyx", "cxx", "cyy"]
                .iter()
                .any(|k| l.starts_with(k))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn a_damped_skew_rotor_is_solved_as_its_undamped_problem() {
    let p = rotor("kikuchi-cross-coupled.toml");
    let direct = scratch_file("kikuchi-direct.toml", &kikuchi_direct_only());
    let mine = json_of(&dsm(&["critical", &p, "--count", "4", "--json"]));
    let hand = json_of(&dsm(&["critical", &direct, "--count", "4", "--json"]));
    assert_eq!(mine["critical_speeds"], hand["critical_speeds"]);
    let note = mine["note"].as_str().unwrap();
    assert!(
        note.contains("damping") && note.contains("kxy, kyx"),
        "{note}"
    );
    assert!(
        note.contains("dsm damped") && note.contains("dsm stability"),
        "{note}"
    );
    assert!(hand.get("note").is_none());
    let text = dsm(&["critical", &p, "--count", "2"]);
    assert!(text.status.success());
    let text = String::from_utf8(text.stdout).unwrap();
    assert!(
        text.lines()
            .nth(1)
            .unwrap()
            .starts_with("note: the undamped problem"),
        "{text}"
    );
    let m = json_of(&dsm(&[
        "modes",
        &p,
        "--critical",
        "1f",
        "--points",
        "2",
        "--json",
    ]));
    let h = json_of(&dsm(&[
        "modes",
        &direct,
        "--critical",
        "1f",
        "--points",
        "2",
        "--json",
    ]));
    assert_eq!(m["speed"], h["speed"]);
    assert!(m["note"].is_string());
    let w = json_of(&dsm(&[
        "whirl", &p, "--spin", "500", "--count", "3", "--json",
    ]));
    let h = json_of(&dsm(&[
        "whirl", &direct, "--spin", "500", "--count", "3", "--json",
    ]));
    assert_eq!(w["whirl_speeds"], h["whirl_speeds"]);
    assert!(w["note"].is_string());
    // The undamped diagram of a damped rotor is asked for (the damped one is the default).
    let c = json_of(&dsm(&[
        "campbell",
        &p,
        "--spins",
        "0:1000:3",
        "--count",
        "2",
        "--json",
        "--undamped",
    ]));
    let h = json_of(&dsm(&[
        "campbell", &direct, "--spins", "0:1000:3", "--count", "2", "--json",
    ]));
    assert_eq!(c["curves"], h["curves"]);
    assert!(c["note"].is_string());
    // CSV stays a table: the note goes to stderr.
    let o = dsm(&[
        "campbell",
        &p,
        "--spins",
        "0:1000:3",
        "--count",
        "2",
        "--csv",
        "--undamped",
    ]);
    assert!(o.status.success());
    assert!(String::from_utf8(o.stdout)
        .unwrap()
        .starts_with("spin [rad/s],"));
    assert!(String::from_utf8(o.stderr).unwrap().starts_with("note: "));
}

#[test]
fn plots_never_make_a_data_command_fail_nor_leave_a_file() {
    let p = rotor("kikuchi-cross-coupled.toml");
    let dir = std::env::temp_dir().join(format!("dsm-cli-shell-svg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let r = dir.join("response.svg").display().to_string();
    let o = dsm(&["response", &p, "--speeds", "10:1000:20", "--svg", &r]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!o.stdout.is_empty());
    assert!(std::fs::read_to_string(&r).unwrap().contains("</svg>"));
    assert!(String::from_utf8(o.stderr)
        .unwrap()
        .contains("warning: critical speeds not marked"));
    let c = dir.join("campbell.svg").display().to_string();
    let o = dsm(&[
        "campbell",
        &p,
        "--spins",
        "0:1000:11",
        "--count",
        "4",
        "--svg",
        &c,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(std::fs::read_to_string(&c).unwrap().contains("</svg>"));
    // A command that fails after its early check of the file leaves no file behind.
    let free = scratch_file("free.toml", &free_fig4());
    let f = dir.join("failed.svg");
    let fs = f.display().to_string();
    let o = dsm(&["campbell", &free, "--spins", "0:100:3", "--svg", &fs]);
    assert!(!o.status.success());
    assert!(!f.exists(), "a failed command left {fs}");
    let o = dsm(&["critical", &free, "--count", "2", "--svg", &fs]);
    assert!(!o.status.success());
    assert!(!f.exists(), "a failed command left {fs}");
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_length_typed_in_mm_is_warned_about() {
    let text = std::fs::read_to_string(rotor("raffa-vatta-fig4.toml")).unwrap();
    let p = scratch_file(
        "mm.toml",
        &text.replacen("length = 0.6 ", "length = 600 ", 1),
    );
    let o = dsm(&["critical", &p, "--count", "1"]);
    assert!(o.status.success());
    let err = String::from_utf8(o.stderr).unwrap();
    assert!(
        err.starts_with("warning: ") && err.contains("shaft[0].length = 600 m"),
        "{err}"
    );
}

/// One index rule: the label `dsm critical` prints for a root picks that root in
/// `dsm modes`, in text and JSON alike; `dsm whirl` and `dsm modes --whirl` the same.
#[test]
fn one_label_names_a_mode_everywhere() {
    let f = rotor("raffa-vatta-fig4.toml");
    let list = json_of(&dsm(&["critical", &f, "--count", "4", "--json"]));
    let mut labels = Vec::new();
    for c in list["critical_speeds"].as_array().unwrap() {
        let label = c["mode"].as_str().unwrap().to_string();
        let index = c["index"].as_u64().unwrap();
        assert_eq!(
            label,
            format!("{index}{}", &c["whirl"].as_str().unwrap()[..1])
        );
        let m = json_of(&dsm(&["modes", &f, "--critical", &label, "--json"]));
        assert_eq!(m["mode"], label.as_str());
        // The same root (found by a query for its branch alone: equal to rounding).
        let (a, b) = (m["speed"].as_f64().unwrap(), c["speed"].as_f64().unwrap());
        assert!((a / b - 1.0).abs() < 1e-12, "{label}: {a} vs {b}");
        labels.push(label);
    }
    assert_eq!(labels, ["1b", "1f", "2b", "2f"]);
    let text = String::from_utf8(dsm(&["critical", &f, "--count", "4"]).stdout).unwrap();
    let printed: Vec<&str> = text
        .lines()
        .skip(2)
        .map(|l| l.split_whitespace().next().unwrap())
        .collect();
    assert_eq!(printed, labels);
    let ws = json_of(&dsm(&[
        "whirl", &f, "--spin", "1000", "--count", "3", "--json",
    ]));
    let third = &ws["whirl_speeds"][2];
    let label = third["mode"].as_str().unwrap();
    let o = dsm(&["modes", &f, "--spin", "1000", "--whirl", label]);
    assert!(String::from_utf8(o.stdout)
        .unwrap()
        .starts_with(&format!("mode {label} of")));
    // An anisotropic rotor has one branch: labels are bare indices.
    let k = rotor("kikuchi-three-disk.toml");
    let list = json_of(&dsm(&["critical", &k, "--count", "3", "--json"]));
    let first = &list["critical_speeds"][0];
    assert_eq!(first["mode"], "1");
    let m = json_of(&dsm(&["modes", &k, "--critical", "1", "--json"]));
    let (a, b) = (
        m["speed"].as_f64().unwrap(),
        first["speed"].as_f64().unwrap(),
    );
    assert!((a / b - 1.0).abs() < 1e-12, "{a} vs {b}");
}

#[test]
fn every_command_takes_json() {
    let f = rotor("raffa-vatta-fig4.toml");
    let svg = scratch_file("draw.svg", "");
    let v = json_of(&dsm(&["draw", &f, "--svg", &svg, "--json"]));
    assert_eq!(v["svg"], svg.as_str());
    // The ROSS files live where the ROSS comparison finds them.
    for dir in ["tests/data/ross", "../shared/ross"] {
        let ross = format!("{}/{dir}/rotor_example.toml", env!("CARGO_MANIFEST_DIR"));
        if std::path::Path::new(&ross).exists() {
            let v = json_of(&dsm(&["import-ross", &ross, "--json"]));
            assert!(v["rotor"].as_str().unwrap().contains("[[shaft]]"));
            assert!(v["warnings"].is_array());
        }
    }
}

#[test]
fn a_response_figure_marks_what_unbalance_excites_in_units_that_read_well() {
    let dir = std::env::temp_dir().join(format!("dsm-cli-shell-resp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("fig4.svg");
    let fs = f.display().to_string();
    let o = dsm(&[
        "response",
        &rotor("raffa-vatta-fig4.toml"),
        "--speeds",
        "10:1000:100",
        "--svg",
        &fs,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(&f).unwrap();
    // An isotropic rotor: unbalance excites the forward critical speeds only (Table 1:
    // 69.8 and 934.6 rad/s forward; 46.6, 205.5 and 936.9 rad/s backward).
    assert!(svg.contains("69.8 rad/s") && svg.contains("934.6 rad/s"));
    assert!(
        !svg.contains("46.6 rad/s") && !svg.contains("205.5 rad/s") && !svg.contains("936.9 rad/s")
    );
    // Peak about 1.2 mm: the semi-axes in mm.
    assert!(svg.contains("orbit semi-axis [mm]"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_campbell_figure_keeps_the_data_to_the_count_asked() {
    let dir = std::env::temp_dir().join(format!("dsm-cli-shell-camp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("campbell.svg").display().to_string();
    let f4 = rotor("raffa-vatta-fig4.toml");
    let plain = json_of(&dsm(&[
        "campbell", &f4, "--spins", "0:3000:7", "--count", "4", "--json",
    ]));
    let drawn = json_of(&dsm(&[
        "campbell", &f4, "--spins", "0:3000:7", "--count", "4", "--json", "--svg", &f,
    ]));
    // The figure's margin of modes stays out of the data: the same modes at every spin, the
    // same speeds to the roots' accuracy (more modes asked refine the roots on other paths).
    let (p, d) = (
        plain["points"].as_array().unwrap(),
        drawn["points"].as_array().unwrap(),
    );
    assert_eq!(p.len(), d.len());
    for (a, b) in p.iter().zip(d) {
        let (a, b) = (
            a["whirl_speeds"].as_array().unwrap(),
            b["whirl_speeds"].as_array().unwrap(),
        );
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(b) {
            assert_eq!(x["mode"], y["mode"]);
            let (x, y) = (x["speed"].as_f64().unwrap(), y["speed"].as_f64().unwrap());
            assert!((x - y).abs() <= 1e-12 * x.abs(), "{x} {y}");
        }
    }
    assert_eq!(
        plain["curves"].as_array().unwrap().len(),
        drawn["curves"].as_array().unwrap().len()
    );
    assert!(std::fs::read_to_string(&f).unwrap().contains("</svg>"));
    let _ = std::fs::remove_dir_all(&dir);
}
