//! `dsm critical`: undamped synchronous critical speeds, ascending; with `--damped` the damped
//! critical speeds (`super::damped_critical`).

pub use super::critical_args::CriticalArgs;
use super::error::CliError;
use super::load::load_rotor_with;
use super::output::Format;
use super::roots::{cli_error, draw_roots, write_roots, RootRow};
use dsm_runtime::critical_speeds;
use dsm_runtime::Rotor;
use std::io::Write;

/// Runs `dsm critical`, writing to `out`.
pub fn run(args: &CriticalArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor_with(&args.rotor, args.beam)?;
    execute(args, &rotor, out).map_err(|e| e.in_file(&args.rotor))
}

/// `dsm critical` on an already loaded rotor.
pub fn execute(args: &CriticalArgs, rotor: &Rotor, out: &mut impl Write) -> Result<(), CliError> {
    if let Some(path) = &args.svg {
        super::svg::check_writable(path)?;
    }
    let (undamped, dropped) = super::undamped::problem(rotor)?;
    if args.damped {
        return super::damped_critical::execute(args, rotor, &undamped, out);
    }
    let rotor = &undamped;
    let speeds = critical_speeds(
        rotor,
        args.select.query()?.direction(args.select.direction()),
    )
    .map_err(cli_error)?;
    let rows: Vec<RootRow> = speeds
        .iter()
        .map(|c| RootRow {
            index: c.index,
            speed: c.speed,
            whirl: c.whirl,
            forward_fraction: c.forward_fraction,
            mode: &c.mode,
        })
        .collect();
    if let Some(path) = &args.svg {
        let title = format!("Critical speeds of {}: mode shapes", rotor.name());
        draw_roots(
            path,
            rotor,
            &title,
            &rows,
            crate::plot::SpeedUnit::rpm_if(args.rpm),
        )?;
    }
    write_roots(
        Format::of(args.json, args.csv),
        rotor,
        (
            &format!("undamped critical speeds of {}", rotor.name()),
            dropped.as_ref(),
        ),
        &[],
        "critical_speeds",
        &rows,
        out,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(argv: &[&str]) -> Result<CriticalArgs, clap::Error> {
        crate::cli::test_support::parse(argv)
    }

    use crate::cli::test_support::fig4;

    #[test]
    fn json_lists_the_critical_speeds_ascending() {
        let args = parse(&[&fig4(), "--count", "5", "--direction", "forward", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let list = v["critical_speeds"].as_array().unwrap();
        assert_eq!(list.len(), 5);
        // Table 1, first forward critical speed (40-digit reference 69.829_723_137_777_3).
        assert!((list[0]["speed"].as_f64().unwrap() / 69.829_723_137_777_3 - 1.0).abs() < 1e-12);
        assert_eq!(list[0]["index"], 1);
        assert_eq!(list[0]["whirl"], "forward");
        assert_eq!(list[0]["forward_fraction"], 1.0);
        let s: Vec<f64> = list.iter().map(|c| c["speed"].as_f64().unwrap()).collect();
        assert!(s.windows(2).all(|w| w[0] < w[1]));
    }

    #[test]
    fn both_directions_and_a_maximum() {
        let args = parse(&[&fig4(), "--max", "1000", "--json"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let whirl: Vec<&str> = v["critical_speeds"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["whirl"].as_str().unwrap())
            .collect();
        // 46.6 (b), 69.8 (f), 205.5 (b), 934.6 (f), 936.9 (b).
        assert_eq!(
            whirl,
            ["backward", "forward", "backward", "forward", "backward"]
        );
        let args = parse(&[&fig4(), "--count", "3"]).unwrap();
        let mut out = Vec::new();
        run(&args, &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert_eq!(text.lines().count(), 2 + 3);
        // One label a root: the branch's count index and its sense.
        let labels: Vec<&str> = text
            .lines()
            .skip(2)
            .map(|l| l.split_whitespace().next().unwrap())
            .collect();
        assert_eq!(labels, ["1b", "1f", "2b"]);
    }

    #[test]
    fn svg_of_the_mode_shapes() {
        let path = std::env::temp_dir().join(format!("dsm-critical-{}.svg", std::process::id()));
        let p = path.display().to_string();
        let args = parse(&[&fig4(), "--count", "3", "--svg", &p]).unwrap();
        run(&args, &mut Vec::new()).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.contains("mode 1b") && svg.contains("mode 1f") && svg.contains("mode 2b"));
        assert!(svg.contains("radius [m]"));
        let _ = std::fs::remove_file(&path);
    }

    #[test]
    fn bad_input_is_exit_code_2() {
        assert!(parse(&[&fig4(), "--count", "3", "--max", "100"]).is_err());
        assert!(parse(&[&fig4(), "--direction", "sideways"]).is_err());
        // Speeds are checked where they are parsed (exit code 2 from the command line).
        assert!(parse(&[&fig4(), "--max", "-5"]).is_err());
        assert!(parse(&[&fig4(), "--max", "2e8"]).is_err());
        assert_eq!(
            parse(&[&fig4(), "--max", "60Hz"]).unwrap().select.max,
            Some(120.0 * std::f64::consts::PI)
        );
        let e = run(&parse(&["missing.toml"]).unwrap(), &mut Vec::new()).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(!e.to_string().contains('\n'));
    }
}
