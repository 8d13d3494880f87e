//! `dsm draw`: a drawing of the rotor to scale, to check the input at a glance.

use super::error::CliError;
use super::load::load_rotor;
use super::svg::save;
use clap::Args;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dsm draw`.
#[derive(Debug, Clone, Args)]
pub struct DrawArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// The SVG file to write.
    #[arg(long, value_name = "FILE")]
    pub svg: PathBuf,
    /// JSON output: `{"svg": FILE}`.
    #[arg(long)]
    pub json: bool,
}

/// Runs `dsm draw`, printing where the drawing is.
pub fn run(args: &DrawArgs, out: &mut impl Write) -> Result<(), CliError> {
    let rotor = load_rotor(&args.rotor)?;
    save(&args.svg, crate::plot::rotor::rotor_svg(&rotor)).map_err(|e| e.in_file(&args.rotor))?;
    if args.json {
        super::output::write_value(out, &serde_json::json!({ "svg": args.svg }))?;
    } else {
        writeln!(out, "wrote {}", args.svg.display())?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_and_rejects_an_unwritable_path() {
        let dir = std::env::temp_dir().join(format!("dsm-draw-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let rotor = PathBuf::from(format!(
            "{}/rotors/kikuchi-three-disk.toml",
            env!("CARGO_MANIFEST_DIR")
        ));
        let svg = dir.join("k.svg");
        run(
            &DrawArgs {
                rotor: rotor.clone(),
                svg: svg.clone(),
                json: true,
            },
            &mut Vec::new(),
        )
        .unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        let mut out = Vec::new();
        run(
            &DrawArgs {
                rotor: rotor.clone(),
                svg: svg.clone(),
                json: true,
            },
            &mut out,
        )
        .unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(v["svg"].as_str(), Some(svg.to_str().unwrap()));
        assert!(text.trim_start().starts_with("<svg") && text.trim_end().ends_with("</svg>"));
        let bad = DrawArgs {
            rotor,
            svg: dir.join("no/such/dir/k.svg"),
            json: false,
        };
        assert_eq!(run(&bad, &mut Vec::new()).unwrap_err().exit_code(), 2);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
