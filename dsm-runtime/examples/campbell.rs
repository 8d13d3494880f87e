//! A Campbell diagram of the Fig. 4 rotor: the lowest whirl speeds over spin speed, each curve
//! named by its count index: `cargo run --release -p dsm-runtime --example campbell`.

use dsm_runtime::campbell;
use dsm_runtime::Rotor;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let rotor = Rotor::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../rotors/raffa-vatta-fig4.toml"
    ))?;
    let spins: Vec<f64> = (0..=6).map(|k| 500.0 * k as f64).collect();
    let d = campbell(&rotor, &spins, 4)?;
    for (spin, ws) in d.spins.iter().zip(&d.whirl) {
        let row: Vec<String> = ws
            .iter()
            .map(|w| format!("{}{} {:9.3}", w.index, &w.whirl.name()[..1], w.speed))
            .collect();
        println!("spin {spin:>7.1} rad/s: {}", row.join("  "));
    }
    Ok(())
}
