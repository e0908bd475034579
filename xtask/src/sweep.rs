//! `cargo xtask bench sweep [--quick] [--scene S] [--time-on all|none|B,..]`: speed
//! against error. On cornell, two_rooms and a small maze it varies rays per
//! probe, probe spacing, encodings, hysteresis and visibility one at a time
//! from a base setting, converges each volume, and measures against the
//! path-traced ground truth: relative RMSE (with its 95% interval), the
//! leak ratio on two_rooms, and flicker. Baselines: classic probes (no
//! visibility) and flat ambient (the best constant irradiance, an optimistic
//! stand-in for any flat term). Device time per update comes from GPU
//! timestamps on every backend named by --time-on (default all present).
//!
//! Writes target/ddgi/sweep.json, sweep.md (a table), sweep.png and
//! sweep.svg (time against error, Pareto front per scene), the base
//! setting's per-point values (sweep-<scene>-base-points.json), and prints
//! the Pareto fronts. `--scene NAME` (repeatable) limits the scenes. A
//! benchmark: nothing here asserts.

use crate::bench_kernels::{spread, Measure};
use crate::sweep_args::parse;
use crate::sweep_plot;
use ddgi::backend::Backend;
use ddgi::encoding::Encoding;
use ddgi::metrics::{
    flicker, free_points, leak_ratio, leak_ratio_of_truth, relative_rmse, surface_points,
    updates_to_converge, Interval,
};
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::{builtin, Scene};
use ddgi::truth::pathtrace::{Estimate, PathTracer, TruthSettings};
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_conformance::{OnBackend, Target};
use serde::Serialize;
use std::time::Instant;

type Point = ([f32; 3], [f32; 3]);

/// One scene with its measuring points and their ground truth.
pub struct Case {
    pub name: &'static str,
    pub scene: Scene,
    lo: [f32; 3],
    hi: [f32; 3],
    /// Probe spacing of the base setting, and the coarse and fine ones.
    spacings: [f32; 3],
    pub points: Vec<Point>,
    pub truth: Vec<Estimate>,
    /// The truth less its direct part: what the probes alone must match.
    truth_indirect: Vec<Estimate>,
    /// Direct light at each point, added to the probes' irradiance.
    pub direct: Vec<[f32; 3]>,
    /// two_rooms: indices of the points in the closed and in the lit room.
    rooms: Option<(Vec<usize>, Vec<usize>)>,
}

fn inside(p: [f32; 3], lo: [f32; 3], hi: [f32; 3]) -> bool {
    (0..3).all(|k| lo[k] - 1e-3 <= p[k] && p[k] <= hi[k] + 1e-3)
}

impl Case {
    fn new(
        name: &'static str,
        scene: Scene,
        spacings: [f32; 3],
        paths: u32,
    ) -> Result<Self, String> {
        let (scene, _) = scene.validate().map_err(|e| format!("{name}: {e}"))?;
        let (lo, hi) = scene.bounds().ok_or("no geometry")?;
        let mut points = surface_points(&scene, 96, 11);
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
        let truth_indirect = truth
            .iter()
            .map(|t| Estimate {
                mean: std::array::from_fn(|c| t.mean[c] - t.direct[c]),
                direct: [0.0; 3],
                ..*t
            })
            .collect();
        let at: Vec<_> = points.iter().map(|&(p, n)| (p, n, n)).collect();
        let direct = crate::eval::direct_at(&scene, &at);
        Ok(Self {
            name,
            scene,
            lo,
            hi,
            spacings,
            points,
            truth,
            truth_indirect,
            direct,
            rooms,
        })
    }

    fn grid(&self, spacing: f32) -> ProbeGrid {
        let counts =
            std::array::from_fn(|k| (((self.hi[k] - self.lo[k]) / spacing).round() as u32).max(2));
        ProbeGrid::cell_centres(self.lo, self.hi, counts)
    }
}

