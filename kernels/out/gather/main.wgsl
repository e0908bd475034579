// The gather kernel: irradiance at a list of surface points. Tests, metrics
// and the demo read the volume through it. Twin: src/reference/gather.rs.
// Over nested cascades it runs once per cascade, finest first, each pass
// adding its share of what the finer ones left (see ddgi_cascade_weight).
// Float sanitation done on the bit pattern, never with float compares: WGSL
// lets an implementation assume that no NaN or Inf exists, and Vulkan lets a
// device flush subnormals, so only integer tests give the same answer
// everywhere. Twin: src/reference/float.rs.

const F32_SIGN: u32 = 0x80000000u;
const F32_EXPONENT: u32 = 0x7f800000u;
const F32_MAX_BITS: u32 = 0x7f7fffffu;

fn f32_is_finite(x: f32) -> bool {
    return (bitcast<u32>(x) & F32_EXPONENT) != F32_EXPONENT;
}

fn f32_all_finite3(v: vec3f) -> bool {
    return f32_is_finite(v.x) && f32_is_finite(v.y) && f32_is_finite(v.z);
}

// Subnormals become a zero of the same sign, so flushing devices and
// preserving devices agree.
fn f32_flush_subnormal(x: f32) -> f32 {
    let bits = bitcast<u32>(x);
    return select(x, bitcast<f32>(bits & F32_SIGN), (bits & F32_EXPONENT) == 0u);
}

fn f32_flush_subnormal3(v: vec3f) -> vec3f {
    return vec3f(f32_flush_subnormal(v.x), f32_flush_subnormal(v.y), f32_flush_subnormal(v.z));
}

// NaN -> +0, +-Inf -> +-f32::MAX, subnormal -> signed zero, the rest as is.
fn f32_sanitized_bits(x: f32) -> u32 {
    let bits = bitcast<u32>(x);
    let magnitude = bits & ~F32_SIGN;
    if magnitude > F32_EXPONENT {
        return 0u;
    }
    if magnitude == F32_EXPONENT {
        return (bits & F32_SIGN) | F32_MAX_BITS;
    }
    if magnitude < 0x00800000u {
        return bits & F32_SIGN;
    }
    return bits;
}
// #include "lib/float.wgsl"

// Octahedral map between unit directions and the square [-1, 1]^2: +z maps
// to the centre, the equator to the diamond |u| + |v| = 1, and the lower
// hemisphere is folded onto the four corners. Twin: src/reference/octahedral.rs.

fn oct_sign_not_zero(v: vec2f) -> vec2f {
    return select(vec2f(-1.0), vec2f(1.0), v >= vec2f(0.0));
}

// Any nonzero finite vector is accepted (it need not be normalized). Zero,
// subnormal-only and non-finite input map to the centre (+z), never NaN.
fn oct_encode(direction: vec3f) -> vec2f {
    var d = f32_flush_subnormal3(direction);
    if !f32_all_finite3(d) {
        return vec2f(0.0);
    }
    var l1 = abs(d.x) + abs(d.y) + abs(d.z);
    if l1 == 0.0 {
        return vec2f(0.0);
    }
    if !f32_is_finite(l1) {
        // The L1 norm overflowed: an exact power-of-two scale keeps the ratios.
        d = d * 0x1p-64f;
        l1 = abs(d.x) + abs(d.y) + abs(d.z);
    }
    let p = d.xy / l1;
    if d.z < 0.0 {
        return (vec2f(1.0) - abs(p.yx)) * oct_sign_not_zero(p);
    }
    return p;
}

// uv is clamped to [-1, 1]^2; a non-finite uv decodes to +z.
fn oct_decode(uv_in: vec2f) -> vec3f {
    let finite = f32_is_finite(uv_in.x) && f32_is_finite(uv_in.y);
    let uv = select(vec2f(0.0), clamp(uv_in, vec2f(-1.0), vec2f(1.0)), finite);
    var d = vec3f(uv, 1.0 - abs(uv.x) - abs(uv.y));
    if d.z < 0.0 {
        d = vec3f((vec2f(1.0) - abs(d.yx)) * oct_sign_not_zero(d.xy), d.z);
    }
    return normalize(d);
}

