//! `eval --scene dynamic --dynamic`: the built-in moving world played frame
//! by frame (the cube crossing the Cornell box, its light off for
//! DYNAMIC_DARK, one update per frame), each measured frame against a
//! path-traced truth of that frame. After `--updates` frames of warm-up
//! the next `--frames` are gathered. With `--ray-budget R` two runs share
//! the truth: the adaptive budget (R rays per probe on average, at most
//! `--rays`, events reaching one cell) and a fixed R rays per probe, the
//! same mean cost; without it, one run of `--rays` each.
//!
//! A frame's error is the RMSE of the shaded irradiance (probes plus the
//! frame's direct light) over the points, relative to the truth's RMS over
//! the measured frames: one scale for every frame, dark ones (truth 0)
//! included. Each run restarts the volume when the light goes off, as the
//! demo does; the budget's events also touch the probes near the cube and
//! the lamp (ProbeVolume::set_instances / set_materials).

use super::{direct_at, shaded, Point, Traced};
use ddgi::backend::Backend;
use ddgi::metrics::{rmse_relative_to, Interval};
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::builtin::{self, DYNAMIC_DARK, DYNAMIC_PERIOD};
use ddgi::scene::Scene;
use ddgi::shade::EmitterMode;
use ddgi::truth::pathtrace::{Estimate, PathTracer, TruthSettings};
use ddgi::volume::{ProbeGrid, VolumeSettings};
use serde_json::{json, Value};

/// One run's frames: the probes' irradiance at each point, and the trace.
struct Run {
    name: String,
    frames: Vec<Vec<[f32; 3]>>,
    traced: Traced,
}

/// The scene as it stands at `frame`.
fn scene_at(scene: &Scene, frame: u64) -> Scene {
    let (instances, materials) = builtin::dynamic_frame(scene, frame);
    Scene {
        instances,
        materials,
        ..scene.clone()
    }
}

/// The sampled points, less those on the moving cube (the last instance)
/// where it starts: its surfaces do not stay put.
pub fn static_points(scene: &Scene, points: Vec<Point>) -> Vec<Point> {
    let Some(cube) = scene
        .instances
        .last()
        .and_then(|i| scene.instance_bounds(i, |_| true))
    else {
        return points;
    };
    let on_cube =
        |p: &[f32; 3]| (0..3).all(|k| cube.0[k] - 1e-3 <= p[k] && p[k] <= cube.1[k] + 1e-3);
    points.into_iter().filter(|(p, _, _)| !on_cube(p)).collect()
}

/// Play `settings` over the frames `0..warmup + measured` on `backend`,
/// gathering the last `measured`.
fn play<B: Backend>(
    backend: &B,
    scene: &Scene,
    grid: ProbeGrid,
    settings: VolumeSettings,
    points: &[Point],
    (warmup, measured): (u64, u64),
) -> anyhow::Result<(Vec<Vec<[f32; 3]>>, Traced)> {
    let mut volume = ProbeVolume::new(backend, scene, grid, settings)?;
    let mut frames = Vec::new();
    let mut traced = Traced::new();
    for frame in 0..warmup + measured {
        let (instances, materials) = builtin::dynamic_frame(scene, frame);
        volume.set_instances(backend, &instances)?;
        if materials != volume.scene().materials {
            volume.set_materials(backend, &materials)?;
        }
        if frame % DYNAMIC_PERIOD == DYNAMIC_DARK.start {
            volume.restart();
        }
        let t = volume.update(backend)?;
        if frame >= warmup {
            frames.push(volume.gather(backend, points)?);
            traced.add(&t, &volume, backend)?;
        }
    }
    Ok((frames, traced))
}

/// What `eval --dynamic` needs beyond a backend.
pub struct Dynamic<'a> {
    pub scene: &'a Scene,
    pub grid: ProbeGrid,
    pub settings: VolumeSettings,
    /// The fixed rays per probe of the same mean cost, with a budget.
    pub fixed_rays: Option<u32>,
    pub points: &'a [Point],
    pub warmup: u64,
    pub measured: u64,
    pub truth: TruthSettings,
    pub emitters: EmitterMode,
}

