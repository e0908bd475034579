//! ddgi's [`Backend`] over raw Vulkan: ash for the API, gpu-allocator for
//! memory, running the SPIR-V that ddgi's toolchain wrote.

// Library code returns errors instead of panicking; tests may unwrap.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

mod context;

pub use context::{ExistingDevice, GPU_ASSISTED_ENV};

use ash::vk;
use context::{api, global_barrier, poisoned, Context};
use ddgi::backend::{
    check_buffer_size, check_write, Backend, BackendError, BackendInfo, BufferKind, Pass,
};
use ddgi::toolchain::{BindingKind, CompiledKernel};
use gpu_allocator::vulkan::{Allocation, AllocationCreateDesc, AllocationScheme};
use gpu_allocator::MemoryLocation;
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
    fn checked<T>(&self, f: impl FnOnce() -> Result<T, BackendError>) -> Result<T, BackendError> {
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

    fn make_buffer(
        &self,
        label: &str,
        size: u64,
        usage: vk::BufferUsageFlags,
        location: MemoryLocation,
    ) -> Result<AshBuffer, BackendError> {
        let device = &self.context.device;
        let info = vk::BufferCreateInfo::default()
            .size(size)
            .usage(usage)
            .sharing_mode(vk::SharingMode::EXCLUSIVE);
        // SAFETY: valid device and create info.
        let buffer = unsafe { device.create_buffer(&info, None) }.map_err(|e| match e {
            vk::Result::ERROR_OUT_OF_DEVICE_MEMORY | vk::Result::ERROR_OUT_OF_HOST_MEMORY => {
                BackendError::OutOfMemory {
                    label: label.into(),
                    bytes: size,
                }
            }
            other => api("vkCreateBuffer")(other),
        })?;
        // SAFETY: `buffer` is a live buffer of this device.
        let requirements = unsafe { device.get_buffer_memory_requirements(buffer) };
        let allocated = self
            .context
            .allocator
            .lock()
            .map_err(poisoned)?
            .as_mut()
            .ok_or_else(|| BackendError::Api("allocator gone".into()))?
            .allocate(&AllocationCreateDesc {
                name: label,
                requirements,
                location,
                linear: true,
                allocation_scheme: AllocationScheme::GpuAllocatorManaged,
            });
        let allocation = match allocated {
            Ok(a) => a,
            Err(e) => {
                // SAFETY: the buffer has no memory bound and is unused.
                unsafe { device.destroy_buffer(buffer, None) };
                return Err(match e {
                    gpu_allocator::AllocationError::OutOfMemory => BackendError::OutOfMemory {
                        label: label.into(),
                        bytes: size,
                    },
                    other => BackendError::Api(format!("allocate `{label}`: {other}")),
                });
            }
        };
        let out = AshBuffer {
            context: self.context.clone(),
            buffer,
            allocation: Mutex::new(Some(allocation)),
            size,
            label: label.into(),
        };
        {
            let guard = out.allocation.lock().map_err(poisoned)?;
            let a = guard
                .as_ref()
                .ok_or_else(|| BackendError::Api("no allocation".into()))?;
            // SAFETY: memory and offset come from an allocation for this buffer.
            unsafe { device.bind_buffer_memory(buffer, a.memory(), a.offset()) }
                .map_err(api("vkBindBufferMemory"))?;
        }
        Ok(out)
    }

    fn copy(&self, from: &AshBuffer, to: &AshBuffer, size: u64) -> Result<(), BackendError> {
        let device = &self.context.device;
        self.context.submit(|cmd| {
            let region = [vk::BufferCopy::default().size(size)];
            // SAFETY: both buffers are live and at least `size` bytes.
            unsafe { device.cmd_copy_buffer(cmd, from.buffer, to.buffer, &region) };
            global_barrier(device, cmd);
        })
    }
}

