//! `cargo xtask eval --scene <builtin | file.gltf> --points points.json
//! [--updates N] [--backend B] [--probes nx,ny,nz] [--rays R]
//! [--hysteresis h] [--sky r,g,b] [--emitters sampled|seen-by-rays]
//! [--frames N] [--spacing s] [--gamma g] [--distance-exponent p]
//! [--irradiance-res N] [--bias-k k] [--adaptive-threshold t|off]
//! [--ray-budget R] [--truth [--paths N] [--truth-error r]]
//! [--dynamic [--seeds N]] [--seed S] [--relocate] [--classify]
//! [--cascades N] [--scroll-to x,y,z]`: converge a volume
//! over the scene and print, as JSON, the irradiance (W/m^2, pi convention)
//! at each point.
//!
//! `--relocate` / `--classify` turn on probe relocation / classification;
//! stderr then reports the active fraction. stderr always reports the
//! trace's mean device time over the `--frames` updates (with the budget's
//! allocation, when there is one). `--ray-budget R` spends R rays per
//! probe on average, at most `--rays` each, by an adaptive budget
//! (`ddgi::volume::RayBudget`: 8 rotated rays at least, age priority
//! EVAL_AGE_PRIORITY); `--ray-budget` equal to `--rays` traces the same
//! rays as none, compacted (inactive probes take no thread).
//! `--dynamic` plays the built-in `dynamic` scene frame by frame against a
//! truth of each frame (eval/dynamic.rs; it always path-traces).
//! `--cascades N` converges N nested cascades (the coarsest spans the
//! scene like the single volume would, each finer one halves the spacing)
//! centred on the scene, or on `--scroll-to`'s point; `--scroll-to` on a
//! single volume converges it, scrolls it toward the point and converges
//! it again. A scene `two_rooms:T` is two_rooms with walls T metres thick;
//! for two_rooms stderr also reports the leak ratio (points in the closed
//! room over points in the lit one).
//!
//! `--truth` also path-traces each point on the CPU (src/truth/
//! pathtrace/: a first batch of N paths, default 1024, then batches sized
//! from the error so far while the standard error is still above
//! `--truth-error r` of the mean, default 1%, up to TRUTH_MAX_PATHS; with
//! r 0, exactly N, default 4096) and adds "truth": {"E", "se", "direct",
//! "paths"} (the mean, its standard error, the punctual lights' exact
//! part of the mean, the paths traced) and "rel_diff" ((E - truth) / truth per
//! channel, null where the truth is 0); the relative RMSE over all points,
//! with its 95% interval, goes to stderr, and its split over the
//! `--frames` updates after `--updates` (each gathered; "E" is the last):
//! bias, the relative RMSE of their mean, and noise, their spread.
//!
//! points.json is a list of {"p": [x, y, z], "n": [x, y, z]} (and
//! optionally "v": [x, y, z], toward the viewer), or
//! `surface:N` (N points uniform by area on the scene's surfaces) or
//! `air:N` (N points in the air inside the bounds); the output is
//! the same list with "E": [r, g, b] added (and "E_mean", its mean over
//! the `--frames` updates): the direct irradiance
//! ("E_direct", shadow rays on the CPU, as a renderer adds it: the
//! punctual lights and, with `--emitters sampled`, the default, the
//! emissive triangles) plus the probes' (the gather kernel: sky, every
//! bounce, and emitters when seen by rays).
//! Without "v" the viewer is taken along the
//! normal (v = n); v moves the point off the surface with the self-shadow
//! bias. By default the volume's cells span the scene bounds
//! (probes at cell centres; `--spacing s` makes them cubes of side s, at
//! least 2 and at most 128 per axis), surface points that face out of the
//! bounds are left out unless no other is found, the sky is black for files and the built-in
//! scene's own for built-ins. glTF units: a directional light gives
//! irradiance = color x intensity, a point light intensity = color x
//! intensity (W/sr), emission is emissiveFactor x strength (radiance).
//!
//! Every value is bounded (crate::args reads them; a refusal names the
//! flag, the value and the rule; eval/flags.rs): --updates
//! 1..=MAX_UPDATES, --rays 1..=MAX_RAYS (with --relocate or --classify the
//! volume refuses a count that leaves no rotated ray), --paths 1..=MAX_PATHS,
//! --truth-error in [0, 1], --probes
//! 1..=MAX_PROBES_PER_AXIS each, --cascades 1..=MAX_CASCADES, N in
//! surface:N / air:N and the points in a file 1..=MAX_POINTS,
//! --hysteresis in [0, ddgi::volume::MAX_HYSTERESIS], --sky finite and
//! at least 0, --scroll-to finite. A result that is not finite (an
//! irradiance, a leak ratio, an RMSE) fails the run rather than print NaN.

