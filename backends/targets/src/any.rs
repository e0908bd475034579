//! [`AnyBackend`]: one [`Backend`] over whichever backend a target opened.
//!
//! Buffers and kernels carry the variant that made them; handing one
//! backend's buffer to another is refused with [`BackendError::Api`]
//! rather than reinterpreted.

use ddgi::backend::{Backend, BackendError, BackendInfo, BufferKind, Pass};
use ddgi::toolchain::CompiledKernel;
use ddgi_ash::{AshBackend, AshBuffer, AshKernel};
use ddgi_wgpu::{WgpuBackend, WgpuBuffer, WgpuKernel};

/// The backend a [`crate::Target`] opened.
pub enum AnyBackend {
    Wgpu(WgpuBackend),
    Ash(AshBackend),
}

/// A buffer of an [`AnyBackend`].
pub enum AnyBuffer {
    Wgpu(WgpuBuffer),
    Ash(AshBuffer),
}

/// A kernel of an [`AnyBackend`].
pub enum AnyKernel {
    Wgpu(WgpuKernel),
    Ash(AshKernel),
}

fn mixed(what: &str) -> BackendError {
    BackendError::Api(format!("{what} belongs to another backend"))
}

/// `passes` with each kernel and buffer unwrapped to backend `B`'s own.
fn unwrap_passes<'a, B: Backend>(
    passes: &[Pass<'a, AnyBackend>],
    kernel: impl Fn(&'a AnyKernel) -> Option<&'a B::Kernel>,
    buffer: impl Fn(&'a AnyBuffer) -> Option<&'a B::Buffer>,
) -> Result<Vec<Pass<'a, B>>, BackendError> {
    passes
        .iter()
        .map(|pass| {
            let bindings = pass
                .bindings
                .iter()
                .map(|&(slot, b)| {
                    buffer(b)
                        .map(|b| (slot, b))
                        .ok_or_else(|| mixed("a buffer"))
                })
                .collect::<Result<_, _>>()?;
            let indirect = pass
                .indirect
                .map(|b| buffer(b).ok_or_else(|| mixed("a buffer")))
                .transpose()?;
            Ok(Pass {
                kernel: kernel(pass.kernel).ok_or_else(|| mixed("a kernel"))?,
                bindings,
                workgroups: pass.workgroups,
                indirect,
            })
        })
        .collect()
}

impl AnyBackend {
    /// The wgpu backend inside, if it is one.
    pub fn as_wgpu(&self) -> Option<&WgpuBackend> {
        match self {
            Self::Wgpu(b) => Some(b),
            Self::Ash(_) => None,
        }
    }

    /// The ash backend inside, if it is one.
    pub fn as_ash(&self) -> Option<&AshBackend> {
        match self {
            Self::Ash(b) => Some(b),
            Self::Wgpu(_) => None,
        }
    }
}

impl Backend for AnyBackend {
    type Buffer = AnyBuffer;
    type Kernel = AnyKernel;

    fn info(&self) -> &BackendInfo {
        match self {
            Self::Wgpu(b) => b.info(),
            Self::Ash(b) => b.info(),
        }
    }

    fn create_buffer(
        &self,
        label: &str,
        size: u64,
        kind: BufferKind,
    ) -> Result<AnyBuffer, BackendError> {
        Ok(match self {
            Self::Wgpu(b) => AnyBuffer::Wgpu(b.create_buffer(label, size, kind)?),
            Self::Ash(b) => AnyBuffer::Ash(b.create_buffer(label, size, kind)?),
        })
    }

    fn write_buffer(&self, buffer: &AnyBuffer, data: &[u8]) -> Result<(), BackendError> {
        match (self, buffer) {
            (Self::Wgpu(b), AnyBuffer::Wgpu(buf)) => b.write_buffer(buf, data),
            (Self::Ash(b), AnyBuffer::Ash(buf)) => b.write_buffer(buf, data),
            _ => Err(mixed("the buffer")),
        }
    }

    fn read_buffer(&self, buffer: &AnyBuffer) -> Result<Vec<u8>, BackendError> {
        match (self, buffer) {
            (Self::Wgpu(b), AnyBuffer::Wgpu(buf)) => b.read_buffer(buf),
            (Self::Ash(b), AnyBuffer::Ash(buf)) => b.read_buffer(buf),
            _ => Err(mixed("the buffer")),
        }
    }

    fn create_kernel(&self, kernel: &CompiledKernel) -> Result<AnyKernel, BackendError> {
        Ok(match self {
            Self::Wgpu(b) => AnyKernel::Wgpu(b.create_kernel(kernel)?),
            Self::Ash(b) => AnyKernel::Ash(b.create_kernel(kernel)?),
        })
    }

    fn run(&self, passes: &[Pass<'_, Self>]) -> Result<Vec<Option<f64>>, BackendError> {
        match self {
            Self::Wgpu(b) => {
                let passes = unwrap_passes::<WgpuBackend>(
                    passes,
                    |k| match k {
                        AnyKernel::Wgpu(k) => Some(k),
                        AnyKernel::Ash(_) => None,
                    },
                    |buf| match buf {
                        AnyBuffer::Wgpu(buf) => Some(buf),
                        AnyBuffer::Ash(_) => None,
                    },
                )?;
                b.run(&passes)
            }
            Self::Ash(b) => {
                let passes = unwrap_passes::<AshBackend>(
                    passes,
                    |k| match k {
                        AnyKernel::Ash(k) => Some(k),
                        AnyKernel::Wgpu(_) => None,
                    },
                    |buf| match buf {
                        AnyBuffer::Ash(buf) => Some(buf),
                        AnyBuffer::Wgpu(_) => None,
                    },
                )?;
                b.run(&passes)
            }
        }
    }

    fn last_host_ns(&self) -> Option<f64> {
        match self {
            Self::Wgpu(b) => b.last_host_ns(),
            Self::Ash(b) => b.last_host_ns(),
        }
    }
}
