#version 450 core
#extension GL_ARB_compute_shader : require
#extension GL_ARB_shader_storage_buffer_object : require
layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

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
    float rest_after_windows;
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
const float PROBE_ACTIVE = 0.0;
const float PROBE_INACTIVE = 1.0;
const float PROBE_REACTIVATED = 2.0;
const uint DDGI_SKIP_ZERO_WEIGHT = 1u;
const uint WORKGROUP_SIZE = 64u;

layout(std140, binding = 0) uniform VolumeParams_block_0Compute { VolumeParams _group_0_binding_14_cs; };

layout(std430, binding = 2) readonly buffer type_9_block_1Compute { uint _group_0_binding_15_cs[]; };

layout(std430, binding = 3) readonly buffer type_9_block_2Compute { uint _group_0_binding_16_cs[]; };

layout(std430, binding = 4) readonly buffer type_11_block_3Compute { vec4 _group_0_binding_17_cs[]; };

layout(std430, binding = 0) readonly buffer type_11_block_4Compute { vec4 _group_0_binding_0_cs[]; };

layout(std430, binding = 1) buffer type_11_block_5Compute { vec4 _group_0_binding_1_cs[]; };


bool f32_is_finite(float x) {
    return ((floatBitsToUint(x) & F32_EXPONENT) != F32_EXPONENT);
}

bool f32_all_finite3_(vec3 v) {
    bool local_1 = false;
    bool local_2 = false;
    bool _e2 = f32_is_finite(v.x);
    if (_e2) {
        bool _e6 = f32_is_finite(v.y);
        local_1 = _e6;
    } else {
        local_1 = false;
    }
    bool _e8 = local_1;
    if (_e8) {
        bool _e12 = f32_is_finite(v.z);
        local_2 = _e12;
    } else {
        local_2 = false;
    }
    bool _e14 = local_2;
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
    vec2 p_3 = (_e42.xy / vec2(_e44));
    float _e48 = d.z;
    if ((_e48 < 0.0)) {
        vec2 _e56 = oct_sign_not_zero(p_3);
        return ((vec2(1.0) - abs(p_3.yx)) * _e56);
    }
    return p_3;
}

vec3 decode_f32_(uvec3 w) {
    return uintBitsToFloat(w);
}

vec3 decode_f16_(uvec2 w_1) {
    return vec3(unpackHalf2x16(w_1.x), unpackHalf2x16(w_1.y).x);
}

float ufloat_to_f32_(uint w_2, uint mantissa_bits) {
    uint exponent = (w_2 >> mantissa_bits);
    uint mantissa = (w_2 & ((1u << mantissa_bits) - 1u));
    if ((exponent == 0u)) {
        return (float(mantissa) * uintBitsToFloat(((113u - mantissa_bits) << 23u)));
    }
    if ((exponent == 31u)) {
        return uintBitsToFloat((1191182336u | (((1u << mantissa_bits) - 1u) << (23u - mantissa_bits))));
    }
    return uintBitsToFloat((((exponent + 112u) << 23u) | (mantissa << (23u - mantissa_bits))));
}