mod dynamic;
mod flags;
mod points;

use crate::scene::Resolved;
use ddgi::backend::Backend;
use ddgi::bvh::SceneBvh;
use ddgi::cascades::{CascadeSettings, Cascades};
use ddgi::metrics::{bias_and_noise, frame_means, leak_ratio, relative_rmse};
use ddgi::probe_volume::{ProbeVolume, UpdateTimings};
use ddgi::reference::shade::{direct_irradiance, pcg_hash, sampled_emitters};
use ddgi::scene::Scene;
use ddgi::shade::{EmitterMode, ShadeBuffers};
use ddgi::truth::pathtrace::{PathTracer, Refine, TruthSettings};
use ddgi::volume::{Bias, ProbeGrid, RayBudget, VolumeSettings};
pub use flags::{EvalArgs, EVAL_MIN_ROTATED_RAYS};
use flags::{EVAL_AGE_PRIORITY, MAX_PROBES_PER_AXIS, TRUTH_FIRST_PATHS, TRUTH_MAX_PATHS};
use points::Point;
use serde_json::{json, Value};

/// Device time (ns) and rays over the gathered updates; a time is None
/// when the backend had none for some update.
struct Traced {
    trace: Option<f64>,
    budget: Option<f64>,
    rays: f64,
}

impl Traced {
    fn new() -> Self {
        Self {
            trace: Some(0.0),
            budget: Some(0.0),
            rays: 0.0,
        }
    }

    /// One more update: its device times and the rays `volume` traced.
    fn add<B: Backend>(
        &mut self,
        t: &UpdateTimings,
        volume: &ProbeVolume<B>,
        backend: &B,
    ) -> anyhow::Result<()> {
        self.trace = self.trace.zip(t.trace_ns).map(|(a, b)| a + b);
        self.budget = self.budget.zip(t.budget_ns).map(|(a, b)| a + b);
        let rays = volume.ray_counts(backend)?;
        self.rays += rays.iter().map(|&r| f64::from(r)).sum::<f64>();
        Ok(())
    }
}

/// One evaluation's inputs: a volume (or cascades) to converge and the
/// points to gather at.
struct Eval<'a> {
    scene: &'a Scene,
    grid: ProbeGrid,
    settings: VolumeSettings,
    updates: u32,
    /// After `updates`, this many more, each gathered (the last is what a
    /// renderer shades with; their mean splits bias from noise).
    frames: u32,
    points: &'a [Point],
    cascades: usize,
    scroll_to: Option<[f32; 3]>,
}

/// Cells of side about `spacing` spanning `lo..hi`, probes at their
/// centres: the same spacing on every axis, each axis 2 (the layers
/// trilinear weights need, even on a flat scene's short axis) to
/// MAX_PROBES_PER_AXIS cells. eval's `--spacing` and the sweep's grids.
pub fn cube_cells(lo: [f32; 3], hi: [f32; 3], spacing: f32) -> ProbeGrid {
    let counts = std::array::from_fn(|k| {
        ((hi[k] - lo[k]) / spacing)
            .round()
            .clamp(2.0, MAX_PROBES_PER_AXIS as f32) as u32
    });
    ProbeGrid::cell_centres(lo, hi, counts)
}

