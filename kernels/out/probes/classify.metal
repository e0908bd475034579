// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size1;
    uint size2;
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
struct FixedRays {
    uint count;
    uint backfaces;
    char _pad2[8];
    metal::float4 nearest_back;
    metal::float4 nearest_front;
    bool surface_nearby;
    char _pad5[15];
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
constant float PROBE_ACTIVE = 0.0;
constant float PROBE_INACTIVE = 1.0;
constant float PROBE_REACTIVATED = 2.0;
constant uint WORKGROUP_SIZE = 64u;

metal::float2 sfib_cos_sin_turns(
    uint turns
) {
    uint quadrant = turns >> 22u;
    float f = static_cast<float>(turns & 4194303u) * 0.00000023841858;
    float x = (f - 0.5) * SFIB_HALF_PI;
    float x2_ = x * x;
    float s = x * (1.0 + (x2_ * (-0.16666667 + (x2_ * (0.008333334 + (x2_ * (-0.0001984127 + (x2_ * 0.0000027557319))))))));
    float c = 1.0 + (x2_ * (-0.5 + (x2_ * (0.041666668 + (x2_ * (-0.0013888889 + (x2_ * (0.000024801588 + (x2_ * -0.0000002755732)))))))));
    float cos_a = (c - s) * SFIB_SQRT_HALF;
    float sin_a = (s + c) * SFIB_SQRT_HALF;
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
    metal::int3 d = volume.scroll_delta;
    metal::bool3 entered = ((d > metal::int3(0)) & (l >= as_type<metal::int3>(as_type<metal::uint3>(c_3) - as_type<metal::uint3>(d)))) | ((d < metal::int3(0)) & (l < naga_neg(d)));
    return metal::any(entered);
}

uint ray_header_words(
    constant VolumeParams& volume
) {
    uint _e2 = volume_probe_count(volume);
    uint _e8 = volume.ray_budget;
    return (_e8 != 0u) ? (2u * (_e2 + 1u)) : 0u;
}

metal::uint2 probe_ray_span(
    uint probe_3,
    constant VolumeParams& volume,
    device type_9 const& ray_data_,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint _e3 = volume.ray_budget;
    if (_e3 == 0u) {
        uint _e8 = volume.rays_per_probe;
        uint _e12 = volume.rays_per_probe;
        return metal::uint2(probe_3 * _e8, _e12);
    }
    uint _e18 = ray_data_[metal::min(unsigned(2u * probe_3), (_buffer_sizes.size1 - 0 - 4) / 4)];
    uint _e25 = ray_data_[metal::min(unsigned((2u * probe_3) + 1u), (_buffer_sizes.size1 - 0 - 4) / 4)];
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

FixedRays fixed_rays_of(
    uint probe_4,
    constant VolumeParams& volume,
    device type_9 const& ray_data_,
    constant _mslBufferSizes& _buffer_sizes
) {
    FixedRays out = {};
    uint ray = 0u;
    float t = {};
    bool local_3 = {};
    bool local_4 = {};
    metal::uint2 _e1 = probe_ray_span(probe_4, volume, ray_data_, _buffer_sizes);
    uint _e4 = volume.fixed_rays;
    uint count = metal::min(_e4, _e1.y);
    uint _e9 = volume.ray_encoding;
    uint _e10 = encoding_words(_e9);
    uint stride_1 = _e10 + 1u;
    out = FixedRays {count, 0u, {}, metal::float4(0.0, 0.0, 0.0, 1000000000000000000000000000000.0), metal::float4(0.0, 0.0, 0.0, 1000000000000000000000000000000.0), false};
    uint2 loop_bound = uint2(4294967295u);
    bool loop_init = true;
    while(true) {
        if (metal::all(loop_bound == uint2(0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            uint _e101 = ray;
            ray = _e101 + 1u;
        }
        loop_init = false;
        uint _e29 = ray;
        if (_e29 < count) {
        } else {
            break;
        }
        {
            uint _e33 = ray;
            uint _e35 = ray_slot_word(_e1.x + _e33, stride_1, volume);
            uint _e40 = ray_data_[metal::min(unsigned((_e35 + stride_1) - 1u), (_buffer_sizes.size1 - 0 - 4) / 4)];
            float stored = as_type<float>(_e40);
            uint _e42 = ray;
            metal::float3 _e43 = sfib_direction(_e42, count);
            bool back = stored < 0.0;
            t = stored;
            if (back) {
                float _e50 = volume.backface_scale;
                t = -(stored) / _e50;
                uint _e54 = out.backfaces;
                out.backfaces = _e54 + 1u;
                float _e57 = t;
                float _e60 = out.nearest_back.w;
                if (_e57 < _e60) {
                    float _e63 = t;
                    out.nearest_back = metal::float4(_e43, _e63);
                }
            } else {
                float _e65 = t;
                float _e68 = volume.max_distance;
                if (_e65 < _e68) {
                    float _e72 = t;
                    float _e75 = out.nearest_front.w;
                    local_3 = _e72 < _e75;
                } else {
                    local_3 = false;
                }
                bool _e78 = local_3;
                if (_e78) {
                    float _e80 = t;
                    out.nearest_front = metal::float4(_e43, _e80);
                }
            }
            float _e82 = t;
            float _e85 = volume.max_distance;
            if (_e82 < _e85) {
                float _e89 = t;
                metal::float3 _e94 = volume.spacing;
                local_4 = metal::all(metal::abs(_e43 * _e89) <= _e94);
            } else {
                local_4 = false;
            }
            bool _e98 = local_4;
            if (_e98) {
                out.surface_nearby = true;
            }
        }
    }
    FixedRays _e104 = out;
    return _e104;
}

bool inside_geometry(
    FixedRays seen,
    constant VolumeParams& volume
) {
    float _e5 = volume.backface_threshold;
    return static_cast<float>(seen.backfaces) > (_e5 * static_cast<float>(seen.count));
}

uint probe_thread(
    metal::uint3 gid_1,
    metal::uint3 groups_1
) {
    return gid_1.x + ((gid_1.y * groups_1.x) * WORKGROUP_SIZE);
}

struct classifyInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void classify(
  metal::uint3 gid [[thread_position_in_grid]]
, metal::uint3 groups [[threadgroups_per_grid]]
, constant VolumeParams& volume [[buffer(1)]]
, device type_9 const& ray_data_ [[buffer(0)]]
, device type_11& probe_data [[buffer(2)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(3)]]
) {
    bool local = {};
    float state = PROBE_ACTIVE;
    bool local_1 = {};
    bool local_2 = {};
    uint _e2 = probe_thread(gid, groups);
    uint _e3 = volume_probe_count(volume);
    if (!((_e2 >= _e3))) {
        local = _e2 >= (1 + (_buffer_sizes.size2 - 0 - 16) / 16);
    } else {
        local = true;
    }
    bool _e12 = local;
    if (_e12) {
        return;
    }
    FixedRays _e13 = fixed_rays_of(_e2, volume, ray_data_, _buffer_sizes);
    bool _e16 = inside_geometry(_e13, volume);
    if (!(_e16)) {
        local_1 = !(_e13.surface_nearby);
    } else {
        local_1 = true;
    }
    bool _e23 = local_1;
    if (_e23) {
        state = PROBE_INACTIVE;
    } else {
        float _e28 = probe_data[metal::min(unsigned(_e2), (_buffer_sizes.size2 - 0 - 16) / 16)].w;
        if (_e28 == PROBE_INACTIVE) {
            bool _e33 = volume_probe_restarted(_e2, volume);
            local_2 = !(_e33);
        } else {
            local_2 = false;
        }
        bool _e36 = local_2;
        if (_e36) {
            state = PROBE_REACTIVATED;
        }
    }
    metal::float4 _e42 = probe_data[metal::min(unsigned(_e2), (_buffer_sizes.size2 - 0 - 16) / 16)];
    float _e44 = state;
    probe_data[metal::min(unsigned(_e2), (_buffer_sizes.size2 - 0 - 16) / 16)] = metal::float4(_e42.xyz, _e44);
    return;
}
