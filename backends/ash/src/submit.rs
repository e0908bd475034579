//! Command recording, dispatch, submission and waiting: one command buffer
//! per submission, each ordered after every earlier write.

use crate::context::Context;
use crate::conversions::{api, poisoned};
use crate::{AshBackend, MAX_TIMED_PASSES};
use ash::vk;
use ddgi::backend::{BackendError, Pass};

impl AshBackend {
    pub(crate) fn run_inner(
        &self,
        passes: &[Pass<'_, Self>],
    ) -> Result<Vec<Option<f64>>, BackendError> {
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
                    match pass.indirect {
                        // The barrier after every pass (ALL_COMMANDS, memory
                        // reads) covers the indirect read of the words.
                        Some(args) => device.cmd_dispatch_indirect(cmd, args.buffer, 0),
                        None => {
                            let [x, y, z] = pass.workgroups;
                            device.cmd_dispatch(cmd, x, y, z);
                        }
                    }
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

impl Context {
    /// Record with `record`, submit, wait. A global barrier first orders this
    /// submission after every earlier write.
    pub fn submit(&self, record: impl FnOnce(vk::CommandBuffer)) -> Result<(), BackendError> {
        let device = &self.device;
        let pool = self.command_pool.lock().map_err(poisoned)?;
        let alloc = vk::CommandBufferAllocateInfo::default()
            .command_pool(*pool)
            .level(vk::CommandBufferLevel::PRIMARY)
            .command_buffer_count(1);
        // SAFETY: the pool is locked for the whole recording and submission.
        unsafe {
            let cmd = device
                .allocate_command_buffers(&alloc)
                .map_err(api("allocate command buffer"))?[0];
            let result = (|| {
                device
                    .begin_command_buffer(
                        cmd,
                        &vk::CommandBufferBeginInfo::default()
                            .flags(vk::CommandBufferUsageFlags::ONE_TIME_SUBMIT),
                    )
                    .map_err(api("begin"))?;
                global_barrier(device, cmd);
                record(cmd);
                device.end_command_buffer(cmd).map_err(api("end"))?;
                let fence = device
                    .create_fence(&vk::FenceCreateInfo::default(), None)
                    .map_err(api("create fence"))?;
                let cmds = [cmd];
                let submit = [vk::SubmitInfo::default().command_buffers(&cmds)];
                let queue = self.queue.lock().map_err(poisoned)?;
                let waited = device
                    .queue_submit(*queue, &submit, fence)
                    .map_err(api("vkQueueSubmit"))
                    .and_then(|_| {
                        if let Ok(mut at) = self.submitted_at.lock() {
                            *at = Some(std::time::Instant::now());
                        }
                        device
                            .wait_for_fences(&[fence], true, u64::MAX)
                            .map_err(api("wait for fence"))
                    });
                #[cfg(feature = "fault-injection")]
                let waited = waited.and_then(|()| self.injected_loss());
                device.destroy_fence(fence, None);
                waited
            })();
            device.free_command_buffers(*pool, &[cmd]);
            result
        }
    }
}

impl Context {
    /// What the driver would have said had it lost the device while the
    /// submission ran (it did run: the injection only replaces the result).
    #[cfg(feature = "fault-injection")]
    fn injected_loss(&self) -> Result<(), BackendError> {
        if self
            .inject_loss
            .swap(false, std::sync::atomic::Ordering::Relaxed)
        {
            Err(api("wait for fence (injected fault)")(
                vk::Result::ERROR_DEVICE_LOST,
            ))
        } else {
            Ok(())
        }
    }
}

/// Every earlier write visible to every later access.
pub(crate) fn global_barrier(device: &ash::Device, cmd: vk::CommandBuffer) {
    let barrier = [vk::MemoryBarrier::default()
        .src_access_mask(vk::AccessFlags::MEMORY_WRITE)
        .dst_access_mask(vk::AccessFlags::MEMORY_READ | vk::AccessFlags::MEMORY_WRITE)];
    // SAFETY: `cmd` is recording.
    unsafe {
        device.cmd_pipeline_barrier(
            cmd,
            vk::PipelineStageFlags::ALL_COMMANDS,
            vk::PipelineStageFlags::ALL_COMMANDS,
            vk::DependencyFlags::empty(),
            &barrier,
            &[],
            &[],
        );
    }
}