/// Shadow rays per point toward sampled emitters in eval's direct term:
/// 64 x 64 on a jittered grid, far below the truth's noise, as a renderer
/// that takes a few per pixel and denoises converges to.
pub const EVAL_EMITTER_STRATA: u32 = 64;

/// Direct irradiance at each point from the punctual lights and, with
/// `mode` Sampled, the emitters, with shadow rays (lib/shade.wgsl's CPU
/// twin). Probes hold everything else (sky, bounces, and emitters seen by
/// rays); a renderer adds this term itself, as DDGI does.
pub fn direct_at(scene: &Scene, points: &[Point], mode: EmitterMode) -> Vec<[f32; 3]> {
    direct_with(&SceneBvh::build(scene), scene, points, mode)
}

fn direct_with(
    bvh: &SceneBvh,
    scene: &Scene,
    points: &[Point],
    mode: EmitterMode,
) -> Vec<[f32; 3]> {
    let shade = ShadeBuffers::from_scene(scene, mode);
    points
        .iter()
        .enumerate()
        .map(|(i, (p, n, _))| {
            let lights = direct_irradiance(bvh, &shade, *p, *n);
            let seed = pcg_hash(i as u32);
            let emitters = sampled_emitters(bvh, &shade, *p, *n, seed, EVAL_EMITTER_STRATA);
            std::array::from_fn(|c| lights[c] + emitters[c])
        })
        .collect()
}

/// What a renderer shades with: the probes' irradiance plus direct light.
pub fn shaded(probes: &[[f32; 3]], direct: &[[f32; 3]]) -> Vec<[f32; 3]> {
    probes
        .iter()
        .zip(direct)
        .map(|(a, b)| std::array::from_fn(|c| a[c] + b[c]))
        .collect()
}

impl Eval<'_> {
    /// The probes' irradiance at each point after each of the last
    /// `frames` updates, converged on `backend`.
    fn run<B: Backend>(self, backend: &B) -> anyhow::Result<Vec<Vec<[f32; 3]>>> {
        let first_frame = self.updates;
        let total = self.updates + self.frames;
        let mut frames = Vec::new();
        if self.cascades > 1 {
            let g = &self.grid;
            let centre = self.scroll_to.unwrap_or(std::array::from_fn(|k| {
                g.origin[k] + 0.5 * g.spacing[k] * (g.counts[k] - 1) as f32
            }));
            // cascades <= MAX_CASCADES (parse): the power cannot overflow.
            let finest = g.spacing.map(|s| s / 2f32.powi(self.cascades as i32 - 1));
            let settings = CascadeSettings {
                levels: self.cascades,
                ..Default::default()
            };
            let mut c = Cascades::new(
                backend,
                self.scene,
                centre,
                g.counts,
                finest,
                self.settings,
                settings,
            )?;
            for update in 0..total {
                c.update(backend)?;
                if update >= first_frame {
                    frames.push(c.gather(backend, self.points)?);
                }
            }
            eprintln!(
                "{} cascades around {centre:?}, finest spacing {finest:?}",
                self.cascades
            );
            return Ok(frames);
        }
        let mut volume = ProbeVolume::new(backend, self.scene, self.grid, self.settings)?;
        let mut last = Default::default();
        // With a scroll target: converge, scroll, then the gathered run
        // converges the moved volume again.
        let scrolled = match self.scroll_to {
            Some(point) => {
                for _ in 0..self.updates {
                    volume.update(backend)?;
                }
                Some(volume.scroll_to(point)?)
            }
            None => None,
        };
        let mut traced = Traced::new();
        for update in 0..total {
            last = volume.update(backend)?;
            if update >= first_frame {
                frames.push(volume.gather(backend, self.points)?);
                traced.add(&last, &volume, backend)?;
            }
        }
        if let Some(cells) = scrolled {
            eprintln!(
                "scrolled {cells:?} cells: origin now {:?}",
                volume.grid().origin
            );
        }
        if self.settings.relocation || self.settings.classification {
            let c = volume.probe_census(backend)?;
            eprintln!(
                "probes: {} of {} active ({:.1}%), {} relocated",
                c.active,
                c.probes,
                100.0 * c.active_fraction(),
                c.relocated
            );
        }
        if let Some(ns) = last.trace_ns {
            eprintln!("last update: trace {:.3} ms on the device", ns * 1e-6);
        }
        if let (Some(trace), Some(budget)) = (traced.trace, traced.budget) {
            let n = f64::from(self.frames);
            eprintln!(
                "trace over the last {} updates: {:.3} ms each on the device (allocation {:.3} ms), {:.0} rays each",
                self.frames,
                trace / n * 1e-6,
                budget / n * 1e-6,
                traced.rays / n
            );
        }
        Ok(frames)
    }
}

