#version 450 core
#extension GL_ARB_compute_shader : require
#extension GL_ARB_shader_storage_buffer_object : require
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

layout(std430, binding = 0) readonly buffer type_6_block_0Compute { vec4 _group_0_binding_0_cs[]; };

layout(std430, binding = 1) buffer type_8_block_1Compute { uvec4 _group_0_binding_1_cs[]; };

layout(std430, binding = 2) buffer type_6_block_2Compute { vec4 _group_0_binding_2_cs[]; };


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

uint shift_round_even(uint full, uint shift) {
    if ((shift == 0u)) {
        return full;
    }
    if ((shift > 24u)) {
        return 0u;
    }
    uint half_ = (1u << (shift - 1u));
    return ((((full + half_) - 1u) + ((full >> shift) & 1u)) >> shift);
}

uint ufloat_from_f32_(float x_1, uint mantissa_bits) {
    uint encoded = 0u;
    uint max_finite = ((30u << mantissa_bits) | ((1u << mantissa_bits) - 1u));
    uint _e9 = f32_sanitized_bits(x_1);
    if (((_e9 & F32_SIGN) != 0u)) {
        return 0u;
    }
    uint exponent = (_e9 >> 23u);
    if ((exponent == 0u)) {
        return 0u;
    }
    uint mantissa = (_e9 & 8388607u);
    if ((exponent >= 113u)) {
        uint rebiased = (((exponent - 112u) << 23u) | mantissa);
        uint shift_1 = (23u - mantissa_bits);
        uint half_1 = (1u << (shift_1 - 1u));
        encoded = ((((rebiased + half_1) - 1u) + ((rebiased >> shift_1) & 1u)) >> shift_1);
    } else {
        uint _e49 = shift_round_even((mantissa | 8388608u), ((136u - mantissa_bits) - exponent));
        encoded = _e49;
    }
    uint _e50 = encoded;
    return min(_e50, max_finite);
}

float ufloat_to_f32_(uint w, uint mantissa_bits_1) {
    uint exponent_1 = (w >> mantissa_bits_1);
    uint mantissa_1 = (w & ((1u << mantissa_bits_1) - 1u));
    if ((exponent_1 == 0u)) {
        return (float(mantissa_1) * uintBitsToFloat(((113u - mantissa_bits_1) << 23u)));
    }
    if ((exponent_1 == 31u)) {
        return uintBitsToFloat((1191182336u | (((1u << mantissa_bits_1) - 1u) << (23u - mantissa_bits_1))));
    }
    return uintBitsToFloat((((exponent_1 + 112u) << 23u) | (mantissa_1 << (23u - mantissa_bits_1))));
}

uint encode_r11g11b10f(vec3 c) {
    uint _e3 = ufloat_from_f32_(c.x, 6u);
    uint _e6 = ufloat_from_f32_(c.y, 6u);
    uint _e12 = ufloat_from_f32_(c.z, 5u);
    return ((_e3 | (_e6 << 11u)) | (_e12 << 22u));
}

vec3 decode_r11g11b10f(uint w_1) {
    float _e4 = ufloat_to_f32_((w_1 & 2047u), 6u);
    float _e10 = ufloat_to_f32_(((w_1 >> 11u) & 2047u), 6u);
    float _e14 = ufloat_to_f32_((w_1 >> 22u), 5u);
    return vec3(_e4, _e10, _e14);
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
        uint _e8 = encode_r11g11b10f(_e6.xyz);
        _group_0_binding_1_cs[id.x] = uvec4(_e8, 0u, 0u, 0u);
        vec3 _e19 = decode_r11g11b10f(_e8);
        _group_0_binding_2_cs[id.x] = vec4(_e19, 0.0);
        return;
    } else {
        return;
    }
}

