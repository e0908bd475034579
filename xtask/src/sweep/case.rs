//! One scene of the sweep: its measuring points (on the surfaces and in
//! the air), their path-traced ground truth and the direct light at each.

use anyhow::Context as _;
use ddgi::bvh::SceneBvh;
use ddgi::metrics::{free_points, surface_points_in_bounds};
use ddgi::scene::{builtin, Scene};
use ddgi::shade::EmitterMode;
use ddgi::truth::pathtrace::{Estimate, PathTracer, TruthSettings};
use ddgi::volume::ProbeGrid;

pub type Point = ([f32; 3], [f32; 3]);

/// One scene with its measuring points and their ground truth.
pub struct Case {
    pub name: &'static str,
    pub scene: Scene,
    pub lo: [f32; 3],
    pub hi: [f32; 3],
    /// Probe spacing of the base setting, and the coarse and fine ones.
    pub spacings: [f32; 3],
    pub points: Vec<Point>,
    pub truth: Vec<Estimate>,
    /// Direct light at each point, added to the probes' irradiance, per
    /// emitter mode (in `EmitterMode::ALL`'s order): with emitters
    /// sampled it holds their direct light too.
    direct: Vec<Vec<[f32; 3]>>,
    /// two_rooms: indices of the points in the closed and in the lit room.
    pub rooms: Option<(Vec<usize>, Vec<usize>)>,
}

fn inside(p: [f32; 3], lo: [f32; 3], hi: [f32; 3]) -> bool {
    (0..3).all(|k| lo[k] - 1e-3 <= p[k] && p[k] <= hi[k] + 1e-3)
}

impl Case {
    pub fn new(
        name: &'static str,
        scene: Scene,
        spacings: [f32; 3],
        paths: u32,
    ) -> anyhow::Result<Self> {
        let (scene, _) = scene
            .validate()
            .map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
        let (lo, hi) = scene.bounds().context("no geometry")?;
        let mut points = surface_points_in_bounds(&scene, &SceneBvh::build(&scene), 96, 11);
        // Air points face nothing nearer than half the base spacing (twice
        // the sampling bias): see metrics::free_points.
        let clearance = 0.5 * spacings[0];
        let mut rooms = None;
        if name == "two_rooms" {
            // Only points inside the rooms: the building's outside is lit by
            // the sun and says nothing about leaks.
            let h = 0.5 * builtin::TWO_ROOMS_WALL;
            let lit = ([-4.0 - h, 0.0, 0.0], [-h, 3.0, 4.0]);
            let closed = ([h, 0.0, 0.0], [4.0 + h, 3.0, 4.0]);
            let room = |p: [f32; 3]| inside(p, lit.0, lit.1) || inside(p, closed.0, closed.1);
            points.retain(|(p, _)| room(*p));
            points.extend(free_points(&scene, lit.0, lit.1, 32, 12, clearance));
            points.extend(free_points(&scene, closed.0, closed.1, 32, 13, clearance));
            let pick = |b: ([f32; 3], [f32; 3])| -> Vec<usize> {
                (0..points.len())
                    .filter(|&i| inside(points[i].0, b.0, b.1))
                    .collect()
            };
            rooms = Some((pick(closed), pick(lit)));
        } else {
            points.extend(free_points(&scene, lo, hi, 32, 12, clearance));
        }
        let settings = TruthSettings {
            paths,
            ..Default::default()
        };
        let truth = PathTracer::new(&scene).irradiance_at(&points, &settings);
        let at: Vec<_> = points.iter().map(|&(p, n)| (p, n, n)).collect();
        let direct = EmitterMode::ALL
            .iter()
            .map(|&mode| crate::eval::direct_at(&scene, &at, mode))
            .collect();
        Ok(Self {
            name,
            scene,
            lo,
            hi,
            spacings,
            points,
            truth,
            direct,
            rooms,
        })
    }

    /// The direct light a renderer adds at each point in `mode`.
    pub fn direct(&self, mode: EmitterMode) -> &[[f32; 3]] {
        let i = EmitterMode::ALL
            .iter()
            .position(|&m| m == mode)
            .unwrap_or(0);
        &self.direct[i]
    }

    /// The truth less the direct light of `mode`: what the probes alone
    /// must match (its noise is the truth's; the direct term's, from 4096
    /// shadow rays per point, is far below it).
    pub fn truth_indirect(&self, mode: EmitterMode) -> Vec<Estimate> {
        self.truth
            .iter()
            .zip(self.direct(mode))
            .map(|(t, d)| Estimate {
                mean: std::array::from_fn(|c| t.mean[c] - f64::from(d[c])),
                direct: [0.0; 3],
                ..*t
            })
            .collect()
    }

    pub fn grid(&self, spacing: f32) -> ProbeGrid {
        crate::eval::cube_cells(self.lo, self.hi, spacing)
    }
}
