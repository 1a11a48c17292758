//! Generates the seed SCARA's dynamics from its robot file
//! (examples/scara.toml) with scara-codegen, in f32 for a single-precision
//! FPU and in f64 for a double-precision one, for src/main.rs to include;
//! puts the board's memory map where cortex-m-rt's link.x finds it, and
//! links with link.x, so that a build from any directory (`--manifest-path`)
//! links the same.
use std::{env, fs, path::Path, path::PathBuf};

use scara_codegen::{generate, Language, Options, Scalar};

const ROBOT: &str = "../../examples/scara.toml";

fn main() {
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));

    let robot = scara_io::load(Path::new(ROBOT)).unwrap_or_else(|e| panic!("{e}"));
    for (name, scalar) in [("scara_f32", Scalar::F32), ("scara_f64", Scalar::F64)] {
        let options = Options { scalar, ..Options::new(Language::Rust, name) };
        for file in generate(&robot, &options).unwrap_or_else(|e| panic!("{ROBOT}: {e}")) {
            fs::write(out.join(&file.name), &file.text).expect("OUT_DIR is writable");
        }
    }
    println!("cargo:rerun-if-changed={ROBOT}");

    let memory = if env::var_os("CARGO_FEATURE_MPS2_AN500").is_some() { "memory-an500.x" } else { "memory.x" };
    fs::copy(memory, out.join("memory.x")).expect("the memory maps are beside build.rs");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rustc-link-arg-bins=-Tlink.x");
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-changed=memory-an500.x");
    println!("cargo:rerun-if-changed=build.rs");
}
