use super::*;

/// Friswell, Penny, Garvey & Lees, *Dynamics of Rotating Machines* (Cambridge, 2010),
/// Example 5.5.1: a short bearing, D = 100 mm, L = 30 mm, c = 0.1 mm, eta = 0.1 Pa s,
/// 1500 rev/min, static load 525 N (vertical). The book prints (x horizontal, y vertical)
/// K = [12.81 16.39; -25.06 8.815] MN/m and C = [232.9 -81.92; -81.92 294.9] kN s/m.
fn friswell_5_5_1() -> ShortJournal {
    ShortJournal::new(0.1, 0.03, 0.1e-3, 0.1, [0.0, -525.0], JournalLoad::Given).unwrap()
}

const FRISWELL_SPEED: f64 = 1500.0 * 2.0 * PI / 60.0;

/// `v` agrees with the printed `printed`, given to `digits` significant digits.
fn agrees_to_print(v: f64, printed: f64, digits: i32) -> bool {
    let unit = 10f64.powi(printed.abs().log10().floor() as i32 - digits + 1);
    (v - printed).abs() <= 0.5 * unit
}

#[test]
fn friswell_example_5_5_1_to_every_printed_digit() {
    let s = friswell_5_5_1().state(FRISWELL_SPEED);
    let c = s.coefficients;
    let k = [
        (c.kxx / 1e6, 12.81, 4),
        (c.kxy / 1e6, 16.39, 4),
        (c.kyx / 1e6, -25.06, 4),
        (c.kyy / 1e6, 8.815, 4),
    ];
    let d = [
        (c.cxx / 1e3, 232.9, 4),
        (c.cxy / 1e3, -81.92, 4),
        (c.cyx / 1e3, -81.92, 4),
        (c.cyy / 1e3, 294.9, 4),
    ];
    for (i, (v, p, n)) in k.into_iter().chain(d).enumerate() {
        assert!(
            agrees_to_print(v, p, n),
            "coefficient {i}: {v} vs printed {p}"
        );
    }
}

/// The film force on the journal [N] at centre `(x, y)` [m] moving at `(vx, vy)` [m/s],
/// spin `omega` [rad/s]: the short-bearing pressure `int p dz = -mu L^3 / h^3 (e_t cos th +
/// e (psi_t - omega/2) sin th)` integrated by Simpson's rule over the fixed half film
/// `0 < th < pi` (th from the largest gap, with the rotation).
fn film_force(b: &ShortJournal, omega: f64, q: [f64; 4]) -> [f64; 2] {
    let [x, y, vx, vy] = q;
    let (r, l, c, mu) = (0.5 * b.diameter, b.length, b.clearance, b.viscosity);
    let e = x.hypot(y);
    let psi = y.atan2(x);
    let (er, et) = ([psi.cos(), psi.sin()], [-psi.sin(), psi.cos()]);
    let e_t = vx * er[0] + vy * er[1];
    let psi_t = (vx * et[0] + vy * et[1]) / e;
    let n = 20_000;
    let hstep = PI / n as f64;
    let (mut fr, mut ft) = (0.0, 0.0);
    for i in 0..=n {
        let th = i as f64 * hstep;
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let h = c + e * th.cos();
        let p =
            -mu * l.powi(3) / h.powi(3) * (e_t * th.cos() + e * (psi_t - 0.5 * omega) * th.sin());
        fr += w * p * th.cos();
        ft += w * p * th.sin();
    }
    let (fr, ft) = (fr * r * hstep / 3.0, ft * r * hstep / 3.0);
    [fr * er[0] + ft * et[0], fr * er[1] + ft * et[1]]
}

