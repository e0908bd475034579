// Test entry points for lib/encode.wgsl: each packs the input colours and
// unpacks its own words again. Case: tests/src/cases/encode.rs.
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

override WORKGROUP_SIZE: u32 = 64u;

@group(0) @binding(0) var<storage, read> input: array<vec4f>;
@group(0) @binding(1) var<storage, read_write> packed: array<vec4u>;
@group(0) @binding(2) var<storage, read_write> decoded: array<vec4f>;

fn in_range(i: u32) -> bool {
    return i < arrayLength(&input) && i < arrayLength(&packed) && i < arrayLength(&decoded);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn f32_roundtrip(@builtin(global_invocation_id) id: vec3u) {
    if in_range(id.x) {
        let w = encode_f32(input[id.x].xyz);
        packed[id.x] = vec4u(w, 0u);
        decoded[id.x] = vec4f(decode_f32(w), 0.0);
    }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn f16_roundtrip(@builtin(global_invocation_id) id: vec3u) {
    if in_range(id.x) {
        let w = encode_f16(input[id.x].xyz);
        packed[id.x] = vec4u(w, 0u, 0u);
        decoded[id.x] = vec4f(decode_f16(w), 0.0);
    }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn r11g11b10f_roundtrip(@builtin(global_invocation_id) id: vec3u) {
    if in_range(id.x) {
        let w = encode_r11g11b10f(input[id.x].xyz);
        packed[id.x] = vec4u(w, 0u, 0u, 0u);
        decoded[id.x] = vec4f(decode_r11g11b10f(w), 0.0);
    }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn rgb9e5_roundtrip(@builtin(global_invocation_id) id: vec3u) {
    if in_range(id.x) {
        let w = encode_rgb9e5(input[id.x].xyz);
        packed[id.x] = vec4u(w, 0u, 0u, 0u);
        decoded[id.x] = vec4f(decode_rgb9e5(w), 0.0);
    }
}
