//! Conformance of kernels/camera.wgsl against src/reference/camera.rs: the
//! lit Cornell box seen through the camera in every mode, with probe
//! spheres and with a clip plane, over maps the twin blended from a traced
//! update.

use super::trace::{empty_maps, grid_for, io as scene_io, lit_cornell};
use super::{Gpu, Io};
use crate::compare::{check_finite, compare_f32, Check, Tolerance};
use ddgi::backend::{Backend, BufferKind};
use ddgi::bvh::SceneBvh;
use ddgi::camera::{CameraParams, Indirect};
use ddgi::reference::camera as twin;
use ddgi::reference::irradiance::Maps;
use ddgi::shade::ShadeBuffers;
use ddgi::volume::{ray_rotation, VolumeParams, VolumeSettings};

cases! {
    camera: kernel(ddgi::kernels::camera::main) => |gpu| camera(gpu);
}

const WIDTH: u32 = 48;
const HEIGHT: u32 = 36;

/// Radiance is the sampling function's (gather's 256 ULP: ~30 roundings,
/// then x^5) or shading's, times albedo / pi; the floor is 2^-20 of the
/// brightest pixel for channels that are sums of mixed sizes.
fn radiance_tolerance(peak: f32) -> Tolerance {
    Tolerance {
        ulp: 256,
        abs: peak * 9.536_743e-7,
        reason: "the sampling function's ~30 roundings and x^5, then albedo / pi",
    }
}

/// A pixel whose primary ray grazes an edge may show the neighbouring
/// triangle on the GPU (a documented tie, cases/bvh.rs): at most this share
/// of pixels, and those are not compared.
const EDGE_TIES: f64 = 0.01;

fn tone_tolerance() -> Tolerance {
    Tolerance {
        ulp: u32::MAX,
        abs: 1.0,
        reason: "radiance within tolerance may round to the neighbouring 8-bit code",
    }
}

pub(crate) fn camera<B: Backend>(gpu: &mut Gpu<'_, B>) -> Result<Vec<Check>, String> {
    let (scene, _) = lit_cornell().validate().map_err(|e| e.to_string())?;
    let bvh = SceneBvh::build(&scene);
    let shade = ShadeBuffers::from_scene(&scene, VolumeSettings::default().emitters);
    let grid = grid_for(&scene);
    let mut params = VolumeParams::new(&grid, &VolumeSettings::default(), &ray_rotation(3, 0));
    let (mut irradiance, mut distance) = empty_maps(&params);
    {
        let maps = Maps {
            params: &params,
            irradiance: &irradiance,
            distance: &distance,
            probes: &[],
        };
        let rays = ddgi::reference::trace::trace_all(&bvh, &shade, &maps);
        let words = ddgi::reference::trace::ray_buffer(&rays, params.ray_encoding());
        ddgi::reference::blend::blend_irradiance(&params, &words, &[], &mut irradiance, &mut []);
        ddgi::reference::blend::blend_distance(&params, &words, &[], &mut distance);
    }
    params.first_update = 0;
    let maps = Maps {
        params: &params,
        irradiance: &irradiance,
        distance: &distance,
        probes: &[],
    };
    let base = CameraParams::look_at(
        [0.278, 0.273, -0.8],
        [0.278, 0.273, 0.28],
        [0.0, 1.0, 0.0],
        40.0,
        WIDTH,
        HEIGHT,
    )
    .ok_or("a degenerate camera")?;
    let runs = [
        ("direct only", base.with_indirect(Indirect::None)),
        (
            "flat ambient",
            base.with_indirect(Indirect::Flat([0.5, 0.4, 0.3])),
        ),
        ("probes", base.with_indirect(Indirect::Probes)),
        (
            "probes and probe spheres",
            CameraParams {
                probe_radius: 0.03,
                ..base.with_indirect(Indirect::Probes)
            },
        ),
        (
            "probes, clipped at z = 0.2",
            base.with_indirect(Indirect::Probes)
                .with_clip([0.0, 0.0, -1.0], -0.2),
        ),
    ];
    let pixels = (WIDTH * HEIGHT) as usize;
    let mut checks = Vec::new();
    for (name, cam) in runs {
        let mut io: Vec<(u32, Io)> = scene_io(&bvh, &shade, &maps, 1)
            .into_iter()
            .filter(|(b, _)| *b != 1)
            .collect();
        io.push((0, Io::Output(20 * pixels)));
        io.push((
            2,
            Io::Input(BufferKind::Uniform, bytemuck::bytes_of(&cam).to_vec()),
        ));
        let out = gpu.run(&io, pixels as u32)?;
        let (want_hdr, want_ldr) = twin::render(&bvh, &shade, &maps, &cam);
        let (mut got, mut want, mut got_ldr, mut want_ldr_kept) = (vec![], vec![], vec![], vec![]);
        let mut ties = 0usize;
        for (i, (l, id)) in want_hdr.iter().enumerate() {
            // Five words a pixel: radiance, hit id, RGBA8.
            let g = &out[0][5 * i..5 * i + 5];
            if g[3] != *id {
                ties += 1;
                continue;
            }
            got.extend(g[..3].iter().map(|w| f32::from_bits(*w)));
            want.extend_from_slice(l);
            let channels = |p: u32| [p & 255, (p >> 8) & 255, (p >> 16) & 255].map(|c| c as f32);
            got_ldr.extend(channels(g[4]));
            want_ldr_kept.extend(channels(want_ldr[i]));
        }
        let mut tie_check = Check::new(
            &format!("{name}: pixels showing the twin's triangle ({ties} edge ties, at most 1%)"),
            Tolerance::EXACT,
            pixels,
        );
        if ties as f64 > EDGE_TIES * pixels as f64 {
            tie_check.failures = ties;
            tie_check.worst = Some(format!("{ties} of {pixels} pixels show another triangle"));
        }
        checks.push(tie_check);
        let peak = want.iter().copied().fold(0.0f32, f32::max);
        let label = |i: usize| format!("pixel {} channel {}", i / 3, i % 3);
        checks.push(compare_f32(
            &format!("{name}: radiance"),
            &got,
            &want,
            radiance_tolerance(peak),
            label,
        ));
        checks.push(compare_f32(
            &format!("{name}: sRGB8"),
            &got_ldr,
            &want_ldr_kept,
            tone_tolerance(),
            label,
        ));
        checks.push(check_finite(&format!("{name}: finite"), &got));
        // The image must show something: not all sky, not all black.
        let lit = want.iter().filter(|&&c| c > 0.0).count();
        let mut content = Check::new(
            &format!("{name}: twin image has lit pixels"),
            Tolerance::EXACT,
            1,
        );
        if lit < pixels / 4 {
            content.fail(format!("only {lit} lit channels"));
        }
        checks.push(content);
    }
    Ok(checks)
}
