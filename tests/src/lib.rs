//! Holds the integration tests of scara-core; see the test targets.
