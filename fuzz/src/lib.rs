//! The fuzz targets' checks: the same invariants as the stable mutation
//! harness of scara-io (`crates/scara-io/tests/common/invariants.rs`), so a
//! crash here and a failure there mean the same thing.

#[path = "../../crates/scara-io/tests/common/invariants.rs"]
pub mod invariants;

/// Runs `check` on `data` when it is UTF-8 text (the loaders read text;
/// `load` refuses other bytes before parsing), panicking with the violated
/// invariant so that libFuzzer records the input.
pub fn run(data: &[u8], check: impl FnOnce(&str) -> Result<(), String>) {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Err(violation) = check(text) {
            panic!("{violation}");
        }
    }
}
