//! ddgi's [`Backend`] over wgpu.
//!
//! Two paths per adapter: [`KernelPath::Wgsl`] hands wgpu the composed WGSL
//! (wgpu's own naga translates it), [`KernelPath::Passthrough`] hands the
//! driver what ddgi's toolchain wrote: SPIR-V on Vulkan, GLSL 450 on GL.

// Library code returns errors instead of panicking; tests may unwrap.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

use ddgi::backend::{
    check_buffer_size, check_write, Backend, BackendError, BackendInfo, BufferKind, Pass,
};
use ddgi::toolchain::{BindingKind, CompiledKernel};
use std::borrow::Cow;
use std::sync::{Arc, Mutex};

/// The wgpu this backend is built on, so users name the same types.
pub use wgpu;

/// Which translation of a kernel reaches the driver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KernelPath {
    Wgsl,
    Passthrough,
}

pub struct WgpuBackend {
    device: wgpu::Device,
    queue: wgpu::Queue,
    api: wgpu::Backend,
    path: KernelPath,
    info: BackendInfo,
    /// Host nanoseconds of the last run up to its submission (f64 bits).
    last_host_ns: std::sync::atomic::AtomicU64,
    faults: Arc<Faults>,
}

/// What wgpu reports outside the calls themselves. On a lost device wgpu
/// drops every error and only calls the device-lost callback; an error
/// outside any error scope goes to the uncaptured-error handler, whose
/// default panics. [`WgpuBackend::new`] routes both here, and every call
/// checks them: a loss is [`BackendError::DeviceLost`] from then on.
#[derive(Default)]
struct Faults {
    lost: Mutex<Option<String>>,
    uncaptured: Mutex<Vec<String>>,
}

pub struct WgpuBuffer {
    buffer: wgpu::Buffer,
    size: u64,
    label: String,
}

impl WgpuBuffer {
    /// The wgpu buffer, for binding in a user's own pipelines.
    pub fn raw(&self) -> &wgpu::Buffer {
        &self.buffer
    }
}

pub struct WgpuKernel {
    pipeline: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
    name: String,
    bindings: Vec<u32>,
}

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

fn backend_name(api: wgpu::Backend, path: KernelPath) -> String {
    let path = match (path, api) {
        (KernelPath::Wgsl, _) => "wgsl",
        (KernelPath::Passthrough, wgpu::Backend::Gl) => "glsl",
        (KernelPath::Passthrough, wgpu::Backend::Metal) => "msl",
        (KernelPath::Passthrough, _) => "spirv",
    };
    format!("wgpu-{}-{}", api_name(api), path)
}

/// No API validation by default (it costs lavapipe milliseconds per call);
/// `WGPU_VALIDATION=1` turns on the Vulkan validation layer
/// (tests/validation_layer.rs runs the update under it).
fn instance(api: wgpu::Backend) -> wgpu::Instance {
    wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: api.into(),
        flags: wgpu::InstanceFlags::empty().with_env(),
        ..wgpu::InstanceDescriptor::new_without_display_handle()
    })
}

/// The adapters this machine offers for `api`.
pub fn adapters(api: wgpu::Backend) -> Vec<wgpu::AdapterInfo> {
    pollster::block_on(instance(api).enumerate_adapters(api.into()))
        .iter()
        .map(|a| a.get_info())
        .collect()
}

fn install_hint(api: wgpu::Backend) -> &'static str {
    match api {
        wgpu::Backend::Vulkan => {
            "install a Vulkan driver (Debian: apt-get install mesa-vulkan-drivers libvulkan1)"
        }
        wgpu::Backend::Gl => {
            "install an EGL/GL driver (Debian: apt-get install libegl-mesa0 libgl1-mesa-dri)"
        }
        _ => "install a driver for this API",
    }
}

