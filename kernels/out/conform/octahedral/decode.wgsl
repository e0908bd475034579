// Test entry points for lib/octahedral.wgsl. Case: tests/src/cases/octahedral.rs.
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

override WORKGROUP_SIZE: u32 = 64u;

struct OctParams {
    resolution: u32,
}

@group(0) @binding(0) var<storage, read> input: array<vec4f>;
@group(0) @binding(1) var<storage, read_write> output: array<vec4f>;
@group(0) @binding(2) var<uniform> params: OctParams;

@compute @workgroup_size(WORKGROUP_SIZE)
fn encode(@builtin(global_invocation_id) id: vec3u) {
    if id.x < arrayLength(&input) {
        output[id.x] = vec4f(oct_encode(input[id.x].xyz), 0.0, 0.0);
    }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn decode(@builtin(global_invocation_id) id: vec3u) {
    if id.x < arrayLength(&input) {
        output[id.x] = vec4f(oct_decode(input[id.x].xy), 0.0);
    }
}

// One thread per interior texel of a params.resolution^2 map, row-major.
@compute @workgroup_size(WORKGROUP_SIZE)
fn texel_direction(@builtin(global_invocation_id) id: vec3u) {
    let n = params.resolution;
    if id.x < n * n && id.x < arrayLength(&output) {
        output[id.x] = vec4f(oct_texel_direction(vec2u(id.x % n, id.x / n), n), 0.0);
    }
}
