//! `dsm ucs` by running the binary: every point of the map is what `dsm critical` prints for
//! the rotor file with those bearings, bad input is one line naming the key and value with
//! exit code 2, and the figure is written.

mod support;

use support::{dsm, json, scratch};

fn rotor(name: &str) -> String {
    format!("{}/rotors/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// The Nelson-McVaugh file with both bearings rewritten as isotropic springs `k`.
fn on_springs(k: f64) -> String {
    let text = std::fs::read_to_string(rotor("nelson-mcvaugh.toml")).unwrap();
    let bearing = "kxx = 3.503e7\nkxy = -0.876e7\nkyx = -0.876e7\nkyy = 3.503e7\ncxx = 1.752e3\ncyy = 1.752e3";
    assert_eq!(text.matches(bearing).count(), 2);
    let path = scratch("cli-ucs").join(format!("springs-{k:e}.toml"));
    std::fs::write(
        &path,
        text.replace(bearing, &format!("kxx = {k:e}\nkyy = {k:e}")),
    )
    .unwrap();
    path.display().to_string()
}

#[test]
fn each_point_is_dsm_critical_on_those_bearings() {
    let map = json(&[
        "ucs",
        &rotor("nelson-mcvaugh.toml"),
        "--stiffness",
        "1e6:1e9:4",
        "--count",
        "3",
        "--json",
    ]);
    let points = map["points"].as_array().unwrap();
    assert_eq!(points.len(), 4);
    for p in points {
        let k = p["stiffness"].as_f64().unwrap();
        let file = on_springs(k);
        let c = json(&[
            "critical",
            &file,
            "--count",
            "3",
            "--direction",
            "forward",
            "--json",
        ]);
        let speeds: Vec<f64> = c["critical_speeds"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["speed"].as_f64().unwrap())
            .collect();
        let map_speeds: Vec<f64> = p["critical_speeds"]
            .as_array()
            .unwrap()
            .iter()
            .map(|w| w.as_f64().unwrap())
            .collect();
        assert_eq!(map_speeds, speeds, "k = {k}");
    }
    // The bearings (3.503e7 N/m) cross every mode at the critical speeds of that stiffness.
    let at = json(&[
        "critical",
        &on_springs(3.503e7),
        "--count",
        "3",
        "--direction",
        "forward",
        "--json",
    ]);
    let x = map["intersections"].as_array().unwrap();
    assert_eq!(x.len(), 3 * 2 * 2);
    for i in x {
        let mode = i["mode"].as_u64().unwrap() as usize;
        assert_eq!(i["speed"], at["critical_speeds"][mode - 1]["speed"]);
        assert_eq!(i["stiffness"], 3.503e7);
    }
}

fn bad(args: &[&str], needles: &[&str]) {
    let o = dsm(args);
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in {err}");
    }
    assert!(o.stdout.is_empty());
}

#[test]
fn bad_input_names_the_key_and_value() {
    let nm = rotor("nelson-mcvaugh.toml");
    let svg = scratch("cli-ucs").join("bad.svg").display().to_string();
    bad(
        &["ucs", &nm, "--stiffness", "0:1e9:10"],
        &["--stiffness 0:1e9:10", "START 0"],
    );
    bad(
        &["ucs", &nm, "--stiffness", "-1e5:1e9:10"],
        &["--stiffness -1e5:1e9:10", "START"],
    );
    bad(&["ucs", &nm, "--stiffness", "1e5:-3:10"], &["STOP"]);
    bad(&["ucs", &nm, "--stiffness", "1e9:1e5:10"], &["reversed"]);
    bad(&["ucs", &nm, "--stiffness", "1e5:1e9:0"], &["COUNT"]);
    bad(
        &["ucs", &nm, "--stiffness", "1e5:1e9:10", "--count", "0"],
        &["--count 0"],
    );
    bad(
        &[
            "ucs",
            &nm,
            "--stiffness",
            "1e5:1e9:10",
            "--svg",
            &svg,
            "--operating",
            "1e6:2e6",
        ],
        &["--operating 1000000:2000000", "outside"],
    );
    bad(
        &[
            "ucs",
            &nm,
            "--stiffness",
            "1e5:1e9:10",
            "--svg",
            &svg,
            "--operating",
            "3000:1000",
        ],
        &["--operating 3000:1000"],
    );
    assert!(
        !std::path::Path::new(&svg).exists(),
        "a failed command left a figure"
    );
    // A rotor on rigid supports only has no bearings to sweep.
    bad(
        &[
            "ucs",
            &rotor("raffa-vatta-fig4.toml"),
            "--stiffness",
            "1e5:1e9:10",
        ],
        &["no bearings"],
    );
}

#[test]
fn the_figure_has_its_curves_and_the_operating_range() {
    let svg = scratch("cli-ucs").join("map.svg");
    let p = svg.display().to_string();
    let o = dsm(&[
        "ucs",
        &rotor("nelson-mcvaugh.toml"),
        "--stiffness",
        "1e5:1e10:20",
        "--svg",
        &p,
        "--operating",
        "1000:3000",
        "--csv",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = String::from_utf8(o.stdout).unwrap();
    assert_eq!(
        csv.lines().next(),
        Some("stiffness [N/m],mode,speed [rad/s]")
    );
    assert_eq!(csv.lines().count(), 1 + 20 * 4);
    let text = std::fs::read_to_string(&svg).unwrap();
    for needle in [
        "mode 1",
        "mode 4",
        "bearing kxx, kyy at nodes 10, 14",
        "intersection",
        "operating range 1000 to 3000 rad/s",
        "bearing stiffness k [N/m]",
    ] {
        assert!(text.contains(needle), "`{needle}` not in the figure");
    }
}