pub fn run(o: EvalArgs) -> anyhow::Result<()> {
    let resolved = Resolved::new(&o.scene, o.sky)?;
    let scene = &resolved.scene;
    let (lo, hi) = scene.bounds().unwrap_or(([-1.0; 3], [1.0; 3]));
    let grid = match o.spacing {
        Some(s) => cube_cells(lo, hi, s),
        None => ProbeGrid::cell_centres(lo, hi, o.probes),
    };
    eprintln!("probes {:?}, spacing {:?} m", grid.counts, grid.spacing);
    let mut settings = VolumeSettings {
        rays_per_probe: o.rays,
        hysteresis: o.hysteresis,
        relocation: o.relocate,
        classification: o.classify,
        emitters: o.emitters,
        gamma: o.gamma,
        distance_exponent: o.distance_exponent,
        adaptive_threshold: o.adaptive_threshold,
        irradiance_res: o.irradiance_res,
        seed: o.seed,
        bias: o
            .bias_k
            .map_or(VolumeSettings::default().bias, |k| Bias::SelfShadow { k }),
        ..Default::default()
    };
    settings.ray_budget = o
        .ray_budget
        .map(|mean| budget_of(mean, &settings, grid.probe_count()))
        .transpose()
        .map_err(|e| anyhow::anyhow!(e))?
        .map(|b| RayBudget {
            rest_after_windows: o.rest_after,
            ..b
        });
    // Air points face nothing nearer than half a cell: see free_points.
    let clearance = 0.5 * grid.spacing.iter().copied().fold(f32::MAX, f32::min);
    let (list, points) = points::points(&o.points, &resolved, (lo, hi), clearance)?;
    if o.dynamic {
        return run_dynamic(&o, scene, grid, settings, points);
    }
    let job = Eval {
        scene,
        grid,
        settings,
        updates: o.updates,
        frames: o.frames,
        points: &points,
        cascades: o.cascades,
        scroll_to: o.scroll_to,
    };
    let frames = job.run(&o.backend.open()?)?;
    let direct = direct_with(&resolved.bvh, scene, &points, o.emitters);
    let shaded_frames: Vec<_> = frames.iter().map(|f| shaded(f, &direct)).collect();
    let irradiance = shaded_frames.last().cloned().unwrap_or_default();
    for (i, (e, d)) in irradiance.iter().zip(&direct).enumerate() {
        if !e.iter().chain(d).all(|c| c.is_finite()) {
            return Err(anyhow::anyhow!(
                "point {i}: irradiance {e:?} (direct {d:?}) is not finite"
            ));
        }
    }
    if let Some(wall) = resolved.two_rooms_wall {
        let (ratio, closed, lit) = room_leak(&points, &irradiance, wall)?;
        eprintln!("leak ratio (closed / lit room, {closed} / {lit} points): {ratio:.5}");
    }
    let truth = o.truth.then(|| {
        let at: Vec<_> = points.iter().map(|(p, n, _)| (*p, *n)).collect();
        PathTracer::new(scene).irradiance_at(&at, &truth_settings(&o))
    });
    if let Some(truth) = &truth {
        if let Some(i) = truth
            .iter()
            .position(|t| !t.mean.iter().chain(&t.std_error).all(|c| c.is_finite()))
        {
            return Err(anyhow::anyhow!(
                "point {i}: the path-traced truth is not finite"
            ));
        }
        let r = relative_rmse(&irradiance, truth);
        if ![r.value, r.lo, r.hi].iter().all(|v| v.is_finite()) {
            return Err(anyhow::anyhow!(
                "relative RMSE vs the truth is not finite over {} points: the truth is 0 at every point",
                points.len()
            ));
        }
        let worst = truth
            .iter()
            .flat_map(|t| (0..3).map(|c| t.std_error[c] / t.mean[c].abs().max(f64::MIN_POSITIVE)))
            .fold(0.0, f64::max);
        let paths: u64 = truth.iter().map(|t| u64::from(t.paths)).sum();
        eprintln!(
            "truth: {:.0} paths per point on average, worst standard error {:.2}% of the mean",
            paths as f64 / truth.len().max(1) as f64,
            100.0 * worst
        );
        eprintln!(
            "relative RMSE vs the path-traced truth over {} points: {:.4} (95%: {:.4}..{:.4})",
            points.len(),
            r.value,
            r.lo,
            r.hi
        );
        let split = bias_and_noise(&shaded_frames, truth, o.hysteresis);
        eprintln!(
            "over {} more updates: bias (the mean's relative RMSE) {:.4} (95%: {:.4}..{:.4}), noise (frame-to-frame relative RMS) {:.4}",
            shaded_frames.len(),
            split.bias.value,
            split.bias.lo,
            split.bias.hi,
            split.noise
        );
    }
    let means = frame_means(&shaded_frames);
    let out: Vec<Value> = list
        .into_iter()
        .zip(irradiance)
        .enumerate()
        .map(|(i, (mut item, e))| {
            item["E"] = json!(e);
            item["E_mean"] = json!(means[i].map(|m| m as f32));
            item["E_direct"] = json!(direct[i]);
            if let Some(t) = truth.as_ref().map(|t| t[i]) {
                item["truth"] =
                    json!({ "E": t.mean, "se": t.std_error, "direct": t.direct, "paths": t.paths });
                let rel: Vec<Value> = (0..3)
                    .map(|c| {
                        let diff = (f64::from(e[c]) - t.mean[c]) / t.mean[c];
                        if diff.is_finite() {
                            json!(diff)
                        } else {
                            Value::Null
                        }
                    })
                    .collect();
                item["rel_diff"] = Value::Array(rel);
            }
            item
        })
        .collect();
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}