/// A scene of the sweep: its name, how to build it, its three spacings.
type SceneChoice = (&'static str, fn() -> Scene, [f32; 3]);

/// One point of the sweep: a name and what differs from the base.
#[derive(Clone)]
struct Config {
    label: String,
    spacing: f32,
    settings: VolumeSettings,
}

fn base_settings() -> VolumeSettings {
    VolumeSettings {
        rays_per_probe: 128,
        hysteresis: 0.85,
        ..Default::default()
    }
}

fn configs(spacings: [f32; 3], quick: bool) -> Vec<Config> {
    let base = base_settings();
    let [spacing, coarse, fine] = spacings;
    let with = |label: String, settings: VolumeSettings| Config {
        label,
        spacing,
        settings,
    };
    let mut out = vec![with("base".into(), base)];
    let rays: &[u32] = if quick {
        &[32, 512]
    } else {
        &[32, 64, 256, 512, 1024]
    };
    for &r in rays {
        // A volume needs a rotated ray (volume.rs, fixed_rays): at or below
        // the base's fixed rays, a quarter of the rays are fixed instead.
        let (label, fixed_rays) = if r > base.fixed_rays {
            (format!("rays {r}"), base.fixed_rays)
        } else {
            (format!("rays {r} ({} fixed)", r / 4), r / 4)
        };
        out.push(with(
            label,
            VolumeSettings {
                rays_per_probe: r,
                fixed_rays,
                ..base
            },
        ));
    }
    for s in [coarse, fine] {
        out.push(Config {
            label: format!("spacing {s} m"),
            spacing: s,
            settings: base,
        });
    }
    if !quick {
        for e in [Encoding::F16, Encoding::R11G11B10F, Encoding::Rgb9e5] {
            out.push(with(
                format!("irradiance {e:?}"),
                VolumeSettings {
                    irradiance_encoding: e,
                    ..base
                },
            ));
        }
        out.push(with(
            "distance F16".into(),
            VolumeSettings {
                distance_encoding: Encoding::F16,
                ..base
            },
        ));
        for h in [0.7, 0.95] {
            out.push(with(
                format!("hysteresis {h}"),
                VolumeSettings {
                    hysteresis: h,
                    ..base
                },
            ));
        }
    }
    out.push(with(
        "classic probes (no visibility)".into(),
        VolumeSettings {
            visibility: false,
            ..base
        },
    ));
    out
}

/// Updates to converge from a dark volume: 0.1% of the start left at
/// hysteresis h, within 48..200. Each update also adds a bounce, so closed
/// rooms need the long end (two_rooms at 32 updates still read 17% low).
fn updates_for(h: f32) -> u32 {
    let n = (0.001f64.ln() / f64::from(h).ln()).ceil();
    (n as u32).clamp(48, 200)
}

/// The convergence curve runs this many times longer, and its steady
/// state is the mean of its last FLICKER_FRAMES updates.
const CURVE_LENGTH: u32 = 3;

/// The frames over which flicker is measured, after convergence.
const FLICKER_FRAMES: usize = 8;

struct Converge<'a> {
    case: &'a Case,
    config: &'a Config,
    /// Also gather after every update (the convergence curve).
    curve: bool,
}

struct Converged {
    irradiance: Vec<[f32; 3]>,
    flicker_series: Vec<Vec<[f32; 3]>>,
    /// Mean irradiance over the points after each update.
    curve: Vec<f64>,
}

fn mean_of(values: &[[f32; 3]]) -> f64 {
    let n = values.len().max(1) as f64;
    values
        .iter()
        .map(|v| v.iter().map(|&c| f64::from(c)).sum::<f64>() / 3.0)
        .sum::<f64>()
        / n
}

impl OnBackend for Converge<'_> {
    type Output = Result<Converged, String>;
    fn run<B: Backend>(self, backend: &B) -> Self::Output {
        let (case, config) = (self.case, self.config);
        let err = |e: ddgi::probe_volume::VolumeError| e.to_string();
        let grid = case.grid(config.spacing);
        let mut volume =
            ProbeVolume::new(backend, &case.scene, grid, config.settings).map_err(err)?;
        let at: Vec<_> = case.points.iter().map(|&(p, n)| (p, n, n)).collect();
        let updates = updates_for(config.settings.hysteresis);
        let mut curve = Vec::new();
        let mut irradiance = Vec::new();
        let length = if self.curve {
            CURVE_LENGTH * updates
        } else {
            updates
        };
        for update in 1..=length {
            volume.update(backend).map_err(err)?;
            if self.curve {
                curve.push(mean_of(&volume.gather(backend, &at).map_err(err)?));
            }
            if update == updates {
                irradiance = volume.gather(backend, &at).map_err(err)?;
            }
        }
        let mut flicker_series = Vec::new();
        for _ in 0..FLICKER_FRAMES {
            volume.update(backend).map_err(err)?;
            flicker_series.push(volume.gather(backend, &at).map_err(err)?);
        }
        Ok(Converged {
            irradiance,
            flicker_series,
            curve,
        })
    }
}

/// Timed updates per backend and configuration (after bench's warm-up).
const SAMPLES: usize = 5;

/// A metric with its 95% interval, as written to sweep.json.
#[derive(Serialize, Clone, Copy)]
pub struct Ci {
    pub value: f64,
    pub lo: f64,
    pub hi: f64,
}

