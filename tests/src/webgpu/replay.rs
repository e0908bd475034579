//! The browser's results as a [`Backend`]: a case runs again, call for call
//! as it was recorded, and each read returns what WebGPU read in Chromium,
//! so the case's own checks judge the browser. A call that differs from the
//! recording (other data uploaded, another dispatch) ends the case with an
//! error naming the op: the browser did not run what the case now asks.

use super::bundle::{kernel_op, pass_ops, Blobs, CaseOps, Op};
use super::BrowserCase;
use ddgi::backend::{Backend, BackendError, BackendInfo, BufferKind, Pass};
use ddgi::toolchain::CompiledKernel;
use std::cell::RefCell;

pub struct Replay<'a> {
    info: BackendInfo,
    ops: &'a CaseOps,
    result: &'a BrowserCase,
    /// The recording's blobs: literal writes are checked against them.
    blob: &'a dyn Fn(u32) -> &'a [u8],
    cursor: RefCell<Cursor>,
}

#[derive(Default)]
struct Cursor {
    op: usize,
    /// Runs of the current `Run` op already replayed.
    times: u32,
    reads: usize,
}

impl<'a> Replay<'a> {
    pub fn new(
        info: BackendInfo,
        ops: &'a CaseOps,
        result: &'a BrowserCase,
        blob: &'a dyn Fn(u32) -> &'a [u8],
    ) -> Self {
        Self {
            info,
            ops,
            result,
            blob,
            cursor: RefCell::new(Cursor::default()),
        }
    }

    /// Whether every recorded op was replayed, and the browser's error after
    /// the last op (one the harness found when it closed the case).
    pub fn finish(&self) -> Result<(), String> {
        let cursor = self.cursor.borrow();
        if cursor.op < self.ops.ops.len() {
            return Err(format!(
                "webgpu replay: the case stopped at op {} of {} recorded",
                cursor.op,
                self.ops.ops.len()
            ));
        }
        match &self.result.error {
            Some(e) => Err(format!("browser: {}", e.message)),
            None => Ok(()),
        }
    }

    /// The recorded op this call must match, after the browser's error if
    /// it stopped there.
    fn expect(&self, call: &str) -> Result<(usize, &'a Op), BackendError> {
        let index = self.cursor.borrow().op;
        if let Some(e) = self.result.error.as_ref().filter(|e| e.op == index) {
            return Err(if e.message.starts_with("Tint rejected") {
                BackendError::Kernel {
                    kernel: call.to_string(),
                    message: e.message.clone(),
                }
            } else {
                BackendError::Validation(vec![format!("browser: {}", e.message)])
            });
        }
        let op = self
            .ops
            .ops
            .get(index)
            .ok_or_else(|| diverged(index, call, "nothing (the recording ended)"))?;
        Ok((index, op))
    }

    fn advance(&self) {
        let mut c = self.cursor.borrow_mut();
        c.op += 1;
        c.times = 0;
    }
}

fn diverged(index: usize, call: &str, recorded: &str) -> BackendError {
    BackendError::Api(format!(
        "webgpu replay diverged at op {index}: the case calls {call}, the recording has {recorded}"
    ))
}

fn describe(op: &Op) -> String {
    let text = format!("{op:?}");
    text.chars().take(120).collect()
}

impl Backend for Replay<'_> {
    type Buffer = u32;
    type Kernel = u32;

    fn info(&self) -> &BackendInfo {
        &self.info
    }

    fn create_buffer(&self, label: &str, size: u64, kind: BufferKind) -> Result<u32, BackendError> {
        let call = format!("create_buffer({label}, {size})");
        let (index, op) = self.expect(&call)?;
        match op {
            Op::Buffer {
                id,
                size: s,
                uniform,
            } if *s == size && *uniform == (kind == BufferKind::Uniform) => {
                self.advance();
                Ok(*id)
            }
            other => Err(diverged(index, &call, &describe(other))),
        }
    }

    fn write_buffer(&self, buffer: &u32, data: &[u8]) -> Result<(), BackendError> {
        let call = format!("write_buffer({buffer}, {} bytes)", data.len());
        let (index, op) = self.expect(&call)?;
        let same = match op {
            Op::Write { buffer: b, blob } => b == buffer && (self.blob)(*blob) == data,
            Op::WriteRead { buffer: b, read } => {
                b == buffer
                    && self
                        .result
                        .reads
                        .get(*read as usize)
                        .is_some_and(|r| r.as_slice() == data)
            }
            _ => false,
        };
        if !same {
            return Err(diverged(index, &call, &describe(op)));
        }
        self.advance();
        Ok(())
    }

    fn read_buffer(&self, buffer: &u32) -> Result<Vec<u8>, BackendError> {
        let call = format!("read_buffer({buffer})");
        let (index, op) = self.expect(&call)?;
        match op {
            Op::Read { buffer: b, .. } if b == buffer => {
                let k = self.cursor.borrow().reads;
                let bytes = self.result.reads.get(k).cloned().ok_or_else(|| {
                    BackendError::Api(format!("browser returned no read {k} (op {index})"))
                })?;
                self.advance();
                self.cursor.borrow_mut().reads += 1;
                Ok(bytes)
            }
            other => Err(diverged(index, &call, &describe(other))),
        }
    }

    fn create_kernel(&self, kernel: &CompiledKernel) -> Result<u32, BackendError> {
        let call = format!("create_kernel({})", kernel.id);
        let (index, op) = self.expect(&call)?;
        let now = kernel_op(kernel, &mut Blobs::default());
        match op {
            Op::Kernel { id, kernel: k }
                if k.name == now.name
                    && k.entry == now.entry
                    && k.constants == now.constants
                    && k.bindings == now.bindings
                    && k.source_blob.is_some() == now.source_blob.is_some() =>
            {
                self.advance();
                Ok(*id)
            }
            other => Err(diverged(index, &call, &describe(other))),
        }
    }

    fn run(&self, passes: &[Pass<'_, Self>]) -> Result<Vec<Option<f64>>, BackendError> {
        let call = format!("run({} passes)", passes.len());
        let (index, op) = self.expect(&call)?;
        let now = pass_ops(passes.iter().map(|p| {
            let bindings = p.bindings.iter().map(|(b, buf)| (*b, **buf)).collect();
            (*p.kernel, bindings, p.workgroups, p.indirect.copied())
        }));
        match op {
            Op::Run {
                passes: recorded,
                times,
            } if *recorded == now => {
                let done = {
                    let mut c = self.cursor.borrow_mut();
                    c.times += 1;
                    c.times == *times
                };
                if done {
                    self.advance();
                }
                Ok(vec![None; passes.len()])
            }
            other => Err(diverged(index, &call, &describe(other))),
        }
    }
}
