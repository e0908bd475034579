// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size0;
    uint size1;
};

typedef metal::float4 type_6[1];
constant uint F32_SIGN = 2147483648u;
constant uint F32_EXPONENT = 2139095040u;
constant uint F32_MAX_BITS = 2139095039u;
constant uint WORKGROUP_SIZE = 64u;

bool f32_is_finite(
    float x
) {
    return (as_type<uint>(x) & F32_EXPONENT) != F32_EXPONENT;
}

bool f32_all_finite3_(
    metal::float3 v
) {
    bool local = {};
    bool local_1 = {};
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
    metal::float2 p = _e42.xy / metal::float2(_e44);
    float _e48 = d.z;
    if (_e48 < 0.0) {
        metal::float2 _e56 = oct_sign_not_zero(p);
        return (metal::float2(1.0) - metal::abs(p.yx)) * _e56;
    }
    return p;
}

struct encodeInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void encode(
  metal::uint3 id [[thread_position_in_grid]]
, device type_6 const& input [[buffer(0)]]
, device type_6& output [[buffer(1)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(2)]]
) {
    if (id.x < (1 + (_buffer_sizes.size0 - 0 - 16) / 16)) {
        metal::float4 _e11 = input[metal::min(unsigned(id.x), (_buffer_sizes.size0 - 0 - 16) / 16)];
        metal::float2 _e13 = oct_encode(_e11.xyz);
        output[metal::min(unsigned(id.x), (_buffer_sizes.size1 - 0 - 16) / 16)] = metal::float4(_e13, 0.0, 0.0);
        return;
    } else {
        return;
    }
}
