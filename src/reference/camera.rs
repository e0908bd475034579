//! Twin of kernels/camera.wgsl.

use super::bvh::{self, NO_HIT};
use super::irradiance::{bilinear_irradiance, irradiance, Maps};
use super::math::{dot, normalize, V3};
use super::shade::{direct_irradiance, pcg_hash, sampled_emitters, sky_radiance};
use crate::bvh::SceneBvh;
use crate::camera::CameraParams;
use crate::shade::ShadeBuffers;
use std::f32::consts::PI;

/// The `w` id of a pixel that shows a probe sphere.
pub const PROBE_SPHERE: u32 = 0xffff_fffe;
/// camera.wgsl's: strata^2 shadow rays per pixel toward sampled emitters.
pub const CAMERA_EMITTER_STRATA: u32 = 6;

fn sphere_hit(origin: V3, d: V3, centre: V3, radius: f32) -> f32 {
    let oc: V3 = std::array::from_fn(|k| origin[k] - centre[k]);
    let b = dot(oc, d);
    let h: V3 = std::array::from_fn(|k| oc[k] - b * d[k]);
    let disc = radius * radius - dot(h, h);
    if disc < 0.0 {
        return -1.0;
    }
    let t = -b - disc.sqrt();
    if t > 0.0 {
        t
    } else {
        -1.0
    }
}

/// One channel's display value in [0, 1], before 8-bit rounding:
/// x / (1 + x) of the exposed radiance, then the sRGB curve.
pub fn tone_curve(radiance: f32, exposure: f32) -> f32 {
    let x = (radiance * exposure).max(0.0);
    let y = x / (1.0 + x);
    let s = if y <= 0.0031308 {
        12.92 * y
    } else {
        1.055 * y.powf(1.0 / 2.4) - 0.055
    };
    s.clamp(0.0, 1.0)
}

/// [`tone_curve`] per channel, RGBA8 packed.
pub fn tone_map(radiance: V3, exposure: f32) -> u32 {
    let q = radiance.map(|c| (tone_curve(c, exposure) * 255.0 + 0.5) as u32);
    q[0] | (q[1] << 8) | (q[2] << 16) | (255 << 24)
}

/// One ray of pixel `i`: its start (after the clip plane) and direction.
pub fn primary_ray(cam: &CameraParams, i: u32) -> (V3, V3) {
    let px = (i % cam.width) as f32 + 0.5;
    let py = (i / cam.width) as f32 + 0.5;
    let u = 2.0 * px / cam.width as f32 - 1.0;
    let v = 1.0 - 2.0 * py / cam.height as f32;
    let d = normalize(std::array::from_fn(|k| {
        cam.forward[k] + u * cam.right[k] + v * cam.up[k]
    }));
    let mut origin = cam.origin;
    let above = dot(cam.clip_normal, origin) - cam.clip_offset;
    let toward = dot(cam.clip_normal, d);
    if above > 0.0 && toward < 0.0 {
        origin = std::array::from_fn(|k| origin[k] + d[k] * (above / -toward));
    }
    (origin, d)
}

/// Pixel `i`: linear radiance and the id of what it shows.
pub fn pixel(
    bvh: &SceneBvh,
    shade: &ShadeBuffers,
    maps: &Maps,
    cam: &CameraParams,
    i: u32,
) -> (V3, u32) {
    let (origin, d) = primary_ray(cam, i);
    let hit = bvh::trace(bvh, origin, d, 1e30, false);
    let mut radiance = [0.0; 3];
    let mut id = hit.triangle;
    if hit.triangle == NO_HIT {
        radiance = sky_radiance(shade, d);
    } else if hit.front {
        let p: V3 = std::array::from_fn(|k| origin[k] + d[k] * hit.t);
        let n = bvh::hit_normal(bvh, &hit);
        let m = &shade.materials[bvh.triangles[hit.triangle as usize].material as usize];
        let emitted = sampled_emitters(bvh, shade, p, n, pcg_hash(i), CAMERA_EMITTER_STRATA);
        let mut e = direct_irradiance(bvh, shade, p, n);
        for c in 0..3 {
            e[c] += emitted[c];
        }
        let indirect = match cam.mode {
            1 => cam.ambient,
            2 => irradiance(maps, p, n, d.map(|c| -c)),
            _ => [0.0; 3],
        };
        for c in 0..3 {
            e[c] += indirect[c];
        }
        radiance = std::array::from_fn(|c| m.emission[c] + m.albedo[c] * (1.0 / PI) * e[c]);
    }
    if cam.probe_radius > 0.0 {
        let mut nearest = if hit.triangle != NO_HIT { hit.t } else { 1e30 };
        for probe in 0..maps.params.probe_count() {
            if !maps.probe_active(probe) {
                continue;
            }
            let centre = maps.probe_position(probe);
            let t = sphere_hit(origin, d, centre, cam.probe_radius);
            if t > 0.0 && t < nearest {
                nearest = t;
                let n = normalize(std::array::from_fn(|k| origin[k] + d[k] * t - centre[k]));
                let e =
                    bilinear_irradiance(maps, probe, n).map(|c| c.max(0.0).powf(maps.params.gamma));
                radiance = e.map(|c| c * (1.0 / PI));
                id = PROBE_SPHERE;
            }
        }
    }
    (radiance, id)
}

/// The whole image: (radiance, id) and the tone-mapped pixels.
pub fn render(
    bvh: &SceneBvh,
    shade: &ShadeBuffers,
    maps: &Maps,
    cam: &CameraParams,
) -> (Vec<(V3, u32)>, Vec<u32>) {
    let hdr: Vec<(V3, u32)> = (0..cam.pixel_count() as u32)
        .map(|i| pixel(bvh, shade, maps, cam, i))
        .collect();
    let ldr = hdr
        .iter()
        .map(|(l, _)| tone_map(*l, cam.exposure))
        .collect();
    (hdr, ldr)
}