impl Drop for AshBuffer {
    fn drop(&mut self) {
        // SAFETY: submissions wait for completion, so the GPU no longer uses it.
        unsafe { self.context.device.destroy_buffer(self.buffer, None) };
        if let (Ok(mut allocation), Ok(mut allocator)) =
            (self.allocation.lock(), self.context.allocator.lock())
        {
            if let (Some(a), Some(allocator)) = (allocation.take(), allocator.as_mut()) {
                let _ = allocator.free(a);
            }
        }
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

fn descriptor_type(kind: BindingKind) -> vk::DescriptorType {
    match kind {
        BindingKind::Uniform => vk::DescriptorType::UNIFORM_BUFFER,
        BindingKind::StorageRead | BindingKind::StorageReadWrite => {
            vk::DescriptorType::STORAGE_BUFFER
        }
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
        let limits = &self.context.properties.limits;
        let (limit, usage) = match kind {
            BufferKind::Storage => (
                limits.max_storage_buffer_range,
                vk::BufferUsageFlags::STORAGE_BUFFER,
            ),
            BufferKind::Uniform => (
                limits.max_uniform_buffer_range,
                vk::BufferUsageFlags::UNIFORM_BUFFER,
            ),
        };
        check_buffer_size(label, size, u64::from(limit))?;
        self.checked(|| {
            let usage =
                usage | vk::BufferUsageFlags::TRANSFER_SRC | vk::BufferUsageFlags::TRANSFER_DST;
            let buffer = self.make_buffer(label, size, usage, MemoryLocation::GpuOnly)?;
            let device = &self.context.device;
            self.context.submit(|cmd| {
                // SAFETY: live buffer, whole range, size a multiple of 4.
                unsafe { device.cmd_fill_buffer(cmd, buffer.buffer, 0, vk::WHOLE_SIZE, 0) };
            })?;
            Ok(buffer)
        })
    }

    fn write_buffer(&self, buffer: &AshBuffer, data: &[u8]) -> Result<(), BackendError> {
        check_write(&buffer.label, data.len(), buffer.size)?;
        self.checked(|| {
            let size = data.len() as u64;
            let staging = self.make_buffer(
                "ddgi upload",
                size,
                vk::BufferUsageFlags::TRANSFER_SRC,
                MemoryLocation::CpuToGpu,
            )?;
            {
                let mut guard = staging.allocation.lock().map_err(poisoned)?;
                let mapped = guard
                    .as_mut()
                    .and_then(|a| a.mapped_slice_mut())
                    .ok_or_else(|| BackendError::Api("upload buffer is not mapped".into()))?;
                mapped[..data.len()].copy_from_slice(data);
            }
            self.copy(&staging, buffer, size)
        })
    }

    fn read_buffer(&self, buffer: &AshBuffer) -> Result<Vec<u8>, BackendError> {
        self.checked(|| {
            let staging = self.make_buffer(
                "ddgi readback",
                buffer.size,
                vk::BufferUsageFlags::TRANSFER_DST,
                MemoryLocation::GpuToCpu,
            )?;
            self.copy(buffer, &staging, buffer.size)?;
            let guard = staging.allocation.lock().map_err(poisoned)?;
            let mapped = guard
                .as_ref()
                .and_then(|a| a.mapped_slice())
                .ok_or_else(|| BackendError::Api("readback buffer is not mapped".into()))?;
            Ok(mapped[..buffer.size as usize].to_vec())
        })
    }

    fn create_kernel(&self, kernel: &CompiledKernel) -> Result<AshKernel, BackendError> {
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

    fn last_host_ns(&self) -> Option<f64> {
        let ns = *self.last_host_ns.lock().ok()?;
        ns
    }

    fn run(&self, passes: &[Pass<'_, Self>]) -> Result<Vec<Option<f64>>, BackendError> {
        let started = std::time::Instant::now();
        let result = self.run_inner(passes);
        let submitted = self.context.submitted_at.lock().ok().and_then(|at| *at);
        if let (Ok(mut host), Some(at)) = (self.last_host_ns.lock(), submitted) {
            *host = at
                .checked_duration_since(started)
                .map(|d| d.as_secs_f64() * 1e9);
        }
        result
    }
}

impl AshBackend {
    fn run_inner(&self, passes: &[Pass<'_, Self>]) -> Result<Vec<Option<f64>>, BackendError> {
        let device = &self.context.device;
        // As on wgpu (one query set holds 4096): longer runs go untimed.
        let timed = self.info.timestamps && !passes.is_empty() && passes.len() <= MAX_TIMED_PASSES;
        let query_count = 2 * passes.len() as u32;
        self.checked(|| {
            let (mut uniforms, mut storages) = (0u32, 0u32);
            for pass in passes {
                for (_, _, ty) in &pass.kernel.bindings {
                    match *ty {
                        vk::DescriptorType::UNIFORM_BUFFER => uniforms += 1,
                        _ => storages += 1,
                    }
                }
            }
            let sizes: Vec<_> = [
                (vk::DescriptorType::UNIFORM_BUFFER, uniforms),
                (vk::DescriptorType::STORAGE_BUFFER, storages),
            ]
            .into_iter()
            .filter(|(_, n)| *n > 0)
            .map(|(ty, n)| vk::DescriptorPoolSize::default().ty(ty).descriptor_count(n))
            .collect();
            // SAFETY: everything created here is destroyed before returning,
            // after the submission has completed.
            unsafe {
                let pool = device
                    .create_descriptor_pool(
                        &vk::DescriptorPoolCreateInfo::default()
                            .max_sets(passes.len().max(1) as u32)
                            .pool_sizes(&sizes),
                        None,
                    )
                    .map_err(api("descriptor pool"))?;
                let queries = if timed {
                    device
                        .create_query_pool(
                            &vk::QueryPoolCreateInfo::default()
                                .query_type(vk::QueryType::TIMESTAMP)
                                .query_count(query_count),
                            None,
                        )
                        .map_err(api("query pool"))
                        .map(Some)
                } else {
                    Ok(None)
                };
                let result = queries.and_then(|queries| {
                    let sets = self.record_and_submit(pool, queries, passes);
                    let times = sets.and_then(|_| match queries {
                        Some(q) => self.context.read_timestamps(q, passes.len()),
                        None => Ok(vec![None; passes.len()]),
                    });
                    if let Some(q) = queries {
                        device.destroy_query_pool(q, None);
                    }
                    times
                });
                device.destroy_descriptor_pool(pool, None);
                result
            }
        })
    }
}

impl AshBackend {
    /// # Safety
    /// `pool` has room for one set per pass; `queries` (if any) for two per pass.
    unsafe fn record_and_submit(
        &self,
        pool: vk::DescriptorPool,
        queries: Option<vk::QueryPool>,
        passes: &[Pass<'_, Self>],
    ) -> Result<(), BackendError> {
        let device = &self.context.device;
        let mut sets: Vec<vk::DescriptorSet> = Vec::with_capacity(passes.len());
        // A pass that repeats an earlier one (same kernel, same buffers)
        // reuses its set: a long run of one kernel allocates one set.
        let mut made = std::collections::HashMap::new();
        for pass in passes {
            let key = (
                pass.kernel.pipeline,
                pass.bindings
                    .iter()
                    .map(|(binding, buffer)| (*binding, buffer.buffer))
                    .collect::<Vec<_>>(),
            );
            if let Some(set) = made.get(&key) {
                sets.push(*set);
                continue;
            }
            let layouts = [pass.kernel.set_layout];
            // SAFETY: per the contract above.
            let set = unsafe {
                device.allocate_descriptor_sets(
                    &vk::DescriptorSetAllocateInfo::default()
                        .descriptor_pool(pool)
                        .set_layouts(&layouts),
                )
            }
            .map_err(api("allocate descriptor set"))?[0];
            let mut writes = Vec::new();
            let mut infos = Vec::new();
            for (binding, slot, ty) in &pass.kernel.bindings {
                let buffer = pass
                    .bindings
                    .iter()
                    .find(|(b, _)| b == binding)
                    .map(|(_, buffer)| buffer.buffer)
                    .ok_or_else(|| {
                        BackendError::Api(format!("the pass lacks binding {binding}"))
                    })?;
                infos.push((
                    [vk::DescriptorBufferInfo::default()
                        .buffer(buffer)
                        .range(vk::WHOLE_SIZE)],
                    *slot,
                    *ty,
                ));
            }
            for (info, slot, ty) in &infos {
                writes.push(
                    vk::WriteDescriptorSet::default()
                        .dst_set(set)
                        .dst_binding(*slot)
                        .descriptor_type(*ty)
                        .buffer_info(info),
                );
            }
            // SAFETY: the set and buffers are live.
            unsafe { device.update_descriptor_sets(&writes, &[]) };
            made.insert(key, set);
            sets.push(set);
        }
        self.context.submit(|cmd| {
            // SAFETY: `cmd` is recording; all handles are live.
            unsafe {
                if let Some(q) = queries {
                    device.cmd_reset_query_pool(cmd, q, 0, 2 * passes.len() as u32);
                }
                let mut bound = None;
                for (index, (pass, set)) in passes.iter().zip(&sets).enumerate() {
                    let index = index as u32;
                    if let Some(q) = queries {
                        device.cmd_write_timestamp(
                            cmd,
                            vk::PipelineStageFlags::TOP_OF_PIPE,
                            q,
                            2 * index,
                        );
                    }
                    // Rebind only on change: a repeated pass records just
                    // its dispatch and barrier.
                    if bound != Some((pass.kernel.pipeline, *set)) {
                        device.cmd_bind_pipeline(
                            cmd,
                            vk::PipelineBindPoint::COMPUTE,
                            pass.kernel.pipeline,
                        );
                        device.cmd_bind_descriptor_sets(
                            cmd,
                            vk::PipelineBindPoint::COMPUTE,
                            pass.kernel.pipeline_layout,
                            0,
                            &[*set],
                            &[],
                        );
                        bound = Some((pass.kernel.pipeline, *set));
                    }
                    let [x, y, z] = pass.workgroups;
                    device.cmd_dispatch(cmd, x, y, z);
                    if let Some(q) = queries {
                        device.cmd_write_timestamp(
                            cmd,
                            vk::PipelineStageFlags::BOTTOM_OF_PIPE,
                            q,
                            2 * index + 1,
                        );
                    }
                    global_barrier(device, cmd);
                }
            }
        })
    }
}
