// Probe blending: one workgroup per probe, one thread per texel of its tile
// (border included). The probe's rays are cached in workgroup memory a
// chunk at a time, every interior texel folds them in, then border texels
// copy their octahedral neighbours from workgroup memory, in the same pass.
// Twin: src/reference/blend.rs. Conformance: tests/src/cases/blend.rs.
// #include "lib/sfib.wgsl"
// #include "lib/octahedral.wgsl"
// #include "lib/encode.wgsl"
// #include "lib/volume.wgsl"

// Tile side, res + 2: 8 for irradiance (6x6 interior), 16 for distance.
override TILE: u32 = 8u;
// Cache the probe's rays in workgroup memory, a chunk at a time, instead of
// every thread reading every ray from the buffer. Measured on lavapipe (64
// probes x 256 rays): irradiance 11 -> 9 ms, distance 39 -> 23 ms.
override CACHE_RAYS: bool = true;
// Tiles of up to 16 x 16 texels (interiors up to 14): the workgroup arrays.
const MAX_THREADS: u32 = 256u;

@group(0) @binding(1) var<storage, read> ray_data: array<u32>;
@group(0) @binding(15) var<storage, read_write> irradiance_atlas: array<u32>;
@group(0) @binding(16) var<storage, read_write> distance_atlas: array<u32>;
// Per probe: relocation offset (xyz) and state (w), as in lib/irradiance.wgsl.
@group(0) @binding(17) var<storage, read> probe_data: array<vec4f>;
// Per probe, the running statistics of the mean luminance of its fresh
// irradiance (this update's rays alone), weighted by the hysteresis as the
// maps are: x mean, y variance, w updates since they started over; z the
// updates since the irradiance started over (a restart, or a switched
// light's event), which its warm-up reads. What adaptive ray budgets
// read; the sampling function never does. Written by blend_irradiance
// (and the allocation's events) only.
@group(0) @binding(19) var<storage, read_write> probe_variability: array<vec4f>;

// #include "lib/probe_state.wgsl"
// #include "lib/ray_span.wgsl"

var<workgroup> cached_direction: array<vec4f, MAX_THREADS>;
var<workgroup> cached_radiance: array<vec4f, MAX_THREADS>;
var<workgroup> tile_values: array<vec4f, MAX_THREADS>;

struct CachedRay {
    direction: vec4f,
    radiance: vec4f,
}

// This update's rotation of the rays, read at an index only known when the
// kernel runs. lavapipe (Mesa 22.3) compiles a variant of a kernel for each
// value of a uniform it judges worth inlining as a constant, and read at
// constant offsets the rotation, new every update, was one: both blends
// were compiled again every update (LLVM; about 1.3 MB an update, held
// until the device went; kernels/README.md). The index is 0 whenever rays
// are bound.
fn update_rotation() -> mat3x3f {
    let c = select(0u, 1u, arrayLength(&ray_data) == 0u);
    return mat3x3f(volume.rotation[c], volume.rotation[c + 1u], volume.rotation[c + 2u]);
}

// Ray `ray` of the probe whose rays are `span`: direction and distance,
// and the radiance; a ray that may not be used (a non-finite value) has a
// zero direction.
fn load_ray(span: vec2u, ray: u32) -> CachedRay {
    let encoding = volume.ray_encoding;
    let stride = encoding_words(encoding) + 1u;
    let base = ray_slot_word(span.x + ray, stride);
    var w = vec3u(0u);
    for (var k = 0u; k + 1u < stride; k = k + 1u) {
        w[k] = ray_data[base + k];
    }
    let radiance = decode_words(encoding, w);
    let distance = bitcast<f32>(ray_data[base + stride - 1u]);
    let direction = probe_ray_direction(ray, span.y, volume.fixed_rays, update_rotation());
    let valid = f32_all_finite3(radiance) && f32_is_finite(distance);
    // A ray that may not be used gets no direction: every texel then reads
    // its cosine as 0 and skips it, so the distance blend reads only the
    // cached direction, not the radiance too. On lavapipe a workgroup load
    // inside a loop is a loop over the lanes; half the loads took the
    // distance pass from 14.7-19.7 ms to 10.2-11.6 ms (64 probes x 256
    // rays, ash, 2 alternating runs).
    let kept = select(vec3f(0.0), direction, valid);
    return CachedRay(vec4f(kept, distance), vec4f(radiance, 1.0));
}

