// Probe relocation and classification (the 2021 follow-up): one thread per
// probe reads its fixed rays (unrotated, the same directions every update)
// from the ray buffer trace wrote, and updates the probe's offset or state.
// Twin: src/reference/probes.rs. Conformance: tests/src/cases/probes.rs.
// Spherical Fibonacci ray directions. Twin: src/reference/sfib.rs.
//
// Ray i of n: phi = 2 pi frac(i (sqrt5 - 1) / 2), cos(theta) = 1 - (2i + 1) / n.
// The fraction comes from integer arithmetic (the golden ratio in 0.32 fixed
// point) and sin/cos from our own polynomial, because Vulkan only promises
// 2^-11 absolute error for the driver's sin/cos. Valid for n <= 2^22.

const SFIB_GOLDEN_Q32: u32 = 0x9e3779b9u; // round(2^32 (sqrt5 - 1) / 2)
const SFIB_HALF_PI: f32 = 1.5707963267948966;
const SFIB_SQRT_HALF: f32 = 0.7071067811865476;

// (cos, sin) of 2 pi t for t = turns / 2^24, turns < 2^24.
fn sfib_cos_sin_turns(turns: u32) -> vec2f {
    let quadrant = turns >> 22u;
    let f = f32(turns & 0x3fffffu) * 0x1p-22f;
    // x in [-pi/4, pi/4): Taylor to x^9 / x^10 is below 2e-9 there.
    let x = (f - 0.5) * SFIB_HALF_PI;
    let x2 = x * x;
    let s = x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0)))));
    let c = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3628800.0)))));
    // Angle within the quadrant is x + pi/4.
    let cos_a = (c - s) * SFIB_SQRT_HALF;
    let sin_a = (s + c) * SFIB_SQRT_HALF;
    switch quadrant {
        case 0u: { return vec2f(cos_a, sin_a); }
        case 1u: { return vec2f(-sin_a, cos_a); }
        case 2u: { return vec2f(-cos_a, -sin_a); }
        default: { return vec2f(sin_a, -cos_a); }
    }
}

// Unrotated direction i of an n-direction set, z up.
fn sfib_direction(i: u32, n: u32) -> vec3f {
    let turns = (i * SFIB_GOLDEN_Q32) >> 8u;
    let cs = sfib_cos_sin_turns(turns);
    let nf = f32(n);
    let cos_theta = f32(i32(n) - 2 * i32(i) - 1) / nf;
    // sin^2 = (2i + 1)(2n - 2i - 1) / n^2, free of the cancellation in 1 - cos^2.
    let sin_theta = sqrt(f32(2u * i + 1u) * f32(2u * n - 2u * i - 1u)) / nf;
    return vec3f(cs.x * sin_theta, cs.y * sin_theta, cos_theta);
}

// Ray i of a probe's n rays: the first `fixed` rays are their own unrotated
// Fibonacci set (relocation and classification read them every update), the
// other n - fixed a Fibonacci set turned by this update's rotation.
fn probe_ray_direction(i: u32, n: u32, fixed: u32, rotation: mat3x3f) -> vec3f {
    let fixed_count = min(fixed, n);
    if i < fixed_count {
        return sfib_direction(i, fixed_count);
    }
    return rotation * sfib_direction(i - fixed_count, n - fixed_count);
}
// #include "lib/sfib.wgsl"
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

override WORKGROUP_SIZE: u32 = 64u;

@group(0) @binding(1) var<storage, read> ray_data: array<u32>;
// Per probe: xyz the offset from its grid place, w its state (as in
// lib/irradiance.wgsl).
@group(0) @binding(17) var<storage, read_write> probe_data: array<vec4f>;

const PROBE_ACTIVE: f32 = 0.0;
// The probe states that sleeping and waking test for: w of a probe's data
// (binding 17). Host side and twin: src/volume.rs. PROBE_ACTIVE (0.0) is
// declared by the two files that name it, next to this include: declared
// here it would add a constant to blend's translated outputs.

