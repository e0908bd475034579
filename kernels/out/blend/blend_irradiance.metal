// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size1;
    uint size2;
    uint size3;
    uint size4;
};

struct VolumeParams {
    metal::float3x3 rotation;
    metal::packed_float3 origin;
    uint rays_per_probe;
    metal::packed_float3 spacing;
    uint fixed_rays;
    metal::packed_uint3 counts;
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
    metal::packed_uint3 scroll;
    float min_frontface_distance;
    metal::packed_int3 scroll_delta;
    uint frame;
    uint ray_budget;
    uint min_rotated_rays;
    float age_priority;
    float rest_after_windows;
};
typedef uint type_10[1];
typedef metal::float4 type_12[1];
struct type_13 {
    metal::float4 inner[256];
};
struct CachedRay {
    metal::float4 direction;
    metal::float4 radiance;
};
struct TileThread {
    uint res;
    uint lin;
    bool interior;
    char _pad3[7];
    metal::float3 direction;
};
constant uint SFIB_GOLDEN_Q32_ = 2654435769u;
constant float SFIB_HALF_PI = 1.5707964;
constant float SFIB_SQRT_HALF = 0.70710677;
constant uint F32_SIGN = 2147483648u;
constant uint F32_EXPONENT = 2139095040u;
constant uint F32_MAX_BITS = 2139095039u;
constant float F16_MAX = 65504.0;
constant uint RGB9E5_MAX_BITS = 1199538176u;
constant uint ENCODING_F32_ = 0u;
constant uint ENCODING_F16_ = 1u;
constant uint ENCODING_R11G11B10F = 2u;
constant uint ENCODING_RGB9E5_ = 3u;
constant float PI = 3.1415927;
constant uint MAX_THREADS = 256u;
constant float PROBE_INACTIVE = 1.0;
constant float PROBE_REACTIVATED = 2.0;
constant metal::float3 LUMINANCE = metal::float3(0.2126, 0.7152, 0.0722);
constant uint TILE = 8u;
constant bool CACHE_RAYS = true;

metal::float2 sfib_cos_sin_turns(
    uint turns
) {
    uint quadrant = turns >> 22u;
    float f = static_cast<float>(turns & 4194303u) * 0.00000023841858;
    float x_5 = (f - 0.5) * SFIB_HALF_PI;
    float x2_ = x_5 * x_5;
    float s_2 = x_5 * (1.0 + (x2_ * (-0.16666667 + (x2_ * (0.008333334 + (x2_ * (-0.0001984127 + (x2_ * 0.0000027557319))))))));
    float c_5 = 1.0 + (x2_ * (-0.5 + (x2_ * (0.041666668 + (x2_ * (-0.0013888889 + (x2_ * (0.000024801588 + (x2_ * -0.0000002755732)))))))));
    float cos_a = (c_5 - s_2) * SFIB_SQRT_HALF;
    float sin_a = (s_2 + c_5) * SFIB_SQRT_HALF;
    switch(quadrant) {
        case 0u: {
            return metal::float2(cos_a, sin_a);
        }
        case 1u: {
            return metal::float2(-(sin_a), cos_a);
        }
        case 2u: {
            return metal::float2(-(cos_a), -(sin_a));
        }
        default: {
            return metal::float2(sin_a, -(cos_a));
        }
    }
}

metal::float3 sfib_direction(
    uint i,
    uint n
) {
    uint turns_1 = (i * SFIB_GOLDEN_Q32_) >> 8u;
    metal::float2 _e6 = sfib_cos_sin_turns(turns_1);
    float nf = static_cast<float>(n);
    float cos_theta = static_cast<float>(as_type<int>(as_type<uint>(as_type<int>(as_type<uint>(static_cast<int>(n)) - as_type<uint>(as_type<int>(as_type<uint>(2) * as_type<uint>(static_cast<int>(i)))))) - as_type<uint>(1))) / nf;
    float sin_theta = metal::sqrt(static_cast<float>((2u * i) + 1u) * static_cast<float>(((2u * n) - (2u * i)) - 1u)) / nf;
    return metal::float3(_e6.x * sin_theta, _e6.y * sin_theta, cos_theta);
}

metal::float3 probe_ray_direction(
    uint i_1,
    uint n_1,
    uint fixed,
    metal::float3x3 rotation
) {
    uint fixed_count = metal::min(fixed, n_1);
    if (i_1 < fixed_count) {
        metal::float3 _e6 = sfib_direction(i_1, fixed_count);
        return _e6;
    }
    metal::float3 _e9 = sfib_direction(i_1 - fixed_count, n_1 - fixed_count);
    return rotation * _e9;
}

bool f32_is_finite(
    float x
) {
    return (as_type<uint>(x) & F32_EXPONENT) != F32_EXPONENT;
}

