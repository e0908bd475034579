//! Nested probe volumes that follow one point: cascade 0 is the finest;
//! each next one has `scale` times its spacing and the same probe counts.
//! Sampling blends them (kernels/lib/irradiance.wgsl, ddgi_cascade_weight):
//! a point takes a finer cascade's irradiance where it lies deep inside it
//! and hands over to the next one across `band` cells at its edge. Coarse
//! cascades update only every `coarse_every`-th frame, staggered.

use crate::backend::Backend;
use crate::probe_volume::{gather_buffers, read_gathered, ProbeVolume, UpdateTimings, VolumeError};
use crate::scene::{Instance, Light, Material, Scene};
use crate::volume::{ProbeGrid, VolumeSettings};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CascadeSettings {
    /// Number of nested volumes (at least 1).
    pub levels: usize,
    /// Spacing ratio between one cascade and the next (> 1).
    pub scale: f32,
    /// Cells over which a cascade hands over to the next at its edge.
    pub band: f32,
    /// Cascades past the finest update once every this many frames (>= 1).
    pub coarse_every: u32,
}

/// More levels than this are refused: at scale 2 the coarsest spacing is
/// 2^15 times the finest, past any scene MAX_COORDINATE admits.
pub const MAX_CASCADE_LEVELS: usize = 16;

impl CascadeSettings {
    /// What `Cascades::new` refuses before it touches the backend.
    pub fn validate(&self) -> Result<(), VolumeError> {
        if !(1..=MAX_CASCADE_LEVELS).contains(&self.levels) {
            let levels = self.levels as f32;
            return Err(setting(
                "cascade levels",
                levels,
                "in 1..=MAX_CASCADE_LEVELS (16)",
            ));
        }
        if !(self.scale.is_finite() && self.scale > 1.0) {
            return Err(setting("cascade scale", self.scale, "finite and > 1"));
        }
        if !(self.band.is_finite() && self.band >= 0.0) {
            return Err(setting("cascade band", self.band, "finite and >= 0"));
        }
        if self.coarse_every == 0 {
            return Err(setting("coarse_every", 0.0, "at least 1"));
        }
        Ok(())
    }
}

impl Default for CascadeSettings {
    fn default() -> Self {
        Self {
            levels: 3,
            scale: 2.0,
            band: 1.0,
            coarse_every: 2,
        }
    }
}

pub struct Cascades<B: Backend> {
    volumes: Vec<ProbeVolume<B>>,
    settings: CascadeSettings,
    frame: u64,
}

fn setting(what: &'static str, value: f32, rule: &'static str) -> VolumeError {
    VolumeError::Setting { what, value, rule }
}

impl<B: Backend> Cascades<B> {
    /// Cascades of `counts` probes centred on `centre`, the finest with
    /// `spacing`, all with `volume` settings.
    pub fn new(
        backend: &B,
        scene: &Scene,
        centre: [f32; 3],
        counts: [u32; 3],
        spacing: [f32; 3],
        volume: VolumeSettings,
        settings: CascadeSettings,
    ) -> Result<Self, VolumeError> {
        settings.validate()?;
        let mut volumes = Vec::with_capacity(settings.levels);
        for level in 0..settings.levels {
            let factor = settings.scale.powi(level as i32);
            let spacing = spacing.map(|s| s * factor);
            let grid = ProbeGrid {
                origin: std::array::from_fn(|k| {
                    centre[k] - 0.5 * spacing[k] * counts[k].saturating_sub(1) as f32
                }),
                spacing,
                counts,
            };
            let mut v = ProbeVolume::new(backend, scene, grid, volume)?;
            // The coarsest cascade takes whatever the finer ones leave.
            let last = level + 1 == settings.levels;
            v.set_cascade_band(backend, if last { 0.0 } else { settings.band })?;
            volumes.push(v);
        }
        Ok(Self {
            volumes,
            settings,
            frame: 0,
        })
    }

    pub fn volumes(&self) -> &[ProbeVolume<B>] {
        &self.volumes
    }