fn accumulate(acc: vec4f, direction: vec3f, r: CachedRay, irradiance: bool) -> vec4f {
    let cosine = max(dot(direction, r.direction.xyz), 0.0);
    if cosine == 0.0 {
        return acc;
    }
    if irradiance {
        // Backface rays (negative distance) carry no light.
        if r.direction.w >= 0.0 {
            return acc + vec4f(r.radiance.xyz * cosine, cosine);
        }
        return acc;
    }
    let w = pow(cosine, volume.distance_exponent);
    let t = min(abs(r.direction.w), volume.distance_clamp);
    return acc + vec4f(w * t, w * t * t, 0.0, w);
}

// Source texel of border texel t in a tile of interior res (tile coords,
// interior 1..res): edges mirror along themselves, corners take the
// opposite corner. Interior texels return themselves.
fn border_source(t: vec2u, res: u32) -> vec2u {
    let last = res + 1u;
    var s = t;
    if (t.x == 0u || t.x == last) && (t.y == 0u || t.y == last) {
        return vec2u(select(1u, res, t.x == 0u), select(1u, res, t.y == 0u));
    }
    if t.y == 0u || t.y == last {
        s = vec2u(last - t.x, select(res, 1u, t.y == 0u));
    } else if t.x == 0u || t.x == last {
        s = vec2u(select(res, 1u, t.x == 0u), last - t.y);
    }
    return s;
}

// Whether this probe's maps start afresh: the first update, a probe that
// wrapped around in a scroll, or one classification just woke.
fn probe_restarts(probe: u32) -> bool {
    return volume.first_update != 0u || volume_probe_restarted(probe)
        || probe_data[probe].w == PROBE_REACTIVATED;
}

// Inactive probes keep their maps: a whole workgroup skips them.
// (Classification ran before blending, so the state is this update's.)
fn probe_skipped(probe: u32) -> bool {
    return probe >= volume_probe_count() || probe_data[probe].w == PROBE_INACTIVE;
}

fn hysteresis_for(change: f32, restart: bool, rays: u32, resting: bool) -> f32 {
    if restart {
        return 0.0;
    }
    // Adaptive: a large change (a light switched) converges in a few
    // updates instead of ~1 / (1 - h). Under a budget a probe with n
    // rotated rays below the mean m is sqrt(m / n) noisier, so its change
    // must pass the threshold times that (change^2 n > t^2 m: products
    // only) for noise to step it no more often than at the mean. A probe
    // at rest never steps: no event touched it, and its floor's noise
    // (heavy-tailed at 8 rays) would trip even that threshold.
    let t = volume.adaptive_threshold;
    let r = rotated_rays_and_mean(rays);
    let fewer = volume.ray_budget != 0u && r.x < r.y;
    let stepped = !resting && change > t && (!fewer || change * change * r.x > t * t * r.y);
    let h = select(volume.hysteresis, 0.5 * volume.hysteresis, stepped);
    return hysteresis_for_rays(h, rays);
}

// Under a budget the irradiance warms up: at most k / (k + n / m), k the
// updates since it started over (binding 19's z: 0 after a restart or a
// switched light's event) and n / m its rays over the mean, so that until the
// hysteresis takes over a map is the mean of the updates since, each by
// its rays, not an old light fading at h per update (kernels/README.md,
// "Adaptive ray budgets"). Distances do not change with a light.
fn warm_up(h: f32, updates: f32, rays: u32) -> f32 {
    if volume.ray_budget == 0u {
        return h;
    }
    if updates <= 0.0 {
        return 0.0;
    }
    return min(h, updates / (updates + rays_over_mean(rays)));
}

// One thread's texel of the tile: interior texels (1..res) own an
// octahedral direction; border texels only copy at the end.
struct TileThread {
    res: u32,
    lin: u32,
    interior: bool,
    direction: vec3f,
}

fn tile_thread(local: vec3u) -> TileThread {
    let res = TILE - 2u;
    let interior = local.x >= 1u && local.x <= res && local.y >= 1u && local.y <= res;
    let texel = min(max(local.xy, vec2u(1u)), vec2u(res)) - vec2u(1u);
    return TileThread(res, local.y * TILE + local.x, interior, oct_texel_direction(texel, res));
}

