//! Buffer creation (gpu-allocator memory), upload and readback through
//! staging buffers, and freeing.

use crate::conversions::{api, poisoned};
use crate::submit::global_barrier;
use crate::{AshBackend, AshBuffer};
use ash::vk;
use ddgi::backend::{check_buffer_size, check_write, BackendError, BufferKind};
use gpu_allocator::vulkan::{AllocationCreateDesc, AllocationScheme};
use gpu_allocator::MemoryLocation;
use std::sync::Mutex;

impl AshBackend {
    /// [`ddgi::backend::Backend::create_buffer`].
    pub(crate) fn new_buffer(
        &self,
        label: &str,
        size: u64,
        kind: BufferKind,
    ) -> Result<AshBuffer, BackendError> {
        let limits = &self.context.properties.limits;
        let (limit, usage) = match kind {
            BufferKind::Storage => (
                limits.max_storage_buffer_range,
                // A storage buffer may hold an indirect dispatch's grid.
                vk::BufferUsageFlags::STORAGE_BUFFER | vk::BufferUsageFlags::INDIRECT_BUFFER,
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

    /// [`ddgi::backend::Backend::write_buffer`].
    pub(crate) fn upload(&self, buffer: &AshBuffer, data: &[u8]) -> Result<(), BackendError> {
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

    /// [`ddgi::backend::Backend::read_buffer`].
    pub(crate) fn download(&self, buffer: &AshBuffer) -> Result<Vec<u8>, BackendError> {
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
