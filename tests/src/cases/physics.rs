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
}

/// Every decoded texel of every probe in `probes` (None: all), as irradiance.
fn texels(params: &VolumeParams, atlas: &[u32], probes: Option<&[u32]>) -> Vec<f32> {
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

fn converge<B: Backend>(
    backend: &B,
    scene: &Scene,
    grid: ProbeGrid,
    settings: VolumeSettings,
    updates: usize,
) -> Result<(VolumeParams, Vec<u32>), String> {
    let (scene, _) = scene.clone().validate().map_err(|e| e.to_string())?;
    let mut volume =
        ProbeVolume::new(backend, &scene, grid, settings).map_err(|e| e.to_string())?;
    for _ in 0..updates {
        volume.update(backend).map_err(|e| e.to_string())?;
    }
    let maps = volume.read_maps(backend).map_err(|e| e.to_string())?;
    Ok((*volume.params(), maps.irradiance))
}

/// sky_only, one update: E = pi L in every texel (analytic). The ratio of
/// the two ray sums is exactly 1; pow to 1/5 and back costs a few ULP,
/// amplified 5x by the exponent: 1e-5 relative is the bound.
pub(crate) fn sky_only<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let grid = ProbeGrid {
        origin: [-1.0; 3],
        spacing: [1.0; 3],
        counts: [3, 2, 2],
    };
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

/// furnace: a convex albedo-1 slab under a uniform sky of 1. With every
/// bounce, every direction at every unoccluded probe sees radiance 1, so
/// E = pi; our convention loses no energy. 1% after convergence.
pub(crate) fn furnace<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    // The slab spans y in [-0.1, 0.1]; probes at y = -0.6 and 0.6, outside it.
    let grid = ProbeGrid {
        origin: [-1.5, -0.6, -1.5],
        spacing: [1.5, 1.2, 1.5],
        counts: [3, 2, 3],
    };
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
        // 1e-5 after 120.
        let settings = VolumeSettings {
            rays_per_probe: if sampled { 512 } else { 128 },
            hysteresis: if sampled { 0.8 } else { 0.5 },
            // Sampling reads the maps in E^(1/gamma): over texels this
            // noisy, gamma 5 reads 2.5% low (Jensen again, across texels
            // and probes; kernels/README.md): gamma 1 to test the rest.
            gamma: if sampled { 1.0 } else { 5.0 },
            emitters: mode,
            ..Default::default()
        };
        let updates = if sampled { 120 } else { 40 };
        let (params, atlas) = converge(backend, &scene, grid, settings, updates)?;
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
        // The mean over texels has little noise to hide a bias behind:
        // 1% (the blend's old mix in E^(1/gamma) read 2.7% low here).
        let mean = got.iter().map(|&e| f64::from(e)).sum::<f64>() / got.len() as f64;
        let mean_tolerance = Tolerance {
            ulp: 0,
            abs: expected * 0.01,
            reason: "the mean over texels: unbiased to 1%",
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
