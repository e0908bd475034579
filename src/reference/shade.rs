//! Twin of kernels/lib/shade.wgsl.

use super::bvh::{self, NO_HIT};
use super::irradiance::Maps;
use super::math::{cross, dot, V3};
use crate::bvh::SceneBvh;
use crate::shade::{ShadeBuffers, LIGHT_SPOT, LIGHT_SUN};
use std::f32::consts::PI;

const SUN_DISTANCE: f32 = 1.0e30;

pub fn sky_radiance(shade: &ShadeBuffers, direction: V3) -> V3 {
    let p = &shade.params;
    if p.sky_gradient == 0 {
        return p.sky_zenith;
    }
    let t = direction[1].clamp(0.0, 1.0);
    std::array::from_fn(|c| p.sky_horizon[c] + (p.sky_zenith[c] - p.sky_horizon[c]) * t)
}

/// lib/shade.wgsl `offset_ray_origin`: 2^-16 of the largest coordinate
/// along n, at least 2^-21 m.
pub fn offset_ray_origin(p: V3, n: V3) -> V3 {
    let scale = p[0].abs().max(p[1].abs()).max(p[2].abs().max(1.0 / 32.0));
    std::array::from_fn(|k| p[k] + n[k] * (scale * (1.0 / 65536.0)))
}

fn range_window(distance: f32, range: f32) -> f32 {
    let x = distance / range;
    let w = (1.0 - x * x * x * x).clamp(0.0, 1.0);
    w * w
}

