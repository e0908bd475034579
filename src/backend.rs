//! The seam between the frame schedule and a GPU API.
//!
//! A backend creates buffers, builds a pipeline from a [`CompiledKernel`],
//! runs a list of passes in one submission (timing each with GPU timestamps
//! where it can) and reads buffers back. Everything above this trait is
//! written once, so two backends differ only in API calls.

use crate::toolchain::CompiledKernel;

/// What a buffer is bound as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferKind {
    Storage,
    Uniform,
}

/// Who runs the kernels: shown in every test name and report row.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BackendInfo {
    /// Short name of the path the kernels take, e.g. `wgpu-vulkan-spirv`.
    pub backend: String,
    /// Adapter or physical-device name, e.g. `llvmpipe (LLVM 15.0.6, 256 bits)`.
    pub device: String,
    /// Driver name and version as the API reports them.
    pub driver: String,
    /// Whether [`Backend::run`] returns GPU timestamps.
    pub timestamps: bool,
}

#[derive(Debug, thiserror::Error)]
pub enum BackendError {
    /// No adapter or driver: the message names the fix.
    #[error("no device: {0}")]
    NoDevice(String),
    #[error("unsupported: {0}")]
    Unsupported(String),
    #[error("kernel {kernel}: {message}")]
    Kernel { kernel: String, message: String },
    #[error("out of device memory allocating {bytes} bytes for `{label}`")]
    OutOfMemory { label: String, bytes: u64 },
    #[error("buffer `{label}`: {message}")]
    Buffer { label: String, message: String },
    #[error("device lost: {0}")]
    DeviceLost(String),
    /// The API's validation (wgpu's, or the Vulkan validation layer) spoke.
    #[error("validation: {}", .0.join(" | "))]
    Validation(Vec<String>),
    #[error("{0}")]
    Api(String),
}

/// One dispatch: a kernel, its buffers by binding number, a grid size.
/// Bindings the kernel does not use are ignored, so a caller can hand every
/// kernel the same superset; a binding the kernel uses but the pass lacks is
/// an error.
pub struct Pass<'a, B: Backend + ?Sized> {
    pub kernel: &'a B::Kernel,
    pub bindings: Vec<(u32, &'a B::Buffer)>,
    /// The grid, or with `indirect` the most its words may ask for.
    pub workgroups: [u32; 3],
    /// Some: the grid is this storage buffer's first three u32 words, as an
    /// earlier pass of the same run left them (an indirect dispatch). It
    /// must not be bound to this pass.
    pub indirect: Option<&'a B::Buffer>,
}

pub trait Backend {
    type Buffer;
    type Kernel;

    fn info(&self) -> &BackendInfo;

    /// A zero-initialised buffer of `size` bytes (a multiple of 4).
    fn create_buffer(
        &self,
        label: &str,
        size: u64,
        kind: BufferKind,
    ) -> Result<Self::Buffer, BackendError>;

    /// Write `data` at the start of `buffer`.
    fn write_buffer(&self, buffer: &Self::Buffer, data: &[u8]) -> Result<(), BackendError>;

    /// The whole content of `buffer`, after all submitted work.
    fn read_buffer(&self, buffer: &Self::Buffer) -> Result<Vec<u8>, BackendError>;

    fn create_kernel(&self, kernel: &CompiledKernel) -> Result<Self::Kernel, BackendError>;

    /// Run `passes` in order in one submission and wait for them. Each pass
    /// sees the writes of the passes before it. Returns each pass's device
    /// time in nanoseconds where the backend has timestamps (None where it
    /// has none, or the run has more passes than one query set holds).
    fn run(&self, passes: &[Pass<'_, Self>]) -> Result<Vec<Option<f64>>, BackendError>;

    /// Host nanoseconds the last [`Backend::run`] spent recording and
    /// submitting, before it waited for the device (None if not measured).
    fn last_host_ns(&self) -> Option<f64> {
        None
    }
}

/// Workgroups for `threads` threads in groups of `workgroup_size.x`.
pub fn groups_1d(threads: u32, kernel: &CompiledKernel) -> [u32; 3] {
    [threads.div_ceil(kernel.workgroup_size[0].max(1)), 1, 1]
}

/// The most workgroups a dispatch may have along one axis (WebGPU's and
/// Vulkan's guaranteed minimum).
pub const MAX_GROUPS_PER_AXIS: u32 = 65535;

/// `groups` workgroups as a 2-D grid within [`MAX_GROUPS_PER_AXIS`]; the
/// kernel recovers its linear index as `x + y * num_workgroups.x`.
pub fn groups_2d(groups: u32) -> [u32; 3] {
    if groups <= MAX_GROUPS_PER_AXIS {
        [groups.max(1), 1, 1]
    } else {
        [MAX_GROUPS_PER_AXIS, groups.div_ceil(MAX_GROUPS_PER_AXIS), 1]
    }
}

/// The size rule every backend enforces before the API sees a buffer:
/// nonzero, a multiple of 4 (copy alignment), within the device's binding
/// limit for its kind.
pub fn check_buffer_size(label: &str, size: u64, limit: u64) -> Result<(), BackendError> {
    if size == 0 || !size.is_multiple_of(4) || size > limit {
        return Err(BackendError::Buffer {
            label: label.into(),
            message: format!("size {size} must be a nonzero multiple of 4, at most {limit}"),
        });
    }
    Ok(())
}

/// A write must fit the buffer and keep 4-byte alignment.
pub fn check_write(label: &str, bytes: usize, size: u64) -> Result<(), BackendError> {
    if bytes == 0 || bytes as u64 > size || !bytes.is_multiple_of(4) {
        return Err(BackendError::Buffer {
            label: label.into(),
            message: format!("write of {bytes} bytes into {size} bytes"),
        });
    }
    Ok(())
}
