//! The unbalance response of the Nelson-McVaugh rotor at the disk, 0 to 3000 rad/s (the
//! paper's Fig. 8): `cargo run --release -p dsm-runtime --example unbalance_response`.

use dsm_runtime::sweep_parallel;
use dsm_runtime::Rotor;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let rotor = Rotor::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../rotors/nelson-mcvaugh.toml"
    ))?;
    let speeds: Vec<f64> = (1..=30).map(|k| 100.0 * k as f64).collect();
    let sweep = sweep_parallel(&rotor, &speeds)?;
    let e = 1e-4; // the eccentricity of the file's unbalance [m]
    for (i, w) in speeds.iter().enumerate() {
        let p = sweep.point(i).map_err(|e| e.to_string())?;
        let o = p.nodes[4].orbit();
        println!(
            "{w:>7.1} rad/s  a/e {:>10.5}  b/e {:>10.5}  {:?}  residual {:.1e}",
            o.major / e,
            o.minor / e,
            o.whirl,
            p.residual
        );
    }
    Ok(())
}
