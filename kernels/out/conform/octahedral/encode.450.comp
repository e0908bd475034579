#version 450 core
#extension GL_ARB_compute_shader : require
#extension GL_ARB_shader_storage_buffer_object : require
layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

const uint F32_SIGN = 2147483648u;
const uint F32_EXPONENT = 2139095040u;
const uint F32_MAX_BITS = 2139095039u;
const uint WORKGROUP_SIZE = 64u;

layout(std430, binding = 0) readonly buffer type_6_block_0Compute { vec4 _group_0_binding_0_cs[]; };

layout(std430, binding = 1) buffer type_6_block_1Compute { vec4 _group_0_binding_1_cs[]; };


bool f32_is_finite(float x) {
    return ((floatBitsToUint(x) & F32_EXPONENT) != F32_EXPONENT);
}

bool f32_all_finite3_(vec3 v) {
    bool local = false;
    bool local_1 = false;
    bool _e2 = f32_is_finite(v.x);
    if (_e2) {
        bool _e6 = f32_is_finite(v.y);
        local = _e6;
    } else {
        local = false;
    }
    bool _e8 = local;
    if (_e8) {
        bool _e12 = f32_is_finite(v.z);
        local_1 = _e12;
    } else {
        local_1 = false;
    }
    bool _e14 = local_1;
    return _e14;
}

float f32_flush_subnormal(float x_1) {
    uint bits = floatBitsToUint(x_1);
    return (((bits & F32_EXPONENT) == 0u) ? uintBitsToFloat((bits & F32_SIGN)) : x_1);
}

vec3 f32_flush_subnormal3_(vec3 v_1) {
    float _e2 = f32_flush_subnormal(v_1.x);
    float _e4 = f32_flush_subnormal(v_1.y);
    float _e6 = f32_flush_subnormal(v_1.z);
    return vec3(_e2, _e4, _e6);
}

vec2 oct_sign_not_zero(vec2 v_2) {
    return mix(vec2(-1.0), vec2(1.0), greaterThanEqual(v_2, vec2(0.0)));
}

vec2 oct_encode(vec3 direction) {
    vec3 d = vec3(0.0);
    float l1_ = 0.0;
    vec3 _e1 = f32_flush_subnormal3_(direction);
    d = _e1;
    vec3 _e3 = d;
    bool _e4 = f32_all_finite3_(_e3);
    if (!(_e4)) {
        return vec2(0.0);
    }
    float _e9 = d.x;
    float _e12 = d.y;
    float _e16 = d.z;
    l1_ = ((abs(_e9) + abs(_e12)) + abs(_e16));
    float _e20 = l1_;
    if ((_e20 == 0.0)) {
        return vec2(0.0);
    }
    float _e25 = l1_;
    bool _e26 = f32_is_finite(_e25);
    if (!(_e26)) {
        vec3 _e28 = d;
        d = (_e28 * 5.421011e-20);
        float _e32 = d.x;
        float _e35 = d.y;
        float _e39 = d.z;
        l1_ = ((abs(_e32) + abs(_e35)) + abs(_e39));
    }
    vec3 _e42 = d;
    float _e44 = l1_;
    vec2 p = (_e42.xy / vec2(_e44));
    float _e48 = d.z;
    if ((_e48 < 0.0)) {
        vec2 _e56 = oct_sign_not_zero(p);
        return ((vec2(1.0) - abs(p.yx)) * _e56);
    }
    return p;
}

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if ((id.x < uint(_group_0_binding_0_cs.length()))) {
        vec4 _e11 = _group_0_binding_0_cs[id.x];
        vec2 _e13 = oct_encode(_e11.xyz);
        _group_0_binding_1_cs[id.x] = vec4(_e13, 0.0, 0.0);
        return;
    } else {
        return;
    }
}

