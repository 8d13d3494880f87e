//! Shaft torque (`torque` [N m] per `[[shaft]]` element, docs/theory.md section 13) on the
//! command line, by running the `dsm` binary: a non-finite or mistyped torque is bad input
//! naming file, key and value (exit 2, one line); a torque the undamped analyses do not take
//! is refused by name, pointing to `dsm damped`, which solves it.

use std::process::{Command, Output};

fn dsm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dsm"))
        .args(args)
        .output()
        .expect("the dsm binary runs")
}

fn fig4() -> String {
    format!(
        "{}/rotors/raffa-vatta-fig4.toml",
        env!("CARGO_MANIFEST_DIR")
    )
}

/// The Fig. 4 rotor file with `from` replaced by `to`, written to a scratch file.
fn edited(name: &str, from: &str, to: &str) -> String {
    let dir = std::env::temp_dir().join(format!("dsm-cli-torque-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(fig4()).unwrap();
    assert!(text.contains(from), "`{from}` not in the Fig. 4 file");
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    path.display().to_string()
}

/// Exit code 2 and one `error: ...` line on stderr containing every one of `needles`.
fn bad(args: &[&str], needles: &[&str]) {
    let o = dsm(args);
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: not one line: {err}");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in: {err}");
    }
    assert!(o.stdout.is_empty(), "{args:?}: output despite the error");
}

const OD: &str = "od = 0.02       # outer";

#[test]
fn non_finite_or_mistyped_torque_is_bad_input() {
    for (name, value, needles) in [
        ("torque-nan", "nan", &["shaft[0].torque", "nan", ":17:"][..]),
        ("torque-inf", "-inf", &["shaft[0].torque", "-inf"][..]),
        (
            "torque-string",
            "\"10\"",
            &["shaft[0].torque", "\"10\""][..],
        ),
    ] {
        let f = edited(name, OD, &format!("od = 0.02\ntorque = {value} #"));
        bad(&["critical", &f, "--count", "2"], needles);
    }
}

#[test]
fn undamped_analyses_refuse_torque_and_point_to_damped() {
    let f = edited("torque-critical", OD, "od = 0.02\ntorque = 50.0 #");
    for args in [
        vec!["critical", f.as_str(), "--count", "2"],
        vec!["whirl", f.as_str(), "--spin", "100", "--count", "2"],
    ] {
        bad(&args, &["torque = 50", "dsm damped"]);
    }
    // The damped analysis takes it.
    let o = dsm(&["damped", &f, "--spin", "100", "--count", "2", "--json"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}