// Centre of interior texel `texel` of a resolution x resolution map, in uv.
fn oct_texel_uv(texel: vec2u, resolution: u32) -> vec2f {
    return vec2f(2u * texel + 1u) / f32(resolution) - vec2f(1.0);
}

fn oct_texel_direction(texel: vec2u, resolution: u32) -> vec3f {
    return oct_decode(oct_texel_uv(texel, resolution));
}
// #include "lib/octahedral.wgsl"
// #include "lib/float.wgsl"

// Texel encodings of an RGB triple: the speed/error knob of every map.
// Twin: src/reference/encode.rs. Common rules, for every encoding:
//   NaN -> 0; f32 subnormals -> 0; above the format's largest finite value
//   (Inf included) -> that value; negatives -> 0 in the unsigned formats
//   (R11G11B10F, RGB9E5). Nothing encodes to Inf or NaN.
// R11G11B10F and RGB9E5 are packed with integer arithmetic only, so their
// words are bit-identical on every device.

const F16_MAX: f32 = 65504.0;

// f32: three words, the sanitized bit patterns.
fn encode_f32(c: vec3f) -> vec3u {
    return vec3u(f32_sanitized_bits(c.x), f32_sanitized_bits(c.y), f32_sanitized_bits(c.z));
}

fn decode_f32(w: vec3u) -> vec3f {
    return bitcast<vec3f>(w);
}

// f16: two words, (r | g << 16) and (b | 0 << 16), through pack2x16float.
fn encode_f16(c: vec3f) -> vec2u {
    let s = clamp(bitcast<vec3f>(encode_f32(c)), vec3f(-F16_MAX), vec3f(F16_MAX));
    return vec2u(pack2x16float(s.xy), pack2x16float(vec2f(s.z, 0.0)));
}

fn decode_f16(w: vec2u) -> vec3f {
    return vec3f(unpack2x16float(w.x), unpack2x16float(w.y).x);
}

// Round-to-nearest-even right shift of a value with at most 24 significant
// bits; shifts past 24 give 0.
fn shift_round_even(full: u32, shift: u32) -> u32 {
    if shift == 0u {
        return full;
    }
    if shift > 24u {
        return 0u;
    }
    let half = 1u << (shift - 1u);
    return (full + half - 1u + ((full >> shift) & 1u)) >> shift;
}

// Unsigned float with a 5-bit exponent (bias 15) and `mantissa_bits` of
// mantissa, rounded to nearest even and saturated at its largest finite value.
fn ufloat_from_f32(x: f32, mantissa_bits: u32) -> u32 {
    let max_finite = (30u << mantissa_bits) | ((1u << mantissa_bits) - 1u);
    let bits = f32_sanitized_bits(x);
    if (bits & F32_SIGN) != 0u {
        return 0u;
    }
    let exponent = bits >> 23u;
    if exponent == 0u {
        return 0u;
    }
    let mantissa = bits & 0x7fffffu;
    var encoded: u32;
    if exponent >= 113u {
        // Normal in the target: rebias the exponent, round the mantissa; a
        // carry out of the mantissa bumps the exponent as it should.
        let rebiased = ((exponent - 112u) << 23u) | mantissa;
        let shift = 23u - mantissa_bits;
        let half = 1u << (shift - 1u);
        encoded = (rebiased + half - 1u + ((rebiased >> shift) & 1u)) >> shift;
    } else {
        // Subnormal in the target: m * 2^(-14 - mantissa_bits).
        encoded = shift_round_even(mantissa | 0x800000u, 136u - mantissa_bits - exponent);
    }
    return min(encoded, max_finite);
}

