#version 310 es

precision highp float;
precision highp int;

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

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
struct CachedRay {
    vec4 direction;
    vec4 radiance;
};
struct TileThread {
    uint res;
    uint lin;
    bool interior;
    vec3 direction;
};
const uint SFIB_GOLDEN_Q32_ = 2654435769u;
const float SFIB_HALF_PI = 1.5707964;
const float SFIB_SQRT_HALF = 0.70710677;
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
const uint MAX_THREADS = 256u;
const float PROBE_INACTIVE = 1.0;
const float PROBE_REACTIVATED = 2.0;
const vec3 LUMINANCE = vec3(0.2126, 0.7152, 0.0722);
const uint TILE = 8u;
const bool CACHE_RAYS = true;

layout(std140, binding = 0) uniform VolumeParams_block_0Compute { VolumeParams _group_0_binding_14_cs; };

layout(std430, binding = 0) readonly buffer type_10_block_1Compute { uint _group_0_binding_1_cs[]; };

layout(std430, binding = 1) buffer type_10_block_2Compute { uint _group_0_binding_15_cs[]; };

layout(std430, binding = 2) readonly buffer type_12_block_3Compute { vec4 _group_0_binding_17_cs[]; };

layout(std430, binding = 3) buffer type_12_block_4Compute { vec4 _group_0_binding_19_cs[]; };

shared vec4 cached_direction[256];

shared vec4 cached_radiance[256];

shared vec4 tile_values[256];


vec2 sfib_cos_sin_turns(uint turns) {
    uint quadrant = (turns >> 22u);
    float f = (float((turns & 4194303u)) * 2.3841858e-7);
    float x_5 = ((f - 0.5) * SFIB_HALF_PI);
    float x2_ = (x_5 * x_5);
    float s_2 = (x_5 * (1.0 + (x2_ * (-0.16666667 + (x2_ * (0.008333334 + (x2_ * (-0.0001984127 + (x2_ * 2.7557319e-6)))))))));
    float c_5 = (1.0 + (x2_ * (-0.5 + (x2_ * (0.041666668 + (x2_ * (-0.0013888889 + (x2_ * (2.4801588e-5 + (x2_ * -2.755732e-7))))))))));
    float cos_a = ((c_5 - s_2) * SFIB_SQRT_HALF);
    float sin_a = ((s_2 + c_5) * SFIB_SQRT_HALF);
    switch(quadrant) {
        case 0u: {
            return vec2(cos_a, sin_a);
        }
        case 1u: {
            return vec2(-(sin_a), cos_a);
        }
        case 2u: {
            return vec2(-(cos_a), -(sin_a));
        }
        default: {
            return vec2(sin_a, -(cos_a));
        }
    }
}

vec3 sfib_direction(uint i, uint n) {
    uint turns_1 = ((i * SFIB_GOLDEN_Q32_) >> 8u);
    vec2 _e6 = sfib_cos_sin_turns(turns_1);
    float nf = float(n);
    float cos_theta = (float(((int(n) - (2 * int(i))) - 1)) / nf);
    float sin_theta = (sqrt((float(((2u * i) + 1u)) * float((((2u * n) - (2u * i)) - 1u)))) / nf);
    return vec3((_e6.x * sin_theta), (_e6.y * sin_theta), cos_theta);
}

vec3 probe_ray_direction(uint i_1, uint n_1, uint fixed_, mat3x3 rotation) {
    uint fixed_count = min(fixed_, n_1);
    if ((i_1 < fixed_count)) {
        vec3 _e6 = sfib_direction(i_1, fixed_count);
        return _e6;
    }
    vec3 _e9 = sfib_direction((i_1 - fixed_count), (n_1 - fixed_count));
    return (rotation * _e9);
}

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