impl From<Interval> for Ci {
    fn from(i: Interval) -> Self {
        Self {
            value: i.value,
            lo: i.lo,
            hi: i.hi,
        }
    }
}

#[derive(Serialize, Clone)]
pub struct Timing {
    pub backend: String,
    /// The whole update, from GPU timestamps.
    pub device_ms: Option<f64>,
    /// Recording and submitting it on the host.
    pub host_ms: Option<f64>,
    /// The update call, waiting included.
    pub wall_ms: Option<f64>,
}

#[derive(Serialize, Clone)]
pub struct Row {
    pub scene: String,
    pub config: String,
    pub probes: u32,
    pub rays_per_probe: u32,
    pub updates: u32,
    /// Of the irradiance a renderer shades with: direct light + probes.
    pub relative_rmse: Option<Ci>,
    /// Of the probes' part alone, against the truth less its direct part.
    pub relative_rmse_indirect: Option<Ci>,
    pub leak_ratio: Option<f64>,
    pub flicker: Option<f64>,
    /// Device time per update on the error backend (the plot's x axis).
    pub device_ms: Option<f64>,
    pub timings: Vec<Timing>,
    pub pareto: bool,
}

#[derive(Serialize)]
pub struct Report {
    pub error_backend: String,
    pub truth_paths: u32,
    pub truth_leak_ratio: Option<Ci>,
    pub convergence: Vec<(String, Option<usize>)>,
    pub rows: Vec<Row>,
}

/// Mark the rows of each scene that no other row of it beats on both
/// device time and error.
fn mark_pareto(rows: &mut [Row]) {
    let key = |r: &Row| Some((r.device_ms?, r.relative_rmse?.value));
    let all: Vec<_> = rows.iter().map(|r| (r.scene.clone(), key(r))).collect();
    for (i, row) in rows.iter_mut().enumerate() {
        let Some((t, e)) = all[i].1 else { continue };
        row.pareto = !all.iter().enumerate().any(|(j, (scene, other))| {
            j != i
                && *scene == row.scene
                && other.is_some_and(|(t2, e2)| t2 <= t && e2 <= e && (t2 < t || e2 < e))
        });
    }
}

