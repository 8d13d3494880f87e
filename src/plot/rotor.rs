//! A drawing of the rotor to scale (equal scales on both axes): the stepped shaft, the
//! disks (radius and thickness of the thin uniform disk with the given mass and inertias),
//! the bearings and the rigid supports at their nodes, the nodes numbered.

use super::{draw_err, tick, PlotError};
use dsm_runtime::{Rotor, SupportKind};
use plotters::prelude::*;

/// Fill of the shaft.
pub const SHAFT: RGBColor = RGBColor(0xb8, 0xb8, 0xb8);
/// Fill of the disks.
pub const DISK: RGBColor = RGBColor(0x46, 0x82, 0xb4);
/// Fill of the bearing symbols.
pub const BEARING: RGBColor = RGBColor(0xe0, 0x80, 0x10);
/// Fill of the rigid support symbols.
pub const SUPPORT: RGBColor = RGBColor(0x20, 0x20, 0x20);

/// Axial positions \[m\] of the nodes, from the left end.
pub fn node_positions(rotor: &Rotor) -> Vec<f64> {
    let mut x = vec![0.0];
    for e in rotor.elements() {
        x.push(x.last().copied().unwrap_or(0.0) + e.length);
    }
    x
}

/// Outer radius and thickness \[m\] of the thin uniform disk with mass `m` \[kg\], polar
/// inertia `ip` and diametral inertia `jd` [kg m^2] (`Ip = m r^2/2`, `Jd = m (3 r^2 + h^2)/12`);
/// `None` when the inertias do not give a disk.
pub fn disk_size(m: f64, ip: f64, jd: f64) -> Option<(f64, f64)> {
    if !(m > 0.0 && ip > 0.0) {
        return None;
    }
    let r = (2.0 * ip / m).sqrt();
    let h2 = 12.0 * jd / m - 3.0 * r * r;
    Some((r, if h2 > 0.0 { h2.sqrt() } else { 0.0 }))
}

