//! wgpu's enums as ddgi names them, and ddgi's binding kinds as wgpu's.

use crate::KernelPath;
use ddgi::toolchain::BindingKind;

/// Short name of an API, as used in backend names.
pub fn api_name(api: wgpu::Backend) -> &'static str {
    match api {
        wgpu::Backend::Vulkan => "vulkan",
        wgpu::Backend::Gl => "gl",
        wgpu::Backend::Metal => "metal",
        wgpu::Backend::Dx12 => "dx12",
        _ => "other",
    }
}

pub(crate) fn backend_name(api: wgpu::Backend, path: KernelPath) -> String {
    let path = match (path, api) {
        (KernelPath::Wgsl, _) => "wgsl",
        (KernelPath::Passthrough, wgpu::Backend::Gl) => "glsl",
        (KernelPath::Passthrough, wgpu::Backend::Metal) => "msl",
        (KernelPath::Passthrough, _) => "spirv",
    };
    format!("wgpu-{}-{}", api_name(api), path)
}

/// The buffer binding type a kernel's binding needs.
pub(crate) fn buffer_binding_type(kind: BindingKind) -> wgpu::BufferBindingType {
    match kind {
        BindingKind::Uniform => wgpu::BufferBindingType::Uniform,
        BindingKind::StorageRead => wgpu::BufferBindingType::Storage { read_only: true },
        BindingKind::StorageReadWrite => wgpu::BufferBindingType::Storage { read_only: false },
    }
}
