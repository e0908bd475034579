//! The conformance cases. Each file registers its own with `cases!` (name,
//! what it runs, expected failures, body); `files!` below lists the files
//! once. File names follow the one-name rule (kernels/README.md); physics,
//! dynamic and cascades test the whole volume rather than one kernel.

use crate::compare::Check;
use crate::targets::Target;
use ddgi::backend::{groups_1d, Backend, BackendInfo, BufferKind, Pass};
use ddgi::kernels::KernelId;
use serde::Serialize;

/// What a case runs: one kernel through [`Gpu`], or a whole `ProbeVolume`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Subject {
    Kernel(KernelId),
    /// The volume's methods the case drives, e.g. `ProbeVolume::update`.
    Volume(&'static str),
}

impl std::fmt::Display for Subject {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Subject::Kernel(id) => id.fmt(f),
            Subject::Volume(what) => f.write_str(what),
        }
    }
}

/// A failure a case is known to have somewhere, declared at the case: its
/// trial passes while the case fails there as described, and fails once it
/// passes. An unset matcher matches anything.
#[derive(Clone, Copy, Debug)]
pub struct ExpectedFailure {
    /// A row's name: a [`Target::name`] or [`crate::webgpu::ROW`].
    pub backend: Option<&'static str>,
    /// A substring of the device or driver name (`llvmpipe`, `Mesa 22`).
    pub driver: Option<&'static str>,
    /// A substring of the failure text.
    pub message: Option<&'static str>,
    pub reason: &'static str,
}

impl ExpectedFailure {
    pub const fn because(reason: &'static str) -> Self {
        Self {
            backend: None,
            driver: None,
            message: None,
            reason,
        }
    }
    pub const fn on(self, target: Target) -> Self {
        self.on_row(target.name())
    }
    /// A row by name, for the browser's ([`crate::webgpu::ROW`]).
    pub const fn on_row(self, backend: &'static str) -> Self {
        Self {
            backend: Some(backend),
            ..self
        }
    }
    pub const fn driver(self, driver: &'static str) -> Self {
        Self {
            driver: Some(driver),
            ..self
        }
    }
    pub const fn message(self, message: &'static str) -> Self {
        Self {
            message: Some(message),
            ..self
        }
    }

    /// Whether it covers runs on this row (a [`Target::name`] or
    /// [`crate::webgpu::ROW`]) and device (`device` holds the device and
    /// driver names).
    pub fn applies(&self, backend: &str, device: &str) -> bool {
        self.backend.is_none_or(|b| b == backend) && self.driver.is_none_or(|d| device.contains(d))
    }

    /// The declaration that covers this outcome of `case` on a row, if
    /// one does: `Ok(None)` passed as expected, `Ok(Some(reason))` failed
    /// as declared, `Err` a failure nobody declared or a stale declaration.
    pub fn judge(
        case: &Case,
        backend: &str,
        device: &str,
        outcome: Result<(), String>,
    ) -> Result<Option<&'static str>, String> {
        let mut applying = case
            .expected_failures
            .iter()
            .filter(|x| x.applies(backend, device))
            .peekable();
        match outcome {
            Ok(()) => match applying.next() {
                None => Ok(None),
                Some(x) => Err(format!(
                    "unexpected pass (declared failing: {}): remove the expectation from the case",
                    x.reason
                )),
            },
            Err(e) if applying.peek().is_none() => Err(e),
            Err(e) => match applying.find(|x| x.explains(&e)) {
                Some(x) => Ok(Some(x.reason)),
                None => Err(e),
            },
        }
    }

    /// Whether a failure's text is the one declared.
    pub fn explains(&self, failure: &str) -> bool {
        self.message.is_none_or(|m| failure.contains(m))
    }
}

/// One conformance case, as its file registers it.
#[derive(Debug)]
pub struct Case {
    pub name: &'static str,
    pub subject: Subject,
    pub expected_failures: &'static [ExpectedFailure],
}

type Outcome = Result<(Vec<Check>, Vec<u32>), String>;