fn ufloat_to_f32(w: u32, mantissa_bits: u32) -> f32 {
    let exponent = w >> mantissa_bits;
    let mantissa = w & ((1u << mantissa_bits) - 1u);
    if exponent == 0u {
        // 2^(-14 - mantissa_bits) built from its bits: exact, and a normal f32.
        return f32(mantissa) * bitcast<f32>((113u - mantissa_bits) << 23u);
    }
    if exponent == 31u {
        // Inf/NaN codes are never written; read them as the largest finite value.
        return bitcast<f32>((142u << 23u) | (((1u << mantissa_bits) - 1u) << (23u - mantissa_bits)));
    }
    return bitcast<f32>(((exponent + 112u) << 23u) | (mantissa << (23u - mantissa_bits)));
}

// R11G11B10F: r in bits 0..10, g in 11..21, b in 22..31 (the DXGI layout).
fn encode_r11g11b10f(c: vec3f) -> u32 {
    return ufloat_from_f32(c.x, 6u) | (ufloat_from_f32(c.y, 6u) << 11u) | (ufloat_from_f32(c.z, 5u) << 22u);
}

fn decode_r11g11b10f(w: u32) -> vec3f {
    return vec3f(ufloat_to_f32(w & 0x7ffu, 6u), ufloat_to_f32((w >> 11u) & 0x7ffu, 6u), ufloat_to_f32(w >> 22u, 5u));
}

// RGB9E5 (EXT_texture_shared_exponent: 9-bit mantissas, bias 15, rounding
// half up): r in bits 0..8, g 9..17, b 18..26, the shared_exponent exponent in 27..31.
const RGB9E5_MAX_BITS: u32 = 0x477f8000u; // 65408 = 511 / 512 * 2^16

fn rgb9e5_channel_bits(x: f32) -> u32 {
    let bits = f32_sanitized_bits(x);
    if (bits & F32_SIGN) != 0u || (bits >> 23u) == 0u {
        return 0u;
    }
    return min(bits, RGB9E5_MAX_BITS);
}

// Mantissa of one channel under shared exponent `shared_exponent`: round half up of
// (1.m * 2^(e - 127)) / 2^(shared_exponent - 24).
fn rgb9e5_mantissa(bits: u32, shared_exponent: u32) -> u32 {
    if bits == 0u {
        return 0u;
    }
    let shift = 126u + shared_exponent - (bits >> 23u);
    if shift > 24u {
        return 0u;
    }
    return (((bits & 0x7fffffu) | 0x800000u) + (1u << (shift - 1u))) >> shift;
}

fn encode_rgb9e5(c: vec3f) -> u32 {
    let r = rgb9e5_channel_bits(c.x);
    let g = rgb9e5_channel_bits(c.y);
    let b = rgb9e5_channel_bits(c.z);
    // Positive f32 bit patterns order like their values.
    let largest = max(r, max(g, b));
    if largest == 0u {
        return 0u;
    }
    // floor(log2(largest)) + 1 + bias, at least 0.
    var shared_exponent = max(i32(largest >> 23u) - 127, -16) + 16;
    if rgb9e5_mantissa(largest, u32(shared_exponent)) == 512u {
        shared_exponent = shared_exponent + 1;
    }
    let e = u32(shared_exponent);
    return rgb9e5_mantissa(r, e) | (rgb9e5_mantissa(g, e) << 9u) | (rgb9e5_mantissa(b, e) << 18u) | (e << 27u);
}

fn decode_rgb9e5(w: u32) -> vec3f {
    // 2^(e - 24) is a normal f32 for every e in 0..31: the products are exact.
    let scale = bitcast<f32>(((w >> 27u) + 103u) << 23u);
    return vec3f(f32(w & 0x1ffu), f32((w >> 9u) & 0x1ffu), f32((w >> 18u) & 0x1ffu)) * scale;
}

// Encoding ids, as `Encoding` in src/reference/encode.rs.
const ENCODING_F32: u32 = 0u;
const ENCODING_F16: u32 = 1u;
const ENCODING_R11G11B10F: u32 = 2u;
const ENCODING_RGB9E5: u32 = 3u;

