//! Instance, adapter and device opening, and what wgpu reports about the
//! device outside the calls themselves: error scopes, uncaptured errors and
//! device loss, all as [`BackendError`]s.

use crate::conversions::{api_name, backend_name};
use crate::{KernelPath, WgpuBackend};
use ddgi::backend::{BackendError, BackendInfo};
use std::sync::{Arc, Mutex};

/// What wgpu reports outside the calls themselves. On a lost device wgpu
/// drops every error and only calls the device-lost callback; an error
/// outside any error scope goes to the uncaptured-error handler, whose
/// default panics. [`WgpuBackend::new`] routes both here, and every call
/// checks them: a loss is [`BackendError::DeviceLost`] from then on.
#[derive(Default)]
pub(crate) struct Faults {
    lost: Mutex<Option<String>>,
    uncaptured: Mutex<Vec<String>>,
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
    pub(crate) fn health(&self) -> Result<(), BackendError> {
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

    /// Run `f` inside internal, validation and out-of-memory error scopes
    /// (on a device known to be lost, not at all).
    pub(crate) fn scoped<T>(&self, f: impl FnOnce() -> T) -> Result<T, BackendError> {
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
}
