//! The bundle the browser harness replays: every case's calls on the
//! [`Backend`] trait (buffers, writes, kernels, dispatches, reads) as
//! recorded on a Rust backend, with the bytes each read returned there
//! (the expected output naga's path produced) and the tolerances its checks
//! stated. `bundle.json` holds the ops, `bundle.bin` every distinct byte
//! string once.

use crate::compare::Check;
use ddgi::backend::{Backend, BackendError, BackendInfo, BufferKind, Pass};
use ddgi::toolchain::{BindingKind, CompiledKernel};
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::collections::HashMap;
use std::hash::{Hash, Hasher};

/// One call on the backend, as the harness replays it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum Op {
    Buffer {
        id: u32,
        size: u64,
        uniform: bool,
    },
    /// Bytes of the bundle.
    Write {
        buffer: u32,
        blob: u32,
    },
    /// The bytes an earlier read of this case returned (a case that reads a
    /// map back and uploads it again): the harness writes its own read.
    WriteRead {
        buffer: u32,
        read: u32,
    },
    Kernel {
        id: u32,
        kernel: KernelOp,
    },
    /// `times` identical runs in a row, each one submission.
    Run {
        passes: Vec<PassOp>,
        times: u32,
    },
    /// `expected`: the blob the recording backend read.
    Read {
        buffer: u32,
        expected: u32,
    },
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct KernelOp {
    /// The kernel's stem, e.g. `blend/blend_irradiance`.
    pub name: String,
    /// Its composed WGSL under kernels/out/ (`blend/blend_irradiance.wgsl`).
    pub path: String,
    /// Set where the case compiled text other than that file's.
    pub source_blob: Option<u32>,
    pub entry: String,
    /// Override values, passed as pipeline constants.
    pub constants: Vec<(String, f64)>,
    /// (binding, "uniform" | "read" | "read_write"), group 0.
    pub bindings: Vec<(u32, String)>,
    /// As naga reflected it with the constants applied.
    pub workgroup: [u32; 3],
}

/// Consecutive identical dispatches are one `PassOp` with `repeat`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PassOp {
    pub kernel: u32,
    pub bindings: Vec<(u32, u32)>,
    pub groups: [u32; 3],
    /// The buffer whose first three words are the grid (an indirect
    /// dispatch); `groups` is then the most they may ask for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub indirect: Option<u32>,
    pub repeat: u32,
}

/// A check's tolerance as the recording run stated it (for a reader of the
/// bundle; Rust judges the browser's reads with the case's own code).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Expectation {
    pub what: String,
    pub ulp: u32,
    pub abs: f32,
    pub reason: String,
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct CaseOps {
    pub name: String,
    pub ops: Vec<Op>,
    pub checks: Vec<Expectation>,
}

#[derive(Default, Serialize, Deserialize)]
pub struct Manifest {
    /// Where the recording ran, e.g. `wgpu-vulkan-wgsl on llvmpipe`.
    pub recorded_on: String,
    pub cases: Vec<CaseOps>,
    /// (offset, length) in bundle.bin.
    pub blobs: Vec<(u64, u64)>,
}

/// The distinct byte strings of a bundle.
#[derive(Default)]
pub struct Blobs {
    pub bytes: Vec<u8>,
    index: HashMap<(u64, usize), u32>,
    pub spans: Vec<(u64, u64)>,
}

pub(crate) fn digest(data: &[u8]) -> (u64, usize) {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    data.hash(&mut h);
    (h.finish(), data.len())
}

impl Blobs {
    pub fn add(&mut self, data: &[u8]) -> u32 {
        let key = digest(data);
        if let Some(&i) = self.index.get(&key) {
            let (at, len) = self.spans[i as usize];
            if &self.bytes[at as usize..(at + len) as usize] == data {
                return i;
            }
        }
        let i = self.spans.len() as u32;
        self.spans
            .push((self.bytes.len() as u64, data.len() as u64));
        self.bytes.extend_from_slice(data);
        // Keep every blob 4-byte aligned (WebGPU writes whole words).
        self.bytes.resize(self.bytes.len().next_multiple_of(4), 0);
        self.index.insert(key, i);
        i
    }
}

pub(crate) fn binding_kind(kind: BindingKind) -> &'static str {
    match kind {
        BindingKind::Uniform => "uniform",
        BindingKind::StorageRead => "read",
        BindingKind::StorageReadWrite => "read_write",
    }
}

/// The kernel as the harness builds it; `wgsl` is looked up in kernels/out.
pub(crate) fn kernel_op(kernel: &CompiledKernel, blobs: &mut Blobs) -> KernelOp {
    let stem = kernel.id.stem();
    let path = format!("{stem}.wgsl");
    let file = crate::webgpu::repo_root()
        .join(ddgi::toolchain::snapshot::SNAPSHOT_DIR)
        .join(&path);
    let checked_in = std::fs::read_to_string(file).is_ok_and(|text| text == kernel.wgsl);
    KernelOp {
        name: stem.to_string(),
        path,
        source_blob: (!checked_in).then(|| blobs.add(kernel.wgsl.as_bytes())),
        entry: kernel.id.entry.to_string(),
        constants: kernel.constants.clone(),
        bindings: kernel
            .bindings
            .iter()
            .map(|b| (b.binding, binding_kind(b.kind).to_string()))
            .collect(),
        workgroup: kernel.workgroup_size,
    }
}

