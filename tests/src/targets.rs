//! The backends a conformance case runs on, each opened fresh per run:
//! the opener lives in its own crate (backends/targets), shared with
//! `cargo xtask`; re-exported here so `ddgi_conformance::Target` and
//! `ddgi_conformance::targets::SAME_SPIRV` keep their paths.

pub use ddgi_targets::{AnyBackend, Target, ADAPTER_ENV, SAME_SPIRV};