// Accumulate every ray of `probe` into this thread's texel direction:
// (sum of weighted values, weight sum). Called in uniform control flow.
fn gather_rays(span: vec2u, t: TileThread, irradiance: bool) -> vec4f {
    let lin = t.lin;
    let threads = TILE * TILE;
    let direction = t.direction;
    let interior = t.interior;
    var acc = vec4f(0.0);
    let rays = span.y;
    // Only the rotated rays blend: the fixed ones repeat every update, and
    // blended they would add the same quadrature error each time, a bias of
    // about fixed / rays that no number of updates removes (kernels/
    // README.md, "The fixed rays biased the maps").
    let rotated = volume.fixed_rays;
    if !CACHE_RAYS {
        for (var k = rotated; k < rays && interior; k = k + 1u) {
            acc = accumulate(acc, direction, load_ray(span, k), irradiance);
        }
        return acc;
    }
    for (var start = rotated; start < rays; start = start + threads) {
        if start + lin < rays {
            let r = load_ray(span, start + lin);
            cached_direction[lin] = r.direction;
            if irradiance {
                cached_radiance[lin] = r.radiance;
            }
        }
        workgroupBarrier();
        let count = min(threads, rays - start);
        for (var k = 0u; k < count && interior; k = k + 1u) {
            var r = CachedRay(cached_direction[k], vec4f(0.0));
            if irradiance {
                r.radiance = cached_radiance[k];
            }
            acc = accumulate(acc, direction, r, irradiance);
        }
        workgroupBarrier();
    }
    return acc;
}

// Rec. 709 luminance weights.
const LUMINANCE: vec3f = vec3f(0.2126, 0.7152, 0.0722);

// One thread folds the probe's fresh mean luminance x into its statistics:
// an exponentially weighted mean and variance (West 1979: no cancellation
// of two large moments), restarting with the probe's maps (or where the
// allocation set w to 0), and counts the update in z. The texels are
// summed in row order, as the twin sums them.
fn update_variability(probe: u32, res: u32, restart: bool, rays: u32) {
    var sum = 0.0;
    var count = 0u;
    for (var y = 1u; y <= res; y = y + 1u) {
        for (var x = 1u; x <= res; x = x + 1u) {
            let l = tile_values[y * TILE + x].w;
            if l >= 0.0 {
                sum = sum + l;
                count = count + 1u;
            }
        }
    }
    var s = probe_variability[probe];
    if restart {
        s = vec4f(0.0);
    }
    if count == 0u {
        probe_variability[probe] = s;
        return;
    }
    let x = sum / f32(count);
    let warm = s.z + 1.0;
    if s.w == 0.0 {
        s = vec4f(x, 0.0, warm, 1.0);
    } else {
        let h = hysteresis_for_rays(volume.hysteresis, rays);
        let alpha = 1.0 - h;
        let d = x - s.x;
        // As the maps: below 2^-100 the mean is 0. A device that flushes
        // subnormal results (SwiftShader) would otherwise stall it at
        // FLT_MIN / alpha, where alpha * d rounds to 0.
        let mean = s.x + alpha * d;
        s = vec4f(select(mean, 0.0, mean < 7.888609e-31), h * (s.y + alpha * d * d), warm, s.w + 1.0);
    }
    probe_variability[probe] = s;
}

