//! The first forward and backward critical speeds of the paper's Fig. 4 rotor, with their
//! mode shapes: `cargo run --release -p dsm-runtime --example critical_speeds`.

use dsm_runtime::Rotor;
use dsm_runtime::{critical_speeds, CriticalQuery};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let rotor = Rotor::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../rotors/raffa-vatta-fig4.toml"
    ))?;
    for c in critical_speeds(&rotor, CriticalQuery::First(6))? {
        // The disk sits at the free end, node 2: its share of the mode's largest orbit.
        let disk = c.mode.nodes[2].orbit().major;
        println!(
            "{:>2} {:>9} {:>14.6} rad/s  disk orbit {:.3}",
            c.index,
            c.whirl.name(),
            c.speed,
            disk
        );
    }
    Ok(())
}