uint f32_sanitized_bits(float x_1) {
    uint bits_1 = floatBitsToUint(x_1);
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

vec2 oct_sign_not_zero(vec2 v_1) {
    return mix(vec2(-1.0), vec2(1.0), greaterThanEqual(v_1, vec2(0.0)));
}

vec3 oct_decode(vec2 uv_in) {
    bool local_3 = false;
    vec3 d = vec3(0.0);
    bool _e2 = f32_is_finite(uv_in.x);
    if (_e2) {
        bool _e6 = f32_is_finite(uv_in.y);
        local_3 = _e6;
    } else {
        local_3 = false;
    }
    bool finite = local_3;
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
    vec3 s_3 = clamp(uintBitsToFloat(_e1), vec3(-65504.0), vec3(65504.0));
    return uvec2(packHalf2x16(s_3.xy), packHalf2x16(vec2(s_3.z, 0.0)));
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

uint ufloat_from_f32_(float x_2, uint mantissa_bits) {
    uint encoded = 0u;
    uint max_finite = ((30u << mantissa_bits) | ((1u << mantissa_bits) - 1u));
    uint _e9 = f32_sanitized_bits(x_2);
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

uint rgb9e5_channel_bits(float x_3) {
    bool local_4 = false;
    uint _e1 = f32_sanitized_bits(x_3);
    if (!(((_e1 & F32_SIGN) != 0u))) {
        local_4 = ((_e1 >> 23u) == 0u);
    } else {
        local_4 = true;
    }
    bool _e14 = local_4;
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
    uvec3 c_6 = _group_0_binding_14_cs.counts;
    return uvec3((probe % c_6.x), ((probe / c_6.x) % c_6.y), (probe / (c_6.x * c_6.y)));
}

uvec3 volume_probe_logical(uint probe_1) {
    uvec3 c_7 = _group_0_binding_14_cs.counts;
    uvec3 _e4 = volume_probe_index3_(probe_1);
    uvec3 _e8 = _group_0_binding_14_cs.scroll;
    return (((_e4 + c_7) - _e8) % c_7);
}

bool volume_probe_restarted(uint probe_2) {
    uvec3 _e1 = volume_probe_logical(probe_2);
    ivec3 l = ivec3(_e1);
    uvec3 _e5 = _group_0_binding_14_cs.counts;
    ivec3 c_8 = ivec3(_e5);
    ivec3 d_1 = _group_0_binding_14_cs.scroll_delta;
    bvec3 entered = bvec3(bvec3(greaterThan(d_1, ivec3(0)).x && greaterThanEqual(l, (c_8 - d_1)).x, greaterThan(d_1, ivec3(0)).y && greaterThanEqual(l, (c_8 - d_1)).y, greaterThan(d_1, ivec3(0)).z && greaterThanEqual(l, (c_8 - d_1)).z).x || bvec3(lessThan(d_1, ivec3(0)).x && lessThan(l, -(d_1)).x, lessThan(d_1, ivec3(0)).y && lessThan(l, -(d_1)).y, lessThan(d_1, ivec3(0)).z && lessThan(l, -(d_1)).z).x, bvec3(greaterThan(d_1, ivec3(0)).x && greaterThanEqual(l, (c_8 - d_1)).x, greaterThan(d_1, ivec3(0)).y && greaterThanEqual(l, (c_8 - d_1)).y, greaterThan(d_1, ivec3(0)).z && greaterThanEqual(l, (c_8 - d_1)).z).y || bvec3(lessThan(d_1, ivec3(0)).x && lessThan(l, -(d_1)).x, lessThan(d_1, ivec3(0)).y && lessThan(l, -(d_1)).y, lessThan(d_1, ivec3(0)).z && lessThan(l, -(d_1)).z).y, bvec3(greaterThan(d_1, ivec3(0)).x && greaterThanEqual(l, (c_8 - d_1)).x, greaterThan(d_1, ivec3(0)).y && greaterThanEqual(l, (c_8 - d_1)).y, greaterThan(d_1, ivec3(0)).z && greaterThanEqual(l, (c_8 - d_1)).z).z || bvec3(lessThan(d_1, ivec3(0)).x && lessThan(l, -(d_1)).x, lessThan(d_1, ivec3(0)).y && lessThan(l, -(d_1)).y, lessThan(d_1, ivec3(0)).z && lessThan(l, -(d_1)).z).z);
    return any(entered);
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

uint ray_header_words() {
    uint _e2 = volume_probe_count();
    uint _e8 = _group_0_binding_14_cs.ray_budget;
    return ((_e8 != 0u) ? (2u * (_e2 + 1u)) : 0u);
}

uvec2 probe_ray_span(uint probe_4) {
    uint _e3 = _group_0_binding_14_cs.ray_budget;
    if ((_e3 == 0u)) {
        uint _e8 = _group_0_binding_14_cs.rays_per_probe;
        uint _e12 = _group_0_binding_14_cs.rays_per_probe;
        return uvec2((probe_4 * _e8), _e12);
    }
    uint _e18 = _group_0_binding_1_cs[(2u * probe_4)];
    uint _e25 = _group_0_binding_1_cs[((2u * probe_4) + 1u)];
    return uvec2(_e18, _e25);
}

uint ray_slot_word(uint slot, uint stride) {
    uint _e2 = ray_header_words();
    return (_e2 + (slot * stride));
}

float mean_budget_rays() {
    uint _e0 = volume_probe_count();
    uint probes = max(_e0, 1u);
    uint _e5 = _group_0_binding_14_cs.ray_budget;
    uint whole = (_e5 / probes);
    uint _e9 = _group_0_binding_14_cs.rays_per_probe;
    if ((whole >= _e9)) {
        uint _e13 = _group_0_binding_14_cs.rays_per_probe;
        return float(_e13);
    }
    uint _e18 = _group_0_binding_14_cs.ray_budget;
    return (float(whole) + (float((_e18 % probes)) / float(probes)));
}

vec2 rotated_rays_and_mean(uint count) {
    uint _e3 = _group_0_binding_14_cs.fixed_rays;
    float fixed_1 = float(_e3);
    float _e9 = mean_budget_rays();
    return vec2(max((float(count) - fixed_1), 0.0), (_e9 - fixed_1));
}

float rays_over_mean(uint count_1) {
    bool local_5 = false;
    vec2 _e1 = rotated_rays_and_mean(count_1);
    uint _e4 = _group_0_binding_14_cs.ray_budget;
    if (!((_e4 == 0u))) {
        local_5 = (_e1.y <= 0.0);
    } else {
        local_5 = true;
    }
    bool _e14 = local_5;
    if (_e14) {
        return 1.0;
    }
    return (_e1.x / _e1.y);
}

float hysteresis_for_rays(float h, uint count_2) {
    bool local_6 = false;
    bool local_7 = false;
    bool local_8 = false;
    vec2 _e2 = rotated_rays_and_mean(count_2);
    uint _e5 = _group_0_binding_14_cs.ray_budget;
    if (!((_e5 == 0u))) {
        local_6 = (h <= 0.0);
    } else {
        local_6 = true;
    }
    bool _e14 = local_6;
    if (!(_e14)) {
        local_7 = (_e2.y <= 0.0);
    } else {
        local_7 = true;
    }
    bool _e22 = local_7;
    if (!(_e22)) {
        local_8 = (_e2.x == _e2.y);
    } else {
        local_8 = true;
    }
    bool _e30 = local_8;
    if (_e30) {
        return h;
    }
    return exp2(((log2(h) * _e2.x) / _e2.y));
}

bool probe_at_rest(float age) {
    bool local_9 = false;
    bool local_10 = false;
    uint _e3 = _group_0_binding_14_cs.ray_budget;
    if ((_e3 != 0u)) {
        local_9 = (age > 0.0);
    } else {
        local_9 = false;
    }
    bool _e11 = local_9;
    if (_e11) {
        float _e16 = _group_0_binding_14_cs.hysteresis;
        float _e22 = _group_0_binding_14_cs.rest_after_windows;
        local_10 = ((age * (1.0 - _e16)) >= _e22);
    } else {
        local_10 = false;
    }
    bool _e25 = local_10;
    return _e25;
}

mat3x3 update_rotation() {
    uint c_9 = ((uint(_group_0_binding_1_cs.length()) == 0u) ? 1u : 0u);
    vec3 _e10 = _group_0_binding_14_cs.rotation[c_9];
    vec3 _e16 = _group_0_binding_14_cs.rotation[(c_9 + 1u)];
    vec3 _e22 = _group_0_binding_14_cs.rotation[(c_9 + 2u)];
    return mat3x3(_e10, _e16, _e22);
}

CachedRay load_ray(uvec2 span, uint ray) {
    uvec3 w_6 = uvec3(0u);
    uint k_2 = 0u;
    bool local_11 = false;
    uint encoding_3 = _group_0_binding_14_cs.ray_encoding;
    uint _e5 = encoding_words(encoding_3);
    uint stride_1 = (_e5 + 1u);
    uint _e10 = ray_slot_word((span.x + ray), stride_1);
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            uint _e27 = k_2;
            k_2 = (_e27 + 1u);
        }
        loop_init = false;
        uint _e16 = k_2;
        if (((_e16 + 1u) < stride_1)) {
        } else {
            break;
        }
        {
            uint _e20 = k_2;
            uint _e23 = k_2;
            uint _e26 = _group_0_binding_1_cs[(_e10 + _e23)];
            w_6[_e20] = _e26;
        }
    }
    uvec3 _e30 = w_6;
    vec3 _e31 = decode_words(encoding_3, _e30);
    uint _e37 = _group_0_binding_1_cs[((_e10 + stride_1) - 1u)];
    float distance_ = uintBitsToFloat(_e37);
    uint _e42 = _group_0_binding_14_cs.fixed_rays;
    mat3x3 _e43 = update_rotation();
    vec3 _e44 = probe_ray_direction(ray, span.y, _e42, _e43);
    bool _e45 = f32_all_finite3_(_e31);
    if (_e45) {
        bool _e48 = f32_is_finite(distance_);
        local_11 = _e48;
    } else {
        local_11 = false;
    }
    bool valid = local_11;
    vec3 kept = (valid ? _e44 : vec3(0.0));
    return CachedRay(vec4(kept, distance_), vec4(_e31, 1.0));
}

vec4 accumulate(vec4 acc, vec3 direction, CachedRay r, bool irradiance) {
    float cosine = max(dot(direction, r.direction.xyz), 0.0);
    if ((cosine == 0.0)) {
        return acc;
    }
    if (irradiance) {
        if ((r.direction.w >= 0.0)) {
            return (acc + vec4((r.radiance.xyz * cosine), cosine));
        }
        return acc;
    }
    float _e22 = _group_0_binding_14_cs.distance_exponent;
    float w_7 = pow(cosine, _e22);
    float _e29 = _group_0_binding_14_cs.distance_clamp;
    float t_3 = min(abs(r.direction.w), _e29);
    return (acc + vec4((w_7 * t_3), ((w_7 * t_3) * t_3), 0.0, w_7));
}

uvec2 border_source(uvec2 t_1, uint res_1) {
    uvec2 s = uvec2(0u);
    bool local_12 = false;
    bool local_13 = false;
    bool local_14 = false;
    bool local_15 = false;
    bool local_16 = false;
    uint last = (res_1 + 1u);
    s = t_1;
    if (!((t_1.x == 0u))) {
        local_12 = (t_1.x == last);
    } else {
        local_12 = true;
    }
    bool _e14 = local_12;
    if (_e14) {
        if (!((t_1.y == 0u))) {
            local_14 = (t_1.y == last);
        } else {
            local_14 = true;
        }
        bool _e26 = local_14;
        local_13 = _e26;
    } else {
        local_13 = false;
    }
    bool _e28 = local_13;
    if (_e28) {
        return uvec2(((t_1.x == 0u) ? res_1 : 1u), ((t_1.y == 0u) ? res_1 : 1u));
    }
    if (!((t_1.y == 0u))) {
        local_15 = (t_1.y == last);
    } else {
        local_15 = true;
    }
    bool _e49 = local_15;
    if (_e49) {
        s = uvec2((last - t_1.x), ((t_1.y == 0u) ? 1u : res_1));
    } else {
        if (!((t_1.x == 0u))) {
            local_16 = (t_1.x == last);
        } else {
            local_16 = true;
        }
        bool _e67 = local_16;
        if (_e67) {
            s = uvec2(((t_1.x == 0u) ? 1u : res_1), (last - t_1.y));
        }
    }
    uvec2 _e76 = s;
    return _e76;
}

bool probe_restarts(uint probe_5) {
    bool local_17 = false;
    bool local_18 = false;
    uint _e3 = _group_0_binding_14_cs.first_update;
    if (!((_e3 != 0u))) {
        bool _e9 = volume_probe_restarted(probe_5);
        local_17 = _e9;
    } else {
        local_17 = true;
    }
    bool _e11 = local_17;
    if (!(_e11)) {
        float _e18 = _group_0_binding_17_cs[probe_5].w;
        local_18 = (_e18 == PROBE_REACTIVATED);
    } else {
        local_18 = true;
    }
    bool _e22 = local_18;
    return _e22;
}

bool probe_skipped(uint probe_6) {
    bool local_19 = false;
    uint _e1 = volume_probe_count();
    if (!((probe_6 >= _e1))) {
        float _e9 = _group_0_binding_17_cs[probe_6].w;
        local_19 = (_e9 == PROBE_INACTIVE);
    } else {
        local_19 = true;
    }
    bool _e13 = local_19;
    return _e13;
}

float hysteresis_for(float change, bool restart, uint rays, bool resting) {
    bool local_20 = false;
    bool local_21 = false;
    bool local_22 = false;
    bool local_23 = false;
    if (restart) {
        return 0.0;
    }
    float t_4 = _group_0_binding_14_cs.adaptive_threshold;
    vec2 _e8 = rotated_rays_and_mean(rays);
    uint _e11 = _group_0_binding_14_cs.ray_budget;
    if ((_e11 != 0u)) {
        local_20 = (_e8.x < _e8.y);
    } else {
        local_20 = false;
    }
    bool fewer = local_20;
    if (!(resting)) {
        local_21 = (change > t_4);
    } else {
        local_21 = false;
    }
    bool _e26 = local_21;
    if (_e26) {
        if (!(!(fewer))) {
            local_23 = (((change * change) * _e8.x) > ((t_4 * t_4) * _e8.y));
        } else {
            local_23 = true;
        }
        bool _e41 = local_23;
        local_22 = _e41;
    } else {
        local_22 = false;
    }
    bool stepped = local_22;
    float _e46 = _group_0_binding_14_cs.hysteresis;
    float _e49 = _group_0_binding_14_cs.hysteresis;
    float h_2 = (stepped ? (0.5 * _e49) : _e46);
    float _e53 = hysteresis_for_rays(h_2, rays);
    return _e53;
}

float warm_up(float h_1, float updates, uint rays_1) {
    uint _e5 = _group_0_binding_14_cs.ray_budget;
    if ((_e5 == 0u)) {
        return h_1;
    }
    if ((updates <= 0.0)) {
        return 0.0;
    }
    float _e11 = rays_over_mean(rays_1);
    return min(h_1, (updates / (updates + _e11)));
}

TileThread tile_thread(uvec3 local_24) {
    bool local_25 = false;
    bool local_26 = false;
    bool local_27 = false;
    if ((local_24.x >= 1u)) {
        local_25 = (local_24.x <= 6u);
    } else {
        local_25 = false;
    }
    bool _e13 = local_25;
    if (_e13) {
        local_26 = (local_24.y >= 1u);
    } else {
        local_26 = false;
    }
    bool _e20 = local_26;
    if (_e20) {
        local_27 = (local_24.y <= 6u);
    } else {
        local_27 = false;
    }
    bool interior = local_27;
    uvec2 texel_2 = (min(max(local_24.xy, uvec2(1u)), uvec2(6u)) - uvec2(1u));
    vec3 _e41 = oct_texel_direction(texel_2, 6u);
    return TileThread(6u, ((local_24.y * TILE) + local_24.x), interior, _e41);
}

vec4 gather_rays(uvec2 span_1, TileThread t_2, bool irradiance_1) {
    vec4 acc_1 = vec4(0.0);
    uint k_3 = 0u;
    bool local_28 = false;
    uint start = 0u;
    uint k_4 = 0u;
    bool local_29 = false;
    CachedRay r_1 = CachedRay(vec4(0.0), vec4(0.0));
    uint lin = t_2.lin;
    vec3 direction_1 = t_2.direction;
    bool interior_1 = t_2.interior;
    uint rays_3 = span_1.y;
    uint rotated = _group_0_binding_14_cs.fixed_rays;
    if (false) {
        k_3 = rotated;
        bool loop_init_1 = true;
        while(true) {
            if (!loop_init_1) {
                uint _e32 = k_3;
                k_3 = (_e32 + 1u);
            }
            loop_init_1 = false;
            uint _e22 = k_3;
            if ((_e22 < rays_3)) {
                local_28 = interior_1;
            } else {
                local_28 = false;
            }
            bool _e27 = local_28;
            if (_e27) {
            } else {
                break;
            }
            {
                vec4 _e28 = acc_1;
                uint _e29 = k_3;
                CachedRay _e30 = load_ray(span_1, _e29);
                vec4 _e31 = accumulate(_e28, direction_1, _e30, irradiance_1);
                acc_1 = _e31;
            }
        }
        vec4 _e35 = acc_1;
        return _e35;
    }
    start = rotated;
    bool loop_init_2 = true;
    while(true) {
        if (!loop_init_2) {
            uint _e81 = start;
            start = (_e81 + 64u);
        }
        loop_init_2 = false;
        uint _e37 = start;
        if ((_e37 < rays_3)) {
        } else {
            break;
        }
        {
            uint _e39 = start;
            if (((_e39 + lin) < rays_3)) {
                uint _e42 = start;
                CachedRay _e44 = load_ray(span_1, (_e42 + lin));
                cached_direction[lin] = _e44.direction;
                if (irradiance_1) {
                    cached_radiance[lin] = _e44.radiance;
                }
            }
            memoryBarrierShared();
            barrier();
            uint _e51 = start;
            uint count_4 = min(64u, (rays_3 - _e51));
            k_4 = 0u;
            bool loop_init_3 = true;
            while(true) {
                if (!loop_init_3) {
                    uint _e78 = k_4;
                    k_4 = (_e78 + 1u);
                }
                loop_init_3 = false;
                uint _e56 = k_4;
                if ((_e56 < count_4)) {
                    local_29 = interior_1;
                } else {
                    local_29 = false;
                }
                bool _e61 = local_29;
                if (_e61) {
                } else {
                    break;
                }
                {
                    uint _e63 = k_4;
                    vec4 _e65 = cached_direction[_e63];
                    r_1 = CachedRay(_e65, vec4(0.0));
                    if (irradiance_1) {
                        uint _e72 = k_4;
                        vec4 _e74 = cached_radiance[_e72];
                        r_1.radiance = _e74;
                    }
                    vec4 _e75 = acc_1;
                    CachedRay _e76 = r_1;
                    vec4 _e77 = accumulate(_e75, direction_1, _e76, irradiance_1);
                    acc_1 = _e77;
                }
            }
            memoryBarrierShared();
            barrier();
        }
    }
    vec4 _e83 = acc_1;
    return _e83;
}

void update_variability(uint probe_7, uint res_2, bool restart_1, uint rays_2) {
    float sum = 0.0;
    uint count_3 = 0u;
    uint y = 1u;
    uint x_4 = 0u;
    vec4 s_1 = vec4(0.0);
    bool loop_init_4 = true;
    while(true) {
        if (!loop_init_4) {
            uint _e35 = y;
            y = (_e35 + 1u);
        }
        loop_init_4 = false;
        uint _e10 = y;
        if ((_e10 <= res_2)) {
        } else {
            break;
        }
        {
            x_4 = 1u;
            bool loop_init_5 = true;
            while(true) {
                if (!loop_init_5) {
                    uint _e32 = x_4;
                    x_4 = (_e32 + 1u);
                }
                loop_init_5 = false;
                uint _e14 = x_4;
                if ((_e14 <= res_2)) {
                } else {
                    break;
                }
                {
                    uint _e17 = y;
                    uint _e20 = x_4;
                    float l_1 = tile_values[((_e17 * TILE) + _e20)].w;
                    if ((l_1 >= 0.0)) {
                        float _e27 = sum;
                        sum = (_e27 + l_1);
                        uint _e29 = count_3;
                        count_3 = (_e29 + 1u);
                    }
                }
            }
        }
    }
    vec4 _e40 = _group_0_binding_19_cs[probe_7];
    s_1 = _e40;
    if (restart_1) {
        s_1 = vec4(0.0);
    }
    uint _e44 = count_3;
    if ((_e44 == 0u)) {
        vec4 _e49 = s_1;
        _group_0_binding_19_cs[probe_7] = _e49;
        return;
    }
    float _e50 = sum;
    uint _e51 = count_3;
    float x_6 = (_e50 / float(_e51));
    float _e55 = s_1.z;
    float warm = (_e55 + 1.0);
    float _e59 = s_1.w;
    if ((_e59 == 0.0)) {
        s_1 = vec4(x_6, 0.0, warm, 1.0);
    } else {
        float _e67 = _group_0_binding_14_cs.hysteresis;
        float _e68 = hysteresis_for_rays(_e67, rays_2);
        float alpha = (1.0 - _e68);
        float _e72 = s_1.x;
        float d_2 = (x_6 - _e72);
        float _e75 = s_1.x;
        float mean = (_e75 + (alpha * d_2));
        float _e83 = s_1.y;
        float _e89 = s_1.w;
        s_1 = vec4(((mean < 7.888609e-31) ? 0.0 : mean), (_e68 * (_e83 + ((alpha * d_2) * d_2))), warm, (_e89 + 1.0));
    }
    vec4 _e95 = s_1;
    _group_0_binding_19_cs[probe_7] = _e95;
    return;
}

void main() {
    uvec3 group = gl_WorkGroupID;
    uvec3 groups = gl_NumWorkGroups;
    uvec3 local = gl_LocalInvocationID;
    uvec3 old = uvec3(0u);
    uint k = 0u;
    vec3 value = vec3(0.0);
    float luminance = -1.0;
    uint k_1 = 0u;
    uint probe_8 = (group.x + (group.y * groups.x));
    bool _e8 = probe_skipped(probe_8);
    if (_e8) {
        return;
    }
    bool _e9 = probe_restarts(probe_8);
    uvec2 _e10 = probe_ray_span(probe_8);
    float warm_1 = _group_0_binding_19_cs[probe_8].z;
    float _e18 = _group_0_binding_19_cs[probe_8].w;
    bool _e19 = probe_at_rest(_e18);
    TileThread _e20 = tile_thread(local);
    uint res_3 = _e20.res;
    uint lin_1 = _e20.lin;
    bool interior_2 = _e20.interior;
    vec4 _e25 = gather_rays(_e10, _e20, true);
    uint encoding_4 = _group_0_binding_14_cs.irradiance_encoding;
    uint _e29 = encoding_words(encoding_4);
    uint _e31 = atlas_texel(probe_8, res_3, local.xy);
    uint index = (_e31 * _e29);
    if (interior_2) {
        bool loop_init_6 = true;
        while(true) {
            if (!loop_init_6) {
                uint _e47 = k;
                k = (_e47 + 1u);
            }
            loop_init_6 = false;
            uint _e38 = k;
            if ((_e38 < _e29)) {
            } else {
                break;
            }
            {
                uint _e40 = k;
                uint _e43 = k;
                uint _e46 = _group_0_binding_15_cs[(index + _e43)];
                old[_e40] = _e46;
            }
        }
        uvec3 _e50 = old;
        vec3 _e51 = decode_words(encoding_4, _e50);
        value = _e51;
        if ((_e25.w > 0.0)) {
            vec3 fresh_linear = ((PI * _e25.xyz) / vec3(_e25.w));
            float _e64 = _group_0_binding_14_cs.gamma;
            vec3 fresh = pow(fresh_linear, vec3((1.0 / _e64)));
            float change_1 = max(abs((fresh - _e51)).x, max(abs((fresh - _e51)).y, abs((fresh - _e51)).z));
            float _e89 = hysteresis_for((change_1 / max(max(_e51.x, max(_e51.y, _e51.z)), 0.0001)), _e9, _e10.y, _e19);
            float _e91 = warm_up(_e89, warm_1, _e10.y);
            float _e97 = _group_0_binding_14_cs.gamma;
            vec3 previous_linear = pow(max(_e51, vec3(0.0)), vec3(_e97));
            vec3 mixed = mix(fresh_linear, previous_linear, _e91);
            float _e109 = _group_0_binding_14_cs.gamma;
            value = pow(mix(mixed, vec3(0.0), lessThan(mixed, vec3(7.888609e-31))), vec3((1.0 / _e109)));
        } else {
            if (_e9) {
                value = vec3(0.0);
            }
        }
        if ((_e25.w > 0.0)) {
            luminance = dot(((PI * _e25.xyz) / vec3(_e25.w)), LUMINANCE);
        }
        vec3 _e131 = value;
        float _e132 = luminance;
        tile_values[lin_1] = vec4(_e131, _e132);
    }
    memoryBarrierShared();
    barrier();
    if ((lin_1 == 0u)) {
        update_variability(probe_8, res_3, _e9, _e10.y);
    }
    uvec2 _e138 = border_source(local.xy, res_3);
    vec4 _e146 = tile_values[((_e138.y * TILE) + _e138.x)];
    uvec3 _e148 = encode_words(encoding_4, _e146.xyz);
    bool loop_init_7 = true;
    while(true) {
        if (!loop_init_7) {
            uint _e159 = k_1;
            k_1 = (_e159 + 1u);
        }
        loop_init_7 = false;
        uint _e151 = k_1;
        if ((_e151 < _e29)) {
        } else {
            break;
        }
        {
            uint _e154 = k_1;
            uint _e157 = k_1;
            _group_0_binding_15_cs[(index + _e154)] = _e148[_e157];
        }
    }
    return;
}