vec3 decode_r11g11b10f(uint w_3) {
    float _e4 = ufloat_to_f32_((w_3 & 2047u), 6u);
    float _e10 = ufloat_to_f32_(((w_3 >> 11u) & 2047u), 6u);
    float _e14 = ufloat_to_f32_((w_3 >> 22u), 5u);
    return vec3(_e4, _e10, _e14);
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

vec3 decode_words(uint encoding_1, uvec3 w_5) {
    switch(encoding_1) {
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

uvec3 volume_probe_index3_(uint probe) {
    uvec3 c = _group_0_binding_14_cs.counts;
    return uvec3((probe % c.x), ((probe / c.x) % c.y), (probe / (c.x * c.y)));
}

uvec3 volume_probe_logical(uint probe_1) {
    uvec3 c_1 = _group_0_binding_14_cs.counts;
    uvec3 _e4 = volume_probe_index3_(probe_1);
    uvec3 _e8 = _group_0_binding_14_cs.scroll;
    return (((_e4 + c_1) - _e8) % c_1);
}

uint volume_probe_slot(uvec3 index) {
    uvec3 c_2 = _group_0_binding_14_cs.counts;
    uvec3 _e6 = _group_0_binding_14_cs.scroll;
    uvec3 s = ((index + _e6) % c_2);
    return (s.x + (c_2.x * (s.y + (c_2.y * s.z))));
}

vec3 volume_probe_position(uint probe_2) {
    vec3 _e3 = _group_0_binding_14_cs.origin;
    vec3 _e6 = _group_0_binding_14_cs.spacing;
    uvec3 _e7 = volume_probe_logical(probe_2);
    return (_e3 + (_e6 * vec3(_e7)));
}

uint atlas_texel(uint probe_3, uint res, uvec2 t) {
    uint tile = (res + 2u);
    uvec3 _e5 = volume_probe_index3_(probe_3);
    uint _e10 = _group_0_binding_14_cs.counts.x;
    uint column = (_e5.x + (_e10 * _e5.z));
    uint _e17 = _group_0_binding_14_cs.counts.x;
    uint _e22 = _group_0_binding_14_cs.counts.z;
    uint width = ((tile * _e17) * _e22);
    return (((((_e5.y * tile) + t.y) * width) + (column * tile)) + t.x);
}

uint distance_words(uint encoding_2) {
    return ((encoding_2 == ENCODING_F32_) ? 2u : 1u);
}

bool ddgi_probe_active(uint probe_4) {
    float _e4 = _group_0_binding_17_cs[probe_4].w;
    return (_e4 != PROBE_INACTIVE);
}

vec3 ddgi_probe_position(uint probe_5) {
    vec3 _e1 = volume_probe_position(probe_5);
    vec4 _e4 = _group_0_binding_17_cs[probe_5];
    return (_e1 + _e4.xyz);
}

vec3 read_irradiance_texel(uint probe_6, uvec2 t_1) {
    uvec3 w_6 = uvec3(0u);
    uint k = 0u;
    uint _e4 = _group_0_binding_14_cs.irradiance_encoding;
    uint _e5 = encoding_words(_e4);
    uint _e8 = _group_0_binding_14_cs.irradiance_res;
    uint _e9 = atlas_texel(probe_6, _e8, t_1);
    uint base = (_e9 * _e5);
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            uint _e25 = k;
            k = (_e25 + 1u);
        }
        loop_init = false;
        uint _e16 = k;
        if ((_e16 < _e5)) {
        } else {
            break;
        }
        {
            uint _e18 = k;
            uint _e21 = k;
            uint _e24 = _group_0_binding_15_cs[(base + _e21)];
            w_6[_e18] = _e24;
        }
    }
    uint _e30 = _group_0_binding_14_cs.irradiance_encoding;
    uvec3 _e31 = w_6;
    vec3 _e32 = decode_words(_e30, _e31);
    return _e32;
}

vec2 read_distance_texel(uint probe_7, uvec2 t_2) {
    uint _e4 = _group_0_binding_14_cs.distance_encoding;
    uint _e5 = distance_words(_e4);
    uint _e8 = _group_0_binding_14_cs.distance_res;
    uint _e9 = atlas_texel(probe_7, _e8, t_2);
    uint base_1 = (_e9 * _e5);
    if ((_e5 == 2u)) {
        uint _e15 = _group_0_binding_16_cs[base_1];
        uint _e21 = _group_0_binding_16_cs[(base_1 + 1u)];
        return vec2(uintBitsToFloat(_e15), uintBitsToFloat(_e21));
    }
    uint _e26 = _group_0_binding_16_cs[base_1];
    return unpackHalf2x16(_e26);
}

vec2 tile_position(vec3 d_1, uint res_1) {
    vec2 _e2 = oct_encode(d_1);
    return (clamp((((_e2 * 0.5) + vec2(0.5)) * float(res_1)), vec2(0.0), vec2(float(res_1))) + vec2(0.5));
}

vec3 bilinear_irradiance(uint probe_8, vec3 d_2) {
    uint _e4 = _group_0_binding_14_cs.irradiance_res;
    vec2 _e5 = tile_position(d_2, _e4);
    uvec2 i = uvec2(floor(_e5));
    vec2 f = (_e5 - floor(_e5));
    vec3 _e10 = read_irradiance_texel(probe_8, i);
    vec3 _e15 = read_irradiance_texel(probe_8, (i + uvec2(1u, 0u)));
    vec3 _e20 = read_irradiance_texel(probe_8, (i + uvec2(0u, 1u)));
    vec3 _e25 = read_irradiance_texel(probe_8, (i + uvec2(1u, 1u)));
    return mix(mix(_e10, _e15, f.x), mix(_e20, _e25, f.x), f.y);
}

vec2 bilinear_distance(uint probe_9, vec3 d_3) {
    uint _e4 = _group_0_binding_14_cs.distance_res;
    vec2 _e5 = tile_position(d_3, _e4);
    uvec2 i_1 = uvec2(floor(_e5));
    vec2 f_1 = (_e5 - floor(_e5));
    vec2 _e10 = read_distance_texel(probe_9, i_1);
    vec2 _e15 = read_distance_texel(probe_9, (i_1 + uvec2(1u, 0u)));
    vec2 _e20 = read_distance_texel(probe_9, (i_1 + uvec2(0u, 1u)));
    vec2 _e25 = read_distance_texel(probe_9, (i_1 + uvec2(1u, 1u)));
    return mix(mix(_e10, _e15, f_1.x), mix(_e20, _e25, f_1.x), f_1.y);
}

vec3 ddgi_biased_position(vec3 p, vec3 n, vec3 v_3) {
    uint _e5 = _group_0_binding_14_cs.bias_mode;
    if ((_e5 == 0u)) {
        vec3 s_1 = _group_0_binding_14_cs.spacing;
        float min_spacing = min(s_1.x, min(s_1.y, s_1.z));
        float _e25 = _group_0_binding_14_cs.self_shadow_bias;
        return (p + (((0.2 * n) + (0.8 * v_3)) * ((0.75 * min_spacing) * _e25)));
    }
    float _e31 = _group_0_binding_14_cs.normal_bias;
    float _e36 = _group_0_binding_14_cs.view_bias;
    return ((p + (n * _e31)) + (v_3 * _e36));
}

vec3 ddgi_irradiance(vec3 p_1, vec3 n_1, vec3 v_4) {
    vec3 sum = vec3(0.0);
    float weight_sum = 0.0;
    vec3 plain_sum = vec3(0.0);
    uint corner = 0u;
    float trilinear = 0.0;
    bool local_3 = false;
    float weight = 0.0;
    bool local_4 = false;
    vec3 encoded = vec3(0.0);
    vec3 _e3 = ddgi_biased_position(p_1, n_1, v_4);
    uvec3 _e6 = _group_0_binding_14_cs.counts;
    vec3 last = vec3(max((ivec3(_e6) - ivec3(2)), ivec3(0)));
    vec3 _e17 = _group_0_binding_14_cs.origin;
    vec3 _e21 = _group_0_binding_14_cs.spacing;
    vec3 grid = ((_e3 - _e17) / _e21);
    vec3 base_2 = clamp(floor(grid), vec3(0.0), last);
    vec3 alpha = clamp((grid - base_2), vec3(0.0), vec3(1.0));
    bool loop_init_1 = true;
    while(true) {
        if (!loop_init_1) {
            uint _e173 = corner;
            corner = (_e173 + 1u);
        }
        loop_init_1 = false;
        uint _e43 = corner;
        if ((_e43 < 8u)) {
        } else {
            break;
        }
        {
            uint _e46 = corner;
            uint _e49 = corner;
            uint _e54 = corner;
            uvec3 offset = uvec3((_e46 & 1u), ((_e49 >> 1u) & 1u), (_e54 >> 2u));
            uvec3 _e62 = _group_0_binding_14_cs.counts;
            uvec3 index_1 = min((uvec3(base_2) + offset), (_e62 - uvec3(1u)));
            uint _e67 = volume_probe_slot(index_1);
            vec3 _e68 = ddgi_probe_position(_e67);
            vec3 tri3_ = mix((vec3(1.0) - alpha), alpha, equal(offset, uvec3(1u)));
            trilinear = ((tri3_.x * tri3_.y) * tri3_.z);
            bool _e82 = ddgi_probe_active(_e67);
            if (!(_e82)) {
                trilinear = 0.0;
            }
            float _e85 = trilinear;
            if ((_e85 == 0.0)) {
                local_3 = true;
            } else {
                local_3 = false;
            }
            bool _e95 = local_3;
            if (_e95) {
                continue;
            }
            vec3 _e96 = bilinear_irradiance(_e67, n_1);
            vec3 _e97 = plain_sum;
            float _e98 = trilinear;
            plain_sum = (_e97 + (_e96 * _e98));
            vec3 to_probe = (_e68 - p_1);
            float to_probe_len = length(to_probe);
            weight = 1.0;
            if ((to_probe_len > 0.0)) {
                float wrap = ((dot((to_probe / vec3(to_probe_len)), n_1) + 1.0) * 0.5);
                weight = ((wrap * wrap) + 0.2);
            }
            vec3 from_probe = (_e3 - _e68);
            float r = length(from_probe);
            if ((r > 0.0)) {
                uint _e125 = _group_0_binding_14_cs.visibility;
                local_4 = (_e125 != 0u);
            } else {
                local_4 = false;
            }
            bool _e129 = local_4;
            if (_e129) {
                vec2 _e132 = bilinear_distance(_e67, (from_probe / vec3(r)));
                float mean = _e132.x;
                if ((r > mean)) {
                    float variance = abs((_e132.y - (mean * mean)));
                    float excess = (r - mean);
                    float chebyshev = (variance / max((variance + (excess * excess)), 1e-30));
                    float _e145 = weight;
                    weight = (_e145 * max(((chebyshev * chebyshev) * chebyshev), 0.05));
                }
            }
            float _e151 = weight;
            if ((_e151 < 0.2)) {
                float _e154 = weight;
                float _e155 = weight;
                float _e157 = weight;
                weight = (((_e154 * _e155) * _e157) * 25.0);
            }
            float _e161 = weight;
            float _e164 = trilinear;
            weight = (max(_e161, 1e-6) * _e164);
            vec3 _e166 = sum;
            float _e167 = weight;
            sum = (_e166 + (_e96 * _e167));
            float _e170 = weight_sum;
            float _e171 = weight;
            weight_sum = (_e170 + _e171);
        }
    }
    vec3 _e176 = plain_sum;
    encoded = _e176;
    float _e178 = weight_sum;
    if ((_e178 > 1e-20)) {
        vec3 _e181 = sum;
        float _e182 = weight_sum;
        encoded = (_e181 / vec3(_e182));
    }
    vec3 _e185 = encoded;
    float _e191 = _group_0_binding_14_cs.gamma;
    return pow(max(_e185, vec3(0.0)), vec3(_e191));
}

float ddgi_cascade_weight(vec3 p_2) {
    float _e3 = _group_0_binding_14_cs.cascade_band;
    if ((_e3 <= 0.0)) {
        return 1.0;
    }
    vec3 _e9 = _group_0_binding_14_cs.origin;
    vec3 _e13 = _group_0_binding_14_cs.spacing;
    vec3 grid_1 = ((p_2 - _e9) / _e13);
    uvec3 _e17 = _group_0_binding_14_cs.counts;
    vec3 inside = min(grid_1, (vec3((_e17 - uvec3(1u))) - grid_1));
    float _e31 = _group_0_binding_14_cs.cascade_band;
    return clamp((min(inside.x, min(inside.y, inside.z)) / _e31), 0.0, 1.0);
}

void main() {
    uvec3 gid = gl_GlobalInvocationID;
    uvec3 groups = gl_NumWorkGroups;
    bool local = false;
    uint i_2 = (gid.x + ((gid.y * groups.x) * WORKGROUP_SIZE));
    if ((((3u * i_2) + 2u) < uint(_group_0_binding_0_cs.length()))) {
        local = (i_2 < uint(_group_0_binding_1_cs.length()));
    } else {
        local = false;
    }
    bool _e22 = local;
    if (_e22) {
        vec4 _e27 = _group_0_binding_0_cs[(3u * i_2)];
        vec3 p_4 = _e27.xyz;
        vec4 _e35 = _group_0_binding_0_cs[((3u * i_2) + 1u)];
        vec3 n_2 = _e35.xyz;
        vec4 _e43 = _group_0_binding_0_cs[((3u * i_2) + 2u)];
        vec3 v_5 = _e43.xyz;
        vec4 so_far = _group_0_binding_1_cs[i_2];
        float _e49 = ddgi_cascade_weight(p_4);
        float share = (so_far.w * _e49);
        if ((share > 0.0)) {
            vec3 _e56 = ddgi_irradiance(p_4, n_2, v_5);
            _group_0_binding_1_cs[i_2] = vec4((so_far.xyz + (share * _e56)), (so_far.w - share));
            return;
        } else {
            return;
        }
    } else {
        return;
    }
}

