//! Conformance of kernels/trace.wgsl against src/reference/trace.rs: whole
//! probe grids traced on built-in scenes, at three scales.

use super::{u32_bytes, Gpu, Io};
use crate::compare::{code_step, compare_f32, compare_words, Check, Tolerance};
use ddgi::backend::{Backend, BufferKind};
use ddgi::bvh::SceneBvh;
use ddgi::encoding::Encoding;
use ddgi::reference::irradiance::Maps;
use ddgi::reference::trace as twin;
use ddgi::scene::{builtin, Light, Scene};
use ddgi::shade::{EmitterMode, ShadeBuffers};
use ddgi::volume::{
    distance_words, ray_rotation, ray_stride, ProbeGrid, TraceOptions, VolumeParams, VolumeSettings,
};

cases! {
    trace_probe_rays: kernel(ddgi::kernels::trace::main) => |gpu| probe_rays(gpu);
}

/// Shading adds, per light, a sqrt, a division, a dot product and a few
/// products (each 1 to 2.5 ULP, some fused into fma), then albedo / pi:
/// 32 ULP relative. Channels near zero come from sums of terms of mixed
/// size: an absolute floor of 2^-20 of the brightest ray covers those.
fn radiance_tolerance(brightest: f32) -> Tolerance {
    Tolerance {
        ulp: 32,
        abs: brightest * 9.536_743e-7,
        reason:
            "per-light sqrt, division and products, some fused; absolute floor 2^-20 of the peak",
    }
}

/// A ray whose hit reads the probes (the bounce term) carries the sampling
/// function's error, bounded by the gather case's 256 ULP (~30 roundings,
/// then x^5 multiplies relative error by 5), under albedo / pi. At the
/// self-shadow k 0.1, GL and Dawn read up to 152 ULP on 4 of lit
/// Cornell's 10362 rays (within 32 at the default 0.3, by margin).
fn bounce_radiance_tolerance(brightest: f32) -> Tolerance {
    Tolerance {
        ulp: super::gather::SAMPLING_ULP,
        reason: "the bounce term is the sampling function's (gather: ~30 roundings, x5 by the power); absolute floor 2^-20 of the peak",
        ..radiance_tolerance(brightest)
    }
}

/// The hit distance is the BVH's t (see cases/bvh.rs), times 0.2 for backfaces.
fn distance_tolerance(scale: f32) -> Tolerance {
    Tolerance {
        ulp: 8,
        abs: scale * 9.536_743e-7,
        reason: "the traversal's t: fused sums and one division",
    }
}

/// A barycentric weight below this marks a hit next to an edge, where the
/// GPU may legitimately report the neighbouring triangle (a documented
/// tie, see cases/bvh.rs): such rays are counted, not compared.
const EDGE_TIE: f32 = 1e-4;

fn scaled(mut scene: Scene, s: f32) -> Scene {
    for mesh in &mut scene.meshes {
        for p in &mut mesh.positions {
            *p = p.map(|c| c * s);
        }
    }
    for light in &mut scene.lights {
        match light {
            Light::Point {
                position, range, ..
            }
            | Light::Spot {
                position, range, ..
            } => {
                *position = position.map(|c| c * s);
                *range *= s;
            }
            Light::Sun { .. } => {}
        }
    }
    scene
}

/// The Cornell box with a point light and a spot light added, so that every
/// kind of light and shadow ray runs.
pub(crate) fn lit_cornell() -> Scene {
    let mut scene = builtin::cornell();
    scene.lights.push(Light::Point {
        position: [0.278, 0.45, 0.28],
        intensity: [0.3, 0.3, 0.25],
        range: 2.0,
    });
    scene.lights.push(Light::Spot {
        position: [0.1, 0.5, 0.1],
        direction: [0.5, -1.0, 0.6],
        intensity: [0.5, 0.4, 0.3],
        range: f32::INFINITY,
        inner_angle: 0.3,
        outer_angle: 0.6,
    });
    scene
}

