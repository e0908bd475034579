//! `eval --scene dynamic --dynamic`: the built-in moving world played frame
//! by frame (the cube crossing the Cornell box, its light off for
//! DYNAMIC_DARK, one update per frame), each measured frame against a
//! path-traced truth of that frame. After `--updates` frames of warm-up
//! the next `--frames` are gathered. With `--ray-budget R` two runs share
//! the truth: the adaptive budget (R rays per probe on average, at most
//! `--rays`, events reaching one cell) and a fixed R rays per probe, the
//! same mean cost; without it, one run of `--rays` each. With `--seeds N`
//! each run is played N times, the rays' rotations seeded apart: a frame's
//! error is their mean, and the budget against the fixed count is judged
//! by the paired difference over seeds, which holds the runs' own noise.
//!
//! A frame's error is the RMSE of the shaded irradiance (probes plus the
//! frame's direct light) over the points, relative to the truth's RMS over
//! the measured frames: one scale for every frame, dark ones (truth 0)
//! included. Each run restarts the volume when the light goes off, as the
//! demo does; the budget's events also touch the probes near the cube and
//! the lamp (ProbeVolume::set_instances / set_materials).

use super::{direct_at, shaded, Point, Traced};
use ddgi::backend::Backend;
use ddgi::metrics::{paired_difference, rmse_relative_to, Interval};
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::builtin::{self, DYNAMIC_DARK, DYNAMIC_PERIOD};
use ddgi::scene::Scene;
use ddgi::shade::EmitterMode;
use ddgi::truth::pathtrace::{Estimate, PathTracer, TruthSettings};
use ddgi::volume::{ProbeGrid, VolumeSettings};
use serde_json::{json, Value};

/// One run's name and trace over every seed.
struct Run {
    name: String,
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
    /// Plays of each run, seeded `settings.seed`, `+ 1`, ...
    pub seeds: u32,
}

impl Dynamic<'_> {
    /// Play `settings` over the frames `0..warmup + measured` on `backend`,
    /// gathering the last `measured`: each one's error by `measure` (its
    /// index among them, the probes' irradiance at each point), its trace
    /// into `traced`. Only the errors are kept, so more seeds cost no memory
    /// but theirs.
    fn play<B: Backend>(
        &self,
        backend: &B,
        settings: VolumeSettings,
        measure: &dyn Fn(usize, &[[f32; 3]]) -> Interval,
        traced: &mut Traced,
    ) -> anyhow::Result<Vec<Interval>> {
        let mut volume = ProbeVolume::new(backend, self.scene, self.grid, settings)?;
        let mut errors = Vec::new();
        for frame in 0..self.warmup + self.measured {
            let (instances, materials) = builtin::dynamic_frame(self.scene, frame);
            volume.set_instances(backend, &instances)?;
            if materials != volume.scene().materials {
                volume.set_materials(backend, &materials)?;
            }
            if frame % DYNAMIC_PERIOD == DYNAMIC_DARK.start {
                volume.restart();
            }
            let t = volume.update(backend)?;
            if frame >= self.warmup {
                let gathered = volume.gather(backend, self.points)?;
                errors.push(measure(errors.len(), &gathered));
                traced.add(&t, &volume, backend)?;
            }
        }
        Ok(errors)
    }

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
        let measure = |i: usize, probes: &[[f32; 3]]| {
            rmse_relative_to(&shaded(probes, &direct[i]), &truth[i], energy)
        };
        let mut runs = Vec::new();
        // errors[run][seed][frame]
        let mut errors: Vec<Vec<Vec<Interval>>> = Vec::new();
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
            let mut traced = Traced::new();
            let mut seeds = Vec::new();
            for k in 0..self.seeds {
                let seeded = VolumeSettings {
                    seed: settings.seed.wrapping_add(u64::from(k)),
                    ..settings
                };
                let started = std::time::Instant::now();
                let run = self.play(backend, seeded, &measure, &mut traced)?;
                seeds.push(run);
                if self.seeds > 1 {
                    let s = started.elapsed().as_secs_f64();
                    eprintln!("{name}, seed {} of {}: {s:.1} s", k + 1, self.seeds);
                }
            }
            runs.push(Run { name, traced });
            errors.push(seeds);
        }
        // Each frame's verdict, once, for the summary and the JSON.
        let comparisons: Vec<Comparison> = match errors.as_slice() {
            [a, b] => (0..frames.len()).map(|i| compare(a, b, i)).collect(),
            _ => Vec::new(),
        };
        report(&runs, &errors, &comparisons, &frames);
        Ok(per_frame_json(
            &frames,
            &truth,
            &runs,
            &errors,
            &comparisons,
        ))
    }
}

