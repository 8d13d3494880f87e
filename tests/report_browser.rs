//! `dsm report` by running the binary: the page opens in a real browser (headless Chromium)
//! with no console error and every figure of report.json present, and a screenshot is
//! taken; every number of the page's tables is one of report.json; the API unbalance amount
//! and the margins follow API 617's formulas computed here by hand; bad analysis files are
//! one line with exit code 2.

mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use support::{dsm, scratch};

/// The scratch directory `name` of this test, emptied.
fn fresh_scratch(name: &str) -> PathBuf {
    let dir = scratch(&format!("report-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn rotors(name: &str) -> String {
    format!("{}/rotors/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// Runs the report of the Nelson–McVaugh example into `dir`; returns report.json.
fn report(dir: &Path) -> serde_json::Value {
    let o = dsm(&[
        "report",
        &rotors("nelson-mcvaugh.toml"),
        "--analysis",
        &rotors("nelson-mcvaugh.analysis.toml"),
        "--out",
        dir.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap()
}

const CHROMIUM: &str = "/usr/bin/chromium";

fn chromium(profile: &Path, extra: &[&str], page: &Path) -> Output {
    Command::new(CHROMIUM)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            &format!("--user-data-dir={}", profile.display()),
            "--enable-logging=stderr",
            "--v=0",
        ])
        .args(extra)
        .arg(format!("file://{}", page.display()))
        .output()
        .expect("chromium runs")
}

#[test]
fn the_page_opens_in_chromium_with_every_figure_and_no_console_error() {
    if !Path::new(CHROMIUM).exists() {
        if std::env::var("DSM_SKIP_BROWSER").as_deref() == Ok("1") {
            eprintln!("DSM_SKIP_BROWSER=1: the browser test is skipped");
            return;
        }
        panic!(
            "{CHROMIUM} is missing: install it with `apt-get install chromium` (as .ci/run \
             does), or set DSM_SKIP_BROWSER=1 to skip this test"
        );
    }
    let dir = fresh_scratch("browser");
    let v = report(&dir);
    let page = dir.join("report.html");
    let shot = dir.join("report.png");
    let profile = fresh_scratch("browser-profile");
    let o = chromium(
        &profile,
        &[
            &format!("--screenshot={}", shot.display()),
            "--window-size=1200,3000",
        ],
        &page,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stderr = String::from_utf8_lossy(&o.stderr);
    let console: Vec<&str> = stderr.lines().filter(|l| l.contains("CONSOLE")).collect();
    for l in &console {
        let l = l.to_lowercase();
        assert!(
            !(l.contains("error") || l.contains("uncaught")),
            "console: {l}"
        );
    }
    let png = std::fs::read(&shot).expect("the screenshot is written");
    assert!(png.len() > 10_000 && png.starts_with(b"\x89PNG"));

    let profile = fresh_scratch("browser-profile-dom");
    let o = chromium(&profile, &["--dump-dom"], &page);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let dom = String::from_utf8_lossy(&o.stdout);
    let figures = v["figures"].as_array().unwrap();
    // Rotor, UCS map, two mode shapes below 125 % MCS, 2 cases x 3 probes, Level I.
    assert_eq!(figures.len(), 11);
    assert_eq!(dom.matches("<svg").count(), figures.len());
    for f in figures {
        let id = f["id"].as_str().unwrap();
        assert!(dom.contains(&format!("id=\"fig-{id}\"")), "{id} missing");
        assert!(dir.join(f["file"].as_str().unwrap()).is_file());
    }
    assert!(!dom.contains("http://") || !dom.contains("src=\"http"));
}

fn numbers_of(v: &serde_json::Value, out: &mut Vec<f64>) {
    match v {
        serde_json::Value::Number(n) => out.push(n.as_f64().unwrap()),
        serde_json::Value::Array(a) => a.iter().for_each(|x| numbers_of(x, out)),
        serde_json::Value::Object(o) => o.values().for_each(|x| numbers_of(x, out)),
        // Numbers quoted in the JSON's own text (a rule, a note) count too.
        serde_json::Value::String(s) => out.extend(
            s.split(|c: char| !(c.is_ascii_digit() || ".eE+-".contains(c)))
                .filter_map(|t| t.parse::<f64>().ok()),
        ),
        _ => {}
    }
}

/// The text of every `<td>` of the page.
fn cells(html: &str) -> Vec<String> {
    html.split("<td>")
        .skip(1)
        .map(|c| c.split("</td>").next().unwrap().to_string())
        .collect()
}

#[test]
fn every_number_of_the_tables_is_from_the_json() {
    let dir = fresh_scratch("numbers");
    let v = report(&dir);
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(!html.contains("<script") && !html.contains("<link") && !html.contains("src="));
    let mut all = Vec::new();
    numbers_of(&v, &mut all);
    let mut checked = 0;
    for c in cells(&html) {
        for token in c.split([' ', ',']).filter(|t| !t.is_empty()) {
            let Ok(t) = token.parse::<f64>() else {
                continue;
            };
            // Shown to 6 significant digits.
            let found = all
                .iter()
                .any(|&x| (x - t).abs() <= 5.000001e-6 * x.abs().max(1e-300));
            assert!(
                found,
                "the page shows {token}, which report.json does not have"
            );
            checked += 1;
        }
    }
    assert!(checked > 100, "only {checked} numbers on the page");
    // The margin table has every peak of report.json.
    let peaks: usize = v["responses"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["peaks"].as_array().unwrap().len())
        .sum();
    assert_eq!(v["summary"]["peaks"], peaks);
}

#[test]
fn api_amount_and_margins_follow_api_617() {
    let dir = fresh_scratch("api");
    let v = report(&dir);
    // U = 6350 W / N [g mm], W = 2 kg, N = 3000 rad/s in rpm.
    let n = 3000.0 * 30.0 / std::f64::consts::PI;
    let u = &v["inputs"]["unbalance"][0];
    let expected = 6350.0 * 2.0 / n;
    assert!((u["amount_g_mm"].as_f64().unwrap() - expected).abs() < 1e-12 * expected);
    assert!((u["me"].as_f64().unwrap() - expected * 1e-6).abs() < 1e-18);
    let (min, max) = (2500.0, 3000.0);
    for r in v["responses"].as_array().unwrap() {
        assert!(!r["peaks"].as_array().unwrap().is_empty());
        for p in r["peaks"].as_array().unwrap() {
            let nc = p["speed"].as_f64().unwrap();
            let af = p["amplification_factor"].as_f64().unwrap();
            let (margin, required) = if nc < min {
                let r = if af < 2.5 {
                    0.0
                } else {
                    f64::min(16.0, 17.0 * (1.0 - 1.0 / (af - 1.5)))
                };
                (100.0 * (min - nc) / min, r)
            } else {
                let r = if af < 2.5 {
                    0.0
                } else {
                    f64::min(26.0, 10.0 + 17.0 * (1.0 - 1.0 / (af - 1.5)))
                };
                (100.0 * (nc - max) / max, r)
            };
            assert!((p["margin_percent"].as_f64().unwrap() - margin).abs() < 1e-9);
            assert!((p["required_margin_percent"].as_f64().unwrap() - required).abs() < 1e-9);
            assert_eq!(p["meets"], margin >= required);
            if let Some([n1, n2]) = p["half_power"]
                .as_array()
                .map(|a| [a[0].as_f64().unwrap(), a[1].as_f64().unwrap()])
            {
                assert!((af - nc / (n2 - n1)).abs() < 1e-9 * af);
            }
        }
    }
    // The Level I Q_A of the file's one stage, B HP / (Omega D H) rho_d / rho_s.
    let qa = 3.0 * 2.0e4 / (3000.0 * 0.066 * 0.005) * (14.0 / 10.0);
    assert!((v["level1"]["qa"].as_f64().unwrap() - qa).abs() < 1e-9 * qa);
}

#[test]
fn bad_analysis_files_are_one_line_and_exit_2() {
    let dir = fresh_scratch("bad");
    let text = std::fs::read_to_string(rotors("nelson-mcvaugh.analysis.toml")).unwrap();
    let cases = [
        (
            text.replace("trip_speed = 3150.0", "trip_sped = 3150.0"),
            "trip_sped = 3150.0",
        ),
        (
            text.replace("probes = [4, 10, 14]", "probes = [4, 10, 99]"),
            "probes[2] = 99",
        ),
        (
            text.replace("bearing_load = 2.0", "bearing_load = -2.0"),
            "bearing_load = -2.0",
        ),
    ];
    for (i, (t, key)) in cases.iter().enumerate() {
        let path = dir.join(format!("bad{i}.toml"));
        std::fs::write(&path, t).unwrap();
        let o = dsm(&[
            "report",
            &rotors("nelson-mcvaugh.toml"),
            "--analysis",
            path.to_str().unwrap(),
            "--out",
            dir.join("out").to_str().unwrap(),
            "--quiet",
        ]);
        assert_eq!(o.status.code(), Some(2), "{key}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(e.trim_end().lines().count(), 1, "{e}");
        assert!(e.contains(key), "{key}: {e}");
        assert!(!dir.join("out").join("report.html").exists());
    }
}
