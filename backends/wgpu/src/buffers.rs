//! Buffer creation, upload and readback.

use crate::{WgpuBackend, WgpuBuffer};
use ddgi::backend::{check_buffer_size, check_write, BackendError, BufferKind};

impl WgpuBackend {
    /// [`ddgi::backend::Backend::create_buffer`].
    pub(crate) fn new_buffer(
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
                // A storage buffer may hold an indirect dispatch's grid.
                BufferKind::Storage => wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::INDIRECT,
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

    /// [`ddgi::backend::Backend::write_buffer`].
    pub(crate) fn upload(&self, buffer: &WgpuBuffer, data: &[u8]) -> Result<(), BackendError> {
        check_write(&buffer.label, data.len(), buffer.size)?;
        self.scoped(|| self.queue.write_buffer(&buffer.buffer, 0, data))
    }

    pub(crate) fn read_raw(
        &self,
        source: &wgpu::Buffer,
        size: u64,
    ) -> Result<Vec<u8>, BackendError> {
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
}
