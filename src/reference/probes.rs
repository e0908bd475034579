//! Twin of kernels/probes.wgsl: relocation and classification from the
//! fixed rays, in the kernel's f32 arithmetic and order.

use super::sfib;
use crate::volume::{ray_stride, VolumeParams, PROBE_ACTIVE, PROBE_INACTIVE, PROBE_REACTIVATED};

/// What a probe's fixed rays saw (as `FixedRays`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedRays {
    pub count: u32,
    pub backfaces: u32,
    /// (unit direction, distance); distance 1e30 when there is none.
    pub nearest_back: ([f32; 3], f32),
    pub nearest_front: ([f32; 3], f32),
    pub surface_nearby: bool,
}

pub fn fixed_rays_of(params: &VolumeParams, rays: &[u32], probe: u32) -> FixedRays {
    let span = super::budget::probe_ray_span(params, rays, probe);
    let count = params.fixed_rays.min(span[1]);
    let stride = ray_stride(params.ray_encoding());
    let mut out = FixedRays {
        count,
        backfaces: 0,
        nearest_back: ([0.0; 3], 1e30),
        nearest_front: ([0.0; 3], 1e30),
        surface_nearby: false,
    };
    for ray in 0..count {
        let index = super::budget::ray_slot_word(params, span[0] + ray, stride) + stride - 1;
        let stored = f32::from_bits(rays.get(index).copied().unwrap_or(0));
        let direction = sfib::direction(ray, count);
        let mut t = stored;
        if stored < 0.0 {
            t = -stored / params.backface_scale;
            out.backfaces += 1;
            if t < out.nearest_back.1 {
                out.nearest_back = (direction, t);
            }
        } else if t < params.max_distance && t < out.nearest_front.1 {
            out.nearest_front = (direction, t);
        }
        if t < params.max_distance && (0..3).all(|k| (direction[k] * t).abs() <= params.spacing[k])
        {
            out.surface_nearby = true;
        }
    }
    out
}

fn inside_geometry(params: &VolumeParams, seen: &FixedRays) -> bool {
    seen.backfaces as f32 > params.backface_threshold * seen.count as f32
}

/// The new offset-and-state word of `probe` after `relocate`.
pub fn relocate(params: &VolumeParams, rays: &[u32], probe: u32, data: [f32; 4]) -> [f32; 4] {
    let seen = fixed_rays_of(params, rays, probe);
    let mut offset = [data[0], data[1], data[2]];
    if params.probe_restarted(probe) {
        offset = [0.0; 3];
    }
    let reach = params.min_frontface_distance;
    if inside_geometry(params, &seen) {
        let (d, t) = seen.nearest_back;
        offset = std::array::from_fn(|k| offset[k] + d[k] * (t + reach));
    } else if seen.nearest_front.1 < reach {
        let (d, t) = seen.nearest_front;
        offset = std::array::from_fn(|k| offset[k] - d[k] * (reach - t));
    }
    let limit = params.spacing.map(|s| 0.45 * s);
    let o: [f32; 3] = std::array::from_fn(|k| offset[k].max(-limit[k]).min(limit[k]));
    [o[0], o[1], o[2], data[3]]
}

/// The new offset-and-state word of `probe` after `classify`.
pub fn classify(params: &VolumeParams, rays: &[u32], probe: u32, data: [f32; 4]) -> [f32; 4] {
    let seen = fixed_rays_of(params, rays, probe);
    let state = if inside_geometry(params, &seen) || !seen.surface_nearby {
        PROBE_INACTIVE
    } else if data[3] == PROBE_INACTIVE && !params.probe_restarted(probe) {
        PROBE_REACTIVATED
    } else {
        PROBE_ACTIVE
    };
    [data[0], data[1], data[2], state]
}

/// `kernel` over every probe, as one dispatch.
pub fn run_all(
    params: &VolumeParams,
    rays: &[u32],
    data: &[[f32; 4]],
    kernel: fn(&VolumeParams, &[u32], u32, [f32; 4]) -> [f32; 4],
) -> Vec<[f32; 4]> {
    data.iter()
        .enumerate()
        .map(|(probe, d)| kernel(params, rays, probe as u32, *d))
        .collect()
}
