// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size1;
    uint size2;
    uint size3;
    uint size4;
    uint size5;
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
constant float PROBE_ACTIVE = 0.0;
constant float PROBE_INACTIVE = 1.0;
constant float PROBE_REACTIVATED = 2.0;
constant uint DDGI_SKIP_ZERO_WEIGHT = 1u;
constant uint WORKGROUP_SIZE = 64u;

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

float f32_flush_subnormal(
    float x_1
) {
    uint bits = as_type<uint>(x_1);
    return ((bits & F32_EXPONENT) == 0u) ? as_type<float>(bits & F32_SIGN) : x_1;
}

metal::float3 f32_flush_subnormal3_(
    metal::float3 v_1
) {
    float _e2 = f32_flush_subnormal(v_1.x);
    float _e4 = f32_flush_subnormal(v_1.y);
    float _e6 = f32_flush_subnormal(v_1.z);
    return metal::float3(_e2, _e4, _e6);
}

metal::float2 oct_sign_not_zero(
    metal::float2 v_2
) {
    return metal::select(metal::float2(-1.0), metal::float2(1.0), v_2 >= metal::float2(0.0));
}

metal::float2 oct_encode(
    metal::float3 direction
) {
    metal::float3 d = {};
    float l1_ = {};
    metal::float3 _e1 = f32_flush_subnormal3_(direction);
    d = _e1;
    metal::float3 _e3 = d;
    bool _e4 = f32_all_finite3_(_e3);
    if (!(_e4)) {
        return metal::float2(0.0);
    }
    float _e9 = d.x;
    float _e12 = d.y;
    float _e16 = d.z;
    l1_ = (metal::abs(_e9) + metal::abs(_e12)) + metal::abs(_e16);
    float _e20 = l1_;
    if (_e20 == 0.0) {
        return metal::float2(0.0);
    }
    float _e25 = l1_;
    bool _e26 = f32_is_finite(_e25);
    if (!(_e26)) {
        metal::float3 _e28 = d;
        d = _e28 * 0.00000000000000000005421011;
        float _e32 = d.x;
        float _e35 = d.y;
        float _e39 = d.z;
        l1_ = (metal::abs(_e32) + metal::abs(_e35)) + metal::abs(_e39);
    }
    metal::float3 _e42 = d;
    float _e44 = l1_;
    metal::float2 p_3 = _e42.xy / metal::float2(_e44);
    float _e48 = d.z;
    if (_e48 < 0.0) {
        metal::float2 _e56 = oct_sign_not_zero(p_3);
        return (metal::float2(1.0) - metal::abs(p_3.yx)) * _e56;
    }
    return p_3;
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
    metal::uint3 c = volume.counts;
    return metal::uint3(naga_mod(probe, c.x), naga_mod(naga_div(probe, c.x), c.y), naga_div(probe, c.x * c.y));
}

metal::uint3 naga_mod(metal::uint3 lhs, metal::uint3 rhs) {
    return lhs % metal::select(rhs, 1u, rhs == 0u);
}

metal::uint3 volume_probe_logical(
    uint probe_1,
    constant VolumeParams& volume
) {
    metal::uint3 c_1 = volume.counts;
    metal::uint3 _e4 = volume_probe_index3_(probe_1, volume);
    metal::uint3 _e8 = volume.scroll;
    return naga_mod((_e4 + c_1) - _e8, c_1);
}

uint volume_probe_slot(
    metal::uint3 index,
    constant VolumeParams& volume
) {
    metal::uint3 c_2 = volume.counts;
    metal::uint3 _e6 = volume.scroll;
    metal::uint3 s = naga_mod(index + _e6, c_2);
    return s.x + (c_2.x * (s.y + (c_2.y * s.z)));
}