@compute @workgroup_size(TILE, TILE)
fn blend_irradiance(
    @builtin(workgroup_id) group: vec3u,
    @builtin(num_workgroups) groups: vec3u,
    @builtin(local_invocation_id) local: vec3u,
) {
    // One workgroup per probe, over a 2-D grid for more than 65535 probes.
    let probe = group.x + group.y * groups.x;
    if probe_skipped(probe) {
        return;
    }
    let restart = probe_restarts(probe);
    let span = probe_ray_span(probe);
    // Read before lane 0 folds this update in (after the barrier below).
    let warm = probe_variability[probe].z;
    let resting = probe_at_rest(probe_variability[probe].w);
    let thread = tile_thread(local);
    let res = thread.res;
    let lin = thread.lin;
    let interior = thread.interior;
    let acc = gather_rays(span, thread, true);
    let encoding = volume.irradiance_encoding;
    let words = encoding_words(encoding);
    let index = atlas_texel(probe, res, local.xy) * words;
    if interior {
        var old = vec3u(0u);
        for (var k = 0u; k < words; k = k + 1u) {
            old[k] = irradiance_atlas[index + k];
        }
        let previous = decode_words(encoding, old);
        var value = previous;
        if acc.w > 0.0 {
            // pi * sum(cos L) / sum(cos): a uniform sky L gives exactly pi L.
            let fresh_linear = PI * acc.xyz / acc.w;
            // The change that halves hysteresis is judged perceptually, on
            // the stored encoding E^(1/gamma).
            let fresh = pow(fresh_linear, vec3f(1.0 / volume.gamma));
            let change = max(abs(fresh - previous).x, max(abs(fresh - previous).y, abs(fresh - previous).z));
            let h = warm_up(hysteresis_for(change / max(max(previous.x, max(previous.y, previous.z)), 1e-4), restart, span.y, resting), warm, span.y);
            // The mix itself is linear: a running mean of E^(1/gamma),
            // raised back to gamma, reads low by about (gamma - 1) / 2
            // times the update's relative variance (Jensen's inequality),
            // 3% on a closed box's noisy emitter samples.
            let previous_linear = pow(max(previous, vec3f(0.0)), vec3f(volume.gamma));
            // A probe gone dark decays by h per update into subnormals,
            // where the mix stalls one step above 0 (and devices may flush
            // them): below 2^-100 W/m^2 it is 0 everywhere.
            let mixed = mix(fresh_linear, previous_linear, h);
            value = pow(select(mixed, vec3f(0.0), mixed < vec3f(7.888609e-31)), vec3f(1.0 / volume.gamma));
        } else if restart {
            value = vec3f(0.0);
        }
        // w: the fresh luminance, -1 where no ray reached the texel.
        var luminance = -1.0;
        if acc.w > 0.0 {
            luminance = dot(PI * acc.xyz / acc.w, LUMINANCE);
        }
        tile_values[lin] = vec4f(value, luminance);
    }
    workgroupBarrier();
    if lin == 0u {
        update_variability(probe, res, restart, span.y);
    }
    let source = border_source(local.xy, res);
    let out = encode_words(encoding, tile_values[source.y * TILE + source.x].xyz);
    for (var k = 0u; k < words; k = k + 1u) {
        irradiance_atlas[index + k] = out[k];
    }
}


@compute @workgroup_size(TILE, TILE)
fn blend_distance(
    @builtin(workgroup_id) group: vec3u,
    @builtin(num_workgroups) groups: vec3u,
    @builtin(local_invocation_id) local: vec3u,
) {
    // One workgroup per probe, over a 2-D grid for more than 65535 probes.
    let probe = group.x + group.y * groups.x;
    if probe_skipped(probe) {
        return;
    }
    let restart = probe_restarts(probe);
    let span = probe_ray_span(probe);
    let thread = tile_thread(local);
    let res = thread.res;
    let lin = thread.lin;
    let interior = thread.interior;
    let acc = gather_rays(span, thread, false);
    let words = distance_words(volume.distance_encoding);
    let index = atlas_texel(probe, res, local.xy) * words;
    if interior {
        var previous = vec2f(0.0);
        if words == 2u {
            previous = vec2f(bitcast<f32>(distance_atlas[index]), bitcast<f32>(distance_atlas[index + 1u]));
        } else {
            previous = unpack2x16float(distance_atlas[index]);
        }
        var value = previous;
        if acc.w > 0.0 {
            value = mix(acc.xy / acc.w, previous, hysteresis_for(0.0, restart, span.y, false));
        } else if restart {
            value = vec2f(volume.distance_clamp, volume.distance_clamp * volume.distance_clamp);
        }
        tile_values[lin] = vec4f(value, 0.0, 0.0);
    }
    workgroupBarrier();
    let source = border_source(local.xy, res);
    let value = tile_values[source.y * TILE + source.x].xy;
    if words == 2u {
        distance_atlas[index] = bitcast<u32>(value.x);
        distance_atlas[index + 1u] = bitcast<u32>(value.y);
    } else {
        distance_atlas[index] = pack2x16float(clamp(value, vec2f(0.0), vec2f(F16_MAX)));
    }
}
