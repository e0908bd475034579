//! ddgi's [`Backend`] over raw Vulkan: ash for the API, gpu-allocator for
//! memory, running the SPIR-V that ddgi's toolchain wrote.
//!
//! The crate is split by concern: `context` opens the instance, device,
//! queue and allocator that every object shares; `validation` holds the
//! validation layer's messenger and its check; `buffers` creates, uploads,
//! reads back and frees buffers; `kernels` builds descriptor set layouts,
//! pipeline layouts and pipelines; `submit` records, submits and waits for
//! command buffers; `timing` holds the timestamp queries and host time;
//! `conversions` maps Vulkan results and ddgi's binding kinds. This file
//! holds the public types, their construction, device-loss handling, and
//! the [`Backend`] impl, which delegates to those.

// Library code returns errors instead of panicking; tests may unwrap.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

mod buffers;
mod context;
mod conversions;
mod kernels;
mod submit;
mod timing;
mod validation;

pub use context::ExistingDevice;
pub use validation::GPU_ASSISTED_ENV;

use ash::vk;
use context::Context;
use conversions::poisoned;
use ddgi::backend::{Backend, BackendError, BackendInfo, BufferKind, Pass};
use ddgi::toolchain::CompiledKernel;
use gpu_allocator::vulkan::Allocation;
use std::sync::{Arc, Mutex};

/// Runs of more passes than this are not timed, as on wgpu.
pub const MAX_TIMED_PASSES: usize = 2048;

#[derive(Clone, Debug, Default)]
pub struct AshOptions {
    /// Enable VK_LAYER_KHRONOS_validation; then any message it sends turns
    /// the call during which it arrived into [`BackendError::Validation`].
    pub validation: bool,
    /// Use the first device whose name contains this (any when empty).
    pub device_filter: String,
}

pub struct AshBackend {
    context: Arc<Context>,
    info: BackendInfo,
    /// Host nanoseconds of the last run up to its submission.
    last_host_ns: Mutex<Option<f64>>,
}

pub struct AshBuffer {
    context: Arc<Context>,
    buffer: vk::Buffer,
    allocation: Mutex<Option<Allocation>>,
    size: u64,
    label: String,
}

impl AshBuffer {
    /// The Vulkan buffer, for binding in a user's own descriptor sets.
    pub fn raw(&self) -> vk::Buffer {
        self.buffer
    }
}

pub struct AshKernel {
    context: Arc<Context>,
    pipeline: vk::Pipeline,
    pipeline_layout: vk::PipelineLayout,
    set_layout: vk::DescriptorSetLayout,
    /// WGSL binding -> (Vulkan binding slot, descriptor type).
    bindings: Vec<(u32, u32, vk::DescriptorType)>,
}

impl AshBackend {
    pub fn new(options: &AshOptions) -> Result<Self, BackendError> {
        Self::with_context(Context::new(options.validation, &options.device_filter)?)
    }

    /// Run ddgi on an engine's own Vulkan device. The caller destroys the
    /// device (and instance) only after every ddgi object built on it.
    pub fn from_existing(device: ExistingDevice) -> Result<Self, BackendError> {
        Self::with_context(Context::existing(device)?)
    }

    fn with_context(context: Context) -> Result<Self, BackendError> {
        let p = &context.properties;
        let version = format!(
            "driver {:#x}, Vulkan {}.{}.{}",
            p.driver_version,
            vk::api_version_major(p.api_version),
            vk::api_version_minor(p.api_version),
            vk::api_version_patch(p.api_version)
        );
        let info = BackendInfo {
            backend: "ash-vulkan-spirv".into(),
            device: p
                .device_name_as_c_str()
                .map_or_else(|_| "?".into(), |n| n.to_string_lossy().into_owned()),
            driver: version,
            timestamps: context.timestamp_valid_bits > 0 && p.limits.timestamp_period > 0.0,
        };
        context.check_validation()?;
        Ok(Self {
            context: Arc::new(context),
            info,
            last_host_ns: Mutex::new(None),
        })
    }

    /// The Vulkan device, for an engine that binds ddgi's buffers itself.
    pub fn device(&self) -> &ash::Device {
        &self.context.device
    }

    /// Run `f`, then fail if the validation layer spoke meanwhile. A lost
    /// device fails every call from the loss on, without touching Vulkan.
    pub(crate) fn checked<T>(
        &self,
        f: impl FnOnce() -> Result<T, BackendError>,
    ) -> Result<T, BackendError> {
        if let Some(why) = self.context.lost.lock().map_err(poisoned)?.clone() {
            return Err(BackendError::DeviceLost(why));
        }
        let value = f();
        if let Err(BackendError::DeviceLost(why)) = &value {
            *self.context.lost.lock().map_err(poisoned)? = Some(why.clone());
        }
        self.context.check_validation()?;
        value
    }

    /// Fault injection, for testing the device-lost path: the next
    /// submission completes, then reports `VK_ERROR_DEVICE_LOST` as a
    /// driver that lost the device would. Not a real loss: Vulkan has no
    /// call that loses a device, and lavapipe has no GPU to hang.
    #[cfg(feature = "fault-injection")]
    pub fn inject_device_loss(&self) {
        self.context
            .inject_loss
            .store(true, std::sync::atomic::Ordering::Relaxed);
    }
}

impl Backend for AshBackend {
    type Buffer = AshBuffer;
    type Kernel = AshKernel;

    fn info(&self) -> &BackendInfo {
        &self.info
    }

    fn create_buffer(
        &self,
        label: &str,
        size: u64,
        kind: BufferKind,
    ) -> Result<AshBuffer, BackendError> {
        self.new_buffer(label, size, kind)
    }

    fn write_buffer(&self, buffer: &AshBuffer, data: &[u8]) -> Result<(), BackendError> {
        self.upload(buffer, data)
    }

    fn read_buffer(&self, buffer: &AshBuffer) -> Result<Vec<u8>, BackendError> {
        self.download(buffer)
    }

    fn create_kernel(&self, kernel: &CompiledKernel) -> Result<AshKernel, BackendError> {
        self.build_kernel(kernel)
    }

    fn last_host_ns(&self) -> Option<f64> {
        self.host_ns()
    }

    fn run(&self, passes: &[Pass<'_, Self>]) -> Result<Vec<Option<f64>>, BackendError> {
        let started = std::time::Instant::now();
        let result = self.run_inner(passes);
        self.record_host_ns(started);
        result
    }
}
