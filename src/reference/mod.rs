//! The CPU twin of every kernel: the same math in plain Rust, operation for
//! operation, so a GPU result can be checked against it. One file per
//! kernels/lib module, under the same name.

pub mod blend;
pub mod bvh;
pub mod camera;
pub mod encode;
pub mod float;
pub mod gather;
pub mod irradiance;
pub mod octahedral;
pub mod pathtrace;
pub mod probes;
pub mod sfib;
pub mod shade;
pub mod trace;
