//! One volume timed kernel by kernel on one backend: what `bench`,
//! `bench`'s scaling fits and `bench sweep` all measure (shared by bench/
//! and sweep/, so neither folder imports the other's internals).

use anyhow::Context as _;
use ddgi::backend::Backend;
use ddgi::metrics::surface_points;
use ddgi::probe_volume::{PrepareKernel, ProbeVolume};
use ddgi::scene::Scene;
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_targets::Target;
use std::time::Instant;

/// Timed updates per measurement.
pub const SAMPLES: usize = 20;
/// Untimed updates first.
pub const WARM_UP: usize = 3;

/// One volume on cornell, at the defaults but for its size.
pub struct Workload {
    pub scene: Scene,
    pub grid: ProbeGrid,
    pub settings: VolumeSettings,
    pub points: Vec<([f32; 3], [f32; 3], [f32; 3])>,
}

impl Workload {
    /// No gather points: see [`Workload::with_gather`].
    pub fn new(scene: Scene, probes: u32, rays: u32) -> anyhow::Result<Self> {
        let (scene, _) = scene.validate()?;
        let (lo, hi) = scene.bounds().context("no geometry")?;
        Ok(Self {
            grid: ProbeGrid::cell_centres(lo, hi, [probes; 3]),
            settings: VolumeSettings {
                rays_per_probe: rays,
                ..Default::default()
            },
            scene,
            points: Vec::new(),
        })
    }

    /// Also gather at `count` surface points.
    pub fn with_gather(mut self, count: usize) -> Self {
        self.points = surface_points(&self.scene, count, 3)
            .into_iter()
            .map(|(p, n)| (p, n, n))
            .collect();
        self
    }
}

/// Device ms per kernel, host ms to record and submit, wall ms per update.
#[derive(Default)]
pub struct Samples {
    pub device: [Vec<f64>; 5],
    pub host_ms: Vec<f64>,
    pub wall_ms: Vec<f64>,
    /// The maps after the run's first 4 updates, and a gather: compared
    /// word for word between the plain and the spirv-opt kernels.
    pub fingerprint: Vec<u32>,
}

/// One volume timed: WARM_UP updates, then `samples` of each kernel and of
/// the whole update, then (with points) as many gathers.
pub struct Measure<'a> {
    pub scene: &'a Scene,
    pub grid: ProbeGrid,
    pub settings: VolumeSettings,
    /// Gather these too; none: no gather.
    pub points: &'a [([f32; 3], [f32; 3], [f32; 3])],
    pub samples: usize,
    pub prepare: &'a PrepareKernel,
}

impl<'a> Measure<'a> {
    /// The update (and the gather, if `w` has points), plain kernels.
    pub fn of(w: &'a Workload, samples: usize) -> Self {
        Self {
            scene: &w.scene,
            grid: w.grid,
            settings: w.settings,
            points: &w.points,
            samples,
            prepare: &|_| Ok(()),
        }
    }
}

impl Measure<'_> {
    /// Open `target` for timing (no validation layer) and measure on it.
    pub fn time_on(self, target: Target) -> anyhow::Result<Samples> {
        self.run(&target.open_for_timing()?)
    }

    pub fn run<B: Backend>(self, backend: &B) -> anyhow::Result<Samples> {
        let mut volume =
            ProbeVolume::new_with(backend, self.scene, self.grid, self.settings, self.prepare)?;
        let mut out = Samples::default();
        for i in 0..WARM_UP + self.samples {
            let start = Instant::now();
            let t = volume.update(backend)?;
            let wall = start.elapsed().as_secs_f64() * 1e3;
            if i == 3 {
                let maps = volume.read_maps(backend)?;
                out.fingerprint = [maps.irradiance, maps.distance].concat();
            }
            if i < WARM_UP {
                continue;
            }
            out.wall_ms.push(wall);
            if let Some(ns) = backend.last_host_ns() {
                out.host_ms.push(ns / 1e6);
            }
            let parts = [t.trace_ns, t.blend_irradiance_ns, t.blend_distance_ns];
            for (k, ns) in parts.iter().enumerate() {
                if let Some(ns) = ns {
                    out.device[k].push(ns / 1e6);
                }
            }
            if let Some(ns) = t.total_ns() {
                out.device[3].push(ns / 1e6);
            }
        }
        if !self.points.is_empty() {
            for i in 0..WARM_UP + self.samples {
                let (values, ns) = volume.gather_timed(backend, self.points)?;
                if i == 0 {
                    out.fingerprint
                        .extend(values.iter().flatten().map(|v| v.to_bits()));
                }
                if let (true, Some(ns)) = (i >= WARM_UP, ns) {
                    out.device[4].push(ns / 1e6);
                }
            }
        }
        Ok(out)
    }
}