fn scenes() -> Vec<(&'static str, Scene, f32)> {
    vec![
        ("cornell with point and spot lights", lit_cornell(), 1.0),
        ("cornell at 1e4 m", scaled(lit_cornell(), 1.8e4), 1e4),
        ("cornell at 1e-3 m", scaled(lit_cornell(), 1.8e-3), 1e-3),
        ("two_rooms", builtin::two_rooms(0.2), 10.0),
        ("maze", builtin::maze(1000), 10.0),
        ("sky_only", builtin::sky_only(), 1.0),
    ]
}

/// A 3x3x3 grid inset in the scene's bounds (a unit cube without geometry).
pub(crate) fn grid_for(scene: &Scene) -> ProbeGrid {
    let (lo, hi) = scene.bounds().unwrap_or(([-1.0; 3], [1.0; 3]));
    let spacing: [f32; 3] = std::array::from_fn(|k| (hi[k] - lo[k]) / 4.0);
    ProbeGrid {
        origin: std::array::from_fn(|k| lo[k] + spacing[k]),
        spacing,
        counts: [3, 3, 3],
    }
}

/// The kernel's bindings: its ray buffer, the scene (7..13, 18), the volume
/// and its maps (14..17).
pub(crate) fn io(
    bvh: &SceneBvh,
    shade: &ShadeBuffers,
    maps: &Maps,
    words: usize,
) -> Vec<(u32, Io)> {
    let storage = |b: &[u8]| {
        Io::Input(
            BufferKind::Storage,
            if b.is_empty() {
                vec![0; 64]
            } else {
                b.to_vec()
            },
        )
    };
    vec![
        (1, Io::Output(4 * words)),
        (
            7,
            Io::Input(
                BufferKind::Uniform,
                bytemuck::bytes_of(&bvh.params).to_vec(),
            ),
        ),
        (8, storage(bytemuck::cast_slice(&bvh.nodes))),
        (9, storage(bytemuck::cast_slice(&bvh.triangles))),
        (10, storage(bytemuck::cast_slice(&bvh.instances))),
        (11, storage(bytemuck::cast_slice(&shade.materials))),
        (12, storage(bytemuck::cast_slice(&shade.lights))),
        (18, storage(bytemuck::cast_slice(&shade.emitters))),
        (
            13,
            Io::Input(
                BufferKind::Uniform,
                bytemuck::bytes_of(&shade.params).to_vec(),
            ),
        ),
        (
            14,
            Io::Input(
                BufferKind::Uniform,
                bytemuck::bytes_of(maps.params).to_vec(),
            ),
        ),
        (15, storage(bytemuck::cast_slice(maps.irradiance))),
        (16, storage(bytemuck::cast_slice(maps.distance))),
        (
            17,
            if maps.probes.is_empty() {
                storage(&vec![0u8; 16 * maps.params.probe_count() as usize])
            } else {
                storage(bytemuck::cast_slice(maps.probes))
            },
        ),
    ]
}

/// Probes relocated by up to 0.3 of a cell, every third one inactive (it
/// traces only its fixed rays), and the grid scrolled one cell along z so
/// the last layer wrapped (it traces from its grid place, all rays).
fn probe_states(params: &mut VolumeParams) -> Vec<[f32; 4]> {
    params.scroll = [0, 0, 2];
    params.scroll_delta = [0, 0, 1];
    super::probes::probe_data(params, &mut super::Lcg::new(31))
}

/// An adaptive budget of 60 of the 128 rays per probe over these probe
/// states, with statistics that spread the counts (the twin's allocation:
/// budget.rs checks the kernel's).
fn budget_header(params: &mut VolumeParams, probes: &[[f32; 4]]) -> Vec<u32> {
    params.ray_budget = 60 * params.probe_count();
    params.min_rotated_rays = 8;
    params.age_priority = 0.5;
    let variability: Vec<[f32; 4]> = (0..params.probe_count())
        .map(|p| [1.0, 0.1, 0.0, (p % 4) as f32])
        .collect();
    ddgi::reference::budget::allocate_rays(params, probes, &variability, &[], &[])
}