/// Registers a file's cases: `name: kernel(id) => |gpu| body;` (body gets
/// `&mut Gpu` on that kernel and returns its checks) or `name: volume("what")
/// => |backend| body;` (body returns checks and output words), each optionally
/// with `expect [ExpectedFailure::because(..).on(..), ..]` before `=>`.
/// Yields the file's `CASES` and its `run`.
macro_rules! cases {
    ($(
        $name:ident: $kind:ident($subject:expr)
        $(expect [$($expected:expr),* $(,)?])?
        => |$arg:ident| $body:expr;
    )*) => {
        pub const CASES: &[$crate::cases::Case] = &[$($crate::cases::Case {
            name: stringify!($name),
            subject: cases!(@subject $kind $subject),
            expected_failures: &[$($($expected),*)?],
        }),*];

        /// Runs the case of this file named `name`, if there is one.
        pub(crate) fn run<B: ddgi::backend::Backend>(
            name: &str,
            backend: &B,
        ) -> Option<$crate::cases::Outcome> {
            match name {
                $(stringify!($name) => Some(cases!(@run $kind backend $subject, |$arg| $body)),)*
                _ => None,
            }
        }
    };
    (@subject kernel $id:expr) => { $crate::cases::Subject::Kernel($id) };
    (@subject volume $what:expr) => { $crate::cases::Subject::Volume($what) };
    (@run kernel $backend:ident $id:expr, |$arg:ident| $body:expr) => {
        (|| {
            let mut gpu = $crate::cases::Gpu::new($backend, $id)?;
            let $arg = &mut gpu;
            let checks = $body?;
            Ok((checks, std::mem::take(&mut gpu.output_bits)))
        })()
    };
    (@run volume $backend:ident $what:expr, |$arg:ident| $body:expr) => {{
        let $arg = $backend;
        $body
    }};
}

/// Every case file, once: the order is the order of the suite.
macro_rules! files {
    ($($file:ident),* $(,)?) => {
        $(mod $file;)*

        /// Every case, file by file.
        pub fn all() -> Vec<&'static Case> {
            [$($file::CASES),*].into_iter().flatten().collect()
        }

        fn run_named<B: Backend>(name: &str, backend: &B) -> Outcome {
            $(if let Some(outcome) = $file::run(name, backend) {
                return outcome;
            })*
            Err(format!("{name}: no such case"))
        }
    };
}

files![
    octahedral, sfib, encode, bvh, trace, blend, gather, camera, physics, probes, dynamic,
    cascades, budget,
];

impl Case {
    pub fn run<B: Backend>(&self, backend: &B) -> Result<CaseReport, String> {
        let (checks, output_bits) = run_named(self.name, backend)?;
        let BackendInfo {
            backend, device, ..
        } = backend.info().clone();
        Ok(CaseReport {
            case: self.name,
            kernel: self.subject.to_string(),
            backend,
            device,
            checks,
            output_bits,
        })
    }
}

/// What one case found on one backend.
#[derive(Clone, Debug, Serialize)]
pub struct CaseReport {
    pub case: &'static str,
    pub kernel: String,
    pub backend: String,
    pub device: String,
    pub checks: Vec<Check>,
    /// Every output word the GPU wrote, for bit-identity across backends.
    #[serde(skip)]
    pub output_bits: Vec<u32>,
}

impl CaseReport {
    pub fn passed(&self) -> bool {
        !self.checks.is_empty() && self.checks.iter().all(Check::passed)
    }

    /// One line per failed check.
    pub fn failures(&self) -> String {
        self.checks
            .iter()
            .filter(|c| !c.passed())
            .map(|c| {
                format!(
                    "{}: {} of {} outside {} ulp / {:e} abs ({}); worst {}",
                    c.what,
                    c.failures,
                    c.count,
                    c.tolerance.ulp,
                    c.tolerance.abs,
                    c.tolerance.reason,
                    c.worst.as_deref().unwrap_or("-")
                )
            })
            .collect::<Vec<_>>()
            .join("\n")
    }
}

/// One kernel on one backend, run as often as a case needs.
pub(crate) struct Gpu<'b, B: Backend> {
    backend: &'b B,
    compiled: ddgi::CompiledKernel,
    kernel: B::Kernel,
    output_bits: Vec<u32>,
}

