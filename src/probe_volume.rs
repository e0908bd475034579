//! `ProbeVolume`: a volume's GPU state and its per-frame update (trace, then
//! blend irradiance and distance), written once over any [`Backend`].

use crate::backend::{groups_2d, Backend, BackendError, BufferKind, Pass};
use crate::bvh::SceneBvh;
use crate::encoding::Encoding;
use crate::kernels;
use crate::scene::{Scene, SceneError, MAX_COORDINATE};
use crate::shade::ShadeBuffers;
use crate::toolchain::{compile, CompiledKernel, KernelError};
use crate::volume::{distance_words, ray_rotation, ProbeGrid, VolumeParams, VolumeSettings};

mod budget;
mod dynamic;
mod gather;
mod render;
mod timings;
mod validate;
mod variability;
pub use dynamic::ProbeCensus;
pub(crate) use gather::{gather_buffers, read_gathered};
pub use render::Image;
pub use timings::UpdateTimings;
use validate::validate;
pub use validate::MAX_SELF_SHADOW_K;
pub use variability::ProbeVariability;

/// Largest tile interior: blend's workgroup arrays hold 16 x 16 texels.
pub const MAX_RES: u32 = 14;
/// Smallest tile interior: at 1 and 2 every texel centre lies on the
/// octahedral map's equator (or is the one +z texel), so normals up and
/// down read the same value.
pub const MIN_RES: u32 = 3;
/// Rays per probe at most: spherical Fibonacci stays exact to 2^22, and a
/// probe's rays should fit a frame.
pub const MAX_RAYS: u32 = 1 << 16;

