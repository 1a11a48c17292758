//! Generates the Rust of `scara_codegen` for the robots `benches/codegen.rs`
//! times: the seed SCARA and the Puma 560 from examples/, and the UR10,
//! xArm 7 and Panda from example-robot-data where `$EXAMPLE_ROBOT_DATA`
//! names its `robots` folder; without it those three are left out, with a
//! warning, so that the benches build and run on any machine. (Not the
//! `SCARA_ROBOT_DATA` that scara-io's urdf-rs test reads as it runs:
//! scripts/test sets that after the build, which would then be made again.)

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use scara_codegen::{generate, Function, Language, Options};

/// The functions timed, those benches/pinocchio/codegen.cpp times against Pinocchio.
const FUNCTIONS: [Function; 4] =
    [Function::Rnea, Function::MassMatrix, Function::ForwardDynamics, Function::RneaDerivatives];

/// example-robot-data's `robots` folder, if one is named.
fn robot_data() -> Option<PathBuf> {
    println!("cargo::rerun-if-env-changed=EXAMPLE_ROBOT_DATA");
    std::env::var_os("EXAMPLE_ROBOT_DATA").filter(|dir| !dir.is_empty()).map(PathBuf::from)
}

fn main() {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut robots =
        vec![("scara", workspace.join("examples/scara.toml")), ("puma560", workspace.join("examples/puma560.toml"))];
    match robot_data() {
        Some(data) => robots.extend([
            ("ur10", data.join("ur_description/urdf/ur10_robot.urdf")),
            ("xarm7", data.join("xarm_description/urdf/xarm7.urdf")),
            ("panda", data.join("panda_description/urdf/panda.urdf")),
        ]),
        None => println!(
            "cargo::warning=EXAMPLE_ROBOT_DATA is not set (to example-robot-data's robots folder): \
             the UR10, xArm 7 and Panda are left out of the codegen bench"
        ),
    }
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let mut modules = String::new();
    let mut calls = String::new();
    for (name, path) in &robots {
        println!("cargo::rerun-if-changed={}", path.display());
        let loaded = scara_io::load(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let options = Options { functions: FUNCTIONS.to_vec(), friction: false, ..Options::new(Language::Rust, *name) };
        for file in generate(&loaded, &options).unwrap_or_else(|e| panic!("{}: {e}", path.display())) {
            std::fs::write(out.join(&file.name), &file.text).expect("OUT_DIR is writable");
        }
        let _ = writeln!(modules, "mod {name} {{\n    include!(concat!(env!(\"OUT_DIR\"), \"/{name}.rs\"));\n}}");
        let _ = writeln!(
            calls,
            "    on(c, {name:?}, {path:?}, {name}::rnea, {name}::mass_matrix, {name}::forward_dynamics, \
             {name}::rnea_derivatives);",
            path = path.display().to_string()
        );
    }
    let text = format!(
        "{modules}\n/// Each robot's generated and generic code.\nfn robots(c: &mut Criterion) {{\n{calls}}}\n"
    );
    std::fs::write(out.join("robots.rs"), text).expect("OUT_DIR is writable");
}
