//! `dsm axial` and `dsm torsional --torque` by running the `dsm` binary: axial natural
//! frequencies of a rod held by a rigid thrust bearing against `beta L = (2n - 1) pi / 2`, the
//! damped torsional response of a clamped rod with a damped end against its closed form, and bad
//! input for every new key and flag: one line naming file, key and value, exit 2.

use std::path::PathBuf;
use std::process::{Command, Output};

fn dsm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dsm"))
        .args(args)
        .output()
        .expect("the dsm binary runs")
}

fn train() -> String {
    format!(
        "{}/rotors/motor-pump-train.toml",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dsm-cli-axial-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

const E: f64 = 2.1e11;
const RHO: f64 = 7800.0;
const NU: f64 = 0.3;

/// A uniform rod of `n` elements of length `l` and diameter `od`, with `extra` tables.
fn rod_file(name: &str, n: usize, l: f64, od: f64, extra: &str) -> String {
    let mut s = format!("name = \"rod\"\n[materials.steel]\nE = {E:e}\nrho = {RHO}\nnu = {NU}\n");
    for _ in 0..n {
        s += &format!("\n[[shaft]]\nlength = {l}\nod = {od}\nmaterial = \"steel\"\n");
    }
    s += extra;
    let path = scratch(name);
    std::fs::write(&path, s).unwrap();
    path.display().to_string()
}

fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn axial_frequencies_of_a_fixed_free_rod_are_odd_quarter_waves() {
    let (n, l) = (4, 0.4);
    let path = rod_file("fixed-free.toml", n, l, 0.05, "\n[[thrust]]\nnode = 0\n");
    let v = json(&dsm(&["axial", &path, "--count", "5", "--json"]));
    assert_eq!(v["units"]["frequency"], "rad/s");
    assert_eq!(v["units"]["max_force"], "N/m");
    let list = v["natural_frequencies"].as_array().unwrap();
    assert_eq!(list.len(), 5);
    let length = n as f64 * l;
    for (j, m) in list.iter().enumerate() {
        assert_eq!(m["index"], j + 1);
        assert_eq!(m["rigid_body"], false);
        let exact = (2 * j + 1) as f64 * std::f64::consts::PI / (2.0 * length) * (E / RHO).sqrt();
        let w = m["frequency"].as_f64().unwrap();
        assert!((w / exact - 1.0).abs() < 1e-12, "{w} vs {exact}");
    }
    // Without the thrust bearing the first mode is the rigid-body one.
    let free = rod_file("free.toml", n, l, 0.05, "");
    let v = json(&dsm(&["axial", &free, "--count", "2", "--json"]));
    assert_eq!(v["natural_frequencies"][0]["rigid_body"], true);
    assert_eq!(v["natural_frequencies"][0]["frequency"], 0.0);
}

#[test]
fn axial_text_and_svg_of_the_shipped_train() {
    let svg = scratch("axial.svg");
    let o = dsm(&[
        "axial",
        &train(),
        "--count",
        "3",
        "--svg",
        &svg.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.starts_with("axial natural frequencies of motor-pump-train"));
    assert!(text.contains("max_force [N/m]"));
    // The thrust bearing holds the train: no rigid-body mode.
    assert!(!text.contains("true"), "{text}");
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.contains("axial displacement") && s.contains("axial force"));
    let _ = std::fs::remove_file(&svg);
}

#[test]
fn torsional_response_of_a_clamped_rod_with_a_damped_end() {
    let (n, l, od, ip, k, c, t) = (3, 0.4, 0.05, 0.4, 2.0e4, 10.0, 120.0);
    let extra = format!(
        "\n[[disk]]\nnode = {n}\nmass = 3.0\nJd = 0.0\nIp = {ip}\n\
         \n[[torsional_support]]\nnode = 0\n\
         \n[[torsional_support]]\nnode = {n}\nstiffness = {k:e}\ndamping = {c}\n"
    );
    let path = rod_file("damped-end.toml", n, l, od, &extra);
    let v = json(&dsm(&[
        "torsional",
        &path,
        "--torque",
        &format!("{n}:{t}"),
        "--speeds",
        "20:1500:75",
        "--node",
        &n.to_string(),
        "--json",
    ]));
    assert_eq!(v["units"]["twist"], "rad");
    assert_eq!(v["excitation"]["node"], n);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 75);
    let g = E / (2.0 * (1.0 + NU));
    let gj = g * std::f64::consts::PI * od.powi(4) / 32.0;
    let length = n as f64 * l;
    for p in points {
        let w = p["frequency"].as_f64().unwrap();
        let b = w * (RHO / g).sqrt();
        // theta_L = T / (G J beta cot(beta L) - w^2 Ip + k + i w c).
        let (re, im) = (gj * b / (b * length).tan() - w * w * ip + k, w * c);
        let amp = t / re.hypot(im);
        let phase = (-im).atan2(re).to_degrees();
        let nodes = p["nodes"].as_array().unwrap();
        assert_eq!(nodes.len(), 1);
        let got = nodes[0]["twist"].as_f64().unwrap();
        let ph = nodes[0]["phase"].as_f64().unwrap();
        assert!((got / amp - 1.0).abs() < 1e-12, "w {w}: {got} vs {amp}");
        assert!((ph - phase).abs() < 1e-9, "w {w}: {ph} vs {phase}");
        assert_eq!(p["elements"].as_array().unwrap().len(), n);
    }
}

#[test]
fn torsional_response_text_csv_and_svg_of_the_shipped_train() {
    let svg = scratch("response.svg");
    let o = dsm(&[
        "torsional",
        &train(),
        "--torque",
        "1:100",
        "--speeds",
        "10:1000:50",
        "--csv",
        "--svg",
        &svg.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    let tables: Vec<&str> = text.split("\n\n").collect();
    assert_eq!(tables.len(), 3, "{text}");
    assert!(
        tables[0].starts_with("speed [rad/s],frequency [rad/s],node,side,twist [rad],phase [deg]")
    );
    // 7 nodes, the coupling node twice, 50 speeds.
    assert_eq!(tables[0].lines().count(), 1 + 8 * 50);
    assert_eq!(tables[1].lines().count(), 1 + 6 * 50);
    assert!(tables[2].starts_with("speed [rad/s],node,torque [N m],phase [deg]"));
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.contains("angle of twist at node 1") && s.contains("largest shaft torque"));
    let _ = std::fs::remove_file(&svg);
}

/// Exit code 2, one line on stderr containing every one of `needles`, nothing on stdout.
fn bad(args: &[&str], needles: &[&str]) {
    let o = dsm(args);
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: not one line: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in: {err}");
    }
    assert!(o.stdout.is_empty(), "{args:?}");
}

#[test]
fn bad_thrust_and_damping_keys_name_file_key_and_value() {
    let cases: &[(&str, &str, &[&str])] = &[
        (
            "thrust-zero",
            "\n[[thrust]]\nnode = 1\nstiffness = 0.0\n",
            &["thrust[0].stiffness = 0.0", "must be positive"],
        ),
        (
            "thrust-negative",
            "\n[[thrust]]\nnode = 1\nstiffness = -3e8\n",
            &["thrust[0].stiffness = -3e8"],
        ),
        (
            "thrust-nan",
            "\n[[thrust]]\nnode = 1\nstiffness = nan\n",
            &["thrust[0].stiffness = nan"],
        ),
        (
            "thrust-damping",
            "\n[[thrust]]\nnode = 1\nstiffness = 1e8\ndamping = -2.0\n",
            &["thrust[0].damping = -2.0", "must not be negative"],
        ),
        (
            "thrust-rigid-damped",
            "\n[[thrust]]\nnode = 1\ndamping = 5.0\n",
            &["thrust[0].damping = 5.0", "rigid"],
        ),
        (
            "thrust-node",
            "\n[[thrust]]\nnode = 9\n",
            &["thrust[0].node = 9", "out of range"],
        ),
        (
            "thrust-key",
            "\n[[thrust]]\nnode = 1\nkz = 1e8\n",
            &["thrust[0].kz = 1e8", "unknown key"],
        ),
        (
            "thrust-type",
            "\n[[thrust]]\nnode = 1\nstiffness = \"stiff\"\n",
            &["thrust[0].stiffness = \"stiff\""],
        ),
        (
            "tsupport-damping",
            "\n[[torsional_support]]\nnode = 1\nstiffness = 1e4\ndamping = -1.0\n",
            &[
                "torsional_support[0].damping = -1.0",
                "must not be negative",
            ],
        ),
        (
            "tsupport-rigid-damped",
            "\n[[torsional_support]]\nnode = 1\ndamping = 3.0\n",
            &["torsional_support[0].damping = 3.0", "rigid"],
        ),
    ];
    for (name, extra, needles) in cases {
        let path = rod_file(&format!("{name}.toml"), 2, 0.5, 0.05, extra);
        let mut with_file: Vec<&str> = needles.to_vec();
        with_file.push(&path);
        bad(&["axial", &path], &with_file);
        bad(&["torsional", &path], &with_file);
    }
}

#[test]
fn bad_torque_flags_are_one_line_exit_2() {
    let t = train();
    bad(
        &["torsional", &t, "--torque", "1", "--speeds", "1:10:3"],
        &["--torque", "NODE:AMPLITUDE"],
    );
    bad(
        &["torsional", &t, "--torque", "1:0", "--speeds", "1:10:3"],
        &["--torque", "non-zero"],
    );
    bad(
        &["torsional", &t, "--torque", "1:inf", "--speeds", "1:10:3"],
        &["--torque", "finite"],
    );
    bad(
        &["torsional", &t, "--torque", "9:10", "--speeds", "1:10:3"],
        &["node 9"],
    );
    bad(
        &["torsional", &t, "--torque", "3:10", "--speeds", "1:10:3"],
        &["node 3", "coupling"],
    );
    bad(
        &[
            "torsional",
            &t,
            "--torque",
            "1:10",
            "--speeds",
            "1:10:3",
            "--order",
            "-1",
        ],
        &["--order"],
    );
    bad(
        &[
            "torsional",
            &t,
            "--torque",
            "1:10",
            "--speeds",
            "1:10:3",
            "--node",
            "7",
        ],
        &["--node 7"],
    );
    bad(
        &["torsional", &t, "--torque", "1:10", "--speeds", "0:10:3"],
        &["0 rad/s"],
    );
    bad(
        &["torsional", &t, "--speeds", "1:10:3"],
        &["--speeds", "--torque"],
    );
    bad(&["torsional", &t, "--torque", "1:10"], &["--speeds"]);
}