metal::float3 volume_probe_position(
    uint probe_2,
    constant VolumeParams& volume
) {
    metal::float3 _e3 = volume.origin;
    metal::float3 _e6 = volume.spacing;
    metal::uint3 _e7 = volume_probe_logical(probe_2, volume);
    return _e3 + (_e6 * static_cast<metal::float3>(_e7));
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

bool ddgi_probe_active(
    uint probe_4,
    device type_11 const& probe_data,
    constant _mslBufferSizes& _buffer_sizes
) {
    float _e4 = probe_data[metal::min(unsigned(probe_4), (_buffer_sizes.size3 - 0 - 16) / 16)].w;
    return _e4 != PROBE_INACTIVE;
}

metal::float3 ddgi_probe_position(
    uint probe_5,
    constant VolumeParams& volume,
    device type_11 const& probe_data,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::float3 _e1 = volume_probe_position(probe_5, volume);
    metal::float4 _e4 = probe_data[metal::min(unsigned(probe_5), (_buffer_sizes.size3 - 0 - 16) / 16)];
    return _e1 + _e4.xyz;
}

metal::float3 read_irradiance_texel(
    uint probe_6,
    metal::uint2 t_1,
    constant VolumeParams& volume,
    device type_9 const& irradiance_atlas,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::uint3 w_6 = metal::uint3(0u);
    uint k = 0u;
    uint _e4 = volume.irradiance_encoding;
    uint _e5 = encoding_words(_e4);
    uint _e8 = volume.irradiance_res;
    uint _e9 = atlas_texel(probe_6, _e8, t_1, volume);
    uint base = _e9 * _e5;
    uint2 loop_bound = uint2(4294967295u);
    bool loop_init = true;
    while(true) {
        if (metal::all(loop_bound == uint2(0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            uint _e25 = k;
            k = _e25 + 1u;
        }
        loop_init = false;
        uint _e16 = k;
        if (_e16 < _e5) {
        } else {
            break;
        }
        {
            uint _e18 = k;
            uint _e21 = k;
            uint _e24 = irradiance_atlas[metal::min(unsigned(base + _e21), (_buffer_sizes.size1 - 0 - 4) / 4)];
            w_6[metal::min(unsigned(_e18), 2u)] = _e24;
        }
    }
    uint _e30 = volume.irradiance_encoding;
    metal::uint3 _e31 = w_6;
    metal::float3 _e32 = decode_words(_e30, _e31);
    return _e32;
}

metal::float2 read_distance_texel(
    uint probe_7,
    metal::uint2 t_2,
    constant VolumeParams& volume,
    device type_9 const& distance_atlas,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint _e4 = volume.distance_encoding;
    uint _e5 = distance_words(_e4);
    uint _e8 = volume.distance_res;
    uint _e9 = atlas_texel(probe_7, _e8, t_2, volume);
    uint base_1 = _e9 * _e5;
    if (_e5 == 2u) {
        uint _e15 = distance_atlas[metal::min(unsigned(base_1), (_buffer_sizes.size2 - 0 - 4) / 4)];
        uint _e21 = distance_atlas[metal::min(unsigned(base_1 + 1u), (_buffer_sizes.size2 - 0 - 4) / 4)];
        return metal::float2(as_type<float>(_e15), as_type<float>(_e21));
    }
    uint _e26 = distance_atlas[metal::min(unsigned(base_1), (_buffer_sizes.size2 - 0 - 4) / 4)];
    return float2(as_type<half2>(_e26));
}

metal::float2 tile_position(
    metal::float3 d_1,
    uint res_1
) {
    metal::float2 _e2 = oct_encode(d_1);
    return metal::clamp(((_e2 * 0.5) + metal::float2(0.5)) * static_cast<float>(res_1), metal::float2(0.0), metal::float2(static_cast<float>(res_1))) + metal::float2(0.5);
}

metal::uint2 naga_f2u32(metal::float2 value) {
    return static_cast<metal::uint2>(metal::clamp(value, 0.0, 4294967000.0));
}

metal::float3 bilinear_irradiance(
    uint probe_8,
    metal::float3 d_2,
    constant VolumeParams& volume,
    device type_9 const& irradiance_atlas,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint _e4 = volume.irradiance_res;
    metal::float2 _e5 = tile_position(d_2, _e4);
    metal::uint2 i = naga_f2u32(metal::floor(_e5));
    metal::float2 f = _e5 - metal::floor(_e5);
    metal::float3 _e10 = read_irradiance_texel(probe_8, i, volume, irradiance_atlas, _buffer_sizes);
    metal::float3 _e15 = read_irradiance_texel(probe_8, i + metal::uint2(1u, 0u), volume, irradiance_atlas, _buffer_sizes);
    metal::float3 _e20 = read_irradiance_texel(probe_8, i + metal::uint2(0u, 1u), volume, irradiance_atlas, _buffer_sizes);
    metal::float3 _e25 = read_irradiance_texel(probe_8, i + metal::uint2(1u, 1u), volume, irradiance_atlas, _buffer_sizes);
    return metal::mix(metal::mix(_e10, _e15, f.x), metal::mix(_e20, _e25, f.x), f.y);
}

metal::float2 bilinear_distance(
    uint probe_9,
    metal::float3 d_3,
    constant VolumeParams& volume,
    device type_9 const& distance_atlas,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint _e4 = volume.distance_res;
    metal::float2 _e5 = tile_position(d_3, _e4);
    metal::uint2 i_1 = naga_f2u32(metal::floor(_e5));
    metal::float2 f_1 = _e5 - metal::floor(_e5);
    metal::float2 _e10 = read_distance_texel(probe_9, i_1, volume, distance_atlas, _buffer_sizes);
    metal::float2 _e15 = read_distance_texel(probe_9, i_1 + metal::uint2(1u, 0u), volume, distance_atlas, _buffer_sizes);
    metal::float2 _e20 = read_distance_texel(probe_9, i_1 + metal::uint2(0u, 1u), volume, distance_atlas, _buffer_sizes);
    metal::float2 _e25 = read_distance_texel(probe_9, i_1 + metal::uint2(1u, 1u), volume, distance_atlas, _buffer_sizes);
    return metal::mix(metal::mix(_e10, _e15, f_1.x), metal::mix(_e20, _e25, f_1.x), f_1.y);
}

metal::float3 ddgi_biased_position(
    metal::float3 p,
    metal::float3 n,
    metal::float3 v_3,
    constant VolumeParams& volume
) {
    uint _e5 = volume.bias_mode;
    if (_e5 == 0u) {
        metal::float3 s_1 = volume.spacing;
        float min_spacing = metal::min(s_1.x, metal::min(s_1.y, s_1.z));
        float _e25 = volume.self_shadow_bias;
        return p + (((0.2 * n) + (0.8 * v_3)) * ((0.75 * min_spacing) * _e25));
    }
    float _e31 = volume.normal_bias;
    float _e36 = volume.view_bias;
    return (p + (n * _e31)) + (v_3 * _e36);
}

metal::uint3 naga_f2u32(metal::float3 value) {
    return static_cast<metal::uint3>(metal::clamp(value, 0.0, 4294967000.0));
}

metal::float3 ddgi_irradiance(
    metal::float3 p_1,
    metal::float3 n_1,
    metal::float3 v_4,
    constant VolumeParams& volume,
    device type_9 const& irradiance_atlas,
    device type_9 const& distance_atlas,
    device type_11 const& probe_data,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::float3 sum = metal::float3(0.0);
    float weight_sum = 0.0;
    metal::float3 plain_sum = metal::float3(0.0);
    uint corner = 0u;
    float trilinear = {};
    bool local_3 = {};
    float weight = {};
    bool local_4 = {};
    metal::float3 encoded = {};
    metal::float3 _e3 = ddgi_biased_position(p_1, n_1, v_4, volume);
    metal::uint3 _e6 = volume.counts;
    metal::float3 last = static_cast<metal::float3>(metal::max(as_type<metal::int3>(as_type<metal::uint3>(static_cast<metal::int3>(_e6)) - as_type<metal::uint3>(metal::int3(2))), metal::int3(0)));
    metal::float3 _e17 = volume.origin;
    metal::float3 _e21 = volume.spacing;
    metal::float3 grid = (_e3 - _e17) / _e21;
    metal::float3 base_2 = metal::clamp(metal::floor(grid), metal::float3(0.0), last);
    metal::float3 alpha = metal::clamp(grid - base_2, metal::float3(0.0), metal::float3(1.0));
    uint2 loop_bound_1 = uint2(4294967295u);
    bool loop_init_1 = true;
    while(true) {
        if (metal::all(loop_bound_1 == uint2(0u))) { break; }
        loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
        if (!loop_init_1) {
            uint _e173 = corner;
            corner = _e173 + 1u;
        }
        loop_init_1 = false;
        uint _e43 = corner;
        if (_e43 < 8u) {
        } else {
            break;
        }
        {
            uint _e46 = corner;
            uint _e49 = corner;
            uint _e54 = corner;
            metal::uint3 offset = metal::uint3(_e46 & 1u, (_e49 >> 1u) & 1u, _e54 >> 2u);
            metal::uint3 _e62 = volume.counts;
            metal::uint3 index_1 = metal::min(naga_f2u32(base_2) + offset, _e62 - metal::uint3(1u));
            uint _e67 = volume_probe_slot(index_1, volume);
            metal::float3 _e68 = ddgi_probe_position(_e67, volume, probe_data, _buffer_sizes);
            metal::float3 tri3_ = metal::select(metal::float3(1.0) - alpha, alpha, offset == metal::uint3(1u));
            trilinear = (tri3_.x * tri3_.y) * tri3_.z;
            bool _e82 = ddgi_probe_active(_e67, probe_data, _buffer_sizes);
            if (!(_e82)) {
                trilinear = 0.0;
            }
            float _e85 = trilinear;
            if (_e85 == 0.0) {
                local_3 = true;
            } else {
                local_3 = false;
            }
            bool _e95 = local_3;
            if (_e95) {
                continue;
            }
            metal::float3 _e96 = bilinear_irradiance(_e67, n_1, volume, irradiance_atlas, _buffer_sizes);
            metal::float3 _e97 = plain_sum;
            float _e98 = trilinear;
            plain_sum = _e97 + (_e96 * _e98);
            metal::float3 to_probe = _e68 - p_1;
            float to_probe_len = metal::length(to_probe);
            weight = 1.0;
            if (to_probe_len > 0.0) {
                float wrap = (metal::dot(to_probe / metal::float3(to_probe_len), n_1) + 1.0) * 0.5;
                weight = (wrap * wrap) + 0.2;
            }
            metal::float3 from_probe = _e3 - _e68;
            float r = metal::length(from_probe);
            if (r > 0.0) {
                uint _e125 = volume.visibility;
                local_4 = _e125 != 0u;
            } else {
                local_4 = false;
            }
            bool _e129 = local_4;
            if (_e129) {
                metal::float2 _e132 = bilinear_distance(_e67, from_probe / metal::float3(r), volume, distance_atlas, _buffer_sizes);
                float mean = _e132.x;
                if (r > mean) {
                    float variance = metal::abs(_e132.y - (mean * mean));
                    float excess = r - mean;
                    float chebyshev = variance / metal::max(variance + (excess * excess), 0.000000000000000000000000000001);
                    float _e145 = weight;
                    weight = _e145 * metal::max((chebyshev * chebyshev) * chebyshev, 0.05);
                }
            }
            float _e151 = weight;
            if (_e151 < 0.2) {
                float _e154 = weight;
                float _e155 = weight;
                float _e157 = weight;
                weight = ((_e154 * _e155) * _e157) * 25.0;
            }
            float _e161 = weight;
            float _e164 = trilinear;
            weight = metal::max(_e161, 0.000001) * _e164;
            metal::float3 _e166 = sum;
            float _e167 = weight;
            sum = _e166 + (_e96 * _e167);
            float _e170 = weight_sum;
            float _e171 = weight;
            weight_sum = _e170 + _e171;
        }
    }
    metal::float3 _e176 = plain_sum;
    encoded = _e176;
    float _e178 = weight_sum;
    if (_e178 > 0.00000000000000000001) {
        metal::float3 _e181 = sum;
        float _e182 = weight_sum;
        encoded = _e181 / metal::float3(_e182);
    }
    metal::float3 _e185 = encoded;
    float _e191 = volume.gamma;
    return metal::pow(metal::max(_e185, metal::float3(0.0)), metal::float3(_e191));
}

float ddgi_cascade_weight(
    metal::float3 p_2,
    constant VolumeParams& volume
) {
    float _e3 = volume.cascade_band;
    if (_e3 <= 0.0) {
        return 1.0;
    }
    metal::float3 _e9 = volume.origin;
    metal::float3 _e13 = volume.spacing;
    metal::float3 grid_1 = (p_2 - _e9) / _e13;
    metal::uint3 _e17 = volume.counts;
    metal::float3 inside = metal::min(grid_1, static_cast<metal::float3>(_e17 - metal::uint3(1u)) - grid_1);
    float _e31 = volume.cascade_band;
    return metal::clamp(metal::min(inside.x, metal::min(inside.y, inside.z)) / _e31, 0.0, 1.0);
}

struct main_Input {
};
[[max_total_threads_per_threadgroup(64)]] kernel void main_(
  metal::uint3 gid [[thread_position_in_grid]]
, metal::uint3 groups [[threadgroups_per_grid]]
, constant VolumeParams& volume [[buffer(2)]]
, device type_9 const& irradiance_atlas [[buffer(3)]]
, device type_9 const& distance_atlas [[buffer(4)]]
, device type_11 const& probe_data [[buffer(5)]]
, device type_11 const& points [[buffer(0)]]
, device type_11& irradiance_out [[buffer(1)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(6)]]
) {
    bool local = {};
    uint i_2 = gid.x + ((gid.y * groups.x) * WORKGROUP_SIZE);
    if (((3u * i_2) + 2u) < (1 + (_buffer_sizes.size4 - 0 - 16) / 16)) {
        local = i_2 < (1 + (_buffer_sizes.size5 - 0 - 16) / 16);
    } else {
        local = false;
    }
    bool _e22 = local;
    if (_e22) {
        metal::float4 _e27 = points[metal::min(unsigned(3u * i_2), (_buffer_sizes.size4 - 0 - 16) / 16)];
        metal::float3 p_4 = _e27.xyz;
        metal::float4 _e35 = points[metal::min(unsigned((3u * i_2) + 1u), (_buffer_sizes.size4 - 0 - 16) / 16)];
        metal::float3 n_2 = _e35.xyz;
        metal::float4 _e43 = points[metal::min(unsigned((3u * i_2) + 2u), (_buffer_sizes.size4 - 0 - 16) / 16)];
        metal::float3 v_5 = _e43.xyz;
        metal::float4 so_far = irradiance_out[metal::min(unsigned(i_2), (_buffer_sizes.size5 - 0 - 16) / 16)];
        float _e49 = ddgi_cascade_weight(p_4, volume);
        float share = so_far.w * _e49;
        if (share > 0.0) {
            metal::float3 _e56 = ddgi_irradiance(p_4, n_2, v_5, volume, irradiance_atlas, distance_atlas, probe_data, _buffer_sizes);
            irradiance_out[metal::min(unsigned(i_2), (_buffer_sizes.size5 - 0 - 16) / 16)] = metal::float4(so_far.xyz + (share * _e56), so_far.w - share);
            return;
        } else {
            return;
        }
    } else {
        return;
    }
}