const PROBE_INACTIVE: f32 = 1.0;
const PROBE_REACTIVATED: f32 = 2.0;
// #include "lib/probe_state.wgsl"
// Where each probe's rays lie in the ray buffer. Under a fixed budget probe
// p owns rays_per_probe slots from p * rays_per_probe. Under an adaptive
// budget (volume.ray_budget != 0) the buffer opens with a header that
// budget.wgsl's allocate_rays writes: (first slot, ray count) per probe,
// then (total, 0); the rays follow it, compacted in probe order, so rays
// never allocated are neither dispatched nor stored. The header lives in
// the ray buffer because trace already binds as many storage buffers as
// WebGPU allows (10). The kernel that includes this declares ray_data.
// Twin: src/reference/budget.rs.

fn ray_header_words() -> u32 {
    return select(0u, 2u * (volume_probe_count() + 1u), volume.ray_budget != 0u);
}

// (first slot, count) of `probe`'s rays.
fn probe_ray_span(probe: u32) -> vec2u {
    if volume.ray_budget == 0u {
        return vec2u(probe * volume.rays_per_probe, volume.rays_per_probe);
    }
    return vec2u(ray_data[2u * probe], ray_data[2u * probe + 1u]);
}

// The first word of ray slot `slot`, slots of `stride` words.
fn ray_slot_word(slot: u32, stride: u32) -> u32 {
    return ray_header_words() + slot * stride;
}

// The rays a probe gets on average under an adaptive budget: the budget
// over the probes, at most rays_per_probe (a budget past every ray leaves
// each probe its full count). The integer division goes first, so a budget
// that divides evenly reads exactly on every device.
fn mean_budget_rays() -> f32 {
    let probes = max(volume_probe_count(), 1u);
    let whole = volume.ray_budget / probes;
    if whole >= volume.rays_per_probe {
        return f32(volume.rays_per_probe);
    }
    return f32(whole) + f32(volume.ray_budget % probes) / f32(probes);
}

// A probe's rotated rays (its `count` less the fixed ones, at least 0) and
// the budget's mean of them, as (n, m): only the rotated rays blend.
fn rotated_rays_and_mean(count: u32) -> vec2f {
    let fixed = f32(volume.fixed_rays);
    return vec2f(max(f32(count) - fixed, 0.0), mean_budget_rays() - fixed);
}

// n / m: the updates' worth a probe's `count` rays carry (1 without a
// budget or a mean).
fn rays_over_mean(count: u32) -> f32 {
    let rays = rotated_rays_and_mean(count);
    if volume.ray_budget == 0u || rays.y <= 0.0 {
        return 1.0;
    }
    return rays.x / rays.y;
}

// Under an adaptive budget a probe with `count` rays blends its count -
// fixed rotated ones with hysteresis h^((count - fixed) / (mean - fixed)),
// mean the budget's rays per probe: as if a probe at the mean spread its
// rays over more or fewer updates, so every probe keeps the noise of a
// fixed budget of the mean at h, a probe with fewer rays moves less per
// update and one with more moves more (kernels/README.md, "Adaptive ray
// budgets"). A fixed budget blends at h.
fn hysteresis_for_rays(h: f32, count: u32) -> f32 {
    let rays = rotated_rays_and_mean(count);
    if volume.ray_budget == 0u || h <= 0.0 || rays.y <= 0.0 || rays.x == rays.y {
        return h;
    }
    return exp2(log2(h) * rays.x / rays.y);
}

// Under a budget, whether a probe whose statistics are `age` updates old
// rests (budget.wgsl's probe_need, for a probe no event touched this
// update: an event has set its age to 0 by the time the blend reads it).
fn probe_at_rest(age: f32) -> bool {
    return volume.ray_budget != 0u && age > 0.0 && age * (1.0 - volume.hysteresis) >= volume.rest_after_windows;
}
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