#[test]
fn coefficients_are_the_derivatives_of_the_film_force() {
    for (b, omega) in [
        (friswell_5_5_1(), FRISWELL_SPEED),
        (friswell_5_5_1(), 0.3 * FRISWELL_SPEED),
        (
            ShortJournal::new(0.08, 0.02, 80e-6, 0.02, [300.0, -900.0], JournalLoad::Given)
                .unwrap(),
            700.0,
        ),
    ] {
        let s = b.state(omega);
        let e = s.eccentricity_ratio * b.clearance;
        let q0 = [
            e * s.displacement_angle.cos(),
            e * s.displacement_angle.sin(),
            0.0,
            0.0,
        ];
        // At rest there the film carries the load.
        let f0 = film_force(&b, omega, q0);
        let w = b.load[0].hypot(b.load[1]);
        for k in 0..2 {
            assert!(
                (f0[k] + b.load[k]).abs() < 1e-9 * w,
                "{f0:?} vs {:?}",
                b.load
            );
        }
        let steps = [
            1e-6 * b.clearance,
            1e-6 * b.clearance,
            1e-6 * b.clearance * omega,
            1e-6 * b.clearance * omega,
        ];
        let mut jac = [[0.0; 4]; 2];
        for j in 0..4 {
            let (mut qp, mut qm) = (q0, q0);
            qp[j] += steps[j];
            qm[j] -= steps[j];
            let (fp, fm) = (film_force(&b, omega, qp), film_force(&b, omega, qm));
            for i in 0..2 {
                jac[i][j] = -(fp[i] - fm[i]) / (2.0 * steps[j]);
            }
        }
        let c = s.coefficients;
        let got = [[c.kxx, c.kxy, c.cxx, c.cxy], [c.kyx, c.kyy, c.cyx, c.cyy]];
        let kscale = c.kxx.abs().max(c.kyy.abs());
        let cscale = c.cxx.abs().max(c.cyy.abs());
        for i in 0..2 {
            for j in 0..4 {
                let scale = if j < 2 { kscale } else { cscale };
                assert!(
                    (got[i][j] - jac[i][j]).abs() < 1e-7 * scale,
                    "({i},{j}): {} vs {}",
                    got[i][j],
                    jac[i][j]
                );
            }
        }
    }
}

/// The dimensionless coefficients `k c / W`, `c c Omega / W` in the frame of the line of
/// centres (`r`, `t`).
fn dimensionless(b: &ShortJournal, omega: f64) -> (f64, [[f64; 2]; 2], [[f64; 2]; 2]) {
    let s = b.state(omega);
    let w = b.load[0].hypot(b.load[1]);
    let (sn, cs) = s.displacement_angle.sin_cos();
    let t = [[cs, -sn], [sn, cs]];
    let c = s.coefficients;
    let back = |m: [[f64; 2]; 2], scale: f64| {
        let mut out = [[0.0; 2]; 2];
        for (i, row) in out.iter_mut().enumerate() {
            for (j, o) in row.iter_mut().enumerate() {
                for p in 0..2 {
                    for q in 0..2 {
                        *o += t[p][i] * m[p][q] * t[q][j] * scale;
                    }
                }
            }
        }
        out
    };
    let k = back([[c.kxx, c.kxy], [c.kyx, c.kyy]], b.clearance / w);
    let d = back([[c.cxx, c.cxy], [c.cyx, c.cyy]], b.clearance * omega / w);
    (s.eccentricity_ratio, k, d)
}

#[test]
fn centred_limit() {
    // eps -> 0 (light load, high speed): k c / W -> [8/pi, 1/eps; -1/eps, 4/pi] and
    // c c Omega / W -> [2/eps, -8/pi; -8/pi, 2/eps], the journal moving at right angles to
    // the load; the attitude angle -> pi/2.
    let b = ShortJournal::new(0.1, 0.03, 0.1e-3, 0.1, [0.0, -1e-3], JournalLoad::Given).unwrap();
    let omega = 1e4;
    let (eps, k, d) = dimensionless(&b, omega);
    assert!(eps < 1e-6, "{eps}");
    let close = |a: f64, b: f64| (a - b).abs() < 1e-5 * b.abs().max(1.0);
    assert!(close(k[0][0], 8.0 / PI), "{k:?}");
    assert!(close(k[1][1], 4.0 / PI), "{k:?}");
    assert!(
        close(k[0][1] * eps, 1.0) && close(k[1][0] * eps, -1.0),
        "{k:?}"
    );
    assert!(
        close(d[0][0] * eps, 2.0) && close(d[1][1] * eps, 2.0),
        "{d:?}"
    );
    assert!(
        close(d[0][1], -8.0 / PI) && close(d[1][0], -8.0 / PI),
        "{d:?}"
    );
    let s = b.state(omega);
    assert!((s.attitude_angle - 0.5 * PI).abs() < 1e-5);
    // Along the load's perpendicular: x, to the right of a load in -y for positive spin.
    assert!(s.displacement_angle.abs() < 1e-5);
    // No load at all: the centred journal, finite.
    let free = ShortJournal::new(0.1, 0.03, 0.1e-3, 0.1, [0.0, 0.0], JournalLoad::Given).unwrap();
    let c = free.state(omega).coefficients;
    let a = 0.1 * 0.05 * 0.03f64.powi(3) / 1e-8;
    assert!((c.kxy - a * omega * PI / 4e-4).abs() < 1e-12 * c.kxy.abs());
    assert_eq!((c.kxx, c.kyy, c.cxy), (0.0, 0.0, 0.0));
    assert!((c.cxx - a * PI / 2e-4).abs() < 1e-12 * c.cxx);
}