/// Zeroed maps of the right size for `params`.
pub(crate) fn empty_maps(params: &VolumeParams) -> (Vec<u32>, Vec<u32>) {
    let (iw, ih) = params.atlas_size(params.irradiance_res);
    let (dw, dh) = params.atlas_size(params.distance_res);
    let irradiance = vec![0; (iw * ih) as usize * params.irradiance_encoding().words()];
    let distance = vec![0; (dw * dh) as usize * distance_words(params.distance_encoding())];
    (irradiance, distance)
}

pub(crate) fn probe_rays<B: Backend>(gpu: &mut Gpu<'_, B>) -> Result<Vec<Check>, String> {
    let mut checks = Vec::new();
    for (name, scene, scale) in scenes() {
        let (scene, _) = scene.validate().map_err(|e| format!("{name}: {e}"))?;
        let lit = name.starts_with("cornell with");
        // The lit box runs every encoding, and with emitters both sampled
        // (one shadow ray per hit to the ceiling light) and seen by rays.
        let runs: Vec<(Encoding, EmitterMode)> = if lit {
            Encoding::ALL
                .iter()
                .map(|&e| (e, EmitterMode::Sampled))
                .chain([(Encoding::F32, EmitterMode::SeenByRays)])
                .collect()
        } else {
            vec![(Encoding::F32, EmitterMode::Sampled)]
        };
        let bvh = SceneBvh::build(&scene);
        let grid = grid_for(&scene);
        for (encoding, emitters) in runs {
            let shade = ShadeBuffers::from_scene(&scene, emitters);
            let settings = VolumeSettings {
                rays_per_probe: 128,
                max_distance: Some(4.0 * scale),
                ray_encoding: encoding,
                emitters,
                ..Default::default()
            };
            // The lit box in F32 also runs every candidate speed-up on
            // (coherent thread order, entry-distance traversal) and the
            // kernel before them: the same rays, so the same twin.
            let options = if lit && encoding == Encoding::F32 && emitters == EmitterMode::Sampled {
                vec![TraceOptions::default(), TraceOptions::ALL, TraceOptions::PREVIOUS]
            } else {
                vec![TraceOptions::default()]
            };
            for option in options {
            let other = option != TraceOptions::default();
            if other {
                gpu.recompile(&option.overrides())?;
            }
            let mut params = VolumeParams::new(&grid, &settings, &ray_rotation(11, 0));
            let (mut irradiance, mut distance) = empty_maps(&params);
            // Then, on the lit box, a second update whose bounce term reads
            // the maps the twin blended from the first, a third over
            // relocated, inactive and wrapped probes, and a fourth over
            // those under an adaptive budget (uneven spans, compacted).
            for step in 0..4 {
                // Steps past the first run on the lit box in F32 only.
                let first = step == 0;
                if !(first || (lit && encoding == Encoding::F32)) {
                    continue;
                }
                // The relocated step shades direct light only: its bounce
                // term, the sampling function over relocated probes, is the
                // gather case's (where Chebyshev's p^3 has its own bound).
                params.bounce = u32::from(step == 1);
                params.first_update = u32::from(first);
                // Each update draws its own emitter samples.
                params.frame = 5 * step as u32;
                let probes = if step >= 2 {
                    probe_states(&mut params)
                } else {
                    Vec::new()
                };
                let header = if step == 3 {
                    budget_header(&mut params, &probes)
                } else {
                    Vec::new()
                };
                let maps = Maps {
                    params: &params,
                    irradiance: &irradiance,
                    distance: &distance,
                    probes: &probes,
                };
                let mut rays = twin::trace_spans(&bvh, &shade, &maps, &header);
                let per_probe = params.rays_per_probe as usize;
                // Under a budget every slot is traced (sleeping probes'
                // spans hold only their fixed rays).
                for (i, ray) in rays.iter_mut().enumerate().filter(|_| header.is_empty()) {
                    // Rays the kernel skips keep the output buffer's zeros.
                    if !twin::ray_traced(&maps, (i / per_probe) as u32, (i % per_probe) as u32) {
                        *ray = twin::TracedRay {
                            radiance: [0.0; 3],
                            distance: 0.0,
                            triangle: 0,
                            edge_weight: 1.0,
                        };
                    }
                }
                let stride = ray_stride(encoding);
                let mut bindings = io(&bvh, &shade, &maps, rays.len() * stride);
                if !header.is_empty() {
                    let mut buffer = header.clone();
                    buffer.resize(header.len() + rays.len() * stride, 0);
                    bindings[0] = (1, Io::InOut(u32_bytes(&buffer)));
                }
                let out = gpu.run(&bindings, rays.len() as u32)?;
                let got = &out[0][header.len()..];
                if !header.is_empty() {
                    checks.push(compare_words(
                        &format!("{name}: the budget's header, read only"),
                        &out[0][..header.len()],
                        &header,
                        0,
                        Tolerance::EXACT,
                        |i| format!("word {i}"),
                    ));
                }
                let expected = twin::ray_buffer(&rays, encoding);
                let label = format!(
                    "{name} ({encoding:?}, emitters {}{}{})",
                    emitters.name(),
                    match option {
                        TraceOptions::ALL => ", every candidate on",
                        TraceOptions::PREVIOUS => ", previous kernel",
                        _ => "",
                    },
                    [
                        ", first update",
                        ", bounce",
                        ", relocated/inactive/wrapped probes",
                        ", those under an adaptive budget",
                    ][step]
                );
                checks.extend(compare_rays(
                    &label,
                    got,
                    &expected,
                    &rays,
                    encoding,
                    scale,
                    params.bounce != 0,
                ));
                if step == 3 {
                    continue;
                }
                let mut blended = params;
                blended.first_update = 1;
                ddgi::reference::blend::blend_irradiance(&blended, &expected, &[], &mut irradiance, &mut []);
                ddgi::reference::blend::blend_distance(&blended, &expected, &[], &mut distance);
            }
            if other {
                gpu.recompile(&[])?;
            }
            }
        }
    }
    Ok(checks)
}

