// The probe trace kernel: one thread per (probe, ray). Each ray writes its
// radiance (in the RAY_ENCODING encoding) and its signed hit distance.
// Twin: src/reference/trace.rs. Conformance: tests/src/cases/trace.rs.
// #include "lib/sfib.wgsl"
// #include "lib/encode.wgsl"
// #include "lib/shade.wgsl"

override WORKGROUP_SIZE: u32 = 64u;
override RAY_ENCODING: u32 = 0u;

struct TraceParams {
    rotation: mat3x3f,
    origin: vec3f,
    rays_per_probe: u32,
    spacing: vec3f,
    fixed_rays: u32,
    counts: vec3u,
    max_distance: f32,
    // Backface hits store -backface_scale * t.
    backface_scale: f32,
    pad0: u32,
    pad1: u32,
    pad2: u32,
}

@group(0) @binding(0) var<uniform> trace: TraceParams;
// Per ray: encoding_words(RAY_ENCODING) words of radiance, then the signed
// distance as f32 bits.
@group(0) @binding(1) var<storage, read_write> ray_data: array<u32>;

fn probe_position(probe: u32) -> vec3f {
    let c = trace.counts;
    let index = vec3u(probe % c.x, (probe / c.x) % c.y, probe / (c.x * c.y));
    return trace.origin + trace.spacing * vec3f(index);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) id: vec3u) {
    let rays = trace.rays_per_probe;
    let probe = id.x / rays;
    let ray = id.x % rays;
    let stride = encoding_words(RAY_ENCODING) + 1u;
    if probe >= trace.counts.x * trace.counts.y * trace.counts.z || (id.x + 1u) * stride > arrayLength(&ray_data) {
        return;
    }
    let origin = probe_position(probe);
    let direction = probe_ray_direction(ray, rays, trace.fixed_rays, trace.rotation);
    let hit = bvh_trace(origin, direction, trace.max_distance, false);
    var radiance = vec3f(0.0);
    var distance = trace.max_distance;
    if hit.triangle == BVH_NO_HIT {
        radiance = sky_radiance(direction);
    } else if !hit.front {
        distance = -trace.backface_scale * hit.t;
    } else {
        let p = origin + direction * hit.t;
        radiance = shade_hit(bvh_triangles[hit.triangle].material, p, bvh_hit_normal(hit));
        distance = hit.t;
    }
    let words = encode_words(RAY_ENCODING, radiance);
    let base = id.x * stride;
    for (var w = 0u; w + 1u < stride; w = w + 1u) {
        ray_data[base + w] = words[w];
    }
    ray_data[base + stride - 1u] = bitcast<u32>(distance);
}
