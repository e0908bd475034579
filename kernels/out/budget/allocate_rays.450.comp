#version 450 core
#extension GL_ARB_compute_shader : require
#extension GL_ARB_shader_storage_buffer_object : require
layout(local_size_x = 256, local_size_y = 1, local_size_z = 1) in;

struct VolumeParams {
    mat3x3 rotation;
    vec3 origin;
    uint rays_per_probe;
    vec3 spacing;
    uint fixed_rays;
    uvec3 counts;
    float max_distance;
    uint irradiance_res;
    uint distance_res;
    uint irradiance_encoding;
    uint distance_encoding;
    float hysteresis;
    float gamma;
    float distance_exponent;
    float backface_scale;
    uint bias_mode;
    float self_shadow_bias;
    float normal_bias;
    float view_bias;
    uint first_update;
    float adaptive_threshold;
    uint bounce;
    uint ray_encoding;
    float distance_clamp;
    uint visibility;
    float cascade_band;
    float backface_threshold;
    uvec3 scroll;
    float min_frontface_distance;
    ivec3 scroll_delta;
    uint frame;
    uint ray_budget;
    uint min_rotated_rays;
    float age_priority;
    uint reserved;
};
struct ProbeNeed {
    uint floor_;
    float weight;
};
const uint F32_SIGN = 2147483648u;
const uint F32_EXPONENT = 2139095040u;
const uint F32_MAX_BITS = 2139095039u;
const float F16_MAX = 65504.0;
const uint RGB9E5_MAX_BITS = 1199538176u;
const uint ENCODING_F32_ = 0u;
const uint ENCODING_F16_ = 1u;
const uint ENCODING_R11G11B10F = 2u;
const uint ENCODING_RGB9E5_ = 3u;
const float PI = 3.1415927;
const uint BUDGET_THREADS = 256u;
const uint LAMBDA_STEPS = 31u;
const float SETTLED_WINDOWS = 3.0;
const uint RAY_GRANULE = 8u;
const uint EVENT_SWITCHED = 2u;
const float PROBE_INACTIVE = 1.0;
const float PROBE_REACTIVATED = 2.0;

layout(std140, binding = 0) uniform VolumeParams_block_0Compute { VolumeParams _group_0_binding_14_cs; };

layout(std430, binding = 0) buffer type_10_block_1Compute { uint _group_0_binding_1_cs[]; };

layout(std430, binding = 1) readonly buffer type_12_block_2Compute { vec4 _group_0_binding_17_cs[]; };

layout(std430, binding = 2) buffer type_12_block_3Compute { vec4 _group_0_binding_19_cs[]; };

layout(std430, binding = 3) readonly buffer type_13_block_4Compute { float _group_0_binding_20_cs[]; };

layout(std430, binding = 4) buffer type_10_block_5Compute { uint _group_0_binding_21_cs[]; };

shared uint lane_rays[256];


bool f32_is_finite(float x) {
    return ((floatBitsToUint(x) & F32_EXPONENT) != F32_EXPONENT);
}

bool f32_all_finite3_(vec3 v) {
    bool local_4 = false;
    bool local_5 = false;
    bool _e2 = f32_is_finite(v.x);
    if (_e2) {
        bool _e6 = f32_is_finite(v.y);
        local_4 = _e6;
    } else {
        local_4 = false;
    }
    bool _e8 = local_4;
    if (_e8) {
        bool _e12 = f32_is_finite(v.z);
        local_5 = _e12;
    } else {
        local_5 = false;
    }
    bool _e14 = local_5;
    return _e14;
}

float f32_flush_subnormal(float x_1) {
    uint bits_1 = floatBitsToUint(x_1);
    return (((bits_1 & F32_EXPONENT) == 0u) ? uintBitsToFloat((bits_1 & F32_SIGN)) : x_1);
}

vec3 f32_flush_subnormal3_(vec3 v_1) {
    float _e2 = f32_flush_subnormal(v_1.x);
    float _e4 = f32_flush_subnormal(v_1.y);
    float _e6 = f32_flush_subnormal(v_1.z);
    return vec3(_e2, _e4, _e6);
}

