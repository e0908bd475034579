//! Physics cases: the full update loop (ProbeVolume) on a backend, against
//! analytic ground truth, never against our own kernels.

use crate::compare::{compare_f32, Check, Tolerance};
use ddgi::backend::Backend;
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::{builtin, Material, Mesh, Scene};
use ddgi::shade::EmitterMode;
use ddgi::volume::{ProbeGrid, VolumeParams, VolumeSettings};
use std::f32::consts::PI;

cases! {
    physics_sky_only: volume("ProbeVolume::update") => |backend| sky_only(backend);
    physics_furnace: volume("ProbeVolume::update") => |backend| furnace(backend);
    physics_closed_box: volume("ProbeVolume::update") => |backend| closed_box(backend);
    physics_variability: volume("ProbeVolume::variability") => |backend| variability(backend);
}

/// Every decoded texel of every probe in `probes` (None: all), as irradiance.
pub(crate) fn texels(params: &VolumeParams, atlas: &[u32], probes: Option<&[u32]>) -> Vec<f32> {
    let encoding = params.irradiance_encoding();
    let words = encoding.words();
    let res = params.irradiance_res;
    let all: Vec<u32> = (0..params.probe_count()).collect();
    let mut out = Vec::new();
    for &probe in probes.unwrap_or(&all) {
        for y in 0..res + 2 {
            for x in 0..res + 2 {
                let i = params.atlas_texel(probe, res, [x, y]) as usize * words;
                out.extend(
                    encoding
                        .decode(&atlas[i..i + words])
                        .map(|e| e.max(0.0).powf(params.gamma)),
                );
            }
        }
    }
    out
}

/// A volume over `scene` after `updates` updates.
pub(crate) fn updated<B: Backend>(
    backend: &B,
    scene: &Scene,
    grid: ProbeGrid,
    settings: VolumeSettings,
    updates: usize,
) -> Result<ProbeVolume<B>, String> {
    let (scene, _) = scene.clone().validate().map_err(|e| e.to_string())?;
    let mut volume =
        ProbeVolume::new(backend, &scene, grid, settings).map_err(|e| e.to_string())?;
    for _ in 0..updates {
        volume.update(backend).map_err(|e| e.to_string())?;
    }
    Ok(volume)
}

fn converge<B: Backend>(
    backend: &B,
    scene: &Scene,
    grid: ProbeGrid,
    settings: VolumeSettings,
    updates: usize,
) -> Result<(VolumeParams, Vec<u32>), String> {
    let volume = updated(backend, scene, grid, settings, updates)?;
    let maps = volume.read_maps(backend).map_err(|e| e.to_string())?;
    Ok((*volume.params(), maps.irradiance))
}

/// sky_only's probes (and physics_variability's under the sky).
pub(crate) const SKY_GRID: ProbeGrid = ProbeGrid {
    origin: [-1.0; 3],
    spacing: [1.0; 3],
    counts: [3, 2, 2],
};

/// sky_only, one update: E = pi L in every texel (analytic). The ratio of
/// the two ray sums is exactly 1; pow to 1/5 and back costs a few ULP,
/// amplified 5x by the exponent: 1e-5 relative is the bound.
pub(crate) fn sky_only<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let grid = SKY_GRID;
    let settings = VolumeSettings {
        rays_per_probe: 96,
        ..Default::default()
    };
    let (params, atlas) = converge(backend, &builtin::sky_only(), grid, settings, 1)?;
    let got = texels(&params, &atlas, None);
    let want = vec![PI; got.len()];
    let tolerance = Tolerance {
        ulp: 0,
        abs: PI * 1e-5,
        reason: "analytic pi L, to 1e-5 relative",
    };
    Ok((
        vec![compare_f32(
            "every texel = pi L",
            &got,
            &want,
            tolerance,
            |i| format!("texel {}", i / 3),
        )],
        atlas,
    ))
}

/// The slab spans y in [-0.1, 0.1]; probes at y = -0.6 and 0.6, outside it.
pub(crate) const FURNACE_GRID: ProbeGrid = ProbeGrid {
    origin: [-1.5, -0.6, -1.5],
    spacing: [1.5, 1.2, 1.5],
    counts: [3, 2, 3],
};

/// furnace: a convex albedo-1 slab under a uniform sky of 1. With every
/// bounce, every direction at every unoccluded probe sees radiance 1, so
/// E = pi; our convention loses no energy. 1% after convergence.
pub(crate) fn furnace<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let grid = FURNACE_GRID;
    let settings = VolumeSettings {
        rays_per_probe: 128,
        hysteresis: 0.7,
        ..Default::default()
    };
    let (params, atlas) = converge(backend, &builtin::furnace(), grid, settings, 30)?;
    let got = texels(&params, &atlas, None);
    let want = vec![PI; got.len()];
    let tolerance = Tolerance {
        ulp: 0,
        abs: PI * 0.01,
        reason: "analytic pi with all bounces, 1%",
    };
    Ok((
        vec![compare_f32(
            "every texel -> pi",
            &got,
            &want,
            tolerance,
            |i| format!("texel {}", i / 3),
        )],
        atlas,
    ))
}

