//! What changes between updates: instances that move (only the top level
//! of the BVH is rebuilt), lights and emitters that move or switch, and a
//! volume that scrolls after a point in whole cells.

use super::{storage_buffer, upload, ProbeVolume, VolumeError};
use crate::backend::Backend;
use crate::backend::BufferKind;
use crate::bvh::SceneBvh;
use crate::scene::{
    validate_instances, validate_lights, validate_materials, Instance, Light, Material, Scene,
    MAX_COORDINATE,
};
use crate::shade::{ShadeBuffers, ShadeEmitter};
use crate::volume::PROBE_INACTIVE;

/// What the probes are doing: how many there are, how many are active
/// (not classified inactive), how many relocation has moved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ProbeCensus {
    pub probes: usize,
    pub active: usize,
    pub relocated: usize,
}

impl ProbeCensus {
    /// Over probe data as [`ProbeVolume::read_probes`] returns it.
    pub fn of(probes: &[[f32; 4]]) -> Self {
        Self {
            probes: probes.len(),
            active: probes.iter().filter(|d| d[3] != PROBE_INACTIVE).count(),
            relocated: probes.iter().filter(|d| d[..3] != [0.0; 3]).count(),
        }
    }

    pub fn active_fraction(&self) -> f64 {
        self.active as f64 / self.probes.max(1) as f64
    }
}

fn same_count(what: &'static str, built: usize, given: usize) -> Result<(), VolumeError> {
    if built == given {
        Ok(())
    } else {
        Err(VolumeError::SceneShape { what, built, given })
    }
}

impl<B: Backend> ProbeVolume<B> {
    /// The scene as last set.
    pub fn scene(&self) -> &Scene {
        &self.model
    }

    /// Move the instances (same count, same meshes as at creation may be
    /// swapped freely): the top level is rebuilt and uploaded; the next
    /// update traces the new placement. A volume built with static
    /// instances flattened (`TraceOptions::flatten_static`) rebuilds both
    /// levels at the first move and keeps two levels from then on.
    pub fn set_instances(
        &mut self,
        backend: &B,
        instances: &[Instance],
    ) -> Result<(), VolumeError> {
        same_count("instances", self.model.instances.len(), instances.len())?;
        validate_instances(instances, &self.model.meshes)?;
        let old = self.scene_before_change();
        self.model.instances = instances.to_vec();
        self.touch_changes(old);
        if self.bvh.is_flat() {
            // Instances move: from now on two levels, so that a move
            // rebuilds only the top level. New buffers: the sizes differ.
            self.bvh = SceneBvh::build(&self.model);
            let nodes = self.bvh.nodes.len() - self.bvh.tlas_node_count() + 2 * instances.len();
            let s = &mut self.scene;
            s.nodes = storage_buffer(backend, "bvh nodes", 32 * nodes.max(1) as u64)?;
            s.triangles = upload(
                backend,
                "triangles",
                bytemuck::cast_slice(&self.bvh.triangles),
                BufferKind::Storage,
            )?;
            s.instances = upload(
                backend,
                "instances",
                bytemuck::cast_slice(&self.bvh.instances),
                BufferKind::Storage,
            )?;
        } else {
            self.bvh.rebuild_tlas(instances);
        }
        let s = &self.scene;
        backend.write_buffer(&s.nodes, bytemuck::cast_slice(&self.bvh.nodes))?;
        backend.write_buffer(&s.instances, bytemuck::cast_slice(&self.bvh.instances))?;
        backend.write_buffer(&s.bvh_params, bytemuck::bytes_of(&self.bvh.params))?;
        self.upload_shading(backend)
    }

    /// Move or switch lights (same count: a light switches off with zero
    /// power).
    pub fn set_lights(&mut self, backend: &B, lights: &[Light]) -> Result<(), VolumeError> {
        same_count("lights", self.model.lights.len(), lights.len())?;
        validate_lights(lights)?;
        let old = self.scene_before_change();
        self.model.lights = lights.to_vec();
        self.touch_changes(old);
        self.upload_shading(backend)
    }

    /// Change materials (same count), e.g. an emitter switching off.
    pub fn set_materials(
        &mut self,
        backend: &B,
        materials: &[Material],
    ) -> Result<(), VolumeError> {
        same_count("materials", self.model.materials.len(), materials.len())?;
        validate_materials(materials)?;
        let old = self.scene_before_change();
        self.model.materials = materials.to_vec();
        self.touch_changes(old);
        self.upload_shading(backend)
    }

    /// Make the next update start over as the first did: hysteresis 0 and
    /// no bounce read from the old maps. Light that lingers in the maps
    /// fades only by about (h + (1 - h) rho^(1/gamma))^gamma per update,
    /// since each update re-lights the scene from the last maps (one
    /// bounce), so a light switched off takes tens of updates to fade
    /// (tests/src/cases/dynamic.rs measures it); after a restart the
    /// direct light is right at once and the bounces rebuild, one per
    /// update, as for a new volume. Worth it for a large switch; for a
    /// small one the dip in bounce light is the larger error.
    pub fn restart(&mut self) {
        self.restart = true;
    }