bool f32_all_finite3_(
    metal::float3 v
) {
    bool local_1 = {};
    bool local_2 = {};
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

uint f32_sanitized_bits(
    float x_1
) {
    uint bits_1 = as_type<uint>(x_1);
    uint magnitude = bits_1 & 2147483647u;
    if (magnitude > F32_EXPONENT) {
        return 0u;
    }
    if (magnitude == F32_EXPONENT) {
        return (bits_1 & F32_SIGN) | F32_MAX_BITS;
    }
    if (magnitude < 8388608u) {
        return bits_1 & F32_SIGN;
    }
    return bits_1;
}

metal::float2 oct_sign_not_zero(
    metal::float2 v_1
) {
    return metal::select(metal::float2(-1.0), metal::float2(1.0), v_1 >= metal::float2(0.0));
}

metal::float3 oct_decode(
    metal::float2 uv_in
) {
    bool local_3 = {};
    metal::float3 d = {};
    bool _e2 = f32_is_finite(uv_in.x);
    if (_e2) {
        bool _e6 = f32_is_finite(uv_in.y);
        local_3 = _e6;
    } else {
        local_3 = false;
    }
    bool finite = local_3;
    metal::float2 uv = finite ? metal::clamp(uv_in, metal::float2(-1.0), metal::float2(1.0)) : metal::float2(0.0);
    d = metal::float3(uv, (1.0 - metal::abs(uv.x)) - metal::abs(uv.y));
    float _e27 = d.z;
    if (_e27 < 0.0) {
        metal::float3 _e32 = d;
        metal::float3 _e36 = d;
        metal::float2 _e38 = oct_sign_not_zero(_e36.xy);
        float _e41 = d.z;
        d = metal::float3((metal::float2(1.0) - metal::abs(_e32.yx)) * _e38, _e41);
    }
    metal::float3 _e43 = d;
    return metal::normalize(_e43);
}

metal::float2 oct_texel_uv(
    metal::uint2 texel,
    uint resolution
) {
    return (static_cast<metal::float2>((2u * texel) + metal::uint2(1u)) / metal::float2(static_cast<float>(resolution))) - metal::float2(1.0);
}

metal::float3 oct_texel_direction(
    metal::uint2 texel_1,
    uint resolution_1
) {
    metal::float2 _e2 = oct_texel_uv(texel_1, resolution_1);
    metal::float3 _e3 = oct_decode(_e2);
    return _e3;
}

metal::uint3 encode_f32_(
    metal::float3 c
) {
    uint _e2 = f32_sanitized_bits(c.x);
    uint _e4 = f32_sanitized_bits(c.y);
    uint _e6 = f32_sanitized_bits(c.z);
    return metal::uint3(_e2, _e4, _e6);
}

metal::float3 decode_f32_(
    metal::uint3 w
) {
    return as_type<metal::float3>(w);
}

metal::uint2 encode_f16_(
    metal::float3 c_1
) {
    metal::uint3 _e1 = encode_f32_(c_1);
    metal::float3 s_3 = metal::clamp(as_type<metal::float3>(_e1), metal::float3(-65504.0), metal::float3(65504.0));
    return metal::uint2(as_type<uint>(half2(s_3.xy)), as_type<uint>(half2(metal::float2(s_3.z, 0.0))));
}

metal::float3 decode_f16_(
    metal::uint2 w_1
) {
    return metal::float3(float2(as_type<half2>(w_1.x)), float2(as_type<half2>(w_1.y)).x);
}

uint shift_round_even(
    uint full,
    uint shift
) {
    if (shift == 0u) {
        return full;
    }
    if (shift > 24u) {
        return 0u;
    }
    uint half_ = 1u << (shift - 1u);
    return (((full + half_) - 1u) + ((full >> shift) & 1u)) >> shift;
}

uint ufloat_from_f32_(
    float x_2,
    uint mantissa_bits
) {
    uint encoded = {};
    uint max_finite = (30u << mantissa_bits) | ((1u << mantissa_bits) - 1u);
    uint _e9 = f32_sanitized_bits(x_2);
    if ((_e9 & F32_SIGN) != 0u) {
        return 0u;
    }
    uint exponent = _e9 >> 23u;
    if (exponent == 0u) {
        return 0u;
    }
    uint mantissa = _e9 & 8388607u;
    if (exponent >= 113u) {
        uint rebiased = ((exponent - 112u) << 23u) | mantissa;
        uint shift_1 = 23u - mantissa_bits;
        uint half_1 = 1u << (shift_1 - 1u);
        encoded = (((rebiased + half_1) - 1u) + ((rebiased >> shift_1) & 1u)) >> shift_1;
    } else {
        uint _e49 = shift_round_even(mantissa | 8388608u, (136u - mantissa_bits) - exponent);
        encoded = _e49;
    }
    uint _e50 = encoded;
    return metal::min(_e50, max_finite);
}

float ufloat_to_f32_(
    uint w_2,
    uint mantissa_bits_1
) {
    uint exponent_1 = w_2 >> mantissa_bits_1;
    uint mantissa_1 = w_2 & ((1u << mantissa_bits_1) - 1u);
    if (exponent_1 == 0u) {
        return static_cast<float>(mantissa_1) * as_type<float>((113u - mantissa_bits_1) << 23u);
    }
    if (exponent_1 == 31u) {
        return as_type<float>(1191182336u | (((1u << mantissa_bits_1) - 1u) << (23u - mantissa_bits_1)));
    }
    return as_type<float>(((exponent_1 + 112u) << 23u) | (mantissa_1 << (23u - mantissa_bits_1)));
}

uint encode_r11g11b10f(
    metal::float3 c_2
) {
    uint _e3 = ufloat_from_f32_(c_2.x, 6u);
    uint _e6 = ufloat_from_f32_(c_2.y, 6u);
    uint _e12 = ufloat_from_f32_(c_2.z, 5u);
    return (_e3 | (_e6 << 11u)) | (_e12 << 22u);
}

metal::float3 decode_r11g11b10f(
    uint w_3
) {
    float _e4 = ufloat_to_f32_(w_3 & 2047u, 6u);
    float _e10 = ufloat_to_f32_((w_3 >> 11u) & 2047u, 6u);
    float _e14 = ufloat_to_f32_(w_3 >> 22u, 5u);
    return metal::float3(_e4, _e10, _e14);
}

uint rgb9e5_channel_bits(
    float x_3
) {
    bool local_4 = {};
    uint _e1 = f32_sanitized_bits(x_3);
    if (!(((_e1 & F32_SIGN) != 0u))) {
        local_4 = (_e1 >> 23u) == 0u;
    } else {
        local_4 = true;
    }
    bool _e14 = local_4;
    if (_e14) {
        return 0u;
    }
    return metal::min(_e1, RGB9E5_MAX_BITS);
}

uint rgb9e5_mantissa(
    uint bits,
    uint shared_exponent
) {
    if (bits == 0u) {
        return 0u;
    }
    uint shift_2 = (126u + shared_exponent) - (bits >> 23u);
    if (shift_2 > 24u) {
        return 0u;
    }
    return (((bits & 8388607u) | 8388608u) + (1u << (shift_2 - 1u))) >> shift_2;
}

uint encode_rgb9e5_(
    metal::float3 c_3
) {
    int shared_exponent_1 = {};
    uint _e2 = rgb9e5_channel_bits(c_3.x);
    uint _e4 = rgb9e5_channel_bits(c_3.y);
    uint _e6 = rgb9e5_channel_bits(c_3.z);
    uint largest = metal::max(_e2, metal::max(_e4, _e6));
    if (largest == 0u) {
        return 0u;
    }
    shared_exponent_1 = as_type<int>(as_type<uint>(metal::max(as_type<int>(as_type<uint>(static_cast<int>(largest >> 23u)) - as_type<uint>(127)), -16)) + as_type<uint>(16));
    int _e22 = shared_exponent_1;
    uint _e24 = rgb9e5_mantissa(largest, static_cast<uint>(_e22));
    if (_e24 == 512u) {
        int _e27 = shared_exponent_1;
        shared_exponent_1 = as_type<int>(as_type<uint>(_e27) + as_type<uint>(1));
    }
    int _e30 = shared_exponent_1;
    uint e = static_cast<uint>(_e30);
    uint _e32 = rgb9e5_mantissa(_e2, e);
    uint _e33 = rgb9e5_mantissa(_e4, e);
    uint _e37 = rgb9e5_mantissa(_e6, e);
    return ((_e32 | (_e33 << 9u)) | (_e37 << 18u)) | (e << 27u);
}

metal::float3 decode_rgb9e5_(
    uint w_4
) {
    float scale = as_type<float>(((w_4 >> 27u) + 103u) << 23u);
    return metal::float3(static_cast<float>(w_4 & 511u), static_cast<float>((w_4 >> 9u) & 511u), static_cast<float>((w_4 >> 18u) & 511u)) * scale;
}

uint encoding_words(
    uint encoding
) {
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

metal::uint3 encode_words(
    uint encoding_1,
    metal::float3 c_4
) {
    switch(encoding_1) {
        case 0u: {
            metal::uint3 _e2 = encode_f32_(c_4);
            return _e2;
        }
        case 1u: {
            metal::uint2 _e3 = encode_f16_(c_4);
            return metal::uint3(_e3, 0u);
        }
        case 2u: {
            uint _e6 = encode_r11g11b10f(c_4);
            return metal::uint3(_e6, 0u, 0u);
        }
        default: {
            uint _e10 = encode_rgb9e5_(c_4);
            return metal::uint3(_e10, 0u, 0u);
        }
    }
}

metal::float3 decode_words(
    uint encoding_2,
    metal::uint3 w_5
) {
    switch(encoding_2) {
        case 0u: {
            metal::float3 _e2 = decode_f32_(w_5);
            return _e2;
        }
        case 1u: {
            metal::float3 _e4 = decode_f16_(w_5.xy);
            return _e4;
        }
        case 2u: {
            metal::float3 _e6 = decode_r11g11b10f(w_5.x);
            return _e6;
        }
        default: {
            metal::float3 _e8 = decode_rgb9e5_(w_5.x);
            return _e8;
        }
    }
}

uint volume_probe_count(
    constant VolumeParams& volume
) {
    uint _e3 = volume.counts[0];
    uint _e7 = volume.counts[1];
    uint _e12 = volume.counts[2];
    return (_e3 * _e7) * _e12;
}

uint naga_mod(uint lhs, uint rhs) {
    return lhs % metal::select(rhs, 1u, rhs == 0u);
}

uint naga_div(uint lhs, uint rhs) {
    return lhs / metal::select(rhs, 1u, rhs == 0u);
}

metal::uint3 volume_probe_index3_(
    uint probe,
    constant VolumeParams& volume
) {
    metal::uint3 c_6 = volume.counts;
    return metal::uint3(naga_mod(probe, c_6.x), naga_mod(naga_div(probe, c_6.x), c_6.y), naga_div(probe, c_6.x * c_6.y));
}

metal::uint3 naga_mod(metal::uint3 lhs, metal::uint3 rhs) {
    return lhs % metal::select(rhs, 1u, rhs == 0u);
}

metal::uint3 volume_probe_logical(
    uint probe_1,
    constant VolumeParams& volume
) {
    metal::uint3 c_7 = volume.counts;
    metal::uint3 _e4 = volume_probe_index3_(probe_1, volume);
    metal::uint3 _e8 = volume.scroll;
    return naga_mod((_e4 + c_7) - _e8, c_7);
}

metal::int3 naga_neg(metal::int3 val) {
    return as_type<metal::int3>(-as_type<metal::uint3>(val));
}

bool volume_probe_restarted(
    uint probe_2,
    constant VolumeParams& volume
) {
    metal::uint3 _e1 = volume_probe_logical(probe_2, volume);
    metal::int3 l = static_cast<metal::int3>(_e1);
    metal::uint3 _e5 = volume.counts;
    metal::int3 c_8 = static_cast<metal::int3>(_e5);
    metal::int3 d_1 = volume.scroll_delta;
    metal::bool3 entered = ((d_1 > metal::int3(0)) & (l >= as_type<metal::int3>(as_type<metal::uint3>(c_8) - as_type<metal::uint3>(d_1)))) | ((d_1 < metal::int3(0)) & (l < naga_neg(d_1)));
    return metal::any(entered);
}

uint atlas_texel(
    uint probe_3,
    uint res,
    metal::uint2 t,
    constant VolumeParams& volume
) {
    uint tile = res + 2u;
    metal::uint3 _e5 = volume_probe_index3_(probe_3, volume);
    uint _e10 = volume.counts[0];
    uint column = _e5.x + (_e10 * _e5.z);
    uint _e17 = volume.counts[0];
    uint _e22 = volume.counts[2];
    uint width = (tile * _e17) * _e22;
    return ((((_e5.y * tile) + t.y) * width) + (column * tile)) + t.x;
}

uint ray_header_words(
    constant VolumeParams& volume
) {
    uint _e2 = volume_probe_count(volume);
    uint _e8 = volume.ray_budget;
    return (_e8 != 0u) ? (2u * (_e2 + 1u)) : 0u;
}

metal::uint2 probe_ray_span(
    uint probe_4,
    constant VolumeParams& volume,
    device type_10 const& ray_data_,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint _e3 = volume.ray_budget;
    if (_e3 == 0u) {
        uint _e8 = volume.rays_per_probe;
        uint _e12 = volume.rays_per_probe;
        return metal::uint2(probe_4 * _e8, _e12);
    }
    uint _e18 = ray_data_[metal::min(unsigned(2u * probe_4), (_buffer_sizes.size1 - 0 - 4) / 4)];
    uint _e25 = ray_data_[metal::min(unsigned((2u * probe_4) + 1u), (_buffer_sizes.size1 - 0 - 4) / 4)];
    return metal::uint2(_e18, _e25);
}

uint ray_slot_word(
    uint slot,
    uint stride,
    constant VolumeParams& volume
) {
    uint _e2 = ray_header_words(volume);
    return _e2 + (slot * stride);
}

float mean_budget_rays(
    constant VolumeParams& volume
) {
    uint _e0 = volume_probe_count(volume);
    uint probes = metal::max(_e0, 1u);
    uint _e5 = volume.ray_budget;
    uint whole = naga_div(_e5, probes);
    uint _e9 = volume.rays_per_probe;
    if (whole >= _e9) {
        uint _e13 = volume.rays_per_probe;
        return static_cast<float>(_e13);
    }
    uint _e18 = volume.ray_budget;
    return static_cast<float>(whole) + (static_cast<float>(naga_mod(_e18, probes)) / static_cast<float>(probes));
}

metal::float2 rotated_rays_and_mean(
    uint count,
    constant VolumeParams& volume
) {
    uint _e3 = volume.fixed_rays;
    float fixed_1 = static_cast<float>(_e3);
    float _e9 = mean_budget_rays(volume);
    return metal::float2(metal::max(static_cast<float>(count) - fixed_1, 0.0), _e9 - fixed_1);
}

float rays_over_mean(
    uint count_1,
    constant VolumeParams& volume
) {
    bool local_5 = {};
    metal::float2 _e1 = rotated_rays_and_mean(count_1, volume);
    uint _e4 = volume.ray_budget;
    if (!((_e4 == 0u))) {
        local_5 = _e1.y <= 0.0;
    } else {
        local_5 = true;
    }
    bool _e14 = local_5;
    if (_e14) {
        return 1.0;
    }
    return _e1.x / _e1.y;
}

float hysteresis_for_rays(
    float h,
    uint count_2,
    constant VolumeParams& volume
) {
    bool local_6 = {};
    bool local_7 = {};
    bool local_8 = {};
    metal::float2 _e2 = rotated_rays_and_mean(count_2, volume);
    uint _e5 = volume.ray_budget;
    if (!((_e5 == 0u))) {
        local_6 = h <= 0.0;
    } else {
        local_6 = true;
    }
    bool _e14 = local_6;
    if (!(_e14)) {
        local_7 = _e2.y <= 0.0;
    } else {
        local_7 = true;
    }
    bool _e22 = local_7;
    if (!(_e22)) {
        local_8 = _e2.x == _e2.y;
    } else {
        local_8 = true;
    }
    bool _e30 = local_8;
    if (_e30) {
        return h;
    }
    return metal::exp2((metal::log2(h) * _e2.x) / _e2.y);
}

bool probe_at_rest(
    float age,
    constant VolumeParams& volume
) {
    bool local_9 = {};
    bool local_10 = {};
    uint _e3 = volume.ray_budget;
    if (_e3 != 0u) {
        local_9 = age > 0.0;
    } else {
        local_9 = false;
    }
    bool _e11 = local_9;
    if (_e11) {
        float _e16 = volume.hysteresis;
        float _e22 = volume.rest_after_windows;
        local_10 = (age * (1.0 - _e16)) >= _e22;
    } else {
        local_10 = false;
    }
    bool _e25 = local_10;
    return _e25;
}

metal::float3x3 update_rotation(
    constant VolumeParams& volume,
    device type_10 const& ray_data_,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint c_9 = ((1 + (_buffer_sizes.size1 - 0 - 4) / 4) == 0u) ? 1u : 0u;
    metal::float3 _e10 = volume.rotation[metal::min(unsigned(c_9), 2u)];
    metal::float3 _e16 = volume.rotation[metal::min(unsigned(c_9 + 1u), 2u)];
    metal::float3 _e22 = volume.rotation[metal::min(unsigned(c_9 + 2u), 2u)];
    return metal::float3x3(_e10, _e16, _e22);
}

CachedRay load_ray(
    metal::uint2 span,
    uint ray,
    constant VolumeParams& volume,
    device type_10 const& ray_data_,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::uint3 w_6 = metal::uint3(0u);
    uint k_2 = 0u;
    bool local_11 = {};
    uint encoding_3 = volume.ray_encoding;
    uint _e5 = encoding_words(encoding_3);
    uint stride_1 = _e5 + 1u;
    uint _e10 = ray_slot_word(span.x + ray, stride_1, volume);
    uint2 loop_bound = uint2(4294967295u);
    bool loop_init = true;
    while(true) {
        if (metal::all(loop_bound == uint2(0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            uint _e27 = k_2;
            k_2 = _e27 + 1u;
        }
        loop_init = false;
        uint _e16 = k_2;
        if ((_e16 + 1u) < stride_1) {
        } else {
            break;
        }
        {
            uint _e20 = k_2;
            uint _e23 = k_2;
            uint _e26 = ray_data_[metal::min(unsigned(_e10 + _e23), (_buffer_sizes.size1 - 0 - 4) / 4)];
            w_6[metal::min(unsigned(_e20), 2u)] = _e26;
        }
    }
    metal::uint3 _e30 = w_6;
    metal::float3 _e31 = decode_words(encoding_3, _e30);
    uint _e37 = ray_data_[metal::min(unsigned((_e10 + stride_1) - 1u), (_buffer_sizes.size1 - 0 - 4) / 4)];
    float distance = as_type<float>(_e37);
    uint _e42 = volume.fixed_rays;
    metal::float3x3 _e43 = update_rotation(volume, ray_data_, _buffer_sizes);
    metal::float3 _e44 = probe_ray_direction(ray, span.y, _e42, _e43);
    bool _e45 = f32_all_finite3_(_e31);
    if (_e45) {
        bool _e48 = f32_is_finite(distance);
        local_11 = _e48;
    } else {
        local_11 = false;
    }
    bool valid = local_11;
    metal::float3 kept = valid ? _e44 : metal::float3(0.0);
    return CachedRay {metal::float4(kept, distance), metal::float4(_e31, 1.0)};
}

metal::float4 accumulate(
    metal::float4 acc,
    metal::float3 direction,
    CachedRay r,
    bool irradiance,
    constant VolumeParams& volume
) {
    float cosine = metal::max(metal::dot(direction, r.direction.xyz), 0.0);
    if (cosine == 0.0) {
        return acc;
    }
    if (irradiance) {
        if (r.direction.w >= 0.0) {
            return acc + metal::float4(r.radiance.xyz * cosine, cosine);
        }
        return acc;
    }
    float _e22 = volume.distance_exponent;
    float w_7 = metal::pow(cosine, _e22);
    float _e29 = volume.distance_clamp;
    float t_3 = metal::min(metal::abs(r.direction.w), _e29);
    return acc + metal::float4(w_7 * t_3, (w_7 * t_3) * t_3, 0.0, w_7);
}

metal::uint2 border_source(
    metal::uint2 t_1,
    uint res_1
) {
    metal::uint2 s = {};
    bool local_12 = {};
    bool local_13 = {};
    bool local_14 = {};
    bool local_15 = {};
    bool local_16 = {};
    uint last = res_1 + 1u;
    s = t_1;
    if (!((t_1.x == 0u))) {
        local_12 = t_1.x == last;
    } else {
        local_12 = true;
    }
    bool _e14 = local_12;
    if (_e14) {
        if (!((t_1.y == 0u))) {
            local_14 = t_1.y == last;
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
        return metal::uint2((t_1.x == 0u) ? res_1 : 1u, (t_1.y == 0u) ? res_1 : 1u);
    }
    if (!((t_1.y == 0u))) {
        local_15 = t_1.y == last;
    } else {
        local_15 = true;
    }
    bool _e49 = local_15;
    if (_e49) {
        s = metal::uint2(last - t_1.x, (t_1.y == 0u) ? 1u : res_1);
    } else {
        if (!((t_1.x == 0u))) {
            local_16 = t_1.x == last;
        } else {
            local_16 = true;
        }
        bool _e67 = local_16;
        if (_e67) {
            s = metal::uint2((t_1.x == 0u) ? 1u : res_1, last - t_1.y);
        }
    }
    metal::uint2 _e76 = s;
    return _e76;
}

bool probe_restarts(
    uint probe_5,
    constant VolumeParams& volume,
    device type_12 const& probe_data,
    constant _mslBufferSizes& _buffer_sizes
) {
    bool local_17 = {};
    bool local_18 = {};
    uint _e3 = volume.first_update;
    if (!((_e3 != 0u))) {
        bool _e9 = volume_probe_restarted(probe_5, volume);
        local_17 = _e9;
    } else {
        local_17 = true;
    }
    bool _e11 = local_17;
    if (!(_e11)) {
        float _e18 = probe_data[metal::min(unsigned(probe_5), (_buffer_sizes.size3 - 0 - 16) / 16)].w;
        local_18 = _e18 == PROBE_REACTIVATED;
    } else {
        local_18 = true;
    }
    bool _e22 = local_18;
    return _e22;
}

bool probe_skipped(
    uint probe_6,
    constant VolumeParams& volume,
    device type_12 const& probe_data,
    constant _mslBufferSizes& _buffer_sizes
) {
    bool local_19 = {};
    uint _e1 = volume_probe_count(volume);
    if (!((probe_6 >= _e1))) {
        float _e9 = probe_data[metal::min(unsigned(probe_6), (_buffer_sizes.size3 - 0 - 16) / 16)].w;
        local_19 = _e9 == PROBE_INACTIVE;
    } else {
        local_19 = true;
    }
    bool _e13 = local_19;
    return _e13;
}

float hysteresis_for(
    float change,
    bool restart,
    uint rays,
    bool resting,
    constant VolumeParams& volume
) {
    bool local_20 = {};
    bool local_21 = {};
    bool local_22 = {};
    bool local_23 = {};
    if (restart) {
        return 0.0;
    }
    float t_4 = volume.adaptive_threshold;
    metal::float2 _e8 = rotated_rays_and_mean(rays, volume);
    uint _e11 = volume.ray_budget;
    if (_e11 != 0u) {
        local_20 = _e8.x < _e8.y;
    } else {
        local_20 = false;
    }
    bool fewer = local_20;
    if (!(resting)) {
        local_21 = change > t_4;
    } else {
        local_21 = false;
    }
    bool _e26 = local_21;
    if (_e26) {
        if (!(!(fewer))) {
            local_23 = ((change * change) * _e8.x) > ((t_4 * t_4) * _e8.y);
        } else {
            local_23 = true;
        }
        bool _e41 = local_23;
        local_22 = _e41;
    } else {
        local_22 = false;
    }
    bool stepped = local_22;
    float _e46 = volume.hysteresis;
    float _e49 = volume.hysteresis;
    float h_2 = stepped ? (0.5 * _e49) : _e46;
    float _e53 = hysteresis_for_rays(h_2, rays, volume);
    return _e53;
}

float warm_up(
    float h_1,
    float updates,
    uint rays_1,
    constant VolumeParams& volume
) {
    uint _e5 = volume.ray_budget;
    if (_e5 == 0u) {
        return h_1;
    }
    if (updates <= 0.0) {
        return 0.0;
    }
    float _e11 = rays_over_mean(rays_1, volume);
    return metal::min(h_1, updates / (updates + _e11));
}

TileThread tile_thread(
    metal::uint3 local_24
) {
    bool local_25 = {};
    bool local_26 = {};
    bool local_27 = {};
    if (local_24.x >= 1u) {
        local_25 = local_24.x <= 6u;
    } else {
        local_25 = false;
    }
    bool _e13 = local_25;
    if (_e13) {
        local_26 = local_24.y >= 1u;
    } else {
        local_26 = false;
    }
    bool _e20 = local_26;
    if (_e20) {
        local_27 = local_24.y <= 6u;
    } else {
        local_27 = false;
    }
    bool interior = local_27;
    metal::uint2 texel_2 = metal::min(metal::max(local_24.xy, metal::uint2(1u)), metal::uint2(6u)) - metal::uint2(1u);
    metal::float3 _e41 = oct_texel_direction(texel_2, 6u);
    return TileThread {6u, (local_24.y * TILE) + local_24.x, interior, {}, _e41};
}

metal::float4 gather_rays(
    metal::uint2 span_1,
    TileThread t_2,
    bool irradiance_1,
    constant VolumeParams& volume,
    device type_10 const& ray_data_,
    threadgroup type_13& cached_direction,
    threadgroup type_13& cached_radiance,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::float4 acc_1 = metal::float4(0.0);
    uint k_3 = {};
    bool local_28 = {};
    uint start = {};
    uint k_4 = {};
    bool local_29 = {};
    CachedRay r_1 = {};
    uint lin = t_2.lin;
    metal::float3 direction_1 = t_2.direction;
    bool interior_1 = t_2.interior;
    uint rays_3 = span_1.y;
    uint rotated = volume.fixed_rays;
    if (false) {
        k_3 = rotated;
        uint2 loop_bound_1 = uint2(4294967295u);
        bool loop_init_1 = true;
        while(true) {
            if (metal::all(loop_bound_1 == uint2(0u))) { break; }
            loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
            if (!loop_init_1) {
                uint _e32 = k_3;
                k_3 = _e32 + 1u;
            }
            loop_init_1 = false;
            uint _e22 = k_3;
            if (_e22 < rays_3) {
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
                metal::float4 _e28 = acc_1;
                uint _e29 = k_3;
                CachedRay _e30 = load_ray(span_1, _e29, volume, ray_data_, _buffer_sizes);
                metal::float4 _e31 = accumulate(_e28, direction_1, _e30, irradiance_1, volume);
                acc_1 = _e31;
            }
        }
        metal::float4 _e35 = acc_1;
        return _e35;
    }
    start = rotated;
    uint2 loop_bound_2 = uint2(4294967295u);
    bool loop_init_2 = true;
    while(true) {
        if (metal::all(loop_bound_2 == uint2(0u))) { break; }
        loop_bound_2 -= uint2(loop_bound_2.y == 0u, 1u);
        if (!loop_init_2) {
            uint _e81 = start;
            start = _e81 + 64u;
        }
        loop_init_2 = false;
        uint _e37 = start;
        if (_e37 < rays_3) {
        } else {
            break;
        }
        {
            uint _e39 = start;
            if ((_e39 + lin) < rays_3) {
                uint _e42 = start;
                CachedRay _e44 = load_ray(span_1, _e42 + lin, volume, ray_data_, _buffer_sizes);
                cached_direction.inner[metal::min(unsigned(lin), 255u)] = _e44.direction;
                if (irradiance_1) {
                    cached_radiance.inner[metal::min(unsigned(lin), 255u)] = _e44.radiance;
                }
            }
            metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
            uint _e51 = start;
            uint count_4 = metal::min(64u, rays_3 - _e51);
            k_4 = 0u;
            uint2 loop_bound_3 = uint2(4294967295u);
            bool loop_init_3 = true;
            while(true) {
                if (metal::all(loop_bound_3 == uint2(0u))) { break; }
                loop_bound_3 -= uint2(loop_bound_3.y == 0u, 1u);
                if (!loop_init_3) {
                    uint _e78 = k_4;
                    k_4 = _e78 + 1u;
                }
                loop_init_3 = false;
                uint _e56 = k_4;
                if (_e56 < count_4) {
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
                    metal::float4 _e65 = cached_direction.inner[metal::min(unsigned(_e63), 255u)];
                    r_1 = CachedRay {_e65, metal::float4(0.0)};
                    if (irradiance_1) {
                        uint _e72 = k_4;
                        metal::float4 _e74 = cached_radiance.inner[metal::min(unsigned(_e72), 255u)];
                        r_1.radiance = _e74;
                    }
                    metal::float4 _e75 = acc_1;
                    CachedRay _e76 = r_1;
                    metal::float4 _e77 = accumulate(_e75, direction_1, _e76, irradiance_1, volume);
                    acc_1 = _e77;
                }
            }
            metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
        }
    }
    metal::float4 _e83 = acc_1;
    return _e83;
}

void update_variability(
    uint probe_7,
    uint res_2,
    bool restart_1,
    uint rays_2,
    constant VolumeParams& volume,
    device type_12& probe_variability,
    threadgroup type_13& tile_values,
    constant _mslBufferSizes& _buffer_sizes
) {
    float sum = 0.0;
    uint count_3 = 0u;
    uint y = 1u;
    uint x_4 = {};
    metal::float4 s_1 = {};
    uint2 loop_bound_4 = uint2(4294967295u);
    bool loop_init_4 = true;
    while(true) {
        if (metal::all(loop_bound_4 == uint2(0u))) { break; }
        loop_bound_4 -= uint2(loop_bound_4.y == 0u, 1u);
        if (!loop_init_4) {
            uint _e35 = y;
            y = _e35 + 1u;
        }
        loop_init_4 = false;
        uint _e10 = y;
        if (_e10 <= res_2) {
        } else {
            break;
        }
        {
            x_4 = 1u;
            uint2 loop_bound_5 = uint2(4294967295u);
            bool loop_init_5 = true;
            while(true) {
                if (metal::all(loop_bound_5 == uint2(0u))) { break; }
                loop_bound_5 -= uint2(loop_bound_5.y == 0u, 1u);
                if (!loop_init_5) {
                    uint _e32 = x_4;
                    x_4 = _e32 + 1u;
                }
                loop_init_5 = false;
                uint _e14 = x_4;
                if (_e14 <= res_2) {
                } else {
                    break;
                }
                {
                    uint _e17 = y;
                    uint _e20 = x_4;
                    float l_1 = tile_values.inner[metal::min(unsigned((_e17 * TILE) + _e20), 255u)].w;
                    if (l_1 >= 0.0) {
                        float _e27 = sum;
                        sum = _e27 + l_1;
                        uint _e29 = count_3;
                        count_3 = _e29 + 1u;
                    }
                }
            }
        }
    }
    metal::float4 _e40 = probe_variability[metal::min(unsigned(probe_7), (_buffer_sizes.size4 - 0 - 16) / 16)];
    s_1 = _e40;
    if (restart_1) {
        s_1 = metal::float4(0.0);
    }
    uint _e44 = count_3;
    if (_e44 == 0u) {
        metal::float4 _e49 = s_1;
        probe_variability[metal::min(unsigned(probe_7), (_buffer_sizes.size4 - 0 - 16) / 16)] = _e49;
        return;
    }
    float _e50 = sum;
    uint _e51 = count_3;
    float x_6 = _e50 / static_cast<float>(_e51);
    float _e55 = s_1.z;
    float warm = _e55 + 1.0;
    float _e59 = s_1.w;
    if (_e59 == 0.0) {
        s_1 = metal::float4(x_6, 0.0, warm, 1.0);
    } else {
        float _e67 = volume.hysteresis;
        float _e68 = hysteresis_for_rays(_e67, rays_2, volume);
        float alpha = 1.0 - _e68;
        float _e72 = s_1.x;
        float d_2 = x_6 - _e72;
        float _e75 = s_1.x;
        float mean = _e75 + (alpha * d_2);
        float _e83 = s_1.y;
        float _e89 = s_1.w;
        s_1 = metal::float4((mean < 0.0000000000000000000000000000007888609) ? 0.0 : mean, _e68 * (_e83 + ((alpha * d_2) * d_2)), warm, _e89 + 1.0);
    }
    metal::float4 _e95 = s_1;
    probe_variability[metal::min(unsigned(probe_7), (_buffer_sizes.size4 - 0 - 16) / 16)] = _e95;
    return;
}

struct blend_irradianceInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void blend_irradiance(
  metal::uint3 group [[threadgroup_position_in_grid]]
, metal::uint3 groups [[threadgroups_per_grid]]
, metal::uint3 local [[thread_position_in_threadgroup]]
, constant VolumeParams& volume [[buffer(1)]]
, device type_10 const& ray_data_ [[buffer(0)]]
, device type_10& irradiance_atlas [[buffer(2)]]
, device type_12 const& probe_data [[buffer(3)]]
, device type_12& probe_variability [[buffer(4)]]
, threadgroup type_13& cached_direction
, threadgroup type_13& cached_radiance
, threadgroup type_13& tile_values
, constant _mslBufferSizes& _buffer_sizes [[buffer(5)]]
) {
    metal::uint3 old = metal::uint3(0u);
    uint k = 0u;
    metal::float3 value = {};
    float luminance = -1.0;
    uint k_1 = 0u;
    uint probe_8 = group.x + (group.y * groups.x);
    bool _e8 = probe_skipped(probe_8, volume, probe_data, _buffer_sizes);
    if (_e8) {
        return;
    }
    bool _e9 = probe_restarts(probe_8, volume, probe_data, _buffer_sizes);
    metal::uint2 _e10 = probe_ray_span(probe_8, volume, ray_data_, _buffer_sizes);
    float warm_1 = probe_variability[metal::min(unsigned(probe_8), (_buffer_sizes.size4 - 0 - 16) / 16)].z;
    float _e18 = probe_variability[metal::min(unsigned(probe_8), (_buffer_sizes.size4 - 0 - 16) / 16)].w;
    bool _e19 = probe_at_rest(_e18, volume);
    TileThread _e20 = tile_thread(local);
    uint res_3 = _e20.res;
    uint lin_1 = _e20.lin;
    bool interior_2 = _e20.interior;
    metal::float4 _e25 = gather_rays(_e10, _e20, true, volume, ray_data_, cached_direction, cached_radiance, _buffer_sizes);
    uint encoding_4 = volume.irradiance_encoding;
    uint _e29 = encoding_words(encoding_4);
    uint _e31 = atlas_texel(probe_8, res_3, local.xy, volume);
    uint index = _e31 * _e29;
    if (interior_2) {
        uint2 loop_bound_6 = uint2(4294967295u);
        bool loop_init_6 = true;
        while(true) {
            if (metal::all(loop_bound_6 == uint2(0u))) { break; }
            loop_bound_6 -= uint2(loop_bound_6.y == 0u, 1u);
            if (!loop_init_6) {
                uint _e47 = k;
                k = _e47 + 1u;
            }
            loop_init_6 = false;
            uint _e38 = k;
            if (_e38 < _e29) {
            } else {
                break;
            }
            {
                uint _e40 = k;
                uint _e43 = k;
                uint _e46 = irradiance_atlas[metal::min(unsigned(index + _e43), (_buffer_sizes.size2 - 0 - 4) / 4)];
                old[metal::min(unsigned(_e40), 2u)] = _e46;
            }
        }
        metal::uint3 _e50 = old;
        metal::float3 _e51 = decode_words(encoding_4, _e50);
        value = _e51;
        if (_e25.w > 0.0) {
            metal::float3 fresh_linear = (PI * _e25.xyz) / metal::float3(_e25.w);
            float _e64 = volume.gamma;
            metal::float3 fresh = metal::pow(fresh_linear, metal::float3(1.0 / _e64));
            float change_1 = metal::max(metal::abs(fresh - _e51).x, metal::max(metal::abs(fresh - _e51).y, metal::abs(fresh - _e51).z));
            float _e89 = hysteresis_for(change_1 / metal::max(metal::max(_e51.x, metal::max(_e51.y, _e51.z)), 0.0001), _e9, _e10.y, _e19, volume);
            float _e91 = warm_up(_e89, warm_1, _e10.y, volume);
            float _e97 = volume.gamma;
            metal::float3 previous_linear = metal::pow(metal::max(_e51, metal::float3(0.0)), metal::float3(_e97));
            metal::float3 mixed = metal::mix(fresh_linear, previous_linear, _e91);
            float _e109 = volume.gamma;
            value = metal::pow(metal::select(mixed, metal::float3(0.0), mixed < metal::float3(0.0000000000000000000000000000007888609)), metal::float3(1.0 / _e109));
        } else {
            if (_e9) {
                value = metal::float3(0.0);
            }
        }
        if (_e25.w > 0.0) {
            luminance = metal::dot((PI * _e25.xyz) / metal::float3(_e25.w), LUMINANCE);
        }
        metal::float3 _e131 = value;
        float _e132 = luminance;
        tile_values.inner[metal::min(unsigned(lin_1), 255u)] = metal::float4(_e131, _e132);
    }
    metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
    if (lin_1 == 0u) {
        update_variability(probe_8, res_3, _e9, _e10.y, volume, probe_variability, tile_values, _buffer_sizes);
    }
    metal::uint2 _e138 = border_source(local.xy, res_3);
    metal::float4 _e146 = tile_values.inner[metal::min(unsigned((_e138.y * TILE) + _e138.x), 255u)];
    metal::uint3 _e148 = encode_words(encoding_4, _e146.xyz);
    uint2 loop_bound_7 = uint2(4294967295u);
    bool loop_init_7 = true;
    while(true) {
        if (metal::all(loop_bound_7 == uint2(0u))) { break; }
        loop_bound_7 -= uint2(loop_bound_7.y == 0u, 1u);
        if (!loop_init_7) {
            uint _e159 = k_1;
            k_1 = _e159 + 1u;
        }
        loop_init_7 = false;
        uint _e151 = k_1;
        if (_e151 < _e29) {
        } else {
            break;
        }
        {
            uint _e154 = k_1;
            uint _e157 = k_1;
            irradiance_atlas[metal::min(unsigned(index + _e154), (_buffer_sizes.size2 - 0 - 4) / 4)] = _e148[metal::min(unsigned(_e157), 2u)];
        }
    }
    return;
}
