//! Holds the Criterion benchmarks; see the bench targets.
