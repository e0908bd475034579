// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size1;
};

struct SfibParams {
    metal::float3x3 rotation;
    uint ray_count;
    uint fixed_count;
    char _pad3[8];
};
typedef metal::float4 type_6[1];
constant uint SFIB_GOLDEN_Q32_ = 2654435769u;
constant float SFIB_HALF_PI = 1.5707964;
constant float SFIB_SQRT_HALF = 0.70710677;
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

struct probe_raysInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void probe_rays(
  metal::uint3 id [[thread_position_in_grid]]
, constant SfibParams& params [[buffer(0)]]
, device type_6& output [[buffer(1)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(2)]]
) {
    bool local = {};
    uint _e4 = params.ray_count;
    if (id.x < _e4) {
        local = id.x < (1 + (_buffer_sizes.size1 - 0 - 16) / 16);
    } else {
        local = false;
    }
    bool _e13 = local;
    if (_e13) {
        uint _e17 = params.ray_count;
        uint _e20 = params.fixed_count;
        metal::float3x3 _e23 = params.rotation;
        metal::float3 _e24 = probe_ray_direction(id.x, _e17, _e20, _e23);
        output[metal::min(unsigned(id.x), (_buffer_sizes.size1 - 0 - 16) / 16)] = metal::float4(_e24, 0.0);
        return;
    } else {
        return;
    }
}