pub fn run(args: &[&str]) -> Result<(), String> {
    let o = parse(args)?;
    let error_backend = Target::AshVulkanSpirv;
    error_backend
        .probe()
        .map_err(|e| format!("the sweep measures error on {}: {e}", error_backend.name()))?;
    let timing: Vec<Target> = o
        .time_on
        .iter()
        .copied()
        .filter(|t| t.probe().is_ok())
        .collect();
    let paths = if o.quick { 512 } else { 2048 };
    eprintln!("ground truth: {paths} paths per point ...");
    let all: [SceneChoice; 3] = [
        ("cornell", builtin::cornell, [0.09, 0.14, 0.046]),
        (
            "two_rooms",
            || builtin::two_rooms(builtin::TWO_ROOMS_WALL),
            [0.7, 1.0, 0.5],
        ),
        ("maze", || builtin::maze(2_000), [2.0, 3.0, 1.5]),
    ];
    let mut cases = Vec::new();
    for (name, scene, spacings) in all {
        if o.scenes.is_empty() || o.scenes.iter().any(|s| s == name) {
            cases.push(Case::new(name, scene(), spacings, paths)?);
        }
    }
    let mut rows = Vec::new();
    let mut convergence = Vec::new();
    let mut truth_leak = None;
    for case in &cases {
        if let Some((closed, lit)) = &case.rooms {
            let pick = |idx: &[usize]| idx.iter().map(|&i| case.truth[i]).collect::<Vec<_>>();
            truth_leak = Some(leak_ratio_of_truth(&pick(closed), &pick(lit)).into());
        }
        let leak = |values: &[[f32; 3]]| {
            case.rooms.as_ref().map(|(closed, lit)| {
                let pick = |idx: &[usize]| idx.iter().map(|&i| values[i]).collect::<Vec<_>>();
                leak_ratio(&pick(closed), &pick(lit))
            })
        };
        // Flat ambient: direct light plus the least-squares best constant
        // per channel for everything else.
        let flat: [f64; 3] = std::array::from_fn(|c| {
            case.truth_indirect.iter().map(|t| t.mean[c]).sum::<f64>() / case.truth.len() as f64
        });
        let flat_values: Vec<[f32; 3]> = case
            .direct
            .iter()
            .map(|d| std::array::from_fn(|c| d[c] + flat[c] as f32))
            .collect();
        rows.push(Row {
            scene: case.name.into(),
            config: "flat ambient (best constant)".into(),
            probes: 0,
            rays_per_probe: 0,
            updates: 0,
            relative_rmse: Some(relative_rmse(&flat_values, &case.truth).into()),
            relative_rmse_indirect: None,
            leak_ratio: leak(&flat_values),
            flicker: None,
            device_ms: None,
            timings: Vec::new(),
            pareto: false,
        });
        for config in configs(case.spacings, o.quick) {
            let started = Instant::now();
            let is_base = config.label == "base";
            let done = error_backend
                .open(Converge {
                    case,
                    config: &config,
                    curve: is_base,
                })
                .map_err(|e| e.to_string())??;
            if is_base {
                crate::sweep_report::dump_points(case, &done.irradiance)?;
                let tail = &done.curve[done.curve.len().saturating_sub(FLICKER_FRAMES)..];
                let steady = tail.iter().sum::<f64>() / tail.len().max(1) as f64;
                convergence.push((
                    case.name.to_string(),
                    updates_to_converge(&done.curve, steady, 0.05),
                ));
            }
            let mut timings = Vec::new();
            for target in &timing {
                let samples = target
                    .open_for_timing(Measure {
                        scene: &case.scene,
                        grid: case.grid(config.spacing),
                        settings: config.settings,
                        points: &[],
                        samples: SAMPLES,
                        prepare: &|_| Ok(()),
                    })
                    .map_err(|e| e.to_string())??;
                let median = |v: &[f64]| spread(v.to_vec()).map(|s| s.median);
                timings.push(Timing {
                    backend: target.name().into(),
                    device_ms: median(&samples.device[3]),
                    host_ms: median(&samples.host_ms),
                    wall_ms: median(&samples.wall_ms),
                });
            }
            let grid = case.grid(config.spacing);
            let shaded = crate::eval::shaded(&done.irradiance, &case.direct);
            let row = Row {
                scene: case.name.into(),
                config: config.label.clone(),
                probes: grid.probe_count(),
                rays_per_probe: config.settings.rays_per_probe,
                updates: updates_for(config.settings.hysteresis),
                relative_rmse: Some(relative_rmse(&shaded, &case.truth).into()),
                relative_rmse_indirect: Some(
                    relative_rmse(&done.irradiance, &case.truth_indirect).into(),
                ),
                leak_ratio: leak(&shaded),
                flicker: Some(flicker(&done.flicker_series)),
                device_ms: timings
                    .iter()
                    .find(|t| t.backend == error_backend.name())
                    .and_then(|t| t.device_ms),
                timings,
                pareto: false,
            };
            eprintln!(
                "{:<10} {:<32} rmse {:.4} (indirect {:.4}) leak {} ({:.0} s)",
                row.scene,
                row.config,
                row.relative_rmse.map_or(f64::NAN, |r| r.value),
                row.relative_rmse_indirect.map_or(f64::NAN, |r| r.value),
                row.leak_ratio.map_or("-".into(), |l| format!("{l:.4}")),
                started.elapsed().as_secs_f64()
            );
            rows.push(row);
        }
    }
    mark_pareto(&mut rows);
    let dir = crate::root().join("target/ddgi");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let report = Report {
        error_backend: error_backend.name().into(),
        truth_paths: paths,
        truth_leak_ratio: truth_leak,
        convergence,
        rows,
    };
    let json = serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?;
    std::fs::write(dir.join("sweep.json"), json).map_err(|e| e.to_string())?;
    std::fs::write(dir.join("sweep.md"), crate::sweep_report::markdown(&report))
        .map_err(|e| e.to_string())?;
    sweep_plot::plot(&report.rows, &dir.join("sweep.png"), &dir.join("sweep.svg"))?;
    println!(
        "Pareto front (device ms per update on {} vs relative RMSE):",
        report.error_backend
    );
    for r in report.rows.iter().filter(|r| r.pareto) {
        println!(
            "  {:<10} {:<32} {:>9.2} ms  {:.4}",
            r.scene,
            r.config,
            r.device_ms.unwrap_or(f64::NAN),
            r.relative_rmse.map_or(f64::NAN, |e| e.value)
        );
    }
    println!("wrote {}/sweep.{{json,md,png,svg}}", dir.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_sweep_point_keeps_a_rotated_ray() {
        for c in [true, false].into_iter().flat_map(|q| configs([1.0; 3], q)) {
            let s = c.settings;
            assert!(s.fixed_rays < s.rays_per_probe, "{}", c.label);
        }
    }
}