/// The truth's paths per point, refined to `--truth-error` when not 0.
fn truth_settings(o: &EvalArgs) -> TruthSettings {
    let refine = (o.truth_error > 0.0).then_some(Refine {
        relative_error: f64::from(o.truth_error),
        max_paths: TRUTH_MAX_PATHS,
    });
    let paths = match refine {
        Some(_) => o.paths.unwrap_or(TRUTH_FIRST_PATHS),
        None => o.paths.unwrap_or(TruthSettings::default().paths),
    };
    TruthSettings {
        paths,
        refine,
        ..Default::default()
    }
}

/// `--dynamic` (eval/dynamic.rs): only on the built-in `dynamic` scene,
/// whose frames builtin::dynamic_frame describes; the budget's events
/// reach one cell (the grid's widest spacing).
fn run_dynamic(
    o: &EvalArgs,
    scene: &Scene,
    grid: ProbeGrid,
    mut settings: VolumeSettings,
    points: Vec<Point>,
) -> anyhow::Result<()> {
    if o.scene != "dynamic" {
        return Err(anyhow::anyhow!(
            "--dynamic plays the built-in scene `dynamic` only, not {:?}",
            o.scene
        ));
    }
    if let Some(budget) = settings.ray_budget.as_mut() {
        budget.event_reach = grid.spacing.iter().copied().fold(0.0, f32::max);
    }
    let points = dynamic::static_points(scene, points);
    if points.is_empty() {
        return Err(anyhow::anyhow!(
            "--dynamic: every point lies on the moving cube"
        ));
    }
    let job = dynamic::Dynamic {
        scene,
        grid,
        settings,
        fixed_rays: o.ray_budget,
        points: &points,
        warmup: u64::from(o.updates),
        measured: u64::from(o.frames),
        truth: truth_settings(o),
        emitters: o.emitters,
        seeds: o.seeds,
    };
    let out = job.run(&o.backend.open()?)?;
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}

