//! ddgi: dynamic diffuse global illumination as compute kernels written once
//! in WGSL (`kernels/`), translated by naga, and run through any [`Backend`].
//!
//! This crate holds no GPU API: the kernel toolchain, the backend seam, and
//! the CPU twin of every kernel ([`mod@reference`]) and the
//! ground truth ([`truth`]).

// Library code returns errors instead of panicking; tests may unwrap.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub mod backend;
pub mod bvh;
pub mod camera;
pub mod cascades;
pub mod encoding;
pub mod kernels;
pub mod math;
pub mod metrics;
pub mod probe_volume;
pub mod reference;
pub mod scene;
pub mod shade;
pub mod toolchain;
pub mod truth;
pub mod volume;

pub use backend::{Backend, BackendError, BackendInfo, BufferKind, Pass};
pub use toolchain::{compile, Binding, BindingKind, CompiledKernel, KernelError};
