//! Shared by the integration tests (and, by path, the fuzz targets).
pub mod invariants;
