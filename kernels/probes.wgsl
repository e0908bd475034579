// Probe relocation and classification (the 2021 follow-up): one thread per
// probe reads its fixed rays (unrotated, the same directions every update)
// from the ray buffer trace wrote, and updates the probe's offset or state.
// Twin: src/reference/probes.rs. Conformance: tests/src/cases/probes.rs.
// #include "lib/sfib.wgsl"
// #include "lib/encode.wgsl"
// #include "lib/volume.wgsl"

override WORKGROUP_SIZE: u32 = 64u;

@group(0) @binding(1) var<storage, read> ray_data: array<u32>;
// Per probe: xyz the offset from its grid place, w its state (as in
// lib/irradiance.wgsl).
@group(0) @binding(17) var<storage, read_write> probe_data: array<vec4f>;

const PROBE_ACTIVE: f32 = 0.0;
// #include "lib/probe_state.wgsl"
// #include "lib/ray_span.wgsl"

// What a probe's fixed rays saw.
struct FixedRays {
    count: u32,
    backfaces: u32,
    // Nearest backface and frontface hit: (unit direction, distance), the
    // distance 1e30 when there is none.
    nearest_back: vec4f,
    nearest_front: vec4f,
    // Some hit (either face) lies within one cell of the probe on every
    // axis: within the eight cells the probe shades.
    surface_nearby: bool,
}

fn fixed_rays_of(probe: u32) -> FixedRays {
    let span = probe_ray_span(probe);
    let count = min(volume.fixed_rays, span.y);
    let stride = encoding_words(volume.ray_encoding) + 1u;
    var out = FixedRays(count, 0u, vec4f(0.0, 0.0, 0.0, 1e30), vec4f(0.0, 0.0, 0.0, 1e30), false);
    for (var ray = 0u; ray < count; ray = ray + 1u) {
        let stored = bitcast<f32>(ray_data[ray_slot_word(span.x + ray, stride) + stride - 1u]);
        let direction = sfib_direction(ray, count);
        // Backfaces store -backface_scale * t (trace.wgsl).
        let back = stored < 0.0;
        var t = stored;
        if back {
            t = -stored / volume.backface_scale;
            out.backfaces = out.backfaces + 1u;
            if t < out.nearest_back.w {
                out.nearest_back = vec4f(direction, t);
            }
        } else if t < volume.max_distance && t < out.nearest_front.w {
            out.nearest_front = vec4f(direction, t);
        }
        if t < volume.max_distance && all(abs(direction * t) <= volume.spacing) {
            out.surface_nearby = true;
        }
    }
    return out;
}

fn inside_geometry(seen: FixedRays) -> bool {
    return f32(seen.backfaces) > volume.backface_threshold * f32(seen.count);
}

fn probe_thread(gid: vec3u, groups: vec3u) -> u32 {
    return gid.x + gid.y * groups.x * WORKGROUP_SIZE;
}

// Inside geometry: step out through the nearest backface, to
// min_frontface_distance beyond it. Too close to a front face: step back
// until that far from it. Offsets stay within 0.45 of a cell per axis.
@compute @workgroup_size(WORKGROUP_SIZE)
fn relocate(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) groups: vec3u) {
    let probe = probe_thread(gid, groups);
    if probe >= volume_probe_count() || probe >= arrayLength(&probe_data) {
        return;
    }
    let seen = fixed_rays_of(probe);
    // The rays of a probe that just wrapped were traced from its grid place.
    var offset = probe_data[probe].xyz;
    if volume_probe_restarted(probe) {
        offset = vec3f(0.0);
    }
    let reach = volume.min_frontface_distance;
    if inside_geometry(seen) {
        offset = offset + seen.nearest_back.xyz * (seen.nearest_back.w + reach);
    } else if seen.nearest_front.w < reach {
        offset = offset - seen.nearest_front.xyz * (reach - seen.nearest_front.w);
    }
    let limit = 0.45 * volume.spacing;
    probe_data[probe] = vec4f(clamp(offset, -limit, limit), probe_data[probe].w);
}

// Inactive: inside geometry, or no surface within the cells it shades.
// A probe that wakes up is marked PROBE_REACTIVATED for one update, so
// blending restarts its stale maps.
@compute @workgroup_size(WORKGROUP_SIZE)
fn classify(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) groups: vec3u) {
    let probe = probe_thread(gid, groups);
    if probe >= volume_probe_count() || probe >= arrayLength(&probe_data) {
        return;
    }
    let seen = fixed_rays_of(probe);
    var state = PROBE_ACTIVE;
    if inside_geometry(seen) || !seen.surface_nearby {
        state = PROBE_INACTIVE;
    } else if probe_data[probe].w == PROBE_INACTIVE && !volume_probe_restarted(probe) {
        state = PROBE_REACTIVATED;
    }
    probe_data[probe] = vec4f(probe_data[probe].xyz, state);
}
