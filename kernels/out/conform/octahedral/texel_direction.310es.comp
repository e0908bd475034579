#version 310 es

precision highp float;
precision highp int;

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

struct OctParams {
    uint resolution;
};
const uint F32_SIGN = 2147483648u;
const uint F32_EXPONENT = 2139095040u;
const uint F32_MAX_BITS = 2139095039u;
const uint WORKGROUP_SIZE = 64u;

layout(std430, binding = 0) buffer type_7_block_0Compute { vec4 _group_0_binding_1_cs[]; };

layout(std140, binding = 0) uniform OctParams_block_1Compute { OctParams _group_0_binding_2_cs; };


bool f32_is_finite(float x) {
    return ((floatBitsToUint(x) & F32_EXPONENT) != F32_EXPONENT);
}

vec2 oct_sign_not_zero(vec2 v) {
    return mix(vec2(-1.0), vec2(1.0), greaterThanEqual(v, vec2(0.0)));
}

vec3 oct_decode(vec2 uv_in) {
    bool local_1 = false;
    vec3 d = vec3(0.0);
    bool _e2 = f32_is_finite(uv_in.x);
    if (_e2) {
        bool _e6 = f32_is_finite(uv_in.y);
        local_1 = _e6;
    } else {
        local_1 = false;
    }
    bool finite = local_1;
    vec2 uv = (finite ? clamp(uv_in, vec2(-1.0), vec2(1.0)) : vec2(0.0));
    d = vec3(uv, ((1.0 - abs(uv.x)) - abs(uv.y)));
    float _e27 = d.z;
    if ((_e27 < 0.0)) {
        vec3 _e32 = d;
        vec3 _e36 = d;
        vec2 _e38 = oct_sign_not_zero(_e36.xy);
        float _e41 = d.z;
        d = vec3(((vec2(1.0) - abs(_e32.yx)) * _e38), _e41);
    }
    vec3 _e43 = d;
    return normalize(_e43);
}

vec2 oct_texel_uv(uvec2 texel, uint resolution) {
    return ((vec2(((2u * texel) + uvec2(1u))) / vec2(float(resolution))) - vec2(1.0));
}

vec3 oct_texel_direction(uvec2 texel_1, uint resolution_1) {
    vec2 _e2 = oct_texel_uv(texel_1, resolution_1);
    vec3 _e3 = oct_decode(_e2);
    return _e3;
}

void main() {
    uvec3 id = gl_GlobalInvocationID;
    bool local = false;
    uint n = _group_0_binding_2_cs.resolution;
    if ((id.x < (n * n))) {
        local = (id.x < uint(_group_0_binding_1_cs.length()));
    } else {
        local = false;
    }
    bool _e14 = local;
    if (_e14) {
        vec3 _e23 = oct_texel_direction(uvec2((id.x % n), (id.x / n)), n);
        _group_0_binding_1_cs[id.x] = vec4(_e23, 0.0);
        return;
    } else {
        return;
    }
}

