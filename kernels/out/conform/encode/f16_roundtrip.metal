// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size0;
    uint size1;
    uint size2;
};

typedef metal::float4 type_8[1];
typedef metal::uint4 type_10[1];
constant uint F32_SIGN = 2147483648u;
constant uint F32_EXPONENT = 2139095040u;
constant uint F32_MAX_BITS = 2139095039u;
constant float F16_MAX = 65504.0;
constant uint RGB9E5_MAX_BITS = 1199538176u;
constant uint ENCODING_F32_ = 0u;
constant uint ENCODING_F16_ = 1u;
constant uint ENCODING_R11G11B10F = 2u;
constant uint ENCODING_RGB9E5_ = 3u;
constant uint WORKGROUP_SIZE = 64u;

uint f32_sanitized_bits(
    float x
) {
    uint bits = as_type<uint>(x);
    uint magnitude = bits & 2147483647u;
    if (magnitude > F32_EXPONENT) {
        return 0u;
    }
    if (magnitude == F32_EXPONENT) {
        return (bits & F32_SIGN) | F32_MAX_BITS;
    }
    if (magnitude < 8388608u) {
        return bits & F32_SIGN;
    }
    return bits;
}

metal::uint3 encode_f32_(
    metal::float3 c
) {
    uint _e2 = f32_sanitized_bits(c.x);
    uint _e4 = f32_sanitized_bits(c.y);
    uint _e6 = f32_sanitized_bits(c.z);
    return metal::uint3(_e2, _e4, _e6);
}

metal::uint2 encode_f16_(
    metal::float3 c_1
) {
    metal::uint3 _e1 = encode_f32_(c_1);
    metal::float3 s = metal::clamp(as_type<metal::float3>(_e1), metal::float3(-65504.0), metal::float3(65504.0));
    return metal::uint2(as_type<uint>(half2(s.xy)), as_type<uint>(half2(metal::float2(s.z, 0.0))));
}

metal::float3 decode_f16_(
    metal::uint2 w
) {
    return metal::float3(float2(as_type<half2>(w.x)), float2(as_type<half2>(w.y)).x);
}

bool in_range(
    uint i,
    device type_8 const& input,
    device type_10 const& packed,
    device type_8 const& decoded,
    constant _mslBufferSizes& _buffer_sizes
) {
    bool local = {};
    bool local_1 = {};
    if (i < (1 + (_buffer_sizes.size0 - 0 - 16) / 16)) {
        local = i < (1 + (_buffer_sizes.size1 - 0 - 16) / 16);
    } else {
        local = false;
    }
    bool _e10 = local;
    if (_e10) {
        local_1 = i < (1 + (_buffer_sizes.size2 - 0 - 16) / 16);
    } else {
        local_1 = false;
    }
    bool _e17 = local_1;
    return _e17;
}

struct f16_roundtripInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void f16_roundtrip(
  metal::uint3 id [[thread_position_in_grid]]
, device type_8 const& input [[buffer(0)]]
, device type_10& packed [[buffer(1)]]
, device type_8& decoded [[buffer(2)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(3)]]
) {
    bool _e2 = in_range(id.x, input, packed, decoded, _buffer_sizes);
    if (_e2) {
        metal::float4 _e6 = input[metal::min(unsigned(id.x), (_buffer_sizes.size0 - 0 - 16) / 16)];
        metal::uint2 _e8 = encode_f16_(_e6.xyz);
        packed[metal::min(unsigned(id.x), (_buffer_sizes.size1 - 0 - 16) / 16)] = metal::uint4(_e8, 0u, 0u);
        metal::float3 _e18 = decode_f16_(_e8);
        decoded[metal::min(unsigned(id.x), (_buffer_sizes.size2 - 0 - 16) / 16)] = metal::float4(_e18, 0.0);
        return;
    } else {
        return;
    }
}