impl WgpuBackend {
    /// Open the first adapter of `api` whose name contains `adapter_filter`
    /// (any adapter when empty).
    pub fn new(
        api: wgpu::Backend,
        path: KernelPath,
        adapter_filter: &str,
    ) -> Result<Self, BackendError> {
        let adapter = pollster::block_on(instance(api).enumerate_adapters(api.into()))
            .into_iter()
            .find(|a| a.get_info().name.contains(adapter_filter))
            .ok_or_else(|| {
                BackendError::NoDevice(format!(
                    "no wgpu {} adapter matching \"{adapter_filter}\": {}",
                    api_name(api),
                    install_hint(api)
                ))
            })?;
        let mut features = adapter.features() & wgpu::Features::TIMESTAMP_QUERY;
        if path == KernelPath::Passthrough {
            if !adapter
                .features()
                .contains(wgpu::Features::PASSTHROUGH_SHADERS)
            {
                return Err(BackendError::Unsupported(format!(
                    "{} adapter has no shader passthrough",
                    api_name(api)
                )));
            }
            features |= wgpu::Features::PASSTHROUGH_SHADERS;
        }
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("ddgi"),
            required_features: features,
            required_limits: adapter.limits(),
            ..Default::default()
        }))
        .map_err(|e| BackendError::NoDevice(e.to_string()))?;
        let backend = Self::from_device(device, queue, &adapter.get_info(), path);
        let faults = backend.faults.clone();
        backend
            .device
            .set_device_lost_callback(move |reason, message| {
                if let Ok(mut lost) = faults.lost.lock() {
                    *lost = Some(format!("{reason:?}: {message}"));
                }
            });
        let faults = backend.faults.clone();
        backend.device.on_uncaptured_error(Arc::new(move |e| {
            if let Ok(mut errors) = faults.uncaptured.lock() {
                errors.push(e.to_string());
            }
        }));
        Ok(backend)
    }

    /// Run ddgi on a device the caller already has (an engine's own). The
    /// engine's device-lost callback and uncaptured-error handler stay its
    /// own: ddgi's calls catch their errors in error scopes, but a loss of
    /// the engine's device reaches the engine's callback, not ddgi's calls.
    pub fn from_device(
        device: wgpu::Device,
        queue: wgpu::Queue,
        adapter: &wgpu::AdapterInfo,
        path: KernelPath,
    ) -> Self {
        let info = BackendInfo {
            backend: backend_name(adapter.backend, path),
            device: adapter.name.clone(),
            driver: format!("{} {}", adapter.driver, adapter.driver_info)
                .trim()
                .to_string(),
            timestamps: device.features().contains(wgpu::Features::TIMESTAMP_QUERY),
        };
        Self {
            device,
            queue,
            api: adapter.backend,
            path,
            info,
            last_host_ns: Default::default(),
            faults: Default::default(),
        }
    }

    /// A lost device, or errors that reached the uncaptured handler.
    fn health(&self) -> Result<(), BackendError> {
        let lost = self.faults.lost.lock().ok().and_then(|l| l.clone());
        if let Some(why) = lost {
            return Err(BackendError::DeviceLost(why));
        }
        let errors = self
            .faults
            .uncaptured
            .lock()
            .map(|mut e| std::mem::take(&mut *e))
            .unwrap_or_default();
        if errors.is_empty() {
            Ok(())
        } else {
            Err(BackendError::Validation(errors))
        }
    }

    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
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

    /// Run `f` inside internal, validation and out-of-memory error scopes
    /// (on a device known to be lost, not at all).
    fn scoped<T>(&self, f: impl FnOnce() -> T) -> Result<T, BackendError> {
        self.health()?;
        let internal = self.device.push_error_scope(wgpu::ErrorFilter::Internal);
        let oom = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = f();
        let validation = pollster::block_on(validation.pop());
        let oom = pollster::block_on(oom.pop());
        let internal = pollster::block_on(internal.pop());
        match (validation, oom, internal) {
            (Some(e), _, _) => Err(BackendError::Validation(vec![e.to_string()])),
            (None, Some(e), _) => Err(BackendError::OutOfMemory {
                label: e.to_string(),
                bytes: 0,
            }),
            (None, None, Some(e)) => Err(BackendError::Api(e.to_string())),
            (None, None, None) => self.health().map(|()| value),
        }
    }

    /// Wait for all submitted work. The wait is also where wgpu notices a
    /// destroyed device and calls the lost callback, so check after it.
    fn wait(&self) -> Result<(), BackendError> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| BackendError::DeviceLost(e.to_string()))?;
        self.health()
    }

    fn read_raw(&self, source: &wgpu::Buffer, size: u64) -> Result<Vec<u8>, BackendError> {
        let staging = self.scoped(|| {
            let staging = self.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("ddgi readback"),
                size,
                usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let mut encoder = self.device.create_command_encoder(&Default::default());
            encoder.copy_buffer_to_buffer(source, 0, &staging, 0, size);
            self.queue.submit([encoder.finish()]);
            staging
        })?;
        let (sender, receiver) = std::sync::mpsc::channel();
        staging.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            let _ = sender.send(r);
        });
        self.wait()?;
        // The callback has run (or was dropped, on a lost device) by now:
        // never block on it.
        receiver
            .try_recv()
            .map_err(|e| BackendError::DeviceLost(format!("readback never mapped: {e}")))?
            .map_err(|e| BackendError::Api(format!("map for readback: {e}")))?;
        let bytes = staging
            .slice(..)
            .get_mapped_range()
            .map_err(|e| BackendError::Api(format!("mapped range: {e}")))?
            .to_vec();
        staging.unmap();
        Ok(bytes)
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

impl Backend for WgpuBackend {
    type Buffer = WgpuBuffer;
    type Kernel = WgpuKernel;

    fn info(&self) -> &BackendInfo {
        &self.info
    }