pub(crate) fn compare_rays(
    name: &str,
    got: &[u32],
    want: &[u32],
    rays: &[twin::TracedRay],
    encoding: Encoding,
    scale: f32,
    bounce: bool,
) -> Vec<Check> {
    let stride = ray_stride(encoding);
    let decode = |words: &[u32], i: usize| {
        let w = &words[i * stride..(i + 1) * stride];
        (
            encoding.decode(&w[..stride - 1]),
            f32::from_bits(w[stride - 1]),
        )
    };
    let brightest = rays.iter().flat_map(|r| r.radiance).fold(0.0f32, f32::max);
    let (mut got_l, mut want_l, mut got_d, mut want_d) = (vec![], vec![], vec![], vec![]);
    let mut ties = 0;
    for (i, ray) in rays.iter().enumerate() {
        if ray.edge_weight < EDGE_TIE {
            ties += 1;
            continue;
        }
        let ((gl, gd), (wl, wd)) = (decode(got, i), decode(want, i));
        got_l.extend(gl);
        want_l.extend(wl);
        got_d.push(gd);
        want_d.push(wd);
    }
    let shading = if bounce {
        bounce_radiance_tolerance(brightest)
    } else {
        radiance_tolerance(brightest)
    };
    let radiance = code_step(encoding, brightest, shading);
    let label = |i: usize| format!("ray {}", i / 3);
    let mut checks = vec![
        compare_f32(
            &format!("{name}: radiance"),
            &got_l,
            &want_l,
            radiance,
            label,
        ),
        compare_f32(
            &format!("{name}: distance"),
            &got_d,
            &want_d,
            distance_tolerance(scale),
            |i| format!("ray {i}"),
        ),
    ];
    checks[0].what = format!(
        "{} ({ties} rays next to an edge not compared)",
        checks[0].what
    );
    checks
}