pub fn spot_cone(cos_angle: f32, cos_outer: f32, cos_inner: f32) -> f32 {
    if cos_inner <= cos_outer {
        return if cos_angle >= cos_outer { 1.0 } else { 0.0 };
    }
    let t = ((cos_angle - cos_outer) / (cos_inner - cos_outer)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

pub fn direct_irradiance(bvh: &SceneBvh, shade: &ShadeBuffers, p: V3, n: V3) -> V3 {
    let origin = offset_ray_origin(p, n);
    let mut total = [0.0f32; 3];
    let mut add = |power: V3, scale: f32| {
        for c in 0..3 {
            total[c] += power[c] * scale;
        }
    };
    for light in &shade.lights {
        if light.kind == LIGHT_SUN {
            let l = light.vector.map(|c| -c);
            let cos_n = dot(n, l);
            if cos_n > 0.0 && bvh::trace(bvh, origin, l, SUN_DISTANCE, true).triangle == NO_HIT {
                add(light.power, cos_n);
            }
            continue;
        }
        let to_light: V3 = std::array::from_fn(|k| light.vector[k] - origin[k]);
        let distance2 = dot(to_light, to_light);
        let distance = distance2.sqrt();
        if distance == 0.0 || distance >= light.range {
            continue;
        }
        let l = to_light.map(|c| c / distance);
        let cos_n = dot(n, l);
        if cos_n <= 0.0 {
            continue;
        }
        let cone = if light.kind == LIGHT_SPOT {
            spot_cone(
                dot(l.map(|c| -c), light.spot_direction),
                light.cos_outer,
                light.cos_inner,
            )
        } else {
            1.0
        };
        if cone > 0.0 && bvh::trace(bvh, origin, to_light, 1.0 - 1e-4, true).triangle == NO_HIT {
            add(
                light.power,
                cos_n * cone * range_window(distance, light.range) / distance2,
            );
        }
    }
    total
}

/// PCG's output permutation of an LCG step (lib/shade.wgsl `pcg_hash`).
pub fn pcg_hash(x: u32) -> u32 {
    let state = x.wrapping_mul(747_796_405).wrapping_add(2_891_336_453);
    let word = ((state >> ((state >> 28) + 4)) ^ state).wrapping_mul(277_803_737);
    (word >> 22) ^ word
}

/// The next uniform number of a stream (lib/shade.wgsl `next_uniform`).
pub fn next_uniform(state: &mut u32) -> f32 {
    *state = pcg_hash(*state);
    (*state >> 8) as f32 * (1.0 / 16_777_216.0)
}

fn pick_emitter(shade: &ShadeBuffers, u: f32) -> usize {
    let (mut lo, mut hi) = (0, shade.params.emitter_count as usize - 1);
    while lo < hi {
        let mid = (lo + hi) / 2;
        if shade.emitters[mid].cdf > u {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    lo
}

/// Irradiance at p from the emissive triangles with strata^2 shadow rays
/// on a jittered grid (lib/shade.wgsl `sampled_emitters`): zero unless
/// emitters are sampled.
pub fn sampled_emitters(
    bvh: &SceneBvh,
    shade: &ShadeBuffers,
    p: V3,
    n: V3,
    seed: u32,
    strata: u32,
) -> V3 {
    let params = &shade.params;
    if params.emitters_sampled == 0 || params.emitter_count == 0 || strata == 0 {
        return [0.0; 3];
    }
    let origin = offset_ray_origin(p, n);
    let samples = strata * strata;
    let cell = 1.0 / strata as f32;
    let mut state = seed;
    let mut total = [0.0f32; 3];
    for s in 0..samples {
        // The cell's first coordinate picks the emitter and, stretched over
        // its share of the CDF, is its first area coordinate (shade.wgsl).
        let a = ((s % strata) as f32 + next_uniform(&mut state)) * cell;
        let u2 = ((s / strata) as f32 + next_uniform(&mut state)) * cell;
        let index = pick_emitter(shade, a);
        let e = &shade.emitters[index];
        let low = if index > 0 {
            shade.emitters[index - 1].cdf
        } else {
            0.0
        };
        let u1 = ((a - low) / (e.cdf - low).max(1e-30)).clamp(0.0, 1.0);
        let r = u1.sqrt();
        let (wb, wc) = (r * (1.0 - u2), r * u2);
        let q: V3 = std::array::from_fn(|k| e.corner[k] + e.edge1[k] * wb + e.edge2[k] * wc);
        let to_light: V3 = std::array::from_fn(|k| q[k] - origin[k]);
        let distance2 = dot(to_light, to_light);
        let cos_area = -dot(to_light, cross(e.edge1, e.edge2)) * 0.5;
        let cos_n = dot(n, to_light);
        if distance2 == 0.0 || cos_area <= 0.0 || cos_n <= 0.0 {
            continue;
        }
        if bvh::trace(bvh, origin, to_light, 1.0 - 1e-4, true).triangle == NO_HIT {
            let g = (cos_n / distance2) * (cos_area / distance2);
            for (t, r) in total.iter_mut().zip(e.radiance) {
                *t += r * (g / e.probability);
            }
        }
    }
    total.map(|c| c * (1.0 / samples as f32))
}

/// The previous update's maps at p (v: back toward the probe), when they
/// hold an update.
pub fn previous_irradiance(maps: &Maps, p: V3, n: V3, v: V3) -> V3 {
    if maps.params.bounce == 0 {
        return [0.0; 3];
    }
    super::irradiance::irradiance(maps, p, n, v)
}

// The kernel's three bindings, then its five arguments.
#[allow(clippy::too_many_arguments)]
pub fn shade_hit(
    bvh: &SceneBvh,
    shade: &ShadeBuffers,
    maps: &Maps,
    material: u32,
    p: V3,
    n: V3,
    v: V3,
    seed: u32,
) -> V3 {
    let m = &shade.materials[material as usize];
    let direct = direct_irradiance(bvh, shade, p, n);
    let emitted = sampled_emitters(bvh, shade, p, n, seed, 1);
    let previous = previous_irradiance(maps, p, n, v);
    let emission = if shade.params.emitters_sampled != 0 {
        [0.0; 3]
    } else {
        m.emission
    };
    std::array::from_fn(|c| {
        emission[c] + m.albedo[c] * (1.0 / PI) * (direct[c] + emitted[c] + previous[c])
    })
}
