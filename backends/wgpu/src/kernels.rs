//! Shader modules, bind group layouts and compute pipelines.

use crate::conversions::buffer_binding_type;
use crate::{KernelPath, WgpuBackend, WgpuKernel};
use ddgi::backend::BackendError;
use ddgi::toolchain::CompiledKernel;
use std::borrow::Cow;

impl WgpuBackend {
    /// [`ddgi::backend::Backend::create_kernel`].
    pub(crate) fn build_kernel(&self, kernel: &CompiledKernel) -> Result<WgpuKernel, BackendError> {
        let entries: Vec<_> = kernel
            .bindings
            .iter()
            .map(|b| wgpu::BindGroupLayoutEntry {
                binding: b.binding,
                visibility: wgpu::ShaderStages::COMPUTE,
                ty: wgpu::BindingType::Buffer {
                    ty: buffer_binding_type(b.kind),
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            })
            .collect();
        let constants: Vec<(&str, f64)> = kernel
            .constants
            .iter()
            .map(|(n, v)| (n.as_str(), *v))
            .collect();
        let name = kernel.id.to_string();
        self.scoped(|| {
            let layout = self
                .device
                .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some(&name),
                    entries: &entries,
                });
            let pipeline_layout =
                self.device
                    .create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                        label: Some(&name),
                        bind_group_layouts: &[Some(&layout)],
                        immediate_size: 0,
                    });
            let module = self.shader_module(kernel);
            let pipeline = self
                .device
                .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some(&name),
                    layout: Some(&pipeline_layout),
                    module: &module,
                    entry_point: Some(kernel.id.entry),
                    compilation_options: wgpu::PipelineCompilationOptions {
                        // The passthrough code has its overrides resolved already.
                        constants: if self.path == KernelPath::Wgsl {
                            &constants
                        } else {
                            &[]
                        },
                        // As in our own translations: kernels write workgroup
                        // memory before reading it (see ddgi's translate.rs).
                        zero_initialize_workgroup_memory: false,
                    },
                    cache: None,
                });
            WgpuKernel {
                pipeline,
                layout,
                name: name.clone(),
                bindings: kernel.bindings.iter().map(|b| b.binding).collect(),
            }
        })
        .map_err(|e| BackendError::Kernel {
            kernel: name.clone(),
            message: e.to_string(),
        })
    }

    fn shader_module(&self, kernel: &CompiledKernel) -> wgpu::ShaderModule {
        let label = Some(kernel.id.entry);
        match self.path {
            KernelPath::Wgsl => self
                .device
                .create_shader_module(wgpu::ShaderModuleDescriptor {
                    label,
                    source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(&kernel.wgsl)),
                }),
            KernelPath::Passthrough => {
                let [x, y, z] = kernel.workgroup_size;
                let entry_points = [wgpu::PassthroughShaderEntryPoint {
                    name: Cow::Borrowed(kernel.id.entry),
                    workgroup_size: (x, y, z),
                }];
                let mut desc = wgpu::ShaderModuleDescriptorPassthrough {
                    label,
                    entry_points: Cow::Borrowed(&entry_points),
                    ..Default::default()
                };
                match self.api {
                    wgpu::Backend::Gl => desc.glsl = Some(Cow::Borrowed(&kernel.glsl)),
                    wgpu::Backend::Metal => desc.msl = Some(Cow::Borrowed(&kernel.msl)),
                    _ => desc.spirv = Some(Cow::Borrowed(&kernel.spirv)),
                }
                // SAFETY: the SPIR-V/GLSL comes from naga's writers over a
                // module naga validated, with the layout reflected from it.
                unsafe { self.device.create_shader_module_passthrough(desc) }
            }
        }
    }
}
