//! The CPU twin of every kernel and lib module: the same math in plain Rust,
//! operation for operation, so a GPU result can be checked against it. Twins
//! only, named by the one-name rule (kernels/README.md); `math` is the
//! vector algebra they share.

pub mod blend;
pub mod budget;
pub mod bvh;
pub mod camera;
pub mod encode;
pub mod float;
pub mod gather;
pub mod irradiance;
pub mod math;
pub mod octahedral;
pub mod probes;
pub mod sfib;
pub mod shade;
pub mod trace;