uint f32_sanitized_bits(float x_2) {
    uint bits_2 = floatBitsToUint(x_2);
    uint magnitude = (bits_2 & 2147483647u);
    if ((magnitude > F32_EXPONENT)) {
        return 0u;
    }
    if ((magnitude == F32_EXPONENT)) {
        return ((bits_2 & F32_SIGN) | F32_MAX_BITS);
    }
    if ((magnitude < 8388608u)) {
        return (bits_2 & F32_SIGN);
    }
    return bits_2;
}

uvec3 encode_f32_(vec3 c) {
    uint _e2 = f32_sanitized_bits(c.x);
    uint _e4 = f32_sanitized_bits(c.y);
    uint _e6 = f32_sanitized_bits(c.z);
    return uvec3(_e2, _e4, _e6);
}

vec3 decode_f32_(uvec3 w) {
    return uintBitsToFloat(w);
}

uvec2 encode_f16_(vec3 c_1) {
    uvec3 _e1 = encode_f32_(c_1);
    vec3 s = clamp(uintBitsToFloat(_e1), vec3(-65504.0), vec3(65504.0));
    return uvec2(packHalf2x16(s.xy), packHalf2x16(vec2(s.z, 0.0)));
}

vec3 decode_f16_(uvec2 w_1) {
    return vec3(unpackHalf2x16(w_1.x), unpackHalf2x16(w_1.y).x);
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

uint ufloat_from_f32_(float x_3, uint mantissa_bits) {
    uint encoded = 0u;
    uint max_finite = ((30u << mantissa_bits) | ((1u << mantissa_bits) - 1u));
    uint _e9 = f32_sanitized_bits(x_3);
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

float ufloat_to_f32_(uint w_2, uint mantissa_bits_1) {
    uint exponent_1 = (w_2 >> mantissa_bits_1);
    uint mantissa_1 = (w_2 & ((1u << mantissa_bits_1) - 1u));
    if ((exponent_1 == 0u)) {
        return (float(mantissa_1) * uintBitsToFloat(((113u - mantissa_bits_1) << 23u)));
    }
    if ((exponent_1 == 31u)) {
        return uintBitsToFloat((1191182336u | (((1u << mantissa_bits_1) - 1u) << (23u - mantissa_bits_1))));
    }
    return uintBitsToFloat((((exponent_1 + 112u) << 23u) | (mantissa_1 << (23u - mantissa_bits_1))));
}

uint encode_r11g11b10f(vec3 c_2) {
    uint _e3 = ufloat_from_f32_(c_2.x, 6u);
    uint _e6 = ufloat_from_f32_(c_2.y, 6u);
    uint _e12 = ufloat_from_f32_(c_2.z, 5u);
    return ((_e3 | (_e6 << 11u)) | (_e12 << 22u));
}

vec3 decode_r11g11b10f(uint w_3) {
    float _e4 = ufloat_to_f32_((w_3 & 2047u), 6u);
    float _e10 = ufloat_to_f32_(((w_3 >> 11u) & 2047u), 6u);
    float _e14 = ufloat_to_f32_((w_3 >> 22u), 5u);
    return vec3(_e4, _e10, _e14);
}

uint rgb9e5_channel_bits(float x_4) {
    bool local_6 = false;
    uint _e1 = f32_sanitized_bits(x_4);
    if (!(((_e1 & F32_SIGN) != 0u))) {
        local_6 = ((_e1 >> 23u) == 0u);
    } else {
        local_6 = true;
    }
    bool _e14 = local_6;
    if (_e14) {
        return 0u;
    }
    return min(_e1, RGB9E5_MAX_BITS);
}

uint rgb9e5_mantissa(uint bits, uint shared_exponent) {
    if ((bits == 0u)) {
        return 0u;
    }
    uint shift_2 = ((126u + shared_exponent) - (bits >> 23u));
    if ((shift_2 > 24u)) {
        return 0u;
    }
    return ((((bits & 8388607u) | 8388608u) + (1u << (shift_2 - 1u))) >> shift_2);
}

uint encode_rgb9e5_(vec3 c_3) {
    int shared_exponent_1 = 0;
    uint _e2 = rgb9e5_channel_bits(c_3.x);
    uint _e4 = rgb9e5_channel_bits(c_3.y);
    uint _e6 = rgb9e5_channel_bits(c_3.z);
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

vec3 decode_rgb9e5_(uint w_4) {
    float scale = uintBitsToFloat((((w_4 >> 27u) + 103u) << 23u));
    return (vec3(float((w_4 & 511u)), float(((w_4 >> 9u) & 511u)), float(((w_4 >> 18u) & 511u))) * scale);
}

uint encoding_words(uint encoding) {
    switch(encoding) {
        case 0u: {
            return 3u;
        }
        case 1u: {
            return 2u;
        }
        default: {
            return 1u;
        }
    }
}

uvec3 encode_words(uint encoding_1, vec3 c_4) {
    switch(encoding_1) {
        case 0u: {
            uvec3 _e2 = encode_f32_(c_4);
            return _e2;
        }
        case 1u: {
            uvec2 _e3 = encode_f16_(c_4);
            return uvec3(_e3, 0u);
        }
        case 2u: {
            uint _e6 = encode_r11g11b10f(c_4);
            return uvec3(_e6, 0u, 0u);
        }
        default: {
            uint _e10 = encode_rgb9e5_(c_4);
            return uvec3(_e10, 0u, 0u);
        }
    }
}

vec3 decode_words(uint encoding_2, uvec3 w_5) {
    switch(encoding_2) {
        case 0u: {
            vec3 _e2 = decode_f32_(w_5);
            return _e2;
        }
        case 1u: {
            vec3 _e4 = decode_f16_(w_5.xy);
            return _e4;
        }
        case 2u: {
            vec3 _e6 = decode_r11g11b10f(w_5.x);
            return _e6;
        }
        default: {
            vec3 _e8 = decode_rgb9e5_(w_5.x);
            return _e8;
        }
    }
}

uint volume_probe_count() {
    uint _e3 = _group_0_binding_14_cs.counts.x;
    uint _e7 = _group_0_binding_14_cs.counts.y;
    uint _e12 = _group_0_binding_14_cs.counts.z;
    return ((_e3 * _e7) * _e12);
}

uvec3 volume_probe_index3_(uint probe) {
    uvec3 c_5 = _group_0_binding_14_cs.counts;
    return uvec3((probe % c_5.x), ((probe / c_5.x) % c_5.y), (probe / (c_5.x * c_5.y)));
}

uvec3 volume_probe_logical(uint probe_1) {
    uvec3 c_6 = _group_0_binding_14_cs.counts;
    uvec3 _e4 = volume_probe_index3_(probe_1);
    uvec3 _e8 = _group_0_binding_14_cs.scroll;
    return (((_e4 + c_6) - _e8) % c_6);
}

uint volume_probe_slot(uvec3 index) {
    uvec3 c_7 = _group_0_binding_14_cs.counts;
    uvec3 _e6 = _group_0_binding_14_cs.scroll;
    uvec3 s_1 = ((index + _e6) % c_7);
    return (s_1.x + (c_7.x * (s_1.y + (c_7.y * s_1.z))));
}

vec3 volume_probe_position(uint probe_2) {
    vec3 _e3 = _group_0_binding_14_cs.origin;
    vec3 _e6 = _group_0_binding_14_cs.spacing;
    uvec3 _e7 = volume_probe_logical(probe_2);
    return (_e3 + (_e6 * vec3(_e7)));
}

bool volume_probe_restarted(uint probe_3) {
    uvec3 _e1 = volume_probe_logical(probe_3);
    ivec3 l = ivec3(_e1);
    uvec3 _e5 = _group_0_binding_14_cs.counts;
    ivec3 c_8 = ivec3(_e5);
    ivec3 d = _group_0_binding_14_cs.scroll_delta;
    bvec3 entered = bvec3(bvec3(greaterThan(d, ivec3(0)).x && greaterThanEqual(l, (c_8 - d)).x, greaterThan(d, ivec3(0)).y && greaterThanEqual(l, (c_8 - d)).y, greaterThan(d, ivec3(0)).z && greaterThanEqual(l, (c_8 - d)).z).x || bvec3(lessThan(d, ivec3(0)).x && lessThan(l, -(d)).x, lessThan(d, ivec3(0)).y && lessThan(l, -(d)).y, lessThan(d, ivec3(0)).z && lessThan(l, -(d)).z).x, bvec3(greaterThan(d, ivec3(0)).x && greaterThanEqual(l, (c_8 - d)).x, greaterThan(d, ivec3(0)).y && greaterThanEqual(l, (c_8 - d)).y, greaterThan(d, ivec3(0)).z && greaterThanEqual(l, (c_8 - d)).z).y || bvec3(lessThan(d, ivec3(0)).x && lessThan(l, -(d)).x, lessThan(d, ivec3(0)).y && lessThan(l, -(d)).y, lessThan(d, ivec3(0)).z && lessThan(l, -(d)).z).y, bvec3(greaterThan(d, ivec3(0)).x && greaterThanEqual(l, (c_8 - d)).x, greaterThan(d, ivec3(0)).y && greaterThanEqual(l, (c_8 - d)).y, greaterThan(d, ivec3(0)).z && greaterThanEqual(l, (c_8 - d)).z).z || bvec3(lessThan(d, ivec3(0)).x && lessThan(l, -(d)).x, lessThan(d, ivec3(0)).y && lessThan(l, -(d)).y, lessThan(d, ivec3(0)).z && lessThan(l, -(d)).z).z);
    return any(entered);
}

uint atlas_texel(uint probe_4, uint res, uvec2 t) {
    uint tile = (res + 2u);
    uvec3 _e5 = volume_probe_index3_(probe_4);
    uint _e10 = _group_0_binding_14_cs.counts.x;
    uint column = (_e5.x + (_e10 * _e5.z));
    uint _e17 = _group_0_binding_14_cs.counts.x;
    uint _e22 = _group_0_binding_14_cs.counts.z;
    uint width = ((tile * _e17) * _e22);
    return (((((_e5.y * tile) + t.y) * width) + (column * tile)) + t.x);
}

uint distance_words(uint encoding_3) {
    return ((encoding_3 == ENCODING_F32_) ? 2u : 1u);
}

float usable(float x_5) {
    bool local_7 = false;
    bool _e1 = f32_is_finite(x_5);
    if (_e1) {
        local_7 = (x_5 > 0.0);
    } else {
        local_7 = false;
    }
    bool _e7 = local_7;
    return (_e7 ? x_5 : 0.0);
}

ProbeNeed probe_need(uint probe_5) {
    bool local_8 = false;
    bool local_9 = false;
    vec4 stats = vec4(0.0);
    uint full_1 = _group_0_binding_14_cs.rays_per_probe;
    uint _e6 = _group_0_binding_14_cs.fixed_rays;
    uint fixed_ = min(_e6, full_1);
    bool _e8 = volume_probe_restarted(probe_5);
    if (!(_e8)) {
        float _e15 = _group_0_binding_17_cs[probe_5].w;
        local_8 = (_e15 == PROBE_INACTIVE);
    } else {
        local_8 = false;
    }
    bool _e19 = local_8;
    if (_e19) {
        return ProbeNeed(fixed_, 0.0);
    }
    if (!(_e8)) {
        uint _e27 = _group_0_binding_21_cs[probe_5];
        local_9 = (_e27 != 0u);
    } else {
        local_9 = true;
    }
    bool young = local_9;
    vec4 _e34 = _group_0_binding_19_cs[probe_5];
    stats = _e34;
    if (young) {
        stats = vec4(0.0);
    }
    float _e39 = stats.w;
    float age = max(_e39, 0.0);
    float _e44 = _group_0_binding_14_cs.hysteresis;
    float windows = (age * (1.0 - _e44));
    bool settled = (windows >= SETTLED_WINDOWS);
    float _e51 = stats.y;
    float _e54 = stats.x;
    float _e57 = stats.x;
    float cv = ((_e57 > 1e-30) ? (sqrt(_e51) / _e54) : 0.0);
    float _e62 = usable(cv);
    float variability = (settled ? _e62 : 0.0);
    float _e67 = _group_0_binding_20_cs[probe_5];
    float _e68 = usable(_e67);
    float _e71 = _group_0_binding_14_cs.age_priority;
    float weight = (_e68 * (variability + (_e71 / (1.0 + windows))));
    uint _e79 = _group_0_binding_14_cs.min_rotated_rays;
    float _e82 = usable(weight);
    return ProbeNeed(min((fixed_ + _e79), full_1), _e82);
}

uint probe_share(ProbeNeed need, float lambda) {
    if ((need.weight == 0.0)) {
        return 0u;
    }
    uint _e8 = _group_0_binding_14_cs.rays_per_probe;
    uint cap = (_e8 - need.floor_);
    float granules = min(floor((lambda * need.weight)), float(((cap / RAY_GRANULE) + 1u)));
    return min((RAY_GRANULE * uint(granules)), cap);
}

uint workgroup_sum(uint lane_1, uint rays) {
    uint stride = 128u;
    lane_rays[lane_1] = rays;
    memoryBarrierShared();
    barrier();
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            uint _e22 = stride;
            stride = (_e22 / 2u);
        }
        loop_init = false;
        uint _e6 = stride;
        if ((_e6 > 0u)) {
        } else {
            break;
        }
        {
            uint _e9 = stride;
            if ((lane_1 < _e9)) {
                uint _e15 = lane_rays[lane_1];
                uint _e17 = stride;
                uint _e20 = lane_rays[(lane_1 + _e17)];
                lane_rays[lane_1] = (_e15 + _e20);
            }
            memoryBarrierShared();
            barrier();
        }
    }
    uint sum = lane_rays[0];
    memoryBarrierShared();
    barrier();
    return sum;
}

uvec2 workgroup_scan(uint lane_2, uint value) {
    uint offset = 1u;
    uint add = 0u;
    lane_rays[lane_2] = value;
    memoryBarrierShared();
    barrier();
    bool loop_init_1 = true;
    while(true) {
        if (!loop_init_1) {
            uint _e25 = offset;
            offset = (_e25 * 2u);
        }
        loop_init_1 = false;
        uint _e6 = offset;
        if ((_e6 < BUDGET_THREADS)) {
        } else {
            break;
        }
        {
            add = 0u;
            uint _e11 = offset;
            if ((lane_2 >= _e11)) {
                uint _e14 = offset;
                uint _e17 = lane_rays[(lane_2 - _e14)];
                add = _e17;
            }
            memoryBarrierShared();
            barrier();
            uint _e22 = lane_rays[lane_2];
            uint _e23 = add;
            lane_rays[lane_2] = (_e22 + _e23);
            memoryBarrierShared();
            barrier();
        }
    }
    uint _e30 = lane_rays[lane_2];
    uint _e33 = lane_rays[255];
    uvec2 scan = uvec2(_e30, _e33);
    memoryBarrierShared();
    barrier();
    return scan;
}

void main() {
    uint lane = gl_LocalInvocationIndex;
    bool local = false;
    bool local_1 = false;
    bool local_2 = false;
    bool local_3 = false;
    uint floors = 0u;
    uint p = 0u;
    uint lo = 0u;
    uint hi = 2139095040u;
    uint spent_lo = 0u;
    uint step_ = 0u;
    uint spent = 0u;
    uint p_1 = 0u;
    uint base = 0u;
    uint steps_before = 0u;
    uint start = 0u;
    uint count = 0u;
    uint step_1 = 0u;
    uint p_2 = 0u;
    uint _e1 = volume_probe_count();
    if (!((((2u * _e1) + 2u) > uint(_group_0_binding_1_cs.length())))) {
        local = (_e1 > uint(_group_0_binding_17_cs.length()));
    } else {
        local = true;
    }
    bool _e16 = local;
    if (!(_e16)) {
        local_1 = (_e1 > uint(_group_0_binding_19_cs.length()));
    } else {
        local_1 = true;
    }
    bool _e24 = local_1;
    if (!(_e24)) {
        local_2 = (_e1 > uint(_group_0_binding_20_cs.length()));
    } else {
        local_2 = true;
    }
    bool _e32 = local_2;
    if (!(_e32)) {
        local_3 = (_e1 > uint(_group_0_binding_21_cs.length()));
    } else {
        local_3 = true;
    }
    bool _e40 = local_3;
    if (_e40) {
        return;
    }
    p = lane;
    bool loop_init_2 = true;
    while(true) {
        if (!loop_init_2) {
            uint _e51 = p;
            p = (_e51 + BUDGET_THREADS);
        }
        loop_init_2 = false;
        uint _e44 = p;
        if ((_e44 < _e1)) {
        } else {
            break;
        }
        {
            uint _e46 = floors;
            uint _e47 = p;
            ProbeNeed _e48 = probe_need(_e47);
            floors = (_e46 + _e48.floor_);
        }
    }
    uint _e54 = floors;
    uint _e55 = workgroup_sum(lane, _e54);
    uint _e59 = _group_0_binding_14_cs.ray_budget;
    uint _e63 = _group_0_binding_14_cs.ray_budget;
    uint spare = ((_e63 > _e55) ? (_e59 - _e55) : 0u);
    bool loop_init_3 = true;
    while(true) {
        if (!loop_init_3) {
            uint _e101 = step_;
            step_ = (_e101 + 1u);
        }
        loop_init_3 = false;
        uint _e74 = step_;
        if ((_e74 < LAMBDA_STEPS)) {
        } else {
            break;
        }
        {
            uint _e77 = lo;
            uint _e78 = hi;
            uint _e79 = lo;
            uint mid = (_e77 + ((_e78 - _e79) / 2u));
            spent = 0u;
            p_1 = lane;
            bool loop_init_4 = true;
            while(true) {
                if (!loop_init_4) {
                    uint _e95 = p_1;
                    p_1 = (_e95 + BUDGET_THREADS);
                }
                loop_init_4 = false;
                uint _e87 = p_1;
                if ((_e87 < _e1)) {
                } else {
                    break;
                }
                {
                    uint _e89 = spent;
                    uint _e90 = p_1;
                    ProbeNeed _e91 = probe_need(_e90);
                    uint _e93 = probe_share(_e91, uintBitsToFloat(mid));
                    spent = (_e89 + _e93);
                }
            }
            uint _e98 = spent;
            uint _e99 = workgroup_sum(lane, _e98);
            if ((_e99 <= spare)) {
                lo = mid;
                spent_lo = _e99;
            } else {
                hi = mid;
            }
        }
    }
    uint _e104 = spent_lo;
    uint left = (spare - min(_e104, spare));
    bool loop_init_5 = true;
    while(true) {
        if (!loop_init_5) {
            uint _e166 = start;
            start = (_e166 + BUDGET_THREADS);
        }
        loop_init_5 = false;
        uint _e113 = start;
        if ((_e113 < _e1)) {
        } else {
            break;
        }
        {
            uint _e115 = start;
            uint p_3 = (_e115 + lane);
            count = 0u;
            step_1 = 0u;
            if ((p_3 < _e1)) {
                ProbeNeed _e122 = probe_need(p_3);
                uint _e123 = lo;
                uint _e125 = probe_share(_e122, uintBitsToFloat(_e123));
                count = (_e122.floor_ + _e125);
                uint _e128 = hi;
                uint _e130 = probe_share(_e122, uintBitsToFloat(_e128));
                step_1 = (_e130 - _e125);
            }
            uint _e132 = step_1;
            uvec2 _e133 = workgroup_scan(lane, _e132);
            uint _e134 = steps_before;
            if (((_e134 + _e133.x) <= left)) {
                uint _e138 = count;
                uint _e139 = step_1;
                count = (_e138 + _e139);
            }
            uint _e141 = steps_before;
            steps_before = (_e141 + _e133.y);
            uint _e144 = count;
            uvec2 _e145 = workgroup_scan(lane, _e144);
            if ((p_3 < _e1)) {
                uint _e151 = base;
                uint _e154 = count;
                _group_0_binding_1_cs[(2u * p_3)] = ((_e151 + _e145.x) - _e154);
                uint _e162 = count;
                _group_0_binding_1_cs[((2u * p_3) + 1u)] = _e162;
            }
            uint _e163 = base;
            base = (_e163 + _e145.y);
        }
    }
    if ((lane == 0u)) {
        uint _e175 = base;
        _group_0_binding_1_cs[(2u * _e1)] = _e175;
        _group_0_binding_1_cs[((2u * _e1) + 1u)] = 0u;
    }
    memoryBarrierShared();
    barrier();
    p_2 = lane;
    bool loop_init_6 = true;
    while(true) {
        if (!loop_init_6) {
            uint _e214 = p_2;
            p_2 = (_e214 + BUDGET_THREADS);
        }
        loop_init_6 = false;
        uint _e184 = p_2;
        if ((_e184 < _e1)) {
        } else {
            break;
        }
        {
            uint _e187 = p_2;
            uint _e189 = _group_0_binding_21_cs[_e187];
            if ((_e189 != 0u)) {
                uint _e193 = p_2;
                _group_0_binding_19_cs[_e193].w = 0.0;
            }
            uint _e198 = p_2;
            uint _e200 = _group_0_binding_21_cs[_e198];
            if (((_e200 & EVENT_SWITCHED) != 0u)) {
                uint _e206 = p_2;
                _group_0_binding_19_cs[_e206].z = 0.0;
            }
            uint _e211 = p_2;
            _group_0_binding_21_cs[_e211] = 0u;
        }
    }
    return;
}

