// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size1;
    uint size2;
    uint size3;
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
typedef uint type_9[1];
typedef metal::float4 type_11[1];
struct type_12 {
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
    float x_1 = (f - 0.5) * SFIB_HALF_PI;
    float x2_ = x_1 * x_1;
    float s_1 = x_1 * (1.0 + (x2_ * (-0.16666667 + (x2_ * (0.008333334 + (x2_ * (-0.0001984127 + (x2_ * 0.0000027557319))))))));
    float c = 1.0 + (x2_ * (-0.5 + (x2_ * (0.041666668 + (x2_ * (-0.0013888889 + (x2_ * (0.000024801588 + (x2_ * -0.0000002755732)))))))));
    float cos_a = (c - s_1) * SFIB_SQRT_HALF;
    float sin_a = (s_1 + c) * SFIB_SQRT_HALF;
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

metal::float3 decode_f32_(
    metal::uint3 w
) {
    return as_type<metal::float3>(w);
}

metal::float3 decode_f16_(
    metal::uint2 w_1
) {
    return metal::float3(float2(as_type<half2>(w_1.x)), float2(as_type<half2>(w_1.y)).x);
}

float ufloat_to_f32_(
    uint w_2,
    uint mantissa_bits
) {
    uint exponent = w_2 >> mantissa_bits;
    uint mantissa = w_2 & ((1u << mantissa_bits) - 1u);
    if (exponent == 0u) {
        return static_cast<float>(mantissa) * as_type<float>((113u - mantissa_bits) << 23u);
    }
    if (exponent == 31u) {
        return as_type<float>(1191182336u | (((1u << mantissa_bits) - 1u) << (23u - mantissa_bits)));
    }
    return as_type<float>(((exponent + 112u) << 23u) | (mantissa << (23u - mantissa_bits)));
}

metal::float3 decode_r11g11b10f(
    uint w_3
) {
    float _e4 = ufloat_to_f32_(w_3 & 2047u, 6u);
    float _e10 = ufloat_to_f32_((w_3 >> 11u) & 2047u, 6u);
    float _e14 = ufloat_to_f32_(w_3 >> 22u, 5u);
    return metal::float3(_e4, _e10, _e14);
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

metal::float3 decode_words(
    uint encoding_1,
    metal::uint3 w_5
) {
    switch(encoding_1) {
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
    metal::uint3 c_1 = volume.counts;
    return metal::uint3(naga_mod(probe, c_1.x), naga_mod(naga_div(probe, c_1.x), c_1.y), naga_div(probe, c_1.x * c_1.y));
}

metal::uint3 naga_mod(metal::uint3 lhs, metal::uint3 rhs) {
    return lhs % metal::select(rhs, 1u, rhs == 0u);
}

metal::uint3 volume_probe_logical(
    uint probe_1,
    constant VolumeParams& volume
) {
    metal::uint3 c_2 = volume.counts;
    metal::uint3 _e4 = volume_probe_index3_(probe_1, volume);
    metal::uint3 _e8 = volume.scroll;
    return naga_mod((_e4 + c_2) - _e8, c_2);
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
    metal::int3 c_3 = static_cast<metal::int3>(_e5);
    metal::int3 d_1 = volume.scroll_delta;
    metal::bool3 entered = ((d_1 > metal::int3(0)) & (l >= as_type<metal::int3>(as_type<metal::uint3>(c_3) - as_type<metal::uint3>(d_1)))) | ((d_1 < metal::int3(0)) & (l < naga_neg(d_1)));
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

uint distance_words(
    uint encoding_2
) {
    return (encoding_2 == ENCODING_F32_) ? 2u : 1u;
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
    device type_9 const& ray_data_,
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

float hysteresis_for_rays(
    float h,
    uint count_1,
    constant VolumeParams& volume
) {
    bool local_4 = {};
    bool local_5 = {};
    bool local_6 = {};
    metal::float2 _e2 = rotated_rays_and_mean(count_1, volume);
    uint _e5 = volume.ray_budget;
    if (!((_e5 == 0u))) {
        local_4 = h <= 0.0;
    } else {
        local_4 = true;
    }
    bool _e14 = local_4;
    if (!(_e14)) {
        local_5 = _e2.y <= 0.0;
    } else {
        local_5 = true;
    }
    bool _e22 = local_5;
    if (!(_e22)) {
        local_6 = _e2.x == _e2.y;
    } else {
        local_6 = true;
    }
    bool _e30 = local_6;
    if (_e30) {
        return h;
    }
    return metal::exp2((metal::log2(h) * _e2.x) / _e2.y);
}

metal::float3x3 update_rotation(
    constant VolumeParams& volume,
    device type_9 const& ray_data_,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint c_4 = ((1 + (_buffer_sizes.size1 - 0 - 4) / 4) == 0u) ? 1u : 0u;
    metal::float3 _e10 = volume.rotation[metal::min(unsigned(c_4), 2u)];
    metal::float3 _e16 = volume.rotation[metal::min(unsigned(c_4 + 1u), 2u)];
    metal::float3 _e22 = volume.rotation[metal::min(unsigned(c_4 + 2u), 2u)];
    return metal::float3x3(_e10, _e16, _e22);
}

CachedRay load_ray(
    metal::uint2 span,
    uint ray,
    constant VolumeParams& volume,
    device type_9 const& ray_data_,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::uint3 w_6 = metal::uint3(0u);
    uint k = 0u;
    bool local_7 = {};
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
            uint _e27 = k;
            k = _e27 + 1u;
        }
        loop_init = false;
        uint _e16 = k;
        if ((_e16 + 1u) < stride_1) {
        } else {
            break;
        }
        {
            uint _e20 = k;
            uint _e23 = k;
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
        local_7 = _e48;
    } else {
        local_7 = false;
    }
    bool valid = local_7;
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
    bool local_8 = {};
    bool local_9 = {};
    bool local_10 = {};
    bool local_11 = {};
    bool local_12 = {};
    uint last = res_1 + 1u;
    s = t_1;
    if (!((t_1.x == 0u))) {
        local_8 = t_1.x == last;
    } else {
        local_8 = true;
    }
    bool _e14 = local_8;
    if (_e14) {
        if (!((t_1.y == 0u))) {
            local_10 = t_1.y == last;
        } else {
            local_10 = true;
        }
        bool _e26 = local_10;
        local_9 = _e26;
    } else {
        local_9 = false;
    }
    bool _e28 = local_9;
    if (_e28) {
        return metal::uint2((t_1.x == 0u) ? res_1 : 1u, (t_1.y == 0u) ? res_1 : 1u);
    }
    if (!((t_1.y == 0u))) {
        local_11 = t_1.y == last;
    } else {
        local_11 = true;
    }
    bool _e49 = local_11;
    if (_e49) {
        s = metal::uint2(last - t_1.x, (t_1.y == 0u) ? 1u : res_1);
    } else {
        if (!((t_1.x == 0u))) {
            local_12 = t_1.x == last;
        } else {
            local_12 = true;
        }
        bool _e67 = local_12;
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
    device type_11 const& probe_data,
    constant _mslBufferSizes& _buffer_sizes
) {
    bool local_13 = {};
    bool local_14 = {};
    uint _e3 = volume.first_update;
    if (!((_e3 != 0u))) {
        bool _e9 = volume_probe_restarted(probe_5, volume);
        local_13 = _e9;
    } else {
        local_13 = true;
    }
    bool _e11 = local_13;
    if (!(_e11)) {
        float _e18 = probe_data[metal::min(unsigned(probe_5), (_buffer_sizes.size3 - 0 - 16) / 16)].w;
        local_14 = _e18 == PROBE_REACTIVATED;
    } else {
        local_14 = true;
    }
    bool _e22 = local_14;
    return _e22;
}

bool probe_skipped(
    uint probe_6,
    constant VolumeParams& volume,
    device type_11 const& probe_data,
    constant _mslBufferSizes& _buffer_sizes
) {
    bool local_15 = {};
    uint _e1 = volume_probe_count(volume);
    if (!((probe_6 >= _e1))) {
        float _e9 = probe_data[metal::min(unsigned(probe_6), (_buffer_sizes.size3 - 0 - 16) / 16)].w;
        local_15 = _e9 == PROBE_INACTIVE;
    } else {
        local_15 = true;
    }
    bool _e13 = local_15;
    return _e13;
}

float hysteresis_for(
    float change,
    bool restart,
    uint rays,
    bool resting,
    constant VolumeParams& volume
) {
    bool local_16 = {};
    bool local_17 = {};
    bool local_18 = {};
    bool local_19 = {};
    if (restart) {
        return 0.0;
    }
    float t_4 = volume.adaptive_threshold;
    metal::float2 _e8 = rotated_rays_and_mean(rays, volume);
    uint _e11 = volume.ray_budget;
    if (_e11 != 0u) {
        local_16 = _e8.x < _e8.y;
    } else {
        local_16 = false;
    }
    bool fewer = local_16;
    if (!(resting)) {
        local_17 = change > t_4;
    } else {
        local_17 = false;
    }
    bool _e26 = local_17;
    if (_e26) {
        if (!(!(fewer))) {
            local_19 = ((change * change) * _e8.x) > ((t_4 * t_4) * _e8.y);
        } else {
            local_19 = true;
        }
        bool _e41 = local_19;
        local_18 = _e41;
    } else {
        local_18 = false;
    }
    bool stepped = local_18;
    float _e46 = volume.hysteresis;
    float _e49 = volume.hysteresis;
    float h_1 = stepped ? (0.5 * _e49) : _e46;
    float _e53 = hysteresis_for_rays(h_1, rays, volume);
    return _e53;
}

TileThread tile_thread(
    metal::uint3 local_20
) {
    bool local_21 = {};
    bool local_22 = {};
    bool local_23 = {};
    if (local_20.x >= 1u) {
        local_21 = local_20.x <= 6u;
    } else {
        local_21 = false;
    }
    bool _e13 = local_21;
    if (_e13) {
        local_22 = local_20.y >= 1u;
    } else {
        local_22 = false;
    }
    bool _e20 = local_22;
    if (_e20) {
        local_23 = local_20.y <= 6u;
    } else {
        local_23 = false;
    }
    bool interior = local_23;
    metal::uint2 texel_2 = metal::min(metal::max(local_20.xy, metal::uint2(1u)), metal::uint2(6u)) - metal::uint2(1u);
    metal::float3 _e41 = oct_texel_direction(texel_2, 6u);
    return TileThread {6u, (local_20.y * TILE) + local_20.x, interior, {}, _e41};
}

metal::float4 gather_rays(
    metal::uint2 span_1,
    TileThread t_2,
    bool irradiance_1,
    constant VolumeParams& volume,
    device type_9 const& ray_data_,
    threadgroup type_12& cached_direction,
    threadgroup type_12& cached_radiance,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::float4 acc_1 = metal::float4(0.0);
    uint k_1 = {};
    bool local_24 = {};
    uint start = {};
    uint k_2 = {};
    bool local_25 = {};
    CachedRay r_1 = {};
    uint lin = t_2.lin;
    metal::float3 direction_1 = t_2.direction;
    bool interior_1 = t_2.interior;
    uint rays_1 = span_1.y;
    uint rotated = volume.fixed_rays;
    if (false) {
        k_1 = rotated;
        uint2 loop_bound_1 = uint2(4294967295u);
        bool loop_init_1 = true;
        while(true) {
            if (metal::all(loop_bound_1 == uint2(0u))) { break; }
            loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
            if (!loop_init_1) {
                uint _e32 = k_1;
                k_1 = _e32 + 1u;
            }
            loop_init_1 = false;
            uint _e22 = k_1;
            if (_e22 < rays_1) {
                local_24 = interior_1;
            } else {
                local_24 = false;
            }
            bool _e27 = local_24;
            if (_e27) {
            } else {
                break;
            }
            {
                metal::float4 _e28 = acc_1;
                uint _e29 = k_1;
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
        if (_e37 < rays_1) {
        } else {
            break;
        }
        {
            uint _e39 = start;
            if ((_e39 + lin) < rays_1) {
                uint _e42 = start;
                CachedRay _e44 = load_ray(span_1, _e42 + lin, volume, ray_data_, _buffer_sizes);
                cached_direction.inner[metal::min(unsigned(lin), 255u)] = _e44.direction;
                if (irradiance_1) {
                    cached_radiance.inner[metal::min(unsigned(lin), 255u)] = _e44.radiance;
                }
            }
            metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
            uint _e51 = start;
            uint count_2 = metal::min(64u, rays_1 - _e51);
            k_2 = 0u;
            uint2 loop_bound_3 = uint2(4294967295u);
            bool loop_init_3 = true;
            while(true) {
                if (metal::all(loop_bound_3 == uint2(0u))) { break; }
                loop_bound_3 -= uint2(loop_bound_3.y == 0u, 1u);
                if (!loop_init_3) {
                    uint _e78 = k_2;
                    k_2 = _e78 + 1u;
                }
                loop_init_3 = false;
                uint _e56 = k_2;
                if (_e56 < count_2) {
                    local_25 = interior_1;
                } else {
                    local_25 = false;
                }
                bool _e61 = local_25;
                if (_e61) {
                } else {
                    break;
                }
                {
                    uint _e63 = k_2;
                    metal::float4 _e65 = cached_direction.inner[metal::min(unsigned(_e63), 255u)];
                    r_1 = CachedRay {_e65, metal::float4(0.0)};
                    if (irradiance_1) {
                        uint _e72 = k_2;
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

struct blend_distanceInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void blend_distance(
  metal::uint3 group [[threadgroup_position_in_grid]]
, metal::uint3 groups [[threadgroups_per_grid]]
, metal::uint3 local [[thread_position_in_threadgroup]]
, constant VolumeParams& volume [[buffer(1)]]
, device type_9 const& ray_data_ [[buffer(0)]]
, device type_9& distance_atlas [[buffer(2)]]
, device type_11 const& probe_data [[buffer(3)]]
, threadgroup type_12& cached_direction
, threadgroup type_12& cached_radiance
, threadgroup type_12& tile_values
, constant _mslBufferSizes& _buffer_sizes [[buffer(4)]]
) {
    metal::float2 previous = metal::float2(0.0);
    metal::float2 value = {};
    uint probe_7 = group.x + (group.y * groups.x);
    bool _e8 = probe_skipped(probe_7, volume, probe_data, _buffer_sizes);
    if (_e8) {
        return;
    }
    bool _e9 = probe_restarts(probe_7, volume, probe_data, _buffer_sizes);
    metal::uint2 _e10 = probe_ray_span(probe_7, volume, ray_data_, _buffer_sizes);
    TileThread _e11 = tile_thread(local);
    uint res_2 = _e11.res;
    uint lin_1 = _e11.lin;
    bool interior_2 = _e11.interior;
    metal::float4 _e16 = gather_rays(_e10, _e11, false, volume, ray_data_, cached_direction, cached_radiance, _buffer_sizes);
    uint _e19 = volume.distance_encoding;
    uint _e20 = distance_words(_e19);
    uint _e22 = atlas_texel(probe_7, res_2, local.xy, volume);
    uint index = _e22 * _e20;
    if (interior_2) {
        if (_e20 == 2u) {
            uint _e31 = distance_atlas[metal::min(unsigned(index), (_buffer_sizes.size2 - 0 - 4) / 4)];
            uint _e37 = distance_atlas[metal::min(unsigned(index + 1u), (_buffer_sizes.size2 - 0 - 4) / 4)];
            previous = metal::float2(as_type<float>(_e31), as_type<float>(_e37));
        } else {
            uint _e42 = distance_atlas[metal::min(unsigned(index), (_buffer_sizes.size2 - 0 - 4) / 4)];
            previous = float2(as_type<half2>(_e42));
        }
        metal::float2 _e44 = previous;
        value = _e44;
        if (_e16.w > 0.0) {
            metal::float2 _e53 = previous;
            float _e57 = hysteresis_for(0.0, _e9, _e10.y, false, volume);
            value = metal::mix(_e16.xy / metal::float2(_e16.w), _e53, _e57);
        } else {
            if (_e9) {
                float _e61 = volume.distance_clamp;
                float _e64 = volume.distance_clamp;
                float _e67 = volume.distance_clamp;
                value = metal::float2(_e61, _e64 * _e67);
            }
        }
        metal::float2 _e72 = value;
        tile_values.inner[metal::min(unsigned(lin_1), 255u)] = metal::float4(_e72, 0.0, 0.0);
    }
    metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
    metal::uint2 _e77 = border_source(local.xy, res_2);
    metal::float4 _e85 = tile_values.inner[metal::min(unsigned((_e77.y * TILE) + _e77.x), 255u)];
    metal::float2 value_1 = _e85.xy;
    if (_e20 == 2u) {
        distance_atlas[metal::min(unsigned(index), (_buffer_sizes.size2 - 0 - 4) / 4)] = as_type<uint>(value_1.x);
        distance_atlas[metal::min(unsigned(index + 1u), (_buffer_sizes.size2 - 0 - 4) / 4)] = as_type<uint>(value_1.y);
        return;
    } else {
        distance_atlas[metal::min(unsigned(index), (_buffer_sizes.size2 - 0 - 4) / 4)] = as_type<uint>(half2(metal::clamp(value_1, metal::float2(0.0), metal::float2(65504.0))));
        return;
    }
}
