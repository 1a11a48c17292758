//! The MJCF loader: `scara_io::load_str(text, SourceFormat::Mjcf, ..)`.
#![no_main]
use libfuzzer_sys::fuzz_target;
use scara_fuzz::{invariants, run};

fuzz_target!(|data: &[u8]| run(data, |text| invariants::robot(text, scara_io::SourceFormat::Mjcf)));