impl Dynamic<'_> {
    /// Run, print the summary to stderr, return the per-frame JSON.
    pub fn run<B: Backend>(self, backend: &B) -> anyhow::Result<Value> {
        let frames: Vec<u64> = (self.warmup..self.warmup + self.measured).collect();
        let at: Vec<_> = self.points.iter().map(|(p, n, _)| (*p, *n)).collect();
        let started = std::time::Instant::now();
        let (mut truth, mut direct) = (Vec::new(), Vec::new());
        for &frame in &frames {
            let now = scene_at(self.scene, frame);
            truth.push(PathTracer::new(&now).irradiance_at(&at, &self.truth));
            direct.push(direct_at(&now, self.points, self.emitters));
        }
        eprintln!(
            "truth of {} frames at {} points: {:.1} s",
            frames.len(),
            at.len(),
            started.elapsed().as_secs_f64()
        );
        if truth
            .iter()
            .flatten()
            .any(|t| !t.mean.iter().chain(&t.std_error).all(|c| c.is_finite()))
        {
            return Err(anyhow::anyhow!("the path-traced truth is not finite"));
        }
        let energy = truth
            .iter()
            .flatten()
            .flat_map(|t| t.mean)
            .map(|m| m * m)
            .sum::<f64>()
            / frames.len() as f64;
        let span = (self.warmup, self.measured);
        let mut runs = Vec::new();
        let mut configs = vec![self.settings];
        if let Some(rays) = self.fixed_rays {
            configs.push(VolumeSettings {
                rays_per_probe: rays,
                ray_budget: None,
                ..self.settings
            });
        }
        for settings in configs {
            let name = match settings.ray_budget {
                Some(b) => {
                    let mean = b.total / self.grid.probe_count();
                    format!("budget {mean} of {}", settings.rays_per_probe)
                }
                None => format!("fixed {}", settings.rays_per_probe),
            };
            let (gathered, traced) =
                play(backend, self.scene, self.grid, settings, self.points, span)?;
            runs.push(Run {
                name,
                frames: gathered,
                traced,
            });
        }
        let errors: Vec<Vec<Interval>> = runs
            .iter()
            .map(|run| {
                run.frames
                    .iter()
                    .zip(&truth)
                    .zip(&direct)
                    .map(|((probes, t), d)| rmse_relative_to(&shaded(probes, d), t, energy))
                    .collect()
            })
            .collect();
        report(&runs, &errors, self.measured);
        Ok(per_frame_json(&frames, &truth, &runs, &errors))
    }
}

/// Each run's mean, lit-frame and worst error, trace time and rays, and
/// how the first run's frames compare with the second's.
fn report(runs: &[Run], errors: &[Vec<Interval>], measured: u64) {
    let n = measured as f64;
    for (run, e) in runs.iter().zip(errors) {
        let mean = e.iter().map(|i| i.value).sum::<f64>() / n;
        let worst = e.iter().map(|i| i.value).fold(0.0, f64::max);
        let ms = |ns: Option<f64>| ns.map_or("-".into(), |v| format!("{:.3}", v / n * 1e-6));
        eprintln!(
            "{}: error per frame mean {mean:.4}, worst {worst:.4}; trace {} ms per update (allocation {} ms), {:.0} rays",
            run.name,
            ms(run.traced.trace),
            ms(run.traced.budget),
            run.traced.rays / n
        );
    }
    if let [a, b] = errors {
        let lower = a.iter().zip(b).filter(|(x, y)| x.value <= y.value).count();
        let worse = a.iter().zip(b).filter(|(x, y)| x.lo > y.hi).count();
        let better = a.iter().zip(b).filter(|(x, y)| x.hi < y.lo).count();
        eprintln!(
            "{} against {}: lower in {lower} of {measured} frames; outside both 95% intervals, worse in {worse}, better in {better}",
            runs[0].name, runs[1].name
        );
    }
}

fn per_frame_json(
    frames: &[u64],
    truth: &[Vec<Estimate>],
    runs: &[Run],
    errors: &[Vec<Interval>],
) -> Value {
    let items: Vec<Value> = frames
        .iter()
        .enumerate()
        .map(|(i, &frame)| {
            let mut methods = serde_json::Map::new();
            for (run, e) in runs.iter().zip(errors) {
                methods.insert(
                    run.name.clone(),
                    json!({ "error": e[i].value, "lo": e[i].lo, "hi": e[i].hi }),
                );
            }
            let mean = truth[i]
                .iter()
                .map(|t| t.mean.iter().sum::<f64>() / 3.0)
                .sum::<f64>()
                / truth[i].len().max(1) as f64;
            json!({
                "frame": frame,
                "light": !DYNAMIC_DARK.contains(&(frame % DYNAMIC_PERIOD)),
                "truth_mean": mean,
                "methods": methods,
            })
        })
        .collect();
    Value::Array(items)
}
