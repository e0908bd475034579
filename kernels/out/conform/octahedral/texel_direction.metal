// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size0;
};

struct OctParams {
    uint resolution;
};
typedef metal::float4 type_7[1];
constant uint F32_SIGN = 2147483648u;
constant uint F32_EXPONENT = 2139095040u;
constant uint F32_MAX_BITS = 2139095039u;
constant uint WORKGROUP_SIZE = 64u;

bool f32_is_finite(
    float x
) {
    return (as_type<uint>(x) & F32_EXPONENT) != F32_EXPONENT;
}

metal::float2 oct_sign_not_zero(
    metal::float2 v
) {
    return metal::select(metal::float2(-1.0), metal::float2(1.0), v >= metal::float2(0.0));
}

metal::float3 oct_decode(
    metal::float2 uv_in
) {
    bool local_1 = {};
    metal::float3 d = {};
    bool _e2 = f32_is_finite(uv_in.x);
    if (_e2) {
        bool _e6 = f32_is_finite(uv_in.y);
        local_1 = _e6;
    } else {
        local_1 = false;
    }
    bool finite = local_1;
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
uint naga_mod(uint lhs, uint rhs) {
    return lhs % metal::select(rhs, 1u, rhs == 0u);
}

uint naga_div(uint lhs, uint rhs) {
    return lhs / metal::select(rhs, 1u, rhs == 0u);
}


struct texel_directionInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void texel_direction(
  metal::uint3 id [[thread_position_in_grid]]
, device type_7& output [[buffer(0)]]
, constant OctParams& params [[buffer(1)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(2)]]
) {
    bool local = {};
    uint n = params.resolution;
    if (id.x < (n * n)) {
        local = id.x < (1 + (_buffer_sizes.size0 - 0 - 16) / 16);
    } else {
        local = false;
    }
    bool _e14 = local;
    if (_e14) {
        metal::float3 _e23 = oct_texel_direction(metal::uint2(naga_mod(id.x, n), naga_div(id.x, n)), n);
        output[metal::min(unsigned(id.x), (_buffer_sizes.size0 - 0 - 16) / 16)] = metal::float4(_e23, 0.0);
        return;
    } else {
        return;
    }
}
