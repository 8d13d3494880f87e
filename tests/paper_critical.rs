//! Paper reproduction: critical speeds and whirl speeds of Raffa & Vatta (1996) and of
//! Kikuchi's three-disk rotor against the independent 40-digit references in
//! `tests/data/reference/`, with the rotors read from the shipped files in `rotors/`.

use dsm_runtime::WhirlClass;
use dsm_runtime::*;
use dsm_runtime::{critical_speeds, whirl_speeds, CriticalQuery, Direction};
use serde_json::Value;

mod support;
use support::{reference, rotor_file};

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| match x {
            Value::String(s) => s.parse().unwrap(),
            x => x.as_f64().unwrap(),
        })
        .collect()
}

/// Largest relative error; panics with the table when above `tol`.
fn compare(what: &str, got: &[f64], expect: &[f64], tol: f64) -> f64 {
    assert_eq!(got.len(), expect.len(), "{what}: {got:?} vs {expect:?}");
    let mut worst = 0.0f64;
    for (k, (g, e)) in got.iter().zip(expect).enumerate() {
        let rel = ((g - e) / e).abs();
        worst = worst.max(rel);
        if rel > tol {
            eprintln!("{what} #{}: {g} vs {e} (rel {rel:e})", k + 1);
        }
    }
    eprintln!("{what}: max rel error {worst:e}");
    assert!(
        worst <= tol,
        "{what}: max rel error {worst:e} above {tol:e}"
    );
    worst
}

#[test]
fn table1_forward_critical_speeds() {
    let r = rotor_file("raffa-vatta-fig4.toml");
    let refs = reference("fig4_table1.json");
    let expect = numbers(&refs["forward_critical_speeds_str"]);
    let got = critical_speeds(&r, CriticalQuery::First(10).direction(Direction::Forward)).unwrap();
    let speeds: Vec<f64> = got.iter().map(|c| c.speed).collect();
    compare("Table 1 forward", &speeds, &expect, 1e-12);
    for (k, c) in got.iter().enumerate() {
        assert_eq!(c.index, k + 1);
        assert_eq!(c.whirl, WhirlClass::Forward);
        assert_eq!(c.forward_fraction, 1.0);
    }
    // The paper's DSM column, as printed (rounded to 3-5 digits, some last digits off by
    // one): agreement to the printed precision, 5e-4 relative.
    for row in refs["table1"].as_array().unwrap() {
        let k = row["mode"].as_u64().unwrap() as usize - 1;
        let p = row["paper_dsm"].as_f64().unwrap();
        assert!(
            ((speeds[k] - p) / p).abs() < 5e-4,
            "mode {}: {} vs paper {p}",
            k + 1,
            speeds[k]
        );
    }
}

#[test]
fn table1_backward_critical_speeds() {
    let r = rotor_file("raffa-vatta-fig4.toml");
    let refs = reference("fig4_table1.json");
    let expect = numbers(&refs["backward_critical_speeds_str"]);
    let got = critical_speeds(
        &r,
        CriticalQuery::First(expect.len()).direction(Direction::Backward),
    )
    .unwrap();
    let speeds: Vec<f64> = got.iter().map(|c| c.speed).collect();
    compare("Table 1 backward", &speeds, &expect, 1e-12);
    assert!(got.iter().all(|c| c.whirl == WhirlClass::Backward));
    // Both directions together: the union, ascending, each with its branch index.
    let w = expect.last().unwrap() * 1.0001;
    let both = critical_speeds(&r, CriticalQuery::Below(w)).unwrap();
    let forward = numbers(&refs["forward_critical_speeds_str"]);
    let nf = forward.iter().filter(|&&x| x <= w).count();
    assert_eq!(both.len(), expect.len() + nf);
    assert!(both.windows(2).all(|p| p[0].speed <= p[1].speed));
}

