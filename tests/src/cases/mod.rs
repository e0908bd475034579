//! One conformance case per kernel, in files named after the kernel's
//! lib module (kernels/lib/X.wgsl, src/reference/X.rs, cases/X.rs).

mod blend;
mod bvh;
mod camera;
mod cascades;
pub mod dynamic;
mod encode;
mod gather;
mod octahedral;
mod physics;
mod probes;
mod sfib;
mod trace;

use crate::compare::Check;
use ddgi::backend::{groups_1d, Backend, BackendInfo, BufferKind, Pass};
use ddgi::kernels::{self, KernelId};
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CaseId {
    OctahedralEncode,
    OctahedralDecode,
    OctahedralTexelDirection,
    SfibProbeRays,
    EncodeF32,
    EncodeF16,
    EncodeR11G11B10F,
    EncodeRgb9e5,
    BvhClosestHit,
    BvhAnyHit,
    TraceProbeRays,
    BlendIrradiance,
    BlendDistance,
    Gather,
    Camera,
    PhysicsSkyOnly,
    PhysicsFurnace,
    PhysicsClosedBox,
    ProbesRelocate,
    ProbesClassify,
    ProbesLeaveWall,
    ProbesInactiveInWall,
    DynamicMovingInstance,
    DynamicLightOff,
    CascadesScroll,
    CascadesSeam,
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

impl CaseId {
    pub const ALL: [CaseId; 26] = [
        Self::OctahedralEncode,
        Self::OctahedralDecode,
        Self::OctahedralTexelDirection,
        Self::SfibProbeRays,
        Self::EncodeF32,
        Self::EncodeF16,
        Self::EncodeR11G11B10F,
        Self::EncodeRgb9e5,
        Self::BvhClosestHit,
        Self::BvhAnyHit,
        Self::TraceProbeRays,
        Self::BlendIrradiance,
        Self::BlendDistance,
        Self::Gather,
        Self::Camera,
        Self::PhysicsSkyOnly,
        Self::PhysicsFurnace,
        Self::PhysicsClosedBox,
        Self::ProbesRelocate,
        Self::ProbesClassify,
        Self::ProbesLeaveWall,
        Self::ProbesInactiveInWall,
        Self::DynamicMovingInstance,
        Self::DynamicLightOff,
        Self::CascadesScroll,
        Self::CascadesSeam,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Self::OctahedralEncode => "octahedral_encode",
            Self::OctahedralDecode => "octahedral_decode",
            Self::OctahedralTexelDirection => "octahedral_texel_direction",
            Self::SfibProbeRays => "sfib_probe_rays",
            Self::EncodeF32 => "encode_f32",
            Self::EncodeF16 => "encode_f16",
            Self::EncodeR11G11B10F => "encode_r11g11b10f",
            Self::EncodeRgb9e5 => "encode_rgb9e5",
            Self::BvhClosestHit => "bvh_closest_hit",
            Self::BvhAnyHit => "bvh_any_hit",
            Self::TraceProbeRays => "trace_probe_rays",
            Self::BlendIrradiance => "blend_irradiance",
            Self::BlendDistance => "blend_distance",
            Self::Gather => "gather",
            Self::Camera => "camera",
            Self::PhysicsSkyOnly => "physics_sky_only",
            Self::PhysicsFurnace => "physics_furnace",
            Self::PhysicsClosedBox => "physics_closed_box",
            Self::ProbesRelocate => "probes_relocate",
            Self::ProbesClassify => "probes_classify",
            Self::ProbesLeaveWall => "probes_leave_wall",
            Self::ProbesInactiveInWall => "probes_inactive_in_wall",
            Self::DynamicMovingInstance => "dynamic_moving_instance",
            Self::DynamicLightOff => "dynamic_light_off",
            Self::CascadesScroll => "cascades_scroll",
            Self::CascadesSeam => "cascades_seam",
        }
    }

    pub fn kernel(self) -> KernelId {
        match self {
            Self::OctahedralEncode => kernels::OCT_ENCODE,
            Self::OctahedralDecode => kernels::OCT_DECODE,
            Self::OctahedralTexelDirection => kernels::OCT_TEXEL_DIRECTION,
            Self::SfibProbeRays => kernels::SFIB_PROBE_RAYS,
            Self::EncodeF32 => kernels::ENCODE_F32,
            Self::EncodeF16 => kernels::ENCODE_F16,
            Self::EncodeR11G11B10F => kernels::ENCODE_R11G11B10F,
            Self::EncodeRgb9e5 => kernels::ENCODE_RGB9E5,
            Self::BvhClosestHit => kernels::BVH_CLOSEST_HIT,
            Self::BvhAnyHit => kernels::BVH_ANY_HIT,
            Self::TraceProbeRays => kernels::TRACE,
            Self::BlendIrradiance => kernels::BLEND_IRRADIANCE,
            Self::BlendDistance => kernels::BLEND_DISTANCE,
            Self::Gather => kernels::GATHER,
            Self::Camera => kernels::CAMERA,
            // The physics cases run the whole update; named by its first kernel.
            Self::PhysicsSkyOnly | Self::PhysicsFurnace | Self::PhysicsClosedBox => kernels::TRACE,
            Self::ProbesRelocate | Self::ProbesLeaveWall => kernels::RELOCATE,
            Self::ProbesClassify | Self::ProbesInactiveInWall => kernels::CLASSIFY,
            Self::DynamicMovingInstance | Self::DynamicLightOff => kernels::TRACE,
            Self::CascadesScroll | Self::CascadesSeam => kernels::GATHER,
        }
    }

    pub fn run<B: Backend>(self, backend: &B) -> Result<CaseReport, String> {
        let physics = match self {
            Self::PhysicsSkyOnly => Some(physics::sky_only(backend)?),
            Self::PhysicsFurnace => Some(physics::furnace(backend)?),
            Self::PhysicsClosedBox => Some(physics::closed_box(backend)?),
            Self::ProbesLeaveWall => Some(probes::leaves_wall(backend)?),
            Self::ProbesInactiveInWall => Some(probes::inactive_in_wall(backend)?),
            Self::DynamicMovingInstance => Some(dynamic::moving_instance(backend)?),
            Self::DynamicLightOff => Some(dynamic::light_off(backend)?),
            Self::CascadesScroll => Some(cascades::scroll(backend)?),
            Self::CascadesSeam => Some(cascades::seam(backend)?),
            _ => None,
        };
        if let Some((checks, output_bits)) = physics {
            return Ok(self.report(backend, checks, output_bits));
        }
        let mut gpu = Gpu::new(backend, self.kernel())?;
        let checks = match self {
            Self::OctahedralEncode => octahedral::encode(&mut gpu)?,
            Self::OctahedralDecode => octahedral::decode(&mut gpu)?,
            Self::OctahedralTexelDirection => octahedral::texel_direction(&mut gpu)?,
            Self::SfibProbeRays => sfib::probe_rays(&mut gpu)?,
            Self::EncodeF32 => encode::roundtrip(&mut gpu, ddgi::reference::encode::Encoding::F32)?,
            Self::EncodeF16 => encode::roundtrip(&mut gpu, ddgi::reference::encode::Encoding::F16)?,
            Self::EncodeR11G11B10F => {
                encode::roundtrip(&mut gpu, ddgi::reference::encode::Encoding::R11G11B10F)?
            }
            Self::EncodeRgb9e5 => {
                encode::roundtrip(&mut gpu, ddgi::reference::encode::Encoding::Rgb9e5)?
            }
            Self::BvhClosestHit => bvh::closest_hit(&mut gpu, false)?,
            Self::BvhAnyHit => bvh::closest_hit(&mut gpu, true)?,
            Self::TraceProbeRays => trace::probe_rays(&mut gpu)?,
            Self::BlendIrradiance => blend::blend(&mut gpu, false)?,
            Self::BlendDistance => blend::blend(&mut gpu, true)?,
            Self::Gather => gather::gather(&mut gpu)?,
            Self::Camera => camera::camera(&mut gpu)?,
            Self::ProbesRelocate => probes::kernel(&mut gpu, false)?,
            Self::ProbesClassify => probes::kernel(&mut gpu, true)?,
            _ => Vec::new(),
        };
        let output_bits = std::mem::take(&mut gpu.output_bits);
        Ok(self.report(backend, checks, output_bits))
    }

    fn report<B: Backend>(
        self,
        backend: &B,
        checks: Vec<Check>,
        output_bits: Vec<u32>,
    ) -> CaseReport {
        let BackendInfo {
            backend, device, ..
        } = backend.info().clone();
        CaseReport {
            case: self.name(),
            kernel: self.kernel().to_string(),
            backend,
            device,
            checks,
            output_bits,
        }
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