/// A closed box of albedo rho whose walls emit Le everywhere: the radiance
/// is Le / (1 - rho) everywhere inside, so E = pi Le / (1 - rho), which the
/// probes hold with emitters seen by rays. With emitters sampled they hold
/// the rest, pi Le / (1 - rho) - pi Le = pi Le rho / (1 - rho), and the
/// emitters' direct light, pi Le at a wall, is what a renderer adds.
pub(crate) fn closed_box<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let (rho, le) = (0.5f32, 1.0f32);
    let mut scene = Scene::default();
    let wall = scene.add_material(Material {
        albedo: [rho; 3],
        emission: [le; 3],
    });
    let mut mesh = Mesh {
        name: "room".into(),
        ..Mesh::default()
    };
    mesh.add_box([-1.0; 3], [1.0; 3], wall);
    // Inward-facing: reverse every triangle's winding.
    for t in &mut mesh.triangles {
        t.swap(1, 2);
    }
    scene.add_mesh(mesh);
    let grid = ProbeGrid {
        origin: [-0.5; 3],
        spacing: [1.0; 3],
        counts: [2, 2, 2],
    };
    let mut checks = Vec::new();
    let mut bits = Vec::new();
    for (mode, expected) in [
        (EmitterMode::SeenByRays, PI * le / (1.0 - rho)),
        (EmitterMode::Sampled, PI * le * rho / (1.0 - rho)),
    ] {
        let sampled = mode == EmitterMode::Sampled;
        // One shadow ray per probe ray, toward walls that meet at edges
        // where cos cos / d^2 peaks: 4x the rays and a longer mean (h 0.8)
        // keep most texels within ~15%. Each update adds a bounce, so what
        // is left to converge falls by h + (1 - h) rho = 0.9 per update:
        // 0.2% after 60, 1e-5 after 120.
        let settings = VolumeSettings {
            rays_per_probe: if sampled { 512 } else { 128 },
            hysteresis: if sampled { 0.8 } else { 0.5 },
            // Sampling reads the maps in E^(1/gamma): over texels this
            // noisy, gamma 5 reads 2.5% low (Jensen again, across texels
            // and probes; kernels/README.md): gamma 1 to test the rest.
            gamma: if sampled { 1.0 } else { 5.0 },
            emitters: mode,
            // The adaptive step judges each texel's change at gamma 1
            // against a 25% threshold, which this noise crosses, and so
            // reads it high (+2.9% over updates 30-400 on ash; kernels/
            // README.md, "The adaptive step reads skewed noise high"):
            // off, to test the estimator.
            adaptive_threshold: if sampled { f32::INFINITY } else { 0.25 },
            ..Default::default()
        };
        // Sampled: the mean over texels averaged over updates 61-151, past
        // convergence. One shadow ray per probe-ray hit has no finite
        // variance here (cos cos / d^2 grows as 1 / d^2 where walls meet),
        // so a single update's mean swings by several % (+2.7% at update
        // 80, -1.9% at 120).
        let (updates, window) = if sampled { (151, 91) } else { (40, 1) };
        let averaged_from = updates - window + 1;
        let mut volume = updated(backend, &scene, grid, settings, averaged_from - 1)?;
        let mut means = Vec::new();
        let mut maps = None;
        for _ in averaged_from..=updates {
            volume.update(backend).map_err(|e| e.to_string())?;
            let read = volume.read_maps(backend).map_err(|e| e.to_string())?;
            let got = texels(volume.params(), &read.irradiance, None);
            means.push(got.iter().map(|&e| f64::from(e)).sum::<f64>() / got.len() as f64);
            maps = Some(read.irradiance);
        }
        let (params, atlas) = (*volume.params(), maps.unwrap_or_default());
        let got = texels(&params, &atlas, None);
        let label = format!(
            "emitters {}: every texel -> pi Le / (1 - rho){}",
            mode.name(),
            if sampled { " - pi Le" } else { "" }
        );
        let (share, reason) = if sampled {
            (0.3, "analytic less the sampled pi Le; 30% for the worst of 1536 texels, one shadow ray per probe ray")
        } else {
            (0.02, "analytic pi Le / (1 - rho), 2%")
        };
        let tolerance = Tolerance {
            ulp: 0,
            abs: expected * share,
            reason,
        };
        checks.push(compare_f32(&label, &got, &vec![expected; got.len()], tolerance, |i| {
            format!("texel {}", i / 3)
        }));
        // Seen by rays, the mean over texels has little noise to hide a
        // bias behind: 1% (the blend's old mix in E^(1/gamma) read 2.7%
        // low here). Sampled, over 91 updates: in a run of 1800 updates on
        // ash (long-run mean -0.06%), the 19 windows of 91 read -1.4% to
        // +3.5%, most of them low (the noise's tail is long and upward);
        // 4% bounds them and still fails on a lost or doubled bounce
        // (50%, 100%).
        let mean = means.iter().sum::<f64>() / means.len() as f64;
        let (share, reason) = if sampled {
            (0.04, "the mean over texels and 91 updates: unbiased to 4% (windows of 91 read -1.4% to +3.5%)")
        } else {
            (0.01, "the mean over texels: unbiased to 1%")
        };
        let mean_tolerance = Tolerance {
            ulp: 0,
            abs: expected * share,
            reason,
        };
        checks.push(compare_f32(
            &format!("{label}, mean over texels"),
            &[mean as f32],
            &[expected],
            mean_tolerance,
            |_| "mean".into(),
        ));
        bits.extend(atlas);
    }
    Ok((checks, bits))
}

