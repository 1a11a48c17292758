//! The code generator on the robots the TOML loader accepts:
//! `scara_codegen::generate` of every function, in C and Rust, f64 and f32,
//! with and without friction, for robots of up to
//! `codegen_invariants::MOST_JOINTS` joints.
#![no_main]
use libfuzzer_sys::fuzz_target;
use scara_fuzz::{codegen_invariants, run};

fuzz_target!(|data: &[u8]| run(data, |text| {
    match scara_io::load_str(text, scara_io::SourceFormat::Toml, None) {
        Ok(robot) if robot.robot.dof() <= codegen_invariants::MOST_JOINTS => codegen_invariants::generated(&robot),
        _ => Ok(()),
    }
}));