/// Frame `i` of one run: its seeds' errors and truth intervals, averaged.
fn mean_over_seeds(seeds: &[Vec<Interval>], i: usize) -> Interval {
    let n = seeds.len().max(1) as f64;
    let mean = |f: fn(&Interval) -> f64| seeds.iter().map(|s| f(&s[i])).sum::<f64>() / n;
    Interval {
        value: mean(|x| x.value),
        lo: mean(|x| x.lo),
        hi: mean(|x| x.hi),
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Verdict {
    Worse,
    Better,
    Even,
}

/// A frame's verdict, with the paired difference it rests on (None over one
/// seed).
type Comparison = (Verdict, Option<Interval>);

/// How frame `i` of the first run compares with the second's. Over one
/// seed, by the truth's intervals (worse: outside both); over several, by
/// the 95% interval of the paired difference over seeds, with the
/// difference itself.
pub(super) fn compare(a: &[Vec<Interval>], b: &[Vec<Interval>], i: usize) -> Comparison {
    let values = |run: &[Vec<Interval>]| run.iter().map(|s| s[i].value).collect::<Vec<_>>();
    let (above, below, difference) = match paired_difference(&values(a), &values(b)) {
        Some(d) => (d.lo > 0.0, d.hi < 0.0, Some(d)),
        None => (a[0][i].lo > b[0][i].hi, a[0][i].hi < b[0][i].lo, None),
    };
    let verdict = match (above, below) {
        (true, _) => Verdict::Worse,
        (_, true) => Verdict::Better,
        _ => Verdict::Even,
    };
    (verdict, difference)
}

/// Each run's mean and worst error per frame (over its seeds), trace time
/// and rays, and how the first run's frames compare with the second's.
fn report(runs: &[Run], errors: &[Vec<Vec<Interval>>], comparisons: &[Comparison], frames: &[u64]) {
    let n = frames.len() as f64;
    let seeds = errors.first().map_or(1, Vec::len);
    let updates = n * seeds as f64;
    for (run, e) in runs.iter().zip(errors) {
        let per_frame: Vec<f64> = (0..frames.len())
            .map(|i| mean_over_seeds(e, i).value)
            .collect();
        let mean = per_frame.iter().sum::<f64>() / n;
        let worst = per_frame.iter().copied().fold(0.0, f64::max);
        let ms = |ns: Option<f64>| ns.map_or("-".into(), |v| format!("{:.3}", v / updates * 1e-6));
        eprintln!(
            "{}: error per frame mean {mean:.4}, worst {worst:.4} ({seeds} seeds); trace {} ms per update (allocation {} ms), {:.0} rays",
            run.name,
            ms(run.traced.trace),
            ms(run.traced.budget),
            run.traced.rays / updates
        );
    }
    if let [a, b] = errors {
        let lower = (0..frames.len())
            .filter(|&i| mean_over_seeds(a, i).value <= mean_over_seeds(b, i).value)
            .count();
        let count = |v: Verdict| comparisons.iter().filter(|c| c.0 == v).count();
        let worse: Vec<u64> = frames
            .iter()
            .zip(comparisons)
            .filter(|(_, c)| c.0 == Verdict::Worse)
            .map(|(f, _)| *f)
            .collect();
        let rule = if seeds > 1 {
            format!("by the paired difference over {seeds} seeds (95%)")
        } else {
            "outside both 95% intervals".into()
        };
        eprintln!(
            "{} against {}: lower in {lower} of {} frames; {rule}, worse in {} {worse:?}, better in {}",
            runs[0].name,
            runs[1].name,
            frames.len(),
            count(Verdict::Worse),
            count(Verdict::Better)
        );
    }
}

fn per_frame_json(
    frames: &[u64],
    truth: &[Vec<Estimate>],
    runs: &[Run],
    errors: &[Vec<Vec<Interval>>],
    comparisons: &[Comparison],
) -> Value {
    let items: Vec<Value> = frames
        .iter()
        .enumerate()
        .map(|(i, &frame)| {
            let mut methods = serde_json::Map::new();
            for (run, e) in runs.iter().zip(errors) {
                let m = mean_over_seeds(e, i);
                let seeds: Vec<f64> = e.iter().map(|s| s[i].value).collect();
                methods.insert(
                    run.name.clone(),
                    json!({ "error": m.value, "lo": m.lo, "hi": m.hi, "seeds": seeds }),
                );
            }
            let comparison = comparisons.get(i).map_or(Value::Null, |(verdict, d)| {
                json!({
                    "verdict": format!("{verdict:?}").to_lowercase(),
                    "difference": d.map(|d| json!({ "value": d.value, "lo": d.lo, "hi": d.hi })),
                })
            });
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
                "comparison": comparison,
            })
        })
        .collect();
    Value::Array(items)
}
