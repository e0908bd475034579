//! The backends a conformance case runs on, each opened fresh per run.

use ddgi::backend::{Backend, BackendError, BackendInfo};
use ddgi_ash::{AshBackend, AshOptions};
use ddgi_wgpu::{wgpu, KernelPath, WgpuBackend};

/// One way of running kernels: an API, a translation path, a device.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    /// wgpu on Vulkan, fed WGSL (wgpu's own naga writes the SPIR-V).
    WgpuVulkanWgsl,
    /// wgpu on Vulkan, fed the SPIR-V our toolchain wrote.
    WgpuVulkanSpirv,
    /// wgpu on GL, fed WGSL (wgpu writes the GLSL).
    WgpuGlWgsl,
    /// wgpu on GL, fed the GLSL 450 our toolchain wrote.
    WgpuGlGlsl,
    /// Raw Vulkan through ash with the validation layer, our SPIR-V.
    AshVulkanSpirv,
}

/// Something to run generically on whichever backend a target opens.
pub trait OnBackend {
    type Output;
    fn run<B: Backend>(self, backend: &B) -> Self::Output;
}

/// Selects the adapter by name substring (e.g. `llvmpipe`); any when unset.
pub const ADAPTER_ENV: &str = "DDGI_ADAPTER";

fn adapter_filter() -> String {
    std::env::var(ADAPTER_ENV).unwrap_or_default()
}

impl Target {
    pub const ALL: [Target; 5] = [
        Self::WgpuVulkanWgsl,
        Self::WgpuVulkanSpirv,
        Self::WgpuGlWgsl,
        Self::WgpuGlGlsl,
        Self::AshVulkanSpirv,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Self::WgpuVulkanWgsl => "wgpu-vulkan-wgsl",
            Self::WgpuVulkanSpirv => "wgpu-vulkan-spirv",
            Self::WgpuGlWgsl => "wgpu-gl-wgsl",
            Self::WgpuGlGlsl => "wgpu-gl-glsl",
            Self::AshVulkanSpirv => "ash-vulkan-spirv",
        }
    }

    /// Vulkan (lavapipe on a machine without a GPU) must be present: its
    /// absence fails the suite instead of skipping it.
    pub fn required(self) -> bool {
        matches!(
            self,
            Self::WgpuVulkanWgsl | Self::WgpuVulkanSpirv | Self::AshVulkanSpirv
        )
    }

    /// Open this target's backend and run `job` on it; ash runs under the
    /// Khronos validation layer, and any message fails the call.
    pub fn open<J: OnBackend>(self, job: J) -> Result<J::Output, BackendError> {
        self.open_with(job, true)
    }

    /// As [`Target::open`] but without the validation layer: benchmarks
    /// time the driver, not the layer's checks.
    pub fn open_for_timing<J: OnBackend>(self, job: J) -> Result<J::Output, BackendError> {
        self.open_with(job, false)
    }

    fn open_with<J: OnBackend>(self, job: J, validation: bool) -> Result<J::Output, BackendError> {
        let filter = adapter_filter();
        let wgpu = |api, path| WgpuBackend::new(api, path, &filter);
        Ok(match self {
            Self::WgpuVulkanWgsl => job.run(&wgpu(wgpu::Backend::Vulkan, KernelPath::Wgsl)?),
            Self::WgpuVulkanSpirv => {
                job.run(&wgpu(wgpu::Backend::Vulkan, KernelPath::Passthrough)?)
            }
            Self::WgpuGlWgsl => job.run(&wgpu(wgpu::Backend::Gl, KernelPath::Wgsl)?),
            Self::WgpuGlGlsl => job.run(&wgpu(wgpu::Backend::Gl, KernelPath::Passthrough)?),
            Self::AshVulkanSpirv => job.run(&AshBackend::new(&AshOptions {
                validation,
                device_filter: filter,
            })?),
        })
    }

    /// Whether the target opens here, and on what.
    pub fn probe(self) -> Result<BackendInfo, BackendError> {
        struct Info;
        impl OnBackend for Info {
            type Output = BackendInfo;
            fn run<B: Backend>(self, backend: &B) -> BackendInfo {
                backend.info().clone()
            }
        }
        self.open(Info)
    }
}

/// Pairs that run the same SPIR-V on the same driver: their outputs must be
/// bit-identical, not merely within tolerance.
pub const SAME_SPIRV: [(Target, Target); 1] = [(Target::AshVulkanSpirv, Target::WgpuVulkanSpirv)];
