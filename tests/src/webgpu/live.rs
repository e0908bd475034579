//! The live page (tests/webgpu/live/): a probe volume converging in the
//! browser's WebGPU, with an orbit camera, hysteresis and ray controls and
//! the probe view. `cargo xtask demo` writes it for the Cornell box; the
//! conformance suite opens it headless in its check mode ([`check`]).
//!
//! The page runs what [`ProbeVolume`] runs, recorded on [`RECORDED_ON`]
//! through the bundle's [`Recorder`]: the volume's buffers, uploads and
//! kernels once; per update, the params and the update's dispatches; per
//! picture, the camera's dispatch. Only the fields the controls change are
//! the page's own, at offsets taken from the Rust structs, and the writer
//! checks that the page's rule for them rebuilds every recorded params write.

mod browser;
pub mod check;

pub use browser::{bench, open_page, screenshot, PageTimes};

use super::bundle::{Blobs, CaseOps, KernelOp, Op, PassOp, Recorder};
use super::{harness_dir, repo_root, RECORDED_ON};
use ddgi::backend::Backend;
use ddgi::camera::CameraParams;
use ddgi::encoding::Encoding;
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::{builtin, Scene};
use ddgi::volume::{ray_rotation, ProbeGrid, VolumeParams, VolumeSettings};
use serde::{Deserialize, Serialize};
use std::mem::offset_of;
use std::path::Path;

/// What the page shows and how its check mode runs.
pub struct LiveSetup {
    /// Its name, for the page's title.
    pub name: String,
    pub scene: Scene,
    pub grid: ProbeGrid,
    /// Its rays per probe are the page's default and its most.
    pub settings: VolumeSettings,
    /// The first view, and the check mode's.
    pub view: View,
    /// The probe view's sphere radius (m).
    pub probe_radius: f32,
    /// Updates the check mode runs before its picture.
    pub check_updates: u32,
    /// Points (position, normal, view direction) the bench mode gathers at;
    /// none: no gather is recorded.
    pub gather: Vec<Point>,
}

pub type Point = ([f32; 3], [f32; 3], [f32; 3]);

/// A look-at camera, as the page's orbit control holds it.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct View {
    pub eye: [f32; 3],
    pub target: [f32; 3],
    pub up: [f32; 3],
    pub fov_degrees: f32,
    pub width: u32,
    pub height: u32,
    pub exposure: f32,
}

impl View {
    pub fn camera(&self) -> Result<CameraParams, String> {
        let cam = CameraParams::look_at(
            self.eye,
            self.target,
            self.up,
            self.fov_degrees,
            self.width,
            self.height,
        )
        .ok_or("the live view is degenerate")?;
        Ok(CameraParams {
            exposure: self.exposure,
            ..cam.with_indirect(ddgi::camera::Indirect::Probes)
        })
    }
}

/// The demo's view of the Cornell box (its pictures and the live page),
/// `width` pixels wide, 4:3.
pub fn cornell_view(width: u32) -> View {
    View {
        eye: [0.278, 0.273, -0.8],
        target: [0.278, 0.273, 0.28],
        up: [0.0, 1.0, 0.0],
        fov_degrees: 40.0,
        width,
        height: width * 3 / 4,
        exposure: 1.5,
    }
}

/// The demo's Cornell box (xtask demo: 6^3 probes, hysteresis 0.9, its
/// camera), `width` pixels wide, at `rays` per probe.
pub fn cornell(width: u32, rays: u32, check_updates: u32) -> Result<LiveSetup, String> {
    let (scene, _) = builtin::cornell().validate().map_err(|e| e.to_string())?;
    let (lo, hi) = scene.bounds().ok_or("the Cornell box has no geometry")?;
    let grid = ProbeGrid::cell_centres(lo, hi, [6, 6, 6]);
    let spacing = grid.spacing.iter().copied().fold(f32::MAX, f32::min);
    Ok(LiveSetup {
        name: "cornell".into(),
        scene,
        grid,
        settings: VolumeSettings {
            rays_per_probe: rays,
            hysteresis: 0.9,
            visibility: true,
            ..Default::default()
        },
        view: cornell_view(width),
        probe_radius: 0.12 * spacing,
        check_updates,
        gather: Vec::new(),
    })
}

