#version 310 es

precision highp float;
precision highp int;

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

const uint F32_SIGN = 2147483648u;
const uint F32_EXPONENT = 2139095040u;
const uint F32_MAX_BITS = 2139095039u;
const float F16_MAX = 65504.0;
const uint RGB9E5_MAX_BITS = 1199538176u;
const uint ENCODING_F32_ = 0u;
const uint ENCODING_F16_ = 1u;
const uint ENCODING_R11G11B10F = 2u;
const uint ENCODING_RGB9E5_ = 3u;
const uint WORKGROUP_SIZE = 64u;

layout(std430, binding = 0) readonly buffer type_8_block_0Compute { vec4 _group_0_binding_0_cs[]; };

layout(std430, binding = 1) buffer type_10_block_1Compute { uvec4 _group_0_binding_1_cs[]; };

layout(std430, binding = 2) buffer type_8_block_2Compute { vec4 _group_0_binding_2_cs[]; };


uint f32_sanitized_bits(float x) {
    uint bits = floatBitsToUint(x);
    uint magnitude = (bits & 2147483647u);
    if ((magnitude > F32_EXPONENT)) {
        return 0u;
    }
    if ((magnitude == F32_EXPONENT)) {
        return ((bits & F32_SIGN) | F32_MAX_BITS);
    }
    if ((magnitude < 8388608u)) {
        return (bits & F32_SIGN);
    }
    return bits;
}

uvec3 encode_f32_(vec3 c) {
    uint _e2 = f32_sanitized_bits(c.x);
    uint _e4 = f32_sanitized_bits(c.y);
    uint _e6 = f32_sanitized_bits(c.z);
    return uvec3(_e2, _e4, _e6);
}

uvec2 encode_f16_(vec3 c_1) {
    uvec3 _e1 = encode_f32_(c_1);
    vec3 s = clamp(uintBitsToFloat(_e1), vec3(-65504.0), vec3(65504.0));
    return uvec2(packHalf2x16(s.xy), packHalf2x16(vec2(s.z, 0.0)));
}

vec3 decode_f16_(uvec2 w) {
    return vec3(unpackHalf2x16(w.x), unpackHalf2x16(w.y).x);
}

bool in_range(uint i) {
    bool local = false;
    bool local_1 = false;
    if ((i < uint(_group_0_binding_0_cs.length()))) {
        local = (i < uint(_group_0_binding_1_cs.length()));
    } else {
        local = false;
    }
    bool _e10 = local;
    if (_e10) {
        local_1 = (i < uint(_group_0_binding_2_cs.length()));
    } else {
        local_1 = false;
    }
    bool _e17 = local_1;
    return _e17;
}

void main() {
    uvec3 id = gl_GlobalInvocationID;
    bool _e2 = in_range(id.x);
    if (_e2) {
        vec4 _e6 = _group_0_binding_0_cs[id.x];
        uvec2 _e8 = encode_f16_(_e6.xyz);
        _group_0_binding_1_cs[id.x] = uvec4(_e8, 0u, 0u);
        vec3 _e18 = decode_f16_(_e8);
        _group_0_binding_2_cs[id.x] = vec4(_e18, 0.0);
        return;
    } else {
        return;
    }
}