#[derive(Debug, thiserror::Error)]
pub enum VolumeError {
    #[error("probe counts {0:?}: each must be at least 1")]
    Counts([u32; 3]),
    #[error("probe spacing {0:?}: each must be finite and > 0")]
    Spacing([f32; 3]),
    #[error("grid origin {0:?} is not finite")]
    Origin([f32; 3]),
    /// As for scene vertices: past this f32 spacing exceeds a metre.
    #[error("the grid reaches {corner:?}, beyond {MAX_COORDINATE} m")]
    Extent { corner: [f64; 3] },
    #[error("rays per probe {0}: must be in 1..={MAX_RAYS}")]
    Rays(u32),
    /// Kernels index rays, probes and texels with u32: a grid whose trace
    /// would need more threads than that is refused before any arithmetic
    /// on it can wrap.
    #[error(
        "probe counts {counts:?} x {rays} rays per probe exceed {} trace threads",
        u32::MAX
    )]
    Threads { counts: [u32; 3], rays: u32 },
    #[error("{what} atlas of {width} x {height} texels x {words} words exceeds u32 indices")]
    Atlas {
        what: &'static str,
        width: u64,
        height: u64,
        words: u64,
    },
    #[error("{what} resolution {value}: must be in {MIN_RES}..={MAX_RES}")]
    Resolution { what: &'static str, value: u32 },
    #[error("distance encoding {0:?}: only F32 and F16 keep the moments' range")]
    DistanceEncoding(Encoding),
    #[error("{what} = {value}: {rule}")]
    Setting {
        what: &'static str,
        value: f32,
        rule: &'static str,
    },
    /// A call that only a volume with a ray budget can take.
    #[error("{what}: needs a volume with a ray budget (VolumeSettings::ray_budget)")]
    NoBudget { what: &'static str },
    /// A setting whose bound comes from the grid or from another setting.
    #[error("{what} = {value}: must be {relation} {bound} = {limit} ({why})")]
    SettingBound {
        what: &'static str,
        value: f32,
        relation: &'static str,
        bound: &'static str,
        limit: f32,
        why: &'static str,
    },
    #[error("{what} needs {bytes} bytes: {source}")]
    TooLarge {
        what: &'static str,
        bytes: u64,
        source: BackendError,
    },
    #[error("point {index}: {what} {value:?} must be finite{unit}")]
    BadPoint {
        index: usize,
        what: &'static str,
        value: [f32; 3],
        unit: &'static str,
    },
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// Buffers are sized at creation: a dynamic scene keeps its counts.
    #[error("{what}: the volume was built for {built}, got {given}")]
    SceneShape {
        what: &'static str,
        built: usize,
        given: usize,
    },
    #[error(transparent)]
    Kernel(#[from] KernelError),
    #[error("kernel {kernel}: the caller's preparation failed: {message}")]
    Prepare { kernel: String, message: String },
    #[error(transparent)]
    Backend(#[from] BackendError),
}

/// A volume's buffers read back, word for word.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MapWords {
    pub rays: Vec<u32>,
    pub irradiance: Vec<u32>,
    pub distance: Vec<u32>,
}

struct Kernel<B: Backend> {
    compiled: CompiledKernel,
    pipeline: B::Kernel,
}

/// A caller's last word on each kernel before the backend builds it (e.g.
/// running spirv-opt over its SPIR-V); see [`ProbeVolume::new_with`].
pub type PrepareKernel = dyn Fn(&mut CompiledKernel) -> Result<(), String>;

impl<B: Backend> Kernel<B> {
    fn new(
        backend: &B,
        id: kernels::KernelId,
        overrides: &[(&str, f64)],
        prepare: &PrepareKernel,
    ) -> Result<Self, VolumeError> {
        let mut compiled = compile(id, overrides)?;
        prepare(&mut compiled).map_err(|message| VolumeError::Prepare {
            kernel: id.to_string(),
            message,
        })?;
        let pipeline = backend.create_kernel(&compiled)?;
        Ok(Self { compiled, pipeline })
    }
}

/// The scene as kernels bind it (bindings 7..13 and 18).
struct SceneBuffers<B: Backend> {
    bvh_params: B::Buffer,
    nodes: B::Buffer,
    triangles: B::Buffer,
    instances: B::Buffer,
    materials: B::Buffer,
    lights: B::Buffer,
    shade_params: B::Buffer,
    emitters: B::Buffer,
    /// Emitters the buffer has room for (materials that start to emit
    /// grow the list: see `upload_shading`).
    emitter_capacity: usize,
}

/// A size or memory refusal names what needed how much; anything else (a
/// lost device) passes through as it is.
fn creation_error(what: &'static str, bytes: u64, source: BackendError) -> VolumeError {
    match source {
        BackendError::Buffer { .. } | BackendError::OutOfMemory { .. } => VolumeError::TooLarge {
            what,
            bytes,
            source,
        },
        other => VolumeError::Backend(other),
    }
}

/// A storage buffer, or the error that names what needed how much.
fn storage_buffer<B: Backend>(
    backend: &B,
    what: &'static str,
    bytes: u64,
) -> Result<B::Buffer, VolumeError> {
    backend
        .create_buffer(what, bytes, BufferKind::Storage)
        .map_err(|source| creation_error(what, bytes, source))
}

fn upload<B: Backend>(
    backend: &B,
    what: &'static str,
    bytes: &[u8],
    kind: BufferKind,
) -> Result<B::Buffer, VolumeError> {
    // Empty arrays (no lights) still need a bindable buffer.
    let padded;
    let bytes = if bytes.is_empty() {
        padded = [0u8; 64];
        &padded[..]
    } else {
        bytes
    };
    let buffer = backend
        .create_buffer(what, bytes.len() as u64, kind)
        .map_err(|source| creation_error(what, bytes.len() as u64, source))?;
    backend.write_buffer(&buffer, bytes)?;
    Ok(buffer)
}

/// A probe volume on one backend: its maps, its scene, its kernels.
pub struct ProbeVolume<B: Backend> {
    grid: ProbeGrid,
    settings: VolumeSettings,
    params: VolumeParams,
    updates: u64,
    trace: Kernel<B>,
    blend_irradiance: Kernel<B>,
    blend_distance: Kernel<B>,
    /// Adaptive ray budgets only (kernels/budget.wgsl).
    budget: Option<budget::BudgetState<B>>,
    relocate: Option<Kernel<B>>,
    classify: Option<Kernel<B>>,
    gather: Kernel<B>,
    /// Built on the first [`ProbeVolume::render`].
    camera: Option<Kernel<B>>,
    params_buffer: B::Buffer,
    rays: B::Buffer,
    irradiance: B::Buffer,
    distance: B::Buffer,
    /// Per probe a vec4: relocation offset (xyz) and state (w, 0 active);
    /// zeros until relocation and classification write them.
    probes: B::Buffer,
    /// Per probe a vec4: its fresh irradiance's running statistics
    /// (blend.wgsl binding 19; [`ProbeVolume::variability`]).
    variability: B::Buffer,
    scene: SceneBuffers<B>,
    /// The scene as last set, and its BVH (the top level is rebuilt when
    /// instances move).
    model: Scene,
    bvh: SceneBvh,
    /// Whole cells to move at the next update (see `scroll_to`).
    pending_scroll: [i32; 3],
    /// The next update starts over (see `restart`).
    restart: bool,
}

impl<B: Backend> ProbeVolume<B> {
    /// A volume over `scene` (validated with [`Scene::validate`]).
    pub fn new(
        backend: &B,
        scene: &Scene,
        grid: ProbeGrid,
        settings: VolumeSettings,
    ) -> Result<Self, VolumeError> {
        Self::new_with(backend, scene, grid, settings, &|_| Ok(()))
    }

    /// As [`ProbeVolume::new`], with `prepare` applied to every kernel
    /// after ddgi compiles it and before the backend builds it.
    pub fn new_with(
        backend: &B,
        scene: &Scene,
        grid: ProbeGrid,
        settings: VolumeSettings,
        prepare: &PrepareKernel,
    ) -> Result<Self, VolumeError> {
        validate(&grid, &settings)?;
        let params = VolumeParams::new(&grid, &settings, &ray_rotation(settings.seed, 0));
        let probes = u64::from(grid.probe_count());
        let ray_bytes = 4 * budget::ray_buffer_words(&params);
        let (iw, ih) = params.atlas_size(settings.irradiance_res);
        let (dw, dh) = params.atlas_size(settings.distance_res);
        let irradiance_bytes =
            4 * u64::from(iw) * u64::from(ih) * settings.irradiance_encoding.words() as u64;
        let distance_bytes =
            4 * u64::from(dw) * u64::from(dh) * distance_words(settings.distance_encoding) as u64;
        let storage = |what, bytes| storage_buffer(backend, what, bytes);
        let rays = storage("ray buffer", ray_bytes)?;
        let irradiance = storage("irradiance atlas", irradiance_bytes)?;
        let distance = storage("distance atlas", distance_bytes)?;
        let probe_data = storage("probe data", 16 * probes)?;
        let variability = storage("probe variability", 16 * probes)?;
        let bvh = if settings.trace.flatten_static && SceneBvh::flattening_fits(scene) {
            SceneBvh::build_flat(scene)
        } else {
            SceneBvh::build(scene)
        };
        // Room for any top level over the same instances: at most 2n - 1 nodes.
        let node_capacity = bvh.nodes.len() - bvh.tlas_node_count() + 2 * scene.instances.len();
        let nodes = storage_buffer(backend, "bvh nodes", 32 * node_capacity.max(1) as u64)?;
        backend.write_buffer(&nodes, bytemuck::cast_slice(&bvh.nodes))?;
        let shade = ShadeBuffers::from_scene(scene, settings.emitters);
        let scene_buffers = SceneBuffers {
            bvh_params: upload(
                backend,
                "bvh params",
                bytemuck::bytes_of(&bvh.params),
                BufferKind::Uniform,
            )?,
            nodes,
            triangles: upload(
                backend,
                "triangles",
                bytemuck::cast_slice(&bvh.triangles),
                BufferKind::Storage,
            )?,
            instances: upload(
                backend,
                "instances",
                bytemuck::cast_slice(&bvh.instances),
                BufferKind::Storage,
            )?,
            materials: upload(
                backend,
                "materials",
                bytemuck::cast_slice(&shade.materials),
                BufferKind::Storage,
            )?,
            lights: upload(
                backend,
                "lights",
                bytemuck::cast_slice(&shade.lights),
                BufferKind::Storage,
            )?,
            shade_params: upload(
                backend,
                "shade params",
                bytemuck::bytes_of(&shade.params),
                BufferKind::Uniform,
            )?,
            emitters: upload(
                backend,
                "emitters",
                bytemuck::cast_slice(&shade.emitters),
                BufferKind::Storage,
            )?,
            emitter_capacity: shade.emitters.len(),
        };
        let cache = f64::from(u8::from(settings.cache_rays));
        let tile = |res: u32| [("TILE", f64::from(res + 2)), ("CACHE_RAYS", cache)];
        let optional = |on: bool, id| -> Result<Option<Kernel<B>>, VolumeError> {
            on.then(|| Kernel::new(backend, id, &[], prepare))
                .transpose()
        };
        let trace = Kernel::new(
            backend,
            kernels::trace::main,
            &settings.trace.overrides(),
            prepare,
        )?;
        let trace_workgroup = trace.compiled.workgroup_size[0];
        Ok(Self {
            grid,
            settings,
            params,
            updates: 0,
            trace,
            blend_irradiance: Kernel::new(
                backend,
                kernels::blend::blend_irradiance,
                &tile(settings.irradiance_res),
                prepare,
            )?,
            blend_distance: Kernel::new(
                backend,
                kernels::blend::blend_distance,
                &tile(settings.distance_res),
                prepare,
            )?,
            budget: settings
                .ray_budget
                .map(|b| {
                    budget::BudgetState::new(
                        backend,
                        b,
                        grid.probe_count(),
                        trace_workgroup,
                        prepare,
                    )
                })
                .transpose()?,
            relocate: optional(settings.relocation, kernels::probes::relocate)?,
            classify: optional(settings.classification, kernels::probes::classify)?,
            gather: Kernel::new(backend, kernels::gather::main, &[], prepare)?,
            camera: None,
            params_buffer: upload(
                backend,
                "volume params",
                bytemuck::bytes_of(&params),
                BufferKind::Uniform,
            )?,
            rays,
            irradiance,
            distance,
            probes: probe_data,
            variability,
            scene: scene_buffers,
            model: scene.clone(),
            bvh,
            pending_scroll: [0; 3],
            restart: false,
        })
    }

    pub fn grid(&self) -> &ProbeGrid {
        &self.grid
    }

    pub fn settings(&self) -> &VolumeSettings {
        &self.settings
    }

    /// The parameters of the last update (or of the first, before any).
    pub fn params(&self) -> &VolumeParams {
        &self.params
    }

    pub fn updates(&self) -> u64 {
        self.updates
    }

    /// The buffers a user's own pipeline binds to sample the volume with
    /// lib/irradiance.wgsl, in binding order 14 (params), 15 (irradiance),
    /// 16 (distance), 17 (probe offsets and states).
    pub fn map_buffers(&self) -> [&B::Buffer; 4] {
        [
            &self.params_buffer,
            &self.irradiance,
            &self.distance,
            &self.probes,
        ]
    }

    fn scene_bindings(&self) -> Vec<(u32, &B::Buffer)> {
        let s = &self.scene;
        vec![
            (7, &s.bvh_params),
            (8, &s.nodes),
            (9, &s.triangles),
            (10, &s.instances),
            (11, &s.materials),
            (12, &s.lights),
            (13, &s.shade_params),
            (18, &s.emitters),
        ]
    }

    /// One update: trace every probe's rays (sampling the previous maps
    /// for the next bounce), relocate and classify probes where the
    /// settings ask, then blend both maps, in one submission.
    pub fn update(&mut self, backend: &B) -> Result<UpdateTimings, VolumeError> {
        let mut params = self.params;
        self.apply_scroll(&mut params);
        params.rotation =
            ray_rotation(self.settings.seed, self.updates).map(|c| [c[0], c[1], c[2], 0.0]);
        let fresh = self.updates == 0 || self.restart;
        params.first_update = u32::from(fresh);
        params.bounce = u32::from(!fresh);
        params.frame = self.updates as u32;
        backend.write_buffer(&self.params_buffer, bytemuck::bytes_of(&params))?;
        if let Some(budget) = &mut self.budget {
            budget.upload_events(backend)?;
        }
        let threads = budget::trace_threads(&params);
        let mut trace_bindings = self.scene_bindings();
        trace_bindings.extend([
            (1, &self.rays),
            (14, &self.params_buffer),
            (15, &self.irradiance),
            (16, &self.distance),
            (17, &self.probes),
        ]);
        let blend_bindings = vec![
            (1, &self.rays),
            (14, &self.params_buffer),
            (15, &self.irradiance),
            (16, &self.distance),
            (17, &self.probes),
            (19, &self.variability),
        ];
        let trace_groups = threads.div_ceil(self.trace.compiled.workgroup_size[0]);
        let probe_groups = groups_2d(params.probe_count());
        let mut passes: Vec<Pass<'_, B>> = self.allocate_pass().into_iter().collect();
        let budget_passes = passes.len();
        // Under a budget the allocation writes the trace's group counts
        // for the rays it allocated: slots never allocated cost no thread.
        passes.push(Pass {
            kernel: &self.trace.pipeline,
            bindings: trace_bindings,
            workgroups: groups_2d(trace_groups),
            indirect: self.budget.as_ref().map(|b| &b.trace_dispatch),
        });
        for kernel in [&self.relocate, &self.classify].into_iter().flatten() {
            let groups = params
                .probe_count()
                .div_ceil(kernel.compiled.workgroup_size[0]);
            passes.push(Pass {
                kernel: &kernel.pipeline,
                bindings: blend_bindings.clone(),
                workgroups: groups_2d(groups),
                indirect: None,
            });
        }
        let probe_passes = passes.len() - 1 - budget_passes;
        passes.extend([
            Pass {
                kernel: &self.blend_irradiance.pipeline,
                bindings: blend_bindings.clone(),
                workgroups: probe_groups,
                indirect: None,
            },
            Pass {
                kernel: &self.blend_distance.pipeline,
                bindings: blend_bindings,
                workgroups: probe_groups,
                indirect: None,
            },
        ]);
        let times = backend.run(&passes)?;
        // Only a run that happened moves the volume and uses up a restart.
        self.params = params;
        self.grid.origin = params.origin;
        self.pending_scroll = [0; 3];
        self.restart = false;
        self.updates += 1;
        let time = |i: usize| times.get(i + budget_passes).copied().flatten();
        let probes_ns = (1..=probe_passes).try_fold(0.0, |sum, i| Some(sum + time(i)?));
        Ok(UpdateTimings {
            budget_ns: (0..budget_passes)
                .try_fold(0.0, |sum, i| Some(sum + times.get(i).copied().flatten()?)),
            trace_ns: time(0),
            probes_ns,
            blend_irradiance_ns: time(probe_passes + 1),
            blend_distance_ns: time(probe_passes + 2),
        })
    }

    /// Irradiance (W/m^2) at surface points (position, unit normal, unit
    /// direction toward the viewer), read through the gather kernel. A
    /// volume inside cascades (all but the coarsest) returns only its
    /// weighted share; sample cascades with `Cascades::gather`.
    pub fn gather(
        &self,
        backend: &B,
        points: &[([f32; 3], [f32; 3], [f32; 3])],
    ) -> Result<Vec<[f32; 3]>, VolumeError> {
        Ok(self.gather_timed(backend, points)?.0)
    }

    /// As [`ProbeVolume::gather`], with the kernel's device nanoseconds
    /// where the backend has timestamps.
    pub fn gather_timed(
        &self,
        backend: &B,
        points: &[([f32; 3], [f32; 3], [f32; 3])],
    ) -> Result<(Vec<[f32; 3]>, Option<f64>), VolumeError> {
        if points.is_empty() {
            return Ok((Vec::new(), None));
        }
        let (input, output) = gather_buffers(backend, points)?;
        let device_ns = backend
            .run(&[self.gather_pass(&input, &output, points.len())])?
            .first()
            .copied()
            .flatten();
        Ok((read_gathered(backend, &output)?, device_ns))
    }

    /// One gather dispatch over `points` points: adds this volume's share
    /// (ddgi_cascade_weight) of what `output` has left unassigned.
    pub(crate) fn gather_pass<'a>(
        &'a self,
        input: &'a B::Buffer,
        output: &'a B::Buffer,
        points: usize,
    ) -> Pass<'a, B> {
        let groups = (points as u32).div_ceil(self.gather.compiled.workgroup_size[0]);
        Pass {
            kernel: &self.gather.pipeline,
            bindings: vec![
                (0, input),
                (1, output),
                (14, &self.params_buffer),
                (15, &self.irradiance),
                (16, &self.distance),
                (17, &self.probes),
            ],
            workgroups: groups_2d(groups),
            indirect: None,
        }
    }

    /// The maps' words as the GPU holds them.
    pub fn read_maps(&self, backend: &B) -> Result<MapWords, VolumeError> {
        let words = |b: &B::Buffer| -> Result<Vec<u32>, VolumeError> {
            Ok(backend
                .read_buffer(b)?
                .chunks_exact(4)
                .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect())
        };
        Ok(MapWords {
            rays: words(&self.rays)?,
            irradiance: words(&self.irradiance)?,
            distance: words(&self.distance)?,
        })
    }
}

#[cfg(test)]
mod tests;
