//! `cargo xtask bench sweep [--quick] [--scene S] [--time-on all|none|B,..]`: speed
//! against error. On cornell, two_rooms and a small maze it varies rays per
//! probe, probe spacing, the self-shadow k, encodings, hysteresis, visibility and adaptive ray
//! budgets (half and a third of the base's rays) one at a time
//! from a base setting, converges each volume, and measures against the
//! path-traced ground truth: relative RMSE (with its 95% interval), its
//! split over 32 more frames into bias (the mean's error) and noise, the
//! leak ratio on two_rooms, and flicker. Baselines: classic probes (no
//! visibility) and flat ambient (the best constant irradiance, an optimistic
//! stand-in for any flat term). Device time per update comes from GPU
//! timestamps on every backend named by --time-on (default all present).
//! The rays axis (the base, 32 rays, the budgets) is also timed
//! interleaved on the error backend, trace and whole update, each with its
//! speed-up over the base and that ratio's spread (`interleaved.rs`), and
//! each budget is set against each fixed point of that axis: dominated or
//! not, by that timing and a frame's expected error (`dominance.rs`).
//!
//! Writes target/ddgi/sweep.json, sweep.md (a table), sweep.png and
//! sweep.svg (time against error, Pareto front per scene),
//! sweep-study.{png,svg} (the convergence study: bias against rays and
//! against probes, beside each scene's flat ambient), the base
//! setting's per-point values (sweep-<scene>-base-points.json), and prints
//! the Pareto fronts. `--scene NAME` (repeatable) limits the scenes. A
//! benchmark: nothing here asserts.

mod args;
mod case;
mod dominance;
mod interleaved;
mod plot;
mod report;
mod rows;
mod study_plot;

pub use args::SweepArgs;

use anyhow::Context as _;
use case::Case;
use rows::{mark_pareto, Report, Row, Timing};

use crate::measure::Measure;
use crate::util::spread;
use ddgi::backend::Backend;
use ddgi::encoding::Encoding;
use ddgi::metrics::{
    bias_and_noise, flicker, leak_ratio, leak_ratio_of_truth, relative_rmse, updates_to_converge,
};
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::{builtin, Scene};
use ddgi::shade::EmitterMode;
use ddgi::volume::{Bias, RayBudget, VolumeSettings};
use ddgi_targets::Target;
use std::time::Instant;

