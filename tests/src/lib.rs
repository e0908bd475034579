//! The conformance suite: every kernel, on every backend the machine has,
//! against its CPU twin, with the tolerance of each comparison stated and
//! justified where it is declared. `tests/conformance.rs` runs it as tests;
//! `cargo xtask conform` prints and saves it as a table.

pub mod cases;
pub mod compare;
pub mod determinism;
pub mod kernels;
pub mod targets;
pub mod timing;
pub mod webgpu;

pub use cases::{Case, CaseReport, ExpectedFailure, Subject};
pub use compare::{Check, Tolerance};
pub use targets::{AnyBackend, Target};
