//! Twin of kernels/lib/shade.wgsl.

use super::bvh::{self, NO_HIT};
use super::irradiance::Maps;
use super::math::{dot, V3};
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

pub fn offset_ray_origin(p: V3, n: V3) -> V3 {
    std::array::from_fn(|k| {
        let steps = (256.0 * n[k]) as i32;
        let step = if p[k] < 0.0 { -steps } else { steps };
        let moved = f32::from_bits((p[k].to_bits() as i32).wrapping_add(step) as u32);
        if p[k].abs() < 1.0 / 32.0 {
            p[k] + n[k] * (1.0 / 65536.0)
        } else {
            moved
        }
    })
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

/// The previous update's maps at p (v: back toward the probe), when they
/// hold an update.
pub fn previous_irradiance(maps: &Maps, p: V3, n: V3, v: V3) -> V3 {
    if maps.params.bounce == 0 {
        return [0.0; 3];
    }
    super::irradiance::irradiance(maps, p, n, v)
}

pub fn shade_hit(
    bvh: &SceneBvh,
    shade: &ShadeBuffers,
    maps: &Maps,
    material: u32,
    p: V3,
    n: V3,
    v: V3,
) -> V3 {
    let m = &shade.materials[material as usize];
    let direct = direct_irradiance(bvh, shade, p, n);
    let previous = previous_irradiance(maps, p, n, v);
    std::array::from_fn(|c| m.emission[c] + m.albedo[c] * (1.0 / PI) * (direct[c] + previous[c]))
}