    fn create_buffer(
        &self,
        label: &str,
        size: u64,
        kind: BufferKind,
    ) -> Result<WgpuBuffer, BackendError> {
        let limits = self.device.limits();
        let limit = match kind {
            BufferKind::Storage => limits.max_storage_buffer_binding_size,
            BufferKind::Uniform => limits.max_uniform_buffer_binding_size,
        }
        .min(limits.max_buffer_size);
        check_buffer_size(label, size, limit)?;
        let usage = wgpu::BufferUsages::COPY_DST
            | wgpu::BufferUsages::COPY_SRC
            | match kind {
                BufferKind::Storage => wgpu::BufferUsages::STORAGE,
                BufferKind::Uniform => wgpu::BufferUsages::UNIFORM,
            };
        let buffer = self
            .scoped(|| {
                self.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(label),
                    size,
                    usage,
                    mapped_at_creation: false,
                })
            })
            .map_err(|e| match e {
                BackendError::OutOfMemory { .. } => BackendError::OutOfMemory {
                    label: label.to_string(),
                    bytes: size,
                },
                other => other,
            })?;
        Ok(WgpuBuffer {
            buffer,
            size,
            label: label.to_string(),
        })
    }

    fn write_buffer(&self, buffer: &WgpuBuffer, data: &[u8]) -> Result<(), BackendError> {
        check_write(&buffer.label, data.len(), buffer.size)?;
        self.scoped(|| self.queue.write_buffer(&buffer.buffer, 0, data))
    }

    fn read_buffer(&self, buffer: &WgpuBuffer) -> Result<Vec<u8>, BackendError> {
        self.read_raw(&buffer.buffer, buffer.size)
    }

    fn create_kernel(&self, kernel: &CompiledKernel) -> Result<WgpuKernel, BackendError> {
        let entries: Vec<_> = kernel
            .bindings
            .iter()
            .map(|b| wgpu::BindGroupLayoutEntry {
                binding: b.binding,
                visibility: wgpu::ShaderStages::COMPUTE,
                ty: wgpu::BindingType::Buffer {
                    ty: match b.kind {
                        BindingKind::Uniform => wgpu::BufferBindingType::Uniform,
                        BindingKind::StorageRead => {
                            wgpu::BufferBindingType::Storage { read_only: true }
                        }
                        BindingKind::StorageReadWrite => {
                            wgpu::BufferBindingType::Storage { read_only: false }
                        }
                    },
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

    fn last_host_ns(&self) -> Option<f64> {
        let bits = self.last_host_ns.load(std::sync::atomic::Ordering::Relaxed);
        (bits != 0).then(|| f64::from_bits(bits))
    }

    fn run(&self, passes: &[Pass<'_, Self>]) -> Result<Vec<Option<f64>>, BackendError> {
        let started = std::time::Instant::now();
        // A query set holds at most QUERY_SET_MAX_QUERIES timestamps: longer
        // runs go untimed rather than failing.
        let timed = self.info.timestamps
            && !passes.is_empty()
            && 2 * passes.len() as u64 <= u64::from(wgpu::QUERY_SET_MAX_QUERIES);
        let query_count = 2 * passes.len() as u32;
        let resolve_size = 8 * u64::from(query_count);
        let resolve = self.scoped(|| {
            let queries = timed.then(|| {
                self.device.create_query_set(&wgpu::QuerySetDescriptor {
                    label: Some("ddgi timestamps"),
                    ty: wgpu::QueryType::Timestamp,
                    count: query_count,
                })
            });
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
                        let [x, y, z] = pass.workgroups;
                        compute.dispatch_workgroups(x, y, z);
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
                        let [x, y, z] = pass.workgroups;
                        compute.dispatch_workgroups(x, y, z);
                    }
                }
            }
            let resolve = queries.as_ref().map(|query_set| {
                let resolve = self.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("ddgi timestamp resolve"),
                    size: resolve_size,
                    usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
                    mapped_at_creation: false,
                });
                encoder.resolve_query_set(query_set, 0..query_count, &resolve, 0);
                resolve
            });
            self.queue.submit([encoder.finish()]);
            let host_ns = started.elapsed().as_secs_f64() * 1e9;
            self.last_host_ns
                .store(host_ns.to_bits(), std::sync::atomic::Ordering::Relaxed);
            resolve
        })?;
        self.wait()?;
        let Some(resolve) = resolve else {
            return Ok(vec![None; passes.len()]);
        };
        let ticks: Vec<u64> = self
            .read_raw(&resolve, resolve_size)?
            .chunks_exact(8)
            .map(|c| u64::from_le_bytes(c.try_into().unwrap_or_default()))
            .collect();
        let period = f64::from(self.queue.get_timestamp_period());
        Ok(ticks
            .chunks_exact(2)
            .map(|t| Some(t[1].saturating_sub(t[0]) as f64 * period))
            .collect())
    }
}
