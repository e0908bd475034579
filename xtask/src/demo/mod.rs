//! `cargo xtask demo`: the main job. Converges cornell and two_rooms on the
//! default backend and writes, per scene, the original talk's comparison
//! image by image: direct light only, flat ambient, classic probes (no
//! visibility), DDGI, and the path-traced ground truth; next to them a
//! probe visualisation, difference images against the truth, and an
//! index.html with the timings and errors; then the moving `dynamic`
//! scene (dynamic.rs), and the live WebGPU page (live.rs). Output:
//! target/ddgi/demo/.

mod dynamic;
mod images;
mod live;
mod report;

use crate::util::spread;
use anyhow::Context as _;
use ddgi::backend::Backend;
use ddgi::camera::{CameraParams, Indirect};
use ddgi::math::V3;
use ddgi::metrics::surface_points;
use ddgi::probe_volume::ProbeVolume;
use ddgi::reference::bvh::{self as rbvh, NO_HIT};
use ddgi::reference::camera::{primary_ray, tone_curve, tone_map};
use ddgi::scene::{builtin, Scene};
use ddgi::truth::pathtrace::{Estimate, PathTracer, TruthSettings};
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_targets::Target;
use images::{difference, side_by_side, write_png, Picture};
use indicatif::{ProgressBar, ProgressStyle};
use report::{write_index, SceneReport, Shot};
use std::path::Path;
use std::time::Instant;

/// The backend a newcomer's machine most likely has.
pub const DEFAULT_BACKEND: Target = Target::WgpuVulkanWgsl;
const UPDATES: u32 = 64;
/// Every panel's width in pixels.
const PANEL_WIDTH: u32 = 512;

/// One scene of the demo: what to converge and where to look from.
struct Setup {
    name: &'static str,
    scene: Scene,
    probes: [u32; 3],
    camera: CameraParams,
    /// two_rooms: the x that splits the lit room (x < split) from the closed one.
    split_x: Option<f32>,
}

fn setups(width: u32) -> anyhow::Result<Vec<Setup>> {
    let valid = |s: Scene| s.validate().map(|(s, _)| s).map_err(anyhow::Error::from);
    // The live page's view too (live.rs).
    let view = ddgi_conformance::webgpu::live::cornell_view(width);
    let cornell = CameraParams::look_at(
        view.eye,
        view.target,
        view.up,
        view.fov_degrees,
        view.width,
        view.height,
    )
    .context("cornell camera")?;
    // From above, with the roof cut away at y = 2.9: both rooms at once.
    let rooms = CameraParams::look_at(
        [0.0, 8.0, 2.2],
        [0.0, 0.0, 2.2],
        [0.0, 0.0, 1.0],
        40.0,
        width,
        width / 2,
    )
    .context("two_rooms camera")?
    .with_clip([0.0, 1.0, 0.0], 2.9);
    Ok(vec![
        Setup {
            name: "cornell",
            scene: valid(builtin::cornell())?,
            probes: [6, 6, 6],
            camera: CameraParams {
                exposure: view.exposure,
                ..cornell
            },
            split_x: None,
        },
        Setup {
            name: "two_rooms",
            scene: valid(builtin::two_rooms(builtin::TWO_ROOMS_WALL))?,
            // About 2.15 m apart, as games space them (DESIGN.md: 2-3 m):
            // cells straddle the 0.2 m wall, so classic probes leak.
            probes: [4, 2, 2],
            camera: CameraParams {
                exposure: 3.0,
                ..rooms
            },
            split_x: Some(0.0),
        },
    ])
}

