// #include "lib/octahedral.wgsl"
// #include "lib/encode.wgsl"
// #include "lib/volume.wgsl"

// The sampling function: irradiance at a surface point from the 8 probes of
// the cell around it, with visibility. A user's shader imports this file
// (see kernels/README.md) and binds the volume at bindings 14..17.
// Twin: src/reference/irradiance.rs.

@group(0) @binding(15) var<storage, read> irradiance_atlas: array<u32>;
@group(0) @binding(16) var<storage, read> distance_atlas: array<u32>;
// Per probe (by storage slot): xyz the relocation offset from its grid
// place (metres), w its state: PROBE_ACTIVE, PROBE_INACTIVE (classified as
// inside geometry or seeing nothing: skipped) or PROBE_REACTIVATED (active
// again this update: its maps restart).
@group(0) @binding(17) var<storage, read> probe_data: array<vec4f>;

const PROBE_ACTIVE: f32 = 0.0;
// 0 reads every corner probe even at zero weight (the sampling before the
// skip, for the benchmark); the result is the same.
override DDGI_SKIP_ZERO_WEIGHT: u32 = 1u;
// #include "lib/probe_state.wgsl"

fn ddgi_probe_active(probe: u32) -> bool {
    return probe_data[probe].w != PROBE_INACTIVE;
}

// Where the probe in storage slot `probe` stands: its grid place plus its
// relocation offset.
fn ddgi_probe_position(probe: u32) -> vec3f {
    return volume_probe_position(probe) + probe_data[probe].xyz;
}

fn read_irradiance_texel(probe: u32, t: vec2u) -> vec3f {
    let words = encoding_words(volume.irradiance_encoding);
    let base = atlas_texel(probe, volume.irradiance_res, t) * words;
    var w = vec3u(0u);
    for (var k = 0u; k < words; k = k + 1u) {
        w[k] = irradiance_atlas[base + k];
    }
    return decode_words(volume.irradiance_encoding, w);
}

fn read_distance_texel(probe: u32, t: vec2u) -> vec2f {
    let words = distance_words(volume.distance_encoding);
    let base = atlas_texel(probe, volume.distance_res, t) * words;
    if words == 2u {
        return vec2f(bitcast<f32>(distance_atlas[base]), bitcast<f32>(distance_atlas[base + 1u]));
    }
    return unpack2x16float(distance_atlas[base]);
}

// Texel-space position (in [1, res + 1) of the tile, border included) of
// direction d: bilinear taps at floor and floor + 1 stay inside the tile.
fn tile_position(d: vec3f, res: u32) -> vec2f {
    let uv = oct_encode(d);
    return clamp((uv * 0.5 + 0.5) * f32(res), vec2f(0.0), vec2f(f32(res))) + vec2f(0.5);
}

fn bilinear_irradiance(probe: u32, d: vec3f) -> vec3f {
    let p = tile_position(d, volume.irradiance_res);
    let i = vec2u(floor(p));
    let f = p - floor(p);
    let a = read_irradiance_texel(probe, i);
    let b = read_irradiance_texel(probe, i + vec2u(1u, 0u));
    let c = read_irradiance_texel(probe, i + vec2u(0u, 1u));
    let e = read_irradiance_texel(probe, i + vec2u(1u, 1u));
    return mix(mix(a, b, f.x), mix(c, e, f.x), f.y);
}

fn bilinear_distance(probe: u32, d: vec3f) -> vec2f {
    let p = tile_position(d, volume.distance_res);
    let i = vec2u(floor(p));
    let f = p - floor(p);
    let a = read_distance_texel(probe, i);
    let b = read_distance_texel(probe, i + vec2u(1u, 0u));
    let c = read_distance_texel(probe, i + vec2u(0u, 1u));
    let e = read_distance_texel(probe, i + vec2u(1u, 1u));
    return mix(mix(a, b, f.x), mix(c, e, f.x), f.y);
}

// The sample point moved off the surface: the 2021 self-shadow bias
// (0.2 n + 0.8 v) * 0.75 * min spacing * k, or separate normal and view biases.
fn ddgi_biased_position(p: vec3f, n: vec3f, v: vec3f) -> vec3f {
    if volume.bias_mode == 0u {
        let s = volume.spacing;
        let min_spacing = min(s.x, min(s.y, s.z));
        return p + (0.2 * n + 0.8 * v) * (0.75 * min_spacing * volume.self_shadow_bias);
    }
    return p + n * volume.normal_bias + v * volume.view_bias;
}

