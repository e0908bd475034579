//! The probe-ray workloads of `bench trace`, which its CPU anchor
//! (anchor.rs) traces too.

use anyhow::Context as _;
use ddgi::scene::Scene;
use ddgi::volume::{ProbeGrid, VolumeSettings};

/// One volume over a scene: probes inside its bounds, `rays` per probe.
pub struct Workload {
    pub name: String,
    pub scene: Scene,
    pub grid: ProbeGrid,
    pub settings: VolumeSettings,
}

impl Workload {
    pub fn new(name: &str, scene: Scene, probes_per_axis: u32, rays: u32) -> anyhow::Result<Self> {
        let (scene, _) = scene
            .validate()
            .map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
        let (lo, hi) = scene.bounds().context("no geometry")?;
        let spacing: [f32; 3] =
            std::array::from_fn(|k| (hi[k] - lo[k]) / (probes_per_axis + 1) as f32);
        let grid = ProbeGrid {
            origin: std::array::from_fn(|k| lo[k] + spacing[k]),
            spacing,
            counts: [probes_per_axis; 3],
        };
        let settings = VolumeSettings {
            rays_per_probe: rays,
            ..Default::default()
        };
        Ok(Self {
            name: name.into(),
            scene,
            grid,
            settings,
        })
    }

    pub fn rays(&self) -> u32 {
        self.grid.probe_count() * self.settings.rays_per_probe
    }
}
