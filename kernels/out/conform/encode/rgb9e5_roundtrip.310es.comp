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

layout(std430, binding = 0) readonly buffer type_7_block_0Compute { vec4 _group_0_binding_0_cs[]; };

layout(std430, binding = 1) buffer type_9_block_1Compute { uvec4 _group_0_binding_1_cs[]; };

layout(std430, binding = 2) buffer type_7_block_2Compute { vec4 _group_0_binding_2_cs[]; };


uint f32_sanitized_bits(float x) {
    uint bits_1 = floatBitsToUint(x);
    uint magnitude = (bits_1 & 2147483647u);
    if ((magnitude > F32_EXPONENT)) {
        return 0u;
    }
    if ((magnitude == F32_EXPONENT)) {
        return ((bits_1 & F32_SIGN) | F32_MAX_BITS);
    }
    if ((magnitude < 8388608u)) {
        return (bits_1 & F32_SIGN);
    }
    return bits_1;
}

uint rgb9e5_channel_bits(float x_1) {
    bool local = false;
    uint _e1 = f32_sanitized_bits(x_1);
    if (!(((_e1 & F32_SIGN) != 0u))) {
        local = ((_e1 >> 23u) == 0u);
    } else {
        local = true;
    }
    bool _e14 = local;
    if (_e14) {
        return 0u;
    }
    return min(_e1, RGB9E5_MAX_BITS);
}

uint rgb9e5_mantissa(uint bits, uint shared_exponent) {
    if ((bits == 0u)) {
        return 0u;
    }
    uint shift = ((126u + shared_exponent) - (bits >> 23u));
    if ((shift > 24u)) {
        return 0u;
    }
    return ((((bits & 8388607u) | 8388608u) + (1u << (shift - 1u))) >> shift);
}

uint encode_rgb9e5_(vec3 c) {
    int shared_exponent_1 = 0;
    uint _e2 = rgb9e5_channel_bits(c.x);
    uint _e4 = rgb9e5_channel_bits(c.y);
    uint _e6 = rgb9e5_channel_bits(c.z);
    uint largest = max(_e2, max(_e4, _e6));
    if ((largest == 0u)) {
        return 0u;
    }
    shared_exponent_1 = (max((int((largest >> 23u)) - 127), -16) + 16);
    int _e22 = shared_exponent_1;
    uint _e24 = rgb9e5_mantissa(largest, uint(_e22));
    if ((_e24 == 512u)) {
        int _e27 = shared_exponent_1;
        shared_exponent_1 = (_e27 + 1);
    }
    int _e30 = shared_exponent_1;
    uint e = uint(_e30);
    uint _e32 = rgb9e5_mantissa(_e2, e);
    uint _e33 = rgb9e5_mantissa(_e4, e);
    uint _e37 = rgb9e5_mantissa(_e6, e);
    return (((_e32 | (_e33 << 9u)) | (_e37 << 18u)) | (e << 27u));
}

vec3 decode_rgb9e5_(uint w) {
    float scale = uintBitsToFloat((((w >> 27u) + 103u) << 23u));
    return (vec3(float((w & 511u)), float(((w >> 9u) & 511u)), float(((w >> 18u) & 511u))) * scale);
}

bool in_range(uint i) {
    bool local_1 = false;
    bool local_2 = false;
    if ((i < uint(_group_0_binding_0_cs.length()))) {
        local_1 = (i < uint(_group_0_binding_1_cs.length()));
    } else {
        local_1 = false;
    }
    bool _e10 = local_1;
    if (_e10) {
        local_2 = (i < uint(_group_0_binding_2_cs.length()));
    } else {
        local_2 = false;
    }
    bool _e17 = local_2;
    return _e17;
}

void main() {
    uvec3 id = gl_GlobalInvocationID;
    bool _e2 = in_range(id.x);
    if (_e2) {
        vec4 _e6 = _group_0_binding_0_cs[id.x];
        uint _e8 = encode_rgb9e5_(_e6.xyz);
        _group_0_binding_1_cs[id.x] = uvec4(_e8, 0u, 0u, 0u);
        vec3 _e19 = decode_rgb9e5_(_e8);
        _group_0_binding_2_cs[id.x] = vec4(_e19, 0.0);
        return;
    } else {
        return;
    }
}