// Irradiance (W/m^2, a uniform sky of radiance L gives pi L) at point p
// with unit normal n, seen along unit v (toward the viewer). What the
// probes hold, and so what a renderer adds to it: the punctual lights'
// direct light always (lib/shade.wgsl direct_irradiance); with the
// volume's emitters sampled (EmitterMode::Sampled, shade_params.
// emitters_sampled = 1, the default) also the emissive triangles' direct
// light (sampled_emitters, or the engine's own area lights), since probe
// rays that hit an emitter then return only what it reflects; with
// emitters seen by rays, nothing for emitters. Points outside
// the volume use the nearest cell, clamped. Inactive probes get no weight.
// When every weight vanishes the active probes are blended by trilinear
// weight alone, and with no active probe at all the result is 0: never NaN.
fn ddgi_irradiance(p: vec3f, n: vec3f, v: vec3f) -> vec3f {
    let biased = ddgi_biased_position(p, n, v);
    let last = vec3f(max(vec3i(volume.counts) - vec3i(2), vec3i(0)));
    let grid = (biased - volume.origin) / volume.spacing;
    let base = clamp(floor(grid), vec3f(0.0), last);
    let alpha = clamp(grid - base, vec3f(0.0), vec3f(1.0));
    var sum = vec3f(0.0);
    var weight_sum = 0.0;
    var plain_sum = vec3f(0.0);
    for (var corner = 0u; corner < 8u; corner = corner + 1u) {
        let offset = vec3u(corner & 1u, (corner >> 1u) & 1u, corner >> 2u);
        let index = min(vec3u(base) + offset, volume.counts - vec3u(1u));
        let probe = volume_probe_slot(index);
        let probe_pos = ddgi_probe_position(probe);
        let tri3 = select(vec3f(1.0) - alpha, alpha, offset == vec3u(1u));
        var trilinear = tri3.x * tri3.y * tri3.z;
        if !ddgi_probe_active(probe) {
            trilinear = 0.0;
        }
        // It would add exactly 0 (maps hold no Inf or NaN): skip its 8 or
        // 12 texel reads. Points outside the grid (most wall hits of an
        // inset volume) clamp alpha to 0 or 1, so half the corners go.
        if trilinear == 0.0 && DDGI_SKIP_ZERO_WEIGHT != 0u {
            continue;
        }
        let value = bilinear_irradiance(probe, n);
        plain_sum = plain_sum + value * trilinear;

        let to_probe = probe_pos - p;
        let to_probe_len = length(to_probe);
        var weight = 1.0;
        if to_probe_len > 0.0 {
            let wrap = (dot(to_probe / to_probe_len, n) + 1.0) * 0.5;
            weight = wrap * wrap + 0.2;
        }
        let from_probe = biased - probe_pos;
        let r = length(from_probe);
        if r > 0.0 && volume.visibility != 0u {
            let moments = bilinear_distance(probe, from_probe / r);
            let mean = moments.x;
            if r > mean {
                let variance = abs(moments.y - mean * mean);
                let excess = r - mean;
                let chebyshev = variance / max(variance + excess * excess, 1e-30);
                weight = weight * max(chebyshev * chebyshev * chebyshev, 0.05);
            }
        }
        if weight < 0.2 {
            weight = weight * weight * weight * 25.0; // w * w^2 / 0.2^2
        }
        weight = max(weight, 1e-6) * trilinear;
        sum = sum + value * weight;
        weight_sum = weight_sum + weight;
    }
    var encoded = plain_sum;
    if weight_sum > 1e-20 {
        encoded = sum / weight_sum;
    }
    return pow(max(encoded, vec3f(0.0)), vec3f(volume.gamma));
}

// The weight of this volume at p among nested cascades: 0 at the volume's
// outer probes, rising to 1 volume.cascade_band cells inside; 1 everywhere
// when the band is 0 (a single volume, or the coarsest cascade).
fn ddgi_cascade_weight(p: vec3f) -> f32 {
    if volume.cascade_band <= 0.0 {
        return 1.0;
    }
    let grid = (p - volume.origin) / volume.spacing;
    let inside = min(grid, vec3f(volume.counts - vec3u(1u)) - grid);
    return clamp(min(inside.x, min(inside.y, inside.z)) / volume.cascade_band, 0.0, 1.0);
}
