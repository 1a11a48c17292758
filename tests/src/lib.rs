//! Holds the integration tests of scara-core (see the test targets), and runs
//! the README's Rust example as a doctest.

#[doc = include_str!("../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