    /// Materials, lights and emitters as the model now stands. Emitters
    /// are in world space, so moved instances move them too; a list that
    /// outgrows its buffer gets a new one.
    fn upload_shading(&mut self, backend: &B) -> Result<(), VolumeError> {
        let shade = ShadeBuffers::from_scene(&self.model, self.settings.emitters);
        if shade.emitters.len() > self.scene.emitter_capacity {
            let bytes = (shade.emitters.len() * std::mem::size_of::<ShadeEmitter>()) as u64;
            self.scene.emitters = storage_buffer(backend, "emitters", bytes)?;
            self.scene.emitter_capacity = shade.emitters.len();
        }
        let s = &self.scene;
        backend.write_buffer(&s.materials, bytemuck::cast_slice(&shade.materials))?;
        if !shade.lights.is_empty() {
            backend.write_buffer(&s.lights, bytemuck::cast_slice(&shade.lights))?;
        }
        if !shade.emitters.is_empty() {
            backend.write_buffer(&s.emitters, bytemuck::cast_slice(&shade.emitters))?;
        }
        backend.write_buffer(&s.shade_params, bytemuck::bytes_of(&shade.params))?;
        Ok(())
    }

    /// Keep `point` near the volume's centre: from the next update the
    /// volume stands the nearest whole number of cells toward it. Probes
    /// that stay keep their maps; those that wrap around to the far side
    /// restart there. Returns the cells the next update will move; a point
    /// that is not finite, or that would take the grid past
    /// MAX_COORDINATE, is refused and moves nothing.
    pub fn scroll_to(&mut self, point: [f32; 3]) -> Result<[i32; 3], VolumeError> {
        if !point.iter().all(|c| c.is_finite()) {
            return Err(VolumeError::BadPoint {
                index: 0,
                what: "scroll target",
                value: point,
                unit: "",
            });
        }
        let before = self.pending_scroll;
        let p = &self.params;
        for (k, pending) in self.pending_scroll.iter_mut().enumerate() {
            let centre =
                p.origin[k] + p.spacing[k] * (0.5 * (p.counts[k] - 1) as f32 + *pending as f32);
            let cells = ((point[k] - centre) / p.spacing[k]).round();
            let cells = cells.clamp(-(i32::MAX / 4) as f32, (i32::MAX / 4) as f32) as i32;
            *pending = pending.saturating_add(cells);
        }
        let far = (0..3).find_map(|k| {
            let o = f64::from(p.origin[k])
                + f64::from(p.spacing[k]) * f64::from(self.pending_scroll[k]);
            let end = o + f64::from(p.spacing[k]) * f64::from(p.counts[k]);
            (o.abs().max(end.abs()) > f64::from(MAX_COORDINATE)).then_some(o)
        });
        if let Some(corner) = far {
            self.pending_scroll = before;
            return Err(VolumeError::Extent {
                corner: [corner; 3],
            });
        }
        Ok(self.pending_scroll)
    }

    /// Fold the pending scroll into this update's parameters (the volume
    /// itself changes only once the update has run).
    pub(super) fn apply_scroll(&self, params: &mut super::VolumeParams) {
        let d = self.pending_scroll;
        params.scroll_delta = d;
        for (k, cells) in d.iter().enumerate() {
            let c = i64::from(params.counts[k]);
            params.origin[k] += params.spacing[k] * *cells as f32;
            params.scroll[k] =
                (i64::from(params.scroll[k]) + i64::from(*cells)).rem_euclid(c) as u32;
        }
    }

    /// This volume's share among cascades fades to 0 over `band` cells at
    /// its edge (0: weight 1 everywhere); see crate::cascades.
    pub fn set_cascade_band(&mut self, backend: &B, band: f32) -> Result<(), VolumeError> {
        self.params.cascade_band = band;
        backend.write_buffer(&self.params_buffer, bytemuck::bytes_of(&self.params))?;
        Ok(())
    }

    /// Counts over [`ProbeVolume::read_probes`].
    pub fn probe_census(&self, backend: &B) -> Result<ProbeCensus, VolumeError> {
        Ok(ProbeCensus::of(&self.read_probes(backend)?))
    }

    /// Every probe's relocation offset (xyz, metres) and state (w: 0
    /// active, 1 inactive, 2 woken this update), by storage slot.
    pub fn read_probes(&self, backend: &B) -> Result<Vec<[f32; 4]>, VolumeError> {
        let bytes = backend.read_buffer(&self.probes)?;
        Ok(bytes
            .chunks_exact(16)
            .map(|c| {
                std::array::from_fn(|k| {
                    f32::from_le_bytes([c[4 * k], c[4 * k + 1], c[4 * k + 2], c[4 * k + 3]])
                })
            })
            .collect())
    }
}