/// The drawing of `rotor` as SVG.
pub fn rotor_svg(rotor: &Rotor) -> Result<String, PlotError> {
    let xs = node_positions(rotor);
    let length = *xs.last().unwrap_or(&0.0);
    if length.is_nan() || length <= 0.0 {
        return Err(PlotError::NoData("the rotor has no shaft".into()));
    }
    let shaft_r = rotor
        .elements()
        .iter()
        .map(|e| e.od / 2.0)
        .fold(0.0, f64::max);
    let radius_at = |node: usize| -> f64 {
        let l = node
            .checked_sub(1)
            .and_then(|i| rotor.elements().get(i))
            .map_or(0.0, |e| e.od / 2.0);
        let r = rotor.elements().get(node).map_or(0.0, |e| e.od / 2.0);
        l.max(r)
    };
    let disks: Vec<(f64, f64, f64)> = rotor
        .disks()
        .iter()
        .map(|d| {
            let x = xs.get(d.node).copied().unwrap_or(0.0);
            let (r, h) = disk_size(d.mass, d.ip, d.jd).unwrap_or((3.0 * radius_at(d.node), 0.0));
            (x, r.max(1.5 * radius_at(d.node)), h.max(0.004 * length))
        })
        .collect();
    let tallest = disks.iter().map(|d| d.1).fold(shaft_r, f64::max);
    let (w, h) = (1000u32, 420u32);
    // Plot area in pixels (canvas less caption, margins and label areas), for equal scales.
    let (pw, ph) = (
        f64::from(w) - 30.0 - 70.0,
        f64::from(h) - 30.0 - 30.0 - 45.0,
    );
    let mut half_h = (1.6 * tallest + 0.25 * shaft_r).max(0.55 * 1.1 * length * ph / pw);
    let mut half_w = half_h * pw / ph;
    if half_w < 0.55 * length {
        half_w = 0.55 * length;
        half_h = half_w * ph / pw;
    }
    let (cx, tri) = (length / 2.0, 0.18 * half_h);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!(
                    "{} ({} elements, {} nodes)",
                    rotor.name(),
                    rotor.elements().len(),
                    xs.len()
                ),
                ("sans-serif", 20),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(cx - half_w..cx + half_w, -half_h..half_h)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("axial position [m]")
            .y_desc("radius [m]")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .draw()
            .map_err(draw_err)?;
        for (e, el) in rotor.elements().iter().enumerate() {
            let (x0, x1) = (xs[e], xs[e + 1]);
            chart
                .draw_series([Rectangle::new(
                    [(x0, -el.od / 2.0), (x1, el.od / 2.0)],
                    SHAFT.filled(),
                )])
                .map_err(draw_err)?;
            chart
                .draw_series([Rectangle::new(
                    [(x0, -el.od / 2.0), (x1, el.od / 2.0)],
                    BLACK.stroke_width(1),
                )])
                .map_err(draw_err)?;
            if el.id > 0.0 {
                chart
                    .draw_series([Rectangle::new(
                        [(x0, -el.id / 2.0), (x1, el.id / 2.0)],
                        WHITE.filled(),
                    )])
                    .map_err(draw_err)?;
            }
        }
        for (k, &(x, r, t)) in disks.iter().enumerate() {
            chart
                .draw_series([Rectangle::new(
                    [(x - t / 2.0, -r), (x + t / 2.0, r)],
                    DISK.mix(0.65).filled(),
                )])
                .map_err(draw_err)?;
            chart
                .draw_series([Text::new(
                    format!("disk {}", k + 1),
                    (x, r + 0.05 * half_h),
                    ("sans-serif", 13),
                )])
                .map_err(draw_err)?;
        }
        for b in rotor.bearings() {
            let (x, r) = (xs.get(b.node).copied().unwrap_or(0.0), radius_at(b.node));
            chart
                .draw_series([Polygon::new(
                    vec![
                        (x, -r),
                        (x - tri / 2.0, -r - tri),
                        (x + tri / 2.0, -r - tri),
                    ],
                    BEARING.filled(),
                )])
                .map_err(draw_err)?;
            chart
                .draw_series([Text::new(
                    "bearing",
                    (x - tri / 2.0, -r - 1.15 * tri),
                    ("sans-serif", 12),
                )])
                .map_err(draw_err)?;
        }
        for s in rotor.supports() {
            let (x, r) = (xs.get(s.node).copied().unwrap_or(0.0), radius_at(s.node));
            let shape = match s.kind {
                SupportKind::Pinned => vec![
                    (x, -r),
                    (x - tri / 2.0, -r - tri),
                    (x + tri / 2.0, -r - tri),
                ],
                SupportKind::Clamped => vec![
                    (x - tri / 6.0, r + tri),
                    (x + tri / 6.0, r + tri),
                    (x + tri / 6.0, -r - tri),
                    (x - tri / 6.0, -r - tri),
                ],
            };
            chart
                .draw_series([Polygon::new(shape, SUPPORT.filled())])
                .map_err(draw_err)?;
            let name = match s.kind {
                SupportKind::Pinned => "pinned",
                SupportKind::Clamped => "clamped",
            };
            chart
                .draw_series([Text::new(
                    name,
                    (x - tri / 2.0, -r - 1.15 * tri),
                    ("sans-serif", 12),
                )])
                .map_err(draw_err)?;
        }
        for (k, &x) in xs.iter().enumerate() {
            chart
                .draw_series([Text::new(
                    format!("{k}"),
                    (x, -0.85 * half_h),
                    ("sans-serif", 12),
                )])
                .map_err(draw_err)?;
        }
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::super::svg_check::*;
    use super::*;

    pub fn shipped(name: &str) -> Rotor {
        Rotor::from_file(format!("{}/rotors/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
    }

    fn count(svg: &str, tag: &str, attr: &str) -> usize {
        svg.split(&format!("<{tag}"))
            .skip(1)
            .filter(|p| p[..p.find('>').unwrap_or(p.len())].contains(attr))
            .count()
    }

    #[test]
    fn thin_disk_size() {
        // m = 2 kg, r = 0.1 m, h = 0.02 m: Ip = 0.01, Jd = 2 (0.03 + 0.0004)/12.
        let (r, h) = disk_size(2.0, 0.01, 2.0 * (0.03 + 0.0004) / 12.0).unwrap();
        approx::assert_relative_eq!(r, 0.1, epsilon = 1e-12);
        approx::assert_relative_eq!(h, 0.02, epsilon = 1e-9);
        assert!(disk_size(0.0, 1.0, 1.0).is_none());
    }

    #[test]
    fn drawing_shows_every_part() {
        for name in [
            "raffa-vatta-fig4.toml",
            "kikuchi-three-disk.toml",
            "nelson-mcvaugh.toml",
        ] {
            let rotor = shipped(name);
            let svg = rotor_svg(&rotor).unwrap();
            assert_well_formed(&svg);
            assert_eq!(
                count(&svg, "rect", "fill=\"#B8B8B8\""),
                rotor.elements().len(),
                "{name}"
            );
            assert_eq!(
                count(&svg, "rect", "fill=\"#4682B4\""),
                rotor.disks().len(),
                "{name}"
            );
            assert_eq!(
                count(&svg, "polygon", "fill=\"#E08010\""),
                rotor.bearings().len(),
                "{name}"
            );
            assert_eq!(
                count(&svg, "polygon", "fill=\"#202020\""),
                rotor.supports().len(),
                "{name}"
            );
            let t = texts(&svg);
            assert_eq!(
                t.iter().filter(|s| *s == "bearing").count(),
                rotor.bearings().len()
            );
            assert!(svg.contains("axial position [m]") && svg.contains("radius [m]"));
            for k in 1..=rotor.disks().len() {
                assert!(t.contains(&format!("disk {k}")));
            }
        }
    }
}
