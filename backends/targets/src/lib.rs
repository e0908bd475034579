//! Opening a backend by name, for every caller alike: the conformance
//! suite, `cargo xtask` (demo, eval, bench, sweep) and anyone else.
//!
//! [`Target`] names one way of running kernels (an API, a translation
//! path); [`Target::open`] opens it and returns an [`AnyBackend`], which
//! implements [`ddgi::backend::Backend`] by delegating to the backend inside, so callers
//! write
//!
//! ```no_run
//! # use ddgi_targets::Target;
//! let backend = Target::WgpuVulkanWgsl.open()?;
//! // ProbeVolume::new(&backend, &scene, grid, settings)?
//! # Ok::<(), ddgi::backend::BackendError>(())
//! ```
//!
//! The dispatch is one `match` on the host per call; what the device runs
//! and what it times is the inner backend's, unchanged.

mod any;
mod quiet;

pub use any::{AnyBackend, AnyBuffer, AnyKernel};
pub use quiet::quiet_display_probe;

use ddgi::backend::{BackendError, BackendInfo};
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

    pub const fn name(self) -> &'static str {
        match self {
            Self::WgpuVulkanWgsl => "wgpu-vulkan-wgsl",
            Self::WgpuVulkanSpirv => "wgpu-vulkan-spirv",
            Self::WgpuGlWgsl => "wgpu-gl-wgsl",
            Self::WgpuGlGlsl => "wgpu-gl-glsl",
            Self::AshVulkanSpirv => "ash-vulkan-spirv",
        }
    }

    /// The target of that [`Target::name`], if any.
    pub fn from_name(name: &str) -> Option<Target> {
        Self::ALL.into_iter().find(|t| t.name() == name)
    }

    /// Vulkan (lavapipe on a machine without a GPU) must be present: its
    /// absence fails the suite instead of skipping it.
    pub fn required(self) -> bool {
        matches!(
            self,
            Self::WgpuVulkanWgsl | Self::WgpuVulkanSpirv | Self::AshVulkanSpirv
        )
    }

    /// Open this target's backend; ash runs under the Khronos validation
    /// layer, and any message fails the call.
    pub fn open(self) -> Result<AnyBackend, BackendError> {
        self.open_with(true)
    }

    /// As [`Target::open`] but without the validation layer: benchmarks
    /// time the driver, not the layer's checks.
    pub fn open_for_timing(self) -> Result<AnyBackend, BackendError> {
        self.open_with(false)
    }

    fn open_with(self, validation: bool) -> Result<AnyBackend, BackendError> {
        quiet_display_probe();
        let filter = adapter_filter();
        let wgpu = |api, path| WgpuBackend::new(api, path, &filter).map(AnyBackend::Wgpu);
        match self {
            Self::WgpuVulkanWgsl => wgpu(wgpu::Backend::Vulkan, KernelPath::Wgsl),
            Self::WgpuVulkanSpirv => wgpu(wgpu::Backend::Vulkan, KernelPath::Passthrough),
            Self::WgpuGlWgsl => wgpu(wgpu::Backend::Gl, KernelPath::Wgsl),
            Self::WgpuGlGlsl => wgpu(wgpu::Backend::Gl, KernelPath::Passthrough),
            Self::AshVulkanSpirv => AshBackend::new(&AshOptions {
                validation,
                device_filter: filter,
            })
            .map(AnyBackend::Ash),
        }
    }

    /// Whether the target opens here, and on what.
    pub fn probe(self) -> Result<BackendInfo, BackendError> {
        use ddgi::backend::Backend;
        Ok(self.open()?.info().clone())
    }
}

impl std::fmt::Display for Target {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Pairs that run the same SPIR-V on the same driver: their outputs must be
/// bit-identical, not merely within tolerance.
pub const SAME_SPIRV: [(Target, Target); 1] = [(Target::AshVulkanSpirv, Target::WgpuVulkanSpirv)];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_are_distinct() {
        for t in Target::ALL {
            assert_eq!(Target::from_name(t.name()), Some(t));
            assert_eq!(t.to_string(), t.name());
        }
        assert_eq!(Target::from_name("vulkan"), None);
    }

    #[test]
    fn vulkan_targets_are_required_gl_ones_are_not() {
        let required: Vec<_> = Target::ALL.into_iter().filter(|t| t.required()).collect();
        assert_eq!(
            required,
            [
                Target::WgpuVulkanWgsl,
                Target::WgpuVulkanSpirv,
                Target::AshVulkanSpirv
            ]
        );
    }
}
