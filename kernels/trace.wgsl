// The probe trace kernel: one thread per (probe, ray). Each ray writes its
// radiance (in volume.ray_encoding) and its signed hit distance.
//
// Thread order (COHERENT_RAYS): every probe shares the update's rotation,
// so ray i points the same way from every probe. With COHERENT_RAYS = 1
// consecutive threads take ray i of consecutive probes (x fastest), so a
// SIMD group walks one direction from a row of neighbours; 0, the
// default, is probe-major (thread = probe * rays + ray): on lavapipe the
// coherent order measured 0.94-1.03x, no gain (kernels/README.md). Either way
// the ray buffer stays probe-major (blend and probes.wgsl read a probe's
// rays contiguously) and a ray's seed is its probe-major index, so both
// orders write the same words.
//
// Under an adaptive budget (lib/ray_span.wgsl) thread t traces slot t of
// the compacted buffer: the probe whose span holds t, found by bisection,
// so a dispatch of the budget's threads is all the trace costs.
// Twin: src/reference/trace.rs. Conformance: tests/src/cases/trace.rs.
// #include "lib/sfib.wgsl"
// #include "lib/encode.wgsl"
// #include "lib/shade.wgsl"

override WORKGROUP_SIZE: u32 = 64u;
override COHERENT_RAYS: u32 = 0u;

// Per ray: encoding_words(volume.ray_encoding) words of radiance, then the
// signed distance as f32 bits.
@group(0) @binding(1) var<storage, read_write> ray_data: array<u32>;

// #include "lib/ray_span.wgsl"

// The probe whose span holds slot `slot` (spans are in probe order).
fn probe_of_slot(slot: u32, probes: u32) -> u32 {
    var lo = 0u;
    var hi = probes - 1u;
    while lo < hi {
        let mid = (lo + hi + 1u) / 2u;
        if ray_data[2u * mid] <= slot {
            lo = mid;
        } else {
            hi = mid - 1u;
        }
    }
    return lo;
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) groups: vec3u) {
    // Large volumes dispatch a 2-D grid (at most 65535 groups per axis).
    let thread = gid.x + gid.y * groups.x * WORKGROUP_SIZE;
    var rays = volume.rays_per_probe;
    let probes = volume_probe_count();
    var probe = thread / rays;
    var ray = thread % rays;
    var total = probes * rays;
    var first = 0u;
    if volume.ray_budget != 0u {
        total = ray_data[2u * probes];
        if thread >= total {
            return;
        }
        probe = probe_of_slot(thread, probes);
        let span = probe_ray_span(probe);
        first = span.x;
        ray = thread - first;
        rays = span.y;
    } else {
        if COHERENT_RAYS != 0u {
            probe = thread % probes;
            ray = thread / probes;
        }
        first = probe * rays;
    }
    // The ray's slot in the probe-major buffer (and its seed).
    let index = first + ray;
    let stride = encoding_words(volume.ray_encoding) + 1u;
    let base = ray_slot_word(index, stride);
    if thread >= total || ray >= rays || base + stride > arrayLength(&ray_data) {
        return;
    }
    // Inactive probes trace only the fixed rays, which classification reads
    // to wake them. Probes that just wrapped around start afresh.
    let restarted = volume_probe_restarted(probe);
    if !restarted && !ddgi_probe_active(probe) && ray >= volume.fixed_rays {
        return;
    }
    var origin = volume_probe_position(probe);
    if !restarted {
        origin = ddgi_probe_position(probe);
    }
    let direction = probe_ray_direction(ray, rays, volume.fixed_rays, volume.rotation);
    let hit = bvh_trace(origin, direction, volume.max_distance, false);
    var radiance = vec3f(0.0);
    var distance = volume.max_distance;
    if hit.triangle == BVH_NO_HIT {
        radiance = sky_radiance(direction);
    } else if !hit.front {
        distance = -volume.backface_scale * hit.t;
    } else {
        let p = origin + direction * hit.t;
        // A stream per ray and update.
        let seed = pcg_hash(index ^ pcg_hash(volume.frame));
        radiance = shade_hit(bvh_triangles[hit.triangle].material, p, bvh_hit_normal(hit), -direction, seed);
        distance = hit.t;
    }
    let words = encode_words(volume.ray_encoding, radiance);
    for (var w = 0u; w + 1u < stride; w = w + 1u) {
        ray_data[base + w] = words[w];
    }
    ray_data[base + stride - 1u] = bitcast<u32>(distance);
}
