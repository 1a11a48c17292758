//! Sample CSV files: `scara_io::load_motion_str(text, true, ..)` for the
//! built-in seed SCARA (3 joints).
#![no_main]
use libfuzzer_sys::fuzz_target;
use scara_fuzz::{invariants, run};

fuzz_target!(|data: &[u8]| run(data, |text| invariants::motion(text, true, &scara_run::builtin::seed_scara())));
