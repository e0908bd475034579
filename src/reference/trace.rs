//! Twin of kernels/trace.wgsl.

use super::irradiance::Maps;
use super::{bvh, sfib, shade};
use crate::bvh::SceneBvh;
use crate::encoding::Encoding;
use crate::shade::ShadeBuffers;

/// One ray's result, with what a conformance check needs to spot ties.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TracedRay {
    pub radiance: [f32; 3],
    pub distance: f32,
    pub triangle: u32,
    /// Smallest barycentric weight of the hit: near 0 means near an edge,
    /// where either neighbouring triangle is a correct answer.
    pub edge_weight: f32,
}

/// Where the kernel traces `probe`'s rays from: its grid place, plus its
/// relocation offset unless it just wrapped around in a scroll.
pub fn probe_origin(maps: &Maps, probe: u32) -> [f32; 3] {
    if maps.params.probe_restarted(probe) {
        maps.params.probe_grid_position(probe)
    } else {
        maps.probe_position(probe)
    }
}

/// Whether the kernel traces this ray at all: inactive probes trace only
/// their fixed rays (the others keep what the buffer held).
pub fn ray_traced(maps: &Maps, probe: u32, ray: u32) -> bool {
    ray < maps.params.fixed_rays || maps.probe_active(probe) || maps.params.probe_restarted(probe)
}

/// Ray `ray` of `probe` under a fixed budget (rays_per_probe each).
pub fn trace_ray(
    bvh: &SceneBvh,
    shade: &ShadeBuffers,
    maps: &Maps,
    probe: u32,
    ray: u32,
) -> TracedRay {
    let rays = maps.params.rays_per_probe;
    trace_slot(bvh, shade, maps, [probe * rays, rays], probe, ray)
}

/// Ray `ray` of `probe`, whose rays are `span` (first slot, count).
pub fn trace_slot(
    bvh: &SceneBvh,
    shade: &ShadeBuffers,
    maps: &Maps,
    span: [u32; 2],
    probe: u32,
    ray: u32,
) -> TracedRay {
    let params = maps.params;
    let origin = probe_origin(maps, probe);
    let rotation = params.rotation();
    let direction = sfib::probe_ray_direction(ray, span[1], params.fixed_rays, &rotation);
    let hit = bvh::trace(bvh, origin, direction, params.max_distance, false);
    let mut out = TracedRay {
        radiance: [0.0; 3],
        distance: params.max_distance,
        triangle: hit.triangle,
        edge_weight: 1.0,
    };
    if hit.triangle == bvh::NO_HIT {
        out.radiance = shade::sky_radiance(shade, direction);
    } else {
        out.edge_weight = hit.u.min(hit.v).min(1.0 - hit.u - hit.v);
        if !hit.front {
            out.distance = -params.backface_scale * hit.t;
        } else {
            let p: [f32; 3] = std::array::from_fn(|k| origin[k] + direction[k] * hit.t);
            let n = bvh::hit_normal(bvh, &hit);
            let material = bvh.triangles[hit.triangle as usize].material;
            let v = direction.map(|c| -c);
            let slot = span[0] + ray;
            let seed = shade::pcg_hash(slot ^ shade::pcg_hash(params.frame));
            out.radiance = shade::shade_hit(bvh, shade, maps, material, p, n, v, seed);
            out.distance = hit.t;
        }
    }
    out
}

/// Every ray of every probe, in the kernel's order (probe-major), under a
/// fixed budget.
pub fn trace_all(bvh: &SceneBvh, shade: &ShadeBuffers, maps: &Maps) -> Vec<TracedRay> {
    trace_spans(bvh, shade, maps, &[])
}

/// Every ray slot in order: under an adaptive budget the probes' spans come
/// from `header` (budget.rs `allocate_rays`), else it is unread.
pub fn trace_spans(
    bvh: &SceneBvh,
    shade: &ShadeBuffers,
    maps: &Maps,
    header: &[u32],
) -> Vec<TracedRay> {
    (0..maps.params.probe_count())
        .flat_map(|probe| {
            let span = super::budget::probe_ray_span(maps.params, header, probe);
            (0..span[1]).map(move |ray| trace_slot(bvh, shade, maps, span, probe, ray))
        })
        .collect()
}

/// The ray buffer the kernel writes for these rays.
pub fn ray_buffer(rays: &[TracedRay], encoding: Encoding) -> Vec<u32> {
    rays.iter()
        .flat_map(|r| {
            let mut words = encoding.encode(r.radiance);
            words.push(r.distance.to_bits());
            words
        })
        .collect()
}