fn encoding_words(encoding: u32) -> u32 {
    switch encoding {
        case 0u: { return 3u; }
        case 1u: { return 2u; }
        default: { return 1u; }
    }
}

// The first encoding_words(encoding) words are meaningful.
fn encode_words(encoding: u32, c: vec3f) -> vec3u {
    switch encoding {
        case 0u: { return encode_f32(c); }
        case 1u: { return vec3u(encode_f16(c), 0u); }
        case 2u: { return vec3u(encode_r11g11b10f(c), 0u, 0u); }
        default: { return vec3u(encode_rgb9e5(c), 0u, 0u); }
    }
}

fn decode_words(encoding: u32, w: vec3u) -> vec3f {
    switch encoding {
        case 0u: { return decode_f32(w); }
        case 1u: { return decode_f16(w.xy); }
        case 2u: { return decode_r11g11b10f(w.x); }
        default: { return decode_rgb9e5(w.x); }
    }
}
// #include "lib/encode.wgsl"
// The probe volume: its parameters (one uniform shared by trace, blend,
// gather and the sampling function) and the atlas layout. Host side and twin in one: src/volume.rs (VolumeParams's methods
// mirror these functions; the host needs them to lay out the atlases).
//
// Atlas layout, as the texture atlases of the literature: each probe owns a
// tile of (res + 2)^2 texels, its res^2 octahedral interior framed by a
// one-texel border that repeats the octahedral neighbours, so bilinear
// filtering needs no wrap logic. Probe (x, y, z) has tile column x + nx * z
// and row y; texels are stored row-major over the whole atlas, each as
// encoding_words(...) u32 words.

const PI: f32 = 3.14159265358979;

struct VolumeParams {
    rotation: mat3x3f,
    origin: vec3f,
    rays_per_probe: u32,
    spacing: vec3f,
    fixed_rays: u32,
    counts: vec3u,
    max_distance: f32,
    irradiance_res: u32,
    distance_res: u32,
    irradiance_encoding: u32,
    distance_encoding: u32,
    hysteresis: f32,
    gamma: f32,
    distance_exponent: f32,
    backface_scale: f32,
    // 0: the 2021 self-shadow bias; 1: separate normal and view biases.
    bias_mode: u32,
    self_shadow_bias: f32,
    normal_bias: f32,
    view_bias: f32,
    // 1 on the first update: hysteresis 0.
    first_update: u32,
    // Perceptual change above which hysteresis drops (adaptive hysteresis).
    adaptive_threshold: f32,
    // 1 when the previous maps hold an update (the bounce term samples them).
    bounce: u32,
    // Encoding of the radiance in the ray buffer.
    ray_encoding: u32,
    // Hit distances are clamped to this in the distance maps.
    distance_clamp: f32,
    // 1: Chebyshev visibility weights the probes; 0: classic probes.
    visibility: u32,
    // Cascades: a point's weight in this volume rises from 0 at the volume's
    // edge to 1 this many cells inside; 0: weight 1 everywhere.
    cascade_band: f32,
    // Relocation and classification: a probe whose fixed rays hit more than
    // this fraction of backfaces is inside geometry.
    backface_threshold: f32,
    // Scrolling: the probe stored at grid slot c stands at logical index
    // (c - scroll) mod counts, so probes keep their slot (and maps) when
    // the volume moves by whole cells.
    scroll: vec3u,
    // Relocation keeps probes at least this far from front faces (metres).
    min_frontface_distance: f32,
    // Cells the volume moved at its last scroll: in the update right after
    // it, the probes that wrapped around restart.
    scroll_delta: vec3i,
    // The update's index (mod 2^32): seeds the per-ray random streams.
    frame: u32,
    // Adaptive ray budgets (budget.wgsl, lib/ray_span.wgsl): rays per
    // update, 0 for a fixed rays_per_probe each; an awake probe's floor of
    // rotated rays; the weight of a probe that just started over; the blend
    // windows after which an untouched probe rests on its floor (f32 max:
    // never).
    ray_budget: u32,
    min_rotated_rays: u32,
    age_priority: f32,
    rest_after_windows: f32,
}

