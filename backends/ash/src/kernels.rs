//! Descriptor set layouts, pipeline layouts and compute pipelines from the
//! SPIR-V ddgi's toolchain wrote, and their destruction.

use crate::conversions::descriptor_type;
use crate::{AshBackend, AshKernel};
use ash::vk;
use ddgi::backend::BackendError;
use ddgi::toolchain::CompiledKernel;

impl AshBackend {
    /// [`ddgi::backend::Backend::create_kernel`].
    pub(crate) fn build_kernel(&self, kernel: &CompiledKernel) -> Result<AshKernel, BackendError> {
        let device = &self.context.device;
        let name = kernel.id.to_string();
        let fail = |what: &'static str| {
            let name = name.clone();
            move |e: vk::Result| BackendError::Kernel {
                kernel: name.clone(),
                message: format!("{what}: {e}"),
            }
        };
        self.checked(|| {
            let bindings: Vec<(u32, u32, vk::DescriptorType)> = kernel
                .bindings
                .iter()
                .map(|b| (b.binding, b.slot, descriptor_type(b.kind)))
                .collect();
            let layout_bindings: Vec<_> = bindings
                .iter()
                .map(|(_, slot, ty)| {
                    vk::DescriptorSetLayoutBinding::default()
                        .binding(*slot)
                        .descriptor_type(*ty)
                        .descriptor_count(1)
                        .stage_flags(vk::ShaderStageFlags::COMPUTE)
                })
                .collect();
            let entry =
                std::ffi::CString::new(kernel.id.entry).map_err(|e| BackendError::Kernel {
                    kernel: name.clone(),
                    message: e.to_string(),
                })?;
            // SAFETY: create infos are valid; on failure, what was made is destroyed.
            unsafe {
                let set_layout = device
                    .create_descriptor_set_layout(
                        &vk::DescriptorSetLayoutCreateInfo::default().bindings(&layout_bindings),
                        None,
                    )
                    .map_err(fail("descriptor set layout"))?;
                let set_layouts = [set_layout];
                let pipeline_layout = match device.create_pipeline_layout(
                    &vk::PipelineLayoutCreateInfo::default().set_layouts(&set_layouts),
                    None,
                ) {
                    Ok(l) => l,
                    Err(e) => {
                        device.destroy_descriptor_set_layout(set_layout, None);
                        return Err(fail("pipeline layout")(e));
                    }
                };
                let mut kernel_out = AshKernel {
                    context: self.context.clone(),
                    pipeline: vk::Pipeline::null(),
                    pipeline_layout,
                    set_layout,
                    bindings,
                };
                let module = device
                    .create_shader_module(
                        &vk::ShaderModuleCreateInfo::default().code(&kernel.spirv),
                        None,
                    )
                    .map_err(fail("shader module"))?;
                let stage = vk::PipelineShaderStageCreateInfo::default()
                    .stage(vk::ShaderStageFlags::COMPUTE)
                    .module(module)
                    .name(&entry);
                let create = [vk::ComputePipelineCreateInfo::default()
                    .stage(stage)
                    .layout(pipeline_layout)];
                let pipelines =
                    device.create_compute_pipelines(vk::PipelineCache::null(), &create, None);
                device.destroy_shader_module(module, None);
                kernel_out.pipeline = pipelines.map_err(|(_, e)| fail("compute pipeline")(e))?[0];
                Ok(kernel_out)
            }
        })
    }
}

impl Drop for AshKernel {
    fn drop(&mut self) {
        let device = &self.context.device;
        // SAFETY: no submission is in flight once `run` returned.
        unsafe {
            device.destroy_pipeline(self.pipeline, None);
            device.destroy_pipeline_layout(self.pipeline_layout, None);
            device.destroy_descriptor_set_layout(self.set_layout, None);
        }
    }
}