/// Dispatches of one run, identical neighbours merged.
pub(crate) fn pass_ops(
    passes: impl Iterator<Item = (u32, Vec<(u32, u32)>, [u32; 3], Option<u32>)>,
) -> Vec<PassOp> {
    let mut out: Vec<PassOp> = Vec::new();
    for (kernel, bindings, groups, indirect) in passes {
        match out.last_mut() {
            Some(p)
                if p.kernel == kernel
                    && p.bindings == bindings
                    && p.groups == groups
                    && p.indirect == indirect =>
            {
                p.repeat += 1
            }
            _ => out.push(PassOp {
                kernel,
                bindings,
                groups,
                indirect,
                repeat: 1,
            }),
        }
    }
    out
}

/// Appends `op`, merging a run identical to the previous one.
pub(crate) fn push_op(ops: &mut Vec<Op>, op: Op) {
    if let (
        Op::Run { passes, times },
        Some(Op::Run {
            passes: last,
            times: n,
        }),
    ) = (&op, ops.last_mut())
    {
        if passes == last {
            *n += times;
            return;
        }
    }
    ops.push(op);
}

/// A backend that forwards every call to `inner` and records it.
pub struct Recorder<'a, B: Backend> {
    inner: &'a B,
    log: RefCell<Log>,
}

struct Log {
    ops: Vec<Op>,
    blobs: Blobs,
    next: u32,
    /// Digest of each read of this case -> its index, to spot uploads of it.
    reads: HashMap<(u64, usize), u32>,
    read_count: u32,
}

impl<'a, B: Backend> Recorder<'a, B> {
    pub fn new(inner: &'a B) -> Self {
        Self {
            inner,
            log: RefCell::new(Log {
                ops: Vec::new(),
                blobs: Blobs::default(),
                next: 0,
                reads: HashMap::new(),
                read_count: 0,
            }),
        }
    }

    /// The ops since the last call, as one case; reads restart at 0.
    pub fn take_case(&self, name: &str, checks: &[Check]) -> CaseOps {
        let mut log = self.log.borrow_mut();
        log.reads.clear();
        log.read_count = 0;
        CaseOps {
            name: name.to_string(),
            ops: std::mem::take(&mut log.ops),
            checks: checks
                .iter()
                .map(|c| Expectation {
                    what: c.what.clone(),
                    ulp: c.tolerance.ulp,
                    abs: c.tolerance.abs,
                    reason: c.tolerance.reason.to_string(),
                })
                .collect(),
        }
    }

    pub fn into_blobs(self) -> Blobs {
        self.log.into_inner().blobs
    }

    fn id(&self) -> u32 {
        let mut log = self.log.borrow_mut();
        log.next += 1;
        log.next
    }
}

impl<B: Backend> Backend for Recorder<'_, B> {
    type Buffer = (u32, B::Buffer);
    type Kernel = (u32, B::Kernel);

    fn info(&self) -> &BackendInfo {
        self.inner.info()
    }

    fn create_buffer(
        &self,
        label: &str,
        size: u64,
        kind: BufferKind,
    ) -> Result<Self::Buffer, BackendError> {
        let buffer = self.inner.create_buffer(label, size, kind)?;
        let id = self.id();
        let uniform = kind == BufferKind::Uniform;
        self.log
            .borrow_mut()
            .ops
            .push(Op::Buffer { id, size, uniform });
        Ok((id, buffer))
    }

    fn write_buffer(&self, buffer: &Self::Buffer, data: &[u8]) -> Result<(), BackendError> {
        self.inner.write_buffer(&buffer.1, data)?;
        let mut log = self.log.borrow_mut();
        // All-zero data is taken as written, not as a read that happened
        // to be zero.
        let from_read = data
            .iter()
            .any(|&b| b != 0)
            .then(|| log.reads.get(&digest(data)).copied())
            .flatten();
        let op = match from_read {
            Some(read) => Op::WriteRead {
                buffer: buffer.0,
                read,
            },
            None => Op::Write {
                buffer: buffer.0,
                blob: log.blobs.add(data),
            },
        };
        log.ops.push(op);
        Ok(())
    }

    fn read_buffer(&self, buffer: &Self::Buffer) -> Result<Vec<u8>, BackendError> {
        let bytes = self.inner.read_buffer(&buffer.1)?;
        let mut log = self.log.borrow_mut();
        let expected = log.blobs.add(&bytes);
        let read = log.read_count;
        log.read_count += 1;
        log.reads.insert(digest(&bytes), read);
        log.ops.push(Op::Read {
            buffer: buffer.0,
            expected,
        });
        Ok(bytes)
    }

    fn create_kernel(&self, kernel: &CompiledKernel) -> Result<Self::Kernel, BackendError> {
        let inner = self.inner.create_kernel(kernel)?;
        let id = self.id();
        let mut log = self.log.borrow_mut();
        let op = kernel_op(kernel, &mut log.blobs);
        log.ops.push(Op::Kernel { id, kernel: op });
        Ok((id, inner))
    }

    fn run(&self, passes: &[Pass<'_, Self>]) -> Result<Vec<Option<f64>>, BackendError> {
        let inner: Vec<Pass<'_, B>> = passes
            .iter()
            .map(|p| Pass {
                kernel: &p.kernel.1,
                bindings: p.bindings.iter().map(|(b, buf)| (*b, &buf.1)).collect(),
                workgroups: p.workgroups,
                indirect: p.indirect.map(|buf| &buf.1),
            })
            .collect();
        let times = self.inner.run(&inner)?;
        let ops = pass_ops(passes.iter().map(|p| {
            let bindings = p.bindings.iter().map(|(b, buf)| (*b, buf.0)).collect();
            (
                p.kernel.0,
                bindings,
                p.workgroups,
                p.indirect.map(|buf| buf.0),
            )
        }));
        push_op(
            &mut self.log.borrow_mut().ops,
            Op::Run {
                passes: ops,
                times: 1,
            },
        );
        Ok(times)
    }
}