/// Rotations the page cycles through (48 bytes each): ProbeVolume's own
/// sequence for the first this many updates.
const ROTATIONS: u32 = 1024;

/// Byte offsets of the params the page writes (`VolumeParams`).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ParamsLayout {
    pub buffer: u32,
    /// The params as the volume was created.
    pub blob: u32,
    /// ROTATIONS columns-padded 3x4 f32 matrices, update by update.
    pub rotations: u32,
    pub rotation_count: u32,
    pub rotation: usize,
    pub rays_per_probe: usize,
    pub hysteresis: usize,
    pub first_update: usize,
    pub bounce: usize,
    pub frame: usize,
    pub probe_count: u32,
    pub max_rays: u32,
    /// Rays below this are the fixed ones; the rays control stays above it.
    pub fixed_rays: u32,
    pub hysteresis_default: f32,
}

/// The camera's buffers and dispatch, and the offsets the orbit writes.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CameraLayout {
    pub uniform: u32,
    /// Five words a pixel (kernels/camera.wgsl); the fifth is RGBA8.
    pub out: u32,
    pub passes: Vec<PassOp>,
    /// `CameraParams` of the first view.
    pub blob: u32,
    pub view: View,
    pub probe_radius: f32,
    pub origin: usize,
    pub right: usize,
    pub up: usize,
    pub forward: usize,
    pub probe_radius_at: usize,
}

/// What the check mode must reproduce: the recording's reads.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CheckRun {
    pub updates: u32,
    /// The irradiance atlas after each update.
    pub atlases: Vec<u32>,
    /// The camera's output after the last.
    pub image: u32,
}

/// The gather of [`LiveSetup::gather`]: its uploads (made again before
/// each run: the kernel adds to its output) and its dispatch.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct GatherLayout {
    pub writes: Vec<(u32, u32)>,
    pub passes: Vec<PassOp>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct LiveManifest {
    pub recorded_on: String,
    pub scene: String,
    pub blobs: Vec<(u64, u64)>,
    /// Buffers, uploads and kernels, in recorded order.
    pub setup: Vec<Op>,
    /// One update's dispatches; the first is the trace.
    pub update: Vec<PassOp>,
    /// The trace's threads per workgroup (its dispatch follows the rays).
    pub trace_workgroup: u32,
    pub params: ParamsLayout,
    pub irradiance: u32,
    pub camera: CameraLayout,
    pub check: CheckRun,
    pub gather: Option<GatherLayout>,
}

pub struct LivePack {
    pub manifest: LiveManifest,
    pub bin: Vec<u8>,
}

impl LivePack {
    pub fn blob(&self, i: u32) -> &[u8] {
        let (at, len) = self.manifest.blobs[i as usize];
        &self.bin[at as usize..(at + len) as usize]
    }
}

/// The page's rule for the params of update `update` (live.js, `paramsFor`):
/// ProbeVolume::update's, without scrolling.
fn page_params(
    base: &VolumeParams,
    seed: u64,
    update: u64,
    fresh: bool,
    rays: u32,
    hysteresis: f32,
) -> VolumeParams {
    VolumeParams {
        rotation: ray_rotation(seed, update % u64::from(ROTATIONS))
            .map(|c| [c[0], c[1], c[2], 0.0]),
        rays_per_probe: rays,
        hysteresis,
        first_update: u32::from(fresh),
        bounce: u32::from(!fresh),
        frame: update as u32,
        ..*base
    }
}

fn params_layout(base: &VolumeParams, settings: &VolumeSettings, buffer: u32) -> ParamsLayout {
    ParamsLayout {
        buffer,
        blob: 0,
        rotations: 0,
        rotation_count: ROTATIONS,
        rotation: offset_of!(VolumeParams, rotation),
        rays_per_probe: offset_of!(VolumeParams, rays_per_probe),
        hysteresis: offset_of!(VolumeParams, hysteresis),
        first_update: offset_of!(VolumeParams, first_update),
        bounce: offset_of!(VolumeParams, bounce),
        frame: offset_of!(VolumeParams, frame),
        probe_count: base.probe_count(),
        max_rays: settings.rays_per_probe,
        fixed_rays: settings.traced_fixed_rays(),
        hysteresis_default: settings.hysteresis,
    }
}

