//! Motion files (TOML): `scara_io::load_motion_str(text, false, ..)` for the
//! built-in seed SCARA (3 joints) and the Puma 560 (6 joints).
#![no_main]
use libfuzzer_sys::fuzz_target;
use scara_fuzz::{invariants, run};

fuzz_target!(|data: &[u8]| run(data, |text| {
    invariants::motion(text, false, &scara_run::builtin::seed_scara())?;
    invariants::motion(text, false, &scara_run::builtin::puma560())
}));
