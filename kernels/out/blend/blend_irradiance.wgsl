// Probe blending: one workgroup per probe, one thread per texel of its tile
// (border included). The probe's rays are cached in workgroup memory a
// chunk at a time, every interior texel folds them in, then border texels
// copy their octahedral neighbours from workgroup memory, in the same pass.
// Twin: src/reference/blend.rs. Conformance: tests/src/cases/blend.rs.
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
