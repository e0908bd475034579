//! naga's writers, with the options every backend relies on.

use super::{Binding, BindingKind, KernelError};
use crate::kernels::KernelId;
use naga::back::{glsl, msl, spv};
use naga::proc::{BoundsCheckPolicies, BoundsCheckPolicy};

pub(super) struct Targets {
    pub spirv: Vec<u32>,
    pub glsl: String,
    pub glsl_es: String,
    pub msl: String,
}

// Workgroup memory is never zero-initialised: every kernel writes it before
// reading it, and naga's zero-init polyfill made lavapipe recompile the
// blend kernels on every dispatch (~10 s each).

/// Out-of-range buffer indices are clamped, not undefined: a kernel fed a
/// bad index reads a wrong value instead of another allocation.
fn bounds_checks() -> BoundsCheckPolicies {
    BoundsCheckPolicies {
        index: BoundsCheckPolicy::Restrict,
        buffer: BoundsCheckPolicy::Restrict,
        ..BoundsCheckPolicies::default()
    }
}

pub(super) fn all(
    id: KernelId,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    bindings: &[Binding],
) -> Result<Targets, KernelError> {
    let fail = |target: &'static str| {
        move |e: &dyn std::error::Error| KernelError::Translate {
            kernel: id.to_string(),
            target,
            message: super::error_chain(e),
        }
    };
    let spirv = write_spirv(id, module, info, bindings).map_err(|e| fail("SPIR-V")(&e))?;
    let glsl = write_glsl(id, module, info, bindings, glsl::Version::Desktop(450))
        .map_err(|e| fail("GLSL 450")(&e))?;
    let glsl_es = write_glsl(
        id,
        module,
        info,
        bindings,
        glsl::Version::Embedded {
            version: 310,
            is_webgl: false,
        },
    )
    .map_err(|e| fail("GLSL ES 310")(&e))?;
    let msl = write_msl(id, module, info, bindings).map_err(|e| fail("MSL")(&e))?;
    Ok(Targets {
        spirv,
        glsl,
        glsl_es,
        msl,
    })
}

/// Used bindings get their compact slot; bound globals this entry point does
/// not use get numbers after those, so none collide.
fn spirv_binding_map(module: &naga::Module, bindings: &[Binding]) -> spv::BindingMap {
    let mut map = spv::BindingMap::new();
    for b in bindings {
        let rb = naga::ResourceBinding {
            group: b.group,
            binding: b.binding,
        };
        let target = spv::BindingInfo {
            descriptor_set: b.group,
            binding: b.slot,
            binding_array_size: None,
        };
        map.insert(rb, target);
    }
    let mut next = bindings.len() as u32;
    for (_, var) in module.global_variables.iter() {
        if let Some(rb) = &var.binding {
            map.entry(*rb).or_insert_with(|| {
                next += 1;
                spv::BindingInfo {
                    descriptor_set: rb.group,
                    binding: next - 1,
                    binding_array_size: None,
                }
            });
        }
    }
    map
}

fn write_spirv(
    id: KernelId,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    bindings: &[Binding],
) -> Result<Vec<u32>, spv::Error> {
    let options = spv::Options {
        binding_map: spirv_binding_map(module, bindings),
        lang_version: (1, 3),
        // No debug info or coordinate flips: output independent of the build.
        flags: spv::WriterFlags::empty(),
        bounds_check_policies: bounds_checks(),
        zero_initialize_workgroup_memory: spv::ZeroInitializeWorkgroupMemoryMode::None,
        ..spv::Options::default()
    };
    let pipeline = spv::PipelineOptions {
        shader_stage: naga::ShaderStage::Compute,
        entry_point: id.entry.to_string(),
    };
    spv::write_vec(module, info, &options, Some(&pipeline))
}

/// wgpu's GL backend numbers buffer slots per kind (uniform, storage) in
/// binding order; the GLSL we write uses the same numbers.
fn gl_binding_map(bindings: &[Binding]) -> glsl::BindingMap {
    let (mut uniform, mut storage) = (0u8, 0u8);
    let mut map = glsl::BindingMap::default();
    for b in bindings {
        let counter = match b.kind {
            BindingKind::Uniform => &mut uniform,
            BindingKind::StorageRead | BindingKind::StorageReadWrite => &mut storage,
        };
        let rb = naga::ResourceBinding {
            group: b.group,
            binding: b.binding,
        };
        map.insert(rb, *counter);
        *counter += 1;
    }
    map
}

fn write_glsl(
    id: KernelId,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    bindings: &[Binding],
    version: glsl::Version,
) -> Result<String, glsl::Error> {
    let options = glsl::Options {
        version,
        writer_flags: glsl::WriterFlags::empty(),
        binding_map: gl_binding_map(bindings),
        zero_initialize_workgroup_memory: false,
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage: naga::ShaderStage::Compute,
        entry_point: id.entry.to_string(),
        multiview: None,
    };
    let mut out = String::new();
    let mut writer =
        glsl::Writer::new(&mut out, module, info, &options, &pipeline, bounds_checks())?;
    writer.write()?;
    Ok(out)
}

/// Metal buffer slots in binding order; the array-length table after them.
fn write_msl(
    id: KernelId,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    bindings: &[Binding],
) -> Result<String, msl::Error> {
    let mut resources = msl::EntryPointResources::default();
    for (slot, b) in bindings.iter().enumerate() {
        let rb = naga::ResourceBinding {
            group: b.group,
            binding: b.binding,
        };
        let target = msl::BindTarget {
            buffer: Some(slot as u8),
            mutable: b.kind == BindingKind::StorageReadWrite,
            ..msl::BindTarget::default()
        };
        resources.resources.insert(rb, target);
    }
    resources.sizes_buffer = Some(bindings.len() as u8);
    let mut per_entry_point_map = msl::EntryPointResourceMap::new();
    per_entry_point_map.insert(id.entry.to_string(), resources);
    let options = msl::Options {
        lang_version: (2, 1),
        per_entry_point_map,
        bounds_check_policies: bounds_checks(),
        zero_initialize_workgroup_memory: false,
        ..msl::Options::default()
    };
    let pipeline = msl::PipelineOptions {
        entry_point: Some((naga::ShaderStage::Compute, id.entry.to_string())),
        ..msl::PipelineOptions::default()
    };
    msl::write_string(module, info, &options, &pipeline).map(|(text, _)| text)
}
