//! `dsm import-ross`: a rotor saved by ROSS (TOML) as a dsm rotor file, on stdout.

use super::error::CliError;
use crate::ross;
use clap::Args;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dsm import-ross`.
#[derive(Debug, Clone, Args)]
pub struct ImportRossArgs {
    /// The rotor file saved by ROSS 3.x (`rotor.save("rotor.toml")`).
    pub ross_file: PathBuf,
    /// JSON output: `{"rotor": the dsm rotor file as text, "warnings": [...]}` (the warnings
    /// also on stderr).
    #[arg(long)]
    pub json: bool,
}

/// Runs `dsm import-ross`: the dsm rotor file on `out`, one warning a line on stderr for each
/// part of the ROSS model left out; anything dsm cannot represent exactly is an error (exit 2).
pub fn run(args: &ImportRossArgs, out: &mut impl Write) -> Result<(), CliError> {
    let file = args.ross_file.display().to_string();
    let text = std::fs::read_to_string(&args.ross_file)
        .map_err(|e| CliError::BadInput(format!("{file}: cannot read the ROSS file: {e}")))?;
    let imported = ross::import(&text, &file).map_err(|e| CliError::BadInput(e.to_string()))?;
    for w in &imported.warnings {
        eprintln!("warning: {w}");
    }
    let text = format!(
        "# Imported from the ROSS file {file} by `dsm import-ross`: same nodes, elements, disks\n\
         # and bearings. Add [[unbalance]] tables for `dsm response`.\n\n{}",
        imported.rotor.to_toml_string()
    );
    if args.json {
        let warnings: Vec<String> = imported.warnings.iter().map(|w| w.to_string()).collect();
        super::output::write_value(
            out,
            &serde_json::json!({ "rotor": text, "warnings": warnings }),
        )?;
    } else {
        out.write_all(text.as_bytes())?;
    }
    Ok(())
}