/// A buffer of a run: `Input` is uploaded, `Output(bytes)` read back,
/// `InOut` both (a map a kernel updates in place).
pub(crate) enum Io {
    Input(BufferKind, Vec<u8>),
    Output(usize),
    InOut(Vec<u8>),
}

impl<'b, B: Backend> Gpu<'b, B> {
    fn new(backend: &'b B, id: KernelId) -> Result<Self, String> {
        let compiled = ddgi::compile(id, &[]).map_err(|e| e.to_string())?;
        let kernel = backend
            .create_kernel(&compiled)
            .map_err(|e| e.to_string())?;
        Ok(Self {
            backend,
            compiled,
            kernel,
            output_bits: Vec::new(),
        })
    }

    /// Rebuild the kernel with these override values.
    pub fn recompile(&mut self, overrides: &[(&str, f64)]) -> Result<(), String> {
        self.compiled = ddgi::compile(self.compiled.id, overrides).map_err(|e| e.to_string())?;
        self.kernel = self
            .backend
            .create_kernel(&self.compiled)
            .map_err(|e| e.to_string())?;
        Ok(())
    }

    /// Bind `io[i]` at binding `io[i].0`, run `threads` threads, and return
    /// the outputs' words in order.
    pub fn run(&mut self, io: &[(u32, Io)], threads: u32) -> Result<Vec<Vec<u32>>, String> {
        let groups = groups_1d(threads, &self.compiled);
        self.run_groups(io, groups, 1)
    }

    /// As `run`, with an explicit grid, dispatched `repeats` times in one
    /// submission (each pass sees the previous one's writes).
    pub fn run_groups(
        &mut self,
        io: &[(u32, Io)],
        groups: [u32; 3],
        repeats: usize,
    ) -> Result<Vec<Vec<u32>>, String> {
        let e = |e: ddgi::BackendError| e.to_string();
        let mut buffers = Vec::new();
        for (binding, item) in io {
            let (kind, size) = match item {
                Io::Input(kind, data) => (*kind, data.len()),
                Io::Output(bytes) => (BufferKind::Storage, *bytes),
                Io::InOut(data) => (BufferKind::Storage, data.len()),
            };
            let label = format!("{} binding {binding}", self.compiled.id);
            let buffer = self
                .backend
                .create_buffer(&label, size as u64, kind)
                .map_err(e)?;
            if let Io::Input(_, data) | Io::InOut(data) = item {
                self.backend.write_buffer(&buffer, data).map_err(e)?;
            }
            buffers.push((*binding, buffer));
        }
        let passes: Vec<_> = (0..repeats)
            .map(|_| Pass {
                kernel: &self.kernel,
                bindings: buffers.iter().map(|(b, buf)| (*b, buf)).collect(),
                workgroups: groups,
                indirect: None,
            })
            .collect();
        self.backend.run(&passes).map_err(e)?;
        let mut outputs = Vec::new();
        for ((_, item), (_, buffer)) in io.iter().zip(&buffers) {
            if let Io::Output(_) | Io::InOut(_) = item {
                let bytes = self.backend.read_buffer(buffer).map_err(e)?;
                let words: Vec<u32> = bytemuck_words(&bytes);
                self.output_bits.extend_from_slice(&words);
                outputs.push(words);
            }
        }
        Ok(outputs)
    }
}

fn bytemuck_words(bytes: &[u8]) -> Vec<u32> {
    bytes
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect()
}

pub(crate) fn f32_bytes(values: &[f32]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

pub(crate) fn u32_bytes(values: &[u32]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

pub(crate) fn as_f32(words: &[u32]) -> Vec<f32> {
    words.iter().map(|w| f32::from_bits(*w)).collect()
}

/// A small deterministic generator: cases must give the same inputs on
/// every run and machine.
pub(crate) struct Lcg(u64);

impl Lcg {
    pub fn new(seed: u64) -> Self {
        Self(
            seed.wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407),
        )
    }

    pub fn next_u32(&mut self) -> u32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 33) as u32
    }

    /// Uniform in [-1, 1).
    pub fn next_signed(&mut self) -> f32 {
        (self.next_u32() >> 7) as f32 * 2f32.powi(-23) - 1.0
    }
}