#[test]
fn table1_other_beam_theories() {
    let r = rotor_file("raffa-vatta-fig4.toml");
    let refs = reference("fig4_table1.json");
    let other = &refs["other_theories_same_geometry"];
    for (name, theory) in [
        ("rayleigh", BeamTheory::Rayleigh),
        ("shear", BeamTheory::Shear),
        ("euler", BeamTheory::EulerBernoulli),
    ] {
        let rt = r.with_theory(theory);
        for (dir, direction) in [
            ("forward", Direction::Forward),
            ("backward", Direction::Backward),
        ] {
            let expect = numbers(&other[name][dir]);
            let got = critical_speeds(
                &rt,
                CriticalQuery::Below(expect.last().unwrap() * 1.0001).direction(direction),
            )
            .unwrap();
            let speeds: Vec<f64> = got.iter().map(|c| c.speed).collect();
            if name == "euler" {
                // The reference's first Euler-Bernoulli roots differ from ours by 4.5e-10
                // (forward, 69.88939799013) and 6.7e-12 (backward) while the other 18
                // Euler-Bernoulli roots agree to 1e-15: the certified count is already 1 at
                // 69.8893979622 (0 at 69.8893979552), and the element matrices there agree
                // with the direct transcription of Eq. 17 to 4e-16, so we take those two
                // reference entries to be loosely converged and hold them to 1e-9 only.
                compare(&format!("euler {dir} #1"), &speeds[..1], &expect[..1], 1e-9);
                compare(
                    &format!("euler {dir} #2.."),
                    &speeds[1..],
                    &expect[1..],
                    1e-12,
                );
                continue;
            }
            compare(&format!("{name} {dir}"), &speeds, &expect, 1e-12);
        }
    }
}

#[test]
fn first_n_and_below_w_agree_beyond_the_reference_lists() {
    // The reference lists stop at some speed; the count goes on. `First(n)` and `Below(w)` must
    // return the same roots, and the first ones must be the reference's.
    let r = rotor_file("raffa-vatta-fig4.toml").with_theory(BeamTheory::Rayleigh);
    let refs = reference("fig4_table1.json");
    let expect = numbers(&refs["other_theories_same_geometry"]["rayleigh"]["forward"]);
    let first =
        critical_speeds(&r, CriticalQuery::First(30).direction(Direction::Forward)).unwrap();
    assert_eq!(first.len(), 30);
    let speeds: Vec<f64> = first.iter().map(|c| c.speed).collect();
    compare(
        "Rayleigh forward, first 9 of 30",
        &speeds[..expect.len()],
        &expect,
        1e-12,
    );
    let below = critical_speeds(
        &r,
        CriticalQuery::Below(speeds[29]).direction(Direction::Forward),
    )
    .unwrap();
    assert_eq!(below.len(), 30);
    for (a, b) in below.iter().zip(&first) {
        assert_eq!(a.index, b.index);
        assert!(
            ((a.speed - b.speed) / b.speed).abs() < 1e-14,
            "{} vs {}",
            a.speed,
            b.speed
        );
    }
}

#[test]
fn table1_whirl_speeds() {
    let r = rotor_file("raffa-vatta-fig4.toml");
    let refs = reference("fig4_table1.json");
    for case in refs["whirl_speeds"].as_array().unwrap() {
        let spin = case["spin"].as_f64().unwrap();
        let fwd = numbers(&case["forward"]);
        let bwd: Vec<f64> = numbers(&case["backward"]).iter().map(|x| -x).collect();
        let got = whirl_speeds(
            &r,
            spin,
            CriticalQuery::First(fwd.len()).direction(Direction::Forward),
        )
        .unwrap();
        let speeds: Vec<f64> = got.iter().map(|w| w.speed).collect();
        compare(
            &format!("whirl forward at spin {spin}"),
            &speeds,
            &fwd,
            1e-12,
        );
        let got = whirl_speeds(
            &r,
            spin,
            CriticalQuery::First(bwd.len()).direction(Direction::Backward),
        )
        .unwrap();
        let speeds: Vec<f64> = got.iter().map(|w| w.speed).collect();
        compare(
            &format!("whirl backward at spin {spin}"),
            &speeds,
            &bwd,
            1e-12,
        );
        assert!(got
            .iter()
            .all(|w| w.whirl == WhirlClass::Backward && w.spin == spin));
        // Together: forward and backward interleaved by speed; at zero spin they coincide.
        let both = whirl_speeds(&r, spin, CriticalQuery::First(2 * fwd.len())).unwrap();
        assert!(both.windows(2).all(|p| p[0].speed <= p[1].speed));
    }
}

/// The synchronous line of the Campbell diagram crosses the forward whirl curves exactly at
/// the forward critical speeds: at spin = a critical speed, that speed is a whirl speed.
#[test]
fn synchronous_line_crosses_whirl_curves_at_critical_speeds() {
    let r = rotor_file("raffa-vatta-fig4.toml");
    let crit = critical_speeds(&r, CriticalQuery::First(4).direction(Direction::Forward)).unwrap();
    for c in &crit {
        let ws = whirl_speeds(
            &r,
            c.speed,
            CriticalQuery::Below(c.speed * 1.01).direction(Direction::Forward),
        )
        .unwrap();
        let w = ws.iter().find(|w| w.index == c.index).unwrap();
        assert!(
            ((w.speed - c.speed) / c.speed).abs() < 1e-12,
            "{} vs {}",
            w.speed,
            c.speed
        );
    }
}

