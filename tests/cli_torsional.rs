//! `dsm torsional` by running the `dsm` binary: the JSON of the natural frequencies with the
//! rigid-body mode of a free train, the SVG of the mode shapes, and bad input in the rotor
//! file (a coupling of non-positive stiffness) as one line naming file, key and value, exit 2.

mod support;

use support::{dsm, scratch};

fn train() -> String {
    format!(
        "{}/rotors/motor-pump-train.toml",
        env!("CARGO_MANIFEST_DIR")
    )
}

#[test]
fn json_lists_the_natural_frequencies_with_the_rigid_body_mode() {
    let o = dsm(&["torsional", &train(), "--count", "4", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["units"]["frequency"], "rad/s");
    let list = v["natural_frequencies"].as_array().unwrap();
    assert_eq!(list.len(), 4);
    assert_eq!(list[0]["index"], 1);
    assert_eq!(list[0]["frequency"], 0.0);
    assert_eq!(list[0]["rigid_body"], true);
    let w: Vec<f64> = list
        .iter()
        .map(|m| m["frequency"].as_f64().unwrap())
        .collect();
    assert!(w.windows(2).all(|p| p[0] < p[1]), "{w:?}");
    assert!(list[1..].iter().all(|m| m["rigid_body"] == false));
    // The first elastic mode is the motor against the pump on the coupling in series with
    // the shafts between the motor core and the impeller: near the two-inertia value
    // sqrt(k (I1 + I2) / (I1 I2)), the shafts' own inertia lumped with the disks.
    let (g, rho) = (2.1e11 / 2.6, 7850.0);
    let jp = |d: f64| std::f64::consts::PI * d.powi(4) / 32.0;
    let flex = 1.0 / 4.5e4 + 0.25 / (g * jp(0.08)) + 0.2 / (g * jp(0.06)) + 0.75 / (g * jp(0.05));
    let k = 1.0 / flex;
    let i1 = 1.8 + 0.012 + rho * (0.5 * jp(0.08) + 0.2 * jp(0.06));
    let i2 = 0.16 + 0.010 + rho * 0.75 * jp(0.05);
    let two_mass = (k * (i1 + i2) / (i1 * i2)).sqrt();
    assert!(
        (w[1] / two_mass - 1.0).abs() < 0.05,
        "{} vs {two_mass}",
        w[1]
    );
    // --max gives the same frequencies.
    let o = dsm(&[
        "torsional",
        &train(),
        "--max",
        &format!("{}", w[3] * 1.0001),
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let again: Vec<f64> = v["natural_frequencies"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["frequency"].as_f64().unwrap())
        .collect();
    // (other brackets: the same roots to the last bits).
    assert_eq!(again.len(), w.len());
    for (a, b) in again.iter().zip(&w) {
        assert!((a - b).abs() <= 1e-14 * b, "{a} vs {b}");
    }
}

#[test]
fn text_and_svg() {
    let svg = scratch("cli-torsional").join("modes.svg");
    let o = dsm(&[
        "torsional",
        &train(),
        "--count",
        "3",
        "--svg",
        &svg.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.starts_with("torsional natural frequencies of motor-pump-train"));
    assert!(text.contains("frequency [rad/s]"));
    assert_eq!(text.lines().count(), 2 + 3);
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.contains("mode 1: rigid-body rotation") && s.contains("mode 3:"));
    assert!(s.contains("angle of twist") && s.contains("shaft torque"));
    let _ = std::fs::remove_file(&svg);
}

#[test]
fn a_coupling_of_non_positive_stiffness_is_one_line_exit_2() {
    let text = std::fs::read_to_string(train()).unwrap();
    for bad in ["0.0", "-4.5e4"] {
        let path = scratch("cli-torsional").join(format!("bad{bad}.toml"));
        std::fs::write(
            &path,
            text.replacen("stiffness = 4.5e4", &format!("stiffness = {bad}"), 1),
        )
        .unwrap();
        let o = dsm(&["torsional", &path.display().to_string()]);
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(&path.display().to_string()), "{err}");
        assert!(
            err.contains(&format!("coupling[0].stiffness = {bad}")),
            "{err}"
        );
        assert!(err.contains("must be positive"), "{err}");
        assert!(o.stdout.is_empty());
    }
    // A coupling at an end of the train.
    let path = scratch("cli-torsional").join("end.toml");
    std::fs::write(
        &path,
        text.replacen("node = 3\nstiffness", "node = 6\nstiffness", 1),
    )
    .unwrap();
    let o = dsm(&["torsional", &path.display().to_string()]);
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("coupling[0].node = 6"), "{err}");
}

#[test]
fn interference_diagram_lists_the_order_crossings() {
    let svg = scratch("cli-torsional").join("interference.svg");
    let o = dsm(&[
        "torsional",
        &train(),
        "--interference",
        "--orders",
        "1,2",
        "--speeds",
        "0:3000rpm:31",
        "--json",
        "--svg",
        &svg.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let top = 3000.0 * std::f64::consts::PI / 30.0;
    let freqs: Vec<f64> = v["natural_frequencies"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["rigid_body"] == false)
        .map(|m| m["frequency"].as_f64().unwrap())
        .collect();
    // Every frequency the 2X line reaches is listed, and nothing above it.
    assert!(freqs.iter().all(|&f| f <= 2.0 * top));
    let crossings = v["crossings"].as_array().unwrap();
    let expected = [1.0, 2.0]
        .iter()
        .map(|k| freqs.iter().filter(|&&f| f / k <= top).count())
        .sum::<usize>();
    assert!(expected >= 1);
    assert_eq!(crossings.len(), expected);
    for c in crossings {
        let (k, s, f) = (
            c["order"].as_f64().unwrap(),
            c["speed"].as_f64().unwrap(),
            c["frequency"].as_f64().unwrap(),
        );
        assert!((k * s - f).abs() <= 1e-12 * f && s <= top * (1.0 + 1e-15));
    }
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.contains("1X") && s.contains("2X") && s.contains("mode 2"));
    let _ = std::fs::remove_file(&svg);
    // An order that is not positive is bad input.
    let o = dsm(&[
        "torsional",
        &train(),
        "--interference",
        "--orders",
        "1,-2",
        "--speeds",
        "0:100:3",
    ]);
    assert_eq!(o.status.code(), Some(2));
}