fn only_run(ops: &[Op], what: &str) -> Result<Vec<PassOp>, String> {
    match ops.iter().find_map(|op| match op {
        Op::Run { passes, times: 1 } => Some(passes.clone()),
        _ => None,
    }) {
        Some(passes) => Ok(passes),
        None => Err(format!("{what}: no dispatch was recorded")),
    }
}

fn written(ops: &[Op], buffer: u32) -> Option<u32> {
    ops.iter().find_map(|op| match op {
        Op::Write { buffer: b, blob } if *b == buffer => Some(*blob),
        _ => None,
    })
}

fn last_read(ops: &[Op]) -> Result<u32, String> {
    ops.iter()
        .rev()
        .find_map(|op| match op {
            Op::Read { expected, .. } => Some(*expected),
            _ => None,
        })
        .ok_or_else(|| "no read was recorded".to_string())
}

/// Records `setup` on `backend`: the volume, `check_updates` updates with
/// the atlas read after each, and the first view's picture.
pub fn record<B: Backend>(backend: &B, setup: &LiveSetup) -> Result<LivePack, String> {
    if setup.settings.irradiance_encoding != Encoding::F32 {
        return Err("the live check compares f32 irradiance atlases".into());
    }
    let recorder = Recorder::new(backend);
    let e = |what: &str, err: ddgi::probe_volume::VolumeError| format!("{what}: {err}");
    let mut volume = ProbeVolume::new(&recorder, &setup.scene, setup.grid, setup.settings)
        .map_err(|err| e("the live volume", err))?;
    let CaseOps { ops: setup_ops, .. } = recorder.take_case("setup", &[]);
    let [params_buffer, irradiance, _, _] = volume.map_buffers().map(|b| b.0);
    let base = *volume.params();
    let settings = setup.settings;
    let mut update = None;
    let mut atlases = Vec::new();
    for u in 0..setup.check_updates.max(1) {
        volume
            .update(&recorder)
            .map_err(|err| e("a live update", err))?;
        let map = volume.map_buffers()[1];
        recorder.read_buffer(map).map_err(|err| err.to_string())?;
        let ops = recorder.take_case("update", &[]).ops;
        let passes = only_run(&ops, "an update")?;
        if update.as_ref().is_some_and(|p| *p != passes) {
            return Err(format!("update {u} dispatched other passes than the first"));
        }
        update = Some(passes);
        atlases.push((ops, u));
    }
    let update = update.unwrap_or_default();
    let camera = setup.view.camera()?;
    volume
        .render(&recorder, &camera)
        .map_err(|err| e("the live picture", err))?;
    let camera_ops = recorder.take_case("camera", &[]).ops;
    let camera_passes = only_run(&camera_ops, "the camera")?;
    let buffers: Vec<(u32, bool)> = camera_ops
        .iter()
        .filter_map(|op| match op {
            Op::Buffer { id, uniform, .. } => Some((*id, *uniform)),
            _ => None,
        })
        .collect();
    let find = |want: bool| {
        buffers
            .iter()
            .find(|(_, u)| *u == want)
            .map(|(id, _)| *id)
            .ok_or_else(|| "the camera's buffers were not recorded".to_string())
    };
    let (uniform, out) = (find(true)?, find(false)?);
    let image = last_read(&camera_ops)?;
    let camera_blob = written(&camera_ops, uniform).ok_or("the camera uniform was not written")?;
    let gather_ops = if setup.gather.is_empty() {
        Vec::new()
    } else {
        volume
            .gather(&recorder, &setup.gather)
            .map_err(|err| e("the live gather", err))?;
        recorder.take_case("gather", &[]).ops
    };
    let gather = (!gather_ops.is_empty())
        .then(|| -> Result<GatherLayout, String> {
            Ok(GatherLayout {
                writes: gather_ops
                    .iter()
                    .filter_map(|op| match op {
                        Op::Write { buffer, blob } => Some((*buffer, *blob)),
                        _ => None,
                    })
                    .collect(),
                passes: only_run(&gather_ops, "the gather")?,
            })
        })
        .transpose()?;

    let mut blobs = recorder.into_blobs();
    let mut check_atlases = Vec::new();
    for (ops, u) in &atlases {
        // The page's rule must rebuild what ProbeVolume wrote.
        let wrote = written(ops, params_buffer).ok_or("an update wrote no params")?;
        let ours = page_params(
            &base,
            settings.seed,
            u64::from(*u),
            *u == 0,
            settings.rays_per_probe,
            settings.hysteresis,
        );
        if blobs.add(bytemuck::bytes_of(&ours)) != wrote {
            return Err(format!(
                "the page's params rule no longer matches ProbeVolume::update at update {u}"
            ));
        }
        check_atlases.push(last_read(ops)?);
    }
    let rotations: Vec<u8> = (0..u64::from(ROTATIONS))
        .flat_map(|u| {
            let r = ray_rotation(settings.seed, u).map(|c| [c[0], c[1], c[2], 0.0]);
            bytemuck::bytes_of(&r).to_vec()
        })
        .collect();
    let mut params = params_layout(&base, &settings, params_buffer);
    params.blob = blobs.add(bytemuck::bytes_of(&base));
    params.rotations = blobs.add(&rotations);
    // The page builds every kernel and buffer up front, the camera's too.
    let mut setup_all = setup_ops;
    setup_all.extend(
        camera_ops
            .iter()
            .chain(&gather_ops)
            .filter(|op| matches!(op, Op::Buffer { .. } | Op::Kernel { .. }))
            .cloned(),
    );
    let trace_kernel = update.first().ok_or("an update had no dispatch")?.kernel;
    let trace_workgroup = setup_all
        .iter()
        .find_map(|op| match op {
            Op::Kernel { id, kernel } if *id == trace_kernel => Some(kernel.workgroup[0]),
            _ => None,
        })
        .ok_or("the trace kernel was not recorded")?;
    let Blobs { bytes, spans, .. } = blobs;
    let info = backend.info();
    Ok(LivePack {
        manifest: LiveManifest {
            recorded_on: format!("{} on {}", info.backend, info.device),
            scene: setup.name.clone(),
            blobs: spans,
            setup: setup_all,
            update,
            trace_workgroup,
            params,
            irradiance,
            camera: CameraLayout {
                uniform,
                out,
                passes: camera_passes,
                blob: camera_blob,
                view: setup.view,
                probe_radius: setup.probe_radius,
                origin: offset_of!(CameraParams, origin),
                right: offset_of!(CameraParams, right),
                up: offset_of!(CameraParams, up),
                forward: offset_of!(CameraParams, forward),
                probe_radius_at: offset_of!(CameraParams, probe_radius),
            },
            check: CheckRun {
                updates: setup.check_updates.max(1),
                atlases: check_atlases,
                image,
            },
            gather,
        },
        bin: bytes,
    })
}