    pub fn settings(&self) -> &CascadeSettings {
        &self.settings
    }

    /// Whether cascade `level` updates in frame `frame`: the finest every
    /// frame; coarser ones every `coarse_every`-th, staggered by level so
    /// their cost spreads over frames, and always on their first update.
    pub fn due(&self, level: usize, frame: u64) -> bool {
        let every = u64::from(self.settings.coarse_every);
        level == 0
            || self.volumes.get(level).is_some_and(|v| v.updates() == 0)
            || (frame + level as u64).is_multiple_of(every)
    }

    /// One frame: each cascade that is due updates. Returns its timings
    /// (None for cascades that skipped this frame).
    pub fn update(&mut self, backend: &B) -> Result<Vec<Option<UpdateTimings>>, VolumeError> {
        let frame = self.frame;
        let due: Vec<bool> = (0..self.volumes.len())
            .map(|l| self.due(l, frame))
            .collect();
        let mut out = Vec::with_capacity(self.volumes.len());
        for (volume, due) in self.volumes.iter_mut().zip(due) {
            out.push(if due {
                Some(volume.update(backend)?)
            } else {
                None
            });
        }
        self.frame += 1;
        Ok(out)
    }

    /// Every cascade follows `point` (see [`ProbeVolume::scroll_to`]).
    pub fn scroll_to(&mut self, point: [f32; 3]) -> Result<(), VolumeError> {
        for v in &mut self.volumes {
            v.scroll_to(point)?;
        }
        Ok(())
    }

    pub fn set_instances(
        &mut self,
        backend: &B,
        instances: &[Instance],
    ) -> Result<(), VolumeError> {
        self.volumes
            .iter_mut()
            .try_for_each(|v| v.set_instances(backend, instances))
    }

    pub fn set_lights(&mut self, backend: &B, lights: &[Light]) -> Result<(), VolumeError> {
        self.volumes
            .iter_mut()
            .try_for_each(|v| v.set_lights(backend, lights))
    }

    pub fn set_materials(
        &mut self,
        backend: &B,
        materials: &[Material],
    ) -> Result<(), VolumeError> {
        self.volumes
            .iter_mut()
            .try_for_each(|v| v.set_materials(backend, materials))
    }

    /// Irradiance at surface points, blended across cascades: one gather
    /// pass per cascade, finest first, in one submission.
    pub fn gather(
        &self,
        backend: &B,
        points: &[([f32; 3], [f32; 3], [f32; 3])],
    ) -> Result<Vec<[f32; 3]>, VolumeError> {
        if points.is_empty() {
            return Ok(Vec::new());
        }
        let (input, output) = gather_buffers(backend, points)?;
        let passes: Vec<_> = self
            .volumes
            .iter()
            .map(|v| v.gather_pass(&input, &output, points.len()))
            .collect();
        backend.run(&passes)?;
        read_gathered(backend, &output)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_out_of_range_are_refused_by_name() {
        assert!(CascadeSettings::default().validate().is_ok());
        let refused = |s: CascadeSettings, want: &str| match s.validate() {
            Err(VolumeError::Setting { what, .. }) => assert_eq!(what, want),
            other => panic!("{want}: {other:?}"),
        };
        let d = CascadeSettings::default();
        refused(CascadeSettings { levels: 0, ..d }, "cascade levels");
        refused(CascadeSettings { levels: 17, ..d }, "cascade levels");
        refused(
            CascadeSettings {
                levels: usize::MAX,
                ..d
            },
            "cascade levels",
        );
        assert!(CascadeSettings { levels: 16, ..d }.validate().is_ok());
        refused(CascadeSettings { scale: 1.0, ..d }, "cascade scale");
        refused(
            CascadeSettings {
                scale: f32::NAN,
                ..d
            },
            "cascade scale",
        );
        refused(CascadeSettings { band: -1.0, ..d }, "cascade band");
        refused(
            CascadeSettings {
                coarse_every: 0,
                ..d
            },
            "coarse_every",
        );
    }
}
