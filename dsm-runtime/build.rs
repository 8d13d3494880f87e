//! Generates the element kernels into OUT_DIR (prost-build style); `src/kernels/mod.rs`
//! `include!`s that fresh copy, never the committed `src/kernels/generated.rs` (the copy for
//! review, which `dsm-codegen/tests/committed.rs` holds equal to the generator's output).
//! Cargo reruns this only when the generator or its formulas change: the generator is a build
//! dependency, so any change to dsm-codegen (its formula source is `include_str!`d into it)
//! rebuilds it and reruns this script.
#![forbid(unsafe_code)]

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let out = std::path::PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let files = match dsm_codegen::generate() {
        Ok(f) => f,
        Err(e) => panic!("dsm-codegen failed: {e}"),
    };
    for f in files {
        std::fs::write(out.join(&f.name), f.contents).expect("OUT_DIR is writable");
    }
}
