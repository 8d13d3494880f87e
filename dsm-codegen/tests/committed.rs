//! The committed copy of the generated kernels (`dsm-runtime/src/kernels/generated.rs`, the
//! text reviewers read) is exactly what the generator writes from the formulas today.

use std::path::Path;

#[test]
fn committed_kernels_are_the_generators_output() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../dsm-runtime/src/kernels");
    for f in dsm_codegen::generate().expect("the generator runs") {
        let path = dir.join(&f.name);
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        if committed != f.contents {
            let line = committed
                .lines()
                .zip(f.contents.lines())
                .position(|(a, b)| a != b)
                .unwrap_or_else(|| committed.lines().count().min(f.contents.lines().count()));
            panic!(
                "dsm-runtime/src/kernels/{} differs from the generator's output (first at line {}); \
                 refresh it with\n    {}\n",
                f.name,
                line + 1,
                dsm_codegen::plan::header::REFRESH_COMMAND
            );
        }
    }
}

#[test]
fn the_generator_is_deterministic() {
    let a = dsm_codegen::generate().expect("the generator runs");
    let b = dsm_codegen::generate().expect("the generator runs");
    assert_eq!(a[0].contents, b[0].contents);
}