/// `--ray-budget mean`: `mean` rays per probe in all for a volume of
/// `settings` (its rays, and the fixed rays it traces), refused (with the
/// rule) below the floor or above `--rays` (the sweep's budgets too).
pub fn budget_of(mean: u32, settings: &VolumeSettings, probes: u32) -> Result<RayBudget, String> {
    let rays = settings.rays_per_probe;
    let fixed = settings.traced_fixed_rays();
    let floor = (fixed + EVAL_MIN_ROTATED_RAYS).min(rays);
    if !(floor..=rays).contains(&mean) {
        return Err(format!(
            "--ray-budget {mean}: must be from the floor {floor} ({fixed} fixed + {EVAL_MIN_ROTATED_RAYS} rotated rays) to --rays {rays}"
        ));
    }
    let total = u64::from(mean) * u64::from(probes);
    Ok(RayBudget {
        total: u32::try_from(total).map_err(|_| {
            format!("--ray-budget {mean}: {total} rays per update past u32 for {probes} probes")
        })?,
        min_rotated_rays: EVAL_MIN_ROTATED_RAYS,
        age_priority: EVAL_AGE_PRIORITY,
        // eval's scenes do not change while it runs (but --dynamic's).
        event_reach: 0.0,
        light_reach: f32::INFINITY,
        rest_after_windows: f32::INFINITY,
    })
}

/// two_rooms' leak ratio (closed over lit room) and the points in each;
/// refused when a room has no point or the ratio is not finite (a dark
/// lit room), rather than printed as NaN.
fn room_leak(
    points: &[Point],
    irradiance: &[[f32; 3]],
    wall: f32,
) -> anyhow::Result<(f64, usize, usize)> {
    let h = 0.5 * wall;
    // A room's own surfaces count: 1 mm of slack around each room.
    let inside = |p: &[f32; 3], lo: [f32; 3], hi: [f32; 3]| {
        (0..3).all(|k| lo[k] - 1e-3 < p[k] && p[k] < hi[k] + 1e-3)
    };
    let (mut closed, mut lit) = (Vec::new(), Vec::new());
    for ((p, _, _), e) in points.iter().zip(irradiance) {
        if inside(p, [h, 0.0, 0.0], [4.0 + h, 3.0, 4.0]) {
            closed.push(*e);
        } else if inside(p, [-4.0 - h, 0.0, 0.0], [-h, 3.0, 4.0]) {
            lit.push(*e);
        }
    }
    let counts = format!("{} / {} points", closed.len(), lit.len());
    if closed.is_empty() || lit.is_empty() {
        return Err(anyhow::anyhow!(
            "leak ratio needs points in both rooms (closed / lit: {counts})"
        ));
    }
    let ratio = leak_ratio(&closed, &lit);
    if !ratio.is_finite() {
        return Err(anyhow::anyhow!(
            "leak ratio (closed / lit: {counts}) is {ratio}: the lit room reads no light"
        ));
    }
    Ok((ratio, closed.len(), lit.len()))
}

#[cfg(test)]
mod tests;
