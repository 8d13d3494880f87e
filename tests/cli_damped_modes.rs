//! `dsm modes --damped` and the stability map figure, by running the `dsm` binary.
//!
//! The damped mode's eigenvector is not exposed elsewhere, so the orbit table is checked
//! against what it must satisfy independently of the code that prints it: the eigenvalue is
//! the one `dsm damped` numbers the same; the semi-axes and whirl direction of every station
//! recomputed here from its printed complex amplitudes X, Y (`Zf = (X + iY)/2`,
//! `Zb = conj(X - iY)/2`); the normalisation; each whirl change between stations of opposite
//! whirl; and an isotropic undamped rotor whirls in circles, one direction along the shaft.

mod support;

use support::{dsm, json_of, scratch};

fn rotor(name: &str) -> String {
    format!("{}/rotors/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap()
}

/// `(|Zf|, |Zb|)` from the printed `[re, im]` amplitudes of x and y.
fn circular(s: &serde_json::Value) -> (f64, f64) {
    let (xr, xi, yr, yi) = (f(&s["x"][0]), f(&s["x"][1]), f(&s["y"][0]), f(&s["y"][1]));
    // X + iY = (xr - yi) + i (xi + yr);  X - iY = (xr + yi) + i (xi - yr).
    let zf = 0.5 * (xr - yi).hypot(xi + yr);
    let zb = 0.5 * (xr + yi).hypot(xi - yr);
    (zf, zb)
}

fn damped_mode(file: &str, spin: &str, mode: usize) -> serde_json::Value {
    json_of(&dsm(&[
        "modes",
        file,
        "--damped",
        "--spin",
        spin,
        "--mode",
        &mode.to_string(),
        "--per-element",
        "6",
        "--json",
    ]))
}

/// Every check of one damped mode's orbit table that holds whatever the rotor; returns the
/// number of whirl changes.
fn check_orbits(v: &serde_json::Value, what: &str) -> usize {
    let st = v["stations"].as_array().unwrap();
    assert_eq!(v["units"]["position"], "m");
    assert_eq!(v["units"]["angle"], "deg");
    let mut top_node = 0.0f64;
    for s in st {
        let (a, b) = (f(&s["a"]), f(&s["b"]));
        assert!(a >= b && b >= 0.0, "{what}: a {a} b {b}");
        let (zf, zb) = circular(s);
        assert!(
            (a - (zf + zb)).abs() <= 1e-12,
            "{what}: a {a} vs {}",
            zf + zb
        );
        assert!((b - (zf - zb).abs()).abs() <= 1e-12, "{what}: b");
        let want = if a <= 1e-12 {
            "none"
        } else if zf >= zb {
            "forward"
        } else {
            "backward"
        };
        // Where |Zf| and |Zb| agree to rounding the sign is not defined by the printed digits.
        if (zf - zb).abs() > 1e-12 {
            assert_eq!(s["whirl"], want, "{what} at {}", s["position"]);
        }
        if f(&s["s"]) == 0.0 || s == st.last().unwrap() {
            top_node = top_node.max(a);
        }
    }
    assert!(
        (top_node - 1.0).abs() < 1e-12,
        "{what}: largest nodal a {top_node}"
    );
    let changes = v["whirl_changes"].as_array().unwrap();
    for c in changes {
        let p = f(&c["position"]);
        // The nearest moving stations on either side (a change may pass through a station
        // that does not move, a node of the mode shape).
        let moving = |s: &&serde_json::Value| s["whirl"] != "none";
        let l = st
            .iter()
            .rev()
            .filter(moving)
            .find(|s| f(&s["position"]) < p)
            .unwrap_or_else(|| panic!("{what}: change at {p} before every moving station"));
        let r = st
            .iter()
            .filter(moving)
            .find(|s| f(&s["position"]) > p)
            .unwrap_or_else(|| panic!("{what}: change at {p} after every moving station"));
        assert_eq!(l["whirl"], c["from"], "{what}: change at {p}");
        assert_eq!(r["whirl"], c["to"], "{what}: change at {p}");
        assert_ne!(c["from"], c["to"]);
    }
    changes.len()
}

#[test]
fn the_eigenvalue_is_the_one_dsm_damped_numbers_the_same() {
    for file in ["kikuchi-skew-fluid-film.toml", "kikuchi-cross-coupled.toml"] {
        let file = rotor(file);
        for spin in ["600", "1000"] {
            let list = json_of(&dsm(&["damped", &file, "--spin", spin, "--json"]));
            for (i, e) in list["eigenvalues"].as_array().unwrap()[..4]
                .iter()
                .enumerate()
            {
                let v = damped_mode(&file, spin, i + 1);
                let got = &v["eigenvalue"];
                assert_eq!(got["index"].as_u64(), Some(i as u64 + 1));
                for k in 0..2 {
                    let (a, b) = (f(&got["lambda"][k]), f(&e["lambda"][k]));
                    assert!(
                        (a - b).abs() <= 1e-10 * f(&e["lambda"][0]),
                        "{file} spin {spin} mode {}: {a} vs {b}",
                        i + 1
                    );
                }
                assert_eq!(got["stability"], e["stability"]);
                assert_eq!(got["whirl"], e["whirl"]);
                assert_eq!(f(&v["spin"]), f(&list["spin"]));
                check_orbits(&v, &format!("{file} spin {spin} mode {}", i + 1));
            }
        }
    }
}

/// The unstable forward mode of the skew-bearing rotor at 1000 rad/s whirls backward over
/// four short stretches near the bearings: the changes are found and bracketed.
#[test]
fn whirl_changes_of_the_skew_bearing_rotor() {
    let v = damped_mode(&rotor("kikuchi-skew-fluid-film.toml"), "1000", 2);
    assert_eq!(v["eigenvalue"]["stability"], "unstable");
    assert_eq!(check_orbits(&v, "skew 1000 mode 2"), 4);
}

/// Isotropic undamped bearings: every orbit of a damped (here real) eigenvalue is a circle,
/// one whirl direction along the whole shaft.
#[test]
fn an_isotropic_undamped_rotor_whirls_in_circles() {
    // The Nelson-McVaugh rotor with its bearings' cross-coupling and damping taken out.
    let text = std::fs::read_to_string(rotor("nelson-mcvaugh.toml")).unwrap();
    let kept: String = text
        .lines()
        .filter(|l| {
            !["kxy", "kyx", "cxx", "cyy", "cxy", "cyx"]
                .iter()
                .any(|k| l.starts_with(k))
        })
        .map(|l| format!("{l}\n"))
        .collect();
    let path = scratch("cli-damped-modes").join("nelson-isotropic.toml");
    std::fs::write(&path, kept).unwrap();
    let file = path.display().to_string();
    for (spin, mode) in [("1000", 1), ("1000", 2), ("3000", 3)] {
        let v = damped_mode(&file, spin, mode);
        let what = format!("spin {spin} mode {mode}");
        assert_eq!(check_orbits(&v, &what), 0);
        let st = v["stations"].as_array().unwrap();
        for s in st {
            assert!((f(&s["a"]) - f(&s["b"])).abs() <= 1e-9, "{what}: {s}");
        }
        let dirs: std::collections::BTreeSet<&str> = st
            .iter()
            .map(|s| s["whirl"].as_str().unwrap())
            .filter(|w| *w != "none")
            .collect();
        assert_eq!(dirs.len(), 1, "{what}: {dirs:?}");
        assert_eq!(
            v["eigenvalue"]["whirl"].as_str(),
            dirs.iter().next().copied()
        );
    }
}

#[test]
fn text_csv_and_svg() {
    let file = rotor("kikuchi-skew-fluid-film.toml");
    let svg = scratch("cli-damped-modes").join("damped-mode.svg");
    let svg_s = svg.display().to_string();
    let o = dsm(&[
        "modes", &file, "--damped", "--spin", "1000", "--mode", "2", "--svg", &svg_s,
    ]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    let first = text.lines().next().unwrap();
    assert!(
        first.starts_with("damped mode 2 of kikuchi-skew-fluid-film at spin 1000 rad/s")
            && first.contains("log decrement -0.077697")
            && first.contains("unstable"),
        "{first}"
    );
    assert_eq!(text.matches("whirl change: ").count(), 4);
    let figure = std::fs::read_to_string(&svg).unwrap();
    for want in [
        "forward whirl (arrow: sense of travel)",
        "backward whirl",
        "major-axis line",
        "whirl direction change",
        "axial position [m]",
    ] {
        assert!(figure.contains(want), "{want}");
    }
    let o = dsm(&[
        "modes", &file, "--damped", "--spin", "1000", "--mode", "2", "--csv",
    ]);
    assert!(o.status.success());
    let csv = String::from_utf8(o.stdout).unwrap();
    assert!(csv.starts_with("position [m],element,a [-],b [-],angle [deg],whirl,x_re [-]"));
    // One row a station: 6 elements, 10 intervals each.
    assert_eq!(csv.lines().count(), 1 + 6 * 10 + 1);
    let err = String::from_utf8(o.stderr).unwrap();
    assert!(err.starts_with("damped mode 2 of"), "{err}");
}

#[test]
fn bad_input_is_one_line_exit_2() {
    let file = rotor("kikuchi-cross-coupled.toml");
    for args in [
        vec!["modes", &file, "--damped", "--spin", "600", "--mode", "0"],
        vec![
            "modes", &file, "--damped", "--spin", "600", "--mode", "1001",
        ],
        vec!["modes", &file, "--damped", "--mode", "1"],
        vec!["modes", &file, "--damped", "--spin", "600"],
        vec!["modes", &file, "--spin", "600", "--mode", "1"],
        vec![
            "modes",
            &file,
            "--damped",
            "--spin",
            "600",
            "--mode",
            "1",
            "--per-element",
            "0",
        ],
        vec!["modes", &file, "--critical", "1", "--per-element", "3"],
    ] {
        let o = dsm(&args);
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(o.stdout.is_empty(), "{args:?}");
    }
}

/// `(x, y, size, text)` of every `<text>` element of an SVG.
fn svg_texts(svg: &str) -> Vec<(f64, f64, f64, String)> {
    let attr = |el: &str, name: &str| -> f64 {
        let s = el.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
        let e = s + el[s..].find('"').unwrap();
        el[s..e].parse().unwrap()
    };
    svg.split("<text")
        .skip(1)
        .map(|p| {
            let close = p.find('>').unwrap();
            let el = &p[..close];
            let body = p[close + 1..p.find("</text>").unwrap()]
                .trim()
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&amp;", "&");
            (attr(el, "x"), attr(el, "y"), attr(el, "font-size"), body)
        })
        .collect()
}

/// The point lists of every `<polyline>`.
fn svg_polylines(svg: &str) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline")
        .skip(1)
        .filter_map(|p| {
            let el = &p[..p.find("/>")?];
            let s = el.find("points=\"")? + 8;
            let e = s + el[s..].find('"')?;
            Some(
                el[s..e]
                    .split_whitespace()
                    .filter_map(|xy| {
                        let (x, y) = xy.split_once(',')?;
                        Some((x.parse().ok()?, y.parse().ok()?))
                    })
                    .collect(),
            )
        })
        .collect()
}

/// The cross-coupled rotor over a range crossing its onset (532.9 rad/s): the unstable region
/// is shaded, every curve has a label `N[fb] F rad/s` that meets no curve and no other label,
/// the onset is marked and in the legend.
#[test]
fn stability_map_shades_the_unstable_region_and_labels_the_curves() {
    let svg = scratch("cli-damped-modes").join("stability.svg");
    let svg_s = svg.display().to_string();
    let o = dsm(&[
        "stability",
        &rotor("kikuchi-cross-coupled.toml"),
        "--spins",
        "0:1000:41",
        "--modes",
        "4",
        "--svg",
        &svg_s,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let figure = std::fs::read_to_string(&svg).unwrap();
    // The shaded region: a filled rectangle in the unstable colour.
    assert!(
        figure.contains("fill=\"#F6D5D0\""),
        "no shaded unstable region"
    );
    let texts = svg_texts(&figure);
    let has = |t: &str| texts.iter().any(|x| x.3 == t);
    for want in [
        "unstable: log dec < 0",
        "stability limit",
        "onset of instability",
        "onset 532.9 rad/s",
    ] {
        assert!(has(want), "{want}");
    }
    let labels: Vec<&(f64, f64, f64, String)> = texts
        .iter()
        .filter(|t| {
            let mut w = t.3.split(' ');
            let head = w.next().unwrap_or("");
            head.len() >= 2
                && head[..head.len() - 1].chars().all(|c| c.is_ascii_digit())
                && head.ends_with(['f', 'b'])
                && w.nth(1) == Some("rad/s")
        })
        .collect();
    // The first mode whirls forward and goes unstable (266 rad/s at the onset).
    assert!(labels.iter().any(|l| l.3.starts_with("1f ")), "{labels:?}");
    let curves = texts.iter().filter(|t| t.3.starts_with("mode ")).count();
    assert!(curves >= 4 && labels.len() == curves, "{labels:?}");
    // Boxes as the text occupies them (0.55 em a character, the baseline at y + size).
    let boxes: Vec<(f64, f64, f64, f64)> = labels
        .iter()
        .map(|l| {
            (
                l.0,
                l.1,
                l.0 + 0.55 * l.2 * l.3.chars().count() as f64,
                l.1 + l.2,
            )
        })
        .collect();
    for (i, a) in boxes.iter().enumerate() {
        for b in &boxes[i + 1..] {
            assert!(
                !(a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3),
                "labels overlap"
            );
        }
        for line in svg_polylines(&figure) {
            for s in line.windows(2) {
                for k in 0..=20 {
                    let t = f64::from(k) / 20.0;
                    let (x, y) = (
                        s[0].0 + t * (s[1].0 - s[0].0),
                        s[0].1 + t * (s[1].1 - s[0].1),
                    );
                    assert!(
                        !(x > a.0 && x < a.2 && y > a.1 && y < a.3),
                        "a label sits on a curve at ({x}, {y})"
                    );
                }
            }
        }
    }
}
