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