/// Mean coefficient of variation over the probes that have one, after
/// `updates` updates, and the statistics' words.
fn mean_variability<B: Backend>(
    backend: &B,
    scene: &Scene,
    grid: ProbeGrid,
    settings: VolumeSettings,
    updates: usize,
) -> Result<(f32, Vec<u32>, u32), String> {
    let volume = updated(backend, scene, grid, settings, updates)?;
    let stats = volume.variability(backend).map_err(|e| e.to_string())?;
    let tracked: Vec<f32> = stats
        .iter()
        .filter(|s| s.updates > 0)
        .map(|s| s.coefficient_of_variation)
        .collect();
    let fewest = stats.iter().map(|s| s.updates).min().unwrap_or(0);
    let words = stats
        .iter()
        .flat_map(|s| [s.mean, s.variance, s.coefficient_of_variation].map(f32::to_bits))
        .collect();
    Ok((
        tracked.iter().sum::<f32>() / tracked.len().max(1) as f32,
        words,
        fewest,
    ))
}

/// Probe variability (blend.wgsl `update_variability`) against what the
/// estimates must do. Under a uniform sky every update's estimate is
/// exactly pi L, so the coefficient of variation is 0 but for rounding. In
/// the Cornell box it is mostly the noise of one update's estimate, which
/// more rays must lower. Not exactly by the 2x of 1 / sqrt(4) for
/// independent rays: the rotated spherical-Fibonacci set is not
/// independent, and the bounces still rising are a trend, not noise.
/// Measured on every Rust row while 8 of the rays were fixed (now traced
/// only for relocation or classification): 0.0750 at 32 rays, 0.0402 at
/// 128 (x1.86).
pub(crate) fn variability<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let sky = VolumeSettings {
        rays_per_probe: 96,
        ..Default::default()
    };
    let (sky_cv, mut words, sky_updates) =
        mean_variability(backend, &builtin::sky_only(), SKY_GRID, sky, 8)?;
    let (cornell, _) = builtin::cornell().validate().map_err(|e| e.to_string())?;
    let (lo, hi) = cornell.bounds().ok_or("the Cornell box has no geometry")?;
    let grid = ProbeGrid::cell_centres(lo, hi, [3, 3, 3]);
    let mut cv = Vec::new();
    for rays in [32, 128] {
        let settings = VolumeSettings {
            rays_per_probe: rays,
            fixed_rays: 8,
            hysteresis: 0.8,
            ..Default::default()
        };
        let (mean, w, _) = mean_variability(backend, &cornell, grid, settings, VARIABILITY_UPDATES)?;
        cv.push(mean);
        words.extend(w);
    }
    let ratio = cv[0] / cv[1];
    let checks = vec![
        compare_f32(
            "sky only: coefficient of variation",
            &[sky_cv],
            &[0.0],
            Tolerance {
                ulp: 0,
                abs: 1e-5,
                reason: "every estimate is pi L exactly but for pow's rounding (1e-5, as sky_only)",
            },
            |_| "mean over probes".into(),
        ),
        compare_f32(
            "sky only: updates counted",
            &[sky_updates as f32],
            &[8.0],
            Tolerance::EXACT,
            |_| "fewest over probes".into(),
        ),
    ];
    let mut checks = checks;
    let mut falls = Check::new(
        "cornell: variability falls with 4x the rays",
        Tolerance {
            ulp: 0,
            abs: 0.0,
            reason: "32 rays over 128 rays must be at least 1.5 (measured 1.86)",
        },
        1,
    );
    // NaN (no probe tracked) fails too.
    if ratio.is_nan() || ratio < MIN_VARIABILITY_RATIO {
        falls.fail(format!(
            "32 rays {:.4}, 128 rays {:.4}: x{ratio:.3}, below x{MIN_VARIABILITY_RATIO}",
            cv[0], cv[1]
        ));
    }
    checks.push(falls);
    Ok((checks, words))
}

/// Enough updates at hysteresis 0.8 (a memory of ~5) that the first
/// bounces' rise has left the variance.
const VARIABILITY_UPDATES: usize = 32;
/// Below the measured 1.86 by more than the spread between backends
/// (none among the Rust rows) and the 27 probes' own sampling spread.
const MIN_VARIABILITY_RATIO: f32 = 1.5;