/// The page's own files: copied beside the pack.
const PAGE_FILES: [&str; 2] = ["live/index.html", "live/live.js"];

/// Records `setup` on [`RECORDED_ON`] and writes the page under `dir`:
/// index.html, live.js, replay.js, live.json, live.bin and kernels/.
pub fn write_page(dir: &Path, setup: &LiveSetup) -> Result<LivePack, String> {
    let backend = RECORDED_ON.open().map_err(|e| e.to_string())?;
    let pack = record(&backend, setup)?;
    drop(backend);
    let io = |what: &Path, e: std::io::Error| format!("{}: {e}", what.display());
    let write = |name: &str, bytes: &[u8]| {
        let path = dir.join(name);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| io(parent, e))?;
        }
        std::fs::write(&path, bytes).map_err(|e| io(&path, e))
    };
    let copy = |from: &Path, to: &str| {
        let bytes = std::fs::read(from).map_err(|e| io(from, e))?;
        write(to, &bytes)
    };
    for file in PAGE_FILES {
        copy(&harness_dir().join(file), file.trim_start_matches("live/"))?;
    }
    copy(&harness_dir().join("replay.js"), "replay.js")?;
    let out = repo_root().join(ddgi::toolchain::snapshot::SNAPSHOT_DIR);
    for op in &pack.manifest.setup {
        if let Op::Kernel {
            kernel:
                KernelOp {
                    path,
                    source_blob: None,
                    ..
                },
            ..
        } = op
        {
            copy(&out.join(path), &format!("kernels/{path}"))?;
        }
    }
    let json = serde_json::to_vec(&pack.manifest).map_err(|e| e.to_string())?;
    write("live.json", &json)?;
    write("live.bin", &pack.bin)?;
    Ok(pack)
}