#[test]
fn kikuchi_undamped_critical_speeds_and_whirl_class() {
    let r = rotor_file("kikuchi-three-disk.toml");
    let refs = reference("kikuchi_fig6.json");
    let list = refs["undamped_critical_speeds"].as_array().unwrap();
    let expect: Vec<f64> = list
        .iter()
        .map(|c| c["omega_str"].as_str().unwrap().parse().unwrap())
        .collect();
    let got = critical_speeds(&r, CriticalQuery::First(expect.len())).unwrap();
    let speeds: Vec<f64> = got.iter().map(|c| c.speed).collect();
    compare("Kikuchi undamped critical speeds", &speeds, &expect, 1e-12);
    let mut worst = 0.0f64;
    for (k, (c, e)) in got.iter().zip(list).enumerate() {
        assert_eq!(c.index, k + 1);
        assert_eq!(
            c.whirl.name(),
            e["whirl"].as_str().unwrap(),
            "mode {}",
            k + 1
        );
        let f = e["forward_energy_fraction"].as_f64().unwrap();
        worst = worst.max((c.forward_fraction - f).abs());
        assert!(
            (c.forward_fraction - f).abs() < 1e-8,
            "mode {}: fraction {} vs {f}",
            k + 1,
            c.forward_fraction
        );
    }
    eprintln!("Kikuchi forward fractions: max abs error {worst:e}");
}

/// Anisotropic bearings (one real-plane branch): the Campbell diagram's synchronous line meets
/// the whirl curves at the critical speeds, and the Campbell curves are the whirl speeds of the
/// same count index.
#[test]
fn kikuchi_campbell_crossings_are_the_critical_speeds() {
    let r = rotor_file("kikuchi-three-disk.toml");
    let crit = critical_speeds(&r, CriticalQuery::First(4)).unwrap();
    let spins: Vec<f64> = crit.iter().map(|c| c.speed).collect();
    let d = dsm_runtime::campbell(&r, &spins, 10).unwrap();
    for (c, ws) in crit.iter().zip(&d.whirl) {
        let hit = ws
            .iter()
            .map(|w| ((w.speed - c.speed) / c.speed).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(
            hit < 1e-12,
            "no whirl speed at the critical speed {} (closest rel {hit:e})",
            c.speed
        );
    }
    let curve = d.curve(None, 1);
    assert!(curve.iter().all(|s| s.is_some()));
    let direct = whirl_speeds(&r, spins[2], CriticalQuery::First(1)).unwrap();
    let c2 = curve[2].unwrap();
    assert!(
        ((c2 - direct[0].speed) / c2).abs() < 1e-13,
        "{c2} vs {}",
        direct[0].speed
    );
}

/// Nelson-McVaugh (cross-coupled bearings, one real-plane branch): the first 8 critical speeds
/// and the first 6 whirl speeds at 20000 rpm against the 40-digit matrix-exponential evaluation
/// of `bench/reference/critical_mp.py` (its roots are certified by a sign change of the
/// pole-free determinant; its scans find no other root below the last). Measured: 7.3e-13 and
/// 9.6e-13 at worst; the rotor's short stiff elements make its f64 matrix the
/// worst-conditioned of the paper's, so the bar is 1e-11, not Kikuchi's 1e-12.
#[test]
fn nelson_mcvaugh_critical_and_whirl_speeds_to_the_40_digit_evaluation() {
    let r = rotor_file("nelson-mcvaugh.toml");
    let path = format!(
        "{}/tests/data/reference/nelson_mcvaugh_critical_mp.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let refs: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let expect = numbers(&refs["critical_speeds"]);
    assert_eq!(expect.len(), 8);
    let got = critical_speeds(&r, CriticalQuery::First(expect.len())).unwrap();
    let speeds: Vec<f64> = got.iter().map(|c| c.speed).collect();
    compare("Nelson-McVaugh critical speeds", &speeds, &expect, 1e-11);
    let at = &refs["whirl_speeds_at_spin"];
    let spin: f64 = at["spin"].as_str().unwrap().parse().unwrap();
    let expect = numbers(&at["whirl_speeds"]);
    assert_eq!(expect.len(), 6);
    let got = whirl_speeds(&r, spin, CriticalQuery::First(expect.len())).unwrap();
    let speeds: Vec<f64> = got.iter().map(|c| c.speed).collect();
    compare(
        "Nelson-McVaugh whirl speeds at 20000 rpm",
        &speeds,
        &expect,
        1e-11,
    );
}