struct Converged {
    pictures: Vec<(&'static str, Picture)>,
    update_ms: Option<f64>,
    camera_ms: Option<f64>,
}

fn settings(visibility: bool) -> VolumeSettings {
    VolumeSettings {
        rays_per_probe: 256,
        hysteresis: 0.9,
        visibility,
        ..Default::default()
    }
}

/// Converge DDGI and classic probes on `s`'s scene, then take its shots.
fn converge<B: Backend>(backend: &B, s: &Setup, bar: &ProgressBar) -> anyhow::Result<Converged> {
    let (lo, hi) = s.scene.bounds().context("no geometry")?;
    let grid = ProbeGrid::cell_centres(lo, hi, s.probes);
    let mut ddgi = ProbeVolume::new(backend, &s.scene, grid, settings(true))?;
    let mut classic = ProbeVolume::new(backend, &s.scene, grid, settings(false))?;
    let mut update_ns = Vec::new();
    for _ in 0..UPDATES {
        let t = ddgi.update(backend)?;
        update_ns.extend(t.total_ns());
        classic.update(backend)?;
        bar.inc(1);
    }
    // Flat ambient: the mean of what the probes see on the surfaces,
    // what a hand-tuned constant would aim for.
    let at: Vec<_> = surface_points(&s.scene, 2048, 5)
        .into_iter()
        .map(|(p, n)| (p, n, n))
        .collect();
    let gathered = ddgi.gather(backend, &at)?;
    let n = gathered.len().max(1) as f32;
    let ambient: [f32; 3] = std::array::from_fn(|c| gathered.iter().map(|e| e[c]).sum::<f32>() / n);
    let cam = s.camera;
    let spacing = grid.spacing.iter().copied().fold(f32::MAX, f32::min);
    let shots = [
        ("direct", false, cam.with_indirect(Indirect::None)),
        ("flat", false, cam.with_indirect(Indirect::Flat(ambient))),
        ("classic", true, cam.with_indirect(Indirect::Probes)),
        ("ddgi", false, cam.with_indirect(Indirect::Probes)),
        (
            "probes",
            false,
            CameraParams {
                probe_radius: 0.12 * spacing,
                ..cam.with_indirect(Indirect::Probes)
            },
        ),
    ];
    let mut pictures = Vec::new();
    let mut camera_ns = None;
    for (name, use_classic, camera) in shots {
        let volume = if use_classic { &mut classic } else { &mut ddgi };
        let image = volume.render(backend, &camera)?;
        camera_ns = camera_ns.or(image.device_ns);
        pictures.push((name, Picture::from_image(&image)));
        bar.inc(1);
    }
    Ok(Converged {
        pictures,
        update_ms: spread(update_ns).map(|s| s.median / 1e6),
        camera_ms: camera_ns.map(|t| t / 1e6),
    })
}

/// The truth's pixels are refined until their noise (one standard error
/// through the tone curve) is at most this many display levels of 255:
/// below the 8-bit step itself, so no noise shows. A target share of the
/// irradiance would spend most paths where the picture is dark and a
/// level is a large share.
const TRUTH_LEVELS: f64 = 1.0;
/// A pixel that has not met it after this many paths stops anyway.
const TRUTH_MAX_PATHS: u32 = 16384;

/// Each pixel's first batch, from which the next are sized, and so the
/// fewest paths a pixel takes: a first batch whose paths all missed the
/// light reads 0 with no error and would stop as a black speck (two_rooms'
/// indirectly lit room showed them at 32 paths).
const TRUTH_FIRST_PATHS: u32 = 512;

/// A pixel's noise in display levels: the largest channel's step when its
/// radiance `l` rises by one standard error of the irradiance times the
/// surface's `reflect` (albedo / pi).
fn noise_levels(exposure: f32, l: V3, reflect: V3, e: &Estimate) -> f64 {
    (0..3)
        .map(|c| {
            let sigma = reflect[c] * e.std_error[c] as f32;
            let up = tone_curve(l[c] + sigma, exposure);
            f64::from(255.0 * (up - tone_curve(l[c], exposure)))
        })
        .fold(0.0, f64::max)
}

/// How converged a truth picture is: its paths per pixel and its noise in
/// display levels, over the pixels where a surface was path traced.
#[derive(Clone, Copy, Debug)]
pub struct TruthNoise {
    pub mean_paths: f64,
    pub max_paths: u32,
    pub levels_median: f64,
    pub levels_p99: f64,
}

impl TruthNoise {
    fn measure(exposure: f32, pixels: &[TruthPixel]) -> Self {
        let mut levels: Vec<f64> = pixels
            .iter()
            .map(|p| noise_levels(exposure, p.radiance(), p.reflect, &p.estimate))
            .collect();
        levels.sort_by(f64::total_cmp);
        let at = |q: f64| {
            levels
                .get(((levels.len() as f64 - 1.0) * q) as usize)
                .copied()
        };
        let n = pixels.len().max(1) as f64;
        Self {
            mean_paths: pixels
                .iter()
                .map(|p| f64::from(p.estimate.paths))
                .sum::<f64>()
                / n,
            max_paths: pixels.iter().map(|p| p.estimate.paths).max().unwrap_or(0),
            levels_median: at(0.5).unwrap_or(0.0),
            levels_p99: at(0.99).unwrap_or(0.0),
        }
    }
}

/// One path-traced pixel: what its surface emits and reflects, and the
/// irradiance there.
struct TruthPixel {
    emission: V3,
    reflect: V3,
    estimate: Estimate,
}

impl TruthPixel {
    fn radiance(&self) -> V3 {
        std::array::from_fn(|c| self.emission[c] + self.reflect[c] * self.estimate.mean[c] as f32)
    }
}

/// The truth at each visible (point, normal, triangle), each refined from
/// TRUTH_FIRST_PATHS in batches sized from its noise until its pixel's
/// noise is at most TRUTH_LEVELS, or it has TRUTH_MAX_PATHS (point i takes
/// the streams `irradiance_at` gives it).
fn truth_pixels(setup: &Setup, tracer: &PathTracer, visible: &[(V3, V3, u32)]) -> Vec<TruthPixel> {
    use rayon::prelude::*;
    let settings = TruthSettings {
        paths: TRUTH_FIRST_PATHS,
        ..Default::default()
    };
    let exposure = setup.camera.exposure;
    visible
        .par_iter()
        .enumerate()
        .map(|(i, &(p, n, triangle))| {
            let m =
                &setup.scene.materials[tracer.bvh().triangles[triangle as usize].material as usize];
            let reflect = m.albedo.map(|a| a / std::f32::consts::PI);
            let pixel = |estimate| TruthPixel {
                emission: m.emission,
                reflect,
                estimate,
            };
            // The noise in levels is near linear in the standard error.
            let error_ratio = |e: &Estimate| {
                noise_levels(exposure, pixel(*e).radiance(), reflect, e) / TRUTH_LEVELS
            };
            let estimate =
                tracer.irradiance_until(p, n, &settings, i as u64, TRUTH_MAX_PATHS, error_ratio);
            pixel(estimate)
        })
        .collect()
}

/// The ground truth, pixel by pixel: emission + albedo / pi x the path
/// traced irradiance at the visible point (the sky where nothing is hit),
/// each pixel refined until its noise is below a display level.
fn truth_picture(setup: &Setup) -> (Picture, TruthNoise) {
    let cam = &setup.camera;
    let tracer = PathTracer::new(&setup.scene);
    let bvh = tracer.bvh();
    let mut radiance = vec![[0.0f32; 3]; cam.pixel_count()];
    let mut ids = vec![NO_HIT; cam.pixel_count()];
    let mut hit_x = vec![f32::NAN; cam.pixel_count()];
    let mut emits = vec![false; cam.pixel_count()];
    let mut visible = Vec::new();
    let mut owners = Vec::new();
    for (i, out) in radiance.iter_mut().enumerate() {
        let (origin, d) = primary_ray(cam, i as u32);
        let hit = rbvh::trace(bvh, origin, d, 1e30, false);
        ids[i] = hit.triangle;
        if hit.triangle == NO_HIT {
            *out = setup.scene.sky.radiance(d);
        } else if hit.front {
            let p = std::array::from_fn(|k| origin[k] + d[k] * hit.t);
            hit_x[i] = p[0];
            let material = bvh.triangles[hit.triangle as usize].material;
            emits[i] = setup.scene.materials[material as usize].emission != [0.0; 3];
            visible.push((p, rbvh::hit_normal(bvh, &hit), hit.triangle));
            owners.push(i);
        }
    }
    let traced = truth_pixels(setup, &tracer, &visible);
    for (i, pixel) in owners.iter().zip(&traced) {
        radiance[*i] = pixel.radiance();
    }
    let noise = TruthNoise::measure(cam.exposure, &traced);
    let rgba8 = radiance
        .iter()
        .map(|l| tone_map(*l, cam.exposure))
        .collect();
    let picture = Picture {
        width: cam.width,
        height: cam.height,
        radiance,
        ids,
        rgba8,
        hit_x,
        emits,
    };
    (picture, noise)
}

pub fn run() -> anyhow::Result<()> {
    crate::test::ensure_packages()?;
    let started = Instant::now();
    let out = crate::util::root().join("target/ddgi/demo");
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let info = DEFAULT_BACKEND.probe()?;
    println!(
        "ddgi demo on {} ({}): writing {}",
        info.backend,
        info.device,
        out.display()
    );
    let setups = setups(PANEL_WIDTH)?;
    let bar = ProgressBar::new(setups.len() as u64 * (u64::from(UPDATES) + 5));
    bar.set_style(
        ProgressStyle::with_template(
            "{msg:>24} [{bar:40}] {pos}/{len} updates and images, {elapsed}",
        )?
        .progress_chars("=> "),
    );
    let mut reports = Vec::new();
    for setup in &setups {
        bar.set_message(format!("{}: converging", setup.name));
        let converged = DEFAULT_BACKEND
            .open()
            .map_err(anyhow::Error::from)
            .and_then(|backend| converge(&backend, setup, &bar))?;
        bar.set_message(format!("{}: path tracing", setup.name));
        let truth_start = Instant::now();
        let (truth, truth_noise) = truth_picture(setup);
        let truth_seconds = truth_start.elapsed().as_secs_f64();
        let mut shots = Vec::new();
        let mut save = |file: String,
                        picture: &Picture,
                        caption: &str,
                        error: Option<f64>,
                        leak: Option<f64>|
         -> anyhow::Result<()> {
            write_png(&out.join(&file), picture)?;
            shots.push(Shot {
                file,
                caption: caption.into(),
                relative_rmse: error,
                leak_ratio: leak,
            });
            Ok(())
        };
        let leak = |p: &Picture| setup.split_x.map(|x| p.leak_ratio_with(&truth, x));
        let captions = [
            ("direct", "direct light only"),
            ("flat", "direct + flat ambient (the probes' mean)"),
            ("classic", "classic probes (no visibility)"),
            ("ddgi", "DDGI"),
        ];
        for (key, caption) in captions {
            let picture = converged
                .pictures
                .iter()
                .find(|(k, _)| *k == key)
                .map(|(_, p)| p)
                .context("missing picture")?;
            // The camera numbers triangles by the volume's BVH, the truth
            // by its own flat one: the same numbering for a static scene
            // whose volume starts flat. Where they differ, "the same
            // surface" is chance, and so are the errors.
            let same = picture.same_surfaces(&truth);
            anyhow::ensure!(
                same > 0.9,
                "{} {key}: only {:.0}% of the pixels show the truth's triangle ids; \
                 the camera's and the truth's BVHs number triangles differently",
                setup.name,
                100.0 * same
            );
            println!(
                "{} {key}: {:.1}% of the truth's surface pixels show the same triangle",
                setup.name,
                100.0 * same
            );
            let error = picture.relative_rmse(&truth);
            save(
                format!("{}-{key}.png", setup.name),
                picture,
                caption,
                Some(error),
                leak(picture),
            )?;
        }
        save(
            format!("{}-truth.png", setup.name),
            &truth,
            &format!(
                "path-traced ground truth ({:.0} paths per pixel on average, up to {}: \
                 noise {:.2} display levels of 255 at the median pixel, {:.2} at the 99th percentile)",
                truth_noise.mean_paths,
                truth_noise.max_paths,
                truth_noise.levels_median,
                truth_noise.levels_p99
            ),
            None,
            leak(&truth),
        )?;
        if let Some((_, probes)) = converged.pictures.iter().find(|(k, _)| *k == "probes") {
            save(
                format!("{}-probes.png", setup.name),
                probes,
                "DDGI with its probes as spheres",
                None,
                None,
            )?;
        }
        for key in ["classic", "ddgi"] {
            if let Some((_, p)) = converged.pictures.iter().find(|(k, _)| *k == key) {
                let diff = difference(p, &truth);
                save(
                    format!("{}-{key}-diff.png", setup.name),
                    &diff,
                    &format!("|{key} - truth| (black 0, white = the truth's brightest)"),
                    None,
                    None,
                )?;
            }
        }
        // classic | DDGI | truth in one strip: the comparison at a glance.
        let pick = |key: &str| {
            converged
                .pictures
                .iter()
                .find(|(k, _)| *k == key)
                .map(|(_, p)| p)
        };
        if let (Some(classic), Some(ddgi)) = (pick("classic"), pick("ddgi")) {
            let strip = side_by_side(&[classic, ddgi, &truth]);
            write_png(&out.join(format!("{}-strip.png", setup.name)), &strip)?;
        }
        reports.push(SceneReport {
            name: setup.name.into(),
            probes: setup.probes,
            updates: UPDATES,
            update_ms: converged.update_ms,
            camera_ms: converged.camera_ms,
            truth_seconds: Some(truth_seconds),
            shots,
        });
    }
    bar.set_message("dynamic: 120 frames");
    let camera = setups
        .first()
        .map(|s| s.camera)
        .context("no cornell camera")?;
    let dynamic = DEFAULT_BACKEND
        .open()
        .map_err(anyhow::Error::from)
        .and_then(|backend| dynamic::run(&backend, &out, camera))?;
    let lit = dynamic.mean_irradiance[59];
    let dark_after = |n: usize| dynamic.mean_irradiance[59 + n] / lit.max(1e-30);
    println!(
        "dynamic: mean surface irradiance lit {lit:.3} W/m^2; after the light goes off \
         (and the volume restarts) {:.1}% (1 frame), {:.1}% (5), {:.1}% (30)",
        100.0 * dark_after(1),
        100.0 * dark_after(5),
        100.0 * dark_after(30)
    );
    reports.push(dynamic.report);
    bar.finish_with_message("done");
    let live = live::write(&out, PANEL_WIDTH)?;
    let seconds = started.elapsed().as_secs_f64();
    write_index(&out.join("index.html"), &info, &reports, &live, seconds)?;
    for r in &reports {
        for s in &r.shots {
            let error = s.relative_rmse.map_or(String::new(), |e| {
                format!("  relative RMSE vs truth {e:.3}")
            });
            let leak = s
                .leak_ratio
                .map_or(String::new(), |l| format!("  leak ratio {l:.4}"));
            println!("  {:<28}{error}{leak}", s.file);
        }
    }
    println!(
        "wrote {} in {seconds:.0} s",
        Path::new(&out).join("index.html").display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What a converged truth picture costs: every 61st traced pixel of
    /// each setup refined as the demo does, its paths, noise and time per
    /// pixel (a report to run by hand with `--ignored --nocapture`, not a
    /// check).
    #[test]
    #[ignore]
    fn report_truth_cost_per_pixel() {
        for setup in setups(PANEL_WIDTH).unwrap() {
            let cam = &setup.camera;
            let tracer = PathTracer::new(&setup.scene);
            let mut visible = Vec::new();
            for i in (0..cam.pixel_count() as u32).step_by(61) {
                let (origin, d) = primary_ray(cam, i);
                let hit = rbvh::trace(tracer.bvh(), origin, d, 1e30, false);
                if hit.triangle != NO_HIT && hit.front {
                    let p = std::array::from_fn(|k| origin[k] + d[k] * hit.t);
                    visible.push((p, rbvh::hit_normal(tracer.bvh(), &hit), hit.triangle));
                }
            }
            let start = Instant::now();
            let pixels = truth_pixels(&setup, &tracer, &visible);
            let seconds = start.elapsed().as_secs_f64();
            let noise = TruthNoise::measure(cam.exposure, &pixels);
            let capped = pixels
                .iter()
                .filter(|p| p.estimate.paths == TRUTH_MAX_PATHS)
                .count();
            eprintln!(
                "{}: {} pixels sampled of {}, {:.0} paths per pixel on average (max {}), {capped} at the cap, \
                 noise {:.2} levels median, {:.2} p99; {:.2} ms per pixel: {:.0} s for the picture",
                setup.name,
                visible.len(),
                cam.pixel_count(),
                noise.mean_paths,
                noise.max_paths,
                noise.levels_median,
                noise.levels_p99,
                1e3 * seconds / visible.len() as f64,
                seconds * 61.0
            );
        }
    }
}
