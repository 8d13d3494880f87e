//! Reading the rotor file named on the command line.

use super::error::CliError;
use dsm_runtime::{BeamTheory, Rotor};
use std::path::Path;

/// Loads a rotor file; every mistake in it is bad input (exit code 2) with the loader's
/// one-line message (file, line, key, value). Values no real rotor has (see
/// [`plausibility_warnings`]) get a warning on stderr, not an error.
pub fn load_rotor(path: &Path) -> Result<Rotor, CliError> {
    let rotor = Rotor::from_file(path).map_err(|e| CliError::BadInput(e.to_string()))?;
    for w in plausibility_warnings(&rotor) {
        eprintln!("warning: {}: {w}", path.display());
    }
    Ok(rotor)
}

/// Shaft elements longer than this [m] are in no real rotor (a length typed in mm).
const MAX_ELEMENT_LENGTH: f64 = 50.0;
/// Nor shorter than this [m] (a length typed in km, or a slip of the exponent).
const MIN_ELEMENT_LENGTH: f64 = 1e-4;
/// Shaft diameters above this [m] (a diameter in mm).
const MAX_DIAMETER: f64 = 5.0;
/// Shaft diameters below this [m] (0.1 mm).
const MIN_DIAMETER: f64 = 1e-4;

/// One line for every shaft length or diameter outside the range of real rotors: valid
/// input, but most likely a value in the wrong unit, so the user looks twice.
pub fn plausibility_warnings(rotor: &Rotor) -> Vec<String> {
    let mut out = Vec::new();
    for (i, e) in rotor.elements().iter().enumerate() {
        if e.length > MAX_ELEMENT_LENGTH {
            out.push(format!(
                "shaft[{i}].length = {} m is longer than the shaft element of any real rotor \
                 (lengths are in m; was it typed in mm?)",
                e.length
            ));
        } else if e.length < MIN_ELEMENT_LENGTH {
            out.push(format!(
                "shaft[{i}].length = {} m is shorter than 0.1 mm (lengths are in m)",
                e.length
            ));
        }
        for (key, d) in [("od", e.od), ("id", e.id)] {
            if d > MAX_DIAMETER {
                out.push(format!(
                    "shaft[{i}].{key} = {d} m is above {MAX_DIAMETER} m, more than any real \
                     shaft (diameters are in m; was it typed in mm?)"
                ));
            } else if key == "od" && d < MIN_DIAMETER {
                out.push(format!(
                    "shaft[{i}].{key} = {d} m is below 0.1 mm (diameters are in m)"
                ));
            }
        }
    }
    out
}

/// Loads a rotor file and optionally switches every element to `theory`.
pub fn load_rotor_with(path: &Path, theory: Option<BeamTheory>) -> Result<Rotor, CliError> {
    let rotor = load_rotor(path)?;
    Ok(match theory {
        Some(t) => rotor.with_theory(t),
        None => rotor,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_length_in_mm_is_warned_about() {
        let file = format!(
            "{}/rotors/raffa-vatta-fig4.toml",
            env!("CARGO_MANIFEST_DIR")
        );
        let text = std::fs::read_to_string(&file).unwrap();
        let rotor = Rotor::from_toml_str(&text, "fig4").unwrap();
        assert!(plausibility_warnings(&rotor).is_empty());
        let text = text.replacen("length = 0.6 ", "length = 200 ", 1).replacen(
            "od = 0.02\n",
            "od = 20.0\n",
            1,
        );
        let rotor = Rotor::from_toml_str(&text, "fig4").unwrap();
        let w = plausibility_warnings(&rotor);
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(w[0].contains("shaft[0].length = 200 m") && w[0].contains("mm"));
        assert!(w[1].contains("shaft[1].od = 20 m"));
    }
}