@group(0) @binding(14) var<uniform> volume: VolumeParams;

fn volume_probe_count() -> u32 {
    return volume.counts.x * volume.counts.y * volume.counts.z;
}

fn volume_probe_index3(probe: u32) -> vec3u {
    let c = volume.counts;
    return vec3u(probe % c.x, (probe / c.x) % c.y, probe / (c.x * c.y));
}

// The logical grid index of the probe stored in slot `probe`.
fn volume_probe_logical(probe: u32) -> vec3u {
    let c = volume.counts;
    return (volume_probe_index3(probe) + c - volume.scroll) % c;
}

// The storage slot of the probe at logical grid index `index`.
fn volume_probe_slot(index: vec3u) -> u32 {
    let c = volume.counts;
    let s = (index + volume.scroll) % c;
    return s.x + c.x * (s.y + c.y * s.z);
}

// The probe's place on the grid, before any relocation offset.
fn volume_probe_position(probe: u32) -> vec3f {
    return volume.origin + volume.spacing * vec3f(volume_probe_logical(probe));
}

// True in the update after a scroll for probes that wrapped around: their
// maps, offset and state belong to the place they left.
fn volume_probe_restarted(probe: u32) -> bool {
    let l = vec3i(volume_probe_logical(probe));
    let c = vec3i(volume.counts);
    let d = volume.scroll_delta;
    let entered = ((d > vec3i(0)) & (l >= c - d)) | ((d < vec3i(0)) & (l < -d));
    return any(entered);
}

// Index of texel (tx, ty) of `probe`'s tile, tiles of res + 2 texels.
fn atlas_texel(probe: u32, res: u32, t: vec2u) -> u32 {
    let tile = res + 2u;
    let index = volume_probe_index3(probe);
    let column = index.x + volume.counts.x * index.z;
    let width = tile * volume.counts.x * volume.counts.z;
    return (index.y * tile + t.y) * width + column * tile + t.x;
}

// Distance maps hold (mean, mean square): two f32 words, or one f16 pair.
fn distance_words(encoding: u32) -> u32 {
    return select(1u, 2u, encoding == ENCODING_F32);
}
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
// The probe states that sleeping and waking test for: w of a probe's data
// (binding 17). Host side and twin: src/volume.rs. PROBE_ACTIVE (0.0) is
// declared by the two files that name it, next to this include: declared
// here it would add a constant to blend's translated outputs.

const PROBE_INACTIVE: f32 = 1.0;
const PROBE_REACTIVATED: f32 = 2.0;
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
// #include "lib/irradiance.wgsl"

override WORKGROUP_SIZE: u32 = 64u;

// Three vec4 per point: position, unit normal, unit view direction (xyz).
@group(0) @binding(0) var<storage, read> points: array<vec4f>;
// Per point: rgb the irradiance so far, w the weight still unassigned
// (the host starts it at (0, 0, 0, 1)).
@group(0) @binding(1) var<storage, read_write> irradiance_out: array<vec4f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) groups: vec3u) {
    let i = gid.x + gid.y * groups.x * WORKGROUP_SIZE;
    if 3u * i + 2u < arrayLength(&points) && i < arrayLength(&irradiance_out) {
        let p = points[3u * i].xyz;
        let n = points[3u * i + 1u].xyz;
        let v = points[3u * i + 2u].xyz;
        let so_far = irradiance_out[i];
        let share = so_far.w * ddgi_cascade_weight(p);
        if share > 0.0 {
            irradiance_out[i] = vec4f(so_far.xyz + share * ddgi_irradiance(p, n, v), so_far.w - share);
        }
    }
}
