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