#[test]
fn wall_limit() {
    // eps -> 1 (heavy load, slow): with delta = 1 - eps^2, delta k_rr c / W -> 4,
    // sqrt(delta) c_rr c Omega / W -> 3 pi / 2, k_tt c / W -> 1 and the attitude
    // angle -> 0 (0.112 here); below the speed of MAX_ECCENTRICITY_RATIO the coefficients hold.
    let b = ShortJournal::new(0.1, 0.03, 0.1e-3, 0.1, [0.0, -525.0], JournalLoad::Given).unwrap();
    let a = 0.1 * 0.05 * 0.03f64.powi(3) / 1e-8;
    // The speed at which eps = 0.9899 exactly.
    let eps = 0.9899;
    let omega = 525.0 / (a * load_function(eps));
    let (got, k, d) = dimensionless(&b, omega);
    assert!((got - eps).abs() < 1e-12, "{got}");
    let delta = 1.0 - eps * eps;
    // Leading terms with their first corrections, exact at this eps:
    let root = (16.0 * eps * eps + PI * PI * delta).sqrt();
    assert!((k[0][0] - 8.0 * (1.0 + eps * eps) / (delta * root)).abs() < 1e-9 * k[0][0]);
    assert!((delta * k[0][0] - 4.0).abs() < 0.05);
    assert!((k[1][1] - 1.0).abs() < 0.01);
    assert!((delta.sqrt() * d[0][0] - 1.5 * PI).abs() < 0.05);
    let s = b.state(omega);
    let phi = (PI * delta.sqrt() / (4.0 * eps)).atan();
    assert!((s.attitude_angle - phi).abs() < 1e-12 && s.attitude_angle < 0.12);
    // Slower still: held.
    let held = b.state(0.5 * omega);
    let edge = b.state(525.0 / (a * load_function(MAX_ECCENTRICITY_RATIO)));
    assert_eq!(held.eccentricity_ratio, MAX_ECCENTRICITY_RATIO);
    let same = |p: BearingCoefficients, q: BearingCoefficients| {
        p.to_array()
            .iter()
            .zip(q.to_array())
            .all(|(x, y)| (x - y).abs() <= 1e-9 * y.abs())
    };
    assert!(same(held.coefficients, edge.coefficients));
    let stopped = b.state(0.0).coefficients;
    assert_eq!(stopped, held.coefficients);
    assert!(stopped.to_array().iter().all(|v| v.is_finite()));
}

#[test]
fn eccentricity_solves_the_load_equation() {
    for s in [1e-9, 1e-3, 0.1, 0.99, 1.0, 10.0, 1e3, 1e5] {
        let top = load_function(MAX_ECCENTRICITY_RATIO);
        if s > top {
            continue;
        }
        let eps = eccentricity_for(s, MAX_ECCENTRICITY_RATIO);
        assert!((load_function(eps) - s).abs() <= 1e-13 * s, "{s}: {eps}");
    }
}

#[test]
fn reversed_spin_is_the_mirror_image() {
    let b =
        ShortJournal::new(0.08, 0.02, 80e-6, 0.02, [300.0, -900.0], JournalLoad::Given).unwrap();
    let mirror = ShortJournal::new(
        0.08,
        0.02,
        80e-6,
        0.02,
        [-300.0, -900.0],
        JournalLoad::Given,
    )
    .unwrap();
    let f = b.state(-500.0).coefficients;
    let m = mirror.state(500.0).coefficients;
    assert_eq!((f.kxx, f.kyy, f.cxx, f.cyy), (m.kxx, m.kyy, m.cxx, m.cyy));
    assert_eq!(
        (f.kxy, f.kyx, f.cxy, f.cyx),
        (-m.kxy, -m.kyx, -m.cxy, -m.cyx)
    );
}

#[test]
fn bad_geometry_is_refused() {
    let ok = |d, l, c, mu| ShortJournal::new(d, l, c, mu, [0.0, -1.0], JournalLoad::Given);
    assert_eq!(ok(0.1, 0.03, 0.05, 0.1).unwrap_err().field, "clearance");
    assert_eq!(ok(0.1, 0.03, 0.06, 0.1).unwrap_err().field, "clearance");
    assert_eq!(ok(-0.1, 0.03, 1e-4, 0.1).unwrap_err().field, "diameter");
    assert_eq!(ok(0.1, 0.0, 1e-4, 0.1).unwrap_err().field, "length");
    assert_eq!(ok(0.1, 0.03, 1e-4, 0.0).unwrap_err().field, "viscosity");
    assert_eq!(
        ok(0.1, 0.03, 1e-4, f64::NAN).unwrap_err().field,
        "viscosity"
    );
}
