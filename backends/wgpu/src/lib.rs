//! ddgi's [`Backend`] over wgpu.
//!
//! Two paths per adapter: [`KernelPath::Wgsl`] hands wgpu the composed WGSL
//! (wgpu's own naga translates it), [`KernelPath::Passthrough`] hands the
//! driver what ddgi's toolchain wrote: SPIR-V on Vulkan, GLSL 450 on GL.
//!
//! The crate is split by concern: `device` opens adapters and devices and
//! turns wgpu's error scopes, uncaptured errors and device loss into
//! [`BackendError`]s; `buffers` creates, writes and reads buffers;
//! `kernels` builds shader modules, layouts and pipelines; `submit` records
//! and submits runs of passes and waits for them; `timing` holds the
//! timestamp queries and host time; `conversions` maps wgpu's enums to
//! ddgi's names and binding types. This file holds the public types and the
//! [`Backend`] impl, which delegates to those.

// Library code returns errors instead of panicking; tests may unwrap.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

mod buffers;
mod conversions;
mod device;
mod kernels;
mod submit;
mod timing;

pub use conversions::api_name;
pub use device::adapters;

use ddgi::backend::{Backend, BackendError, BackendInfo, BufferKind, Pass};
use ddgi::toolchain::CompiledKernel;
use device::Faults;
use std::sync::Arc;

/// The wgpu this backend is built on, so users name the same types.
pub use wgpu;

/// Which translation of a kernel reaches the driver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KernelPath {
    Wgsl,
    Passthrough,
}

pub struct WgpuBackend {
    device: wgpu::Device,
    queue: wgpu::Queue,
    api: wgpu::Backend,
    path: KernelPath,
    info: BackendInfo,
    /// Host nanoseconds of the last run up to its submission (f64 bits).
    last_host_ns: std::sync::atomic::AtomicU64,
    faults: Arc<Faults>,
}

pub struct WgpuBuffer {
    buffer: wgpu::Buffer,
    size: u64,
    label: String,
}

impl WgpuBuffer {
    /// The wgpu buffer, for binding in a user's own pipelines.
    pub fn raw(&self) -> &wgpu::Buffer {
        &self.buffer
    }
}

pub struct WgpuKernel {
    pipeline: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
    name: String,
    bindings: Vec<u32>,
}

impl Backend for WgpuBackend {
    type Buffer = WgpuBuffer;
    type Kernel = WgpuKernel;

    fn info(&self) -> &BackendInfo {
        &self.info
    }

    fn create_buffer(
        &self,
        label: &str,
        size: u64,
        kind: BufferKind,
    ) -> Result<WgpuBuffer, BackendError> {
        self.new_buffer(label, size, kind)
    }

    fn write_buffer(&self, buffer: &WgpuBuffer, data: &[u8]) -> Result<(), BackendError> {
        self.upload(buffer, data)
    }

    fn read_buffer(&self, buffer: &WgpuBuffer) -> Result<Vec<u8>, BackendError> {
        self.read_raw(&buffer.buffer, buffer.size)
    }

    fn create_kernel(&self, kernel: &CompiledKernel) -> Result<WgpuKernel, BackendError> {
        self.build_kernel(kernel)
    }

    fn last_host_ns(&self) -> Option<f64> {
        self.host_ns()
    }

    fn run(&self, passes: &[Pass<'_, Self>]) -> Result<Vec<Option<f64>>, BackendError> {
        self.run_passes(passes)
    }
}
