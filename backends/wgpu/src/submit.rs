//! Command recording, dispatch, submission and waiting.

use crate::WgpuBackend;
use ddgi::backend::{BackendError, Pass};

impl WgpuBackend {
    /// Wait for all submitted work. The wait is also where wgpu notices a
    /// destroyed device and calls the lost callback, so check after it.
    pub(crate) fn wait(&self) -> Result<(), BackendError> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| BackendError::DeviceLost(e.to_string()))?;
        self.health()
    }

    /// The bind group of `pass`: the kernel's own bindings out of the
    /// pass's superset.
    fn bind_group(&self, pass: &Pass<'_, Self>) -> wgpu::BindGroup {
        let entries: Vec<_> = pass
            .bindings
            .iter()
            .filter(|(binding, _)| pass.kernel.bindings.contains(binding))
            .map(|(binding, buffer)| wgpu::BindGroupEntry {
                binding: *binding,
                resource: buffer.buffer.as_entire_binding(),
            })
            .collect();
        self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(&pass.kernel.name),
            layout: &pass.kernel.layout,
            entries: &entries,
        })
    }

    /// [`ddgi::backend::Backend::run`].
    pub(crate) fn run_passes(
        &self,
        passes: &[Pass<'_, Self>],
    ) -> Result<Vec<Option<f64>>, BackendError> {
        let started = std::time::Instant::now();
        let timed = self.timed(passes.len());
        let query_count = 2 * passes.len() as u32;
        let resolve_size = 8 * u64::from(query_count);
        let resolve = self.scoped(|| {
            let queries = timed.then(|| self.query_set(query_count));
            let mut encoder = self.device.create_command_encoder(&Default::default());
            // A pass that repeats an earlier one (same kernel, same buffers)
            // reuses its bind group.
            let mut made = std::collections::HashMap::new();
            let mut unique = Vec::new();
            let mut group_of_pass = Vec::with_capacity(passes.len());
            for pass in passes {
                let key = (
                    std::ptr::from_ref(pass.kernel) as usize,
                    pass.bindings
                        .iter()
                        .map(|(binding, buffer)| (*binding, std::ptr::from_ref(*buffer) as usize))
                        .collect::<Vec<_>>(),
                );
                group_of_pass.push(*made.entry(key).or_insert_with(|| {
                    unique.push(self.bind_group(pass));
                    unique.len() - 1
                }));
            }
            let bind_groups: Vec<&wgpu::BindGroup> =
                group_of_pass.iter().map(|&i| &unique[i]).collect();
            match &queries {
                // Timestamps bracket whole compute passes: one pass each.
                Some(query_set) => {
                    for (index, (pass, &group)) in passes.iter().zip(&bind_groups).enumerate() {
                        let mut compute =
                            encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                                label: Some(&pass.kernel.name),
                                timestamp_writes: Some(wgpu::ComputePassTimestampWrites {
                                    query_set,
                                    beginning_of_pass_write_index: Some(2 * index as u32),
                                    end_of_pass_write_index: Some(2 * index as u32 + 1),
                                }),
                            });
                        compute.set_pipeline(&pass.kernel.pipeline);
                        compute.set_bind_group(0, group, &[]);
                        dispatch(&mut compute, pass);
                    }
                }
                // Untimed: one compute pass (wgpu still orders the dispatches),
                // rebinding only on change. lavapipe pays ~5 ms and ~600 KB
                // for every rebind, so a long run of one kernel binds once.
                None => {
                    let mut compute = encoder.begin_compute_pass(&Default::default());
                    let mut bound = None;
                    for (pass, &group) in passes.iter().zip(&bind_groups) {
                        let key = (std::ptr::from_ref(pass.kernel), std::ptr::from_ref(group));
                        if bound != Some(key) {
                            compute.set_pipeline(&pass.kernel.pipeline);
                            compute.set_bind_group(0, group, &[]);
                            bound = Some(key);
                        }
                        dispatch(&mut compute, pass);
                    }
                }
            }
            let resolve = queries.as_ref().map(|query_set| {
                self.resolve_queries(&mut encoder, query_set, query_count, resolve_size)
            });
            self.queue.submit([encoder.finish()]);
            self.store_host_ns(started);
            resolve
        })?;
        self.wait()?;
        let Some(resolve) = resolve else {
            return Ok(vec![None; passes.len()]);
        };
        self.read_timestamps(&resolve, resolve_size)
    }
}

/// A pass's dispatch: its grid, or an earlier pass's words (indirect).
fn dispatch(compute: &mut wgpu::ComputePass<'_>, pass: &Pass<'_, WgpuBackend>) {
    match pass.indirect {
        Some(args) => compute.dispatch_workgroups_indirect(&args.buffer, 0),
        None => {
            let [x, y, z] = pass.workgroups;
            compute.dispatch_workgroups(x, y, z);
        }
    }
}
