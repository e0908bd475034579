// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size0;
    uint size1;
    uint size2;
};

typedef metal::float4 type_6[1];
typedef metal::uint4 type_8[1];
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

metal::float3 decode_f32_(
    metal::uint3 w
) {
    return as_type<metal::float3>(w);
}

bool in_range(
    uint i,
    device type_6 const& input,
    device type_8 const& packed,
    device type_6 const& decoded,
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

struct f32_roundtripInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void f32_roundtrip(
  metal::uint3 id [[thread_position_in_grid]]
, device type_6 const& input [[buffer(0)]]
, device type_8& packed [[buffer(1)]]
, device type_6& decoded [[buffer(2)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(3)]]
) {
    bool _e2 = in_range(id.x, input, packed, decoded, _buffer_sizes);
    if (_e2) {
        metal::float4 _e6 = input[metal::min(unsigned(id.x), (_buffer_sizes.size0 - 0 - 16) / 16)];
        metal::uint3 _e8 = encode_f32_(_e6.xyz);
        packed[metal::min(unsigned(id.x), (_buffer_sizes.size1 - 0 - 16) / 16)] = metal::uint4(_e8, 0u);
        metal::float3 _e17 = decode_f32_(_e8);
        decoded[metal::min(unsigned(id.x), (_buffer_sizes.size2 - 0 - 16) / 16)] = metal::float4(_e17, 0.0);
        return;
    } else {
        return;
    }
}
