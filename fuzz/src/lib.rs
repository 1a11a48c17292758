//! The fuzz targets' checks: the same invariants as the stable mutation
//! harness of scara-io (`crates/scara-io/tests/common/invariants.rs`) and
//! the generator's test of hostile robot files
//! (`crates/scara-codegen/tests/common/invariants.rs`), so a crash here and
//! a failure there mean the same thing.

#[path = "../../crates/scara-io/tests/common/invariants.rs"]
pub mod invariants;

/// The generator's, shared with `crates/scara-codegen/tests/generator.rs`.
#[path = "../../crates/scara-codegen/tests/common/invariants.rs"]
pub mod codegen_invariants;

/// Runs `check` on `data` when it is UTF-8 text (the loaders read text;
/// `load` refuses other bytes before parsing), panicking with the violated
/// invariant so that libFuzzer records the input.
///
/// `SCARA_FUZZ_IGNORE` (comma-separated invariant names, e.g.
/// `error-control,error-line`) tolerates violations already known, so that a
/// run explores past them instead of stopping at each.
pub fn run(data: &[u8], check: impl FnOnce(&str) -> Result<(), String>) {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Err(violation) = check(text) {
            let name = violation.split(':').next().unwrap_or("");
            if !ignored().iter().any(|i| i == name) {
                panic!("{violation}");
            }
        }
    }
}

fn ignored() -> &'static [String] {
    static IGNORED: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    IGNORED.get_or_init(|| {
        std::env::var("SCARA_FUZZ_IGNORE")
            .unwrap_or_default()
            .split(',')
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .collect()
    })
}
