//! The exact shape of the first forward mode of the Fig. 4 rotor along the shaft, inside the
//! elements too: `cargo run --release -p dsm-runtime --example mode_shape`.

use dsm_runtime::Rotor;
use dsm_runtime::{critical_speeds, CriticalQuery, Direction};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let rotor = Rotor::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../rotors/raffa-vatta-fig4.toml"
    ))?;
    let c = &critical_speeds(
        &rotor,
        CriticalQuery::First(1).direction(Direction::Forward),
    )?[0];
    println!("first forward critical speed {:.9} rad/s", c.speed);
    for p in c.mode.along(&rotor, 6)? {
        println!(
            "{:>8.4} m  major semi-axis {:>9.5}",
            p.position,
            p.value.orbit().major
        );
    }
    Ok(())
}