/// A scene of the sweep: its name, how to build it, its three spacings.
type SceneChoice = (&'static str, fn() -> Scene, [f32; 3]);

/// One point of the sweep: a name and what differs from the base.
#[derive(Clone)]
struct Config {
    label: String,
    spacing: f32,
    settings: VolumeSettings,
    /// An adaptive ray budget of this many rays per probe on average (of
    /// settings.rays_per_probe at most); None: fixed.
    budget_mean: Option<u32>,
    /// The budget's probes rest on their floor after this many blend
    /// windows untouched (`RayBudget::rest_after_windows`); infinity: never.
    rest_after_windows: f32,
}

impl Config {
    /// The settings on `grid`: a budget as eval's `--ray-budget` makes it.
    fn settings_on(&self, grid: &ddgi::volume::ProbeGrid) -> anyhow::Result<VolumeSettings> {
        let budget = self
            .budget_mean
            .map(|mean| crate::eval::budget_of(mean, &self.settings, grid.probe_count()))
            .transpose()
            .map_err(|e| anyhow::anyhow!("{}: {e}", self.label))?
            .map(|b| RayBudget {
                rest_after_windows: self.rest_after_windows,
                ..b
            });
        Ok(VolumeSettings {
            ray_budget: budget,
            ..self.settings
        })
    }

    /// Whether this point's probes come to rest (a budget that rests).
    fn rests(&self) -> bool {
        self.budget_mean.is_some() && self.rest_after_windows.is_finite()
    }

    /// Updates until every probe is at rest: its windows, and one more.
    fn updates_to_rest(&self) -> u32 {
        if !self.rests() {
            return 0;
        }
        let window = 1.0 / (1.0 - f64::from(self.settings.hysteresis));
        (f64::from(self.rest_after_windows) * window).ceil() as u32 + 1
    }

    /// Updates to converge: from dark at the base's hysteresis, or for a
    /// budget that rests, to rest and then again at the hysteresis its
    /// probes blend with at rest, h^(floor / mean) (the blend's rule over
    /// rotated rays), since at rest they remember longer.
    fn converge_updates(&self) -> u32 {
        let h = self.settings.hysteresis;
        match self.budget_mean {
            Some(mean) if self.rests() => {
                let fixed = self.settings.traced_fixed_rays();
                let floor = crate::eval::EVAL_MIN_ROTATED_RAYS as f32;
                let resting = h.powf(floor / mean.saturating_sub(fixed).max(1) as f32);
                self.updates_to_rest() + updates_for(resting)
            }
            _ => updates_for(h),
        }
    }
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
        budget_mean: None,
        rest_after_windows: f32::INFINITY,
    };
    let mut out = vec![with("base".into(), base)];
    let rays: &[u32] = if quick {
        &[32, 512]
    } else {
        &[32, 64, 256, 512, 1024]
    };
    // Without relocation or classification the base traces no fixed ray
    // (volume.rs, traced_fixed_rays): every row's rays all rotate.
    for &r in rays {
        out.push(with(
            format!("rays {r}"),
            VolumeSettings {
                rays_per_probe: r,
                ..base
            },
        ));
    }
    for s in [coarse, fine] {
        out.push(Config {
            label: format!("spacing {s} m"),
            spacing: s,
            settings: base,
            budget_mean: None,
            rest_after_windows: f32::INFINITY,
        });
    }
    // The self-shadow offset reads the irradiance 0.75 k x spacing off the
    // surface: a smaller k lowers that bias at coarse spacings and reads
    // worse at the finest (kernels/README.md, "The second bias").
    out.push(with(
        "self-shadow k 0.1".into(),
        VolumeSettings {
            bias: Bias::SelfShadow { k: 0.1 },
            ..base
        },
    ));
    // Adaptive budgets under the base's 128: a half, a third and a quarter
    // of its rays (the quarter beside the fixed 32 at the same mean cost).
    for mean in [64, 43, 32] {
        out.push(Config {
            label: format!("ray budget {mean} of {}", base.rays_per_probe),
            budget_mean: Some(mean),
            ..with(String::new(), base)
        });
    }
    // Budgets whose probes rest on their 8-ray floor once no event has
    // touched them for REST_WINDOWS windows: the fixed 32's and the
    // base's noise at the floor's cost, in a scene that stays still.
    for mean in [32, base.rays_per_probe] {
        out.push(Config {
            label: format!(
                "ray budget {mean} of {}, at rest after {REST_WINDOWS} windows",
                base.rays_per_probe
            ),
            budget_mean: Some(mean),
            rest_after_windows: REST_WINDOWS,
            ..with(String::new(), base)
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
        "emitters seen by rays".into(),
        VolumeSettings {
            emitters: EmitterMode::SeenByRays,
            ..base
        },
    ));
    out.push(with(
        "classic probes (no visibility)".into(),
        VolumeSettings {
            visibility: false,
            ..base
        },
    ));
    out
}

/// The sweep's budgets that rest do so after this many blend windows (54
/// updates at the base's h 0.85): past the bounces' build-up from dark
/// (cornell and the maze within 5% after 26-33 updates, two_rooms 55).
const REST_WINDOWS: f32 = 8.0;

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

/// The frames over which flicker, bias and noise are measured, after
/// convergence: as many as eval's --frames, well past (1 + h) / (1 - h)
/// = 12 at the base hysteresis (`bias_and_noise`).
const FLICKER_FRAMES: usize = 32;

/// One configuration converged on one case (on the error backend).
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

impl Converge<'_> {
    fn run<B: Backend>(self, backend: &B) -> anyhow::Result<Converged> {
        let (case, config) = (self.case, self.config);
        let grid = case.grid(config.spacing);
        let mut volume = ProbeVolume::new(backend, &case.scene, grid, config.settings_on(&grid)?)?;
        let at: Vec<_> = case.points.iter().map(|&(p, n)| (p, n, n)).collect();
        let updates = config.converge_updates();
        let mut curve = Vec::new();
        let mut irradiance = Vec::new();
        let length = if self.curve {
            CURVE_LENGTH * updates
        } else {
            updates
        };
        for update in 1..=length {
            volume.update(backend)?;
            if self.curve {
                curve.push(mean_of(&volume.gather(backend, &at)?));
            }
            if update == updates {
                irradiance = volume.gather(backend, &at)?;
            }
        }
        let mut flicker_series = Vec::new();
        for _ in 0..FLICKER_FRAMES {
            volume.update(backend)?;
            flicker_series.push(volume.gather(backend, &at)?);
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

pub fn run(o: SweepArgs) -> anyhow::Result<()> {
    let error_backend = Target::AshVulkanSpirv;
    error_backend.probe().map_err(|e| {
        anyhow::anyhow!("the sweep measures error on {}: {e}", error_backend.name())
    })?;
    let timing: Vec<Target> = o
        .time_on
        .0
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
        // 1 m, half a corridor: at 2 m (one probe per corridor cell) the
        // probes average the sunlit and the shadowed half of each corridor,
        // which was the maze's bias floor (0.062, flat in rays).
        ("maze", || builtin::maze(2_000), [1.0, 2.0, 0.7]),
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
    let mut rays_axis = Vec::new();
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
        // per channel for everything else, in each emitter mode (sampled:
        // the emitters' direct light is exact and only the rest is flat).
        for mode in EmitterMode::ALL {
            let indirect = case.truth_indirect(mode);
            let flat: [f64; 3] = std::array::from_fn(|c| {
                indirect.iter().map(|t| t.mean[c]).sum::<f64>() / case.truth.len() as f64
            });
            let flat_values: Vec<[f32; 3]> = case
                .direct(mode)
                .iter()
                .map(|d| std::array::from_fn(|c| d[c] + flat[c] as f32))
                .collect();
            rows.push(Row {
                relative_rmse: Some(relative_rmse(&flat_values, &case.truth).into()),
                leak_ratio: leak(&flat_values),
                ..Row::unmeasured(
                    case.name,
                    format!("flat ambient (best constant), emitters {}", mode.name()),
                )
            });
        }
        let all_configs = configs(case.spacings, o.quick);
        if timing.contains(&error_backend) {
            let axis: Vec<&Config> = all_configs
                .iter()
                .filter(|c| interleaved::on_rays_axis(&c.label))
                .collect();
            let grid = case.grid(axis[0].spacing);
            let backend = error_backend.open_for_timing()?;
            rays_axis.extend(interleaved::time(
                &backend,
                case.name,
                &case.scene,
                grid,
                &axis,
            )?);
        }
        for config in all_configs {
            let started = Instant::now();
            let is_base = config.label == "base";
            let done = Converge {
                case,
                config: &config,
                curve: is_base,
            }
            .run(&error_backend.open()?)?;
            if is_base {
                report::dump_points(case, &done.irradiance)?;
                let tail = &done.curve[done.curve.len().saturating_sub(FLICKER_FRAMES)..];
                let steady = tail.iter().sum::<f64>() / tail.len().max(1) as f64;
                convergence.push((
                    case.name.to_string(),
                    updates_to_converge(&done.curve, steady, 0.05),
                ));
            }
            let mut timings = Vec::new();
            for target in &timing {
                let samples = Measure {
                    scene: &case.scene,
                    grid: case.grid(config.spacing),
                    settings: config.settings_on(&case.grid(config.spacing))?,
                    points: &[],
                    samples: SAMPLES,
                    warm_up: config.updates_to_rest() as usize,
                    prepare: &|_| Ok(()),
                }
                .time_on(*target)?;
                let median = |v: &[f64]| spread(v.to_vec()).map(|s| s.median);
                timings.push(Timing {
                    backend: target.name().into(),
                    device_ms: median(&samples.device[3]),
                    host_ms: median(&samples.host_ms),
                    wall_ms: median(&samples.wall_ms),
                });
            }
            let grid = case.grid(config.spacing);
            let mode = config.settings.emitters;
            let shaded = crate::eval::shaded(&done.irradiance, case.direct(mode));
            let frames: Vec<_> = done
                .flicker_series
                .iter()
                .map(|f| crate::eval::shaded(f, case.direct(mode)))
                .collect();
            let split = bias_and_noise(&frames, &case.truth, config.settings.hysteresis);
            let row = Row {
                scene: case.name.into(),
                config: config.label.clone(),
                probes: grid.probe_count(),
                rays_per_probe: config.budget_mean.unwrap_or(config.settings.rays_per_probe),
                updates: config.converge_updates(),
                relative_rmse: Some(relative_rmse(&shaded, &case.truth).into()),
                relative_rmse_indirect: Some(
                    relative_rmse(&done.irradiance, &case.truth_indirect(mode)).into(),
                ),
                leak_ratio: leak(&shaded),
                bias: Some(split.bias.into()),
                noise: Some(split.noise),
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
    let dir = crate::util::root().join("target/ddgi");
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let dominance = dominance::pairs(&rows, &rays_axis);
    let report = Report {
        error_backend: error_backend.name().into(),
        truth_paths: paths,
        truth_leak_ratio: truth_leak,
        convergence,
        rows,
        rays_axis,
        dominance,
    };
    let json = serde_json::to_string_pretty(&report)?;
    std::fs::write(dir.join("sweep.json"), json)
        .with_context(|| format!("writing {}", dir.join("sweep.json").display()))?;
    std::fs::write(dir.join("sweep.md"), report::markdown(&report))
        .with_context(|| format!("writing {}", dir.join("sweep.md").display()))?;
    plot::plot(&report.rows, &dir.join("sweep.png"), &dir.join("sweep.svg"))?;
    study_plot::plot(
        &report.rows,
        &dir.join("sweep-study.png"),
        &dir.join("sweep-study.svg"),
    )?;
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
    print!(
        "{}",
        interleaved::markdown(&report.error_backend, &report.rays_axis)
    );
    print!("{}", dominance::markdown(&report.dominance));
    println!(
        "wrote {}/sweep.{{json,md,png,svg}} and sweep-study.{{png,svg}}",
        dir.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rays_axis_starts_at_the_base_and_holds_every_budget() {
        for quick in [true, false] {
            let all = configs([1.0; 3], quick);
            let axis: Vec<&str> = all
                .iter()
                .filter(|c| interleaved::on_rays_axis(&c.label))
                .map(|c| c.label.as_str())
                .collect();
            assert_eq!(axis[0], "base", "the ratios are to the first");
            let budgets = all.iter().filter(|c| c.budget_mean.is_some()).count();
            assert_eq!(
                axis.iter().filter(|l| l.starts_with("ray budget")).count(),
                budgets
            );
            assert!(
                axis.contains(&"rays 32") && !axis.contains(&"rays 512"),
                "{axis:?}"
            );
            assert!(axis.iter().all(|l| {
                let c = all.iter().find(|c| c.label == *l).expect("a config");
                c.spacing == all[0].spacing
            }));
        }
    }

    #[test]
    fn every_sweep_point_keeps_a_rotated_ray() {
        for c in [true, false].into_iter().flat_map(|q| configs([1.0; 3], q)) {
            let s = c.settings;
            assert!(s.traced_fixed_rays() < s.rays_per_probe, "{}", c.label);
        }
    }
}
